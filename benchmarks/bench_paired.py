"""Old code against new, timed back to back: ``p4p-sumo bench`` runs of each case alternated.

Why: on a shared 2-core machine the time of the same run swings 10-30% from one minute to the
next, far more than most single changes gain. A ratio of two runs made one right after the other
moves much less. Each round runs old then new (new then old in even rounds) once per case; the
table gives the median CPU ms/step of each side and the median (min-max) of the rounds' ratios.

    python benchmarks/bench_paired.py --old /path/to/old/checkout --rounds 3 \\
        --case "busy|--data DIR --scenario ba7bfa2b63742653|cv" --case "womd|--data FILE|p4p"

``--old``: a checkout of the old code, put first on PYTHONPATH for its runs (the package
``p4p_sumo`` is imported from there; the installed ``p4p_sumo.converters`` stays the new one).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess


def bench_ms_per_step(old_checkout: str | None, args: list[str], predictor: str, max_steps: int) -> float:
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    if old_checkout:
        env["PYTHONPATH"] = old_checkout
    cmd = ["p4p-sumo", "bench", *args, "--predictor", predictor, "--max-steps", str(max_steps), "--repeat", "1",
           "--clock", "cpu", "--json"]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True, env=env).stdout
    return float(json.loads(out.strip().splitlines()[-1])["ms_per_step"]["total"])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--old", required=True, help="checkout of the old code")
    parser.add_argument("--case", action="append", required=True, metavar="LABEL|BENCH ARGS|PREDICTOR")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--max-steps", type=int, default=40)
    args = parser.parse_args(argv)
    print("| case | predictor | old CPU ms/step | new | new / old (min-max) |")
    print("|---|---|---|---|---|")
    for case in args.case:
        label, bench_args, predictor = case.split("|")
        times: dict[str, list[float]] = {"old": [], "new": []}
        ratios = []
        for r in range(args.rounds):
            pair = {}
            for side in ("old", "new") if r % 2 == 0 else ("new", "old"):
                pair[side] = bench_ms_per_step(args.old if side == "old" else None, bench_args.split(), predictor,
                                               args.max_steps)
                times[side].append(pair[side])
            ratios.append(pair["new"] / pair["old"])
        print(f"| {label} | {predictor} | {statistics.median(times['old']):.1f} | {statistics.median(times['new']):.1f} "
              f"| {statistics.median(ratios):.2f} ({min(ratios):.2f}-{max(ratios):.2f}) |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
