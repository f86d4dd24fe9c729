"""Heights in the closed loop (issue 16): a car under the ego's bridge is no collision.

The case is the generated ``overpass`` map (p4p_sumo.synth.maps, seed 0: the bridge road
166 -> 184 -> 176 runs 5.4 m over the road 162 -> 178 -> 172). The ego drives along the bridge;
a car stands on the road below, right under the bridge. In plan their boxes overlap when the ego
passes over it: a 2-D loop (the loop before heights) ends the run there with a collision. The run
is a real one (SUMO through libsumo, the converted overpass network); the ego's predictor sees
nobody, so the planner does not brake for the car below whatever it thinks of levels.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import shapely

from p4p_sumo.scenario import ObjectType, StateColumn, Tracks
from p4p_sumo.simulation.closed_loop import ClosedLoop, _ego_collisions, _entries_on_the_ego, run_closed_loop
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_network
from p4p_sumo.sumo.road_levels import RoadLevels
from p4p_sumo.synth.generate import _map_only_scenario
from p4p_sumo.synth.maps import generate_map
from tests.convert_maps import make_tracks, track_along
from tests.test_ego_collisions import SeesNobody

BRIDGE_LANES = (166, 184, 176)
LOWER_LANE = 178
BOX_HEIGHT_M = 1.5


def _polyline(scenario, lane_ids) -> np.ndarray:
    points = np.concatenate([scenario.road_map.lanes[i].polyline for i in lane_ids])
    keep = np.r_[True, np.linalg.norm(np.diff(points[:, :2], axis=0), axis=1) > 1e-6]
    return points[keep]


def _with_heights(tracks: Tracks, polylines: list[np.ndarray]) -> Tracks:
    """Box-centre z from the road under each logged box, as WOMD logs it."""
    for a, line in enumerate(polylines):
        ok = tracks.valid[a]
        nearest = np.argmin(np.linalg.norm(line[None, :, :2] - tracks.states[a, ok, None, :2], axis=2), axis=1)
        tracks.states[a, ok, StateColumn.Z] = line[nearest, 2] + 0.5 * BOX_HEIGHT_M
    return tracks


def _overpass_run(car_speed_mps: float):
    """The overpass map with the ego (track 100) on the bridge and a car (101) on the road below,
    both at the point where the roads cross 5 s into the log (the car standing there, or driving
    through at ``car_speed_mps``)."""
    scenario = _map_only_scenario("overpass00000000", generate_map("overpass", np.random.default_rng(0)), None)
    bridge = _polyline(scenario, BRIDGE_LANES)
    lower = _polyline(scenario, (LOWER_LANE,))
    under = shapely.intersection(shapely.LineString(bridge[:, :2]), shapely.LineString(lower[:, :2]))
    assert under.geom_type == "Point"  # the roads cross in plan once
    s_under_m = shapely.LineString(bridge[:, :2]).project(under)
    s_lower_m = shapely.LineString(lower[:, :2]).project(under)
    ego_xy, ego_heading = track_along(bridge[:, :2], 8.0, start_offset_m=s_under_m - 8.0 * 5.0)
    car_xy, car_heading = track_along(lower[:, :2], car_speed_mps, start_offset_m=s_lower_m - car_speed_mps * 5.0)
    tracks = make_tracks([(ObjectType.VEHICLE, ego_xy, ego_heading, 4.5, 2.0),
                          (ObjectType.VEHICLE, car_xy, car_heading, 4.5, 2.0)])
    tracks.states[:, :, StateColumn.HEIGHT] = np.where(tracks.valid, BOX_HEIGHT_M, np.nan)
    scenario = dataclasses.replace(scenario, tracks=_with_heights(tracks, [bridge, lower]), sdc_track_index=0,
                                   tracks_to_predict=[0], objects_of_interest=[100])
    return scenario, prepare_network(scenario)


def _run(loop: ClosedLoop):
    """Run ``loop`` to its end; the loop (its realised states, policy, predictor) and its output."""
    try:
        while not loop.done:
            loop.step()
    finally:
        loop.close()
    return loop, loop.finish()


@pytest.fixture(scope="module")
def overpass():
    return _overpass_run(0.0)


def test_the_map_has_two_levels_and_the_loop_follows_them(overpass):
    scenario, _ = overpass
    levels = RoadLevels.for_scenario(scenario)
    assert levels is not None
    bridge = _polyline(scenario, BRIDGE_LANES)
    lower = _polyline(scenario, (LOWER_LANE,))
    # Right under the bridge both roads are within reach in plan: the level before decides.
    under = shapely.intersection(shapely.LineString(bridge[:, :2]), shapely.LineString(lower[:, :2]))
    xy = np.array([[under.x, under.y]] * 2)
    road = levels.follow(xy, np.full(2, np.nan), np.array([bridge[0, 2], lower[0, 2]]))
    np.testing.assert_allclose(road, [bridge[0, 2], lower[0, 2]], atol=0.3)
    assert np.isnan(levels.follow(np.array([[0.0, 0.0]]), np.array([0.0]), np.array([0.0]))[0])  # off every road


def test_a_flat_map_has_no_levels():
    flat = _map_only_scenario("flat00000000", generate_map("signal4", np.random.default_rng(0)), None)
    assert RoadLevels.for_scenario(flat) is None


def test_a_car_under_the_ego_on_a_bridge_is_no_collision(overpass):
    scenario, network = overpass
    options = RunOptions(agents="log", ego_track_id=100, max_steps=60)
    loop, out = _run(ClosedLoop(scenario, network, options, predictor=SeesNobody()))
    assert out.result.collision_step is None and not out.result.collided_with
    assert out.result.collision_kinds == []
    # The ego did drive over the car: their boxes overlapped in plan, 5 m apart in height.
    ego, car = loop.realised[0], loop.realised[1]
    both = loop.realised_valid[0] & loop.realised_valid[1]
    over = both & (np.hypot(*(ego[:, :2] - car[:, :2]).T) < 2.0)
    assert over[loop.t0 + 1:].any()
    dz = np.abs(ego[over, StateColumn.Z] - car[over, StateColumn.Z])
    assert (dz > 4.0).all()
    first_over = int(np.flatnonzero(over)[0])
    assert _ego_collisions(loop.realised[:, first_over], loop.realised_valid[:, first_over], 0).tolist() == [1]  # 2-D


def test_the_same_boxes_on_one_level_still_collide(overpass):
    """Heights only separate what is apart: a car on the ego's own level, on its box, collides."""
    scenario, _ = overpass
    ego_now = scenario.tracks.states[0, scenario.current_time_index]
    on_the_ego = np.stack([ego_now, ego_now])
    present = np.array([True, True])
    assert _ego_collisions(on_the_ego, present, 0, with_heights=True).tolist() == [1]
    assert _entries_on_the_ego(on_the_ego[0], on_the_ego, np.array([False, True]), with_heights=True).tolist() == [1]
    below = on_the_ego.copy()
    below[1, StateColumn.Z] -= 5.4
    assert _ego_collisions(below, present, 0, with_heights=True).size == 0
    assert _entries_on_the_ego(below[0], below, np.array([False, True]), with_heights=True).size == 0
    assert _ego_collisions(below, present, 0).tolist() == [1]  # the 2-D test


def test_the_planner_does_not_yield_to_a_car_under_its_bridge(overpass):
    """With a predictor that sees the car below (constant velocity: it stands), a 2-D planner
    stops for it on the bridge (the loop before heights: it yielded to 101 and made half the
    progress); the followed road heights put its samples on the other level."""
    scenario, network = overpass
    loop, out = _run(ClosedLoop(scenario, network, RunOptions(agents="log", ego_track_id=100, max_steps=60,
                                                              predictor="cv")))
    assert not any(101 in entry.yielded_to for entry in loop.step_log)
    assert out.result.collision_step is None and out.result.progress_m > 45.0


def test_reactive_agents_do_not_yield_to_the_ego_over_their_road():
    """A car driving under the bridge as the ego drives over it: a 2-D reactive policy re-plans
    it (its log "runs into" the ego's plan) and stops it short of the bridge; on its own level
    it follows its log."""
    scenario, network = _overpass_run(10.0)
    loop, _ = _run(ClosedLoop(scenario, network, RunOptions(agents="reactive", ego_track_id=100, max_steps=50),
                              predictor=SeesNobody()))
    assert loop.collision_step is None
    assert not loop.policy.replanned
    car, logged = loop.realised[1], scenario.tracks.states[1]
    steps = np.flatnonzero(loop.realised_valid[1, loop.t0 + 1 : loop.last_step + 1]) + loop.t0 + 1
    assert steps.size > 30
    np.testing.assert_allclose(car[steps, :2], logged[steps, :2], atol=0.05)


def test_the_p4p_predictor_sees_no_conflict_with_a_car_under_the_bridge(overpass):
    """p4p asks who yields only for samples crossing the plan: a 2-D test finds the car below on
    the plan (rule "ahead": the ego yields to it, in every step); on its level it is no conflict."""
    scenario, network = overpass
    loop = ClosedLoop(scenario, network, RunOptions(agents="log", ego_track_id=100, max_steps=3, predictor="p4p"))
    try:
        sources = []
        while not loop.done:
            loop.step()
            sources.append(dict(loop.predictor.last_sources))
    finally:
        loop.close()
    assert sources == [{}, {}, {}]


def test_a_car_under_the_bridge_is_no_conflict_event(overpass):
    """The metrics' conflict events (the plan P_t against the agents' realised futures) see the
    car below on another level: no event, where a 2-D test counts one at every step."""
    scenario, network = overpass
    options = RunOptions(agents="log", ego_track_id=100, max_steps=20)
    out = run_closed_loop(scenario, network, options, predictor=SeesNobody())
    assert out.result.conflict_events == 0
    assert out.scenario_log.steps[0].ego_plan_z_m is not None


@pytest.mark.parametrize("seed", [0, 3])
def test_following_a_lane_gives_its_own_heights_through_ramp_splits(seed):
    """Along every lane of a generated overpass (ramps leaving and joining the roads, climbing
    5-8 m) the followed height is the lane's own; 0.5 m off the centre line, where a ramp and
    its road overlap in plan, it stays within the clearance (seed 3 is the steepest of 0-9:
    1.04 m at most). Before the heading and tolerance terms: 1.34 m on the centre line, 2.2 m
    off it."""
    from p4p_sumo.geometry import VERTICAL_CLEARANCE_M
    from p4p_sumo.sumo.road_levels import _directions_rad

    scenario = _map_only_scenario("overpass00000000", generate_map("overpass", np.random.default_rng(seed)), None)
    levels = RoadLevels.for_scenario(scenario)
    for lane in scenario.road_map.lanes.values():
        line = lane.polyline
        heading = _directions_rad(line[:, :2])
        np.testing.assert_allclose(levels.follow_paths(line[:, :2], heading, line[0, 2]), line[:, 2], atol=1e-9)
        d = np.gradient(line[:, :2], axis=0)
        right = np.c_[d[:, 1], -d[:, 0]] / np.linalg.norm(d, axis=1)[:, None]
        for side in (1.0, -1.0):
            off = levels.follow_paths(line[:, :2] + side * 0.5 * right, heading, line[0, 2])
            assert np.abs(off - line[:, 2]).max() < VERTICAL_CLEARANCE_M - 0.4


def _stop_and_go_paths():
    """The levels of a generated overpass map (ramps that climb) and 80-step paths along its
    lanes that drive, stand still, drive on and stand still, from starting heights on either
    level, NaN or in between, one of them with NaN positions: ``(levels, xy, heading, start)``."""
    from p4p_sumo.sumo.road_levels import _directions_rad

    scenario = _map_only_scenario("overpass00000000", generate_map("overpass", np.random.default_rng(3)), None)
    levels = RoadLevels.for_scenario(scenario)
    rng = np.random.default_rng(0)
    paths, headings, starts = [], [], []
    for lane in scenario.road_map.lanes.values():
        line = lane.polyline
        for _ in range(3):
            idx = np.sort(rng.integers(0, len(line), 80))
            idx[:rng.integers(1, 10)] = idx[0]  # starts standing
            idx[rng.integers(0, 60):][:rng.integers(5, 20)] = idx[rng.integers(0, 60)]
            xy = line[idx, :2] + rng.normal(0, 0.3, 2)
            paths.append(xy)
            headings.append(_directions_rad(line[:, :2])[idx])
            starts.append(line[idx[0], 2] + rng.choice([0.0, 6.0, np.nan, rng.uniform(-1.5, 1.5)]))
    xy, heading, start = np.array(paths), np.array(headings), np.array(starts)
    xy[0, 30:40] = np.nan
    return levels, xy, heading, start


def _followed_step_by_step(levels: RoadLevels, xy: np.ndarray, heading: np.ndarray, start: np.ndarray) -> np.ndarray:
    """The heights along paths chosen one step after the other (the definition ``follow_paths``
    must meet to the bit)."""
    want = np.empty(heading.shape)
    road = start.copy()
    for k in range(xy.shape[1]):
        rows, sample, plan_m = levels._candidates(xy[:, k], heading[:, k])
        levels._choose(road, rows, sample, plan_m)
        want[:, k] = road
    return want


def test_following_paths_that_stop_matches_choosing_every_step():
    """Paths that stand still for a while (stopped cars, a plan holding still) are not chosen
    again once they settle (``RoadLevels.follow_paths``): the heights must be those of choosing
    at every step, on lanes that climb ramps, from starting heights on either level (one that
    takes a step to settle) and with NaN positions."""
    levels, xy, heading, start = _stop_and_go_paths()
    got = levels.follow_paths(xy, heading, start)

    want = _followed_step_by_step(levels, xy, heading, start)
    np.testing.assert_array_equal(got, want)
    moving = (xy[:, 1:] != xy[:, :-1]).any(-1)
    assert (~moving).mean() > 0.2 and np.isfinite(got).any()
    # Both kinds of step are in it: candidates all at one height (the generated map's flat
    # roads: taken without choosing) and of several heights (ramps, the bridge).
    rows, sample, _ = levels._candidates(xy.reshape(-1, 2), heading.reshape(-1))
    one = levels._one_height(rows, sample, xy.shape[0] * xy.shape[1])
    has = np.bincount(rows, minlength=one.size) > 0
    assert 0.1 < np.isfinite(one[has]).mean() < 0.9


def test_following_paths_on_lanes_of_measured_heights_matches_choosing_every_step():
    """The same on lanes whose heights vary by millimetres from sample to sample, as measured
    WOMD lanes do (no two candidates at one height, so every step is chosen)."""
    levels, xy, heading, start = _stop_and_go_paths()
    noisy = levels.road_z_m + np.random.default_rng(2).normal(0.0, 0.005, levels.road_z_m.shape)
    levels = RoadLevels(levels.xy, noisy, levels.heading_rad, levels.grid)
    got = levels.follow_paths(xy, heading, start)
    want = _followed_step_by_step(levels, xy, heading, start)
    np.testing.assert_array_equal(got, want)


def test_a_predicted_sample_under_the_bridge_reveals_no_conflict(overpass):
    """Recall's samples are tested at their level too: constant velocity predicts the car below
    standing under the bridge, on the ego's plan in plan view (a 2-D test counts it as revealing
    a conflict at every step); its followed heights put it 5 m under the plan."""
    from p4p_sumo.evaluation.metrics import sample_conflicts

    scenario, network = overpass
    out = run_closed_loop(scenario, network, RunOptions(agents="log", ego_track_id=100, max_steps=5, predictor="cv"))
    for rec in out.scenario_log.steps:
        rows = np.flatnonzero(rec.agent_ids == 101)
        assert rows.size == 1 and rec.prediction_z_m is not None
        hits, _ = sample_conflicts(rec, rows)
        flat, _ = sample_conflicts(dataclasses.replace(rec, prediction_z_m=None), rows)
        assert flat.all() and not hits.any()


def test_choosing_the_road_is_the_lexsort_by_row_cost_and_sample():
    """``RoadLevels._choose`` picks each row's cheapest candidate (plan cost + height change
    beyond the tolerance), ties to the lowest lane sample, by two minimum reductions instead of
    a sort: the heights must be those of the sort (row, cost, sample) taking each row's first,
    on real candidates of a generated overpass (both levels within reach under the bridge),
    from starting heights on either level, unknown (NaN) or in between, with forced ties."""
    from p4p_sumo.sumo.road_levels import LEVEL_COST_PER_M, LEVEL_TOLERANCE_M

    scenario = _map_only_scenario("overpass00000000", generate_map("overpass", np.random.default_rng(4)), None)
    levels = RoadLevels.for_scenario(scenario)
    rng = np.random.default_rng(1)
    xy = levels.xy[rng.integers(0, len(levels.xy), 600)] + rng.normal(0, 1.5, (600, 2))
    xy[::37] = np.nan  # no candidates: keeps its height
    heading = rng.uniform(-np.pi, np.pi, 600)
    heading[::5] = np.nan
    rows, sample, plan_m = levels._candidates(xy, heading)
    plan_m = np.where(rng.random(plan_m.size) < 0.2, np.round(plan_m), plan_m)  # ties in cost
    start = levels.road_z_m[rng.integers(0, len(levels.road_z_m), 600)] + rng.choice([0.0, 0.3, 6.0, -6.0], 600)
    start[::7] = np.nan
    got = start.copy()
    levels._choose(got, rows, sample, plan_m)

    want = start.copy()
    prev = want[rows]
    rise = np.where(np.isnan(prev), 0.0,
                    np.maximum(np.abs(levels.road_z_m[sample] - np.nan_to_num(prev)) - LEVEL_TOLERANCE_M, 0.0))
    order = np.lexsort((sample, plan_m + LEVEL_COST_PER_M * rise, rows))
    first = order[np.r_[True, rows[order][1:] != rows[order][:-1]]]
    want[rows[first]] = levels.road_z_m[sample[first]]
    np.testing.assert_array_equal(got, want)
    assert np.unique(rows).size > 400 and np.isnan(got[::37][np.isnan(start[::37])]).all()


def _tree_pairs(samples: np.ndarray, xy: np.ndarray) -> list[tuple[int, int]]:
    """The (row, sample) pairs ``shapely.STRtree.query(..., predicate="dwithin")`` finds: the search
    ``RoadLevels`` made before ``SampleGrid``."""
    from p4p_sumo.sumo.road_levels import SEARCH_RADIUS_M

    ok = np.flatnonzero(np.isfinite(xy).all(axis=1))
    tree = shapely.STRtree(shapely.points(samples))
    rows, sample = tree.query(shapely.points(xy[ok]), predicate="dwithin", distance=SEARCH_RADIUS_M)
    return sorted(zip(ok[rows].tolist(), sample.tolist()))


@pytest.mark.parametrize("offset_m", [0.0, 3.0e6])
def test_the_sample_search_finds_the_trees_pairs_to_the_pair(offset_m):
    """``SampleGrid.within`` must find exactly the pairs GEOS's tree finds, on the lane samples of
    a generated overpass: positions near the lanes, positions at exactly the search radius from a
    sample (and a few ulps either side: where the distance here and GEOS's could round apart, so
    GEOS decides), along the axes (the tree's prescreen box edge), NaN, infinite and far off the
    map; and the same map moved 3,000 km off its origin (the prescreen then runs on every pair).
    Its differences must be the sample's less the position's, as the cost needs them."""
    from p4p_sumo.sumo.road_levels import SEARCH_RADIUS_M, SampleGrid

    scenario = _map_only_scenario("overpass00000000", generate_map("overpass", np.random.default_rng(2)), None)
    samples = RoadLevels.for_scenario(scenario).xy + offset_m
    rng = np.random.default_rng(5)
    base = samples[rng.integers(0, len(samples), 3000)]
    angle = rng.uniform(0.0, 2.0 * np.pi, 3000)
    on_circle = [base + np.c_[np.cos(angle), np.sin(angle)] * SEARCH_RADIUS_M * (1.0 + eps)
                 for eps in (0.0, 2e-16, -2e-16, 1e-13, -1e-13)]
    xy = np.concatenate([base + rng.normal(0.0, 3.0, base.shape), *on_circle,
                         base + [SEARCH_RADIUS_M, 0.0], base - [0.0, SEARCH_RADIUS_M],
                         [[np.nan, 0.0], [np.inf, 1.0], [1e9, -1e9], [-1e12, 0.0]]])
    grid = SampleGrid.of(samples)
    assert grid.exact_prescreen == (offset_m > 0)
    rows, sample, dx, dy = grid.within(xy)
    assert sorted(zip(rows.tolist(), sample.tolist())) == _tree_pairs(samples, xy)
    assert np.all(np.diff(rows) >= 0)  # grouped by row, in order
    np.testing.assert_array_equal(dx, samples[sample, 0] - xy[rows, 0])
    np.testing.assert_array_equal(dy, samples[sample, 1] - xy[rows, 1])
    assert rows.size > 100_000


@pytest.mark.parametrize("max_cells", [None, 64])
def test_the_sample_search_by_cells_loses_no_pair_at_cell_edges(max_cells, monkeypatch):
    """The y ranges are rounded out to whole cells of a table: positions whose search reaches
    end exactly on a cell's edge (and an ulp either side), samples lying on cell edges, and a
    table capped so small (``MAX_CELLS``) that its cells are two radii long must still give the
    tree's pairs, to the pair."""
    from p4p_sumo.sumo.road_levels import SEARCH_RADIUS_M, SampleGrid

    if max_cells is not None:
        monkeypatch.setattr(SampleGrid, "MAX_CELLS", max_cells)
    scenario = _map_only_scenario("overpass00000000", generate_map("overpass", np.random.default_rng(3)), None)
    samples = RoadLevels.for_scenario(scenario).xy
    grid = SampleGrid.of(samples)
    assert (grid.cell_m == 2.0 * SEARCH_RADIUS_M) == (max_cells is not None)
    rng = np.random.default_rng(6)
    # Samples moved onto cell edges (y), then positions a radius (and the search's margin) off them.
    edge = samples[rng.integers(0, len(samples), 400)].copy()
    edge[:, 1] = grid.origin_xy[1] + np.round((edge[:, 1] - grid.origin_xy[1]) / grid.cell_m) * grid.cell_m
    samples = np.concatenate([samples, edge])
    grid = SampleGrid.of(samples)
    base = samples[rng.integers(0, len(samples), 2000)]
    reach = [SEARCH_RADIUS_M, SEARCH_RADIUS_M * (1.0 + 1e-6)]
    xy = np.concatenate([base + [0.0, sign * r * (1.0 + eps)] for r in reach for sign in (1.0, -1.0)
                         for eps in (0.0, 2e-16, -2e-16)] + [base + rng.normal(0.0, 2.0, base.shape)])
    rows, sample, _, _ = grid.within(xy)
    assert sorted(zip(rows.tolist(), sample.tolist())) == _tree_pairs(samples, xy)
    assert rows.size > 50_000


def test_a_path_followed_again_is_answered_as_followed_fresh():
    """``follow_paths`` keeps its answers by their exact inputs: a batch mixing paths it followed
    before (one of them with a start of -0.0 where it saw 0.0: other bits, followed again) with
    new ones must get what a fresh ``RoadLevels`` gives, and keeping at most
    ``FOLLOWED_PATHS_KEPT`` answers must change nothing."""
    from p4p_sumo.sumo import road_levels
    from p4p_sumo.sumo.road_levels import _directions_rad

    scenario = _map_only_scenario("overpass00000000", generate_map("overpass", np.random.default_rng(3)), None)
    lines = [lane.polyline[:40] for lane in scenario.road_map.lanes.values() if len(lane.polyline) >= 40]
    xy = np.array([line[:, :2] for line in lines])
    heading = np.array([_directions_rad(line[:, :2]) for line in lines])
    start = np.array([line[0, 2] for line in lines])
    start[0] = 0.0
    half = len(lines) // 2
    levels = RoadLevels.for_scenario(scenario)
    levels.follow_paths(xy[:half], heading[:half], start[:half])
    again_start = start.copy()
    again_start[0] = -0.0
    got = levels.follow_paths(xy, heading, again_start)
    fresh = RoadLevels.for_scenario(scenario)
    np.testing.assert_array_equal(got, fresh.follow_paths(xy, heading, again_start))
    assert len(levels._followed) == len(lines) + 1
    kept = road_levels.FOLLOWED_PATHS_KEPT
    try:
        road_levels.FOLLOWED_PATHS_KEPT = 3
        small = RoadLevels.for_scenario(scenario)
        for lo in range(0, len(lines), 2):
            small.follow_paths(xy[lo:lo + 4], heading[lo:lo + 4], start[lo:lo + 4])
        np.testing.assert_array_equal(small.follow_paths(xy, heading, start), fresh.follow_paths(xy, heading, start))
    finally:
        road_levels.FOLLOWED_PATHS_KEPT = kept


def test_following_only_the_needed_steps_gives_the_whole_paths_leading_steps():
    """``follow_paths(..., steps_needed=n)`` follows each path only through its first ``n[i]``
    steps: those must be the whole path's to the bit (and NaN after), for every length from 0 to
    all, whether the answer is followed fresh, kept from a follow as long, or followed further
    than kept."""
    levels, xy, heading, start = _stop_and_go_paths()
    whole = levels.follow_paths(xy, heading, start)
    n = np.random.default_rng(1).integers(0, xy.shape[1] + 1, xy.shape[0])
    n[:3] = [0, 1, xy.shape[1]]
    leading = np.arange(xy.shape[1]) < n[:, None]
    want = np.where(leading, whole, np.nan)
    assert np.isfinite(want).sum() < 0.8 * np.isfinite(whole).sum()
    levels._followed.clear()
    np.testing.assert_array_equal(levels.follow_paths(xy, heading, start, steps_needed=n), want)  # fresh
    np.testing.assert_array_equal(levels.follow_paths(xy, heading, start, steps_needed=n), want)  # kept
    np.testing.assert_array_equal(levels.follow_paths(xy, heading, start), whole)  # followed further
    shorter = n // 2
    np.testing.assert_array_equal(levels.follow_paths(xy, heading, start, steps_needed=shorter),
                                  np.where(np.arange(xy.shape[1]) < shorter[:, None], whole, np.nan))


def test_the_step_records_sample_heights_are_followed_only_as_far_as_the_metrics_read():
    """The step record's sample heights (``ClosedLoop._sample_box_z``) stop at each sample's last
    step that meets the plan in plan view (NaN after): a car driving under the bridge leaves the
    ego's path early in its 8 s samples. The metrics' test (``sample_conflicts``) must say to the
    bit what it says with the samples followed to their ends."""
    from p4p_sumo.evaluation.metrics import sample_conflicts
    from p4p_sumo.geometry import BoxColumn, trajectories_overlap_any_time
    from p4p_sumo.sumo.road_levels import road_z_under_m

    scenario, network = _overpass_run(6.0)
    out = run_closed_loop(scenario, network, RunOptions(agents="log", ego_track_id=100, max_steps=5, predictor="cv"))
    levels = RoadLevels.for_scenario(scenario)
    row_of = {int(i): r for r, i in enumerate(out.track_ids.tolist())}
    cut = 0
    for rec in out.scenario_log.steps:
        touch = trajectories_overlap_any_time(rec.ego_plan, rec.predictions)
        z, steps = rec.prediction_z_m, np.arange(rec.predictions.shape[2])
        met = touch.touched_b
        last = np.where(met.any(-1), met.shape[-1] - 1 - np.argmax(met[..., ::-1], -1), -1)
        read = steps <= last[..., None]
        assert np.isfinite(z[read]).all() and np.isnan(z[~read]).all()
        cut += int((last[touch.overlap] < steps[-1]).sum())
        # The same samples followed to their ends, each from the road under its agent then.
        agent, sample = np.nonzero(touch.overlap)
        rows = np.array([row_of[int(i)] for i in rec.agent_ids[agent]], dtype=np.int64)
        boxes = rec.predictions[agent, sample]
        full = np.full(z.shape, np.nan)
        full[agent, sample] = 0.5 * BOX_HEIGHT_M + levels.follow_paths(
            boxes[..., :2], boxes[..., BoxColumn.HEADING], road_z_under_m(out.realised_states[rows, rec.step]))
        np.testing.assert_array_equal(full[read], z[read])
        got, got_overlap = sample_conflicts(rec)
        want, want_overlap = sample_conflicts(dataclasses.replace(rec, prediction_z_m=full))
        np.testing.assert_array_equal(got, want)
        for g, w in zip(got_overlap, want_overlap):
            np.testing.assert_array_equal(g, w)
    assert cut > 0  # some samples' heights stop before their ends


def test_a_path_given_twice_is_followed_once_as_far_as_its_copies_ask(monkeypatch):
    """``follow_paths`` of a batch holding copies of one path (a standing agent's samples, one
    box repeated) follows each distinct path once, as far as the most any copy asks, and gives
    every row, to the bit, its own answer: the fresh follow of that row alone, NaN after its own
    steps (on paths along the ramps and bridge of a generated overpass)."""
    levels, xy, heading, start = _stop_and_go_paths()
    n = 12
    pick = np.r_[np.arange(n), np.arange(n), np.arange(0, n, 3)]  # every path twice, some three times
    rng = np.random.default_rng(4)
    needed = rng.integers(1, xy.shape[1] + 1, pick.size)
    followed = []
    plain_follow_on = RoadLevels._follow_on

    def counted(self, out, paths, *args):
        followed.append(paths.size)
        return plain_follow_on(self, out, paths, *args)

    monkeypatch.setattr(RoadLevels, "_follow_on", counted)
    fresh = RoadLevels(levels.xy, levels.road_z_m, levels.heading_rad, levels.grid)
    got = fresh.follow_paths(xy[pick], heading[pick], start[pick], steps_needed=needed)
    assert followed == [n]
    for row, (i, k) in enumerate(zip(pick, needed)):
        alone = RoadLevels(levels.xy, levels.road_z_m, levels.heading_rad, levels.grid)
        np.testing.assert_array_equal(got[row], alone.follow_paths(xy[i], heading[i], start[i], steps_needed=k))
    # What was kept is the longest follow of each: asked again as far, nothing is followed.
    followed.clear()
    again = fresh.follow_paths(xy[pick], heading[pick], start[pick], steps_needed=needed)
    np.testing.assert_array_equal(again, got)
    assert followed == []


@pytest.mark.parametrize("test_name", ["same_time", "any_time"])
def test_hits_followed_only_as_far_as_the_test_reads_give_the_whole_follows_answers(test_name):
    """``overlap_at_one_level`` follows each 2-D hit (and the plan) only through the last step
    whose height the test with heights can read (``geometry.same_time_steps_read``,
    ``any_time_steps_read``): its answers must be, to the bit, those of the test with every hit
    and the plan followed to their ends, on paths along the lanes of a map with ramps and a
    bridge (paths that stop, start on either level, leave each other's way early)."""
    from p4p_sumo import geometry
    from p4p_sumo.sumo.road_levels import overlap_at_one_level

    levels, xy, heading, start = _stop_and_go_paths()
    ok = np.isfinite(xy).all(axis=(1, 2))
    xy, heading, start = xy[ok], heading[ok], start[ok]
    boxes = np.concatenate([xy, heading[..., None], np.full(heading.shape + (1,), 4.5),
                            np.full(heading.shape + (1,), 2.0)], axis=-1)
    test = getattr(geometry, f"trajectories_overlap_{test_name}")
    cut = 0
    for p in range(0, len(boxes), 7):
        plan, others = boxes[p], np.delete(boxes, p, axis=0)
        others_start = np.delete(start, p)
        # A fresh RoadLevels for the whole follows: nothing kept from the cut ones.
        got = overlap_at_one_level(levels, test, plan, others, start[p], others_start)
        flat = test(plan, others)
        fresh = RoadLevels(levels.xy, levels.road_z_m, levels.heading_rad, levels.grid)
        plan_z = fresh.follow_paths(plan[:, :2], plan[:, 2], start[p])
        others_z = fresh.follow_paths(others[..., :2], others[..., 2], others_start)
        want = test(plan, others, z_a=plan_z, z_b=others_z)
        hit = flat.overlap
        for g, w, f in zip(got, want, flat):
            np.testing.assert_array_equal(g[hit], w[hit])
            np.testing.assert_array_equal(g[~hit], f[~hit])
        if test_name == "same_time":
            read = geometry.same_time_steps_read(plan, others[hit])
        else:
            read = geometry.any_time_steps_read(flat)[1][hit]
        cut += int((read < plan.shape[0]).sum())
    assert cut > 0


def test_the_step_records_touch_test_takes_the_p4p_predictors_answers(monkeypatch):
    """The step record's 2-D test of the plan against its samples (``RoadLevels.plan_touch_steps``)
    asks what the ``p4p`` predictor's test (``overlap_at_one_level`` with the any-time test)
    asked this step of the same plan and the samples it did not re-time: those pairs are looked
    up, only the others tested, and every answer is the fresh test's steps read, to the bit (on
    the step records of a p4p run on the overpass, with a car driving under the bridge)."""
    from p4p_sumo.geometry import any_time_steps_read, any_time_steps_read_b, trajectories_overlap_any_time
    from p4p_sumo.sumo import road_levels
    from p4p_sumo.sumo.road_levels import overlap_at_one_level

    scenario, network = _overpass_run(6.0)
    out = run_closed_loop(scenario, network, RunOptions(agents="log", ego_track_id=100, max_steps=4, predictor="p4p"))
    tested_rows = []

    def counted(plan, boxes, *args, **kwargs):
        tested_rows.append(int(np.prod(np.shape(boxes)[:-2])))
        return any_time_steps_read_b(plan, boxes, *args, **kwargs)

    checked = 0
    for rec in out.scenario_log.steps:
        want = any_time_steps_read(trajectories_overlap_any_time(rec.ego_plan, rec.predictions))[1]
        levels = RoadLevels.for_scenario(scenario)
        monkeypatch.setattr(road_levels, "any_time_steps_read_b", counted)
        tested_rows.clear()
        np.testing.assert_array_equal(levels.plan_touch_steps(rec.ego_plan, rec.predictions), want)  # none kept
        assert tested_rows == [rec.predictions.shape[0] * rec.predictions.shape[1]]
        assert not levels._touches  # the record asks last: what it answers is not kept
        monkeypatch.undo()
        # The predictor's test of some of the samples, then the record's of all.
        levels = RoadLevels.for_scenario(scenario)
        part = rec.predictions[:, :4]
        overlap_at_one_level(levels, trajectories_overlap_any_time, rec.ego_plan, part.reshape((-1,) + part.shape[2:]),
                             0.0, np.zeros(part.shape[0] * part.shape[1]))
        monkeypatch.setattr(road_levels, "any_time_steps_read_b", counted)
        tested_rows.clear()
        np.testing.assert_array_equal(levels.plan_touch_steps(rec.ego_plan, rec.predictions), want)
        asked = {row.tobytes() for row in part.reshape(-1, part.shape[-2] * part.shape[-1])}
        rest = rec.predictions[:, 4:].reshape(-1, part.shape[-2] * part.shape[-1])
        unasked = sum(row.tobytes() not in asked for row in rest)
        assert tested_rows == ([unasked] if unasked else [])
        monkeypatch.undo()
        checked += int((want > 0).sum())
    assert checked > 0  # some samples meet the plan
