"""``p4p-sumo evaluate tnt|densetnt``: open-loop figures of a weights file on your own scenarios.

Why a command of its own: the README and ``docs/trajectory_predictors.md`` state minADE / minFDE
/ miss rate of the shipped weights against Constant Velocity on a held-out set; with this a user
re-measures them (or scores weights of their own) on any data without training. It is exactly
the scoring of ``p4p-sumo train --test-data``: every scenario of ``--data`` is held out, every
agent valid at step 10 and at step 90 except the SDC is scored, the model through the full
inference path (6 selected samples) and Constant Velocity on the same agents by the same code
(``p4p_sumo.trajectory_models.train.evaluate``).
"""

from __future__ import annotations

import argparse
import json
import sys

from converters.errors import InputError
from p4p_sumo.commands.common import add_data_option, add_json_option


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "evaluate", help="open-loop minADE / minFDE / miss rate of TNT or DenseTNT weights vs Constant Velocity",
        description="Score a TNT or DenseTNT weights file (default: the shipped one) on every scenario of --data, "
        "open loop: minADE, minFDE and miss rate (2 m at 8 s) of the model and of Constant Velocity on the same "
        "agents (all agents seen at steps 10 and 90 except the SDC), overall and per agent type.",
    )
    parser.add_argument("model", choices=("tnt", "densetnt"), help="which model the weights are")
    add_data_option(parser)
    parser.add_argument("--weights", metavar="FILE", help="weights file (default: the shipped weights)")
    parser.add_argument("--device", choices=("cpu", "cuda"), help="default: cuda when available, else cpu")
    add_json_option(parser)
    parser.set_defaults(func=run_evaluate)


def run_evaluate(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from converters.dataset import index_entries
    from converters.womd_reader import read_scenario_at
    from p4p_sumo.trajectory_models.train import TrainConfig, build_dataset, evaluate, resolve_device
    from p4p_sumo.trajectory_models.weights import default_weights, load_weights

    net, _meta = load_weights(args.model, args.weights)
    device = resolve_device(args.device)
    net = net.to(device)
    entries = index_entries(args.data)
    config = TrainConfig(kind=args.model, model=net.config)
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    with Progress(*columns, console=Console(stderr=True), transient=True, disable=args.json) as progress:
        task = progress.add_task("reading scenarios", total=len(entries))
        examples = build_dataset((read_scenario_at(e.file, e.offset) for e in entries), config,
                                 on_scenario=lambda _s: progress.advance(task), hold_out_all=True).val
    figures = evaluate(net, examples, device)
    scored = figures["model"]["agents"]
    if scored == 0:
        raise InputError(f"--data: none of the {len(entries)} scenario(s) has an agent (other than the SDC) "
                         "seen at step 10 and 8 s later: nothing to score")
    weights = str(args.weights or default_weights(args.model))
    if args.json:
        # Figures keyed by predictor name: {"densetnt": {...}, "cv": {...}, "by_type": {...}}.
        named = lambda block: {args.model: block["model"], "cv": block["cv"]}  # noqa: E731
        json.dump({"model": args.model, "weights": weights, "scenarios": len(entries), **named(figures),
                   "by_type": {t: named(b) for t, b in figures["by_type"].items()}}, sys.stdout)
        sys.stdout.write("\n")
        return 0
    print(f"{args.model} ({weights}) on {len(entries)} scenario(s), {scored} scored agents, open loop, 6 samples, 8 s:")
    rows = [("all", figures)] + list(figures["by_type"].items())
    for label, block in rows:
        n = block["model"]["agents"]
        for who, name in (("model", args.model), ("cv", "cv")):
            m = block[who]
            print(f"  {label:10s} {name:8s} minADE {m['min_ade_m']:.3f} m  minFDE {m['min_fde_m']:.3f} m  "
                  f"miss rate {m['miss_rate']:.1%}  ({n} agents)")
    return 0
