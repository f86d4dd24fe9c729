"""``p4p-sumo compare``: every selected scenario x predictor x seed in closed loop, in worker
processes, resumable; then the paper's Tables II and III with bootstrap intervals and plots.

Outputs in ``--out DIR``: ``results.jsonl`` (one row per run, appended as runs finish),
``settings.json``, ``summary.md``, ``summary.csv``, ``per_scenario.csv``, ``metrics.png``,
``per_scenario.png``. See docs/compare.md.
"""

from __future__ import annotations

import argparse
import difflib
import inspect
import json
import os
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from p4p_sumo.errors import InputError
from p4p_sumo.commands.common import add_data_option, add_json_option, non_negative_int, output_dir, positive_float, positive_int

DEFAULT_TIMEOUT_S = 600.0


def _default_workers() -> int:
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "compare",
        help="run many scenarios x predictors x seeds in parallel and report Tables II/III",
        description="Closed-loop runs of every selected scenario with every predictor and seed, one "
        "libsumo simulation per worker process. Results are appended to DIR/results.jsonl as runs "
        "finish; a rerun skips the runs already there (failed ones are retried unless --skip-failed). "
        "A run that crashes its worker or exceeds --timeout is recorded as failed with the reason. "
        "Then DIR/summary.md, summary.csv and plots: the paper's Table II (minFDE, minADE, recall "
        "top-1/top-6, relation accuracy) and Table III (collision, progress, stuck) per predictor "
        "with bootstrap intervals over scenarios.",
    )
    add_batch_options(parser)
    parser.set_defaults(func=run)


def add_batch_options(parser: argparse.ArgumentParser, default_predictors: str | None = None) -> None:
    """The options of a batch of runs (``compare``, and ``study``, which runs one per planner
    preset); ``--predictors`` is required unless ``default_predictors`` is given."""
    from p4p_sumo.commands.run import PREDICTOR_NAMES, add_shared_run_options

    add_data_option(parser)
    predictors_help = (f"comma-separated predictors: {', '.join(PREDICTOR_NAMES)} (log: an oracle), or "
                       "package.module:ClassName")
    if default_predictors is None:
        parser.add_argument("--predictors", required=True, metavar="NAME,...", help=predictors_help)
    else:
        parser.add_argument("--predictors", default=default_predictors, metavar="NAME,...",
                            help=f"{predictors_help} (default: {default_predictors})")
    add_shared_run_options(parser)
    which = parser.add_mutually_exclusive_group()
    which.add_argument("--scenarios", metavar="ID,...", help="only these scenario ids (in this order)")
    which.add_argument("--limit", type=positive_int, metavar="N", help="only the first N selected scenarios (index order)")
    parser.add_argument("--conflicts", default="all", metavar="CATEGORY,...",
                        help="only scenarios of these conflict categories (p4p-sumo conflicts): none, blocking, "
                        "traffic-light, non-trivial, or all (default: all; the paper evaluates non-trivial)")
    parser.add_argument("--seeds", type=positive_int, default=1, metavar="N", help="seeds 0..N-1 per scenario (default 1)")
    parser.add_argument("--workers", type=positive_int, default=None, metavar="N",
                        help="parallel runs (default: the CPUs of this machine; ray: the cluster's CPUs)")
    parser.add_argument("--backend", choices=("local", "ray"), default="local",
                        help="local: worker processes on this machine (default); ray: Ray tasks")
    parser.add_argument("--ray-address", metavar="ADDRESS",
                        help="ray: an existing cluster (auto, ray://HOST:10001); default: start a local one")
    parser.add_argument("--timeout", type=positive_float, default=DEFAULT_TIMEOUT_S, metavar="S",
                        help=f"a run with no result after S seconds is killed and recorded as failed (default {DEFAULT_TIMEOUT_S:g})")
    parser.add_argument("--fcd-dir", type=output_dir, metavar="DIR", help="write every run's FCD trace here, "
                        "<scenario>__<predictor>__seed<N>.fcd.xml")
    parser.add_argument("--runs-dir", type=output_dir, metavar="DIR", help="keep every run's result.json, steps.jsonl and "
                        "trajectories.npz in DIR/<scenario>__<predictor>__seed<N>/ (what `p4p-sumo render "
                        "--from-run` reads; about 0.5-1 MB per run)")
    parser.add_argument("--out", required=True, type=output_dir, metavar="DIR", help="results and reports go here")
    parser.add_argument("--skip-failed", action="store_true", help="on a rerun, do not retry runs that failed")
    parser.add_argument("--bootstrap", type=positive_int, default=1000, metavar="N", help="bootstrap resamples (default 1000)")
    parser.add_argument("--bootstrap-seed", type=non_negative_int, default=0, metavar="SEED")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar (failures still print)")
    add_json_option(parser)


# --------------------------------------------------------------------------------------------
# Validation (all before the first run starts)
# --------------------------------------------------------------------------------------------


def _split(text: str, flag: str) -> list[str]:
    items = [s.strip() for s in text.split(",") if s.strip()]
    if not items:
        raise InputError(f"{flag}: empty list")
    dupes = sorted({s for s in items if items.count(s) > 1})
    if dupes:
        raise InputError(f"{flag}: {dupes[0]} is listed twice")
    return items


def _check_counts(args: argparse.Namespace) -> None:
    for flag, value, low in (("--seeds", args.seeds, 1), ("--workers", args.workers, 1), ("--limit", args.limit, 1),
                             ("--max-steps", args.max_steps, 1), ("--bootstrap", args.bootstrap, 1)):
        if value is not None and value < low:
            raise InputError(f"{flag} {value}: must be at least {low}")
    if args.timeout is not None and args.timeout <= 0:
        raise InputError(f"--timeout {args.timeout:g}: must be positive")
    if args.ray_address and args.backend != "ray":
        raise InputError("--ray-address: only with --backend ray")


def predictor_options(predictors: Sequence[str], given: dict) -> dict[str, dict]:
    """Check every predictor here, so a bad name, module or weights file stops the batch before
    it starts, and give each the options its constructor takes.

    What is checked by building it here: a user's predictor (``module:Class``: its import and
    its constructor) and a built-in one given options (``--weights`` and the like: the file it
    names). A built-in predictor with its default options is only looked up (its class, for the
    options its constructor takes): what building it would check is the installed package
    (torch, the shipped weights), not the user's input, and every worker builds it anyway before
    its first run (``worker.warm_up_predictors``; a run that cannot build it is a failed row
    saying why). Building the learned ones here cost the parent about 1.5 s of CPU (importing
    torch, reading the weights) while its workers were starting on the same cores."""
    from p4p_sumo.predictors import PREDICTORS, load_predictor, predictor_class

    out: dict[str, dict] = {}
    used: set[str] = set()
    for name in predictors:
        cls = predictor_class(name) if name in PREDICTORS else type(load_predictor(name))
        try:
            params = inspect.signature(cls).parameters
        except (TypeError, ValueError):
            params = {}
        takes_any = any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params.values())
        mine = {k: v for k, v in given.items() if takes_any or k in params}
        if mine:
            load_predictor(name, **mine)
            out[name] = mine
            used.update(mine)
    unused = sorted(set(given) - used)
    if unused:
        raise InputError(f"--{unused[0].replace('_', '-')}: none of --predictors {','.join(predictors)} takes it")
    return out


def select_scenarios(args: argparse.Namespace, progress=None) -> list[str]:
    """Scenario ids in run order: --scenarios (as given) or the index order, then --conflicts,
    then --limit."""
    from p4p_sumo.converters.dataset import DataError, index_entries
    from p4p_sumo.evaluation.conflict_categories import ConflictCategory, categorize_entries

    entries = {}
    for e in index_entries(args.data):
        entries.setdefault(e.scenario_id, e)
    if not entries:
        raise DataError("the data holds no scenarios")
    if args.scenarios:
        ids = _split(args.scenarios, "--scenarios")
        for sid in ids:
            if sid not in entries:
                close = difflib.get_close_matches(sid, list(entries), n=3, cutoff=0.3)
                hint = f"; closest known ids: {', '.join(close)}" if close else ""
                raise DataError(f"--scenarios: unknown scenario id {sid!r}{hint}")
    else:
        ids = list(entries)
    wanted = _split(args.conflicts, "--conflicts")
    if wanted != ["all"]:
        try:
            keys = {ConflictCategory.from_key(k).key for k in wanted}
        except ValueError as exc:
            raise InputError(f"--conflicts: {exc} or all") from None
        categories = categorize_entries([entries[s] for s in ids], progress=progress)
        ids = [c.scenario_id for c in categories if c.category.key in keys]
    if args.limit is not None:
        ids = ids[: args.limit]
    if not ids:
        raise DataError(f"no scenario left to run (--conflicts {args.conflicts})")
    return ids


# --------------------------------------------------------------------------------------------
# The batch
# --------------------------------------------------------------------------------------------


def _rows(args: argparse.Namespace, settings, todo, pool) -> Iterator[dict]:
    if args.backend == "ray":
        from p4p_sumo.batch.ray_backend import run_ray

        return run_ray(settings, todo, timeout_s=args.timeout, address=args.ray_address, max_in_flight=args.workers)
    return pool.run(settings, todo)


def _early_workers(args: argparse.Namespace, predictors: Sequence[str], workers: int) -> int:
    """How many local workers to start before the checks (so their interpreter start and
    imports overlap the parent's checks): for a fresh ``--out`` as many as
    the batch can use (bounded by the runs --scenarios / --limit allow); none on a resume, which
    may have nothing left to run. Reads no input that the checks have not checked yet."""
    from p4p_sumo.batch.results import ResultStore

    if args.backend != "local" or ResultStore(Path(args.out)).results_path.exists():
        return 0
    if args.scenarios:
        scenes = len({s.strip() for s in args.scenarios.split(",") if s.strip()})
    else:
        scenes = args.limit if args.limit is not None else workers
    return min(workers, scenes * len(predictors) * args.seeds)


def _track_counts(args: argparse.Namespace) -> dict[str, int]:
    """Each scenario's track count from the data's index: the cheap known size of a scene
    that ``heaviest_scenes_first`` orders the runs by."""
    from p4p_sumo.converters.dataset import index_entries

    counts: dict[str, int] = {}
    for e in index_entries(args.data):
        counts.setdefault(e.scenario_id, e.num_tracks)
    return counts


def _progress(disabled: bool):
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn, TimeRemainingColumn
    from p4p_sumo.commands.progress import make_progress

    return make_progress(
        TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
        TextColumn("[red]{task.fields[failed]} failed"), TimeElapsedColumn(), TextColumn("ETA"),
        TimeRemainingColumn(), disable=disabled,
    )


def _prepare_plots() -> None:
    """Import the plots' matplotlib (``report.plots.prepare``) while the last runs finish."""
    try:
        from p4p_sumo.report.plots import prepare

        prepare()
    except ImportError:  # pragma: no cover - matplotlib is a dependency; write_reports says it is missing
        pass


def write_reports(out_dir: Path, comparison, latest, selected_rows, settings_text: dict) -> list[Path]:
    """summary.md, summary.csv, per_scenario.csv and the plots; returns the files written."""
    from p4p_sumo.report import tables

    written = []
    for name, text in (("summary.md", tables.to_markdown(comparison, settings_text)),
                       ("summary.csv", tables.to_csv(comparison)),
                       ("per_scenario.csv", tables.per_scenario_csv(selected_rows))):
        (out_dir / name).write_text(text)
        written.append(out_dir / name)
    try:
        from p4p_sumo.report.plots import plot_comparison
    except ImportError as exc:  # pragma: no cover - matplotlib is a dependency
        print(f"p4p-sumo: plots skipped: {exc}", file=sys.stderr)
        return written
    try:
        plot_comparison(comparison, latest, out_dir / "metrics.png", out_dir / "per_scenario.png")
    except ImportError as exc:
        print(f"p4p-sumo: plots skipped: {exc} (pip install matplotlib)", file=sys.stderr)
        return written
    written += [out_dir / "metrics.png", out_dir / "per_scenario.png"]
    return written


@dataclass(frozen=True)
class BatchOutcome:
    """What one batch left behind: the tables' input and what ``run`` prints."""

    comparison: Any  # report.tables.Comparison
    latest: dict  # RunKey -> latest row
    scenario_ids: list[str]
    predictors: list[str]
    seeds: list[int]
    jobs: list
    runs_to_do: int
    new_failures: int
    written: list[Path]
    interrupted: bool


def execute(args: argparse.Namespace) -> BatchOutcome:
    """Run the batch ``args`` describes into ``args.out`` (resuming what is there) and write its
    reports; an interruption (Ctrl-C) ends the runs early and still writes them. The local
    workers start first (``_early_workers``) and import while the input is checked; a bad input
    stops them before any run."""
    _check_counts(args)
    predictors = _split(args.predictors, "--predictors")
    workers = args.workers or _default_workers()
    pool = None
    if args.backend == "local":
        from p4p_sumo.batch.local_pool import LocalPool

        pool = LocalPool(workers, timeout_s=args.timeout, preload_predictors=predictors)
        pool.start_workers(_early_workers(args, predictors, workers))
    try:
        return _execute(args, predictors, workers, pool)
    finally:
        if pool is not None:
            pool.close()


def _execute(args: argparse.Namespace, predictors: list[str], workers: int, pool) -> BatchOutcome:
    from p4p_sumo.converters.dataset import resolve_data_paths
    from p4p_sumo.agents import load_agent_policy
    from p4p_sumo.batch.jobs import BatchSettings, heaviest_scenes_first, make_jobs
    from p4p_sumo.batch.results import TORN_FILE, ResultStore, rows_for, runs_to_do
    from p4p_sumo.commands.run import planner_config_from_args, predictor_options_from_args
    from p4p_sumo.simulation.options import RunOptions
    from p4p_sumo.report.tables import compare

    load_agent_policy(args.agents)
    planner = planner_config_from_args(args)
    options = predictor_options(predictors, predictor_options_from_args(args))
    data = tuple(str(p) for p in resolve_data_paths(args.data))
    settings = BatchSettings(
        data=data,
        options=RunOptions(agents=args.agents, diverse=args.diverse, planner=planner,
                           planner_preset=args.planner_preset, max_steps=args.max_steps,
                           predictor_timeout_s=args.predictor_timeout, start_step=args.start_step),
        predictor_options=tuple(sorted((name, tuple(sorted(o.items()))) for name, o in options.items())),
    )
    out_dir = Path(args.out)
    store = ResultStore(out_dir)
    store.check_settings(settings.fingerprint())
    repaired = store.repair()
    if repaired:
        print(f"p4p-sumo: {repaired} unreadable line(s) of {store.results_path} moved to {TORN_FILE} "
              "(a run killed mid-write; it runs again)", file=sys.stderr)

    progress = _progress(args.no_progress or args.json)
    with progress:
        if args.conflicts != "all":
            cat_task = progress.add_task("categories", total=None, failed=0)
            ids = select_scenarios(args, progress=lambda done, total: progress.update(cat_task, completed=done, total=total))
            progress.remove_task(cat_task)
        else:
            ids = select_scenarios(args)
    seeds = list(range(args.seeds))
    fcd_dir = Path(args.fcd_dir).resolve() if args.fcd_dir else None
    runs_dir = Path(args.runs_dir).resolve() if args.runs_dir else None
    jobs = make_jobs(ids, predictors, seeds, fcd_dir, runs_dir)
    latest = store.latest()
    todo = heaviest_scenes_first(runs_to_do(jobs, latest, retry_failed=not args.skip_failed), _track_counts(args))
    where = f"{args.backend} backend" + ("" if args.backend == "ray" and not args.workers else f", {workers} workers")
    print(f"compare: {len(ids)} scenarios x {len(predictors)} predictors x {len(seeds)} seeds = {len(jobs)} runs; "
          f"{len(jobs) - len(todo)} already in {store.results_path}, {len(todo)} to run ({where})", file=sys.stderr)
    if store.torn_lines:
        print(f"p4p-sumo: {store.torn_lines} unreadable line(s) in {store.results_path} skipped", file=sys.stderr)

    failed = 0
    interrupted = False
    if todo:
        rows = _rows(args, settings, todo, pool)
        progress = _progress(args.no_progress or args.json)
        with progress:
            task = progress.add_task("runs", total=len(todo), failed=0)
            received, plots_prepared = 0, False
            try:
                for row in rows:
                    store.append(row)
                    received += 1
                    if not plots_prepared and len(todo) - workers < received < len(todo):
                        _prepare_plots()  # every run is out and a worker idle for good: its core is free
                        plots_prepared = True
                    if row.get("status") != "ok":
                        failed += 1
                        progress.console.print(f"[red]failed[/red] {row['scenario_id']} {row['predictor']} "
                                               f"seed {row['seed']}: {row.get('reason')}", markup=True, highlight=False,
                                               soft_wrap=True)
                    progress.update(task, advance=1, failed=failed)
            except KeyboardInterrupt:
                interrupted = True
            finally:
                rows.close()

    latest = store.latest()
    comparison = compare(latest, ids, predictors, seeds, resamples=args.bootstrap, bootstrap_seed=args.bootstrap_seed)
    settings_text = {"agents": args.agents + (" (diverse)" if args.diverse else ""), "planner preset": args.planner_preset,
                     "max steps": args.max_steps if args.max_steps else "none (to the end of the log)",
                     "start step": args.start_step if args.start_step is not None else "each record's default",
                     "conflicts": args.conflicts}
    written = write_reports(out_dir, comparison, latest, rows_for([j.key for j in jobs], latest), settings_text)
    if interrupted:
        print(f"p4p-sumo: interrupted; finished runs are in {store.results_path}, rerun to resume", file=sys.stderr)
    return BatchOutcome(comparison, latest, ids, predictors, seeds, jobs, len(todo), failed, written, interrupted)


def run(args: argparse.Namespace) -> int:
    outcome = execute(args)
    if outcome.interrupted:
        raise KeyboardInterrupt
    out_dir = Path(args.out)
    if args.json:
        from p4p_sumo.report.tables import to_json

        json.dump(dict(to_json(outcome.comparison), new_failures=outcome.new_failures,
                       outputs=[str(p) for p in outcome.written]), sys.stdout)
        sys.stdout.write("\n")
    else:
        text = (out_dir / "summary.md").read_text()
        print(text.split("## Runs")[0].rstrip())
        print(f"\n{outcome.new_failures} of {outcome.runs_to_do} new run(s) failed; reports: "
              f"{', '.join(p.name for p in outcome.written)} in {out_dir}")
    return 0
