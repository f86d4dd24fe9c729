"""Decode WOMD ``Scenario`` records into the typed ``p4p_sumo.scenario.Scenario``.

No TensorFlow and no waymo-open-dataset: the project's own ``proto/womd_scenario.proto``
(generated module committed beside it) parses the bytes, and this module turns the message into
arrays with the documented state layout. A tf.Example record (WOMD's other format) is recognised
and reported as such instead of surfacing a protobuf error.
"""

from __future__ import annotations

import os
from collections.abc import Iterator

import numpy as np
from google.protobuf.message import DecodeError

from p4p_sumo.converters.proto import womd_scenario_pb2 as pb
from p4p_sumo.scenario import (
    MPH_TO_MPS,
    STATE_DIM,
    STEP_S,
    BoundarySegment,
    Lane,
    LaneNeighbor,
    PolygonFeature,
    RoadEdge,
    RoadLine,
    RoadMap,
    Scenario,
    StateColumn,
    StopSign,
    Tracks,
    scenario_id_problem,
    TrafficSignals,
    normalize_angle,
)
from p4p_sumo.converters.tfrecord import RecordError, iter_decoded, read_record_at

# Keys every WOMD tf.Example record carries (tf_example/... files of the release).
_TF_EXAMPLE_KEYS = (b"state/past/x", b"roadgraph_samples/xyz", b"scenario/id", b"state/id")

TF_EXAMPLE_ADVICE = (
    "this is a WOMD tf.Example record (tf_example/... files), which has no lane connectivity; "
    "p4p-sumo needs the Scenario-format files (uncompressed/scenario/...)"
)


def looks_like_tf_example(data: bytes) -> bool:
    """True when ``data`` parses as a tf.Example carrying WOMD's feature keys."""
    # A Scenario starts with field 1 as fixed64 (tag 0x09) or field 5 (0x2a); a tf.Example
    # starts with its length-delimited `features` (0x0a). Check the keys only then: cheap.
    if not data or data[0] != 0x0A:
        return False
    if not any(key in data for key in _TF_EXAMPLE_KEYS):
        return False
    try:
        example = pb.TfExample.FromString(data)
    except DecodeError:
        return False
    return any(key.encode() in _TF_EXAMPLE_KEYS for key in example.features.feature)


def parse_scenario_proto(data: bytes, path: str | os.PathLike = "<bytes>", offset: int = 0) -> pb.Scenario:
    """Parse record bytes into the protobuf message; RecordError for anything that is not one."""
    if looks_like_tf_example(data):
        raise RecordError(path, offset, TF_EXAMPLE_ADVICE)
    try:
        message = pb.Scenario.FromString(data)
    except DecodeError as exc:
        raise RecordError(path, offset, f"not a WOMD Scenario record ({exc})") from None
    if not message.scenario_id:
        raise RecordError(path, offset, "not a WOMD Scenario record (no scenario_id)")
    problem = scenario_id_problem(message.scenario_id)
    if problem:
        raise RecordError(path, offset, problem)
    return message


def _points(points) -> np.ndarray:
    """Repeated MapPoint -> (N, 3) float64."""
    n = len(points)
    out = np.empty((n, 3), dtype=np.float64)
    for i, p in enumerate(points):
        out[i, 0] = p.x
        out[i, 1] = p.y
        out[i, 2] = p.z
    return out


def _boundaries(segments) -> list[BoundarySegment]:
    return [
        BoundarySegment(s.lane_start_index, s.lane_end_index, s.boundary_feature_id, s.boundary_type)
        for s in segments
    ]


def _neighbors(neighbors) -> list[LaneNeighbor]:
    return [
        LaneNeighbor(
            n.feature_id,
            n.self_start_index,
            n.self_end_index,
            n.neighbor_start_index,
            n.neighbor_end_index,
            _boundaries(n.boundaries),
        )
        for n in neighbors
    ]


def _tracks(message: pb.Scenario, num_steps: int) -> Tracks:
    num_tracks = len(message.tracks)
    # Gather every state field in one pass; a float32 field read as Python float keeps its
    # float32 value exactly, so the arrays hold what the record holds.
    raw = np.zeros((num_tracks, num_steps, STATE_DIM), dtype=np.float64)
    valid = np.zeros((num_tracks, num_steps), dtype=bool)
    ids = np.empty(num_tracks, dtype=np.int64)
    types = np.empty(num_tracks, dtype=np.int8)
    for a, track in enumerate(message.tracks):
        ids[a] = track.id
        types[a] = track.object_type
        states = track.states
        rows = [
            (s.center_x, s.center_y, s.center_z, s.length, s.width, s.height, s.heading,
             s.velocity_x, s.velocity_y)
            for s in states
        ]
        if rows:
            raw[a, : len(rows)] = rows
            valid[a, : len(rows)] = [s.valid for s in states]
    raw[..., StateColumn.HEADING] = normalize_angle(raw[..., StateColumn.HEADING])
    # Normalisation can land exactly on +pi through rounding; fold it to -pi.
    raw[..., StateColumn.HEADING][raw[..., StateColumn.HEADING] >= np.pi] = -np.pi
    # A state marked valid but holding NaN is not usable either.
    valid &= np.isfinite(raw).all(axis=-1)
    raw[~valid] = np.nan
    return Tracks(ids=ids, object_types=types, states=raw, valid=valid)


def _road_map(message: pb.Scenario) -> RoadMap:
    road_map = RoadMap()
    for feature in message.map_features:
        kind = feature.WhichOneof("feature_data")
        fid = int(feature.id)
        if kind == "lane":
            lane = feature.lane
            road_map.lanes[fid] = Lane(
                id=fid,
                polyline=_points(lane.polyline),
                type=lane.type,
                speed_limit_mps=lane.speed_limit_mph * MPH_TO_MPS,
                interpolating=lane.interpolating,
                entry_lanes=list(lane.entry_lanes),
                exit_lanes=list(lane.exit_lanes),
                left_neighbors=_neighbors(lane.left_neighbors),
                right_neighbors=_neighbors(lane.right_neighbors),
                left_boundaries=_boundaries(lane.left_boundaries),
                right_boundaries=_boundaries(lane.right_boundaries),
            )
        elif kind == "road_line":
            road_map.road_lines[fid] = RoadLine(fid, feature.road_line.type, _points(feature.road_line.polyline))
        elif kind == "road_edge":
            road_map.road_edges[fid] = RoadEdge(fid, feature.road_edge.type, _points(feature.road_edge.polyline))
        elif kind == "stop_sign":
            pos = feature.stop_sign.position
            road_map.stop_signs[fid] = StopSign(
                fid, list(feature.stop_sign.lane), np.array([pos.x, pos.y, pos.z], dtype=np.float64)
            )
        elif kind == "crosswalk":
            road_map.crosswalks[fid] = PolygonFeature(fid, _points(feature.crosswalk.polygon))
        elif kind == "speed_bump":
            road_map.speed_bumps[fid] = PolygonFeature(fid, _points(feature.speed_bump.polygon))
        elif kind == "driveway":
            road_map.driveways[fid] = PolygonFeature(fid, _points(feature.driveway.polygon))
    return road_map


def _signals(message: pb.Scenario, num_steps: int) -> TrafficSignals:
    lane_index: dict[int, int] = {}
    for dms in message.dynamic_map_states:
        for ls in dms.lane_states:
            lane_index.setdefault(int(ls.lane), len(lane_index))
    n = len(lane_index)
    states = np.zeros((num_steps, n), dtype=np.int8)
    stop_points = np.full((n, 3), np.nan, dtype=np.float64)
    for t, dms in enumerate(message.dynamic_map_states[:num_steps]):
        for ls in dms.lane_states:
            j = lane_index[int(ls.lane)]
            states[t, j] = ls.state
            if np.isnan(stop_points[j, 0]) and ls.HasField("stop_point"):
                sp = ls.stop_point
                stop_points[j] = (sp.x, sp.y, sp.z)
    lane_ids = np.fromiter(lane_index.keys(), dtype=np.int64, count=n)
    return TrafficSignals(lane_ids=lane_ids, states=states, stop_points=stop_points)


def scenario_from_proto(message: pb.Scenario) -> Scenario:
    """Convert a parsed ``Scenario`` message to the typed container (validated)."""
    # The whole record, whatever its length (91 steps, 199 in the 20 s split, or other) and its
    # current step: a run chooses its 91-step window later (``Scenario.window``). Steps that only
    # some tracks (or only the signals) reach are kept; timestamps missing at the end continue at STEP_S.
    timestamps = np.asarray(message.timestamps_seconds, dtype=np.float64)
    num_steps = max([timestamps.shape[0], len(message.dynamic_map_states)] + [len(t.states) for t in message.tracks])
    if timestamps.shape[0] < num_steps:
        start = timestamps[-1] + STEP_S if timestamps.size else 0.0
        extra = start + np.arange(num_steps - timestamps.shape[0], dtype=np.float64) * STEP_S
        timestamps = np.concatenate([timestamps, extra])
    scenario = Scenario(
        scenario_id=message.scenario_id,
        timestamps_seconds=timestamps,
        current_time_index=int(message.current_time_index),
        sdc_track_index=int(message.sdc_track_index),
        tracks=_tracks(message, num_steps),
        objects_of_interest=[int(i) for i in message.objects_of_interest],
        tracks_to_predict=[int(r.track_index) for r in message.tracks_to_predict],
        road_map=_road_map(message),
        signals=_signals(message, num_steps),
    )
    scenario.validate()
    try:
        scenario.road_map.validate()
    except ValueError as exc:
        raise ValueError(f"scenario {scenario.scenario_id}: {exc}") from None
    return scenario


def decode_scenario(data: bytes, path: str | os.PathLike = "<bytes>", offset: int = 0) -> Scenario:
    """Record bytes -> Scenario. RecordError (one line, naming file and offset) on bad input."""
    message = parse_scenario_proto(data, path, offset)
    try:
        return scenario_from_proto(message)
    except ValueError as exc:
        raise RecordError(path, offset, str(exc)) from None


def read_scenario_at(path: str | os.PathLike, offset: int) -> Scenario:
    """Decode the record at ``offset`` of ``path`` (the index stores these offsets)."""
    return decode_scenario(read_record_at(path, offset), path, offset)


def iter_scenarios(
    path: str | os.PathLike,
    skip_bad: bool = False,
    errors: list[RecordError] | None = None,
) -> Iterator[Scenario]:
    """Every scenario of one TFRecord file. With ``skip_bad``, bad records are skipped and
    collected in ``errors``; otherwise the first one raises RecordError."""
    return iter_decoded(path, decode_scenario, skip_bad, errors)
