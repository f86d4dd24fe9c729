"""Agent-centric inputs of TNT / DenseTNT: one small scene per predicted agent, the candidate end
points of its trajectory, and (training) its future, all in the agent's own frame.

Why agent-centric (not one shared frame): a target-driven decoder reasons about *where this
agent can be in 8 s*; in the agent's frame (centred on its box, its heading along +y, as TNT
and DenseTNT normalise) the same manoeuvre looks the same wherever and however it happens, so a
small model trained on a few hundred scenarios generalises. The price is one scene per agent;
the scenes are small (the agent, its 5 nearest neighbours, the 20 nearest lane chunks) and all
agents of a step are encoded in one batch.

The scene vectors are the shared ones (``p4p_sumo.models.scene_features``, as the relation
predictor's): ``build_scene`` with the predicted agent in the ego slot (slot 0, ``IS_EGO`` set)
and no target queries, the ``LaneMap`` from WOMD lanes (training) or the SUMO lane graph (run
time) alike.

Candidates (``CandidateMap``): points on the lane centre lines, every
``lane_candidate_spacing_m`` (TNT: 2 m; DenseTNT: 1 m, "dense"), within the distance the agent
can reach in 8 s (``reach_m``), plus a fixed grid around the agent (``grid_*``) so that agents
off the lanes or standing still (pedestrians, parked cars) have candidates near their goal too.
When more lane points are in reach than ``max_lane_candidates``, they are thinned on a coarser
square grid (``thin_to_cap``), so coverage stays even in space, near and far alike; the
offsets (TNT) or the trajectory completion close the remaining gap. A candidate is
``(x, y, is_lane)`` in the agent frame, positions divided by ``position_scale_m``.
"""

from __future__ import annotations

import functools
from dataclasses import asdict, dataclass

import numpy as np

from p4p_sumo.scenario import STEP_S, StateColumn
from p4p_sumo.models.scene_features import TYPE_COLUMN_BY_CODE, VECTOR_DIM, FeatureConfig, LaneMap, VectorColumn, build_scene
from p4p_sumo.trajectory import HORIZON_STEPS

HORIZON_S = HORIZON_STEPS * STEP_S
CANDIDATE_DIM = 3  # x, y (agent frame, / position_scale_m), is_lane


@dataclass(frozen=True)
class TrajectoryFeatureConfig:
    """How an agent's scene and candidates are built. Stored with the weights."""

    max_agents: int = 6  # the predicted agent + its nearest neighbours valid now
    max_map_polylines: int = 20  # nearest lane chunks (20 m each)
    map_radius_m: float = 60.0
    lane_candidate_spacing_m: float = 2.0
    max_lane_candidates: int = 224
    grid_half_width_m: float = 12.0
    grid_spacing_m: float = 3.0
    #: Reach in 8 s: min_reach_m + reach_speed_factor * speed * 8 s, at most max_reach_m.
    min_reach_m: float = 90.0  # a car waiting at a light or a stop line may be 40-85 m on in 8 s
    reach_speed_factor: float = 1.2
    max_reach_m: float = 130.0
    #: Lane points further behind the agent than this are never candidates (agents do not reverse).
    behind_limit_m: float = 8.0

    def scene_config(self) -> FeatureConfig:
        return FeatureConfig(max_agents=self.max_agents, max_map_polylines=self.max_map_polylines,
                             map_radius_m=self.map_radius_m)

    @property
    def position_scale_m(self) -> float:
        return self.scene_config().position_scale_m

    def grid_points_m(self) -> np.ndarray:
        """``(G, 2)`` the fixed grid around the agent, agent frame, metres."""
        n = int(round(self.grid_half_width_m / self.grid_spacing_m))
        axis = self.grid_spacing_m * np.arange(-n, n + 1)
        gx, gy = np.meshgrid(axis, axis, indexing="ij")
        return np.stack([gx.ravel(), gy.ravel()], axis=-1)

    def validate(self) -> None:
        self.scene_config().validate()
        if self.lane_candidate_spacing_m <= 0 or self.grid_spacing_m <= 0 or self.grid_half_width_m < 0:
            raise ValueError("TrajectoryFeatureConfig: spacings must be positive")
        if self.max_lane_candidates < 1:
            raise ValueError("TrajectoryFeatureConfig: max_lane_candidates must be at least 1")
        if not 0 < self.min_reach_m <= self.max_reach_m:
            raise ValueError("TrajectoryFeatureConfig: need 0 < min_reach_m <= max_reach_m")

    def to_dict(self) -> dict:
        return asdict(self)


# --------------------------------------------------------------------------------------------
# Frames
# --------------------------------------------------------------------------------------------


def frame_rotations(heading_rad: np.ndarray) -> np.ndarray:
    """``(N,)`` headings -> ``(N, 2, 2)`` matrices taking world vectors into each agent's frame
    (heading along +y), the same rotation as the scene features use."""
    a = np.pi / 2.0 - np.asarray(heading_rad, dtype=np.float64)
    c, s = np.cos(a), np.sin(a)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)


def to_agent_frame(xy: np.ndarray, origin_xy: np.ndarray, heading_rad: np.ndarray) -> np.ndarray:
    """World points ``(N, ..., 2)`` -> agent frames (one per leading row)."""
    rot = frame_rotations(heading_rad)  # (N, 2, 2)
    rel = xy - origin_xy.reshape((-1,) + (1,) * (xy.ndim - 2) + (2,))
    flat = rel.reshape(rel.shape[0], -1, 2)
    return np.einsum("nij,npj->npi", rot, flat).reshape(rel.shape)


def to_world_frame(local_xy: np.ndarray, origin_xy: np.ndarray, heading_rad: np.ndarray) -> np.ndarray:
    """Inverse of ``to_agent_frame``: ``(N, ..., 2)`` agent-frame points -> world."""
    rot = frame_rotations(heading_rad)
    flat = local_xy.reshape(local_xy.shape[0], -1, 2)
    world = np.einsum("nji,npj->npi", rot, flat).reshape(local_xy.shape)
    return world + origin_xy.reshape((-1,) + (1,) * (local_xy.ndim - 2) + (2,))


# --------------------------------------------------------------------------------------------
# Candidates
# --------------------------------------------------------------------------------------------


#: Lane points are tested for reach in blocks of this many consecutive (map order) points, the
#: blocks whose bounding box is out of an agent's reach or behind it skipped (``lane_candidates``).
CANDIDATE_BLOCK = 32
#: A block is skipped only when it is further out than this (far above the round-off of either test).
_CANDIDATE_BLOCK_MARGIN_M = 1.0


@dataclass(frozen=True)
class CandidateBlocks:
    """A ``CandidateMap``'s points in blocks of ``CANDIDATE_BLOCK`` consecutive points (the last
    padded with NaN, which no test passes) and each block's bounding box: made once per map."""

    x: np.ndarray  # (K, B) float64
    y: np.ndarray  # (K, B) float64
    lo: np.ndarray  # (K, 2) the block's smallest x, y
    hi: np.ndarray  # (K, 2) its largest

    @classmethod
    def from_points(cls, points_xy: np.ndarray, block: int = CANDIDATE_BLOCK) -> "CandidateBlocks":
        k = -(-points_xy.shape[0] // block)
        padded = np.full((k * block, 2), np.nan)
        padded[: points_xy.shape[0]] = points_xy
        padded = padded.reshape(k, block, 2)
        return cls(np.ascontiguousarray(padded[..., 0]), np.ascontiguousarray(padded[..., 1]),
                   np.nanmin(padded, axis=1), np.nanmax(padded, axis=1))


@dataclass(frozen=True)
class CandidateMap:
    """All lane centre-line points at ``spacing_m`` (world frame), built once per map."""

    points_xy: np.ndarray  # (L, 2) float64

    @classmethod
    def from_lane_map(cls, lane_map: LaneMap, spacing_m: float) -> "CandidateMap":
        """Segment start points of every chunk, each segment cut into pieces of at most
        ``spacing_m`` (a chunk's end point is the next chunk's start)."""
        if len(lane_map) == 0:
            return cls(np.zeros((0, 2)))
        pts = lane_map.points  # (C, V+1, 2)
        v = pts.shape[1] - 1
        seg_len = np.hypot(*(pts[:, 1:] - pts[:, :-1]).transpose(2, 0, 1))
        pieces = max(int(np.ceil(float(seg_len.max(initial=0.0)) / spacing_m - 1e-9)), 1)
        frac = np.arange(pieces) / pieces  # (k,)
        start, end = pts[:, :-1, None, :], pts[:, 1:, None, :]
        sub = start + (end - start) * frac[None, None, :, None]  # (C, V, k, 2)
        real = np.arange(v)[None, :] < lane_map.num_vectors[:, None]  # (C, V)
        return cls(sub[real].reshape(-1, 2))

    def __len__(self) -> int:
        return int(self.points_xy.shape[0])

    @functools.cached_property
    def blocks(self) -> CandidateBlocks:
        """The points in blocks with their bounding boxes (``lane_candidates``), made at first use."""
        return CandidateBlocks.from_points(self.points_xy)


def reach_m(speed_mps: np.ndarray, config: TrajectoryFeatureConfig) -> np.ndarray:
    return np.minimum(config.min_reach_m + config.reach_speed_factor * np.asarray(speed_mps) * HORIZON_S,
                      config.max_reach_m)


def _first_per_cell(points_xy: np.ndarray, cell_m: float) -> np.ndarray:
    """Index of the first point in each occupied square cell of side ``cell_m``."""
    cells = np.floor(points_xy / cell_m).astype(np.int64)
    _, first = np.unique(cells[:, 0] * 1_000_003 + cells[:, 1], return_index=True)
    return first


def thin_to_cap(points_xy: np.ndarray, spacing_m: float, cap: int) -> np.ndarray:
    """Indices of at most ``cap`` of ``points_xy``, spread evenly in 2D: one point (the first
    in map order) per occupied cell of a square grid whose side is ``f * spacing_m``, ``f`` the
    smallest integer from ``ceil(len / cap)`` up (lane points are nearly one-dimensional, so
    that first guess mostly fits) whose cells fit under ``cap``; the first ``cap`` points if
    none up to 64 does."""
    n = points_xy.shape[0]
    if n <= cap:
        return np.arange(n)
    for f in range(max(2, -(-n // cap)), 65):
        first = _first_per_cell(points_xy, f * spacing_m)
        if first.size <= cap:
            return np.sort(first)
    return np.arange(cap)


def thin_to_cap_per_agent(owner: np.ndarray, points_xy: np.ndarray, num_agents: int, spacing_m: float,
                          cap: int) -> np.ndarray:
    """``thin_to_cap`` of every agent's points at once: ``points_xy`` ``(R, 2)``, point ``r``
    one of agent ``owner[r]``'s (``owner`` non-decreasing, each agent's points in its order) ->
    ``(R,)`` bool, True for the points ``thin_to_cap`` keeps of its agent's.

    Why: one ``np.unique`` and a dozen small numpy calls per agent were a third of a step's
    batch building (``build_agent_batch``); here each cell size tried is one sort over all the
    agents still over the cap. The same cells (the same float arithmetic), the same first point
    per cell, the same fall-back to the first ``cap`` points (``tests/test_tnt.py``).

    Cost: a handful of passes over the points per cell size tried (mostly one: lane points are
    nearly one-dimensional). A cell's key ``floor(x / cell) * 1_000_003 + floor(y / cell)`` is
    formed in float64, exact (whole numbers far below 2**53 for any point in reach), and made an
    integer, offset by agent, only at the first point of each run of equal keys, the points the
    sort sees (a third to a tenth of them)."""
    counts = np.bincount(owner, minlength=num_agents)
    agent_first = np.cumsum(counts) - counts
    x, y = points_xy[:, 0], points_xy[:, 1]
    factor = np.maximum(2, -(-counts // cap))  # thin_to_cap's first cell size, in spacings
    pending = counts > cap
    keep = ~pending[owner]  # agents under the cap keep every point; the others' kept points are set below
    while pending.any():
        last = pending & (factor > 64)  # no cell size up to 64 fits: the first ``cap`` points
        if last.any():
            rank = np.arange(owner.size) - agent_first[owner]
            mine = last[owner]
            keep[mine] = rank[mine] < cap
            pending &= ~last
            continue
        if pending.all():  # (the usual first pass: no gathers)
            rows, px, py = None, x, y
        else:
            rows = np.flatnonzero(pending[owner])  # the pending agents' points, agent by agent
            px, py = x[rows], y[rows]
        counts_here = counts[pending]
        cell_m = np.repeat(factor[pending] * spacing_m, counts_here)  # each point's agent's cell side
        cell_y = py / cell_m
        key = np.divide(px, cell_m, out=cell_m)
        np.floor(key, out=key)
        key *= 1_000_003
        key += np.floor(cell_y, out=cell_y)  # thin_to_cap's cell key (exact whole numbers)
        # Lane points come in map order, so consecutive points mostly share a cell: a cell's
        # first point is the first of a run of equal keys (a run ends at its agent's last point
        # too), and only the runs' first points are sorted.
        run = np.ones(key.size, dtype=bool)
        np.not_equal(key[1:], key[:-1], out=run[1:])
        run[np.cumsum(counts_here) - counts_here] = True  # (a pending agent has points)
        run_first = np.flatnonzero(run)
        starts = run_first if rows is None else rows[run_first]  # the runs' first points, rows of ``points_xy``
        start_key = key[run_first].astype(np.int64)
        start_key -= start_key.min()
        start_key += owner[starts] * (int(start_key.max()) + 1)  # one key per (agent, cell), agents apart
        order = np.argsort(start_key, kind="stable")  # a cell's first point comes first
        start_key = start_key[order]
        new_cell = np.ones(starts.size, dtype=bool)
        np.not_equal(start_key[1:], start_key[:-1], out=new_cell[1:])
        first = starts[order[new_cell]]
        fits = pending & (np.bincount(owner[first], minlength=num_agents) <= cap)
        keep[first[fits[owner[first]]]] = True
        pending &= ~fits
        factor[pending] += 1
    return keep


def lane_candidates(candidate_map: CandidateMap, origin_xy: np.ndarray, heading_rad: np.ndarray,
                    speed_mps: np.ndarray, config: TrajectoryFeatureConfig) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every agent's lane candidates: the lane points in reach (thinned when too many), agent
    frame, metres, as flat ``owner`` (non-decreasing agent index), ``x`` and ``y`` float64 arrays.
    An agent's points depend on its own origin, heading and speed alone (``FrameMemo``).

    Cost: the points are tested block by block (``CandidateBlocks``): a block whose bounding box
    is beyond an agent's reach, or wholly behind it, by more than a margin cannot hold a point in
    its reach, and is skipped for it (a quarter to two fifths of the (agent, point) pairs on the
    busy and WOMD maps, almost all behind the agent); the points of the other blocks get the elementwise arithmetic every
    point got (``dx``, ``dy``, the rotation of ``frame_rotations``, the squared distance), so the
    points in reach are the same, in map order, with the same coordinates; the frame's ``x`` is
    computed for those alone."""
    n = origin_xy.shape[0]
    if len(candidate_map) == 0 or n == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0), np.zeros(0)
    blocks = candidate_map.blocks
    a = np.pi / 2.0 - np.asarray(heading_rad, dtype=np.float64)
    cos_a, sin_a = np.cos(a), np.sin(a)
    reach = reach_m(speed_mps, config)
    ox, oy = origin_xy[:, 0], origin_xy[:, 1]
    # (agent, block) pairs that may hold a point in reach: the box's distance, and its furthest
    # extent ahead along the agent's +y (the frame's y is linear: its largest value is at a corner).
    gap_x = np.maximum(np.maximum(blocks.lo[None, :, 0] - ox[:, None], ox[:, None] - blocks.hi[None, :, 0]), 0.0)
    gap_y = np.maximum(np.maximum(blocks.lo[None, :, 1] - oy[:, None], oy[:, None] - blocks.hi[None, :, 1]), 0.0)
    near = gap_x * gap_x + gap_y * gap_y <= ((reach + _CANDIDATE_BLOCK_MARGIN_M) ** 2)[:, None]
    ahead_x = np.where(sin_a[:, None] > 0, blocks.hi[None, :, 0], blocks.lo[None, :, 0]) - ox[:, None]
    ahead_y = np.where(cos_a[:, None] > 0, blocks.hi[None, :, 1], blocks.lo[None, :, 1]) - oy[:, None]
    near &= sin_a[:, None] * ahead_x + cos_a[:, None] * ahead_y >= -config.behind_limit_m - _CANDIDATE_BLOCK_MARGIN_M
    agent, block = np.nonzero(near)  # agent by agent, blocks in map order
    c, s = cos_a[agent, None], sin_a[agent, None]
    dx = blocks.x[block]
    dx -= ox[agent, None]
    dy = blocks.y[block]
    dy -= oy[agent, None]
    product = np.empty_like(dx)
    local_y = s * dx
    local_y += np.multiply(c, dy, out=product)
    dist2 = dx * dx
    dist2 += np.multiply(dy, dy, out=product)  # no square root: compared with reach squared
    ok = dist2 <= (reach**2)[agent, None]  # (NaN padding: False)
    ok &= local_y >= -config.behind_limit_m
    flat = np.flatnonzero(ok)  # agent by agent, each in map order
    owner = agent[flat // dx.shape[1]]
    dx, dy = dx.ravel()[flat], dy.ravel()[flat]
    lane_x = cos_a[owner] * dx
    lane_x -= sin_a[owner] * dy
    lane_y = local_y.ravel()[flat]
    keep = thin_to_cap_per_agent(owner, np.stack([lane_x, lane_y], axis=-1), n, config.lane_candidate_spacing_m,
                                 config.max_lane_candidates)
    kept = np.flatnonzero(keep)  # one index array for the three takes (a boolean mask is scanned each time)
    return owner[kept], lane_x[kept], lane_y[kept]


@functools.lru_cache(maxsize=8)
def _scaled_grid(config: TrajectoryFeatureConfig, position_scale_m: float) -> np.ndarray:
    """``config.grid_points_m()`` as float32, divided (float32) by ``position_scale_m`` unless it
    is 1: the same for every step of a run, so made once (its meshgrid was a tenth of
    ``candidate_layout``). Read-only: shared by every call."""
    grid = config.grid_points_m().astype(np.float32)
    if position_scale_m != 1.0:
        grid /= np.float32(position_scale_m)
    grid.flags.writeable = False
    return grid


def candidate_layout(owner: np.ndarray, lane_x: np.ndarray, lane_y: np.ndarray, num_agents: int,
                     config: TrajectoryFeatureConfig, position_scale_m: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """``lane_candidates``' points and the grid, padded with zeros: ``(N, M, 3)`` float32
    ``(x, y, is_lane)`` and each agent's count ``(N,)``; an agent's lane points, then the grid.
    Positions in metres divided by ``position_scale_m`` (the network's inputs, ``build_agent_batch``).

    The division is float32, of the float32 positions, as dividing the finished layout's
    ``[..., :2]`` by the scale (what this replaces): the same bits, on the real points only
    instead of every padded slot's strided pair."""
    grid = _scaled_grid(config, position_scale_m)
    lane_x, lane_y = lane_x.astype(np.float32), lane_y.astype(np.float32)
    if position_scale_m != 1.0:
        scale = np.float32(position_scale_m)
        lane_x /= scale
        lane_y /= scale
    n = num_agents
    lane_counts = np.bincount(owner, minlength=n)
    counts = lane_counts + len(grid)
    m = int(counts.max(initial=0))
    out = np.zeros((n * m, CANDIDATE_DIM), dtype=np.float32)
    # Flat rows (agent * M + slot): one index array instead of (agent, slot) pairs.
    lane_rows = np.arange(owner.size) + (owner * m - (np.cumsum(lane_counts) - lane_counts)[owner])
    out[lane_rows, 0], out[lane_rows, 1], out[lane_rows, 2] = lane_x, lane_y, 1.0
    grid_rows = (np.arange(n) * m + lane_counts)[:, None] + np.arange(len(grid))  # (N, G): right after the lane points
    out[grid_rows, :2] = grid
    return out.reshape(n, m, CANDIDATE_DIM), counts


def candidate_batch(candidate_map: CandidateMap, origin_xy: np.ndarray, heading_rad: np.ndarray,
                    speed_mps: np.ndarray, config: TrajectoryFeatureConfig) -> tuple[np.ndarray, np.ndarray]:
    """Every agent's candidates ``(x, y, is_lane)``, agent frame, metres, padded with zeros:
    ``(N, M, 3)`` float32 and each agent's count ``(N,)``: lane points in reach (thinned when
    too many), then the grid."""
    owner, lane_x, lane_y = lane_candidates(candidate_map, origin_xy, heading_rad, speed_mps, config)
    return candidate_layout(owner, lane_x, lane_y, origin_xy.shape[0], config)


def agent_candidates(candidate_map: CandidateMap, origin_xy: np.ndarray, heading_rad: np.ndarray,
                     speed_mps: np.ndarray, config: TrajectoryFeatureConfig) -> list[np.ndarray]:
    """Per agent, ``(M_i, 3)`` float32 candidates ``(x, y, is_lane)``, agent frame, metres:
    lane points in reach (thinned when too many), then the grid (``candidate_batch``'s rows)."""
    cands, counts = candidate_batch(candidate_map, origin_xy, heading_rad, speed_mps, config)
    return [cands[i, :k] for i, k in enumerate(counts.tolist())]


# --------------------------------------------------------------------------------------------
# Agent scenes and batches
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class AgentScene:
    """One predicted agent's inputs: scene vectors (agent in slot 0) and candidates."""

    vectors: np.ndarray  # (P, V, VECTOR_DIM) float32
    vector_mask: np.ndarray  # (P, V) bool
    candidates: np.ndarray  # (M, CANDIDATE_DIM) float32, agent frame, metres
    origin_xy: np.ndarray  # (2,) float64, world
    heading_rad: float


def build_agent_scenes(history: np.ndarray, history_valid: np.ndarray, object_types: np.ndarray,
                       agent_rows: np.ndarray, lane_map: LaneMap, candidate_map: CandidateMap,
                       config: TrajectoryFeatureConfig) -> list[AgentScene]:
    """Inputs of every agent in ``agent_rows`` (all valid now), from ``PredictionInput``-layout
    histories ``(A, 11, STATE_DIM)`` / ``(A, 11)``."""
    rows = np.asarray(agent_rows, dtype=np.int64)
    if rows.size == 0:
        return []
    if not history_valid[rows, -1].all():
        raise ValueError("trajectory features: every predicted agent must be valid at the current step")
    now = history[rows, -1]
    origin = now[:, [StateColumn.X, StateColumn.Y]].astype(np.float64)
    heading = now[:, StateColumn.HEADING].astype(np.float64)
    speed = np.hypot(now[:, StateColumn.VX], now[:, StateColumn.VY])
    candidates = agent_candidates(candidate_map, origin, heading, speed, config)
    scene_config = config.scene_config()
    none = np.zeros(0, dtype=np.int64)
    scenes = []
    for i, row in enumerate(rows.tolist()):
        s = build_scene(history, history_valid, object_types, row, none, lane_map, scene_config)
        scenes.append(AgentScene(s.vectors, s.vector_mask, candidates[i], origin[i], float(heading[i])))
    return scenes


@dataclass(frozen=True)
class AgentBatch:
    """Agent scenes padded to common sizes (numpy; ``tensors`` makes torch inputs)."""

    vectors: np.ndarray  # (N, P, V, VECTOR_DIM) float32
    vector_mask: np.ndarray  # (N, P, V) bool
    polyline_mask: np.ndarray  # (N, P) bool
    candidates: np.ndarray  # (N, M, CANDIDATE_DIM) float32, positions / position_scale_m
    candidate_mask: np.ndarray  # (N, M) bool
    origin_xy: np.ndarray  # (N, 2) float64
    heading_rad: np.ndarray  # (N,) float64

    def tensors(self, device="cpu") -> tuple:
        import torch

        return tuple(torch.from_numpy(a).to(device) for a in
                     (self.vectors, self.vector_mask, self.polyline_mask, self.candidates, self.candidate_mask))


def collate_agents(scenes: list[AgentScene], position_scale_m: float) -> AgentBatch:
    n = len(scenes)
    p = max(s.vectors.shape[0] for s in scenes)
    v = scenes[0].vectors.shape[1]
    m = max(s.candidates.shape[0] for s in scenes)
    vectors = np.zeros((n, p, v, VECTOR_DIM), dtype=np.float32)
    vmask = np.zeros((n, p, v), dtype=bool)
    cands = np.zeros((n, m, CANDIDATE_DIM), dtype=np.float32)
    cmask = np.zeros((n, m), dtype=bool)
    for i, s in enumerate(scenes):
        vectors[i, : s.vectors.shape[0]] = s.vectors
        vmask[i, : s.vectors.shape[0]] = s.vector_mask
        k = s.candidates.shape[0]
        cands[i, :k] = s.candidates
        cmask[i, :k] = True
    cands[..., :2] /= position_scale_m
    origin = np.stack([s.origin_xy for s in scenes])
    heading = np.array([s.heading_rad for s in scenes])
    return AgentBatch(vectors, vmask, vmask.any(axis=-1), cands, cmask, origin, heading)


# --------------------------------------------------------------------------------------------
# The same batch, built for all agents at once (run time)
# --------------------------------------------------------------------------------------------

#: Chunks whose bounding box is further than the radius plus this from an agent are out of its
#: radius without measuring their points (far above the round-off of either distance).
_BOX_MARGIN_M = 1.0
#: ... unless more than this share of the (agent, chunk) pairs is near: then every point is measured
#: (the gathers would cost more than the pairs they skip; the same distances either way).
_MEASURE_ALL_SHARE = 0.5


@dataclass(frozen=True)
class ChunkGeometry:
    """A lane map's chunk points ``(C, V+1, 2)`` as contiguous ``x`` and ``y`` ``(C, V+1)`` arrays
    (gathered rows and elementwise arithmetic on them run faster than on strided pairs; the same
    values) and each chunk's bounding box ``lo`` / ``hi`` ``(C, 2)``: the same for every step on
    a map, so ``FrameMemo`` makes it once (``nearest_point_distances``, ``lane_vectors``)."""

    x: np.ndarray
    y: np.ndarray
    lo: np.ndarray
    hi: np.ndarray

    @classmethod
    def of(cls, points_xy: np.ndarray) -> "ChunkGeometry":
        return cls(np.ascontiguousarray(points_xy[..., 0]), np.ascontiguousarray(points_xy[..., 1]),
                   points_xy.min(axis=1), points_xy.max(axis=1))


def nearest_point_distances(points_xy: np.ndarray, origin_xy: np.ndarray, radius_m: float,
                            geometry: ChunkGeometry | None = None) -> np.ndarray:
    """``(N, C)``: the distance from each origin ``(N, 2)`` to the nearest of each chunk's points
    ``(C, V+1, 2)`` (``hypot``, then the minimum over the chunk), ``inf`` where the chunk's
    bounding box is further than ``radius_m`` (+ a margin): exactly the distances of measuring
    every point wherever they are within ``radius_m`` (the same elementwise ``hypot`` of the
    same differences, the same minimum), and beyond it both say "out of range".

    Why: in an agent's map radius lie a fraction of a map's chunks; measuring every point of
    every chunk (``hypot`` is some 10 ns an element) was a fifth of a step's batch building on
    the larger bundled maps. ``geometry``: ``ChunkGeometry.of(points_xy)``, when kept."""
    n, c = origin_xy.shape[0], points_xy.shape[0]
    g = ChunkGeometry.of(points_xy) if geometry is None else geometry
    lo, hi = g.lo, g.hi  # (C, 2)
    ox, oy = origin_xy[:, 0, None], origin_xy[:, 1, None]
    gap_x = np.maximum(np.maximum(lo[None, :, 0] - ox, ox - hi[None, :, 0]), 0.0)
    gap_y = np.maximum(np.maximum(lo[None, :, 1] - oy, oy - hi[None, :, 1]), 0.0)
    near_box = gap_x * gap_x + gap_y * gap_y <= (radius_m + _BOX_MARGIN_M) ** 2
    agent, chunk = np.nonzero(near_box)
    if agent.size > _MEASURE_ALL_SHARE * near_box.size:  # most chunks near (a small map): measure all, no gathers
        return np.hypot(g.x[None] - origin_xy[:, None, None, 0], g.y[None] - origin_xy[:, None, None, 1]).min(axis=2)
    out = np.full((n, c), np.inf)
    near_x, near_y = g.x[chunk], g.y[chunk]  # (R, V+1)
    near_x -= origin_xy[agent, 0, None]
    near_y -= origin_xy[agent, 1, None]
    out[agent, chunk] = np.hypot(near_x, near_y).min(axis=1)
    return out


def lane_vectors(lane_map: LaneMap, origin_xy: np.ndarray, cos_a: np.ndarray, sin_a: np.ndarray,
                 sc: FeatureConfig, geometry: ChunkGeometry | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The lane slots of every agent's scene: its ``max_map_polylines`` nearest chunks (by their
    nearest point) within the map radius, in its frame (``cos_a`` / ``sin_a`` of pi/2 - heading):
    ``(N, K, V, VECTOR_DIM)`` float32 and ``(N, K, V)`` bool. An agent's rows depend on its own
    origin and heading alone (``FrameMemo``). ``geometry``: ``ChunkGeometry.of(lane_map.points)``,
    when kept. The nearest chunks are ``first_of_stable_argsort``'s, the stable sort's first ``K``."""
    n, v = origin_xy.shape[0], sc.vectors_per_polyline
    if not (len(lane_map) and sc.max_map_polylines):
        return np.zeros((n, 0, v, VECTOR_DIM), dtype=np.float32), np.zeros((n, 0, v), dtype=bool)
    c, s = cos_a[:, None, None], sin_a[:, None, None]
    ps = sc.position_scale_m
    pts = lane_map.points  # (C, V+1, 2)
    g = ChunkGeometry.of(pts) if geometry is None else geometry
    dc = nearest_point_distances(pts, origin_xy, sc.map_radius_m, g)
    dc[dc > sc.map_radius_m] = np.inf
    chunks = first_of_stable_argsort(dc, sc.max_map_polylines)  # (N, K)
    chunk_real = np.isfinite(np.take_along_axis(dc, chunks, axis=1))
    wx, wy = g.x[chunks] - origin_xy[:, 0, None, None], g.y[chunks] - origin_xy[:, 1, None, None]
    lx, ly = c * wx - s * wy, s * wx + c * wy  # the rotation of ``frame_rotations``
    sx, sy = lx[..., 1:] - lx[..., :-1], ly[..., 1:] - ly[..., :-1]
    norm = np.maximum(np.hypot(sx, sy), 1e-9)
    lane_mask = (np.arange(v) < lane_map.num_vectors[chunks][..., None]) & chunk_real[..., None]
    lanes = np.zeros(lane_mask.shape + (VECTOR_DIM,), dtype=np.float32)
    lanes[..., VectorColumn.X_START], lanes[..., VectorColumn.Y_START] = lx[..., :-1] / ps, ly[..., :-1] / ps
    lanes[..., VectorColumn.X_END], lanes[..., VectorColumn.Y_END] = lx[..., 1:] / ps, ly[..., 1:] / ps
    lanes[..., VectorColumn.COS_HEADING], lanes[..., VectorColumn.SIN_HEADING] = sx / norm, sy / norm
    lanes[..., VectorColumn.IS_LANE] = 1.0
    lanes[~lane_mask] = 0.0
    return lanes, lane_mask


class FrameMemo:
    """The parts of an agent's inputs that depend on its own frame alone (its lane slots,
    ``lane_vectors``, and its lane candidates, ``lane_candidates``), kept from one step to the
    next for the agents whose origin, heading and speed are bit for bit the same.

    Why: in the bundled scenes 27-75% of the agents predicted at a step stand still (queued at
    a light, parked), and these two parts, a distance from every lane chunk and every lane point
    of the map, are most of ``build_agent_batch``. Exact: each agent's rows are computed from
    its own four numbers with arithmetic that is elementwise or per agent (the thinning too,
    ``thin_to_cap_per_agent``), so the kept rows are the rows a fresh computation gives. Keyed by
    the numbers' bits (not by agent id), so whatever agent has them gets them; only the last
    step's entries are kept, and only for the maps and config they were built with (others
    start it afresh).
    """

    def __init__(self) -> None:
        self._entries: dict[bytes, int] = {}  # an agent's four numbers -> its row in the last step's arrays
        self._built_with: tuple = ()
        self._geometry: ChunkGeometry | None = None  # of the map it was built with
        self._last: tuple = ()  # the last step's lanes, lane mask, lane x, lane y, per-agent first point and count

    def frame_parts(self, lane_map: LaneMap, candidate_map: CandidateMap, origin_xy: np.ndarray,
                    heading_rad: np.ndarray, speed_mps: np.ndarray, cos_a: np.ndarray, sin_a: np.ndarray,
                    config: TrajectoryFeatureConfig, position_scale_m: float = 1.0,
                    lanes_out: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``lane_vectors(...)`` and ``candidate_layout(..., position_scale_m)`` of every agent,
        the agents seen at the last step with the same numbers taken from it (whole-array
        gathers from the last step's arrays, no per-agent copies). ``lanes_out``: an array of the
        lanes' shape (the lane slots of the batch's vectors) the lanes are gathered into when
        some are kept, and returned as the lanes (the same values: one copy fewer)."""
        n = origin_xy.shape[0]
        if not (len(self._built_with) == 3 and self._built_with[0] is lane_map and self._built_with[1] is candidate_map
                and self._built_with[2] == config):
            self._entries, self._built_with = {}, (lane_map, candidate_map, config)
            self._geometry = ChunkGeometry.of(lane_map.points) if len(lane_map) else None
        keys = np.stack([origin_xy[:, 0], origin_xy[:, 1], heading_rad, speed_mps], axis=1)
        keys = [row.tobytes() for row in keys]
        entries = self._entries
        prev = np.array([entries.get(k, -1) for k in keys], dtype=np.int64)
        new = prev < 0
        fresh = np.flatnonzero(new)
        lanes_new, mask_new = lane_vectors(lane_map, origin_xy[fresh], cos_a[fresh], sin_a[fresh], config.scene_config(),
                                           self._geometry)
        owner, lane_x, lane_y = lane_candidates(candidate_map, origin_xy[fresh], heading_rad[fresh], speed_mps[fresh], config)
        if fresh.size == n:
            lanes, lane_mask = lanes_new, mask_new
            counts = np.bincount(owner, minlength=n)
        else:
            last_lanes, last_mask, last_x, last_y, last_first, last_counts = self._last
            old = np.flatnonzero(~new)
            src = prev[old]
            shape = (n,) + lanes_new.shape[1:]
            lanes = lanes_out if lanes_out is not None and lanes_out.shape == shape else np.empty(shape, dtype=lanes_new.dtype)
            lane_mask = np.empty((n,) + mask_new.shape[1:], dtype=bool)
            lanes[fresh], lane_mask[fresh] = lanes_new, mask_new
            lanes[old], lane_mask[old] = last_lanes[src], last_mask[src]
            # Every agent's points, in agent order, gathered from [fresh points, last step's points].
            counts = np.empty(n, dtype=np.int64)
            counts[fresh] = np.bincount(owner, minlength=fresh.size)
            counts[old] = last_counts[src]
            source_first = np.empty(n, dtype=np.int64)
            source_first[fresh] = np.cumsum(counts[fresh]) - counts[fresh]
            source_first[old] = lane_x.size + last_first[src]
            first = np.cumsum(counts) - counts
            gather = np.repeat(source_first - first, counts) + np.arange(int(counts.sum()))
            lane_x = np.concatenate([lane_x, last_x])[gather]
            lane_y = np.concatenate([lane_y, last_y])[gather]
            owner = np.repeat(np.arange(n), counts)
        self._entries = dict(zip(keys, range(n)))
        self._last = (lanes, lane_mask, lane_x, lane_y, np.cumsum(counts) - counts, counts)
        cands, cand_counts = candidate_layout(owner, lane_x, lane_y, n, config, position_scale_m)
        return lanes, lane_mask, cands, cand_counts


def first_of_stable_argsort(values: np.ndarray, k: int) -> np.ndarray:
    """``np.argsort(values, axis=1, kind="stable")[:, :k]`` of an ``(N, A)`` float array without
    NaN, by sorting only each row's entries up to its ``k``-th smallest value (ties with it
    included): those are the stable sort's first ``k`` and more, ordered by (value, column) as
    the stable sort orders them.

    Why: a scene's nearest neighbours are 5 of ~100 agents; the full stable sort of every row
    was the largest part of the agents' half of ``build_agent_batch`` (the same indices,
    ``tests/test_trajectory_batch_exact.py``)."""
    n, a = values.shape
    k = min(k, a)
    if n == 0 or k == 0 or np.isnan(values).any():
        return np.argsort(values, axis=1, kind="stable")[:, :k]
    kth = np.partition(values, k - 1, axis=1)[:, k - 1, None]
    row, col = np.nonzero(values <= kth)  # row by row, columns increasing
    order = np.lexsort((values[row, col], row))  # stable: equal values keep their columns' order
    row, col = row[order], col[order]
    rank = np.arange(row.size) - np.searchsorted(row, np.arange(n))[row]
    return col[rank < k].reshape(n, k)


def build_agent_batch(history: np.ndarray, history_valid: np.ndarray, object_types: np.ndarray,
                      agent_rows: np.ndarray, lane_map: LaneMap, candidate_map: CandidateMap,
                      config: TrajectoryFeatureConfig, memo: FrameMemo | None = None) -> AgentBatch:
    """``collate_agents(build_agent_scenes(...))`` computed for all agents at once (``memo``:
    the lane slots and lane candidates of agents unchanged since the last step kept from it,
    the same values).

    Why a second path: the per-agent one calls ``models.scene_features.build_scene`` once per agent,
    about 0.3 ms of numpy call overhead each, a third of the 30 ms step budget at 30 agents.
    This one does the same selection and the same vector arithmetic (``agent_vectors`` /
    ``lane_vectors`` of the scene features, with one frame per scene) on ``(N, ...)`` arrays.
    The only difference is the slot layout: agent slots are padded to ``max_agents`` before the
    lane slots, where collate packs them; the encoder is permutation-equivariant and padded
    polylines are masked, so the result is the same
    (``tests/test_tnt.py::test_batched_features_match_the_per_agent_scenes``). Training keeps
    the per-agent path: its examples are stored one agent at a time.
    """
    rows = np.asarray(agent_rows, dtype=np.int64)
    if rows.size and not history_valid[rows, -1].all():
        raise ValueError("trajectory features: every predicted agent must be valid at the current step")
    sc = config.scene_config()
    n, v = rows.size, sc.vectors_per_polyline
    now = history[rows, -1]
    origin = now[:, [StateColumn.X, StateColumn.Y]].astype(np.float64)
    heading = now[:, StateColumn.HEADING].astype(np.float64)
    speed = np.hypot(now[:, StateColumn.VX], now[:, StateColumn.VY])
    a = np.pi / 2.0 - heading
    cos_a, sin_a = np.cos(a), np.sin(a)

    def rotate(x, y):  # world offsets (N, ...) -> agent frame, the rotation of ``frame_rotations``
        c = cos_a.reshape((-1,) + (1,) * (x.ndim - 1))
        s = sin_a.reshape((-1,) + (1,) * (x.ndim - 1))
        return c * x - s * y, s * x + c * y

    # Agents: the agent itself, then the nearest others valid now within the map radius.
    valid_now = history_valid[:, -1]
    all_xy = np.where(valid_now[:, None], history[:, -1, :2], np.inf)
    d = np.hypot(all_xy[None, :, 0] - origin[:, None, 0], all_xy[None, :, 1] - origin[:, None, 1])  # (N, A)
    d[np.arange(n), rows] = np.inf
    d[d > sc.map_radius_m] = np.inf
    near = first_of_stable_argsort(d, sc.max_agents - 1)
    near_real = np.isfinite(np.take_along_axis(d, near, axis=1))
    pad = sc.max_agents - 1 - near.shape[1]  # fewer agents in the scene than slots: always max_agents slots
    if pad:  # (np.pad costs tens of microseconds even when it pads nothing)
        near = np.pad(near, ((0, 0), (0, pad)))
        near_real = np.pad(near_real, ((0, 0), (0, pad)))
    slot_rows = np.concatenate([rows[:, None], near], axis=1)  # (N, max_agents)
    slot_real = np.concatenate([np.ones((n, 1), dtype=bool), near_real], axis=1)
    valid = history_valid[slot_rows] & slot_real[..., None]  # (N, S, 11)
    states = np.where(valid[..., None], history[slot_rows], 0.0)
    x, y = rotate(states[..., StateColumn.X] - origin[:, 0, None, None], states[..., StateColumn.Y] - origin[:, 1, None, None])
    vx, vy = rotate(states[..., StateColumn.VX], states[..., StateColumn.VY])
    hd = states[..., StateColumn.HEADING] + a[:, None, None]
    ps, vs = sc.position_scale_m, sc.speed_scale_mps
    mask = valid[..., :-1] & valid[..., 1:]
    alone = valid[..., -1] & ~mask.any(axis=-1)
    start_x, start_y = x[..., :-1].copy(), y[..., :-1].copy()
    start_x[alone, -1], start_y[alone, -1] = x[alone, -1], y[alone, -1]
    mask[alone, -1] = True
    agents = np.zeros(mask.shape + (VECTOR_DIM,), dtype=np.float32)
    agents[..., VectorColumn.X_START], agents[..., VectorColumn.Y_START] = start_x / ps, start_y / ps
    agents[..., VectorColumn.X_END], agents[..., VectorColumn.Y_END] = x[..., 1:] / ps, y[..., 1:] / ps
    agents[..., VectorColumn.COS_HEADING], agents[..., VectorColumn.SIN_HEADING] = np.cos(hd[..., 1:]), np.sin(hd[..., 1:])
    agents[..., VectorColumn.VX], agents[..., VectorColumn.VY] = vx[..., 1:] / vs, vy[..., 1:] / vs
    agents[..., VectorColumn.LENGTH] = states[..., 1:, StateColumn.LENGTH] / sc.size_scale_m
    agents[..., VectorColumn.WIDTH] = states[..., 1:, StateColumn.WIDTH] / sc.size_scale_m
    agents[..., VectorColumn.TIME_S] = STEP_S * (np.arange(1, v + 1) - v)
    agents[:, 0, :, VectorColumn.IS_EGO] = 1.0
    type_cols = TYPE_COLUMN_BY_CODE[np.clip(np.asarray(object_types, dtype=np.int64)[slot_rows], 0, len(TYPE_COLUMN_BY_CODE) - 1)]
    # One 1.0 per (scene, slot, vector) in its type's column: an index assignment (put_along_axis
    # builds the full index grids first).
    agents[np.arange(n)[:, None, None], np.arange(sc.max_agents)[None, :, None], np.arange(v), type_cols[:, :, None]] = 1.0
    agents[~mask] = 0.0

    # The batch's vectors in one array: the agent slots copied in, the lane slots gathered into it
    # by the memo when it keeps some (a concatenation copied both, the kept lanes twice).
    num_lanes = min(len(lane_map), sc.max_map_polylines) if sc.max_map_polylines else 0  # what ``lane_vectors`` gives
    vectors = np.empty((n, sc.max_agents + num_lanes, v, VECTOR_DIM), dtype=np.float32)
    vectors[:, : sc.max_agents] = agents
    lane_slots = vectors[:, sc.max_agents:]
    if memo is None:
        lanes, lane_mask = lane_vectors(lane_map, origin, cos_a, sin_a, sc)
        owner, lane_x, lane_y = lane_candidates(candidate_map, origin, heading, speed, config)
        cands, counts = candidate_layout(owner, lane_x, lane_y, n, config, ps)
    else:
        lanes, lane_mask, cands, counts = memo.frame_parts(lane_map, candidate_map, origin, heading, speed, cos_a,
                                                           sin_a, config, ps, lane_slots)
    if lanes.shape != lane_slots.shape:  # (not expected: the old concatenation)
        vectors = np.concatenate([agents, lanes], axis=1)
    elif lanes is not lane_slots:
        lane_slots[...] = lanes
    vector_mask = np.concatenate([mask, lane_mask], axis=1)
    cmask = np.arange(cands.shape[1]) < counts[:, None]
    return AgentBatch(vectors, vector_mask, vector_mask.any(axis=-1), cands, cmask, origin, heading)


# --------------------------------------------------------------------------------------------
# Futures (training labels)
# --------------------------------------------------------------------------------------------


def future_in_agent_frame(future_states: np.ndarray, future_valid: np.ndarray, origin_xy: np.ndarray,
                          heading_rad: np.ndarray) -> np.ndarray:
    """``(N, H, STATE_DIM)`` logged futures -> ``(N, H, 2)`` float32 agent-frame positions (m),
    0 where not valid."""
    xy = np.where(future_valid[..., None], future_states[..., [StateColumn.X, StateColumn.Y]], 0.0)
    local = to_agent_frame(np.where(future_valid[..., None], xy, origin_xy[:, None, :]), origin_xy, heading_rad)
    return np.where(future_valid[..., None], local, 0.0).astype(np.float32)
