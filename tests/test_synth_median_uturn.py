"""The generator's ``median_uturn`` map kind (issue 16: real WOMD has divided roads whose lefts are
U-turns at a median crossover downstream of the junction; no bundled kind had one): converted
within the fidelity targets, and SUMO traffic making its lefts as U-turns."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from p4p_sumo.converters.convert import convert_scenario
from p4p_sumo.synth import traffic
from p4p_sumo.synth.generate import _map_only_scenario
from p4p_sumo.synth.maps import HARD_KINDS, generate_map
from p4p_sumo.synth.network import build_network, meets_targets


def _map(seed: int):
    return generate_map("median_uturn", np.random.default_rng(seed))


def _uturns(m) -> list[int]:
    """The U-turn lanes: lanes that leave one carriageway and join the other, heading back."""
    lanes = m.road_map.lanes
    out = []
    for lid, lane in lanes.items():
        xy = lane.polyline[:, :2]
        start, end = xy[1] - xy[0], xy[-1] - xy[-2]
        if lane.entry_lanes and lane.exit_lanes and np.dot(start, end) / np.linalg.norm(start) / np.linalg.norm(end) < -0.99:
            out.append(lid)
    return out


def test_a_hard_kind_deterministic_with_crossovers_30_to_150_m_downstream():
    assert "median_uturn" in HARD_KINDS
    a, b = _map(3), _map(3)
    assert sorted(a.road_map.lanes) == sorted(b.road_map.lanes)
    assert all(np.array_equal(a.road_map.lanes[k].polyline, b.road_map.lanes[k].polyline) for k in a.road_map.lanes)
    for seed in range(6):
        m = _map(seed)
        lanes = m.road_map.lanes
        uturns = _uturns(m)
        assert len(uturns) == 2  # one crossover for each carriageway
        # no left turn at the junction: the lefts are the movements that U-turn
        assert {mv.turn for mv in m.movements} == {"straight", "right", "left"}
        for mv in m.movements:
            assert (mv.turn == "left") == any(lane in uturns for lane in mv.path)
            chain = [mv.from_lane_id, *mv.path, mv.to_lane_id]
            assert all(y in lanes[x].exit_lanes for x, y in zip(chain, chain[1:]))
        junction = shapely.Point(m.centre_xy)
        for lid in uturns:
            line = shapely.LineString(lanes[lid].polyline[:, :2])
            assert 30.0 <= line.distance(junction) <= 150.0
        # the median between the carriageways: MEDIAN road edges, broken where the U-turns pass
        medians = [shapely.LineString(e.polyline[:, :2]) for e in m.road_map.road_edges.values() if e.type == 2]
        assert len(medians) == 3
        assert all(shapely.LineString(lanes[u].polyline[:, :2]).distance(e) > 1.0 for u in uturns for e in medians)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_converted_within_targets_three_junctions(seed, tmp_path):
    m = _map(seed)
    report = convert_scenario(_map_only_scenario(f"mu{seed:06d}", m, None), tmp_path)
    assert report["path_error_max_m"] <= 0.05 and report["connectivity"] == 1.0
    assert report["conflict_coverage"] >= 0.99 and report["false_conflicts"] == 0
    assert report["counts"]["junctions"] == 3  # the T and the two crossovers
    assert report["counts"]["stop_junctions"] == 1  # the minor road stops at the T


def test_sumo_traffic_turns_left_by_u_turning_at_the_crossover(tmp_path):
    m = _map(0)
    net = build_network(_map_only_scenario("mu_traffic", m, None), tmp_path)
    assert meets_targets(net.fidelity) == []
    sim = traffic.simulate(m, None, net.net_path, net.tls_links, np.random.default_rng(7), sumo_seed=11,
                           flow_scale=2.5)
    assert sim.collisions == 0
    lanes = m.road_map.lanes
    uturns = {lid: shapely.LineString(lanes[lid].polyline[:, :2]) for lid in _uturns(m)}
    turned = 0
    for a, agent in enumerate(sim.agents):
        mv = agent.movement
        if mv.turn != "left" or not sim.valid[a].any():
            continue
        (lid,) = [lane for lane in mv.path if lane in uturns]
        tip = shapely.Point(lanes[lid].polyline[len(lanes[lid].polyline) // 2, :2])  # the half circle's far end
        xy = sim.states[a, sim.valid[a], :2]
        if np.hypot(*(xy - np.array(tip.coords[0])).T).min() < 1.0:
            turned += 1
    assert turned >= 3
