"""A long-lived process keeps the last scene's inputs for its next run (``simulation.scene_cache``):
the same objects while the files are unchanged, read again when one is rewritten, and a run that
reuses them gives what a run from scratch gives."""

from __future__ import annotations

import os

import numpy as np
import shapely

from p4p_sumo.converters.dataset import default_scenario_id
from p4p_sumo.evaluation import realism
from p4p_sumo.simulation import scene_cache
from p4p_sumo.simulation.closed_loop import run_closed_loop
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_scenario, prepare_scenario_kept
from p4p_sumo.sumo.lane_graph import SumoLaneGraph


def _bundled_data() -> list[str]:
    from p4p_sumo.converters.dataset import resolve_data_paths

    return [str(p) for p in resolve_data_paths(None)]


def test_the_last_scene_is_kept_until_a_file_changes(tmp_path):
    scene_cache.clear()
    data = _bundled_data()
    scenario_id = default_scenario_id(None)
    scenario, network = prepare_scenario_kept(data, scenario_id)
    again = prepare_scenario_kept(data, scenario_id)
    assert again[0] is scenario and again[1] is network
    graph = scene_cache.lane_graph(network.net_file)
    assert scene_cache.lane_graph(network.net_file) is graph
    assert scene_cache.lane_area(graph) is scene_cache.lane_area(graph)

    # A copy of the net rewritten under the same path (another mtime) is read again.
    net = tmp_path / "copy.net.xml"
    net.write_bytes(network.net_file.read_bytes())
    first = scene_cache.lane_graph(net)
    assert first is not graph and scene_cache.lane_graph(net) is first
    stat = net.stat()
    os.utime(net, ns=(stat.st_atime_ns, stat.st_mtime_ns + 10**9))
    assert scene_cache.lane_graph(net) is not first
    scene_cache.clear()


def test_a_run_on_the_kept_scene_is_a_run_from_scratch():
    """Three runs of one scene in one process (the kept scenario, network, lane graph and lane
    area from the second on) give the JSON of runs that build everything afresh."""
    scene_cache.clear()
    data = _bundled_data()
    scenario_id = default_scenario_id(None)
    kept = []
    for predictor in ("p4p", "cv", "p4p"):
        scenario, network = prepare_scenario_kept(data, scenario_id)
        out = run_closed_loop(scenario, network, RunOptions(predictor=predictor, max_steps=8))
        kept.append(out.result.to_json())
    for predictor, got in zip(("p4p", "cv", "p4p"), kept):
        scenario, network = prepare_scenario(data, scenario_id)
        fresh = run_closed_loop(scenario, network, RunOptions(predictor=predictor, max_steps=8),
                                lane_graph=SumoLaneGraph.from_net_file(network.net_file)).result.to_json()
        got, fresh = dict(got), dict(fresh)
        got.pop("ms_per_step"), fresh.pop("ms_per_step")
        assert got == fresh
    scene_cache.clear()


def test_off_road_points_are_those_the_distance_puts_off_road():
    """The off-road test asks the distance only of points outside the lane area: the same
    answers as the distance of every point, on a bundled network's lanes and points on, near
    and far from them."""
    scenario, network = prepare_scenario(None, None)
    graph = SumoLaneGraph.from_net_file(network.net_file)
    area = realism.lane_area(graph)
    rng = np.random.default_rng(0)
    xmin, ymin, xmax, ymax = shapely.bounds(area)
    xy = np.concatenate([rng.uniform([xmin - 20, ymin - 20], [xmax + 20, ymax + 20], (3000, 2)),
                         np.concatenate(graph.shapes)[:500]])
    want = shapely.distance(area, shapely.points(xy)) > realism.OFF_ROAD_MARGIN_M
    got = realism._off_road(area, xy)
    assert want.sum() > 100 and (~want).sum() > 100
    assert np.array_equal(got, want)
