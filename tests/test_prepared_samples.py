"""The planner's and the step record's per-step preparation of the predicted samples gives the
answers of the code it replaces, to the bit (issue 19: a 100-agent step): box trajectories of one
size prepared from their centres' bounds (``BoxTrajectories.of_one_size``) against
``BoxTrajectories.prepare``, the broad phase by rows from those bounds against
``rows_that_may_meet``, the step record's ``_near_plan`` from them against its own reductions, and
``overlap_at_one_level`` with prepared boxes on a two-level map against the plain boxes."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo import geometry
from p4p_sumo.geometry import (BoxTrajectories, centre_bounds, rows_that_may_meet, rows_whose_centres_may_meet,
                               trajectories_overlap_same_time)
from p4p_sumo.simulation.closed_loop import _near_plan, _sample_bounds, _sample_centres
from p4p_sumo.sumo import road_levels


def _one_size_crowd(rng: np.random.Generator, num: int, steps: int = 30) -> np.ndarray:
    """``num`` box trajectories of one box size each crossing a 40 m square (many meet)."""
    start = rng.uniform(-20, 20, (num, 1, 2))
    velocity = rng.uniform(-1.5, 1.5, (num, 1, 2)) * (rng.random((num, 1, 1)) < 0.8)
    xy = start + velocity * np.arange(steps)[None, :, None]
    heading = np.broadcast_to(np.arctan2(velocity[..., 1], velocity[..., 0]), (num, steps))
    size = np.broadcast_to(rng.uniform(1, 5, (num, 1, 2)), (num, steps, 2))
    return np.concatenate([xy, heading[..., None], size], axis=-1)


@pytest.mark.parametrize("num", [20, 200])  # below and above _AABB_BY_EXTREMES_MIN_STEPS steps in all
@pytest.mark.parametrize("with_nan", [False, True])
def test_one_size_preparation_is_prepare_to_the_bit(num, with_nan):
    rng = np.random.default_rng(5)
    boxes = _one_size_crowd(rng, num)
    if with_nan:  # a NaN step: the bounds are not used, the bounding boxes made as prepare makes them
        boxes[rng.random(boxes.shape[:2]) < 0.05, 0] = np.nan
    want = BoxTrajectories.prepare(boxes)
    for bounds in (None, centre_bounds(boxes[..., 0], boxes[..., 1])):
        got = BoxTrajectories.of_one_size(boxes, bounds)
        for g, w in zip(got, want):
            np.testing.assert_array_equal(g, w)
    prepared = BoxTrajectories.of_one_size(boxes, centre_bounds(boxes[..., 0], boxes[..., 1]))
    answers = []
    for plan in _one_size_crowd(rng, 4):
        got, plain = trajectories_overlap_same_time(plan, prepared), trajectories_overlap_same_time(plan, boxes)
        np.testing.assert_array_equal(got.overlap, plain.overlap)
        np.testing.assert_array_equal(got.first_step, plain.first_step)
        answers.append(plain.overlap)
    assert np.any(answers) and not np.all(answers)  # the case tests something


def test_rows_and_the_record_from_the_centres_bounds():
    """The planner's broad phase by agents and the step record's agents near the plan, from the
    bounds of each agent's sample centres (made once a step), are the ones from the centres."""
    rng = np.random.default_rng(9)
    samples = np.stack([_one_size_crowd(rng, 6, steps=80) for _ in range(40)])  # (40, 6, 80, 5)
    samples[..., :2] = 0.3 * samples[..., :2] + rng.uniform(-40, 40, (40, 1, 1, 2))  # spread over 90 m
    lengths, widths = samples[:, 0, 0, 3], samples[:, 0, 0, 4]
    radius = geometry._half_diagonal_m(samples[:, 0, 0])
    traj = samples[..., [0, 1, 2, 3]]  # TrajColumn layout: x, y, heading, (speed)
    centres = _sample_centres(traj)
    bounds = _sample_bounds(centres)
    np.testing.assert_array_equal(bounds, centre_bounds(samples[..., 0].reshape(40, -1),
                                                        samples[..., 1].reshape(40, -1)))
    nans = samples.copy()
    nans[4, 2, 7, :2] = np.nan  # a NaN centre: skipped
    nans[5, :, :, 0] = np.nan  # no centre known: the row counts as near
    nan_bounds = centre_bounds(nans[..., 0].reshape(40, -1), nans[..., 1].reshape(40, -1))
    for plan in 0.3 * _one_size_crowd(rng, 5, steps=80):
        plan[:, 3:] = [4.5, 2.0]
        near = rows_that_may_meet(plan, samples[..., 0], samples[..., 1], radius)
        assert 0 < near.sum() < near.size
        np.testing.assert_array_equal(rows_whose_centres_may_meet(plan, bounds, radius), near)
        np.testing.assert_array_equal(rows_whose_centres_may_meet(plan, nan_bounds, radius),
                                      rows_that_may_meet(plan, nans[..., 0], nans[..., 1], radius))
        kept = _near_plan(plan, traj, lengths, widths, centres)
        assert 0 < kept.sum() < kept.size
        np.testing.assert_array_equal(_near_plan(plan, traj, lengths, widths, centres, bounds), kept)


def test_prepared_samples_at_one_level_are_the_plain_test():
    """On a bundled two-level scene, standing plans (at agents' boxes now) against everyone's
    logged futures: ``overlap_at_one_level`` of the prepared boxes (the planner's) answers as of
    the plain boxes, heights taking some 2-D hits out."""
    from p4p_sumo.scenario import agent_sizes
    from p4p_sumo.simulation.runner import prepare_scenario
    from p4p_sumo.trajectory import HORIZON_STEPS

    scenario, _ = prepare_scenario(None, "81feac7c119c82b1")
    levels = road_levels.RoadLevels.for_scenario(scenario)
    tracks = scenario.tracks
    start = 10
    window = slice(start, start + HORIZON_STEPS)
    boxes = geometry.boxes_from_states(tracks.states[:, window])  # logged futures, one box size per track
    boxes[..., geometry.BoxColumn.LENGTH], boxes[..., geometry.BoxColumn.WIDTH] = (
        size[:, None] for size in agent_sizes(tracks))
    valid = tracks.valid[:, window]
    boxes[~valid] = np.nan
    road_z = road_levels.road_z_under_m(tracks.states[:, start])
    prepared = BoxTrajectories.of_one_size(boxes)
    moving = np.flatnonzero(valid.all(axis=1))[:25]
    taken_out = 0
    for a in moving:
        plan = np.repeat(boxes[a, :1], HORIZON_STEPS, axis=0)
        want = road_levels.overlap_at_one_level(levels, trajectories_overlap_same_time, plan, boxes, road_z[a],
                                                road_z, swept=True)
        got = road_levels.overlap_at_one_level(levels, trajectories_overlap_same_time, plan, prepared, road_z[a],
                                               road_z, swept=True)
        np.testing.assert_array_equal(got.overlap, want.overlap)
        np.testing.assert_array_equal(got.first_step, want.first_step)
        taken_out += int(trajectories_overlap_same_time(plan, boxes).overlap.sum() - want.overlap.sum())
    assert taken_out > 0
    with pytest.raises(ValueError, match="only"):
        road_levels.overlap_at_one_level(levels, trajectories_overlap_same_time, plan, prepared, road_z[a], road_z,
                                         valid_b=valid)


def _samples_with_repeats(rng: np.random.Generator, num: int = 30) -> np.ndarray:
    """``(num, 6, 80, TRAJ_DIM)`` samples near the origin, some of them repeating their agent's
    first bit for bit (standing agents: all of them), one only in its centres' bounds."""
    from p4p_sumo.trajectory import HORIZON_STEPS, TRAJ_DIM

    start = rng.uniform(-25, 25, (num, 1, 1, 2))
    velocity = rng.uniform(-2.0, 2.0, (num, 6, 1, 2)) * 0.1
    velocity[::4] = 0.0  # standing: all six samples alike
    velocity[1::4, 2] = velocity[1::4, 0]  # sample 2 repeats sample 0
    xy = start + velocity * np.arange(1, HORIZON_STEPS + 1)[None, None, :, None]
    samples = np.zeros((num, 6, HORIZON_STEPS, TRAJ_DIM))
    samples[..., :2] = xy
    samples[..., 2] = np.arctan2(velocity[..., 1], velocity[..., 0])
    samples[..., 3] = 10.0 * np.hypot(velocity[..., 0], velocity[..., 1])
    samples[0, 5, :, 2] += 1e-3  # the same centres, another heading: not a repeat
    return samples


def test_repeated_samples_answer_as_their_agents_first():
    """The planner's same-time test of each near agent's samples that repeat its first sample bit
    for bit is not run again: every answer is the plain test's on all samples, to the bit."""
    import types

    from p4p_sumo.planner.p4p_planner import P4PPlanner, samples_repeating_the_first
    from p4p_sumo.predictors.base import Prediction
    from p4p_sumo.trajectory import trajectory_boxes

    rng = np.random.default_rng(21)
    samples = _samples_with_repeats(rng)
    lengths, widths = rng.uniform(3.5, 5.0, samples.shape[0]), rng.uniform(1.6, 2.2, samples.shape[0])
    prediction = Prediction(np.arange(samples.shape[0]) + 100, samples, np.full((samples.shape[0], 6), 1 / 6))
    rows = np.arange(samples.shape[0])
    bounds = centre_bounds(samples[..., 0], samples[..., 1])
    repeat = samples_repeating_the_first(samples, rows, bounds)
    assert repeat[4::4, 1:].all() and repeat[0, 1:5].all() and not repeat[0, 5] and repeat[1::4, 2].all()
    assert not repeat[:, 0].any()
    assert not repeat[2::4].any()
    sign = samples.copy()
    sign[2, 3] = sign[2, 0]
    sign[2, 3, 0, 3] = -0.0 if sign[2, 0, 0, 3] == 0.0 else sign[2, 0, 0, 3]  # a zero of the other sign
    sign[2, 0, 0, 3] = 0.0
    assert not samples_repeating_the_first(sign, rows, centre_bounds(sign[..., 0], sign[..., 1]))[2, 3]
    planner = types.SimpleNamespace(road_levels=None)
    centres = _sample_centres(samples)
    boxes = trajectory_boxes(samples, lengths[:, None], widths[:, None])
    answered = []
    for plan in _one_size_crowd(rng, 6, steps=80):
        plan[:, 3:] = [4.6, 1.9]
        plan[:, :2] *= 0.5
        want = trajectories_overlap_same_time(plan, boxes, swept=True)
        for kwargs in ({}, {"sample_centres": centres, "sample_bounds": _sample_bounds(centres)},
                       {"sample_boxes": boxes}):
            sample_boxes = kwargs.pop("sample_boxes", None)
            got = P4PPlanner._sample_hits(planner, plan, prediction, lengths, widths, None, None, sample_boxes,
                                          **kwargs)
            np.testing.assert_array_equal(got.overlap, want.overlap)
            np.testing.assert_array_equal(got.first_step, want.first_step)
        answered.append(want.overlap)
    answered = np.array(answered)
    assert (answered & repeat).any() and not answered.all()  # repeats that hit: the case tests something
