"""``p4p-sumo render``: a picture (PNG, one step) or a video (GIF/MP4, the whole run) of a run.

The run is made here (the ``run`` options, one run per ``--compare`` predictor, side by side) or
read back from ``run --out`` directories (``--from-run DIR [DIR ...]``, side by side when
several), so runs of a batch can be illustrated afterwards.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from p4p_sumo.commands.common import non_negative_int, output_file, positive_float
from p4p_sumo.errors import InputError
from p4p_sumo.commands.run import add_run_options, run_options_from_args

#: Panels side by side at most: beyond 4, a 1280 px picture leaves too little of each run.
_MAX_PANELS = 4


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "render",
        help="draw a run: a PNG of one step, or a GIF/MP4 of every step",
        description="Draw the map, every agent (box by type, with its id), the ego and its plan, the "
        "predicted samples of the agents that conflict with the plan, the cross points and the "
        "yield/pass relation of each conflicting agent. The run is made live with the run "
        "options, or read from `run --out` directories with --from-run.",
    )
    add_run_options(parser)
    parser.add_argument("--out", required=True, type=output_file, metavar="FILE", help="FILE.png (one step), FILE.gif or FILE.mp4 (the run)")
    parser.add_argument("--step", type=non_negative_int, metavar="N",
                        help="PNG: the simulation step to draw (default: the first step where the plan "
                        "yields to a predicted conflict, else the first with one)")
    parser.add_argument("--follow-ego", action="store_true",
                        help="keep each panel centred on its ego (a 90 m wide view) instead of a fixed view")
    parser.add_argument("--compare", metavar="NAME,NAME",
                        help="run these predictors on the same scenario and seed, side by side (replaces --predictor)")
    parser.add_argument("--from-run", nargs="+", metavar="DIR",
                        help="draw runs saved by `run --out DIR` instead of running (several: side by side); "
                        "the scenario is found in --data by the id in result.json")
    parser.add_argument("--fps", type=positive_float, default=10.0, help="video frames per second (default 10: real time)")
    parser.set_defaults(func=render)


def render(args: argparse.Namespace) -> int:
    from p4p_sumo.render.output import render_to_file
    from p4p_sumo.render.video import output_format

    out = Path(args.out)
    if output_format(out) != ".png" and args.step is not None:  # fail before any run
        raise InputError(f"--step {args.step}: only a .png shows one step (a {out.suffix} shows every step)")
    if not out.parent.is_dir():
        raise InputError(f"--out {out}: directory {out.parent} does not exist")
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn

    from p4p_sumo.commands.progress import make_progress

    # Progress: the runs (made here unless --from-run), then the frames of a video.
    with make_progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                       transient=True) as progress:
        recordings = _recordings(args, progress)
        frames_task = None

        def on_frame(done: int, total: int) -> None:
            nonlocal frames_task
            if frames_task is None:
                frames_task = progress.add_task("render frames", total=total)
            progress.update(frames_task, completed=done)

        summary = render_to_file(recordings, out, step=args.step, follow_ego=args.follow_ego, fps=args.fps,
                                 on_frame=on_frame)
    steps = summary.steps
    what = f"step {steps[0]}" if len(steps) == 1 else f"{summary.frames} frames (steps {steps[0]}..{steps[-1]})"
    print(f"wrote {summary.path} ({summary.width_px}x{summary.height_px}, {what}, "
          f"{summary.bytes / 1024:.0f} KiB) in {summary.seconds:.1f} s")
    return 0


def _recordings(args: argparse.Namespace, progress) -> list:
    from p4p_sumo.render.recording import RunRecording

    if args.from_run:
        if args.compare:
            raise InputError("--compare runs predictors; --from-run draws saved runs: give one of them")
        if len(args.from_run) > _MAX_PANELS:
            raise InputError(f"--from-run: at most {_MAX_PANELS} runs side by side ({len(args.from_run)} given)")
        return [RunRecording.from_run_dir(Path(d), args.data) for d in args.from_run]
    from p4p_sumo.render.live import record_runs

    predictors = [args.predictor]
    if args.compare:
        predictors = [p.strip() for p in args.compare.split(",") if p.strip()]
        if not predictors:
            raise InputError(f"--compare {args.compare!r}: expected NAME,NAME")
        if len(predictors) > _MAX_PANELS:
            raise InputError(f"--compare {args.compare}: at most {_MAX_PANELS} side by side ({len(predictors)} given)")
    runs_task = progress.add_task("render runs", total=len(predictors))
    return record_runs(args.data, args.scenario, predictors, run_options_from_args(args),
                       on_run_done=lambda _name: progress.advance(runs_task))
