"""``p4p-sumo bench``: where the time of a closed-loop step goes, against the replay floor."""

from __future__ import annotations

import argparse
import json
import sys
import time

from p4p_sumo.commands.common import add_json_option, positive_int
from p4p_sumo.commands.run import add_run_options, run_options_from_args

#: The loop's timed parts; ``total`` less their sum is the ``record`` line (step record, log entry).
TIMED_PARTS = ("sumo", "predict", "plan", "agents")


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "bench",
        help="time a closed-loop run (ms per step: sumo, predict, plan, agents) against the replay floor",
        description="Runs the closed loop on one scenario and prints the mean milliseconds per step "
        "split into sumo / predict / plan / agents, the wall time of the whole run including "
        "start-up, and the floor: the same agents moved by moveToXY from the log with no "
        "prediction or planning.",
    )
    add_run_options(parser)
    add_json_option(parser)
    parser.add_argument("--repeat", type=positive_int, default=1, help="runs to average (default 1)")
    parser.add_argument("--clock", choices=("wall", "cpu"), default="wall",
                        help="time the loop's steps by wall time (default) or by this process's CPU time "
                        "(a loaded machine does not inflate it; the floor stays wall time)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from p4p_sumo.simulation.replay_floor import replay_floor_ms_per_step
    from p4p_sumo.simulation.runner import prepare_scenario, run_prepared, window_run_inputs

    from p4p_sumo.simulation.closed_loop import set_step_clock

    set_step_clock(args.clock)
    scenario, network = prepare_scenario(args.data, args.scenario)
    options = run_options_from_args(args)
    walls, splits = [], []
    for _ in range(max(args.repeat, 1)):
        tic = time.perf_counter()
        output = run_prepared(scenario, network, options)
        walls.append(time.perf_counter() - tic)
        splits.append(output.result.ms_per_step)
    floor = replay_floor_ms_per_step(*window_run_inputs(scenario, network, options.start_step), args.max_steps)
    mean = {k: round(sum(s[k] for s in splits) / len(splits), 3) for k in splits[0]}
    # What no part times: the step record for the metrics and the step-log entry.
    mean["record"] = round(max(mean["total"] - sum(mean[k] for k in TIMED_PARTS), 0.0), 3)
    report = {
        "scenario_id": scenario.scenario_id,
        "predictor": args.predictor,
        "agents": args.agents,
        "steps": output.result.steps,
        "ms_per_step": mean,
        "clock": args.clock,
        "floor_ms_per_step": round(floor, 3),
        "ratio_to_floor": round(mean["total"] / floor, 2) if floor > 0 else None,
        "run_wall_s": round(sum(walls) / len(walls), 3),
    }
    if args.json:
        json.dump(report, sys.stdout)
        sys.stdout.write("\n")
    else:
        m = report["ms_per_step"]
        print(
            f"{report['scenario_id']} {report['predictor']}+{report['agents']}, {report['steps']} steps: "
            f"{m['total']:.2f} ms/step (sumo {m['sumo']:.2f}, predict {m['predict']:.2f}, plan {m['plan']:.2f}, "
            f"agents {m['agents']:.2f}, record {m['record']:.2f}; {args.clock} clock); floor {report['floor_ms_per_step']:.2f} ms/step "
            f"(x{report['ratio_to_floor']}); whole run {report['run_wall_s']:.2f} s incl. start-up"
        )
    return 0
