"""``reactive``: the interactive simulator policy (InterSim-style; docs/agents.md,
"reactive": agents whose future overlaps the ego's plan are re-planned, and yield or pass by rule
or by the relation predictor).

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
   **Reaction time**: an agent with right of way over the ego at its next junction link (green
   ``G``, a major link, or a link the ego's junction link must give way to:
   ``_has_right_of_way``) does not expect the ego to cut across its
   path ahead (headings more than ``SAME_DIRECTION_RAD`` apart, and the agent was not already
   giving way to it): it brakes for it only ``REACTION_S`` after it first has it there. An ego
   ahead in the agent's own direction, one it already gave way to, or any ego in the way of an
   agent that must give way itself is braked for at once. Without it every agent stopped within
   0.1 s for an ego that drove into its way, so a planner that missed a conflict was never
   punished (issue 18).
   **Insisting agents**: a share ``insisting_share`` (default ``INSISTING_SHARE``, drawn per
   agent from the run's seed) of the vehicles and cyclists do not yield to the ego when they have
   right of way over it (as above), whatever the relation predictor says. Real drivers
   insist on their right of way; with agents that always give way, a planner that misses a
   conflict is never punished for it.
4. **States.** A re-planned agent moves to the first state of its plan; the others take their
   logged state. A re-planned agent that left the world stays out.

The relation predictor is the same module the ``p4p`` predictor uses, with the same shipped
weights. Agent sizes are the ones SUMO knows (the median logged box).
"""

from __future__ import annotations

import math
from collections.abc import Collection
from dataclasses import dataclass, replace

import numpy as np

from p4p_sumo.scenario import STEP_S, ObjectType, StateColumn, agent_sizes
from p4p_sumo.agents.base import AgentInput, AgentPolicy, AgentPolicyContext, AgentTargets
from p4p_sumo.agents.step_answers import StepAnswers, input_bytes
from p4p_sumo.geometry import (
    BoxTrajectories, SameTimeOverlap, box_meets_path, make_boxes, trajectories_overlap_same_time, window_aabbs,
)
from p4p_sumo.kinematics import (
    YIELD_MARGIN_M, Path, constant_speed_profile, state_from_plan_row, stop_profile, trajectory_along,
)
from p4p_sumo.planner.config import PlannerConfig
from p4p_sumo.planner.p4p_planner import NoRouteError, P4PPlanner
from p4p_sumo.predictors.log_oracle import LoggedFutures
from p4p_sumo.sumo.road_levels import (
    boxes_on_path_at_one_level, overlap_at_one_level, road_z_under_m, same_time_hits_at_one_level,
)
from p4p_sumo.trajectory import HISTORY_STEPS, HORIZON_STEPS, TrajColumn, trajectory_boxes

#: How re-planned agents drive: human-like comfort limits (1.5 / 3 m/s^2), hard braking up to
#: 8 m/s^2 (0.8 g: an agent entering the scene fast behind a queue needs it), a 2 m stop margin.
AGENT_PLANNER = PlannerConfig(
    accel_mps2=1.5, decel_mps2=3.0, emergency_decel_mps2=8.0, emergency_distance_m=2.0,
    stop_margin_m=2.0, lookahead_s=1.0, min_lookahead_m=6.0, route_search_m=200.0,
)
#: At most this many agents are pulled in per step (breadth-first), so one step stays cheap.
MAX_REPLANNED_PER_STEP = 24
#: Share of vehicles and cyclists that never yield to the ego while they have right of way.
INSISTING_SHARE = 0.2
#: How long a re-planned agent takes to react to an ego that has cut across its path ahead
#: (a driver not already giving way to it does not expect it): a human perception-reaction time
#: for an unexpected obstacle (typically 0.7-1.5 s; the AASHTO stopping-sight design value is
#: 2.5 s). Until then it keeps its plan.
REACTION_S = 1.0
#: The ego's junction link is looked for at its pose now and every this many steps of its plan.
EGO_LINK_STRIDE_STEPS = 5
#: Headings closer than this: the ego drives the agent's way (ahead in its lane), not across it.
SAME_DIRECTION_RAD = np.deg2rad(45.0)


def _same_direction(state_a: np.ndarray, state_b: np.ndarray) -> bool:
    """Two ``(STATE_DIM,)`` states head the same way within ``SAME_DIRECTION_RAD``."""
    diff = float(state_a[StateColumn.HEADING]) - float(state_b[StateColumn.HEADING])
    return abs((diff + np.pi) % (2.0 * np.pi) - np.pi) < SAME_DIRECTION_RAD


@dataclass
class _Replanned:
    """A re-planned agent: its planner (vehicles on a lane) or its logged path (others)."""

    planner: P4PPlanner | None
    path: Path | None
    plan: np.ndarray | None = None  # (HORIZON_STEPS, TRAJ_DIM), steps t..t+79 of the last step


@dataclass(frozen=True)
class _StepView:
    """What the parts of one step read: the run at ``step - 1`` and everyone's future from there."""

    step: int  # the step the states are for
    now: np.ndarray  # (A, STATE_DIM) the realised states at step - 1 (NaN where absent)
    present: np.ndarray  # (A,) bool: in the world at step - 1, the ego excluded
    signals: dict[str, str]  # tls id -> SUMO link states at step - 1
    history: np.ndarray  # (A, HISTORY_STEPS, STATE_DIM), NaN as 0: the relation predictor's input
    history_valid: np.ndarray  # (A, HISTORY_STEPS) bool
    ego_plan: np.ndarray  # (HORIZON_STEPS, TRAJ_DIM) for steps step .. step+79
    #: (n,) the agents whose futures are tested: the log followers present with a valid step
    #: ahead in their logs (every test's answer for any other agent is "no overlap", or dropped)
    future_rows: np.ndarray
    future_index: np.ndarray  # (A,) each agent's row in ``future_rows``, -1 where none
    future_valid: np.ndarray  # (n, HORIZON_STEPS) bool
    #: (n, HORIZON_STEPS, 5) the logged futures of ``future_rows`` as boxes (``LoggedFutures.
    #: after``, the sizes SUMO knows), prepared once a step for the overlap tests against them
    #: (several per re-planned agent)
    future_boxes: BoxTrajectories
    #: (n + 1 + m, HORIZON_STEPS, 5): ``future_boxes``, then the ego's plan and the
    #: m nominal plans of the agents re-planned before this step, prepared together
    batch: BoxTrajectories
    #: (A,) height of the road under each box at step - 1 (None on a flat map: overlaps are 2-D)
    road_z_m: np.ndarray | None = None

    def per_agent(self, overlap: np.ndarray, first_step: np.ndarray) -> SameTimeOverlap:
        """A test's ``(..., n)`` answers against ``future_boxes`` as ``(..., A)`` ones: no
        overlap (first step -1) for the agents not in ``future_rows``, which is what the test
        says of a trajectory without a valid step."""
        shape = overlap.shape[:-1] + (self.future_index.size,)
        whole_overlap = np.zeros(shape, dtype=bool)
        whole_first = np.full(shape, -1, dtype=np.int64)
        whole_overlap[..., self.future_rows] = overlap
        whole_first[..., self.future_rows] = first_step
        return SameTimeOverlap(whole_overlap, whole_first)


def _nan_as_zero(states: np.ndarray) -> np.ndarray:
    """``np.nan_to_num(states)``, to the bit, for about half its cost on the run's states (NaN
    where an agent is absent, never infinite: then ``np.nan_to_num`` itself, for its +-inf)."""
    out = states.copy()
    np.copyto(out, 0.0, where=np.isnan(out))
    return np.nan_to_num(out) if np.isinf(out).any() else out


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
                 relation_weights: str | None = None, insisting_share: float = INSISTING_SHARE):
        if not 0.0 <= float(insisting_share) <= 1.0:
            raise ValueError(f"reactive agents: insisting_share {insisting_share} must lie in [0, 1]")
        self.diverse = bool(diverse)
        self.relation_threshold = float(relation_threshold)
        self.relation_weights = relation_weights
        self.insisting_share = float(insisting_share)
        #: id(plan) -> (plan, agent, its boxes) this step (``_boxes``); the plans are held, so no id recurs
        self._plan_boxes: dict[int, tuple[np.ndarray, int, np.ndarray]] = {}
        #: id(plan) -> (plan, agent, ``input_bytes`` of its boxes) this step (``_boxes_key``)
        self._plan_box_keys: dict[int, tuple[np.ndarray, int, tuple]] = {}
        # Pure tests whose inputs often repeat bit for bit from one step to the next (standing
        # queues): their answers by those inputs, this step's and the last (``step_answers``).
        self._stop_answers = StepAnswers()  # ``_test_against_stop``: (overlap, first step)
        self._path_answers = StepAnswers()  # ``_ahead_on_path``: bool
        self._stop_plans = StepAnswers()  # ``_stop_plan``: the plan

    def initialize(self, context: AgentPolicyContext) -> None:
        super().initialize(context)
        self.lengths, self.widths = agent_sizes(context.scenario.tracks)  # the sizes SUMO knows
        self.levels = context.road_levels
        self.logs = LoggedFutures(context.scenario.tracks.states, context.scenario.tracks.valid)
        # The log as boxes, one row per track and step (``trajectory_boxes`` of the log at the
        # sizes SUMO knows): the futures' boxes are gathered from it each step (``_observe``).
        log_boxes = self._state_boxes(context.scenario.tracks.states, slice(None))
        self._log_boxes = log_boxes.reshape(-1, 5)
        # Each future's bounding box, by track and step (``window_aabbs``): a future's valid steps
        # hold the log's own boxes (a step held back from the current state is one the log
        # has no valid state at), so its bounding box is its window's of the log.
        self._future_aabbs = window_aabbs(log_boxes, context.scenario.tracks.valid, HORIZON_STEPS)
        self.rng = np.random.default_rng([context.seed, 7])
        # A stream of its own, so who insists does not shift the routes --diverse draws.
        draws = np.random.default_rng([context.seed, 11]).random(context.scenario.tracks.num_tracks)
        kinds = context.scenario.tracks.object_types
        self.insisting = {int(a) for a in np.flatnonzero((draws < self.insisting_share)
                                                         & np.isin(kinds, (ObjectType.VEHICLE, ObjectType.CYCLIST)))}
        self.replanned: dict[int, _Replanned] = {}
        self.replanned_order: list[int] = []
        self._stop_answers, self._path_answers, self._stop_plans = StepAnswers(), StepAnswers(), StepAnswers()
        #: agent -> the step it first had the ego across its path ahead, by surprise
        self._ego_crossing_since: dict[int, int] = {}
        #: agent -> the last step it yielded to the ego
        self._yielded_to_ego_at: dict[int, int] = {}
        from p4p_sumo.relation import RelationPredictor

        self.relation = RelationPredictor.load(self.relation_weights)
        self.lane_map = self.relation.lane_map_from_sumo(context.lane_graph)

    # -- building blocks -----------------------------------------------------------------------
    def _boxes(self, a: int, traj: np.ndarray) -> np.ndarray:
        """Agent ``a``'s plan ``traj`` as boxes, made once per plan and step (a plan is tested in
        several calls: the batches, its parties', ``_ahead_on_path``); read-only."""
        made = self._plan_boxes.get(id(traj))
        if made is not None and made[0] is traj and made[1] == a:
            return made[2]
        boxes = trajectory_boxes(traj, self.lengths[a], self.widths[a])
        self._plan_boxes[id(traj)] = (traj, a, boxes)
        return boxes

    def _boxes_key(self, a: int, traj: np.ndarray) -> tuple:
        """``input_bytes`` of agent ``a``'s plan ``traj`` as boxes (``_boxes``), made once per plan
        and step: the key of the plan in the tests whose answers are kept (``StepAnswers``)."""
        made = self._plan_box_keys.get(id(traj))
        if made is not None and made[0] is traj and made[1] == a:
            return made[2]
        key = input_bytes(self._boxes(a, traj))
        self._plan_box_keys[id(traj)] = (traj, a, key)
        return key

    def _state_boxes(self, states: np.ndarray, agents) -> np.ndarray:
        """``(..., 5)`` boxes of ``states`` ``(n, ..., STATE_DIM)`` of the ``agents`` rows (index
        or slice), at the sizes SUMO knows (``trajectory_boxes``' sizes, not the log's)."""
        lengths = np.asarray(self.lengths, dtype=np.float64)[agents]
        widths = np.asarray(self.widths, dtype=np.float64)[agents]
        extra = (None,) * (states.ndim - 2)  # the sizes broadcast over the steps, if any
        return make_boxes(states[..., StateColumn.X], states[..., StateColumn.Y], states[..., StateColumn.HEADING],
                          lengths[(slice(None),) + extra], widths[(slice(None),) + extra])

    def _start_replanning(self, a: int, state: np.ndarray, step: int, history: np.ndarray | None = None,
                          history_valid: np.ndarray | None = None) -> _Replanned:
        """Start agent ``a`` on its planner (vehicles, cyclists on a lane; the start lane from its
        state and its ``(T, STATE_DIM)`` history up to ``step - 1``) or on its logged path."""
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
                planner.start(state, history, history_valid)
                return _Replanned(planner, None)
            except NoRouteError:
                pass
        path = _logged_path(tracks.states[a], tracks.valid[a], step, state[[StateColumn.X, StateColumn.Y]],
                            float(state[StateColumn.HEADING]))
        return _Replanned(None, path)

    def _nominal(self, a: int, r: _Replanned, state: np.ndarray, signals: dict[str, str]) -> np.ndarray:
        if r.planner is not None:
            return r.planner.nominal_plan(state, signals).trajectory
        speed = float(np.hypot(state[StateColumn.VX], state[StateColumn.VY]))
        s_now, _ = r.path.project(state[[StateColumn.X, StateColumn.Y]])
        path = r.path.sub_path(s_now)
        return trajectory_along(path, constant_speed_profile(speed, path.length_m), speed, wrap_heading=False,
                                heading_on_point_rad=float(state[StateColumn.HEADING]))

    def _overlap(self, test, a: int, plan: np.ndarray, boxes: np.ndarray | BoxTrajectories, rows,
                 road_z_m: np.ndarray | None, **kwargs):
        """``test`` of agent ``a``'s ``plan`` against ``boxes`` (of the agents ``rows``; plain or
        prepared ``BoxTrajectories``), boxes on another road level than ``a``'s not counting
        (``overlap_at_one_level``: its 2-D pass takes the prepared boxes, its pass over the hits
        with heights plain arrays)."""
        plan_boxes = self._boxes(a, plan)
        if road_z_m is None:
            return test(plan_boxes, boxes, **kwargs)
        if not isinstance(boxes, BoxTrajectories):
            return overlap_at_one_level(self.levels, test, plan_boxes, boxes, road_z_m[a], road_z_m[rows], **kwargs)
        prepared, plain_test = boxes, test

        def test(plan_b, boxes_b, valid_b=None, **kw):
            if boxes_b is prepared.boxes:
                return plain_test(plan_b, prepared, **kw)
            return plain_test(plan_b, boxes_b, valid_b=valid_b, **kw)

        return overlap_at_one_level(self.levels, test, plan_boxes, prepared.boxes, road_z_m[a], road_z_m[rows],
                                    valid_b=prepared.valid, **kwargs)

    def _ahead_on_path(self, mover: int, mover_plan: np.ndarray, other: int, other_state: np.ndarray,
                       road_z_m: np.ndarray | None = None) -> bool:
        """The other party's current box overlaps the mover's planned path (any time; on a map
        with two road levels, at the mover's level: ``boxes_on_path_at_one_level``). The answer
        of the same plan boxes, box and heights the step before is taken (``StepAnswers``)."""
        box = np.array([other_state[StateColumn.X], other_state[StateColumn.Y], other_state[StateColumn.HEADING],
                        self.lengths[other], self.widths[other]])
        # A pure test of the plan's boxes, the box (and the heights under them): its answer is
        # kept, and taken where the same inputs come again next step (standing agents).
        key = (self._boxes_key(mover, mover_plan), *input_bytes(box, None if road_z_m is None else road_z_m[[mover, other]]))
        known = self._path_answers.get(key)
        if known is not None:
            return known
        if road_z_m is None:
            meets = box_meets_path(self._boxes(mover, mover_plan), box)
        else:
            meets = bool(boxes_on_path_at_one_level(self.levels, self._boxes(mover, mover_plan), box[None],
                                                    road_z_m[mover], road_z_m[[other]])[0])
        self._path_answers.put(key, meets)
        return meets

    def _yields(self, a: int, plan_a: np.ndarray, b: int, plan_b: np.ndarray, now: np.ndarray,
                history: np.ndarray, history_valid: np.ndarray, road_z_m: np.ndarray | None = None,
                signals: dict[str, str] | None = None, step: int = 0) -> bool:
        """Does agent ``a`` yield to party ``b`` (the ego or another agent) at ``step``? A yield
        to the ego is remembered: an ego the agent already gives way to is no surprise."""
        yields = self._yield_rule(a, plan_a, b, plan_b, now, history, history_valid, road_z_m, signals, step)
        if yields and b == self.context.ego_index:
            self._yielded_to_ego_at[a] = step
        return yields

    def _yield_rule(self, a: int, plan_a: np.ndarray, b: int, plan_b: np.ndarray, now: np.ndarray,
                    history: np.ndarray, history_valid: np.ndarray, road_z_m: np.ndarray | None,
                    signals: dict[str, str] | None, step: int) -> bool:
        """The rule of the module docstring's point 3 (reaction time and insisting: the ego only)."""
        is_ego = b == self.context.ego_index
        if self._ahead_on_path(a, plan_a, b, now[b], road_z_m):
            if is_ego and self._surprised_by_ego(a, now, step, signals, plan_b):
                return self._reacted_to_crossing_ego(a, step)
            return True
        if is_ego:
            self._ego_crossing_since.pop(a, None)
        if self._ahead_on_path(b, plan_b, a, now[a], road_z_m):
            return False
        if is_ego and self._insists(a, signals, now[b], plan_b):
            return False
        p = self.relation.predict_yield_probability(
            history, history_valid, self.context.scenario.tracks.object_types,
            np.array([b]), np.array([a]), self.lane_map,
        )
        return bool(p[0] >= self.relation_threshold)

    def _surprised_by_ego(self, a: int, now: np.ndarray, step: int, signals: dict[str, str] | None,
                          ego_plan: np.ndarray) -> bool:
        """The ego on agent ``a``'s path ahead is a surprise: the agent has right of way at its
        next junction link (a driver who must give way looks out for others), the ego came
        across (not the agent's way), and the agent was not already giving way to it the step
        before."""
        if _same_direction(now[a], now[self.context.ego_index]):
            return False
        if self._yielded_to_ego_at.get(a) == step - 1:
            return False
        return self._has_right_of_way(a, signals, now[self.context.ego_index], ego_plan)

    def _reacted_to_crossing_ego(self, a: int, step: int) -> bool:
        """Agent ``a`` has had the ego across its path ahead since a surprise: it keeps its plan
        until ``REACTION_S`` have passed since it first saw the ego there, then yields (brakes, up
        to the emergency rate)."""
        since = self._ego_crossing_since.setdefault(a, step)
        return (step - since) * STEP_S >= REACTION_S - 1e-9

    def _insists(self, a: int, signals: dict[str, str] | None, ego_now: np.ndarray, ego_plan: np.ndarray) -> bool:
        """Agent ``a`` is an insisting one and has right of way over the ego at its next junction link."""
        return a in self.insisting and self._has_right_of_way(a, signals, ego_now, ego_plan)

    def _has_right_of_way(self, a: int, signals: dict[str, str] | None, ego_now: np.ndarray,
                          ego_plan: np.ndarray) -> bool:
        """Re-planned agent ``a``'s next junction link has right of way over the ego: it is green
        ``G`` or major ``M``, or the ego's junction link (where it is now, else the first its
        plan ``ego_plan`` takes) must give way to it (``SumoLaneGraph.must_give_way``: SUMO's
        junction request). Why the pair: where a permissive left turn is green with the oncoming
        traffic the converter writes both links ``g`` (a WOMD GO beside a green foe), yet the
        through car still has right of way over an ego turning left across it."""
        r = self.replanned.get(a)
        if r is None or r.planner is None:
            return False
        link = r.planner.next_junction_link()
        if link is None:
            return False
        graph = self.context.lane_graph
        if graph.has_right_of_way(link, signals):
            return True
        poses = np.vstack([ego_now[[StateColumn.X, StateColumn.Y, StateColumn.HEADING]],
                           ego_plan[::EGO_LINK_STRIDE_STEPS, [TrajColumn.X, TrajColumn.Y, TrajColumn.HEADING]]])
        ego_link = graph.first_junction_link(poses[:, :2], poses[:, 2])
        return ego_link is not None and graph.must_give_way(ego_link, link, signals)

    # -- the step, in four parts -------------------------------------------------------------------
    def compute_agent_states(self, agent_input: AgentInput) -> AgentTargets:
        """Who is re-planned, plan each of them (yielding where it must), then everyone's state:
        the steps of the module docstring, one method each."""
        self._plan_boxes, self._plan_box_keys = {}, {}  # a plan's boxes are made once a step
        self._stop_answers.next_step()
        self._path_answers.next_step()
        self._stop_plans.next_step()
        # Those re-planned before this step: their nominal plans depend on nothing planned this
        # step, so they are made first, and tested in the ego's batch (``_batched_tests``).
        step = agent_input.step
        present = self._present(agent_input)
        signals = self.context.signal_states(step - 1) if self.context.signal_states else {}
        nominals = {a: self._nominal(a, self.replanned[a], agent_input.realised[a, step - 1], signals)
                    for a in self.replanned_order if present[a]}
        view = self._observe(agent_input, present, signals, nominals)
        ego_hit, follower_hits, party_hits = self._batched_tests(nominals, view)
        planned = self._plan_replanned(view, self._newly_overlapping_the_ego(view, ego_hit), nominals, follower_hits,
                                       party_hits)
        return self._targets(view, planned)

    def _present(self, agent_input: AgentInput) -> np.ndarray:
        """``(A,)`` the agents in the world at ``step - 1``, the ego excluded."""
        present = agent_input.realised_valid[:, agent_input.step - 1].copy()
        present[self.context.ego_index] = False
        return present

    def _observe(self, agent_input: AgentInput, present: np.ndarray, signals: dict[str, str],
                 nominals: dict[int, np.ndarray]) -> _StepView:
        """The run at ``step - 1`` and the log followers' futures as they stand. Who must be
        re-planned, and whom a re-planned agent must not run into, is judged against these
        futures. Their boxes are prepared in one batch with the ego's plan and the
        ``nominals`` after them (``_StepView.batch``, ``_batched_tests``' targets)."""
        ctx = self.context
        tracks = ctx.scenario.tracks
        step = agent_input.step
        now = agent_input.realised[:, step - 1]
        t_idx = np.minimum(step + np.arange(HORIZON_STEPS), tracks.num_steps - 1)
        future_valid = tracks.valid[:, t_idx] & (step + np.arange(HORIZON_STEPS) < tracks.num_steps)
        # Only the log followers' futures are ever tested: every result for the ego, an absent
        # agent or a re-planned one is dropped (``_newly_overlapping_the_ego``,
        # ``_log_followers``), and a future without a valid step overlaps nothing; so the
        # futures are made, boxed and prepared for the others only (``future_rows``).
        rows = np.flatnonzero(self._log_followers_of(present) & future_valid.any(axis=1))
        index = np.full(tracks.num_tracks, -1, dtype=np.int64)
        index[rows] = np.arange(rows.size)
        future_valid = future_valid[rows]
        plans = [(ctx.ego_index, agent_input.ego_plan), *nominals.items()]
        # The futures' boxes (``trajectory_boxes`` of ``LoggedFutures.after``, gathered from the
        # log's boxes, the current state where the log holds none ahead), then the plans': one
        # array, one prepare (a row's validity, radii and bounding box are its own: the same bits
        # as preparing the parts apart and concatenating them).
        boxes = np.empty((rows.size + len(plans), HORIZON_STEPS, 5))
        log_rows, held_back = self.logs.rows_after(step - 1, rows)
        # mode="clip" (the rows are in range: the same values) writes into ``out`` directly;
        # the default "raise" buffers the whole gather first.
        np.take(self._log_boxes, log_rows, axis=0, out=boxes[:rows.size], mode="clip")
        track, step_k = np.nonzero(held_back)
        if track.size:
            boxes[track, step_k] = self._state_boxes(np.nan_to_num(now[rows[track]]), rows[track])
        for k, (a, plan) in enumerate(plans, start=rows.size):
            boxes[k] = self._boxes(a, plan)
        valid = np.ones(boxes.shape[:2], dtype=bool)
        valid[:rows.size] = future_valid
        batch = BoxTrajectories.prepare(boxes, valid, leading_aabb=self._future_aabbs[step, rows])
        return _StepView(
            step=step,
            now=now,
            present=present,
            signals=signals,
            history=_nan_as_zero(agent_input.realised[:, step - HISTORY_STEPS : step]),
            history_valid=agent_input.realised_valid[:, step - HISTORY_STEPS : step],
            ego_plan=agent_input.ego_plan,
            future_rows=rows,
            future_index=index,
            future_valid=future_valid,
            future_boxes=BoxTrajectories(*(part[:rows.size] for part in batch)),
            batch=batch,
            road_z_m=None if self.levels is None else road_z_under_m(now),
        )

    def _newly_overlapping_the_ego(self, view: _StepView, ego_hit: np.ndarray | None = None) -> list[int]:
        """1. Who is re-planned: agents present whose future overlaps the ego's plan (same step,
        swept boxes) and who follow their log so far. The log never saw this ego's plan, so
        following it would drive them into the ego. ``ego_hit``: the ``(A,)`` test made already
        (``_batched_tests``)."""
        if ego_hit is None:
            ego = self.context.ego_index
            hit = self._overlap(trajectories_overlap_same_time, ego, view.ego_plan, view.future_boxes, view.future_rows,
                                view.road_z_m)
            ego_hit = view.per_agent(hit.overlap, hit.first_step).overlap
        hit = ego_hit & view.present
        return [int(a) for a in np.flatnonzero(hit) if a not in self.replanned]

    def _plan_replanned(self, view: _StepView, queue: list[int], nominals: dict[int, np.ndarray],
                        follower_hits: dict[int, SameTimeOverlap],
                        party_hits: dict[int, dict[int, tuple[np.ndarray, bool, int]]]) -> dict[int, np.ndarray]:
        """2. Plan every re-planned agent present now, in order: the ones from earlier steps, then
        those of ``queue`` and the log followers each new plan pulls in, breadth-first (at most
        ``MAX_REPLANNED_PER_STEP`` new ones). The order matters: each agent yields (or not) to the
        ego and to the agents planned before it. ``nominals``: the nominal plans of the agents
        re-planned before this step and present now, in their order; ``follower_hits``,
        ``party_hits``: their tests against the log followers and against the ego's plan and each
        other (``_batched_tests``). Returns agent row -> plan, in planning order."""
        order = list(nominals)
        queued = set(queue)
        planned: dict[int, np.ndarray] = {}
        # No agent joins them before all of them are planned, so the log followers their plans
        # pull in are found after that, in their order (those of the stops tested as they are
        # made, or in one batch): the queue they make is the one that pulling in after each plan
        # made.
        hits, stop_hits = {}, {}
        for i, a in enumerate(order):
            r = self.replanned[a]
            plan, hits[a] = self._plan_agent(a, r, view, planned, nominals[a], follower_hits.get(a), party_hits.get(a))
            r.plan = planned[a] = plan
            if plan is not nominals[a] and party_hits and order[i + 1:]:
                self._test_against_stop(a, plan, order[i + 1:], nominals, party_hits, view)
        stop_hits.update(self._log_follower_hits({a: planned[a] for a in order if hits[a] is None}, view))
        for a in order:
            hit = hits[a] if hits[a] is not None else (stop_hits[a].overlap if a in stop_hits else None)
            for b in self._pulled_in(a, planned[a], view, queued, hit):
                queue.append(b)
                queued.add(b)
        # Then the queue, breadth-first: each new agent's plan may pull in more.
        pulled = 0
        while queue and pulled < MAX_REPLANNED_PER_STEP:
            a = queue.pop(0)
            self.replanned[a] = self._start_replanning(a, view.now[a], view.step, view.history[a], view.history_valid[a])
            self.replanned_order.append(a)
            pulled += 1
            r = self.replanned[a]
            plan, followers_hit = self._plan_agent(a, r, view, planned)
            r.plan = planned[a] = plan
            for b in self._pulled_in(a, r.plan, view, queued, followers_hit):
                queue.append(b)
                queued.add(b)
        return planned

    def _plan_agent(self, a: int, r: _Replanned, view: _StepView, planned: dict[int, np.ndarray],
                    nominal: np.ndarray | None = None, follower_hits: SameTimeOverlap | None = None,
                    party_hits: dict[int, tuple[np.ndarray, bool, int]] | None = None,
                    ) -> tuple[np.ndarray, np.ndarray | None]:
        """One agent's plan: its nominal plan, or, when it must yield to someone, a stop before the
        first of the conflict points along the same path. With it, when the plan is the nominal
        one, the ``(A,)`` log followers whose futures it overlaps (``_pulled_in`` asks the same
        question of the plan; None when the plan is a stop). ``nominal``, ``follower_hits`` and
        ``party_hits``: made already (``_plan_replanned``, ``_log_follower_hits``,
        ``_batched_tests``)."""
        now = view.now[a]
        if nominal is None:
            nominal = self._nominal(a, r, now, view.signals)
        # Arc length from where the agent is now to each plan step (index h + 1); arrays filled
        # in place (np.vstack / np.diff / np.concatenate's bits, without their per-call cost).
        pts = np.empty((len(nominal) + 1, 2))
        pts[0] = now[[StateColumn.X, StateColumn.Y]]
        pts[1:] = nominal[:, :2]
        step_xy = pts[1:] - pts[:-1]
        s_plan = np.empty(len(pts))
        s_plan[0] = 0.0
        np.add.accumulate(np.hypot(step_xy[:, 0], step_xy[:, 1]), out=s_plan[1:])  # np.cumsum, without its wrapper
        follower_points, followers_hit = self._log_follower_stop_points(a, nominal, s_plan, view, follower_hits)
        stop_points = self._yield_stop_points(a, nominal, s_plan, view, planned, party_hits,
                                              follower_points) + follower_points
        if not stop_points:
            return nominal, followers_hit
        return self._stop_plan(pts, now, min(stop_points)), None

    def _stop_plan(self, pts: np.ndarray, now: np.ndarray, stop_point_m: float) -> np.ndarray:
        """The plan that stops at ``stop_point_m`` along the path ``pts`` (``(H + 1, 2)``: where
        the agent is ``now``, then its nominal plan's points), braking smoothly from its speed.
        A pure function of these inputs: a standing agent in a queue asks for the same stop step
        after step, so the last step's plan is taken (a copy) where they are the same bits."""
        key = input_bytes(pts, now[[StateColumn.VX, StateColumn.VY, StateColumn.HEADING]], np.float64(stop_point_m))
        known = self._stop_plans.get(key)
        if known is not None:
            return known.copy()
        speed = float(np.hypot(now[StateColumn.VX], now[StateColumn.VY]))
        s, v, _ = stop_profile(speed, stop_point_m, AGENT_PLANNER.acceleration_limits, brake_as_needed=True)
        plan = trajectory_along(Path.from_points(pts, 0.0), s, v, wrap_heading=False,
                                heading_on_point_rad=now[StateColumn.HEADING])
        self._stop_plans.put(key, plan.copy())
        return plan

    def _test_against_stop(self, b: int, stop_plan: np.ndarray, later: list[int], nominals: dict[int, np.ndarray],
                           party_hits: dict[int, dict[int, tuple[np.ndarray, bool, int]]], view: _StepView) -> None:
        """Agent ``b`` stops this step (its final plan is not its nominal one): the swept
        same-step tests of each of the ``later`` agents' nominal plans against ``stop_plan``, in
        one call, added to ``party_hits`` (``_batched_tests``, where
        ``_party_collisions`` takes them). Per pair the test it would run, to the bit. The stop
        plan's test against the log followers waits for the batch of all stop plans
        (``_log_follower_hits``): nothing planned before the queue needs it. A pair whose two
        plans (and heights) are bit for bit those of a pair tested the step before takes that
        answer (``StepAnswers``: in a standing queue most of them are)."""
        road_z_m = view.road_z_m
        stop_key = self._boxes_key(b, stop_plan)
        keys = [(self._boxes_key(a, nominals[a]), stop_key, *input_bytes(None if road_z_m is None else road_z_m[[a, b]]))
                for a in later]
        untested = []
        for a, key in zip(later, keys):
            known = self._stop_answers.get(key)  # the same two plans tested the step before (queues)
            if known is None:
                untested.append(a)
            else:
                party_hits[a][b] = (stop_plan, *known)
        if not untested:
            return
        movers = np.stack([self._boxes(a, nominals[a]) for a in untested])  # (m, H, 5)
        stop_boxes = self._boxes(b, stop_plan)[None]
        hit = trajectories_overlap_same_time(movers[:, None], stop_boxes, swept=True)  # (m, 1)
        if road_z_m is not None:
            hit = same_time_hits_at_one_level(self.levels, hit, movers, road_z_m[untested], stop_boxes, None,
                                              road_z_m[[b]])
        overlap, first = hit.overlap[:, 0].tolist(), hit.first_step[:, 0].tolist()
        answers = dict(zip(untested, zip(overlap, first)))
        for a, key in zip(later, keys):
            if a in answers:
                self._stop_answers.put(key, answers[a])
                party_hits[a][b] = (stop_plan, *answers[a])

    def _party_collisions(self, a: int, nominal: np.ndarray, parties: list[tuple[int, np.ndarray]], view: _StepView,
                          known: dict[int, tuple[np.ndarray, bool, int]] | None) -> SameTimeOverlap:
        """``(len(parties),)`` the swept same-step test of the agent's nominal plan against each
        party's plan: from ``known`` (``_batched_tests``) where it tested that very plan, the
        others in one call."""
        overlap = np.zeros(len(parties), dtype=bool)
        first = np.full(len(parties), -1, dtype=np.int64)
        unknown = []
        for j, (b, plan_b) in enumerate(parties):
            entry = None if known is None else known.get(b)
            if entry is not None and entry[0] is plan_b:
                overlap[j], first[j] = entry[1], entry[2]
            else:
                unknown.append(j)
        if unknown:
            party_boxes = np.stack([self._boxes(parties[j][0], parties[j][1]) for j in unknown])  # one check for all
            hit = self._overlap(trajectories_overlap_same_time, a, nominal, party_boxes, [parties[j][0] for j in unknown],
                                view.road_z_m, swept=True)
            overlap[unknown], first[unknown] = hit.overlap, hit.first_step
        return SameTimeOverlap(overlap, first)

    def _yield_stop_points(self, a: int, nominal: np.ndarray, s_plan: np.ndarray, view: _StepView,
                           planned: dict[int, np.ndarray],
                           party_hits: dict[int, tuple[np.ndarray, bool, int]] | None = None,
                           other_points: list[float] = ()) -> list[float]:
        """3. Conflicts: the parties whose plans collide with the agent's nominal plan (the ego,
        then the agents planned before it this step: their plans are final for this step) and to
        which it yields. Returns a stop point ``YIELD_MARGIN_M`` before each first contact that
        may be the nearest one. ``party_hits``: tests of this plan made already
        (``_batched_tests``); ``other_points``: the agent's other stop points (log followers).

        Only the nearest stop point is used (``_plan_agent`` stops there), so an agent party
        whose stop point lies no nearer than one found already is not asked (``_yields``: the
        rule and the relation predictor, most of this step's cost on a busy scene): the others
        are asked nearest first. Exact: asking an agent party changes nothing but the answer
        (only yields to the ego are remembered, and the ego is always asked, first), and the
        minimum of finite floats is the same whichever are left out above it. Where ``s_plan``
        is not finite (the minimum of NaNs depends on their order) every party is asked, in
        order."""
        parties = [(self.context.ego_index, view.ego_plan), *planned.items()]
        collide = self._party_collisions(a, nominal, parties, view, party_hits)
        if not collide.overlap[0]:
            self._ego_crossing_since.pop(a, None)  # the ego is off its path: a fresh surprise next time
        hits = [(float(s_plan[int(collide.first_step[j]) + 1]) - YIELD_MARGIN_M, int(j))
                for j in np.flatnonzero(collide.overlap)]
        # ``s_plan`` is a running sum of step lengths (>= 0) from 0: once NaN or infinite it stays
        # so, so it is all finite where its end is.
        if not math.isfinite(s_plan[-1]):
            return [point for point, j in hits if self._yields_to(a, nominal, parties[j], view)]
        ego_first = hits[:1] if hits and hits[0][1] == 0 else []
        nearest = min(other_points, default=np.inf)
        points = []
        for point, j in ego_first + sorted(hits[len(ego_first):]):  # the ego, then the agents nearest first
            if j and point >= nearest:
                break  # this one and the rest lie no nearer than a stop point found already
            if self._yields_to(a, nominal, parties[j], view):
                points.append(point)
                nearest = min(nearest, point)
        return points

    def _yields_to(self, a: int, nominal: np.ndarray, party: tuple[int, np.ndarray], view: _StepView) -> bool:
        """``_yields`` of agent ``a`` on its ``nominal`` plan to ``party`` (row, plan) this step."""
        b, plan_b = party
        return self._yields(a, nominal, b, plan_b, view.now, view.history, view.history_valid, view.road_z_m,
                            view.signals, view.step)

    def _log_followers(self, view: _StepView, also_not: Collection[int] = ()) -> np.ndarray:
        """``(A,)`` agents present that follow their logs (none re-planned, this one included)."""
        followers = self._log_followers_of(view.present)
        followers[list(also_not)] = False
        return followers

    def _log_followers_of(self, present: np.ndarray) -> np.ndarray:
        """``(A,)`` of the agents ``present``, those not re-planned."""
        followers = present.copy()
        followers[list(self.replanned)] = False
        return followers

    def _batched_tests(self, nominals: dict[int, np.ndarray], view: _StepView,
                       ) -> tuple[np.ndarray | None, dict[int, SameTimeOverlap],
                                  dict[int, dict[int, tuple[np.ndarray, bool, int]]]]:
        """The swept same-step tests of the ego's plan and the ``nominals`` (the nominal plans of
        the agents re-planned before this step) that no plan made this step changes, in one call:
        the plans against everyone's futures and against the plans themselves.
        Returns the ``(A,)`` ego result (``_newly_overlapping_the_ego``); agent -> ``(A,)``
        result against the log followers (``_log_follower_hits``' answer: cut to the followers
        after the test); agent -> party -> (the party's plan tested, overlap, first step), the
        parties the ego and the nominal plans before the agent's (the only parties it has
        among them; ``_test_against_stop`` adds the stops): ``_yield_stop_points`` takes a party's
        answer from here when the party's final plan is that plan, and tests the others (stops)
        itself. Per pair the test is the one those would run, to the bit (a pair's answer
        depends on its two trajectories only, and the broad phase drops only pairs that do not
        meet). On a map with two road levels the 2-D hits are tested again with heights in one
        call (``same_time_hits_at_one_level``: per pair ``overlap_at_one_level``'s answer, which
        the per-agent tests give)."""
        ego = self.context.ego_index
        plans = [(ego, view.ego_plan), *nominals.items()]
        num_rows = view.future_boxes.boxes.shape[0]
        plan_rows = BoxTrajectories(*(part[num_rows:] for part in view.batch))  # the plans' rows, prepared
        boxes = plan_rows.boxes  # (n + 1, H, 5)
        # The tested futures, then the plans (the rows of one prepared batch, ``_observe``).
        futures = view.batch if nominals else view.future_boxes
        # Among the plans, only a nominal plan against those before it (the ego's first) is ever
        # read: an agent's parties are the ego and the agents planned before it (``_plan_replanned``
        # plans them in this order). The rest (each plan against itself, the ego's plan against
        # the nominal plans, a plan against a later one: half the pairs) are left untested.
        unread = None
        if nominals:
            unread = np.zeros((boxes.shape[0], num_rows + boxes.shape[0]), dtype=bool)
            unread[:, num_rows:] = ~np.tri(boxes.shape[0], k=-1, dtype=bool)
        hits = trajectories_overlap_same_time(plan_rows.column(), futures, swept=True,
                                              skip_pairs=unread)  # (n + 1, rows [+ n + 1])
        if view.road_z_m is not None:  # the 2-D hits again, with each side's road followed
            planners = [a for a, _ in plans]
            tested = np.r_[view.future_rows, planners] if nominals else view.future_rows
            hits = same_time_hits_at_one_level(self.levels, hits, boxes, view.road_z_m[planners], futures.boxes,
                                               futures.valid, view.road_z_m[tested])
        overlap, first = hits.overlap[:, num_rows:].tolist(), hits.first_step[:, num_rows:].tolist()
        party_hits = {a: {b: (plan_b, overlap[i][j], first[i][j]) for j, (b, plan_b) in enumerate(plans[:i])}
                      for i, a in enumerate(nominals, start=1)}
        against_futures = view.per_agent(hits.overlap[:, :num_rows], hits.first_step[:, :num_rows])  # (n + 1, A)
        ego_hit = against_futures.overlap[0]
        followers = self._log_followers(view)
        if not followers.any():
            return ego_hit, {}, party_hits
        follower_hits = {a: SameTimeOverlap(against_futures.overlap[i] & followers,
                                            np.where(followers, against_futures.first_step[i], -1))
                         for i, a in enumerate(nominals, start=1)}
        return ego_hit, follower_hits, party_hits

    def _log_follower_hits(self, plans: dict[int, np.ndarray], view: _StepView) -> dict[int, SameTimeOverlap]:
        """The swept same-step test of several agents' plans against the futures of the agents
        following their logs now, in one call (on a map with two road levels, its 2-D hits again
        with heights: ``same_time_hits_at_one_level``): agent -> ``(A,)`` result.
        Who follows its log (and is not queued) only shrinks during a step, so the users
        (``_log_follower_stop_points``, ``_pulled_in``) restrict the result to the followers of
        their turn: per pair the test is the one they would run themselves, to the bit."""
        if len(plans) < 2:
            return {}
        followers = self._log_followers(view)
        if not followers.any():
            return {}
        boxes = np.stack([self._boxes(a, plan) for a, plan in plans.items()])  # (n, H, 5)
        futures = view.future_boxes.only(followers[view.future_rows])
        hits = trajectories_overlap_same_time(boxes[:, None], futures, swept=True)
        if view.road_z_m is not None:  # the 2-D hits again, with each side's road followed
            hits = same_time_hits_at_one_level(self.levels, hits, boxes, view.road_z_m[list(plans)], futures.boxes,
                                               futures.valid, view.road_z_m[view.future_rows])
        hits = view.per_agent(hits.overlap, hits.first_step)
        return {a: SameTimeOverlap(hits.overlap[i], hits.first_step[i]) for i, a in enumerate(plans)}

    def _log_follower_stop_points(self, a: int, nominal: np.ndarray, s_plan: np.ndarray, view: _StepView,
                                  follower_hits: SameTimeOverlap | None = None) -> tuple[list[float], np.ndarray]:
        """Log followers cannot react, so a re-planned agent about to run into one (from behind or
        from the side) yields to it: a stop point before each such contact. One that would hit
        this agent from behind is not braked for (braking makes it worse); ``_pulled_in``
        re-plans it instead. Also returns the ``(A,)`` followers the nominal plan overlaps.
        ``follower_hits``: the test of this plan made already, against a superset of the
        followers (``_log_follower_hits``): cut to the followers of this turn, where it hits any
        (it rarely does: 3 of 1551 plans on 344b8c549f39d0b2)."""
        if follower_hits is not None:
            overlap = follower_hits.overlap
            if overlap.any():
                overlap = overlap & self._log_followers(view)
            hits = SameTimeOverlap(overlap, follower_hits.first_step)
        else:
            followers = self._log_followers(view)
            if not followers.any():
                return [], followers
            rows = view.future_rows
            hits = self._overlap(trajectories_overlap_same_time, a, nominal, view.future_boxes.only(followers[rows]),
                                 rows, view.road_z_m, swept=True)
            hits = view.per_agent(hits.overlap, hits.first_step)
        points = []
        for b in np.flatnonzero(hits.overlap):
            k = int(hits.first_step[b])
            # A box row holds x, y (and heading) in the columns of a trajectory row.
            if not P4PPlanner._hit_from_behind(nominal[k], view.future_boxes.boxes[view.future_index[b], k]):
                points.append(float(s_plan[k + 1]) - YIELD_MARGIN_M)
        return points, hits.overlap

    def _pulled_in(self, a: int, plan: np.ndarray, view: _StepView, queued: set[int],
                   followers_hit: np.ndarray | None = None) -> list[int]:
        """Log followers (not queued yet) whose future overlaps agent ``a``'s new plan: their
        logs assumed ``a`` kept to its own, so they are re-planned too (breadth-first).
        ``followers_hit``: the log followers this same plan overlaps (the same swept test, row by
        row, on a superset of the rows: ``_plan_agent``, ``_log_follower_hits``), so the test is
        not run again: of the followers it hits (rarely any: 11 of 1537 plans on
        344b8c549f39d0b2), those still following their logs and not queued."""
        if followers_hit is not None:
            return [b for b in np.flatnonzero(followers_hit).tolist()
                    if view.present[b] and b not in self.replanned and b not in queued]
        followers = self._log_followers(view, also_not=queued)
        if not followers.any():
            return []
        rows = view.future_rows
        pull = self._overlap(trajectories_overlap_same_time, a, plan, view.future_boxes.only(followers[rows]), rows,
                             view.road_z_m)
        pull = view.per_agent(pull.overlap, pull.first_step).overlap
        return [int(b) for b in np.flatnonzero(pull)]

    def _targets(self, view: _StepView, planned: dict[int, np.ndarray]) -> AgentTargets:
        """4. Everyone's state at the step: the log's, except for the planned agents (the first
        row of their plans, at the size SUMO knows). A re-planned agent that left the world
        stays out: it never comes back on its log."""
        tracks = self.context.scenario.tracks
        step = view.step
        if step < tracks.num_steps:
            states, valid = tracks.states[:, step].copy(), tracks.valid[:, step].copy()
        else:
            states = np.full((tracks.num_tracks, tracks.states.shape[-1]), np.nan)
            valid = np.zeros(tracks.num_tracks, dtype=bool)
        for a, plan in planned.items():
            states[a] = state_from_plan_row(plan[0], self.lengths[a], self.widths[a])
            valid[a] = True
        for a in self.replanned:
            if not view.present[a]:
                valid[a] = False
        cut_off = np.zeros(tracks.num_tracks, dtype=bool)
        cut_off[list(self._ego_crossing_since)] = True
        return AgentTargets(states, valid, cut_off_by_ego=cut_off & valid)
