"""The kinematics module: paths driven by speed profiles, and plan rows as states."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.kinematics import (
    Path,
    constant_speed_profile,
    state_from_plan_row,
    trajectory_along,
)
from p4p_sumo.scenario import STATE_DIM, STEP_S, StateColumn
from p4p_sumo.trajectory import HORIZON_STEPS, TRAJ_DIM, TrajColumn

# An L: 10 m east, then 10 m north.
CORNER = Path.from_points(np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]), 5.0)


def test_constant_speed_stops_at_the_end_of_the_path():
    s = constant_speed_profile(5.0, 12.0)
    assert s.shape == (HORIZON_STEPS,)
    assert s[0] == pytest.approx(5.0 * STEP_S) and s[-1] == 12.0
    assert constant_speed_profile(np.array([1.0, 2.0]), 100.0).shape == (2, HORIZON_STEPS)


def test_trajectory_along_a_corner():
    s = np.array([[5.0, 9.99, 15.0]])
    traj = trajectory_along(CORNER, s, 3.0)
    assert traj.shape == (1, 3, TRAJ_DIM)
    assert np.allclose(traj[0, :, :2], [[5.0, 0.0], [10.0, 0.0], [10.0, 5.0]], atol=0.02)
    # The heading is the path's just ahead: 1 cm before the corner, it already points north.
    assert np.allclose(traj[0, :, TrajColumn.HEADING], [0.0, np.pi / 2, np.pi / 2])
    assert np.all(traj[..., TrajColumn.SPEED] == 3.0)


def test_trajectory_along_wraps_the_heading_to_the_layout():
    west = Path.from_points(np.array([[0.0, 0.0], [-10.0, 0.0]]), 5.0)
    assert trajectory_along(west, np.array([1.0]), 1.0)[0, TrajColumn.HEADING] == pytest.approx(-np.pi)
    assert trajectory_along(west, np.array([1.0]), 1.0, wrap_heading=False)[0, TrajColumn.HEADING] == pytest.approx(np.pi)


def test_a_single_point_path_keeps_the_given_heading():
    point = Path.from_points(np.array([[3.0, 4.0], [3.0, 4.0]]), 0.0)
    traj = trajectory_along(point, np.zeros(4), 0.0, heading_on_point_rad=1.0)
    assert np.all(traj[:, :2] == [3.0, 4.0]) and np.all(traj[:, TrajColumn.HEADING] == 1.0)


def test_state_from_plan_row():
    row = np.array([1.0, 2.0, np.pi / 2, 4.0])
    state = state_from_plan_row(row, 4.5, 2.0)
    assert state.shape == (STATE_DIM,)
    assert state[StateColumn.X] == 1.0 and state[StateColumn.Y] == 2.0 and state[StateColumn.HEADING] == np.pi / 2
    assert state[StateColumn.VX] == pytest.approx(0.0) and state[StateColumn.VY] == pytest.approx(4.0)
    assert state[StateColumn.LENGTH] == 4.5 and state[StateColumn.WIDTH] == 2.0
    assert state[StateColumn.Z] == 0.0 and state[StateColumn.HEIGHT] == 0.0


def test_a_single_point_path_without_a_heading_is_refused():
    point = Path.from_points(np.array([[3.0, 4.0], [3.0, 4.0]]), 0.0)
    with pytest.raises(ValueError, match="heading_on_point_rad"):
        trajectory_along(point, np.zeros(4), 0.0)


def _join_reference(position, heading_rad, lane_path, join_s_m):
    """``join_with_bezier`` as it was built before the curve was shared (the reference)."""
    from p4p_sumo.kinematics import cubic_bezier

    p1 = np.asarray(position, dtype=np.float64)
    p4 = lane_path.xy_at(np.array(join_s_m))
    d = float(np.hypot(*(p4 - p1)))
    lane_dir = lane_path.heading_at(np.array(join_s_m))
    p2 = p1 + min(7.0, d / 2.0) * np.array([np.cos(heading_rad), np.sin(heading_rad)])
    p3 = p4 - (d / 4.0) * np.array([np.cos(lane_dir), np.sin(lane_dir)])
    curve = cubic_bezier(p1, p2, p3, p4)
    rest = lane_path.sub_path(join_s_m)
    limit0 = float(lane_path.speed_limit_at(np.array(join_s_m)))
    points = np.vstack([curve, rest.points[1:]])
    limits = np.concatenate([np.full(len(curve), limit0), rest.speed_limit_mps[1:]])
    return Path.from_points(points, limits)


def test_routes_joined_on_their_shared_first_lane_share_one_curve_to_the_bit(monkeypatch):
    """An agent's routes out of one start lane (straight, left, right after 12 m; one that bends
    at 3 m, before the join) joined 6 m ahead: the paths are the reference construction's bit
    for bit, and the curve is built once for the three that agree up to the join."""
    from p4p_sumo import kinematics
    from p4p_sumo.kinematics import join_routes_with_bezier

    first = np.array([[0.0, 0.0], [4.0, 0.1], [12.0, 0.2]])
    lanes = [Path.from_points(np.vstack([first, tail]), np.r_[13.9, 13.9, 13.9, np.full(len(tail), 8.3)])
             for tail in ([[30.0, 0.3]], [[20.0, 8.0], [22.0, 20.0]], [[20.0, -8.0]])]
    lanes.append(Path.from_points(np.array([[0.0, 0.0], [3.0, 0.0], [5.0, 4.0], [9.0, 12.0]]), 13.9))
    position, heading = np.array([0.7, -1.3]), 0.35
    builds = []
    build_many = kinematics._BezierJoin.build_many.__func__
    monkeypatch.setattr(kinematics._BezierJoin, "build_many",
                        classmethod(lambda cls, *a: builds.extend(a[2]) or build_many(cls, *a)))
    joined = join_routes_with_bezier(position, heading, lanes, [6.0] * len(lanes))
    assert len(builds) == 2  # the three routes of the shared lane, and the one that bends before the join
    for lane, path in zip(lanes, joined):
        ref = _join_reference(position, heading, lane, 6.0)
        for got, want in ((path.points, ref.points), (path.s_m, ref.s_m), (path.speed_limit_mps, ref.speed_limit_mps)):
            assert got.tobytes() == want.tobytes()
    # One route alone, and a join at the lane's very end.
    for lane, join_s in ((lanes[1], 6.0), (lanes[0], lanes[0].length_m), (lanes[3], 0.0)):
        path, ref = kinematics.join_with_bezier(position, heading, lane, join_s), _join_reference(position, heading, lane, join_s)
        assert path.points.tobytes() == ref.points.tobytes() and path.s_m.tobytes() == ref.s_m.tobytes()


def test_path_from_points_measures_as_np_diff_and_cumsum_to_the_bit():
    """``Path.from_points`` (plain slices and an in-place cumsum) against the np.diff / hypot /
    concatenate construction it replaced, with repeated points dropped and every kind of limit."""
    rng = np.random.default_rng(7)
    for n in (1, 2, 3, 40):
        points = np.cumsum(rng.normal(size=(n, 2)) * 30.0, axis=0) + 5e3
        if n > 3:
            points[2] = points[1]  # a repeated point
        for limits in (13.9, 8, np.float64(2.5), rng.random(n), rng.random(1)):
            keep = np.concatenate([[True], np.hypot(*np.diff(points, axis=0).T) > 1e-6])
            kept = points[keep]
            want_s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(kept, axis=0).T))])
            want_limits = np.broadcast_to(np.asarray(limits, dtype=np.float64), (n,))[keep]
            path = Path.from_points(points, limits)
            assert path.points.tobytes() == kept.tobytes() and path.s_m.tobytes() == want_s.tobytes()
            assert path.speed_limit_mps.tobytes() == want_limits.tobytes()


def test_stop_profiles_are_stop_profile_of_each_row_to_the_bit():
    """The batch stop profile (the ``p4p`` re-timing's) against the scalar one row by row, byte
    for byte: standing, slow and fast agents, stop points ahead, at, and behind them (emergency),
    points too close for ordinary braking, both braking ceilings, a NaN speed and stop point."""
    from p4p_sumo.kinematics import AccelerationLimits, stop_profile, stop_profiles

    rng = np.random.default_rng(5)
    speeds = np.r_[0.0, -0.0, 1e-10, 0.3, 3.0, 12.0, 15.0, 30.0, np.nan, 8.0, rng.uniform(0, 25, 40)]
    stops = np.r_[5.0, 5.0, 5.0, 0.0, -2.0, 400.0, 1.0, 60.0, 10.0, np.nan, rng.uniform(-5, 120, 40)]
    for limits in (AccelerationLimits(0.0, 2.0, 4.0, 0.0), AccelerationLimits(1.0, 3.0, 6.0, 4.0)):
        for as_needed in (False, True):
            s, v = stop_profiles(speeds, stops, limits, steps=90, brake_as_needed=as_needed)
            assert s.shape == v.shape == (speeds.size, 90)
            for row in range(speeds.size):
                want_s, want_v, _ = stop_profile(speeds[row], stops[row], limits, steps=90, brake_as_needed=as_needed)
                assert s[row].tobytes() == want_s.tobytes() and v[row].tobytes() == want_v.tobytes(), row


def test_project_many_is_project_of_each_point_to_the_bit():
    """The queue test's batch: each point's (arc length, distance) are ``project``'s bits, on
    paths with short and long segments, points on vertices, beyond the ends and far away."""
    rng = np.random.default_rng(3)
    for trial in range(300):
        points = np.cumsum(rng.normal(size=(int(rng.integers(1, 40)), 2)) * rng.choice([0.01, 1.0, 30.0]), axis=0) + 1000.0
        path = Path.from_points(points, 1.0)
        xy = points.mean(axis=0) + rng.normal(size=(int(rng.integers(1, 9)), 2)) * 20.0
        xy[0] = path.points[int(rng.integers(0, len(path.points)))]
        s, d = path.project_many(xy)
        want = np.array([path.project(p) for p in xy])
        assert s.tobytes() == want[:, 0].tobytes() and d.tobytes() == want[:, 1].tobytes()
