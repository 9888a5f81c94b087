"""The Zenoh router's access control for a fleet, written from the roles (``m2occ.keys.access_control``).

``m2occ zenoh-acl --instances CN... --monitors CN... [--ros2-readers CN...] [--prefix P] [--write FILE]`` prints
the router config's ``access_control`` block, or puts it into FILE between the marker lines
(``BEGIN``/``END`` below), so that the router's file is never edited by hand there: the block records the command that
wrote it, and a test checks that the shipped ``deploy/zenoh/router.json5`` holds exactly what that command writes.
"""

from __future__ import annotations

import json
import shlex
from pathlib import Path

from m2occ.errors import UsageError
from m2occ.keys import ROLES, access_control

from m2occ_monitor.files import atomic_write_text

BEGIN = "// m2occ zenoh-acl: begin"
END = "// m2occ zenoh-acl: end"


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
