"""``steps.jsonl``'s predicted conflicts use the metrics' definition (``metrics.sample_conflicts``):
a sample p4p re-timed after it crossed the ego's plan reveals the conflict for both.

Hand-built: the ego drives +x at 1 m/s, agent 7 drives -y across x = 12; the plan P_2 reaches
x = 18, so the agent's true path crosses it.
"""

from __future__ import annotations

import numpy as np

from p4p_sumo.evaluation.metrics import RunRecord, ScenarioLog, StepRecord, conflict_events, evaluate, sample_conflicts
from p4p_sumo.evaluation.step_details import predicted_conflicts

T_TOTAL, H = 20, 6


def _log(declared_sample=None, crossing_sample=None):
    """Agent 7's six samples all stand still 30 m away (they never cross P_2), except
    ``crossing_sample`` (its true path, which crosses); ``declared_sample``: the predictor says
    that sample crossed P_2 before it re-timed it (what p4p does for an agent that yields)."""
    ego = np.zeros((T_TOTAL, 5))
    ego[:, 0], ego[:, 3], ego[:, 4] = np.arange(T_TOTAL) * 1.0, 4.0, 2.0
    agent = np.zeros((1, T_TOTAL, 5))
    agent[0, :, 0], agent[0, :, 1] = 12.0, 10.0 - np.arange(T_TOTAL) * 1.0
    agent[0, :, 2], agent[0, :, 3], agent[0, :, 4] = -np.pi / 2, 4.0, 2.0
    run = RunRecord(1, ego, np.ones(T_TOTAL, bool), np.array([7]), agent, np.ones((1, T_TOTAL), bool),
                    last_step=T_TOTAL - 1, current_step=2)
    plan = ego[3:3 + H].copy()
    plan[:, 0] = 3.0 + 2.5 * np.arange(1, H + 1)
    samples = np.zeros((1, 6, H, 5))
    samples[..., 0], samples[..., 1], samples[..., 2], samples[..., 3], samples[..., 4] = 12.0, 30.0, -np.pi / 2, 4.0, 2.0
    if crossing_sample is not None:
        samples[0, crossing_sample] = agent[0, 3:3 + H]
    declared = None
    if declared_sample is not None:
        declared = np.zeros((1, 6), bool)
        declared[0, declared_sample] = True
    rec = StepRecord(step=2, ego_plan=plan, ego_plan_valid=np.ones(H, bool), agent_ids=np.array([7]),
                     predictions=samples, prediction_valid=np.ones((1, 6, H), bool), declared_hits=declared)
    return ScenarioLog(run, (rec,))


def test_a_retimed_sample_is_a_predicted_conflict_in_steps_jsonl_as_in_recall():
    log = _log(declared_sample=2)
    assert evaluate(log, ["recall_top6"])["recall_top6"].value == 1.0
    (entry,) = predicted_conflicts(log)[2]
    assert entry["agent_id"] == 7 and entry["samples_hit"] == [2] and entry["samples_declared"] == [2]
    assert entry["cross_point"] is None and entry["cross_step"] is None  # the returned sample does not cross


def test_a_crossing_sample_has_its_cross_point_and_no_declaration():
    log = _log(crossing_sample=1)
    (entry,) = predicted_conflicts(log)[2]
    assert entry["samples_hit"] == [1] and entry["samples_declared"] == []
    # The agent (x 12, 4 m long along -y, 2 m wide) is first touched by the plan box whose
    # centre is at x 10.5 (the box x 8.5-12.5 overlaps the agent's x 11-13): plan point h = 2
    # (x = 3 + 2.5 (h + 1)), absolute step 2 + 1 + h.
    assert entry["cross_point"] == [10.5, 0.0] and entry["cross_step"] == 2 + 1 + 2
    # The sample enters the plan's path later than the plan enters the sample's: the ego passes.
    assert entry["relation"] == "agent_yields" and entry["relation_source"] == "samples"


def test_no_revealing_sample_no_entry_and_a_missed_event():
    log = _log()
    assert predicted_conflicts(log)[2] == []
    assert conflict_events(log).num_events == 1 and evaluate(log, ["recall_top6"])["recall_top6"].value == 0.0


def test_both_use_one_definition_of_the_revealing_samples():
    log = _log(declared_sample=4, crossing_sample=1)
    hits, _ = sample_conflicts(log.steps[0])
    (entry,) = predicted_conflicts(log)[2]
    assert entry["samples_hit"] == np.flatnonzero(hits[0]).tolist() == [1, 4]
    assert conflict_events(log).sample_hits[0].tolist() == hits[0].tolist()


def test_p4p_run_lists_its_retimed_agents_in_steps_jsonl():
    """A p4p run on a bundled scenario: agents whose every crossing sample was re-timed to yield
    are in steps.jsonl (before, only the returned samples were tested and they were left out,
    while recall counted them)."""
    from p4p_sumo.simulation.options import RunOptions
    from p4p_sumo.simulation.runner import run_scenario_by_id

    out = run_scenario_by_id(None, "f3cda31ca3a51e32", RunOptions(predictor="p4p", agents="log", max_steps=15))
    rows = {row["step"] - 1: row["predicted_conflicts"] for row in out.step_rows()}
    retimed_only = 0
    for rec in out.scenario_log.steps:
        hits, crossing = sample_conflicts(rec)
        listed = {e["agent_id"]: e for e in rows[rec.step]}
        assert sorted(listed) == sorted(rec.agent_ids[hits.any(axis=1)].tolist())
        for i, agent_id in enumerate(rec.agent_ids.tolist()):
            if hits[i].any() and not crossing.overlap[i].any():
                retimed_only += 1
                assert listed[agent_id]["samples_declared"] == listed[agent_id]["samples_hit"] != []
                assert listed[agent_id]["cross_point"] is None
    assert retimed_only > 0
