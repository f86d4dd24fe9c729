"""The generator's ``junction_chain`` map kind (issue 16: real WOMD has junctions 15-40 m apart
along one road, the bundled kinds one junction per map): 2-3 junctions joined by link lanes,
converted within the fidelity targets, and SUMO traffic driving through several of them."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from p4p_sumo.converters.convert import convert_scenario
from p4p_sumo.synth import traffic
from p4p_sumo.synth.chain import LINK_LENGTH_M
from p4p_sumo.synth.generate import _map_only_scenario
from p4p_sumo.synth.maps import HARD_KINDS, generate_map
from p4p_sumo.synth.network import build_network, meets_targets


def _chain(seed: int):
    return generate_map("junction_chain", np.random.default_rng(seed))


def _lane_length_m(lane) -> float:
    return float(np.hypot(*np.diff(lane.polyline[:, :2], axis=0).T).sum())


def test_chain_is_a_hard_kind_deterministic_with_links_15_to_40_m():
    assert "junction_chain" in HARD_KINDS
    a, b = _chain(3), _chain(3)
    assert sorted(a.road_map.lanes) == sorted(b.road_map.lanes)
    assert all(np.array_equal(a.road_map.lanes[k].polyline, b.road_map.lanes[k].polyline) for k in a.road_map.lanes)
    counts = set()
    for seed in range(10):
        m = _chain(seed)
        lanes = m.road_map.lanes
        assert m.link_road_lanes and len(m.link_road_lanes) % 2 == 0  # both directions of each link
        counts.add(len(m.link_road_lanes) // 2 + 1)
        for lid in m.link_road_lanes:
            assert LINK_LENGTH_M[0] - 1e-6 <= _lane_length_m(lanes[lid]) <= LINK_LENGTH_M[1] + 1e-6
        for mv in m.movements:
            chain = [mv.from_lane_id, *mv.path, mv.to_lane_id]
            for x, y in zip(chain, chain[1:]):
                assert y in lanes[x].exit_lanes
        # a movement drives every junction between its entry and its exit: end to end of the
        # main road, every link
        assert max(sum(lane in m.link_road_lanes for lane in mv.path) for mv in m.movements) == \
            len(m.link_road_lanes) // 2
    assert counts == {2, 3}


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_converted_within_targets_one_junction_each(seed, tmp_path):
    m = _chain(seed)
    report = convert_scenario(_map_only_scenario(f"chain{seed:06d}", m, None), tmp_path)
    assert report["path_error_max_m"] <= 0.05 and report["connectivity"] == 1.0
    assert report["conflict_coverage"] == 1.0 and report["false_conflicts"] == 0
    assert report["counts"]["junctions"] == len(m.link_road_lanes) // 2 + 1
    assert report["counts"]["stop_junctions"] == report["counts"]["junctions"]  # two-way stops


def test_sumo_traffic_drives_through_consecutive_junctions(tmp_path):
    m = _chain(0)
    net = build_network(_map_only_scenario("chain_traffic", m, None), tmp_path)
    assert meets_targets(net.fidelity) == []
    # the busy profile's flows (x2.5): queues reach back from one junction towards the last
    sim = traffic.simulate(m, None, net.net_path, net.tls_links, np.random.default_rng(7), sumo_seed=11,
                           flow_scale=2.5)
    assert sim.collisions == 0
    lanes = m.road_map.lanes
    through = 0
    for a, agent in enumerate(sim.agents):
        mv = agent.movement
        seen = sim.valid[a]
        if not any(lane in m.link_road_lanes for lane in mv.path) or not seen.any() or seen[-1]:
            continue  # agents that cross two or more junctions and left during the recording
        first, last = sim.states[a, seen][[0, -1], :2]
        if shapely.LineString(lanes[mv.from_lane_id].polyline[:, :2]).distance(shapely.Point(first)) < 2.0:
            assert shapely.LineString(lanes[mv.to_lane_id].polyline[:, :2]).distance(shapely.Point(last)) < 2.0
            through += 1
    assert through >= 3  # entered and left during the 40 s recorded (about 200 m of road)
