"""The physics generator's per-step route paths, made from kept route tails, against the
construction they replace, to the bit.

``SumoLaneGraph.measured_route_polylines`` keeps, per (route, first-lane vertex), everything of a
route polyline after its start point (``_route_tail``) and works the start point out in plain
floats (``kinematics.interp_xy_floats``); ``physics._headings_at`` gives the two ranking headings of a path
without its heading table, and ``trajectories_along`` looks its headings up in a table of the
segments'. Each is checked here against the code it replaced, written out, on the bundled
maps' lanes (real SUMO shapes: junction lanes of many points, lanes that end where the next
begins, repeated points), at arc lengths on the vertices, between them, at and past the ends,
and non-finite ones.
"""

from __future__ import annotations

from pathlib import Path as FilePath

import numpy as np
import pytest

from p4p_sumo.kinematics import Path
from p4p_sumo.predictors.physics import _headings_at, drive_paths, route_lane_paths
from p4p_sumo.sumo.lane_graph import SumoLaneGraph
from p4p_sumo.trajectory import TrajColumn

NETWORKS = FilePath(__file__).resolve().parents[1] / "networks"
MAPS = ("344b8c549f39d0b2", "81feac7c119c82b1", "09594baded13baf5")


def _measured_route_polylines_written_out(graph: SumoLaneGraph, routes, start_s_m):
    """``measured_route_polylines`` as it was made before the tails were kept (2c02cf7)."""
    lane = routes[0][0]
    first, cum = graph.shapes[lane], graph.cum_length[lane]
    k = int(np.searchsorted(cum, start_s_m, side="right"))
    head = np.vstack([graph.point_at(lane, start_s_m), first[k:]])
    (ex, ey) = head[-1].tolist()
    out = []
    for route in routes:
        poly = head
        if len(route) > 1:
            start_xy, rest = graph._route_rest(tuple(route))
            sx, sy = start_xy
            if abs(ex - sx) <= 1e-6 + 1e-5 * abs(sx) and abs(ey - sy) <= 1e-6 + 1e-5 * abs(sy):
                rest = rest[1:]
            poly = np.concatenate([head, rest])
        step = poly[1:] - poly[:-1]
        segment = np.hypot(step[:, 0], step[:, 1])
        long = segment > 1e-6
        if long.all():
            out.append((poly if poly is not head else head.copy(), segment))
        else:
            out.append((poly[np.concatenate([[True], long])], None))
    return out


def _start_arc_lengths(graph: SumoLaneGraph, lane: int, rng) -> list[float]:
    cum = graph.cum_length[lane]
    length = float(cum[-1])
    between = (cum[:-1] + cum[1:]) / 2 if len(cum) > 1 else cum
    return ([0.0, -0.0, length, length + 0.5, -1.0, np.nan, np.inf, -np.inf, np.nextafter(length, 0.0)]
            + cum.tolist() + between.tolist() + rng.uniform(0.0, max(length, 1e-3), 4).tolist())


@pytest.fixture(scope="module", params=MAPS)
def graph(request) -> SumoLaneGraph:
    return SumoLaneGraph.from_net_file(NETWORKS / request.param / f"{request.param}.net.xml")


def test_route_polylines_from_kept_tails_are_the_old_construction_to_the_bit(graph):
    """Every route out of every lane, from many start points, asked twice (the second time from
    the kept tails): the same points and segment lengths, bit for bit, the same None where a
    point is dropped, and a new array each time (a caller may not write into the kept tail)."""
    rng = np.random.default_rng(4)
    checked = dropped = 0
    for lane in range(len(graph.lane_ids)):
        for start_s in _start_arc_lengths(graph, lane, rng):
            reach_from = min(max(start_s, 0.0), float(graph.length_m[lane])) if np.isfinite(start_s) else 0.0
            routes = graph.routes_from(lane, reach_from, 120.0, max_routes=12)
            want = _measured_route_polylines_written_out(graph, routes, start_s)
            for _ in range(2):
                got = graph.measured_route_polylines(routes, start_s)
                assert len(got) == len(want)
                for (gp, gs), (wp, ws) in zip(got, want):
                    assert gp.tobytes() == wp.tobytes() and gp.shape == wp.shape
                    assert (gs is None) == (ws is None)
                    assert gs is None or gs.tobytes() == ws.tobytes()
                    assert gp.flags.writeable and (gs is None or gs.flags.writeable)
                    dropped += gs is None
                    checked += 1
            got[0][0][0] = 1e9  # written by a caller: the next answer is not
            again = graph.measured_route_polylines(routes, start_s)
            assert again[0][0].tobytes() == want[0][0].tobytes()
    assert checked > 500 and len(graph._tail_cache) > 10


def test_ranking_headings_are_the_paths_heading_at_to_the_bit(graph):
    """``_headings_at`` of the route paths (and of paths through their points in reverse)
    against ``Path.heading_at``, at the ranking's arc lengths, on the vertices and the ends."""
    rng = np.random.default_rng(8)
    checked = 0
    for lane in range(len(graph.lane_ids)):
        start_s = float(rng.uniform(0.0, float(graph.length_m[lane])))
        routes = graph.routes_from(lane, start_s, 100.0, max_routes=12)
        for _, path in route_lane_paths(graph, routes, start_s):
            for p in (path, Path.from_points(path.points[::-1], 1.0)):
                probes = [0.0, -1.0, p.length_m, p.length_m + 2.0, float(p.s_m[len(p.s_m) // 2]),
                          float(rng.uniform(0.0, p.length_m))]
                for pair in zip(probes[::2], probes[1::2]):
                    want = p.heading_at(np.array(pair))
                    assert np.array(_headings_at(p, pair)).tobytes() == want.tobytes()
                    checked += 1
    assert checked > 50


def test_drive_paths_headings_from_the_segment_table_are_the_per_point_ones(graph):
    """``drive_paths`` on real route paths (many paths of one step, in mixed order): each
    sample's headings are ``normalize_angle`` of the direction of the segment holding it, made
    point by point as before, to the bit."""
    from p4p_sumo.kinematics import HEADING_LOOKAHEAD_M
    from p4p_sumo.scenario import normalize_near_range_angles
    from p4p_sumo.trajectory import HORIZON_TIMES_S

    rng = np.random.default_rng(2)
    paths = []
    for lane in rng.choice(len(graph.lane_ids), 12, replace=False).tolist():
        start_s = float(rng.uniform(0.0, float(graph.length_m[lane])))
        paths += [p for _, p in route_lane_paths(graph, graph.routes_from(lane, start_s, 100.0), start_s)]
    path_of = rng.integers(0, len(paths), 40)
    speeds = rng.uniform(0.3, 30.0, path_of.size)
    got = drive_paths(paths, path_of, speeds)
    for row, (p, v) in enumerate(zip(path_of.tolist(), speeds.tolist())):
        path = paths[p]
        s = np.minimum(v * HORIZON_TIMES_S, path.length_m)
        k = np.minimum(np.maximum(path.s_m.searchsorted(np.minimum(s + HEADING_LOOKAHEAD_M, path.length_m),
                                                        side="right") - 1, 0), len(path.points) - 2)
        want = normalize_near_range_angles(np.arctan2(path.points[k + 1, 1] - path.points[k, 1],
                                                      path.points[k + 1, 0] - path.points[k, 0]))
        assert got[row, :, TrajColumn.HEADING].tobytes() == want.tobytes()
