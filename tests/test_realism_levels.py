"""Realism's agent-agent overlaps on maps with two road levels (issue 16): a car on a bridge over
another is no agent-agent collision, as it is none in the collision metric and the conflict
events; on one level, and on flat maps (no heights), the test is the 2-D one."""

from __future__ import annotations

import numpy as np
import shapely

from p4p_sumo.evaluation.realism import realism_figures
from p4p_sumo.scenario import STATE_DIM, ObjectType, StateColumn


def _run(bridge_z_m: float):
    """Ego (row 0) far away; agents 1 and 2 cross in plan at step 2 (agent 2 at ``bridge_z_m``),
    their logs 30 m apart."""
    steps = 4
    realised = np.zeros((3, steps, STATE_DIM))
    realised[..., StateColumn.LENGTH], realised[..., StateColumn.WIDTH] = 4.5, 2.0
    realised[..., StateColumn.HEIGHT] = 1.5
    realised[0, :, StateColumn.X] = 500.0
    realised[1, :, StateColumn.X] = np.arange(steps) * 2.0 - 4.0  # along x through the origin
    realised[2, :, StateColumn.Y] = np.arange(steps) * 2.0 - 4.0  # along y through the origin
    realised[2, :, StateColumn.HEADING] = np.pi / 2
    realised[:, :, StateColumn.Z] = 0.75
    realised[2, :, StateColumn.Z] += bridge_z_m
    logged = realised.copy()
    logged[2, :, StateColumn.X] += 30.0
    valid = np.ones((3, steps), dtype=bool)
    types = np.full(3, int(ObjectType.VEHICLE))
    area = shapely.box(-100, -100, 600, 100)
    return lambda heights: realism_figures(realised, valid, logged, valid, types, 0, 1, steps - 1, area,
                                           with_heights=heights)["agent_agent_collisions"]


def test_boxes_on_two_levels_do_not_collide_with_heights():
    figures = _run(bridge_z_m=6.0)
    assert figures(False) == 1  # 2-D: they "collide" under the bridge
    assert figures(True) == 0


def test_boxes_on_one_level_still_collide():
    figures = _run(bridge_z_m=0.0)
    assert figures(False) == figures(True) == 1
