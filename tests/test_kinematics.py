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
