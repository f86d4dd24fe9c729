"""Yield / pass labels from logged scenarios (docs/relation.md, "Labels"), real WOMD or generated.

A labelled pair is (ego candidate, other agent) at an *anchor* step t (the step that plays
"now"; the 11 history steps t-10..t are the input):

* ego candidates: every vehicle valid at t with at least ``MIN_FUTURE_STEPS`` valid future
  steps — any of them can be the ego of a closed-loop run, and
  the reactive agent policy asks the same question from every vehicle's point of view;
* other agents: every other agent (any type) valid at t with at least ``MIN_FUTURE_STEPS`` valid
  future steps;
* the pair is labelled when the two realised futures (boxes at steps t+1 .. t+80, valid steps
  only) cross in space, at any two times (``geometry.trajectories_overlap_any_time``);
* label: the one that first reaches the crossing region passes, the other yields. The ego
  reaches it at its first future step whose box overlaps the agent's path, the agent at its
  first step overlapping the ego's path. ``agent_yields`` = the ego gets there first. Ties
  (same step) are ambiguous and left out.

A pair is also flagged ``trivial`` (blocking: docs/compare.md, "Conflict categories") when already
at t one of the two stands on the other's future path: the P4P predictor settles those by rule,
so validation reports accuracy on the non-trivial pairs too.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from p4p_sumo.scenario import ObjectType, Scenario
from p4p_sumo.geometry import boxes_from_states, trajectories_overlap_any_time
from p4p_sumo.trajectory import HISTORY_STEPS, HORIZON_STEPS

MIN_FUTURE_STEPS = 10


@dataclass(frozen=True)
class PairLabel:
    """One labelled (ego, agent) pair at an anchor step; indices are track indices."""

    anchor_step: int
    ego_index: int
    agent_index: int
    agent_yields: bool
    trivial: bool
    ego_entry_step: int  # future step (0 = anchor + 1) when the ego first enters the agent's path
    agent_entry_step: int  # ... when the agent first enters the ego's path

    def validate(self) -> None:
        if self.ego_index == self.agent_index:
            raise ValueError("pair label: ego and agent must differ")
        if self.ego_entry_step == self.agent_entry_step:
            raise ValueError("pair label: a tie has no label")
        if self.agent_yields != (self.ego_entry_step < self.agent_entry_step):
            raise ValueError("pair label: the one reaching the crossing first passes")


def usable_anchor_steps(scenario: Scenario, requested: tuple[int, ...]) -> list[int]:
    """The requested anchors that have a full history window and some future in this log."""
    last = scenario.num_steps - 1 - MIN_FUTURE_STEPS
    return [t for t in requested if HISTORY_STEPS - 1 <= t <= last]


def label_pairs(scenario: Scenario, anchor_step: int) -> list[PairLabel]:
    """Every labelled pair of ``scenario`` at ``anchor_step`` (deterministic order)."""
    tracks = scenario.tracks
    t = anchor_step
    future = slice(t + 1, min(t + 1 + HORIZON_STEPS, tracks.num_steps))
    fut_valid = tracks.valid[:, future]
    has_future = fut_valid.sum(axis=1) >= MIN_FUTURE_STEPS
    valid_now = tracks.valid[:, t]
    others = np.flatnonzero(valid_now & has_future)
    egos = others[tracks.object_types[others] == ObjectType.VEHICLE]
    if egos.size == 0 or others.size < 2:
        return []
    boxes = boxes_from_states(tracks.states[:, future])  # (A, F, 5), NaN where invalid
    now = boxes_from_states(tracks.states[:, t : t + 1])  # (A, 1, 5)
    e_f, o_f = boxes[egos][:, None], boxes[others][None, :]
    e_v, o_v = fut_valid[egos][:, None], fut_valid[others][None, :]
    cross = trajectories_overlap_any_time(e_f, o_f, e_v, o_v)
    # Blocking: the ego's box now on the agent's future path, or the agent's on the ego's.
    ego_on_agent_path = trajectories_overlap_any_time(now[egos][:, None], o_f, None, o_v).overlap
    agent_on_ego_path = trajectories_overlap_any_time(now[others][None, :], e_f, None, e_v).overlap
    labels = []
    for i, j in zip(*np.nonzero(cross.overlap)):
        ego, agent = int(egos[i]), int(others[j])
        if ego == agent:
            continue
        ego_entry, agent_entry = int(cross.first_step_a[i, j]), int(cross.first_step_b[i, j])
        if ego_entry == agent_entry:
            continue
        labels.append(PairLabel(t, ego, agent, ego_entry < agent_entry,
                                bool(ego_on_agent_path[i, j] or agent_on_ego_path[i, j]), ego_entry, agent_entry))
    return labels
