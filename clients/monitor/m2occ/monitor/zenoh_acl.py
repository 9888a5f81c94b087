"""The Zenoh router's access control for a fleet, written from the roles (``access_control``).

``m2occ zenoh-acl --instances CN... --monitors CN... [--ros2-readers CN...] [--prefix P] [--write FILE]`` prints
the router config's ``access_control`` block, or puts it into FILE between the marker lines
(``BEGIN``/``END`` below), so that the router's file is never edited by hand there: the block records the command that
wrote it, and a test checks that the shipped ``deploy/zenoh/router.json5`` holds exactly what that command writes.
"""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

from m2occ.monitor.files import atomic_write_text
from m2occ.proto.errors import UsageError
from m2occ.proto.keys import ANY, alive_key, frames_key, health_key, views_key

BEGIN = "// m2occ zenoh-acl: begin"
END = "// m2occ zenoh-acl: end"


# ---- who may do what under the prefix: the roles the router's access control is written from -----------------
#
# Zenoh's access control (on the router, ``access_control`` in its config) sees each message as it enters the router
# from a client (``ingress``) or leaves it for one (``egress``). A role is a set of allow rules over both flows; the
# router's default is deny, so a message no role allows is dropped at the router. Subjects are certificate common
# names (the clients' mTLS certificates), so a role follows whoever holds a certificate the fleet's CA issued for it.
#
#   instance  (m2occ serve)    one identity per certificate: its own keys only, those of the instance id its common
#                              name stands for (the name itself, or a pool's pattern, ``CN:PATTERN``)
#                              sends: put (its frame batches, views events, health), reply (its caches, health),
#                              declare_queryable (its caches, health), liveliness_token (its alive, its publishers')
#                              receives: query and declare_subscriber on the fleet's keys (monitors asking, following)
#   monitor   (m2occ monitor)  sends: declare_subscriber, query (history, recovery, health), liveliness subscriber
#                              and query; it declares no token and no queryable and puts nothing under the prefix
#                              receives: put, reply, liveliness_token, declare_queryable on the fleet's keys
#
# No role may subscribe to what an instance sends and also send it: an instance cannot read another's frames nor
# speak (publish, announce itself, answer a query) as another instance, a monitor cannot forge a batch, a health
# sample or an instance's token, a certificate with no role reaches nothing under the prefix. A monitor's recovery
# query of one instance's cache reaches that instance only (the others' egress rules do not match its key).
# The ROS 2 diagnostics (``--ros2-diagnostics``: rmw_zenoh's keys ``<domain>/diagnostics/**`` and liveliness
# ``@ros2_lv/<domain>/**``) follow the same split: both roles publish there (instances their own status, monitors the
# fleet's), and ``ros2-reader`` certificates (ROS 2 tools on the router) may only read them.

INSTANCE, MONITOR, ROS2_READER = "instance", "monitor", "ros2-reader"
ROLES = (INSTANCE, MONITOR, ROS2_READER)
ADVANCED = "@adv/**"  # zenoh-ext's advanced publishers and subscribers: caches, heartbeats, detection tokens
ROS2_DATA = "*/diagnostics/**"  # rmw_zenoh's /diagnostics data keys, any domain (``m2occ.fleet.ros2.data_key``)
ROS2_TOKENS = "@ros2_lv/*/**"  # rmw_zenoh's graph tokens, any domain (``m2occ.fleet.ros2`` liveliness keys)
_PATTERN = re.compile(r"^(?:[A-Za-z0-9_.\-]|\$\*)+$")  # one key chunk: the service's instance alphabet, $* a wildcard


def fleet_key_exprs(prefix: str, instance: str = ANY) -> dict[str, tuple[str, ...]]:
    """Every key expression the traffic of ``instance`` (a chunk pattern; default every instance) is on, by what it
    carries: ``published`` (what it puts and answers for, with its advanced publishers' own keys, and the views
    events, which are per vehicle), ``tokens`` (its liveliness)."""
    streams = (frames_key(prefix, ANY, instance), health_key(prefix, instance))
    published = (*streams, views_key(prefix, ANY), *(f"{k}/{ADVANCED}" for k in streams))
    return {"published": published, "tokens": (alive_key(prefix, instance),)}


def _rule(rid: str, flow: str, messages: list[str], key_exprs: list[str]) -> dict:
    return {"id": rid, "permission": "allow", "flows": [flow], "messages": messages, "key_exprs": key_exprs}


def instance_rules(prefix: str, rid: str, instance: str) -> list[dict]:
    """The allow rules of one instance identity (``rid`` prefixes their ids). What it sends (puts, replies,
    queryables, tokens) is on its own keys only, those of ``instance``. What it is told (queries, subscriptions)
    covers the fleet's keys: a monitor subscribes to and asks about every instance at once (``frames/*/*``), and
    the router checks a declaration by the key it names. That tells it nothing it may not know, and it still cannot
    answer for another: its replies and queryables pass only on its own keys, so a query about one instance's keys
    reaches that instance alone."""
    own = fleet_key_exprs(prefix, instance)
    fleet = fleet_key_exprs(prefix)
    return [
        _rule(f"{rid}-sends", "ingress", ["put", "reply", "declare_queryable", "liveliness_token"],
              [*own["published"], *own["tokens"]]),
        _rule(f"{rid}-is-asked", "egress", ["query", "declare_subscriber", "liveliness_token"], list(fleet["published"])),
        _rule(f"{rid}-ros2-sends", "ingress", ["put", "liveliness_token"], [ROS2_DATA, ROS2_TOKENS]),
    ]


def role_rules(prefix: str) -> dict[str, list[dict]]:
    """{role: its allow rules} of the roles shared by all their certificates (the monitors', the ROS 2 readers') in
    the router's ``access_control`` rule form; instances have one set each (``instance_rules``)."""
    keys = fleet_key_exprs(prefix)
    fleet = [*keys["published"], *keys["tokens"]]
    ros2 = [ROS2_DATA, ROS2_TOKENS]
    return {
        MONITOR: [
            _rule(f"{MONITOR}-asks", "ingress", ["declare_subscriber", "query", "declare_liveliness_subscriber",
                                                 "liveliness_query"], fleet),
            _rule(f"{MONITOR}-receives", "egress", ["put", "reply", "liveliness_token", "declare_queryable"], fleet),
            _rule(f"{MONITOR}-ros2-sends", "ingress", ["put", "liveliness_token"], ros2),
        ],
        ROS2_READER: [
            _rule(f"{ROS2_READER}-asks", "ingress", ["declare_subscriber", "declare_liveliness_subscriber",
                                                     "liveliness_query"], ros2),
            _rule(f"{ROS2_READER}-receives", "egress", ["put", "liveliness_token"], ros2),
        ],
    }


def instance_identity(entry: str) -> tuple[str, str]:
    """(certificate common name, instance-id pattern) of an ``--instances`` entry: ``CN`` (the instance id is the
    name itself) or ``CN:PATTERN`` (a pool: the ids matching a key-chunk pattern, ``$*`` for any run of
    characters, e.g. ``m2occ-serve:m2occ-serve-$*``). ``UsageError`` when the id cannot be a key chunk."""
    cn, sep, pattern = entry.partition(":")
    pattern = pattern if sep else cn
    if not _PATTERN.match(pattern) or pattern in (".", ".."):
        raise UsageError("--instances", f"{entry!r}: the instance id {pattern!r} is not a key chunk (letters, digits, "
                         "'_', '-', '.'; '$*' in a pool's pattern): give CN:PATTERN")
    return cn, pattern


def access_control(prefix: str, subjects: dict[str, list[str]]) -> dict:
    """The router's ``access_control`` block: deny by default, one identity per ``instance`` entry (its own keys:
    ``instance_identity``), each other role's rules for the certificate common names ``subjects[role]`` (a role
    without names is left out). ``UsageError`` on an unknown role or a bad name."""
    unknown = sorted(set(subjects) - set(ROLES))
    if unknown:
        raise UsageError("role", f"unknown roles {unknown}; the roles are {list(ROLES)}")
    identities = [instance_identity(e) for e in subjects.get(INSTANCE, [])]
    taken: dict[str, str] = {}
    for role, names in subjects.items():
        for cn in ([c for c, _ in identities] if role == INSTANCE else names):
            if not cn or cn != cn.strip() or any(c in cn for c in "\"\\\n"):
                raise UsageError(f"--{role}s", f"{cn!r} is not a certificate common name")
            if cn in taken:  # one certificate, two roles or two identities: both would apply
                raise UsageError(f"--{role}s", f"{cn!r} is also given {taken[cn]}: one role per certificate")
            taken[cn] = f"the role {role}"
    shared = role_rules(prefix)
    rules, subject_list, policies = [], [], []
    for n, (cn, pattern) in enumerate(identities):
        sid = f"{INSTANCE}-{n}"
        own = instance_rules(prefix, sid, pattern)
        rules += own
        subject_list.append({"id": sid, "cert_common_names": [cn]})
        policies.append({"id": sid, "rules": [r["id"] for r in own], "subjects": [sid]})
    for role in (MONITOR, ROS2_READER):
        if subjects.get(role):
            rules += shared[role]
            subject_list.append({"id": role, "cert_common_names": list(subjects[role])})
            policies.append({"id": role, "rules": [r["id"] for r in shared[role]], "subjects": [role]})
    return {"enabled": True, "default_permission": "deny", "rules": rules, "subjects": subject_list,
            "policies": policies}


def command_line(prefix: str, subjects: dict[str, list[str]]) -> list[str]:
    """The ``m2occ zenoh-acl`` arguments that write the block for ``subjects`` (what the block records)."""
    args = [] if prefix == "m2occ" else ["--prefix", prefix]
    for role in ROLES:
        if subjects.get(role):
            args += [f"--{role}s", *subjects[role]]
    return args


def render(prefix: str, subjects: dict[str, list[str]], indent: str = "  ") -> str:
    """The block as it stands in the router's JSON5 config: the marker lines around ``access_control: {...},``."""
    acl = access_control(prefix, subjects)
    inner = indent * 2
    fields = [f"{inner}{json.dumps(k)}: {json.dumps(acl[k])}," for k in ("enabled", "default_permission")]
    for k in ("rules", "subjects", "policies"):  # one entry per line: a reviewer reads a role's grant in one place
        fields += [f"{inner}{json.dumps(k)}: [", *(f"{inner}{indent}{json.dumps(item)}," for item in acl[k]),
                   f"{inner}],"]
    body = "{\n" + "\n".join(fields) + f"\n{indent}}}"
    cmd = shlex.join(["m2occ", "zenoh-acl", *command_line(prefix, subjects)])
    return (f"{indent}{BEGIN} (written by: {cmd}; edit the roles there, not here)\n"
            f"{indent}access_control: {body},\n{indent}{END}\n")


def recorded_command(text: str) -> list[str]:
    """The ``m2occ zenoh-acl`` arguments a config's block records (``UsageError`` when it has no block)."""
    for line in text.splitlines():
        if line.strip().startswith(BEGIN) and "(written by: " in line:
            cmd = line.split("(written by: ", 1)[1].split(";", 1)[0]
            return shlex.split(cmd)[2:]
    raise UsageError("--write", f"no '{BEGIN}' line")


def replace_block(text: str, block: str, where: str) -> str:
    """``text`` with the lines from its BEGIN marker to its END marker replaced by ``block``."""
    lines = text.splitlines(keepends=True)
    begins = [i for i, line in enumerate(lines) if line.strip().startswith(BEGIN)]
    ends = [i for i, line in enumerate(lines) if line.strip().startswith(END)]
    if len(begins) != 1 or len(ends) != 1 or ends[0] < begins[0]:
        raise UsageError("--write", f"{where}: needs exactly one '{BEGIN}' line and one '{END}' line after it "
                         "where the block goes")
    return "".join(lines[: begins[0]]) + block + "".join(lines[ends[0] + 1 :])


def write_into(path: Path, block: str) -> None:
    """Replace the block in the file ``path`` (atomically: a reader sees the old file or the new one)."""
    try:
        text = path.read_text()
    except OSError as exc:
        raise UsageError("--write", f"{path}: {exc.strerror or exc}") from exc
    atomic_write_text(path, replace_block(text, block, str(path)))
