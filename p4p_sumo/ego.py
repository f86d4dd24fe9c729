"""Choosing the ego of a closed-loop run (``docs/planner.md``, "Per run").

Seeded random choice among the ``objects_of_interest`` that are vehicles with valid history;
else among the ``tracks_to_predict`` vehicles; else the SDC. When none is usable, the error says
why for each candidate (not a vehicle, no history before the current step, no valid future); an
ego that stands on no lane is reported by the closed loop (off the lane graph). ``--ego TRACK_ID``
overrides. The goal is the ego's last valid logged position (in the window a run sees).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from p4p_sumo.errors import InputError
from p4p_sumo.scenario import ObjectType, Scenario, StateColumn


class NoUsableEgoError(InputError):
    pass


@dataclass(frozen=True)
class EgoChoice:
    track_index: int
    track_id: int
    goal_xy: np.ndarray  # (2,) last valid logged position
    source: str  # "objects_of_interest", "tracks_to_predict", "sdc" or "--ego"


def unusable_reason(scenario: Scenario, index: int) -> str | None:
    """Why track ``index`` cannot be the ego at the scenario's current step, or None when it can:
    it must be a vehicle, valid at the current step, valid at least once before it (the planner
    and the predictors need a motion history) and at least once after it (the goal)."""
    tracks = scenario.tracks
    t0 = scenario.current_time_index
    if tracks.object_types[index] != ObjectType.VEHICLE:
        return "not a vehicle"
    if not tracks.valid[index, t0]:
        return "not valid at the current step"
    if not tracks.valid[index, :t0].any():
        return "no history before the current step"
    if not tracks.valid[index, t0 + 1 :].any():
        return "no valid future"
    return None


def _usable(scenario: Scenario, index: int) -> bool:
    return unusable_reason(scenario, index) is None


def _where(scenario: Scenario) -> str:
    """The current step, in record steps when the scenario is a window of a longer record."""
    window = scenario.record_window
    if window is None:
        return f"step {scenario.current_time_index}"
    return f"record step {window.start_step} of {window.record_steps}"


def no_usable_ego_message(scenario: Scenario) -> str:
    """One line: no candidate can be the ego, and why each group's candidates cannot."""
    tracks = scenario.tracks
    known = set(tracks.ids.tolist())
    candidates = dict.fromkeys([tracks.index_of(i) for i in scenario.objects_of_interest if i in known]
                               + list(scenario.tracks_to_predict) + [scenario.sdc_track_index])
    reasons: dict[str, list[int]] = {}
    for index in candidates:
        reasons.setdefault(unusable_reason(scenario, index) or "usable", []).append(int(tracks.ids[index]))
    said = "; ".join(f"{reason}: {', '.join(map(str, ids))}" for reason, ids in reasons.items())
    return (f"scenario {scenario.scenario_id}: no usable ego at {_where(scenario)} among objects_of_interest, "
            f"tracks_to_predict and the SDC ({said})")


def choose_ego(scenario: Scenario, seed: int, ego_track_id: int | None = None) -> EgoChoice:
    tracks = scenario.tracks
    if ego_track_id is not None:
        try:
            index = tracks.index_of(int(ego_track_id))
        except KeyError:
            raise NoUsableEgoError(f"scenario {scenario.scenario_id}: --ego {ego_track_id}: no such track") from None
        reason = unusable_reason(scenario, index)
        if reason is not None:
            raise NoUsableEgoError(f"scenario {scenario.scenario_id}: --ego {ego_track_id}: no usable ego at "
                                   f"{_where(scenario)}: {reason}")
        candidates, source = [index], "--ego"
    else:
        rng = np.random.default_rng(seed)
        ooi = [tracks.index_of(i) for i in scenario.objects_of_interest if i in set(tracks.ids.tolist())]
        groups = [
            ("objects_of_interest", [i for i in ooi if _usable(scenario, i)]),
            ("tracks_to_predict", [i for i in scenario.tracks_to_predict if _usable(scenario, i)]),
            ("sdc", [scenario.sdc_track_index] if _usable(scenario, scenario.sdc_track_index) else []),
        ]
        for source, candidates in groups:
            if candidates:
                candidates = [candidates[int(rng.integers(len(candidates)))]]
                break
        else:
            raise NoUsableEgoError(no_usable_ego_message(scenario))
    index = candidates[0]
    last = int(np.flatnonzero(tracks.valid[index])[-1])
    goal = tracks.states[index, last, [StateColumn.X, StateColumn.Y]].copy()
    return EgoChoice(index, int(tracks.ids[index]), goal, source)
