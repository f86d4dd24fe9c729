"""Synthetic maps are drawn the way WOMD draws maps (no SUMO needed: fast)."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from p4p_sumo.scenario import RoadLineType, SignalState
from p4p_sumo.synth import signals
from p4p_sumo.synth.maps import MAP_KINDS, SIGNAL, STOP, generate_map


def _maps(kind: str, n: int = 6):
    return [generate_map(kind, np.random.default_rng(seed)) for seed in range(n)]


@pytest.mark.parametrize("kind", MAP_KINDS)
def test_lane_graph_is_womd_like(kind):
    for m in _maps(kind):
        rm = m.road_map
        line_ids, edge_ids = set(rm.road_lines), set(rm.road_edges)
        # road lanes a movement may drive between junctions: a roundabout's ring, a chain's
        # links, an out-lane's first piece before a driveway splits off
        road = set(m.link_road_lanes) | {lid for ids in m.outgoing.values() for lid in ids}
        inter = ({lid for mv in m.movements for lid in mv.path if lid not in road}
                 | {lid for chain in m.lane_chains for lid in chain})
        for lid, lane in rm.lanes.items():
            step = np.hypot(*np.diff(lane.polyline[:, :2], axis=0).T)
            assert step.max() <= 0.5 + 1e-9 and step.min() > 0.4, (kind, lid)
            assert np.abs(lane.polyline[:, :2]).min() > 500.0  # large WOMD-like offset
            if lid in inter and m.kind != "overpass":  # overpass movements are road lanes (ramps)
                assert not lane.left_boundaries and not lane.right_boundaries
                # one entry and one exit, but a roundabout's merge piece joins the entry to the ring
                assert len(lane.exit_lanes) == 1 and 1 <= len(lane.entry_lanes) <= (2 if m.kind == "roundabout" else 1)
            else:
                assert lane.left_boundaries and lane.right_boundaries
                for side in (lane.left_boundaries, lane.right_boundaries):
                    assert all(b.boundary_feature_id in line_ids | edge_ids for b in side)
                    # the segments of a side cover the lane, end to end (a junction chain's link
                    # has one junction's kerb over its first half, the next one's over the second)
                    spans = sorted((b.lane_start_index, b.lane_end_index) for b in side)
                    assert spans[0][0] == 0 and spans[-1][1] == len(lane.polyline) - 1
                    assert all(a[1] == b[0] for a, b in zip(spans, spans[1:]))
                for n in lane.left_neighbors:
                    assert any(r.feature_id == lid for r in rm.lanes[n.feature_id].right_neighbors)
            for other in lane.entry_lanes:
                assert lid in rm.lanes[other].exit_lanes
        # Lanes join end to start exactly.
        for mv in m.movements:
            chain = [mv.from_lane_id, *mv.path, mv.to_lane_id]
            for a, b in zip(chain, chain[1:]):
                assert np.allclose(rm.lanes[a].polyline[-1], rm.lanes[b].polyline[0])
        # Turning lanes keep clear of the kerbs.
        edges = [shapely.LineString(e.polyline[:, :2]) for e in rm.road_edges.values()]
        for lid in inter - {lid for chain in m.lane_chains for lid in chain}:
            lane = shapely.LineString(rm.lanes[lid].polyline[:, :2])
            assert min(lane.distance(e) for e in edges) > 1.0
        ids = [*rm.lanes, *rm.road_lines, *rm.road_edges, *rm.stop_signs, *rm.crosswalks]
        assert len(ids) == len(set(ids))
        assert all(len(c.polygon) == 4 for c in rm.crosswalks.values())


def test_kind_specifics():
    for m in _maps("stop4"):
        assert len(m.road_map.stop_signs) == 4
        for sign in m.road_map.stop_signs.values():
            assert sign.lanes and all(not m.road_map.lanes[l].entry_lanes for l in sign.lanes)
    for m in _maps("priority3"):
        assert len(m.arms) == 3 and len(m.road_map.stop_signs) == 1
    for m in _maps("skew4"):
        angles = sorted(a.angle_rad for a in m.arms)
        gaps = np.degrees(np.diff(angles + [angles[0] + 2 * np.pi]))
        assert gaps.min() < 80.0  # not a right-angle crossing
        assert sum(a.control == STOP for a in m.arms) == 2
    lane_counts = set()
    for m in _maps("arterial"):
        main = [a for a in m.arms if a.dedicated_left]
        assert len(main) == 2 and all(a.lanes_in == a.lanes_out + 1 for a in main)
        lane_counts.add(main[0].lanes_out)
        solid = [l for l in m.road_map.road_lines.values() if l.type == RoadLineType.SOLID_SINGLE_WHITE]
        assert len(solid) == 2  # the left-turn lane's solid divider on each main arm
    assert lane_counts == {2, 3}


def test_overpass_bridge_is_5_to_8_m_above_the_road_it_crosses():
    for m in _maps("overpass"):
        lanes = m.road_map.lanes
        assert not m.road_map.stop_signs and not m.road_map.crosswalks and not m.signalised
        assert {mv.turn for mv in m.movements} == {"straight", "right"}  # no left crossing a level
        straights = [mv for mv in m.movements if mv.turn == "straight"]
        below = [mv for mv in straights if m.arms[mv.from_arm].axis == "A"]
        above = [mv for mv in straights if m.arms[mv.from_arm].axis == "B"]
        assert below and above
        for a in below:
            for b in above:
                la, lb = lanes[a.lane_id].polyline, lanes[b.lane_id].polyline
                hit = shapely.LineString(la[:, :2]).intersection(shapely.LineString(lb[:, :2]))
                assert not hit.is_empty  # they cross in plan ...
                za, zb = np.ptp(la[:, 2]), np.ptp(lb[:, 2])
                assert za == 0.0 and zb == 0.0
                assert 5.0 <= lb[0, 2] - la[0, 2] <= 8.0  # ... with the bridge 5-8 m above
        for mv in m.movements:  # ramps climb or descend between the levels, level at both ends
            z = lanes[mv.lane_id].polyline[:, 2]
            assert z[0] == lanes[mv.from_lane_id].polyline[-1, 2] and z[-1] == lanes[mv.to_lane_id].polyline[0, 2]
            if mv.turn == "right":
                assert 5.0 <= abs(z[-1] - z[0]) <= 8.0
                assert np.all(np.diff(z) * np.sign(z[-1] - z[0]) >= -1e-12)
    a = generate_map("overpass", np.random.default_rng(5)).road_map
    b = generate_map("overpass", np.random.default_rng(5)).road_map
    assert sorted(a.lanes) == sorted(b.lanes)
    assert all(np.array_equal(a.lanes[k].polyline, b.lanes[k].polyline) for k in a.lanes)


def test_signal_programme_protects_arterial_lefts():
    m = generate_map("arterial", np.random.default_rng(3))
    prog = signals.make_programme(m, np.random.default_rng(4))
    assert prog is not None and all(a.control == SIGNAL for a in m.arms)
    states = signals.womd_states(prog.cycle, prog.arrow)
    arrow_cols = np.flatnonzero(prog.arrow)
    assert arrow_cols.size == 2
    assert set(np.unique(states[:, arrow_cols])) == {SignalState.ARROW_STOP, SignalState.ARROW_CAUTION,
                                                     SignalState.ARROW_GO}
    circ = np.flatnonzero(~prog.arrow)
    assert set(np.unique(states[:, circ])) == {SignalState.STOP, SignalState.CAUTION, SignalState.GO}
    # No two movements that cross are ever green together unless one yields ('g').
    moves = sorted(m.movements, key=lambda mv: mv.lane_id)
    lines = [shapely.LineString(m.road_map.lanes[mv.lane_id].polyline[:, :2]) for mv in moves]
    for i in range(len(moves)):
        for j in range(i + 1, len(moves)):
            a, b = moves[i], moves[j]
            if a.from_lane_id == b.from_lane_id or a.to_lane_id == b.to_lane_id:
                continue
            if lines[i].intersects(lines[j]):
                both = (prog.cycle[:, i] == "G") & (prog.cycle[:, j] == "G")
                assert not both.any(), (a, b)
    assert signals.make_programme(generate_map("stop4", np.random.default_rng(0)), np.random.default_rng(0)) is None
