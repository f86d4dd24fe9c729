"""Decode WOMD ``tf.Example`` records (``uncompressed/tf_example/...``) into ``Scenario``.

No TensorFlow: a ``tf.train.Example`` is a plain protobuf (a map of named byte, float or int64
lists), and the project's ``proto/womd_scenario.proto`` already defines it (``TfExample``).
The record holds fixed-size tensors: 128 agent slots x (10 past + 1 current + 80 future) steps,
up to 20,000 roadgraph samples (xyz, dir, type, id, valid) and 16 signal slots per step. A record
with other past or future lengths is read whole, its current step after its past steps.

What the format lacks is inferred here, and the scenario says so (``Scenario.provenance``):

- **lane links**: lane A -> B when B's first sample lies within ``LINK_RADIUS_M`` of A's last
  one (and within ``LINK_MAX_DZ_M`` in height) and their directions there differ by at most
  ``LINK_MAX_HEADING_DIFF_DEG`` (measured on real maps resampled like tf.Example: 100% of the
  true links at 98.5-100% precision, ``docs/converter.md``, "Other input formats");
- **lane boundaries**: the road lines and road edges that run beside a lane, parallel, within
  ``BOUNDARY_MAX_OFFSET_M``, over at least ``BOUNDED_MIN_SHARE`` of the lane: on either side,
  or on both for a lane that turns or belongs to a fan-out or merge (lanes inside an
  intersection have none in WOMD, and the converter keys on that; a right turn has the kerb on
  one side only);
- **neighbours**: parallel same-direction lanes ``NEIGHBOR_OFFSET_M`` apart;
- **speed limits**: ``DEFAULT_SPEED_LIMIT_MPS`` by lane type;
- **stop-sign lanes**: the lanes of one approach that end beside a stop sign entering a junction,
  with the sign on their right (``infer_stop_sign_lanes``).

A record whose roadgraph fills all 20,000 slots is cut off at the edge of the map; the
provenance flags it (``map_cut_at_edge``).
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Iterator

import numpy as np
from google.protobuf.message import DecodeError
import shapely
from shapely import STRtree

from p4p_sumo.converters.proto import womd_scenario_pb2 as pb
from p4p_sumo.converters.tfrecord import RecordError, iter_decoded, read_record_at
from p4p_sumo.scenario import (
    MPH_TO_MPS,
    STATE_DIM,
    STEP_S,
    BoundarySegment,
    Lane,
    LaneNeighbor,
    LaneType,
    PolygonFeature,
    Provenance,
    RoadEdge,
    RoadEdgeType,
    RoadLine,
    RoadLineType,
    RoadMap,
    Scenario,
    StateColumn,
    StopSign,
    Tracks,
    TrafficSignals,
    normalize_angle,
)

# ---------------------------------------------------------------------------------------------
# The record layout (WOMD's tf.Example feature keys and sizes)

NUM_AGENT_SLOTS = 128
NUM_PAST_STEPS = 10
NUM_FUTURE_STEPS = 80
NUM_STEPS = NUM_PAST_STEPS + 1 + NUM_FUTURE_STEPS
NUM_SIGNAL_SLOTS = 16
ROADGRAPH_SLOTS = 20_000
#: The time spans of ``state/<span>/<field>`` and ``traffic_light_state/<span>/<field>`` as WOMD
#: writes them. A record with other past or future lengths (an export of a longer record) is read
#: whole: its spans are measured from ``state/past/x`` and ``state/future/x`` (``_spans``), and
#: the run chooses its 91-step window later (``Scenario.window``).
SPANS = (("past", NUM_PAST_STEPS), ("current", 1), ("future", NUM_FUTURE_STEPS))
#: ``state/<span>/<field>`` float fields, in the StateColumn order they fill.
STATE_FLOAT_FIELDS = {
    "x": StateColumn.X, "y": StateColumn.Y, "z": StateColumn.Z, "length": StateColumn.LENGTH,
    "width": StateColumn.WIDTH, "height": StateColumn.HEIGHT, "bbox_yaw": StateColumn.HEADING,
    "velocity_x": StateColumn.VX, "velocity_y": StateColumn.VY,
}
#: Per-agent keys (one value per slot).
AGENT_KEYS = ("state/id", "state/type", "state/is_sdc", "state/tracks_to_predict",
              "state/objects_of_interest")
SCENARIO_ID_KEY = "scenario/id"

#: ``roadgraph_samples/type`` numbers (WOMD's tf.Example documentation).
ROADGRAPH_LANE_TYPES = {0: LaneType.UNDEFINED, 1: LaneType.FREEWAY, 2: LaneType.SURFACE_STREET,
                        3: LaneType.BIKE_LANE}
ROADGRAPH_ROAD_LINE_TYPES = {5 + int(t): t for t in RoadLineType if t != RoadLineType.UNKNOWN}  # 6..13
ROADGRAPH_ROAD_EDGE_TYPES = {15: RoadEdgeType.BOUNDARY, 16: RoadEdgeType.MEDIAN}
ROADGRAPH_STOP_SIGN = 17
ROADGRAPH_CROSSWALK = 18
ROADGRAPH_SPEED_BUMP = 19

# ---------------------------------------------------------------------------------------------
# Inference tolerances (docs/converter.md, "Other input formats")

#: A lane's last sample and its successor's first are at most this far apart (tf.Example samples
#: every 0.5 m from a lane's start, so the true end can fall up to one spacing short).
LINK_RADIUS_M = 0.5
#: Coordinates are float32: at WOMD's offsets of up to ~10 km they are exact to about 1 mm, which
#: every distance test here allows for.
COORDINATE_RESOLUTION_M = 1e-3
LINK_MAX_HEADING_DIFF_DEG = 60.0
#: Height gate for links (overpasses cross within 0.5 m in x, y).
LINK_MAX_DZ_M = 1.0
#: A road line or edge bounds a lane when it runs beside it this far from the centre line ...
BOUNDARY_MIN_OFFSET_M = 0.5
BOUNDARY_MAX_OFFSET_M = 3.5
#: ... within this angle (lines have no driving direction: either way round) ...
BOUNDARY_MAX_ANGLE_DEG = 20.0
#: ... over at least this share of the lane's samples (real WOMD lanes are often bounded over
#: part of their length only).
BOUNDED_MIN_SHARE = 0.1
#: A lane turning at least this much from start to end needs boundaries on both sides.
TURN_MIN_DEG = 45.0
#: Same-direction parallel lanes at this centre-line distance are neighbours.
NEIGHBOR_OFFSET_M = (2.0, 5.0)
NEIGHBOR_MAX_ANGLE_DEG = 20.0
#: Lanes whose samples coincide this closely (a split drawn as two overlapping lanes) are
#: neighbours too, as WOMD records them.
OVERLAP_M = 0.05
#: Fewest samples side by side for a neighbour or a boundary segment.
MIN_SIDE_BY_SIDE_SAMPLES = 3
#: A stop sign controls the lanes that end beside it: it stands on their right at most this far
#: across (a multi-lane approach; 24 m seen in the WOMD sample) and this far before their end.
STOP_SIGN_MAX_LATERAL_M = 25.0
STOP_SIGN_ALONG_M = 6.0
#: A lane end whose one exit turns by at least this much leads into a junction (a turn), not
#: into the next piece of the same road.
JUNCTION_TURN_DEG = 30.0
#: A stop sign faces one approach: the lanes it controls end heading within this of the one
#: nearest to it.
APPROACH_MAX_HEADING_DIFF_DEG = 30.0
#: Speed limit by lane type where the format has none (the converter's defaults, 31 / 12.4 mph;
#: 65 mph on freeways).
DEFAULT_SPEED_LIMIT_MPS = {
    LaneType.UNDEFINED: 13.89, LaneType.SURFACE_STREET: 13.89, LaneType.FREEWAY: 65.0 * MPH_TO_MPS,
    LaneType.BIKE_LANE: 5.56,
}

INFERRED_FIELDS = ("lane_links", "lane_boundaries", "lane_neighbors", "speed_limits",
                   "stop_sign_lanes", "interpolating")


class TfExampleError(RecordError):
    """A tf.Example record that cannot be read as a WOMD scenario (names file, offset, key)."""


# ---------------------------------------------------------------------------------------------
# Decoding


def is_tf_example_record(data: bytes) -> bool:
    """True when record bytes parse as a tf.Example carrying WOMD's ``scenario/id`` and
    ``state/id`` keys (a Scenario record never parses with both)."""
    if not data or data[0] != 0x0A:  # an Example starts with its length-delimited `features`
        return False
    try:
        keys = pb.TfExample.FromString(data).features.feature
    except DecodeError:
        return False
    return SCENARIO_ID_KEY in keys and "state/id" in keys


def parse_tf_example(data: bytes, path: str | os.PathLike = "<bytes>", offset: int = 0) -> dict:
    """Record bytes -> ``{key: numpy array}`` (bytes lists stay lists of bytes)."""
    try:
        example = pb.TfExample.FromString(data)
    except DecodeError as exc:
        raise TfExampleError(path, offset, f"not a tf.Example record ({exc})") from None
    out: dict = {}
    for key, feature in example.features.feature.items():
        kind = feature.WhichOneof("kind")
        if kind == "float_list":
            out[key] = np.array(feature.float_list.value, dtype=np.float32)
        elif kind == "int64_list":
            out[key] = np.array(feature.int64_list.value, dtype=np.int64)
        elif kind == "bytes_list":
            out[key] = list(feature.bytes_list.value)
        else:  # a feature with an empty list (a span of no steps: an export whose current step is 0)
            out[key] = np.zeros(0, dtype=np.float32)
    if SCENARIO_ID_KEY not in out or "state/id" not in out:
        raise TfExampleError(path, offset, "not a WOMD tf.Example record (no scenario/id or state/id)")
    return out


class _Features:
    """Typed access to the parsed features, with one-line errors naming the key."""

    def __init__(self, features: dict, path, offset: int):
        self.features, self.path, self.offset = features, path, offset
        self.spans = self._spans()

    @property
    def num_steps(self) -> int:
        return sum(n for _, n in self.spans)

    def _spans(self) -> tuple[tuple[str, int], ...]:
        """Steps of each time span of this record (WOMD: 10, 1, 80), from ``state/<span>/x``."""
        spans = []
        for span, _ in SPANS:
            key = f"state/{span}/x"
            value = self.features.get(key)
            if value is None:
                raise TfExampleError(self.path, self.offset, f"WOMD tf.Example record without feature {key!r}")
            if value.size % NUM_AGENT_SLOTS:
                raise TfExampleError(self.path, self.offset, f"WOMD tf.Example record: feature {key!r} holds "
                                     f"{value.size} values, not a whole number of steps of {NUM_AGENT_SLOTS} agent slots")
            spans.append((span, value.size // NUM_AGENT_SLOTS))
        if spans[1][1] != 1:
            raise TfExampleError(self.path, self.offset, f"WOMD tf.Example record: feature 'state/current/x' holds "
                                 f"{spans[1][1] * NUM_AGENT_SLOTS} values, expected {NUM_AGENT_SLOTS} (one current step)")
        return tuple(spans)

    def get(self, key: str, shape: tuple[int, ...], dtype=None) -> np.ndarray:
        value = self.features.get(key)
        if value is None:
            raise TfExampleError(self.path, self.offset, f"WOMD tf.Example record without feature {key!r}")
        size = int(np.prod(shape))
        if value.size != size:
            raise TfExampleError(self.path, self.offset,
                                 f"WOMD tf.Example feature {key!r} holds {value.size} values, expected {size} {shape}")
        out = value.reshape(shape)
        return out.astype(dtype) if dtype is not None else out

    def span(self, group: str, field: str, shape_of, dtype=None) -> np.ndarray:
        """``<group>/past|current|future/<field>`` joined along time."""
        parts = [self.get(f"{group}/{span}/{field}", shape_of(n), dtype) for span, n in self.spans]
        return np.concatenate(parts, axis=1 if group == "state" else 0)


def _tracks(f: _Features) -> tuple[Tracks, np.ndarray, dict[str, np.ndarray]]:
    """Used agent slots as Tracks, the timestamps (s), and the per-slot flags of those slots."""
    slots = NUM_AGENT_SLOTS
    valid = f.span("state", "valid", lambda n: (slots, n)) > 0
    raw = np.zeros((slots, f.num_steps, STATE_DIM), dtype=np.float64)
    for name, column in STATE_FLOAT_FIELDS.items():
        raw[..., column] = f.span("state", name, lambda n: (slots, n), np.float64)
    raw[..., StateColumn.HEADING] = normalize_angle(raw[..., StateColumn.HEADING])
    raw[..., StateColumn.HEADING][raw[..., StateColumn.HEADING] >= np.pi] = -np.pi
    valid &= np.isfinite(raw).all(axis=-1)
    raw[~valid] = np.nan
    used = np.flatnonzero(valid.any(axis=1))
    flags = {key: f.get(key, (slots,))[used] for key in AGENT_KEYS}
    micros = f.span("state", "timestamp_micros", lambda n: (slots, n), np.float64)
    timestamps = _timestamps(micros, valid)
    tracks = Tracks(ids=np.rint(flags["state/id"]).astype(np.int64),
                    object_types=np.rint(flags["state/type"]).astype(np.int8),
                    states=raw[used], valid=valid[used])
    return tracks, timestamps, flags


def _timestamps(micros: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Per-step time (s) from the valid agents' ``timestamp_micros``; 0.1 s steps where none says."""
    known = np.where(valid, micros, np.nan)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # steps where no agent is valid
        per_step = np.nanmedian(known, axis=0) / 1e6
    steps = np.arange(per_step.size, dtype=np.float64)
    ok = np.isfinite(per_step)
    if ok.sum() >= 2:
        per_step = np.interp(steps, steps[ok], per_step[ok])  # fills gaps and both ends linearly
        if np.all(np.diff(per_step) > 0):
            return per_step - per_step[0]
    return steps * STEP_S


def _signals(f: _Features) -> TrafficSignals:
    shape = lambda n: (n, NUM_SIGNAL_SLOTS)  # noqa: E731  (time-major, unlike state/*)
    lane = f.span("traffic_light_state", "id", shape)
    state = f.span("traffic_light_state", "state", shape)
    valid = f.span("traffic_light_state", "valid", shape) > 0
    xyz = np.stack([f.span("traffic_light_state", c, shape, np.float64) for c in "xyz"], axis=-1)
    lane_ids = np.unique(lane[valid]).astype(np.int64)
    states = np.zeros((f.num_steps, lane_ids.size), dtype=np.int8)
    stop_points = np.full((lane_ids.size, 3), np.nan)
    t, k = np.nonzero(valid)
    j = np.searchsorted(lane_ids, lane[t, k])
    states[t, j] = state[t, k]
    first = np.unique(j, return_index=True)[1]  # the first valid slot of each lane, in time order
    stop_points[j[first]] = xyz[t[first], k[first]]
    return TrafficSignals(lane_ids=lane_ids, states=states, stop_points=stop_points)


def _roadgraph_features(f: _Features) -> tuple[list[tuple[int, int, np.ndarray]], bool]:
    """Valid samples grouped by feature id in sample order: [(id, type, (N, 3) xyz)], and
    whether the roadgraph filled every slot."""
    n = f.features["roadgraph_samples/id"].size if "roadgraph_samples/id" in f.features else 0
    if n == 0:
        return [], False
    xyz = f.get("roadgraph_samples/xyz", (n, 3), np.float64)
    ids = f.get("roadgraph_samples/id", (n,))
    types = f.get("roadgraph_samples/type", (n,))
    valid = f.get("roadgraph_samples/valid", (n,)) > 0
    valid &= np.isfinite(xyz).all(axis=1)
    full = n >= ROADGRAPH_SLOTS and bool(valid.all())
    keep = np.flatnonzero(valid)
    ids, types, xyz = ids[keep], types[keep], xyz[keep]
    order = np.argsort(ids, kind="stable")  # samples of one id stay in sample order
    starts = np.flatnonzero(np.r_[True, np.diff(ids[order]) != 0])
    out = []
    for group in np.split(order, starts[1:]):
        if group.size:
            values, counts = np.unique(types[group], return_counts=True)
            out.append((int(ids[group[0]]), int(values[np.argmax(counts)]), xyz[group]))
    return out, full


def _road_map(features: list[tuple[int, int, np.ndarray]]) -> tuple[RoadMap, list[str]]:
    road_map = RoadMap()
    skipped: dict[int, int] = {}
    for fid, kind, xyz in features:
        if kind in ROADGRAPH_LANE_TYPES:
            lane_type = ROADGRAPH_LANE_TYPES[kind]
            road_map.lanes[fid] = Lane(id=fid, polyline=xyz, type=int(lane_type),
                                       speed_limit_mps=DEFAULT_SPEED_LIMIT_MPS[lane_type], interpolating=False)
        elif kind in ROADGRAPH_ROAD_LINE_TYPES:
            road_map.road_lines[fid] = RoadLine(fid, int(ROADGRAPH_ROAD_LINE_TYPES[kind]), xyz)
        elif kind in ROADGRAPH_ROAD_EDGE_TYPES:
            road_map.road_edges[fid] = RoadEdge(fid, int(ROADGRAPH_ROAD_EDGE_TYPES[kind]), xyz)
        elif kind == ROADGRAPH_STOP_SIGN:
            road_map.stop_signs[fid] = StopSign(fid, [], xyz[0].copy())
        elif kind == ROADGRAPH_CROSSWALK:
            road_map.crosswalks[fid] = PolygonFeature(fid, xyz)
        elif kind == ROADGRAPH_SPEED_BUMP:
            road_map.speed_bumps[fid] = PolygonFeature(fid, xyz)
        else:
            skipped[kind] = skipped.get(kind, 0) + 1
    notes = [f"roadgraph type {k}: {v} feature(s) of unknown type skipped" for k, v in sorted(skipped.items())]
    return road_map, notes


# ---------------------------------------------------------------------------------------------
# Inference of what the format lacks


def _pairs_within(query_xy: np.ndarray, points_xy: np.ndarray, radius_m: float) -> tuple[np.ndarray, np.ndarray]:
    """(query index, point index) of every pair closer than ``radius_m`` (an STRtree query)."""
    if len(query_xy) == 0 or len(points_xy) == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    tree = STRtree(shapely.points(points_xy))
    q, p = tree.query(shapely.points(query_xy), predicate="dwithin", distance=radius_m)
    order = np.lexsort((p, q))
    return q[order], p[order]


def _end_directions(xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit direction at a polyline's start and at its end."""
    def unit(v):
        norm = np.linalg.norm(v)
        return v / norm if norm > 0 else v
    return unit(xy[1] - xy[0]), unit(xy[-1] - xy[-2])


def infer_lane_links(lanes: dict[int, Lane]) -> int:
    """Fill ``entry_lanes`` / ``exit_lanes`` by matching lane ends to lane starts; returns the
    number of links made."""
    usable = [lid for lid in sorted(lanes) if len(lanes[lid].polyline) >= 2]
    if not usable:
        return 0
    starts = np.array([lanes[l].polyline[0] for l in usable])
    ends = np.array([lanes[l].polyline[-1] for l in usable])
    dirs = [_end_directions(lanes[l].polyline[:, :2]) for l in usable]
    cos_max = np.cos(np.radians(LINK_MAX_HEADING_DIFF_DEG))
    links = 0
    for i, j in zip(*(x.tolist() for x in _pairs_within(ends[:, :2], starts[:, :2], LINK_RADIUS_M + COORDINATE_RESOLUTION_M))):
        if j == i or abs(starts[j, 2] - ends[i, 2]) > LINK_MAX_DZ_M:
            continue
        if float(np.dot(dirs[i][1], dirs[j][0])) < cos_max:
            continue
        a, b = lanes[usable[i]], lanes[usable[j]]
        a.exit_lanes.append(b.id)
        b.entry_lanes.append(a.id)
        links += 1
    for lane in lanes.values():
        lane.exit_lanes.sort()
        lane.entry_lanes.sort()
    return links


def _sample_directions(xy: np.ndarray) -> np.ndarray:
    """Unit direction at every sample (central differences; one-sided at the ends)."""
    d = np.gradient(xy, axis=0) if len(xy) >= 2 else np.zeros_like(xy)
    norm = np.linalg.norm(d, axis=1, keepdims=True)
    return np.divide(d, norm, out=np.zeros_like(d), where=norm > 0)


class _Samples:
    """Every sample of a set of polylines, flat: owner feature id, index in it, xy, direction."""

    def __init__(self, polylines: dict[int, np.ndarray]):
        ids = sorted(k for k, p in polylines.items() if len(p) >= 2)
        self.ids = ids
        self.owner = np.concatenate([np.full(len(polylines[k]), k) for k in ids]) if ids else np.zeros(0, int)
        self.index = np.concatenate([np.arange(len(polylines[k])) for k in ids]) if ids else np.zeros(0, int)
        self.xy = np.vstack([polylines[k][:, :2] for k in ids]) if ids else np.zeros((0, 2))
        self.dir = np.vstack([_sample_directions(polylines[k][:, :2]) for k in ids]) if ids else np.zeros((0, 2))

    def beside(self, other: _Samples, offset_m: tuple[float, float], max_angle_deg: float,
               same_direction: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Pairs (sample of self, sample of other, signed lateral offset, > 0 on the left) where the
        other sample lies beside this one (within half a spacing along it) at ``offset_m`` and
        runs parallel (either way round unless ``same_direction``)."""
        q, s = _pairs_within(self.xy, other.xy, offset_m[1])
        rel = other.xy[s] - self.xy[q]
        d = self.dir[q]
        along = np.einsum("ij,ij->i", rel, d)
        lateral = d[:, 0] * rel[:, 1] - d[:, 1] * rel[:, 0]
        cos = np.einsum("ij,ij->i", other.dir[s], d)
        limit = np.cos(np.radians(max_angle_deg))
        parallel = cos >= limit if same_direction else np.abs(cos) >= limit
        ok = parallel & (np.abs(along) <= 0.5) & (np.abs(lateral) >= offset_m[0]) & (np.abs(lateral) <= offset_m[1])
        return q[ok], s[ok], lateral[ok]


def _nearest_per_side(q: np.ndarray, s: np.ndarray, lateral: np.ndarray, n: int, side: int) -> np.ndarray:
    """Index of the nearest candidate ``s`` on one side (+1 left, -1 right) of each of the ``n``
    query samples, -1 where there is none."""
    out = np.full(n, -1)
    m = lateral * side > 0
    q, s, dist = q[m], s[m], np.abs(lateral[m])
    order = np.lexsort((dist, q))
    first = np.unique(q[order], return_index=True)[1]
    out[q[order][first]] = s[order][first]
    return out


def _runs(values: np.ndarray) -> list[tuple[int, int, int]]:
    """Runs of equal non-negative values at least ``MIN_SIDE_BY_SIDE_SAMPLES`` long:
    [(value, first index, last index)]."""
    if values.size == 0:
        return []
    starts = np.flatnonzero(np.r_[True, values[1:] != values[:-1]])
    ends = np.r_[starts[1:], values.size] - 1
    return [(int(values[a]), int(a), int(b)) for a, b in zip(starts, ends)
            if values[a] >= 0 and b - a + 1 >= MIN_SIDE_BY_SIDE_SAMPLES]


def _lane_slices(samples: _Samples) -> dict[int, slice]:
    bounds = np.flatnonzero(np.r_[True, samples.owner[1:] != samples.owner[:-1], True])
    return {int(samples.owner[a]): slice(int(a), int(b)) for a, b in zip(bounds[:-1], bounds[1:])}


def _is_turning_movement(lane: Lane, lanes: dict[int, Lane]) -> bool:
    """True for a lane that turns by ``TURN_MIN_DEG`` or more, leaves a fan-out (its predecessor
    has other successors) or joins a merge (its successor has other predecessors): the shapes of
    the movements inside an intersection (run after ``infer_lane_links``)."""
    if len(lane.polyline) < 2:
        return False
    start, end = _end_directions(lane.polyline[:, :2])
    if float(np.dot(start, end)) <= np.cos(np.radians(TURN_MIN_DEG)):
        return True
    return (any(len(lanes[e].exit_lanes) > 1 for e in lane.entry_lanes)
            or any(len(lanes[x].entry_lanes) > 1 for x in lane.exit_lanes))


def infer_lane_boundaries(road_map: RoadMap) -> int:
    """Fill ``left_boundaries`` / ``right_boundaries`` with the road lines and edges beside a
    lane over at least ``BOUNDED_MIN_SHARE`` of its samples: on either side, or on both for a
    lane shaped like a movement inside an intersection, or beside one (a right turn runs along
    the kerb round the corner with nothing on its left). Returns the number of lanes bounded
    (run after ``infer_lane_links`` and ``infer_lane_neighbors``)."""
    lines = {fid: l.polyline for fid, l in road_map.road_lines.items()}
    lines.update({fid: e.polyline for fid, e in road_map.road_edges.items()})
    if not lines or not road_map.lanes:  # nothing to bound with (a map of lanes only), or nothing to bound
        return 0
    types = {fid: int(l.type) for fid, l in road_map.road_lines.items()}
    types.update({fid: int(RoadLineType.UNKNOWN) for fid in road_map.road_edges})
    lanes = _Samples({lid: lane.polyline for lid, lane in road_map.lanes.items()})
    others = _Samples(lines)
    q, s, lat = lanes.beside(others, (BOUNDARY_MIN_OFFSET_M, BOUNDARY_MAX_OFFSET_M), BOUNDARY_MAX_ANGLE_DEG,
                             same_direction=False)
    n = lanes.xy.shape[0]
    owner = {side: np.where((k := _nearest_per_side(q, s, lat, n, side)) >= 0, others.owner[np.maximum(k, 0)], -1)
             for side in (+1, -1)}
    movements = {lid for lid, lane in road_map.lanes.items() if _is_turning_movement(lane, road_map.lanes)}
    # A straight movement beside a turning one (the through lane next to a left-turn lane) is
    # inside the intersection too.
    movements |= {lid for lid, lane in road_map.lanes.items()
                  if any(n.feature_id in movements for n in (*lane.left_neighbors, *lane.right_neighbors))}
    bounded = 0
    for lid, sl in _lane_slices(lanes).items():
        left, right = owner[+1][sl], owner[-1][sl]
        lane = road_map.lanes[lid]
        shares = sorted(((left >= 0).mean(), (right >= 0).mean()))
        if (shares[0] if lid in movements else shares[1]) < BOUNDED_MIN_SHARE:
            continue
        for per_sample, target in ((left, lane.left_boundaries), (right, lane.right_boundaries)):
            target.extend(BoundarySegment(lo, hi, fid, types[fid]) for fid, lo, hi in _runs(per_sample))
        bounded += 1
    return bounded


def infer_lane_neighbors(lanes: dict[int, Lane]) -> int:
    """Fill ``left_neighbors`` / ``right_neighbors`` with parallel same-direction lanes beside
    each lane; returns the number of neighbour relations made."""
    samples = _Samples({lid: lane.polyline for lid, lane in lanes.items()})
    beside = [samples.beside(samples, offsets, NEIGHBOR_MAX_ANGLE_DEG, same_direction=True)
              for offsets in (NEIGHBOR_OFFSET_M, (0.0, OVERLAP_M))]
    q, s, lat = (np.concatenate(parts) for parts in zip(*beside))
    keep = samples.owner[q] != samples.owner[s]
    q, s, lat = q[keep], s[keep], lat[keep]
    made = 0
    side_of = np.where(lat >= 0, 1, -1)
    pairs = np.column_stack([samples.owner[q], samples.owner[s], side_of])
    if pairs.size == 0:
        return 0
    keys, inverse = np.unique(pairs, axis=0, return_inverse=True)
    inverse = inverse.ravel()
    for k, (lid, nid, side) in enumerate(keys.tolist()):
        m = inverse == k
        if np.unique(q[m]).size < MIN_SIDE_BY_SIDE_SAMPLES:
            continue
        self_idx, other_idx = samples.index[q[m]], samples.index[s[m]]
        target = lanes[lid].left_neighbors if side > 0 else lanes[lid].right_neighbors
        target.append(LaneNeighbor(int(nid), int(self_idx.min()), int(self_idx.max()),
                                   int(other_idx.min()), int(other_idx.max())))
        made += 1
    return made


def _heading_change_deg(a: np.ndarray, b: np.ndarray) -> float:
    """Angle (deg) between two unit directions."""
    return float(np.degrees(np.arccos(np.clip(a @ b, -1.0, 1.0))))


def enters_junction(lane_id: int, lanes: dict[int, Lane], lines: dict[int, shapely.LineString],
                    tree: STRtree, tree_ids: list[int]) -> bool:
    """Whether the end of lane ``lane_id`` leads into a junction, from the inferred links: it
    forks (two or more exits), or its one exit merges with another lane (two or more entries),
    turns (its end heading differs from this lane's by ``JUNCTION_TURN_DEG`` or more) or crosses
    another lane. What is left is a plain continuation, where a lane's polyline goes on as another
    lane of the same road (WOMD splits lanes mid-road): no stop line there. A lane with no exit
    (the map's edge) leads nowhere on the map."""
    exits = [e for e in lanes[lane_id].exit_lanes if e in lines]
    if len(exits) != 1:
        return len(exits) > 1
    exit_lane = lanes[exits[0]]
    if len(exit_lane.entry_lanes) > 1:
        return True
    turn = _heading_change_deg(_end_directions(lanes[lane_id].polyline[:, :2])[1],
                               _end_directions(exit_lane.polyline[:, :2])[1])
    if turn >= JUNCTION_TURN_DEG:
        return True
    line = lines[exits[0]]
    return any(line.crosses(lines[tree_ids[j]]) for j in tree.query(line) if tree_ids[j] != exits[0])


def infer_stop_sign_lanes(road_map: RoadMap) -> int:
    """Give each stop sign the lanes of the approach it stops (``docs/converter.md``, "Stop-sign
    lanes"): a WOMD stop sign is a point beside the road near the stop line, and it controls the
    lanes that end at that line entering the junction, pointing past it.

    A lane is a candidate for a sign when it is bounded (not inside an intersection: run after
    ``infer_lane_boundaries``), its end enters a junction (``enters_junction``), and the sign
    stands on its right (right-hand traffic, WOMD's US cities) within ``STOP_SIGN_MAX_LATERAL_M``
    across and at most ``STOP_SIGN_ALONG_M`` before (or 1 m past) its end; a lane beside several
    signs goes to the nearest. A candidate that another candidate of the same sign leads into
    starts at the stop line (the junction's first piece) and is dropped. Of the rest the sign
    keeps one approach: those whose end
    heading is within ``APPROACH_MAX_HEADING_DIFF_DEG`` of the nearest one's (a sign faces one
    direction of traffic; lanes of a crossing road ending beside it are not its own). Returns
    the number of lanes given a sign."""
    signs = sorted(road_map.stop_signs.values(), key=lambda sg: sg.id)
    if not signs:
        return 0
    lanes = road_map.lanes
    tree_ids = [lid for lid in sorted(lanes) if len(lanes[lid].polyline) >= 2]
    lines = {lid: shapely.LineString(lanes[lid].polyline[:, :2]) for lid in tree_ids}
    tree = STRtree([lines[lid] for lid in tree_ids])
    positions = np.array([sg.position[:2] for sg in signs])
    candidates: dict[int, list[tuple[float, int, np.ndarray]]] = {}  # sign index -> (distance, lane, end direction)
    for lid in tree_ids:
        lane = lanes[lid]
        if not (lane.left_boundaries or lane.right_boundaries):
            continue  # lanes inside an intersection end beside signs too, but are not stopped by them
        rel = positions - lane.polyline[-1, :2]
        direction = _end_directions(lane.polyline[:, :2])[1]
        lateral = direction[0] * rel[:, 1] - direction[1] * rel[:, 0]
        along = rel @ direction
        ok = (lateral >= -STOP_SIGN_MAX_LATERAL_M) & (lateral < 0) & (along >= -STOP_SIGN_ALONG_M) & (along <= 1.0)
        if not ok.any() or not enters_junction(lid, lanes, lines, tree, tree_ids):
            continue
        distance = np.hypot(rel[:, 0], rel[:, 1])
        nearest = np.flatnonzero(ok)[np.argmin(distance[ok])]
        candidates.setdefault(int(nearest), []).append((float(distance[nearest]), lid, direction))
    made = 0
    for k, found in sorted(candidates.items()):
        own = {lid for _, lid, _ in found}
        # A lane that another candidate of the sign leads into starts at (or past) the stop
        # line: the junction's first piece, not the approach.
        found = sorted((c for c in found if not own.intersection(lanes[c[1]].entry_lanes)), key=lambda c: (c[0], c[1]))
        heading = found[0][2]
        for _, lid, direction in found:
            if _heading_change_deg(heading, direction) <= APPROACH_MAX_HEADING_DIFF_DEG:
                signs[k].lanes.append(lid)
                made += 1
        signs[k].lanes.sort()
    return made


# ---------------------------------------------------------------------------------------------
# Records -> scenarios


def decode_tf_example(data: bytes, path: str | os.PathLike = "<bytes>", offset: int = 0) -> Scenario:
    """One tf.Example record -> a validated Scenario whose provenance lists what was inferred."""
    f = _Features(parse_tf_example(data, path, offset), path, offset)
    scenario_id = f.features[SCENARIO_ID_KEY][0].decode("utf-8", "replace") if f.features[SCENARIO_ID_KEY] else ""
    if not scenario_id:
        raise TfExampleError(path, offset, "WOMD tf.Example record with an empty scenario/id")
    tracks, timestamps, flags = _tracks(f)
    sdc = np.flatnonzero(flags["state/is_sdc"] > 0)
    if tracks.num_tracks == 0 or sdc.size == 0:
        raise TfExampleError(path, offset, f"tf.Example scenario {scenario_id}: no valid agent marked state/is_sdc")
    features, full = _roadgraph_features(f)
    road_map, notes = _road_map(features)
    links = infer_lane_links(road_map.lanes)
    neighbors = infer_lane_neighbors(road_map.lanes)
    bounded = infer_lane_boundaries(road_map)
    stop_lanes = infer_stop_sign_lanes(road_map)
    notes += [f"{links} lane links inferred (end-to-start within {LINK_RADIUS_M} m and "
              f"{LINK_MAX_HEADING_DIFF_DEG:.0f} deg)",
              f"{bounded} of {len(road_map.lanes)} lanes bounded by road lines/edges",
              f"{neighbors} neighbour relations, {stop_lanes} stop-sign lanes inferred",
              "speed limits are defaults by lane type"]
    if full:
        notes.append(f"roadgraph fills all {ROADGRAPH_SLOTS} samples: the map is cut off at its edge")
    scenario = Scenario(
        scenario_id=scenario_id,
        timestamps_seconds=timestamps,
        current_time_index=f.spans[0][1],
        sdc_track_index=int(sdc[0]),
        tracks=tracks,
        objects_of_interest=[int(i) for i in tracks.ids[flags["state/objects_of_interest"] > 0]],
        tracks_to_predict=[int(i) for i in np.flatnonzero(flags["state/tracks_to_predict"] > 0)],
        road_map=road_map,
        signals=_signals(f),
    )
    try:
        scenario.validate()
    except ValueError as exc:
        raise TfExampleError(path, offset, str(exc)) from None
    scenario.provenance = Provenance(format="tf_example", inferred=INFERRED_FIELDS, map_cut_at_edge=full,
                                     notes=tuple(notes))
    return scenario


def read_tf_example_at(path: str | os.PathLike, offset: int) -> Scenario:
    """Decode the tf.Example record at ``offset`` of a TFRecord file."""
    return decode_tf_example(read_record_at(path, offset), path, offset)


def iter_tf_examples(path: str | os.PathLike, skip_bad: bool = False,
                     errors: list[RecordError] | None = None) -> Iterator[Scenario]:
    """Every scenario of one TFRecord file of tf.Example records (``skip_bad`` as in
    ``womd_reader.iter_scenarios``)."""
    return iter_decoded(path, decode_tf_example, skip_bad, errors)
