"""The generator's ``roundabout`` map kind (issue 16: real WOMD has roundabouts, the bundled
kinds have none): drawn as WOMD draws one, converted within the fidelity targets with every
merge along the chained junction paths a foe in SUMO, entries yielding to the ring, and SUMO
traffic driving round it."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
import sumolib
from p4p_sumo.converters.convert import convert_scenario, network_files

from p4p_sumo.synth import traffic
from p4p_sumo.synth.generate import _map_only_scenario
from p4p_sumo.synth.maps import HARD_KINDS, generate_map
from p4p_sumo.synth.network import build_network, meets_targets


def _roundabout(seed: int):
    return generate_map("roundabout", np.random.default_rng(seed))


def test_roundabout_is_a_hard_kind_and_deterministic():
    assert "roundabout" in HARD_KINDS
    a, b, c = _roundabout(3), _roundabout(3), _roundabout(4)
    assert sorted(a.road_map.lanes) == sorted(b.road_map.lanes)
    assert all(np.array_equal(a.road_map.lanes[k].polyline, b.road_map.lanes[k].polyline) for k in a.road_map.lanes)
    assert not np.array_equal(a.centre_xy, c.centre_xy)


def test_movements_chain_an_entry_ring_pieces_and_an_exit_counter_clockwise():
    arm_counts = set()
    for seed in range(16):
        m = _roundabout(seed)
        lanes = m.road_map.lanes
        arm_counts.add(len(m.arms))
        assert len(m.road_map.stop_signs) == len(m.arms)  # every entry yields
        assert len(m.link_road_lanes) == len(m.arms)  # one circulating road lane between two arms
        # every ordered pair of distinct arms, none a U-turn
        assert len(m.movements) == len(m.arms) * (len(m.arms) - 1)
        for mv in m.movements:
            chain = [mv.from_lane_id, *mv.path, mv.to_lane_id]
            for a, b in zip(chain, chain[1:]):
                assert b in lanes[a].exit_lanes and np.allclose(lanes[a].polyline[-1], lanes[b].polyline[0])
            hops = (mv.to_arm - mv.from_arm) % len(m.arms)
            assert sum(lane in m.link_road_lanes for lane in mv.path) == hops
            # a junction path chains several lanes: entry + merge piece, ring + mouth + merge piece
            assert len(mv.path) == 3 * hops + 1
            xy = np.vstack([lanes[k].polyline[:, :2] for k in mv.path]) - m.centre_xy
            turned = np.unwrap(np.arctan2(xy[:, 1], xy[:, 0]))
            assert turned[-1] > turned[0]  # counter-clockwise round the island
        island = [e for e in m.road_map.road_edges.values() if e.type == 2]  # MEDIAN
        assert len(island) == 1
        ring = shapely.LineString(island[0].polyline[:, :2])
        for mv in m.movements:  # every path keeps clear of the central island
            assert min(shapely.LineString(lanes[k].polyline[:, :2]).distance(ring) for k in mv.path) > 1.0
    assert arm_counts == {3, 4}


def _junction_paths(m) -> list[tuple[int, tuple[int, ...], int]]:
    """Every (in-edge lane, intersection lanes, out-edge lane) of the map, from its links: edges
    are the arms' lanes and the circulating road lanes."""
    lanes = m.road_map.lanes
    road = {lid for ids in (*m.incoming.values(), *m.outgoing.values()) for lid in ids} | set(m.link_road_lanes)
    out = []
    for start in sorted(road):
        stack = [(nxt, (nxt,)) for nxt in lanes[start].exit_lanes]
        while stack:
            lane, via = stack.pop()
            for nxt in lanes[lane].exit_lanes:
                if nxt in road:
                    out.append((start, via, nxt))
                else:
                    stack.append((nxt, via + (nxt,)))
    return out


@pytest.mark.parametrize("seed", [0, 5, 11])  # 11: three arms
def test_converted_within_targets_and_merges_are_foes_where_entries_yield(seed, tmp_path):
    m = _roundabout(seed)
    scenario = _map_only_scenario(f"roundabout{seed:06d}", m, None)
    report = convert_scenario(scenario, tmp_path)
    assert report["path_error_max_m"] <= 0.05 and report["connectivity"] == 1.0
    assert report["conflict_coverage"] == 1.0 and report["false_conflicts"] == 0
    assert report["counts"]["junctions"] == len(m.arms)
    net = sumolib.net.readNet(str(network_files(scenario.scenario_id, tmp_path).net), withInternal=True)
    paths = _junction_paths(m)
    assert max(len(via) for _, via, _ in paths) == 2  # circulating and entering paths chain two
    entries = {lid for ids in m.incoming.values() for lid in ids}
    merges = 0
    for i, (fi, vi, ti) in enumerate(paths):
        for fj, vj, tj in paths[i + 1:]:
            if fi == fj or not set(vi) & set(vj):
                continue
            merges += 1  # an entering and a circulating path share the merge piece
            node = net.getEdge(str(fi)).getToNode()
            assert node is net.getEdge(str(fj)).getToNode()
            conn = {f: next(c for c in net.getEdge(str(f)).getLane(0).getOutgoing()
                            if c.getToLane() is net.getEdge(str(t)).getLane(0)) for f, t in ((fi, ti), (fj, tj))}
            assert node.areFoes(node.getLinkIndex(conn[fi]), node.getLinkIndex(conn[fj]))
            assert (fi in entries) != (fj in entries)
            enter, ring = (conn[fi], conn[fj]) if fi in entries else (conn[fj], conn[fi])
            assert node.forbids(ring, enter) and not node.forbids(enter, ring)  # the entry yields
    assert merges == len(m.arms)


def test_sumo_traffic_drives_round_the_ring(tmp_path):
    m = _roundabout(2)
    net = build_network(_map_only_scenario("roundabout_traffic", m, None), tmp_path)
    assert meets_targets(net.fidelity) == []
    sim = traffic.simulate(m, None, net.net_path, net.tls_links, np.random.default_rng(7), sumo_seed=11)
    assert sim.collisions == 0
    lanes = m.road_map.lanes
    far_round = 0
    for a, agent in enumerate(sim.agents):
        mv = agent.movement
        seen = sim.valid[a]
        if (mv.to_arm - mv.from_arm) % len(m.arms) < 2 or not seen.any() or seen[-1]:
            continue  # only agents that left during the recording after two or more ring lanes
        first, last = sim.states[a, seen][[0, -1], :2]
        start = shapely.LineString(lanes[mv.from_lane_id].polyline[:, :2])
        end = shapely.LineString(lanes[mv.to_lane_id].polyline[:, :2])
        if start.distance(shapely.Point(first)) < 2.0:
            assert end.distance(shapely.Point(last)) < 2.0  # it left by the exit it was routed to
            far_round += 1
    assert far_round >= 5
