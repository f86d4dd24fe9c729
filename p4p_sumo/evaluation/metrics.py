"""Closed-loop metrics (paper Sec. IV-A-4, ``docs/metrics.md``), one function each, by name.

Waymax-style: every metric takes one scenario's ``ScenarioLog`` and returns a ``MetricResult``
(a value, whether it is defined for this scenario, and the weight it carries when pooled over
scenarios). ``aggregate`` pools per-scenario results into the reported number, so that rates
average over scenarios while recall averages over conflict events (a share of all conflict
events, ``docs/metrics.md``, "Results, registry, pooling"), without each caller re-deriving the
weighting.

Time indexing (the contract with the closed loop):
    * ``RunRecord`` arrays are indexed by the absolute WOMD step 0..T-1 (T = 91): history from
      the log up to ``current_step`` (10), then the states read back from SUMO up to
      ``last_step`` (90, or the step of the first ego collision, where the run stops).
    * ``StepRecord.step`` = t is the latest state the predictor and planner saw; the plan and the
      predictions cover steps t+1 .. t+H (H = 80), so index h of either is absolute step t+1+h.
      The first closed-loop record has t = ``current_step``.

Boxes are ``(..., 5)`` ``[x_m, y_m, heading_rad, length_m, width_m]`` (``geometry.BoxColumn``),
centre positions, every validity mask bool. See ``docs/metrics.md`` for the definitions as
implemented and the choices made where the paper leaves a definition open.
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, NamedTuple

import numpy as np

from p4p_sumo.scenario import STEP_S
from p4p_sumo.evaluation.plan_crossings import FirstCrossings, first_crossings
from p4p_sumo.evaluation.relevance import DEFAULT_RELEVANCE, RelevanceRule
from p4p_sumo.geometry import (
    BOX_DIM, AnyTimeOverlap, BoxColumn, boxes_overlap, trajectories_overlap_any_time, trajectories_overlap_same_time,
)

#: The ego "is stuck" when it travels less than this over the whole run (``docs/metrics.md``,
#: ``stuck``).
STUCK_THRESHOLD_M = 0.5

#: Ranked samples counted by the top-K recalls (sample 0 = top-1).
TOP_K_VALUES = (1, 6)

#: Relation accuracy is scored over the conflict events some of the top-6 samples identify
#: (``docs/metrics.md``, ``relation_accuracy``).
RELATION_TOP_K = 6


class Relation(enum.IntEnum):
    """Yield/pass relation of an agent towards the ego, as stored in ``StepRecord.relations``."""

    UNKNOWN = -1  # no relation predictor output for this agent: fall back to the samples
    AGENT_YIELDS = 0  # the ego passes first
    AGENT_PASSES = 1  # the agent passes first, the ego yields


# --------------------------------------------------------------------------------------------
# Inputs
# --------------------------------------------------------------------------------------------


def _check_boxes(name: str, boxes: np.ndarray, valid: np.ndarray, shape: tuple[int, ...]) -> None:
    if boxes.shape != shape + (BOX_DIM,):
        raise ValueError(f"{name}: shape {boxes.shape} != {shape + (BOX_DIM,)}")
    if valid.shape != shape or valid.dtype != np.bool_:
        raise ValueError(f"{name}: valid mask must be bool of shape {shape}, got {valid.dtype} {valid.shape}")
    if not np.isfinite(boxes[valid]).all():
        raise ValueError(f"{name}: valid boxes must be finite")
    if (boxes[valid][:, 3:5] < 0).any():
        raise ValueError(f"{name}: box length and width must be >= 0")


@dataclass(frozen=True)
class RunRecord:
    """The realised states of one closed-loop run (from SUMO), by absolute step.

    ``ego_boxes`` ``(T, 5)`` and ``ego_valid`` ``(T,)``; ``agent_boxes`` ``(A, T, 5)`` and
    ``agent_valid`` ``(A, T)`` for every non-ego agent, ``agent_ids`` ``(A,)`` their track ids.
    Steps after ``last_step`` are ignored whatever their masks say (the run ended there).
    ``ego_z_m`` ``(T,)`` / ``agent_z_m`` ``(A, T)``: box heights (m) on maps with two road levels
    (None: 2-D); boxes vertically apart (``geometry.vertically_apart``) do not collide.
    """

    ego_id: int
    ego_boxes: np.ndarray
    ego_valid: np.ndarray
    agent_ids: np.ndarray
    agent_boxes: np.ndarray
    agent_valid: np.ndarray
    last_step: int
    current_step: int = 10
    ego_z_m: np.ndarray | None = None
    agent_z_m: np.ndarray | None = None
    #: ``(A, T)`` bool or None: the agent's *logged* box overlaps the ego's logged box at that
    #: step (the recording itself has the contact: generated traffic on lanes that overlap at a
    #: ramp split, annotation overlaps in WOMD). A collision where the log has one too is
    #: ``data``, not the planner's doing.
    logged_contact: np.ndarray | None = None
    #: ``(A, T)`` bool or None: the agent policy judged that the ego had cut across the agent's
    #: path ahead while the agent had right of way (``AgentTargets.cut_off_by_ego``): a side
    #: contact with it is the ego's fault (it failed to give way).
    cut_off_by_ego: np.ndarray | None = None

    @property
    def num_steps(self) -> int:
        return int(self.ego_boxes.shape[0])

    def validate(self) -> None:
        t = self.num_steps
        a = int(np.asarray(self.agent_ids).shape[0])
        _check_boxes("run ego", self.ego_boxes, self.ego_valid, (t,))
        _check_boxes("run agents", self.agent_boxes, self.agent_valid, (a, t))
        if self.agent_ids.shape != (a,) or len(set(self.agent_ids.tolist())) != a:
            raise ValueError("run: agent_ids must be one unique id per agent")
        if self.ego_id in set(self.agent_ids.tolist()):
            raise ValueError("run: the ego must not be among the agents")
        if (self.ego_z_m is None) != (self.agent_z_m is None) or (
                self.ego_z_m is not None and (self.ego_z_m.shape != (t,) or self.agent_z_m.shape != (a, t))):
            raise ValueError(f"run: ego_z_m and agent_z_m must both be None or of shapes ({t},) and ({a}, {t})")
        for name in ("logged_contact", "cut_off_by_ego"):
            matrix = getattr(self, name)
            if matrix is not None and np.asarray(matrix).shape != (a, t):
                raise ValueError(f"run: {name} must be None or of shape ({a}, {t})")
        if not 0 <= self.current_step <= self.last_step < t:
            raise ValueError(f"run: need 0 <= current_step <= last_step < {t}")


@dataclass(frozen=True)
class StepRecord:
    """What the predictor and planner produced at one closed-loop step t = ``step``.

    ``ego_plan`` ``(H, 5)`` / ``ego_plan_valid`` ``(H,)``: the *nominal* plan P_t (the planner's
    pre-defined trajectory, before collision avoidance), steps t+1..t+H.
    ``predictions`` ``(A, K, Hp, 5)`` / ``prediction_valid`` ``(A, K, Hp)``: the ranked samples
    (sample 0 = top-1) for the agents ``agent_ids`` ``(A,)``; lengths and widths are the agent's.
    ``relations`` ``(A,)`` int8 ``Relation`` values from a relation predictor, or None.

    The loop keeps samples only for agents that can cross the plan (memory); ``predicted_ids``
    lists every agent the predictor answered for (None: exactly ``agent_ids``), so an agent whose
    samples were dropped still counts as predicted (its samples cannot cross P_t: a miss).
    ``fallback_ids``: of those, the agents the predictor left to a fallback
    (``Prediction.fallback``), which its scores leave out (None: none).
    """

    step: int
    ego_plan: np.ndarray
    ego_plan_valid: np.ndarray
    agent_ids: np.ndarray
    predictions: np.ndarray
    prediction_valid: np.ndarray
    relations: np.ndarray | None = None
    #: (A, K) bool or None: samples the predictor reports as crossing P_t before it re-timed
    #: them (p4p's yielding agents); they count as revealing the conflict.
    declared_hits: np.ndarray | None = None
    predicted_ids: np.ndarray | None = None
    fallback_ids: np.ndarray | None = None

    @property
    def all_predicted_ids(self) -> np.ndarray:
        """Every agent the predictor answered for at this step."""
        return self.agent_ids if self.predicted_ids is None else self.predicted_ids

    @property
    def all_fallback_ids(self) -> np.ndarray:
        return np.zeros(0, dtype=np.int64) if self.fallback_ids is None else self.fallback_ids
    #: (H,) box heights (m) along P_t on maps with two road levels (None: 2-D): with the run's
    #: ``agent_z_m``, realised boxes on another level than the plan are no conflict.
    ego_plan_z_m: np.ndarray | None = None
    #: (A, K, H) box heights (m) along the kept samples on maps with two road levels (None:
    #: 2-D; NaN where not followed: samples that do not meet P_t in plan, and each sample's
    #: steps after its last one that meets P_t in plan, which no test reads): with
    #: ``ego_plan_z_m``, a sample crossing P_t on another level reveals no conflict.
    prediction_z_m: np.ndarray | None = None

    def validate(self) -> None:
        h = int(self.ego_plan.shape[0])
        _check_boxes(f"step {self.step} plan", self.ego_plan, self.ego_plan_valid, (h,))
        if self.predictions.ndim != 4:
            raise ValueError(f"step {self.step}: predictions must be (A, K, H, 5)")
        a, k, hp, _ = self.predictions.shape
        _check_boxes(f"step {self.step} predictions", self.predictions, self.prediction_valid, (a, k, hp))
        if self.agent_ids.shape != (a,) or len(set(self.agent_ids.tolist())) != a:
            raise ValueError(f"step {self.step}: agent_ids must be one unique id per predicted agent")
        if self.relations is not None:
            if self.relations.shape != (a,):
                raise ValueError(f"step {self.step}: relations must be (A,)")
            if not np.isin(self.relations, [r.value for r in Relation]).all():
                raise ValueError(f"step {self.step}: relations must be Relation values")
        if self.declared_hits is not None and self.declared_hits.shape != (a, k):
            raise ValueError(f"step {self.step}: declared_hits must be (A, K)")
        if not np.isin(self.agent_ids, self.all_predicted_ids).all():
            raise ValueError(f"step {self.step}: predicted_ids must hold every agent of agent_ids")
        if not np.isin(self.all_fallback_ids, self.all_predicted_ids).all():
            raise ValueError(f"step {self.step}: fallback_ids must be predicted agents")
        if self.ego_plan_z_m is not None and self.ego_plan_z_m.shape != (h,):
            raise ValueError(f"step {self.step}: ego_plan_z_m must be ({h},)")
        if self.prediction_z_m is not None and self.prediction_z_m.shape != (a, k, hp):
            raise ValueError(f"step {self.step}: prediction_z_m must be ({a}, {k}, {hp})")


@dataclass(frozen=True)
class ScenarioLog:
    """One closed-loop run and the per-step records, the input of every metric.

    Immutable, so derived analyses (the conflict events, shared by three metrics) are memoised
    on the instance. ``relevance``: the run's rule of which agents are scored at a step (the
    one its predictor was asked to predict, ``evaluation.relevance``).
    """

    run: RunRecord
    steps: tuple[StepRecord, ...]
    scenario_id: str = ""
    relevance: RelevanceRule = DEFAULT_RELEVANCE
    _cache: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def validate(self) -> None:
        try:
            self.run.validate()
            seen = [s.step for s in self.steps]
            if seen != sorted(set(seen)):
                raise ValueError("step records must have increasing, unique steps")
            for rec in self.steps:
                if not self.run.current_step <= rec.step <= self.run.last_step:
                    raise ValueError(f"step record {rec.step} outside the run")
                rec.validate()
        except ValueError as exc:
            raise ValueError(f"scenario {self.scenario_id!r}: {exc}") from None


# --------------------------------------------------------------------------------------------
# Results and registry
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class MetricResult:
    """A metric for one scenario (or pooled by ``aggregate``).

    ``value``: the number (NaN where not ``valid``). ``valid``: whether it is defined here (e.g.
    recall needs at least one conflict event). ``count``: the weight when pooled (events,
    agents, or 1 for per-scenario rates). ``info``: read-only extras (event lists, counts).
    """

    value: float | np.ndarray
    valid: bool | np.ndarray
    count: int | None = None
    info: Mapping[str, Any] = field(default_factory=lambda: MappingProxyType({}))


MetricFn = Callable[[ScenarioLog], MetricResult]
METRICS: dict[str, MetricFn] = {}


def register_metric(name: str) -> Callable[[MetricFn], MetricFn]:
    """Decorator: make ``fn(log) -> MetricResult`` available as ``get_metric(name)``."""

    def decorate(fn: MetricFn) -> MetricFn:
        if name in METRICS:
            raise ValueError(f"metric {name!r} is already registered")
        METRICS[name] = fn
        return fn

    return decorate


def get_metric(name: str) -> MetricFn:
    try:
        return METRICS[name]
    except KeyError:
        raise KeyError(f"unknown metric {name!r}; known: {', '.join(sorted(METRICS))}") from None


def evaluate(log: ScenarioLog, names: Iterable[str] | None = None) -> dict[str, MetricResult]:
    """Run the named metrics (default: all registered) on one scenario."""
    return {name: get_metric(name)(log) for name in (sorted(METRICS) if names is None else names)}


def aggregate(results: Sequence[MetricResult]) -> MetricResult:
    """Pool per-scenario results: the ``count``-weighted mean of the valid values.

    With count 1 per scenario this is the mean over scenarios (collision rate, progress, stuck
    rate); with count = events it is the share over all events (recall, relation accuracy).
    """
    valid = [r for r in results if bool(r.valid) and (r.count is None or r.count > 0)]
    weights = np.array([1 if r.count is None else r.count for r in valid], dtype=np.float64)
    if not valid:
        return MetricResult(float("nan"), False, 0, MappingProxyType({"num_scenarios": len(results)}))
    values = np.array([float(r.value) for r in valid])
    return MetricResult(
        float(np.sum(values * weights) / np.sum(weights)),
        True,
        int(weights.sum()),
        MappingProxyType({"num_scenarios": len(results), "num_valid_scenarios": len(valid)}),
    )


def _result(value, valid, count=None, **info) -> MetricResult:
    return MetricResult(value, valid, count, MappingProxyType(info))


# --------------------------------------------------------------------------------------------
# Safety and efficiency
# --------------------------------------------------------------------------------------------


# Ego collisions, nuPlan-style (its ``no_ego_at_fault_collisions`` is the reference;
# docs/metrics.md, "Collisions"). On real WOMD the raw fact "the ego's box overlapped another"
# mixes three things: the ego drove into someone (what a predictor should prevent), someone
# drove into the ego (a follower rear-ending it: no ego plan prevents that), and the data put a
# box on the ego (track fragmentation: a track ends and the same car comes back under a new id).
AT_FAULT = "at_fault"
NOT_AT_FAULT = "not_at_fault"
DATA = "data"
#: The kinds, in the order results list them.
COLLISION_KINDS = (AT_FAULT, NOT_AT_FAULT, DATA)
#: Under this speed the ego stands: whoever hits it is not hit by it.
STOPPED_SPEED_MPS = 0.1


#: Depth of the ego's front and rear bumper strips: contact there is a front or rear collision.
BUMPER_DEPTH_M = 0.25


def _bumper(box: np.ndarray, sign: float) -> np.ndarray:
    """``(5,)`` strip ``BUMPER_DEPTH_M`` deep across the front (``sign`` +1) or rear (-1) of a box."""
    heading = float(box[BoxColumn.HEADING])
    shift = sign * 0.5 * (float(box[BoxColumn.LENGTH]) - BUMPER_DEPTH_M)
    strip = np.array(box, dtype=np.float64)
    strip[BoxColumn.X] += shift * np.cos(heading)
    strip[BoxColumn.Y] += shift * np.sin(heading)
    strip[BoxColumn.LENGTH] = BUMPER_DEPTH_M
    return strip


def classify_ego_collision(ego_box: np.ndarray, ego_velocity: np.ndarray, other_box: np.ndarray,
                           other_velocity: np.ndarray | None, logged_contact: bool = False,
                           cut_off_by_ego: bool = False) -> str:
    """The kind of a collision of the ego with another agent, from their ``(5,)`` boxes at the
    collision step and their ``(2,)`` velocities (m/s) into it; ``other_velocity`` None: the
    other was not there the step before; ``logged_contact``: their logged boxes overlap at that
    step too; ``cut_off_by_ego``: the ego had cut across the other's path ahead while the other
    had right of way (the agent policy's judgement, ``RunRecord.cut_off_by_ego``). After
    nuPlan's ``no_ego_at_fault_collisions`` (docs/metrics.md, "collision"), in this order:

    - ``data``: the other was not there the step before (it appeared overlapping the ego:
      WOMD track fragmentation), or the log itself has the contact at that step;
    - ``not_at_fault``: the ego stood (under ``STOPPED_SPEED_MPS``);
    - ``at_fault``: the other stood (the ego drove into a standing box), or the ego's front
      bumper touches it (the ego drove into it);
    - ``at_fault``: the ego cut across the other's right of way (it failed to give way: the
      other hits its side);
    - ``not_at_fault``: the ego's rear bumper touches it (rear-ended);
    - a side contact: ``at_fault`` when the ego closed in on the other faster than the other on
      the ego (nuPlan judges a side collision by whether the ego left its lane; the boxes alone
      say who moved into whom), else ``not_at_fault`` (a crossing car hit the ego's side).
    """
    if other_velocity is None or logged_contact:
        return DATA
    ego_velocity = np.asarray(ego_velocity, dtype=np.float64)
    other_velocity = np.asarray(other_velocity, dtype=np.float64)
    if float(np.hypot(*ego_velocity)) < STOPPED_SPEED_MPS:
        return NOT_AT_FAULT
    if float(np.hypot(*other_velocity)) < STOPPED_SPEED_MPS:
        return AT_FAULT
    if bool(boxes_overlap(_bumper(ego_box, +1.0), other_box)):
        return AT_FAULT
    if cut_off_by_ego:
        return AT_FAULT
    if bool(boxes_overlap(_bumper(ego_box, -1.0), other_box)):
        return NOT_AT_FAULT
    towards = other_box[[BoxColumn.X, BoxColumn.Y]] - ego_box[[BoxColumn.X, BoxColumn.Y]]
    towards = towards / max(float(np.hypot(*towards)), 1e-9)
    ego_closing = float(ego_velocity @ towards)
    other_closing = float(other_velocity @ -towards)
    return AT_FAULT if ego_closing > other_closing else NOT_AT_FAULT


def _velocity(boxes: np.ndarray, valid: np.ndarray, step: int) -> np.ndarray | None:
    """``(2,)`` velocity into ``step`` from the box centres at ``step - 1`` and ``step`` (None
    when the box was not there at ``step - 1``)."""
    if step < 1 or not valid[step - 1]:
        return None
    return (boxes[step, :2] - boxes[step - 1, :2]) / STEP_S


@register_metric("collision")
def collision(log: ScenarioLog) -> MetricResult:
    """1.0 if the ego's box overlaps a valid agent's box at the same step, else 0.0.

    Closed-loop steps only (``current_step`` + 1 .. ``last_step``): overlaps in the logged history
    are not the planner's doing. Exact boxes at the same step, no sweep (``docs/metrics.md``,
    ``collision``).
    info: ``first_step`` (absolute, -1 if none), ``agent_ids`` colliding at that step and the
    ``kinds`` of those collisions (``classify_ego_collision``, aligned with ``agent_ids``).
    Memoised on the log: the three kind rates read it too.
    """
    if "collision" not in log._cache:
        log._cache["collision"] = _collision(log.run)
    return log._cache["collision"]


def _collision(run: RunRecord) -> MetricResult:
    """``collision`` of the run, computed."""
    steps = np.arange(run.num_steps)
    closed_loop = (steps > run.current_step) & (steps <= run.last_step)
    hit = trajectories_overlap_same_time(
        run.ego_boxes,
        run.agent_boxes,
        run.ego_valid & closed_loop,
        run.agent_valid & closed_loop,
        swept=False,
        z_a=run.ego_z_m,
        z_b=run.agent_z_m,
    )
    if not hit.overlap.any():
        return _result(0.0, True, 1, first_step=-1, agent_ids=np.zeros(0, dtype=np.int64), kinds=())
    first = int(hit.first_step[hit.overlap].min())
    rows = np.flatnonzero(hit.overlap & (hit.first_step == first))
    ego_velocity = _velocity(run.ego_boxes, run.ego_valid, first)
    ego_velocity = np.zeros(2) if ego_velocity is None else ego_velocity
    kinds = tuple(
        classify_ego_collision(run.ego_boxes[first], ego_velocity, run.agent_boxes[a, first],
                               _velocity(run.agent_boxes[a], run.agent_valid[a], first),
                               run.logged_contact is not None and bool(run.logged_contact[a, first]),
                               run.cut_off_by_ego is not None and bool(run.cut_off_by_ego[a, first]))
        for a in rows
    )
    return _result(1.0, True, 1, first_step=first, agent_ids=np.asarray(run.agent_ids[rows], dtype=np.int64),
                   kinds=kinds)


def _collision_of_kind(log: ScenarioLog, kind: str) -> MetricResult:
    raw = collision(log)
    return _result(float(kind in raw.info["kinds"]), True, 1)


@register_metric("at_fault_collision")
def at_fault_collision(log: ScenarioLog) -> MetricResult:
    """1.0 if a collision of the ego's first collision step is its fault (Table III's rate)."""
    return _collision_of_kind(log, AT_FAULT)


@register_metric("not_at_fault_collision")
def not_at_fault_collision(log: ScenarioLog) -> MetricResult:
    """1.0 if another agent ran into the ego (standing, or slower than its follower)."""
    return _collision_of_kind(log, NOT_AT_FAULT)


@register_metric("data_collision")
def data_collision(log: ScenarioLog) -> MetricResult:
    """1.0 if a box appeared on the ego (a fragmented track re-appearing under a new id)."""
    return _collision_of_kind(log, DATA)


def _ego_path_length_m(run: RunRecord) -> float:
    """Sum of the distances between consecutive valid ego positions, ``current_step`` to
    ``last_step`` (an invalid step in between is bridged by its neighbours)."""
    window = slice(run.current_step, run.last_step + 1)
    xy = run.ego_boxes[window, :2][run.ego_valid[window]]
    if xy.shape[0] < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(xy, axis=0), axis=-1).sum())


@register_metric("progress_m")
def progress_m(log: ScenarioLog) -> MetricResult:
    """Metres travelled by the ego from ``current_step`` until the run ends (path length)."""
    valid = bool(log.run.ego_valid[log.run.current_step])
    return _result(_ego_path_length_m(log.run) if valid else float("nan"), valid, 1)


@register_metric("stuck")
def stuck(log: ScenarioLog) -> MetricResult:
    """1.0 if the ego travels less than ``STUCK_THRESHOLD_M`` over the whole run, else 0.0."""
    valid = bool(log.run.ego_valid[log.run.current_step])
    moved_m = _ego_path_length_m(log.run)
    return _result(float(moved_m < STUCK_THRESHOLD_M) if valid else float("nan"), valid, 1, moved_m=moved_m)


# --------------------------------------------------------------------------------------------
# Conflicts
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ConflictEvents:
    """All conflict events of a scenario, one row per (step, agent), with what the recall and
    relation metrics need. Absolute steps; -1 where something never happens.

    ``sample_hits`` ``(E, K)``: sample k of the agent's prediction at that step overlaps P_t in
    space (False where the agent was not predicted). ``sample_agent_first`` /
    ``sample_plan_first`` ``(E, K)``: the first absolute step at which the sample enters the
    plan's path and the plan enters the sample's path. ``predicted_relation`` ``(E,)``: the
    relation predictor's output (``Relation.UNKNOWN`` if none). ``agent_first`` / ``ego_first``
    ``(E,)``: the first step the realised agent enters P_t's path, and the first step the
    realised ego enters the crossing region (the agent's boxes that overlap P_t).
    ``fallback`` ``(E,)``: the predictor left the agent to a fallback at that step; recall and
    relation accuracy leave these events out (they are another predictor's samples).
    """

    step: np.ndarray  # (E,) int64
    agent_id: np.ndarray  # (E,) int64
    predicted: np.ndarray  # (E,) bool, the agent was in the step's predictions
    sample_hits: np.ndarray  # (E, K) bool
    sample_agent_first: np.ndarray  # (E, K) int64
    sample_plan_first: np.ndarray  # (E, K) int64
    predicted_relation: np.ndarray  # (E,) int8
    agent_first: np.ndarray  # (E,) int64
    ego_first: np.ndarray  # (E,) int64
    fallback: np.ndarray  # (E,) bool

    @property
    def num_events(self) -> int:
        return int(self.step.shape[0])

    @property
    def scored(self) -> np.ndarray:
        """``(E,)`` bool: the events the predictor's recall and relation accuracy count."""
        return ~self.fallback


def sample_conflicts(rec: StepRecord, rows: np.ndarray | None = None,
                     num_samples: int | None = None) -> tuple[np.ndarray, AnyTimeOverlap]:
    """Which predicted samples reveal a conflict with the nominal plan P_t: the one definition
    the metrics (recall, relation accuracy) and ``steps.jsonl`` (``step_details``) share.

    Sample k of agent row i reveals it when its boxes cross P_t in space (at any pair of
    times; on a map with two road levels, at one level: ``StepRecord.prediction_z_m``), or when
    the predictor declares that it did before the predictor re-timed it to yield
    (``StepRecord.declared_hits``, p4p). Returns ``hits`` ``(R, K)`` for the rows ``rows`` of
    ``rec.agent_ids`` (default all) and the first ``num_samples`` samples (default all), and the
    geometric overlap of the returned samples (cross steps; a declared-only sample has none).
    """
    rows = np.arange(rec.agent_ids.shape[0]) if rows is None else rows
    k = rec.predictions.shape[1] if num_samples is None else min(num_samples, rec.predictions.shape[1])
    with_heights = rec.ego_plan_z_m is not None and rec.prediction_z_m is not None
    overlap = trajectories_overlap_any_time(rec.ego_plan, rec.predictions[rows, :k], rec.ego_plan_valid,
                                            rec.prediction_valid[rows, :k],
                                            z_a=rec.ego_plan_z_m if with_heights else None,
                                            z_b=rec.prediction_z_m[rows, :k] if with_heights else None)
    hits = overlap.overlap
    if rec.declared_hits is not None:
        hits = hits | rec.declared_hits[rows, :k]
    return hits, overlap


#: Distinct sample rows (agents x samples) of the step records one ``first_crossings`` search of
#: ``sample_conflicts_of_run`` takes: a search holds about 12 kB per row (the boxes and the
#: per-step columns it prepares), so a group stays within about 6 MB; the metrics' peak on a
#: busy two-level run is about 13 MB (the per-step tests' order: 3 MB), not the 90 MB of one
#: search over all of a busy run's standing samples.
SAMPLE_ROWS_PER_SEARCH = 512


class _RecordSamples(NamedTuple):
    """The sample rows one step record puts into a search: of its ``a x k`` sample rows (agent
    rows ``rows``, first ``k`` samples, row-major), the ``distinct`` ones (row indices into the
    ``a x k``), each sample row's ``copy_of`` (index into ``distinct``), which distinct rows
    want their first steps (``first_steps``) and, per distinct row, the value of
    ``first_crossings(stop_with=...)`` (``stop_with``: its agent's position for the rows of
    which only whether any crosses is read, ``a`` + its own index for the others)."""

    a: int
    k: int
    distinct: np.ndarray  # (u,) int64
    copy_of: np.ndarray  # (a * k,) int64
    first_steps: np.ndarray  # (u,) bool
    stop_with: np.ndarray  # (u,) int64, in [0, a + u)


def _record_samples(rec: StepRecord, rows: np.ndarray, k: int, first_steps: np.ndarray | None,
                    any_only: np.ndarray | None = None) -> _RecordSamples:
    """Which of the record's sample rows are copies of their agent's first sample: the same boxes,
    validity and heights to the bit (a standing agent's samples are often one box repeated six
    times), so the same answer against the one plan of the record; each is searched once.

    Compared sample by sample with the agent's first (the boxes and heights as 64-bit words, so
    bit for bit: -0.0 is not 0.0, a NaN equals only the same NaN), not sorted as byte strings: the
    copies are an agent's own samples, and a copy not found (of another agent, or of a sample
    other than the first) is only searched once more, with the same answer."""
    a, hp = rows.size, rec.predictions.shape[2]
    boxes = np.ascontiguousarray(rec.predictions[rows, :k]).view(np.int64)  # (a, k, hp, 5) bits
    copy = (boxes == boxes[:, :1]).all(axis=(2, 3))  # (a, k)
    valid = rec.prediction_valid[rows, :k]
    copy &= (valid == valid[:, :1]).all(axis=2)
    if rec.ego_plan_z_m is not None and rec.prediction_z_m is not None:
        heights = np.ascontiguousarray(rec.prediction_z_m[rows, :k]).view(np.int64)
        copy &= (heights == heights[:, :1]).all(axis=2)
    copy[:, 0] = False  # the first sample is its own
    own = ~copy
    distinct = np.flatnonzero(own)  # every agent's first sample among them
    index_of = (np.cumsum(own) - 1).reshape(a, k)  # index into distinct of each distinct row
    copy_of = np.where(copy, index_of[:, :1], index_of).ravel().astype(np.int64)  # a copy: its agent's first
    agent = distinct // k
    # A distinct row stands for samples of its own agent only, so it wants first steps where its agent does.
    want = np.ones(distinct.size, dtype=bool) if first_steps is None else np.asarray(first_steps, dtype=bool)[agent]
    if any_only is None:
        together = np.zeros(distinct.size, dtype=bool)
    else:
        together = ~want & np.asarray(any_only, dtype=bool)[agent]
    stop_with = np.where(together, agent, a + np.arange(distinct.size)).astype(np.int64)
    return _RecordSamples(a, k, distinct, copy_of, want, stop_with)


def sample_conflicts_of_run(steps: Sequence[StepRecord], rows: Sequence[np.ndarray], num_samples: int,
                            first_steps: Sequence[np.ndarray | None] | None = None,
                            any_only: Sequence[np.ndarray | None] | None = None,
                            ) -> list[tuple[np.ndarray, FirstCrossings]]:
    """``sample_conflicts(rec, rows[r], num_samples)`` for every step record ``rec = steps[r]``
    at once, the same values to the bit: ``hits`` ``(R, k)`` and the geometric overlap's
    ``overlap``, ``first_step_a``, ``first_step_b`` ``(R, k)`` (``plan_crossings.FirstCrossings``,
    all the metrics read of it), k = ``min(num_samples, K)``. ``first_steps``: per record, ``(R,)``
    bool: the rows whose samples' ``first_step_b`` is read (None: all); the others answer -1
    there (the standing alarms read only ``hits``), which spares the search the second sweep.
    ``any_only``: per record, ``(R,)`` bool: rows (that want no first steps) of which only
    whether any of the k samples crosses is read (None: none): once one of a row's samples
    crosses P_t, its others are not searched on, and answer no crossing unless they were found
    to cross by then; ``hits.any(axis=1)`` is that of the whole search, to the bit.

    One ``plan_crossings.first_crossings`` over the run's plans and samples instead of an any-time
    test per step: a metric reads only where each sample first crosses the plan, and the run-wide
    search stops at the first crossing (docs/metrics.md, "Cost"). A sample row that repeats
    another of its record to the bit is searched once (``_record_samples``).

    The records are searched in groups of at most ``SAMPLE_ROWS_PER_SEARCH`` distinct sample
    rows: every pair is answered on its own, so the grouping changes no value, and it bounds the
    copies of the samples' boxes (a busy run's standing alarms are about 80 records x 60 agents x
    6 samples x 80 steps, 90 MB of boxes as one array)."""
    out = [(np.zeros((0, min(num_samples, rec.predictions.shape[1])), dtype=bool),
            FirstCrossings(*(np.zeros((0, min(num_samples, rec.predictions.shape[1])), dtype=d)
                             for d in (bool, np.int64, np.int64)))) for rec in steps]
    group: list[tuple[int, _RecordSamples]] = []
    group_rows = 0
    for r, rec in enumerate(steps):
        if rows[r].size == 0 or min(num_samples, rec.predictions.shape[1]) == 0:
            continue
        samples = _record_samples(rec, rows[r], min(num_samples, rec.predictions.shape[1]),
                                  None if first_steps is None else first_steps[r],
                                  None if any_only is None else any_only[r])
        n = samples.distinct.size
        if group and group_rows + n > SAMPLE_ROWS_PER_SEARCH:
            _sample_conflicts_of_records(steps, rows, group, out)
            group, group_rows = [], 0
        group.append((r, samples))
        group_rows += n
    if group:
        _sample_conflicts_of_records(steps, rows, group, out)
    return out


def _sample_conflicts_of_records(steps: Sequence[StepRecord], rows: Sequence[np.ndarray],
                                 used: list[tuple[int, _RecordSamples]], out: list) -> None:
    """``sample_conflicts_of_run``'s answers for the records ``used`` (each with its distinct
    sample rows), written into ``out``: one ``first_crossings`` search over their plans and
    distinct samples."""
    plan_steps = max(steps[r].ego_plan.shape[0] for r, _ in used)
    sample_steps = max(steps[r].predictions.shape[2] for r, _ in used)
    plans = np.zeros((len(used), plan_steps, BOX_DIM))
    plan_valid = np.zeros((len(used), plan_steps), dtype=bool)
    plan_z = np.full((len(used), plan_steps), np.nan)
    # The distinct sample rows of the records one after the other, written in place.
    sizes = [samples.distinct.size for _, samples in used]
    starts = np.cumsum([0] + sizes).tolist()
    boxes = np.zeros((starts[-1], sample_steps, BOX_DIM))
    valid = np.zeros((starts[-1], sample_steps), dtype=bool)
    z = np.full((starts[-1], sample_steps), np.nan)
    stop_with = np.empty(starts[-1], dtype=np.int64)
    values = 0  # stop_with values used by the records before
    for u, (r, samples) in enumerate(used):
        rec = steps[r]
        h, hp, k = rec.ego_plan.shape[0], rec.predictions.shape[2], samples.k
        plans[u, :h], plan_valid[u, :h] = rec.ego_plan, rec.ego_plan_valid
        with_heights = rec.ego_plan_z_m is not None and rec.prediction_z_m is not None
        if with_heights:
            plan_z[u, :h] = rec.ego_plan_z_m
        # Row d of the a x k sample rows is sample d % k of agent row rows[r][d // k].
        agent, sample = rows[r][samples.distinct // k], samples.distinct % k
        mine = slice(starts[u], starts[u + 1])
        boxes[mine, :hp] = rec.predictions[agent, sample]
        valid[mine, :hp] = rec.prediction_valid[agent, sample]
        if with_heights:
            z[mine, :hp] = rec.prediction_z_m[agent, sample]
        stop_with[mine] = values + samples.stop_with
        values += samples.a + sizes[u]
    plan_of = np.repeat(np.arange(len(used)), sizes)
    first_b_of = np.concatenate([samples.first_steps for _, samples in used])
    found = first_crossings(plans, plan_valid, plan_z, boxes, valid, z, plan_of, first_b_of=first_b_of,
                            stop_with=stop_with)
    start = 0
    for r, samples in used:
        a, k, n = samples.a, samples.k, samples.distinct.size
        part = FirstCrossings(*(f[start : start + n][samples.copy_of].reshape(a, k) for f in found))
        start += n
        hits = part.overlap
        if steps[r].declared_hits is not None:
            hits = hits | steps[r].declared_hits[rows[r], :k]
        out[r] = (hits, part)


def _window(run: RunRecord, step: int, horizon: int) -> tuple[np.ndarray, np.ndarray]:
    """Absolute steps step+1 .. step+horizon and whether each is inside the run."""
    idx = step + 1 + np.arange(horizon)
    inside = idx <= run.last_step
    return np.minimum(idx, run.num_steps - 1), inside


def scored_agents(run: RunRecord, step: int, rule: RelevanceRule) -> np.ndarray:
    """``(A,)`` bool: the run's agents that ``rule`` admits at ``step`` (valid there and, where
    the rule has a distance, close enough to the ego), from the run's own boxes."""
    xy = run.agent_boxes[:, step, [BoxColumn.X, BoxColumn.Y]]
    ego_xy = run.ego_boxes[step, [BoxColumn.X, BoxColumn.Y]]
    return rule.admits(xy, run.agent_valid[:, step], ego_xy, bool(run.ego_valid[step]))


class _RecordAgents(NamedTuple):
    """Who is who in each step record, worked out once per run (memoised on the log: the events,
    the sample search and the alarms each looked agents up record by record, by dictionaries of
    ids): per record ``r`` and run agent ``a``, ``admitted[r, a]`` (the relevance rule admits it
    at the record's step, ``scored_agents``), ``prediction_row[r, a]`` (its row in the record's
    ``agent_ids``, -1: no samples kept), ``predicted[r, a]`` / ``fallback[r, a]`` (among
    ``all_predicted_ids`` / ``all_fallback_ids``); ``run_rows[r]``: the run row of each of the
    record's agent rows (-1: not an agent of the run)."""

    admitted: np.ndarray  # (S, A) bool
    prediction_row: np.ndarray  # (S, A) int64
    predicted: np.ndarray  # (S, A) bool
    fallback: np.ndarray  # (S, A) bool
    run_rows: list[np.ndarray]  # per record (A_r,) int64


def _run_rows_of(run: RunRecord, ids: np.ndarray) -> np.ndarray:
    """``(n,)`` the run row of each of ``ids`` (-1: not an agent of the run; the run's ids are
    unique, ``RunRecord.validate``)."""
    ids = np.asarray(ids).ravel()
    if run.agent_ids.size == 0 or ids.size == 0:
        return np.full(ids.size, -1, dtype=np.int64)
    order = np.argsort(run.agent_ids, kind="stable")
    known = run.agent_ids[order]
    at = np.minimum(np.searchsorted(known, ids), known.size - 1)
    return np.where(known[at] == ids, order[at], -1).astype(np.int64)


def _record_agents(log: ScenarioLog) -> _RecordAgents:
    """The log's ``_RecordAgents`` (memoised on the log)."""
    if "record_agents" in log._cache:
        return log._cache["record_agents"]
    run, steps = log.run, log.steps
    shape = (len(steps), run.agent_ids.shape[0])
    at = np.array([rec.step for rec in steps], dtype=np.int64)
    admitted = log.relevance.admits_at_steps(run.agent_boxes[:, at][..., [BoxColumn.X, BoxColumn.Y]],
                                             run.agent_valid[:, at], run.ego_boxes[at][:, [BoxColumn.X, BoxColumn.Y]],
                                             run.ego_valid[at]).T.reshape(shape)

    def rows_of(lists: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        sizes = np.array([np.asarray(ids).size for ids in lists], dtype=np.int64)
        flat = np.concatenate([np.asarray(ids).ravel() for ids in lists]) if lists else np.zeros(0, dtype=np.int64)
        record = np.repeat(np.arange(len(lists)), sizes)
        local = np.arange(flat.size) - np.repeat(np.cumsum(sizes) - sizes, sizes)
        return _run_rows_of(run, flat), record, local

    rows, record, local = rows_of([rec.agent_ids for rec in steps])
    known = rows >= 0
    prediction_row = np.full(shape, -1, dtype=np.int64)
    prediction_row[record[known], rows[known]] = local[known]
    run_rows = np.split(rows, np.cumsum([rec.agent_ids.shape[0] for rec in steps])[:-1]) if steps else []
    member = []
    for lists in ([rec.all_predicted_ids for rec in steps], [rec.all_fallback_ids for rec in steps]):
        rows, record, _ = rows_of(lists)
        mask = np.zeros(shape, dtype=bool)
        mask[record[rows >= 0], rows[rows >= 0]] = True
        member.append(mask)
    out = _RecordAgents(admitted, prediction_row, member[0], member[1], run_rows)
    log._cache["record_agents"] = out
    return out


def _events_at_step(run: RunRecord, rec: StepRecord, num_samples: int,
                    rule: RelevanceRule = DEFAULT_RELEVANCE) -> dict[str, np.ndarray]:
    """The conflict events of one step record by the definition, two any-time tests (the sample
    fields left empty): the reference ``_realised_events`` equals to the bit for every record
    (``tests/test_plan_crossings.py``), and the empty events' shapes of a run without records."""
    t = rec.step
    horizon = rec.ego_plan.shape[0]
    idx, inside = _window(run, t, horizon)
    # F_a,t: realised boxes t+1..end of the agents the rule admits at t (valid at t).
    future = run.agent_boxes[:, idx]
    future_valid = run.agent_valid[:, idx] & inside & scored_agents(run, t, rule)[:, None]
    with_heights = rec.ego_plan_z_m is not None and run.agent_z_m is not None and run.ego_z_m is not None
    future_z = run.agent_z_m[:, idx] if with_heights else None
    real = trajectories_overlap_any_time(rec.ego_plan, future, rec.ego_plan_valid, future_valid,
                                         z_a=rec.ego_plan_z_m if with_heights else None, z_b=future_z)
    ev = np.flatnonzero(real.overlap)
    e = ev.size
    out = {
        "step": np.full(e, t, dtype=np.int64),
        "agent_id": run.agent_ids[ev].astype(np.int64),
        "agent_first": t + 1 + real.first_step_b[ev],
        "predicted": np.zeros(e, dtype=bool),
        "sample_hits": np.zeros((e, num_samples), dtype=bool),
        "sample_agent_first": np.full((e, num_samples), -1, dtype=np.int64),
        "sample_plan_first": np.full((e, num_samples), -1, dtype=np.int64),
        "predicted_relation": np.full(e, Relation.UNKNOWN, dtype=np.int8),
        "ego_first": np.full(e, -1, dtype=np.int64),
        "fallback": np.zeros(e, dtype=bool),
    }
    if e == 0:
        return out

    # Realised ego entering the crossing region: the agent's boxes that overlap P_t.
    ego = trajectories_overlap_any_time(
        run.ego_boxes[idx], future[ev], run.ego_valid[idx] & inside, real.touched_b[ev],
        z_a=run.ego_z_m[idx] if with_heights else None, z_b=future_z[ev] if with_heights else None,
    )
    out["ego_first"] = np.where(ego.overlap, t + 1 + ego.first_step_a, -1)

    # Predictions of the same agents at this step (samples kept only where they can cross P_t):
    # their sample fields are filled for the whole run at once (``_fill_sample_fields``).
    out["predicted"] = np.isin(out["agent_id"], rec.all_predicted_ids)
    out["fallback"] = np.isin(out["agent_id"], rec.all_fallback_ids)
    return out


def _members(values: np.ndarray, of: np.ndarray) -> np.ndarray:
    """``np.isin(values, of)`` of one record's short id arrays, by one broadcast comparison
    (``np.isin`` costs about 100 microseconds a call; the metrics make a few per step record)."""
    values, of = np.asarray(values).ravel(), np.asarray(of).ravel()
    if values.size * of.size > 1 << 16:
        return np.isin(values, of)
    return (values[:, None] == of[None, :]).any(axis=1)


def _event_fields(log: ScenarioLog, ev_rec: np.ndarray, ev_agent: np.ndarray, agent_first: np.ndarray,
                  ego_first: np.ndarray, num_samples: int) -> list[dict[str, np.ndarray]]:
    """Per step record, the ``ConflictEvents`` fields of its events (records ``ev_rec``,
    non-decreasing, with the run's agent rows ``ev_agent``, their realised ``agent_first`` and
    ``ego_first``); the sample fields empty. Made for the run at once, each record's fields a
    slice of them (nothing writes into them)."""
    agents = _record_agents(log)
    e = ev_rec.size
    fields = {
        "step": np.array([rec.step for rec in log.steps], dtype=np.int64)[ev_rec],
        "agent_id": log.run.agent_ids[ev_agent].astype(np.int64),
        "agent_first": np.asarray(agent_first, dtype=np.int64),
        "predicted": agents.predicted[ev_rec, ev_agent],
        "sample_hits": np.zeros((e, num_samples), dtype=bool),
        "sample_agent_first": np.full((e, num_samples), -1, dtype=np.int64),
        "sample_plan_first": np.full((e, num_samples), -1, dtype=np.int64),
        "predicted_relation": np.full(e, Relation.UNKNOWN, dtype=np.int8),
        "ego_first": np.asarray(ego_first, dtype=np.int64),
        "fallback": agents.fallback[ev_rec, ev_agent],
    }
    bounds = np.searchsorted(ev_rec, np.arange(len(log.steps) + 1)).tolist()
    return [{name: values[lo:hi] for name, values in fields.items()} for lo, hi in zip(bounds[:-1], bounds[1:])]


def _realised_events(log: ScenarioLog, num_samples: int) -> list[dict[str, np.ndarray]]:
    """``_events_at_step`` of every step record, the same values to the bit, from three
    run-wide searches (``plan_crossings.first_crossings``) instead of two any-time tests per step.

    The realised futures of consecutive steps are the same run-long boxes seen through a window
    shifted by one step, so each search takes the agents' (and the ego's) run-long boxes once,
    with each (step, agent) pair's window as the steps it looks at:

    1. each step's plan against each scored agent's window: the events, and each one's first
       touching step (``agent_first``);
    2. which agent steps of the window touch the plan (the crossing region), asked only of the
       steps some realised ego box overlaps in plan view at all (the others cannot give the ego's
       entry), each as a one-step trajectory;
    3. the ego's window against each event agent's crossing region: the ego's first entry
       (``ego_first``).
    """
    run, steps = log.run, log.steps
    if not steps:
        return []
    num_steps = run.num_steps
    plan_steps = max(rec.ego_plan.shape[0] for rec in steps)
    plans = np.zeros((len(steps), plan_steps, BOX_DIM))
    plan_valid = np.zeros((len(steps), plan_steps), dtype=bool)
    plan_z = np.full((len(steps), plan_steps), np.nan)
    heights = np.zeros(len(steps), dtype=bool)
    last_window_step = np.zeros(len(steps), dtype=np.int64)
    for r, rec in enumerate(steps):
        h = rec.ego_plan.shape[0]
        plans[r, :h], plan_valid[r, :h] = rec.ego_plan, rec.ego_plan_valid
        heights[r] = rec.ego_plan_z_m is not None and run.agent_z_m is not None and run.ego_z_m is not None
        if heights[r]:
            plan_z[r, :h] = rec.ego_plan_z_m
        last_window_step[r] = min(rec.step + h, run.last_step)
    # Every (record, agent) pair the rule admits, by record then agent.
    pair_rec, pair_agent = np.nonzero(_record_agents(log).admitted)
    # F_a,t: absolute steps t+1 .. min(t+H, last_step).
    step_of = np.array([rec.step for rec in steps], dtype=np.int64)
    pair_lo, pair_hi = step_of[pair_rec] + 1, last_window_step[pair_rec]
    absolute = np.arange(num_steps)
    window = (absolute >= pair_lo[:, None]) & (absolute <= pair_hi[:, None])  # (P, T)
    real = first_crossings(plans, plan_valid, plan_z, run.agent_boxes, run.agent_valid, run.agent_z_m,
                           pair_rec, pair_agent, steps_b=window)
    ev = np.flatnonzero(real.overlap)
    ev_rec, ev_agent, agent_first = pair_rec[ev], pair_agent[ev], real.first_step_b[ev]
    ego_first = np.full(ev.size, -1, dtype=np.int64)
    if ev.size:
        # Agent steps some valid ego box overlaps in plan view (a superset of those it can enter).
        agents = np.unique(ev_agent)
        single = run.agent_boxes[agents].reshape(-1, 1, BOX_DIM)
        egoable = np.zeros(run.agent_valid.shape, dtype=bool)
        egoable[agents] = first_crossings(run.ego_boxes[None], run.ego_valid[None], None, single,
                                          run.agent_valid[agents].reshape(-1, 1), None,
                                          np.zeros(single.shape[0], dtype=np.int64),
                                          first_b_of=np.zeros(single.shape[0], dtype=bool)).overlap.reshape(agents.size, -1)
        # The crossing region of each event, where it matters: the first touching step, and the
        # later window steps the ego can enter that touch the plan.
        region = np.zeros((ev.size, num_steps), dtype=bool)
        region[np.arange(ev.size), agent_first] = True
        ask = window[ev] & egoable[ev_agent] & (absolute > agent_first[:, None])
        e3, s3 = np.nonzero(ask)
        if e3.size:
            z3 = None if run.agent_z_m is None else run.agent_z_m[ev_agent[e3], s3][:, None]
            region[e3, s3] = first_crossings(plans, plan_valid, plan_z, run.agent_boxes[ev_agent[e3], s3][:, None],
                                             run.agent_valid[ev_agent[e3], s3][:, None], z3, ev_rec[e3],
                                             first_b_of=np.zeros(e3.size, dtype=bool)).overlap
        # The ego's window against the region: with the plan's heights where the step had them.
        ego = np.stack([run.ego_boxes, run.ego_boxes])
        ego_z = np.full((2, num_steps), np.nan)
        if run.ego_z_m is not None:
            ego_z[0] = run.ego_z_m
        entered = first_crossings(ego, np.stack([run.ego_valid, run.ego_valid]), ego_z, run.agent_boxes, run.agent_valid,
                                  run.agent_z_m, np.where(heights[ev_rec], 0, 1), ev_agent,
                                  steps_a=window[ev], steps_b=region,
                                  first_b_of=np.zeros(ev.size, dtype=bool))
        ego_first = np.where(entered.overlap, entered.first_step_a, -1)
    return _event_fields(log, ev_rec, ev_agent, agent_first, ego_first, num_samples)


def _prediction_rows(rec: StepRecord, agent_ids: np.ndarray) -> np.ndarray:
    """``(n,)`` row of each of ``agent_ids`` in ``rec.agent_ids`` (-1: no samples kept for it)."""
    row_of = {int(i): r for r, i in enumerate(rec.agent_ids.tolist())}
    return np.array([row_of.get(int(i), -1) for i in agent_ids.tolist()], dtype=np.int64)


#: The samples of each event's agent the recall and relation metrics read (top-1, top-6).
EVENT_SAMPLES = max(TOP_K_VALUES + (RELATION_TOP_K,))


def _realised_event_parts(log: ScenarioLog) -> list[dict[str, np.ndarray]]:
    """``_realised_events`` of the log, per step record (memoised on the log: the conflict events
    and the sample search both read it; neither writes into it)."""
    if "realised_events" not in log._cache:
        log._cache["realised_events"] = _realised_events(log, EVENT_SAMPLES)
    return log._cache["realised_events"]


def _event_prediction_rows(log: ScenarioLog) -> list[np.ndarray]:
    """Per step record, the prediction row of each of its events' agents (-1: no samples kept
    for it), ``_prediction_rows`` of the record's events, for the run at once (memoised)."""
    if "event_prediction_rows" not in log._cache:
        parts = _realised_event_parts(log)
        sizes = [p["agent_id"].size for p in parts]
        run_rows = _run_rows_of(log.run, np.concatenate([p["agent_id"] for p in parts]) if parts else np.zeros(0))
        rows = _record_agents(log).prediction_row[np.repeat(np.arange(len(parts)), sizes), run_rows]
        log._cache["event_prediction_rows"] = np.split(rows, np.cumsum(sizes)[:-1]) if parts else []
    return log._cache["event_prediction_rows"]


def _fill_sample_fields(steps: Sequence[StepRecord], event_rows: list[np.ndarray],
                        merged: dict[str, np.ndarray], samples: "ScoredSamples") -> None:
    """The sample fields of each step's events in ``merged`` (the step records' events one after
    the other, their agents' prediction rows ``event_rows``, ``_event_prediction_rows``):
    ``sample_conflicts`` of the event agents' first ``EVENT_SAMPLES`` samples against P_t, read
    from the run's one sample search (``scored_samples``)."""
    start = 0
    for rec, row, searched, (hits, pred) in zip(steps, event_rows, samples.rows, samples.answers):
        e = row.size
        view = {name: merged[name][start : start + e] for name in
                ("sample_hits", "sample_agent_first", "sample_plan_first", "predicted_relation")}
        start += e
        has = row >= 0
        if not has.any():
            continue
        at = np.searchsorted(searched, row[has])
        t, k = rec.step, min(EVENT_SAMPLES, hits.shape[1])
        overlap = pred.overlap[at, :k]
        view["sample_hits"][has, :k] = hits[at, :k]
        view["sample_agent_first"][has, :k] = np.where(overlap, t + 1 + pred.first_step_b[at, :k], -1)
        view["sample_plan_first"][has, :k] = np.where(overlap, t + 1 + pred.first_step_a[at, :k], -1)
        if rec.relations is not None:
            view["predicted_relation"][has] = rec.relations[row[has]]


def conflict_events(log: ScenarioLog) -> ConflictEvents:
    """The conflict events of a scenario (memoised on the log).

    At each step record t, agent a (valid at t) conflicts when some valid box of its realised
    future F_a,t (t+1 .. min(t+H, last_step)) overlaps some valid box of the nominal plan P_t.
    """
    if "conflict_events" in log._cache:
        return log._cache["conflict_events"]
    parts = _realised_event_parts(log)
    keys = ConflictEvents.__dataclass_fields__.keys()
    if parts:
        merged = {k: np.concatenate([p[k] for p in parts]) for k in keys}
        _fill_sample_fields(log.steps, _event_prediction_rows(log), merged, scored_samples(log))
    else:
        merged = _events_at_step(log.run, _empty_step(log), EVENT_SAMPLES)
    events = ConflictEvents(**merged)
    log._cache["conflict_events"] = events
    return events


def _empty_step(log: ScenarioLog) -> StepRecord:
    """A step record with no plan, used to build an empty ``ConflictEvents`` of the right shapes."""
    return StepRecord(
        step=log.run.current_step,
        ego_plan=np.zeros((1, BOX_DIM)),
        ego_plan_valid=np.zeros(1, dtype=bool),
        agent_ids=np.zeros(0, dtype=np.int64),
        predictions=np.zeros((0, 1, 1, BOX_DIM)),
        prediction_valid=np.zeros((0, 1, 1), dtype=bool),
    )


@register_metric("conflict_events")
def conflict_event_count(log: ScenarioLog) -> MetricResult:
    """Number of conflict events in the scenario (pooled: mean per scenario); the same events
    for every predictor (the relevance rule's agents).

    info: ``steps`` and ``agent_ids`` of the events (absolute steps), ``fallback`` (events of
    agents the predictor left to a fallback, which its recall leaves out).
    """
    ev = conflict_events(log)
    return _result(float(ev.num_events), True, 1, steps=ev.step, agent_ids=ev.agent_id,
                   fallback=int(ev.fallback.sum()))


def _recall(log: ScenarioLog, top_k: int) -> MetricResult:
    """Over the scored events (those not left to a fallback): the share identified. An event
    whose agent the predictor did not predict, or whose samples never came near P_t, is a miss."""
    ev = conflict_events(log)
    scored = ev.scored
    n = int(scored.sum())
    fallback = int(ev.fallback.sum())
    if n == 0:
        return _result(float("nan"), False, 0, identified=0, unpredicted=0, fallback=fallback)
    identified = ev.sample_hits[scored, :top_k].any(axis=1)
    return _result(
        float(identified.mean()),
        True,
        n,
        identified=int(identified.sum()),
        unpredicted=int((~ev.predicted[scored]).sum()),
        fallback=fallback,
    )


@register_metric("recall_top1")
def recall_top1(log: ScenarioLog) -> MetricResult:
    """Share of conflict events whose agent's top-1 sample overlaps P_t in space."""
    return _recall(log, 1)


@register_metric("recall_top6")
def recall_top6(log: ScenarioLog) -> MetricResult:
    """Share of conflict events for which one of the agent's top-6 samples overlaps P_t."""
    return _recall(log, 6)


def realised_relations(ev: ConflictEvents) -> np.ndarray:
    """``(E,)`` int8: who first occupied the crossing region in the run.

    The agent's entry step is ``agent_first`` (it always exists: an event means the agent's
    realised boxes overlap P_t); the ego's is ``ego_first``. The earlier one passes; an ego that
    never enters the region within the window let the agent pass. A tie is ``UNKNOWN``.
    """
    out = np.full(ev.num_events, Relation.AGENT_PASSES, dtype=np.int8)
    ego_reached = ev.ego_first >= 0
    out[ego_reached & (ev.ego_first < ev.agent_first)] = Relation.AGENT_YIELDS
    out[ego_reached & (ev.ego_first == ev.agent_first)] = Relation.UNKNOWN
    return out


def predicted_relations(ev: ConflictEvents, top_k: int = RELATION_TOP_K) -> np.ndarray:
    """``(E,)`` int8: the predicted relation; ``UNKNOWN`` where no top-K sample crosses P_t.

    The relation predictor's output where there is one; otherwise the top-ranked crossing
    sample decides: the agent passes if that sample enters the plan's path no later than the
    plan enters the sample's path (a tie counts as the agent passing: the cautious reading).
    """
    hits = ev.sample_hits[:, :top_k]
    any_hit = hits.any(axis=1)
    best = np.argmax(hits, axis=1)
    rows = np.arange(ev.num_events)
    agent_first = ev.sample_agent_first[rows, best]
    plan_first = ev.sample_plan_first[rows, best]
    from_samples = np.where(agent_first <= plan_first, Relation.AGENT_PASSES, Relation.AGENT_YIELDS)
    out = np.where(ev.predicted_relation != Relation.UNKNOWN, ev.predicted_relation, from_samples)
    return np.where(any_hit, out, Relation.UNKNOWN).astype(np.int8)


@register_metric("relation_accuracy")
def relation_accuracy(log: ScenarioLog) -> MetricResult:
    """Over the scored events identified with top-6, the share whose predicted relation matches
    the realised one. Events with an undecidable realised relation (a tie) are left out and counted
    in ``info['undecided']``; ``info['ego_never_entered']`` counts events the ego never reached.
    """
    ev = conflict_events(log)
    identified = ev.sample_hits[:, :RELATION_TOP_K].any(axis=1) & ev.scored
    real = realised_relations(ev)
    decided = identified & (real != Relation.UNKNOWN)
    info = {
        "identified": int(identified.sum()),
        "undecided": int((identified & (real == Relation.UNKNOWN)).sum()),
        "ego_never_entered": int((identified & (ev.ego_first < 0)).sum()),
    }
    n = int(decided.sum())
    if n == 0:
        return _result(float("nan"), False, 0, **info)
    pred = predicted_relations(ev)
    return _result(float((pred[decided] == real[decided]).mean()), True, n, **info)


# --------------------------------------------------------------------------------------------
# False alarms on standing agents
# --------------------------------------------------------------------------------------------

#: An agent stands at step t when its speed into t is under this (m/s): the physics predictors'
#: ``PARKED_SPEED_MPS`` (``predictors.physics``; the evaluation layer sits below the predictors,
#: so the value is repeated here and ``tests/test_standing_alarms.py`` pins the two equal).
STANDING_SPEED_MPS = 0.3

#: The false-alarm rate judges the same top-6 samples as ``recall_top6``.
ALARM_TOP_K = 6


def _standing_at_steps(run: RunRecord, steps: np.ndarray) -> np.ndarray:
    """``(S, A)``: ``standing_agents`` at each of ``steps``, the same values (elementwise)."""
    steps = np.asarray(steps, dtype=np.int64)
    before = np.maximum(steps - 1, 0)
    both = run.agent_valid[:, before] & run.agent_valid[:, steps] & (steps >= 1)  # (A, S)
    moved = run.agent_boxes[:, steps, :2] - run.agent_boxes[:, before, :2]
    moved_m = np.hypot(moved[..., 0], moved[..., 1])
    return (both & (np.where(both, moved_m, np.inf) < STANDING_SPEED_MPS * STEP_S)).T


def standing_agents(run: RunRecord, step: int) -> np.ndarray:
    """``(A,)`` bool: agents valid at ``step - 1`` and ``step`` whose box centre moved less than
    ``STANDING_SPEED_MPS`` x ``STEP_S`` into ``step`` (an agent that just appeared has no speed
    in the record and is not counted as standing)."""
    if step < 1:
        return np.zeros(run.agent_ids.shape[0], dtype=bool)
    both = run.agent_valid[:, step - 1] & run.agent_valid[:, step]
    moved_m = np.hypot(*(run.agent_boxes[:, step, :2] - run.agent_boxes[:, step - 1, :2]).T)
    return both & (np.where(both, moved_m, np.inf) < STANDING_SPEED_MPS * STEP_S)


@dataclass(frozen=True)
class StandingAlarms:
    """Every (step, agent) pair where a scored agent stood and its top-6 samples crossed P_t:
    ``step``, ``agent_id`` ``(N,)``; ``conflict`` ``(N,)``: the pair is also a conflict event
    (the agent's realised future did cross P_t)."""

    step: np.ndarray  # (N,) int64
    agent_id: np.ndarray  # (N,) int64
    conflict: np.ndarray  # (N,) bool


def _standing_rows(log: ScenarioLog) -> list[np.ndarray]:
    """Per step record, the prediction rows the alarms judge: agents the relevance rule admits
    there that stand (``standing_agents``) and that the predictor did not leave to a fallback."""
    agents = _record_agents(log)
    standing = agents.admitted & _standing_at_steps(log.run, np.array([rec.step for rec in log.steps], dtype=np.int64))
    rows_of_steps = []
    for r, rec in enumerate(log.steps):
        candidates = standing[r]
        run_rows = agents.run_rows[r]
        keep = (run_rows >= 0) & ~agents.fallback[r, run_rows]
        keep[keep] = candidates[run_rows[keep]]
        rows_of_steps.append(np.flatnonzero(keep))
    return rows_of_steps


class ScoredSamples(NamedTuple):
    """The sample tests the metrics read, for every step record: the prediction ``rows`` tested
    (sorted) and their ``answers`` (``sample_conflicts_of_run``: ``hits`` and the crossings of
    their first ``max(EVENT_SAMPLES, ALARM_TOP_K)`` samples; first steps of the event rows only,
    and of the rows only the alarms read only whether any sample crosses, ``hits.any(axis=1)``)."""

    rows: list[np.ndarray]
    answers: list[tuple[np.ndarray, FirstCrossings]]
    standing: list[np.ndarray]  # per record, the rows the alarms judge (``_standing_rows``)


def scored_samples(log: ScenarioLog) -> ScoredSamples:
    """One sample search for the conflict events and the standing alarms (memoised on the log).

    The recall and relation metrics read the event agents' samples (whether and where they first
    cross P_t), the alarms the standing agents' (whether they cross): a row both need is tested
    once, and the rows only the alarms need skip the search for their first steps. Each answer
    is that of ``sample_conflicts`` of its row alone, to the bit."""
    if "scored_samples" in log._cache:
        return log._cache["scored_samples"]
    rows, first_steps, standing_rows = [], [], _standing_rows(log)
    for event_rows, standing in zip(_event_prediction_rows(log), standing_rows):
        event_rows = event_rows[event_rows >= 0]
        searched = np.union1d(event_rows, standing).astype(np.int64)
        rows.append(searched)
        first_steps.append(_members(searched, event_rows))
    # The alarm-only rows are read only as "some of the top-6 crosses" (when the search takes no
    # more samples than the alarms judge): their samples stop at the first that crosses.
    any_only = [~f for f in first_steps] if EVENT_SAMPLES <= ALARM_TOP_K else None
    out = ScoredSamples(rows, sample_conflicts_of_run(log.steps, rows, max(EVENT_SAMPLES, ALARM_TOP_K), first_steps,
                                                      any_only), standing_rows)
    log._cache["scored_samples"] = out
    return out


def standing_alarms(log: ScenarioLog) -> StandingAlarms:
    """The predicted conflicts of standing agents (memoised on the log).

    At each step record t: the agents the relevance rule admits at t that stand there
    (``standing_agents``), that the predictor did not leave to a fallback, and some of whose
    top-6 samples reveal a conflict with P_t (``sample_conflicts``, the recall's test). Each is
    checked against the conflict events: a pair that is no event is a false alarm.
    """
    if "standing_alarms" in log._cache:
        return log._cache["standing_alarms"]
    events = conflict_events(log)
    event_pairs = set(zip(events.step.tolist(), events.agent_id.tolist()))
    samples = scored_samples(log)
    steps, ids = [], []
    for rec, rows, searched, (hits, _) in zip(log.steps, samples.standing, samples.rows, samples.answers):
        if rows.size == 0:
            continue
        alarmed = rows[hits[np.searchsorted(searched, rows), :ALARM_TOP_K].any(axis=1)]
        steps.extend([rec.step] * alarmed.size)
        ids.extend(rec.agent_ids[alarmed].tolist())
    conflict = np.array([(s, i) in event_pairs for s, i in zip(steps, ids)], dtype=bool)
    out = StandingAlarms(np.asarray(steps, dtype=np.int64), np.asarray(ids, dtype=np.int64), conflict)
    log._cache["standing_alarms"] = out
    return out


@register_metric("standing_false_alarm_rate")
def standing_false_alarm_rate(log: ScenarioLog) -> MetricResult:
    """Over the (step, agent) pairs where a scored agent stood and one of its top-6 samples
    crossed P_t, the share whose realised future did not cross P_t (no conflict event: the
    agent stayed, or went elsewhere, within the event's window). Pooled over the pairs
    (``count``); invalid where there is none. info: ``alarms`` (the pairs), ``false_alarms``,
    ``agents`` (distinct agents among the pairs), ``steps`` and ``agent_ids`` of the false ones.
    """
    alarms = standing_alarms(log)
    n = int(alarms.step.shape[0])
    false = ~alarms.conflict
    info = {"alarms": n, "false_alarms": int(false.sum()), "agents": len(set(alarms.agent_id.tolist())),
            "steps": alarms.step[false], "agent_ids": alarms.agent_id[false]}
    if n == 0:
        return _result(float("nan"), False, 0, **info)
    return _result(float(false.mean()), True, n, **info)


# --------------------------------------------------------------------------------------------
# Displacement errors
# --------------------------------------------------------------------------------------------


def _displacement_errors(log: ScenarioLog) -> tuple[np.ndarray, np.ndarray, dict[str, Any]]:
    """Per-agent minADE and minFDE (m) of the first step record's prediction.

    Agents: predicted there, admitted by the relevance rule at that step (valid there), with at
    least one valid realised step in the horizon, and not left to a fallback by the predictor
    (``info['fallback']`` counts those left out). minADE and minFDE take their minimum over the samples independently (as the WOMD
    motion metrics do). A sample contributes to ADE over the steps where both it and the
    realised state are valid, and to FDE only if it is valid at the agent's last valid step.
    """
    if "displacement" in log._cache:
        return log._cache["displacement"]
    run = log.run
    empty = (np.zeros(0), np.zeros(0), {"step": -1, "agent_ids": np.zeros(0, dtype=np.int64), "fallback": 0})
    if not log.steps:
        return empty
    rec = log.steps[0]
    t = rec.step
    _, k, horizon, _ = rec.predictions.shape
    idx, inside = _window(run, t, horizon)
    row_in_run = {int(i): r for r, i in enumerate(run.agent_ids.tolist())}
    # The agents scored (in the record's row order), then their errors all at once: each value
    # is reduced over the same axis of the same length as agent by agent, so the same bits.
    run_rows = np.array([row_in_run.get(i, -1) for i in rec.agent_ids.tolist()], dtype=np.int64)
    known = run_rows >= 0
    candidate = known & scored_agents(run, t, log.relevance)[run_rows]
    candidate &= (run.agent_valid[run_rows][:, idx] & inside).any(axis=1)  # some valid realised step
    left = candidate & _members(rec.agent_ids, rec.all_fallback_ids)
    fallback = int(left.sum())
    p_rows = np.flatnonzero(candidate & ~left)
    r_rows = run_rows[p_rows]
    real_valid = run.agent_valid[r_rows[:, None], idx] & inside  # (n, H)
    # |sample - realised| as np.linalg.norm(axis=-1) makes it (sqrt of dx*dx + dy*dy, in that
    # order), without its reduction over an axis of two.
    dx = rec.predictions[p_rows, :, :, BoxColumn.X] - run.agent_boxes[r_rows[:, None], idx, BoxColumn.X][:, None]
    dy = rec.predictions[p_rows, :, :, BoxColumn.Y] - run.agent_boxes[r_rows[:, None], idx, BoxColumn.Y][:, None]
    err = np.sqrt(dx * dx + dy * dy)  # (n, K, H)
    both = rec.prediction_valid[p_rows] & real_valid[:, None, :]
    n = both.sum(axis=2)
    with np.errstate(invalid="ignore", divide="ignore"):
        sample_ade = np.where(n > 0, np.where(both, err, 0.0).sum(axis=2) / n, np.inf)  # (n, K)
    last = horizon - 1 - np.argmax(real_valid[:, ::-1], axis=1)  # each agent's last valid step
    agents = np.arange(p_rows.size)
    sample_fde = np.where(rec.prediction_valid[p_rows, :, last].reshape(p_rows.size, k),
                          err[agents, :, last], np.inf)  # (n, K)
    scored = np.isfinite(sample_ade).any(axis=1) & np.isfinite(sample_fde).any(axis=1)
    ade, fde = sample_ade[scored].min(axis=1), sample_fde[scored].min(axis=1)
    ids = rec.agent_ids[p_rows[scored]].astype(np.int64)
    out = (ade, fde, {"step": t, "agent_ids": ids, "samples": k, "fallback": fallback})
    log._cache["displacement"] = out
    return out


@register_metric("min_ade_m")
def min_ade_m(log: ScenarioLog) -> MetricResult:
    """Mean over agents of the best sample's average displacement (m), first-step prediction."""
    ade, _, info = _displacement_errors(log)
    if ade.size == 0:
        return _result(float("nan"), False, 0, **info)
    return _result(float(ade.mean()), True, int(ade.size), per_agent_m=ade, **info)


@register_metric("min_fde_m")
def min_fde_m(log: ScenarioLog) -> MetricResult:
    """Mean over agents of the best sample's displacement (m) at the agent's last valid step."""
    _, fde, info = _displacement_errors(log)
    if fde.size == 0:
        return _result(float("nan"), False, 0, **info)
    return _result(float(fde.mean()), True, int(fde.size), per_agent_m=fde, **info)
