"""One relevance rule for every predictor, and agents a predictor leaves to a fallback
(``evaluation.relevance``, ``Prediction.fallback``; docs/metrics.md, "Scored agents").

Hand-built cases (the geometry of ``tests/test_metrics``: the ego drives +x at 1 m/s from x = 0
at step 10, crossers drive +y at 1 m/s across x = 20): the expected values follow from the
definitions, not from a run's output.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from p4p_sumo.evaluation.metrics import ScenarioLog, conflict_events, get_metric
from p4p_sumo.evaluation.relevance import DEFAULT_RELEVANCE, RelevanceRule
from p4p_sumo.predictors.base import Prediction, PredictionError, PredictionInput
from p4p_sumo.scenario import STATE_DIM, StateColumn
from p4p_sumo.trajectory import HISTORY_STEPS, HORIZON_STEPS, NUM_SAMPLES, TRAJ_DIM
from tests.test_metrics import H, away_sample, crossing_agent, ego_track, future, log_of, plan_at, run_record, step_record


def _four_crossers_log(fallback_ids=None):
    """Agents 1-4 all cross the ego's plan P_10. Predicted: 1 right, 2 wrong (drives away),
    3 and 4 right. ``fallback_ids``: the agents the predictor left to a fallback."""
    agents = [crossing_agent(y) for y in (-10.0, -12.0, -14.0, -16.0)]
    run = run_record(ego_track(), agents, ids=[1, 2, 3, 4])
    samples = [[future(agents[0], 10, H)], [away_sample(H)], [future(agents[2], 10, H)], [future(agents[3], 10, H)]]
    rec = step_record(10, plan_at(10), [1, 2, 3, 4], samples)
    if fallback_ids is not None:
        rec = dataclasses.replace(rec, fallback_ids=np.asarray(fallback_ids, dtype=np.int64))
    return log_of(run, [rec])


def test_fallback_agents_are_left_out_of_recall_relation_and_displacement():
    plain, told = _four_crossers_log(), _four_crossers_log(fallback_ids=[3, 4])
    # The events are the same for every predictor: four, whoever predicted them.
    assert get_metric("conflict_events")(plain).value == get_metric("conflict_events")(told).value == 4.0
    assert get_metric("conflict_events")(told).info["fallback"] == 2
    # Recall: 3 of 4 identified; without the two fallback agents (both identified), 1 of 2.
    assert get_metric("recall_top6")(plain).value == pytest.approx(0.75)
    recall = get_metric("recall_top6")(told)
    assert recall.value == pytest.approx(0.5) and recall.count == 2 and recall.info["fallback"] == 2
    # Relation accuracy: only identified, scored events (agent 1) are judged.
    assert get_metric("relation_accuracy")(plain).info["identified"] == 3
    assert get_metric("relation_accuracy")(told).info["identified"] == 1
    # minADE/minFDE: exactly the two fallback agents are left out; agent 1 is exact (0 m).
    for name in ("min_ade_m", "min_fde_m"):
        assert get_metric(name)(plain).info["agent_ids"].tolist() == [1, 2, 3, 4]
        result = get_metric(name)(told)
        assert result.info["agent_ids"].tolist() == [1, 2] and result.info["fallback"] == 2 and result.count == 2
        assert result.info["per_agent_m"][0] == pytest.approx(0.0)


def test_an_agent_whose_samples_were_dropped_is_a_predicted_miss():
    """The loop keeps samples only of agents near the plan (memory). An agent it dropped was
    still predicted: its event is a miss of the predictor, not an unpredicted agent."""
    log = _four_crossers_log()
    rec = log.steps[0]
    kept = dataclasses.replace(rec, agent_ids=rec.agent_ids[:1], predictions=rec.predictions[:1],
                               prediction_valid=rec.prediction_valid[:1], predicted_ids=rec.agent_ids.copy())
    log = log_of(log.run, [kept])
    events = conflict_events(log)
    assert events.predicted.all()
    recall = get_metric("recall_top6")(log)
    assert recall.value == pytest.approx(0.25) and recall.count == 4 and recall.info["unpredicted"] == 0


def test_a_distance_rule_scores_the_same_agents_for_everyone():
    """Rule: within 25 m of the ego. Agent 1 starts 22.4 m from the ego (x 20, y -10), agent 5
    32.0 m (y -25); at step 20 the ego is at x 10 and agent 5 at y -15: 18.0 m."""
    near, far = crossing_agent(-10.0), crossing_agent(-25.0)
    run = run_record(ego_track(), [near, far], ids=[1, 5])
    steps = [step_record(t, plan_at(t), [], np.zeros((0, 1, H, 5))) for t in (10, 20)]
    every = conflict_events(log_of(run, steps))
    assert sorted(zip(every.step.tolist(), every.agent_id.tolist())) == [(10, 1), (10, 5), (20, 1), (20, 5)]
    ruled = ScenarioLog(run, tuple(steps), "case", RelevanceRule(max_distance_m=25.0))
    ev = conflict_events(ruled)
    assert sorted(zip(ev.step.tolist(), ev.agent_id.tolist())) == [(10, 1), (20, 1), (20, 5)]
    # minADE at the first step: agent 5 is beyond the rule there.
    rec = step_record(10, plan_at(10), [1, 5], [[future(near, 10, H)], [future(far, 10, H)]])
    assert get_metric("min_ade_m")(ScenarioLog(run, (rec,), "case", RelevanceRule(25.0))).info["agent_ids"].tolist() == [1]
    assert get_metric("min_ade_m")(log_of(run, [rec])).info["agent_ids"].tolist() == [1, 5]


def _observation(xy_now, rule=DEFAULT_RELEVANCE, ego_index=0):
    a = len(xy_now)
    history = np.zeros((a, HISTORY_STEPS, STATE_DIM))
    history[:, :, StateColumn.X] = np.asarray(xy_now)[:, None, 0]
    history[:, :, StateColumn.Y] = np.asarray(xy_now)[:, None, 1]
    return PredictionInput(10, np.arange(100, 100 + a), np.ones(a, dtype=np.int8), history,
                           np.ones((a, HISTORY_STEPS), dtype=bool), ego_index, relevance=rule)


def test_the_rule_decides_which_agents_are_scored_not_which_are_predicted():
    xy = [(0.0, 0.0), (3.0, 4.0), (30.0, 40.0), (0.0, -49.0)]  # the ego, then 5 m, 50 m, 49 m away
    assert _observation(xy).scored_indices.tolist() == [1, 2, 3]
    assert _observation(xy, RelevanceRule(49.5)).scored_indices.tolist() == [1, 3]
    assert _observation(xy, RelevanceRule(50.0)).scored_indices.tolist() == [1, 2, 3]  # boundary included
    assert _observation(xy, RelevanceRule(49.5)).predicted_indices.tolist() == [1, 2, 3]  # the planner sees all
    with pytest.raises(ValueError, match="max_distance_m"):
        RelevanceRule(-1.0).validate()
    assert RelevanceRule(20.0).to_json()["max_distance_m"] == 20.0 and DEFAULT_RELEVANCE.to_json()["max_distance_m"] is None


def test_prediction_validates_its_fallback_mask():
    obs = _observation([(0.0, 0.0), (3.0, 4.0), (30.0, 40.0)])
    samples = np.zeros((2, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM))
    probs = np.full((2, NUM_SAMPLES), 1.0 / NUM_SAMPLES)
    ids = np.array([101, 102])
    Prediction(ids, samples, probs, fallback=np.array([False, True])).validate(obs)
    for bad in (np.array([0, 1]), np.array([True]), [False, True]):
        with pytest.raises(PredictionError) as err:
            Prediction(ids, samples, probs, fallback=bad).validate(obs)
        assert err.value.field == "fallback"


class _EveryAgentLeftToFallback:
    """Constant Velocity's samples, every agent marked as a fallback's (a predictor whose own
    model predicted no one)."""

    name = "all-fallback"
    has_relation = False
    is_oracle = False

    def __init__(self):
        from p4p_sumo.predictors.constant_velocity import ConstantVelocityPredictor

        self.cv = ConstantVelocityPredictor()

    def initialize(self, context):
        self.cv.initialize(context)

    def compute_predicted_trajectories(self, observation):
        p = self.cv.compute_predicted_trajectories(observation)
        return dataclasses.replace(p, fallback=np.ones(p.agent_ids.size, dtype=bool))


def test_a_run_counts_its_fallback_agents_and_records_the_rule():
    """The same closed loop twice (the samples are the same, only the mask differs): with every
    agent left to a fallback, exactly the agents and events the plain run scores are counted as
    fallback ones, and none is scored."""
    from p4p_sumo.predictors.constant_velocity import ConstantVelocityPredictor
    from p4p_sumo.simulation.closed_loop import run_closed_loop
    from p4p_sumo.simulation.options import RunOptions
    from p4p_sumo.simulation.runner import prepare_scenario

    scenario, network = prepare_scenario(None, "f3cda31ca3a51e32")
    options = RunOptions(predictor="cv", agents="log", max_steps=8)
    plain_run = run_closed_loop(scenario, network, options, predictor=ConstantVelocityPredictor())
    plain, plain_ade = plain_run.result, get_metric("min_ade_m")(plain_run.scenario_log)
    marked = run_closed_loop(scenario, network, options, predictor=_EveryAgentLeftToFallback()).result
    assert plain.relevance == marked.relevance == DEFAULT_RELEVANCE.to_json()
    assert plain.fallback_events == plain.fallback_agents == 0
    assert plain_ade.count > 0 and plain.conflict_events > 0
    assert marked.fallback_agents == plain_ade.count and marked.min_ade_m is None and marked.min_fde_m is None
    assert marked.conflict_events == plain.conflict_events == marked.fallback_events
    assert marked.recall_top1 is None and marked.recall_top6 is None and marked.relation_events == 0


def test_tnt_with_a_narrower_range_counts_exactly_the_agents_beyond_it():
    """TNT with ``range_m`` 50 on a bundled scenario: the first-step agents left to Constant
    Velocity are exactly those the rule scores (valid, with a valid future step) that lie more
    than 50 m from the ego; with the default range there are none."""
    from p4p_sumo.evaluation.metrics import BoxColumn
    from p4p_sumo.simulation.options import RunOptions
    from p4p_sumo.simulation.runner import run_scenario_by_id

    narrow = run_scenario_by_id(None, "f3cda31ca3a51e32", RunOptions(predictor="tnt", agents="log", max_steps=3,
                                                                     predictor_options={"range_m": 50.0}))
    run, t = narrow.scenario_log.run, narrow.scenario_log.run.current_step
    xy = [BoxColumn.X, BoxColumn.Y]
    distance_m = np.hypot(*(run.agent_boxes[:, t][:, xy] - run.ego_boxes[t, xy]).T)
    has_future = run.agent_valid[:, t + 1 : run.last_step + 1].any(axis=1)
    beyond = run.agent_valid[:, t] & has_future & (distance_m > 50.0)
    assert beyond.sum() > 0
    assert narrow.result.fallback_agents == int(beyond.sum())
    ade = get_metric("min_ade_m")(narrow.scenario_log)
    assert not set(ade.info["agent_ids"].tolist()) & set(run.agent_ids[beyond].tolist())
    every = run_scenario_by_id(None, "f3cda31ca3a51e32", RunOptions(predictor="tnt", agents="log", max_steps=3))
    assert every.result.fallback_agents == every.result.fallback_events == 0
    assert get_metric("min_ade_m")(every.scenario_log).count == ade.count + int(beyond.sum())


def test_a_distance_rule_changes_the_scores_not_the_run():
    """The same cv run with the default rule and with a 30 m rule: the ego drives the same (the
    planner sees every agent either way); the 30 m run's conflict events are exactly the default
    run's events whose agent was within 30 m of the ego at the event's step."""
    from p4p_sumo.evaluation.metrics import BoxColumn
    from p4p_sumo.simulation.closed_loop import run_closed_loop
    from p4p_sumo.simulation.options import RunOptions
    from p4p_sumo.simulation.runner import prepare_scenario

    # Here the ego's plan meets agents 24-25, 48, 71-75 and 93 m away: an agent 50 m off can
    # conflict with the ego within 8 s.
    scenario, network = prepare_scenario(None, "94e9f55fa7010e49")
    options = RunOptions(predictor="cv", agents="log", max_steps=20)
    every = run_closed_loop(scenario, network, options)
    near = run_closed_loop(scenario, network, options, relevance=RelevanceRule(max_distance_m=30.0))
    assert np.array_equal(every.realised_states, near.realised_states, equal_nan=True)
    assert near.result.relevance["max_distance_m"] == 30.0
    run = every.scenario_log.run
    row = {int(a): i for i, a in enumerate(run.agent_ids.tolist())}
    xy = [BoxColumn.X, BoxColumn.Y]
    ev = conflict_events(every.scenario_log)
    within = [np.hypot(*(run.agent_boxes[row[a], t][xy] - run.ego_boxes[t][xy])) <= 30.0
              for t, a in zip(ev.step.tolist(), ev.agent_id.tolist())]
    expected = sorted((t, a) for (t, a), w in zip(zip(ev.step.tolist(), ev.agent_id.tolist()), within) if w)
    got = conflict_events(near.scenario_log)
    assert sorted(zip(got.step.tolist(), got.agent_id.tolist())) == expected
    assert 0 < len(expected) < ev.num_events
