"""The same-time test with its a side prepared (``BoxTrajectories.column``: the reactive agents'
batch of plans against everyone's futures) gives the plain test's answers, to the bit."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.agents import reactive
from p4p_sumo.agents.reactive import ReactivePolicy
from p4p_sumo.geometry import BoxTrajectories, trajectories_overlap_same_time
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_scenario, run_prepared


def _same(got, want):
    for g, w in zip(got, want):
        assert g.dtype == w.dtype
        np.testing.assert_array_equal(g, w)


def test_prepared_plans_in_the_batch_give_the_plain_answers(monkeypatch):
    """Every batch of a busy bundled scene: the prepared plans' test is the plain boxes' test."""
    plain_test = reactive.trajectories_overlap_same_time
    checked = []

    def both_ways(traj_a, traj_b, *args, **kwargs):
        got = plain_test(traj_a, traj_b, *args, **kwargs)
        if isinstance(traj_a, BoxTrajectories):
            _same(got, plain_test(traj_a.boxes, traj_b, *args, **kwargs))
            checked.append(int(got.overlap.sum()))
        return got

    monkeypatch.setattr(reactive, "trajectories_overlap_same_time", both_ways)
    scenario, network = prepare_scenario(None, "344b8c549f39d0b2")
    run_prepared(scenario, network, RunOptions(predictor="cv", agents="reactive", max_steps=20))
    assert len(checked) >= 15 and sum(checked) > 0  # every step's batch, with hits


def test_prepared_plan_side_against_plain_and_prepared_futures():
    """Crossing boxes, some steps invalid or NaN, the futures plain or prepared (with ``only``),
    the plans as a column and broadcast against a second leading axis (computed afresh then)."""
    rng = np.random.default_rng(11)
    start = rng.uniform(-20, 20, (40, 1, 2))
    velocity = rng.uniform(-1.5, 1.5, (40, 1, 2))
    xy = start + velocity * np.arange(30)[None, :, None]
    heading = np.broadcast_to(np.arctan2(velocity[..., 1], velocity[..., 0]), (40, 30))
    size = np.broadcast_to(rng.uniform(1, 5, (40, 1, 2)), (40, 30, 2))
    boxes = np.concatenate([xy, heading[..., None], size], axis=-1)
    boxes[rng.random((40, 30)) < 0.05] = np.nan
    valid = rng.random((40, 30)) > 0.1
    plans, futures, future_valid = boxes[:6], boxes[6:], valid[6:]
    prepared_plans = BoxTrajectories.prepare(plans)
    prepared_futures = BoxTrajectories.prepare(futures, future_valid)
    rows = rng.random(34) < 0.7
    for swept in (True, False):
        want = trajectories_overlap_same_time(plans[:, None], futures, valid_b=future_valid, swept=swept)
        assert want.overlap.any() and not want.overlap.all()
        _same(trajectories_overlap_same_time(prepared_plans.column(), futures, valid_b=future_valid, swept=swept), want)
        _same(trajectories_overlap_same_time(prepared_plans.column(), prepared_futures, swept=swept), want)
        _same(trajectories_overlap_same_time(prepared_plans.column(), prepared_futures.only(rows), swept=swept),
              trajectories_overlap_same_time(plans[:, None], futures, valid_b=future_valid & rows[:, None],
                                             swept=swept))
    # Broadcast to more rows than it holds (by its heights): the a side's set-up is made afresh.
    z_a, z_b = rng.uniform(0, 8, (3, 6, 30)), rng.uniform(0, 8, (6, 30))
    beside = plans + np.array([0.5, 0.0, 0.0, 0.0, 0.0])  # each plan's box half a metre on
    want = trajectories_overlap_same_time(plans, beside, z_a=z_a, z_b=z_b)
    assert want.overlap.shape == (3, 6) and want.overlap.any() and len(np.unique(want.first_step)) > 2
    _same(trajectories_overlap_same_time(prepared_plans, beside, z_a=z_a, z_b=z_b), want)
    with pytest.raises(ValueError, match="only"):
        trajectories_overlap_same_time(prepared_plans, futures[:6], valid_a=np.ones((6, 30), dtype=bool))


def test_batch_hands_the_prepared_plan_rows(monkeypatch):
    """The batch's a side is the prepared rows of the plans (``_observe``), not boxes made again."""
    plain_test = reactive.trajectories_overlap_same_time
    sides = []

    def look(traj_a, traj_b, *args, **kwargs):
        if kwargs.get("skip_pairs") is not None or isinstance(traj_a, BoxTrajectories):
            sides.append(traj_a)
        return plain_test(traj_a, traj_b, *args, **kwargs)

    plain_batch = ReactivePolicy._batched_tests
    views = []

    def batch(self, nominals, view):
        views.append(view)
        return plain_batch(self, nominals, view)

    monkeypatch.setattr(reactive, "trajectories_overlap_same_time", look)
    monkeypatch.setattr(ReactivePolicy, "_batched_tests", batch)
    scenario, network = prepare_scenario(None, "344b8c549f39d0b2")
    run_prepared(scenario, network, RunOptions(predictor="cv", agents="reactive", max_steps=8))
    assert len(sides) == len(views) >= 5
    for side, view in zip(sides, views):
        n = view.future_boxes.boxes.shape[0]
        assert isinstance(side, BoxTrajectories) and side.shape[1] == 1
        assert np.shares_memory(side.radius_m, view.batch.radius_m)  # taken, not made again
        np.testing.assert_array_equal(side.boxes[:, 0], view.batch.boxes[n:])
