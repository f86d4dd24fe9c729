"""The step loop's speed-ups give the same answers as the plain code they replace: prepared box
trajectories (``geometry.BoxTrajectories``) against the plain overlap tests, and the one-pass
forward fill of a log (``log_oracle.LoggedFutures``) against the step-by-step hold it replaced."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.geometry import BoxTrajectories, trajectories_overlap_any_time, trajectories_overlap_same_time
from p4p_sumo.predictors.log_oracle import LoggedFutures, logged_future
from p4p_sumo.scenario import STATE_DIM, StateColumn
from p4p_sumo.trajectory import HORIZON_STEPS, TRAJ_DIM, TrajColumn


def _crowd(rng: np.random.Generator, num: int, steps: int = 30) -> tuple[np.ndarray, np.ndarray]:
    """``num`` box trajectories crossing a 40 m square (many meet), some steps invalid or NaN."""
    start = rng.uniform(-20, 20, (num, 1, 2))
    velocity = rng.uniform(-1.5, 1.5, (num, 1, 2))
    xy = start + velocity * np.arange(steps)[None, :, None]
    heading = np.broadcast_to(np.arctan2(velocity[..., 1], velocity[..., 0]), (num, steps))
    size = np.broadcast_to(rng.uniform(1, 5, (num, 1, 2)), (num, steps, 2))
    boxes = np.concatenate([xy, heading[..., None], size], axis=-1)
    boxes[rng.random((num, steps)) < 0.05] = np.nan
    return boxes, rng.random((num, steps)) > 0.1


@pytest.mark.parametrize("test", [trajectories_overlap_same_time, trajectories_overlap_any_time])
def test_prepared_boxes_give_the_plain_results(test):
    rng = np.random.default_rng(3)
    boxes, valid = _crowd(rng, 60)
    rows = rng.random(60) < 0.7
    prepared = BoxTrajectories.prepare(boxes, valid)
    for plan in _crowd(rng, 5)[0]:
        for got, want in ((test(plan, prepared), test(plan, boxes, valid_b=valid)),
                          (test(plan, prepared.only(rows)), test(plan, boxes, valid_b=valid & rows[:, None]))):
            assert want.overlap.any() and not want.overlap.all()  # the case tests something
            for g, w in zip(got, want):
                np.testing.assert_array_equal(g, w)


def test_prepared_boxes_refuse_a_second_mask():
    boxes, valid = _crowd(np.random.default_rng(0), 4)
    with pytest.raises(ValueError, match="only"):
        trajectories_overlap_same_time(boxes[0], BoxTrajectories.prepare(boxes, valid), valid_b=valid)


def _held_step_by_step(states, valid, step, fallback):
    """The loop ``logged_future`` was: hold the last valid state, from ``fallback`` on."""
    out = np.empty((valid.shape[0], HORIZON_STEPS, TRAJ_DIM))
    cur = fallback.copy()
    for h in range(HORIZON_STEPS):
        t = step + 1 + h
        if t < valid.shape[1]:
            cur[valid[:, t]] = states[valid[:, t], t]
        out[:, h, TrajColumn.X] = cur[:, StateColumn.X]
        out[:, h, TrajColumn.Y] = cur[:, StateColumn.Y]
        out[:, h, TrajColumn.HEADING] = cur[:, StateColumn.HEADING]
        out[:, h, TrajColumn.SPEED] = np.hypot(cur[:, StateColumn.VX], cur[:, StateColumn.VY])
    return out


def test_forward_fill_matches_holding_step_by_step():
    rng = np.random.default_rng(5)
    states = rng.normal(0, 10, (12, 91, STATE_DIM))
    valid = rng.random((12, 91)) > 0.3
    valid[0] = False  # never valid: the fallback throughout
    valid[1, 40:] = False  # leaves the log: its last state holds
    fallback = rng.normal(0, 10, (12, STATE_DIM))
    logs = LoggedFutures(states, valid)
    for step in (0, 9, 10, 45, 89, 90, 95):
        want = _held_step_by_step(states, valid, step, fallback)
        np.testing.assert_array_equal(logs.after(step, fallback), want)
        np.testing.assert_array_equal(logged_future(states, valid, step, fallback), want)
    assert (logs.after(50, fallback)[1, :, TrajColumn.X] == fallback[1, StateColumn.X]).all()  # left: holds now
    some = np.array([1, 0, 7, 11])  # the futures of some tracks only (the reactive policy's log followers)
    for step in (0, 45, 90):
        np.testing.assert_array_equal(logs.after(step, fallback, some), logs.after(step, fallback)[some])
    assert (logs.after(30, fallback)[1, 20:, TrajColumn.X] == states[1, np.flatnonzero(valid[1])[-1], StateColumn.X]).all()
