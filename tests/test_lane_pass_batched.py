"""The physics generator's lane pass for every agent of a step at once, against the per-agent
constructions it replaced, to the bit, on the bundled maps' lanes (real SUMO shapes):

* ``SumoLaneGraph.best_start_lane_many``: ``best_start_lanes(match_many(...)[i], motion[i])[0]``
  (and ``_lane_headings``: ``heading_at`` of each candidate), for positions near and away from
  the lanes, headings along and across them, with and without a motion heading, NaN included;
* ``physics.route_lane_paths_many``: ``Path.from_measured_points`` / ``from_points`` of each of
  ``measured_route_polylines`` (the per-route build), from start points on, between and past
  the lane's vertices and non-finite ones;
* ``physics._standing``: the parked agents' ``_straight(x, y, heading, 0.0)``.
"""

from __future__ import annotations

from pathlib import Path as FilePath

import numpy as np
import pytest

from p4p_sumo.kinematics import Path
from p4p_sumo.predictors.physics import _standing, _straight, route_lane_paths, route_lane_paths_many
from p4p_sumo.scenario import STATE_DIM, StateColumn
from p4p_sumo.sumo.lane_graph import SumoLaneGraph

NETWORKS = FilePath(__file__).resolve().parents[1] / "networks"
MAPS = ("344b8c549f39d0b2", "81feac7c119c82b1", "58a14cb022464444", "09594baded13baf5")


@pytest.fixture(scope="module", params=MAPS)
def graph(request) -> SumoLaneGraph:
    return SumoLaneGraph.from_net_file(NETWORKS / request.param / f"{request.param}.net.xml")


def _bits(match) -> tuple | None:
    if match is None:
        return None
    return (match.lane, np.float64(match.s_m).tobytes(), np.float64(match.distance_m).tobytes(),
            np.float64(match.heading_error_rad).tobytes())


def test_lane_headings_of_many_are_heading_at_of_each_to_the_bit(graph):
    rng = np.random.default_rng(2)
    lanes = rng.integers(0, len(graph), 3000)
    s = rng.uniform(-0.5, 1.5, lanes.size) * graph.length_m[lanes]
    s[::40] = np.nan
    s[1::40] = np.inf
    s[2::40] = -np.inf
    s[3::40] = 0.0
    s[4::40] = graph.length_m[lanes[4::40]]
    for i in range(5, lanes.size, 40):  # on a vertex
        cum = graph.cum_length[lanes[i]]
        s[i] = cum[rng.integers(0, len(cum))]
    want = np.array([graph.heading_at(lane, x) for lane, x in zip(lanes.tolist(), s.tolist())])
    assert graph._lane_headings(lanes, s).tobytes() == want.tobytes()


def test_best_start_lane_of_many_is_the_per_agent_match_and_ranking_to_the_bit(graph):
    rng = np.random.default_rng(7)
    lanes = rng.integers(0, len(graph), 1500)
    s = rng.uniform(0.0, 1.0, lanes.size) * graph.length_m[lanes]
    xy = np.array([graph.point_at(lane, x) for lane, x in zip(lanes.tolist(), s.tolist())])
    xy += rng.normal(0.0, 1.2, xy.shape)
    xy[::3] = rng.uniform(xy.min(axis=0) - 3.0, xy.max(axis=0) + 3.0, xy[::3].shape)  # anywhere
    heading = np.array([graph.heading_at(lane, x) for lane, x in zip(lanes.tolist(), s.tolist())])
    heading += rng.normal(0.0, 0.6, heading.size) + 2.0 * np.pi * rng.integers(-1, 2, heading.size)
    motion = [None if u < 0.3 else float(h + rng.normal(0.0, 0.5)) for u, h in zip(rng.uniform(size=heading.size), heading)]
    motion[1] = motion[4] = float("nan")  # no order to sort by: the per-match path
    heading[7] = np.nan
    want = [(graph.best_start_lanes(matches, m) or [None])[0]
            for matches, m in zip(graph.match_many(xy, heading, max_distance_m=3.0), motion)]
    got = graph.best_start_lane_many(xy, heading, motion, max_distance_m=3.0)
    assert sum(w is not None for w in want) > 800  # most on a lane, some on none
    assert [_bits(g) for g in got] == [_bits(w) for w in want]
    assert graph.best_start_lane_many(np.empty((0, 2)), np.empty(0), []) == []


def _route_lane_paths_per_route(graph, routes, start_s_m):
    """The per-route build ``route_lane_paths`` was."""
    paths = (Path.from_points(polyline, 1.0) if segment is None else Path.from_measured_points(polyline, segment, 1.0)
             for polyline, segment in graph.measured_route_polylines(routes, start_s_m))
    return [(route, path) for route, path in zip(routes, paths) if not path.length_m < 0.5]


def test_route_lane_paths_of_many_agents_are_the_per_route_paths_to_the_bit(graph):
    rng = np.random.default_rng(5)
    starts = []
    for lane in range(len(graph)):
        length = graph.length_m[lane]
        for s in ([0.0, length, length + 1.0, -1.0, np.nan, np.inf] + graph.cum_length[lane].tolist()
                  + rng.uniform(0.0, max(length, 1e-3), 5).tolist()):
            starts.append((graph.routes_from(lane, s, float(rng.choice([2.0, 30.0, 150.0])), max_routes=12), float(s)))
    want = [_route_lane_paths_per_route(graph, routes, s) for routes, s in starts]
    got = route_lane_paths_many(graph, starts)
    assert sum(len(paths) for paths in want) > len(starts) // 2
    assert len(got) == len(want)
    for got_paths, want_paths in zip(got, want):
        assert [route for route, _ in got_paths] == [route for route, _ in want_paths]
        for (_, g), (_, w) in zip(got_paths, want_paths):
            for a, b in ((g.points, w.points), (g.s_m, w.s_m), (g.speed_limit_mps, w.speed_limit_mps)):
                assert a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()
    routes, s = starts[len(starts) // 2]
    assert [r for r, _ in route_lane_paths(graph, routes, s)] == [r for r, _ in want[len(starts) // 2]]


def test_standing_row_is_every_step_of_straight_at_speed_zero():
    rng = np.random.default_rng(3)
    state = rng.normal(0.0, 60.0, (400, STATE_DIM))
    state[:, StateColumn.HEADING] = rng.uniform(-12.0, 12.0, 400)
    specials = [0.0, -0.0, np.nan, np.inf, -np.inf, np.pi, -np.pi, np.pi / 2, 1e300, -1e-300]
    for i, v in enumerate(specials):
        state[i, StateColumn.HEADING] = v
        state[20 + i, StateColumn.X] = v
        state[40 + i, StateColumn.Y] = v
        state[60 + i, [StateColumn.X, StateColumn.HEADING]] = -0.0, v
    with np.errstate(all="ignore"):
        want = _straight(state[:, None, StateColumn.X], state[:, None, StateColumn.Y], state[:, None, StateColumn.HEADING], 0.0)
        got = np.broadcast_to(_standing(state)[:, None, None, :], want.shape)
    assert np.ascontiguousarray(got).tobytes() == want.tobytes()


TWIN_LANES_NET = """<?xml version="1.0" encoding="UTF-8"?>
<net version="1.16">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,100.00,10.00" origBoundary="0.00,0.00,100.00,10.00" projParameter="!"/>
    <edge id="b" from="j0" to="j1" priority="1">
        <lane id="b_0" index="0" speed="10.00" length="100.00" shape="0.00,0.00 50.00,0.00 100.00,0.00"/>
    </edge>
    <edge id="a" from="j0" to="j1" priority="1">
        <lane id="a_0" index="0" speed="10.00" length="100.00" shape="0.00,0.00 50.00,0.00 100.00,0.00"/>
    </edge>
    <junction id="j0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0,0"/>
    <junction id="j1" type="dead_end" x="100.00" y="0.00" incLanes="a_0 b_0" intLanes="" shape="100,0"/>
</net>
"""


def test_equally_scored_start_lanes_go_by_lane_id_as_the_sorts_did(tmp_path):
    """Two lanes of one shape score alike for every position: the sorts' tie-break, the lane id,
    picks the start lane."""
    net = tmp_path / "twin.net.xml"
    net.write_text(TWIN_LANES_NET)
    graph = SumoLaneGraph.from_net_file(net)
    xy = np.array([[30.0, 1.0], [70.0, -0.5], [99.0, 2.0]])
    heading = np.array([0.1, -0.2, 0.0])
    motion = [None, 0.3, -0.1]
    want = [graph.best_start_lanes(matches, m)[0] for matches, m in zip(graph.match_many(xy, heading), motion)]
    got = graph.best_start_lane_many(xy, heading, motion)
    assert [m.lane for m in want] == [graph.index["a_0"]] * 3
    assert [_bits(g) for g in got] == [_bits(w) for w in want]
