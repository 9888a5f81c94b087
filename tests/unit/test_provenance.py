"""Records name their inputs without a machine's paths (m2occ.model.data.provenance): what ships, and what is written."""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

from m2occ.model.data.provenance import REPO, recorded_path

# An absolute path into somebody's machine: a home folder, root's, a work tree, a temporary folder.
MACHINE_PATH = re.compile(r"(^|[^A-Za-z0-9_.~])/(root|home/[A-Za-z0-9_.-]+|work|tmp|Users|mnt|srv)/[A-Za-z0-9_.-]")
# The container image's own file system (its user's home, its build cache) is the image's, not a machine's.
IMAGE_FILES = {"deploy/Dockerfile", "results/operations/image_check.md"}


def test_no_committed_file_under_model_results_or_deploy_names_a_machines_path():
    files = subprocess.run(["git", "ls-files", "model", "results", "deploy"], cwd=REPO, capture_output=True, text=True,
                           check=True).stdout.split()
    offenders = []
    for name in files:
        if name in IMAGE_FILES:
            continue
        try:
            text = (REPO / name).read_text()
        except (UnicodeDecodeError, FileNotFoundError, IsADirectoryError):
            continue  # weights, graphs, pictures; a link to a folder
        for i, line in enumerate(text.splitlines(), 1):
            if MACHINE_PATH.search(line):
                offenders.append(f"{name}:{i}: {line.strip()[:120]}")
    assert not offenders, "\n".join(offenders[:10])


def test_no_committed_result_or_weight_is_stored_twice():
    """Each result and weight file once; a stable path that readers rely on is a link (git mode 120000), not a copy."""
    listing = subprocess.run(["git", "ls-files", "-s", "model", "results", "deploy"], cwd=REPO, capture_output=True,
                             text=True, check=True).stdout.splitlines()
    by_blob: dict[str, list[str]] = {}
    for line in listing:
        mode, blob, _, name = line.split(maxsplit=3)
        if mode != "120000" and (REPO / name).stat().st_size > 0 and not name.endswith("__init__.py"):
            by_blob.setdefault(blob, []).append(name)
    copies = [names for names in by_blob.values() if len(names) > 1]
    assert not copies, copies[:5]


def test_image_files_name_only_the_images_own_paths():
    for name in IMAGE_FILES:
        for m in MACHINE_PATH.finditer((REPO / name).read_text()):
            assert m.group(2) in ("root", "home/m2occ"), m.group(0)


def test_recorded_paths_are_relative_inside_the_repo_and_the_working_folder_and_short_elsewhere(tmp_path):
    assert recorded_path(REPO / "model" / "checkpoints" / "m2occ-small.safetensors") == \
        "model/checkpoints/m2occ-small.safetensors"
    here = os.getcwd()
    try:
        os.chdir(tmp_path)
        (tmp_path / "runs" / "a").mkdir(parents=True)
        assert recorded_path(tmp_path / "runs" / "a" / "model.safetensors") == "runs/a/model.safetensors"
        assert recorded_path("synth2") == "synth2"
    finally:
        os.chdir(here)
    outside = Path("/nonexistent-root/deep/run/model.safetensors")
    assert recorded_path(outside) == "run/model.safetensors"
    assert not MACHINE_PATH.search(recorded_path(tmp_path / "x.json"))
