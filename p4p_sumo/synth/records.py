"""Encode a typed ``p4p_sumo.scenario.Scenario`` as a WOMD ``Scenario`` record.

The inverse of ``p4p_sumo.converters.womd_reader``: synthetic scenarios are assembled in the typed form
(the form every other part of the project works in) and written through this module, so the
files hold exactly the real schema and the reader decodes them like real data. Conventions kept
from real records: invalid states carry ``valid = false`` and nothing else; one
``DynamicMapState`` per step; map features in id order; speed limits in mph.
"""

from __future__ import annotations

import numpy as np

from p4p_sumo.converters.proto import womd_scenario_pb2 as pb
from p4p_sumo.scenario import MPH_TO_MPS, BoundarySegment, LaneNeighbor, Scenario, StateColumn


def _set_points(target, points: np.ndarray) -> None:
    for x, y, z in np.asarray(points, dtype=np.float64).tolist():
        target.add(x=x, y=y, z=z)


def _set_boundaries(target, segments: list[BoundarySegment]) -> None:
    for s in segments:
        target.add(lane_start_index=s.lane_start_index, lane_end_index=s.lane_end_index,
                   boundary_feature_id=s.boundary_feature_id, boundary_type=int(s.boundary_type))


def _set_neighbors(target, neighbors: list[LaneNeighbor]) -> None:
    for n in neighbors:
        msg = target.add(feature_id=n.feature_id, self_start_index=n.self_start_index,
                         self_end_index=n.self_end_index, neighbor_start_index=n.neighbor_start_index,
                         neighbor_end_index=n.neighbor_end_index)
        _set_boundaries(msg.boundaries, n.boundaries)


def _map_features(scenario: Scenario, message: pb.Scenario) -> None:
    rm = scenario.road_map
    features: list[tuple[int, str, object]] = []
    for group, kind in ((rm.lanes, "lane"), (rm.road_lines, "road_line"), (rm.road_edges, "road_edge"),
                        (rm.stop_signs, "stop_sign"), (rm.crosswalks, "crosswalk"),
                        (rm.speed_bumps, "speed_bump"), (rm.driveways, "driveway")):
        features.extend((fid, kind, feat) for fid, feat in group.items())
    for fid, kind, feat in sorted(features, key=lambda f: f[0]):
        out = message.map_features.add(id=int(fid))
        if kind == "lane":
            lane = out.lane
            lane.speed_limit_mph = round(feat.speed_limit_mps / MPH_TO_MPS, 6)
            lane.type = int(feat.type)
            lane.interpolating = bool(feat.interpolating)
            _set_points(lane.polyline, feat.polyline)
            lane.entry_lanes.extend(int(i) for i in feat.entry_lanes)
            lane.exit_lanes.extend(int(i) for i in feat.exit_lanes)
            _set_neighbors(lane.left_neighbors, feat.left_neighbors)
            _set_neighbors(lane.right_neighbors, feat.right_neighbors)
            _set_boundaries(lane.left_boundaries, feat.left_boundaries)
            _set_boundaries(lane.right_boundaries, feat.right_boundaries)
        elif kind in ("road_line", "road_edge"):
            msg = getattr(out, kind)
            msg.type = int(feat.type)
            _set_points(msg.polyline, feat.polyline)
        elif kind == "stop_sign":
            out.stop_sign.lane.extend(int(i) for i in feat.lanes)
            x, y, z = np.asarray(feat.position, dtype=np.float64).tolist()
            out.stop_sign.position.x, out.stop_sign.position.y, out.stop_sign.position.z = x, y, z
        else:
            _set_points(getattr(out, kind).polygon, feat.polygon)


def _tracks(scenario: Scenario, message: pb.Scenario) -> None:
    tracks = scenario.tracks
    for a in range(tracks.num_tracks):
        track = message.tracks.add(id=int(tracks.ids[a]), object_type=int(tracks.object_types[a]))
        rows = tracks.states[a].tolist()
        for valid, row in zip(tracks.valid[a].tolist(), rows):
            if not valid:
                track.states.add(valid=False)
                continue
            track.states.add(
                center_x=row[StateColumn.X], center_y=row[StateColumn.Y], center_z=row[StateColumn.Z],
                length=row[StateColumn.LENGTH], width=row[StateColumn.WIDTH], height=row[StateColumn.HEIGHT],
                heading=row[StateColumn.HEADING], velocity_x=row[StateColumn.VX], velocity_y=row[StateColumn.VY],
                valid=True,
            )


def _signals(scenario: Scenario, message: pb.Scenario) -> None:
    sig = scenario.signals
    lane_ids = sig.lane_ids.tolist()
    stops = sig.stop_points.tolist()
    for t in range(scenario.num_steps):
        dms = message.dynamic_map_states.add()
        for j, lane_id in enumerate(lane_ids):
            ls = dms.lane_states.add(lane=int(lane_id), state=int(sig.states[t, j]))
            ls.stop_point.x, ls.stop_point.y, ls.stop_point.z = stops[j]


def encode_scenario(scenario: Scenario) -> pb.Scenario:
    """The WOMD ``Scenario`` message holding ``scenario`` (validated first)."""
    scenario.validate()
    message = pb.Scenario(scenario_id=scenario.scenario_id, current_time_index=scenario.current_time_index,
                          sdc_track_index=scenario.sdc_track_index)
    message.timestamps_seconds.extend(scenario.timestamps_seconds.tolist())
    _tracks(scenario, message)
    _signals(scenario, message)
    _map_features(scenario, message)
    message.objects_of_interest.extend(int(i) for i in scenario.objects_of_interest)
    for index in scenario.tracks_to_predict:
        message.tracks_to_predict.add(track_index=int(index), difficulty=pb.RequiredPrediction.LEVEL_1)
    return message


def scenario_bytes(scenario: Scenario) -> bytes:
    """Serialized record; ``deterministic=True`` keeps equal scenarios byte-identical."""
    return encode_scenario(scenario).SerializeToString(deterministic=True)
