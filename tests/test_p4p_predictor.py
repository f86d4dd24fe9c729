"""The ``p4p`` predictor: conflicts with the nominal plan, the cheap rules, the relation model,
re-timing of yielding agents, the threshold knob, and a short closed-loop run."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.errors import InputError
from p4p_sumo.scenario import STATE_DIM, STEP_S, ObjectType, StateColumn
from p4p_sumo.geometry import trajectories_overlap_any_time
from p4p_sumo.predictors import PredictionInput, PredictorContext, load_predictor
from p4p_sumo.predictors.p4p import SOURCE_AHEAD, SOURCE_BEHIND, SOURCE_MODEL, P4PPredictor
from p4p_sumo.trajectory import HISTORY_STEPS, HORIZON_STEPS, TRAJ_DIM, TrajColumn, trajectory_boxes

EAST_LANE_Y = 1998.4  # WC / CE lane centre of the cross net (junction at (1000, 2000))
NORTH_LANE_X = 1001.6  # SC / CN lane centre


@pytest.fixture(scope="module")
def graph(tmp_path_factory):
    from p4p_sumo.sumo.lane_graph import SumoLaneGraph
    from tests.sumo_nets import build_cross_net

    return SumoLaneGraph.from_net_file(build_cross_net(tmp_path_factory.mktemp("cross")))


def _history(x, y, heading, speed):
    """11 steps of constant velocity ending at (x, y)."""
    h = np.zeros((HISTORY_STEPS, STATE_DIM))
    back = STEP_S * np.arange(-(HISTORY_STEPS - 1), 1)
    h[:, StateColumn.X] = x + speed * back * np.cos(heading)
    h[:, StateColumn.Y] = y + speed * back * np.sin(heading)
    h[:, StateColumn.HEADING] = heading
    h[:, StateColumn.VX], h[:, StateColumn.VY] = speed * np.cos(heading), speed * np.sin(heading)
    h[:, StateColumn.LENGTH], h[:, StateColumn.WIDTH] = 4.5, 2.0
    return h


def scene_observation(with_plan=True):
    """Ego east-bound at 10 m/s; agents: 1 crossing north-bound, 2 behind the ego on its lane,
    3 parked on the ego's path ahead, 4 driving away north of the junction."""
    history = np.stack([
        _history(970.0, EAST_LANE_Y, 0.0, 10.0),
        _history(NORTH_LANE_X, 1975.0, np.pi / 2, 8.0),
        _history(930.0, EAST_LANE_Y, 0.0, 10.0),
        _history(1015.0, EAST_LANE_Y, 0.0, 0.0),
        _history(NORTH_LANE_X, 2060.0, np.pi / 2, 8.0),
    ])
    plan = np.zeros((HORIZON_STEPS, TRAJ_DIM))
    t = STEP_S * np.arange(1, HORIZON_STEPS + 1)
    plan[:, TrajColumn.X] = 970.0 + np.minimum(10.0 * t, 50.0)  # the ego plans to stop at x = 1020
    plan[:, TrajColumn.Y] = EAST_LANE_Y
    plan[:, TrajColumn.SPEED] = np.where(10.0 * t < 50.0, 10.0, 0.0)
    n = history.shape[0]
    return PredictionInput(
        step=10, agent_ids=np.arange(100, 100 + n), object_types=np.full(n, ObjectType.VEHICLE, dtype=np.int8),
        history=history, history_valid=np.ones((n, HISTORY_STEPS), dtype=bool), ego_index=0,
        ego_nominal_plan=plan if with_plan else None,
    )


def _predict(graph, threshold=0.5, with_plan=True):
    predictor = load_predictor("p4p", relation_threshold=threshold)
    predictor.initialize(PredictorContext(scenario=None, lane_graph=graph, seed=0))
    obs = scene_observation(with_plan)
    pred = predictor.compute_predicted_trajectories(obs)
    pred.validate()
    base = load_predictor("p4p-norelation")
    base.initialize(PredictorContext(scenario=None, lane_graph=graph, seed=0))
    return predictor, obs, pred, base.compute_predicted_trajectories(obs)


def _conflicts(obs, samples):
    plan = trajectory_boxes(obs.ego_nominal_plan, 4.5, 2.0)
    return trajectories_overlap_any_time(plan, trajectory_boxes(samples, 4.5, 2.0)).overlap


def test_rules_model_and_no_relation(graph):
    predictor, obs, pred, base = _predict(graph)
    assert predictor.has_relation and pred.agent_ids.tolist() == [101, 102, 103, 104]
    assert predictor.last_sources == {101: SOURCE_MODEL, 102: SOURCE_BEHIND, 103: SOURCE_AHEAD}
    p = pred.yield_probability
    assert 0.0 < p[0] < 1.0  # from the model
    assert p[1] == 1.0 and p[2] == 0.0  # the rules
    assert np.isnan(p[3])  # driving away: no conflict, no relation
    # The parked car ahead passes (the ego yields): its samples are the generator's.
    assert np.array_equal(pred.samples[2], base.samples[2]) and np.array_equal(pred.samples[3], base.samples[3])
    assert np.array_equal(pred.probabilities, base.probabilities)


def test_yielding_agent_stops_before_the_ego_path(graph):
    _, obs, pred, base = _predict(graph)
    assert _conflicts(obs, base.samples[1]).sum() >= 5  # the follower crosses the plan in its samples ...
    assert not _conflicts(obs, pred.samples[1]).any()  # ... and stops before it once it yields
    crossing = _conflicts(obs, base.samples[1])
    follower = pred.samples[1][crossing]
    assert (np.diff(follower[..., TrajColumn.SPEED], axis=-1) <= 1e-9).all()
    assert np.allclose(follower[:, -1, TrajColumn.SPEED], 0.0)
    assert np.array_equal(pred.samples[1][~crossing], base.samples[1][~crossing])  # the slow one is kept
    # It keeps its path: still on its lane, heading east.
    assert np.allclose(follower[..., TrajColumn.Y], EAST_LANE_Y, atol=0.2)


def test_threshold_sets_who_is_taken_to_yield(graph):
    _, obs, eager, base = _predict(graph, threshold=0.0)  # everyone the model asks about yields
    crossing = _conflicts(obs, base.samples[0])
    assert crossing.any() and not _conflicts(obs, eager.samples[0]).any()
    assert np.array_equal(eager.samples[0][~crossing], base.samples[0][~crossing])  # only conflicting samples change
    _, obs, cautious, base = _predict(graph, threshold=1.0)  # no one is believed to yield, but by rule
    assert np.array_equal(cautious.samples[0], base.samples[0])
    assert not _conflicts(obs, cautious.samples[1]).any()  # the rule still holds


def test_without_a_nominal_plan_the_samples_are_the_generators(graph):
    _, _, pred, base = _predict(graph, with_plan=False)
    assert np.array_equal(pred.samples, base.samples) and np.isnan(pred.yield_probability).all()


def test_options_are_checked(tmp_path):
    with pytest.raises(InputError, match="relation-threshold"):
        load_predictor("p4p", relation_threshold=1.5)
    with pytest.raises(InputError, match="does not take --relation-threshold"):
        load_predictor("cv", relation_threshold=0.3)
    with pytest.raises(InputError, match="no such file"):
        load_predictor("p4p", relation_weights=str(tmp_path / "missing.pt"))
    assert isinstance(load_predictor("p4p", relation_weights=None, relation_threshold=None), P4PPredictor)


def test_closed_loop_runs_with_p4p(womd_sample_path):
    from p4p_sumo.simulation.runner import run_scenario_by_id
    from p4p_sumo.simulation.options import RunOptions

    for name in ("p4p", "p4p-norelation"):
        result = run_scenario_by_id([str(womd_sample_path)], None, RunOptions(predictor=name, max_steps=8)).result.to_json()
        assert result["predictor"] == name and result["steps"] == 8


def test_a_waiting_sample_retimed_to_yield_keeps_the_agents_heading():
    """A start-up sample of a car 15 cm off its lane centre (no Bezier join under 0.2 m: the
    sample runs along the centre) that waits 3 s, then goes (``p4p-plus``, giving way). Taken to
    yield with the stop point behind it, it stays where it stands, facing its lane. The re-timed
    path starts at the car and its first segment is the 15 cm sideways step onto the centre, so
    the standing box took that heading: turned 90 deg across the lane (the ego's, in
    d33591923de135da: 3.4 m of progress under ``intersim``; cb176d6fa0d4be5c 59.9 m against 96.0
    m)."""
    from p4p_sumo.kinematics import Path as KPath, trajectory_along
    from p4p_sumo.predictors.p4p import retime_to_stop
    from p4p_sumo.predictors.startup import start_up_profile

    lane = KPath.from_points(np.array([[0.0, 0.0], [60.0, 0.0]]), 10.0)
    s, v = start_up_profile(3.0, 10.0, lane.length_m)
    sample = trajectory_along(lane, s, v, heading_on_point_rad=0.0)
    car_xy = np.array([0.0, -0.15])
    cross_step = int(np.argmax(sample[:, TrajColumn.X] > 20.0))
    retimed = retime_to_stop(sample, car_xy, cross_step, float(sample[0, TrajColumn.SPEED]), margin_m=30.0)
    assert np.allclose(retimed[:, [TrajColumn.X, TrajColumn.Y]], car_xy)  # it stands ...
    assert np.allclose(retimed[:, TrajColumn.HEADING], 0.0)  # ... facing its lane


def test_distinct_samples_test_a_parked_agents_repeated_sample_once():
    """A parked agent's six samples are one trajectory: it is tested once, and every (agent,
    sample) pair gets the answer the full test gives it (a parked car on the plan, a moving one
    whose samples differ, one of whose samples cross)."""
    from p4p_sumo.predictors.p4p import _distinct_samples

    t = STEP_S * np.arange(1, HORIZON_STEPS + 1)
    samples = np.zeros((3, 6, HORIZON_STEPS, TRAJ_DIM))
    samples[0, ..., TrajColumn.X] = 20.0  # parked on the plan
    for k in range(6):  # moving north, fanning out; sample 0 crosses the plan
        heading = np.pi / 2 + 0.3 * k
        samples[1, k, :, TrajColumn.X] = 40.0 + 8.0 * t * np.cos(heading)
        samples[1, k, :, TrajColumn.Y] = -12.0 + 8.0 * t * np.sin(heading)
        samples[1, k, :, TrajColumn.HEADING] = heading
    samples[2, ..., TrajColumn.X], samples[2, ..., TrajColumn.Y] = 10.0, 30.0  # parked off it
    agent, sample, tested_of = _distinct_samples(samples)
    assert agent.tolist() == [0, 1, 1, 1, 1, 1, 1, 2] and sample.tolist() == [0, 0, 1, 2, 3, 4, 5, 0]
    plan = np.zeros((HORIZON_STEPS, TRAJ_DIM))
    plan[:, TrajColumn.X] = 10.0 * t
    plan_boxes = trajectory_boxes(plan, 4.5, 2.0)
    full = trajectories_overlap_any_time(plan_boxes, trajectory_boxes(samples, 4.5, 2.0))
    tested = trajectories_overlap_any_time(plan_boxes, trajectory_boxes(samples[agent, sample], 4.5, 2.0))
    assert np.array_equal(tested.overlap[tested_of], full.overlap)
    assert np.array_equal(tested.first_step_b[tested_of], full.first_step_b)
    assert full.overlap[0].all() and full.overlap[1, 0] and not full.overlap[2].any()


@pytest.mark.parametrize("agents", [0, 1, 4])
def test_distinct_samples_with_no_parked_agent_or_none_at_all(agents):
    """Every agent moving (no sample repeats even at the last step), or no agent at all: every
    sample is tested, as itself. (A bundled scene's first steps, ef2f90cc893e8e51 under `p4p`,
    once failed here reshaping the empty set of maybe-parked agents.)"""
    from p4p_sumo.predictors.p4p import _distinct_samples

    rng = np.random.default_rng(agents)
    samples = rng.normal(size=(agents, 6, HORIZON_STEPS, TRAJ_DIM))
    agent, sample, tested_of = _distinct_samples(samples)
    assert agent.tolist() == np.repeat(np.arange(agents), 6).tolist()
    assert sample.tolist() == np.tile(np.arange(6), agents).tolist()
    assert tested_of.shape == (agents, 6) and tested_of.ravel().tolist() == list(range(6 * agents))


def test_retimed_samples_are_each_driven_along_its_own_path_to_its_stop_point():
    """The one-pass re-timing against the sample-by-sample construction it replaced (each sample's
    path from the agent through its points, the arc length to its cross step, ``stop_profile``,
    ``trajectory_along``), byte for byte: samples that move, one with a standing part (repeated
    points dropped from its path), one that stands (kept as it is) and one already crossing."""
    from p4p_sumo.kinematics import Path as KPath, stop_profile, trajectory_along
    from p4p_sumo.predictors.p4p import AGENT_STOP, YIELD_MARGIN_M, retime_all_to_stop

    rng = np.random.default_rng(3)
    num = 6
    start = 3e3 + rng.uniform(-50, 50, (num, 2))
    step = rng.uniform(0.2, 1.6, (num, HORIZON_STEPS, 2))
    step[2, 30:50] = 0.0  # waits on its way
    step[3] = 0.0  # stands
    xy = start[:, None] + np.cumsum(step, axis=1)
    samples = np.zeros((num, HORIZON_STEPS, TRAJ_DIM))
    samples[..., TrajColumn.X], samples[..., TrajColumn.Y] = xy[..., 0], xy[..., 1]
    samples[..., TrajColumn.HEADING] = np.arctan2(step[..., 1], step[..., 0])
    samples[..., TrajColumn.SPEED] = 10.0 * np.hypot(step[..., 0], step[..., 1])
    cross = np.array([40, 10, 60, 20, 0, 79])
    speeds = samples[:, 0, TrajColumn.SPEED]
    got = retime_all_to_stop(samples, start, cross, speeds)
    for n in range(num):
        points = np.vstack([start[n][None], xy[n]])
        path = KPath.from_points(points, 0.0)
        if path.length_m < 1e-3:
            assert got[n].tobytes() == samples[n].tobytes()
            continue
        cross_s = float(np.hypot(*np.diff(points[: cross[n] + 2], axis=0).T).sum())
        s, v, _ = stop_profile(float(speeds[n]), cross_s - YIELD_MARGIN_M, AGENT_STOP, steps=HORIZON_STEPS, brake_as_needed=True)
        want = trajectory_along(path, s, v, wrap_heading=False)
        want[:, TrajColumn.HEADING] = np.where(s <= 1e-9, samples[n, 0, TrajColumn.HEADING], want[:, TrajColumn.HEADING])
        assert got[n].tobytes() == want.tobytes(), n
    assert got[3].tobytes() == samples[3].tobytes()


def test_the_ahead_rule_asks_the_any_time_test_of_each_box_against_the_plan():
    """The "ahead on the ego's path" rule tests each conflicting agent's box now against the plan
    (``box_meets_path``): the any-time test's answer, to the bit, for boxes on the plan, beside
    it, touching its side (not an overlap), far away and unknown (NaN), on a flat map."""
    from p4p_sumo.sumo.road_levels import boxes_on_path_at_one_level, overlap_at_one_level

    x = 5e3 + np.linspace(0.0, 60.0, HORIZON_STEPS)
    plan = np.stack([x, np.full_like(x, 2e3), np.zeros_like(x), np.full_like(x, 4.5), np.full_like(x, 2.0)], axis=1)
    rng = np.random.default_rng(4)
    boxes = np.stack([5e3 + rng.uniform(-10, 70, 40), 2e3 + rng.uniform(-6, 12, 40), rng.uniform(-3, 3, 40),
                      np.full(40, 4.0), np.full(40, 1.8)], axis=1)
    boxes[0] = plan[10]  # on it
    boxes[1] = [plan[0, 0] - 30.0, plan[0, 1], 0.0, 4.0, 1.8]  # far behind
    boxes[2] = np.nan  # unknown
    # Touching the plan boxes' left sides exactly (heading 0 for all): no overlap.
    boxes[3] = [plan[0, 0], plan[0, 1] + 1.0 + 0.9, 0.0, 4.0, 1.8]
    got = boxes_on_path_at_one_level(None, plan, boxes, np.nan, np.full(40, np.nan))
    want = overlap_at_one_level(None, trajectories_overlap_any_time, plan, boxes[:, None], np.nan,
                                np.full(40, np.nan)).overlap
    np.testing.assert_array_equal(got, want)
    assert got[0] and not got[1] and not got[2] and not got[3]
    assert 0 < got.sum() < 40


def test_only_samples_near_the_plan_are_tested_and_the_answers_are_the_full_tests():
    """p4p tests only the samples whose centres come near the plan's bounding box at all; the
    answers (crossing, first step on the plan's path) are those of the any-time test of every
    sample, to the bit: samples crossing the plan, running beside it, far away, one whose box
    only just reaches the plan's bounding box, and one with unknown steps."""
    from p4p_sumo.predictors.p4p import P4PPredictor
    from p4p_sumo.sumo.road_levels import overlap_at_one_level

    rng = np.random.default_rng(8)
    t = np.linspace(0.0, 1.0, HORIZON_STEPS)
    plan = np.stack([4e3 + 60.0 * t, np.full_like(t, 900.0), np.zeros_like(t), np.full_like(t, 4.5), np.full_like(t, 2.0)],
                    axis=1)
    m = 30
    samples = np.zeros((m, HORIZON_STEPS, TRAJ_DIM))
    start = np.stack([4e3 + rng.uniform(-150, 200, m), 900.0 + rng.uniform(-150, 150, m)], axis=1)
    start[:10] = np.stack([4e3 + rng.uniform(0, 60, 10), 900.0 + rng.uniform(-20, -5, 10)], axis=1)  # crossing
    direction = rng.uniform(-np.pi, np.pi, m)
    direction[:10] = np.pi / 2
    speed = rng.uniform(0.0, 12.0, m)
    samples[..., TrajColumn.X] = start[:, :1] + np.cos(direction)[:, None] * speed[:, None] * 8.0 * t
    samples[..., TrajColumn.Y] = start[:, 1:] + np.sin(direction)[:, None] * speed[:, None] * 8.0 * t
    samples[..., TrajColumn.HEADING] = direction[:, None]
    lengths, widths = rng.uniform(3.5, 5.0, m), rng.uniform(1.6, 2.1, m)
    # Standing just clear of the plan's bounding box (by 1 cm), and with unknown steps.
    reach = 0.5 * np.hypot(4.5, 2.0) + 0.5 * np.hypot(lengths[10], widths[10])
    samples[10, :, TrajColumn.X], samples[10, :, TrajColumn.Y] = 4e3 + 30.0, 900.0 + reach + 0.01
    samples[11, 40:, :] = np.nan
    no_z = np.full(m, np.nan)
    overlap, first = P4PPredictor._samples_crossing_plan(plan, samples, lengths, widths, None, np.nan, no_z)
    want = overlap_at_one_level(None, trajectories_overlap_any_time, plan,
                                trajectory_boxes(samples, lengths, widths), np.nan, no_z)
    np.testing.assert_array_equal(overlap, want.overlap)
    np.testing.assert_array_equal(first, want.first_step_b)
    assert 0 < overlap.sum() < m and not overlap[10]
