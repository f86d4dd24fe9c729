"""``p4p-sumo evaluate relation|tnt|densetnt``: held-out figures of a weights file on your own scenarios.

Why a command of its own: the README and the docs state the figures of the shipped weights on
held-out data; with this a user re-measures them (or scores weights of their own) on any data
without training. Every scenario of ``--data`` is held out and scored exactly as the training
commands score their validation split (read and scored in chunks, so any amount of data fits in
memory; figures pool per agent / per pair, the same as one batch):

* ``tnt`` / ``densetnt`` (``p4p_sumo.trajectory_models.train.evaluate``, as ``train
  --test-data``): every agent valid at step 10 and at step 90 except the SDC, open loop, the
  model through its full inference path (6 selected samples) and Constant Velocity on the same
  agents by the same code: minADE, minFDE, miss rate (2 m at 8 s), overall and per type;
* ``relation`` (``p4p_sumo.relation.train.evaluate``): the labelled crossing pairs of the logged
  futures (the training labels, the same scenes), accuracy / precision / recall / F1 of "agent
  yields" at P >= 0.5 against the majority class, over all pairs and the non-trivial ones.
"""

from __future__ import annotations

import argparse
import json
import sys

from p4p_sumo.errors import InputError
from p4p_sumo.commands.common import add_data_option, add_json_option

MODELS = ("relation", "tnt", "densetnt")
#: Scenarios whose scenes are held in memory at once (a WOMD validation shard is ~150).
SCENARIOS_PER_CHUNK = 32


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "evaluate", help="held-out figures of relation / TNT / DenseTNT weights (TNT/DenseTNT against Constant Velocity)",
        description="Score a weights file (default: the shipped one) on every scenario of --data, held out. "
        "tnt/densetnt: open-loop minADE, minFDE and miss rate (2 m at 8 s) of the model and of Constant Velocity "
        "on the same agents (all agents seen at steps 10 and 90 except the SDC), overall and per agent type. "
        "relation: accuracy and F1 of 'agent yields' on the labelled crossing pairs, all and non-trivial.",
    )
    parser.add_argument("model", choices=MODELS, help="which model the weights are")
    add_data_option(parser)
    parser.add_argument("--weights", metavar="FILE", help="weights file (default: the shipped weights)")
    parser.add_argument("--device", choices=("cpu", "cuda"), help="default: cuda when available, else cpu")
    add_json_option(parser)
    parser.set_defaults(func=run_evaluate)


def run_evaluate(args: argparse.Namespace) -> int:
    from p4p_sumo.converters.dataset import index_entries

    entries = index_entries(args.data)
    if args.model == "relation":
        return _relation(args, entries)
    return _trajectory_model(args, entries)


def _scenarios(entries, json_mode: bool):
    """The scenarios of ``entries``, read lazily, with a progress bar on stderr."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn
    from p4p_sumo.commands.progress import make_progress

    from p4p_sumo.converters.input_formats import read_scenario_any_at

    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    with make_progress(*columns, transient=True, disable=json_mode) as progress:
        task = progress.add_task("reading scenarios", total=len(entries))
        seen: dict[str, str] = {}
        for e in entries:
            scenario = read_scenario_any_at(e.file, e.offset)
            if scenario.scenario_id in seen:  # the same data passed twice would count twice
                raise InputError(f"--data: scenario {scenario.scenario_id} is in {seen[scenario.scenario_id]} "
                                 f"and in {e.file}: pass each file once")
            seen[scenario.scenario_id] = str(e.file)
            yield scenario
            progress.advance(task)


def _print_json(obj: dict) -> None:
    json.dump(obj, sys.stdout)
    sys.stdout.write("\n")


def _chunks(items, size: int):
    """Lists of up to ``size`` consecutive items: the scenes of one chunk of scenarios are scored
    and dropped before the next chunk is read, so memory stays flat on a data set of any size."""
    chunk = []
    for item in items:
        chunk.append(item)
        if len(chunk) == size:
            yield chunk
            chunk = []
    if chunk:
        yield chunk


def _trajectory_model(args: argparse.Namespace, entries) -> int:
    from p4p_sumo.models.training import resolve_device
    from p4p_sumo.trajectory_models.train import AgentErrors, TrainConfig, agent_errors, scenario_examples
    from p4p_sumo.trajectory_models.weights import default_weights, load_weights

    net, _meta = load_weights(args.model, args.weights)
    device = resolve_device(args.device)
    net = net.to(device)
    config = TrainConfig(kind=args.model, model=net.config)
    parts = []
    for chunk in _chunks(_scenarios(entries, args.json), SCENARIOS_PER_CHUNK):
        parts.append(agent_errors(net, [e for scenario in chunk for e in scenario_examples(scenario, config)], device))
    figures = AgentErrors.concatenate(parts).summary()
    scored = figures["model"]["agents"]
    if scored == 0:
        raise InputError(f"--data: none of the {len(entries)} scenario(s) has an agent (other than the SDC) "
                         "seen at step 10 and 8 s later: nothing to score")
    weights = str(args.weights or default_weights(args.model))
    if args.json:
        # Figures keyed by predictor name: {"densetnt": {...}, "cv": {...}, "by_type": {...}}.
        named = lambda block: {args.model: block["model"], "cv": block["cv"]}  # noqa: E731
        _print_json({"model": args.model, "weights": weights, "scenarios": len(entries), **named(figures),
                     "by_type": {t: named(b) for t, b in figures["by_type"].items()}})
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


def _relation(args: argparse.Namespace, entries) -> int:
    import numpy as np

    from p4p_sumo.relation.model import DEFAULT_WEIGHTS, load_weights
    from p4p_sumo.models.training import resolve_device
    from p4p_sumo.relation.train import TrainConfig, pair_metrics, pair_predictions, scenario_examples

    net, _meta = load_weights(DEFAULT_WEIGHTS if args.weights is None else args.weights)
    device = resolve_device(args.device)
    net = net.to(device)
    config = TrainConfig(model=net.config)
    parts = []
    for chunk in _chunks(_scenarios(entries, args.json), SCENARIOS_PER_CHUNK):
        parts.append(pair_predictions(net, [e for scenario in chunk for e in scenario_examples(scenario, config)], device))
    labels, predicted, trivial = (np.concatenate([p[i] for p in parts]) for i in range(3))
    figures = pair_metrics(labels, predicted, trivial)
    if figures["all"]["pairs"] == 0:
        raise InputError(f"--data: none of the {len(entries)} scenario(s) has a pair of agents whose logged "
                         "futures cross: nothing to score")
    weights = str(args.weights or DEFAULT_WEIGHTS)
    if args.json:
        _print_json({"model": "relation", "weights": weights, "scenarios": len(entries), **figures})
        return 0
    print(f"relation ({weights}) on {len(entries)} scenario(s), P(yield) >= 0.5:")
    for label, m in (("all pairs", figures["all"]), ("non-trivial", figures["non_trivial"])):
        if m["pairs"]:
            print(f"  {label:12s} accuracy {m['accuracy']:.1%} (majority class {m['majority_accuracy']:.1%})  "
                  f"F1 {m['f1']:.3f}  precision {m['precision']:.3f}  recall {m['recall']:.3f}  ({m['pairs']} pairs)")
    return 0
