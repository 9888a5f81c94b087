"""Hostile samples: whatever a publisher with a role sends, the monitor rejects it with a reason, changes nothing
else, goes on counting, and every /metrics scrape parses."""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from prometheus_client.parser import text_string_to_metric_families

from m2occ.monitor import samples
from m2occ.monitor.aggregate import FleetState
from tests.monitor_corpus import GOOD, HOSTILE, _next


def _state_with_one_good_batch() -> FleetState:
    st_ = FleetState()
    assert st_.on_batch(json.loads(json.dumps(GOOD)), now=1.0) is None
    return st_


def _ingest(st_: FleetState, payload: bytes, key=(0, GOOD["instance"])):
    """What the monitor's worker does with one sample's bytes (``ZenohFeed._ingest`` without Zenoh)."""
    value = samples.parse(payload)
    return value if isinstance(value, samples.Rejection) and st_.on_rejected(value.reason) is None else \
        st_.on_batch(value, now=1.0, key=key)


def _counted(st_: FleetState) -> dict:
    snap = st_.snapshot(now=1.0)
    return {"vehicles": snap["vehicles"], "lost": snap["delivery"]["lost"], "duplicates": snap["delivery"]["duplicates"]}


@pytest.mark.parametrize("name", HOSTILE)
def test_a_hostile_sample_is_rejected_with_a_reason_and_changes_nothing_else(name):
    st_ = _state_with_one_good_batch()
    before = _counted(st_)
    got = _ingest(st_, HOSTILE[name])
    assert isinstance(got, samples.Rejection) and got.reason in samples.REASONS, got
    assert st_.rejected == 1 and st_.rejections[got.reason] == 1
    assert _counted(st_) == before
    assert st_.on_batch(_next(1), now=1.0) is None  # and the legitimate instance goes on being counted
    assert st_.snapshot(now=1.0)["vehicles"]["veh-legit-1"]["frames_total"] == 2


def test_the_reasons_say_what_failed():
    st_ = _state_with_one_good_batch()
    assert _ingest(st_, HOSTILE["depth"]).reason == "depth"
    assert _ingest(st_, HOSTILE["size"]).reason == "size"
    assert _ingest(st_, HOSTILE["huge seq"]).reason == "range"  # 10^18: past 2^53
    assert _ingest(st_, json.dumps(_next(10**15)).encode()).reason == "jump"  # within 2^53, but far past its source
    assert _ingest(st_, HOSTILE["huge partition"]).reason == "range"
    assert _ingest(st_, HOSTILE["quote in vehicle"]).reason == "name"
    assert _ingest(st_, json.dumps(_next(1)).encode(), key=(0, "m2occ-serve-b")).reason == "key"  # on another's key
    assert _ingest(st_, json.dumps(_next(1)).encode(), key=(3, GOOD["instance"])).reason == "key"  # another partition


def test_unknown_fields_are_dropped_not_kept():
    st_ = FleetState()
    fat = _next(0, extra="x" * 100_000, frames=[{"vehicle": "v", "missing": ["CAM_BACK"], "blob": "y" * 100_000}])
    assert st_.on_batch(fat, now=1.0) is None
    page = json.dumps(st_.snapshot(now=1.0))
    assert len(page) < 5_000 and "blob" not in page and "extra" not in page
    assert st_.snapshot(now=1.0)["recent"][0]["missing"] == ["CAM_BACK"]


def test_a_seq_going_backwards_is_the_past_never_a_phantom_loss():
    st_ = FleetState()
    st_.on_batch(_next(100), now=1.0)
    st_.on_batch(_next(50), now=1.0)  # earlier than the first number received: history, counted once
    st_.on_batch(_next(50), now=1.0)  # again: a duplicate
    d = st_.snapshot(now=1.0)["delivery"]
    assert d["lost"] == 0 and d["duplicates"] == 1
    st_.on_batch(_next(103), now=1.0)  # a real gap above the first number: 101 and 102
    assert st_.snapshot(now=1.0)["delivery"]["lost"] == 2


def test_a_jump_within_the_bound_is_a_loss_and_beyond_it_a_rejection():
    st_ = FleetState()
    st_.on_batch(_next(0), now=1.0)
    assert st_.on_batch(_next(samples.MAX_SEQ_JUMP + 1), now=1.0).reason == "jump"
    assert st_.snapshot(now=1.0)["delivery"]["lost"] == 0
    assert st_.on_batch(_next(1000), now=1.0) is None  # an outage's gap: 999 lost, counted
    assert st_.snapshot(now=1.0)["delivery"]["lost"] == 999


def test_health_samples_are_bounded():
    assert samples.health({"level": "OK", "requests": 3, "model": "m2occ-small", "latency_p50_ms": None}) is not None
    assert isinstance(samples.health({f"k{i}": 1 for i in range(100)}), samples.Rejection)
    assert isinstance(samples.health({"level": "FINE"}), samples.Rejection)
    assert isinstance(samples.health({"nested": {"a": {"b": 1}}}), samples.Rejection)
    assert isinstance(samples.health({'bad"name': 1}), samples.Rejection)


def _parses(text: str) -> dict:
    return {(s.name, tuple(sorted(s.labels.items()))): s.value
            for fam in text_string_to_metric_families(text) for s in fam.samples}


def test_metrics_parse_and_cannot_be_forged_whatever_was_sent():
    st_ = _state_with_one_good_batch()
    for payload in HOSTILE.values():
        _ingest(st_, payload)
    series = _parses(st_.metrics_text())
    assert series[("m2occ_monitor_missing_total", (("camera", "CAM_FRONT"), ("vehicle", "veh-legit-1")))] == 1
    assert series[("m2occ_monitor_rejected_total", ())] == len(HOSTILE)
    assert sum(v for (n, _), v in series.items() if n == "m2occ_monitor_rejections_total") == len(HOSTILE)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.recursive(st.none() | st.booleans() | st.integers() | st.floats() | st.text(),
                    lambda kids: st.lists(kids, max_size=5) | st.dictionaries(st.text(max_size=8), kids, max_size=5),
                    max_leaves=30),
       st.sampled_from(["frames", "seq", "partition", "instance", "boot", "vehicle", "missing"]))
def test_fuzzed_samples_never_raise_and_every_scrape_parses(value, field):
    st_ = _state_with_one_good_batch()
    batch = _next(1)
    if field in ("vehicle", "missing"):
        batch["frames"] = [{**batch["frames"][0], field: value}]
    else:
        batch[field] = value
    for payload in (json.dumps(value).encode(), json.dumps(batch).encode()):
        _ingest(st_, payload)
    _parses(st_.metrics_text())
    json.dumps(st_.snapshot(now=1.0))
