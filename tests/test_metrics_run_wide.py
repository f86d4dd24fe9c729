"""The metrics' run-wide look-ups and the batched displacement errors give, to the bit, what the
per-record and per-agent code gave: who is who in each step record (``metrics._record_agents``:
the relevance rule at every record's step, the prediction rows, the predicted and fallback ids),
the standing agents at every record's step, and minADE/minFDE of all first-step agents at once
against the per-agent loop (``np.linalg.norm`` of each agent's samples), on a real closed-loop
run of a busy bundled scene, under a distance rule too, and on a TNT run whose narrow range hands
the far first-step agents to Constant Velocity (fallback agents, counted and left out)."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.evaluation import metrics
from p4p_sumo.evaluation.relevance import RelevanceRule
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import run_scenario_by_id


@pytest.fixture(scope="module")
def busy_log() -> metrics.ScenarioLog:
    """A short cv run of a busy bundled scene (many agents, some standing, some appearing)."""
    return run_scenario_by_id(None, "52496964e7a7cf4c", RunOptions(predictor="cv", max_steps=6)).scenario_log


def _per_agent_displacement(log: metrics.ScenarioLog) -> tuple[np.ndarray, np.ndarray, list[int], int]:
    """minADE/minFDE of the first record agent by agent (the metrics' code before it was batched)."""
    run, rec = log.run, log.steps[0]
    _, k, horizon, _ = rec.predictions.shape
    idx, inside = metrics._window(run, rec.step, horizon)
    row_in_run = {int(i): r for r, i in enumerate(run.agent_ids.tolist())}
    admitted = metrics.scored_agents(run, rec.step, log.relevance)
    fallback_ids = set(rec.all_fallback_ids.tolist())
    ade, fde, ids, fallback = [], [], [], 0
    for p_row, agent_id in enumerate(rec.agent_ids.tolist()):
        r = row_in_run.get(int(agent_id))
        if r is None or not admitted[r]:
            continue
        real_valid = run.agent_valid[r, idx] & inside
        if not real_valid.any():
            continue
        if int(agent_id) in fallback_ids:
            fallback += 1
            continue
        err = np.linalg.norm(rec.predictions[p_row, :, :, :2] - run.agent_boxes[r, idx, :2], axis=-1)
        both = rec.prediction_valid[p_row] & real_valid
        n = both.sum(axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            sample_ade = np.where(n > 0, np.where(both, err, 0.0).sum(axis=1) / n, np.inf)
        last = int(np.flatnonzero(real_valid)[-1])
        sample_fde = np.where(rec.prediction_valid[p_row, :, last], err[:, last], np.inf)
        if not np.isfinite(sample_ade).any() or not np.isfinite(sample_fde).any():
            continue
        ade.append(sample_ade.min()), fde.append(sample_fde.min()), ids.append(agent_id)
    return np.array(ade), np.array(fde), ids, fallback


def _fresh(log: metrics.ScenarioLog, rule: RelevanceRule | None = None) -> metrics.ScenarioLog:
    return metrics.ScenarioLog(log.run, log.steps, log.scenario_id, rule or log.relevance)


@pytest.mark.parametrize("rule", [None, RelevanceRule(max_distance_m=25.0)])
def test_batched_displacement_errors_are_the_per_agent_ones_to_the_bit(busy_log, rule):
    log = _fresh(busy_log, rule)
    ade, fde, info = metrics._displacement_errors(log)
    want_ade, want_fde, want_ids, want_fallback = _per_agent_displacement(log)
    assert ade.size >= 10
    assert ade.dtype == want_ade.dtype and ade.tobytes() == want_ade.tobytes()
    assert fde.dtype == want_fde.dtype and fde.tobytes() == want_fde.tobytes()
    assert info["agent_ids"].tolist() == want_ids and info["fallback"] == want_fallback


def test_displacement_errors_count_and_leave_out_fallback_agents():
    out = run_scenario_by_id(None, "f3cda31ca3a51e32", RunOptions(predictor="tnt", agents="log", max_steps=3,
                                                                  predictor_options={"range_m": 50.0}))
    log = _fresh(out.scenario_log)
    ade, fde, info = metrics._displacement_errors(log)
    want_ade, want_fde, want_ids, want_fallback = _per_agent_displacement(log)
    assert want_fallback > 0
    assert ade.tobytes() == want_ade.tobytes() and fde.tobytes() == want_fde.tobytes()
    assert info["agent_ids"].tolist() == want_ids and info["fallback"] == want_fallback


@pytest.mark.parametrize("rule", [None, RelevanceRule(max_distance_m=25.0)])
def test_record_agents_are_the_per_record_look_ups(busy_log, rule):
    log = _fresh(busy_log, rule)
    run, agents = log.run, metrics._record_agents(log)
    steps = np.array([rec.step for rec in log.steps])
    standing = metrics._standing_at_steps(run, np.concatenate([steps, [0, 1]]))
    assert agents.admitted.sum() > 0 and standing.any()
    for r, rec in enumerate(log.steps):
        assert agents.admitted[r].tolist() == metrics.scored_agents(run, rec.step, log.relevance).tolist()
        assert standing[r].tolist() == metrics.standing_agents(run, rec.step).tolist()
        run_row = {int(i): a for a, i in enumerate(run.agent_ids.tolist())}
        assert agents.run_rows[r].tolist() == [run_row.get(int(i), -1) for i in rec.agent_ids.tolist()]
        assert agents.prediction_row[r].tolist() == metrics._prediction_rows(rec, run.agent_ids).tolist()
        assert agents.predicted[r].tolist() == np.isin(run.agent_ids, rec.all_predicted_ids).tolist()
        assert agents.fallback[r].tolist() == np.isin(run.agent_ids, rec.all_fallback_ids).tolist()
    assert not standing[-2].any()  # step 0: no step before it, no speed


def test_the_rule_at_many_steps_is_the_rule_step_by_step():
    rng = np.random.default_rng(3)
    xy = rng.uniform(-40, 40, (7, 5, 2))
    valid = rng.random((7, 5)) > 0.2
    ego_xy = rng.uniform(-5, 5, (5, 2))
    ego_valid = np.array([True, True, False, True, True])
    ego_xy[2] = np.nan  # an ego not there: every valid agent is admitted
    for rule in (RelevanceRule(), RelevanceRule(max_distance_m=30.0)):
        got = rule.admits_at_steps(xy, valid, ego_xy, ego_valid)
        for s in range(5):
            assert got[:, s].tolist() == rule.admits(xy[:, s], valid[:, s], ego_xy[s], bool(ego_valid[s])).tolist()
    assert not RelevanceRule(max_distance_m=30.0).admits_at_steps(xy, valid, ego_xy, ego_valid).all()
