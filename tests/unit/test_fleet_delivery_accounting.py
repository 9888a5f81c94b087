"""The monitor's delivery accounting (FleetState): duplicates once, late frames recovered, gaps lost."""

from __future__ import annotations

from m2occ_monitor.aggregate import FleetState, Seen, Thresholds


def _frame(n: int, boot: str = "b1", seq: int | None = None, vehicle: str = "veh-1") -> dict:
    return {"vehicle": vehicle, "frame_id": f"{vehicle}-{n}", "missing": ["CAM_BACK"] if n % 2 else [],
            "boot": boot, "seq": n if seq is None else seq}


def test_seen_counts_distinct_numbers_and_gaps_in_bounded_memory():
    s = Seen()
    assert [s.add(n) for n in (5, 6, 6, 8, 7, 7)] == [True, True, False, True, True, False]
    assert (s.count, s.missing, s.above) == (4, 0, set())
    s.add(12)
    assert (s.count, s.missing) == (5, 3)
    s.add(3)  # earlier than all: history arriving after live frames
    assert (s.lo, s.count, s.missing) == (3, 6, 4)


def test_history_plus_live_counts_each_event_once_and_late_ones_as_recovered():
    st = FleetState(Thresholds(recovered_after_s=1.0))
    for n in range(10):
        st.on_frame(_frame(n), now=100.0 + n, published=100.0 + n)  # live
    for n in range(10):
        st.on_frame(_frame(n), now=200.0, published=100.0 + n)  # the same events again, from a cache
    for n in range(10, 15):
        st.on_frame(_frame(n), now=300.0, published=150.0)  # recovered after an outage
    snap = st.snapshot(now=300.0)
    v = snap["vehicles"]["veh-1"]
    assert v["frames_total"] == 15 and v["cameras"]["CAM_BACK"]["missing_total"] == 7
    assert snap["delivery"] == {"recovered": 5, "lost": 0, "duplicates": 10, "zenoh_missed": 0}


def test_a_restarted_service_shows_its_undelivered_frames_as_lost():
    st = FleetState()
    for n in range(5):
        st.on_frame(_frame(n, boot="old"))
    for n in range(9, 12):  # frames 5-8 died in the old boot's cache; the new boot numbers from 0
        st.on_frame(_frame(n, boot="new", seq=n - 9))
    snap = st.snapshot()
    assert snap["vehicles"]["veh-1"]["frames_lost"] == 4 and snap["delivery"]["lost"] == 4
    assert "m2occ_monitor_frames_lost{vehicle=\"veh-1\"} 4" in st.metrics_text()


def test_a_client_sending_one_frame_id_twice_makes_two_frames():
    st = FleetState()
    st.on_frame({"vehicle": "v", "frame_id": "frame-1", "missing": [], "boot": "b", "seq": 0})
    st.on_frame({"vehicle": "v", "frame_id": "frame-1", "missing": [], "boot": "b", "seq": 1})
    assert st.snapshot()["vehicles"]["v"]["frames_total"] == 2


def test_a_gap_that_stays_open_is_settled_as_lost_and_memory_stays_bounded():
    s = Seen(max_pending=100)
    s.add(0)
    for n in range(2, 1002):  # 1 never arrives
        assert s.add(n)
    assert len(s.above) <= 100 and s.missing == 1 and s.count == 1001
    assert not s.add(500)  # still a duplicate after the gap was settled
