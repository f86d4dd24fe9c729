"""Timing of ``render`` on a whole run (not a unit test): the issue's bar is an 80-step GIF in
at most 20 s on the 2-core development machine.

The run is made first (untimed, as ``render --from-run`` would have it from disk); then the
rendering into the file is timed: figure and map set-up, every frame, palette and encoding.
Default: bundled scenario 63eea32ffa1a8e1a (signals, 80 steps with cv, the ego drives ~80 m).

    python benchmarks/bench_render.py [--scenario ID] [--data PATH] [--format gif|mp4]
                                      [--follow-ego] [--repeats 1] [--out FILE]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
from pathlib import Path

from p4p_sumo.render.live import record_runs
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.render.output import render_to_file

DEFAULT_SCENARIO = "63eea32ffa1a8e1a"
BUDGET_S = 20.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=DEFAULT_SCENARIO)
    parser.add_argument("--data", nargs="+", help="default: the bundled scenarios")
    parser.add_argument("--ego", type=int)
    parser.add_argument("--predictor", default="cv")
    parser.add_argument("--format", choices=("gif", "mp4"), default="gif")
    parser.add_argument("--follow-ego", action="store_true")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--out", help="keep the video here (default: a temporary file)")
    args = parser.parse_args()

    (recording,) = record_runs(args.data, args.scenario, [args.predictor], RunOptions(predictor=args.predictor, ego_track_id=args.ego))
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(args.out) if args.out else Path(tmp) / f"bench.{args.format}"
        times = []
        for _ in range(args.repeats):
            summary = render_to_file([recording], out, follow_ego=args.follow_ego)
            times.append(summary.seconds)
        seconds = statistics.median(times)
        verdict = "within" if seconds <= BUDGET_S * summary.frames / 80 else "OVER"
        print(f"render {args.format}{' --follow-ego' if args.follow_ego else ''}: scenario {args.scenario}, "
              f"{summary.frames} frames {summary.width_px}x{summary.height_px}, {summary.bytes / 1e6:.2f} MB: "
              f"{seconds:.2f} s median of {args.repeats} ({1e3 * seconds / summary.frames:.0f} ms/frame; "
              f"{verdict} the {BUDGET_S:.0f} s budget for 80 frames)")


if __name__ == "__main__":
    main()
