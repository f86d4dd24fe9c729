"""Oriented boxes: hand-built cases with known answers, plus cross-checks against shapely and a
brute-force loop for the vectorised / broad-phase code paths."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from p4p_sumo.geometry import (
    TOUCH_TOLERANCE_M,
    box_corners,
    boxes_from_states,
    boxes_overlap,
    boxes_penetration_m,
    corners_of,
    make_boxes,
    polygon_overlap_sat,
    swept_boxes_overlap,
    trajectories_overlap_any_time,
    trajectories_overlap_same_time,
)
from p4p_sumo.scenario import STATE_DIM, StateColumn

HALF_PI = np.pi / 2


def box(x, y, heading=0.0, length=4.0, width=2.0):
    return np.array([x, y, heading, length, width], dtype=np.float64)


def random_boxes(rng, n, spread=3.0):
    return make_boxes(
        rng.uniform(-spread, spread, n),
        rng.uniform(-spread, spread, n),
        rng.uniform(-np.pi, np.pi, n),
        rng.uniform(0.5, 5.0, n),
        rng.uniform(0.3, 3.0, n),
    )


# ---------------------------------------------------------------- corners and layout


def test_box_corners_rotated_quarter_turn_ccw_order():
    corners = box_corners(1.0, 2.0, HALF_PI, 4.0, 2.0)
    # Heading +y: front is +y, the box's left (+y of local frame) is -x.
    expected = np.array([[2.0, 4.0], [0.0, 4.0], [0.0, 0.0], [2.0, 0.0]])
    np.testing.assert_allclose(corners, expected, atol=1e-12)
    # Counter-clockwise: positive signed area = length x width.
    x, y = corners[:, 0], corners[:, 1]
    assert 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) == pytest.approx(8.0)


def test_box_corners_broadcasts_leading_shapes():
    corners = box_corners(np.zeros((3, 1)), 0.0, np.zeros((1, 5)), 4.0, np.array([1.0, 2.0, 3.0, 4.0, 5.0]))
    assert corners.shape == (3, 5, 4, 2)
    np.testing.assert_allclose(corners[0, 4, 1], [2.0, 2.5])


def test_boxes_from_states_picks_the_state_columns():
    states = np.arange(STATE_DIM, dtype=np.float64)
    b = boxes_from_states(states)
    assert b.tolist() == [
        StateColumn.X,
        StateColumn.Y,
        StateColumn.HEADING,
        StateColumn.LENGTH,
        StateColumn.WIDTH,
    ]


# ---------------------------------------------------------------- box overlap


def test_overlap_axis_aligned_and_penetration_depth():
    assert boxes_overlap(box(0, 0), box(3.5, 0))
    assert boxes_penetration_m(box(0, 0), box(3.5, 0)) == pytest.approx(0.5)
    assert not boxes_overlap(box(0, 0), box(4.5, 0))
    assert boxes_penetration_m(box(0, 0), box(4.5, 0)) == pytest.approx(-0.5)


def test_overlap_only_when_rotated():
    a = box(0, 0, 0.0, 4.0, 1.0)
    assert not boxes_overlap(a, box(0, 1.5, 0.0, 4.0, 1.0))  # parallel, 0.5 m gap
    assert boxes_overlap(a, box(0, 1.5, HALF_PI, 4.0, 1.0))  # same centre, turned across


def test_separated_although_axis_aligned_bounds_overlap():
    # Two thin diagonal boxes side by side: their axis-aligned bounding boxes overlap heavily,
    # but they are 1.41 m apart across their width (0.5 m): only a true SAT says "separate".
    a = box(0, 0, np.pi / 4, 4.0, 0.5)
    b = box(1, -1, np.pi / 4, 4.0, 0.5)
    assert not boxes_overlap(a, b)
    assert boxes_penetration_m(a, b) == pytest.approx(-(np.sqrt(2.0) - 0.5))


def test_touching_edges_and_corners_do_not_overlap():
    a = box(0, 0, 0.0, 2.0, 2.0)
    assert not boxes_overlap(a, box(2, 0, 0.0, 2.0, 2.0))  # edge to edge
    assert not boxes_overlap(a, box(2, 2, 0.0, 2.0, 2.0))  # corner to corner
    assert boxes_overlap(a, box(2 - 1e-3, 2 - 1e-3, 0.0, 2.0, 2.0))


def test_diamond_vertex_touching_an_edge():
    a = box(0, 0, 0.0, 2.0, 2.0)
    side = 1.0
    half_diag = side / np.sqrt(2.0)
    touching = box(1.0 + half_diag, 0.0, np.pi / 4, side, side)  # vertex at (1, 0)
    assert not boxes_overlap(a, touching)
    assert boxes_overlap(a, touching - np.array([0.01, 0, 0, 0, 0]))


def test_touching_far_from_origin_is_still_touching():
    # Map frames put boxes thousands of metres from the origin; float noise must not turn a
    # touch into an overlap, nor hide a 0.1 mm overlap.
    a = box(5123.4, -3021.7, 0.3, 4.0, 2.0)
    direction = np.array([np.cos(0.3), np.sin(0.3)])
    b = a.copy()
    b[:2] += 4.0 * direction
    assert not boxes_overlap(a, b)
    b[:2] -= 1e-4 * direction
    assert boxes_overlap(a, b)


def test_nan_boxes_never_overlap():
    assert not boxes_overlap(box(0, 0), np.full(5, np.nan))


def test_boxes_overlap_matches_shapely_on_random_boxes():
    rng = np.random.default_rng(1)
    a, b = random_boxes(rng, 5000), random_boxes(rng, 5000)
    pen = boxes_penetration_m(a, b)
    area = shapely.area(shapely.intersection(shapely.polygons(corners_of(a)), shapely.polygons(corners_of(b))))
    clear = np.abs(pen) > 1e-6  # leave out the near-touching cases where "area > 0" is fragile
    assert clear.mean() > 0.99
    np.testing.assert_array_equal(boxes_overlap(a, b)[clear], (area > 0)[clear])
    # The SAT gap of separated boxes is a lower bound of their true distance.
    dist = shapely.distance(shapely.polygons(corners_of(a)), shapely.polygons(corners_of(b)))
    sep = pen < 0
    assert np.all(-pen[sep] <= dist[sep] + 1e-9)


# ---------------------------------------------------------------- convex polygons


def test_polygon_sat_triangle_and_square():
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)
    near = np.array([[1.2, 0.5], [2.0, 0.0], [2.0, 1.0]])  # left vertex 0.2 m off the square
    assert not polygon_overlap_sat(square, near)
    assert polygon_overlap_sat(square, near - [0.3, 0.0])
    # The separating axis here is a triangle edge normal, not a square one: moved up, the
    # triangle's lower-left edge clears the square's corner only on that axis.
    tri = np.array([[0.5, 1.6], [1.6, 0.5], [2.0, 2.0]])
    assert not polygon_overlap_sat(square, tri)
    assert polygon_overlap_sat(square, tri - [0.2, 0.2])


def test_polygon_sat_ignores_repeated_vertices_and_orientation():
    square = np.array([[0, 0], [1, 0], [1, 0], [1, 1], [0, 1]], dtype=float)  # repeated vertex
    other = np.array([[0.5, 0.5], [0.5, 2.0], [2.0, 2.0], [2.0, 0.5]])  # clockwise
    assert polygon_overlap_sat(square, other)
    assert not polygon_overlap_sat(square, other + [1.0, 0.0])  # moved clear: x from 1.5
    assert not polygon_overlap_sat(square, other + [0.5, 0.0])  # edge to edge at x = 1


def test_polygon_sat_agrees_with_boxes_overlap():
    rng = np.random.default_rng(2)
    a, b = random_boxes(rng, 3000), random_boxes(rng, 3000)
    clear = np.abs(boxes_penetration_m(a, b)) > 1e-6
    np.testing.assert_array_equal(
        polygon_overlap_sat(corners_of(a), corners_of(b))[clear], boxes_overlap(a, b)[clear]
    )


# ---------------------------------------------------------------- swept boxes


def test_fast_crossing_only_caught_by_the_sweep():
    # 4 x 2 box jumping 20 m in one step, straight through a static 2 x 2 box.
    a0, a1 = box(-10, 0), box(10, 0)
    b = box(0, 0, 0.0, 2.0, 2.0)
    assert not boxes_overlap(a0, b) and not boxes_overlap(a1, b)
    assert swept_boxes_overlap(a0, a1, b, b)
    # Passing 0.5 m beside it is not a hit.
    assert not swept_boxes_overlap(a0 + [0, 2.5, 0, 0, 0], a1 + [0, 2.5, 0, 0, 0], b, b)


def test_sweep_is_exact_in_time_for_crossing_paths():
    # Unit boxes on perpendicular paths through the origin. A is at the crossing for
    # s in [0.25, 0.75]; B arrives there at s = 0.85: the paths cross but they never touch.
    # (The hull of each box's two steps would say "collision".)
    unit = dict(length=1.0, width=1.0)
    a0, a1 = box(-2, 0, **unit), box(2, 0, **unit)
    b0, b1 = box(0, -4.4, HALF_PI, **unit), box(0, -0.4, HALF_PI, **unit)
    assert not swept_boxes_overlap(a0, a1, b0, b1)
    s = np.linspace(0.0, 1.0, 2001)[:, None]
    assert not boxes_overlap(a0 + s * (a1 - a0), b0 + s * (b1 - b0)).any()
    # Half a metre earlier, B meets A inside the step.
    b0e, b1e = b0 + [0, 0.5, 0, 0, 0], b1 + [0, 0.5, 0, 0, 0]
    assert swept_boxes_overlap(a0, a1, b0e, b1e)
    assert boxes_overlap(a0 + s * (a1 - a0), b0e + s * (b1e - b0e)).any()


def test_sweep_car_following_closer_than_a_step_is_not_a_collision():
    # 15 m/s, 1 m bumper gap: the follower's front covers where the leader's rear was, but
    # never at the same time.
    follower0, follower1 = box(0, 0), box(1.5, 0)
    leader0, leader1 = box(5, 0), box(6.5, 0)
    assert not swept_boxes_overlap(follower0, follower1, leader0, leader1)


def test_sweep_matches_dense_sampling_for_translations():
    rng = np.random.default_rng(3)
    n = 4000
    a0, b0 = random_boxes(rng, n), random_boxes(rng, n)
    a1, b1 = a0.copy(), b0.copy()
    a1[:, :2] += rng.uniform(-4, 4, (n, 2))
    b1[:, :2] += rng.uniform(-4, 4, (n, 2))
    s = np.linspace(0.0, 1.0, 801)[:, None, None]
    pen = boxes_penetration_m(a0 + s * (a1 - a0), b0 + s * (b1 - b0)).max(axis=0)
    clear = np.abs(pen) > 0.05  # sampling resolution: ~0.01 m of motion between samples
    np.testing.assert_array_equal(swept_boxes_overlap(a0, a1, b0, b1)[clear], (pen > 0)[clear])


def test_sweep_with_rotation_catches_the_end_pose():
    # B turns during the step; it only reaches A with its final orientation.
    a = box(0, 0, 0.0, 4.0, 1.0)
    b0 = box(0, 1.5, 0.0, 4.0, 1.0)
    b1 = box(0, 1.5, HALF_PI, 4.0, 1.0)
    assert swept_boxes_overlap(a, a, b0, b1)


# ---------------------------------------------------------------- trajectories, same time


def straight(x0, y0, vx, vy, steps, length=4.0, width=2.0, dt=1.0):
    t = dt * np.arange(steps)
    heading = np.arctan2(vy, vx) if (vx or vy) else 0.0
    return make_boxes(x0 + vx * t, y0 + vy * t, heading, length, width)


def test_same_time_first_step_and_masks():
    ego = straight(0, 0, 1, 0, 10)  # x = 0..9
    other = straight(12, 0, -1, 0, 10)  # head-on, x = 12..3; centres 4 m apart at step 4
    hit = trajectories_overlap_same_time(ego, other, swept=False)
    assert hit.overlap and hit.first_step == 5
    valid = np.ones(10, dtype=bool)
    valid[5:] = False
    assert not trajectories_overlap_same_time(ego, other, valid, swept=False).overlap
    # With the sweep, contact begins inside (4, 5): the interval's start step is reported.
    assert trajectories_overlap_same_time(ego, other).first_step == 4


def test_same_time_crossing_at_different_times_is_not_a_collision():
    ego = straight(-10, 0, 1, 0, 30)  # passes x = 0 at step 10
    agent = straight(0, -25, 0, 1, 30)  # reaches y = 0 at step 25, when the ego is long gone
    assert not trajectories_overlap_same_time(ego, agent).overlap
    assert trajectories_overlap_any_time(ego, agent).overlap


def test_same_time_fast_crossing_needs_the_sweep():
    ego = straight(0, 0, 0, 0, 5, 4.0, 2.0)  # standing at the origin, y in [-1, 1]
    # A 1 x 1 box falling 10 m per step: y = 15, 5, -5, ... jumps over the ego between steps 1, 2.
    fast = straight(0, 15, 0, -10, 5, 1.0, 1.0)
    plain = trajectories_overlap_same_time(ego, fast, swept=False)
    swept = trajectories_overlap_same_time(ego, fast, swept=True)
    assert not plain.overlap
    assert swept.overlap and swept.first_step == 1


def test_same_time_broadcast_matches_brute_force():
    rng = np.random.default_rng(4)
    steps = 12
    plan = straight(0, 0, 1.5, 0, steps)
    start = rng.uniform(-10, 20, size=(7, 3, 1, 2))
    vel = rng.uniform(-3, 3, size=(7, 3, 1, 2))
    t = np.arange(steps)[None, None, :, None]
    xy = start + vel * t
    heading = np.broadcast_to(np.arctan2(vel[..., 1], vel[..., 0]), xy.shape[:-1])
    preds = make_boxes(xy[..., 0], xy[..., 1], heading, 4.0, 2.0)
    valid = rng.random((7, 3, steps)) > 0.1
    got = trajectories_overlap_same_time(plan, preds, None, valid, swept=True)
    assert got.overlap.shape == (7, 3) and got.overlap.any() and not got.overlap.all()
    for i in range(7):
        for k in range(3):
            first = -1
            for s in range(steps):
                hit = valid[i, k, s] and boxes_overlap(plan[s], preds[i, k, s])
                if s + 1 < steps and valid[i, k, s] and valid[i, k, s + 1]:
                    hit = hit or swept_boxes_overlap(plan[s], plan[s + 1], preds[i, k, s], preds[i, k, s + 1])
                if hit:
                    first = s
                    break
            assert got.first_step[i, k] == first
            assert got.overlap[i, k] == (first >= 0)


def test_same_time_skipped_pairs_are_untested_and_the_rest_unchanged():
    """A batch of plans against themselves (the reactive agents' ``_batched_tests``): the
    diagonal, each plan against itself, always collides; skipped, it reads no overlap, and every
    other pair keeps its answer to the bit."""
    rng = np.random.default_rng(7)
    steps = 16
    start = rng.uniform(-8, 8, size=(5, 1, 2))
    vel = rng.uniform(-2, 2, size=(5, 1, 2))
    xy = start + vel * np.arange(steps)[None, :, None]
    plans = make_boxes(xy[..., 0], xy[..., 1], np.arctan2(vel[..., 1], vel[..., 0]) + 0 * xy[..., 0], 4.5, 2.0)
    whole = trajectories_overlap_same_time(plans[:, None], plans[None], swept=True)
    assert whole.overlap[np.arange(5), np.arange(5)].all()
    skip = np.eye(5, dtype=bool)
    got = trajectories_overlap_same_time(plans[:, None], plans[None], swept=True, skip_pairs=skip)
    assert not got.overlap[skip].any() and (got.first_step[skip] == -1).all()
    assert np.array_equal(got.overlap[~skip], whole.overlap[~skip]) and whole.overlap[~skip].any()
    assert np.array_equal(got.first_step[~skip], whole.first_step[~skip])


def test_same_time_rejects_different_horizons():
    with pytest.raises(ValueError, match="equal horizons"):
        trajectories_overlap_same_time(straight(0, 0, 1, 0, 5), straight(0, 0, 1, 0, 6))


# ---------------------------------------------------------------- trajectories, any time


def test_any_time_crossing_indices():
    ego = straight(-10, 0, 1, 0, 30)  # x = -10 + k
    agent = straight(0, -25, 0, 1, 40)  # y = -25 + j, heading +y, 4 long, 2 wide
    res = trajectories_overlap_any_time(ego, agent)
    assert res.overlap
    # Ego box x in [x-2, x+2] meets the agent's x in [-1, 1] for x in (-3, 3): k = 8..12.
    np.testing.assert_array_equal(np.flatnonzero(res.touched_a), np.arange(8, 13))
    # Agent box y in [y-2, y+2] meets the ego's y in [-1, 1] for y in (-3, 3): j = 23..27.
    np.testing.assert_array_equal(np.flatnonzero(res.touched_b), np.arange(23, 28))
    assert res.first_step_a == 8 and res.first_step_b == 23
    # Ego box 8 (x = -2, front edge at 0) first overlaps agent box 23 (y = -2).
    np.testing.assert_array_equal(res.cross_pair, [8, 23])


def test_any_time_no_crossing_and_masks():
    ego = straight(-10, 0, 1, 0, 30)
    parallel = straight(-10, 3.5, 1, 0, 30)  # next lane, 1.5 m clear
    assert not trajectories_overlap_any_time(ego, parallel).overlap
    agent = straight(0, -25, 0, 1, 40)
    valid = np.ones(40, dtype=bool)
    valid[23:28] = False  # exactly the steps on the ego's path
    res = trajectories_overlap_any_time(ego, agent, None, valid)
    assert not res.overlap
    assert res.first_step_a == -1 and res.first_step_b == -1
    np.testing.assert_array_equal(res.cross_pair, [-1, -1])


def _any_time_brute_force(plan, preds, valid, res, z_plan=None, z_preds=None):
    """Assert ``res`` (the any-time test of ``plan`` against every ``preds[n, k]``) is what
    testing every step pair gives."""
    n, k = preds.shape[:2]
    for i in range(n):
        for s in range(k):
            zb = None if z_preds is None else z_preds[i, s][None, :]
            za = None if z_plan is None else z_plan[:, None]
            m = boxes_overlap(plan[:, None], preds[i, s][None, :], z_a=za, z_b=zb) & valid[i, s][None, :]
            np.testing.assert_array_equal(res.touched_a[i, s], m.any(axis=1))
            np.testing.assert_array_equal(res.touched_b[i, s], m.any(axis=0))
            assert res.overlap[i, s] == m.any()
            if m.any():
                first_a = int(np.flatnonzero(m.any(axis=1))[0])
                assert res.first_step_a[i, s] == first_a
                assert res.first_step_b[i, s] == int(np.flatnonzero(m.any(axis=0))[0])
                assert res.cross_pair[i, s, 1] == int(np.flatnonzero(m[first_a])[0])
            else:
                assert res.first_step_a[i, s] == res.first_step_b[i, s] == -1


def test_any_time_matches_brute_force_with_broadcasting():
    rng = np.random.default_rng(5)
    ta, tb = 15, 9
    plan = straight(0, 0, 2.0, 0.3, ta)
    start = rng.uniform(-15, 40, size=(20, 4, 1, 2))
    vel = rng.uniform(-4, 4, size=(20, 4, 1, 2))
    xy = start + vel * np.arange(tb)[None, None, :, None]
    heading = np.broadcast_to(rng.uniform(-np.pi, np.pi, (20, 4, 1)), xy.shape[:-1])
    preds = make_boxes(xy[..., 0], xy[..., 1], heading, 4.5, 1.8)
    valid = rng.random((20, 4, tb)) > 0.2
    res = trajectories_overlap_any_time(plan, preds, None, valid)
    assert res.overlap.shape == (20, 4) and res.touched_b.shape == (20, 4, tb)
    assert 0 < res.overlap.sum() < res.overlap.size
    _any_time_brute_force(plan, preds, valid, res)


@pytest.mark.parametrize("with_heights", [False, True])
def test_any_time_stopped_plans_and_agents_match_brute_force(with_heights):
    """A busy scene's plans and samples are mostly standing still: runs of bit-identical boxes,
    which the test checks at their first step only (``geometry._repeats_previous_step``). Agents
    queued along the plan's own path, stopping and starting, with gaps in their validity, an ego
    that stops half-way (and, with heights, one that passes a level change while stopped): every
    output must be the exhaustive test's."""
    rng = np.random.default_rng(11)
    steps = 40
    plan_x = np.minimum(np.arange(steps, dtype=float), 12.0)  # drives 12 m, then holds still
    plan = make_boxes(plan_x, 0.0, 0.0, 4.5, 2.0)
    n, k = 25, 6
    start_x = rng.uniform(-20, 30, (n, k, 1))
    speed = rng.choice([0.0, 0.0, 0.5, 1.5], (n, k, 1))
    stop_at = rng.uniform(-5, 40, (n, k, 1))
    x = np.minimum(start_x + speed * np.arange(steps), np.maximum(start_x, stop_at))
    lateral = rng.choice([-3.5, -1.0, 0.0, 0.4, 2.2], (n, k, 1)) + rng.normal(0, 0.2, (n, k, 1))
    heading = rng.normal(0, 0.15, (n, k, 1))
    preds = make_boxes(x, lateral, heading, rng.uniform(3.5, 5.5, (n, k, 1)), rng.uniform(1.6, 2.2, (n, k, 1)))
    valid = rng.random((n, k, steps)) > 0.1
    z_plan = z_preds = None
    if with_heights:
        z_plan = np.where(np.arange(steps) < 30, 0.0, 6.0)  # the same box, another level
        z_preds = np.broadcast_to(rng.choice([0.0, 6.0], (n, k, 1)), (n, k, steps))
    res = trajectories_overlap_any_time(plan, preds, None, valid, z_a=z_plan, z_b=z_preds)
    repeated = (preds[..., 1:, :] == preds[..., :-1, :]).all(-1) & valid[..., 1:] & valid[..., :-1]
    assert repeated.mean() > 0.4  # the shortcut is exercised
    _any_time_brute_force(plan, preds, valid, res, z_plan, z_preds)
    assert 0 < res.overlap.sum() < res.overlap.size


def test_any_time_chunking_gives_the_same_answer(monkeypatch):
    import p4p_sumo.geometry as geometry

    rng = np.random.default_rng(6)
    plan = straight(0, 0, 1.0, 0, 20)
    preds = make_boxes(
        rng.uniform(-5, 25, (30, 20)), rng.uniform(-3, 3, (30, 20)), rng.uniform(-3, 3, (30, 20)), 4.0, 2.0
    )
    whole = trajectories_overlap_any_time(plan, preds)
    monkeypatch.setattr(geometry, "_PAIRWISE_CHUNK_ELEMENTS", 400)  # one pair per chunk
    chunked = trajectories_overlap_any_time(plan, preds)
    for x, y in zip(whole, chunked):
        np.testing.assert_array_equal(x, y)
    assert whole.overlap.any()


@pytest.mark.parametrize("chunk_elements", [None, 80 * 80 * 7])
def test_any_time_steps_read_b_is_the_any_time_tests_steps_read(monkeypatch, chunk_elements):
    """``any_time_steps_read_b`` (the step record's 2-D test: each sample's last step meeting the
    plan) must give, to the bit, the b side of ``any_time_steps_read`` of the whole any-time test:
    on a plan that drives and holds still, against samples queued along it (stopping, so runs of
    repeated boxes that end past the last touching step), crossing it once, running beside it in
    the next lane (near in every block, touching nowhere), with NaN steps; enough step pairs for
    the nearest-first rounds (``_last_hits``), and, chunked, several chunks of pairs."""
    import p4p_sumo.geometry as geometry
    from p4p_sumo.geometry import any_time_steps_read, any_time_steps_read_b

    if chunk_elements is not None:
        monkeypatch.setattr(geometry, "_PAIRWISE_CHUNK_ELEMENTS", chunk_elements)
    rng = np.random.default_rng(19)
    steps = 80
    plan = make_boxes(np.minimum(np.arange(steps) * 0.8, 40.0), 0.0, 0.0, 4.5, 2.0)
    n, k = 30, 6
    start_x = rng.uniform(-30, 60, (n, k, 1))
    speed = rng.choice([0.0, 0.4, 1.2], (n, k, 1))
    stop_at = rng.uniform(-10, 70, (n, k, 1))
    x = np.minimum(start_x + speed * np.arange(steps), np.maximum(start_x, stop_at))
    lateral = rng.choice([-3.6, -3.0, -1.0, 0.0, 2.1, 3.5], (n, k, 1)) + rng.normal(0, 0.1, (n, k, 1))
    queued = make_boxes(x, lateral, rng.normal(0, 0.1, (n, k, 1)), 4.5, 1.9)
    crossing = make_boxes(rng.uniform(0, 40, (10, k, 1)), -30 + 0.9 * np.arange(steps), np.pi / 2, 4.5, 1.9)
    preds = np.concatenate([queued, crossing])
    preds[rng.random(preds.shape[:-1]) < 0.05] = np.nan
    want = any_time_steps_read(trajectories_overlap_any_time(plan, preds))[1]
    np.testing.assert_array_equal(any_time_steps_read_b(plan, preds), want)
    repeated = (preds[..., 1:, :] == preds[..., :-1, :]).all(-1)
    ends_in_a_run = (want > 0) & (want < steps) & repeated[..., np.minimum(want, steps - 1) - 1]
    assert ends_in_a_run.any()  # a last touch copied along a run of a stopped sample
    assert (want == 0).any() and ((want > 0) & (want < steps)).any() and (want == steps).any()
    # The plan's other sizes of batch: one sample, and a flat (n, T, 5) batch.
    np.testing.assert_array_equal(any_time_steps_read_b(plan, preds[0, 0]), want[0, 0])
    np.testing.assert_array_equal(any_time_steps_read_b(plan, preds.reshape(-1, steps, 5)), want.ravel())


def test_tolerance_constant_is_small_but_positive():
    assert 0 < TOUCH_TOLERANCE_M < 1e-3


# -- heights ------------------------------------------------------------------------------------


def test_boxes_vertically_apart_do_not_overlap():
    """A car under a bridge: the same box in plan, 5 m apart in height, is no overlap; within the
    clearance (a car beside a truck on one road) it still is, and NaN heights are 2-D."""
    from p4p_sumo.geometry import VERTICAL_CLEARANCE_M, vertically_apart

    box = np.array([10.0, 20.0, 0.3, 4.5, 2.0])
    assert boxes_overlap(box, box)
    assert not boxes_overlap(box, box, z_a=5.0, z_b=0.0)
    assert boxes_overlap(box, box, z_a=VERTICAL_CLEARANCE_M, z_b=0.0)
    assert boxes_overlap(box, box, z_a=np.nan, z_b=0.0)
    np.testing.assert_array_equal(vertically_apart([0.0, 1.6, np.nan], 0.0), [False, True, False])


def test_trajectory_overlaps_ignore_steps_on_another_level():
    """Two cars whose paths cross in plan, one on a bridge: no same-time hit, no any-time
    crossing; on one level both are found, at the same steps as without heights."""
    from p4p_sumo.geometry import trajectories_overlap_any_time, trajectories_overlap_same_time

    t = np.arange(40) * 0.1
    a = np.stack([-20 + 10 * t, np.zeros_like(t), np.zeros_like(t), np.full_like(t, 4.5), np.full_like(t, 2.0)], -1)
    b = np.stack([np.zeros_like(t), -20 + 10 * t, np.full_like(t, np.pi / 2), np.full_like(t, 4.5),
                  np.full_like(t, 2.0)], -1)
    flat_same = trajectories_overlap_same_time(a, b)
    flat_any = trajectories_overlap_any_time(a, b)
    assert flat_same.overlap and flat_any.overlap
    low, high = np.zeros(40), np.full(40, 5.5)
    assert not trajectories_overlap_same_time(a, b, z_a=low, z_b=high).overlap
    assert not trajectories_overlap_any_time(a, b, z_a=low, z_b=high).overlap
    same = trajectories_overlap_same_time(a, b, z_a=low, z_b=low + 0.3)
    assert same.overlap and same.first_step == flat_same.first_step
    both = trajectories_overlap_any_time(a[None], np.stack([b, b]), z_a=low, z_b=np.stack([high, low]))
    np.testing.assert_array_equal(both.overlap, [False, True])


# ---------------------------------------------------------------- exact prefilters (fast paths)


def test_axis_prefilter_rejects_only_pairs_the_box_test_calls_apart():
    """``_separated_on_axes_of_a`` drops a pair before the box test in the any-time test; it must
    never drop one that ``boxes_overlap`` calls overlapping. Random pairs, pairs placed just
    inside, at and just beyond the bound on each of a's axes, and far from the origin (map
    coordinates), in every orientation."""
    from p4p_sumo.geometry import _half_diagonal_m, _separated_on_axes_of_a

    rng = np.random.default_rng(21)
    n = 20000
    a = random_boxes(rng, n, spread=4.0)
    b = random_boxes(rng, n, spread=4.0)
    # Half the b boxes sit at a's half-size + b's half-diagonal along one of a's axes, +-1 mm.
    cos_a, sin_a = np.cos(a[:, 2]), np.sin(a[:, 2])
    along = rng.random(n) < 0.5
    dist = np.where(along, 0.5 * a[:, 3], 0.5 * a[:, 4]) + _half_diagonal_m(b) + rng.uniform(-2e-3, 2e-3, n)
    sign = rng.choice([-1.0, 1.0], n)
    ux = np.where(along, cos_a, -sin_a) * sign
    uy = np.where(along, sin_a, cos_a) * sign
    edge = rng.random(n) < 0.5
    b[edge, 0] = a[edge, 0] + dist[edge] * ux[edge]
    b[edge, 1] = a[edge, 1] + dist[edge] * uy[edge]
    for offset in (0.0, 4.0e5):  # a local frame and UTM-sized coordinates
        a_o, b_o = a.copy(), b.copy()
        a_o[:, :2] += offset
        b_o[:, :2] += offset
        rejected = _separated_on_axes_of_a(a_o, np.cos(a_o[:, 2]), np.sin(a_o[:, 2]), b_o, _half_diagonal_m(b_o))
        overlap = boxes_overlap(a_o, b_o)
        assert not (rejected & overlap).any()
        assert 0.2 < rejected.mean() < 0.9  # it does drop pairs, and not everything
        # Where it rejects, the exact penetration is at least the margin below zero.
        assert (boxes_penetration_m(a_o, b_o)[rejected] < -1e-3 + 1e-9).all()
    nan_box = np.full((1, 5), np.nan)
    assert not _separated_on_axes_of_a(nan_box, np.cos(nan_box[:, 2]), np.sin(nan_box[:, 2]), box(0, 0)[None],
                                       np.array([1.0]))[0]


def test_trajectory_bounding_boxes_match_a_loop_over_valid_steps():
    from p4p_sumo.geometry import _half_diagonal_m, _trajectory_aabb

    rng = np.random.default_rng(23)
    boxes = make_boxes(rng.uniform(-4e5, 4e5, (12, 9)), rng.uniform(-50, 50, (12, 9)), 0.3, 4.5, 2.0)
    valid = rng.random((12, 9)) > 0.3
    valid[2] = False  # no valid step: an empty box (min > max)
    radius = _half_diagonal_m(boxes)
    got = _trajectory_aabb(boxes, valid, radius)
    for n in range(12):
        x, y, r = boxes[n, valid[n], 0], boxes[n, valid[n], 1], radius[n, valid[n]]
        want = [np.inf, np.inf, -np.inf, -np.inf] if not valid[n].any() else [
            (x - r).min(), (y - r).min(), (x + r).max(), (y + r).max()]
        np.testing.assert_array_equal(got[n], want)
    assert _trajectory_aabb(boxes[:, :0], valid[:, :0], radius[:, :0]).shape == (12, 4)


@pytest.mark.parametrize("ta, tb", [(80, 80), (13, 21), (5, 9)])
def test_near_step_pairs_are_the_taking_part_pairs_the_axis_test_keeps(ta, tb):
    """The any-time test's broad phase (blocks of steps, a's steps against b's block rectangles,
    then b's circle on a's axes over each near block pair's dense product) gives the taking-part
    step pairs that the axis test alone keeps, each once (in block order; the caller's answers do
    not depend on it), less only pairs the exact test calls apart: every overlapping pair is
    there. Horizons that are no whole number of blocks, rows read at an offset into the flat
    frames, a circle that touches a's box to within the tolerance far from the origin, pairs with
    no step taking part, and enough block pairs for the block rectangles' filter."""
    from p4p_sumo.geometry import (
        _BLOCK_FILTER_MIN_PAIRS, TOUCH_TOLERANCE_M, _REJECT_MARGIN_M, _AxisFrames, _apart_on_axes_of_a,
        _half_diagonal_m, _meeting_blocks, _near_step_pairs)

    rng = np.random.default_rng(31)
    n = 40
    a = make_boxes(4e4 + rng.uniform(0, 60, (n, ta)), rng.uniform(0, 20, (n, ta)), rng.uniform(-3, 3, (n, ta)), 4.5, 2.0)
    b = make_boxes(4e4 + rng.uniform(0, 60, (n, tb)), rng.uniform(0, 20, (n, tb)), rng.uniform(-3, 3, (n, tb)), 4.0, 1.8)
    ra, rb = _half_diagonal_m(a), _half_diagonal_m(b)
    # Pair 0: b's step 1 circle just within the tolerance of a's step 0 box along a's length.
    a[0, 0, 2] = 0.0
    b[0, 1, :2] = a[0, 0, :2] + [2.25 + rb[0, 1] + 0.5 * TOUCH_TOLERANCE_M, 0.0]
    steps_a, steps_b = rng.random((n, ta)) < 0.6, rng.random((n, tb)) < 0.6
    steps_a[0, 0] = steps_b[0, 1] = True
    steps_a[3] = False
    # The frames of 3 leading rows nobody reads, then the pairs' rows.
    a_rows = np.vstack([np.zeros((3 * ta, 5)), a.reshape(-1, 5)])
    b_rows = np.vstack([np.zeros((3 * tb, 5)), b.reshape(-1, 5)])
    frames = _AxisFrames(ax=a_rows[:, 0].copy(), ay=a_rows[:, 1].copy(), cos_a=np.cos(a_rows[:, 2]),
                         sin_a=np.sin(a_rows[:, 2]), half_length_a_m=0.5 * a_rows[:, 3], half_width_a_m=0.5 * a_rows[:, 4],
                         bx=b_rows[:, 0].copy(), by=b_rows[:, 1].copy(), radius_b_m=_half_diagonal_m(b_rows))
    rows_a, rows_b = (3 + np.arange(n)) * ta, (3 + np.arange(n)) * tb
    got = _near_step_pairs(a, ra, steps_a, b, rb, steps_b, np.sqrt(TOUCH_TOLERANCE_M) + _REJECT_MARGIN_M,
                           frames, rows_a, rows_b, TOUCH_TOLERANCE_M)

    p, i, j = np.nonzero(steps_a[:, :, None] & steps_b[:, None, :])  # the dense product, sorted
    fa, fb = rows_a[p] + i, rows_b[p] + j
    f = frames
    apart = _apart_on_axes_of_a(f.bx[fb] - f.ax[fa], f.by[fb] - f.ay[fa], f.cos_a[fa], f.sin_a[fa],
                                f.half_length_a_m[fa], f.half_width_a_m[fa], f.radius_b_m[fb], TOUCH_TOLERANCE_M)
    want = np.stack([p[~apart], i[~apart], j[~apart]], axis=1)
    got = np.stack(got, axis=1)
    got_set, want_set = set(map(tuple, got.tolist())), set(map(tuple, want.tolist()))
    assert len(got_set) == len(got) and got_set <= want_set
    hit = boxes_overlap(a[want[:, 0], want[:, 1]], b[want[:, 0], want[:, 2]])
    assert set(map(tuple, want[hit].tolist())) <= got_set  # the filters leave out no overlapping pair
    assert (0, 0, 1) in got_set
    assert 0 < len(want) < len(p)  # the axis test rejects most random pairs, not all
    if ta == 80:  # enough block pairs for the rectangles: they put more apart than the circles
        margin = np.sqrt(TOUCH_TOLERANCE_M) + _REJECT_MARGIN_M
        assert _meeting_blocks(a, ra, steps_a, b, rb, steps_b, margin).sum() >= _BLOCK_FILTER_MIN_PAIRS
        assert len(got) < len(want)


def test_box_on_axes_prefilter_never_rejects_a_hit_and_rejects_the_lane_beside():
    """The any-time test's filter before its exact test (b as its own box on a's axes) rejects
    no pair that ``boxes_overlap`` calls a hit, to the bit: boxes touching to within the
    tolerance on either side of it, far from the origin, at every relative heading, NaN boxes;
    and it rejects the pairs a bounding circle cannot: a car level with the plan on the lane
    beside (3.5 m apart, its circle 2.6 m)."""
    from p4p_sumo.geometry import TOUCH_TOLERANCE_M, _apart_on_axes_of_a, _apart_on_axes_of_a_as_boxes, _half_diagonal_m

    rng = np.random.default_rng(41)
    n = 4000
    a = make_boxes(4e4 + rng.uniform(0, 30, n), 1e3 + rng.uniform(0, 30, n), rng.uniform(-np.pi, np.pi, n),
                   rng.uniform(3.5, 5.5, n), rng.uniform(1.6, 2.2, n))
    b = make_boxes(4e4 + rng.uniform(0, 30, n), 1e3 + rng.uniform(0, 30, n), rng.uniform(-np.pi, np.pi, n),
                   rng.uniform(3.5, 5.5, n), rng.uniform(1.6, 2.2, n))
    # Side by side along a's width, touching to within +-2 tolerances (parallel or reversed).
    side = slice(0, 1000)
    gap = 0.5 * (a[side, 4] + b[side, 4]) + rng.choice([-2, -0.5, 0.5, 2], 1000) * TOUCH_TOLERANCE_M
    b[side, 2] = a[side, 2] + rng.choice([0.0, np.pi], 1000)
    b[side, 0] = a[side, 0] - np.sin(a[side, 2]) * gap
    b[side, 1] = a[side, 1] + np.cos(a[side, 2]) * gap
    # On the lane beside: 3.5 m across, level with it (within 2 m along).
    beside = slice(1000, 2000)
    along = rng.uniform(-2, 2, 1000)
    a[beside, 3:], b[beside, 3:] = (4.5, 2.0), (4.8, 1.9)  # its circle (2.6 m) spans the gap
    b[beside, 2] = a[beside, 2] + rng.normal(0, 0.05, 1000)
    b[beside, 0] = a[beside, 0] + np.cos(a[beside, 2]) * along - np.sin(a[beside, 2]) * 3.5
    b[beside, 1] = a[beside, 1] + np.sin(a[beside, 2]) * along + np.cos(a[beside, 2]) * 3.5
    b[2000:2010] = np.nan
    a[2010:2020, 2] = np.nan
    dx, dy, cos_a, sin_a = b[:, 0] - a[:, 0], b[:, 1] - a[:, 1], np.cos(a[:, 2]), np.sin(a[:, 2])
    for tolerance in (TOUCH_TOLERANCE_M, 0.0, 0.05, -0.05):
        hits = boxes_overlap(a, b, tolerance)
        apart = _apart_on_axes_of_a_as_boxes(dx, dy, cos_a, sin_a, 0.5 * a[:, 3], 0.5 * a[:, 4], b, tolerance)
        assert 0 < hits.sum() < n and not (apart & hits).any()
        assert apart[beside].all() and not apart[2000:2020].any()
    assert boxes_overlap(a[side], b[side]).sum() not in (0, 1000)  # both sides of the tolerance
    circle_apart = _apart_on_axes_of_a(dx, dy, cos_a, sin_a, 0.5 * a[:, 3], 0.5 * a[:, 4], _half_diagonal_m(b))
    assert not circle_apart[beside].any()  # the circle lets them all through


def test_any_time_tests_only_the_hits_that_decide(monkeypatch):
    """Cars queued ahead on the plan's lane, standing and creeping: their samples overlap the
    plan at every step pair of a wide band, and the exact test runs only where its answer can
    change the result (round one's nearest pair per step, then what those hits leave open):
    every output is the exhaustive test's, from well under half the hits' box tests."""
    import p4p_sumo.geometry as geometry

    rng = np.random.default_rng(47)
    steps = 40
    plan = make_boxes(np.minimum(np.arange(steps) * 1.5, 45.0), 0.0, 0.0, 4.5, 2.0)  # drives on, then waits
    n, k = 8, 6
    x = 8.0 + 6.0 * np.arange(n)[:, None, None] + rng.uniform(0, 0.3, (n, k, 1)) * np.arange(steps)
    preds = make_boxes(x, rng.normal(0, 0.2, (n, k, 1)), rng.normal(0, 0.03, (n, k, 1)), 4.5, 1.9)
    valid = rng.random((n, k, steps)) > 0.05
    tested = []
    exact = geometry.boxes_overlap

    def counted(a, b, tolerance_m=TOUCH_TOLERANCE_M, **kwargs):
        tested.append(len(a))
        return exact(a, b, tolerance_m, **kwargs)

    monkeypatch.setattr(geometry, "boxes_overlap", counted)
    res = trajectories_overlap_any_time(plan, preds, None, valid)
    monkeypatch.setattr(geometry, "boxes_overlap", exact)
    _any_time_brute_force(plan, preds, valid, res)
    hits = (boxes_overlap(plan[:, None], preds[..., None, :, :]) & valid[..., None, :]).sum()
    assert res.overlap.sum() > n * k // 2 and sum(tested) < 0.5 * hits


def test_block_rectangle_filter_rejects_only_a_steps_apart_from_every_box_of_the_block():
    """The any-time test's a-step-against-b-block filter (``_apart_from_block_rectangle_on_axes_of_a``
    on ``_block_rectangles``) puts an a step apart from a block of b's steps only where every
    taking-part step pair of it is apart in the exact test, and on one of a's own axes by more
    than the margin: random blocks far from the origin at all headings (b turning inside its
    block), a b box touching a's box to within the tolerance, blocks with steps not taking part.
    And it rejects the a steps of a plan passing a queue on the lane beside it, 3.5 m across on a
    lane at 40 degrees to the map's axes: boxes 1.9 m wide, where the map-axis rectangle around
    the queue's bounding circles (round 8's filter) reaches over the plan's boxes."""
    from p4p_sumo.geometry import (
        _REJECT_MARGIN_M, TOUCH_TOLERANCE_M, _apart_from_block_rectangle_on_axes_of_a, _AxisFrames,
        _block_bounds, _block_rectangles, _box_sat_penetration_m, _half_diagonal_m)

    rng = np.random.default_rng(53)
    q = 3000
    a = make_boxes(4e4 + rng.uniform(0, 40, (q, 8)), 2e3 + rng.uniform(0, 40, (q, 8)), rng.uniform(-np.pi, np.pi, (q, 8)),
                   4.8, 2.0)
    centre = rng.uniform(0, 40, (q, 1, 2))
    heading = rng.uniform(-np.pi, np.pi, (q, 1))
    along = np.arange(8) * rng.uniform(0, 1.5, (q, 1))  # a sample driving, or standing
    b = make_boxes(4e4 + centre[..., 0] + along * np.cos(heading), 2e3 + centre[..., 1] + along * np.sin(heading),
                   heading + np.cumsum(rng.normal(0, 0.1, (q, 8)), axis=1), 4.5, 1.9)
    # The last 1000 blocks: a plan at 40 degrees level with a queue on the lane beside, 3.5 m across.
    beside = slice(2000, 3000)
    lane = np.deg2rad(40.0)
    a[beside, :, 2] = lane
    a[beside, :, 0] = 4e4 + np.arange(8) * 1.0 * np.cos(lane)
    a[beside, :, 1] = 2e3 + np.arange(8) * 1.0 * np.sin(lane)
    b[beside, :, 2] = lane
    offset = rng.uniform(-4, 4, (1000, 1)) + np.arange(8) * 0.3
    b[beside, :, 0] = a[beside, :1, 0] + offset * np.cos(lane) - 3.5 * np.sin(lane)
    b[beside, :, 1] = a[beside, :1, 1] + offset * np.sin(lane) + 3.5 * np.cos(lane)
    # Block 0: b's step 3 box overlapping a's step 5 box by twice the tolerance across a's width.
    b[0, 3, 2] = a[0, 5, 2]
    b[0, 3, :2] = a[0, 5, :2] + (1.0 + 0.95 - 2.0 * TOUCH_TOLERANCE_M) * np.array([-np.sin(a[0, 5, 2]),
                                                                                  np.cos(a[0, 5, 2])])
    steps_b = rng.random((q, 8)) < 0.8
    steps_b[0, 3] = True
    a_rows = a.reshape(-1, 5)
    frames = _AxisFrames(ax=a_rows[:, 0].copy(), ay=a_rows[:, 1].copy(), cos_a=np.cos(a_rows[:, 2]),
                         sin_a=np.sin(a_rows[:, 2]), half_length_a_m=0.5 * a_rows[:, 3], half_width_a_m=0.5 * a_rows[:, 4],
                         bx=None, by=None, radius_b_m=None)
    rects = _block_rectangles(b, steps_b)[:, 0]  # (q, 6): one block each
    used = np.arange(q) % 3 == 0  # only some blocks worked out: the same rectangles, NaN elsewhere
    some = _block_rectangles(b, steps_b, used[:, None])[:, 0]
    np.testing.assert_array_equal(some[used], rects[used])
    assert np.isnan(some[~used]).all()
    rejected = _apart_from_block_rectangle_on_axes_of_a(rects, frames, np.arange(q) * 8, np.zeros(q, dtype=np.int64),
                                                        8, TOUCH_TOLERANCE_M)
    # Every (a step, b step) of each block: the SAT's overlap on a's two axes alone.
    pa, pb = a[:, :, None], b[:, None, :]
    dx, dy = pb[..., 0] - pa[..., 0], pb[..., 1] - pa[..., 1]
    ca, sa, cb, sb = np.cos(pa[..., 2]), np.sin(pa[..., 2]), np.cos(pb[..., 2]), np.sin(pb[..., 2])
    cos_d, sin_d = np.abs(ca * cb + sa * sb), np.abs(sb * ca - cb * sa)
    on_a_axes = np.minimum(
        0.5 * pa[..., 3] + 0.5 * pb[..., 3] * cos_d + 0.5 * pb[..., 4] * sin_d - np.abs(dx * ca + dy * sa),
        0.5 * pa[..., 4] + 0.5 * pb[..., 3] * sin_d + 0.5 * pb[..., 4] * cos_d - np.abs(dy * ca - dx * sa))
    taking_part = np.broadcast_to(steps_b[:, None, :], on_a_axes.shape)
    nearest = np.where(taking_part, on_a_axes, -np.inf).max(axis=2)  # (q, 8): the nearest b box on a's axes
    assert (nearest[rejected] < -_REJECT_MARGIN_M).all()
    exact = _box_sat_penetration_m(pa, pb, None) > TOUCH_TOLERANCE_M
    assert not (rejected[:, :, None] & exact & taking_part).any()
    assert exact[0, 5, 3] and not rejected[0, 5]
    assert rejected[beside].all()  # the lane beside: every a step
    assert 0.0 < rejected[:2000].mean() < 1.0
    # Round 8's rectangle (the map-axis bounds of the queue's circles) reaches a's boxes: across
    # the 40-degree lane it is wider than the gap.
    bounds = _block_bounds(b[beside], _half_diagonal_m(b[beside]), steps_b[beside])[:, 0]
    x_lo, x_hi = bounds[:, 0], -bounds[:, 2]
    y_lo, y_hi = bounds[:, 1], -bounds[:, 3]
    a_x, a_y = a[beside, :, 0], a[beside, :, 1]
    assert ((x_lo[:, None] < a_x) & (a_x < x_hi[:, None]) & (y_lo[:, None] < a_y) & (a_y < y_hi[:, None])).any()


@pytest.mark.parametrize("t", [1, 3, 8, 13, 80])
def test_block_bounds_are_each_blocks_circle_extremes_over_its_taking_part_steps(t):
    """``_block_bounds`` (xmin, ymin, -xmax, -ymax of each block's step circles, +inf where no
    step of a block takes part) against the plain per-block minimum: horizons of one step (a box
    against a path), part of a block, whole blocks; coordinates far from the origin."""
    from p4p_sumo.geometry import _BLOCK_STEPS, _block_bounds, _half_diagonal_m

    rng = np.random.default_rng(t)
    n = 9
    boxes = make_boxes(4e4 + rng.uniform(0, 50, (n, t)), 2e3 + rng.uniform(0, 50, (n, t)), rng.uniform(-3, 3, (n, t)),
                       rng.uniform(3, 6, (n, t)), 2.0)
    radius = _half_diagonal_m(boxes)
    steps = rng.random((n, t)) < 0.6
    steps[0] = False  # a pair with no step taking part
    got = _block_bounds(boxes, radius, steps)
    blocks = -(-t // _BLOCK_STEPS)
    assert got.shape == (n, blocks, 4)
    x, y = boxes[..., 0], boxes[..., 1]
    for k in range(blocks):
        cols = slice(k * _BLOCK_STEPS, (k + 1) * _BLOCK_STEPS)
        part = steps[:, cols]
        for column, ends in enumerate((x - radius, y - radius, -(x + radius), -(y + radius))):
            want = np.where(part, ends[:, cols], np.inf).min(axis=1)
            np.testing.assert_array_equal(got[:, k, column], want)
    assert np.isinf(got[0]).all()


def test_chunk_rows_are_the_rows_asked_for_copied_only_where_needed():
    """``_rows_of`` (each side's trajectories of a chunk of the any-time test's pairs) gives
    ``values[rows]`` in every case: one trajectory against many (a broadcast view, no copy),
    every pair in order (the array itself), a subset or a broadcast batch (a copy)."""
    from p4p_sumo.geometry import _rows_of

    values = np.arange(4 * 3 * 5, dtype=np.float64).reshape(4, 3, 5)
    one = values[:1]
    cases = [(one, np.zeros(6, dtype=np.int64), False), (values, np.arange(4), True),
             (values, np.array([0, 2, 3]), False), (values, np.array([0, 1, 2, 3, 0, 1, 2, 3]), False)]
    for side, rows, every_pair in cases:
        got = _rows_of(side, rows, every_pair)
        np.testing.assert_array_equal(got, side[rows])
    assert np.shares_memory(_rows_of(one, np.zeros(6, dtype=np.int64), False), one)
    assert _rows_of(values, np.arange(4), True) is values
