"""The physics generator's per-step batches against the per-agent constructions they replaced, to
the bit: the Bezier joins of every agent's routes in one vectorised build
(``join_agents_routes_with_bezier``, on a bundled map's lanes) and the pedestrian rule's samples."""

from __future__ import annotations

from pathlib import Path as FilePath

import numpy as np
import pytest

from p4p_sumo.kinematics import Path, _BezierJoin, join_agents_routes_with_bezier, join_routes_with_bezier
from p4p_sumo.predictors.physics import route_lane_paths
from tests.test_kinematics import _join_reference as _reference  # the first one-join construction

NET = FilePath(__file__).resolve().parents[1] / "networks" / "58a14cb022464444" / "58a14cb022464444.net.xml"


def _same(got: Path, want: Path) -> bool:
    return all(g.tobytes() == w.tobytes() for g, w in ((got.points, want.points), (got.s_m, want.s_m),
                                                        (got.speed_limit_mps, want.speed_limit_mps)))


@pytest.fixture(scope="module")
def agents():
    """Agents beside the lanes of the two-level bundled map, pointing off them: per agent its
    position, heading, route paths (as the physics generator cuts them) and join arc lengths."""
    from p4p_sumo.sumo.lane_graph import SumoLaneGraph

    graph = SumoLaneGraph.from_net_file(NET)
    rng = np.random.default_rng(11)
    out = []
    for lane, s in ((lane, float(rng.uniform(0.0, graph.length_m[lane])))
                    for lane in range(len(graph.lane_ids)) for _ in range(8) if graph.length_m[lane] >= 2.0):
        heading = graph.heading_at(lane, s)
        offset = rng.uniform(-1.8, 1.8)
        xy = graph.point_at(lane, s) + offset * np.array([-np.sin(heading), np.cos(heading)])
        speed = float(rng.choice([0.5, 3.0, 8.7, 14.2, 25.0]))
        routes = graph.routes_from(lane, s, speed * 8.0 + 5.0 + max(4.0, speed), max_routes=12)
        paths = [p for _, p in route_lane_paths(graph, routes, s)]
        if paths:
            join_ahead = max(4.0, speed)
            out.append((xy, heading + rng.uniform(-0.6, 0.6), paths, [min(join_ahead, p.length_m) for p in paths]))
    assert len(out) > 60
    return out


def test_all_agents_joined_at_once_are_the_one_join_construction_to_the_bit(agents):
    joined = join_agents_routes_with_bezier(np.array([a[0] for a in agents]), [a[1] for a in agents],
                                            [a[2] for a in agents], [a[3] for a in agents])
    checked = 0
    for (xy, heading, paths, join_s), got in zip(agents, joined):
        assert len(got) == len(paths)
        for lane_path, s, path in zip(paths, join_s, got):
            k = int(np.searchsorted(lane_path.s_m, s, side="right"))
            assert _same(path, _BezierJoin.build(xy, heading, lane_path, s).onto(lane_path, k))
            assert _same(path, _reference(xy, heading, lane_path, s))
            checked += 1
    assert checked > 200


def test_edge_cases_fall_back_to_the_one_join_construction(agents):
    """On the join point itself (a curve of one repeated point), a join at the path's start, on
    a vertex, at its end and past it: each agent alone and all of them in one batch give the
    one-join paths; a heading or position not finite fails as the one-join construction does."""
    xy, heading, paths, join_s = agents[0]
    lane = paths[0]
    cases = [(lane.xy_at(np.array(5.0)), heading, 5.0), (xy, heading, 0.0), (xy, heading, lane.length_m),
             (xy, heading, lane.length_m + 3.0), (xy, heading, float(lane.s_m[1]))]
    batch = join_agents_routes_with_bezier(np.array([c[0] for c in cases]), [c[1] for c in cases],
                                           [[lane]] * len(cases), [[c[2]] for c in cases])
    for (p, h, s), (got,) in zip(cases, batch):
        k = int(np.searchsorted(lane.s_m, s, side="right"))
        want = _BezierJoin.build(p, h, lane, s).onto(lane, k)
        assert _same(got, want) and _same(join_routes_with_bezier(p, h, [lane], [s])[0], want)
    for p, h in ((xy, float("nan")), (np.array([np.nan, xy[1]]), heading)):
        with pytest.raises(ValueError):
            _BezierJoin.build(p, h, lane, 4.0)
        with pytest.raises(ValueError):
            join_agents_routes_with_bezier(np.array([xy, p]), [heading, h], [[lane], [lane]], [[4.0], [4.0]])


def test_pedestrian_samples_of_all_agents_are_the_per_agent_np_r_construction_to_the_bit():
    from p4p_sumo.predictors.physics import PEDESTRIAN_SLOW_FACTOR, PEDESTRIAN_TURNS_DEG, _pedestrian_samples

    rng = np.random.default_rng(3)
    speeds = np.r_[0.3, 1.4, rng.uniform(0.3, 30.0, 40)]
    headings = np.r_[-np.pi, np.pi, rng.uniform(-4.0, 4.0, 40)]
    got = _pedestrian_samples(speeds, headings)
    for speed, heading, samples in zip(speeds.tolist(), headings.tolist(), got):
        turned = heading + np.radians(np.array(PEDESTRIAN_TURNS_DEG))
        want = np.stack([np.r_[turned, heading], np.r_[np.full(turned.size, speed), PEDESTRIAN_SLOW_FACTOR * speed]], axis=-1)
        assert samples.tobytes() == want.tobytes()


def test_ranking_headings_of_all_paths_at_once_are_heading_at_of_each_to_the_bit(agents):
    """``_headings_at_many`` of every route path (joined and not) of the agents, at arc lengths
    before, inside, on a vertex, at the end and past the end of each, against ``heading_at``."""
    from p4p_sumo.predictors.physics import _headings_at_many

    paths = [p for _, _, lane_paths, _ in agents for p in lane_paths]
    paths += [p for joined in join_agents_routes_with_bezier(np.array([a[0] for a in agents]), [a[1] for a in agents],
                                                             [a[2] for a in agents], [a[3] for a in agents])
              for p in joined]
    probes = [(-1.0, 0.0, 0.31 * p.length_m, float(p.s_m[len(p.s_m) // 2]), p.length_m, p.length_m + 2.0)
              for p in paths]
    got = _headings_at_many(paths, probes)
    assert len(got) == len(paths) > 400
    for path, s, headings in zip(paths, probes, got):
        assert np.array(headings).tobytes() == path.heading_at(np.array(s)).tobytes()


def test_drive_paths_drives_each_distinct_path_and_speed_once_to_the_bit(agents):
    """Samples that repeat a (path, speed), out of path order, and speeds 0.0 / -0.0 (alike in
    value only): each row is ``trajectory_along`` of its own path at its speed, bit for bit."""
    from p4p_sumo.kinematics import constant_speed_profile, trajectory_along
    from p4p_sumo.predictors.physics import drive_paths

    paths = [p for _, _, lane_paths, _ in agents[:12] for p in lane_paths]
    rng = np.random.default_rng(9)
    path_of = rng.integers(0, len(paths), 60)
    speeds = rng.choice([0.0, -0.0, 0.4, 6.1, 13.9, 30.0], 60)
    path_of[:4], speeds[:4] = path_of[0], [6.1, 6.1, 0.0, -0.0]  # repeats, and zeros of both signs
    got = drive_paths(paths, path_of, speeds)
    for row, p, v in zip(got, path_of, speeds):
        s = constant_speed_profile(np.array([v]), paths[p].length_m)
        want = trajectory_along(paths[p], s, np.where(s < paths[p].length_m, v, 0.0))[0]
        assert row.tobytes() == want.tobytes()
    in_order = np.argsort(path_of, kind="stable")
    assert drive_paths(paths, path_of[in_order], speeds[in_order]).tobytes() == got[in_order].tobytes()
