"""Junction paths that chain several intersection lanes keep their conflicts in SUMO.

The real case (issue 16): on an all-way-stop WOMD map ``conflict_coverage`` was 0.865, and every
missed pair had a path chaining three intersection lanes (U-turns, ``301->263->259->260->303``).
Built here with the generator's ``uturn4`` map (``p4p_sumo.synth.maps``): the all-way stop
where every approach's innermost lane may also U-turn through a chain of three intersection
lanes. netconvert's own junction logic misses a U-turn against the opposite left turn (coverage
0.976 on seeds 0 and 2: the converter before ``converters/right_of_way.py``); after the rewrite
every pair of WOMD paths that cross or merge is a foe, checked here against the map itself with
sumolib (not with the converter's own conflict list).
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely
import sumolib

from p4p_sumo.converters import convert as convert_module
from p4p_sumo.converters.convert import convert_scenario, network_files
from p4p_sumo.converters.right_of_way import RightOfWayEdit
from p4p_sumo.synth.generate import _map_only_scenario
from p4p_sumo.synth.maps import generate_map


def _uturn(seed: int):
    synth_map = generate_map("uturn4", np.random.default_rng(seed))
    return synth_map, _map_only_scenario(f"uturn4{seed:010d}", synth_map, None)


def _womd_paths(synth_map) -> list[tuple[int, tuple[int, ...], int]]:
    """Every (in-lane, intersection lanes, out-lane) chain of the generated map, from its links."""
    lanes = synth_map.road_map.lanes
    road_in = {lid for ids in synth_map.incoming.values() for lid in ids}
    road_out = {lid for ids in synth_map.outgoing.values() for lid in ids}
    out = []
    for start in sorted(road_in):
        stack = [(nxt, (nxt,)) for nxt in lanes[start].exit_lanes]
        while stack:
            lane, via = stack.pop()
            for nxt in lanes[lane].exit_lanes:
                if nxt in road_out:
                    out.append((start, via, nxt))
                else:
                    stack.append((nxt, via + (nxt,)))
    return out


def _womd_conflicts(synth_map, paths) -> set[tuple[int, int]]:
    """Pairs of paths from different in-lanes whose intersection-lane polylines cross or that
    merge (same out-lane or a shared intersection lane): what SUMO must treat as foes."""
    lanes = synth_map.road_map.lanes
    lines = [shapely.linestrings(np.vstack([lanes[k].polyline[:, :2] for k in via])) for _, via, _ in paths]
    pairs = set()
    for i, (fi, vi, ti) in enumerate(paths):
        for j in range(i + 1, len(paths)):
            fj, vj, tj = paths[j]
            if fi == fj:
                continue
            if ti == tj or set(vi) & set(vj) or shapely.intersects(lines[i], lines[j]):
                pairs.add((i, j))
    return pairs


def _sumo_foe_share(net_path, paths, conflicts) -> tuple[float, list]:
    net = sumolib.net.readNet(str(net_path), withInternal=True)

    def link(path):
        frm, _, to = path
        lane_from, lane_to = net.getEdge(str(frm)).getLane(0), net.getEdge(str(to)).getLane(0)
        conn = next(c for c in lane_from.getOutgoing() if c.getToLane() is lane_to)
        return net.getEdge(str(frm)).getToNode(), conn

    missed = []
    for i, j in sorted(conflicts):
        (node_i, ci), (node_j, cj) = link(paths[i]), link(paths[j])
        a, b = node_i.getLinkIndex(ci), node_j.getLinkIndex(cj)
        if node_i is not node_j or not node_i.areFoes(a, b):
            missed.append((paths[i], paths[j]))
    return 1.0 - len(missed) / len(conflicts), missed


@pytest.mark.parametrize("seed", [0, 2])
def test_uturn_chains_are_foes_of_what_they_cross(seed, tmp_path):
    synth_map, scenario = _uturn(seed)
    paths = _womd_paths(synth_map)
    assert max(len(via) for _, via, _ in paths) == 3  # U-turns chain three intersection lanes
    conflicts = _womd_conflicts(synth_map, paths)
    report = convert_scenario(scenario, tmp_path)
    share, missed = _sumo_foe_share(network_files(scenario.scenario_id, tmp_path).net, paths, conflicts)
    assert missed == [] and share == 1.0
    assert report["conflict_coverage"] == 1.0 and report["false_conflicts"] == 0
    assert report["connectivity"] == 1.0 and report["path_error_max_m"] <= 0.05


def test_netconvert_alone_misses_a_uturn_conflict(monkeypatch, tmp_path):
    """The failure the rewrite fixes (the converter before it): coverage under the 0.99 target."""
    synth_map, scenario = _uturn(0)
    monkeypatch.setattr(convert_module, "rewrite_junction_logic", lambda *a, **k: RightOfWayEdit())
    report = convert_scenario(scenario, tmp_path)
    assert report["conflict_coverage"] < 0.99
    paths = _womd_paths(synth_map)
    share, missed = _sumo_foe_share(network_files(scenario.scenario_id, tmp_path).net, paths,
                                    _womd_conflicts(synth_map, paths))
    assert share < 0.99 and any(len(p[1]) == 3 or len(q[1]) == 3 for p, q in missed)
