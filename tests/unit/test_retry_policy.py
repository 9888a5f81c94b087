"""The SDK's retry waits: capped exponential backoff with full jitter, never sooner than Retry-After."""

from __future__ import annotations

import random

import pytest
from m2occ_client import RetryPolicy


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
