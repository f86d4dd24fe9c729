"""Converter fidelity and speed on the "hard" generated set (issue 16): the map kinds and
traffic real WOMD has and the bundled set lacks.

Make the set (not committed; about 40 MB for 60 scenarios, 15 of each kind), then measure it:

    p4p-sumo synth --out /tmp/hard --count 60 --seed 16 --kinds overpass uturn4 roundabout junction_chain --traffic busy
    python benchmarks/bench_hard_set.py --data /tmp/hard

Every scenario is converted from scratch (``force=True``) into a temporary folder. Prints one
line per scenario that misses a target, the worst value of each fidelity figure over the set,
and the conversion time (median and max). Targets: ``path_error_max_m`` <=
0.05, ``connectivity`` 1.0, ``conflict_coverage`` >= 0.99, ``false_conflicts`` 0, <= 2 s per
scenario. Exit code 1 when a target is missed.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from p4p_sumo.converters.convert import convert_scenario  # noqa: E402
from p4p_sumo.converters.dataset import index_entries, load_scenario  # noqa: E402

TARGETS = {"path_error_max_m": (max, 0.05), "connectivity": (min, 1.0), "conflict_coverage": (min, 0.99),
           "false_conflicts": (max, 0), "seconds": (max, 2.0)}


def misses(report: dict) -> list[str]:
    out = []
    for key, (worst, target) in TARGETS.items():
        value = report[key]
        if (worst is max and value > target) or (worst is min and value < target):
            out.append(f"{key} {value}")
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", nargs="+", required=True)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    entries = list(index_entries(args.data))
    if not entries:
        print(f"no scenarios in {' '.join(args.data)}", file=sys.stderr)
        return 2
    reports = []
    with tempfile.TemporaryDirectory() as tmp:
        for e in entries:
            report = convert_scenario(load_scenario(args.data, e.scenario_id), tmp, force=True)
            reports.append(report)
            missed = misses(report)
            if missed:
                print(f"{e.scenario_id}: misses {', '.join(missed)}", file=sys.stderr)
    summary = {key: (worst(r[key] for r in reports)) for key, (worst, _) in TARGETS.items()}
    summary["seconds_median"] = statistics.median(r["seconds"] for r in reports)
    summary["scenarios"] = len(reports)
    summary["scenarios_missing_a_target"] = sum(bool(misses(r)) for r in reports)
    if args.json:
        print(json.dumps(summary))
    else:
        print("  ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in summary.items()))
    return 1 if summary["scenarios_missing_a_target"] else 0


if __name__ == "__main__":
    sys.exit(main())
