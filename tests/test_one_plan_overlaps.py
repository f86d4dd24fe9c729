"""The one-plan paths of the box-overlap tests (issue 19 round 13): the same-time test of one
plan against many trajectories broadcasts the plan's rows instead of copying them per
candidate, and the two-round exact tests take each step's nearest step pair by
``geometry._least_per_key`` instead of ``np.minimum.at``. Both must give the old answers to the
bit: checked against ``np.minimum.at`` itself and against the same test with the plan repeated
per trajectory (which takes the general, copying path)."""
from __future__ import annotations

import numpy as np
import pytest

import p4p_sumo.geometry as geometry
from p4p_sumo.geometry import (any_time_first_steps_b, make_boxes, trajectories_overlap_any_time,
                               trajectories_overlap_same_time)


def _plan_and_others(seed: int, steps: int = 80):
    """A plan that drives then holds still, and trajectories queued along it, beside it, crossing
    it and scattered over it (many sizes and headings), some with NaN steps."""
    rng = np.random.default_rng(seed)
    plan = make_boxes(np.minimum(np.arange(steps) * 0.8, 40.0), 0.0, 0.05 * np.sin(np.arange(steps) / 9), 4.5, 2.0)
    n = 30
    start = rng.uniform(-20, 60, (n, 1))
    x = start + rng.choice([0.0, 0.5, 1.1, -0.7], (n, 1)) * np.arange(steps)
    lateral = rng.choice([-3.5, -1.2, 0.0, 1.9, 3.4], (n, 1)) + rng.normal(0, 0.2, (n, 1))
    along = make_boxes(x, lateral, rng.normal(0, 0.1, (n, 1)), 4.5, 1.9)
    crossing = make_boxes(rng.uniform(0, 40, (10, 1)), -30 + rng.uniform(0.3, 1.5, (10, 1)) * np.arange(steps),
                          rng.uniform(1.2, 1.9, (10, 1)), 4.5, 1.9)
    scattered = make_boxes(rng.uniform(-5, 45, (10, steps)), rng.uniform(-4, 4, (10, steps)),
                           rng.uniform(-np.pi, np.pi, (10, steps)), rng.uniform(1.0, 12.0, (10, 1)),
                           rng.uniform(0.3, 1.0, (10, 1)))
    others = np.concatenate([along, crossing, scattered])
    others[rng.random(others.shape[:-1]) < 0.03] = np.nan
    return plan, others


def _same(got, want):
    for g, w in zip(got, want):
        assert g.dtype == w.dtype
        np.testing.assert_array_equal(g, w)


@pytest.mark.parametrize("seed", [1, 7, 23])
@pytest.mark.parametrize("swept", [True, False])
def test_one_plan_same_time_is_the_copied_plans(seed, swept):
    """One plan ``(T, 5)`` against ``(N, T, 5)`` (the broadcast path) gives, to the bit, the
    answers of the plan repeated once per trajectory ``(N, T, 5)`` (the copying path), with and
    without heights; several pairs touch, at a step and only between steps, several do not."""
    plan, others = _plan_and_others(seed)
    repeated = np.broadcast_to(plan, others.shape).copy()
    got = trajectories_overlap_same_time(plan, others, swept=swept)
    want = trajectories_overlap_same_time(repeated, others, swept=swept)
    _same(got, want)
    assert want.overlap.sum() >= 3 and (~want.overlap).sum() >= 3
    z_plan = np.linspace(0.0, 3.0, plan.shape[0])
    z_others = np.random.default_rng(seed).uniform(0.0, 3.0, others.shape[:-1])
    _same(trajectories_overlap_same_time(plan, others, swept=swept, z_a=z_plan, z_b=z_others),
          trajectories_overlap_same_time(repeated, others, swept=swept, z_a=np.broadcast_to(z_plan, z_others.shape),
                                         z_b=z_others))


def test_least_per_key_is_minimum_at():
    """``_least_per_key`` is ``np.minimum.at`` to the bit: repeated and missing keys, NaN (which
    wins its key), both signs of zero, keys past 16 bits."""
    rng = np.random.default_rng(5)
    for size in (1, 300, 4480, 70_000):
        keys = rng.integers(0, size, 5000)
        values = rng.uniform(0, 40, 5000) ** 2
        values[rng.random(5000) < 0.01] = np.nan
        values[:3] = [0.0, -0.0, np.inf]
        want = np.full(size, np.inf)
        with np.errstate(invalid="ignore"):
            np.minimum.at(want, keys, values)
            got = geometry._least_per_key(values, keys, size)
        np.testing.assert_array_equal(got, want)
        assert np.array_equal(np.signbit(got), np.signbit(want))
    assert np.array_equal(geometry._least_per_key(np.zeros(0), np.zeros(0, dtype=np.int64), 4), np.full(4, np.inf))


@pytest.mark.parametrize("seed", [2, 11])
def test_nearest_first_rounds_unchanged(monkeypatch, seed):
    """With the nearest-first rounds on every call (``_DECIDING_ROUNDS_MIN_PAIRS`` = 1), the
    any-time test and its first-touching-step search still give the all-pairs answers (rounds
    off), to the bit."""
    plan, others = _plan_and_others(seed)
    monkeypatch.setattr(geometry, "_DECIDING_ROUNDS_MIN_PAIRS", 10**9)
    want = trajectories_overlap_any_time(plan, others)
    want_first = any_time_first_steps_b(plan, others)
    monkeypatch.setattr(geometry, "_DECIDING_ROUNDS_MIN_PAIRS", 1)
    _same(trajectories_overlap_any_time(plan, others), want)
    np.testing.assert_array_equal(any_time_first_steps_b(plan, others), want_first)
    assert want.overlap.sum() >= 3 and (~want.overlap).sum() >= 3
