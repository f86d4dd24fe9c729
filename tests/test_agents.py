"""The agent-policy contract: the AgentInput record, and the box sizes agents are given."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.agents import AgentInput
from p4p_sumo.scenario import STATE_DIM, StateColumn, Tracks, agent_sizes
from p4p_sumo.trajectory import HORIZON_STEPS, TRAJ_DIM


def _input(step=11, tracks=3, steps=91, plan_steps=HORIZON_STEPS):
    return AgentInput(step, np.zeros((tracks, steps, STATE_DIM)), np.zeros((tracks, steps), dtype=bool),
                      np.zeros((plan_steps, TRAJ_DIM)))


def test_agent_input_validates_its_shapes():
    _input().validate()
    with pytest.raises(ValueError, match="step"):
        _input(step=0).validate()
    with pytest.raises(ValueError, match="step"):
        _input(step=91).validate()
    with pytest.raises(ValueError, match="ego_plan"):
        _input(plan_steps=10).validate()
    bad = AgentInput(11, np.zeros((3, 91, STATE_DIM)), np.zeros((2, 91), dtype=bool), np.zeros((HORIZON_STEPS, TRAJ_DIM)))
    with pytest.raises(ValueError, match="realised"):
        bad.validate()


@pytest.mark.filterwarnings("ignore:All-NaN slice")  # the track without a valid box
def test_agent_sizes_are_the_median_logged_box():
    states = np.full((2, 3, STATE_DIM), np.nan)
    valid = np.array([[True, True, True], [False, False, False]])
    states[0, :, StateColumn.LENGTH] = [4.0, 5.0, 9.0]
    states[0, :, StateColumn.WIDTH] = [1.8, 1.9, 2.5]
    tracks = Tracks(np.array([1, 2]), np.array([1, 1], dtype=np.int8), states, valid)
    lengths, widths = agent_sizes(tracks)
    assert lengths.tolist() == [5.0, 4.5] and widths.tolist() == [1.9, 2.0]  # no valid box: 4.5 x 2.0
