"""The README's predict example, as a new user runs it: the shipped model served, the shipped demo frame sent with
CAM_BACK missing, the view reconstructed. Nothing from beside the clone is read."""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.integration.server_helpers import Server

REPO = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.timeout(300)


def _readme_predict() -> list[str]:
    """The README's ``m2occ predict`` command line, without the ``.venv/bin/`` of its launcher."""
    text = (REPO / "README.md").read_text()
    line = next(x for x in text.splitlines() if x.startswith(".venv/bin/m2occ predict "))
    return shlex.split(line)[1:]


def test_the_readme_predict_example_answers_with_cam_back_reconstructed(tmp_path):
    args = _readme_predict()
    assert "demo/nuscenes-scene-0061" in args and "CAM_BACK" in args
    (tmp_path / "demo").symlink_to(REPO / "demo")  # the command's relative paths, its outputs in tmp_path
    with Server(None) as s:  # the shipped default model (eager here: the helper pins the reference runtime)
        out = subprocess.run([sys.executable, "-m", "m2occ.cli", *args, "--server", s.url], cwd=tmp_path,
                             capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert re.search(r"^\s*CAM_BACK\s+reconstructed$", out.stdout, re.M), out.stdout
    grid = np.load(tmp_path / "grid.npy")
    assert grid.shape == (100, 100, 8) and (tmp_path / "grid.png").stat().st_size > 1000
