"""The agent-policy protocol: who moves the non-ego agents each step.

A policy sees the run so far (every agent's realised states, as read back from SUMO) and the
ego's plan for this step, and returns where each agent is after the step. Rows are aligned with
the scenario's tracks; the ego's row is ignored. ``log`` replays the log; the reactive
(InterSim-style) and SUMO-native policies implement the same two methods.
"""

from __future__ import annotations

import abc
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from p4p_sumo.scenario import STATE_DIM, Scenario
from p4p_sumo.sumo.lane_graph import SumoLaneGraph


@dataclass(frozen=True)
class AgentPolicyContext:
    scenario: Scenario
    lane_graph: SumoLaneGraph
    ego_index: int
    seed: int
    #: Tracks the converter map-matched to a connected route (None: unknown, assume all).
    matched_track_ids: frozenset[int] | None = None
    #: step -> {tls id: SUMO link states} (the WOMD signal states of that step).
    signal_states: Callable[[int], dict[str, str]] | None = None


@dataclass(frozen=True)
class AgentTargets:
    """States of every track after the step (``StateColumn`` layout); ``valid[a]`` False means
    the agent is not in the world at that step (it is taken out of SUMO).

    ``sumo_driven[a]`` True hands agent ``a`` to SUMO's own models for this step: it is not
    placed (``states[a]`` is only used to insert it when it is not in SUMO yet).
    """

    states: np.ndarray  # (A, STATE_DIM)
    valid: np.ndarray  # (A,) bool
    sumo_driven: np.ndarray | None = None  # (A,) bool; None = nobody

    def validate(self, num_tracks: int) -> None:
        if self.states.shape != (num_tracks, STATE_DIM) or self.valid.shape != (num_tracks,):
            raise ValueError("agent targets must be (tracks, STATE_DIM) and (tracks,)")
        if self.sumo_driven is not None and self.sumo_driven.shape != (num_tracks,):
            raise ValueError("agent targets: sumo_driven must be (tracks,)")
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
