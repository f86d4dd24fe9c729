"""Where the ego and the re-planned agents start, and how they are projected onto their routes
(issue 15): the start lane is the one that explains the logged state, not the one with the
shortest arc length to the goal; progress along a route is monotone and bounded ahead, so a
route that loops back past the agent is never projected onto its return leg."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.kinematics import Path
from p4p_sumo.planner.config import PRESETS
from p4p_sumo.planner.p4p_planner import P4PPlanner, RouteProgress, first_step_sideways_m, route_tracking
from p4p_sumo.scenario import STATE_DIM, StateColumn, normalize_angle
from p4p_sumo.sumo.lane_graph import SumoLaneGraph, motion_heading
from p4p_sumo.trajectory import TrajColumn
from tests.sumo_nets import build_net
from tests.test_planner import ego_state

_C40, _S40 = np.cos(np.radians(40.0)), np.sin(np.radians(40.0))


@pytest.fixture(scope="module")
def ramp_graph(tmp_path_factory):
    """A road east (W -> J, then north to G and Z) and a ramp that crosses it at 40 deg and
    reaches G by a much shorter way: beside the road, the ramp lane is 2-3.5 m from a car on the
    road and its route to a goal beyond G is 45 m shorter."""
    nodes = {"W": (0, 0), "J": (120, 0), "G": (120, 80), "Z": (120, 200), "R0": (30, -8),
             "K": (30 + 90 * _C40, -8 + 90 * _S40)}
    edges = [("WJ", "W", "J"), ("JG", "J", "G"), ("GZ", "G", "Z"), ("RK", "R0", "K"), ("KG", "K", "G")]
    return SumoLaneGraph.from_net_file(build_net(tmp_path_factory.mktemp("ramp"), nodes, edges))


@pytest.fixture(scope="module")
def block_graph(tmp_path_factory):
    """Two-way roads round a 40 m block (A B C D) with an arm W -> A: a car on W -> A whose goal
    lies behind it on A -> W must drive round the block, and its route's return leg runs beside
    its own lane, 3.2 m away, the other way."""
    nodes = {"W": (-100, 0), "A": (0, 0), "B": (40, 0), "C": (40, 40), "D": (0, 40)}
    pairs = [("W", "A"), ("A", "B"), ("B", "C"), ("C", "D"), ("D", "A")]
    edges = [(a + b, a, b) for a, b in pairs] + [(b + a, b, a) for a, b in pairs]
    return SumoLaneGraph.from_net_file(build_net(tmp_path_factory.mktemp("block"), nodes, edges))


def test_a_neighbour_lane_at_40_deg_loses_to_the_own_lane(ramp_graph):
    g = ramp_graph
    ego = ego_state(44.0, -1.2, 0.001, 8.0)  # 0.4 m left of the road's lane centre (y = -1.6)
    matches = {g.lane_ids[m.lane]: m for m in g.match(ego[:2], 0.001, max_distance_m=4.0)}
    ramp = matches["RK_0"]  # the case: a neighbour 1.6-3.8 m away, about 40 deg off
    assert 1.6 <= ramp.distance_m <= 3.8 and abs(np.degrees(ramp.heading_error_rad) - 40.0) < 2.0
    planner = P4PPlanner(g, PRESETS["paper-literal"], 4.5, 2.0, np.array([121.6, 100.0]))
    edges = planner.start(ego)
    assert edges == ["WJ", "JG", "GZ"] and planner.passes_goal
    # The route's first state lies within 0.5 m and 10 deg of the logged state ...
    start = planner.route_path
    assert np.hypot(*(start.points[0] - ego[:2])) <= 0.5
    assert abs(np.degrees(normalize_angle(start.heading_at(np.array(0.0)) - ego[StateColumn.HEADING]))) <= 10.0
    # ... and so does the first planned state: no sideways jump at the first step.
    first = planner.nominal_plan(ego).trajectory[0]
    assert np.hypot(first[TrajColumn.X] - 44.0 - 0.8, first[TrajColumn.Y] + 1.2) <= 0.5
    assert abs(np.degrees(first[TrajColumn.HEADING])) <= 10.0


def test_the_last_second_of_motion_counts(ramp_graph):
    """Where the ramp is nearer than the road, the heading and the direction the car came from
    decide: a car that drove along the road stays on it."""
    hist = np.zeros((11, STATE_DIM))
    hist[:, StateColumn.X] = np.linspace(36.0, 44.0, 11)
    hist[:, StateColumn.Y] = -1.6
    valid = np.ones(11, dtype=bool)
    assert motion_heading(hist, valid) == pytest.approx(0.0)
    standing = hist.copy()
    standing[:, StateColumn.X] = 44.0
    assert motion_heading(standing, valid) is None
    # Where the ramp crosses the road, a logged heading 30 deg off the road (WOMD headings of
    # slow cars are noisy) alone points to the ramp; the motion along the road decides for it.
    xy, noisy = np.array([40.1, -1.2]), np.radians(30.0)
    assert ramp_graph.lane_ids[ramp_graph.start_lanes(xy, noisy)[0].lane] == "RK_0"
    assert [ramp_graph.lane_ids[m.lane] for m in ramp_graph.start_lanes(xy, noisy, 0.0)] == ["WJ_0"]


def test_a_looping_route_is_not_projected_onto_its_return_leg(block_graph):
    g = block_graph
    planner = P4PPlanner(g, PRESETS["paper-literal"], 4.5, 2.0, np.array([-60.0, 1.6]))
    edges = planner.start(ego_state(-30.0, -1.6, 0.0, 8.0))
    assert edges[0] == "WA" and edges[-1] == "AW" and planner.passes_goal  # round the block and back
    # One step later the car stands 1.8 m left of its lane, nearer the return leg (1.4 m).
    path = planner._current_path(ego_state(-29.2, 0.2, 0.0, 8.0))
    assert planner.progress.progress_s < 2.0
    headings = np.degrees(path.heading_at(np.array([0.0, 5.0, 10.0, 20.0])))
    assert np.all(np.abs(headings) < 20.0)  # on along its own lane, no U-turn


def test_route_progress_is_monotone_and_bounded_ahead(block_graph):
    planner = P4PPlanner(block_graph, PRESETS["paper-literal"], 4.5, 2.0, np.array([-60.0, 1.6]))
    planner.start(ego_state(-30.0, -1.6, 0.0, 8.0))
    progress = RouteProgress(planner.route_path, np.array([-30.0, -1.6]))
    last = 0.0
    for k in range(1, 20):  # 1 m a step, weaving towards the return leg
        xy = np.array([-30.0 + k, -1.6 + (1.9 if k % 2 else 0.0)])
        progress.advance(xy)
        assert last <= progress.progress_s <= last + np.hypot(1.0, 1.9) + 1.0
        last = progress.progress_s
    assert last == pytest.approx(19.0, abs=0.5)


def test_route_tracking_figures():
    route = Path.from_points(np.array([[0.0, 0.0], [100.0, 0.0]]), 10.0)
    states = np.zeros((40, STATE_DIM))
    states[:, StateColumn.X] = np.arange(40.0)
    states[:, StateColumn.Y] = np.where(np.arange(40) >= 30, 0.7, 0.1)
    states[30:, StateColumn.HEADING] = np.radians(25.0)  # turns 25 deg where the route is straight
    offset, turn = route_tracking(route, states, 20)
    assert offset == pytest.approx(0.7)
    assert np.degrees(turn) == pytest.approx(25.0)


def test_first_step_sideways_is_the_move_across_the_heading():
    states = np.zeros((3, STATE_DIM))
    states[:, StateColumn.HEADING] = np.radians(30.0)
    h = np.radians(30.0)
    along, across = np.array([np.cos(h), np.sin(h)]), np.array([-np.sin(h), np.cos(h)])
    states[1, [StateColumn.X, StateColumn.Y]] = 1.2 * along - 0.8 * across  # 1.2 m on, 0.8 m right
    valid = np.array([True, True, False])
    assert first_step_sideways_m(states, valid, 0) == pytest.approx(0.8)
    assert first_step_sideways_m(states, valid, 1) is None  # the next state is not valid
    assert first_step_sideways_m(states, valid, 2) is None  # no next state


def test_a_planner_start_records_the_start_lane(ramp_graph):
    planner = P4PPlanner(ramp_graph, PRESETS["default"], 4.5, 2.0, np.array([121.6, 100.0]))
    planner.start(ego_state(44.0, -1.2, 0.001, 8.0))
    assert ramp_graph.lane_ids[planner.start_match.lane] == "WJ_0"
    assert planner.start_match.distance_m == pytest.approx(0.4, abs=0.01)


@pytest.fixture(scope="module")
def two_lane_graph(tmp_path_factory):
    """A two-lane road east (lanes 3.2 m apart) into a junction where only the left lane may turn
    left (netconvert's default for a two-lane edge), towards a goal up the north arm."""
    import subprocess

    import sumolib

    d = tmp_path_factory.mktemp("two-lane")
    (d / "n.nod.xml").write_text('<nodes><node id="W" x="0" y="0"/><node id="C" x="150" y="0" type="priority"/>'
                                 '<node id="E" x="250" y="0"/><node id="N" x="150" y="100"/></nodes>')
    (d / "n.edg.xml").write_text('<edges><edge id="WC" from="W" to="C" numLanes="2" speed="13.9"/>'
                                 '<edge id="CE" from="C" to="E" numLanes="2" speed="13.9"/>'
                                 '<edge id="CN" from="C" to="N" numLanes="1" speed="13.9"/></edges>')
    (d / "n.con.xml").write_text('<connections><connection from="WC" to="CN" fromLane="1" toLane="0"/>'
                                 '<connection from="WC" to="CE" fromLane="0" toLane="0"/>'
                                 '<connection from="WC" to="CE" fromLane="1" toLane="1"/></connections>')
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", str(d / "n.nod.xml"), "-e", str(d / "n.edg.xml"),
                    "-x", str(d / "n.con.xml"), "-o", str(d / "n.net.xml"), "--no-turnarounds", "true",
                    "--offset.disable-normalization", "true", "--no-warnings", "true"], check=True, capture_output=True)
    return SumoLaneGraph.from_net_file(d / "n.net.xml")


def test_a_car_in_the_right_lane_is_not_moved_to_the_left_lane_that_reaches_the_goal(two_lane_graph):
    """Closely spaced parallel lanes (issue 15): the goal lies up a left turn only the left lane
    makes. The right lane's car (0.5 m off its centre, 5 deg towards the left lane) starts on its
    own lane; the old rule (shortest arc length to the goal among lanes within 4 m) chose the
    left lane's route (WC -> CN, checked on commit 961eac9^) and joined it with a Bezier curve: a
    lane change the logged car never made."""
    g = two_lane_graph
    right, left = g.index["WC_0"], g.index["WC_1"]
    y_right = float(g.shapes[right][0, 1])
    ego = ego_state(60.0, y_right + 0.5, np.radians(5.0), 10.0)
    assert {g.lane_ids[m.lane] for m in g.match(ego[:2], float(ego[StateColumn.HEADING]), max_distance_m=4.0)} >= {"WC_0", "WC_1"}
    planner = P4PPlanner(g, PRESETS["default"], 4.5, 2.0, np.array([148.4, 90.0]))
    edges = planner.start(ego)
    assert planner.start_match.lane == right and edges[0] == "WC"
    assert not planner.passes_goal  # the right lane cannot turn left: it drives on east
    first = planner.nominal_plan(ego).trajectory[0]
    # one step of 0.1 s at 10 m/s moves it about 1 m along, a few cm across (no jump to y_left)
    assert abs(first[TrajColumn.Y] - ego[StateColumn.Y]) < 0.15
    assert left != right


@pytest.mark.parametrize("allow_internal", [True, False])
def test_match_is_the_per_lane_projection(ramp_graph, allow_internal):
    """``SumoLaneGraph.match`` projects onto all candidate lanes in one vectorised GEOS call: the
    arc lengths, distances, heading errors and order must be those of projecting onto each lane
    with its own geometry's methods, at points on, between and off the lanes, internal lanes
    (junctions) included or not."""
    import shapely

    graph = ramp_graph
    rng = np.random.default_rng(4)
    vertices = np.concatenate(graph.shapes)
    near_lanes = vertices[rng.integers(0, len(vertices), 300)] + rng.normal(0, 2.0, (300, 2))
    checked = 0
    for xy, heading in zip(near_lanes, rng.uniform(-np.pi, np.pi, 300)):
        got = graph.match(xy, heading, max_distance_m=4.0, allow_internal=allow_internal)
        point = shapely.Point(*xy)
        want = []
        for i in graph._tree.query(point, predicate="dwithin", distance=4.0).tolist():
            if not allow_internal and graph.is_internal[i]:
                continue
            line = graph._lines[i]
            s = float(line.project(point)) if isinstance(line, shapely.LineString) else 0.0
            err = abs(float(normalize_angle(heading - graph.heading_at(i, s))))
            if err <= np.pi / 3:
                want.append((i, s, float(line.distance(point)), err))
        want.sort(key=lambda m: (m[2] + 2.0 * m[3], graph.lane_ids[m[0]]))
        assert [(m.lane, m.s_m, m.distance_m, m.heading_error_rad) for m in got] == want
        checked += len(want)
    assert checked > 50


def test_match_many_is_match_point_by_point():
    """``SumoLaneGraph.match_many`` (the physics generator's one batch of GEOS calls for all
    agents of a step) must give every point exactly ``match``'s list: lanes, arc lengths,
    distances, heading errors and order, on a converted real map (bundled scenario's network,
    junction lanes included), at points on, between and far off the lanes; and
    ``best_start_lanes`` of it must be ``start_lanes``."""
    from pathlib import Path as FilePath

    net = FilePath(__file__).resolve().parents[1] / "networks" / "09594baded13baf5" / "09594baded13baf5.net.xml"
    graph = SumoLaneGraph.from_net_file(net)
    rng = np.random.default_rng(5)
    vertices = np.concatenate(graph.shapes)
    xy = vertices[rng.integers(0, len(vertices), 400)] + rng.normal(0, 2.0, (400, 2))
    xy[::50] += 500.0  # off the map: no lane
    heading = rng.uniform(-np.pi, np.pi, 400)
    got = graph.match_many(xy, heading, max_distance_m=3.0)
    assert len(got) == 400
    for p, h, matches in zip(xy, heading, got):
        assert matches == graph.match(p, h, max_distance_m=3.0)
        moving = h + rng.normal(0, 0.3)
        assert graph.best_start_lanes(matches, moving) == graph.start_lanes(p, h, moving, max_distance_m=3.0)
    assert sum(len(m) for m in got) > 300 and sum(not m for m in got) >= 8
    assert graph.match_many(np.zeros((0, 2)), np.zeros(0)) == []


def test_route_polylines_of_one_start_lane_do_not_depend_on_the_cache(block_graph, tmp_path_factory):
    """The physics generator asks for every route out of an agent's lane each step, with the part
    after the first lane cached per route: the polylines at a new position are those of a graph
    that never saw the routes (the cached rest does not remember where on the first lane it was
    first asked), and each is the route's lane points from the start point on, no repeats."""
    g = block_graph
    lane = g.index[next(lid for lid in g.lane_ids if lid.startswith("WA"))]
    fresh_net = build_net(tmp_path_factory.mktemp("block_fresh"), {"W": (-100, 0), "A": (0, 0), "B": (40, 0), "C": (40, 40), "D": (0, 40)},
                          [(a + b, a, b) for a, b in [("W", "A"), ("A", "B"), ("B", "C"), ("C", "D"), ("D", "A")]]
                          + [(b + a, b, a) for a, b in [("W", "A"), ("A", "B"), ("B", "C"), ("C", "D"), ("D", "A")]])
    for s in (3.0, 50.0, float(g.length_m[lane]), float(g.length_m[lane]) + 0.5):
        routes = g.routes_from(lane, s, 150.0, max_routes=12)
        assert len(routes) > 1 and all(len(r) > 1 for r in routes)
        fresh = SumoLaneGraph.from_net_file(fresh_net)
        for route, poly in zip(routes, g.route_polylines(routes, s)):
            np.testing.assert_array_equal(poly, fresh.route_polyline(route, s))
            np.testing.assert_array_equal(poly[0], g.point_at(lane, s))
            assert (np.hypot(*np.diff(poly, axis=0).T) > 1e-6).all()
            lane_points = np.vstack([g.shapes[i] for i in route])
            assert all(np.isclose(lane_points, p, atol=1e-9).all(axis=1).any() for p in poly[1:])
    with pytest.raises(ValueError, match="one lane"):
        g.route_polylines([[lane], [lane + 1]], 0.0)


def test_lane_heading_is_its_segments_direction_to_the_bit(block_graph):
    """``heading_at`` (asked for every candidate lane of every agent each step) is the direction
    of the segment holding the arc length, computed from that segment alone: at vertices (the
    segment after), between them, before the start and past the end (the first and last)."""
    from p4p_sumo.scenario import wrap_angle

    g = block_graph
    for lane in range(len(g)):
        shape, cum = g.shapes[lane], g.cum_length[lane]
        for s in np.r_[cum, (cum[1:] + cum[:-1]) / 2, -2.0, cum[-1] + 5.0].tolist():
            k = min(max(int(np.searchsorted(cum, s, side="right")) - 1, 0), len(shape) - 2)
            d = shape[k + 1] - shape[k]
            assert g.heading_at(lane, s) == float(np.arctan2(d[1], d[0]))
    angles = np.r_[np.random.default_rng(3).uniform(-30, 30, 2000), -np.pi, np.pi, 0.0, 3 * np.pi, -3 * np.pi]
    wrapped = np.array([wrap_angle(a) for a in angles.tolist()])
    np.testing.assert_array_equal(wrapped, normalize_angle(angles))
    assert wrapped.min() >= -np.pi and wrapped.max() < np.pi
