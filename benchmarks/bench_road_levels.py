"""Following road levels in a run, old code against new, replayed in one process (not a unit test).

    python benchmarks/bench_road_levels.py --old /path/to/old/checkout [--scenario 81feac7c119c82b1]
        [--predictor cv] [--max-steps 40] [--pairs 5]

Runs the closed loop once on a two-level map (default: the bundled 81feac7c119c82b1) and keeps
every call of ``RoadLevels.follow_paths`` (the planner's, the predictors', the agents' and the
step record's) and ``RoadLevels.follow`` (the loop's, every agent each step), in order, with
their answers. It then replays them on a fresh ``RoadLevels`` of the new code and of the old
checkout's ``p4p_sumo/sumo/road_levels.py`` (loaded from its file; its other imports are the
new tree's), old and new alternated ``--pairs`` times. It prints the CPU seconds of each side
(medians), the median ratio new/old (min-max), and whether both sides gave every recorded answer
to the bit. A fresh ``RoadLevels`` each pass counts what a run pays once (its cells, its kept
answers) as a run does.
"""

from __future__ import annotations

import argparse
import importlib.util
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_scenario, run_prepared
from p4p_sumo.sumo import road_levels


def recorded_calls(data, scenario: str, predictor: str, max_steps: int):
    """``(levels, calls)``: the run's ``RoadLevels`` and its calls ``(kind, args, answer)``."""
    calls, seen = [], []
    follow_paths, follow = road_levels.RoadLevels.follow_paths, road_levels.RoadLevels.follow

    def recording_paths(self, xy, heading_rad, start_road_z_m, steps_needed=None):
        seen.append(self)
        answer = follow_paths(self, xy, heading_rad, start_road_z_m, steps_needed)
        calls.append(("paths", [np.array(a, copy=True) if a is not None else None
                                for a in (xy, heading_rad, start_road_z_m, steps_needed)], answer.copy()))
        return answer

    def recording_one(self, xy, heading_rad, previous_road_z_m):
        seen.append(self)
        answer = follow(self, xy, heading_rad, previous_road_z_m)
        calls.append(("one", [np.array(a, copy=True) for a in (xy, heading_rad, previous_road_z_m)], answer.copy()))
        return answer

    road_levels.RoadLevels.follow_paths, road_levels.RoadLevels.follow = recording_paths, recording_one
    try:
        found, network = prepare_scenario(data, scenario)
        run_prepared(found, network, RunOptions(predictor=predictor, max_steps=max_steps))
    finally:
        road_levels.RoadLevels.follow_paths, road_levels.RoadLevels.follow = follow_paths, follow
    if not seen:
        raise SystemExit(f"scenario {scenario}: its map has one road level, nothing is followed")
    return seen[0], calls


def old_module(checkout: str):
    path = Path(checkout) / "p4p_sumo" / "sumo" / "road_levels.py"
    spec = importlib.util.spec_from_file_location("old_road_levels", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def replay(module, levels, calls) -> tuple[float, int]:
    """CPU seconds of the calls on a fresh ``module.RoadLevels`` of ``levels``' samples, and how
    many answers differ from the recorded ones."""
    tic = time.process_time()
    fresh = module.RoadLevels(levels.xy, levels.road_z_m, levels.heading_rad, module.SampleGrid.of(levels.xy),
                              levels.upper_lane_ids)
    differ = 0
    for kind, args, answer in calls:
        if kind == "paths":
            got = fresh.follow_paths(*args[:3], steps_needed=args[3])
        else:
            got = fresh.follow(*args)
        differ += not np.array_equal(got, answer, equal_nan=True)
    return time.process_time() - tic, differ


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--old", required=True, help="checkout of the old code")
    parser.add_argument("--data", nargs="+", default=None, help="scenario files (default: the bundled set)")
    parser.add_argument("--scenario", default="81feac7c119c82b1")
    parser.add_argument("--predictor", default="cv")
    parser.add_argument("--max-steps", type=int, default=40)
    parser.add_argument("--pairs", type=int, default=5)
    args = parser.parse_args(argv)
    levels, calls = recorded_calls(args.data, args.scenario, args.predictor, args.max_steps)
    sides = {"old": old_module(args.old), "new": road_levels}
    seconds: dict[str, list[float]] = {"old": [], "new": []}
    differ = {side: replay(module, levels, calls)[1] for side, module in sides.items()}
    for _ in range(args.pairs):
        for side, module in sides.items():
            seconds[side].append(replay(module, levels, calls)[0])
    ratios = [n / o for o, n in zip(seconds["old"], seconds["new"])]
    print(f"{args.scenario} {args.predictor}, {args.max_steps} steps, {len(calls)} calls: "
          f"old {statistics.median(seconds['old']):.3f} s, new {statistics.median(seconds['new']):.3f} s CPU, "
          f"new / old {statistics.median(ratios):.2f} ({min(ratios):.2f}-{max(ratios):.2f}); "
          f"answers differing from the run's: old {differ['old']}, new {differ['new']}")
    return 0 if not any(differ.values()) else 1


if __name__ == "__main__":
    raise SystemExit(main())
