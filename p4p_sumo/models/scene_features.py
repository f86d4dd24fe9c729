"""Vector features of a scene, shared by every learned model (the relation predictor, TNT,
DenseTNT): agents' histories and lane chunks, in the frame of one agent (the ego, a reactive
agent, or the agent whose trajectory is predicted).

Why one module for training and run time, and for all models: a model only works if the vectors
it sees in the closed loop are built exactly as in training. Agents come as observed histories
(the ``PredictionInput`` layout: ``(A, 11, STATE_DIM)`` states plus a validity mask; training
takes the same window out of the log), and the map comes as a ``LaneMap``: lane centre lines
resampled at a fixed spacing and cut into fixed-length chunks. A ``LaneMap`` is built either from
WOMD lanes (``from_road_map``, training) or from the SUMO lane graph (``from_sumo_lane_graph``,
run time); the converter made the SUMO lane shapes from the WOMD polylines, and resampling
removes the difference in point spacing (WOMD: 0.5 m; SUMO: simplified shapes), so both give the
same chunks up to where lanes are split.

Frame: centred on the ego's box centre at the current step, rotated so the ego's heading points
along +y (M2I; docs/relation.md, "Model"). Positions are divided by ``position_scale_m``, speeds by
``speed_scale_mps`` and sizes by ``size_scale_m`` so inputs are of order 1.

Polylines of one scene, in slot order: slot 0 the ego, then the target agents (whose relation to
the ego the relation predictor asks; TNT / DenseTNT ask about none), then the other agents valid
now, nearest first, up to ``max_agents`` agents in all (targets are always kept), then up to
``max_map_polylines`` lane chunks within ``map_radius_m`` of the ego, nearest first. Every
polyline has ``vectors_per_polyline`` (10) vectors:

* an agent: one vector per pair of consecutive history steps (11 steps -> 10 vectors), valid when
  both steps are; an agent seen only now gets one zero-length vector at its current state, so
  it is not lost. Vector features: start and end position, then the *end* state's heading
  (cos, sin), velocity, length, width, and time (s, <= 0, relative to now) — M2I's
  ``[x, y, length, width, heading, vx, vy]`` of consecutive states;
* a lane chunk: ``vectors_per_polyline`` consecutive segments of the resampled centre line
  (``map_spacing_m`` apart, so 20 m by default), features start, end and direction.

One-hot columns tell lanes, the ego and the agent types apart (``VectorColumn``).
"""

from __future__ import annotations

import enum
from dataclasses import asdict, dataclass

import numpy as np

from p4p_sumo.scenario import STEP_S, ObjectType, RoadMap, StateColumn
from p4p_sumo.trajectory import HISTORY_STEPS


class VectorColumn(enum.IntEnum):
    """Column of one vector ``(..., VECTOR_DIM)``."""

    X_START = 0  # ego frame, / position_scale_m
    Y_START = 1
    X_END = 2
    Y_END = 3
    COS_HEADING = 4  # agent: heading at the end state; lane: segment direction (ego frame)
    SIN_HEADING = 5
    VX = 6  # ego frame, / speed_scale_mps (0 for lanes)
    VY = 7
    LENGTH = 8  # / size_scale_m (0 for lanes)
    WIDTH = 9
    TIME_S = 10  # time of the end state relative to now, s (0 for lanes)
    IS_LANE = 11
    IS_EGO = 12
    VEHICLE = 13
    PEDESTRIAN = 14
    CYCLIST = 15
    OTHER_AGENT = 16


VECTOR_DIM = len(VectorColumn)

_TYPE_COLUMN = {
    ObjectType.VEHICLE: VectorColumn.VEHICLE,
    ObjectType.PEDESTRIAN: VectorColumn.PEDESTRIAN,
    ObjectType.CYCLIST: VectorColumn.CYCLIST,
}
#: ``_TYPE_COLUMN`` as an array indexed by ``ObjectType`` code: one fancy index per scene where
#: looking each agent's type up (an enum construction per agent) was a tenth of a scene's cost
#: (the relation scenes here; TNT / DenseTNT's batched scenes, ``trajectory_models.features``).
TYPE_COLUMN_BY_CODE = np.array([_TYPE_COLUMN.get(ObjectType(code), VectorColumn.OTHER_AGENT)
                                 for code in range(max(ObjectType) + 1)], dtype=np.int64)


@dataclass(frozen=True)
class FeatureConfig:
    """How a scene becomes vectors. Stored with the weights: a model only runs with its own."""

    max_agents: int = 32
    max_map_polylines: int = 64
    map_radius_m: float = 80.0
    map_spacing_m: float = 2.0
    vectors_per_polyline: int = HISTORY_STEPS - 1
    position_scale_m: float = 20.0
    speed_scale_mps: float = 10.0
    size_scale_m: float = 5.0

    def validate(self) -> None:
        if self.vectors_per_polyline != HISTORY_STEPS - 1:
            raise ValueError(f"FeatureConfig: vectors_per_polyline must be {HISTORY_STEPS - 1} (11 history steps)")
        if self.max_agents < 1 or self.max_map_polylines < 0:
            raise ValueError("FeatureConfig: max_agents must be >= 1 and max_map_polylines >= 0")
        if min(self.map_radius_m, self.map_spacing_m, self.position_scale_m, self.speed_scale_mps, self.size_scale_m) <= 0:
            raise ValueError("FeatureConfig: distances and scales must be positive")

    def to_dict(self) -> dict:
        return asdict(self)


# --------------------------------------------------------------------------------------------
# The map
# --------------------------------------------------------------------------------------------


def resample_polyline(points_xy: np.ndarray, spacing_m: float) -> np.ndarray:
    """``(N, 2)`` -> ``(M, 2)`` points evenly spaced along the polyline, at most ``spacing_m``
    apart, both ends kept. Fewer than two distinct points -> ``(0, 2)``."""
    pts = np.asarray(points_xy, dtype=np.float64)[:, :2]
    if len(pts) < 2:
        return np.zeros((0, 2))
    seg = np.hypot(*np.diff(pts, axis=0).T)
    keep = np.concatenate([[True], seg > 1e-6])
    pts = pts[keep]
    if len(pts) < 2:
        return np.zeros((0, 2))
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    n = max(int(np.ceil(cum[-1] / spacing_m)), 1)
    s = np.linspace(0.0, cum[-1], n + 1)
    return np.stack([np.interp(s, cum, pts[:, 0]), np.interp(s, cum, pts[:, 1])], axis=-1)


@dataclass(frozen=True)
class LaneMap:
    """Lane centre lines as fixed-length chunks, world coordinates.

    ``points[c]`` is ``(V + 1, 2)``: the chunk's ``num_vectors[c]`` segments, padded by repeating
    the last point. Build once per map (per run, per scenario); queries are vectorised.
    """

    points: np.ndarray  # (C, V + 1, 2) float64
    num_vectors: np.ndarray  # (C,) int64

    @classmethod
    def from_polylines(cls, polylines, config: FeatureConfig) -> "LaneMap":
        v = config.vectors_per_polyline
        chunks, counts = [], []
        for poly in polylines:
            pts = resample_polyline(poly, config.map_spacing_m)
            if len(pts) < 2:
                continue
            for start in range(0, len(pts) - 1, v):
                part = pts[start : start + v + 1]
                padded = np.vstack([part, np.repeat(part[-1:], v + 1 - len(part), axis=0)])
                chunks.append(padded)
                counts.append(len(part) - 1)
        if not chunks:
            return cls(np.zeros((0, v + 1, 2)), np.zeros(0, dtype=np.int64))
        return cls(np.stack(chunks), np.asarray(counts, dtype=np.int64))

    @classmethod
    def from_road_map(cls, road_map: RoadMap, config: FeatureConfig) -> "LaneMap":
        """From WOMD lane centres (training), in lane-id order (deterministic)."""
        return cls.from_polylines([road_map.lanes[k].polyline for k in sorted(road_map.lanes)], config)

    @classmethod
    def from_sumo_lane_graph(cls, graph, config: FeatureConfig) -> "LaneMap":
        """From a ``SumoLaneGraph``'s lane shapes (run time), in its stable lane order."""
        return cls.from_polylines(graph.shapes, config)

    def __len__(self) -> int:
        return int(self.num_vectors.shape[0])

    def nearest_chunks(self, centre_xy: np.ndarray, radius_m: float, max_chunks: int) -> np.ndarray:
        """Indices of the chunks with a point within ``radius_m`` of ``centre_xy``, nearest first
        (ties by index), at most ``max_chunks``."""
        if len(self) == 0 or max_chunks == 0:
            return np.zeros(0, dtype=np.int64)
        d = np.hypot(self.points[..., 0] - centre_xy[0], self.points[..., 1] - centre_xy[1]).min(axis=1)
        near = np.flatnonzero(d <= radius_m)
        order = near[np.argsort(d[near], kind="stable")]
        return order[:max_chunks]


# --------------------------------------------------------------------------------------------
# One scene
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Scene:
    """The vectors of one scene (one ego frame), ready for the encoder.

    ``target_slots[i]`` is the polyline slot of the i-th asked target agent; the ego is slot 0.
    ``agent_indices[slot]`` maps agent slots back to rows of the input history.
    """

    vectors: np.ndarray  # (P, V, VECTOR_DIM) float32
    vector_mask: np.ndarray  # (P, V) bool
    target_slots: np.ndarray  # (n,) int64
    agent_indices: np.ndarray  # (num_agent_slots,) int64

    @property
    def num_polylines(self) -> int:
        return int(self.vectors.shape[0])

    def validate(self) -> None:
        p, v, d = self.vectors.shape
        if d != VECTOR_DIM or self.vector_mask.shape != (p, v):
            raise ValueError(f"scene: vectors {self.vectors.shape} / mask {self.vector_mask.shape} disagree")
        if self.target_slots.size and (self.target_slots.min() < 1 or self.target_slots.max() >= self.agent_indices.size):
            raise ValueError("scene: target slots must be agent slots other than the ego's (0)")


def _rotation(heading_rad: float) -> np.ndarray:
    """2x2 matrix taking world vectors into the frame whose +y is ``heading_rad``."""
    a = np.pi / 2.0 - heading_rad
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s], [s, c]])


def _select_agents(history: np.ndarray, valid_now: np.ndarray, ego_index: int, targets: np.ndarray,
                   config: FeatureConfig) -> np.ndarray:
    """Agent rows in slot order: ego, targets, then the nearest other agents valid now."""
    ego_xy = history[ego_index, -1, StateColumn.X : StateColumn.Y + 1]
    chosen = [ego_index] + [int(t) for t in targets]
    room = config.max_agents - len(chosen)
    if room > 0:
        taken = np.zeros(history.shape[0], dtype=bool)
        taken[chosen] = True
        others = np.flatnonzero(valid_now & ~taken)
        d = np.hypot(*(history[others, -1, StateColumn.X : StateColumn.Y + 1] - ego_xy).T)
        others, d = others[d <= config.map_radius_m], d[d <= config.map_radius_m]
        chosen += others[np.argsort(d, kind="stable")][:room].tolist()
    return np.asarray(chosen, dtype=np.int64)


def _type_columns(object_types: np.ndarray) -> np.ndarray:
    """``(S,)`` ``ObjectType`` codes -> the one-hot column of each (``_TYPE_COLUMN``); a code
    that is no ``ObjectType`` raises ``ValueError`` as ``ObjectType(code)`` does."""
    codes = np.asarray(object_types).astype(np.int64)
    unknown = (codes < 0) | (codes >= TYPE_COLUMN_BY_CODE.size)
    if unknown.any():
        ObjectType(int(codes[unknown][0]))  # raises
    return TYPE_COLUMN_BY_CODE[codes]


def agent_vectors(history: np.ndarray, history_valid: np.ndarray, object_types: np.ndarray, is_ego: np.ndarray,
                  origin_xy: np.ndarray, heading_rad: float, config: FeatureConfig) -> tuple[np.ndarray, np.ndarray]:
    """``(S, 11, STATE_DIM)`` histories -> ``(S, 10, VECTOR_DIM)`` vectors and ``(S, 10)`` mask."""
    rot = _rotation(heading_rad)
    valid = np.asarray(history_valid, dtype=bool)
    states = np.where(valid[..., None], history, 0.0)  # NaN / stale values never leak
    xy = (states[..., StateColumn.X : StateColumn.Y + 1] - origin_xy) @ rot.T / config.position_scale_m
    vel = states[..., StateColumn.VX : StateColumn.VY + 1] @ rot.T / config.speed_scale_mps
    heading = states[..., StateColumn.HEADING] + (np.pi / 2.0 - heading_rad)
    start, end = xy[:, :-1], xy[:, 1:].copy()
    mask = valid[:, :-1] & valid[:, 1:]
    # Seen only now: one zero-length vector at the current state.
    alone = valid[:, -1] & ~mask.any(axis=1)
    start = start.copy()
    start[alone, -1] = end[alone, -1]
    mask[alone, -1] = True

    s, v = mask.shape
    out = np.zeros((s, v, VECTOR_DIM), dtype=np.float32)
    out[..., VectorColumn.X_START : VectorColumn.Y_START + 1] = start
    out[..., VectorColumn.X_END : VectorColumn.Y_END + 1] = end
    out[..., VectorColumn.COS_HEADING] = np.cos(heading[:, 1:])
    out[..., VectorColumn.SIN_HEADING] = np.sin(heading[:, 1:])
    out[..., VectorColumn.VX : VectorColumn.VY + 1] = vel[:, 1:]
    out[..., VectorColumn.LENGTH] = states[:, 1:, StateColumn.LENGTH] / config.size_scale_m
    out[..., VectorColumn.WIDTH] = states[:, 1:, StateColumn.WIDTH] / config.size_scale_m
    out[..., VectorColumn.TIME_S] = STEP_S * (np.arange(1, v + 1) - v)
    out[..., VectorColumn.IS_EGO] = np.asarray(is_ego, dtype=np.float32)[:, None]
    type_cols = _type_columns(object_types)
    out[np.arange(s), :, type_cols] = 1.0
    out[~mask] = 0.0
    return out, mask


def lane_vectors(lane_map: LaneMap, chunks: np.ndarray, origin_xy: np.ndarray, heading_rad: float,
                 config: FeatureConfig) -> tuple[np.ndarray, np.ndarray]:
    """Chunks of ``lane_map`` -> ``(C, V, VECTOR_DIM)`` vectors and ``(C, V)`` mask, ego frame."""
    v = config.vectors_per_polyline
    pts = (lane_map.points[chunks] - origin_xy) @ _rotation(heading_rad).T  # (C, V+1, 2)
    seg = pts[:, 1:] - pts[:, :-1]
    norm = np.maximum(np.hypot(seg[..., 0], seg[..., 1]), 1e-9)
    mask = np.arange(v)[None, :] < lane_map.num_vectors[chunks][:, None]
    out = np.zeros((chunks.size, v, VECTOR_DIM), dtype=np.float32)
    out[..., VectorColumn.X_START : VectorColumn.Y_START + 1] = pts[:, :-1] / config.position_scale_m
    out[..., VectorColumn.X_END : VectorColumn.Y_END + 1] = pts[:, 1:] / config.position_scale_m
    out[..., VectorColumn.COS_HEADING] = seg[..., 0] / norm
    out[..., VectorColumn.SIN_HEADING] = seg[..., 1] / norm
    out[..., VectorColumn.IS_LANE] = 1.0
    out[~mask] = 0.0
    return out, mask


def build_scene(history: np.ndarray, history_valid: np.ndarray, object_types: np.ndarray, ego_index: int,
                target_indices: np.ndarray, lane_map: LaneMap, config: FeatureConfig) -> Scene:
    """The vectors of the scene seen from ``ego_index``, asking about ``target_indices``.

    ``history`` ``(A, 11, STATE_DIM)`` and ``history_valid`` ``(A, 11)`` as in
    ``PredictionInput`` (the last row is now); the ego must be valid now.
    """
    if not history_valid[ego_index, -1]:
        raise ValueError(f"scene features: the ego (row {ego_index}) is not valid at the current step")
    targets = np.asarray(target_indices, dtype=np.int64)
    if (targets == ego_index).any():
        raise ValueError("scene features: the ego cannot be its own target")
    # Repeated targets share one slot.
    unique_targets, first_index, inverse = np.unique(targets, return_index=True, return_inverse=True)
    first_seen = np.sort(first_index)
    ordered = targets[first_seen]
    rows = _select_agents(history, history_valid[:, -1], ego_index, ordered, config)
    ego_state = history[ego_index, -1]
    origin = ego_state[[StateColumn.X, StateColumn.Y]].astype(np.float64)
    heading = float(ego_state[StateColumn.HEADING])
    is_ego = rows == ego_index
    a_vec, a_mask = agent_vectors(history[rows], history_valid[rows], object_types[rows], is_ego, origin, heading, config)
    chunks = lane_map.nearest_chunks(origin, config.map_radius_m, config.max_map_polylines)
    m_vec, m_mask = lane_vectors(lane_map, chunks, origin, heading, config)
    slot_of = {int(r): i for i, r in enumerate(rows)}
    target_slots = np.array([slot_of[int(t)] for t in unique_targets], dtype=np.int64)[inverse]
    return Scene(np.concatenate([a_vec, m_vec]), np.concatenate([a_mask, m_mask]), target_slots, rows)
