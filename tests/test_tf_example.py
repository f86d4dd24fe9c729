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
    # Stop signs keep their positions; the lanes they control are inferred (docs/converter.md,
    # "Stop-sign lanes"; measured: 4 of the 8 true lanes among 9 guessed, where the rule before
    # found 5 among 15). The sample's other true lanes start at the stop line (WOMD names the
    # junction lanes there), which a rule for the approach lanes cannot name; 4 of the 9 guesses
    # are exact duplicates of true lanes (two lanes drawn on one), which no geometry tells apart.
    found = guessed = 0
    for sign_id, sign in womd_sample.road_map.stop_signs.items():
        np.testing.assert_allclose(back.road_map.stop_signs[sign_id].position, sign.position, atol=1e-3)
        found += len(set(sign.lanes) & set(back.road_map.stop_signs[sign_id].lanes))
        guessed += len(back.road_map.stop_signs[sign_id].lanes)
    assert found >= 4 and guessed <= 10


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


def _map_only_scenario(kind: str, seed: int):
    """A generated map of ``kind`` with one standing SDC (what a tf.Example record needs), no
    traffic: the stop signs and the lanes they control are the generator's."""
    from p4p_sumo.scenario import STATE_DIM, Scenario, StateColumn, Tracks, TrafficSignals
    from p4p_sumo.synth.maps import generate_map

    road_map = generate_map(kind, np.random.default_rng(seed)).road_map
    start = next(lane for _, lane in sorted(road_map.lanes.items()) if len(lane.polyline) > 2).polyline[0]
    steps = tfx.NUM_STEPS
    states = np.zeros((1, steps, STATE_DIM))
    states[0, :, StateColumn.X:StateColumn.Z + 1] = start
    states[0, :, [StateColumn.LENGTH, StateColumn.WIDTH, StateColumn.HEIGHT]] = [[4.5], [2.0], [1.5]]
    tracks = Tracks(ids=np.array([1]), object_types=np.array([1], dtype=np.int8), states=states,
                    valid=np.ones((1, steps), dtype=bool))
    signals = TrafficSignals(lane_ids=np.zeros(0, dtype=np.int64), states=np.zeros((steps, 0), dtype=np.int8),
                             stop_points=np.zeros((0, 3)))
    return Scenario(f"{kind}-{seed}", np.round(np.arange(steps) * 0.1, 6), tfx.NUM_PAST_STEPS, 0, tracks, [], [],
                    road_map, signals)


# uturn4 maps 3, 5 and 6: the rule before also gave a sign the first piece of a U-turn lane (it
# starts at the stop line and was taken for bounded); the others were right before and stay so.
@pytest.mark.parametrize("kind, seed", [("uturn4", 3), ("uturn4", 5), ("uturn4", 6), ("uturn4", 0), ("stop4", 0),
                                        ("stop4", 1), ("priority3", 0), ("skew4", 0)])
def test_stop_sign_lanes_of_generated_maps_are_the_scenario_originals(kind, seed):
    original = _map_only_scenario(kind, seed)
    assert original.road_map.stop_signs
    back = tfx.decode_tf_example(tf_example_bytes(original))
    for sign_id, sign in original.road_map.stop_signs.items():
        assert sorted(back.road_map.stop_signs[sign_id].lanes) == sorted(sign.lanes), sign_id


def _lane(lane_id, xy, bounded=True, entries=(), exits=()):
    from p4p_sumo.scenario import BoundarySegment, Lane

    poly = np.column_stack([np.asarray(xy, dtype=np.float64), np.zeros(len(xy))])
    side = [BoundarySegment(0, len(xy) - 1, 900, 1)] if bounded else []
    return Lane(lane_id, poly, 2, 13.9, False, list(entries), list(exits), right_boundaries=side)


def _line(x0, y0, x1, y1, n=21):
    return np.column_stack([np.linspace(x0, x1, n), np.linspace(y0, y1, n)])


@pytest.mark.parametrize("layout, expected", [
    ("continuation", []),  # lane 1 goes on as lane 2, straight: no junction, no stop line
    ("fork", [1]),  # lane 1 also forks into a right turn (lane 3): it enters a junction
    ("fork_and_crossing_road", [1]),  # lane 4 of the crossing road ends beside the sign too: not its
])
def test_a_stop_sign_controls_one_approach_that_enters_a_junction(layout, expected):
    """A sign 3 m right of the end of lane 1 (driving +x, ending at x = 20): whether lane 1 is
    its approach follows from the lane links alone (``tf_example.enters_junction``), and a lane of
    another direction ending beside it is not the sign's (one approach per sign)."""
    from p4p_sumo.scenario import RoadMap, StopSign

    lanes = {1: _lane(1, _line(0, 0, 20, 0), exits=[2]), 2: _lane(2, _line(20, 0, 40, 0), entries=[1])}
    if layout != "continuation":
        lanes[1].exit_lanes.append(3)
        lanes[3] = _lane(3, _line(20, 0, 24, -8), bounded=False, entries=[1])
    if layout == "fork_and_crossing_road":
        # Driving +y, ending 4.5 m left of the sign (lane 1 ends 3 m from it), also forking.
        lanes[4] = _lane(4, _line(16, -15, 16, -3.5), exits=[5, 6])
        lanes[5] = _lane(5, _line(16, -3.5, 16, 10), bounded=False, entries=[4])
        lanes[6] = _lane(6, _line(16, -3.5, 8, 4), bounded=False, entries=[4])
    road_map = RoadMap(lanes=lanes, stop_signs={7: StopSign(7, [], np.array([20.5, -3.0, 0.0]))})
    tfx.infer_stop_sign_lanes(road_map)
    assert road_map.stop_signs[7].lanes == expected
