"""Following roads on two-level maps leaves out work that changes no answer, to the bit:
candidates no choice of the road can take (``RoadLevels._contenders``), and the second test (with
heights) of 2-D hits that are nowhere vertically apart from the plan (``road_levels._may_be_apart``).
Measured-height lanes (no two samples at one height, as WOMD's) and the bundled two-level scene."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.geometry import (
    BoxColumn,
    trajectories_overlap_any_time,
    trajectories_overlap_same_time,
)
from p4p_sumo.simulation.runner import prepare_scenario
from p4p_sumo.sumo import road_levels
from p4p_sumo.sumo.road_levels import RoadLevels


def _measured_overpass() -> tuple[RoadLevels, np.random.Generator]:
    """The generated overpass with millimetre noise on its lane heights (every step chosen)."""
    from tests.test_heights_loop import _overpass_run

    scenario, _ = _overpass_run(0.0)
    flat = RoadLevels.for_scenario(scenario)
    noisy = flat.road_z_m + np.random.default_rng(5).normal(0.0, 0.005, flat.road_z_m.shape)
    return RoadLevels(flat.xy, noisy, flat.heading_rad, flat.grid), np.random.default_rng(7)


def test_the_choice_among_contenders_is_the_choice_among_all_candidates():
    """Positions on and off the lanes of both levels (under the bridge both are in reach),
    headings along, across and against the lanes or unknown, chosen from heights before on
    either level, between them, at a candidate's height to the bit, 0.5 m (the tolerance) off
    it, and unknown: the choice among the contenders alone is the choice among all candidates,
    and most candidates are left out."""
    levels, rng = _measured_overpass()
    n = 3000
    at = rng.integers(0, len(levels.xy), n)
    xy = levels.xy[at] + rng.normal(0.0, 1.2, (n, 2))
    heading = levels.heading_rad[at] + rng.choice([0.0, 0.1, np.pi / 2, np.pi, -np.pi, 3.0 * np.pi, 7.0], n)
    heading[::11] = np.nan
    rows, sample, dx, dy = levels.grid.within(xy)
    keep = levels._contenders(rows, sample, dx, dy, heading)
    plan_m = levels._plan_cost(rows, sample, dx, dy, heading)
    assert keep.mean() < 0.4 and np.unique(rows[keep]).size == np.unique(rows).size
    some_z = levels.road_z_m[rng.integers(0, len(levels.road_z_m), n)]
    for before in (some_z, some_z + 0.5, some_z - 6.0, some_z + 2.7, np.full(n, np.nan),
                   np.where(rng.random(n) < 0.5, some_z + 5.0, np.nan)):
        want, got = before.copy(), before.copy()
        levels._choose(want, rows, sample, plan_m)
        levels._choose(got, rows[keep], sample[keep], plan_m[keep])
        np.testing.assert_array_equal(got, want)
        assert (want != before).any()


def test_heights_beyond_the_bound_follow_every_candidate():
    """A lane or start height beyond ``PRUNE_HEIGHT_BOUND_M`` (or infinite) turns the pruning off
    (its rounding bound no longer holds); the paths still follow as step by step."""
    from tests.test_heights_loop import _followed_step_by_step, _stop_and_go_paths

    levels, xy, heading, start = _stop_and_go_paths()
    assert levels._prunes_from(start)
    assert not levels._prunes_from(np.r_[start, np.inf]) and not levels._prunes_from(np.r_[start, 2e5])
    high = RoadLevels(levels.xy, levels.road_z_m + 3e5, levels.heading_rad, levels.grid)
    assert not high._prunes_from(start + 3e5)
    np.testing.assert_array_equal(high.follow_paths(xy, heading, start + 3e5),
                                  _followed_step_by_step(high, xy, heading, start + 3e5))


def _tested_again_everywhere(levels, test, plan, boxes, plan_road_z_m, road_z_m, **kwargs):
    """``overlap_at_one_level`` as it was: every 2-D hit tested again with heights."""
    hit = test(plan, boxes, **kwargs)
    idx = np.nonzero(hit.overlap)
    hit_boxes = boxes[idx]
    plan_needed, hit_needed = road_levels._steps_read(hit, idx, plan, hit_boxes, **kwargs)
    plan_z = levels.follow_paths(plan[:, :2], plan[:, BoxColumn.HEADING], plan_road_z_m, steps_needed=plan_needed)
    hit_z = levels.follow_paths(hit_boxes[..., :2], hit_boxes[..., BoxColumn.HEADING], road_z_m[idx],
                                steps_needed=hit_needed)
    again = test(plan, hit_boxes, z_a=plan_z, z_b=hit_z, **kwargs)
    fields = [np.array(f, copy=True) for f in hit]
    for whole, part in zip(fields, again):
        whole[idx] = part
    return type(hit)(*fields)


@pytest.mark.parametrize("test", [trajectories_overlap_any_time, trajectories_overlap_same_time])
def test_hits_at_one_level_keep_their_2d_answers(test, monkeypatch):
    """Logged futures of the two-level scene's agents as plans against everyone's: the answers
    with hits tested again only where they may be vertically apart are those of testing every
    hit again (every field, to the bit); hits at one level are not tested again, and the
    heights still take some out."""
    from tests.test_levels_batched import TWO_LEVELS_SCENE, logged_future_boxes

    scenario, _ = prepare_scenario(None, TWO_LEVELS_SCENE)
    levels = RoadLevels.for_scenario(scenario)
    boxes, valid, road_z = logged_future_boxes(scenario, 10)
    tested = []
    plain = test

    def counting(plan, b, **kwargs):
        if "z_a" in kwargs:
            tested.append(np.asarray(b).shape[0])
        return plain(plan, b, **kwargs)

    hits = dropped = 0
    for a in np.flatnonzero(valid.all(axis=1))[:30]:
        want = _tested_again_everywhere(levels, test, boxes[a], boxes, road_z[a], road_z)
        got = road_levels.overlap_at_one_level(levels, counting, boxes[a], boxes, road_z[a], road_z)
        for g, w in zip(got, want):
            np.testing.assert_array_equal(g, w)
        plain_hit = test(boxes[a], boxes)
        hits += int(plain_hit.overlap.sum())
        dropped += int((plain_hit.overlap & ~got.overlap).sum())
    assert dropped > 0 and dropped <= sum(tested) < hits
