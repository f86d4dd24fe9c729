"""The predictor protocol: what every predictor (built-in or a user's) receives and returns.

nuPlan-style: a narrow abstract interface (``compute_predicted_trajectories``), frozen input
and output dataclasses with ``validate()``, and the framework (not the predictor) times every
call. A user plugs in a predictor with ``--predictor package.module:ClassName``; the class only
needs to subclass ``Predictor`` (or provide the same two methods).
"""

from __future__ import annotations

import abc
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from p4p_sumo.scenario import STATE_DIM, Scenario
from p4p_sumo.sumo.lane_graph import SumoLaneGraph
from p4p_sumo.trajectory import HISTORY_STEPS, HORIZON_STEPS, NUM_SAMPLES, TRAJ_DIM


@dataclass(frozen=True)
class PredictorContext:
    """What a predictor may keep for a whole run (given once, before the first step)."""

    scenario: Scenario  # the scenario as logged (the `log` oracle reads its future from here)
    lane_graph: SumoLaneGraph  # the SUMO lane graph of the converted network
    seed: int
    #: step -> {tls id: SUMO link states}: the signals as they are at that step (a predictor
    #: reads the present, ``observation.step``, never a later one). None: no signals known.
    signal_states: Callable[[int], dict[str, str]] | None = None


@dataclass(frozen=True)
class PredictionInput:
    """One step's observation, as read back from SUMO.

    ``history[a, -1]`` is agent ``a``'s state now (step ``step``); the 11 rows cover steps
    ``step-10 .. step`` in the ``StateColumn`` layout, NaN where not valid. The ego is one of the
    agents (``ego_index``) so predictors can condition on it; it is not predicted.
    """

    step: int
    agent_ids: np.ndarray  # (A,) int64 WOMD track ids
    object_types: np.ndarray  # (A,) int8 ObjectType
    history: np.ndarray  # (A, HISTORY_STEPS, STATE_DIM) float64
    history_valid: np.ndarray  # (A, HISTORY_STEPS) bool
    ego_index: int
    ego_nominal_plan: np.ndarray | None = None  # (HORIZON_STEPS, TRAJ_DIM), when the planner made one

    def validate(self) -> None:
        a = self.agent_ids.shape[0]
        if self.history.shape != (a, HISTORY_STEPS, STATE_DIM):
            raise ValueError(f"history shape {self.history.shape} != {(a, HISTORY_STEPS, STATE_DIM)}")
        if self.history_valid.shape != (a, HISTORY_STEPS) or self.object_types.shape != (a,):
            raise ValueError("history_valid / object_types do not match agent_ids")
        if not 0 <= self.ego_index < a:
            raise ValueError(f"ego_index {self.ego_index} out of range")

    @property
    def predicted_indices(self) -> np.ndarray:
        """Agents to predict: every agent valid now except the ego."""
        idx = np.flatnonzero(self.history_valid[:, -1])
        return idx[idx != self.ego_index]


@dataclass(frozen=True)
class Prediction:
    """K ranked samples per predicted agent (sample 0 is top-1), ``TrajColumn`` layout.

    ``samples[i, k, h]`` is the state at step ``step + 1 + h``. ``yield_probability[i]`` is
    P(agent yields to the ego) from a relation predictor, NaN when the predictor has none;
    ``yield_threshold`` is the probability at or above which the predictor takes an agent to
    yield (the relation it acted on, which the relation accuracy metric scores).
    """

    agent_ids: np.ndarray  # (N,) int64
    samples: np.ndarray  # (N, K, HORIZON_STEPS, TRAJ_DIM) float64
    probabilities: np.ndarray  # (N, K), each row sums to 1, non-increasing
    yield_probability: np.ndarray = field(default=None)  # (N,) float64, NaN = no relation
    #: (N, K) bool, for predictors that re-time samples after finding a conflict (p4p): sample k
    #: of agent i crossed the ego's nominal plan before it was re-timed to yield. The conflict
    #: was revealed even though the returned sample no longer crosses (recall counts it).
    declared_conflicts: np.ndarray | None = None
    yield_threshold: float = 0.5

    def __post_init__(self):
        if self.yield_probability is None:
            object.__setattr__(self, "yield_probability", np.full(self.agent_ids.shape[0], np.nan))

    def validate(self) -> None:
        n = self.agent_ids.shape[0]
        if self.samples.shape != (n, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM):
            raise ValueError(
                f"samples shape {self.samples.shape} != {(n, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM)}"
            )
        if self.probabilities.shape != (n, NUM_SAMPLES) or self.yield_probability.shape != (n,):
            raise ValueError("probabilities must be (N, K) and yield_probability (N,)")
        if not np.isfinite(self.samples).all():
            raise ValueError("samples must be finite")
        if self.declared_conflicts is not None and self.declared_conflicts.shape != (n, NUM_SAMPLES):
            raise ValueError("declared_conflicts must be (N, K) bool")
        if not 0.0 <= self.yield_threshold <= 1.0:
            raise ValueError(f"yield_threshold {self.yield_threshold} must lie in [0, 1]")

    @classmethod
    def empty(cls) -> "Prediction":
        return cls(
            np.zeros(0, dtype=np.int64),
            np.zeros((0, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM)),
            np.zeros((0, NUM_SAMPLES)),
        )


class Predictor(abc.ABC):
    """Base class of every predictor. Subclasses set ``name`` and implement
    ``compute_predicted_trajectories``; ``initialize`` is called once per run."""

    name: str = "unnamed"
    #: True when the predictor gives yield_probability (the relation accuracy metric uses it).
    has_relation: bool = False
    #: True for oracles that read the logged future (results are labelled as such).
    is_oracle: bool = False

    def initialize(self, context: PredictorContext) -> None:
        self.context = context

    @abc.abstractmethod
    def compute_predicted_trajectories(self, observation: PredictionInput) -> Prediction:
        """K = 6 ranked samples of 80 steps for every agent in ``observation.predicted_indices``."""
