"""The WOMD reader on the real sample and on records the tests build."""

from __future__ import annotations

import math

import numpy as np
import pytest

from p4p_sumo.scenario import MPH_TO_MPS, ObjectType, SignalState, StateColumn
from p4p_sumo.converters.tfrecord import RecordError, write_records
from p4p_sumo.converters.womd_reader import decode_scenario, iter_scenarios, read_scenario_at
from tests.womd_builders import make_scenario_proto, make_tf_example_bytes


def test_sample_figures(womd_sample):
    s = womd_sample
    assert s.scenario_id == "637f20cafde22ff8"
    assert s.tracks.num_tracks == 83
    counts = np.bincount(s.tracks.object_types, minlength=5)
    assert counts[ObjectType.VEHICLE] == 70
    assert counts[ObjectType.PEDESTRIAN] == 10
    assert counts[ObjectType.CYCLIST] == 3
    assert len(s.road_map.lanes) == 199
    assert len(s.road_map.road_lines) == 59
    assert len(s.road_map.road_edges) == 28
    assert len(s.road_map.stop_signs) == 8
    assert len(s.road_map.crosswalks) == 4
    assert len(s.road_map.speed_bumps) == 3
    assert len(s.road_map.driveways) == 0
    assert s.sdc_track_index == 82 and int(s.tracks.ids[82]) == 2406
    assert s.tracks_to_predict == [72, 43, 42]
    assert [int(s.tracks.ids[i]) for i in s.tracks_to_predict] == [2320, 1676, 1675]
    assert s.objects_of_interest == []
    assert s.num_steps == 91 and s.current_time_index == 10
    assert s.signals.num_lanes == 12 and s.signals.states.shape == (91, 12)


def test_sample_arrays_follow_the_layout(womd_sample):
    tracks = womd_sample.tracks
    tracks.validate()
    # Headings were stored up to ~10 rad in real records; ours are wrapped.
    h = tracks.heading[tracks.valid]
    assert h.min() >= -math.pi and h.max() < math.pi
    # Invalid states are NaN, never (0, 0).
    assert np.isnan(tracks.xy[~tracks.valid]).all()
    assert not (tracks.xy[tracks.valid] == 0).all(axis=-1).any()
    # The SDC is valid at every step and moves at a plausible urban speed.
    sdc = womd_sample.sdc_track_index
    assert tracks.valid[sdc].all()
    assert 0 <= np.nanmax(tracks.speed_mps[sdc]) < 30
    # Timestamps are 10 Hz (with WOMD's jitter).
    dt = np.diff(womd_sample.timestamps_seconds)
    assert np.allclose(dt, 0.1, atol=0.002)


def test_sample_map_units(womd_sample):
    lanes = womd_sample.road_map.lanes.values()
    limits = [lane.speed_limit_mps for lane in lanes if lane.speed_limit_mps > 0]
    assert limits and max(limits) < 40  # m/s, not mph
    assert all(lane.polyline.ndim == 2 and lane.polyline.shape[1] == 3 for lane in lanes)
    # Every signal-controlled lane exists in the map and has a stop point.
    assert set(womd_sample.signals.lane_ids.tolist()) <= set(womd_sample.road_map.lanes)
    assert np.isfinite(womd_sample.signals.stop_points).all()


def test_invalid_states_and_unnormalised_headings():
    proto = make_scenario_proto(invalid_steps=(0, 1, 50), raw_heading=7.0)
    s = decode_scenario(proto.SerializeToString())
    tracks = s.tracks
    assert not tracks.valid[0, [0, 1, 50]].any() and tracks.valid[0, 2:50].all()
    assert np.isnan(tracks.states[0, [0, 1, 50]]).all()
    expected = 7.0 - 2 * math.pi
    assert tracks.heading[1, 5] == pytest.approx(expected, abs=1e-6)
    assert tracks.states[2, 0, StateColumn.X] == pytest.approx(1016.0)
    assert tracks.states[2, 0, StateColumn.LENGTH] == pytest.approx(4.5)
    lane = s.road_map.lanes[7]
    assert lane.speed_limit_mps == pytest.approx(25 * MPH_TO_MPS)
    assert s.signals.state_of(7, 10) == SignalState.GO
    assert s.signals.state_of(7, 60) == SignalState.STOP
    assert s.signals.state_of(99, 10) == SignalState.UNKNOWN
    assert s.objects_of_interest == [100, 101] and s.tracks_to_predict == [0, 1]


def test_heading_exactly_pi_wraps_to_minus_pi():
    s = decode_scenario(make_scenario_proto(raw_heading=math.pi).SerializeToString())
    assert s.tracks.heading[1, 0] == pytest.approx(-math.pi)


def test_valid_state_holding_nan_is_dropped():
    proto = make_scenario_proto()
    proto.tracks[0].states[3].center_x = math.nan
    s = decode_scenario(proto.SerializeToString())
    assert not s.tracks.valid[0, 3] and np.isnan(s.tracks.states[0, 3]).all()


def test_tf_example_is_recognised(tmp_path):
    path = tmp_path / "tf.tfrecord"
    write_records(path, [make_tf_example_bytes()])
    with pytest.raises(RecordError) as info:
        list(iter_scenarios(path))
    msg = str(info.value)
    assert "tf.Example" in msg and "Scenario" in msg and str(path) in msg


def test_garbage_record_is_a_one_line_error(tmp_path):
    path = tmp_path / "junk.tfrecord"
    write_records(path, [b"\xff\xfe\xfd not a proto"])
    with pytest.raises(RecordError, match="not a WOMD Scenario record") as info:
        list(iter_scenarios(path))
    assert "\n" not in str(info.value)


def test_scenario_with_bad_index_names_the_field(tmp_path):
    proto = make_scenario_proto(scenario_id="badsdc")
    proto.sdc_track_index = 40
    with pytest.raises(RecordError, match="scenario badsdc: sdc_track_index 40 out of range"):
        decode_scenario(proto.SerializeToString(), "f.tfrecord", 0)


def test_skip_bad_keeps_good_scenarios(tmp_path):
    path = tmp_path / "mixed.tfrecord"
    good = [make_scenario_proto(scenario_id=f"s{i}").SerializeToString() for i in range(3)]
    offsets = write_records(path, [good[0], make_tf_example_bytes(), good[1], good[2]])
    errors = []
    ids = [s.scenario_id for s in iter_scenarios(path, skip_bad=True, errors=errors)]
    assert ids == ["s0", "s1", "s2"]
    assert len(errors) == 1 and errors[0].offset == offsets[1]
    assert read_scenario_at(path, offsets[3]).scenario_id == "s2"
