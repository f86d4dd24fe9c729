"""False alarms on standing agents (``metrics.standing_false_alarm_rate``, docs/metrics.md).

Hand-built cases in the geometry of ``tests/test_metrics`` (the ego drives +x from x = 0 at step
10, one unit per step; crossers drive +y across x = 20). A standing agent waits below the
ego's path at y = -6, predicted to cross it; whether that is a false alarm follows from the
definition: it is one exactly when the agent's realised future does not cross the plan.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from p4p_sumo.evaluation.metrics import STANDING_SPEED_MPS, get_metric, standing_agents
from p4p_sumo.geometry import make_boxes
from p4p_sumo.scenario import STEP_S
from tests.test_metrics import CURRENT, HALF_PI, CROSS_X, H, T, away_sample, crossing_agent, ego_track, future, \
    log_of, plan_at, run_record, step_record

WAIT_Y = -6.0  # standing below the ego's path (its box spans y -8 .. -4, the ego's -1 .. 1)


def waiting_agent(start_step=None):
    """Stands at y = ``WAIT_Y`` until ``start_step`` (None: for ever), then drives +y at one
    unit per step across the ego's path."""
    steps = np.arange(T)
    y = np.full(T, WAIT_Y) if start_step is None else WAIT_Y + np.maximum(steps - start_step, 0)
    return make_boxes(CROSS_X, y, HALF_PI, 4.0, 2.0)


def crossing_sample(x=CROSS_X, horizon=H):
    """A sample that drives from the waiting spot (at ``x``) across the ego's path."""
    return make_boxes(x, WAIT_Y + np.arange(1, horizon + 1), HALF_PI, 4.0, 2.0)


def _log(agents, ids, samples_at, steps=(CURRENT,), plan_steps=None):
    """``samples_at(horizon)``: the samples of every agent for a plan of that many steps;
    ``plan_steps``: a plan shorter than the rest of the run (default: ``H``)."""
    ego = ego_track()
    run = run_record(ego, agents, ids=ids)
    records = []
    for t in steps:
        plan = plan_at(t) if plan_steps is None else future(ego, t, plan_steps)
        records.append(step_record(t, plan, ids, samples_at(plan.shape[0])))
    return log_of(run, records)


def test_the_threshold_is_the_physics_predictors_parked_speed():
    from p4p_sumo.predictors.physics import PARKED_SPEED_MPS

    assert STANDING_SPEED_MPS == PARKED_SPEED_MPS


def test_standing_is_the_speed_into_the_step_from_the_record():
    still = waiting_agent()
    creeping = still.copy()
    creeping[:, 1] += 0.5 * STANDING_SPEED_MPS * STEP_S * np.arange(T)  # half the threshold
    rolling = still.copy()
    rolling[:, 1] += 2.0 * STANDING_SPEED_MPS * STEP_S * np.arange(T)  # twice the threshold
    appeared = still.copy()
    valid = np.ones((4, T), dtype=bool)
    valid[3, :CURRENT] = False  # no box before step 10: no speed into it
    appeared[:CURRENT] = np.nan
    run = run_record(ego_track(), [still, creeping, rolling, appeared], agent_valid=valid)
    assert standing_agents(run, CURRENT).tolist() == [True, True, False, False]
    assert standing_agents(run, CURRENT + 1).tolist() == [True, True, False, True]


def test_a_standing_agent_predicted_to_cross_that_never_moves_is_a_false_alarm():
    log = _log([waiting_agent()], [1], lambda h: [[crossing_sample(horizon=h)]])
    result = get_metric("standing_false_alarm_rate")(log)
    assert result.valid and result.value == 1.0 and result.count == 1
    assert result.info["false_alarms"] == 1 and result.info["agent_ids"].tolist() == [1]
    assert get_metric("conflict_events")(log).value == 0.0


def test_a_standing_agent_that_starts_and_crosses_is_no_false_alarm():
    # Starts at step 12, its box reaches the ego's path (y > -3) by step 14, within P_10's window.
    log = _log([waiting_agent(start_step=12)], [1], lambda h: [[crossing_sample(horizon=h)]])
    result = get_metric("standing_false_alarm_rate")(log)
    assert result.valid and result.value == 0.0 and result.count == 1 and result.info["false_alarms"] == 0


def test_the_realised_future_is_the_conflict_events_window():
    """With a plan of 10 steps (P_10 covers steps 11..20, the ego's x 1..10), agents waiting at
    x = 5: one that starts at step 14 is on the plan's path from step 18 (in the window), one
    that starts at step 18 only from step 22 (after it, though within the run): the first alarm
    is true, the second false, as the conflict events (same window) say."""
    def at_x5(start_step):
        return make_boxes(5.0, waiting_agent(start_step)[:, 1], HALF_PI, 4.0, 2.0)

    log = _log([at_x5(14), at_x5(18)], [1, 2], lambda h: [[crossing_sample(5.0, h)], [crossing_sample(5.0, h)]],
               plan_steps=10)
    result = get_metric("standing_false_alarm_rate")(log)
    assert result.count == 2 and result.value == pytest.approx(0.5)
    assert result.info["agent_ids"].tolist() == [2]
    assert get_metric("conflict_events")(log).info["agent_ids"].tolist() == [1]


def test_moving_agents_and_agents_without_a_crossing_sample_are_not_counted():
    mover = crossing_agent(-10.0)  # moving at step 10, crosses the plan: a conflict event
    log = _log([mover, waiting_agent()], [1, 2], lambda h: [[future(mover, CURRENT, h)], [away_sample(h)]])
    result = get_metric("standing_false_alarm_rate")(log)
    assert not result.valid and result.count == 0 and result.info["alarms"] == 0
    assert get_metric("recall_top6")(log).value == 1.0


def test_pairs_are_pooled_over_steps_and_fallback_agents_left_out():
    # Agent 1 never moves: a false alarm at steps 10 and 11. Agent 2 (at x = 10) starts at step
    # 12 and crosses: it still stands at step 11, so a true alarm at both steps.
    second_x = CROSS_X - 10.0
    agents = [waiting_agent(), make_boxes(second_x, waiting_agent(start_step=12)[:, 1], HALF_PI, 4.0, 2.0)]
    log = _log(agents, [1, 2], lambda h: [[crossing_sample(horizon=h)], [crossing_sample(second_x, h)]],
               steps=(CURRENT, CURRENT + 1))
    result = get_metric("standing_false_alarm_rate")(log)
    assert result.count == 4 and result.value == pytest.approx(0.5) and result.info["agents"] == 2
    assert sorted(zip(result.info["steps"].tolist(), result.info["agent_ids"].tolist())) == [(10, 1), (11, 1)]
    told = dataclasses.replace(log, steps=tuple(dataclasses.replace(r, fallback_ids=np.array([1])) for r in log.steps))
    result = get_metric("standing_false_alarm_rate")(told)
    assert result.count == 2 and result.value == 0.0


def test_a_closed_loop_run_reports_the_rate_and_its_alarms():
    from p4p_sumo.simulation.options import RunOptions
    from p4p_sumo.simulation.runner import run_scenario_by_id

    out = run_scenario_by_id(None, "f3cda31ca3a51e32", RunOptions(predictor="cv", agents="log", max_steps=6))
    row = out.result.to_json()
    assert "standing_false_alarm_rate" in row and "standing_alarms" in row
    rate, alarms = row["standing_false_alarm_rate"], row["standing_alarms"]
    assert (rate is None) == (alarms == 0)
    assert rate is None or 0.0 <= rate <= 1.0
    assert alarms == get_metric("standing_false_alarm_rate")(out.scenario_log).count
