"""The parts of ``compare`` that need no simulation: pooling and bootstrap of the tables, the
results store and its resume rule, job naming. (End-to-end batches: test_compare.py.)"""

from __future__ import annotations

import json

import numpy as np
import pytest

from p4p_sumo.errors import InputError
from p4p_sumo.evaluation import metrics as metric_lib
from p4p_sumo.batch.jobs import BatchSettings, Job, RunKey, fcd_file_name, make_jobs
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.batch.local_pool import death_reason
from p4p_sumo.batch.results import ResultStore, runs_to_do
from p4p_sumo.batch.worker import ROW_METRICS, failed_row
from p4p_sumo.report import tables
from p4p_sumo.report.bootstrap import ratio_interval, resample_indices


def _row(sid, predictor, *, recall=(1.0, 1), collision=0.0, progress=10.0, seed=0):
    """A minimal ok row: recall_top1/top6 = value with `count` events."""
    value, events = recall
    metrics = {name: {"value": 1.0, "valid": True, "count": 3} for name in ROW_METRICS}
    for name in ("recall_top1", "recall_top6", "relation_accuracy"):
        metrics[name] = {"value": value if events else None, "valid": bool(events), "count": events}
    metrics["collision"] = {"value": collision, "valid": True, "count": 1}
    metrics["progress_m"] = {"value": progress, "valid": True, "count": 1}
    metrics["stuck"] = {"value": 0.0, "valid": True, "count": 1}
    return {"status": "ok", "reason": None, "scenario_id": sid, "predictor": predictor, "seed": seed,
            "progress_m": progress, "collision": bool(collision), "recall_top6": value if events else None,
            "metrics": metrics}


def _latest(rows):
    return {RunKey.from_row(r): r for r in rows}


def test_recall_pools_over_events_and_rates_over_runs():
    # Scenario a: 1 event, missed; b: 9 events, all recalled -> 90% over events (not 50%).
    rows = [_row("a", "cv", recall=(0.0, 1), collision=1.0, progress=4.0),
            _row("b", "cv", recall=(1.0, 9), progress=20.0),
            _row("c", "cv", recall=(0.0, 0), progress=30.0)]  # no event: recall undefined there
    c = tables.compare(_latest(rows), ["a", "b", "c"], ["cv"], [0], resamples=200)
    est = c.predictors[0].estimates
    assert est["recall_top1"].value == pytest.approx(0.9)
    assert est["recall_top1"].weight == 10 and est["recall_top1"].scenarios == 2
    assert est["collision"].value == pytest.approx(1 / 3)
    assert est["progress_m"].value == pytest.approx(18.0)
    # Exactly metrics.aggregate's pooling.
    def result(m):
        return metric_lib.MetricResult(float("nan") if m["value"] is None else m["value"], m["valid"], m["count"])

    results = [result(r["metrics"]["recall_top1"]) for r in rows]
    assert est["recall_top1"].value == pytest.approx(metric_lib.aggregate(results).value)
    assert est["progress_m"].low <= est["progress_m"].value <= est["progress_m"].high


def test_tables_use_only_scenarios_every_predictor_finished():
    rows = [_row("a", "cv"), _row("a", "p4p"), _row("b", "cv"),
            failed_row(RunKey("b", "p4p", 0), "worker process crashed: killed by SIGSEGV")]
    c = tables.compare(_latest(rows), ["a", "b", "z"], ["cv", "p4p"], [0], resamples=50)
    assert c.scenario_ids == ("a",)
    excluded = dict(c.excluded)
    assert "SIGSEGV" in excluded["b"] and "not run" in excluded["z"]
    assert c.missing_runs == 2 and len(c.failures) == 1
    cv, p4p = c.predictors
    assert (cv.runs_ok, cv.runs_failed, p4p.runs_ok, p4p.runs_failed) == (2, 0, 1, 1)
    md = tables.to_markdown(c)
    assert "Table II" in md and "Table III" in md and "SIGSEGV" in md and "have no result yet" in md
    lines = tables.to_csv(c).splitlines()
    assert lines[0].startswith("predictor,label,scenarios,runs_ok,runs_failed,min_fde_m,min_fde_m_low")
    assert len(lines) == 3 and lines[1].startswith("cv,cv,1,2,0,")


def test_bootstrap_is_seeded_paired_and_brackets_the_estimate():
    rng = np.random.default_rng(1)
    num, den = rng.uniform(0, 5, 40), rng.uniform(1, 6, 40)
    idx = resample_indices(40, 500, seed=7)
    a, b = ratio_interval(num, den, idx), ratio_interval(num, den, resample_indices(40, 500, seed=7))
    assert a == b
    assert a.low < a.value < a.high
    assert a.value == pytest.approx(num.sum() / den.sum())
    assert ratio_interval(num, den, resample_indices(40, 500, seed=8)) != a
    empty = ratio_interval(np.zeros(3), np.zeros(3), resample_indices(3, 10))
    assert np.isnan(empty.value)


TORN = '{"status": "ok", "scenario_id": "b", "pred'


def _store_with_a_torn_line(tmp_path) -> ResultStore:
    """Rows a and c, and between them the start of row b, cut where a kill stopped its write."""
    store = ResultStore(tmp_path)
    store.append(_row("a", "cv"))
    with open(store.results_path, "a") as fh:
        fh.write(TORN)
    store.append(_row("c", "cv"))
    return store


def test_store_skips_a_torn_line_and_appends_on_a_fresh_one(tmp_path):
    store = _store_with_a_torn_line(tmp_path)
    rows = store.read_rows()
    assert [r["scenario_id"] for r in rows] == ["a", "c"] and store.torn_lines == 1


def test_resume_rule_skips_ok_rows_and_retries_failed_ones(tmp_path):
    store = ResultStore(tmp_path)
    jobs = make_jobs(["a", "b", "c"], ["cv"], [0])
    store.append(_row("a", "cv"))
    store.append(failed_row(RunKey("b", "cv", 0), "timeout: no result after 5 s"))
    latest = store.latest()
    assert [j.key.scenario_id for j in runs_to_do(jobs, latest)] == ["b", "c"]
    assert [j.key.scenario_id for j in runs_to_do(jobs, latest, retry_failed=False)] == ["c"]
    store.append(_row("b", "cv"))  # the retry succeeded: the latest row wins
    assert store.latest()[RunKey("b", "cv", 0)]["status"] == "ok"
    assert len(store.read_rows()) == 3  # the old failure stays as history


def test_settings_mismatch_is_refused(tmp_path):
    base = BatchSettings(data=("x",), options=RunOptions(agents="log"))
    ResultStore(tmp_path).check_settings(base.fingerprint())
    ResultStore(tmp_path).check_settings(BatchSettings(data=("elsewhere",), options=RunOptions(agents="log")).fingerprint())
    with pytest.raises(InputError, match=r"other settings \(max_steps: null there, 5 now\)"):
        ResultStore(tmp_path).check_settings(BatchSettings(data=("x",), options=RunOptions(agents="log", max_steps=5)).fingerprint())
    assert json.loads((tmp_path / "settings.json").read_text())["agents"] == "log"


def test_jobs_are_scenario_major_and_fcd_names_are_safe(tmp_path):
    jobs = make_jobs(["s1", "s2"], ["cv", "pkg.mod:My Pred"], [0, 1], fcd_dir=tmp_path)
    assert [(j.key.scenario_id, j.key.seed, j.key.predictor) for j in jobs[:4]] == [
        ("s1", 0, "cv"), ("s1", 0, "pkg.mod:My Pred"), ("s1", 1, "cv"), ("s1", 1, "pkg.mod:My Pred")]
    assert fcd_file_name(RunKey("s1", "pkg.mod:My Pred", 1)) == "s1__pkg.mod_My_Pred__seed1.fcd.xml"
    assert len({j.fcd_file for j in jobs}) == len(jobs)
    assert isinstance(jobs[0], Job) and jobs[0].fcd_file.startswith(str(tmp_path))


def test_death_reasons_name_the_signal_or_exit_code():
    assert death_reason(-11) == "worker process crashed: killed by SIGSEGV"
    assert death_reason(-9) == "worker process crashed: killed by SIGKILL"
    assert "exited with code 3" in death_reason(3)
    assert failed_row(RunKey("a", "cv", 0), "two\nlines")["reason"] == "two lines"


def test_table_iii_rates_at_fault_collisions_and_shows_the_others():
    """Three runs: one rear-ended (not at fault), one with a box appearing on the ego (data), one
    clean: Table III's collision rate is 0%, the others stand beside it, the raw fact is 2 of 3."""
    rows = [_row("a", "cv", collision=1.0), _row("b", "cv", collision=1.0), _row("c", "cv")]
    for row, kind in zip(rows, ("not_at_fault", "data", None)):
        for name in ("at_fault_collision", "not_at_fault_collision", "data_collision"):
            row["metrics"][name] = {"value": float(name == f"{kind}_collision"), "valid": True, "count": 1}
    old = _row("d", "cv")  # written before the kinds existed: their rates leave it out
    for name in ("at_fault_collision", "not_at_fault_collision", "data_collision"):
        del old["metrics"][name]
    c = tables.compare(_latest(rows + [old]), ["a", "b", "c", "d"], ["cv"], [0], resamples=50)
    est = c.predictors[0].estimates
    assert est["at_fault_collision"].value == 0.0 and est["at_fault_collision"].weight == 3
    assert est["not_at_fault_collision"].value == pytest.approx(1 / 3)
    assert est["data_collision"].value == pytest.approx(1 / 3)
    assert est["collision"].value == pytest.approx(2 / 4)
    md = tables.to_markdown(c)
    table_iii = md[md.index("## Table III"):]
    header = table_iii.splitlines()[2]
    assert header.index("collision (at fault)") < header.index("not at fault") < header.index("data")


def test_repair_moves_a_torn_line_out_once_and_keeps_it(tmp_path):
    store = _store_with_a_torn_line(tmp_path)
    assert store.repair() == 1
    assert [r["scenario_id"] for r in store.read_rows()] == ["a", "c"] and store.torn_lines == 0
    assert (tmp_path / "results.torn.jsonl").read_text() == TORN + "\n"
    assert store.repair() == 0  # repaired once: a rerun has nothing to report
    store.append(_row("d", "cv"))
    assert [r["scenario_id"] for r in store.read_rows()] == ["a", "c", "d"]


def test_table_ii_counts_what_each_predictor_left_to_a_fallback():
    """Two runs of tnt left 3 + 4 conflict events and 1 + 2 agents to a fallback: Table II shows
    their sums; cv left none; rows written before the count existed show n/a."""
    rows = [_row("a", "cv"), _row("b", "cv"), _row("a", "tnt"), _row("b", "tnt"), _row("a", "old"), _row("b", "old")]
    for row, (events, agents) in zip(rows[:4], ((0, 0), (0, 0), (3, 1), (4, 2))):
        row.update(fallback_events=events, fallback_agents=agents)
    rows[5].update(fallback_events=1, fallback_agents=1)  # rows[4] lacks them
    c = tables.compare(_latest(rows), ["a", "b"], ["cv", "tnt", "old"], [0], resamples=20)
    assert [p.fallback for p in c.predictors] == [{"fallback_events": 0, "fallback_agents": 0},
                                                  {"fallback_events": 7, "fallback_agents": 3},
                                                  {"fallback_events": None, "fallback_agents": None}]
    md = tables.to_markdown(c)
    table_ii = md[md.index("## Table II"):md.index("## Table III")]
    assert "fallback events / agents" in table_ii.splitlines()[2]
    assert [line.rsplit("|", 2)[-2].strip() for line in table_ii.splitlines()[4:7]] == ["0 / 0", "7 / 3", "n/a / n/a"]
    lines = tables.to_csv(c).splitlines()
    assert lines[0].endswith(",fallback_events,fallback_agents") and lines[2].endswith(",7,3")
    assert tables.to_json(c)["predictors"][1]["fallback"] == {"fallback_events": 7, "fallback_agents": 3}


def test_runs_table_shows_how_many_agents_left_their_logs():
    rows = []
    for k, reacted in enumerate((0, 3, 1, 0)):
        row = _row(f"s{k}", "cv")
        row["realism_agents_reacted"] = reacted
        rows.append(row)
    c = tables.compare(_latest(rows), [f"s{k}" for k in range(4)], ["cv"], [0], resamples=50)
    assert c.predictors[0].agents_left_log == (1.0, 0.5)  # (0 + 3 + 1 + 0) / 4 per run; 2 of 4 runs
    assert "| cv | 4 | 0 | 1.00 | 50% |" in tables.to_markdown(c)
    assert tables.to_json(c)["predictors"][0]["agents_left_log"] == {"mean_per_run": 1.0, "share_of_runs": 0.5}
    del rows[0]["realism_agents_reacted"]  # a row written before the figure existed
    assert tables.compare(_latest(rows), [f"s{k}" for k in range(4)], ["cv"], [0], resamples=50).predictors[0].agents_left_log is None


def _serve_after_owner_died(conn_pair):
    from p4p_sumo.batch.worker import serve

    serve(conn_pair)


def test_a_worker_whose_batch_owner_died_ends_quietly(capfd):
    """Killing `compare` with SIGTERM left its workers printing BrokenPipeError tracebacks into the
    log; a worker that finds the pipe broken now just ends."""
    import multiprocessing

    ctx = multiprocessing.get_context("spawn")
    owner, worker_end = ctx.Pipe()
    job = make_jobs(["f3cda31ca3a51e32"], ["cv"], [0])[0]
    owner.send((BatchSettings(data=()), job))  # the job is queued ...
    proc = ctx.Process(target=_serve_after_owner_died, args=(worker_end,))
    proc.start()
    owner.close()  # ... and the owner dies before the worker answers
    worker_end.close()
    proc.join(60)
    assert proc.exitcode == 0
    assert "Traceback" not in capfd.readouterr().err


def test_table_ii_shows_standing_false_alarms_pooled_over_alarms_beside_recall():
    """Runs with 1 of 4 and 2 of 2 standing alarms false: 3 / 6 = 50% over alarms (not the mean
    of 25% and 100% over runs), with the 6 alarms counted beside it; a run without alarms
    (invalid) adds nothing; a predictor whose rows predate the metric shows n/a."""
    rows = [_row("a", "tnt"), _row("b", "tnt"), _row("c", "tnt"), _row("a", "old"), _row("b", "old"), _row("c", "old")]
    for row, metric in zip(rows[:3], ({"value": 0.25, "valid": True, "count": 4},
                                      {"value": 1.0, "valid": True, "count": 2},
                                      {"value": None, "valid": False, "count": 0})):
        row["metrics"]["standing_false_alarm_rate"] = metric
    for row in rows[3:]:
        del row["metrics"]["standing_false_alarm_rate"]
    c = tables.compare(_latest(rows), ["a", "b", "c"], ["tnt", "old"], [0], resamples=20)
    est = c.predictors[0].estimates["standing_false_alarm_rate"]
    assert est.value == pytest.approx(0.5) and est.weight == 6 and est.scenarios == 2
    md = tables.to_markdown(c)
    table_ii = md[md.index("## Table II"):md.index("## Table III")].splitlines()
    header = [h.strip() for h in table_ii[2].split("|")[1:-1]]
    assert header.index("standing false alarms") == header.index("recall top-6") + 1
    cells = [[x.strip() for x in line.split("|")[1:-1]] for line in table_ii[4:6]]
    column, count = header.index("standing false alarms"), header.index("standing alarms")
    assert cells[0][column].startswith("50.00%") and cells[0][count] == "6"
    assert cells[1][column] == "n/a" and cells[1][count] == "0"


def test_plots_drawn_in_a_forked_child_are_the_bytes_of_drawing_both_here(tmp_path, monkeypatch):
    from p4p_sumo.report import plots

    rows = [_row(sid, p, recall=(r, 2), collision=c, progress=g) for sid, r, c, g in
            (("a", 0.5, 0.0, 12.0), ("b", 1.0, 1.0, 3.0), ("c", 0.0, 0.0, 30.0)) for p in ("cv", "p4p")]
    latest = _latest(rows)
    c = tables.compare(latest, ["a", "b", "c"], ["cv", "p4p"], [0], resamples=50)
    here = tmp_path / "here"
    here.mkdir()
    plots.plot_metrics(c, here / "m.png")
    plots.plot_per_scenario(c, latest, here / "p.png")

    forks = []
    real_fork = plots.os.fork
    monkeypatch.setattr(plots.os, "fork", lambda: forks.append(1) or real_fork())
    plots.plot_comparison(c, latest, tmp_path / "m.png", tmp_path / "p.png")
    assert forks, "one thread on POSIX: the per-scenario plot is drawn in a child"
    assert (tmp_path / "m.png").read_bytes() == (here / "m.png").read_bytes()
    assert (tmp_path / "p.png").read_bytes() == (here / "p.png").read_bytes()

    # A child that fails (here: a per-scenario plot that cannot be written by the child, as the
    # file's directory is missing until the parent makes it) leaves the plot to this process.
    missing = tmp_path / "later"
    real_plot = plots.plot_per_scenario

    def plot_once_the_directory_exists(c_, latest_, path):
        if plots.os.getpid() == parent:
            path.parent.mkdir(exist_ok=True)
        real_plot(c_, latest_, path)

    parent = plots.os.getpid()
    monkeypatch.setattr(plots, "plot_per_scenario", plot_once_the_directory_exists)
    plots.plot_comparison(c, latest, tmp_path / "m2.png", missing / "p.png")
    assert (missing / "p.png").read_bytes() == (here / "p.png").read_bytes()

    # More than one thread running: no fork, the same files.
    forks.clear()
    monkeypatch.setattr(plots.threading, "active_count", lambda: 2)
    plots.plot_comparison(c, latest, tmp_path / "m3.png", tmp_path / "p3.png")
    assert not forks
    assert (tmp_path / "p3.png").read_bytes() == (here / "p.png").read_bytes()
