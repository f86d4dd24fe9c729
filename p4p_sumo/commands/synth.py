"""``p4p-sumo synth``: write synthetic WOMD scenarios (procedural maps, SUMO-driven traffic).

The files are TFRecords of WOMD ``Scenario`` records in the real schema, so
``p4p-sumo scenarios --data DIR`` and every other command read them like real data; with
``--format tf_example`` or ``--format scenarionet`` the same scenarios are written in WOMD's
tf.Example format or as a ScenarioNet database (``p4p_sumo.synth.formats``), for round trips. The same
``--seed``, ``--count`` and ``--kinds`` give byte-identical files (any ``--workers``).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter

from p4p_sumo.errors import InputError
from p4p_sumo.synth.maps import DEFAULT_KINDS, MAP_KINDS
from p4p_sumo.synth.profiles import DEFAULT_TRAFFIC, TRAFFIC_PROFILES
from p4p_sumo.commands.common import add_json_option, non_negative_int, output_dir, positive_int


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "synth",
        help="generate synthetic WOMD scenarios (lane-level maps, SUMO-driven agents)",
        description="Generate WOMD Scenario records: procedural intersections drawn lane by lane "
        "as WOMD draws them, vehicles and cyclists from SUMO's traffic and junction models on the "
        "converted network, pedestrians taking gaps at crosswalks. Kinds are dealt round-robin.",
    )
    parser.add_argument("--out", required=True, type=output_dir, metavar="DIR", help="output directory (created)")
    parser.add_argument("--count", type=positive_int, default=10, help="number of scenarios (default 10)")
    parser.add_argument("--seed", type=non_negative_int, default=0, help="random seed (default 0)")
    parser.add_argument("--kinds", nargs="+", choices=MAP_KINDS, default=list(DEFAULT_KINDS), metavar="KIND",
                        help=f"map kinds, dealt round-robin (known: {' '.join(MAP_KINDS)}; "
                             f"default: {' '.join(DEFAULT_KINDS)})")
    parser.add_argument("--per-file", type=positive_int, default=100, metavar="N",
                        help="scenarios per TFRecord file (default 100)")
    parser.add_argument("--workers", type=positive_int, default=None,
                        help="worker processes (default: one per CPU; libsumo runs one simulation per process)")
    parser.add_argument("--gzip", action="store_true",
                        help="gzip-compress the files (about 4x smaller; the reader detects it)")
    parser.add_argument("--format", dest="output_format", choices=("scenario", "tf_example", "scenarionet"),
                        default="scenario",
                        help="scenario: WOMD Scenario TFRecords (default); tf_example: WOMD tf.Example "
                             "TFRecords (no lane graph: the reader infers it); scenarionet: a ScenarioNet "
                             "database (sd_*.pkl, dataset_summary.pkl, dataset_mapping.pkl)")
    parser.add_argument("--traffic", choices=sorted(TRAFFIC_PROFILES), default=DEFAULT_TRAFFIC,
                        help="traffic profile: normal (default) or busy (about twice the flows, pedestrian "
                        "groups, rows of parked cars off the lanes, and fragmented tracks as WOMD has them; "
                        "150-250 tracks in the busiest scenes)")
    parser.add_argument("--duration-s", type=float, default=None, metavar="S",
                        help="record length in seconds, 9.1 (WOMD's 91 steps, the default) to 40; e.g. 19.9 for "
                             "WOMD's 20 s records of 199 steps (run them with --start-step, docs/scenario.md "
                             "\"Long records\")")
    add_json_option(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from p4p_sumo.synth.formats import write_generated

    if args.count < 1:
        raise InputError(f"--count {args.count}: must be at least 1")
    if args.per_file < 1:
        raise InputError(f"--per-file {args.per_file}: must be at least 1")
    if args.seed < 0:
        raise InputError(f"--seed {args.seed}: must be non-negative")
    num_steps = _num_steps(args.duration_s)
    start = time.perf_counter()
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    from p4p_sumo.commands.progress import make_progress

    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
               TimeRemainingColumn())
    with make_progress(*columns, transient=True, disable=args.json) as progress:
        task = progress.add_task("synth", total=args.count)
        results = write_generated(args.out, args.count, args.seed, args.output_format, kinds=args.kinds,
                                  per_file=args.per_file, workers=args.workers, compress=args.gzip,
                                  traffic_profile=args.traffic, num_steps=num_steps,
                                  progress=lambda _result: progress.advance(task))
    elapsed = time.perf_counter() - start
    conflicts = sum(r.conflict for r in results)
    if args.json:
        json.dump({
            "out": str(args.out),
            "seed": args.seed,
            "scenarios": [{"scenario_id": r.scenario_id, "kind": r.kind, "conflict": r.conflict,
                           "pet_s": r.pet_s if r.pet_s != float("inf") else None,
                           "sumo_collisions": r.collisions} for r in results],
            "conflict_share": conflicts / len(results),
            "scenarios_per_s": len(results) / elapsed,
        }, sys.stdout)
        sys.stdout.write("\n")
        return 0
    kinds = Counter(r.kind for r in results)
    print(f"wrote {len(results)} scenario(s) to {args.out} in {elapsed:.1f} s "
          f"({len(results) / elapsed:.2f} scenarios/s)")
    print("kinds: " + ", ".join(f"{k} {kinds[k]}" for k in MAP_KINDS if kinds[k]))
    print(f"crossing conflict between the objects of interest: {conflicts}/{len(results)} "
          f"({100.0 * conflicts / len(results):.0f}%)")
    return 0


def _num_steps(duration_s: float | None) -> int:
    """Steps of a record of ``duration_s`` seconds at 10 Hz (9.1 s: 91 steps); InputError outside 9.1..40 s."""
    from p4p_sumo.scenario import STEP_S, WOMD_NUM_STEPS
    from p4p_sumo.synth.traffic import RECORD_S

    if duration_s is None:
        return WOMD_NUM_STEPS
    steps = int(round(duration_s / STEP_S)) if duration_s == duration_s else -1  # NaN: refused below
    if not WOMD_NUM_STEPS <= steps <= int(round(RECORD_S / STEP_S)):
        raise InputError(f"--duration-s {duration_s:g}: must lie in {WOMD_NUM_STEPS * STEP_S:g}..{RECORD_S:g} s "
                         f"(a record of {WOMD_NUM_STEPS} to {int(round(RECORD_S / STEP_S))} steps at 10 Hz)")
    return steps
