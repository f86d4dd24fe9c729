"""One closed-loop run: libsumo world, P4P planner for the ego, a predictor, an agent policy.

Time line (spec): history steps 0..10 come from the log; the loop runs steps 11..90, or until
the first ego collision. At each step t the predictor and planner see the states up to t-1 as
read back from SUMO; the ego moves to the first state of its plan, the agent policy moves every
other agent, the signals take the WOMD states of step t, and SUMO makes one step. The states
read back after the step are step t of the run.

Every call into the predictor, planner, agent policy and SUMO is timed here (nuPlan-style), not
in the components.
"""

from __future__ import annotations

import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from p4p_sumo.scenario import STATE_DIM, Scenario, StateColumn, agent_sizes
from p4p_sumo.evaluation import metrics as metric_lib
from p4p_sumo.agents import AgentInput, AgentPolicyContext, load_agent_policy
from p4p_sumo.ego import choose_ego
from p4p_sumo.kinematics import state_from_plan_row
from p4p_sumo.geometry import BoxColumn, boxes_from_states, boxes_overlap
from p4p_sumo.sumo.network_inputs import ScenarioNetwork
from p4p_sumo.planner.config import PlannerConfig
from p4p_sumo.planner.p4p_planner import P4PPlanner
from p4p_sumo.predictors import PredictionInput, PredictorContext, load_predictor
from p4p_sumo.evaluation.realism import lane_area, realism_figures
from p4p_sumo.sumo.lane_graph import SumoLaneGraph
from p4p_sumo.sumo.world import AgentSpec, SumoWorld
from p4p_sumo.trajectory import HISTORY_STEPS, HORIZON_STEPS, TrajColumn, trajectory_boxes

TIMING_KEYS = ("sumo", "predict", "plan", "agents", "total")
#: Plan points kept in the step log: 0.1 s ahead, then every 0.5 s to 8 s.
PLAN_LOG_STEPS = np.r_[0, 4:HORIZON_STEPS:5]


@dataclass(frozen=True)
class RunOptions:
    predictor: str = "cv"
    agents: str = "log"
    ego_track_id: int | None = None
    planner: PlannerConfig = field(default_factory=lambda: PlannerConfig.from_preset("paper"))
    planner_preset: str = "paper"
    seed: int = 0
    diverse: bool = False  # reactive agents: random feasible routes and Bezier joins (seeded)
    #: Keyword options of the predictor (p4p: relation_weights, relation_threshold).
    predictor_options: dict = field(default_factory=dict)
    fcd_file: Path | None = None
    #: Stop after this many closed-loop steps (tests, benchmarks); None = to the end of the log.
    max_steps: int | None = None


@dataclass
class RunOutput:
    """What a run produces: the JSON summary, the metric input, and the per-step log."""

    result: dict
    scenario_log: metric_lib.ScenarioLog
    step_log: list[dict]
    realised_states: np.ndarray  # (A, T, STATE_DIM), the run's trajectories (log up to step 10)
    realised_valid: np.ndarray  # (A, T)
    track_ids: np.ndarray  # (A,) WOMD track ids, the rows of realised_states
    object_types: np.ndarray  # (A,)


def _near_plan(plan_boxes: np.ndarray, samples: np.ndarray, lengths_m: np.ndarray, widths_m: np.ndarray) -> np.ndarray:
    """``(N,)`` agents whose samples' bounding box comes within reach of the plan's: only those
    can overlap it, so only those need keeping in the step record (memory, not results).

    ``samples`` ``(N, K, H, TRAJ_DIM)``; reach = half-diagonals of the ego and agent boxes.
    """
    reach = 0.5 * np.hypot(plan_boxes[0, BoxColumn.LENGTH], plan_boxes[0, BoxColumn.WIDTH])
    lo = plan_boxes[:, :2].min(axis=0) - reach
    hi = plan_boxes[:, :2].max(axis=0) + reach
    xy = samples[..., : TrajColumn.Y + 1].reshape(samples.shape[0], -1, 2)
    s_reach = (0.5 * np.hypot(lengths_m, widths_m))[:, None]
    s_lo = xy.min(axis=1) - s_reach
    s_hi = xy.max(axis=1) + s_reach
    return np.all((s_lo <= hi) & (s_hi >= lo), axis=1)


def register_agents(world: SumoWorld, scenario: Scenario, network: ScenarioNetwork, graph: SumoLaneGraph,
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


def _step_record(step: int, nominal: np.ndarray, prediction, predictor, ego_length_m: float,
                 ego_width_m: float, lengths_m: np.ndarray, widths_m: np.ndarray,
                 keep_all: bool) -> metric_lib.StepRecord:
    """The metric input of one step: the nominal plan P_t and the predicted samples as boxes,
    with the relations (thresholded as the predictor does) and the declared conflicts.

    Only agents whose samples come near the plan are kept (the others cannot overlap it), except
    in the first record (``keep_all``): minADE/minFDE use every agent there.
    """
    plan_boxes = trajectory_boxes(nominal, ego_length_m, ego_width_m)
    keep = np.ones(prediction.agent_ids.size, dtype=bool)
    if not keep_all:
        keep = _near_plan(plan_boxes, prediction.samples, lengths_m, widths_m)
        if prediction.declared_conflicts is not None:
            keep |= prediction.declared_conflicts.any(axis=1)
    sample_boxes = trajectory_boxes(prediction.samples[keep], lengths_m[keep, None], widths_m[keep, None])
    relations = None
    if predictor.has_relation:
        p = prediction.yield_probability[keep]
        threshold = float(getattr(predictor, "relation_threshold", 0.5))
        relations = np.where(
            np.isnan(p), metric_lib.Relation.UNKNOWN,
            np.where(p >= threshold, metric_lib.Relation.AGENT_YIELDS, metric_lib.Relation.AGENT_PASSES),
        ).astype(np.int8)
    declared = None if prediction.declared_conflicts is None else prediction.declared_conflicts[keep]
    return metric_lib.StepRecord(
        step=step,
        ego_plan=plan_boxes,
        ego_plan_valid=np.ones(HORIZON_STEPS, dtype=bool),
        agent_ids=prediction.agent_ids[keep],
        predictions=sample_boxes,
        prediction_valid=np.ones(sample_boxes.shape[:3], dtype=bool),
        relations=relations,
        declared_hits=declared,
    )


def _apply_targets(world: SumoWorld, sumo_ids: list[str], ego_i: int, ego_next: np.ndarray,
                   targets, lengths: np.ndarray, widths: np.ndarray) -> None:
    """Move everyone for the coming SUMO step: the ego along its plan, the others to the
    policy's states (or hand them to SUMO, or take them out)."""
    sumo_driven = targets.sumo_driven if targets.sumo_driven is not None else np.zeros(len(sumo_ids), dtype=bool)
    for a, sid in enumerate(sumo_ids):
        if a == ego_i:
            world.place(sid, ego_next)
        elif targets.valid[a] and sumo_driven[a] and sid in world.present:
            world.release(sid)
        elif targets.valid[a]:
            state = targets.states[a].copy()
            state[StateColumn.LENGTH], state[StateColumn.WIDTH] = lengths[a], widths[a]
            world.place(sid, state)
        else:
            world.remove(sid)


def _ego_collisions(states: np.ndarray, valid: np.ndarray, ego_i: int) -> np.ndarray:
    """Rows whose exact oriented box overlaps the ego's, from the states read back from SUMO."""
    if not valid[ego_i]:
        return np.zeros(0, dtype=np.int64)
    others = np.flatnonzero(valid)
    others = others[others != ego_i]
    hit = boxes_overlap(boxes_from_states(states[ego_i])[None], boxes_from_states(states[others]))
    return others[hit]


def run_closed_loop(scenario: Scenario, network: ScenarioNetwork, options: RunOptions) -> RunOutput:
    """Run one scenario in closed loop and score it (spec "Metrics")."""
    tracks = scenario.tracks
    num_tracks, num_steps = tracks.num_tracks, tracks.num_steps
    t0 = scenario.current_time_index
    last_possible = num_steps - 1
    if options.max_steps is not None:
        last_possible = min(last_possible, t0 + options.max_steps)

    predictor = load_predictor(options.predictor, **options.predictor_options)
    policy = load_agent_policy(options.agents, **({"diverse": True} if options.diverse else {}))
    ego = choose_ego(scenario, options.seed, options.ego_track_id)
    graph = SumoLaneGraph.from_net_file(network.net_file)
    lengths, widths = agent_sizes(tracks)
    ego_i = ego.track_index

    # The run's trajectories: the log up to the current step, then what SUMO reports.
    realised = np.full((num_tracks, num_steps, STATE_DIM), np.nan)
    realised_valid = np.zeros((num_tracks, num_steps), dtype=bool)
    realised[:, : t0 + 1] = tracks.states[:, : t0 + 1]
    realised_valid[:, : t0 + 1] = tracks.valid[:, : t0 + 1]
    for a in range(num_tracks):  # one box size per agent, as SUMO knows it
        ok = realised_valid[a, : t0 + 1]
        realised[a, : t0 + 1][ok, StateColumn.LENGTH] = lengths[a]
        realised[a, : t0 + 1][ok, StateColumn.WIDTH] = widths[a]

    planner = P4PPlanner(graph, options.planner, lengths[ego_i], widths[ego_i], ego.goal_xy, options.seed)
    ego_edges = planner.start(realised[ego_i, t0])
    predictor.initialize(PredictorContext(scenario, graph, options.seed))
    policy.initialize(AgentPolicyContext(scenario, graph, ego_i, options.seed, network.matched_track_ids,
                                         lambda step: network.signal_states(scenario, step)))

    sumo_ids = [str(int(i)) for i in tracks.ids]
    row_of = {int(i): a for a, i in enumerate(tracks.ids)}  # track id -> row, for every step
    world = SumoWorld(network.net_file, seed=options.seed, fcd_file=options.fcd_file)
    timings: dict[str, list[float]] = defaultdict(list)
    step_log: list[dict] = []
    step_records: list[metric_lib.StepRecord] = []
    collision_step, collided_with = -1, []
    last_step = t0
    try:
        register_agents(world, scenario, network, graph, lengths, widths, {ego_i: ego_edges}, at_step=t0)
        # Place everyone valid at the current step, then let SUMO take them in.
        for a in np.flatnonzero(realised_valid[:, t0]):
            world.place(sumo_ids[a], realised[a, t0])
        world.set_signal_states(network.signal_states(scenario, t0))
        world.step()

        for t in range(t0 + 1, last_possible + 1):
            tic = time.perf_counter()
            window = slice(t - HISTORY_STEPS, t)
            ego_state = realised[ego_i, t - 1]
            t_plan0 = time.perf_counter()
            nominal = planner.nominal_plan(ego_state, network.signal_states(scenario, t - 1))
            t_pred0 = time.perf_counter()
            observation = PredictionInput(
                step=t - 1,
                agent_ids=tracks.ids,
                object_types=tracks.object_types,
                history=np.nan_to_num(realised[:, window]),
                history_valid=realised_valid[:, window],
                ego_index=ego_i,
                ego_nominal_plan=nominal,
            )
            prediction = predictor.compute_predicted_trajectories(observation)
            t_pred1 = time.perf_counter()
            rows = np.array([row_of[int(i)] for i in prediction.agent_ids], dtype=np.int64)
            plan = planner.compute_planner_trajectory(ego_state, nominal, prediction, lengths[rows], widths[rows])
            t_plan1 = time.perf_counter()
            targets = policy.compute_agent_states(AgentInput(t, realised, realised_valid, plan.plan))
            t_agents1 = time.perf_counter()

            ego_next = state_from_plan_row(plan.plan[0], lengths[ego_i], widths[ego_i])
            _apply_targets(world, sumo_ids, ego_i, ego_next, targets, lengths, widths)
            world.set_signal_states(network.signal_states(scenario, t))
            world.step()
            states, present = world.read_states(sumo_ids)
            realised[:, t] = states
            realised_valid[:, t] = present
            t_sumo1 = time.perf_counter()

            step_records.append(
                _step_record(t - 1, nominal, prediction, predictor, lengths[ego_i], widths[ego_i],
                             lengths[rows], widths[rows], keep_all=not step_records)
            )
            sumo_collisions = world.sumo_collisions()
            step_log.append(
                {
                    "step": t,
                    "ego": ego_next[[StateColumn.X, StateColumn.Y, StateColumn.HEADING]].round(3).tolist()
                    + [round(float(plan.plan[0, TrajColumn.SPEED]), 3)],
                    "plan_revised": plan.revised,
                    "emergency": plan.emergency,
                    "yielded_to": plan.yielded_to,
                    "plan_xy": plan.plan[PLAN_LOG_STEPS, :2].round(2).tolist(),
                    "nominal_xy": nominal[PLAN_LOG_STEPS, :2].round(2).tolist(),
                    "predicted_agents": int(prediction.agent_ids.size),
                    "sumo_collisions": sumo_collisions,
                }
            )
            timings["predict"].append(t_pred1 - t_pred0)
            timings["plan"].append((t_pred0 - t_plan0) + (t_plan1 - t_pred1))
            timings["agents"].append(t_agents1 - t_plan1)
            timings["sumo"].append(t_sumo1 - t_agents1)
            timings["total"].append(time.perf_counter() - tic)
            last_step = t

            hit = _ego_collisions(realised[:, t], realised_valid[:, t], ego_i)
            if hit.size:
                collision_step = t
                collided_with = [int(tracks.ids[i]) for i in hit]
                step_log[-1]["collision_with"] = collided_with
                break
    finally:
        world.close()

    agents = np.array([a for a in range(num_tracks) if a != ego_i])
    run_record = metric_lib.RunRecord(
        ego_id=ego.track_id,
        ego_boxes=np.nan_to_num(boxes_from_states(realised[ego_i])),
        ego_valid=realised_valid[ego_i],
        agent_ids=tracks.ids[agents],
        agent_boxes=np.nan_to_num(boxes_from_states(realised[agents])),
        agent_valid=realised_valid[agents],
        last_step=last_step,
        current_step=t0,
    )
    scenario_log = metric_lib.ScenarioLog(run_record, tuple(step_records), scenario.scenario_id)
    values = metric_lib.evaluate(scenario_log)
    events = values["conflict_events"].info
    by_record_step: dict[int, list[int]] = defaultdict(list)
    for step, agent_id in zip(events["steps"].tolist(), events["agent_ids"].tolist()):
        by_record_step[int(step)].append(int(agent_id))
    for entry in step_log:  # entry "step" t holds the record made from step t-1
        entry["conflicts_with"] = sorted(by_record_step.get(entry["step"] - 1, []))

    def number(name):
        r = values[name]
        return None if not bool(r.valid) else round(float(r.value), 6)

    realism = realism_figures(
        realised, realised_valid, tracks.states, tracks.valid, tracks.object_types, ego_i,
        t0 + 1, last_step, lane_area(graph),
    ) if last_step > t0 else {}
    result = {
        "scenario_id": scenario.scenario_id,
        "ego_id": ego.track_id,
        "ego_source": ego.source,
        "predictor": options.predictor,
        "predictor_is_oracle": bool(predictor.is_oracle),
        "agents": options.agents,
        "diverse": options.diverse,
        "planner_preset": options.planner_preset,
        "seed": options.seed,
        "steps": last_step - t0,
        "collision": collision_step >= 0,
        "collision_step": collision_step if collision_step >= 0 else None,
        "collided_with": collided_with,
        "progress_m": number("progress_m"),
        "stuck": bool(values["stuck"].value == 1.0) if values["stuck"].valid else None,
        "conflict_events": int(values["conflict_events"].value),
        "recall_top1": number("recall_top1"),
        "recall_top6": number("recall_top6"),
        "relation_accuracy": number("relation_accuracy"),
        "relation_events": int(values["relation_accuracy"].count or 0),
        "min_ade_m": number("min_ade_m"),
        "min_fde_m": number("min_fde_m"),
        "route_passes_goal": planner.passes_goal,
        # SUMO's own collision list (a secondary signal: it misses side-by-side and cross-edge
        # overlaps): the ones that involve the ego.
        "sumo_ego_collisions": sum(
            1 for s in step_log for pair in s["sumo_collisions"] if sumo_ids[ego_i] in pair
        ),
        "fallback_placements": world.fallback_placements,
        **{f"realism_{k}": v for k, v in realism.items()},
        "ms_per_step": {k: round(1e3 * float(np.mean(timings[k])), 3) if timings[k] else 0.0 for k in TIMING_KEYS},
    }
    return RunOutput(result, scenario_log, step_log, realised, realised_valid, tracks.ids.copy(), tracks.object_types.copy())
