"""The agent-policy protocol: who moves the non-ego agents each step.

A policy sees the run so far (every agent's realised states, as read back from SUMO) and the
ego's plan for this step (one ``AgentInput``, as a predictor gets one ``PredictionInput``), and
returns where each agent is after the step (``AgentTargets``). Rows are aligned with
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
from p4p_sumo.sumo.road_levels import RoadLevels
from p4p_sumo.trajectory import HORIZON_STEPS, TRAJ_DIM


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
    #: The map's road levels where roads cross on two (None: a flat map, overlaps are 2-D); the
    #: realised ``StateColumn.Z`` is then each box's followed height (docs/scenario.md).
    road_levels: RoadLevels | None = None


@dataclass(frozen=True)
class AgentInput:
    """One step's input to an agent policy: the run so far and the ego's plan from here."""

    step: int  # the step the returned states are for
    realised: np.ndarray  # (A, T, STATE_DIM) the run's states, rows = scenario tracks, filled up to step - 1
    realised_valid: np.ndarray  # (A, T) bool
    ego_plan: np.ndarray  # (HORIZON_STEPS, TRAJ_DIM) the ego's plan for steps step .. step+79

    def validate(self) -> None:
        if self.realised_valid.ndim != 2:
            raise ValueError(f"realised_valid must be (tracks, steps), not {self.realised_valid.shape}")
        a, t = self.realised_valid.shape
        if self.realised.shape != (a, t, STATE_DIM):
            raise ValueError(f"realised shape {self.realised.shape} != {(a, t, STATE_DIM)}")
        if not 1 <= self.step < t:
            raise ValueError(f"step {self.step} outside 1..{t - 1}: the states at step - 1 must be realised")
        if self.ego_plan.shape != (HORIZON_STEPS, TRAJ_DIM):
            raise ValueError(f"ego_plan shape {self.ego_plan.shape} != {(HORIZON_STEPS, TRAJ_DIM)}")


@dataclass(frozen=True)
class AgentTargets:
    """States of every track after the step (``StateColumn`` layout); ``valid[a]`` False means
    the agent is not in the world at that step (it is taken out of SUMO).

    ``sumo_driven[a]`` True hands agent ``a`` to SUMO's own models for this step: it is not
    placed (``states[a]`` is only used to insert it when it is not in SUMO yet).

    ``cut_off_by_ego[a]`` True: the policy judged that the ego has cut across agent ``a``'s path
    ahead while ``a`` had right of way (the reactive policy's surprise, docs/agents.md); a
    collision with it is then the ego's fault (``evaluation.metrics.classify_ego_collision``).
    """

    states: np.ndarray  # (A, STATE_DIM)
    valid: np.ndarray  # (A,) bool
    sumo_driven: np.ndarray | None = None  # (A,) bool; None = nobody
    cut_off_by_ego: np.ndarray | None = None  # (A,) bool; None = nobody

    def validate(self, num_tracks: int) -> None:
        if self.states.shape != (num_tracks, STATE_DIM) or self.valid.shape != (num_tracks,):
            raise ValueError("agent targets must be (tracks, STATE_DIM) and (tracks,)")
        if self.sumo_driven is not None and self.sumo_driven.shape != (num_tracks,):
            raise ValueError("agent targets: sumo_driven must be (tracks,)")
        if self.cut_off_by_ego is not None and self.cut_off_by_ego.shape != (num_tracks,):
            raise ValueError("agent targets: cut_off_by_ego must be (tracks,)")
        if not np.isfinite(self.states[self.valid]).all():
            raise ValueError("agent targets: valid rows must be finite")


class AgentPolicy(abc.ABC):
    name: str = "unnamed"

    def initialize(self, context: AgentPolicyContext) -> None:
        self.context = context

    @abc.abstractmethod
    def compute_agent_states(self, agent_input: AgentInput) -> AgentTargets:
        """States at ``agent_input.step`` for every track (the ego's row is ignored)."""
