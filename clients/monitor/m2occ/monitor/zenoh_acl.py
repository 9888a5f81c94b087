"""The Zenoh router's access control for a fleet, written from the roles (``access_control``).

``m2occ zenoh-acl --instances CN... --monitors CN... [--ros2-readers CN...] [--prefix P] [--write FILE]`` prints
the router config's ``access_control`` block, or puts it into FILE between the marker lines
(``BEGIN``/``END`` below), so that the router's file is never edited by hand there: the block records the command that
wrote it, and a test checks that the shipped ``deploy/zenoh/router.json5`` holds exactly what that command writes.
"""

from __future__ import annotations

import json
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
#   instance  (m2occ serve)    sends: put (frame batches, views events, health), reply (its caches, health),
#                              declare_queryable (its caches, health), liveliness_token (alive, its publishers')
#                              receives: query and declare_subscriber on its own keys (a monitor asking, following)
#   monitor   (m2occ monitor)  sends: declare_subscriber, query (history, recovery, health), liveliness
#                              subscriber / query / token (its subscribers' detection)
#                              receives: put, reply, liveliness_token, declare_queryable on the fleet's keys
#
# No role may subscribe to what an instance sends and also send it: an instance cannot read another's frames, a
# monitor cannot forge a batch or a health sample, a certificate with no role reaches nothing under the prefix.
# The ROS 2 diagnostics (``--ros2-diagnostics``: rmw_zenoh's keys ``<domain>/diagnostics/**`` and liveliness
# ``@ros2_lv/<domain>/**``) follow the same split: both roles publish there (instances their own status, monitors the
# fleet's), and ``ros2-reader`` certificates (ROS 2 tools on the router) may only read them.

INSTANCE, MONITOR, ROS2_READER = "instance", "monitor", "ros2-reader"
ROLES = (INSTANCE, MONITOR, ROS2_READER)
ADVANCED = "@adv/**"  # zenoh-ext's advanced publishers and subscribers: caches, heartbeats, detection tokens
ROS2_DATA = "*/diagnostics/**"  # rmw_zenoh's /diagnostics data keys, any domain (``m2occ.fleet.ros2.data_key``)
ROS2_TOKENS = "@ros2_lv/*/**"  # rmw_zenoh's graph tokens, any domain (``m2occ.fleet.ros2`` liveliness keys)


def fleet_key_exprs(prefix: str) -> dict[str, tuple[str, ...]]:
    """Every key expression the fleet's traffic is on, by what it carries: ``published`` (what instances put and
    answer for, with their advanced publishers' own keys), ``tokens`` (instances' liveliness)."""
    streams = (frames_key(prefix, ANY, ANY), health_key(prefix, ANY))
    published = (*streams, views_key(prefix, ANY), *(f"{k}/{ADVANCED}" for k in streams))
    return {"published": published, "tokens": (alive_key(prefix, ANY),)}


def role_rules(prefix: str) -> dict[str, list[dict]]:
    """{role: its allow rules} in the router's ``access_control`` rule form (``id`` prefixed with the role)."""
    keys = fleet_key_exprs(prefix)
    fleet = [*keys["published"], *keys["tokens"]]
    ros2 = [ROS2_DATA, ROS2_TOKENS]

    def rule(role: str, name: str, flow: str, messages: list[str], key_exprs: list[str]) -> dict:
        return {"id": f"{role}-{name}", "permission": "allow", "flows": [flow], "messages": messages,
                "key_exprs": key_exprs}

    return {
        INSTANCE: [
            rule(INSTANCE, "sends", "ingress", ["put", "reply", "declare_queryable", "liveliness_token"], fleet),
            rule(INSTANCE, "is-asked", "egress", ["query", "declare_subscriber", "liveliness_token"],
                 list(keys["published"])),
            rule(INSTANCE, "ros2-sends", "ingress", ["put", "liveliness_token"], ros2),
        ],
        MONITOR: [
            rule(MONITOR, "asks", "ingress", ["declare_subscriber", "query", "declare_liveliness_subscriber",
                                              "liveliness_query", "liveliness_token"], fleet),
            rule(MONITOR, "receives", "egress", ["put", "reply", "liveliness_token", "declare_queryable"], fleet),
            rule(MONITOR, "ros2-sends", "ingress", ["put", "liveliness_token"], ros2),
        ],
        ROS2_READER: [
            rule(ROS2_READER, "asks", "ingress", ["declare_subscriber", "declare_liveliness_subscriber",
                                                  "liveliness_query"], ros2),
            rule(ROS2_READER, "receives", "egress", ["put", "liveliness_token"], ros2),
        ],
    }


def access_control(prefix: str, subjects: dict[str, list[str]]) -> dict:
    """The router's ``access_control`` block: deny by default, each role's rules for the certificate common names
    ``subjects[role]`` (a role without names is left out). ``UsageError`` on an unknown role or a bad name."""
    unknown = sorted(set(subjects) - set(ROLES))
    if unknown:
        raise UsageError("role", f"unknown roles {unknown}; the roles are {list(ROLES)}")
    taken: dict[str, str] = {}
    for role, names in subjects.items():
        for cn in names:
            if not cn or cn != cn.strip() or any(c in cn for c in "\"\\\n"):
                raise UsageError(f"--{role}s", f"{cn!r} is not a certificate common name")
            if taken.setdefault(cn, role) != role:  # one certificate, two roles: both would apply
                raise UsageError(f"--{role}s", f"{cn!r} is also given the role {taken[cn]}: one role per certificate")
    rules = role_rules(prefix)
    used = [r for r in ROLES if subjects.get(r)]
    return {
        "enabled": True,
        "default_permission": "deny",
        "rules": [r for role in used for r in rules[role]],
        "subjects": [{"id": role, "cert_common_names": list(subjects[role])} for role in used],
        "policies": [{"id": role, "rules": [r["id"] for r in rules[role]], "subjects": [role]} for role in used],
    }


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
