"""Issue 19's step-time targets in one table, and the paper-scale extrapolation.

    python benchmarks/bench_step_targets.py [--scene NAME=DATA:SCENARIO_ID ...]
        [--predictors cv,tnt,densetnt,p4p-norelation,p4p] [--max-steps 40] [--repeat 3] [--json]

Each (scene, predictor) runs ``p4p-sumo bench --clock cpu --json`` in its own process (process CPU
time per step, so a loaded machine inflates it less; the mean of ``--repeat`` runs) with the
default reactive agents, and is printed beside its target and its ratio to the bare libsumo
step (the replay floor, measured in the same ``bench`` run, wall clock).

Default scenes: ``busy``, a generated busy uturn4 junction with 97 valid agents a step
(ba7bfa2b63742653 of ``p4p-sumo synth --count 2 --seed 5 --kinds overpass uturn4 --traffic
busy``, generated into ``$P4P_SUMO_CACHE/bench-busy`` on first use), and ``womd``, the real WOMD
sample (50 valid agents a step) where ``../shared/data/womd/`` holds it.

Paper scale: the P4P paper closes the loop on about 6,200 real WOMD scenarios with 5 predictors.
The extrapolation is scenarios x the sum over the predictors of (80 steps x ms/step + the run's
start-up and metrics), at each scene's measured cost, so the two scenes bracket real scenes of
50-100 agents.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

#: CPU ms/step targets of issue 19 (with reactive agents).
TARGET_MS_PER_STEP = {"cv": 8.0, "p4p": 12.0, "p4p-norelation": 12.0, "tnt": 30.0, "densetnt": 30.0}
PAPER_SCENARIOS = 6200
PAPER_PREDICTORS = ("cv", "tnt", "densetnt", "p4p-norelation", "p4p")
RUN_STEPS = 80
BUSY_SCENARIO = "ba7bfa2b63742653"
WOMD_SAMPLE = Path(__file__).resolve().parents[2] / "shared" / "data" / "womd" / "motion_data_one_scenario.tfrecord"
WOMD_SAMPLE_ID = "637f20cafde22ff8"


def default_scenes() -> list[str]:
    from p4p_sumo.converters.scenario_index import default_cache_dir

    busy = default_cache_dir() / "bench-busy"
    if not any(busy.glob("*.tfrecord*")):
        subprocess.run(["p4p-sumo", "synth", "--out", str(busy), "--count", "2", "--seed", "5",
                        "--kinds", "overpass", "uturn4", "--traffic", "busy"], check=True, capture_output=True)
    scenes = [f"busy={busy}:{BUSY_SCENARIO}"]
    if WOMD_SAMPLE.is_file():
        scenes.append(f"womd={WOMD_SAMPLE}:{WOMD_SAMPLE_ID}")
    else:  # said, not silent: a table without the real scene must not pass for the full one
        print(f"bench_step_targets: the womd scene is left out: no WOMD sample at {WOMD_SAMPLE} "
              f"(name it with --scene womd=FILE:{WOMD_SAMPLE_ID})", file=sys.stderr)
    return scenes


def scene_parser(doc: str, predictors: str) -> argparse.ArgumentParser:
    """The options the scene benchmarks share: ``--scene`` (repeatable), ``--predictors``,
    ``--max-steps`` and ``--json``; the description is ``doc``'s first paragraph."""
    parser = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    parser.add_argument("--scene", action="append", metavar="NAME=DATA:SCENARIO_ID",
                        help="a scene (repeatable; default: busy and womd, bench_step_targets.py's docstring)")
    parser.add_argument("--predictors", default=predictors)
    parser.add_argument("--max-steps", type=int, default=40)
    parser.add_argument("--json", action="store_true")
    return parser


def parse_scenes(specs: list[str] | None) -> list[tuple[str, str, str]]:
    """``(name, data, scenario id)`` of each ``NAME=DATA:SCENARIO_ID`` (default: ``default_scenes``)."""
    scenes = []
    for spec in specs or default_scenes():
        name, _, where = spec.partition("=")
        data, _, scenario_id = where.rpartition(":")
        scenes.append((name, data, scenario_id))
    return scenes


def bench(data: str, scenario_id: str, predictor: str, max_steps: int, repeat: int) -> dict:
    cmd = ["p4p-sumo", "bench", "--data", data, "--scenario", scenario_id, "--predictor", predictor,
           "--max-steps", str(max_steps), "--repeat", str(repeat), "--clock", "cpu", "--json"]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    parser = scene_parser(__doc__, ",".join(PAPER_PREDICTORS))
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)
    rows = []
    for name, data, scenario_id in parse_scenes(args.scene):
        for predictor in args.predictors.split(","):
            report = bench(data, scenario_id, predictor, args.max_steps, args.repeat)
            # run_wall_s is one whole run (start-up included, wall clock); its steps' share is
            # taken out to leave the start-up.
            steps_s = report["ms_per_step"]["total"] * report["steps"] / 1000.0
            rows.append({"scene": name, "predictor": predictor, **report,
                         "start_up_s": round(max(report["run_wall_s"] - steps_s, 0.0), 3)})
    if args.json:
        print(json.dumps(rows))
        return 0
    print("| scene | predictor | CPU ms/step (sumo, predict, plan, agents, record) | floor ms | ratio | target | met |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        m = r["ms_per_step"]
        target = TARGET_MS_PER_STEP.get(r["predictor"])
        met = "-" if target is None else ("yes" if m["total"] <= target else "no")
        print(f"| {r['scene']} | {r['predictor']} | {m['total']:.1f} ({m['sumo']:.1f}, {m['predict']:.1f}, {m['plan']:.1f}, "
              f"{m['agents']:.1f}, {m['record']:.1f}) | {r['floor_ms_per_step']:.2f} | x{r['ratio_to_floor']} | "
              f"{'-' if target is None else f'<= {target:g}'} | {met} |")
    for scene in dict.fromkeys(r["scene"] for r in rows):
        mine = {r["predictor"]: r for r in rows if r["scene"] == scene}
        if all(p in mine for p in PAPER_PREDICTORS):
            per_scenario_s = sum(RUN_STEPS * mine[p]["ms_per_step"]["total"] / 1000.0 + mine[p]["start_up_s"]
                                 for p in PAPER_PREDICTORS)
            print(f"paper scale at {scene}'s cost: {PAPER_SCENARIOS} scenarios x {len(PAPER_PREDICTORS)} predictors = "
                  f"{PAPER_SCENARIOS * per_scenario_s / 3600.0:.1f} core-hours ({per_scenario_s:.1f} s per scenario)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
