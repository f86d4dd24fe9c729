"""Built-in predictors and loading a user's predictor by module path."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.scenario import STATE_DIM, ObjectType, StateColumn
from p4p_sumo.predictors import PREDICTORS, PredictionInput, PredictorContext, load_predictor
from p4p_sumo.predictors.constant_velocity import SPEED_MULTIPLIERS
from p4p_sumo.trajectory import HISTORY_STEPS, HORIZON_STEPS, TrajColumn


def observation(num_agents=3, ego_index=0):
    history = np.zeros((num_agents, HISTORY_STEPS, STATE_DIM))
    for a in range(num_agents):
        history[a, :, StateColumn.X] = 100.0 * a + np.arange(HISTORY_STEPS) * 0.5
        history[a, :, StateColumn.Y] = -50.0
        history[a, :, StateColumn.VX] = 5.0
        history[a, :, StateColumn.VY] = 0.0
        history[a, :, StateColumn.HEADING] = 0.0
        history[a, :, StateColumn.LENGTH] = 4.0
    valid = np.ones((num_agents, HISTORY_STEPS), dtype=bool)
    valid[2, -1] = False  # agent 2 left: not predicted
    history[2, -1] = np.nan
    return PredictionInput(
        step=20, agent_ids=np.array([10, 11, 12]), object_types=np.full(num_agents, ObjectType.VEHICLE, dtype=np.int8),
        history=history, history_valid=valid, ego_index=ego_index,
    )


def test_constant_velocity_samples():
    obs = observation()
    obs.validate()
    pred = load_predictor("cv").compute_predicted_trajectories(obs)
    pred.validate()
    assert pred.agent_ids.tolist() == [11]  # not the ego, not the agent that is gone
    x0 = obs.history[1, -1, StateColumn.X]
    # Sample k after 8 s: x0 + 5 m/s * multiplier_k * 8 s.
    assert np.allclose(pred.samples[0, :, -1, TrajColumn.X], x0 + 5.0 * SPEED_MULTIPLIERS * 8.0)
    assert np.allclose(pred.samples[0, 0, :, TrajColumn.Y], -50.0)
    assert np.allclose(pred.samples[0, :, 0, TrajColumn.SPEED], 5.0 * SPEED_MULTIPLIERS)
    assert pred.probabilities[0, 0] == pred.probabilities[0].max()
    assert np.isnan(pred.yield_probability).all()


def test_unknown_predictor_lists_the_known_ones():
    with pytest.raises(Exception, match="unknown predictor.*cv"):
        load_predictor("magic")
    with pytest.raises(Exception, match="cannot import"):
        load_predictor("no_such_module_xyz:Thing")
    with pytest.raises(Exception, match="has no Nope"):
        load_predictor("p4p_sumo.predictors.constant_velocity:Nope")


def test_user_predictor_by_module_path():
    pred = load_predictor("p4p_sumo.predictors.constant_velocity:ConstantVelocityPredictor")
    assert pred.name == "cv"


def test_log_oracle_returns_the_logged_future():
    from tests.womd_builders import make_scenario_proto
    from p4p_sumo.converters.womd_reader import decode_scenario

    scenario = decode_scenario(make_scenario_proto(invalid_steps=(25,)).SerializeToString())
    tracks = scenario.tracks
    step = 20
    hist = tracks.states[:, step - 10 : step + 1]
    obs = PredictionInput(step, tracks.ids, tracks.object_types, np.nan_to_num(hist), tracks.valid[:, step - 10 : step + 1], ego_index=2)
    oracle = PREDICTORS["log"]()
    assert oracle.is_oracle
    oracle.initialize(PredictorContext(scenario, lane_graph=None, seed=0))
    pred = oracle.compute_predicted_trajectories(obs)
    pred.validate()
    assert pred.agent_ids.tolist() == [100, 101]
    h = 3  # step 24
    assert pred.samples[0, 0, h, TrajColumn.X] == tracks.states[0, step + 1 + h, StateColumn.X]
    # Step 25 is invalid in the log: the previous state is held.
    assert pred.samples[0, 0, 4, TrajColumn.X] == pred.samples[0, 0, 3, TrajColumn.X]
    assert pred.samples.shape[2] == HORIZON_STEPS and np.isfinite(pred.samples).all()


def test_physics_predictor_follows_every_lane_route(tmp_path):
    from p4p_sumo.sumo.lane_graph import SumoLaneGraph
    from tests.sumo_nets import build_cross_net

    graph = SumoLaneGraph.from_net_file(build_cross_net(tmp_path))
    obs = observation()
    history = obs.history.copy()
    # Agent 1: eastbound on WC towards the junction at (1000, 2000), 8 m/s, lane centre y=1998.4.
    history[1, :, StateColumn.X] = 960.0 + 0.8 * np.arange(HISTORY_STEPS) - 8.0
    history[1, :, StateColumn.Y] = 1998.4
    history[1, :, StateColumn.VX], history[1, :, StateColumn.VY] = 8.0, 0.0
    # Agent 0 (not the ego here): a parked car.
    history[0, :, StateColumn.VX] = 0.0
    types = obs.object_types.copy()
    obs = PredictionInput(20, obs.agent_ids, types, history, obs.history_valid, ego_index=2)
    predictor = load_predictor("p4p-norelation")
    predictor.initialize(PredictorContext(scenario=None, lane_graph=graph, seed=0))
    pred = predictor.compute_predicted_trajectories(obs)
    pred.validate()
    assert pred.agent_ids.tolist() == [10, 11]
    parked = pred.samples[0]
    assert np.allclose(parked[..., TrajColumn.X], history[0, -1, StateColumn.X])
    ends = pred.samples[1, :, -1, :2]
    # Left (north), straight (east) and right (south) are all among the samples ...
    assert (ends[:, 1] > 2010).any() and (ends[:, 1] < 1990).any() and (np.abs(ends[:, 1] - 1998.4) < 0.5).any()
    # ... the top-1 goes straight on (the agent's heading and zero yaw rate), at constant speed.
    assert abs(ends[0, 1] - 1998.4) < 0.5 and ends[0, 0] == pytest.approx(history[1, -1, StateColumn.X] + 64.0, abs=0.5)


def test_physics_predictor_pedestrian_headings():
    obs = observation()
    types = np.full(3, ObjectType.PEDESTRIAN, dtype=np.int8)
    history = obs.history.copy()
    history[:, :, StateColumn.VX] = 1.5
    obs = PredictionInput(20, obs.agent_ids, types, history, obs.history_valid, ego_index=0)
    predictor = load_predictor("p4p-norelation")
    predictor.initialize(PredictorContext(scenario=None, lane_graph=None, seed=0))
    pred = predictor.compute_predicted_trajectories(obs)
    headings = np.degrees(pred.samples[0, :, 0, TrajColumn.HEADING])
    assert np.allclose(sorted(headings[:5]), [-20, -10, 0, 10, 20])
    assert pred.samples[0, 5, 0, TrajColumn.SPEED] == pytest.approx(0.75)


def test_model_modules_import_first_and_cv_needs_no_torch():
    import subprocess
    import sys

    first = subprocess.run([sys.executable, "-c", "import p4p_sumo.trajectory_models.predictor"], capture_output=True, text=True)
    assert first.returncode == 0, first.stderr
    code = "import sys, p4p_sumo.simulation.closed_loop; from p4p_sumo.predictors import load_predictor; load_predictor('cv'); print('torch' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "False"


def test_drive_paths_is_trajectory_along_of_each_path_to_the_bit():
    """The physics generator drives every agent's routes in one pass: each sample the same rows as
    ``trajectory_along`` of its own path at its constant speed (held at the end of a short path,
    with speed 0 there), whatever the other paths in the batch."""
    from p4p_sumo.kinematics import Path, constant_speed_profile, trajectory_along
    from p4p_sumo.predictors.physics import drive_paths

    rng = np.random.default_rng(5)
    paths = []
    for n in (2, 7, 40, 3):
        xy = 3e4 + np.cumsum(rng.uniform(-4, 6, (n, 2)), axis=0)
        paths.append(Path.from_points(xy, 1.0))
    path_of = np.array([2, 0, 2, 1, 3, 2, 1, 1, 0])
    speeds = rng.uniform(0.3, 25.0, path_of.size)
    speeds[1] = 40.0  # runs off its 2-point path early
    got = drive_paths(paths, path_of, speeds)
    for k, (p, v) in enumerate(zip(path_of, speeds)):
        path = paths[p]
        s = constant_speed_profile(np.array([v]), path.length_m)
        want = trajectory_along(path, s, np.where(s < path.length_m, v, 0.0))[0]
        np.testing.assert_array_equal(got[k], want)
    assert got[1, -1, TrajColumn.SPEED] == 0.0 and got[0, 0, TrajColumn.SPEED] == speeds[0]
    np.testing.assert_array_equal(got[1, -1, :2], paths[0].points[-1])  # held at the path's end


def test_trajectories_along_is_trajectory_along_of_each_row_to_the_bit():
    """The p4p re-timing drives its yielding samples along their own paths in one pass: any
    profile (standing, braking, past the path's end), headings unwrapped as the re-timing wants."""
    from p4p_sumo.kinematics import Path, stop_profile, AccelerationLimits, trajectory_along
    from p4p_sumo.predictors.physics import trajectories_along

    rng = np.random.default_rng(9)
    paths = [Path.from_points(-2e4 + np.cumsum(rng.uniform(-3, 5, (n, 2)), axis=0), 0.0) for n in (2, 30, 81)]
    limits = AccelerationLimits(0.0, 2.0, 4.0, 0.0)
    path_of = np.array([1, 2, 0, 2, 1])
    profiles = [stop_profile(v, stop, limits, brake_as_needed=True)[:2] for v, stop in
                [(8.0, 20.0), (0.0, 5.0), (12.0, 400.0), (15.0, 1.0), (3.0, 2.0)]]
    s, v = np.stack([p[0] for p in profiles]), np.stack([p[1] for p in profiles])
    for wrap in (False, True):
        got = trajectories_along(paths, path_of, s, v, wrap_heading=wrap)
        for row, p in enumerate(path_of):
            np.testing.assert_array_equal(got[row], trajectory_along(paths[p], s[row], v[row], wrap_heading=wrap))
    assert s[2, -1] > paths[0].length_m  # a profile past its path's end is held there


def test_trajectories_along_on_the_vertices_and_the_ends_is_np_interp_to_the_bit():
    """The one-pass interpolation against ``trajectory_along`` (np.interp per path), byte for
    byte, at arc lengths exactly on each path's vertices, at 0, at the end and past both ends."""
    from p4p_sumo.kinematics import Path, trajectory_along
    from p4p_sumo.predictors.physics import trajectories_along

    rng = np.random.default_rng(11)
    paths = [Path.from_points(7e3 + np.cumsum(rng.uniform(-2, 9, (n, 2)), axis=0), 1.0) for n in (2, 12, 80)]
    rows = []
    for path in paths:
        on_vertices = np.resize(path.s_m, HORIZON_STEPS)
        on_vertices[:4] = (0.0, -1.0, path.length_m, path.length_m + 3.0)
        rows.append(on_vertices)
    s = np.stack(rows)
    got = trajectories_along(paths, np.arange(3), s, np.ones_like(s))
    for row, path in enumerate(paths):
        assert got[row].tobytes() == trajectory_along(path, s[row], np.ones(HORIZON_STEPS)).tobytes()


def test_yaw_rates_and_motion_headings_of_all_agents_at_once_are_the_per_agent_ones():
    """The physics generator's batched yaw rates and motion headings against the per-agent rules
    (``motion_heading``; the yaw rate written out), to the bit, on histories with gaps, a
    last step missing, one valid step, none, a creeping agent and wrapped headings."""
    from p4p_sumo.predictors.physics import _yaw_rates
    from p4p_sumo.scenario import STATE_DIM, STEP_S, StateColumn, normalize_angle
    from p4p_sumo.sumo.lane_graph import motion_heading, motion_headings

    rng = np.random.default_rng(3)
    n, steps = 40, 11
    history = np.zeros((n, steps, STATE_DIM))
    history[..., StateColumn.X] = np.cumsum(rng.normal(size=(n, steps)) * 2.0, axis=1)
    history[..., StateColumn.Y] = np.cumsum(rng.normal(size=(n, steps)) * 2.0, axis=1)
    history[..., StateColumn.HEADING] = rng.uniform(-4.7, 10.2, size=(n, steps))
    history[5, :, :2] = 0.01 * np.arange(steps)[:, None]  # creeping: less than 1 m in 1 s
    valid = rng.random((n, steps)) > 0.3
    valid[0], valid[1], valid[2, :-1], valid[3] = True, False, False, True
    valid[3, -1] = False

    def yaw_rate(h, ok_mask):  # the per-agent rule
        ok = np.flatnonzero(ok_mask[-6:])
        if ok.size < 2:
            return 0.0
        heading = h[-6:][ok, StateColumn.HEADING]
        return float(normalize_angle(heading[-1] - heading[0]) / ((ok[-1] - ok[0]) * STEP_S))

    got_yaw = _yaw_rates(history, valid).tolist()
    got_motion = motion_headings(history, valid)
    assert got_motion[5] is None and got_motion[1] is None and got_motion[0] is not None
    for a in range(n):
        assert np.float64(got_yaw[a]).tobytes() == np.float64(yaw_rate(history[a], valid[a])).tobytes()
        want = motion_heading(history[a], valid[a])
        assert (got_motion[a] is None) == (want is None)
        assert want is None or np.float64(got_motion[a]).tobytes() == np.float64(want).tobytes()


def test_route_lane_paths_are_from_points_of_the_route_polylines_to_the_bit(tmp_path):
    """The physics generator's route paths, measured by the lane graph as it cuts them, against
    ``Path.from_points`` of ``route_polylines`` (every route out of a lane of the cross net,
    from its start, a point inside and its very end)."""
    from p4p_sumo.kinematics import Path
    from p4p_sumo.predictors.physics import route_lane_paths
    from p4p_sumo.sumo.lane_graph import SumoLaneGraph
    from tests.sumo_nets import build_cross_net

    graph = SumoLaneGraph.from_net_file(build_cross_net(tmp_path))
    checked = 0
    for lane in range(len(graph.lane_ids)):
        length = float(graph.cum_length[lane][-1])
        for start_s in (0.0, 0.37 * length, length):
            routes = graph.routes_from(lane, start_s, 150.0, max_routes=12)
            want = [(r, Path.from_points(p, 1.0)) for r, p in zip(routes, graph.route_polylines(routes, start_s))]
            want = [(r, p) for r, p in want if not p.length_m < 0.5]
            got = route_lane_paths(graph, routes, start_s)
            assert [r for r, _ in got] == [r for r, _ in want]
            for (_, g), (_, w) in zip(got, want):
                assert g.points.tobytes() == w.points.tobytes() and g.s_m.tobytes() == w.s_m.tobytes()
                assert g.speed_limit_mps.tobytes() == w.speed_limit_mps.tobytes()
                checked += 1
    assert checked > 20
