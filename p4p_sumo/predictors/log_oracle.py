"""``log``: the logged future as the prediction. An ORACLE (an upper bound, not a predictor):
results made with it are labelled ``oracle`` in the run's JSON.

Every one of the K samples is the logged track (with log replay, exactly what happens); steps
where the log has no valid state hold the last valid one, so samples stay finite.
"""

from __future__ import annotations

import numpy as np

from p4p_sumo.scenario import StateColumn
from p4p_sumo.predictors.base import Prediction, PredictionInput, Predictor
from p4p_sumo.trajectory import HORIZON_STEPS, NUM_SAMPLES, TRAJ_DIM, TrajColumn


def logged_future(states: np.ndarray, valid: np.ndarray, step: int, fallback: np.ndarray) -> np.ndarray:
    """``(A, HORIZON_STEPS, TRAJ_DIM)`` logged future after ``step`` (steps step+1..step+80).

    ``states``/``valid`` are the scenario's ``(A, T, STATE_DIM)`` / ``(A, T)``; where a step is not
    valid (or past the log's end) the previous value is held, starting from ``fallback``
    (``(A, STATE_DIM)``, the current state).
    """
    a, t_total = valid.shape
    out = np.empty((a, HORIZON_STEPS, TRAJ_DIM))
    cur = fallback.copy()
    for h in range(HORIZON_STEPS):
        t = step + 1 + h
        if t < t_total:
            ok = valid[:, t]
            cur[ok] = states[ok, t]
        out[:, h, TrajColumn.X] = cur[:, StateColumn.X]
        out[:, h, TrajColumn.Y] = cur[:, StateColumn.Y]
        out[:, h, TrajColumn.HEADING] = cur[:, StateColumn.HEADING]
        out[:, h, TrajColumn.SPEED] = np.hypot(cur[:, StateColumn.VX], cur[:, StateColumn.VY])
    return out


class LogOraclePredictor(Predictor):
    name = "log"
    is_oracle = True

    def compute_predicted_trajectories(self, observation: PredictionInput) -> Prediction:
        idx = observation.predicted_indices
        tracks = self.context.scenario.tracks
        rows = np.array([tracks.index_of(int(i)) for i in observation.agent_ids[idx]], dtype=np.int64)
        future = logged_future(
            tracks.states[rows], tracks.valid[rows], observation.step, observation.history[idx, -1]
        )
        samples = np.repeat(future[:, None], NUM_SAMPLES, axis=1)
        probs = np.zeros((idx.size, NUM_SAMPLES))
        probs[:, 0] = 1.0
        return Prediction(observation.agent_ids[idx].copy(), samples, probs)
