"""On maps with two road levels the reactive agents' and the p4p predictor's overlap tests with
heights are answered in batches and without the general test twice (``road_levels.
same_time_hits_at_one_level``, ``boxes_on_path_at_one_level``): every answer of a run on a
bundled two-level scene is, to the bit, ``overlap_at_one_level``'s of the same inputs (one plan
at a time, the 2-D test then its hits again with heights)."""

from __future__ import annotations

import numpy as np

from p4p_sumo.agents import reactive
from p4p_sumo.geometry import trajectories_overlap_any_time
from p4p_sumo.predictors import p4p
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_scenario, run_prepared
from p4p_sumo.sumo import road_levels

TWO_LEVELS_SCENE = "81feac7c119c82b1"  # bundled, 163 tracks, roads crossing on two levels


def logged_future_boxes(scenario, start: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(boxes (A, H, 5), valid (A, H), road_z (A,))``: every track's logged future from
    ``start`` over the horizon as boxes (NaN where not valid), and the road under each now."""
    from p4p_sumo.scenario import StateColumn, agent_sizes
    from p4p_sumo.trajectory import HORIZON_STEPS

    tracks = scenario.tracks
    lengths, widths = agent_sizes(tracks)
    states = tracks.states[:, start:start + HORIZON_STEPS]
    valid = tracks.valid[:, start:start + HORIZON_STEPS]
    boxes = np.stack([states[..., StateColumn.X], states[..., StateColumn.Y], states[..., StateColumn.HEADING],
                      np.broadcast_to(lengths[:, None], valid.shape), np.broadcast_to(widths[:, None], valid.shape)],
                     axis=-1)
    return np.where(valid[..., None], boxes, np.nan), valid, road_levels.road_z_under_m(tracks.states[:, start])


def test_a_box_on_a_path_at_one_level_is_the_any_time_test_with_heights(monkeypatch):
    """Every "ahead on my path" answer of the reactive agents and the p4p predictor in a run on
    the two-level scene (boxes on the path in plan, followed to their levels) is the any-time
    test of the one-box trajectories through ``overlap_at_one_level``."""
    asked = []
    plain = road_levels.boxes_on_path_at_one_level

    def both_ways(levels, plan_boxes, boxes, plan_road_z_m, road_z_m):
        got = plain(levels, plan_boxes, boxes, plan_road_z_m, road_z_m)
        want = road_levels.overlap_at_one_level(levels, trajectories_overlap_any_time, plan_boxes,
                                                np.asarray(boxes)[:, None], plan_road_z_m, road_z_m).overlap
        np.testing.assert_array_equal(got, want)
        in_plan = np.array([road_levels.box_meets_path(plan_boxes, box) for box in boxes], dtype=bool)
        asked.append((int(in_plan.sum()), int((in_plan & ~got).sum())))
        return got

    monkeypatch.setattr(reactive, "boxes_on_path_at_one_level", both_ways)
    monkeypatch.setattr(p4p, "boxes_on_path_at_one_level", both_ways)
    scenario, network = prepare_scenario(None, TWO_LEVELS_SCENE)
    for predictor in ("cv", "p4p"):
        run_prepared(scenario, network, RunOptions(predictor=predictor, agents="reactive", max_steps=12))
    assert len(asked) >= 20
    assert sum(n for n, _ in asked) >= 10  # boxes on the path in plan, followed to their levels


def test_boxes_under_a_bridge_are_not_on_its_path():
    """The generated overpass: boxes on the road below where it passes under the bridge meet the
    bridge's path in plan but not at its level; boxes on the bridge meet it. Both, and boxes
    beside the roads, get ``overlap_at_one_level``'s any-time answer, to the bit."""
    from tests.test_heights_loop import BRIDGE_LANES, LOWER_LANE, _overpass_run, _polyline

    scenario, _ = _overpass_run(0.0)
    levels = road_levels.RoadLevels.for_scenario(scenario)
    bridge, lower = _polyline(scenario, BRIDGE_LANES), _polyline(scenario, (LOWER_LANE,))

    def boxes_along(line, every):
        d = np.diff(line[:, :2], axis=0)
        heading = np.r_[np.arctan2(d[:, 1], d[:, 0]), np.arctan2(d[-1, 1], d[-1, 0])]
        pick = slice(None, None, every)
        n = line[pick].shape[0]
        return np.stack([line[pick, 0], line[pick, 1], heading[pick], np.full(n, 4.5), np.full(n, 2.0)], axis=1), \
            line[pick, 2]

    plan, plan_z = boxes_along(bridge, max(1, bridge.shape[0] // 80))
    below, below_z = boxes_along(lower, 1)
    rng = np.random.default_rng(3)
    on_bridge = plan[rng.choice(plan.shape[0], 6, replace=False)] + [0.3, -0.2, 0.05, 0.0, 0.0]
    beside = on_bridge + [0.0, 8.0, 0.0, 0.0, 0.0]
    boxes = np.concatenate([below, on_bridge, beside])
    road_z = np.r_[below_z, np.full(12, plan_z[0])]
    got = road_levels.boxes_on_path_at_one_level(levels, plan, boxes, plan_z[0], road_z)
    want = road_levels.overlap_at_one_level(levels, trajectories_overlap_any_time, plan, boxes[:, None], plan_z[0],
                                            road_z).overlap
    np.testing.assert_array_equal(got, want)
    in_plan = np.array([road_levels.box_meets_path(plan, box) for box in boxes])
    assert (in_plan[: below.shape[0]] & ~got[: below.shape[0]]).any()  # under the bridge: another level
    assert got[below.shape[0]:].any() and (in_plan & got).any()


def test_batched_same_time_hits_at_one_level_are_each_plans_own_test():
    """Standing plans on a two-level scene (at agents' boxes now) against everyone's logged
    futures: the batch's answers with heights are ``overlap_at_one_level``'s of
    each plan alone, and the heights take some 2-D hits out."""
    from p4p_sumo.geometry import trajectories_overlap_same_time
    from p4p_sumo.trajectory import HORIZON_STEPS

    scenario, _ = prepare_scenario(None, TWO_LEVELS_SCENE)
    levels = road_levels.RoadLevels.for_scenario(scenario)
    boxes, valid, road_z = logged_future_boxes(scenario, 10)
    # Plans: standing where an agent is now (the traffic behind it, and on the other level, drives
    # through them).
    moving = np.flatnonzero(valid.all(axis=1))[:40]
    plans = np.repeat(boxes[moving, :1], HORIZON_STEPS, axis=1)
    hit = trajectories_overlap_same_time(plans[:, None], boxes, valid_b=valid, swept=True)
    got = road_levels.same_time_hits_at_one_level(levels, hit, plans, road_z[moving], boxes, valid, road_z)
    for p, a in enumerate(moving):
        want = road_levels.overlap_at_one_level(levels, trajectories_overlap_same_time, plans[p], boxes, road_z[a],
                                                road_z, valid_b=valid, swept=True)
        np.testing.assert_array_equal(got.overlap[p], want.overlap)
        np.testing.assert_array_equal(got.first_step[p], want.first_step)
    assert hit.overlap.sum() > got.overlap.sum() > len(moving)  # each plan meets its own log, and more
