"""The predictor protocol: what every predictor (built-in or a user's) receives and returns.

nuPlan-style: a narrow abstract interface (``compute_predicted_trajectories``), frozen input
and output dataclasses with ``validate()``, and the framework (not the predictor) times every
call. A user plugs in a predictor with ``--predictor package.module:ClassName``; the class only
needs to subclass ``Predictor`` (or provide the same two methods).
"""

from __future__ import annotations

import abc
import signal
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np

from p4p_sumo.errors import InputError
from p4p_sumo.evaluation.relevance import DEFAULT_RELEVANCE, RelevanceRule
from p4p_sumo.scenario import STATE_DIM, Scenario, StateColumn
from p4p_sumo.sumo.lane_graph import SumoLaneGraph
from p4p_sumo.sumo.road_levels import RoadLevels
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
    #: The map's road levels where roads cross on two (None: a flat map); the history's
    #: ``StateColumn.Z`` is then each box's followed height (docs/scenario.md).
    road_levels: RoadLevels | None = None


@dataclass(frozen=True)
class PredictionInput:
    """One step's observation, as read back from SUMO.

    ``history[a, -1]`` is agent ``a``'s state now (step ``step``); the 11 rows cover steps
    ``step-10 .. step`` in the ``StateColumn`` layout, NaN where not valid. The ego is one of the
    agents (``ego_index``) so predictors can condition on it; it is not predicted. ``relevance`` is
    the run's rule of which agents are scored (``evaluation.relevance``, ``scored_indices``): a
    predictor that has to economise predicts those with its own model first.
    """

    step: int
    agent_ids: np.ndarray  # (A,) int64 WOMD track ids
    object_types: np.ndarray  # (A,) int8 ObjectType
    history: np.ndarray  # (A, HISTORY_STEPS, STATE_DIM) float64
    history_valid: np.ndarray  # (A, HISTORY_STEPS) bool
    ego_index: int
    ego_nominal_plan: np.ndarray | None = None  # (HORIZON_STEPS, TRAJ_DIM), when the planner made one
    relevance: RelevanceRule = DEFAULT_RELEVANCE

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
        """Agents to predict: every agent valid now except the ego (the planner plans on them)."""
        idx = np.flatnonzero(self.history_valid[:, -1])
        return idx[idx != self.ego_index]

    @property
    def scored_indices(self) -> np.ndarray:
        """Of ``predicted_indices``, the agents the run's relevance rule scores (with the default
        rule, all of them): those a predictor must predict itself to be scored on them."""
        idx = self.predicted_indices
        xy = self.history[:, -1][:, [StateColumn.X, StateColumn.Y]]
        e = self.ego_index
        admitted = self.relevance.admits(xy[idx], np.ones(idx.size, dtype=bool), xy[e], bool(self.history_valid[e, -1]))
        return idx[admitted]


#: How far a row of ``Prediction.probabilities`` may sum from 1 (float32 softmax rounding).
PROBABILITY_SUM_TOLERANCE = 1e-3


class PredictionError(InputError, ValueError):
    """A prediction that breaks ``Prediction``'s contract; ``field`` names the broken field.
    The closed loop adds the predictor's name and the step."""

    def __init__(self, field: str, problem: str, where: str | None = None) -> None:
        super().__init__(f"{where}: {field}: {problem}" if where else f"{field}: {problem}")
        self.field = field
        self.problem = problem


def _check(value, field: str, ok: bool, problem: str):
    if not ok:
        raise PredictionError(field, problem)
    return value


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
    #: (N,) bool or None (= none): agent i's samples are not the predictor's own but a fallback's
    #: (TNT/DenseTNT with a ``range_m`` narrower than the run's relevance rule hand the agents
    #: beyond it to Constant Velocity). The result counts these agents and leaves them out of
    #: the predictor's minADE/minFDE, recall and relation accuracy (docs/metrics.md).
    fallback: np.ndarray | None = None

    def __post_init__(self):
        if self.yield_probability is None:
            object.__setattr__(self, "yield_probability", np.full(self.agent_ids.shape[0], np.nan))

    def validate(self, observation: PredictionInput | None = None) -> None:
        """Check the contract; ``PredictionError`` naming the field otherwise.

        Shapes (N agents, K = 6 samples of 80 steps), dtypes, finite samples, probabilities in
        [0, 1] with each row summing to 1 (within ``PROBABILITY_SUM_TOLERANCE``),
        ``yield_probability`` in [0, 1] or NaN, ``yield_threshold`` in [0, 1], ``declared_conflicts``
        ``(N, K)`` and ``fallback`` ``(N,)`` bool where given. Given the
        ``observation`` the prediction answers, also its ids: each an agent of the observation
        that is valid now, none twice, never the ego. The closed loop calls this every step,
        so a predictor's mistake is named where it is made, not as a planner error later.
        """
        for name in ("agent_ids", "samples", "probabilities"):
            value = getattr(self, name)
            _check(value, name, isinstance(value, np.ndarray), f"must be a numpy array, got {type(value).__name__}")
        n = _check(self.agent_ids, "agent_ids", self.agent_ids.ndim == 1 and self.agent_ids.dtype.kind in "iu",
                   f"must be a 1-D integer array, got shape {self.agent_ids.shape} dtype {self.agent_ids.dtype}").shape[0]
        want = (n, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM)
        _check(self.samples, "samples", self.samples.shape == want, f"shape {self.samples.shape} != {want}")
        _check(self.samples, "samples", self.samples.dtype.kind == "f", f"must be floats, got {self.samples.dtype}")
        # Finite iff the least and the greatest are (a NaN makes both NaN, an infinity one of
        # them infinite): two reductions, not an (N, K, H, D) bool array.
        _check(self.samples, "samples", self.samples.size == 0 or bool(np.isfinite(self.samples.min())
                                                                       and np.isfinite(self.samples.max())),
               "must be finite (NaN or inf found)")
        p = self.probabilities
        _check(p, "probabilities", p.shape == (n, NUM_SAMPLES), f"shape {p.shape} != {(n, NUM_SAMPLES)}")
        _check(p, "probabilities", p.dtype.kind in "fiu" and np.isfinite(p).all(), "must be finite numbers")
        _check(p, "probabilities", ((p >= 0.0) & (p <= 1.0)).all(), "must lie in [0, 1]")
        sums = p.sum(axis=1)
        bad = np.flatnonzero(np.abs(sums - 1.0) > PROBABILITY_SUM_TOLERANCE)
        _check(p, "probabilities", not bad.size,
               f"each agent's row must sum to 1 (agent {self._id(bad)} sums to {sums[bad[0]] if bad.size else 1:.4g})")
        y = self.yield_probability
        _check(y, "yield_probability", isinstance(y, np.ndarray) and y.shape == (n,),
               f"shape {getattr(y, 'shape', None)} != {(n,)}")
        _check(y, "yield_probability", y.dtype.kind == "f", f"must be floats (NaN = unknown), got {y.dtype}")
        known = y[~np.isnan(y)]
        _check(y, "yield_probability", (np.isfinite(known) & (known >= 0.0) & (known <= 1.0)).all(),
               "must lie in [0, 1] (or be NaN where unknown)")
        d = self.declared_conflicts
        if d is not None:
            _check(d, "declared_conflicts", isinstance(d, np.ndarray) and d.shape == (n, NUM_SAMPLES) and d.dtype == np.bool_,
                   f"must be an ({n}, {NUM_SAMPLES}) bool array")
        f = self.fallback
        if f is not None:
            _check(f, "fallback", isinstance(f, np.ndarray) and f.shape == (n,) and f.dtype == np.bool_,
                   f"must be an ({n},) bool array")
        t = self.yield_threshold
        _check(t, "yield_threshold", isinstance(t, (int, float, np.floating)) and bool(0.0 <= float(t) <= 1.0),
               f"{t!r} must lie in [0, 1]")
        if observation is None:
            return
        # Sorted ids and a binary search, not np.unique / np.isin: the same answers (the smallest
        # id listed twice; the ids not allowed, in their order) at a fraction of their set-up
        # cost (the closed loop validates every step's prediction).
        ids = self.agent_ids
        ordered = np.sort(ids)
        twice = ordered[1:][ordered[1:] == ordered[:-1]]
        _check(ids, "agent_ids", not twice.size, f"agent {int(twice[0]) if twice.size else None} is listed twice")
        ego_id = observation.agent_ids[observation.ego_index]
        _check(ids, "agent_ids", not (ids == ego_id).any(), f"holds the ego ({int(ego_id)}), which is never predicted")
        allowed = np.sort(observation.agent_ids[observation.predicted_indices])
        at = np.minimum(np.searchsorted(allowed, ids), max(allowed.size - 1, 0))
        stray = ids[~(allowed[at] == ids)] if allowed.size else ids
        _check(ids, "agent_ids", not stray.size,
               f"{int(stray[0]) if stray.size else ''} is not an agent valid at step {observation.step}")

    def _id(self, rows: np.ndarray):
        return int(self.agent_ids[rows[0]]) if rows.size else None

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


class PredictorTimeoutError(InputError):
    """A predictor that gave no prediction within ``--predictor-timeout`` seconds."""


@contextmanager
def prediction_deadline(timeout_s: float | None, what: str) -> Iterator[None]:
    """Raise ``PredictorTimeoutError`` (naming ``what``) in the block once ``timeout_s`` passed.

    A SIGALRM timer, so it interrupts pure-Python loops and sleeps alike; it works in the main
    thread only (where ``run`` and every ``compare`` worker call the predictor); elsewhere, or
    with ``timeout_s`` None, the block runs unguarded (``compare --timeout`` still ends the run).
    """
    if not timeout_s or threading.current_thread() is not threading.main_thread():
        yield
        return

    def expired(signum, frame):
        raise PredictorTimeoutError(f"{what}: no prediction after {timeout_s:g} s (--predictor-timeout)")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.setitimer(signal.ITIMER_REAL, timeout_s)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
