"""``reactive``: the interactive simulator policy (InterSim-style, spec "Reactive agent policy").

Log replay cannot measure what the paper measures: its agents never react to the ego. Here,
every 0.1 s step:

1. **Who is re-planned.** An agent whose future (its current plan, or its logged future)
   overlaps the ego's current plan in time and space (same-step boxes, swept) is re-planned;
   agents whose logged future overlaps a re-planned agent's new plan are pulled in breadth-first.
   Once re-planned an agent stays re-planned (it has left its log; it cannot jump back). The
   others follow their logs exactly.
2. **Path.** A re-planned vehicle or cyclist drives a lane route through its own last logged
   position (so, by default, along the lanes of its logged future) with the P4P planner's
   geometry: a cubic Bezier joins it to its lane, and its speed approaches the lane limit
   (``AGENT_PLANNER``: 1.5 m/s^2 up, 3 m/s^2 down, up to 8 m/s^2 in an emergency) and stops for red signals. With ``diverse``
   it takes a random feasible route instead (seeded), and its Bezier joins aim a random 0.6 to 1.6
   times as far ahead. Agents on no lane (pedestrians, a car in a parking lot) follow the path of
   their logged future at their current speed.
3. **Conflicts.** For each other party whose plan collides with the agent's (the ego first, then
   the agents re-planned before it this step): if the other is already on the agent's path
   ahead of it, the agent yields; if the agent is already on the other's path ahead of it, it
   passes; otherwise the learned relation predictor (``p4p_sumo.relation``) decides, P(agent
   yields to the other) against ``relation_threshold``. To yield is to slow down smoothly and
   stop ``YIELD_MARGIN_M`` before the first conflict point (``kinematics.stop_profile``).

The relation predictor is the same module the ``p4p`` predictor uses, with the same shipped
weights. Agent sizes are the ones SUMO knows (the median logged box).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from p4p_sumo.scenario import ObjectType, StateColumn, agent_sizes
from p4p_sumo.agents.base import AgentPolicy, AgentPolicyContext, AgentTargets
from p4p_sumo.geometry import trajectories_overlap_any_time, trajectories_overlap_same_time
from p4p_sumo.kinematics import Path, constant_speed_profile, state_from_plan_row, stop_profile, trajectory_along
from p4p_sumo.planner.config import PlannerConfig
from p4p_sumo.planner.p4p_planner import NoRouteError, P4PPlanner
from p4p_sumo.predictors.log_oracle import logged_future
from p4p_sumo.trajectory import HISTORY_STEPS, HORIZON_STEPS, trajectory_boxes

#: How re-planned agents drive: human-like comfort limits (1.5 / 3 m/s^2), hard braking up to
#: 8 m/s^2 (0.8 g: an agent entering the scene fast behind a queue needs it), a 2 m stop margin.
AGENT_PLANNER = PlannerConfig(
    accel_mps2=1.5, decel_mps2=3.0, emergency_decel_mps2=8.0, emergency_distance_m=2.0,
    stop_margin_m=2.0, lookahead_s=1.0, min_lookahead_m=6.0, route_search_m=200.0,
)
YIELD_MARGIN_M = 2.0
#: At most this many agents are pulled in per step (breadth-first), so one step stays cheap.
MAX_REPLANNED_PER_STEP = 24


@dataclass
class _Replanned:
    """A re-planned agent: its planner (vehicles on a lane) or its logged path (others)."""

    planner: P4PPlanner | None
    path: Path | None
    plan: np.ndarray | None = None  # (HORIZON_STEPS, TRAJ_DIM), steps t..t+79 of the last step


def _logged_path(states: np.ndarray, valid: np.ndarray, start: int, now_xy: np.ndarray, heading: float) -> Path:
    """The agent's logged positions from ``start`` on, from where it is now, extended 80 m
    straight beyond the log's end (so the path never runs out within the horizon)."""
    pts = states[start:, :][valid[start:]][:, [StateColumn.X, StateColumn.Y]]
    pts = np.vstack([now_xy[None], pts]) if pts.size else now_xy[None]
    if len(pts) >= 2 and np.hypot(*(pts[-1] - pts[-2])) > 1e-3:
        d = pts[-1] - pts[-2]
        direction = d / np.hypot(*d)
    else:
        direction = np.array([np.cos(heading), np.sin(heading)])
    pts = np.vstack([pts, pts[-1] + 80.0 * direction])
    return Path.from_points(pts, 0.0)


class ReactivePolicy(AgentPolicy):
    name = "reactive"

    def __init__(self, diverse: bool = False, relation_threshold: float = 0.5,
                 relation_weights: str | None = None):
        self.diverse = bool(diverse)
        self.relation_threshold = float(relation_threshold)
        self.relation_weights = relation_weights

    def initialize(self, context: AgentPolicyContext) -> None:
        super().initialize(context)
        self.lengths, self.widths = agent_sizes(context.scenario.tracks)  # the sizes SUMO knows
        self.rng = np.random.default_rng([context.seed, 7])
        self.replanned: dict[int, _Replanned] = {}
        self.replanned_order: list[int] = []
        from p4p_sumo.relation import RelationPredictor

        self.relation = RelationPredictor.load(self.relation_weights)
        self.lane_map = self.relation.lane_map_from_sumo(context.lane_graph)
        self.relation_calls = 0

    # -- building blocks -----------------------------------------------------------------------
    def _boxes(self, a: int, traj: np.ndarray) -> np.ndarray:
        return trajectory_boxes(traj, self.lengths[a], self.widths[a])

    def _start_replanning(self, a: int, state: np.ndarray, step: int) -> _Replanned:
        tracks = self.context.scenario.tracks
        kind = tracks.object_types[a]
        if kind in (ObjectType.VEHICLE, ObjectType.CYCLIST):
            last = np.flatnonzero(tracks.valid[a])[-1]
            goal = tracks.states[a, last, [StateColumn.X, StateColumn.Y]]
            config = AGENT_PLANNER
            if self.diverse:
                goal = None  # a random feasible route
                config = replace(config, min_lookahead_m=config.min_lookahead_m * float(self.rng.uniform(0.6, 1.6)))
            planner = P4PPlanner(self.context.lane_graph, config, self.lengths[a], self.widths[a], goal,
                                 seed=int(self.rng.integers(1 << 31)))
            try:
                planner.start(state)
                return _Replanned(planner, None)
            except NoRouteError:
                pass
        path = _logged_path(tracks.states[a], tracks.valid[a], step, state[[StateColumn.X, StateColumn.Y]],
                            float(state[StateColumn.HEADING]))
        return _Replanned(None, path)

    def _nominal(self, a: int, r: _Replanned, state: np.ndarray, signals: dict[str, str]) -> np.ndarray:
        if r.planner is not None:
            return r.planner.nominal_plan(state, signals)
        speed = float(np.hypot(state[StateColumn.VX], state[StateColumn.VY]))
        s_now, _ = r.path.project(state[[StateColumn.X, StateColumn.Y]])
        path = r.path.sub_path(s_now)
        return trajectory_along(path, constant_speed_profile(speed, path.length_m), speed)

    def _ahead_on_path(self, mover: int, mover_plan: np.ndarray, other: int, other_state: np.ndarray) -> bool:
        """The other party's current box overlaps the mover's planned path (any time)."""
        box = np.array([[other_state[StateColumn.X], other_state[StateColumn.Y], other_state[StateColumn.HEADING],
                         self.lengths[other], self.widths[other]]])
        return bool(trajectories_overlap_any_time(self._boxes(mover, mover_plan), box).overlap)

    def _yields(self, a: int, plan_a: np.ndarray, b: int, plan_b: np.ndarray, now: np.ndarray,
                history: np.ndarray, history_valid: np.ndarray) -> bool:
        """Does agent ``a`` yield to party ``b`` (the ego or another agent)?"""
        if self._ahead_on_path(a, plan_a, b, now[b]):
            return True
        if self._ahead_on_path(b, plan_b, a, now[a]):
            return False
        self.relation_calls += 1
        p = self.relation.predict_yield_probability(
            history, history_valid, self.context.scenario.tracks.object_types,
            np.array([b]), np.array([a]), self.lane_map,
        )
        return bool(p[0] >= self.relation_threshold)

    # -- the step ------------------------------------------------------------------------------
    def compute_agent_states(self, step, realised, realised_valid, ego_plan) -> AgentTargets:
        ctx = self.context
        tracks = ctx.scenario.tracks
        ego = ctx.ego_index
        num = tracks.num_tracks
        in_log = step < tracks.num_steps
        states = tracks.states[:, step].copy() if in_log else np.full((num, tracks.states.shape[-1]), np.nan)
        valid = tracks.valid[:, step].copy() if in_log else np.zeros(num, dtype=bool)
        now = realised[:, step - 1]
        present = realised_valid[:, step - 1].copy()
        present[ego] = False
        signals = ctx.signal_states(step - 1) if ctx.signal_states else {}

        # Everyone's future as it stands: re-planned agents' last plans, the others' logs.
        futures = logged_future(tracks.states, tracks.valid, step - 1, np.nan_to_num(now))
        future_valid = np.zeros((num, HORIZON_STEPS), dtype=bool)
        t_idx = np.minimum(step + np.arange(HORIZON_STEPS), tracks.num_steps - 1)
        future_valid[:] = tracks.valid[:, t_idx] & (step + np.arange(HORIZON_STEPS) < tracks.num_steps)
        for a, r in self.replanned.items():
            if r.plan is not None:
                futures[a, :-1], futures[a, -1] = r.plan[1:], r.plan[-1]
                future_valid[a] = True
        boxes = trajectory_boxes(futures, self.lengths, self.widths)
        ego_boxes = self._boxes(ego, ego_plan)

        # 1. Who is re-planned: those whose future overlaps the ego's plan, then (breadth-first,
        # below) log followers whose future overlaps a re-planned agent's new plan.
        hit = trajectories_overlap_same_time(ego_boxes, boxes, None, future_valid).overlap & present
        queue = [int(a) for a in np.flatnonzero(hit) if a not in self.replanned]
        new_plans: dict[int, np.ndarray] = {}
        history = np.nan_to_num(realised[:, step - HISTORY_STEPS : step])
        history_valid = realised_valid[:, step - HISTORY_STEPS : step]
        order = [a for a in self.replanned_order if present[a]]
        queued = set(queue)
        pulled = 0
        i = 0
        # 2. Plan every re-planned agent present now: the ones from earlier steps, then the newly
        # pulled ones in breadth-first order. Each yields (or not) to the ego and to the agents
        # planned before it.
        while i < len(order) or (queue and pulled < MAX_REPLANNED_PER_STEP):
            if i == len(order):
                a = queue.pop(0)
                self.replanned[a] = self._start_replanning(a, now[a], step)
                self.replanned_order.append(a)
                order.append(a)
                pulled += 1
            a = order[i]
            i += 1
            r = self.replanned[a]
            nominal = self._nominal(a, r, now[a], signals)
            parties = [(ego, ego_plan)] + [(b, new_plans[b]) for b in new_plans]
            stop_s = None
            nominal_boxes = self._boxes(a, nominal)
            # Arc length from where the agent is now to each plan step (index h + 1).
            pts = np.vstack([now[a, [StateColumn.X, StateColumn.Y]][None], nominal[:, :2]])
            s_plan = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
            party_boxes = np.stack([self._boxes(b, plan_b) for b, plan_b in parties])  # one check for all
            collide = trajectories_overlap_same_time(nominal_boxes, party_boxes, swept=True)
            for j in np.flatnonzero(collide.overlap):
                b, plan_b = parties[j]
                if not self._yields(a, nominal, b, plan_b, now, history, history_valid):
                    continue
                point = float(s_plan[int(collide.first_step[j]) + 1]) - YIELD_MARGIN_M
                stop_s = point if stop_s is None else min(stop_s, point)
            # Log followers cannot react: a re-planned agent about to run into one (from behind
            # or from the side) yields to it. One that would hit this agent from behind is pulled
            # in and re-planned instead (below).
            log_followers = present.copy()
            log_followers[list(self.replanned)] = False
            log_followers[a] = False
            if log_followers.any():
                hits = trajectories_overlap_same_time(nominal_boxes, boxes, None, future_valid & log_followers[:, None], swept=True)
                for b in np.flatnonzero(hits.overlap):
                    k = int(hits.first_step[b])
                    if P4PPlanner._hit_from_behind(nominal[k], futures[b, k]):
                        continue
                    point = float(s_plan[k + 1]) - YIELD_MARGIN_M
                    stop_s = point if stop_s is None else min(stop_s, point)
            plan = nominal
            if stop_s is not None:
                speed = float(np.hypot(now[a, StateColumn.VX], now[a, StateColumn.VY]))
                s, v, _ = stop_profile(speed, stop_s, AGENT_PLANNER.acceleration_limits)
                plan = trajectory_along(Path.from_points(pts, 0.0), s, v,
                                        heading_on_point_rad=now[a, StateColumn.HEADING])
            new_plans[a] = plan
            r.plan = plan
            followers = present.copy()
            followers[list(self.replanned)] = False
            followers[list(queued)] = False
            if followers.any():
                pull = trajectories_overlap_same_time(self._boxes(a, plan), boxes, None, future_valid & followers[:, None]).overlap
                for b in np.flatnonzero(pull):
                    queue.append(int(b))
                    queued.add(int(b))
            states[a] = state_from_plan_row(plan[0], self.lengths[a], self.widths[a])
            valid[a] = True
        # A re-planned agent that left the world (it never comes back on its log) stays out.
        for a in self.replanned:
            if not present[a]:
                valid[a] = False
        return AgentTargets(states, valid)
