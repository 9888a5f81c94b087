"""The refusal log is rate-limited: a burst of lines per window, then one summary with the counts."""

from __future__ import annotations

import logging

from m2occ.service.logs import ClientErrorLog


class _Clock:
    def __init__(self) -> None:
        self.t = 0.0

    def __call__(self) -> float:
        return self.t


def test_a_flood_of_refusals_logs_a_burst_then_a_summary(caplog):
    clock = _Clock()
    log = ClientErrorLog(logging.getLogger("test.refusals"), burst=3, window_s=60, clock=clock)
    with caplog.at_level(logging.INFO, logger="test.refusals"):
        for i in range(1000):
            log.refused("grpc:Predict" if i % 2 else "/v1/occupancy", "INVALID_ARGUMENT" if i % 2 else "422")
        assert [r.message for r in caplog.records] == ["request refused"] * 3  # the rest only counted
        clock.t = 61
        log.refused("grpc:Predict", "INVALID_ARGUMENT")  # a new window: the summary, then this one's line
    summary = [r for r in caplog.records if r.levelno == logging.WARNING]
    assert len(summary) == 1 and summary[0].suppressed == 997
    assert summary[0].counts == {"/v1/occupancy 422": 498, "grpc:Predict INVALID_ARGUMENT": 499}
    assert caplog.records[-1].message == "request refused"


def test_flush_logs_the_summary_of_a_quiet_window(caplog):
    clock = _Clock()
    log = ClientErrorLog(logging.getLogger("test.refusals2"), burst=1, window_s=60, clock=clock)
    with caplog.at_level(logging.INFO, logger="test.refusals2"):
        for _ in range(5):
            log.refused("grpc:ModelInfer", "INVALID_ARGUMENT")
        log.flush()
        log.flush()  # nothing more to say
    assert [r.levelno for r in caplog.records] == [logging.INFO, logging.WARNING]
    assert caplog.records[1].suppressed == 4
