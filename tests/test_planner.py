"""The P4P planner on a real netconvert network: route choice, nominal plan, revision."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.scenario import STATE_DIM, StateColumn
from p4p_sumo.sumo.lane_graph import SumoLaneGraph
from p4p_sumo.planner.config import PRESETS, PlannerConfig
from p4p_sumo.planner.p4p_planner import NoRouteError, P4PPlanner
from p4p_sumo.kinematics import Path, cubic_bezier, nominal_profile, stop_profile
from p4p_sumo.predictors.base import Prediction
from p4p_sumo.trajectory import HORIZON_STEPS, NUM_SAMPLES, TRAJ_DIM, TrajColumn
from tests.sumo_nets import build_cross_net


@pytest.fixture(scope="module")
def graph(tmp_path_factory):
    return SumoLaneGraph.from_net_file(build_cross_net(tmp_path_factory.mktemp("net")))


def ego_state(x, y, heading, speed):
    s = np.zeros(STATE_DIM)
    s[StateColumn.X], s[StateColumn.Y], s[StateColumn.HEADING] = x, y, heading
    s[StateColumn.VX], s[StateColumn.VY] = speed * np.cos(heading), speed * np.sin(heading)
    s[StateColumn.LENGTH], s[StateColumn.WIDTH] = 4.5, 2.0
    return s


def test_lane_graph_successors_go_through_internal_lanes(graph):
    wc = graph.index["WC_0"]
    assert all(graph.is_internal[i] for i in graph.successors[wc])
    targets = {graph.lane_ids[graph.successors[i][0]] for i in graph.successors[wc]}
    assert targets == {"CN_0", "CE_0", "CS_0"}
    routes = graph.routes_from(wc, 0.0, 150.0)
    assert {tuple(graph.route_edges(r)) for r in routes} == {("WC", "CN"), ("WC", "CE"), ("WC", "CS")}


def test_lane_match_is_heading_compatible(graph):
    # Both directions of the west arm are near y=2000; heading picks the eastbound lane.
    east = graph.match(np.array([950.0, 1998.4]), 0.0)
    west = graph.match(np.array([950.0, 2001.6]), np.pi)
    assert graph.lane_ids[east[0].lane] == "WC_0" and graph.lane_ids[west[0].lane] == "CW_0"


@pytest.mark.parametrize("goal, edges", [((1000.0 - 1.6, 2080.0), ["WC", "CN"]), ((1000.0 + 1.6, 1920.0), ["WC", "CS"])])
def test_route_passes_the_goal(graph, goal, edges):
    planner = P4PPlanner(graph, PRESETS["paper-literal"], 4.5, 2.0, np.array(goal), seed=0)
    assert planner.start(ego_state(920.0, 1998.4, 0.0, 8.0)) == edges
    assert planner.passes_goal


def test_route_without_goal_is_seeded_random(graph):
    picks = set()
    for seed in range(6):
        p = P4PPlanner(graph, PRESETS["paper-literal"], 4.5, 2.0, np.array([0.0, 0.0]), seed=seed)
        picks.add(tuple(p.start(ego_state(920.0, 1998.4, 0.0, 8.0))))
        again = P4PPlanner(graph, PRESETS["paper-literal"], 4.5, 2.0, np.array([0.0, 0.0]), seed=seed)
        assert tuple(again.start(ego_state(920.0, 1998.4, 0.0, 8.0))) in picks
    assert len(picks) >= 2


def test_no_lane_is_a_clear_error(graph):
    planner = P4PPlanner(graph, PRESETS["paper-literal"], 4.5, 2.0, np.array([0.0, 0.0]))
    with pytest.raises(NoRouteError, match="no heading-compatible lane"):
        planner.start(ego_state(500.0, 500.0, 0.0, 5.0))


def test_nominal_profile_accelerates_and_stops_at_the_end():
    cfg = PRESETS["paper-literal"]
    path = Path.from_points(np.array([[0.0, 0.0], [200.0, 0.0]]), 10.0)
    s, v = nominal_profile(5.0, path, cfg.acceleration_limits)
    assert v[0] == pytest.approx(5.03) and v[-1] == pytest.approx(5.0 + 0.3 * 8.0)
    short = Path.from_points(np.array([[0.0, 0.0], [10.0, 0.0]]), 10.0)
    s, v = nominal_profile(5.0, short, cfg.acceleration_limits)
    assert s.max() <= 10.0 + 1e-9 and v[-1] < 0.5


def test_stop_profile_stops_before_the_point():
    cfg = PRESETS["paper-literal"]
    s, v, emergency = stop_profile(5.0, 30.0, cfg.acceleration_limits, steps=120)
    assert not emergency and s[-1] <= 30.0 + 1e-9 and s[-1] > 29.0 and v[-1] == 0.0
    assert v[0] == 5.0  # holds its speed until the braking point ...
    assert np.all(np.diff(v) >= -cfg.decel_mps2 * 0.1 - 1e-9)  # ... then brakes at a_dec
    s, v, emergency = stop_profile(5.0, 1.0, cfg.acceleration_limits)
    assert emergency
    assert np.all(np.diff(v) >= -cfg.emergency_decel_mps2 * 0.1 - 1e-9)  # never harder than a_emg


def test_bezier_endpoints_and_tangents():
    p1, p2, p3, p4 = (np.array(p, float) for p in ([0, 0], [3, 0], [7, 2], [10, 2]))
    pts = cubic_bezier(p1, p2, p3, p4)
    assert np.allclose(pts[0], p1) and np.allclose(pts[-1], p4)
    d0 = pts[1] - pts[0]
    assert abs(np.arctan2(d0[1], d0[0])) < 0.1


def _prediction_standing_at(x, y, heading=np.pi / 2, length=4.5):
    samples = np.zeros((1, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM))
    samples[..., TrajColumn.X], samples[..., TrajColumn.Y], samples[..., TrajColumn.HEADING] = x, y, heading
    probs = np.full((1, NUM_SAMPLES), 1.0 / NUM_SAMPLES)
    return Prediction(np.array([77]), samples, probs), np.array([length]), np.array([2.0])


def test_planner_yields_to_a_predicted_collision(graph):
    cfg = PlannerConfig.from_preset("intersim")  # strong brakes: a clean stop
    planner = P4PPlanner(graph, cfg, 4.5, 2.0, np.array([1100.0, 1998.4]))
    state = ego_state(920.0, 1998.4, 0.0, 8.0)
    planner.start(state)
    nominal = planner.nominal_plan(state)
    assert nominal.trajectory[-1, TrajColumn.X] > 980.0  # the nominal plan drives on through x = 960
    pred, lengths, widths = _prediction_standing_at(960.0, 1998.4)
    result = planner.compute_planner_trajectory(state, nominal, pred, lengths, widths)
    assert result.revised and result.yielded_to == [77]
    front = result.plan[:, TrajColumn.X] + 2.25
    margin = cfg.stop_margin_for(4.5)
    assert front.max() <= 960.0 - 1.0 + 1e-6  # the other box's near side is at x = 959
    assert front.max() >= 959.0 - margin - 2.5  # and it stops near the margin, not far before
    assert result.plan[-1, TrajColumn.SPEED] == 0.0


def test_planner_keeps_nominal_without_conflict(graph):
    planner = P4PPlanner(graph, PRESETS["paper-literal"], 4.5, 2.0, np.array([1100.0, 1998.4]))
    state = ego_state(920.0, 1998.4, 0.0, 8.0)
    planner.start(state)
    nominal = planner.nominal_plan(state)
    pred, lengths, widths = _prediction_standing_at(960.0, 2030.0)
    result = planner.compute_planner_trajectory(state, nominal, pred, lengths, widths)
    assert not result.revised and np.array_equal(result.plan, nominal.trajectory)


def test_bezier_join_when_off_the_lane(graph):
    planner = P4PPlanner(graph, PRESETS["paper-literal"], 4.5, 2.0, np.array([1100.0, 1998.4]))
    planner.start(ego_state(920.0, 1998.4, 0.0, 8.0))
    off = ego_state(925.0, 1997.0, 0.15, 8.0)  # 1.4 m right of the lane, turned left
    plan = planner.nominal_plan(off).trajectory
    ys = plan[:, TrajColumn.Y]
    assert abs(ys[-1] - 1998.4) < 0.05  # back on the lane centre
    assert np.all(np.abs(np.diff(plan[:, TrajColumn.HEADING])) < 0.1)  # smooth, no kink


def test_config_overrides_and_errors(tmp_path):
    assert PlannerConfig.from_preset("default", decel_mps2=2.0).decel_mps2 == 2.0
    with pytest.raises(Exception, match="unknown preset"):
        PlannerConfig.from_preset("fast")
    with pytest.raises(Exception, match="planner option nope"):
        PlannerConfig.from_preset("default", nope=1)
    f = tmp_path / "p.json"
    f.write_text('{"accel_mps2": 1.0}')
    assert PlannerConfig.from_file(f, "intersim").accel_mps2 == 1.0


@pytest.fixture(scope="module")
def tls_graph(tmp_path_factory):
    return SumoLaneGraph.from_net_file(build_cross_net(tmp_path_factory.mktemp("tlsnet"), traffic_light=True))


def _signal_planner(graph, **overrides):
    planner = P4PPlanner(graph, PlannerConfig.from_preset("intersim", **overrides), 4.5, 2.0, np.array([1100.0, 1998.4]))
    state = ego_state(960.0, 1998.4, 0.0, 6.0)
    planner.start(state)
    return planner, state


def test_red_link_stops_the_nominal_plan(tls_graph):
    tls_id = next(iter({t for t, _ in tls_graph.link_signal.values()}))
    num_links = 1 + max(i for _, i in tls_graph.link_signal.values())
    planner, state = _signal_planner(tls_graph)
    red = planner.nominal_plan(state, {tls_id: "r" * num_links}).trajectory
    stop_line_x = min(s[0, 0] for lane, s in enumerate(tls_graph.shapes) if lane in tls_graph.link_signal)
    front = red[:, TrajColumn.X] + 2.25
    assert front.max() <= stop_line_x - 1.0 + 0.05  # front stops 1 m before the line
    assert red[-1, TrajColumn.SPEED] == 0.0
    green = planner.nominal_plan(state, {tls_id: "G" * num_links}).trajectory
    assert green[-1, TrajColumn.X] > 1000.0  # through the junction
    off, _ = _signal_planner(tls_graph, respect_signals=False)
    assert off.nominal_plan(state, {tls_id: "r" * num_links}).trajectory[-1, TrajColumn.X] > 1000.0


def test_a_follower_is_not_braked_for(graph):
    planner = P4PPlanner(graph, PRESETS["intersim"], 4.5, 2.0, np.array([1100.0, 1998.4]))
    state = ego_state(940.0, 1998.4, 0.0, 4.0)
    planner.start(state)
    nominal = planner.nominal_plan(state)
    # A car 8 m behind at 12 m/s on the same lane: its samples run into the ego from behind.
    samples = np.zeros((1, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM))
    t = 0.1 * np.arange(1, HORIZON_STEPS + 1)
    samples[..., TrajColumn.X] = 932.0 + 12.0 * t
    samples[..., TrajColumn.Y] = 1998.4
    samples[..., TrajColumn.SPEED] = 12.0
    pred = Prediction(np.array([5]), samples, np.full((1, NUM_SAMPLES), 1 / NUM_SAMPLES))
    assert not planner.compute_planner_trajectory(state, nominal, pred, np.array([4.5]), np.array([2.0])).revised
    strict = P4PPlanner(graph, PlannerConfig.from_preset("intersim", ignore_from_behind=False), 4.5, 2.0, np.array([1100.0, 1998.4]))
    strict.start(state)
    nominal = strict.nominal_plan(state)
    assert strict.compute_planner_trajectory(state, nominal, pred, np.array([4.5]), np.array([2.0])).revised


def test_stop_sign_stops_once_then_goes(tmp_path):
    graph = SumoLaneGraph.from_net_file(build_cross_net(tmp_path, node_type="allway_stop"))
    assert graph.stop_links
    planner = P4PPlanner(graph, PlannerConfig.from_preset("intersim"), 4.5, 2.0, np.array([1100.0, 1998.4]))
    approach = ego_state(960.0, 1998.4, 0.0, 6.0)
    planner.start(approach)
    plan = planner.nominal_plan(approach).trajectory
    line_x = min(graph.shapes[lane][0, 0] for lane in graph.stop_links)
    assert plan[:, TrajColumn.X].max() + 2.25 <= line_x - 1.0 + 0.05 and plan[-1, TrajColumn.SPEED] == 0.0
    # Standing at the line: the stop is made, the next plan crosses the junction.
    stopped = ego_state(plan[-1, TrajColumn.X], 1998.4, 0.0, 0.0)
    planner.nominal_plan(stopped)
    assert planner.nominal_plan(stopped).trajectory[-1, TrajColumn.X] > 1000.0
    off = P4PPlanner(graph, PlannerConfig.from_preset("intersim", respect_stop_signs=False), 4.5, 2.0, np.array([1100.0, 1998.4]))
    off.start(approach)
    assert off.nominal_plan(approach).trajectory[-1, TrajColumn.X] > 1000.0


def test_a_standing_ego_at_its_route_end_keeps_its_heading(graph):
    """At the end of its route the remaining path is a point; the plan there must keep the
    ego's heading (it was 0, east: a northbound ego turned its box 90 deg when it stopped)."""
    planner = P4PPlanner(graph, PRESETS["default"], 4.5, 2.0, np.array([1000.0 - 1.6, 2080.0]))
    assert planner.start(ego_state(920.0, 1998.4, 0.0, 8.0)) == ["WC", "CN"]
    route = planner.route_path
    for s_m in np.arange(0.0, route.length_m, 4.0):  # drive up to the end (progress is bounded per step)
        x, y = route.xy_at(np.array([s_m]))[0]
        planner.nominal_plan(ego_state(x, y, float(route.heading_at(np.array([s_m]))[0]), 8.0))
    end_xy = route.xy_at(np.array([route.length_m]))[0]
    standing = ego_state(end_xy[0], end_xy[1], np.pi / 2, 0.0)
    nominal = planner.nominal_plan(standing)
    np.testing.assert_allclose(nominal.trajectory[:, TrajColumn.X], end_xy[0])
    np.testing.assert_allclose(nominal.trajectory[:, TrajColumn.HEADING], np.pi / 2)
    pred, lengths, widths = _prediction_standing_at(end_xy[0], end_xy[1] - 3.0)
    revised = planner.compute_planner_trajectory(standing, nominal, pred, lengths, widths)
    np.testing.assert_allclose(revised.plan[:, TrajColumn.HEADING], np.pi / 2)
