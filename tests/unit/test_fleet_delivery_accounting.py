"""The monitor's delivery accounting (FleetState): from the publisher's own numbering only — duplicates once,
late frames recovered, gaps lost exactly, whatever the clients' frame ids look like."""

from __future__ import annotations

import uuid

import pytest

from m2occ.monitor.aggregate import FleetState, Seen, Thresholds
from m2occ.proto.keys import partition_of, shard_partitions


def _batch(seq: int, frame_ids: list[str], boot: str = "b1", instance: str = "svc-a", partition: int = 3,
           vehicle: str = "veh-1") -> dict:
    return {"instance": instance, "boot": boot, "partition": partition, "partitions": 16, "seq": seq,
            "frames": [{"vehicle": vehicle, "frame_id": f, "missing": ["CAM_BACK"] if i % 2 else []}
                       for i, f in enumerate(frame_ids)]}


def _ids(style: str, n: int) -> list[str]:
    if style == "timestamp":  # a fleet's ids ending in microseconds, 500 ms apart: not a sequence
        return [f"veh-1-{1765780000123456 + k * 500_000}" for k in range(n)]
    if style == "hex":  # nuScenes-style sample tokens
        return [uuid.uuid5(uuid.NAMESPACE_OID, str(k)).hex for k in range(n)]
    if style == "uuid":
        return [str(uuid.uuid4()) for _ in range(n)]
    return ["frame"] * n  # the same id every time


@pytest.mark.parametrize("style", ["timestamp", "hex", "uuid", "repeated"])
def test_nothing_lost_reads_zero_whatever_the_frame_ids(style):
    st = FleetState()
    ids = _ids(style, 20)
    for k in range(0, 20, 5):
        st.on_batch(_batch(k, ids[k:k + 5]))
    snap = st.snapshot()
    assert snap["vehicles"]["veh-1"]["frames_total"] == 20
    assert snap["delivery"]["lost"] == 0 and snap["delivery"]["duplicates"] == 0
    assert 'm2occ_monitor_frames_lost{source="svc-a"} 0.0' in st.metrics_text()


@pytest.mark.parametrize("style", ["timestamp", "hex", "uuid", "repeated"])
def test_dropped_batches_are_counted_exactly_whatever_the_frame_ids(style):
    st = FleetState()
    ids = _ids(style, 30)
    for k in (0, 5, 15, 25):  # batches 10-14 and 20-24 never arrive
        st.on_batch(_batch(k, ids[k:k + 5]))
    snap = st.snapshot()
    assert snap["vehicles"]["veh-1"]["frames_total"] == 20
    assert snap["delivery"]["lost"] == 10 and snap["delivery"]["lost_by_source"] == {"svc-a": 10}
    assert 'm2occ_monitor_frames_lost{source="svc-a"} 10.0' in st.metrics_text()
    st.on_batch(_batch(10, ids[10:15]))  # one gap recovered later: no longer lost
    assert st.snapshot()["delivery"]["lost"] == 5


def test_history_plus_live_counts_each_frame_once_and_late_ones_as_recovered():
    st = FleetState(Thresholds(recovered_after_s=1.0))
    for k in range(10):
        st.on_batch(_batch(k, [f"f{k}"]), now=100.0 + k, published=100.0 + k)  # live
    for k in range(10):
        st.on_batch(_batch(k, [f"f{k}"]), now=200.0, published=100.0 + k)  # the same again, from a cache
    st.on_batch(_batch(10, [f"f{k}" for k in range(10, 15)]), now=300.0, published=150.0)  # after an outage
    snap = st.snapshot(now=300.0)
    v = snap["vehicles"]["veh-1"]
    assert v["frames_total"] == 15
    assert {k: snap["delivery"][k] for k in ("recovered", "lost", "duplicates", "zenoh_missed")} == \
        {"recovered": 5, "lost": 0, "duplicates": 10, "zenoh_missed": 0}


def test_history_arriving_after_live_frames_is_not_lost_nor_doubled():
    st = FleetState()
    st.on_batch(_batch(20, [f"f{k}" for k in range(20, 25)]))  # live first
    st.on_batch(_batch(10, [f"f{k}" for k in range(10, 20)]))  # then the cache's past
    st.on_batch(_batch(10, [f"f{k}" for k in range(10, 25)]))  # and the monitor's own past query: all duplicates
    d = st.snapshot()["delivery"]
    assert st.snapshot()["vehicles"]["veh-1"]["frames_total"] == 15 and d["lost"] == 0 and d["duplicates"] == 15


def test_a_restarted_service_is_a_new_boot_numbered_from_zero():
    st = FleetState()
    st.on_batch(_batch(0, ["a", "b", "c"], boot="old"))
    st.on_batch(_batch(0, ["a", "b"], boot="new"))  # the same numbers again, from another boot: new frames
    st.on_batch(_batch(3, ["d"], boot="new"))  # frame 2 of the new boot never arrived
    snap = st.snapshot()
    assert snap["vehicles"]["veh-1"]["frames_total"] == 6 and snap["delivery"]["lost"] == 1


def test_sources_are_instance_boot_and_partition_and_lost_is_per_instance():
    st = FleetState()
    st.on_batch(_batch(0, ["x"], instance="svc-a", partition=1))
    st.on_batch(_batch(0, ["x"], instance="svc-a", partition=2))  # another partition: its own numbering
    st.on_batch(_batch(0, ["x"], instance="svc-b", partition=1))
    st.on_batch(_batch(3, ["x"], instance="svc-b", partition=1))
    snap = st.snapshot()
    assert snap["vehicles"]["veh-1"]["frames_total"] == 4
    assert snap["delivery"]["lost_by_source"] == {"svc-a": 0, "svc-b": 2}


def test_a_client_sending_one_frame_id_twice_makes_two_frames():
    st = FleetState()
    st.on_frame({"vehicle": "v", "frame_id": "frame-1", "missing": [], "instance": "i", "boot": "b", "seq": 0})
    st.on_frame({"vehicle": "v", "frame_id": "frame-1", "missing": [], "instance": "i", "boot": "b", "seq": 1})
    assert st.snapshot()["vehicles"]["v"]["frames_total"] == 2


def test_samples_of_the_wrong_shape_are_rejected_whole_and_change_nothing():
    st = FleetState()
    good = {"instance": "i", "boot": "b", "partition": 0, "seq": 0, "frames": [{"vehicle": "v", "missing": []}]}
    st.on_batch(good)
    before = st.snapshot(now=1.0)
    bad = [
        "not a batch", {"frames": "nope"}, {**good, "frames": []},
        {**good, "seq": -1}, {**good, "seq": "0"}, {**good, "seq": True}, {**good, "partition": 1.5},
        {**good, "instance": 7}, {**good, "boot": None, "seq": 1},
        {**good, "seq": 1, "frames": [1, {"vehicle": "v", "missing": []}]},  # one bad record: the whole batch
        {**good, "seq": 1, "frames": [{"vehicle": "w", "missing": [["x"]]}]},
        {**good, "seq": 1, "frames": [{"vehicle": 5, "missing": []}]},
        {**good, "seq": 1, "frames": [{"vehicle": "w"}] * 5000},
    ]
    for b in bad:
        st.on_batch(b)
    after = st.snapshot(now=1.0)
    assert st.rejected == len(bad)
    assert after["vehicles"] == before["vehicles"] and after["delivery"]["lost"] == 0
    assert "m2occ_monitor_rejected_total 13.0" in st.metrics_text()


def test_made_up_vehicle_ids_cannot_grow_the_monitor_past_its_bound():
    st = FleetState(max_vehicles=10)
    for i in range(50):  # one publisher, a new vehicle id in every batch
        st.on_batch({"instance": "i", "boot": "b", "partition": 0, "seq": i,
                     "frames": [{"vehicle": f"fake-{i}", "missing": []}]})
    assert len(st.vehicles) == 10 and st.rejected == 40
    st.on_batch({"instance": "i", "boot": "b", "partition": 0, "seq": 50, "frames": [{"vehicle": "fake-3",
                                                                                       "missing": []}]})
    assert st.snapshot()["vehicles"]["fake-3"]["frames_total"] == 2  # the known ones are still counted


def test_a_gap_that_stays_open_is_settled_as_lost_and_memory_stays_bounded():
    s = Seen(max_pending=100)
    s.add(0)
    for n in range(2, 1002):  # 1 never arrives
        assert s.add(n)
    assert len(s.above) <= 100 and s.missing == 1 and s.count == 1001
    assert not s.add(500)  # still a duplicate after the gap was settled


def test_sources_beyond_the_bound_are_settled_keeping_their_lost_count():
    st = FleetState(max_sources=2)
    st.on_batch(_batch(0, ["a"], boot="b1"))
    st.on_batch(_batch(2, ["c"], boot="b1"))  # 1 lost in b1
    st.on_batch(_batch(0, ["a"], boot="b2"))
    st.on_batch(_batch(0, ["a"], boot="b3"))  # b1 is settled: its lost frame stays counted
    assert len(st.sources) == 2 and st.snapshot()["delivery"]["lost"] == 1


def test_window_counts_are_incremental_and_match_a_rescan():
    st = FleetState(Thresholds(window=7, rate_window_s=5.0))
    frames = [["CAM_BACK"] if k % 3 == 0 else (["CAM_FRONT", "CAM_BACK"] if k % 5 == 0 else []) for k in range(40)]
    for k, missing in enumerate(frames):
        st.on_frame({"vehicle": "v", "missing": missing}, now=1000.0 + k * 0.5)
    now = 1000.0 + 39 * 0.5
    cams = st.snapshot(now=now)["vehicles"]["v"]["cameras"]
    last7 = frames[-7:]
    timed = [m for k, m in enumerate(frames) if int(1000.0 + k * 0.5) + 1 > now - 5.0]
    for cam in ("CAM_BACK", "CAM_FRONT"):
        assert cams[cam]["missing_in_window"] == sum(cam in m for m in last7)
        assert cams[cam]["share_rate_window"] == pytest.approx(sum(cam in m for m in timed) / len(timed))
        assert cams[cam]["missing_total"] == sum(cam in m for m in frames)


def test_a_limited_snapshot_shows_the_worst_vehicles_and_counts_every_level():
    st = FleetState(Thresholds(window=5, min_frames=5))
    for k in range(5):
        st.on_frame({"vehicle": "ok-1", "missing": []}, now=100.0 + k)
        st.on_frame({"vehicle": "ok-2", "missing": []}, now=100.0 + k)
        st.on_frame({"vehicle": "bad", "missing": ["CAM_BACK"]}, now=100.0 + k)
    snap = st.snapshot(now=105.0, limit=1)
    assert list(snap["vehicles"]) == ["bad"] and snap["vehicles"]["bad"]["level"] == "ERROR"
    assert snap["summary"] == {"vehicles": 3, "levels": {"OK": 2, "WARN": 0, "ERROR": 1, "STALE": 0}, "shown": 1,
                               "frames": 15}


def test_partitions_are_stable_and_shards_split_them_exactly():
    assert partition_of("veh-1", 16) == partition_of("veh-1", 16) == __import__("zlib").crc32(b"veh-1") % 16
    shards = [shard_partitions(i, 3, 16) for i in range(3)]
    assert sorted(p for s in shards for p in s) == list(range(16))
    with pytest.raises(ValueError):
        shard_partitions(2, 2, 16)
    with pytest.raises(ValueError):
        shard_partitions(0, 17, 16)
