"""``road_levels.OneHeightCells``: the cells of a two-level map where the road under a position
is known without a search (every position there has lane samples within the search radius, all
at one height bit for bit). Its answers must be the search's, to the bit: the height all of a
position's candidates share (``RoadLevels._one_height`` of ``SampleGrid.within``'s pairs), and
``follow_paths`` / ``follow`` must give the step-by-step choice while searching only the
positions whose cell has no one height."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.sumo import road_levels
from p4p_sumo.sumo.road_levels import SEARCH_RADIUS_M, OneHeightCells, RoadLevels
from p4p_sumo.synth.generate import _map_only_scenario
from p4p_sumo.synth.maps import generate_map
from tests.test_heights_loop import _followed_step_by_step, _stop_and_go_paths


def _overpass_levels(seed: int) -> RoadLevels:
    scenario = _map_only_scenario("overpass00000000", generate_map("overpass", np.random.default_rng(seed)), None)
    return RoadLevels.for_scenario(scenario)


def _searched_one_height(levels: RoadLevels, xy: np.ndarray) -> np.ndarray:
    """The height all of each position's candidates share, NaN where they differ or it has none."""
    rows, sample, _, _ = levels.grid.within(xy)
    return levels._one_height(rows, sample, xy.shape[0])


def _testing_positions(levels: RoadLevels, cells: OneHeightCells, rng) -> np.ndarray:
    """Positions near the lanes; on cell corners and edges (and an ulp off them); a search radius
    less a cell's half-diagonal off a sample (the reach a cell's height rests on), and a radius
    off one (the most a candidate may be away); NaN, infinite and far off the map."""
    n = 4000
    base = levels.xy[rng.integers(0, len(levels.xy), n)]
    near = base + rng.normal(0.0, 2.5, base.shape)
    corner = cells.origin_xy + np.round((near - cells.origin_xy) / cells.cell_m) * cells.cell_m
    edge = corner.copy()
    edge[: n // 2, 0] = near[: n // 2, 0]
    edge[n // 2:, 1] = near[n // 2:, 1]
    angle = rng.uniform(0.0, 2.0 * np.pi, n)
    ring = np.c_[np.cos(angle), np.sin(angle)]
    inner_m = SEARCH_RADIUS_M - cells.cell_m * np.sqrt(0.5)
    return np.concatenate([near, corner, np.nextafter(corner, np.inf), np.nextafter(corner, -np.inf), edge,
                           base + ring * inner_m, base + ring * SEARCH_RADIUS_M,
                           [[np.nan, 0.0], [np.inf, 1.0], [1e9, -1e9], [-1e12, 0.0]]])


@pytest.mark.parametrize("seed,offset_m", [(2, 0.0), (3, 0.0), (2, 3.0e6)])
def test_a_cells_height_is_its_positions_searched_one_height(seed, offset_m):
    """Wherever a cell gives a height, it is the one height of the position's searched candidates,
    bit for bit, on a generated overpass (flat roads at one exact height, ramps, the bridge) and
    the same map 3,000 km off its origin; and the cells decide most positions whose candidates
    share one height (it is not a table that never answers)."""
    levels = _overpass_levels(seed)
    levels = RoadLevels(levels.xy + offset_m, levels.road_z_m, levels.heading_rad, road_levels.SampleGrid.of(
        levels.xy + offset_m))
    xy = _testing_positions(levels, levels.cells, np.random.default_rng(seed))
    got = levels.cells.heights(xy)
    want = _searched_one_height(levels, xy)
    told = np.isfinite(got)
    np.testing.assert_array_equal(got[told].view(np.int64), want[told].view(np.int64))
    assert told.sum() > 0.7 * np.isfinite(want).sum()
    assert not told[-4:].any()
    # Asked again (the cells now decided), the same answers.
    np.testing.assert_array_equal(levels.cells.heights(xy), got)


def test_lanes_of_measured_heights_have_no_cells_of_one_height():
    """Lanes whose heights vary by millimetres (measured WOMD lanes): no two samples alike, so no
    cell has one height and every position is searched as before."""
    levels = _overpass_levels(3)
    noisy = levels.road_z_m + np.random.default_rng(2).normal(0.0, 0.005, levels.road_z_m.shape)
    levels = RoadLevels(levels.xy, noisy, levels.heading_rad, levels.grid)
    xy = _testing_positions(levels, levels.cells, np.random.default_rng(4))
    assert np.isnan(levels.cells.heights(xy)).all()


def test_following_searches_only_the_runs_whose_cell_has_no_one_height(monkeypatch):
    """``follow_paths`` on the stop-and-go paths of a generated overpass: the heights of choosing
    at every step, to the bit, with the lane samples searched for fewer than half its runs (the
    others start in a cell of one height)."""
    levels, xy, heading, start = _stop_and_go_paths()
    searched = []
    plain = road_levels.SampleGrid.within

    def counted(grid, positions):
        if grid is levels.grid:
            searched.append(len(positions))
        return plain(grid, positions)

    monkeypatch.setattr(road_levels.SampleGrid, "within", counted)
    got = levels.follow_paths(xy, heading, start)
    moves = np.ones(xy.shape[:2], dtype=bool)
    moves[:, 1:] = (xy[:, 1:] != xy[:, :-1]).any(-1) | (heading[:, 1:] != heading[:, :-1])
    assert 0 < sum(searched) < 0.5 * moves.sum()
    monkeypatch.setattr(road_levels.SampleGrid, "within", plain)
    np.testing.assert_array_equal(got, _followed_step_by_step(levels, xy, heading, start))


def test_the_loops_follow_is_the_choice_among_the_searched_candidates():
    """``RoadLevels.follow`` (the loop's step for every agent) takes a cell's one height without a
    search: its heights must be the choice among each position's searched candidates from the
    height before (NaN without candidates), from heights on either level, unknown or between."""
    levels = _overpass_levels(4)
    rng = np.random.default_rng(7)
    xy = _testing_positions(levels, levels.cells, rng)
    heading = rng.uniform(-np.pi, np.pi, len(xy))
    heading[::5] = np.nan
    before = levels.road_z_m[rng.integers(0, len(levels.road_z_m), len(xy))] + rng.choice([0.0, 0.3, 6.0, -6.0],
                                                                                          len(xy))
    before[::7] = np.nan
    want = before.copy()
    rows, sample, plan_m = levels._candidates(xy, heading)
    levels._choose(want, rows, sample, plan_m)
    want[np.setdiff1d(np.arange(len(xy)), rows)] = np.nan
    got = levels.follow(xy, heading, before)
    np.testing.assert_array_equal(got, want)
    assert np.isfinite(levels.cells.heights(xy)).mean() > 0.3
