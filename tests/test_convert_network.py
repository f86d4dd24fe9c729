"""End-to-end conversion of the hand-built maps: netconvert, fidelity targets, routes, sumo."""

import json
import subprocess

import pytest
import sumolib

from tests import convert_maps as cm
from p4p_sumo.converters.convert import convert_scenario, ensure_converted, load_tls_mapping, network_files
from p4p_sumo.errors import InputError

MAPS = {
    "four_way": cm.four_way,
    "four_way_signalised": lambda: cm.four_way(signalised=True),
    "split_merge": cm.split_merge,
    "through_lane": cm.through_lane,
    "crosswalk_split": cm.crosswalk_split,
    "dead_end": cm.dead_end,
    "bike_lane": cm.bike_lane,
    "stop_sign": cm.stop_sign_t,
    "broken_map": cm.broken_map,
}


def run_sumo(files):
    proc = subprocess.run([sumolib.checkBinary("sumo"), "-c", files.sumocfg.name], cwd=files.folder,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc


@pytest.mark.parametrize("name", sorted(MAPS))
def test_map_meets_fidelity_targets_and_runs_in_sumo(name, tmp_path):
    scenario = MAPS[name]()
    report = convert_scenario(scenario, tmp_path)
    assert report["path_error_max_m"] <= 0.05
    assert report["connectivity"] == 1.0
    assert report["conflict_coverage"] >= 0.99
    assert report["route_coverage"] >= 0.95
    files = network_files(scenario.scenario_id, tmp_path)
    for path in (files.net, files.rou, files.sumocfg, files.nod, files.edg, files.con, files.tll,
                 files.poly, files.tls_json, files.lanes_json, files.report):
        assert path.exists(), path
    run_sumo(files)


def test_edges_are_one_lane_centred_with_womd_ids(tmp_path):
    files = ensure_converted(cm.four_way(), tmp_path)
    net = sumolib.net.readNet(str(files.net))
    for edge in net.getEdges():
        assert edge.getLaneNumber() == 1
        assert edge.getParam("womd_lane_id") == edge.getID().split(".")[0]
    assert len(net.getNodes()) == 9  # one junction + 8 arm ends
    junction = [n for n in net.getNodes() if n.getID() == "J0"][0]
    assert len(junction.getConnections()) == 12


def test_traffic_light_links_follow_womd_lanes(tmp_path):
    scenario = cm.four_way(signalised=True)
    files = ensure_converted(scenario, tmp_path)
    mapping = load_tls_mapping(files)
    assert list(mapping) == ["J0"]
    entry = mapping["J0"]
    assert set(entry["lane_link_index"]) == {102, 113, 120, 131}
    states = entry["states_per_step"]
    assert len(states) == scenario.num_steps
    i_we, i_sn = entry["lane_link_index"][120], entry["lane_link_index"][131]
    assert states[0][i_we] in "Gg" and states[0][i_sn] == "r"
    assert states[60][i_we] == "r" and states[60][i_sn] in "Gg"
    net = sumolib.net.readNet(str(files.net))
    tls = net.getTLS("J0")
    by_link = {}
    for conn_in, conn_out, index in tls.getConnections():
        by_link.setdefault(index, set()).add((conn_in.getEdge().getID(), conn_out.getEdge().getID()))
    assert by_link[i_we] == {("12", "20")}  # W in-lane -> E out-lane through WOMD lane 120
    # The tls program replays the log, so plain sumo shows the logged lights.
    run_sumo(files)


def test_stop_sign_makes_priority_stop(tmp_path):
    files = ensure_converted(cm.stop_sign_t(), tmp_path)
    net = sumolib.net.readNet(str(files.net))
    assert net.getNode("J0").getType() == "priority_stop"


def test_bike_lane_allows_bicycles_and_carries_the_cyclist(tmp_path):
    scenario = cm.bike_lane()
    files = ensure_converted(scenario, tmp_path)
    net = sumolib.net.readNet(str(files.net))
    assert net.getEdge("2").getLane(0).allows("bicycle")
    assert not net.getEdge("2").getLane(0).allows("passenger")
    assert net.getEdge("1").getLane(0).allows("passenger")
    routes = json.loads(files.lanes_json.read_text())["routes"]
    cyclist, car, ped = (str(i) for i in scenario.tracks.ids)
    assert routes[cyclist]["edges"] == ["2", "4"] and routes[cyclist]["vclass"] == "bicycle"
    assert routes[car]["edges"] == ["1", "3"]
    assert routes[ped]["vclass"] == "ignoring"
    text = files.rou.read_text()
    assert 'vClass="bicycle" length="1.80" width="0.80"' in text


def test_route_follows_the_swerving_branch(tmp_path):
    files = ensure_converted(cm.split_merge(), tmp_path)
    routes = json.loads(files.lanes_json.read_text())["routes"]
    assert list(routes.values())[0]["edges"] == ["1", "3", "4"]


def test_departure_at_first_valid_step(tmp_path):
    scenario = cm.four_way()
    files = ensure_converted(scenario, tmp_path)
    rou = files.rou.read_text()
    assert 'id="101"' in rou and 'depart="0.5"' in rou  # second vehicle starts at step 5


def test_output_is_deterministic_and_reconversion_skipped(tmp_path):
    scenario = cm.crosswalk_split()
    a = convert_scenario(scenario, tmp_path / "a")
    b = convert_scenario(scenario, tmp_path / "b")
    fa, fb = network_files(scenario.scenario_id, tmp_path / "a"), network_files(scenario.scenario_id, tmp_path / "b")
    for name in ("net", "rou", "sumocfg", "nod", "edg", "con", "tll", "poly", "tls_json", "lanes_json"):
        assert getattr(fa, name).read_bytes() == getattr(fb, name).read_bytes(), name
    assert a["input_hash"] == b["input_hash"] and not a["skipped"]
    again = convert_scenario(scenario, tmp_path / "a")
    assert again["skipped"]
    assert convert_scenario(scenario, tmp_path / "a", force=True)["skipped"] is False


def test_netconvert_failure_is_an_input_error(tmp_path, monkeypatch):
    from p4p_sumo.converters import sumo_network

    monkeypatch.setattr(sumo_network, "NETCONVERT_OPTIONS", ("--no-such-option", "1"))
    with pytest.raises(InputError, match="scenario fourway: netconvert failed"):
        convert_scenario(cm.four_way(), tmp_path)


def test_map_without_lanes_is_an_input_error(tmp_path):
    scenario = cm.broken_map()
    for key in list(scenario.road_map.lanes):
        scenario.road_map.lanes[key].polyline = scenario.road_map.lanes[key].polyline[:1]
    with pytest.raises(InputError, match="no usable lanes"):
        convert_scenario(scenario, tmp_path)


@pytest.mark.parametrize("index", range(5))  # one of each synthetic map kind
def test_generated_scenarios_meet_targets(index, tmp_path):
    generate = pytest.importorskip("p4p_sumo.synth.generate")
    from p4p_sumo.converters.womd_reader import decode_scenario

    scenario = decode_scenario(generate.generate_one(7, index).record)
    report = convert_scenario(scenario, tmp_path)
    assert report["path_error_max_m"] <= 0.05
    assert report["connectivity"] == 1.0
    assert report["conflict_coverage"] >= 0.99
    assert report["route_coverage"] >= 0.95
    run_sumo(network_files(scenario.scenario_id, tmp_path))
