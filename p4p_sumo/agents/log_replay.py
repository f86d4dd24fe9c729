"""``log``: exact log replay. Agents do not react to the ego; where the log has no valid state
the agent is out of the world."""

from __future__ import annotations

import numpy as np

from p4p_sumo.agents.base import AgentInput, AgentPolicy, AgentTargets


class LogReplayPolicy(AgentPolicy):
    name = "log"

    def compute_agent_states(self, agent_input: AgentInput) -> AgentTargets:
        tracks = self.context.scenario.tracks
        step = agent_input.step
        if step >= tracks.num_steps:
            return AgentTargets(np.full((tracks.num_tracks, tracks.states.shape[-1]), np.nan),
                                np.zeros(tracks.num_tracks, dtype=bool))
        return AgentTargets(tracks.states[:, step].copy(), tracks.valid[:, step].copy())
