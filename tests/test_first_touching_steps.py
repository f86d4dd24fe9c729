"""``geometry.any_time_first_steps_b`` (the ``p4p`` predictor's one-level conflict test of its
samples against the plan) against the whole any-time test, and the predictor's two paths
(one road level, two) against the plain test of plain boxes."""
from __future__ import annotations

import numpy as np
import pytest

import p4p_sumo.geometry as geometry
from p4p_sumo.geometry import (BoxTrajectories, any_time_first_steps_b, centre_bounds, make_boxes,
                               trajectories_overlap_any_time)


def _plan_and_samples(seed: int):
    """A plan that drives and holds still; samples queued along it (stopping: runs of repeated
    boxes), running beside it, crossing it once, with NaN steps."""
    rng = np.random.default_rng(seed)
    steps = 80
    plan = make_boxes(np.minimum(np.arange(steps) * 0.8, 40.0), 0.0, 0.0, 4.5, 2.0)
    n = 40
    start_x = rng.uniform(-30, 60, (n, 1))
    speed = rng.choice([0.0, 0.4, 1.2, -0.6], (n, 1))
    stop_at = rng.uniform(-10, 70, (n, 1))
    x = np.clip(start_x + speed * np.arange(steps), np.minimum(start_x, stop_at), np.maximum(start_x, stop_at))
    lateral = rng.choice([-3.6, -3.0, -1.0, 0.0, 2.1, 3.5], (n, 1)) + rng.normal(0, 0.1, (n, 1))
    queued = make_boxes(x, lateral, rng.normal(0, 0.1, (n, 1)), 4.5, 1.9)
    crossing = make_boxes(rng.uniform(0, 40, (12, 1)), -30 + rng.uniform(0.3, 1.2, (12, 1)) * np.arange(steps),
                          np.pi / 2, 4.5, 1.9)
    # Scattered boxes of many sizes and headings: a b step whose nearest plan step (by centres)
    # misses while a farther one touches, so the rounds after the nearest-first one decide.
    scattered = make_boxes(rng.uniform(-5, 45, (12, steps)), rng.uniform(-4, 4, (12, steps)),
                           rng.uniform(-np.pi, np.pi, (12, steps)), rng.uniform(1.0, 12.0, (12, 1)),
                           rng.uniform(0.3, 1.0, (12, 1)))
    return plan, np.concatenate([queued, crossing, scattered])


@pytest.mark.parametrize("seed", [3, 19])
@pytest.mark.parametrize("chunk_elements", [None, 80 * 80 * 7])
@pytest.mark.parametrize("rounds_min_pairs", [None, 1, 10**9])
def test_first_touching_steps_are_the_any_time_tests(monkeypatch, seed, chunk_elements, rounds_min_pairs):
    """To the bit ``trajectories_overlap_any_time(...).first_step_b`` (and its ``overlap``):
    whole and in several chunks of pairs, with and without the nearest-first rounds, on plain and
    prepared boxes, with NaN steps (which ``of_one_size`` hands to ``prepare``)."""
    if chunk_elements is not None:
        monkeypatch.setattr(geometry, "_PAIRWISE_CHUNK_ELEMENTS", chunk_elements)
    if rounds_min_pairs is not None:
        monkeypatch.setattr(geometry, "_DECIDING_ROUNDS_MIN_PAIRS", rounds_min_pairs)
    plan, samples = _plan_and_samples(seed)
    want = trajectories_overlap_any_time(plan, samples)
    first = any_time_first_steps_b(plan, samples)
    np.testing.assert_array_equal(first, want.first_step_b)
    np.testing.assert_array_equal(first >= 0, want.overlap)
    prepared = BoxTrajectories.of_one_size(samples, centre_bounds(samples[..., 0], samples[..., 1]))
    np.testing.assert_array_equal(any_time_first_steps_b(plan, prepared), want.first_step_b)
    # A stopped sample's first touch inside its run of repeated boxes, several touching, several not.
    assert (want.first_step_b > 0).sum() >= 3 and (want.first_step_b == 0).any() and (~want.overlap).sum() >= 3
    with_nan = samples.copy()
    with_nan[np.random.default_rng(seed).random(samples.shape[:-1]) < 0.05] = np.nan
    np.testing.assert_array_equal(any_time_first_steps_b(plan, with_nan),
                                  trajectories_overlap_any_time(plan, with_nan).first_step_b)
    np.testing.assert_array_equal(any_time_first_steps_b(plan, samples[0]), want.first_step_b[0])  # one sample


def test_p4p_samples_crossing_plan_on_two_levels_is_the_plain_tests(monkeypatch):
    """With road levels, the predictor's prepared boxes give ``overlap_at_one_level``'s answers
    of the plain boxes, and keep the same 2-D answers for ``plan_touch_steps``."""
    from p4p_sumo.predictors.p4p import P4PPredictor
    from p4p_sumo.sumo import road_levels
    from p4p_sumo.trajectory import TRAJ_DIM, TrajColumn, trajectory_boxes

    class Levels:  # records what would be kept; follows every path at a road height of 0
        def __init__(self):
            self.kept = []

        def remember_plan_touches(self, plan_boxes, boxes, tested):
            self.kept.append((plan_boxes.copy(), boxes.copy(), tested))

        def follow_paths(self, xy, heading, start, steps_needed=None):
            return np.zeros(xy.shape[:-1])

    plan, boxes = _plan_and_samples(5)
    samples = np.zeros(boxes.shape[:-1] + (TRAJ_DIM,))
    samples[..., TrajColumn.X], samples[..., TrajColumn.Y] = boxes[..., 0], boxes[..., 1]
    samples[..., TrajColumn.HEADING] = boxes[..., 2]
    lengths, widths = np.full(len(boxes), 4.5), np.full(len(boxes), 1.9)
    road_z = np.zeros(len(boxes))
    fast, plain = Levels(), Levels()
    overlap, first = P4PPredictor._samples_crossing_plan(plan, samples, lengths, widths, fast, 0.0, road_z)
    want = road_levels.overlap_at_one_level(plain, trajectories_overlap_any_time, plan,
                                            trajectory_boxes(samples, lengths, widths), 0.0, road_z)
    np.testing.assert_array_equal(overlap, want.overlap)
    np.testing.assert_array_equal(first, want.first_step_b)
    assert overlap.any() and len(fast.kept) == len(plain.kept) == 1
    (_, kept_boxes, kept_hit), (_, all_boxes, all_hit) = fast.kept[0], plain.kept[0]
    near = np.flatnonzero([any((row == b).all() for b in kept_boxes) for row in all_boxes])
    assert 0 < near.size
    for got, whole in zip(kept_hit, all_hit):
        np.testing.assert_array_equal(got, whole[near])
