"""The root ``m2occ`` command: finds its subcommands lazily, runs one, turns user errors into one line.

Each installed part registers its own subcommands as entry points of the group ``m2occ.commands``
(``name = "package.module:function"``; the function adds the ``name`` parser to the subparsers
and sets ``func``). ``m2occ NAME ...`` imports only that command's module, so ``pip install
m2occ-client`` alone gives a working ``m2occ predict`` without torch, and ``m2occ --help`` lists
whatever is installed. Command modules import their heavy implementation inside ``func``.

Before any command runs, the environment is checked against every registered settings class
(entry points ``m2occ.settings``, pydantic-settings classes reading ``M2OCC_*`` variables): a bad
``M2OCC_HTTP_PORT=abc`` is reported for any command, as one line naming the variable.

Errors: a ``m2occ.proto.errors.UsageError`` (the model's errors derive from it) or a settings validation
error prints ``m2occ <command>: <field>: <message>`` on stderr and exits 2; never a traceback.

Ending: the console script (``run``) ends the process as soon as a command that sets ``exit_promptly`` (serve,
monitor, score) has returned, with ``os._exit`` after flushing the logs and stdio. Those commands hold native
runtimes (OpenVINO compiled models and infer requests, ONNX Runtime sessions, the Zenoh session, torch's thread
pools) whose teardown in the interpreter's final garbage collection took 13 s idle and up to 100 s on a busy
machine after the server's ``stopped`` line (measured: the main thread in ``ov::InferRequest::~InferRequest``), so
Kubernetes killed pods at their grace period with exit 137. By the time such a command returns it has drained its
requests, flushed its events and closed its files: nothing is left for a finaliser to do but free memory the kernel
frees anyway. Releasing the runtimes one by one in a known order was the other way; it still pays the OpenVINO
plugin's teardown, and every runtime added later would have to join the list. ``main`` (what tests call in-process)
only returns.
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
from importlib.metadata import EntryPoint, entry_points
from typing import NoReturn

from m2occ.proto.errors import UsageError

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


def _run(argv: list[str] | None) -> tuple[int, bool]:
    """(exit status, whether the command asked to end the process at once) of one command line."""
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(_command_of(argv, _commands()))
    args = parser.parse_args(argv)
    prompt = bool(getattr(args, "exit_promptly", False))
    try:
        check_environment()
        return int(args.func(args) or 0), prompt
    except UsageError as exc:
        print(f"m2occ {args.command}: {exc.field}: {exc.message}", file=sys.stderr)
        return 2, prompt
    except KeyboardInterrupt:
        return 130, prompt


def main(argv: list[str] | None = None) -> int:
    """Run one command line and return its exit status (the process goes on: for callers in-process)."""
    return _run(argv)[0]


def run() -> NoReturn:
    """The console script: run the command line, then end the process (at once after an ``exit_promptly`` command)."""
    code, prompt = _run(None)
    if prompt:
        exit_now(code)
    sys.exit(code)


def exit_now(code: int) -> NoReturn:
    """End the process with ``code`` once logs and stdio are flushed, without the interpreter's finalisation."""
    logging.shutdown()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a closed or broken pipe: nothing more can be said on it
            pass
    os._exit(code)

def usage_error(exc: Exception, settings_cls: type, flags: dict[str, str] | None = None) -> UsageError:
    """``exc`` (pydantic ValidationError) of ``settings_cls`` -> UsageError("M2OCC_HTTP_PORT", "...").

    ``flags`` maps field names given on the command line to their flag (``--http-port``): a bad
    value given as a flag is named by the flag, else by the environment variable.
    """
    errors = getattr(exc, "errors", None)
    if not callable(errors):
        return UsageError("settings", str(exc))
    first = errors()[0]
    loc = first.get("loc") or ("settings",)
    name = str(loc[0])
    prefix = settings_cls.model_config.get("env_prefix", "")
    where = (flags or {}).get(name) or f"{prefix}{name}".upper()
    value = first.get("input")
    shown = f" (got {value!r})" if value is not None and not isinstance(value, dict) else ""
    return UsageError(where, f"{first.get('msg', 'invalid value')}{shown}")
