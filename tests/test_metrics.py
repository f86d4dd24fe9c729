"""Closed-loop metrics on hand-built runs with known answers.

Layout of every case: absolute steps 0..T-1, history up to ``CURRENT`` = 10, 1 s per step for
easy arithmetic (the metrics never use the step duration). The ego drives along +x (4 x 2 box),
crossing agents drive along +y through x = 20 (4 x 2 boxes, heading +y).
"""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.geometry import make_boxes
from p4p_sumo.evaluation.metrics import (
    METRICS,
    MetricResult,
    Relation,
    RunRecord,
    ScenarioLog,
    StepRecord,
    aggregate,
    conflict_events,
    evaluate,
    get_metric,
    predicted_relations,
    realised_relations,
    register_metric,
)

CURRENT = 10
T = 41  # steps 0..40
HALF_PI = np.pi / 2
CROSS_X = 20.0


def ego_track(speed=1.0, stop_x=None):
    """Ego at x = speed * (s - CURRENT), y = 0 (negative x in the history), optionally stopping."""
    x = speed * (np.arange(T) - CURRENT)
    if stop_x is not None:
        x = np.minimum(x, stop_x)
    return make_boxes(x, 0.0, 0.0, 4.0, 2.0)


def crossing_agent(y_at_current, speed=1.0):
    """Agent on x = CROSS_X driving +y: y = y_at_current + speed * (s - CURRENT)."""
    y = y_at_current + speed * (np.arange(T) - CURRENT)
    return make_boxes(CROSS_X, y, HALF_PI, 4.0, 2.0)


def run_record(ego, agents, ids=None, last_step=T - 1, agent_valid=None, ego_valid=None):
    agents = np.stack(agents) if agents else np.zeros((0, T, 5))
    ids = np.arange(1, len(agents) + 1) if ids is None else np.asarray(ids)
    return RunRecord(
        ego_id=0,
        ego_boxes=ego,
        ego_valid=np.ones(T, dtype=bool) if ego_valid is None else ego_valid,
        agent_ids=np.asarray(ids, dtype=np.int64),
        agent_boxes=agents,
        agent_valid=np.ones(agents.shape[:2], dtype=bool) if agent_valid is None else agent_valid,
        last_step=last_step,
        current_step=CURRENT,
    )


def step_record(step, plan, ids, samples, relations=None):
    """``samples``: (A, K, H, 5) boxes for steps step+1.. (H = plan length)."""
    if len(ids) == 0:
        samples = np.zeros((0, 1, plan.shape[0], 5))
    else:
        samples = np.asarray(samples, dtype=np.float64).reshape(len(ids), -1, plan.shape[0], 5)
    return StepRecord(
        step=step,
        ego_plan=plan,
        ego_plan_valid=np.ones(plan.shape[0], dtype=bool),
        agent_ids=np.asarray(ids, dtype=np.int64),
        predictions=samples,
        prediction_valid=np.ones(samples.shape[:3], dtype=bool),
        relations=None if relations is None else np.asarray(relations, dtype=np.int8),
    )


def future(track, step, horizon):
    return track[step + 1 : step + 1 + horizon]


def away_sample(horizon):
    """A sample driving away from the ego's path (-y, far below): never crosses."""
    return make_boxes(CROSS_X, -30.0 - np.arange(horizon), -HALF_PI, 4.0, 2.0)


def log_of(run, steps, scenario_id="case"):
    log = ScenarioLog(run=run, steps=tuple(steps), scenario_id=scenario_id)
    log.validate()
    return log


# ---------------------------------------------------------------- registry and pooling


def test_registry_lookup_and_errors():
    for name in ["collision", "progress_m", "stuck", "conflict_events", "recall_top1", "recall_top6",
                 "relation_accuracy", "min_ade_m", "min_fde_m"]:
        assert get_metric(name) is METRICS[name]
    with pytest.raises(KeyError, match="known: .*collision"):
        get_metric("no_such_metric")
    with pytest.raises(ValueError, match="already registered"):
        register_metric("collision")(lambda log: MetricResult(0.0, True))


def test_aggregate_pools_by_count_not_by_scenario():
    results = [MetricResult(0.5, True, 2), MetricResult(1.0, True, 1), MetricResult(float("nan"), False, 0)]
    pooled = aggregate(results)
    assert pooled.value == pytest.approx(2.0 / 3.0)
    assert pooled.count == 3 and pooled.info["num_valid_scenarios"] == 2
    assert not aggregate([MetricResult(float("nan"), False, 0)]).valid


# ---------------------------------------------------------------- collision, progress, stuck


def test_collision_first_step_and_ids():
    ego = ego_track()
    # Agent 7 parked on the ego's lane at x = 10: boxes overlap once the ego centre passes 6.
    parked = make_boxes(np.full(T, 10.0), 0.0, 0.0, 4.0, 2.0)
    beside = make_boxes(np.full(T, 10.0), 2.0, 0.0, 4.0, 2.0)  # next lane, edges touch
    res = get_metric("collision")(log_of(run_record(ego, [parked, beside], ids=[7, 8]), []))
    assert res.value == 1.0 and res.valid
    assert res.info["first_step"] == CURRENT + 7  # ego x = 7 > 6
    assert res.info["agent_ids"].tolist() == [7]


def test_collision_ignores_history_invalid_steps_and_touching():
    ego = ego_track()
    # Overlapping the ego only in the history (agent at the ego's step-5 position, gone after).
    ghost = make_boxes(np.full(T, -5.0), 0.0, 0.0, 4.0, 2.0)
    valid = np.ones((2, T), dtype=bool)
    valid[0, CURRENT + 1 :] = False
    # Agent parked at x = 10 but invalid whenever the ego would hit it.
    parked = make_boxes(np.full(T, 10.0), 0.0, 0.0, 4.0, 2.0)
    valid[1, CURRENT + 7 : CURRENT + 14] = False
    boxes = np.stack([ghost, parked])
    boxes[~valid] = np.nan
    res = get_metric("collision")(log_of(run_record(ego, list(boxes), agent_valid=valid), []))
    assert res.value == 0.0 and res.info["first_step"] == -1
    # Touching only: the ego stops with its front bumper on the parked car's rear bumper.
    res = get_metric("collision")(log_of(run_record(ego_track(stop_x=6.0), [parked]), []))
    assert res.value == 0.0


def test_progress_and_stuck():
    run = run_record(ego_track(), [])
    log = log_of(run, [])
    assert get_metric("progress_m")(log).value == pytest.approx(30.0)  # steps 10..40 at 1 m
    assert get_metric("stuck")(log).value == 0.0
    # Run terminated at step 25: progress stops there.
    assert get_metric("progress_m")(log_of(run_record(ego_track(), [], last_step=25), [])).value == pytest.approx(15.0)
    # An invalid step in the middle is bridged by its neighbours.
    valid = np.ones(T, dtype=bool)
    valid[20] = False
    ego = ego_track()
    ego[20] = np.nan
    assert get_metric("progress_m")(log_of(run_record(ego, [], ego_valid=valid), [])).value == pytest.approx(30.0)


@pytest.mark.parametrize("total_m, is_stuck", [(0.0, 1.0), (0.49, 1.0), (0.51, 0.0), (5.0, 0.0)])
def test_stuck_threshold(total_m, is_stuck):
    speed = total_m / (T - 1 - CURRENT)
    log = log_of(run_record(ego_track(speed=speed), []), [])
    res = get_metric("stuck")(log)
    assert res.value == is_stuck and res.info["moved_m"] == pytest.approx(total_m)


# ---------------------------------------------------------------- conflict events and recall


H = 30  # plan horizon used in the conflict cases


def plan_at(step, ego=None):
    return future(ego_track() if ego is None else ego, step, H)


def test_conflict_events_per_step_and_agent():
    ego = ego_track()
    crosser = crossing_agent(-10.0)  # on the ego's path at y in (-3, 3): steps 18..22
    parallel = make_boxes(np.arange(T) * 1.0, 10.0, 0.0, 4.0, 2.0)  # far lane, never crosses
    early = crossing_agent(-2.0)  # already across by step 15; F from step 20 on misses P_20
    run = run_record(ego, [crosser, parallel, early], ids=[101, 102, 103])
    steps = [step_record(t, plan_at(t), [], np.zeros((0, 1, H, 5))) for t in (10, 11, 20)]
    ev = conflict_events(log_of(run, steps))
    got = sorted(zip(ev.step.tolist(), ev.agent_id.tolist()))
    # At steps 10 and 11 both crossers' futures cut the plan; at step 20 the early one is gone
    # and the first one's remaining boxes (steps 21, 22) are still on the plan's path.
    assert got == [(10, 101), (10, 103), (11, 101), (11, 103), (20, 101)]
    res = get_metric("conflict_events")(log_of(run, steps))
    assert res.value == 5.0


def test_conflict_requires_agent_present_at_the_step():
    crosser = crossing_agent(-10.0)
    valid = np.ones((1, T), dtype=bool)
    valid[0, :12] = False  # appears at step 12
    boxes = crosser.copy()
    boxes[:12] = np.nan
    run = run_record(ego_track(), [boxes], agent_valid=valid)
    steps = [step_record(t, plan_at(t), [], np.zeros((0, 1, H, 5))) for t in (10, 12)]
    ev = conflict_events(log_of(run, steps))
    assert ev.step.tolist() == [12]


def test_agent_stopping_short_of_the_path_is_no_conflict():
    y = np.minimum(-10.0 + (np.arange(T) - CURRENT), -3.0)  # stops with its front touching
    stopper = make_boxes(CROSS_X, y, HALF_PI, 4.0, 2.0)
    log = log_of(run_record(ego_track(), [stopper]), [step_record(10, plan_at(10), [], np.zeros((0, 1, H, 5)))])
    assert conflict_events(log).num_events == 0
    assert not get_metric("recall_top6")(log).valid


def test_recall_top1_and_top6():
    ego = ego_track()
    a, b = crossing_agent(-10.0), crossing_agent(-12.0)
    run = run_record(ego, [a, b], ids=[1, 2])
    # Agent 1: top-1 drives away, sample 2 (rank 3) is its true future. Agent 2: top-1 right.
    samples_1 = [away_sample(H), away_sample(H), future(a, 10, H)]
    samples_2 = [future(b, 10, H), away_sample(H), away_sample(H)]
    log = log_of(run, [step_record(10, plan_at(10), [1, 2], [samples_1, samples_2])])
    top1, top6 = get_metric("recall_top1")(log), get_metric("recall_top6")(log)
    assert top1.value == pytest.approx(0.5) and top1.count == 2
    assert top6.value == pytest.approx(1.0)


def test_recall_counts_unpredicted_agents_as_missed():
    a, b = crossing_agent(-10.0), crossing_agent(-12.0)
    run = run_record(ego_track(), [a, b], ids=[1, 2])
    log = log_of(run, [step_record(10, plan_at(10), [1], [[future(a, 10, H)]])])
    res = get_metric("recall_top6")(log)
    assert res.value == pytest.approx(0.5) and res.info["unpredicted"] == 1


# ---------------------------------------------------------------- relations


def relation_log(agent, ego=None, samples=None, relations=None):
    ego = ego_track() if ego is None else ego
    plan = plan_at(10)  # the nominal plan: never stops, whatever the realised ego does
    samples = [future(agent, 10, H)] if samples is None else samples
    run = run_record(ego, [agent], ids=[5])
    return log_of(run, [step_record(10, plan, [5], [samples], relations)])


def test_realised_relation_agent_passes():
    # Agent enters the ego's path at step 18 (y = -2); the ego enters the agent's crossing boxes
    # (x in [19, 21]) once its front passes 19: x = 18, step 28.
    log = relation_log(crossing_agent(-10.0))
    ev = conflict_events(log)
    assert ev.agent_first.tolist() == [18] and ev.ego_first.tolist() == [28]
    assert realised_relations(ev).tolist() == [Relation.AGENT_PASSES]
    assert predicted_relations(ev).tolist() == [Relation.AGENT_PASSES]
    res = get_metric("relation_accuracy")(log)
    assert res.value == 1.0 and res.count == 1


def test_realised_relation_agent_yields_and_wrong_sample_prediction():
    agent = crossing_agent(-28.0)  # reaches the ego's path at step 36, after the ego (28)
    fast = crossing_agent(-10.0)  # a sample that rushes in at step 18
    log = relation_log(agent, samples=[future(fast, 10, H)])
    ev = conflict_events(log)
    assert ev.agent_first.tolist() == [36] and ev.ego_first.tolist() == [28]
    assert realised_relations(ev).tolist() == [Relation.AGENT_YIELDS]
    assert predicted_relations(ev).tolist() == [Relation.AGENT_PASSES]
    assert get_metric("relation_accuracy")(log).value == 0.0
    # The true-speed sample reaches the path (step 36) after the plan (28): "agent yields".
    assert get_metric("relation_accuracy")(relation_log(agent)).value == 1.0


def test_relation_predictor_overrides_the_samples():
    agent = crossing_agent(-28.0)
    fast = crossing_agent(-10.0)
    right = relation_log(agent, samples=[future(fast, 10, H)], relations=[Relation.AGENT_YIELDS])
    assert get_metric("relation_accuracy")(right).value == 1.0
    unknown = relation_log(agent, samples=[future(fast, 10, H)], relations=[Relation.UNKNOWN])
    assert get_metric("relation_accuracy")(unknown).value == 0.0  # falls back to the sample


def test_relation_uses_the_top_ranked_crossing_sample():
    agent = crossing_agent(-28.0)  # yields in reality
    slow, fast = future(agent, 10, H), future(crossing_agent(-10.0), 10, H)
    first_slow = relation_log(agent, samples=[away_sample(H), slow, fast])
    first_fast = relation_log(agent, samples=[away_sample(H), fast, slow])
    assert get_metric("relation_accuracy")(first_slow).value == 1.0
    assert get_metric("relation_accuracy")(first_fast).value == 0.0


def test_relation_ego_that_never_enters_the_region():
    # The realised ego stops at x = 10 and never reaches the crossing; the agent crosses late
    # (step 36, after the nominal plan would have): in the run the agent went first.
    agent = crossing_agent(-28.0)
    log = relation_log(agent, ego=ego_track(stop_x=10.0))
    ev = conflict_events(log)
    assert ev.ego_first.tolist() == [-1]
    assert realised_relations(ev).tolist() == [Relation.AGENT_PASSES]
    res = get_metric("relation_accuracy")(log)
    assert res.value == 0.0 and res.info["ego_never_entered"] == 1  # samples said "yields"


def test_relation_same_lane_leader_passes_and_follower_yields():
    # The p4p predictor's cheap rules (docs/relation.md), which the realised definition must reproduce: an agent ahead on
    # the ego's lane is passed by no one (the ego yields); one behind it yields.
    ego = ego_track()
    leader = make_boxes(np.arange(T) - 2.0, 0.0, 0.0, 4.0, 2.0)  # x = 8 at step 10, 4 m gap
    follower = make_boxes(np.arange(T) - 18.0, 0.0, 0.0, 4.0, 2.0)  # x = -8 at step 10
    run = run_record(ego, [leader, follower], ids=[1, 2])
    log = log_of(run, [step_record(10, plan_at(10), [1, 2], [[future(leader, 10, H)], [future(follower, 10, H)]])])
    ev = conflict_events(log)
    assert ev.agent_id.tolist() == [1, 2]
    assert realised_relations(ev).tolist() == [Relation.AGENT_PASSES, Relation.AGENT_YIELDS]
    # Leader: on the plan's path from its first step; the ego reaches its boxes at step 16.
    assert ev.agent_first.tolist() == [11, 16] and ev.ego_first.tolist() == [16, 11]
    assert get_metric("relation_accuracy")(log).value == 1.0


def test_relation_tie_is_left_out_and_counted():
    agent = crossing_agent(-20.0)  # enters at step 28, the same step as the ego
    log = relation_log(agent)
    ev = conflict_events(log)
    assert ev.agent_first.tolist() == ev.ego_first.tolist() == [28]
    res = get_metric("relation_accuracy")(log)
    assert not res.valid and res.count == 0
    assert res.info["identified"] == 1 and res.info["undecided"] == 1


def test_relation_accuracy_only_over_identified_events():
    agent = crossing_agent(-10.0)
    log = relation_log(agent, samples=[away_sample(H)], relations=[Relation.AGENT_PASSES])
    res = get_metric("relation_accuracy")(log)
    assert not res.valid and res.info["identified"] == 0


# ---------------------------------------------------------------- displacement errors


def test_min_ade_min_fde_known_values():
    hp = 4
    mover = make_boxes(np.arange(T) - 10.0, 50.0, 0.0, 4.0, 2.0)  # x = s - 10 at y = 50
    short = make_boxes(np.arange(T) * 0.0, -50.0, 0.0, 4.0, 2.0)  # valid only to step 12
    late = make_boxes(np.zeros(T), 80.0, 0.0, 4.0, 2.0)  # not valid at step 10
    valid = np.ones((3, T), dtype=bool)
    valid[1, 13:] = False
    valid[2, :11] = False
    boxes = np.stack([mover, short, late])
    boxes[~valid] = np.nan
    run = run_record(ego_track(), list(boxes), ids=[1, 2, 3], agent_valid=valid)
    truth = mover[11 : 11 + hp]
    offset = truth + [0, 2.0, 0, 0, 0]  # 2 m beside: ADE = FDE = 2
    half_speed = truth.copy()
    half_speed[:, 0] = 0.5 * np.arange(1, hp + 1)  # error 0.5 h: ADE 1.25, FDE 2.0
    s_short = np.repeat(short[10:11], hp, axis=0) + [3.0, 0, 0, 0, 0]  # 3 m off, standing
    s_late = np.repeat(late[11:12], hp, axis=0)
    plan = future(ego_track(), 10, hp)
    rec = StepRecord(
        step=10,
        ego_plan=plan,
        ego_plan_valid=np.ones(hp, dtype=bool),
        agent_ids=np.array([1, 2, 3]),
        predictions=np.stack([[offset, half_speed], [s_short, s_short], [s_late, s_late]]),
        prediction_valid=np.ones((3, 2, hp), dtype=bool),
    )
    log = log_of(run, [rec])
    ade, fde = get_metric("min_ade_m")(log), get_metric("min_fde_m")(log)
    # Agent 1: minADE 1.25, minFDE 2.0. Agent 2 (two valid future steps): 3.0 and 3.0.
    assert ade.info["agent_ids"].tolist() == [1, 2]
    np.testing.assert_allclose(ade.info["per_agent_m"], [1.25, 3.0])
    np.testing.assert_allclose(fde.info["per_agent_m"], [2.0, 3.0])
    assert ade.value == pytest.approx(2.125) and ade.count == 2
    assert fde.value == pytest.approx(2.5)


def test_min_fde_ignores_a_sample_invalid_at_the_last_step():
    hp = 3
    mover = make_boxes(np.arange(T) - 10.0, 50.0, 0.0, 4.0, 2.0)
    run = run_record(ego_track(), [mover])
    truth = mover[11 : 11 + hp]
    good_but_short = truth.copy()
    far = truth + [0, 5.0, 0, 0, 0]
    pv = np.ones((1, 2, hp), dtype=bool)
    pv[0, 0, -1] = False
    rec = StepRecord(10, future(ego_track(), 10, hp), np.ones(hp, dtype=bool), np.array([1]),
                     np.stack([[good_but_short, far]]), pv)
    log = log_of(run, [rec])
    assert get_metric("min_ade_m")(log).value == pytest.approx(0.0)
    assert get_metric("min_fde_m")(log).value == pytest.approx(5.0)


# ---------------------------------------------------------------- validation and evaluate


def test_validate_rejects_bad_inputs():
    run = run_record(ego_track(), [crossing_agent(-10.0)])
    bad_plan = StepRecord(
        10, plan_at(10)[:, :4], np.ones(H, dtype=bool), np.zeros(0, dtype=np.int64),
        np.zeros((0, 1, H, 5)), np.zeros((0, 1, H), dtype=bool),
    )
    with pytest.raises(ValueError, match="scenario 'case'"):
        log_of(run, [bad_plan])
    with pytest.raises(ValueError, match="increasing"):
        s = step_record(10, plan_at(10), [], np.zeros((0, 1, H, 5)))
        log_of(run, [s, s])
    with pytest.raises(ValueError, match="finite"):
        ego = ego_track()
        ego[12, 0] = np.nan
        log_of(run_record(ego, []), [])
    with pytest.raises(ValueError, match="Relation"):
        log_of(run, [step_record(10, plan_at(10), [1], [[away_sample(H)]], relations=[3])])


def test_evaluate_runs_every_registered_metric():
    agent = crossing_agent(-10.0)
    log = relation_log(agent)
    results = evaluate(log)
    assert set(results) == set(METRICS)
    assert results["recall_top1"].value == 1.0 and results["collision"].value == 0.0


def test_declared_conflicts_count_for_recall():
    """A predictor that found a crossing sample and re-timed it to yield (p4p) revealed the
    conflict: the re-timed sample no longer crosses, but recall counts it."""
    from p4p_sumo.evaluation.metrics import RunRecord, ScenarioLog, StepRecord, evaluate

    t_total, h = 20, 6
    ego = np.zeros((t_total, 5))
    ego[:, 0] = np.arange(t_total) * 1.0  # ego drives along +x
    ego[:, 3], ego[:, 4] = 4.0, 2.0
    agent = np.zeros((1, t_total, 5))
    agent[0, :, 0], agent[0, :, 1] = 12.0, 10.0 - np.arange(t_total) * 1.0  # crosses x = 12
    agent[0, :, 2], agent[0, :, 3], agent[0, :, 4] = -np.pi / 2, 4.0, 2.0
    run = RunRecord(1, ego, np.ones(t_total, bool), np.array([7]), agent, np.ones((1, t_total), bool),
                    last_step=t_total - 1, current_step=2)
    plan = ego[3:3 + h].copy()
    plan[:, 0] = 3.0 + 2.5 * np.arange(1, h + 1)  # P_2 reaches x = 18
    far = np.zeros((1, 6, h, 5))
    far[..., 0], far[..., 1], far[..., 3], far[..., 4] = 12.0, 30.0, 4.0, 2.0  # a sample that stops far away
    base = dict(step=2, ego_plan=plan, ego_plan_valid=np.ones(h, bool), agent_ids=np.array([7]),
                predictions=far, prediction_valid=np.ones((1, 6, h), bool))
    plain = evaluate(ScenarioLog(run, (StepRecord(**base),)), ["recall_top6"])["recall_top6"]
    declared = np.zeros((1, 6), bool)
    declared[0, 2] = True
    told = evaluate(ScenarioLog(run, (StepRecord(**base, declared_hits=declared),)), ["recall_top1", "recall_top6"])
    assert plain.value == 0.0
    assert told["recall_top6"].value == 1.0 and told["recall_top1"].value == 0.0
