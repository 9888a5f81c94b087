"""Check that requirements.lock pins every dependency the project's distributions state, within their ranges.

Reads the ``dependencies`` and every extra of the five pyproject.toml files. Each requirement on another
distribution (not one of the project's own ``m2occ*``) must have exactly one ``name==version`` line in the lock,
and that version must satisfy the range. Every lock line must be such a pin. Exit 0 and print a summary when
the lock holds; else print each problem and exit 1.

    .venv/bin/python scripts/check_lock.py [--lock requirements.lock]
"""

from __future__ import annotations

import argparse
import sys
import tomllib
from pathlib import Path

from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

REPO = Path(__file__).resolve().parent.parent
PYPROJECTS = ("pyproject.toml", "proto/pyproject.toml", "common/pyproject.toml", "clients/python/pyproject.toml",
              "clients/monitor/pyproject.toml")


def stated_requirements(repo: Path = REPO) -> list[tuple[str, Requirement]]:
    """(pyproject path, requirement) for every dependency and extra's dependency of the project's distributions."""
    out = []
    for rel in PYPROJECTS:
        project = tomllib.loads((repo / rel).read_text())["project"]
        reqs = list(project.get("dependencies", []))
        for extra in project.get("optional-dependencies", {}).values():
            reqs += extra
        out += [(rel, Requirement(r)) for r in reqs]
    return out


def read_lock(path: Path) -> tuple[dict[str, Version], list[str]]:
    """{canonical name: pinned version} and the problems of the lock's lines (not a pin, a name twice)."""
    pins: dict[str, Version] = {}
    problems = []
    for n, line in enumerate(path.read_text().splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        req = Requirement(line)
        spec = list(req.specifier)
        if len(spec) != 1 or spec[0].operator != "==" or "*" in spec[0].version:
            problems.append(f"{path.name}:{n}: {line!r} is not an exact pin")
            continue
        name = canonicalize_name(req.name)
        if name in pins:
            problems.append(f"{path.name}:{n}: {req.name} is pinned twice")
        pins[name] = Version(spec[0].version)
    return pins, problems


def problems(lock: Path, repo: Path = REPO) -> list[str]:
    pins, found = read_lock(lock)
    for rel, req in stated_requirements(repo):
        name = canonicalize_name(req.name)
        if name.startswith("m2occ"):
            continue  # the project's own distributions: installed from the tree, not the lock
        if name not in pins:
            found.append(f"{rel}: {req} is not in {lock.name}")
        elif not req.specifier.contains(pins[name], prereleases=True):
            found.append(f"{rel}: {req} is not met by {lock.name}'s {req.name}=={pins[name]}")
    return found


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--lock", type=Path, default=REPO / "requirements.lock", help="the lock file (default: the repository's)")
    args = ap.parse_args(argv)
    found = problems(args.lock)
    for p in found:
        print(p, file=sys.stderr)
    if not found:
        print(f"{args.lock.name}: {len(read_lock(args.lock)[0])} pins meet the ranges of {len(PYPROJECTS)} pyproject.toml files")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
