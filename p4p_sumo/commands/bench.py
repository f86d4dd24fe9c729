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
    parser.add_argument("--sweep-agents", action="store_true",
                        help="run every scenario of --data (scenes of different sizes) and fit, per timed "
                        "part, ms/step = constant + per-agent cost x valid agents per step (least squares)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from p4p_sumo.simulation.closed_loop import set_step_clock

    previous = set_step_clock(args.clock)
    try:
        return _sweep(args) if args.sweep_agents else _bench_one(args)
    finally:
        set_step_clock(previous)


def _bench_one(args: argparse.Namespace) -> int:
    from p4p_sumo.simulation.replay_floor import replay_floor_ms_per_step
    from p4p_sumo.simulation.runner import prepare_scenario, run_prepared, window_run_inputs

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


def valid_agents_per_step(output) -> float:
    """Mean number of agents other than the ego in the world over the run's steps (the window's
    current step is ``HISTORY_STEPS - 1``; the run's steps follow it)."""
    from p4p_sumo.trajectory import HISTORY_STEPS

    steps = output.result.steps
    valid = output.realised_valid[:, HISTORY_STEPS : HISTORY_STEPS + steps]
    return float(valid.sum(axis=0).mean()) - 1.0 if steps else 0.0


def fit_per_agent_cost(agents: list[float], ms: list[float]) -> tuple[float, float]:
    """Least-squares ``ms = constant + per_agent x agents``: (constant ms, ms per agent)."""
    import numpy as np

    per_agent, constant = np.polyfit(np.asarray(agents, dtype=float), np.asarray(ms, dtype=float), 1)
    return float(constant), float(per_agent)


def _sweep(args: argparse.Namespace) -> int:
    from p4p_sumo.converters.dataset import index_entries
    from p4p_sumo.simulation.runner import prepare_scenario, run_prepared

    options = run_options_from_args(args)
    rows = []
    for entry in index_entries(args.data):
        scenario, network = prepare_scenario(args.data, entry.scenario_id)
        outputs = [run_prepared(scenario, network, options) for _ in range(max(args.repeat, 1))]
        ms = {k: sorted(o.result.ms_per_step[k] for o in outputs)[len(outputs) // 2] for k in outputs[0].result.ms_per_step}
        ms["record"] = max(ms["total"] - sum(ms[k] for k in TIMED_PARTS), 0.0)
        rows.append({"scenario_id": entry.scenario_id, "agents_per_step": round(valid_agents_per_step(outputs[0]), 1),
                     "steps": outputs[0].result.steps, "ms_per_step": {k: round(v, 3) for k, v in ms.items()}})
    if len(rows) < 2:
        print("p4p-sumo bench --sweep-agents: needs at least 2 scenarios in --data", file=sys.stderr)
        return 2
    parts = (*TIMED_PARTS, "record", "total")
    agents = [r["agents_per_step"] for r in rows]
    fits = {k: fit_per_agent_cost(agents, [r["ms_per_step"][k] for r in rows]) for k in parts}
    report = {"predictor": args.predictor, "agents": args.agents, "clock": args.clock, "scenes": rows,
              "fit": {k: {"constant_ms": round(c, 3), "ms_per_agent": round(m, 4)} for k, (c, m) in fits.items()}}
    if args.json:
        json.dump(report, sys.stdout)
        sys.stdout.write("\n")
        return 0
    print(f"{args.predictor}+{args.agents}, {len(rows)} scenes, {args.clock} clock, median of {max(args.repeat, 1)}")
    print("scenario_id        agents/step  " + "  ".join(f"{k:>7}" for k in parts))
    for r in rows:
        print(f"{r['scenario_id']:<18} {r['agents_per_step']:>11.1f}  " + "  ".join(f"{r['ms_per_step'][k]:7.2f}" for k in parts))
    print("fit: ms/step = constant + per-agent x agents/step")
    for k, (c, m) in fits.items():
        print(f"  {k:<8} {c:7.2f} + {m:.4f} N")
    return 0
