"""What runs inside a worker process: one job in, one result row out.

A row is the run's JSON (``RunResult.to_json()``, as ``p4p-sumo run --json`` prints it) plus:

- ``status``: ``ok`` or ``failed``; ``reason``: one line saying why it failed (None when ok);
  ``detail``: the end of the traceback or of the worker's stderr, for a failed row;
- ``metrics``: ``{name: {"value", "valid", "count"}}`` for the table metrics, straight from
  ``p4p_sumo.evaluation.metrics.evaluate``: ``count`` is the pooling weight (conflict events, relation
  events, agents, or none for per-scenario rates), which the run JSON does not carry for every
  metric and the report needs to pool exactly as ``metrics.aggregate`` does;
- ``wall_s``: seconds from loading the scenario to the end of the run; ``fcd_file``;
  ``run_dir`` (the run's ``result.json`` / ``steps.jsonl`` / ``trajectories.npz``, which
  ``p4p-sumo render --from-run`` reads; None unless ``compare --runs-dir``);
  ``p4p_sumo_version`` (rows appended on a resume may come from newer code);
  ``worker_pid``.

Python errors become failed rows here. What this process cannot report (a segfault, a kill, a
hang) the owner of the process records (``local_pool``, ``isolated``).
"""

from __future__ import annotations

import math
import os
import signal
import time
import traceback
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from p4p_sumo import __version__
from p4p_sumo.batch.jobs import BatchSettings, Job, RunKey
from p4p_sumo.process.malloc_tuning import release_freed_memory

#: Metrics stored with their pooling weights (the paper's Tables II and III).
ROW_METRICS = ("min_fde_m", "min_ade_m", "recall_top1", "recall_top6", "standing_false_alarm_rate", "relation_accuracy",
               "collision", "at_fault_collision", "not_at_fault_collision", "data_collision",
               "progress_m", "stuck")
#: What a pooled worker sends when it takes a job (``local_pool`` starts the timeout clock then).
STARTED = ("started",)
STATUS_OK = "ok"
STATUS_FAILED = "failed"
_DETAIL_CHARS = 2000


def failed_row(key: RunKey, reason: str, *, agents: str | None = None, wall_s: float | None = None,
               detail: str | None = None, fcd_file: str | None = None) -> dict[str, Any]:
    """The row of a run that gave no result; ``reason`` is kept to one line."""
    return {
        "status": STATUS_FAILED,
        "reason": " ".join(reason.split()) or "unknown failure",
        "scenario_id": key.scenario_id,
        "predictor": key.predictor,
        "seed": key.seed,
        "agents": agents,
        "detail": detail[-_DETAIL_CHARS:] if detail else None,
        "wall_s": None if wall_s is None else round(wall_s, 3),
        "fcd_file": fcd_file,
        "p4p_sumo_version": __version__,
    }


def _metric_json(result) -> dict[str, Any]:
    value = float(result.value)
    valid = bool(result.valid) and math.isfinite(value)
    return {"value": value if valid else None, "valid": valid,
            "count": None if result.count is None else int(result.count)}


def ok_row(job: Job, result: Mapping[str, Any], metrics: Mapping[str, Any], wall_s: float) -> dict[str, Any]:
    row: dict[str, Any] = {"status": STATUS_OK, "reason": None}
    row.update(result)
    row["metrics"] = {name: _metric_json(metrics[name]) for name in ROW_METRICS}
    row["wall_s"] = round(wall_s, 3)
    row["fcd_file"] = job.fcd_file
    row["run_dir"] = job.run_dir
    row["p4p_sumo_version"] = __version__
    return row


@contextmanager
def scenario_lock(scenario_id: str) -> Iterator[None]:
    """Serialise preparing one scenario across processes: the first run of a scenario may
    convert its network, and two workers converting the same one would write the same files."""
    from p4p_sumo.converters.scenario_index import default_cache_dir
    from p4p_sumo.errors import InputError
    from p4p_sumo.process.file_lock import exclusive_file_lock
    from p4p_sumo.scenario import scenario_id_problem

    problem = scenario_id_problem(scenario_id)
    if problem:
        raise InputError(problem)
    with exclusive_file_lock(default_cache_dir() / "locks" / f"{scenario_id}.lock"):
        yield


def execute(settings: BatchSettings, job: Job) -> dict[str, Any]:
    """Run one job in this process and return its row (a failed row for any Python error)."""
    from p4p_sumo.evaluation.metrics import evaluate
    from p4p_sumo.simulation.runner import prepare_scenario_kept, run_prepared, write_run_outputs

    key = job.key
    tic = time.perf_counter()
    try:
        with scenario_lock(key.scenario_id):
            scenario, network = prepare_scenario_kept(settings.data, key.scenario_id)
        options = settings.run_options(job)
        if options.fcd_file is not None:
            options.fcd_file.parent.mkdir(parents=True, exist_ok=True)
        output = run_prepared(scenario, network, options)
        metrics = evaluate(output.scenario_log, ROW_METRICS)
        if job.run_dir:
            write_run_outputs(output, Path(job.run_dir))
    except Exception as exc:  # noqa: BLE001 - every error of a run is that run's failure
        return failed_row(key, f"{type(exc).__name__}: {exc}", agents=settings.options.agents,
                          wall_s=time.perf_counter() - tic, detail=traceback.format_exc(), fcd_file=job.fcd_file)
    return ok_row(job, output.result.to_json(), metrics, time.perf_counter() - tic)


def warm_up_predictors(names: Sequence[str]) -> None:
    """Build each built-in predictor of ``names`` once (default options) and drop it, so a
    worker imports torch and the model code and reads the shipped weights (about 1 s for a
    learned one) while it waits for its first job instead of inside a run. Every run builds its
    own predictor, so this leaves the worker as a run of that predictor would (the state every
    later run of a worker starts from today); a name that fails here is left to the run, which
    reports it as that run's failure. User predictors (``module:Class``) are not built here."""
    from p4p_sumo.predictors import PREDICTORS, load_predictor

    for name in names:
        if name in PREDICTORS:
            try:
                load_predictor(name)
            except Exception:  # noqa: BLE001, S110 - the run itself loads the predictor and says why it fails
                pass


def serve(conn, preload_predictors: Sequence[str] = ()) -> None:
    """Worker process main loop (``local_pool``): receive ``(settings, job)``, send the row,
    until ``None`` arrives or the pipe closes. ``preload_predictors``: the batch's predictor
    names, built once before the first job (``warm_up_predictors``).

    SIGINT is ignored: Ctrl-C belongs to the batch owner, which stops the workers itself, so an
    interrupted run is simply not recorded (and runs again on resume) instead of being recorded
    as a failure. After a failed row the process exits: a run that raised may have left libsumo
    or a predictor in an unknown state, and a fresh process costs about a second. When the batch
    owner is killed (SIGTERM, SIGKILL) the pipe breaks and the worker ends quietly.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    import p4p_sumo.simulation.runner  # noqa: F401 - imported before the first job so its clock starts after

    warm_up_predictors(preload_predictors)

    while True:
        try:
            message = conn.recv()
        except (EOFError, OSError):
            return
        if message is None:
            return
        settings, job = message
        try:
            conn.send(STARTED)
            row = execute(settings, job)
            row["worker_pid"] = os.getpid()
            conn.send(row)
        except (BrokenPipeError, EOFError, ConnectionResetError):
            return  # the batch owner is gone (killed): nobody to tell, and no traceback to print
        if row["status"] != STATUS_OK:
            return
        release_freed_memory()  # the next run starts from the worker's base, not this run's heap
