"""The engine's admission arithmetic: Retry-After, readiness during a drain, the bounded queue."""

from __future__ import annotations

import pytest

from m2occ.service.engine import Engine
from m2occ.service.errors import NotReady
from m2occ.service.settings import Settings


@pytest.fixture()
def engine():
    e = Engine(Settings(queue_size=4, zenoh=False, io_nice=0))
    yield e
    e.shutdown()


def test_retry_after_is_the_time_for_half_the_queue_to_run(engine) -> None:
    engine._job_seconds = 0.3
    engine.inflight = 4
    assert engine.retry_after_s() == 1  # 0.6 s, rounded up to HTTP's whole seconds
    engine._job_seconds = 1.4
    assert engine.retry_after_s() == 3  # 2.8 s


def test_a_drain_refuses_new_work_but_lets_admitted_work_run(engine) -> None:
    with pytest.raises(NotReady, match="loading"):
        engine.check_loaded()
    engine.predictor = object()  # loaded (nothing here calls it)
    engine.ready = True
    engine.check_ready()
    engine.ready = False  # SIGTERM: draining
    with pytest.raises(NotReady, match="shutting down"):
        engine.check_ready()
    engine.check_loaded()  # what Engine.run checks: an admitted request still runs


def test_the_queue_admits_queue_size_tickets_then_none(engine) -> None:
    tickets = [engine.try_admit() for _ in range(4)]
    assert all(tickets) and engine.try_admit() is None
    tickets[0].release()
    tickets[0].release()  # idempotent: one slot back, not two
    assert engine.inflight == 3 and engine.try_admit() is not None and engine.try_admit() is None
