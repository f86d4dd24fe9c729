"""One closed-loop run as an object: a world, the P4P planner for the ego, a predictor, an agent
policy.

Time line (docs/planner.md, "Per step"): history steps 0..10 come from the log; the loop
runs steps 11..90, or until the first ego collision. At each step t the predictor and planner
see the states up to t-1 as read back from the world; the ego moves to the first state of its
plan, the agent policy moves every other agent, the signals take the WOMD states of step t, and
the world makes one step. The states read back after the step are step t of the run.

``ClosedLoop`` is built from the scenario, its network and the ``RunOptions``; the world, the
predictor and the agent policy can be injected (a test drives the loop with a world that needs
no SUMO). ``step()`` does observe, predict, plan, agents and world, in that order; ``finish()``
scores the run. Every call into the predictor, planner, agent policy and world is timed here
(nuPlan-style), not in the components.
"""

from __future__ import annotations

import dataclasses
import functools
import time
from collections import defaultdict
from typing import Protocol

import numpy as np

from p4p_sumo.scenario import (STATE_DIM, WOMD_CURRENT_TIME_INDEX, WOMD_NUM_STEPS, RecordWindow, Scenario, StateColumn,
                               agent_sizes)
from p4p_sumo.evaluation import metrics as metric_lib
from p4p_sumo.agents import AgentInput, AgentPolicy, AgentPolicyContext, AgentTargets, load_agent_policy
from p4p_sumo.ego import NoUsableEgoError, choose_ego
from p4p_sumo.kinematics import state_from_plan_row
from p4p_sumo.geometry import BoxColumn, boxes_from_states, boxes_overlap, centre_bounds
from p4p_sumo.sumo.network_inputs import ScenarioNetwork
from p4p_sumo.planner.p4p_planner import NoRouteError, P4PPlanner, PlanResult, first_step_sideways_m, route_tracking
from p4p_sumo.predictors import Prediction, PredictionInput, Predictor, PredictorContext, load_predictor
from p4p_sumo.predictors.base import PredictionError, prediction_deadline
from p4p_sumo.evaluation.realism import realism_figures
from p4p_sumo.evaluation.relevance import DEFAULT_RELEVANCE, RelevanceRule
from p4p_sumo.simulation import scene_cache
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.records import TIMING_KEYS, RunOutput, RunResult, StepLogEntry
from p4p_sumo.sumo.lane_graph import SumoLaneGraph
from p4p_sumo.sumo.road_levels import RoadLevels, logged_box_heights_m, road_z_under_m
from p4p_sumo.sumo.world import AgentSpec, SumoWorld
from p4p_sumo.trajectory import HISTORY_STEPS, HORIZON_STEPS, TrajColumn, trajectory_boxes

#: Plan points kept in the step log: 0.1 s ahead, then every 0.5 s to 8 s.
PLAN_LOG_STEPS = np.r_[0, 4:HORIZON_STEPS:5]
#: The ego's heading change its route does not explain is measured over this many steps (2 s).
ROUTE_TURN_WINDOW_STEPS = 20


class World(Protocol):
    """What the loop needs of a world (``SumoWorld`` is the real one): agents are declared once,
    placed (or handed to the world's own models, or taken out) before each step, and read back
    after it."""

    present: set[str]
    fallback_placements: int

    def register(self, spec: AgentSpec) -> None: ...
    def place(self, sumo_id: str, state: np.ndarray) -> None: ...
    def release(self, sumo_id: str) -> None: ...
    def remove(self, sumo_id: str) -> None: ...
    def set_signal_states(self, states: dict[str, str]) -> None: ...
    def step(self) -> None: ...
    def read_states(self, sumo_ids: list[str]) -> tuple[np.ndarray, np.ndarray]: ...
    def close(self) -> None: ...


#: The clock of the loop's step timers (``ms_per_step``): wall time by default; ``p4p-sumo bench
#: --clock cpu`` switches it to the process's CPU time (``time.process_time``), which a machine
#: shared with other work does not inflate.
STEP_CLOCKS = {"wall": time.perf_counter, "cpu": time.process_time}
_step_clock = STEP_CLOCKS["wall"]


def set_step_clock(name: str) -> str:
    """Time the steps of the runs that follow by ``STEP_CLOCKS[name]`` (this process); returns
    the name of the clock it replaces (to put it back)."""
    global _step_clock
    previous = next(k for k, clock in STEP_CLOCKS.items() if clock is _step_clock)
    _step_clock = STEP_CLOCKS[name]
    return previous


def _sample_centres(samples: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The ``(N, K*H)`` x and y of ``samples`` ``(N, K, H, TRAJ_DIM)``, each one contiguous slab:
    the planner's broad phase and the step record's ``_near_plan`` both reduce them (made once a
    step, not once each)."""
    n, k, h = samples.shape[:3]
    return (np.ascontiguousarray(samples[..., TrajColumn.X]).reshape(n, k * h),
            np.ascontiguousarray(samples[..., TrajColumn.Y]).reshape(n, k * h))


def _sample_bounds(centres: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """``(N, 4)`` ``geometry.centre_bounds`` of each agent's samples from ``_sample_centres``'
    slabs: the planner's broad phase and the step record's ``_near_plan`` both read them (made
    once a step, not once each)."""
    return centre_bounds(*centres)


def _near_plan(plan_boxes: np.ndarray, samples: np.ndarray, lengths_m: np.ndarray, widths_m: np.ndarray,
               centres: tuple[np.ndarray, np.ndarray] | None = None,
               bounds: np.ndarray | None = None) -> np.ndarray:
    """``(N,)`` agents whose samples' bounding box comes within reach of the plan's: only those
    can overlap it, so only those need keeping in the step record (memory, not results).

    ``samples`` ``(N, K, H, TRAJ_DIM)``, finite (``Prediction.validate``); reach = half-diagonals
    of the ego and agent boxes. ``centres``: ``_sample_centres(samples)``, ``bounds``:
    ``_sample_bounds`` of them, when the caller has them (of finite centres the bounds are their
    minima and maxima, to the bit).
    """
    if samples.shape[0] == 0:  # a predictor that predicted nobody this step
        return np.zeros(0, dtype=bool)
    reach = 0.5 * np.hypot(plan_boxes[0, BoxColumn.LENGTH], plan_boxes[0, BoxColumn.WIDTH])
    lo = plan_boxes[:, :2].min(axis=0) - reach
    hi = plan_boxes[:, :2].max(axis=0) + reach
    if bounds is None:
        bounds = _sample_bounds(_sample_centres(samples) if centres is None else centres)
    s_reach = (0.5 * np.hypot(lengths_m, widths_m))[:, None]
    s_lo, s_hi = bounds[:, :2] - s_reach, bounds[:, 2:] + s_reach
    return np.all((s_lo <= hi) & (s_hi >= lo), axis=1)


def register_agents(world: World, scenario: Scenario, network: ScenarioNetwork, graph: SumoLaneGraph,
                    lengths: np.ndarray, widths: np.ndarray, routes: dict[int, list[str]] | None = None,
                    at_step: int | None = None) -> list[str]:
    """Declare every track to SUMO (size, class, route): ``routes[track index]`` (the ego's
    planned one) or the converter's map-matched route; for a track it could not match, the edge
    under its state at ``at_step`` (None: its first valid state). Returns the SUMO ids."""
    tracks = scenario.tracks
    sumo_ids = [str(int(i)) for i in tracks.ids]
    for a in range(tracks.num_tracks):
        if routes and a in routes:
            edges = routes[a]
        else:
            step = at_step
            if step is None:
                first = np.flatnonzero(tracks.valid[a])
                step = int(first[0]) if first.size else None
            state = tracks.states[a, step] if step is not None and tracks.valid[a, step] else None
            edges = network.route_for(int(tracks.ids[a]), graph, state)
        world.register(AgentSpec(sumo_ids[a], int(tracks.object_types[a]), float(lengths[a]), float(widths[a]), tuple(edges)))
    return sumo_ids


def _step_record(step: int, nominal: np.ndarray, prediction: Prediction, has_relation: bool, ego_length_m: float,
                 ego_width_m: float, lengths_m: np.ndarray, widths_m: np.ndarray,
                 keep_all: bool, ego_plan_z_m: np.ndarray | None = None,
                 sample_boxes: np.ndarray | None = None,
                 sample_centres: tuple[np.ndarray, np.ndarray] | None = None,
                 sample_bounds: np.ndarray | None = None,
                 plan_boxes: np.ndarray | None = None) -> metric_lib.StepRecord:
    """The metric input of one step: the nominal plan P_t and the predicted samples as boxes,
    with the relations (thresholded at the predictor's ``yield_threshold``) and the declared
    conflicts.

    Only agents whose samples come near the plan are kept (the others cannot overlap it), except
    in the first record (``keep_all``): minADE/minFDE use every agent there. ``sample_boxes``:
    the samples as boxes at those sizes when the caller has them (else the kept ones are made);
    ``sample_centres``: ``_sample_centres`` of the samples, ``sample_bounds``: ``_sample_bounds``
    of them, when the caller has them; ``plan_boxes``: ``trajectory_boxes`` of ``nominal`` at the
    ego's size when the caller has them (the planner's ``PlanResult.nominal_boxes``).
    """
    if plan_boxes is None:
        plan_boxes = trajectory_boxes(nominal, ego_length_m, ego_width_m)
    keep = np.ones(prediction.agent_ids.size, dtype=bool)
    if not keep_all:
        keep = _near_plan(plan_boxes, prediction.samples, lengths_m, widths_m, sample_centres, sample_bounds)
        if prediction.declared_conflicts is not None:
            keep |= prediction.declared_conflicts.any(axis=1)
    if sample_boxes is None:
        sample_boxes = trajectory_boxes(prediction.samples[keep], lengths_m[keep, None], widths_m[keep, None])
    else:
        sample_boxes = sample_boxes[keep]
    relations = None
    if has_relation:
        p = prediction.yield_probability[keep]
        threshold = float(prediction.yield_threshold)
        relations = np.where(
            np.isnan(p), metric_lib.Relation.UNKNOWN,
            np.where(p >= threshold, metric_lib.Relation.AGENT_YIELDS, metric_lib.Relation.AGENT_PASSES),
        ).astype(np.int8)
    declared = None if prediction.declared_conflicts is None else prediction.declared_conflicts[keep]
    fallback = None if prediction.fallback is None else prediction.agent_ids[prediction.fallback]
    return metric_lib.StepRecord(
        step=step,
        ego_plan=plan_boxes,
        ego_plan_valid=np.ones(HORIZON_STEPS, dtype=bool),
        agent_ids=prediction.agent_ids[keep],
        predictions=sample_boxes,
        prediction_valid=np.ones(sample_boxes.shape[:3], dtype=bool),
        relations=relations,
        declared_hits=declared,
        predicted_ids=None if keep.all() else prediction.agent_ids.copy(),
        fallback_ids=fallback,
        ego_plan_z_m=ego_plan_z_m,
    )


def _apply_targets(world: World, sumo_ids: list[str], ego_i: int, ego_next: np.ndarray,
                   targets: AgentTargets, lengths: np.ndarray, widths: np.ndarray,
                   deferred: set[int], with_heights: bool = False) -> set[int]:
    """Move everyone for the coming SUMO step: the ego along its plan, the others to the
    policy's states (or hand them to SUMO, or take them out). An agent that would enter the world
    on the ego's box is kept out until it is clear (``_entries_on_the_ego``; ``with_heights``: the
    boxes' ``StateColumn.Z`` counts); returns the rows kept out this step (``deferred`` are those
    kept out the step before)."""
    sumo_driven = targets.sumo_driven if targets.sumo_driven is not None else np.zeros(len(sumo_ids), dtype=bool)
    states = targets.states.copy()
    states[:, StateColumn.LENGTH], states[:, StateColumn.WIDTH] = lengths, widths
    valid, driven = targets.valid.tolist(), np.asarray(sumo_driven).tolist()  # plain bools for the loop
    present = world.present  # the world's own set: ``remove`` below takes agents out of it
    entering = np.array([valid[a] and a != ego_i and sumo_ids[a] not in present
                         for a in range(len(sumo_ids))], dtype=bool)
    kept_out = set(_entries_on_the_ego(ego_next, states, entering, with_heights).tolist())
    place, release, remove = world.place, world.release, world.remove  # ~100 calls each step
    for a, sid in enumerate(sumo_ids):
        if a == ego_i:
            place(sid, ego_next)
        elif a in kept_out:
            continue
        elif valid[a] and driven[a] and sid in present:
            release(sid)
        elif valid[a]:
            place(sid, states[a])
        else:
            remove(sid)
    return kept_out


def _overlapping_the_ego(ego_state: np.ndarray, states: np.ndarray, rows: np.ndarray, with_heights: bool) -> np.ndarray:
    """The ``rows`` of ``states`` whose box overlaps the ego's; with heights, boxes vertically
    apart from the ego's (``StateColumn.Z``, ``geometry.vertically_apart``) do not."""
    z_ego, z_rows = (ego_state[StateColumn.Z], states[rows, StateColumn.Z]) if with_heights else (None, None)
    hit = boxes_overlap(boxes_from_states(ego_state)[None], boxes_from_states(states[rows]), z_a=z_ego, z_b=z_rows)
    return rows[hit]


def _entries_on_the_ego(ego_state: np.ndarray, states: np.ndarray, entering: np.ndarray,
                        with_heights: bool = False) -> np.ndarray:
    """Rows of ``entering`` agents whose state overlaps the ego's box. WOMD fragments tracks: a
    car's track ends and the same car comes back under a new id, often on a box the ego now
    holds; placed there, it is a collision the data made, not the ego. A box on another level
    (a car on the road under the ego's bridge) is not on the ego's box."""
    rows = np.flatnonzero(entering)
    if rows.size == 0:
        return rows
    return _overlapping_the_ego(ego_state, states, rows, with_heights)


def _ego_collisions(states: np.ndarray, valid: np.ndarray, ego_i: int, with_heights: bool = False) -> np.ndarray:
    """Rows whose exact oriented box overlaps the ego's, from the states read back from SUMO (on
    another level: no collision)."""
    if not valid[ego_i]:
        return np.zeros(0, dtype=np.int64)
    others = np.flatnonzero(valid)
    others = others[others != ego_i]
    return _overlapping_the_ego(states[ego_i], states, others, with_heights)


class ClosedLoop:
    """One closed-loop run of one scenario, a step at a time.

    Construction chooses the ego, starts its route, initialises the predictor and the agent
    policy, declares every track to the world and lets it take in the states of the current
    step (``scenario.current_time_index``). ``world``, ``predictor``, ``policy`` and
    ``lane_graph`` default to the real ones for ``options`` (SUMO through libsumo, the lane
    graph of ``network``); pass your own to test the loop or to reuse a loaded model.
    ``relevance``: which agents the run predicts and scores (``evaluation.relevance``).
    """

    def __init__(self, scenario: Scenario, network: ScenarioNetwork, options: RunOptions, *,
                 world: World | None = None, predictor: Predictor | None = None,
                 policy: AgentPolicy | None = None, lane_graph: SumoLaneGraph | None = None,
                 relevance: RelevanceRule = DEFAULT_RELEVANCE):
        if (scenario.num_steps, scenario.current_time_index) != (WOMD_NUM_STEPS, WOMD_CURRENT_TIME_INDEX):
            raise ValueError(f"scenario {scenario.scenario_id}: the closed loop runs WOMD's layout ({WOMD_NUM_STEPS} "
                             f"steps, current step {WOMD_CURRENT_TIME_INDEX}), not {scenario.num_steps} steps with "
                             f"current step {scenario.current_time_index}: run scenario.window(start_step)")
        self.scenario, self.network, self.options = scenario, network, options
        relevance.validate()
        self.relevance = relevance
        tracks = scenario.tracks
        self.t0 = scenario.current_time_index
        window = scenario.record_window
        # A window that runs past the end of its record ends the run at the record's last step:
        # beyond it nothing is logged, and nothing is invented.
        last = tracks.num_steps - 1 if window is None else window.last_logged_window_step
        if options.max_steps is not None:
            last = min(last, self.t0 + options.max_steps)
        self.last_possible_step = last

        self.predictor = predictor if predictor is not None else load_predictor(options.predictor, **options.predictor_options)
        self.policy = policy if policy is not None else load_agent_policy(options.agents, **options.agent_policy_options)
        self.ego = choose_ego(scenario, options.seed, options.ego_track_id)
        # The lane graph of the scene's net is kept for its next run in this process (scene_cache).
        self.graph = lane_graph if lane_graph is not None else scene_cache.lane_graph(network.net_file)
        self.lengths, self.widths = agent_sizes(tracks)
        # Heights only where roads cross on two levels (docs/scenario.md, "Heights in the loop");
        # elsewhere the loop is 2-D, as before heights.
        self.levels = RoadLevels.for_scenario(scenario)
        self.box_heights_m = logged_box_heights_m(tracks)
        self.ego_i = ego_i = self.ego.track_index

        # The run's trajectories: the log up to the current step, then what the world reports.
        t0 = self.t0
        self.realised = np.full((tracks.num_tracks, tracks.num_steps, STATE_DIM), np.nan)
        self.realised_valid = np.zeros((tracks.num_tracks, tracks.num_steps), dtype=bool)
        #: (A, T) bool: the agent policy judged the ego cut across the agent's right of way then
        self.cut_off_by_ego = np.zeros((tracks.num_tracks, tracks.num_steps), dtype=bool)
        self.realised[:, : t0 + 1] = tracks.states[:, : t0 + 1]
        self.realised_valid[:, : t0 + 1] = tracks.valid[:, : t0 + 1]
        for a in range(tracks.num_tracks):  # one box size per agent, as the world knows it
            ok = self.realised_valid[a, : t0 + 1]
            self.realised[a, : t0 + 1][ok, StateColumn.LENGTH] = self.lengths[a]
            self.realised[a, : t0 + 1][ok, StateColumn.WIDTH] = self.widths[a]

        self.planner = P4PPlanner(self.graph, options.planner, self.lengths[ego_i], self.widths[ego_i],
                                  self.ego.goal_xy, options.seed, road_levels=self.levels)
        try:
            ego_edges = self.planner.start(self.realised[ego_i, t0], self.realised[ego_i, : t0 + 1],
                                           self.realised_valid[ego_i, : t0 + 1])
        except NoRouteError as exc:
            raise NoUsableEgoError(f"scenario {scenario.scenario_id}: no usable ego: track {self.ego.track_id} "
                                   f"({self.ego.source}) is off the lane graph: {exc}") from None
        # The signal look-up the predictor and the policy keep is not a method of this loop: a
        # bound method would make loop -> predictor -> context -> loop a reference cycle, and a
        # finished run's step records (10-50 MB) would wait for Python's full garbage collection,
        # so a batch worker's memory grew run after run (issue 19: 500 MiB per worker).
        signal_states = functools.partial(network.signal_states, scenario)
        self.predictor.initialize(PredictorContext(scenario, self.graph, options.seed, signal_states,
                                                   road_levels=self.levels))
        self.policy.initialize(AgentPolicyContext(scenario, self.graph, ego_i, options.seed, network.matched_track_ids,
                                                  signal_states, road_levels=self.levels))

        self.sumo_ids = [str(int(i)) for i in tracks.ids]
        self._row_of = {int(i): a for a, i in enumerate(tracks.ids)}  # track id -> row, for every step
        self.world = world if world is not None else SumoWorld(network.net_file, seed=options.seed,
                                                               fcd_file=options.fcd_file)
        self.timings: dict[str, list[float]] = defaultdict(list)
        self.step_log: list[StepLogEntry] = []
        self.step_records: list[metric_lib.StepRecord] = []
        self.collision_step: int | None = None
        self.collided_with: list[int] = []
        self._kept_out: set[int] = set()
        self.deferred_placements = 0  # entries kept out because they were on the ego's box
        self.last_step = t0
        self._closed = False
        try:
            register_agents(self.world, scenario, network, self.graph, self.lengths, self.widths,
                            {ego_i: ego_edges}, at_step=t0)
            # Place everyone valid at the current step (except boxes on the ego's), then let the
            # world take them in.
            valid_now = self.realised_valid[:, t0].copy()
            valid_now[ego_i] = False
            self._kept_out = set(_entries_on_the_ego(self.realised[ego_i, t0], np.nan_to_num(self.realised[:, t0]),
                                                     valid_now, self.levels is not None).tolist())
            self.deferred_placements = len(self._kept_out)
            for a in np.flatnonzero(self.realised_valid[:, t0]):
                if a not in self._kept_out:
                    self.world.place(self.sumo_ids[a], self.realised[a, t0])
            self.world.set_signal_states(self._signal_states(t0))
            self.world.step()
        except BaseException:
            self.close()
            raise

    def _signal_states(self, step: int) -> dict[str, str]:
        return self.network.signal_states(self.scenario, step)

    @property
    def done(self) -> bool:
        """The ego collided, or the last step (end of the log or ``max_steps``) is made."""
        return self.collision_step is not None or self.last_step >= self.last_possible_step

    # -- one step ---------------------------------------------------------------------------
    def step(self) -> StepLogEntry:
        """Make step ``last_step + 1``: observe, predict, plan, agents, world."""
        assert not self.done and not self._closed, "the run is over"
        t = self.last_step + 1
        tic = _step_clock()
        t_plan0 = _step_clock()
        ego_state = self.realised[self.ego_i, t - 1]
        nominal = self.planner.nominal_plan(ego_state, self._signal_states(t - 1))
        t_pred0 = _step_clock()
        prediction = self._predict(t - 1, self._observe(t - 1, nominal.trajectory))
        t_pred1 = _step_clock()
        rows = np.array([self._row_of[int(i)] for i in prediction.agent_ids], dtype=np.int64)
        road_z = self._road_z_m(t - 1)  # None on a flat map
        # The planner and the step record each make boxes of the samples they need (those near
        # the plan): most of a busy scene's samples are far from it. Which those are, both find
        # from the bounds of each agent's sample centres, made once (and the planner's boxes'
        # bounds from the centres).
        centres = _sample_centres(prediction.samples) if prediction.agent_ids.size else None
        bounds = None if centres is None else _sample_bounds(centres)
        plan = self.planner.compute_planner_trajectory(
            ego_state, nominal, prediction, self.lengths[rows], self.widths[rows],
            ego_road_z_m=None if road_z is None else road_z[self.ego_i],
            agent_road_z_m=None if road_z is None else road_z[rows], sample_centres=centres, sample_bounds=bounds)
        t_plan1 = _step_clock()
        targets = self.policy.compute_agent_states(AgentInput(t, self.realised, self.realised_valid, plan.plan))
        t_agents1 = _step_clock()
        if targets.cut_off_by_ego is not None:
            self.cut_off_by_ego[:, t] = targets.cut_off_by_ego
        ego_next = self._advance_world(t, plan, targets)
        t_sumo1 = _step_clock()

        record = _step_record(t - 1, nominal.trajectory, prediction, self.predictor.has_relation,
                              self.lengths[self.ego_i], self.widths[self.ego_i], self.lengths[rows], self.widths[rows],
                              keep_all=not self.step_records, ego_plan_z_m=self._plan_box_z_m(nominal.trajectory, road_z),
                              sample_centres=centres, sample_bounds=bounds, plan_boxes=plan.nominal_boxes)
        if road_z is not None:
            record = dataclasses.replace(record, prediction_z_m=self._sample_box_z(record, road_z))
        self.step_records.append(record)
        entry = self._log_entry(t, ego_next, plan, prediction)
        self.step_log.append(entry)
        self.timings["predict"].append(t_pred1 - t_pred0)
        self.timings["plan"].append((t_pred0 - t_plan0) + (t_plan1 - t_pred1))
        self.timings["agents"].append(t_agents1 - t_plan1)
        self.timings["sumo"].append(t_sumo1 - t_agents1)
        self.timings["total"].append(_step_clock() - tic)
        self.last_step = t

        hit = _ego_collisions(self.realised[:, t], self.realised_valid[:, t], self.ego_i, self.levels is not None)
        if hit.size:
            self.collision_step = t
            self.collided_with = [int(self.scenario.tracks.ids[i]) for i in hit]
            entry.collision_with = self.collided_with
        return entry

    def _predict(self, step: int, observation: PredictionInput) -> Prediction:
        """The predictor's answer, checked at the boundary: within ``predictor_timeout_s`` and
        following ``Prediction``'s contract (``PredictionError`` naming predictor, step, field)."""
        who = f"predictor {self.options.predictor} at step {step}"
        with prediction_deadline(self.options.predictor_timeout_s, who):
            prediction = self.predictor.compute_predicted_trajectories(observation)
        if not isinstance(prediction, Prediction):
            raise PredictionError("return value", f"must be a Prediction, got {type(prediction).__name__}", who)
        try:
            prediction.validate(observation)
        except PredictionError as exc:
            raise PredictionError(exc.field, exc.problem, who) from None
        return prediction

    def _observe(self, step: int, nominal: np.ndarray) -> PredictionInput:
        """What the predictor sees at ``step``: the last 1.1 s of every agent as read back from
        the world, and the ego's nominal plan."""
        tracks = self.scenario.tracks
        window = slice(step + 1 - HISTORY_STEPS, step + 1)
        return PredictionInput(
            step=step,
            agent_ids=tracks.ids,
            object_types=tracks.object_types,
            history=np.nan_to_num(self.realised[:, window]),
            history_valid=self.realised_valid[:, window],
            ego_index=self.ego_i,
            ego_nominal_plan=nominal,
            relevance=self.relevance,
        )

    def _advance_world(self, t: int, plan: PlanResult, targets: AgentTargets) -> np.ndarray:
        """Move everyone, step the world, read step ``t`` back; returns the ego's commanded state."""
        ego_next = state_from_plan_row(plan.plan[0], self.lengths[self.ego_i], self.widths[self.ego_i])
        if self.levels is not None:  # the ego keeps its level until the world reports the step
            ego_next[StateColumn.Z] = self.realised[self.ego_i, t - 1, StateColumn.Z]
        kept_out = _apply_targets(self.world, self.sumo_ids, self.ego_i, ego_next, targets, self.lengths,
                                  self.widths, self._kept_out, self.levels is not None)
        self.deferred_placements += len(kept_out - self._kept_out)
        self._kept_out = kept_out
        self.world.set_signal_states(self._signal_states(t))
        self.world.step()
        states, present = self.world.read_states(self.sumo_ids)
        if self.levels is not None:
            states[:, StateColumn.Z] = self._followed_box_z(t, states, present, targets)
            states[:, StateColumn.HEIGHT] = np.where(present, self.box_heights_m, np.nan)
        self.realised[:, t] = states
        self.realised_valid[:, t] = present
        return ego_next

    def _road_z_m(self, step: int) -> np.ndarray | None:
        """``(A,)`` height of the road under each box at ``step`` (None on a flat map)."""
        if self.levels is None:
            return None
        return road_z_under_m(self.realised[:, step])

    def _plan_box_z_m(self, plan: np.ndarray, road_z: np.ndarray | None) -> np.ndarray | None:
        """``(H,)`` the ego's box heights along a plan, its road followed from where it is (None
        on a flat map)."""
        if road_z is None:
            return None
        return (self.levels.follow_paths(plan[:, :2], plan[:, TrajColumn.HEADING], road_z[self.ego_i])
                + 0.5 * self.box_heights_m[self.ego_i])

    def _sample_box_z(self, record: metric_lib.StepRecord, road_z: np.ndarray) -> np.ndarray:
        """``(N, K, H)`` box heights along the step record's kept samples: followed (each from the
        road under its agent now) only for samples that meet the plan in plan view (following
        roads is not meant for every sample), and only as far as the last of their steps that
        meets it; NaN for the others (they meet nothing) and after that step.

        The one reader of these heights is the metrics' any-time test of the same plan and
        samples (``metrics.sample_conflicts``): a pair of steps counts when the boxes meet in
        plan *and* at one level, so a height is read only at a step whose box meets the plan in
        plan view. The steps after a sample's last such step are never read (nor are they
        needed to follow the steps before: a height depends on the steps before it alone)."""
        z = np.full(record.predictions.shape[:3], np.nan)
        # The 2-D test's steps read (``RoadLevels.plan_touch_steps``: the pairs the p4p predictor
        # tested this step, the same plan and samples, are looked up).
        steps_read = self.levels.plan_touch_steps(record.ego_plan, record.predictions)
        if steps_read.any():
            agent, sample = np.nonzero(steps_read)
            rows = np.array([self._row_of[int(i)] for i in record.agent_ids[agent]], dtype=np.int64)
            boxes = record.predictions[agent, sample]
            road = self.levels.follow_paths(boxes[..., [BoxColumn.X, BoxColumn.Y]], boxes[..., BoxColumn.HEADING],
                                            road_z[rows], steps_needed=steps_read[agent, sample])
            z[agent, sample] = road + 0.5 * self.box_heights_m[rows, None]
        return z

    def _followed_box_z(self, t: int, states: np.ndarray, present: np.ndarray, targets: AgentTargets) -> np.ndarray:
        """``(A,)`` box-centre heights at step ``t`` (``RoadLevels.follow``): each present agent's
        road followed from its box at ``t - 1``, or, for one that just entered, from the state it
        was placed at (the policy's: the log's for a new track). NaN where unknown."""
        before = np.where(self.realised_valid[:, t - 1], road_z_under_m(self.realised[:, t - 1]),
                          np.where(targets.valid, road_z_under_m(targets.states), np.nan))
        road = self.levels.follow(states[:, : StateColumn.Y + 1], states[:, StateColumn.HEADING], before)
        return np.where(present, road + 0.5 * self.box_heights_m, np.nan)

    def _log_entry(self, t: int, ego_next: np.ndarray, plan: PlanResult, prediction: Prediction) -> StepLogEntry:
        return StepLogEntry(
            step=t,
            ego=ego_next[[StateColumn.X, StateColumn.Y, StateColumn.HEADING]].round(3).tolist()
            + [round(float(plan.plan[0, TrajColumn.SPEED]), 3)],
            plan_revised=plan.revised,
            emergency=plan.emergency,
            yielded_to=plan.yielded_to,
            plan_xy=plan.plan[PLAN_LOG_STEPS, :2].round(2).tolist(),
            nominal_xy=plan.nominal[PLAN_LOG_STEPS, :2].round(2).tolist(),
            predicted_agents=int(prediction.agent_ids.size),
        )

    # -- the end ----------------------------------------------------------------------------
    def close(self) -> None:
        """Stop the world (idempotent); the run's states stay for ``finish``."""
        if not self._closed:
            self._closed = True
            self.world.close()

    def _collision_kinds(self, info) -> list[str]:
        """The metric's kind of each collision of ``collided_with`` (same boxes, same step)."""
        kind_of = dict(zip(info["agent_ids"].tolist(), info["kinds"]))
        return [kind_of.get(i, metric_lib.AT_FAULT) for i in self.collided_with]

    def _logged_contact(self, agents: np.ndarray) -> np.ndarray:
        """``(A, T)``: the agent's logged box overlaps the ego's logged box at that step (same
        road level on maps with two): contacts the recording itself holds (generated lanes that
        overlap where a ramp splits off, annotation overlaps, a log whose ego drives through a
        car). Real logs hold no true ego collisions, so a collision the log has too is the
        data's, not the planner's."""
        tracks, ego_i = self.scenario.tracks, self.ego_i
        ego_boxes = np.nan_to_num(boxes_from_states(tracks.states[ego_i]))
        agent_boxes = np.nan_to_num(boxes_from_states(tracks.states[agents]))
        heights = self.levels is not None
        z_ego = tracks.states[ego_i, :, StateColumn.Z][None] if heights else None
        z_agents = tracks.states[agents][:, :, StateColumn.Z] if heights else None
        both = tracks.valid[ego_i][None] & tracks.valid[agents]
        return boxes_overlap(ego_boxes[None], agent_boxes, z_a=z_ego, z_b=z_agents) & both

    def finish(self) -> RunOutput:
        """Close the world and score the run (docs/metrics.md): the metrics, the realism of the
        other agents, and each step's realised conflict events in the step log."""
        self.close()
        tracks, ego_i, t0 = self.scenario.tracks, self.ego_i, self.t0
        # A scenario built in 91-step form (not cut from a longer record) is its own window.
        window = self.scenario.record_window or RecordWindow(t0, tracks.num_steps, t0, "current_time_index")
        realised, realised_valid = self.realised, self.realised_valid
        agents = np.array([a for a in range(tracks.num_tracks) if a != ego_i])
        run_record = metric_lib.RunRecord(
            ego_id=self.ego.track_id,
            ego_boxes=np.nan_to_num(boxes_from_states(realised[ego_i])),
            ego_valid=realised_valid[ego_i],
            agent_ids=tracks.ids[agents],
            agent_boxes=np.nan_to_num(boxes_from_states(realised[agents])),
            agent_valid=realised_valid[agents],
            ego_z_m=realised[ego_i, :, StateColumn.Z] if self.levels is not None else None,
            agent_z_m=realised[agents][:, :, StateColumn.Z] if self.levels is not None else None,
            last_step=self.last_step,
            current_step=t0,
            # only a collision needs it: the matrix costs an A x T box test
            logged_contact=self._logged_contact(agents) if self.collision_step is not None else None,
            cut_off_by_ego=self.cut_off_by_ego[agents],
        )
        scenario_log = metric_lib.ScenarioLog(run_record, tuple(self.step_records), self.scenario.scenario_id,
                                              self.relevance)
        values = metric_lib.evaluate(scenario_log)
        events = values["conflict_events"].info
        by_record_step: dict[int, list[int]] = defaultdict(list)
        for step, agent_id in zip(events["steps"].tolist(), events["agent_ids"].tolist()):
            by_record_step[int(step)].append(int(agent_id))
        for entry in self.step_log:  # entry step t holds the record made from step t-1
            entry.conflicts_with = sorted(by_record_step.get(entry.step - 1, []))

        def number(name):
            r = values[name]
            return None if not bool(r.valid) else round(float(r.value), 6)

        realism = realism_figures(
            realised, realised_valid, tracks.states, tracks.valid, tracks.object_types, ego_i,
            t0 + 1, self.last_step, scene_cache.lane_area(self.graph), with_heights=self.levels is not None,
        ) if self.last_step > t0 else {}
        ego_rows = np.flatnonzero(realised_valid[ego_i, t0 : self.last_step + 1]) + t0
        max_offset_m, max_turn_rad = route_tracking(self.planner.route_path, realised[ego_i, ego_rows],
                                                    ROUTE_TURN_WINDOW_STEPS)
        result = RunResult(
            scenario_id=self.scenario.scenario_id,
            ego_id=self.ego.track_id,
            ego_source=self.ego.source,
            predictor=self.options.predictor,
            predictor_is_oracle=bool(self.predictor.is_oracle),
            agents=self.options.agents,
            diverse=self.options.diverse,
            planner_preset=self.options.planner_preset,
            planner=self.options.planner.to_json(),
            seed=self.options.seed,
            start_step=window.start_step,
            window=window.to_json(),
            steps=self.last_step - t0,
            collision_step=self.collision_step,
            collided_with=self.collided_with,
            progress_m=number("progress_m"),
            stuck=bool(values["stuck"].value == 1.0) if values["stuck"].valid else None,
            conflict_events=int(values["conflict_events"].value),
            recall_top1=number("recall_top1"),
            recall_top6=number("recall_top6"),
            relation_accuracy=number("relation_accuracy"),
            relation_events=int(values["relation_accuracy"].count or 0),
            standing_false_alarm_rate=number("standing_false_alarm_rate"),
            standing_alarms=int(values["standing_false_alarm_rate"].count or 0),
            min_ade_m=number("min_ade_m"),
            min_fde_m=number("min_fde_m"),
            relevance=self.relevance.to_json(),
            fallback_events=int(values["conflict_events"].info["fallback"]),
            fallback_agents=int(values["min_ade_m"].info["fallback"]),
            route_passes_goal=self.planner.passes_goal,
            ego_max_route_offset_m=round(max_offset_m, 3),
            ego_max_unexplained_turn_deg=round(float(np.degrees(max_turn_rad)), 2),
            ego_start_lane_offset_m=round(float(self.planner.start_match.distance_m), 3),
            ego_start_lane_heading_error_deg=round(float(np.degrees(self.planner.start_match.heading_error_rad)), 2),
            ego_first_step_sideways_m=first_step_sideways_m(realised[ego_i], realised_valid[ego_i], t0),
            collision_kinds=self._collision_kinds(values["collision"].info),
            deferred_placements=self.deferred_placements,
            fallback_placements=self.world.fallback_placements,
            realism=realism,
            ms_per_step={k: round(1e3 * float(np.mean(self.timings[k])), 3) if self.timings[k] else 0.0
                         for k in TIMING_KEYS},
        )
        return RunOutput(result, scenario_log, self.step_log, realised, realised_valid,
                         tracks.ids.copy(), tracks.object_types.copy(), self.scenario)


def run_closed_loop(scenario: Scenario, network: ScenarioNetwork, options: RunOptions, **components) -> RunOutput:
    """Run one scenario in closed loop to its end and score it. ``components`` (``world``,
    ``predictor``, ``policy``, ``lane_graph``) go to ``ClosedLoop``."""
    loop = ClosedLoop(scenario, network, options, **components)
    try:
        while not loop.done:
            loop.step()
    finally:
        loop.close()
    return loop.finish()
