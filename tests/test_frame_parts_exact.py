"""The per-step frame parts of TNT / DenseTNT (``lane_candidates``, its thinning, and
``lane_vectors``) give the bits of the plain forms they replace, on real inputs: the busy bundled
scene and the WOMD sample, at several steps, both candidate spacings, plus agents placed on
purpose (off the map, on a block's corner point, facing every way). The plain forms are kept here
as they were: every (agent, point) pair tested, one key per point, every chunk point measured and
the full stable sort of the chunk distances. Closed-loop runs must stay byte-identical (issue 19), so every comparison is
exact."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.converters.dataset import load_scenario
from p4p_sumo.models.scene_features import LaneMap
from p4p_sumo.predictors import load_predictor
from p4p_sumo.scenario import StateColumn as C
from p4p_sumo.trajectory_models import features
from p4p_sumo.trajectory_models.features import (
    CANDIDATE_BLOCK,
    CandidateBlocks,
    CandidateMap,
    ChunkGeometry,
    FrameMemo,
    lane_candidates,
    lane_vectors,
    reach_m,
    thin_to_cap_per_agent,
)

BUSY_SCENE = "52496964e7a7cf4c"  # bundled, 95 agents to predict


# ---- the plain forms, as they were --------------------------------------------------------


def plain_thin_to_cap_per_agent(owner, points_xy, num_agents, spacing_m, cap):
    counts = np.bincount(owner, minlength=num_agents)
    keep = np.ones(owner.size, dtype=bool)
    x, y = points_xy[:, 0], points_xy[:, 1]
    factor = np.maximum(2, -(-counts // cap))
    pending = counts > cap
    while pending.any():
        last = pending & (factor > 64)
        if last.any():
            rank = np.arange(owner.size) - (np.cumsum(counts) - counts)[owner]
            keep[last[owner]] = rank[last[owner]] < cap
            pending &= ~last
            continue
        rows = np.flatnonzero(pending[owner])
        own = owner[rows]
        cell_m = factor[own] * spacing_m
        key = np.floor(x[rows] / cell_m).astype(np.int64)
        key *= 1_000_003
        key += np.floor(y[rows] / cell_m).astype(np.int64)
        key -= key.min()
        key += own * (int(key.max()) + 1)
        run = np.ones(rows.size, dtype=bool)
        np.not_equal(key[1:], key[:-1], out=run[1:])
        starts = np.flatnonzero(run)
        key = key[starts]
        order = np.argsort(key, kind="stable")
        key = key[order]
        new_cell = np.ones(starts.size, dtype=bool)
        np.not_equal(key[1:], key[:-1], out=new_cell[1:])
        first = rows[starts[order[new_cell]]]
        fits = pending & (np.bincount(owner[first], minlength=num_agents) <= cap)
        done = fits[owner]
        keep[done] = False
        keep[first[fits[owner[first]]]] = True
        pending &= ~fits
        factor[pending] += 1
    return keep


def plain_lane_candidates(candidate_map, origin_xy, heading_rad, speed_mps, config):
    n = origin_xy.shape[0]
    if len(candidate_map) == 0 or n == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0), np.zeros(0)
    dx = candidate_map.points_xy[None, :, 0] - origin_xy[:, 0, None]
    dy = candidate_map.points_xy[None, :, 1] - origin_xy[:, 1, None]
    a = np.pi / 2.0 - np.asarray(heading_rad, dtype=np.float64)
    c, s = np.cos(a)[:, None], np.sin(a)[:, None]
    local_x, local_y = c * dx - s * dy, s * dx + c * dy
    ok = (dx * dx + dy * dy <= (reach_m(speed_mps, config) ** 2)[:, None]) & (local_y >= -config.behind_limit_m)
    flat = np.flatnonzero(ok)
    owner = flat // ok.shape[1]
    lane_x, lane_y = local_x.ravel()[flat], local_y.ravel()[flat]
    keep = plain_thin_to_cap_per_agent(owner, np.stack([lane_x, lane_y], axis=-1), n,
                                       config.lane_candidate_spacing_m, config.max_lane_candidates)
    return owner[keep], lane_x[keep], lane_y[keep]


def plain_nearest_point_distances(points_xy, origin_xy, radius_m, geometry=None):
    """Every point of every chunk measured (``lane_vectors``' distances as they were)."""
    return np.hypot(points_xy[None, :, :, 0] - origin_xy[:, None, None, 0],
                    points_xy[None, :, :, 1] - origin_xy[:, None, None, 1]).min(axis=2)


def plain_first_k(values, k):
    """The full stable sort's first ``k`` (``lane_vectors``' chunk choice as it was)."""
    return np.argsort(values, axis=1, kind="stable")[:, :k]


def plain_lane_vectors(lane_map, origin_xy, cos_a, sin_a, sc, monkeypatch):
    """``lane_vectors`` with its distances and chunk choice in the plain forms (the rest of it
    is unchanged; its chunk points, ``ChunkGeometry``, are checked bit for bit on their own)."""
    with monkeypatch.context() as patch:
        patch.setattr(features, "nearest_point_distances", plain_nearest_point_distances)
        patch.setattr(features, "first_of_stable_argsort", plain_first_k)
        return lane_vectors(lane_map, origin_xy, cos_a, sin_a, sc)


# ---- inputs ---------------------------------------------------------------------------------


def _agents(scenario, steps):
    """(origin, heading, speed) of every agent valid at each of ``steps``, stacked, plus agents
    placed on purpose: far off the map, standing on a lane point (a block's first and last), and
    one at the map's centre facing eight ways, each at rest and at full reach."""
    tracks = scenario.tracks
    rows = [np.flatnonzero(tracks.valid[:, t]) for t in steps]
    now = np.concatenate([tracks.states[r, t] for r, t in zip(rows, steps)])
    origin = now[:, [C.X, C.Y]].astype(np.float64)
    heading = now[:, C.HEADING].astype(np.float64)
    speed = np.hypot(now[:, C.VX], now[:, C.VY])
    return origin, heading, speed


def _with_placed_agents(origin, heading, speed, points_xy):
    centre = points_xy.mean(axis=0)
    turns = np.linspace(-np.pi, np.pi, 8, endpoint=False)
    placed = np.concatenate([[[1e5, -1e5]], points_xy[[0, CANDIDATE_BLOCK - 1, CANDIDATE_BLOCK, -1]],
                             np.repeat(centre[None], 16, axis=0)])
    placed_heading = np.concatenate([np.zeros(5), turns, turns])
    placed_speed = np.concatenate([np.full(5, 3.0), np.zeros(8), np.full(8, 40.0)])
    return (np.concatenate([origin, placed]), np.concatenate([heading, placed_heading]),
            np.concatenate([speed, placed_speed]))


@pytest.fixture(scope="module")
def busy_scene():
    return load_scenario(None, BUSY_SCENE)


def _cases(request, source):
    scenario = request.getfixturevalue("busy_scene" if source == "busy" else "womd_sample")
    steps = (10,) if source == "busy" else (10, 40, 70)
    return scenario, _agents(scenario, steps)


# ---- the comparisons ------------------------------------------------------------------------


@pytest.mark.parametrize("kind", ["tnt", "densetnt"])
@pytest.mark.parametrize("source", ["busy", "womd"])
def test_lane_candidates_by_blocks_equal_testing_every_point(kind, source, request):
    """The same points in reach, in the same order, with the same coordinates (bits), and the
    same thinning, for every agent (the far one: none); the NaN padding of the last block."""
    scenario, (origin, heading, speed) = _cases(request, source)
    features = load_predictor(kind).features
    lane_map = LaneMap.from_road_map(scenario.road_map, features.scene_config())
    cmap = CandidateMap.from_lane_map(lane_map, features.lane_candidate_spacing_m)
    origin, heading, speed = _with_placed_agents(origin, heading, speed, cmap.points_xy)
    short = CandidateMap(cmap.points_xy[: len(cmap) - len(cmap) % CANDIDATE_BLOCK - 5])  # a padded last block
    for candidates in (cmap, short):
        got = lane_candidates(candidates, origin, heading, speed, features)
        expected = plain_lane_candidates(candidates, origin, heading, speed, features)
        for g, e in zip(got, expected):
            assert g.dtype == e.dtype and g.tobytes() == e.tobytes()
    got = lane_candidates(cmap, origin, heading, speed, features)
    counts = np.bincount(got[0], minlength=origin.shape[0])
    assert counts[origin.shape[0] - 21] == 0 and (counts > 0).sum() > origin.shape[0] // 2  # the far agent has none
    blocks = cmap.blocks
    assert blocks.x.shape == (-(-len(cmap) // CANDIDATE_BLOCK), CANDIDATE_BLOCK)
    assert np.isnan(blocks.x.ravel()[len(cmap):]).all()
    assert blocks.x.ravel()[: len(cmap)].tobytes() == np.ascontiguousarray(cmap.points_xy[:, 0]).tobytes()


def test_candidate_blocks_boxes_hold_their_points():
    rng = np.random.default_rng(3)
    points = rng.uniform(-50.0, 50.0, (37, 2))
    blocks = CandidateBlocks.from_points(points, block=8)
    assert blocks.x.shape == (5, 8) and np.isnan(blocks.y[-1, 5:]).all()
    for k in range(5):
        mine = points[8 * k: 8 * k + 8]
        assert np.array_equal(blocks.lo[k], mine.min(axis=0)) and np.array_equal(blocks.hi[k], mine.max(axis=0))


def test_thinning_equals_the_plain_thinning_on_lane_points(request):
    """The WOMD sample's lane points in reach of its agents (agents under and over the cap, most
    thinned at the first cell size), a subset of agents pending at a later cell size, and the
    synthetic cases of ``tests/test_tnt.py`` with the fall-back to the first ``cap`` points."""
    scenario, (origin, heading, speed) = _cases(request, "womd")
    features = load_predictor("densetnt").features
    lane_map = LaneMap.from_road_map(scenario.road_map, features.scene_config())
    cmap = CandidateMap.from_lane_map(lane_map, features.lane_candidate_spacing_m)
    points = cmap.points_xy
    dx, dy = points[None, :, 0] - origin[:, 0, None], points[None, :, 1] - origin[:, 1, None]
    inside = dx * dx + dy * dy <= (reach_m(speed, features) ** 2)[:, None]
    flat = np.flatnonzero(inside)
    owner, xy = flat // inside.shape[1], np.stack([dx.ravel()[flat], dy.ravel()[flat]], -1)
    rng = np.random.default_rng(7)
    line = np.stack([np.arange(0, 300.0, 0.5), np.zeros(600)], -1)
    spread = rng.uniform(-1e4, 1e4, (400, 2))
    blob = rng.uniform(-100.0, 100.0, (500, 2))
    synthetic = [rng.uniform(-80, 80, (30, 2)), line, np.zeros((0, 2)), blob, spread, line[::-1] + 3.3]
    synthetic_owner = np.concatenate([np.full(len(p), i) for i, p in enumerate(synthetic)])
    for spacing, cap in ((1.0, 256), (2.0, 224), (1.0, 60), (3.0, 500)):
        for o, p, n in ((owner, xy, origin.shape[0]), (synthetic_owner, np.concatenate(synthetic), len(synthetic))):
            got = thin_to_cap_per_agent(o, p, n, spacing, cap)
            assert np.array_equal(got, plain_thin_to_cap_per_agent(o, p, n, spacing, cap)), (spacing, cap)
    assert (np.bincount(owner) > 256).all()  # every WOMD agent is thinned (the synthetic agents: under the cap too)


@pytest.mark.parametrize("source", ["busy", "womd"])
def test_lane_vectors_equal_the_plain_lane_vectors(source, request, monkeypatch):
    """Kept chunk geometry or not, the lanes and masks of measuring every point and sorting every
    chunk, bit for bit; and the memo's, step after step with some agents moved."""
    scenario, (origin, heading, speed) = _cases(request, source)
    features = load_predictor("tnt").features
    sc = features.scene_config()
    lane_map = LaneMap.from_road_map(scenario.road_map, sc)
    origin, heading, speed = _with_placed_agents(origin, heading, speed, lane_map.points.reshape(-1, 2))
    a = np.pi / 2.0 - heading
    cos_a, sin_a = np.cos(a), np.sin(a)
    geometry = ChunkGeometry.of(lane_map.points)
    assert geometry.x.tobytes() == lane_map.points[..., 0].tobytes() and geometry.y.tobytes() == lane_map.points[..., 1].tobytes()
    expected = plain_lane_vectors(lane_map, origin, cos_a, sin_a, sc, monkeypatch)
    got = lane_vectors(lane_map, origin, cos_a, sin_a, sc)
    for g, e in zip(got, expected):
        assert g.dtype == e.dtype and g.shape == e.shape and g.tobytes() == e.tobytes()
    assert (~expected[1].any(axis=(1, 2))).any() and expected[1].all(axis=2).any()
    cmap = CandidateMap.from_lane_map(lane_map, features.lane_candidate_spacing_m)
    memo = FrameMemo()
    moved = origin.copy()
    for step in range(3):
        moved[::2] += 0.5 * step  # half the agents move: kept rows and fresh rows together
        lanes, mask, _, _ = memo.frame_parts(lane_map, cmap, moved, heading, speed, cos_a, sin_a, features)
        e_lanes, e_mask = plain_lane_vectors(lane_map, moved, cos_a, sin_a, sc, monkeypatch)
        assert lanes.tobytes() == e_lanes.tobytes() and mask.tobytes() == e_mask.tobytes()
