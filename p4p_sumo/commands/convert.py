"""``p4p-sumo convert``: build the SUMO network, routes and fidelity report of WOMD scenarios.

One scenario (``--scenario ID``) prints its report; ``--all`` converts every scenario under the
data paths with a progress bar, continues past failures and records each failure's typed reason
(``<out>/convert_failures.json``; a record that cannot be read is a ``corrupt_record`` failure
naming its file and byte offset). Exit code: 0 all converted, 1 some failed, 2 none converted.
Unchanged scenarios are skipped (hash + converter version).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from p4p_sumo.converters.convert import ConversionError, convert_scenario, network_files
from p4p_sumo.converters.dataset import DataError, load_scenario, resolve_data_paths
from p4p_sumo.converters.scenario_index import ScenarioIndex, default_cache_dir
from p4p_sumo.errors import InputError
from p4p_sumo.converters.input_formats import read_scenario_any_at
from p4p_sumo.commands.common import add_data_option, add_json_option, output_dir

#: Report keys shown by the one-scenario text output, in order.
SUMMARY_KEYS = (
    "path_error_max_m", "path_error_mean_m", "connectivity", "conflict_coverage",
    "route_coverage", "match_lateral_error_mean_m", "netconvert_warnings", "seconds",
)


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "convert",
        help="convert WOMD scenarios to SUMO networks, routes and a fidelity report",
        description="Convert a WOMD scenario to <out>/<ID>/<ID>.net.xml, .rou.xml, .sumocfg, "
        "plain XML inputs, <ID>.tls.json and report.json. Re-conversion is skipped when the "
        "scenario and converter version are unchanged (use --force).",
    )
    add_data_option(parser)
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--scenario", metavar="ID", help="scenario id to convert")
    group.add_argument("--all", action="store_true", help="convert every scenario under the data paths")
    parser.add_argument("--out", metavar="DIR", type=output_dir, default=None,
                        help="output folder (default: the cache, $P4P_SUMO_CACHE/networks, where `run` looks "
                        "for converted scenarios; never the checkout unless asked)")
    parser.add_argument("--force", action="store_true", help="convert even when up to date")
    add_json_option(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    if args.out is None:
        args.out = default_cache_dir() / "networks"
    if args.scenario:
        scenario = load_scenario(args.data, args.scenario)
        report = convert_scenario(scenario, args.out, force=args.force)
        folder = network_files(scenario.scenario_id, args.out).folder
        if args.json:
            json.dump(report, sys.stdout, sort_keys=True)
            sys.stdout.write("\n")
        else:
            state = "up to date (skipped)" if report.get("skipped") else "converted"
            print(f"{scenario.scenario_id}: {state} -> {folder}")
            for key in SUMMARY_KEYS:
                print(f"  {key:<28} {report.get(key)}")
        return 0
    return _run_all(args)


def _run_all(args: argparse.Namespace) -> int:
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn
    from p4p_sumo.commands.progress import make_progress

    files = resolve_data_paths(args.data)
    index = ScenarioIndex()
    unreadable = index.refresh(files, skip_bad=True)
    entries = index.entries(files, refresh=False)
    if not entries and not unreadable:
        raise DataError(f"--data {' '.join(map(str, files))}: the data holds no scenarios")
    results = []
    # A record that cannot be read is a scenario that was not converted: a failure like any other.
    failures = [{"scenario_id": None, "reason": "corrupt_record", "file": e.path, "offset": e.offset,
                 "message": str(e)} for e in unreadable]
    with make_progress(
        TextColumn("convert"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
        TextColumn("{task.fields[current]}"), transient=args.json, disable=args.json,
    ) as progress:
        task = progress.add_task("convert", total=len(entries), current="")
        for entry in entries:
            progress.update(task, current=entry.scenario_id)
            try:
                scenario = read_scenario_any_at(entry.file, entry.offset)
                report = convert_scenario(scenario, args.out, force=args.force)
                results.append({k: report.get(k) for k in ("scenario_id", "skipped", *SUMMARY_KEYS)})
            except ConversionError as exc:
                failures.append({"scenario_id": entry.scenario_id, "reason": exc.reason, "message": str(exc)})
            except InputError as exc:
                reason = "netconvert_failed" if "netconvert" in str(exc) else "bad_input"
                failures.append({"scenario_id": entry.scenario_id, "reason": reason, "message": str(exc)})
            except Exception as exc:  # a converter bug: record it, keep going, show it
                failures.append({"scenario_id": entry.scenario_id, "reason": "internal_error",
                                 "message": f"{type(exc).__name__}: {exc}"})
            progress.advance(task)
    Path(args.out).mkdir(parents=True, exist_ok=True)
    (Path(args.out) / "convert_failures.json").write_text(json.dumps(failures, indent=1) + "\n")
    summary = {"converted": len(results), "failed": len(failures), "results": results, "failures": failures}
    if args.json:
        json.dump(summary, sys.stdout, sort_keys=True)
        sys.stdout.write("\n")
    else:
        print(f"{len(results)} converted, {len(failures)} failed (reasons in {Path(args.out) / 'convert_failures.json'})")
        for f in failures:
            where = f["scenario_id"] or f"{f['file']}:{f['offset']}"
            print(f"  {where}: {f['reason']}: {f['message']}", file=sys.stderr)
    if not failures:
        return 0
    return 1 if results else InputError.exit_code  # 1: some failed; 2: nothing could be converted
