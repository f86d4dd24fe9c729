"""Layouts of the arrays the closed loop passes around, named once (trajdata-style).

- Observed states (history read back from SUMO, logged tracks) use the scenario layout
  ``p4p_sumo.scenario.StateColumn`` (x, y, z, length, width, height, heading, vx, vy).
- Predicted samples and plans use ``TrajColumn`` (x, y, heading, speed): the box size is a
  property of the agent, not of a time step.
- Boxes for overlap checks are ``p4p_sumo.geometry.BoxColumn`` (x, y, heading, length, width);
  ``trajectory_boxes`` turns a trajectory into boxes, ``geometry.boxes_from_states`` a state.
"""

from __future__ import annotations

import enum

import numpy as np

from p4p_sumo.scenario import STEP_S, WOMD_CURRENT_TIME_INDEX, WOMD_NUM_STEPS

HISTORY_STEPS = WOMD_CURRENT_TIME_INDEX + 1  # 11: 1.1 s of observed history (steps t-10..t)
HORIZON_STEPS = WOMD_NUM_STEPS - HISTORY_STEPS  # 80: 8 s predicted / planned
NUM_SAMPLES = 6  # K ranked samples per agent; sample 0 is top-1
#: Seconds from now of each row of a sample or plan (0.1 .. 8.0 s).
HORIZON_TIMES_S = STEP_S * np.arange(1, HORIZON_STEPS + 1)


class TrajColumn(enum.IntEnum):
    """Column of a predicted sample or plan ``(..., steps, TRAJ_DIM)``."""

    X = 0  # box centre x, m
    Y = 1  # box centre y, m
    HEADING = 2  # rad, CCW from +x, [-pi, pi)
    SPEED = 3  # m/s along the heading


TRAJ_DIM = len(TrajColumn)


def trajectory_boxes(traj: np.ndarray, length_m: np.ndarray | float, width_m: np.ndarray | float) -> np.ndarray:
    """``(..., T, TRAJ_DIM)`` trajectories -> ``(..., T, 5)`` boxes (x, y, heading, length, width).

    ``length_m`` / ``width_m`` broadcast against the leading dimensions (one per trajectory).
    """
    traj = np.asarray(traj)
    # Filled column by column (sizes broadcast on assignment): one pass, no per-step copies of
    # the sizes (the loop turns 100 agents x 6 samples x 80 steps into boxes every step).
    boxes = np.empty(traj.shape[:-1] + (5,), dtype=np.result_type(traj.dtype, np.float64))
    boxes[..., :2] = traj[..., TrajColumn.X : TrajColumn.Y + 1]
    boxes[..., 2] = traj[..., TrajColumn.HEADING]
    for column, size in ((3, length_m), (4, width_m)):
        size = np.asarray(size, dtype=np.float64)
        boxes[..., column] = size[..., None] if size.ndim else size
    return boxes

