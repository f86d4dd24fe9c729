"""The P4P planner (paper Sec. IV-A-2; docs/planner.md, "Per run" and "Per step").

Route once (closest heading-compatible lane, the routes through connecting lanes, the shortest
one passing the goal, else a seeded random one), then at every step:

1. path: the route polyline from the ego's projection, joined by a cubic Bezier when the ego is
   off the lane centre or not aligned with it;
2. nominal plan: towards the lane speed limit at a_acc / a_dec (the "pre-defined trajectory",
   made without regard to other agents; the P4P predictor and the metrics use it);
3. revision: if any predicted sample collides with the nominal plan at the same future step
   (exact oriented boxes, swept between steps), brake along the same path to stop a margin before
   the earliest such point (emergency stop at a_emg when it is closer than d_emg).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from p4p_sumo.errors import InputError
from p4p_sumo.scenario import StateColumn, normalize_angle, wrap_angle
from p4p_sumo.geometry import (BoxTrajectories, SameTimeOverlap, centre_bounds, rows_that_may_meet,
                               rows_whose_centres_may_meet, trajectories_overlap_same_time)
from p4p_sumo.sumo.lane_graph import SumoLaneGraph, motion_heading
from p4p_sumo.kinematics import Path, join_with_bezier, nominal_profile, stop_profile, trajectory_along
from p4p_sumo.planner.config import PlannerConfig
from p4p_sumo.predictors.base import Prediction
from p4p_sumo.sumo.road_levels import RoadLevels, overlap_at_one_level
from p4p_sumo.trajectory import HORIZON_STEPS, TrajColumn, trajectory_boxes

# Off the lane by more than this (m or rad) and the path starts with a Bezier join.
_JOIN_LATERAL_M = 0.3
_JOIN_HEADING_RAD = 0.1


#: How far behind its progress an agent may be projected onto its route (it may stand still,
#: or be placed a little back by the world) ...
PROJECTION_BEHIND_M = 2.0
#: ... and how far beyond the distance it moved since the last projection: arc length runs
#: ahead of the distance moved where an agent beside its route takes the inside of a bend.
PROJECTION_AHEAD_SLACK_M = 1.0


class RouteProgress:
    """Where an agent is along its route, step by step: monotone, and bounded ahead by how far it
    moved since the last projection. Why bounded: a route that loops round a block back through
    the same junction (or its return leg beside the first one) is closer to the agent than its
    own lane as soon as it is a little off it; an unbounded projection jumped 90 m ahead onto the
    return leg and the agent made a U-turn (issue 15)."""

    def __init__(self, route_path: Path, start_xy: np.ndarray | None = None):
        """``start_xy``: where the agent stood when its route was made (the route begins at its
        projection)."""
        self.route_path = route_path
        self.progress_s = 0.0
        self._last_xy = None if start_xy is None else np.asarray(start_xy, dtype=np.float64).copy()

    def advance(self, xy: np.ndarray) -> tuple[float, float]:
        """Project ``xy``: ``(arc length, lateral distance)``; the progress becomes the larger of
        the old progress and the arc length."""
        xy = np.asarray(xy, dtype=np.float64)
        moved = 0.0 if self._last_xy is None else float(np.hypot(*(xy - self._last_xy)))
        lo = max(self.progress_s - PROJECTION_BEHIND_M, 0.0)
        hi = self.progress_s + moved + PROJECTION_AHEAD_SLACK_M
        s_now, lateral = self.route_path.project(xy, lo, hi)
        self.progress_s = max(self.progress_s, s_now)
        self._last_xy = xy.copy()
        return s_now, lateral


def route_tracking(route_path: Path, states: np.ndarray, window_steps: int) -> tuple[float, float]:
    """How well an agent's realised ``(T, STATE_DIM)`` states follow its route: the largest
    lateral offset from it (m) and the largest heading change over ``window_steps`` steps that
    the route's own heading change there does not explain (rad). A bad start (the wrong lane, a
    jump onto another leg) shows as a large value of either."""
    progress = RouteProgress(route_path)
    s = np.empty(len(states))
    lateral = np.empty(len(states))
    for i, state in enumerate(states):
        s[i], lateral[i] = progress.advance(state[[StateColumn.X, StateColumn.Y]])
    if len(states) == 0:
        return 0.0, 0.0
    route_heading = route_path.heading_at(np.minimum(s, route_path.length_m))
    heading = states[:, StateColumn.HEADING]
    w = min(window_steps, len(states) - 1)
    if w <= 0:
        return float(lateral.max()), 0.0
    turned = normalize_angle(heading[w:] - heading[:-w])
    route_turned = normalize_angle(route_heading[w:] - route_heading[:-w])
    return float(lateral.max()), float(np.max(np.abs(normalize_angle(turned - route_turned))))


def first_step_sideways_m(states: np.ndarray, valid: np.ndarray, step: int) -> float | None:
    """The sideways part (m, across the heading at ``step``) of an agent's move from ``step`` to
    ``step + 1`` in its ``(T, STATE_DIM)`` states; None when either state is invalid. A start
    on the wrong lane makes the agent jump across; joining its own lane moves it a few cm."""
    if step + 1 >= len(states) or not (valid[step] and valid[step + 1]):
        return None
    dx, dy = states[step + 1, [StateColumn.X, StateColumn.Y]] - states[step, [StateColumn.X, StateColumn.Y]]
    h = float(states[step, StateColumn.HEADING])
    return round(abs(float(-dx * np.sin(h) + dy * np.cos(h))), 3)


def samples_repeating_the_first(samples: np.ndarray, rows: np.ndarray, bounds: np.ndarray) -> np.ndarray:
    """``(n, K)`` bool: which samples of the agents ``rows`` of ``samples`` ``(N, K, H, D)`` are
    bit for bit their agent's first sample (a standing agent's samples all are, as are a parked
    car's): a test of one trajectory against them answers as of the first. ``bounds``
    ``(n, K, 4)``: the samples' ``geometry.centre_bounds``; only samples whose bounds equal the
    first's are compared whole (a moving agent's samples at other speeds never are)."""
    repeat = np.zeros(bounds.shape[:2], dtype=bool)
    i, j = np.nonzero((bounds[:, 1:] == bounds[:, :1]).all(axis=-1))
    if i.size:
        other = np.ascontiguousarray(samples[rows[i], j + 1]).view(np.uint8).reshape(i.size, -1)
        first = np.ascontiguousarray(samples[rows[i], 0]).view(np.uint8).reshape(i.size, -1)
        repeat[i, j + 1] = (other == first).all(axis=1)
    return repeat


class NoRouteError(InputError):
    """The ego stands on no lane it could drive."""


@dataclass(frozen=True)
class NominalPlan:
    """This step's plan without regard to other agents, and how it was made: the path it follows
    (from the ego's projection on its route) and the arc length of each of its states on that
    path. The revision re-times the same path, so it needs both; passing them explicitly keeps
    ``nominal_plan`` and ``compute_planner_trajectory`` free of hidden state between the calls.
    """

    trajectory: np.ndarray  # (HORIZON_STEPS, TRAJ_DIM), steps t+1..t+80
    path: Path
    s_m: np.ndarray  # (HORIZON_STEPS,) arc length on ``path`` of each row of ``trajectory``


@dataclass(frozen=True)
class PlanResult:
    """One step's planning output (``TrajColumn`` layout, steps t+1..t+80)."""

    nominal: np.ndarray  # (HORIZON_STEPS, TRAJ_DIM): without regard to others
    plan: np.ndarray  # (HORIZON_STEPS, TRAJ_DIM): what the ego will do
    revised: bool  # a predicted collision made the planner brake
    emergency: bool
    yielded_to: list[int] = field(default_factory=list)  # ids whose samples caused the revision
    stop_s_m: float = float("nan")  # distance along the path to the stop point, when revised
    #: (HORIZON_STEPS, 5) read-only: ``trajectory_boxes`` of ``nominal`` at the ego's size, as the
    #: revision tested them (the step record reuses them); None when nobody was predicted
    nominal_boxes: np.ndarray | None = None


class P4PPlanner:
    """The ego planner. ``start`` once with the ego's first state, then
    ``nominal_plan`` and ``compute_planner_trajectory`` at every step."""

    def __init__(self, lane_graph: SumoLaneGraph, config: PlannerConfig, ego_length_m: float, ego_width_m: float,
                 goal_xy: np.ndarray, seed: int = 0, road_levels: RoadLevels | None = None):
        """``road_levels``: the map's two road levels (``RoadLevels.for_scenario``; None on flat
        maps): predicted samples on another level than the plan (under a bridge) are no hit."""
        self.graph = lane_graph
        self.road_levels = road_levels
        self.config = config
        self.ego_length_m = float(ego_length_m)
        self.ego_width_m = float(ego_width_m)
        # None: no goal, the route is a seeded random feasible one (reactive agents' --diverse).
        self.goal_xy = None if goal_xy is None else np.asarray(goal_xy, dtype=np.float64)
        self.rng = np.random.default_rng(seed)
        self.route: list[int] = []
        self.route_path: Path | None = None
        self.passes_goal = False
        self.progress: RouteProgress | None = None
        self._path_offset_s = 0.0  # arc length on route_path where the current path starts
        self._junction_links: list[tuple[float, int]] = []  # (arc length where it ends, internal lane)
        self._signal_links: list[tuple[float, str, int]] = []
        self._stop_links: list[float] = []
        self._stopped_at: set[float] = set()
        #: (inputs, planner state, plan) of the last ``nominal_plan``, where it left the planner's
        #: state as it found it (``nominal_plan``: the same inputs and state make the same plan)
        self._last_nominal: tuple[tuple, tuple, NominalPlan] | None = None
        #: (nominal plan, its boxes) of the last revision: a standing ego gets the same
        #: (read-only) nominal plan step after step, and so the same boxes
        self._last_nominal_boxes: tuple[NominalPlan, np.ndarray] | None = None

    # -- route -------------------------------------------------------------------------------
    def start(self, ego_state: np.ndarray, history: np.ndarray | None = None,
              history_valid: np.ndarray | None = None) -> list[str]:
        """Choose the route from the ego's state; returns its SUMO edge ids.

        The start lane is the one that best explains the logged state (``SumoLaneGraph.
        start_lanes``: position, heading and, from ``history`` ``(T, STATE_DIM)`` whose last row is
        now, the direction of the last second of motion); the goal chooses the route among the
        routes out of that lane, and between lanes only where they explain the state equally well.
        """
        xy = ego_state[[StateColumn.X, StateColumn.Y]]
        heading = float(ego_state[StateColumn.HEADING])
        moving = None
        if history is not None and history_valid is not None:
            moving = motion_heading(history, history_valid)
        matches = self.graph.start_lanes(xy, heading, moving, max_distance_m=4.0)
        if not matches:
            raise NoRouteError(
                f"ego at ({xy[0]:.1f}, {xy[1]:.1f}): no heading-compatible lane within 4 m"
            )
        best: tuple[float, list[int]] | None = None
        first = matches[0]
        for m in matches:
            for route in self.graph.routes_from(m.lane, m.s_m, self.config.route_search_m):
                if self.goal_xy is None:
                    continue
                path = Path.from_points(self.graph.route_polyline(route, m.s_m), 1.0)
                s_goal, d_goal = path.project(self.goal_xy)
                if d_goal <= self.config.goal_tolerance_m and (best is None or s_goal < best[0]):
                    best = (s_goal, route)
                    first = m
        if best is not None:
            self.route, self.passes_goal = best[1], True
        else:
            routes = self.graph.routes_from(first.lane, first.s_m, self.config.route_search_m)
            self.route = routes[int(self.rng.integers(len(routes)))]
        self.start_match = first
        polyline = self.graph.route_polyline(self.route, first.s_m)
        limits = self._limits_along(self.route, polyline)
        self.route_path = Path.from_points(polyline, limits)
        self.progress = RouteProgress(self.route_path, xy)
        # Where each signalised junction link of the route begins (arc length on route_path).
        starts = self.graph.route_lane_starts(self.route, first.s_m)
        self._junction_links = [(float(starts[i] + self.graph.length_m[lane]), lane) for i, lane in enumerate(self.route)
                                if self.graph.is_internal[lane]]
        self._signal_links = [
            (float(starts[i]), *self.graph.link_signal[lane])
            for i, lane in enumerate(self.route)
            if lane in self.graph.link_signal and starts[i] > 0.0
        ]
        self._stop_links = [float(starts[i]) for i, lane in enumerate(self.route)
                            if lane in self.graph.stop_links and starts[i] > 0.0]
        self._stopped_at: set[float] = set()
        self._last_nominal = None
        return self.graph.route_edges(self.route)

    def _limits_along(self, route: list[int], polyline: np.ndarray) -> np.ndarray:
        """Speed limit of each polyline vertex: that of the route lane nearest to it."""
        limits = np.empty(len(polyline))
        lane_pts = [(self.graph.shapes[lane], self.graph.speed_limit_mps[lane]) for lane in route]
        for i, p in enumerate(polyline):
            best = min(lane_pts, key=lambda lp: np.min(np.hypot(*(lp[0] - p).T)))
            limits[i] = best[1]
        # A lane without a limit (0) must not stop the ego: fall back to 13.4 m/s (30 mph).
        limits[limits <= 0] = 13.4
        return limits

    # -- per step ----------------------------------------------------------------------------
    def _current_path(self, ego_state: np.ndarray) -> Path:
        assert self.route_path is not None, "start() first"
        route = self.route_path
        xy = ego_state[[StateColumn.X, StateColumn.Y]]
        heading = float(ego_state[StateColumn.HEADING])
        s_now, lateral = self.progress.advance(xy)
        self._path_offset_s = s_now
        lane_heading = float(route.heading_at(np.array(s_now)))
        heading_err = abs(wrap_angle(heading - lane_heading))  # normalize_angle's bits, in floats
        if lateral <= _JOIN_LATERAL_M and heading_err <= _JOIN_HEADING_RAD:
            return route.sub_path(s_now)
        speed = float(np.hypot(ego_state[StateColumn.VX], ego_state[StateColumn.VY]))
        join_s = min(s_now + max(self.config.min_lookahead_m, speed * self.config.lookahead_s), route.length_m)
        if join_s - s_now < 1.0:
            return route.sub_path(s_now)
        return join_with_bezier(xy, heading, route, join_s)

    def next_junction_link(self) -> int | None:
        """The junction link (internal lane) of the route the ego is on or drives to next, as of
        the last ``nominal_plan``; None when no junction is left."""
        for end_s, lane in self._junction_links:
            if end_s > self._path_offset_s:
                return lane
        return None

    def _signal_stop_s(self, speed_mps: float, signal_states: dict[str, str] | None) -> float | None:
        """Arc length (on the current path) where the ego's centre must stop for a red link
        ahead, or None. Yellow counts as red when the ego can still stop at a_dec; a red link it
        can no longer stop for even at a_emg is passed (it entered on yellow)."""
        if not self.config.respect_signals or not signal_states:
            return None
        for link_s, tls_id, index in self._signal_links:
            ahead = link_s - self._path_offset_s
            if ahead <= 0.0:
                continue
            states = signal_states.get(tls_id)
            if states is None or index >= len(states):
                continue
            char = states[index]
            stop_s = ahead - self.config.stop_line_gap_m - 0.5 * self.ego_length_m
            braking_m = speed_mps * speed_mps / 2.0
            if char in "rRsSu":
                if stop_s >= 0.0 and braking_m / self.config.emergency_decel_mps2 <= stop_s + 0.5:
                    return max(stop_s, 0.0)
            elif char in "yY":
                if stop_s >= 0.0 and braking_m / self.config.decel_mps2 <= stop_s:
                    return stop_s
            return None  # the first signalised link ahead decides
        return None

    def _stop_sign_s(self, speed_mps: float) -> float | None:
        """Arc length (on the current path) where the centre stops for the next stop-sign link
        not yet stopped at. A stop counts once the vehicle stands (< 0.3 m/s) within 4 m of
        its stop point; then it goes, yielding only as its predictions demand."""
        if not self.config.respect_stop_signs:
            return None
        for link_s in self._stop_links:
            if link_s in self._stopped_at:
                continue
            ahead = link_s - self._path_offset_s
            stop_s = ahead - self.config.stop_line_gap_m - 0.5 * self.ego_length_m
            if ahead <= 0.0:
                self._stopped_at.add(link_s)  # already past it
                continue
            if speed_mps < 0.3 and stop_s < 4.0:
                self._stopped_at.add(link_s)
                continue
            braking_m = speed_mps * speed_mps / (2.0 * self.config.emergency_decel_mps2)
            if stop_s >= 0.0 and braking_m <= stop_s + 0.5:
                return max(stop_s, 0.0)
            self._stopped_at.add(link_s)  # too late to stop: it goes through
        return None

    def nominal_plan(self, ego_state: np.ndarray, signal_states: dict[str, str] | None = None) -> NominalPlan:
        """The plan without regard to other agents: lane speed limits, a stop before a red link
        of the route (``respect_signals``) and one stop at each stop sign
        (``respect_stop_signs``).

        A standing agent asks for it with the same state step after step. The plan is a pure
        function of the inputs (the state, the route's signal states) and of the planner's
        state before the call (the progress on the route, the stops passed), which it may also
        change: where the last call found that state at a fixed point (it left it as it found
        it), a call with the same inputs would compute the same plan and leave the state as it
        is, so the last plan is returned (read-only, as every nominal plan made here)."""
        inputs = (ego_state.dtype.str, ego_state.shape, ego_state.tobytes(), self._signal_key(signal_states))
        before = self._nominal_state()
        last = self._last_nominal
        if last is not None and last[0] == inputs and last[1] == before:
            return last[2]
        plan = self._make_nominal_plan(ego_state, signal_states)
        for array in (plan.trajectory, plan.s_m):
            array.flags.writeable = False
        self._last_nominal = (inputs, before, plan) if self._nominal_state() == before else None
        return plan

    def _signal_key(self, signal_states: dict[str, str] | None) -> tuple | None:
        """What ``_signal_stop_s`` reads of ``signal_states``: whether there are any, and the
        states of the route's signals."""
        if not signal_states:
            return None
        return tuple(signal_states.get(tls_id) for _, tls_id, _ in self._signal_links)

    def _nominal_state(self) -> tuple:
        """The planner state a nominal plan reads and may change: the route progress (its arc
        length and last position, by their bits) and the stop links passed.
        ``_path_offset_s`` is written before it is read: an output, the same for the same inputs
        and state."""
        last_xy = self.progress._last_xy
        return (float(self.progress.progress_s).hex(), None if last_xy is None else last_xy.tobytes(),
                frozenset(self._stopped_at))

    def _make_nominal_plan(self, ego_state: np.ndarray, signal_states: dict[str, str] | None) -> NominalPlan:
        """``nominal_plan``, made."""
        path = self._current_path(ego_state)
        speed = float(np.hypot(ego_state[StateColumn.VX], ego_state[StateColumn.VY]))
        s, v = nominal_profile(speed, path, self.config.acceleration_limits)
        stops = [x for x in (self._signal_stop_s(speed, signal_states), self._stop_sign_s(speed)) if x is not None]
        stop_s = min(stops) if stops else None
        if stop_s is not None and stop_s < s[-1]:
            s_stop, v_stop, _ = stop_profile(speed, stop_s, self.config.acceleration_limits, brake_as_needed=True)
            # Until the stop takes over, never faster than the nominal profile.
            use_stop = s_stop <= s
            s, v = np.where(use_stop, s_stop, s), np.where(use_stop, v_stop, v)
        # At the end of its route the remaining path is a point: the ego keeps its heading there
        # (without it a standing ego turned to heading 0, east, and its box with it).
        heading = float(ego_state[StateColumn.HEADING])
        return NominalPlan(trajectory_along(path, s, v, heading_on_point_rad=heading), path, s)

    @staticmethod
    def _hit_from_behind(ego_row: np.ndarray, agent_row: np.ndarray) -> bool:
        """The agent's box centre is behind the ego's (in the ego's frame) at the first contact:
        a follower running into the ego, which braking cannot avoid (it makes it worse)."""
        h = ego_row[TrajColumn.HEADING]
        dx = agent_row[TrajColumn.X] - ego_row[TrajColumn.X]
        dy = agent_row[TrajColumn.Y] - ego_row[TrajColumn.Y]
        return bool(dx * np.cos(h) + dy * np.sin(h) < 0.0)

    def _sample_hits(self, ego_boxes: np.ndarray, prediction: Prediction, agent_lengths_m: np.ndarray,
                     agent_widths_m: np.ndarray, ego_road_z_m: float | None, agent_road_z_m: np.ndarray | None,
                     sample_boxes: np.ndarray | None,
                     sample_centres: tuple[np.ndarray, np.ndarray] | None = None,
                     sample_bounds: np.ndarray | None = None) -> SameTimeOverlap:
        """``(N, K)`` the swept same-time test of the plan's boxes against every sample (at one
        road level), run on the agents whose samples come near the plan at all
        (``geometry.rows_that_may_meet``; the others cannot touch it), whose samples alone are
        made boxes, prepared for the test as trajectories of one size each
        (``BoxTrajectories.of_one_size``, their bounding boxes from the centres' bounds), less the
        samples that repeat their agent's first bit for bit (``samples_repeating_the_first``:
        they get its answers): the answers of the test on all of them, to the bit. ``sample_centres``: the samples' x and y,
        ``(N, K*H)`` each, and ``sample_bounds``: their ``geometry.centre_bounds`` ``(N, 4)``, when
        the caller has them."""
        samples = prediction.samples
        radius = 0.5 * np.sqrt(np.asarray(agent_lengths_m, dtype=np.float64) ** 2
                               + np.asarray(agent_widths_m, dtype=np.float64) ** 2)
        x, y = (samples[..., TrajColumn.X], samples[..., TrajColumn.Y]) if sample_centres is None else sample_centres
        if sample_bounds is None:
            near = np.flatnonzero(rows_that_may_meet(ego_boxes, x, y, radius))
        else:
            near = np.flatnonzero(rows_whose_centres_may_meet(ego_boxes, sample_bounds, radius))
        overlap = np.zeros(samples.shape[:2], dtype=bool)
        first = np.full(samples.shape[:2], -1, dtype=np.int64)
        if near.size == 0:
            return SameTimeOverlap(overlap, first)
        k = samples.shape[1]
        # Each (agent, sample) of the near agents is one trajectory, in the order of the answers;
        # a sample that repeats its agent's first (a standing agent's) is not tested again.
        bounds = centre_bounds(x[near].reshape(near.size * k, -1), y[near].reshape(near.size * k, -1))
        repeat = samples_repeating_the_first(samples, near, bounds.reshape(near.size, k, 4))
        own = np.flatnonzero(~repeat.ravel())
        flat = (near[:, None] * k + np.arange(k)).ravel()[own]  # rows of the (N * K) samples
        agent = near[own // k]
        if sample_boxes is None:
            boxes = trajectory_boxes(np.take(samples.reshape((-1,) + samples.shape[2:]), flat, axis=0),
                                     agent_lengths_m[agent], agent_widths_m[agent])
        else:
            boxes = np.take(sample_boxes.reshape((-1,) + sample_boxes.shape[2:]), flat, axis=0)
        prepared = BoxTrajectories.of_one_size(boxes, bounds[own])
        part = overlap_at_one_level(self.road_levels, trajectories_overlap_same_time, ego_boxes, prepared,
                                    ego_road_z_m, None if agent_road_z_m is None else agent_road_z_m[agent],
                                    swept=True)
        near_overlap = np.zeros(near.size * k, dtype=bool)
        near_first = np.full(near.size * k, -1, dtype=np.int64)
        near_overlap[own], near_first[own] = part.overlap, part.first_step
        near_overlap, near_first = near_overlap.reshape(near.size, k), near_first.reshape(near.size, k)
        # Identical trajectories (and the same agent's road under them) give identical answers.
        overlap[near] = np.where(repeat, near_overlap[:, :1], near_overlap)
        first[near] = np.where(repeat, near_first[:, :1], near_first)
        return SameTimeOverlap(overlap, first)

    def compute_planner_trajectory(
        self,
        ego_state: np.ndarray,
        nominal_plan: NominalPlan,
        prediction: Prediction,
        agent_lengths_m: np.ndarray,
        agent_widths_m: np.ndarray,
        ego_road_z_m: float | None = None,
        agent_road_z_m: np.ndarray | None = None,
        sample_boxes: np.ndarray | None = None,
        sample_centres: tuple[np.ndarray, np.ndarray] | None = None,
        sample_bounds: np.ndarray | None = None,
    ) -> PlanResult:
        """Revise this step's ``nominal_plan`` against the predicted samples.

        ``agent_lengths_m`` / ``agent_widths_m`` are ``(N,)``, aligned with ``prediction.agent_ids``.
        With ``road_levels``, ``ego_road_z_m`` and ``agent_road_z_m`` ``(N,)`` (the road under
        each now), a sample that touches the plan only on another level is no hit.
        ``sample_boxes``: ``trajectory_boxes`` of the samples at those sizes, when the caller has
        built them already (the loop does not: most samples of a busy scene are far from the plan,
        so it passes their centres and bounds, and the boxes of the near ones are built here).
        ``sample_centres``: the samples' x and y as ``(N, K*H)`` slabs, when the caller has made
        them (the loop makes them once a step for the planner and the step record).
        ``sample_bounds``: ``geometry.centre_bounds`` ``(N, 4)`` of each agent's samples, likewise
        (the loop makes them once a step from the centres).
        """
        nominal = nominal_plan.trajectory
        n = prediction.agent_ids.shape[0]
        if n == 0:
            return PlanResult(nominal, nominal, False, False)
        ego_boxes = self._nominal_boxes(nominal_plan)  # (H, 5)
        hit = self._sample_hits(ego_boxes, prediction, agent_lengths_m, agent_widths_m, ego_road_z_m, agent_road_z_m,
                                sample_boxes, sample_centres, sample_bounds)
        if not hit.overlap.any():
            return PlanResult(nominal, nominal, False, False, nominal_boxes=ego_boxes)
        first = np.where(hit.overlap, hit.first_step, HORIZON_STEPS)
        # The earliest cross point over all colliding samples; margin per the other's length.
        stop_points = []
        for i, k in zip(*np.nonzero(hit.overlap)):
            step = int(first[i, k])
            if self.config.ignore_from_behind and self._hit_from_behind(nominal[step], prediction.samples[i, k, step]):
                continue
            margin = self.config.stop_margin_for(float(agent_lengths_m[i]))
            cross_s = float(nominal_plan.s_m[step])
            stop_points.append((cross_s - margin, cross_s, int(prediction.agent_ids[i])))
        if not stop_points:
            return PlanResult(nominal, nominal, False, False, nominal_boxes=ego_boxes)
        stop_s = min(p[0] for p in stop_points)
        cross_s = min(p[1] for p in stop_points)  # the emergency stop is judged on the cross point
        yielded_to = sorted({aid for _, _, aid in stop_points})
        speed = float(np.hypot(ego_state[StateColumn.VX], ego_state[StateColumn.VY]))
        s, v, emergency = stop_profile(speed, stop_s, self.config.acceleration_limits, cross_s_m=cross_s)
        plan = trajectory_along(nominal_plan.path, s, v, heading_on_point_rad=float(ego_state[StateColumn.HEADING]))
        return PlanResult(nominal, plan, True, emergency, yielded_to, stop_s, ego_boxes)

    def _nominal_boxes(self, nominal_plan: NominalPlan) -> np.ndarray:
        """``trajectory_boxes`` of the nominal plan at the ego's size, read-only; the same plan
        (``nominal_plan`` returns its last one while the ego stands) gets the same boxes."""
        last = self._last_nominal_boxes
        if last is not None and last[0] is nominal_plan:
            return last[1]
        boxes = trajectory_boxes(nominal_plan.trajectory, self.ego_length_m, self.ego_width_m)
        boxes.flags.writeable = False
        self._last_nominal_boxes = (nominal_plan, boxes)
        return boxes
