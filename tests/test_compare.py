"""``p4p-sumo compare`` end to end: real closed-loop runs in worker processes on the bundled
scenarios (short runs: --max-steps), resume, crashes and timeouts of workers, Ray.

Predictors that misbehave on one scenario come from tests/crashing_predictor.py, loaded as
``tests.crashing_predictor:ClassName`` like any user predictor.
"""

from __future__ import annotations

import json
import multiprocessing
from pathlib import Path

import pytest

from p4p_sumo.cli import main
from tests.conftest import bundled_scenario_count
from tests.crashing_predictor import TARGET_SCENARIO

BUNDLED_PREDICTORS = ("cv", "p4p-norelation", "p4p")
CRASHERS = {
    "tests.crashing_predictor:SigkillPredictor": "worker process crashed: killed by SIGKILL",
    "tests.crashing_predictor:ExitPredictor": "worker process exited with code 3 without a result",
    "tests.crashing_predictor:RaisingPredictor": "RuntimeError: deliberate test failure",
    "tests.crashing_predictor:HangingPredictor": "timeout: no result after 4 s (worker killed)",
}
QUICK = ["--agents", "log", "--max-steps", "3", "--no-progress", "--bootstrap", "100"]
TIMING_FIELDS = {"ms_per_step", "wall_s", "worker_pid", "fcd_file"}


def _rows(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]


def _compare(out: Path, predictors, *extra: str) -> int:
    return main(["compare", "--predictors", ",".join(predictors), "--out", str(out), *QUICK, *extra])


@pytest.fixture(scope="module")
def bundled_batch(tmp_path_factory):
    """cv, p4p-norelation, p4p on every bundled scenario with 2 workers (the issue's case)."""
    out = tmp_path_factory.mktemp("compare-bundled")
    rc = _compare(out / "out", BUNDLED_PREDICTORS, "--workers", "2", "--fcd-dir", str(out / "fcd"))
    assert rc == 0
    return out


def test_bundled_compare_writes_a_row_per_run_reports_and_resumes(bundled_batch, capsys):
    out = bundled_batch / "out"
    rows = _rows(out)
    keys = {(r["scenario_id"], r["predictor"], r["seed"]) for r in rows}
    assert len(rows) == len(keys) == bundled_scenario_count() * len(BUNDLED_PREDICTORS)
    assert all(r["status"] == "ok" and r["reason"] is None and r["steps"] == 3 for r in rows)
    assert {r["predictor"] for r in rows} == set(BUNDLED_PREDICTORS)
    for name in ("summary.md", "summary.csv", "per_scenario.csv", "settings.json"):
        assert (out / name).is_file(), name
    for name in ("metrics.png", "per_scenario.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
    summary = (out / "summary.md").read_text()
    assert "## Table II: prediction" in summary and "## Table III: planning" in summary
    assert summary.startswith(f"# Predictor comparison\n\n{bundled_scenario_count()} scenarios")
    csv_lines = (out / "summary.csv").read_text().splitlines()
    assert [line.split(",")[0] for line in csv_lines[1:]] == list(BUNDLED_PREDICTORS)
    assert len((out / "per_scenario.csv").read_text().splitlines()) == 1 + len(rows)
    fcd = sorted(p.name for p in (bundled_batch / "fcd").iterdir())
    assert len(fcd) == len(rows) and "f3cda31ca3a51e32__p4p-norelation__seed0.fcd.xml" in fcd
    assert all(Path(r["fcd_file"]).is_file() for r in rows)

    capsys.readouterr()
    assert _compare(out, BUNDLED_PREDICTORS, "--workers", "2") == 0
    assert f"{len(rows)} already in" in capsys.readouterr().err
    assert len(_rows(out)) == len(rows)  # nothing ran again


def test_results_do_not_depend_on_the_number_of_workers(bundled_batch, tmp_path):
    scenarios = "ef2f90cc893e8e51,f76dab77bd3fedad"
    assert _compare(tmp_path, ("cv", "p4p-norelation"), "--workers", "1", "--scenarios", scenarios) == 0
    mine = {(r["scenario_id"], r["predictor"]): r for r in _rows(tmp_path)}
    theirs = {(r["scenario_id"], r["predictor"]): r for r in _rows(bundled_batch / "out")}
    assert len(mine) == 4
    # the busier scene (46 tracks, listed second) runs first, each scene's runs together; the
    # reports keep the --scenarios order
    assert [r["scenario_id"] for r in _rows(tmp_path)] == ["f76dab77bd3fedad"] * 2 + ["ef2f90cc893e8e51"] * 2
    per_scenario = (tmp_path / "per_scenario.csv").read_text()
    assert per_scenario.index("ef2f90cc893e8e51") < per_scenario.index("f76dab77bd3fedad")
    for key, row in mine.items():
        strip = lambda r: {k: v for k, v in r.items() if k not in TIMING_FIELDS}  # noqa: E731
        assert strip(row) == strip(theirs[key]), key


def test_crashed_killed_hung_and_raising_runs_are_recorded_and_the_batch_goes_on(tmp_path, capsys):
    predictors = ("cv", *CRASHERS)
    rc = _compare(tmp_path, predictors, "--limit", "3", "--workers", "2", "--timeout", "4")
    assert rc == 0
    rows = _rows(tmp_path)
    assert len(rows) == 3 * len(predictors)
    failed = {r["predictor"]: r for r in rows if r["status"] == "failed"}
    assert set(failed) == set(CRASHERS)
    for predictor, reason in CRASHERS.items():
        assert failed[predictor]["scenario_id"] == TARGET_SCENARIO
        assert failed[predictor]["reason"] == reason
    assert "Traceback" in failed["tests.crashing_predictor:RaisingPredictor"]["detail"]
    ok = [r for r in rows if r["status"] == "ok"]
    assert len(ok) == 3 + 2 * len(CRASHERS)  # every other run finished, on both other scenarios
    summary = (tmp_path / "summary.md").read_text()
    assert summary.startswith("# Predictor comparison\n\n2 scenarios")
    assert f"- {TARGET_SCENARIO}:" in summary and "killed by SIGKILL" in summary
    assert "4 of 15 new run(s) failed" in capsys.readouterr().out

    # --skip-failed: the failures stay as they are.
    assert _compare(tmp_path, predictors, "--limit", "3", "--workers", "2", "--skip-failed") == 0
    assert len(_rows(tmp_path)) == len(rows)
    # Default: failed runs are retried (here only the SIGKILL one is still selected).
    assert _compare(tmp_path, ("cv", "tests.crashing_predictor:SigkillPredictor"), "--limit", "3", "--workers", "2") == 0
    again = _rows(tmp_path)
    assert len(again) == len(rows) + 1
    assert again[-1]["predictor"] == "tests.crashing_predictor:SigkillPredictor" and again[-1]["status"] == "failed"


def test_conflicts_option_selects_scenarios_by_category(tmp_path):
    assert _compare(tmp_path, ("cv",), "--conflicts", "blocking,traffic-light", "--workers", "2") == 0
    from p4p_sumo.converters.dataset import index_entries
    from p4p_sumo.evaluation.conflict_categories import categorize_entries

    # exactly the scenarios `p4p-sumo conflicts` puts in those categories, and some of each kind of outcome
    wanted = sorted(c.scenario_id for c in categorize_entries(list(index_entries(None)))
                    if c.category.key in ("blocking", "traffic-light"))
    assert 0 < len(wanted) < bundled_scenario_count()
    assert sorted(r["scenario_id"] for r in _rows(tmp_path)) == wanted


@pytest.mark.parametrize("args, message", [
    (["--predictors", "cv,nope"], "--predictor nope: unknown predictor"),
    (["--predictors", "cv,cv"], "--predictors: cv is listed twice"),
    (["--predictors", "cv", "--conflicts", "trivial"], "--conflicts: unknown conflict category 'trivial'"),
    (["--predictors", "cv", "--seeds", "0"], "argument --seeds: 0 must be at least 1"),
    (["--predictors", "cv", "--workers", "-3"], "argument --workers: -3 must be at least 1"),
    (["--predictors", "cv", "--timeout", "inf"], "argument --timeout: 'inf' is not a finite number"),
    (["--predictors", "cv", "--predictor-timeout", "0"], "argument --predictor-timeout: 0 must be positive"),
    (["--predictors", "cv", "--scenarios", "f3cda31ca3a51e3"], "unknown scenario id 'f3cda31ca3a51e3'"),
    (["--predictors", "cv", "--relation-threshold", "0.7"], "--relation-threshold: none of --predictors cv takes it"),
    (["--predictors", "cv", "--agents", "nobody"], "--agents nobody: unknown agent policy"),
])
def test_bad_input_is_one_line_and_nothing_runs(tmp_path, capsys, args, message):
    rc = main(["compare", "--out", str(tmp_path / "out"), "--no-progress", *args])
    err = capsys.readouterr().err
    assert rc == 2
    assert err.startswith("p4p-sumo") and "error: " in err and message in err and err.count("\n") == 1
    assert not (tmp_path / "out" / "results.jsonl").exists()
    assert multiprocessing.active_children() == []  # the workers started ahead of the checks are stopped


def test_a_directory_made_with_other_settings_is_refused(bundled_batch, capsys):
    rc = main(["compare", "--predictors", "cv", "--out", str(bundled_batch / "out"), "--agents", "log",
               "--max-steps", "4", "--no-progress"])
    assert rc == 2
    assert "holds results made with other settings (max_steps: 3 there, 4 now)" in capsys.readouterr().err


def test_ray_backend_runs_the_same_jobs_and_records_a_crash(tmp_path):
    pytest.importorskip("ray", reason="Ray is not installed (pip install 'p4p-sumo[ray]')")
    predictors = ("cv", "tests.crashing_predictor:SigkillPredictor")
    rc = _compare(tmp_path, predictors, "--limit", "3", "--backend", "ray", "--workers", "2", "--timeout", "60")
    assert rc == 0
    rows = _rows(tmp_path)
    assert len(rows) == 6
    (failed,) = [r for r in rows if r["status"] == "failed"]
    assert failed["scenario_id"] == TARGET_SCENARIO and failed["reason"] == "worker process crashed: killed by SIGKILL"
    assert (tmp_path / "summary.md").is_file()


def test_runs_dir_keeps_each_run_for_render_from_run(tmp_path, capsys):
    """--runs-dir keeps result.json / steps.jsonl / trajectories.npz per run; `render
    --from-run` draws a kept run exactly as it draws the same run made live."""
    scenario = "ef2f90cc893e8e51"
    assert _compare(tmp_path / "out", ("cv", "p4p-norelation"), "--workers", "1", "--scenarios", scenario,
                    "--runs-dir", str(tmp_path / "runs")) == 0
    rows = _rows(tmp_path / "out")
    assert len(rows) == 2
    for row in rows:
        run_dir = Path(row["run_dir"])
        assert run_dir.name == f"{scenario}__{row['predictor']}__seed0"
        for name in ("result.json", "steps.jsonl", "trajectories.npz"):
            assert (run_dir / name).is_file(), name
        kept = json.loads((run_dir / "result.json").read_text())
        assert {k: row[k] for k in kept} == kept  # the row is the run's JSON plus batch fields
        assert len((run_dir / "steps.jsonl").read_text().splitlines()) == row["steps"]
    kept_png, live_png = tmp_path / "kept.png", tmp_path / "live.png"
    assert main(["render", "--from-run", rows[0]["run_dir"], "--out", str(kept_png)]) == 0
    assert main(["render", "--scenario", scenario, "--predictor", rows[0]["predictor"], "--agents", "log",
                 "--max-steps", "3", "--out", str(live_png)]) == 0
    assert kept_png.read_bytes() == live_png.read_bytes()


def test_the_parent_checks_predictors_without_building_the_built_in_defaults(tmp_path, capsys):
    """The batch owner looks a built-in predictor with default options up (its class, for the
    options it takes) and leaves building it to the workers, so it does not import torch while
    they start; what the user gave (a weights file, a ``module:Class``) is still built, and a
    bad one stops the batch with one line before any run."""
    import subprocess
    import sys

    check = ("import sys; from p4p_sumo.commands.compare import predictor_options; "
             "out = predictor_options(['cv', 'tnt', 'densetnt', 'p4p', 'p4p-plus'], {'relation_threshold': 0.7}); "
             "print('torch' in sys.modules, sorted(out))")
    assert subprocess.run([sys.executable, "-c", check], capture_output=True, text=True, check=True).stdout.split() == [
        "True", "['p4p',", "'p4p-plus']"]  # the predictors given an option are built (p4p imports torch)
    check = ("import sys; from p4p_sumo.commands.compare import predictor_options; "
             "out = predictor_options(['cv', 'tnt', 'densetnt', 'p4p', 'p4p-norelation-plus'], {}); "
             "print('torch' in sys.modules, out)")
    assert subprocess.run([sys.executable, "-c", check], capture_output=True, text=True, check=True).stdout.split() == [
        "False", "{}"]

    missing = tmp_path / "missing.pt"
    rc = main(["compare", "--predictors", "cv,tnt", "--weights", str(missing), "--out", str(tmp_path / "out"),
               "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 2 and str(missing) in err and err.count("\n") == 1
    rc = main(["compare", "--predictors", "cv,tests.no_such_module:Mine", "--out", str(tmp_path / "out"), "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 2 and "tests.no_such_module" in err and err.count("\n") == 1
    assert not (tmp_path / "out" / "results.jsonl").exists()
    assert multiprocessing.active_children() == []


def test_workers_started_ahead_import_the_learned_predictors_and_take_the_first_jobs():
    """``compare`` starts its workers before it checks the input, and each builds the batch's
    predictors once (torch and weights for tnt, about 1 s) while it waits, not inside its first run."""
    import subprocess
    import sys

    from p4p_sumo.batch.jobs import BatchSettings, make_jobs
    from p4p_sumo.batch.local_pool import LocalPool
    from p4p_sumo.converters.dataset import resolve_data_paths
    from p4p_sumo.simulation.options import RunOptions

    check = ("import sys; import p4p_sumo.simulation.runner; before = 'torch' in sys.modules; "
             "from p4p_sumo.batch.worker import warm_up_predictors; warm_up_predictors(['cv', 'tnt', 'nope']); "
             "print(before, 'torch' in sys.modules)")
    assert subprocess.run([sys.executable, "-c", check], capture_output=True, text=True, check=True).stdout.split() == [
        "False", "True"]

    pool = LocalPool(2, preload_predictors=("cv",))
    pool.start_workers(5)  # at most the pool's 2
    ahead = {child.pid for child in multiprocessing.active_children()}
    assert len(ahead) == 2
    settings = BatchSettings(data=tuple(str(p) for p in resolve_data_paths(None)),
                             options=RunOptions(agents="log", max_steps=3))
    rows = list(pool.run(settings, make_jobs(["ef2f90cc893e8e51"], ["cv"], [0])))
    assert [r["status"] for r in rows] == ["ok"] and rows[0]["worker_pid"] in ahead
    assert multiprocessing.active_children() == []  # the one that got no job is stopped too
    pool.close()
