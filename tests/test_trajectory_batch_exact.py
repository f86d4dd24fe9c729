"""The shortcuts around the TNT / DenseTNT networks give the bits of the plain forms they replace,
on real inputs (the busy bundled scene): the neighbours by a partial sort and the candidates'
grid made once. Closed-loop runs must stay byte-identical (issue 19), so every comparison is
exact."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.converters.dataset import load_scenario
from p4p_sumo.models.scene_features import LaneMap
from p4p_sumo.predictors import load_predictor
from p4p_sumo.trajectory_models.features import (
    CandidateMap,
    candidate_layout,
    first_of_stable_argsort,
    lane_candidates,
)
from tests.test_learned_passes import _observation

BUSY_SCENE = "52496964e7a7cf4c"  # bundled, 95 agents to predict


def _neighbour_distances(obs, rows, radius_m=60.0):
    """``build_agent_batch``'s (agents predicted, all agents) distances: inf for itself, the
    agents not valid now and those beyond the radius."""
    valid_now = obs.history_valid[:, -1]
    all_xy = np.where(valid_now[:, None], obs.history[:, -1, :2], np.inf)
    origin = obs.history[rows, -1, :2].astype(np.float64)
    d = np.hypot(all_xy[None, :, 0] - origin[:, None, 0], all_xy[None, :, 1] - origin[:, None, 1])
    d[np.arange(rows.size), rows] = np.inf
    d[d > radius_m] = np.inf
    return d


def test_first_of_stable_argsort_equals_the_stable_argsort():
    """The busy scene's neighbour distances (rows with fewer than k agents in range: infinite
    ties), the same with ties made on purpose (equal distances, the k-th value repeated), a
    narrow array (fewer columns than k), no rows, and a NaN (the full sort)."""
    obs = _observation(load_scenario(None, BUSY_SCENE))
    rows = obs.scored_indices
    d, sparse = _neighbour_distances(obs, rows), _neighbour_distances(obs, rows, radius_m=12.0)
    in_range = np.isfinite(sparse).sum(axis=1)
    assert (in_range < 5).any() and (in_range > 5).any()
    tied = np.round(d / 7.0) * 7.0  # many equal distances, the k-th among them
    cases = [d, sparse, tied, tied[:, :3], d[:0], np.zeros((4, 9)), np.full((3, 6), np.inf)]
    with_nan = d.copy()
    with_nan[2, 7] = np.nan
    cases.append(with_nan)
    for values in cases:
        for k in (1, 5, 12):
            expected = np.argsort(values, axis=1, kind="stable")[:, :k]
            got = first_of_stable_argsort(values, k)
            assert got.dtype == expected.dtype and np.array_equal(got, expected), (values.shape, k)


@pytest.mark.parametrize("kind", ["tnt", "densetnt"])
def test_candidate_layout_grid_once_equals_the_grid_each_call(kind):
    """The float32 grid scaled once per (config, scale) gives the layouts of scaling it afresh at
    every call (``candidate_layout`` as it was), and the kept grid cannot be written to."""
    scenario = load_scenario(None, BUSY_SCENE)
    obs = _observation(scenario)
    features = load_predictor(kind).features
    lane_map = LaneMap.from_road_map(scenario.road_map, features.scene_config())
    cmap = CandidateMap.from_lane_map(lane_map, features.lane_candidate_spacing_m)
    rows = obs.scored_indices
    now = obs.history[rows, -1]
    origin, heading = now[:, :2].astype(np.float64), now[:, 4].astype(np.float64)
    speed = np.hypot(now[:, 5], now[:, 6])
    owner, lane_x, lane_y = lane_candidates(cmap, origin, heading, speed, features)
    for scale in (1.0, features.position_scale_m):
        for _ in range(2):  # the second call takes the kept grid
            cands, counts = candidate_layout(owner, lane_x, lane_y, rows.size, features, scale)
            grid = features.grid_points_m().astype(np.float32)
            lx, ly = lane_x.astype(np.float32), lane_y.astype(np.float32)
            if scale != 1.0:
                grid, lx, ly = grid / np.float32(scale), lx / np.float32(scale), ly / np.float32(scale)
            lane_counts = np.bincount(owner, minlength=rows.size)
            for i in range(rows.size):
                mine = owner == i
                expected = np.concatenate([np.stack([lx[mine], ly[mine], np.ones(mine.sum(), np.float32)], -1),
                                           np.concatenate([grid, np.zeros((len(grid), 1), np.float32)], -1)])
                assert counts[i] == lane_counts[i] + len(grid)
                assert cands[i, : counts[i]].tobytes() == expected.tobytes()
                assert not cands[i, counts[i]:].any()
    from p4p_sumo.trajectory_models.features import _scaled_grid

    with pytest.raises(ValueError):
        _scaled_grid(features, features.position_scale_m)[0, 0] = 1.0

