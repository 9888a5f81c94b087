"""The root ``m2occ`` command: finds its subcommands lazily, runs one, turns user errors into one line.

Each installed part registers its own subcommands as entry points of the group ``m2occ.commands``
(``name = "package.module:function"``; the function adds the ``name`` parser to the subparsers
and sets ``func``). ``m2occ NAME ...`` imports only that command's module, so ``pip install
m2occ-client`` alone gives a working ``m2occ predict`` without torch, and ``m2occ --help`` lists
whatever is installed. Command modules import their heavy implementation inside ``func``.

Before any command runs, the environment is checked against every registered settings class
(entry points ``m2occ.settings``, pydantic-settings classes reading ``M2OCC_*`` variables): a bad
``M2OCC_HTTP_PORT=abc`` is reported for any command, as one line naming the variable.

Errors: a ``m2occ.errors.UsageError`` (the model's errors derive from it) or a settings validation
error prints ``m2occ <command>: <field>: <message>`` on stderr and exits 2; never a traceback.
"""

from __future__ import annotations

import argparse
import sys
from importlib.metadata import EntryPoint, entry_points

from m2occ.errors import UsageError

COMMANDS = "m2occ.commands"
SETTINGS = "m2occ.settings"


def _commands() -> dict[str, EntryPoint]:
    return {ep.name: ep for ep in entry_points(group=COMMANDS)}


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The parser with every installed subcommand (or just ``only``, importing nothing else)."""
    p = argparse.ArgumentParser(
        prog="m2occ",
        description="M²-Occ Serve: resilient 3D semantic occupancy from incomplete surround-view cameras. "
        "Run 'm2occ COMMAND --help' for a command's options.",
    )
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    eps = _commands()
    for name in sorted(eps) if only is None else [only]:
        eps[name].load()(sub)
    return p


def check_environment() -> None:
    """Validate the ``M2OCC_*`` variables against every registered settings class (UsageError on the first bad one)."""
    from m2occ.settings_errors import usage_error

    for ep in entry_points(group=SETTINGS):
        cls = ep.load()
        try:
            cls()
        except Exception as exc:  # pydantic's ValidationError; named by usage_error
            raise usage_error(exc, cls) from None


def _command_of(argv: list[str], known: dict[str, EntryPoint]) -> str | None:
    for a in argv:
        if a.startswith("-"):
            return None  # a root option (e.g. --help) comes first: build the whole tree
        return a if a in known else None
    return None


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(_command_of(argv, _commands()))
    args = parser.parse_args(argv)
    try:
        check_environment()
        return int(args.func(args) or 0)
    except UsageError as exc:
        print(f"m2occ {args.command}: {exc.field}: {exc.message}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
