"""``p4p-norelation-plus``: waiting agents may start, parked ones stay, red holds, stop signs delay.

All on the 4-way cross net (junction at (1000, 2000), 100 m one-lane arms, 10 m/s limits): the
east-bound lane runs along y = 1998.4 and meets the junction at about x = 992.
"""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.predictors import PredictionInput, PredictorContext, load_predictor
from p4p_sumo.predictors.startup import (
    PULLING_AWAY_ACCELS_MPS2, RED_CHANGE_DELAYS_S, RED_STOP_GAP_M, START_ACCEL_MPS2, STOP_SIGN_DELAY_S, start_up_profile,
)
from p4p_sumo.scenario import STEP_S, ObjectType, StateColumn
from p4p_sumo.sumo.lane_graph import SumoLaneGraph
from p4p_sumo.trajectory import HISTORY_STEPS, HORIZON_TIMES_S, NUM_SAMPLES, TrajColumn
from tests.sumo_nets import build_cross_net
from tests.test_p4p_predictor import EAST_LANE_Y, NORTH_LANE_X, _history

EGO = _history(NORTH_LANE_X, 2060.0, np.pi / 2, 8.0)  # north of the junction, driving away


def _graph(tmp_path_factory, **kwargs):
    return SumoLaneGraph.from_net_file(build_cross_net(tmp_path_factory.mktemp("net"), **kwargs))


@pytest.fixture(scope="module")
def graph(tmp_path_factory):
    return _graph(tmp_path_factory)


def _predict(graph, *agents, signals=None, name="p4p-norelation-plus"):
    """Samples of ``agents`` (histories), the ego first and unpredicted."""
    history = np.stack([EGO, *agents])
    n = history.shape[0]
    obs = PredictionInput(step=10, agent_ids=np.arange(n), object_types=np.full(n, ObjectType.VEHICLE, dtype=np.int8),
                          history=history, history_valid=np.ones((n, HISTORY_STEPS), dtype=bool), ego_index=0)
    predictor = load_predictor(name)
    lookup = (lambda step: signals) if signals is not None else None
    predictor.initialize(PredictorContext(scenario=None, lane_graph=graph, seed=0, signal_states=lookup))
    prediction = predictor.compute_predicted_trajectories(obs)
    prediction.validate()
    return prediction.samples


def _travel_m(samples):
    """(N, K) distance from the first to the last point of each sample."""
    xy = samples[..., [TrajColumn.X, TrajColumn.Y]]
    return np.hypot(*(xy[:, :, -1] - xy[:, :, 0]).transpose(2, 0, 1))


def test_start_up_profile_waits_accelerates_and_holds_the_limit():
    s, v = start_up_profile(delay_s=1.0, limit_mps=6.0, length_m=1000.0)
    assert np.all(s[HORIZON_TIMES_S <= 1.0] == 0.0)
    t = 3.0  # 2 s of acceleration: 0.5 * a * t^2
    k = int(np.argmin(np.abs(HORIZON_TIMES_S - t)))
    assert s[k] == pytest.approx(0.5 * START_ACCEL_MPS2 * 2.0**2) and v[k] == pytest.approx(START_ACCEL_MPS2 * 2.0)
    assert v.max() == pytest.approx(6.0) and np.all(np.diff(s) >= 0)
    s, v = start_up_profile(0.0, 10.0, length_m=5.0)  # stops at the end of its path
    assert s.max() == pytest.approx(5.0) and v[-1] == 0.0


def test_start_up_profile_from_a_speed_keeps_accelerating():
    s, v = start_up_profile(0.0, 10.0, 1000.0, speed0_mps=1.0, accel_mps2=2.0)
    k = int(np.argmin(np.abs(HORIZON_TIMES_S - 2.0)))
    assert s[k] == pytest.approx(1.0 * 2.0 + 0.5 * 2.0 * 2.0**2) and v[k] == pytest.approx(5.0)
    assert v.max() == pytest.approx(10.0)
    s, v = start_up_profile(0.0, 5.0, 1000.0, speed0_mps=7.0)  # over the limit: it holds its speed
    assert np.allclose(v, 7.0) and s[-1] == pytest.approx(7.0 * HORIZON_TIMES_S[-1])


def test_start_up_profile_of_columns_is_each_row_s_profile_to_the_bit():
    """An agent's samples' profiles in one call (columns of delays, limits, reaches, start speeds
    and accelerations) are the bits of one call per sample: waits, ramps that reach the limit or
    not, a start over the limit, a path that ends within the horizon, and reaches of zero."""
    rng = np.random.default_rng(7)
    n = 200
    delay = rng.choice([0.0, 1.0, 2.0, 3.0, RED_CHANGE_DELAYS_S[0], 4.3], n)
    limit = rng.uniform(2.0, 16.0, n)
    length = np.where(rng.random(n) < 0.2, 0.0, rng.uniform(0.5, 120.0, n))
    speed0 = np.where(rng.random(n) < 0.5, 0.0, rng.uniform(0.3, 18.0, n))
    accel = rng.choice(PULLING_AWAY_ACCELS_MPS2, n)
    s, v = start_up_profile(delay[:, None], limit[:, None], length[:, None], speed0[:, None], accel[:, None])
    for i in range(n):
        s_i, v_i = start_up_profile(float(delay[i]), float(limit[i]), float(length[i]), float(speed0[i]), float(accel[i]))
        assert s[i].tobytes() == s_i.tobytes() and v[i].tobytes() == v_i.tobytes()
    one_speed = start_up_profile(delay[:, None], limit[:, None], length[:, None], 0.0, START_ACCEL_MPS2)
    for i in range(n):
        assert all(x[i].tobytes() == y.tobytes() for x, y in zip(one_speed, start_up_profile(
            float(delay[i]), float(limit[i]), float(length[i]))))


def _pulling_away(x, speed_now, gain):
    """East-bound history ending at (x, EAST_LANE_Y) whose speed rose by ``gain`` m/s over the
    last 0.5 s (linear ramp; positions integrate the speeds)."""
    h = _history(x, EAST_LANE_Y, 0.0, 0.0)
    speeds = np.clip(speed_now - gain * (1.0 - np.arange(h.shape[0]) / (h.shape[0] - 1)) * 2.0, 0.0, None)
    xs = x - np.concatenate([np.cumsum((speeds[::-1] * STEP_S))[::-1][1:], [0.0]])
    h[:, StateColumn.X], h[:, StateColumn.VX] = xs, speeds
    return h


def test_a_car_pulling_away_keeps_accelerating_and_keeps_its_constant_speed_top1(graph):
    """Queue head starting at the stop line at 1.2 m/s (it was at 0.2 m/s 0.5 s ago): the paper's
    rule keeps it under 15 m in 8 s; its samples 1-5 accelerate through the junction. A car as
    slow that is not gaining speed keeps the paper's six samples."""
    going = _pulling_away(986.0, 1.2, 1.0)
    samples, paper = _predict(graph, going)[0], _predict(graph, going, name="p4p-norelation")[0]
    assert np.array_equal(samples[0], paper[0])  # top-1: the paper's sample
    assert _travel_m(paper[None]).max() < 15.0
    assert np.all(_travel_m(samples[None])[0, 1:] > 30.0)
    assert len(PULLING_AWAY_ACCELS_MPS2) >= 2
    steady = _history(986.0, EAST_LANE_Y, 0.0, 1.2)
    assert np.array_equal(_predict(graph, steady), _predict(graph, steady, name="p4p-norelation"))


def test_a_car_pulling_away_has_only_its_top1_driven_by_the_physics_rule(graph, monkeypatch):
    """Its samples 1-5 are the start-up generator's: the physics rule drives only its top-1 (six
    samples for a car going steadily), and both cars' samples stay the paper's where kept."""
    import p4p_sumo.predictors.physics as physics

    driven = []
    drive = physics.drive_paths
    monkeypatch.setattr(physics, "drive_paths", lambda paths, of, v: driven.append(len(of)) or drive(paths, of, v))
    going, steady = _pulling_away(986.0, 1.2, 1.0), _history(960.0, EAST_LANE_Y, 0.0, 1.2)
    samples = _predict(graph, going, steady)
    assert driven == [1 + 6]
    paper = _predict(graph, going, steady, name="p4p-norelation")
    assert np.array_equal(samples[0, 0], paper[0, 0]) and np.array_equal(samples[1], paper[1])
    assert np.all(_travel_m(samples[None, 0])[0, 1:] > 30.0)


def test_a_car_waiting_at_the_stop_line_may_start_and_keeps_a_static_top1(graph):
    samples = _predict(graph, _history(988.0, EAST_LANE_Y, 0.0, 0.0))[0]
    travel = _travel_m(samples[None])[0]
    assert travel[0] == 0.0  # top-1: it stays
    assert np.all(travel[1:] > 20.0)  # the others drive off through the junction
    # Without the start-up rule, the paper's generator keeps all six static.
    assert np.all(_travel_m(_predict(graph, _history(988.0, EAST_LANE_Y, 0.0, 0.0), name="p4p-norelation")) == 0.0)


def test_a_parked_car_stays(graph):
    alone = _history(930.0, EAST_LANE_Y, 0.0, 0.0)  # 60 m from the stop line, no lead, never moved
    kerb = _history(988.0, EAST_LANE_Y - 2.5, 0.0, 0.0)  # at the stop line but off the lane centre
    assert np.all(_travel_m(_predict(graph, alone, kerb)) == 0.0)


def test_a_queued_car_and_one_that_just_stopped_may_start(graph):
    queued = _history(930.0, EAST_LANE_Y, 0.0, 0.0)
    lead = _history(940.0, EAST_LANE_Y, 0.0, 0.0)
    samples = _predict(graph, queued, lead)
    # The queued car (a car stands 10 m ahead) starts, one route with delays 0 .. 4 s.
    assert np.all(_travel_m(samples)[0, 1:] > 10.0) and _travel_m(samples)[0, 0] == 0.0
    just_stopped = _history(930.0, EAST_LANE_Y, 0.0, 0.0)
    just_stopped[:5, StateColumn.VX] = 3.0  # it drove at 3 m/s half a second ago
    assert np.all(_travel_m(_predict(graph, just_stopped))[0, 1:] > 10.0)


def test_a_red_light_holds_the_car_and_a_green_one_lets_it_go(tmp_path_factory):
    tls = _graph(tmp_path_factory, traffic_light=True)
    waiting = _history(988.0, EAST_LANE_Y, 0.0, 0.0)
    (tls_id,) = {tid for tid, _ in tls.link_signal.values()}
    links = 1 + max(i for _, i in tls.link_signal.values())
    red, green = {tls_id: "r" * links}, {tls_id: "G" * links}
    held = _predict(tls, waiting, signals=red)[0]
    # Held samples close up to RED_STOP_GAP_M before the link (the junction lane starts at
    # x = 992.8), no more; the others (the light may change) wait at least RED_CHANGE_DELAYS_S[0].
    before_line = held[..., TrajColumn.X].max(axis=1) + 2.25 <= 992.8 - RED_STOP_GAP_M + 1e-6
    first = HORIZON_TIMES_S <= RED_CHANGE_DELAYS_S[0]
    waits = np.all(held[:, first, TrajColumn.X] == held[:, :1, TrajColumn.X], axis=1)
    assert np.all(before_line | waits)
    assert before_line.sum() >= 3 and (~before_line).sum() >= 1  # top-1 and most stay, one hedges
    assert _travel_m(held[None])[0, 0] == 0.0
    assert np.all(_travel_m(_predict(tls, waiting, signals=green))[0, 1:] > 20.0)


def test_a_red_light_holds_the_cars_queued_behind_the_head_too(tmp_path_factory):
    """The third car of a queue at a red light, 20 m behind the head: it may close up, but no
    sample's front passes the stop line (the old rule held only cars within 8 m of the line, so
    this one "started" through the red, and an ego waiting beside such a queue never went)."""
    tls = _graph(tmp_path_factory, traffic_light=True)
    (tls_id,) = {tid for tid, _ in tls.link_signal.values()}
    links = 1 + max(i for _, i in tls.link_signal.values())
    head, second, third = (_history(x, EAST_LANE_Y, 0.0, 0.0) for x in (988.0, 981.0, 968.0))
    samples = _predict(tls, head, second, third, signals={tls_id: "r" * links})
    stop_line_x = 992.0
    front_x = samples[..., TrajColumn.X].max(axis=2) + 2.25
    first = HORIZON_TIMES_S <= RED_CHANGE_DELAYS_S[0]
    waits = np.all(samples[:, :, first, TrajColumn.X] == samples[:, :, :1, TrajColumn.X], axis=2)
    assert np.all((front_x <= stop_line_x) | waits)  # held, or waiting for the light to change
    closes_up = (front_x[2] <= stop_line_x) & (_travel_m(samples[2:3])[0] > 5.0)
    assert closes_up.any()  # the third car closes up towards the line
    green = _predict(tls, head, second, third, signals={tls_id: "G" * links})
    assert np.all(_travel_m(green[2:3])[0, 1:] > 20.0)


def test_a_stop_sign_delays_the_start(tmp_path_factory):
    stop = _graph(tmp_path_factory, node_type="allway_stop")
    samples = _predict(stop, _history(988.0, EAST_LANE_Y, 0.0, 0.0))[0]
    moved = np.hypot(*(samples[:, :, :2] - samples[:, :1, :2]).transpose(2, 0, 1))  # (K, H)
    first_move_s = HORIZON_TIMES_S[np.argmax(moved[1:] > 1e-9, axis=1)]
    assert np.all(first_move_s > STOP_SIGN_DELAY_S) and np.all(moved[1:, -1] > 10.0)


def test_p4p_plus_uses_the_start_up_generator(graph):
    samples = _predict(graph, _history(988.0, EAST_LANE_Y, 0.0, 0.0), name="p4p-plus")
    assert np.all(_travel_m(samples)[0, 1:] > 20.0)


# -- giving way to the ego (junction rules between the waiting agent and the ego's nominal plan) --

def _ego_nominal(graph, start_xy, heading, speed_mps, goal_xy, signals):
    """The ego's nominal plan from the P4P planner (default preset) and its history."""
    from p4p_sumo.planner.config import PRESETS
    from p4p_sumo.planner.p4p_planner import P4PPlanner
    from tests.test_planner import ego_state

    state = ego_state(*start_xy, heading, speed_mps)
    planner = P4PPlanner(graph, PRESETS["default"], 4.5, 2.0, np.array(goal_xy))
    planner.start(state)
    return planner.nominal_plan(state, signals).trajectory, _history(*start_xy, heading, speed_mps)


def _predict_beside_ego(graph, agent, ego_history, ego_plan, signals):
    history = np.stack([ego_history, agent])
    obs = PredictionInput(step=10, agent_ids=np.arange(2), object_types=np.full(2, ObjectType.VEHICLE, dtype=np.int8),
                          history=history, history_valid=np.ones((2, HISTORY_STEPS), dtype=bool), ego_index=0,
                          ego_nominal_plan=ego_plan)
    predictor = load_predictor("p4p-norelation-plus")
    predictor.initialize(PredictorContext(scenario=None, lane_graph=graph, seed=0, signal_states=lambda step: signals))
    prediction = predictor.compute_predicted_trajectories(obs)
    prediction.validate()
    return prediction.samples[0]


def _hits_the_plan_at_the_same_time(samples, plan):
    from p4p_sumo.geometry import trajectories_overlap_same_time
    from p4p_sumo.trajectory import trajectory_boxes

    return trajectories_overlap_same_time(trajectory_boxes(plan, 4.5, 2.0), trajectory_boxes(samples, 4.5, 2.0)).overlap


def _signals(graph, char):
    (tls_id,) = {tid for tid, _ in graph.link_signal.values()}
    return tls_id, [char] * (1 + max(i for _, i in graph.link_signal.values()))


def _left_turner_scene(tmp_path_factory):
    """A car waiting at a permissive green to turn left (W -> N), the ego coming the other way
    (E -> W): the signalised net, its signals, the ego's nominal plan and history, the car's history."""
    tls = _graph(tmp_path_factory, traffic_light=True)
    tls_id, states = _signals(tls, "g")
    signals = {tls_id: "".join(states)}
    plan, ego_history = _ego_nominal(tls, (1030.0, 2001.6), np.pi, 8.0, (920.0, 2001.6), signals)
    return tls, signals, plan, ego_history, _history(988.0, EAST_LANE_Y, 0.0, 0.0)


def test_a_left_turner_waits_for_the_oncoming_ego_then_turns_behind_it(tmp_path_factory):
    """A car waiting to turn left (W -> N) at a permissive green, the ego coming the other way
    (E -> W) on the same green: by the junction's rules the car gives way. Its start-up samples
    hold before the crossing or turn once the ego's nominal plan has cleared it, so none meets
    the plan at the same time (the old samples started at once, and a planner fed by them
    stopped for a car that waited for it: a deadlock, d33591923de135da), and one still turns
    across the ego's path (the conflict stays visible to recall)."""
    tls = _graph(tmp_path_factory, traffic_light=True)
    tls_id, states = _signals(tls, "g")  # both permissive, as the converter writes them
    signals = {tls_id: "".join(states)}
    plan, ego_history = _ego_nominal(tls, (1030.0, 2001.6), np.pi, 8.0, (920.0, 2001.6), signals)
    samples = _predict_beside_ego(tls, _history(988.0, EAST_LANE_Y, 0.0, 0.0), ego_history, plan, signals)
    assert not _hits_the_plan_at_the_same_time(samples, plan).any()
    crossed = samples[1:, :, TrajColumn.Y] > 2003.0  # (K-1, H): across the ego's lane, northwards
    assert crossed.any()
    plan_past_s = HORIZON_TIMES_S[np.argmax(plan[:, TrajColumn.X] < 990.0)]  # the ego is past the left turn
    assert HORIZON_TIMES_S[np.argmax(crossed[crossed.any(axis=1)], axis=1)].min() > plan_past_s
    from p4p_sumo.geometry import trajectories_overlap_any_time
    from p4p_sumo.trajectory import trajectory_boxes

    assert trajectories_overlap_any_time(trajectory_boxes(plan, 4.5, 2.0),
                                         trajectory_boxes(samples[1:], 4.5, 2.0)).overlap.any()  # recall sees it


def test_an_oncoming_through_car_does_not_wait_for_an_ego_turning_left(tmp_path_factory):
    """The other way round: the ego turns left (W -> N) across a through car waiting at the
    oncoming stop line (E -> W); the ego gives way there, so the car's through samples start at
    once and meet the ego's plan (it is shown the conflict it must give way to)."""
    tls = _graph(tmp_path_factory, traffic_light=True)
    tls_id, states = _signals(tls, "g")
    signals = {tls_id: "".join(states)}
    plan, ego_history = _ego_nominal(tls, (970.0, EAST_LANE_Y), 0.0, 8.0, (NORTH_LANE_X, 2080.0), signals)
    car = _history(1012.0, 2001.6, np.pi, 0.0)
    samples = _predict_beside_ego(tls, car, ego_history, plan, signals)
    through = samples[1:, -1, TrajColumn.X] < 975.0
    assert through.any() and np.all(_travel_m(samples[None])[0, 1:][through] > 30.0)
    assert _hits_the_plan_at_the_same_time(samples[1:][through], plan).any()


def test_a_red_turns_green_only_after_the_ego_on_its_green_has_cleared(tmp_path_factory):
    """A car at a red (W -> E), the ego crossing (S -> N) on the green it has now: the samples
    that hedge on the light changing start no earlier than the ego's nominal plan has cleared
    the crossing, plus a gap (they used to start after a fixed 2 s and met the ego's plan)."""
    from p4p_sumo.predictors.startup import GIVE_WAY_AFTER_S

    tls = _graph(tmp_path_factory, traffic_light=True)
    tls_id, states = _signals(tls, "r")
    for link, (_, index) in tls.link_signal.items():
        if tls.lane_ids[tls.successors[link][0]].startswith("CN"):
            states[index] = "G"
    signals = {tls_id: "".join(states)}
    plan, ego_history = _ego_nominal(tls, (NORTH_LANE_X, 1950.0), np.pi / 2, 8.0, (NORTH_LANE_X, 2080.0), signals)
    samples = _predict_beside_ego(tls, _history(988.0, EAST_LANE_Y, 0.0, 0.0), ego_history, plan, signals)
    assert not _hits_the_plan_at_the_same_time(samples, plan).any()
    on_ego_lane = samples[1:, :, TrajColumn.X] >= NORTH_LANE_X - 2.0  # (K-1, H): its centre in the ego's lane
    passers = on_ego_lane.any(axis=1)
    assert passers.any()  # some sample still goes through once the light has changed
    cleared_s = HORIZON_TIMES_S[np.argmax(plan[:, TrajColumn.Y] - 2.25 > 2000.0 + 2.0)]  # ego's rear past the lane
    assert HORIZON_TIMES_S[np.argmax(on_ego_lane[passers], axis=1)].min() >= cleared_s + GIVE_WAY_AFTER_S - 0.5


@pytest.mark.parametrize("num_points, num_steps", [(37, 80), (8, 5), (1, 1), (0, 4)])
def test_within_reach_is_the_dense_distance_test(num_points, num_steps):
    """The giving-way rule's "does the plan come within reach of the path" measures only blocks
    of points that can be within reach: the same answer as every distance, pairs exactly at the
    reach (far from the origin) included."""
    from p4p_sumo.predictors.startup import within_reach

    rng = np.random.default_rng(num_points)
    path = 5e4 + np.cumsum(rng.uniform(-0.5, 1.0, (num_points, 2)), axis=0)
    plan = 5e4 + np.cumsum(rng.uniform(-0.2, 1.5, (num_steps, 2)), axis=0)
    reach = 2.3
    if num_points and num_steps:
        plan[0] = path[-1] + [reach, 0.0]  # exactly at the reach
    gap = path[:, None, :] - plan[None, :, :]
    dense = np.hypot(gap[..., 0], gap[..., 1]) <= reach
    got = within_reach(path, plan, reach)
    np.testing.assert_array_equal(got, dense)
    if num_points > 1:
        assert got.any() and not got.all()


def test_paths_out_of_reach_of_the_plan_skip_the_distances_and_the_samples_stay(tmp_path_factory, monkeypatch):
    """The left-turner scene (the ego's plan runs E -> W, the waiting car's routes go N, W and S):
    the routes whose bounding box is out of reach of the plan's are skipped before the distance
    test (some are), and the samples are the bits the full distance test gives."""
    from p4p_sumo.predictors import startup

    tls, signals, plan, ego_history, agent = _left_turner_scene(tmp_path_factory)
    answers = []
    real = startup.out_of_reach
    monkeypatch.setattr(startup, "out_of_reach", lambda *a: answers.append(real(*a)) or answers[-1])
    skipped = _predict_beside_ego(tls, agent, ego_history, plan, signals)
    monkeypatch.setattr(startup, "out_of_reach", lambda *a: False)
    full = _predict_beside_ego(tls, agent, ego_history, plan, signals)
    assert any(answers) and not all(answers)
    assert skipped.tobytes() == full.tobytes()


def test_agents_standing_where_they_stood_keep_their_lane_and_routes_and_the_same_samples(tmp_path_factory, monkeypatch):
    """A busy scene's standing agents (a queue at a red, a parked car) stand bit for bit where
    they stood at the step before: their lane matching and route search are not redone (the
    start-up generator's biggest cost on a 97-agent scene), and every sample is the bits a fresh
    predictor gives; an agent that moved, however little, is matched again."""
    tls = _graph(tmp_path_factory, traffic_light=True)
    tls_id, states = _signals(tls, "r")
    signals = {tls_id: "".join(states)}
    ego = _history(NORTH_LANE_X, 2060.0, np.pi / 2, 8.0)
    head, queued, parked = (_history(988.0, EAST_LANE_Y, 0.0, 0.0), _history(978.0, EAST_LANE_Y, 0.0, 0.0),
                            _history(930.0, EAST_LANE_Y - 2.5, 0.0, 0.0))
    creeping = _history(968.0, EAST_LANE_Y, 0.0, 0.0)

    def observation(creep_m):
        moved = creeping.copy()
        moved[-1, StateColumn.X] += creep_m
        history = np.stack([ego, head, queued, parked, moved])
        return PredictionInput(step=10, agent_ids=np.arange(5), object_types=np.full(5, ObjectType.VEHICLE, dtype=np.int8),
                               history=history, history_valid=np.ones((5, HISTORY_STEPS), dtype=bool), ego_index=0)

    def fresh():
        predictor = load_predictor("p4p-norelation-plus")
        predictor.initialize(PredictorContext(scenario=None, lane_graph=tls, seed=0, signal_states=lambda step: signals))
        return predictor

    matched = []
    real = SumoLaneGraph.match_many
    monkeypatch.setattr(SumoLaneGraph, "match_many", lambda self, xy, *a, **k: matched.append(np.array(xy)) or real(self, xy, *a, **k))
    predictor = fresh()
    predictor.compute_predicted_trajectories(observation(0.0))
    matched.clear()
    second = predictor.compute_predicted_trajectories(observation(0.05)).samples
    # Only the car that crept on was matched again.
    assert len(matched) == 1 and matched[0].shape == (1, 2) and matched[0][0, 0] == 968.05
    assert second.tobytes() == fresh().compute_predicted_trajectories(observation(0.05)).samples.tobytes()
    assert _travel_m(second)[[0, 1, 3], 1:].max() > 1.0  # the queue may start (its samples are not all static)


def test_the_plan_links_are_matched_only_where_asked_with_the_same_samples(tmp_path_factory, monkeypatch):
    """The giving-way rule asks for the ego's junction link near the crossing only: the plan's
    steps are matched to links when asked (a few of its 80), and the samples are those from
    every step matched at once (the left turner waiting for the oncoming ego)."""
    from p4p_sumo.predictors.startup import EGO_LINK_MATCH_M, StartUpPhysicsPredictor

    tls, signals, plan, ego_history, agent = _left_turner_scene(tmp_path_factory)
    matched = []
    links_at = SumoLaneGraph.junction_links_at

    def counted(self, xy, heading_rad, max_distance_m=1.5):
        matched.append(len(xy))
        return links_at(self, xy, heading_rad, max_distance_m)

    monkeypatch.setattr(SumoLaneGraph, "junction_links_at", counted)
    asked = _predict_beside_ego(tls, agent, ego_history, plan, signals)
    every = links_at(tls, plan[:, [TrajColumn.X, TrajColumn.Y]], plan[:, TrajColumn.HEADING], EGO_LINK_MATCH_M)
    monkeypatch.setattr(StartUpPhysicsPredictor, "_ego_link_at", lambda self, plan, step: next(
        (every[j] for j in range(step, max(-1, step - 31), -2) if every[j] is not None), None))
    np.testing.assert_array_equal(asked, _predict_beside_ego(tls, agent, ego_history, plan, signals))
    assert any(link is not None for link in every) and 0 < sum(matched) < len(plan)


def test_junction_links_are_match_many_s_first_internal_lane(tmp_path_factory):
    """``junction_links_at`` matches against the junction lanes alone: for poses all over a
    signalised cross junction (on the links, on the approaches, off every lane, every heading)
    each link is the one of ``match_many``'s first internal lane, as it was."""
    tls = _graph(tmp_path_factory, traffic_light=True)
    rng = np.random.default_rng(5)
    points = np.concatenate(tls.shapes)
    xy = points[rng.integers(0, len(points), 2000)] + rng.normal(0, 1.0, (2000, 2))
    heading = rng.uniform(-np.pi, np.pi, 2000)
    want = []
    for matches in tls.match_many(xy, heading, max_distance_m=1.5):
        lane = next((m.lane for m in matches if tls.is_internal[m.lane]), None)
        want.append(None if lane is None else tls.link_start.get(lane, lane))
    got = tls.junction_links_at(xy, heading, 1.5)
    assert got == want
    assert 100 < sum(link is not None for link in got) < 1900


def test_a_still_plan_keeps_the_crossings_of_agents_standing_where_they_stood(tmp_path_factory, monkeypatch):
    """A stopped ego's nominal plan is the same bits step after step (24 of 40 steps on the busy
    uturn4 scene): the crossings of a car standing where it stood (the left turner waiting for
    the oncoming ego) are not worked out again, and the samples are the bits a fresh predictor
    gives; a changed signal state, or a moved plan, works them out again."""
    from p4p_sumo.predictors.startup import StartUpPhysicsPredictor

    tls, signals, plan, ego_history, agent = _left_turner_scene(tmp_path_factory)
    history = np.stack([ego_history, agent])
    now = {"signals": signals}

    def observation(ego_plan):
        return PredictionInput(step=10, agent_ids=np.arange(2), object_types=np.full(2, ObjectType.VEHICLE, dtype=np.int8),
                               history=history, history_valid=np.ones((2, HISTORY_STEPS), dtype=bool), ego_index=0,
                               ego_nominal_plan=ego_plan)

    def fresh():
        predictor = load_predictor("p4p-norelation-plus")
        predictor.initialize(PredictorContext(scenario=None, lane_graph=tls, seed=0, signal_states=lambda step: now["signals"]))
        return predictor

    worked_out = []
    real = StartUpPhysicsPredictor._ego_crossing_found
    monkeypatch.setattr(StartUpPhysicsPredictor, "_ego_crossing_found",
                        lambda self, *a: worked_out.append(a[1]) or real(self, *a))
    predictor = fresh()
    first = predictor.compute_predicted_trajectories(observation(plan)).samples
    asked = len(worked_out)
    assert asked > 0
    again = predictor.compute_predicted_trajectories(observation(plan.copy())).samples
    assert len(worked_out) == asked  # all kept
    assert again.tobytes() == first.tobytes()
    moved = plan.copy()
    moved[:, TrajColumn.X] -= 0.5
    predictor.compute_predicted_trajectories(observation(moved))
    assert len(worked_out) == 2 * asked
    tls_id, states = _signals(tls, "r")
    now["signals"] = {tls_id: "".join(states)}
    red = predictor.compute_predicted_trajectories(observation(moved)).samples
    assert len(worked_out) == 3 * asked
    assert red.tobytes() == fresh().compute_predicted_trajectories(observation(moved)).samples.tobytes()


def test_standing_agents_keep_their_start_up_samples_while_what_they_depend_on_holds(tmp_path_factory, monkeypatch):
    """A queue at a red stands where it stood: at the next step its start-up samples are the last
    step's, neither re-timed nor driven again, and the bits a fresh predictor gives; when the
    light turns green they are made again (and are, again, a fresh predictor's)."""
    import p4p_sumo.predictors.startup as startup

    tls = _graph(tmp_path_factory, traffic_light=True)
    tls_id, states = _signals(tls, "r")
    signals = {tls_id: "".join(states)}
    ego = _history(NORTH_LANE_X, 2060.0, np.pi / 2, 8.0)
    history = np.stack([ego, _history(988.0, EAST_LANE_Y, 0.0, 0.0), _history(978.0, EAST_LANE_Y, 0.0, 0.0)])
    obs = PredictionInput(step=10, agent_ids=np.arange(3), object_types=np.full(3, ObjectType.VEHICLE, dtype=np.int8),
                          history=history, history_valid=np.ones((3, HISTORY_STEPS), dtype=bool), ego_index=0)

    def fresh():
        predictor = load_predictor("p4p-norelation-plus")
        predictor.initialize(PredictorContext(scenario=None, lane_graph=tls, seed=0, signal_states=lambda step: dict(signals)))
        return predictor

    profiles, driven = [], []
    profile, drive = startup.start_up_profile, startup.trajectories_along
    monkeypatch.setattr(startup, "start_up_profile", lambda *a, **k: profiles.append(1) or profile(*a, **k))
    monkeypatch.setattr(startup, "trajectories_along", lambda paths, of, *a: driven.append(len(of)) or drive(paths, of, *a))
    predictor = fresh()
    first = predictor.compute_predicted_trajectories(obs).samples
    assert len(profiles) == 2 and driven == [2 * (NUM_SAMPLES - 1)]
    profiles.clear(), driven.clear()
    again = predictor.compute_predicted_trajectories(obs).samples
    assert profiles == [] and driven == [] and again.tobytes() == first.tobytes()
    signals[tls_id] = "".join(_signals(tls, "G")[1])
    green = predictor.compute_predicted_trajectories(obs).samples
    assert len(profiles) == 2 and driven == [2 * (NUM_SAMPLES - 1)]
    assert green.tobytes() != first.tobytes()
    assert green.tobytes() == fresh().compute_predicted_trajectories(obs).samples.tobytes()


@pytest.mark.parametrize("reach_m", [0.5, 1.0, 1.9999, 2.0, 2.5])
def test_out_of_reach_of_float_bounds_is_the_dense_test_all_false(reach_m):
    """The reach test takes the boxes' corners as floats ([x, y] each): True exactly where
    ``within_reach`` of the path's points and the box's points is all False (boxes 2 m apart
    on x, overlapping on y)."""
    from p4p_sumo.predictors.startup import out_of_reach, within_reach

    path = np.array([[0.0, 0.0], [1.0, 1.0]])
    box = np.array([[3.0, 0.5], [4.0, 1.5]])
    far = out_of_reach(path.min(axis=0).tolist(), path.max(axis=0).tolist(), box.min(axis=0).tolist(),
                       box.max(axis=0).tolist(), reach_m)
    assert far == (reach_m < 2.0) == (not within_reach(np.array([[1.0, 1.0]]), np.array([[3.0, 1.0]]), reach_m).any())
