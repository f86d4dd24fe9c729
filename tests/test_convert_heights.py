"""Heights in the converter: a road on a bridge over another is not part of its junction.

The case is the generated ``overpass`` map (p4p_sumo.synth.maps): two roads crossing in plan
5-8 m apart in height, joined by four ramps. A 2-D converter (``VERTICAL_CLEARANCE_M = inf``,
what the converter did before heights) merges both roads into one junction whose through
movements SUMO makes foes; these tests fail on it.
"""

from __future__ import annotations

import numpy as np
import pytest
import sumolib

from p4p_sumo.converters import lane_graph
from p4p_sumo.converters.convert import convert_scenario, network_files
from p4p_sumo.converters.lane_graph import VERTICAL_CLEARANCE_M, build_lane_graph, path_conflicts
from p4p_sumo.synth.generate import _map_only_scenario
from p4p_sumo.synth.maps import generate_map


def _overpass(seed: int):
    synth_map = generate_map("overpass", np.random.default_rng(seed))
    return synth_map, _map_only_scenario(f"overpass{seed:08d}", synth_map, None)


def _node_level_spread_m(scenario, net_path) -> float:
    """Largest height spread of the WOMD lane ends that meet at one SUMO node."""
    lanes = scenario.road_map.lanes
    net = sumolib.net.readNet(str(net_path))
    spread = 0.0
    for node in net.getNodes():
        z = [lanes[int(e.getID().split(".")[0])].polyline[-1, 2] for e in node.getIncoming()]
        z += [lanes[int(e.getID().split(".")[0])].polyline[0, 2] for e in node.getOutgoing()]
        if z:
            spread = max(spread, float(np.ptp(z)))
    return spread


@pytest.mark.parametrize("seed", [0, 1])
def test_overpass_levels_share_no_junction_and_no_foes(seed, tmp_path):
    _, scenario = _overpass(seed)
    graph = build_lane_graph(scenario)
    assert graph.grade_separated_pairs  # the roads do cross in plan
    assert not graph.intersection_keys and not graph.junction_lanes  # nothing joins the levels
    # ramps leave and join the roads in lanes of their own: no merges, no conflicts at all
    assert not path_conflicts(graph.lanes, graph.paths)
    report = convert_scenario(scenario, tmp_path)
    assert report["false_conflicts"] == 0
    assert report["conflict_coverage"] == 1.0 and report["connectivity"] == 1.0
    assert report["path_error_max_m"] <= 0.05
    assert report["counts"]["grade_separated_lane_pairs"] == len(graph.grade_separated_pairs)
    assert _node_level_spread_m(scenario, network_files(scenario.scenario_id, tmp_path).net) <= VERTICAL_CLEARANCE_M


def test_a_2d_converter_merges_the_levels(monkeypatch, tmp_path):
    """The failure the heights fix: without them both roads fall into one junction."""
    _, scenario = _overpass(0)
    monkeypatch.setattr(lane_graph, "VERTICAL_CLEARANCE_M", np.inf)
    graph = build_lane_graph(scenario)
    assert len(graph.junction_lanes) == 1 and not graph.grade_separated_pairs
    convert_scenario(scenario, tmp_path)
    assert _node_level_spread_m(scenario, network_files(scenario.scenario_id, tmp_path).net) >= 5.0


def test_clearance_separates_levels_and_keeps_at_grade_crossings():
    """Measured on the generated overpasses: at-grade pairs differ by 0 m, grade-separated ones by
    5-8 m; the threshold between keeps both apart. Without heights (z NaN) lanes meet in plan."""
    synth_map, scenario = _overpass(2)
    pieces, _ = lane_graph.repair_lanes(scenario)
    separated: set = set()
    assert not lane_graph.find_crossings(pieces, separated) and separated
    for a, b in separated:
        la, lb = scenario.road_map.lanes[int(a)].polyline, scenario.road_map.lanes[int(b)].polyline
        assert 5.0 <= abs(la[0, 2] - lb[0, 2]) <= 8.0
    for lane in scenario.road_map.lanes.values():
        lane.polyline = lane.polyline.copy()
        lane.polyline[:, 2] = np.nan
    flat, _ = lane_graph.repair_lanes(scenario)
    assert all(p.z is None for p in flat.values())
    assert set(lane_graph.find_crossings(flat)) == separated


def test_generated_overpass_scenario_drives_both_levels(tmp_path):
    from p4p_sumo.converters.womd_reader import decode_scenario
    from p4p_sumo.synth.generate import generate_one

    first = generate_one(7, 0, kinds=("overpass",))
    assert generate_one(7, 0, kinds=("overpass",)).record == first.record  # deterministic per seed
    scenario = decode_scenario(first.record)
    report = convert_scenario(scenario, tmp_path)
    assert report["false_conflicts"] == 0 and report["conflict_coverage"] >= 0.99
    assert report["route_coverage"] >= 0.95 and report["path_error_max_m"] <= 0.05
    # Agents carry the height of the road they are on: some on the bridge, some below.
    ground = np.nanmin(scenario.tracks.states[..., 2] - scenario.tracks.states[..., 5] / 2.0)
    z_track = np.nanmedian(scenario.tracks.states[..., 2] - scenario.tracks.states[..., 5] / 2.0, axis=1) - ground
    assert (z_track < 0.5).any() and (z_track > 4.5).any()
