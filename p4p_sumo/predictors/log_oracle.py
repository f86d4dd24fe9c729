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


class LoggedFutures:
    """The forward fill of a log, computed once: for every track and step, the last valid step
    at or before it. ``after(step, fallback)`` is then ``logged_future`` for any step by one
    gather, not a loop over the 80 steps of the horizon (the reactive policy asks every step).
    """

    def __init__(self, states: np.ndarray, valid: np.ndarray):
        valid = np.asarray(valid, dtype=bool)
        self.num_tracks, self.num_steps = valid.shape
        steps = np.arange(self.num_steps)
        #: (A, T) the last valid step <= t, -1 where none
        self.last_valid = np.maximum.accumulate(np.where(valid, steps, -1), axis=1)
        #: (A * T, TRAJ_DIM) the log in the trajectory layout, one row per track and step
        self._rows = _as_trajectory(np.asarray(states, dtype=np.float64)).reshape(-1, TRAJ_DIM)

    def after(self, step: int, fallback: np.ndarray, tracks: np.ndarray | None = None) -> np.ndarray:
        """``(A, HORIZON_STEPS, TRAJ_DIM)`` logged future after ``step`` (steps step+1..step+80),
        holding the last valid state where a step is invalid or past the log's end, starting
        from ``fallback`` (``(A, STATE_DIM)``, the current state). ``tracks``: ``(n,)`` track
        rows, for the futures of those only (``(n, HORIZON_STEPS, TRAJ_DIM)``, the same rows to
        the bit; the reactive policy needs the log followers' only)."""
        fallback = np.asarray(fallback, dtype=np.float64)
        if tracks is None:
            tracks = np.arange(self.num_tracks)
        else:
            tracks = np.asarray(tracks, dtype=np.int64)
            fallback = fallback[tracks]
        rows, held_back = self.rows_after(step, tracks)
        held = np.take(self._rows, rows, axis=0)  # a fresh array: the fallback is written into it
        track, step_k = np.nonzero(held_back)
        if track.size:
            held[track, step_k] = _as_trajectory(fallback[track])
        return held

    def rows_after(self, step: int, tracks: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """For ``after``'s futures of ``tracks`` ``(n,)``: ``(n, HORIZON_STEPS)`` the flat row
        (track * T + step) of the log each future step holds, and where the fallback holds
        instead (no valid step after ``step`` so far: the few steps past a track's log, set in
        place by the caller rather than by a where() over every step). A caller with the log in
        another layout (boxes) gathers from it with these rows."""
        t = np.minimum(step + 1 + np.arange(HORIZON_STEPS), self.num_steps - 1)
        source = self.last_valid[tracks][:, t]  # rows, then columns: cheaper than one 2-D fancy index
        return tracks[:, None] * self.num_steps + np.maximum(source, 0), source <= step


def _as_trajectory(states: np.ndarray) -> np.ndarray:
    """``(..., STATE_DIM)`` states -> ``(..., TRAJ_DIM)`` trajectory rows (x, y, heading, speed)."""
    out = np.empty(states.shape[:-1] + (TRAJ_DIM,))
    out[..., TrajColumn.X] = states[..., StateColumn.X]
    out[..., TrajColumn.Y] = states[..., StateColumn.Y]
    out[..., TrajColumn.HEADING] = states[..., StateColumn.HEADING]
    out[..., TrajColumn.SPEED] = np.hypot(states[..., StateColumn.VX], states[..., StateColumn.VY])
    return out


def logged_future(states: np.ndarray, valid: np.ndarray, step: int, fallback: np.ndarray) -> np.ndarray:
    """``(A, HORIZON_STEPS, TRAJ_DIM)`` logged future after ``step`` (steps step+1..step+80).

    ``states``/``valid`` are the scenario's ``(A, T, STATE_DIM)`` / ``(A, T)``; where a step is not
    valid (or past the log's end) the previous value is held, starting from ``fallback``
    (``(A, STATE_DIM)``, the current state). Asked for many steps of one log: ``LoggedFutures``.
    """
    return LoggedFutures(states, valid).after(step, fallback)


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
