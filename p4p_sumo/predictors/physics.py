"""``p4p-norelation``: P4P's physics-based trajectory generator on its own (docs/predictors.md,
"p4p-norelation").

Vehicles and cyclists: every lane route out of the agent's start lane (the one that best explains
its position, heading and last second of motion, ``SumoLaneGraph.start_lanes``) far
enough for 8 s at its current speed, driven at that constant speed; the agent joins its route
with a cubic Bezier from where it actually is. Routes are ranked by how well they agree with
where the agent is heading (its heading and yaw rate extrapolated 1 s ahead); with fewer than 6
routes, speed variants of the best routes fill the rest (multipliers 0.7, 1.3, 0.4, 1.6, in that
order). Pedestrians: constant speed with the heading turned by 0, +-10, +-20 deg, plus one at
half speed. Parked agents (slower than 0.3 m/s) stay where they are. An agent on no lane falls
back to the pedestrian rule's shape (constant speed, perturbed headings).

Every conflict these samples show is kept: with this predictor the planner yields to all.
"""

from __future__ import annotations

import numpy as np

from p4p_sumo.scenario import STEP_S, ObjectType, StateColumn, normalize_angle
from p4p_sumo.kinematics import Path, constant_speed_profile, join_with_bezier, trajectory_along
from p4p_sumo.sumo.lane_graph import motion_heading
from p4p_sumo.predictors.base import Prediction, PredictionInput, Predictor
from p4p_sumo.trajectory import HORIZON_STEPS, HORIZON_TIMES_S, NUM_SAMPLES, TRAJ_DIM, TrajColumn

PARKED_SPEED_MPS = 0.3
FILL_SPEED_MULTIPLIERS = (0.7, 1.3, 0.4, 1.6)
PEDESTRIAN_TURNS_DEG = (0.0, 10.0, -10.0, 20.0, -20.0)
PEDESTRIAN_SLOW_FACTOR = 0.5
LANE_MATCH_DISTANCE_M = 3.0
#: A route is followed from a lane point this far ahead (at least), joined by a Bezier.
JOIN_AHEAD_S = 1.0
MIN_JOIN_AHEAD_M = 4.0


def _straight(x: float, y: float, heading: float, speed: float) -> np.ndarray:
    out = np.empty((HORIZON_STEPS, TRAJ_DIM))
    out[:, TrajColumn.X] = x + speed * HORIZON_TIMES_S * np.cos(heading)
    out[:, TrajColumn.Y] = y + speed * HORIZON_TIMES_S * np.sin(heading)
    out[:, TrajColumn.HEADING] = normalize_angle(heading)
    out[:, TrajColumn.SPEED] = speed
    return out


def _along(path: Path, speeds_mps: np.ndarray) -> np.ndarray:
    """``(K, 80, TRAJ_DIM)``: ``path`` driven at each of the ``(K,)`` constant speeds, stopping
    (speed 0) at its end. All speeds of a path in one call: most agents have fewer than 6 routes
    and get speed variants of the same path (per-sample calls were a quarter of this predictor's time)."""
    speeds = np.asarray(speeds_mps, dtype=np.float64)
    s = constant_speed_profile(speeds, path.length_m)  # (K, 80)
    return trajectory_along(path, s, np.where(s < path.length_m, speeds[:, None], 0.0))


def _yaw_rate(history: np.ndarray, valid: np.ndarray) -> float:
    """Mean yaw rate over the valid part of the last 0.5 s (rad/s)."""
    ok = np.flatnonzero(valid[-6:])
    if ok.size < 2:
        return 0.0
    h = history[-6:][ok, StateColumn.HEADING]
    dh = normalize_angle(h[-1] - h[0])
    return float(dh / ((ok[-1] - ok[0]) * STEP_S))


class PhysicsPredictor(Predictor):
    name = "p4p-norelation"

    # -- per agent type ----------------------------------------------------------------------
    def _pedestrian(self, state: np.ndarray, speed: float, heading: float) -> np.ndarray:
        x, y = state[StateColumn.X], state[StateColumn.Y]
        samples = [_straight(x, y, heading + np.radians(d), speed) for d in PEDESTRIAN_TURNS_DEG]
        samples.append(_straight(x, y, heading, PEDESTRIAN_SLOW_FACTOR * speed))
        return np.stack(samples)

    def _vehicle(self, state: np.ndarray, speed: float, heading: float, yaw_rate: float,
                 moving_heading: float | None = None, lane_matches: list | None = None) -> np.ndarray | None:
        """``lane_matches``: ``graph.match`` of the agent's position and heading within
        ``LANE_MATCH_DISTANCE_M`` when already made (``match_many`` for all agents at once)."""
        graph = self.context.lane_graph
        xy = state[[StateColumn.X, StateColumn.Y]]
        # The lane that best explains where the agent is, how it points and where it has been
        # going for the last second: the same start rule as the planner's and the agents'.
        if lane_matches is None:
            lane_matches = graph.match(xy, heading, max_distance_m=LANE_MATCH_DISTANCE_M)
        matches = graph.best_start_lanes(lane_matches, moving_heading)
        if not matches:
            return None
        best = matches[0]
        reach_m = speed * HORIZON_STEPS * STEP_S + 5.0
        join_ahead = max(MIN_JOIN_AHEAD_M, speed * JOIN_AHEAD_S)
        routes = graph.routes_from(best.lane, best.s_m, reach_m + join_ahead, max_routes=12)
        # Where the agent is heading in 1 s, from its yaw rate: the ranking reference.
        probe_s = max(speed * 1.0, 2.0)
        expected = heading + yaw_rate * 1.0
        ranked = []
        for route in routes:
            polyline = graph.route_polyline(route, best.s_m)
            lane_path = Path.from_points(polyline, 1.0)
            if lane_path.length_m < 0.5:
                continue
            join_s = min(join_ahead, lane_path.length_m)
            path = join_with_bezier(xy, heading, lane_path, join_s) if best.distance_m > 0.2 or best.heading_error_rad > 0.05 else lane_path
            # The path's heading 1 s and 3 s ahead, against the expected one (both in one call each).
            along, far = path.heading_at(np.array([min(probe_s, path.length_m), min(3 * probe_s, path.length_m)])).tolist()
            off_along, off_far = normalize_angle(np.array([along - expected, far - expected - yaw_rate * 2.0])).tolist()
            score = abs(off_along) + 0.5 * abs(off_far)
            ranked.append((score, graph.lane_ids[route[-1]], path))
        if not ranked:
            return None
        ranked.sort(key=lambda r: (r[0], r[1]))
        paths = [r[2] for r in ranked[:NUM_SAMPLES]]
        # Sample k < len(paths) drives path k at the agent's speed; the rest fill up with speed
        # variants: fill j drives path (j // 4) % len(paths) at FILL_SPEED_MULTIPLIERS[j % 4].
        path_of = list(range(len(paths)))
        speed_of = [speed] * len(paths)
        for fill in range(NUM_SAMPLES - len(paths)):
            path_of.append((fill // len(FILL_SPEED_MULTIPLIERS)) % len(paths))
            speed_of.append(speed * FILL_SPEED_MULTIPLIERS[fill % len(FILL_SPEED_MULTIPLIERS)])
        samples = np.empty((NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM))
        path_of, speed_of = np.array(path_of), np.array(speed_of)
        for k, path in enumerate(paths):
            rows = np.flatnonzero(path_of == k)
            samples[rows] = _along(path, speed_of[rows])
        return samples

    def compute_predicted_trajectories(self, observation: PredictionInput) -> Prediction:
        idx = observation.predicted_indices
        out = np.empty((idx.size, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM))
        now = observation.history[idx, -1]
        speeds = np.hypot(now[:, StateColumn.VX], now[:, StateColumn.VY])
        # Lane matches of every moving vehicle and cyclist in one batch of GEOS calls.
        on_lanes = (speeds >= PARKED_SPEED_MPS) & np.isin(observation.object_types[idx], [ObjectType.VEHICLE, ObjectType.CYCLIST])
        lane_matches = dict(zip(np.flatnonzero(on_lanes).tolist(), self.context.lane_graph.match_many(
            now[on_lanes][:, [StateColumn.X, StateColumn.Y]], now[on_lanes, StateColumn.HEADING],
            max_distance_m=LANE_MATCH_DISTANCE_M))) if on_lanes.any() else {}
        for row, a in enumerate(idx):
            state = observation.history[a, -1]
            speed = float(np.hypot(state[StateColumn.VX], state[StateColumn.VY]))
            heading = float(state[StateColumn.HEADING])
            if speed < PARKED_SPEED_MPS:
                out[row] = _straight(state[StateColumn.X], state[StateColumn.Y], heading, 0.0)[None]
                continue
            kind = observation.object_types[a]
            samples = None
            if kind in (ObjectType.VEHICLE, ObjectType.CYCLIST):
                yaw = _yaw_rate(observation.history[a], observation.history_valid[a])
                moving = motion_heading(observation.history[a], observation.history_valid[a])
                samples = self._vehicle(state, speed, heading, yaw, moving, lane_matches.get(row))
            if samples is None:
                samples = self._pedestrian(state, speed, heading)
            out[row] = samples
        probs = np.tile(np.linspace(2.0, 1.0, NUM_SAMPLES) / np.linspace(2.0, 1.0, NUM_SAMPLES).sum(), (idx.size, 1))
        return Prediction(observation.agent_ids[idx].copy(), out, probs)
