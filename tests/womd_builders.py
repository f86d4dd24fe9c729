"""Build small WOMD records in the tests themselves (bad, odd and gzip inputs for the reader)."""

from __future__ import annotations

import math

from p4p_sumo.converters.proto import womd_scenario_pb2 as pb


def make_scenario_proto(
    scenario_id: str = "test0000000001",
    num_steps: int = 91,
    num_tracks: int = 3,
    invalid_steps: tuple[int, ...] = (),
    raw_heading: float | None = None,
    lane_length_m: float = 100.0,
) -> pb.Scenario:
    """A straight-road scenario: ``num_tracks`` vehicles at 10 m/s along +x, one lane of
    ``lane_length_m`` from x = 990 (long records need a longer lane: 20 s cover 200 m).

    ``invalid_steps`` marks those steps of track 0 invalid (fields left unset, as WOMD does);
    ``raw_heading`` stores that un-normalised heading in every valid state of track 1.
    """
    s = pb.Scenario(scenario_id=scenario_id, current_time_index=10, sdc_track_index=num_tracks - 1)
    s.timestamps_seconds.extend(0.1 * t for t in range(num_steps))
    for a in range(num_tracks):
        track = s.tracks.add(id=100 + a, object_type=pb.Track.TYPE_VEHICLE)
        for t in range(num_steps):
            if a == 0 and t in invalid_steps:
                track.states.add(valid=False)
                continue
            heading = raw_heading if (a == 1 and raw_heading is not None) else 0.0
            track.states.add(
                center_x=1000.0 + 10.0 * 0.1 * t + 8.0 * a, center_y=-2000.0 + 3.5 * a,
                center_z=1.0, length=4.5, width=2.0, height=1.6, heading=heading,
                velocity_x=10.0, velocity_y=0.0, valid=True,
            )
    s.objects_of_interest.extend([100, 101])
    s.tracks_to_predict.add(track_index=0)
    s.tracks_to_predict.add(track_index=1)
    lane = s.map_features.add(id=7).lane
    lane.speed_limit_mph = 25.0
    lane.type = pb.LaneCenter.TYPE_SURFACE_STREET
    for i in range(int(round(lane_length_m / 0.5)) + 1):
        lane.polyline.add(x=990.0 + 0.5 * i, y=-2000.0, z=1.0)
    for t in range(num_steps):
        dms = s.dynamic_map_states.add()
        ls = dms.lane_states.add(lane=7, state=pb.TrafficSignalLaneState.LANE_STATE_GO if t < 50 else pb.TrafficSignalLaneState.LANE_STATE_STOP)
        ls.stop_point.x, ls.stop_point.y, ls.stop_point.z = 1090.0, -2000.0, 1.0
    return s


def cut_scenario_proto(proto: pb.Scenario, first_step: int, num_steps: int, scenario_id: str) -> pb.Scenario:
    """Steps ``first_step .. first_step + num_steps - 1`` of a record as a record of their own,
    current step 10 (WOMD's layout): a long record cut by hand, to compare a ``--start-step``
    run of the long record with."""
    cut = pb.Scenario()
    cut.CopyFrom(proto)
    cut.scenario_id, cut.current_time_index = scenario_id, 10
    steps = slice(first_step, first_step + num_steps)
    del cut.timestamps_seconds[:]
    cut.timestamps_seconds.extend(list(proto.timestamps_seconds)[steps])
    for track, source in zip(cut.tracks, proto.tracks):
        del track.states[:]
        track.states.extend(list(source.states)[steps])
    del cut.dynamic_map_states[:]
    cut.dynamic_map_states.extend(list(proto.dynamic_map_states)[steps])
    return cut


def embed_scenario_proto(proto: pb.Scenario, steps_before: int, steps_after: int, scenario_id: str) -> pb.Scenario:
    """The record as steps ``steps_before ..`` of a longer one (a 20 s record around a 9.1 s one):
    every track is invalid, and no signal is known, at the added steps; the current step stays 10.
    A run of the long record from ``--start-step steps_before + 10`` sees exactly the original."""
    long = pb.Scenario()
    long.CopyFrom(proto)
    long.scenario_id, long.current_time_index = scenario_id, 10
    ts = list(proto.timestamps_seconds)
    del long.timestamps_seconds[:]
    long.timestamps_seconds.extend([ts[0] + 0.1 * (k - steps_before) for k in range(steps_before)] + ts
                                   + [ts[-1] + 0.1 * (k + 1) for k in range(steps_after)])
    for track, source in zip(long.tracks, proto.tracks):
        del track.states[:]
        track.states.extend([pb.ObjectState(valid=False)] * steps_before + list(source.states)
                            + [pb.ObjectState(valid=False)] * steps_after)
    del long.dynamic_map_states[:]
    long.dynamic_map_states.extend([pb.DynamicMapState()] * steps_before + list(proto.dynamic_map_states)
                                   + [pb.DynamicMapState()] * steps_after)
    return long


def make_tf_example_bytes() -> bytes:
    """A record shaped like WOMD's tf_example files (feature map with its usual keys)."""
    ex = pb.TfExample()
    feats = ex.features.feature
    feats["scenario/id"].bytes_list.value.append(b"abcdef0123456789")
    feats["state/past/x"].float_list.value.extend([math.nan] * 10)
    feats["roadgraph_samples/xyz"].float_list.value.extend([0.0] * 30)
    feats["state/id"].float_list.value.extend([1.0, 2.0])
    return ex.SerializeToString()
