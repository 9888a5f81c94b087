"""Shared fixtures: the real nuScenes sample lives in ../shared/data and is read from there only."""

from __future__ import annotations

import gc
import importlib.abc
import sys
from pathlib import Path

import pytest
import torch

REPO = Path(__file__).resolve().parents[1]


class _FoldersAreNotPackages(importlib.abc.MetaPathFinder):
    """pytest puts the repository root on the path (for ``tests.*``), where the folders model/ and service/ would
    import as top-level packages of their own. Installed, they are ``m2occ.model`` and ``m2occ.service``; code
    that named the folders would pass here and fail for a user, so they cannot be imported in the tests."""

    FOLDERS = ("model", "service", "proto", "common", "clients")

    def find_spec(self, name, path=None, target=None):
        if name in self.FOLDERS:
            raise ModuleNotFoundError(f"{name!r} is a folder of the repository, not a package: import m2occ.*")
        return None


sys.meta_path.insert(0, _FoldersAreNotPackages())
SHARED_DATA = REPO.parent / "shared" / "data" / "nuscenes-sample"
SAMPLE_0061 = SHARED_DATA / "scene-0061_ca9a282c_mmdet3d-demo"
SAMPLE_0916 = SHARED_DATA / "scene-0916_b5989651_mini-val"

TORCH_THREADS = 2
torch.set_num_threads(TORCH_THREADS)


@pytest.fixture(autouse=True)
def _collect_garbage_after_each_test():
    """Free each test's native objects (runtimes, sessions, channels) in cycles at its own teardown, not at
    a random later point inside another test: a finaliser that fails then names the test that made it. And give
    torch back its thread count: a runtime built with a compute budget sets torch's (``compute_threads``), which
    would otherwise carry into the tests after it (the batched-against-unbatched gradient checks of
    test_network.py differed by 3e-4 after a 1-thread runtime)."""
    yield
    gc.collect()
    if torch.get_num_threads() != TORCH_THREADS:
        torch.set_num_threads(TORCH_THREADS)


@pytest.fixture(scope="session")
def nuscenes_sample() -> Path:
    if not SAMPLE_0061.is_dir():
        pytest.skip(f"the shared nuScenes sample is not at {SAMPLE_0061}")
    return SAMPLE_0061
