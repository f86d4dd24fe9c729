"""The generator's ``junction_chain`` map kind (issue 16: real WOMD has junctions 15-40 m apart
along one road, the bundled kinds one junction per map): 2-3 junctions joined by link lanes,
converted within the fidelity targets, and SUMO traffic driving through several of them."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
import sumolib
from p4p_sumo.converters.convert import convert_scenario, network_files

from p4p_sumo.scenario import SignalState
from p4p_sumo.synth import signals, traffic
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
    programme = signals.make_programme(m, np.random.default_rng(seed))
    report = convert_scenario(_map_only_scenario(f"chain{seed:06d}", m, programme), tmp_path)
    assert report["path_error_max_m"] <= 0.05 and report["connectivity"] == 1.0
    assert report["conflict_coverage"] == 1.0 and report["false_conflicts"] == 0
    assert report["counts"]["junctions"] == len(m.link_road_lanes) // 2 + 1
    # the signalised junctions (its four-ways, else its first), two-way stops at the others
    assert report["counts"]["traffic_lights"] == len(m.signal_junctions) >= 1
    assert report["counts"]["stop_junctions"] == report["counts"]["junctions"] - len(m.signal_junctions)


_STOP_STATES = {int(SignalState.STOP), int(SignalState.ARROW_STOP)}


@pytest.mark.parametrize("seed, signalised", [(0, 1), (5, 2)])
def test_signalised_junctions_have_traffic_lights_that_the_traffic_obeys(seed, signalised, tmp_path):
    """``signals.py`` plans each signalised junction's phases (the chain's four-ways, else its
    first junction) from that junction's own turn lanes, on one cycle length; the converted net
    has a traffic light at each of those nodes, and no simulated vehicle enters a lane there
    while its light is red (the record's states are read back from SUMO)."""
    m = _chain(seed)
    assert len(m.signal_junctions) == signalised
    programme = signals.make_programme(m, np.random.default_rng(seed))
    assert sorted(programme.lane_ids) == sorted(t.lane_id for turns in m.signal_junctions for t in turns)
    net = build_network(_map_only_scenario(f"chain_signal{seed}", m, programme), tmp_path)
    lanes = m.road_map.lanes
    by_approaches = {}
    for turns in m.signal_junctions:
        assert {t.axis for t in turns} == {"A", "B"}  # main road and minor road on phases of their own
        phased = programme.cycle[:, np.isin(programme.lane_ids, [t.lane_id for t in turns])]
        assert (phased == "G").any(axis=1).any() and (phased == "r").all(axis=1).any()  # green, all-red
        by_approaches[frozenset(str(lanes[t.lane_id].entry_lanes[0]) for t in turns)] = {t.lane_id for t in turns}
    sumo_net = sumolib.net.readNet(str(net.net_path))
    assert len(sumo_net.getTrafficLights()) == signalised
    for tls in sumo_net.getTrafficLights():
        approaches = frozenset(conn[0].getEdge().getID() for conn in tls.getConnections())
        assert set(net.tls_links[tls.getID()]) == by_approaches[approaches]  # one junction's lanes each

    sim = traffic.simulate(m, programme, net.net_path, net.tls_links, np.random.default_rng(7), sumo_seed=11,
                           flow_scale=2.5)
    col = {int(lane): j for j, lane in enumerate(sim.signal_lane_ids)}
    entries = waited_on_red = 0
    for a, agent in enumerate(sim.agents):
        for lane in (x for x in agent.movement.path if x in col):
            line = lanes[lane].polyline[:, :2]
            d = (line[1] - line[0]) / np.linalg.norm(line[1] - line[0])
            heading = sim.states[a, :, 2]
            front = sim.states[a, :, :2] + 0.5 * agent.length_m * np.column_stack((np.cos(heading), np.sin(heading)))
            ahead_m = (front - line[0]) @ d
            ok = sim.valid[a]
            crossing = np.flatnonzero(ok[1:] & ok[:-1] & (ahead_m[:-1] < 0.0) & (ahead_m[1:] >= 0.0)) + 1
            for step in crossing:  # the front bumper passes the stop line at this step
                entries += 1
                assert int(sim.signal_states[step, col[lane]]) not in _STOP_STATES, (a, lane, step)
            speed = np.hypot(sim.states[a, :, 3], sim.states[a, :, 4])
            standing = np.flatnonzero(ok & (ahead_m > -8.0) & (ahead_m < 0.0) & (speed < 0.3))
            waited_on_red += any(int(sim.signal_states[t, col[lane]]) in _STOP_STATES for t in standing)
    assert entries >= 10 and waited_on_red >= 3  # traffic went through on green and stood at red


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


def test_driveways_leave_the_road_at_a_split_into_the_parking_area(tmp_path):
    seen = 0
    for seed in range(6):
        m = _chain(seed)
        rm = m.road_map
        assert len(rm.driveways) == len(m.driveway_lanes)
        kerbs = [shapely.LineString(e.polyline[:, :2]) for e in rm.road_edges.values()]
        for lid in m.driveway_lanes:
            seen += 1
            drive = rm.lanes[lid]
            (first,) = drive.entry_lanes
            assert not drive.exit_lanes  # a dead end in the parking area
            rest = next(x for x in rm.lanes[first].exit_lanes if x != lid)
            assert rm.lanes[first].exit_lanes == [rest, lid]  # the road lane is split where it leaves
            # it turns off the road, crossing no kerb, and ends beyond the sidewalk
            own = {b.boundary_feature_id for b in drive.left_boundaries + drive.right_boundaries}
            line = shapely.LineString(drive.polyline[:, :2])
            assert not any(k.intersects(line) for fid, k in zip(rm.road_edges, kerbs) if fid not in own)
            road = shapely.MultiLineString([rm.lanes[x].polyline[:, :2] for x in (first, rest)])
            assert road.distance(shapely.Point(drive.polyline[-1, :2])) > 7.0
            # traffic leaving by that road drives on past the split
            movers = [mv for mv in m.movements if first in mv.path]
            assert movers and all(mv.to_lane_id == rest for mv in movers)
    assert seen >= 4
    m = _chain(3)
    report = convert_scenario(_map_only_scenario("chain_driveways", m, None), tmp_path)
    assert report["connectivity"] == 1.0 and report["path_error_max_m"] <= 0.05  # the driveways' links too
    net = sumolib.net.readNet(str(network_files("chain_driveways", tmp_path).net))
    for lid in m.driveway_lanes:
        (first,) = m.road_map.lanes[lid].entry_lanes
        assert net.getEdge(str(lid)) in net.getEdge(str(first)).getOutgoing()
