"""The engine keeps the inference thread at normal priority and lowers the I/O threads' (Linux niceness)."""

from __future__ import annotations

import os
import sys
import threading

import pytest

from m2occ.service.engine import Engine
from m2occ.service.settings import Settings


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="per-thread niceness is a Linux feature")
def test_io_threads_run_below_the_inference_thread() -> None:
    seen: dict[str, int] = {}

    def niceness(tid: int) -> int:
        return os.getpriority(os.PRIO_PROCESS, tid)

    def as_event_loop_thread() -> None:  # a thread of its own: the test process keeps its priority
        engine = Engine(Settings(io_nice=5, zenoh=False))
        try:
            before = niceness(threading.get_native_id())
            engine.lower_io_priority()
            seen["loop"] = niceness(threading.get_native_id()) - before
            seen["infer"] = engine.infer_pool.submit(lambda: niceness(threading.get_native_id())).result() - before
            seen["prep"] = engine.prep_pool.submit(lambda: niceness(threading.get_native_id())).result() - before
        finally:
            engine.shutdown()

    t = threading.Thread(target=as_event_loop_thread)
    t.start()
    t.join()
    assert seen == {"loop": 5, "infer": 0, "prep": 5}


def test_io_nice_zero_changes_nothing() -> None:
    engine = Engine(Settings(io_nice=0, zenoh=False))
    try:
        before = os.getpriority(os.PRIO_PROCESS, threading.get_native_id())
        engine.lower_io_priority()
        assert os.getpriority(os.PRIO_PROCESS, threading.get_native_id()) == before
    finally:
        engine.shutdown()
