"""Single-point WOMD lanes are merged into the lane they touch, keeping their links and signal.

The real case (issue 16): lanes with a single point were dropped, and one of them carried a
signal. Built here from a generated signalised four-way (bundled set, seed 2024, index 0): a
single-point lane ``P`` is put at the stop line of one approach ``A`` (``A -> P -> M1, M2,
M3``, as WOMD links through such a lane), and the signal of movement ``M1`` is moved onto
``P``. Before the merge the converter dropped ``P``: ``A`` became a dead end, its three
movements lost their way in, and ``P``'s signal was in no traffic light.
"""

from __future__ import annotations

import copy

import numpy as np
import pytest
import sumolib

from p4p_sumo.converters.convert import convert_scenario, load_tls_mapping, network_files
from p4p_sumo.converters.womd_reader import decode_scenario
from p4p_sumo.scenario import SignalState
from p4p_sumo.synth.generate import generate_one


def _with_single_point_lane(scenario):
    """(edited scenario, A, P, movements of A, the movement whose signal P carries)."""
    s = copy.deepcopy(scenario)
    lanes = s.road_map.lanes
    signal_ids = [int(x) for x in np.asarray(s.signals.lane_ids)]
    a = min(lanes[m].entry_lanes[0] for m in signal_ids)
    movements = sorted(lanes[a].exit_lanes)
    p = max(max(lanes), *s.road_map.road_lines, *s.road_map.road_edges, *s.road_map.crosswalks) + 1
    point = copy.deepcopy(lanes[a])
    point.id, point.polyline = p, lanes[a].polyline[-1:].copy()
    point.entry_lanes, point.exit_lanes = [a], list(movements)
    point.left_neighbors, point.right_neighbors, point.left_boundaries, point.right_boundaries = [], [], [], []
    lanes[p] = point
    lanes[a].exit_lanes = [p]
    for m in movements:
        lanes[m].entry_lanes = [p]
    m1 = movements[0]
    ids = np.asarray(s.signals.lane_ids).copy()
    ids[signal_ids.index(m1)] = p
    s.signals.lane_ids = ids
    return s, a, p, movements, m1


@pytest.fixture(scope="module")
def case(tmp_path_factory):
    base = decode_scenario(generate_one(2024, 0).record)
    scenario, a, p, movements, m1 = _with_single_point_lane(base)
    out = tmp_path_factory.mktemp("nets")
    report = convert_scenario(scenario, out)
    return scenario, report, network_files(scenario.scenario_id, out), (a, p, movements, m1)


def test_the_single_point_lane_is_merged_not_dropped(case):
    _, report, _, (a, p, movements, _) = case
    assert all(d["lane"] != p for d in report["repairs"]["dropped_lanes"])
    (entry,) = [m for m in report["repairs"]["merged_single_point_lanes"] if m["lane"] == p]
    assert entry["merged_into"] == a
    assert entry["bridged_links"] == [[a, m] for m in movements]
    assert entry["signal"] == {"moved_to_links": [[a, m] for m in movements]}
    assert report["connectivity"] == 1.0 and report["path_error_max_m"] <= 0.05
    assert report["conflict_coverage"] == 1.0 and report["false_conflicts"] == 0


def test_its_movements_are_driven_in_sumo(case):
    scenario, _, files, (a, _, movements, _) = case
    net = sumolib.net.readNet(str(files.net), withInternal=True)
    out_lanes = {c.getToLane().getEdge().getID() for c in net.getEdge(str(a)).getLane(0).getOutgoing()}
    expected = {str(scenario.road_map.lanes[m].exit_lanes[0]) for m in movements}
    assert out_lanes == expected


def test_its_signal_controls_the_movement_it_stood_for(case):
    scenario, _, files, (a, p, movements, m1) = case
    mapping = load_tls_mapping(files)
    controlled = {int(x) for x in scenario.signals.lane_ids}
    assert {lane for e in mapping.values() for lane in e["lane_link_index"]} == controlled
    (tls_id, entry), = [(t, e) for t, e in mapping.items() if p in e["lane_link_index"]]
    net = sumolib.net.readNet(str(files.net), withInternal=True)
    out_of_m1 = str(scenario.road_map.lanes[m1].exit_lanes[0])
    links = [(c.getTLLinkIndex(), c.getToLane().getEdge().getID()) for c in net.getEdge(str(a)).getLane(0).getOutgoing()]
    assert (entry["lane_link_index"][p], out_of_m1) in links
    # The logged states of P's column drive that link in every step.
    col = [int(x) for x in scenario.signals.lane_ids].index(p)
    k = entry["lane_link_index"][p]
    raw = np.asarray(scenario.signals.states)[:, col]
    go, stop = {SignalState.GO, SignalState.ARROW_GO}, {SignalState.STOP, SignalState.ARROW_STOP}
    assert {int(x) for x in raw} & go and {int(x) for x in raw} & stop  # both in the log
    for t, state in enumerate(entry["states_per_step"]):
        if int(raw[t]) in go:
            assert state[k] in "Gg"
        elif int(raw[t]) in stop:
            assert state[k] == "r"
