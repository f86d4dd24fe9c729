"""Choosing the ego of a closed-loop run (``docs/planner.md``, "Per run").

Seeded random choice among the ``objects_of_interest`` that are vehicles with valid history;
else among the ``tracks_to_predict`` vehicles; else the SDC. ``--ego TRACK_ID`` overrides. The
goal is the ego's last valid logged position.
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


def _usable(scenario: Scenario, index: int) -> bool:
    tracks = scenario.tracks
    t0 = scenario.current_time_index
    return (
        tracks.object_types[index] == ObjectType.VEHICLE
        and bool(tracks.valid[index, t0])
        and int(tracks.valid[index, : t0 + 1].sum()) >= 2
        and bool(tracks.valid[index, t0 + 1 :].any())
    )


def choose_ego(scenario: Scenario, seed: int, ego_track_id: int | None = None) -> EgoChoice:
    tracks = scenario.tracks
    if ego_track_id is not None:
        try:
            index = tracks.index_of(int(ego_track_id))
        except KeyError:
            raise NoUsableEgoError(f"scenario {scenario.scenario_id}: --ego {ego_track_id}: no such track") from None
        if not _usable(scenario, index):
            raise NoUsableEgoError(
                f"scenario {scenario.scenario_id}: --ego {ego_track_id}: not a vehicle valid at the "
                f"current step with history and a logged future"
            )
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
            raise NoUsableEgoError(
                f"scenario {scenario.scenario_id}: no usable ego (no vehicle among objects_of_interest, "
                f"tracks_to_predict or the SDC is valid at step {scenario.current_time_index} with a logged future)"
            )
    index = candidates[0]
    last = int(np.flatnonzero(tracks.valid[index])[-1])
    goal = tracks.states[index, last, [StateColumn.X, StateColumn.Y]].copy()
    return EgoChoice(index, int(tracks.ids[index]), goal, source)
