"""What a closed-loop run returns and logs, as typed records with one ``to_json()`` each.

Why records: the step-log row and the run's JSON used to be dicts assembled in several places
(the loop, the metric pass after it, the writer of ``steps.jsonl``). Each is now built in one
place, and its JSON form, with its key order, is defined once here. ``run --json``,
``result.json``, ``steps.jsonl`` and the batch rows all come from these.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from p4p_sumo.evaluation import metrics as metric_lib
from p4p_sumo.scenario import Scenario
from p4p_sumo.evaluation.step_details import predicted_conflicts

#: The loop's timers (ms per step), in the order the JSON lists them.
TIMING_KEYS = ("sumo", "predict", "plan", "agents", "total")


@dataclass
class StepLogEntry:
    """One closed-loop step of ``steps.jsonl``: step ``step``'s outcome, made from the
    observation of step ``step - 1``.

    Positions are rounded as logged (3 decimals for the ego's state, 2 for plan points).
    ``conflicts_with`` (the realised conflict events of the step's record) is known only once
    the run is scored, so the loop fills it in ``finish``.
    """

    step: int
    ego: list[float]  # x, y, heading, speed of the ego's commanded state
    plan_revised: bool
    emergency: bool
    yielded_to: list[int]
    plan_xy: list[list[float]]  # the plan, 0.1 s ahead then every 0.5 s
    nominal_xy: list[list[float]]  # the nominal plan at the same points
    predicted_agents: int
    collision_with: list[int] | None = None  # set on the step the ego collided
    conflicts_with: list[int] = field(default_factory=list)

    def to_json(self, predicted: list | None = None) -> dict[str, Any]:
        """The ``steps.jsonl`` object; ``predicted`` (the step's predicted conflicts with their
        samples, cross points and relations) is added as ``predicted_conflicts`` when given."""
        row: dict[str, Any] = {
            "step": self.step,
            "ego": self.ego,
            "plan_revised": self.plan_revised,
            "emergency": self.emergency,
            "yielded_to": self.yielded_to,
            "plan_xy": self.plan_xy,
            "nominal_xy": self.nominal_xy,
            "predicted_agents": self.predicted_agents,
        }
        if self.collision_with is not None:
            row["collision_with"] = self.collision_with
        row["conflicts_with"] = self.conflicts_with
        if predicted is not None:
            row["predicted_conflicts"] = predicted
        return row


@dataclass(frozen=True)
class RunResult:
    """The run's summary, as ``p4p-sumo run --json`` prints it (README "Using it" lists the
    keys). Metrics that are undefined for the run (recall without conflict events) are None."""

    scenario_id: str
    ego_id: int
    ego_source: str
    predictor: str
    predictor_is_oracle: bool
    agents: str
    diverse: bool
    planner_preset: str
    #: The resolved planner constants (``PlannerConfig.to_json``): the preset and every override.
    planner: dict[str, Any]
    seed: int
    #: The record step the run started from (its current step), and the window of the record it
    #: saw (``scenario.RecordWindow.to_json``): steps ``first_step..last_step`` of a record of
    #: ``record_steps``; step ``k`` of ``steps.jsonl`` is record step ``first_step + k``.
    start_step: int
    window: dict[str, Any]
    steps: int
    collision_step: int | None
    collided_with: list[int]
    progress_m: float | None
    stuck: bool | None
    conflict_events: int
    recall_top1: float | None
    recall_top6: float | None
    relation_accuracy: float | None
    relation_events: int
    #: Of the (step, agent) pairs where a scored agent stood (under 0.3 m/s) and its top-6
    #: samples crossed the nominal plan (``standing_alarms``), the share whose realised future did
    #: not (``metrics.standing_false_alarm_rate``; None where there is no such pair).
    standing_false_alarm_rate: float | None
    standing_alarms: int
    min_ade_m: float | None
    min_fde_m: float | None
    #: The rule of which agents the run predicts and scores (``RelevanceRule.to_json``), and how
    #: many of them the predictor left to a fallback (``Prediction.fallback``): conflict events
    #: left out of its recall and relation accuracy, first-step agents left out of minADE/minFDE.
    relevance: dict[str, Any]
    fallback_events: int
    fallback_agents: int
    route_passes_goal: bool
    #: How well the ego followed its route (a bad start lane or a jump onto another leg of the
    #: route shows here): its largest lateral offset from the route, and its largest heading
    #: change over 2 s that the route's own heading change does not explain.
    ego_max_route_offset_m: float
    ego_max_unexplained_turn_deg: float
    #: Where the ego starts: its start lane's lateral distance and heading error from the
    #: logged state (how well the lane explains it; a lane the map lacks shows here), and the
    #: sideways part of its first step (across the logged heading): a jump onto another lane
    #: shows as more than about 0.5 m, a Bezier join onto its own lane as a few cm.
    ego_start_lane_offset_m: float
    ego_start_lane_heading_error_deg: float
    ego_first_step_sideways_m: float | None
    #: The kind of each collision of ``collided_with`` (``metrics.classify_ego_collision``:
    #: at_fault, not_at_fault, data); ``collision`` stays the raw fact.
    collision_kinds: list[str]
    #: Agents kept out of the world because they would have entered on the ego's box.
    deferred_placements: int
    fallback_placements: int
    #: How realistic the other agents were (``evaluation.realism``), keys without the prefix.
    realism: dict[str, Any]
    ms_per_step: dict[str, float]
    #: Where the scenario was read from (``file``, ``offset``), when the runner looked it up.
    data_source: dict[str, Any] | None = None

    @property
    def collision(self) -> bool:
        return self.collision_step is not None

    @property
    def at_fault_collision(self) -> bool:
        """The ego drove into someone (``collision_kinds`` holds an at-fault one)."""
        return metric_lib.AT_FAULT in self.collision_kinds

    def with_data_source(self, file: str, offset: int) -> "RunResult":
        return dataclasses.replace(self, data_source={"file": file, "offset": offset})

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for f in dataclasses.fields(self):
            if f.name in ("realism", "data_source"):
                continue
            if f.name == "collision_step":
                out["collision"] = self.collision
                out["at_fault_collision"] = self.at_fault_collision
            if f.name == "ms_per_step":
                out.update({f"realism_{k}": v for k, v in self.realism.items()})
            out[f.name] = getattr(self, f.name)
        if self.data_source is not None:
            out["data_source"] = self.data_source
        return out


@dataclass
class RunOutput:
    """What a run produces: its summary, the metric input, the step log and its trajectories."""

    result: RunResult
    scenario_log: metric_lib.ScenarioLog
    step_log: list[StepLogEntry]
    realised_states: np.ndarray  # (A, T, STATE_DIM), the run's trajectories (log up to the current step 10 of its window)
    realised_valid: np.ndarray  # (A, T)
    track_ids: np.ndarray  # (A,) WOMD track ids, the rows of realised_states
    object_types: np.ndarray  # (A,)
    #: The scenario the run saw (the window of its record that ``runner.run_prepared`` cut).
    scenario: Scenario | None = None

    def step_rows(self) -> list[dict[str, Any]]:
        """The step log with each step's predicted conflicts (what ``steps.jsonl`` holds).
        Computed on demand: batch runs that keep no step log never pay for it."""
        details = predicted_conflicts(self.scenario_log)
        return [entry.to_json(details.get(entry.step - 1, [])) for entry in self.step_log]
