"""Fixtures shared by the integration tests: checkpoints, a Zenoh peer session on a free loopback port.

Servers themselves are ``server_helpers.Server`` (a real ``m2occ serve`` subprocess); waiting is always on a
condition (``server_helpers.wait_for``), never a fixed sleep.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from tests.integration.server_helpers import free_port, make_checkpoint


@pytest.fixture(scope="session")
def ckpt_dir(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("ckpt")


@pytest.fixture(scope="session")
def tiny_ckpt(ckpt_dir: Path) -> Path:
    """A tiny-config checkpoint with seeded random weights (fast enough for every request test)."""
    return make_checkpoint(ckpt_dir, "tiny")


@pytest.fixture(scope="session")
def small_ckpt(ckpt_dir: Path) -> Path:
    """A small-config checkpoint with random weights: a few hundred ms a frame, for queueing and drain tests."""
    return make_checkpoint(ckpt_dir, "small")


@pytest.fixture(scope="module")
def sample_req():
    """The real nuScenes sample as a request with CAM_BACK missing (vehicle veh-1, frame f-1)."""
    from m2occ.client import request_from_folder
    from tests.conftest import SAMPLE_0061

    if not SAMPLE_0061.is_dir():
        pytest.skip("shared nuScenes sample missing")
    return request_from_folder(SAMPLE_0061, drop=["CAM_BACK"], vehicle_id="veh-1", frame_id="f-1")


@pytest.fixture
def zenoh_peer() -> Iterator[Callable[[int | None], tuple[object, int]]]:
    """``zenoh_peer(port=None) -> (session, port)``: a peer session connecting to tcp/127.0.0.1:port
    (a fresh free port when None; start the server listening there), closed after the test."""
    import zenoh

    from m2occ.fleet.zenoh import zenoh_config

    sessions = []

    def make(port: int | None = None):
        port = port or free_port()
        s = zenoh.open(zenoh_config("peer", [f"tcp/127.0.0.1:{port}"], []))
        sessions.append(s)
        return s, port

    yield make
    for s in sessions:
        s.close()
