"""The agent-policy protocol: who moves the non-ego agents each step.

A policy sees the run so far (every agent's realised states, as read back from SUMO) and the
ego's plan for this step, and returns where each agent is after the step. Rows are aligned with
the scenario's tracks; the ego's row is ignored. ``log`` replays the log; the reactive
(InterSim-style) and SUMO-native policies implement the same two methods.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass

import numpy as np

from converters.scenario import STATE_DIM, Scenario
from p4p_sumo.sumo_lane_graph import SumoLaneGraph


@dataclass(frozen=True)
class AgentPolicyContext:
    scenario: Scenario
    lane_graph: SumoLaneGraph
    ego_index: int
    seed: int


@dataclass(frozen=True)
class AgentTargets:
    """States of every track after the step (``StateColumn`` layout); ``valid[a]`` False means
    the agent is not in the world at that step (it is taken out of SUMO)."""

    states: np.ndarray  # (A, STATE_DIM)
    valid: np.ndarray  # (A,) bool

    def validate(self, num_tracks: int) -> None:
        if self.states.shape != (num_tracks, STATE_DIM) or self.valid.shape != (num_tracks,):
            raise ValueError("agent targets must be (tracks, STATE_DIM) and (tracks,)")
        if not np.isfinite(self.states[self.valid]).all():
            raise ValueError("agent targets: valid rows must be finite")


class AgentPolicy(abc.ABC):
    name: str = "unnamed"

    def initialize(self, context: AgentPolicyContext) -> None:
        self.context = context

    @abc.abstractmethod
    def compute_agent_states(
        self, step: int, realised: np.ndarray, realised_valid: np.ndarray, ego_plan: np.ndarray
    ) -> AgentTargets:
        """States at ``step`` for every track. ``realised`` ``(A, T, STATE_DIM)`` holds the run
        up to ``step - 1``; ``ego_plan`` ``(HORIZON_STEPS, TRAJ_DIM)`` the ego's plan from here."""
