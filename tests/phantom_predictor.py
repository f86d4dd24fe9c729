"""A test predictor that forces the ego to brake hard: it predicts one (real) agent as standing
still 8 m in front of the ego, at every step. Used to check how the agents behind react."""

from __future__ import annotations

import numpy as np

from p4p_sumo.scenario import StateColumn
from p4p_sumo.predictors.base import Prediction, Predictor
from p4p_sumo.trajectory import HORIZON_STEPS, NUM_SAMPLES, TRAJ_DIM, TrajColumn

PHANTOM_AHEAD_M = 8.0


class PhantomAhead(Predictor):
    name = "phantom-ahead"

    def compute_predicted_trajectories(self, observation):
        idx = observation.predicted_indices[:1]
        ego = observation.history[observation.ego_index, -1]
        h = ego[StateColumn.HEADING]
        samples = np.zeros((idx.size, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM))
        samples[..., TrajColumn.X] = ego[StateColumn.X] + PHANTOM_AHEAD_M * np.cos(h)
        samples[..., TrajColumn.Y] = ego[StateColumn.Y] + PHANTOM_AHEAD_M * np.sin(h)
        samples[..., TrajColumn.HEADING] = h
        probs = np.full((idx.size, NUM_SAMPLES), 1.0 / NUM_SAMPLES)
        return Prediction(observation.agent_ids[idx], samples, probs)
