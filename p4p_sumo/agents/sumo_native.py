"""``sumo``: non-ego vehicles driven by SUMO's own car-following and junction models.

Each moving vehicle with a map-matched route is placed at its logged state when it first
appears and from the next step on is handed to SUMO (speed mode 31, min gap 2.5 m) along its
full map-matched route, so SUMO sees the remote-controlled ego as a foe at junctions and as a
leader on lanes. It leaves when SUMO lets it arrive at its route's end. Pedestrians, cyclists,
parked vehicles (never faster than 0.5 m/s in the log) and vehicles the converter could not
match follow their logs: the converted networks have no sidewalks and SUMO's models would move
a parked car.
"""

from __future__ import annotations

import numpy as np

from p4p_sumo.scenario import ObjectType
from p4p_sumo.agents.base import AgentInput, AgentPolicy, AgentPolicyContext, AgentTargets

PARKED_MAX_SPEED_MPS = 0.5


class SumoNativePolicy(AgentPolicy):
    name = "sumo"

    def initialize(self, context: AgentPolicyContext) -> None:
        super().initialize(context)
        tracks = context.scenario.tracks
        moving = np.nanmax(np.where(tracks.valid, tracks.speed_mps, 0.0), axis=1) > PARKED_MAX_SPEED_MPS
        matched = np.array([int(i) in context.matched_track_ids for i in tracks.ids]) if context.matched_track_ids is not None else np.ones(tracks.num_tracks, dtype=bool)
        self.candidates = (tracks.object_types == ObjectType.VEHICLE) & moving & matched
        self.candidates[context.ego_index] = False

    def compute_agent_states(self, agent_input: AgentInput) -> AgentTargets:
        tracks = self.context.scenario.tracks
        step, realised_valid = agent_input.step, agent_input.realised_valid
        t0 = self.context.scenario.current_time_index
        in_log = step < tracks.num_steps
        states = tracks.states[:, step].copy() if in_log else np.full((tracks.num_tracks, tracks.states.shape[-1]), np.nan)
        valid = tracks.valid[:, step].copy() if in_log else np.zeros(tracks.num_tracks, dtype=bool)
        entered = realised_valid[:, t0:step].any(axis=1)
        still_there = realised_valid[:, step - 1]
        driven = self.candidates & entered
        # A SUMO-driven vehicle stays while SUMO keeps it (it arrives at its route's end), and
        # does not come back once gone.
        valid[driven] = still_there[driven]
        return AgentTargets(states, valid, sumo_driven=driven)
