"""The SDK's retry waits: capped exponential backoff with full jitter, never sooner than Retry-After."""

from __future__ import annotations

import random

import pytest

from m2occ.client import RetryPolicy


def test_waits_are_jittered_under_the_cap_and_grow_with_the_retry_number() -> None:
    random.seed(0)
    p = RetryPolicy(initial_backoff_s=0.1, max_backoff_s=1.0)
    first = [p.backoff(0) for _ in range(500)]
    late = [p.backoff(6) for _ in range(500)]
    assert all(0.0 <= w <= 0.1 for w in first) and all(0.0 <= w <= 1.0 for w in late)
    assert max(late) > 0.9 and len(set(first)) > 400  # reaches the cap; full jitter, not one fixed wait


def test_retry_after_is_a_floor_spread_over_a_quarter_past_it() -> None:
    random.seed(1)
    waits = [RetryPolicy(max_backoff_s=0.5).backoff(3, retry_after_s=2.0) for _ in range(500)]
    assert min(waits) >= 2.0 and max(waits) <= 2.5
    assert max(waits) - min(waits) > 0.4  # clients refused together do not all return together


def test_a_policy_needs_at_least_one_attempt_and_ordered_backoffs() -> None:
    with pytest.raises(ValueError):
        RetryPolicy(attempts=0)
    with pytest.raises(ValueError):
        RetryPolicy(initial_backoff_s=2.0, max_backoff_s=1.0)


def test_a_balancers_502_is_retried_and_its_504_is_not() -> None:
    from m2occ.client.errors import DeadlineExceeded, Unavailable, from_http
    from m2occ.client.retry import RETRYABLE

    lost = from_http(502, None, {})  # HAProxy: the instance died or closed before it answered
    assert isinstance(lost, Unavailable) and isinstance(lost, RETRYABLE)
    assert isinstance(from_http(504, None, {}), DeadlineExceeded) and not isinstance(from_http(504, None, {}), RETRYABLE)
    assert not isinstance(from_http(500, None, {}), RETRYABLE)


def test_the_requests_own_id_is_sent_as_x_request_id() -> None:
    from m2occ.client import Client

    with Client(url="http://127.0.0.1:9") as c:
        assert c._headers("frame-7")["x-request-id"] == "frame-7" and "x-request-id" not in c._headers()
        assert ("x-request-id", "frame-7") in c._metadata("frame-7")
