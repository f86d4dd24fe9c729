"""WOMD tf.Example records: decoded without TensorFlow, lanes, links and boundaries inferred.

The inputs are the project's own scenarios written as tf.Example (``p4p_sumo.synth.formats``) and
the real WOMD sample written the same way, so every inferred link can be checked against the
Scenario original it came from.
"""

from __future__ import annotations

import copy
import json

import numpy as np
import pytest

from p4p_sumo.converters import tf_example as tfx
from p4p_sumo.converters.convert import convert_scenario
from p4p_sumo.converters.dataset import BUNDLED_SCENARIOS_DIR
from p4p_sumo.converters.proto import womd_scenario_pb2 as pb
from p4p_sumo.converters.tfrecord import RecordError
from p4p_sumo.converters.womd_reader import iter_scenarios
from p4p_sumo.errors import InputError
from p4p_sumo.scenario import RoadEdge, RoadEdgeType
from p4p_sumo.synth.formats import tf_example_bytes, write_tf_examples

# The smallest bundled scenario (a T-junction, 6 junction paths), and a signalised 4-way.
SMALL_ID = "fe76ff5624923259"
SIGNAL_ID = "f3cda31ca3a51e32"


def _bundled(scenario_id: str):
    for path in sorted(BUNDLED_SCENARIOS_DIR.glob("*.tfrecord*")):
        for scenario in iter_scenarios(path):
            if scenario.scenario_id == scenario_id:
                return scenario
    raise AssertionError(f"bundled scenario {scenario_id} missing")


def _links(scenario) -> set[tuple[int, int]]:
    lanes = scenario.road_map.lanes
    return {(a, b) for a, lane in lanes.items() for b in lane.exit_lanes
            if b in lanes and len(lane.polyline) > 1 and len(lanes[b].polyline) > 1}


def test_generated_scenario_round_trip_keeps_tracks_signals_and_links():
    original = _bundled(SIGNAL_ID)
    back = tfx.decode_tf_example(tf_example_bytes(original))
    assert back.scenario_id == original.scenario_id
    assert back.provenance.format == "tf_example"
    assert "lane_links" in back.provenance.inferred and not back.provenance.map_cut_at_edge
    # Tracks: the same agents, states equal to float32 precision, NaN where invalid.
    np.testing.assert_array_equal(back.tracks.ids, original.tracks.ids)
    np.testing.assert_array_equal(back.tracks.valid, original.tracks.valid)
    np.testing.assert_allclose(back.tracks.states, original.tracks.states, atol=1e-3, rtol=1e-6)
    assert back.sdc_track_index == original.sdc_track_index
    assert back.tracks_to_predict == sorted(original.tracks_to_predict)
    assert sorted(back.objects_of_interest) == sorted(original.objects_of_interest)
    np.testing.assert_allclose(back.timestamps_seconds, original.timestamps_seconds, atol=1e-6)
    # Signals: every controlled lane, every step.
    np.testing.assert_array_equal(back.signals.lane_ids, np.sort(original.signals.lane_ids))
    order = np.argsort(original.signals.lane_ids)
    np.testing.assert_array_equal(back.signals.states, original.signals.states[:, order])
    # Map: every lane, links recovered exactly by end-to-start matching.
    assert set(back.road_map.lanes) == set(original.road_map.lanes)
    assert _links(back) == _links(original)
    assert set(back.road_map.crosswalks) == set(original.road_map.crosswalks)


def test_real_womd_map_links_recovered(womd_sample):
    """The real sample's map, sampled like tf.Example: every true link found, >= 98% precise."""
    back = tfx.decode_tf_example(tf_example_bytes(womd_sample))
    true, got = _links(womd_sample), _links(back)
    assert true <= got
    assert len(true) / len(got) >= 0.98
    # Stop signs keep their positions; the lanes they control are a guess (measured: 5 of 8).
    found = 0
    for sign_id, sign in womd_sample.road_map.stop_signs.items():
        np.testing.assert_allclose(back.road_map.stop_signs[sign_id].position, sign.position, atol=1e-3)
        found += len(set(sign.lanes) & set(back.road_map.stop_signs[sign_id].lanes))
    assert found >= 5


def _junction_links(out_dir, scenario_id) -> set:
    data = json.loads((out_dir / scenario_id / f"{scenario_id}.lanes.json").read_text())
    return {(c["from"].split(".")[0], tuple(c["womd_lanes"]), c["to"].split(".")[0])
            for c in data["connections"] if c["womd_lanes"]}


def test_converted_network_of_a_tf_example_matches_the_scenario_original(tmp_path):
    original = _bundled(SMALL_ID)
    back = tfx.decode_tf_example(tf_example_bytes(original))
    ro = convert_scenario(original, tmp_path / "scenario")
    rb = convert_scenario(back, tmp_path / "tf_example")
    links_o = _junction_links(tmp_path / "scenario", SMALL_ID)
    links_b = _junction_links(tmp_path / "tf_example", SMALL_ID)
    assert links_o and len(links_o & links_b) / len(links_o) >= 0.99
    assert abs(rb["conflict_coverage"] - ro["conflict_coverage"]) <= 0.01
    assert rb["path_error_max_m"] <= 0.1


def test_full_roadgraph_is_flagged_as_cut_off(womd_sample):
    """WOMD caps the roadgraph at 20,000 samples; a record that fills them lost the map's edge."""
    big = copy.deepcopy(womd_sample)
    x0, y0, z0 = next(iter(big.road_map.lanes.values())).polyline[0]
    far = np.column_stack([x0 + np.arange(0.0, 2000.0, 0.5), np.full(4000, y0 + 500.0), np.full(4000, z0)])
    big.road_map.road_edges[99999] = RoadEdge(99999, int(RoadEdgeType.BOUNDARY), far)
    back = tfx.decode_tf_example(tf_example_bytes(big))
    assert back.provenance.map_cut_at_edge
    assert any("cut off" in note for note in back.provenance.notes)
    assert not tfx.decode_tf_example(tf_example_bytes(womd_sample)).provenance.map_cut_at_edge


def test_tf_example_file_reads_through_iter(tmp_path):
    path = tmp_path / "x.tfrecord"
    write_tf_examples(path, [_bundled(SMALL_ID), _bundled(SIGNAL_ID)])
    assert [s.scenario_id for s in tfx.iter_tf_examples(path)] == [SMALL_ID, SIGNAL_ID]


def test_missing_feature_is_one_line_naming_the_key():
    example = pb.TfExample.FromString(tf_example_bytes(_bundled(SMALL_ID)))
    del example.features.feature["state/current/bbox_yaw"]
    with pytest.raises(InputError) as info:
        tfx.decode_tf_example(example.SerializeToString(), "f.tfrecord", 12)
    message = str(info.value)
    assert "\n" not in message and "state/current/bbox_yaw" in message and "f.tfrecord" in message


def test_scenario_record_is_not_a_tf_example():
    from p4p_sumo.synth.records import scenario_bytes

    with pytest.raises(RecordError, match="not a"):
        tfx.decode_tf_example(scenario_bytes(_bundled(SMALL_ID)))
