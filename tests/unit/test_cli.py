import subprocess
import sys

import pytest
from m2occ.cli import build_parser


def _subcommands() -> list[str]:
    parser = build_parser()
    action = next(a for a in parser._actions if a.dest == "command")
    return sorted(action.choices)


def test_top_level_help_lists_subcommands():
    out = subprocess.run([sys.executable, "-m", "m2occ.cli", "--help"], capture_output=True, text=True, check=True)
    for name in _subcommands():
        assert name in out.stdout


@pytest.mark.parametrize("name", _subcommands())
def test_every_subcommand_has_help(name):
    out = subprocess.run([sys.executable, "-m", "m2occ.cli", name, "--help"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "usage: m2occ " + name in out.stdout
    assert len(out.stdout.splitlines()) > 3


def test_info_prints_parameter_count(capsys):
    from model.cli import main

    assert main(["info", "--config", "tiny"]) == 0
    assert "M parameters" in capsys.readouterr().out
