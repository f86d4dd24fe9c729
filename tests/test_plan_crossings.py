"""The run-wide crossing search (``evaluation.plan_crossings``) gives the metrics, to the bit, what
the per-step any-time tests gave: on hand-made edge cases (steps past a trajectory's end, invalid
and NaN boxes, stopped agents whose boxes repeat, heights apart, unknown and equal, horizons that
are no whole number of blocks, pairs that look at a window of a shared trajectory) and on real
closed-loop runs (the WOMD sample with its standing agents, a bundled scene with p4p, the
generated overpass with two road levels)."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.evaluation import metrics, plan_crossings
from p4p_sumo.evaluation.plan_crossings import first_crossings
from p4p_sumo.geometry import BOX_DIM, trajectories_overlap_any_time
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import run_scenario_by_id


def _trajectories(rng, n: int, steps: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``n`` box trajectories around the origin: straight drives at 0-12 m/s roughly through it,
    some stopping part-way (their boxes repeat to the bit), some steps invalid or NaN, heights
    on two levels with some unknown."""
    start = rng.uniform(-20, 20, (n, 1, 2))
    heading = np.arctan2(-start[..., 1], -start[..., 0]) + rng.normal(0.0, 0.5, (n, 1))
    speed = rng.choice([0.0, 3.0, 8.0, 12.0], (n, 1))
    t = np.arange(steps)[None, :] * 0.1
    stop = rng.integers(0, steps + 1, (n, 1))
    travelled = speed * np.minimum(t, stop * 0.1)
    boxes = np.zeros((n, steps, BOX_DIM))
    boxes[..., 0] = start[..., 0] + travelled * np.cos(heading)
    boxes[..., 1] = start[..., 1] + travelled * np.sin(heading)
    boxes[..., 2] = heading
    boxes[..., 3] = rng.uniform(3.5, 6.0, (n, 1))
    boxes[..., 4] = rng.uniform(1.6, 2.2, (n, 1))
    valid = rng.random((n, steps)) > 0.1
    boxes[rng.random((n, steps)) < 0.02] = np.nan
    z = np.where(rng.random((n, 1)) < 0.3, 6.0, 0.5) + np.zeros((n, steps))
    z[rng.random((n, steps)) < 0.05] = np.nan
    return boxes, valid, z


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("with_heights", [False, True])
def test_first_crossings_are_the_any_time_tests(seed, with_heights):
    rng = np.random.default_rng(seed)
    plans, plan_valid, plan_z = _trajectories(rng, 4, 80)
    boxes, valid, z = _trajectories(rng, 60, 91)  # 91 steps: no whole number of 8-step blocks
    plan_of = rng.integers(0, 4, 60)
    got = first_crossings(plans, plan_valid, plan_z if with_heights else None, boxes, valid,
                          z if with_heights else None, plan_of)
    assert got.overlap.sum() >= 10 and (~got.overlap).sum() >= 10
    for n in range(60):
        want = trajectories_overlap_any_time(plans[plan_of[n]], boxes[n], plan_valid[plan_of[n]], valid[n],
                                             z_a=plan_z[plan_of[n]] if with_heights else None,
                                             z_b=z[n] if with_heights else None)
        assert (got.overlap[n], got.first_step_a[n], got.first_step_b[n]) == (
            bool(want.overlap), int(want.first_step_a), int(want.first_step_b)), n


@pytest.mark.parametrize("seed", [3, 4])
def test_windows_of_shared_trajectories_are_the_windowed_any_time_tests(seed):
    """Pairs that look at a window of a run-long trajectory (the realised futures) and at some of
    the plan's steps: the any-time test of the plan and the window, including windows that
    begin on a stopped agent's repeated box and windows past the trajectory's end."""
    rng = np.random.default_rng(seed)
    plans, plan_valid, plan_z = _trajectories(rng, 5, 80)
    boxes, valid, z = _trajectories(rng, 12, 91)
    pairs = 200
    plan_of, traj_of = rng.integers(0, 5, pairs), rng.integers(0, 12, pairs)
    lo = rng.integers(0, 95, pairs)
    hi = lo + rng.integers(0, 80, pairs)
    steps_b = (np.arange(91) >= lo[:, None]) & (np.arange(91) <= hi[:, None])
    steps_a = rng.random((pairs, 80)) > 0.2
    got = first_crossings(plans, plan_valid, plan_z, boxes, valid, z, plan_of, traj_of, steps_a, steps_b)
    assert got.overlap.sum() >= 10
    for n in range(pairs):
        p, a = plan_of[n], traj_of[n]
        want = trajectories_overlap_any_time(plans[p], boxes[a], plan_valid[p] & steps_a[n], valid[a] & steps_b[n],
                                             z_a=plan_z[p], z_b=z[a])
        assert (got.overlap[n], got.first_step_a[n], got.first_step_b[n]) == (
            bool(want.overlap), int(want.first_step_a), int(want.first_step_b)), n


def test_no_pairs_and_no_steps():
    plans, valid = np.zeros((2, 80, BOX_DIM)), np.zeros((2, 80), dtype=bool)
    none = first_crossings(plans, valid, None, plans, valid, None, np.zeros(0, dtype=np.int64))
    assert none.overlap.shape == (0,)
    invalid = first_crossings(plans, valid, None, plans, valid, None, np.array([0, 1]))
    assert not invalid.overlap.any() and (invalid.first_step_a == -1).all()


def _per_step_events(log: metrics.ScenarioLog) -> metrics.ConflictEvents:
    """The conflict events as the metrics found them step by step: ``_events_at_step``'s two
    any-time tests, then ``sample_conflicts`` of the event agents' samples."""
    num_samples = max(metrics.TOP_K_VALUES + (metrics.RELATION_TOP_K,))
    parts = []
    for rec in log.steps:
        out = metrics._events_at_step(log.run, rec, num_samples, log.relevance)
        rows = metrics._prediction_rows(rec, out["agent_id"])
        has = rows >= 0
        if has.any():
            hits, pred = metrics.sample_conflicts(rec, rows[has], num_samples)
            k = hits.shape[1]
            out["sample_hits"][has, :k] = hits
            out["sample_agent_first"][has, :k] = np.where(pred.overlap, rec.step + 1 + pred.first_step_b, -1)
            out["sample_plan_first"][has, :k] = np.where(pred.overlap, rec.step + 1 + pred.first_step_a, -1)
            if rec.relations is not None:
                out["predicted_relation"][has] = rec.relations[rows[has]]
        parts.append(out)
    return metrics.ConflictEvents(**{k: np.concatenate([p[k] for p in parts])
                                     for k in metrics.ConflictEvents.__dataclass_fields__})


def _per_step_alarms(log: metrics.ScenarioLog) -> list[tuple[int, int]]:
    run_row = {int(i): r for r, i in enumerate(log.run.agent_ids.tolist())}
    alarms = []
    for rec in log.steps:
        standing = metrics.scored_agents(log.run, rec.step, log.relevance) & metrics.standing_agents(log.run, rec.step)
        rows = [r for r, i in enumerate(rec.agent_ids.tolist())
                if i in run_row and standing[run_row[i]] and i not in set(rec.all_fallback_ids.tolist())]
        if rows:
            hits, _ = metrics.sample_conflicts(rec, np.array(rows), metrics.ALARM_TOP_K)
            alarms += [(rec.step, int(rec.agent_ids[r])) for r, hit in zip(rows, hits.any(axis=1)) if hit]
    return alarms


def _assert_as_per_step(log: metrics.ScenarioLog, min_events: int) -> None:
    fresh = metrics.ScenarioLog(log.run, log.steps, log.scenario_id, log.relevance)
    got, want = metrics.conflict_events(fresh), _per_step_events(fresh)
    assert got.num_events >= min_events
    for name in metrics.ConflictEvents.__dataclass_fields__:
        a, b = getattr(got, name), getattr(want, name)
        assert a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes(), name
    alarms = metrics.standing_alarms(fresh)
    assert list(zip(alarms.step.tolist(), alarms.agent_id.tolist())) == _per_step_alarms(fresh)


def test_the_womd_sample_run_gives_the_per_step_events(womd_sample_path):
    """Real WOMD: agents that stop early and stand (their windows begin on repeated boxes)."""
    out = run_scenario_by_id([str(womd_sample_path)], None, RunOptions(predictor="p4p", max_steps=25))
    _assert_as_per_step(out.scenario_log, min_events=20)
    assert len(metrics.standing_alarms(out.scenario_log).step) > 0


def test_a_bundled_run_gives_the_per_step_events():
    out = run_scenario_by_id(None, None, RunOptions(predictor="p4p", max_steps=20))
    _assert_as_per_step(out.scenario_log, min_events=20)


def test_a_two_level_run_gives_the_per_step_events():
    """The overpass: the ego on the bridge, a car under it (heights on the plan, the samples and
    the realised boxes); the boxes meet in plan view, and only the heights tell them apart."""
    from tests.test_heights_loop import _overpass_run
    from p4p_sumo.simulation.closed_loop import run_closed_loop

    for speed_mps in (0.0, 6.0):
        scenario, network = _overpass_run(speed_mps)
        out = run_closed_loop(scenario, network, RunOptions(agents="log", ego_track_id=100, max_steps=30,
                                                            predictor="cv"))
        log = out.scenario_log
        assert log.run.agent_z_m is not None and log.steps[0].ego_plan_z_m is not None
        _assert_as_per_step(log, min_events=0)


def test_the_searches_in_small_groups_give_the_same_answers(monkeypatch):
    """For a worker's memory, ``sample_conflicts_of_run`` searches the records in groups of at
    most ``SAMPLE_ROWS_PER_SEARCH`` sample rows, and ``first_crossings`` sweeps at most
    ``PAIRS_PER_SEARCH`` pairs at a time: with groups far smaller than a record's rows, the events
    and alarms are unchanged."""
    out = run_scenario_by_id(None, None, RunOptions(predictor="p4p", max_steps=20))
    groups = []
    real_group_search = metrics._sample_conflicts_of_records

    def recording_group_search(steps, rows, used, answers):
        groups.append(sum(samples.distinct.size for _, samples in used) if len(used) > 1 else 0)
        return real_group_search(steps, rows, used, answers)

    monkeypatch.setattr(metrics, "_sample_conflicts_of_records", recording_group_search)
    monkeypatch.setattr(metrics, "SAMPLE_ROWS_PER_SEARCH", 7)
    monkeypatch.setattr(plan_crossings, "PAIRS_PER_SEARCH", 5)
    _assert_as_per_step(out.scenario_log, min_events=20)
    assert len(groups) > 10  # many searches, not one
    assert max(groups) <= 7  # a group of several records stays within the bound


def test_pairs_that_want_no_first_trajectory_step_keep_the_rest():
    """``first_b_of``: pairs left out answer -1 for the trajectory's first step and the any-time
    test's overlap and plan step as ever; the others answer all three."""
    rng = np.random.default_rng(5)
    plans, plan_valid, plan_z = _trajectories(rng, 3, 80)
    boxes, valid, z = _trajectories(rng, 120, 80)
    plan_of = rng.integers(0, 3, 120)
    wanted = rng.random(120) < 0.5
    every = first_crossings(plans, plan_valid, plan_z, boxes, valid, z, plan_of)
    some = first_crossings(plans, plan_valid, plan_z, boxes, valid, z, plan_of, first_b_of=wanted)
    assert (every.overlap & ~wanted).sum() >= 5 and (every.overlap & wanted).sum() >= 5
    assert np.array_equal(some.overlap, every.overlap) and np.array_equal(some.first_step_a, every.first_step_a)
    assert np.array_equal(some.first_step_b, np.where(wanted, every.first_step_b, -1))


def test_repeated_samples_are_searched_once_with_the_same_answers():
    """A standing agent's samples are often one box trajectory six times over (p4p, cv): the run
    search tests each distinct sample row of a record once and gives every copy its answer; the
    answers are ``sample_conflicts``' of each row alone."""
    out = run_scenario_by_id(None, None, RunOptions(predictor="p4p", max_steps=20))
    log = out.scenario_log
    rows = [np.arange(rec.agent_ids.size) for rec in log.steps]
    k = metrics.ALARM_TOP_K
    copies = sum(rows[r].size * min(k, rec.predictions.shape[1])
                 - metrics._record_samples(rec, rows[r], min(k, rec.predictions.shape[1]), None).distinct.size
                 for r, rec in enumerate(log.steps))
    assert copies > 100  # the bundled scene's standing agents
    for rec, (hits, found) in zip(log.steps, metrics.sample_conflicts_of_run(log.steps, rows, k)):
        want_hits, want = metrics.sample_conflicts(rec, None, k)
        assert np.array_equal(hits, want_hits)
        for name in ("overlap", "first_step_a", "first_step_b"):
            assert np.array_equal(getattr(found, name), getattr(want, name)), name


def test_a_queue_on_the_plan_lane_is_decided_by_a_few_exact_tests(monkeypatch):
    """A plan that runs into a queue of cars ahead on its lane (a busy WOMD approach: each car
    touches the plan at dozens of step pairs): the search asks the exact test first at each
    pair's first candidate step, which decides it, and its second sweep asks nothing where the
    first's hit is at the car's first step; the answers are the any-time tests'. (Before, every
    surviving step pair of a 4-step group was tested: 240 exact tests in 9 batches here.)"""
    def line(x0_m: float, speed_mps: float, stop_step: int | None = None) -> np.ndarray:
        t = np.arange(80) * 0.1 if stop_step is None else np.minimum(np.arange(80), stop_step) * 0.1
        boxes = np.zeros((80, BOX_DIM))
        boxes[:, 0], boxes[:, 3], boxes[:, 4] = x0_m + speed_mps * t, 4.5, 1.9
        return boxes

    plan = line(0.0, 12.0)[None]
    cars = np.stack([line(15.0 + 9.0 * k, 6.0, stop_step=20 + 10 * k) for k in range(6)])
    asked = []
    exact_test = plan_crossings.boxes_overlap

    def counting(a, b, tolerance_m):
        asked.append(a.shape[0])
        return exact_test(a, b, tolerance_m)

    monkeypatch.setattr(plan_crossings, "boxes_overlap", counting)
    every = np.ones((6, 80), dtype=bool)
    got = first_crossings(plan, every[:1], None, cars, every, None, np.zeros(6, dtype=np.int64))
    for n in range(6):
        want = trajectories_overlap_any_time(plan[0], cars[n], every[0], every[n])
        assert (got.overlap[n], got.first_step_a[n], got.first_step_b[n]) == (
            bool(want.overlap), int(want.first_step_a), int(want.first_step_b)), n
    assert got.overlap.all() and (got.first_step_b == 0).all()
    assert sum(asked) <= 2 * len(cars)  # one step pair decides each car, two at most
    assert len(asked) <= 3  # batches: the first sweep's rounds, none for the second


def test_pairs_that_stop_together_keep_whether_any_crosses():
    """``stop_with``: pairs sharing a value stop once one of them crosses (an alarm reads only
    whether any of an agent's top-6 samples crosses P_t): per value, "any crosses" is the full
    search's; a crossing reported is a real one, with its plan step; pairs of their own values
    answer as ever."""
    rng = np.random.default_rng(6)
    plans, plan_valid, plan_z = _trajectories(rng, 3, 80)
    boxes, valid, z = _trajectories(rng, 240, 80)
    plan_of = rng.integers(0, 3, 240)
    stop_with = np.where(np.arange(240) < 180, np.arange(240) // 6, 1000 + np.arange(240))
    every = first_crossings(plans, plan_valid, plan_z, boxes, valid, z, plan_of, first_b_of=np.zeros(240, dtype=bool))
    some = first_crossings(plans, plan_valid, plan_z, boxes, valid, z, plan_of, first_b_of=np.zeros(240, dtype=bool),
                           stop_with=stop_with)
    groups = np.arange(30)
    crossing_in = np.array([every.overlap[stop_with == g].sum() for g in groups])
    assert (crossing_in >= 2).sum() >= 5  # groups where the others could stop
    assert np.array_equal([some.overlap[stop_with == g].any() for g in groups], crossing_in > 0)
    assert not (some.overlap & ~every.overlap).any()
    assert np.array_equal(some.first_step_a[some.overlap], every.first_step_a[some.overlap])
    assert some.overlap.sum() < every.overlap.sum()  # some did stop
    own = np.arange(240) >= 180
    for name in ("overlap", "first_step_a", "first_step_b"):
        assert np.array_equal(getattr(some, name)[own], getattr(every, name)[own]), name


def test_a_tnt_run_gives_the_per_step_alarms():
    """TNT predicts standing agents moving (six different samples, several crossing P_t): the
    alarm-only rows stop at their first crossing sample, and the alarms and events are still the
    per-step tests'."""
    out = run_scenario_by_id(None, None, RunOptions(predictor="tnt", max_steps=12))
    log = out.scenario_log
    _assert_as_per_step(log, min_events=5)
    samples = metrics.scored_samples(log)
    events = metrics._realised_event_parts(log)
    alarm_only = [~np.isin(rows, metrics._prediction_rows(rec, part["agent_id"]))
                  for rec, part, rows in zip(log.steps, events, samples.rows)]
    every = metrics.sample_conflicts_of_run(log.steps, samples.rows, metrics.ALARM_TOP_K)
    stopped = sum(int(hits[only].sum()) for (hits, _), only in zip(samples.answers, alarm_only))
    crossing = sum(int(hits[only].sum()) for (hits, _), only in zip(every, alarm_only))
    assert stopped < crossing  # rows with several crossing samples stopped at the first
    for (hits, _), (all_hits, _) in zip(samples.answers, every):
        assert np.array_equal(hits.any(axis=1), all_hits.any(axis=1))
