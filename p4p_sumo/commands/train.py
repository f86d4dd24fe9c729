"""``p4p-sumo train relation|tnt|densetnt``: train the project's learned models on logged scenarios.

Reads every scenario under ``--data`` (real WOMD or ``p4p-sumo synth`` output), splits by
scenario, trains, and writes the best weights to ``--out`` with the checkpoint (``--out`` +
``.ckpt``, for ``--resume``) and the metrics JSON beside it.

* ``relation``: labels the crossing pairs (``p4p_sumo.relation.train``, ``docs/relation.md``);
* ``tnt`` / ``densetnt``: the learned trajectory predictors (``p4p_sumo.trajectory_models.train``,
  ``docs/trajectory_predictors.md``); validation reports minADE / minFDE / miss rate of the
  model and of Constant Velocity on the same agents.

Both run the one training loop of ``p4p_sumo.models.training``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from p4p_sumo.errors import InputError
from p4p_sumo.commands.common import add_data_option, add_json_option, non_negative_int, output_file, positive_float, positive_int, probability


def register(subparsers) -> None:
    parser = subparsers.add_parser("train", help="train a learned model (relation predictor, TNT, DenseTNT)",
                                   description="Train one of the project's learned models on scenarios.")
    models = parser.add_subparsers(dest="model", metavar="MODEL")
    rel = models.add_parser(
        "relation",
        help="the P4P relation predictor: P(agent yields to ego)",
        description="Label crossing pairs of the logged futures (who reaches the crossing first passes), "
        "split by scenario, train the VectorNet relation model, keep the best epoch by validation accuracy.",
    )
    add_data_option(rel)
    rel.add_argument("--out", required=True, type=output_file, metavar="FILE", help="weights file to write (e.g. relation.pt)")
    rel.add_argument("--epochs", type=positive_int, default=10, help="epochs (default 10)")
    rel.add_argument("--device", choices=("cpu", "cuda"), help="default: cuda when available, else cpu")
    rel.add_argument("--resume", action="store_true", help="continue from the checkpoint beside --out")
    rel.add_argument("--seed", type=non_negative_int, default=0, help="seed of the initialisation, batch order and scene choice")
    rel.add_argument("--batch-size", type=positive_int, default=32, help="scenes per batch (default 32)")
    rel.add_argument("--lr", type=positive_float, default=1e-3, help="Adam learning rate (default 1e-3)")
    rel.add_argument("--hidden-size", type=positive_int, default=None, help="encoder width (default 64; M2I uses 128)")
    rel.add_argument("--val-fraction", type=probability, default=0.2, help="share of scenarios for validation (default 0.2)")
    add_json_option(rel)
    rel.set_defaults(func=run_relation)
    for kind, paper in (("tnt", "TNT (Zhao et al. 2020): target candidates on lanes, offsets, scored trajectories, NMS"),
                        ("densetnt", "DenseTNT (Gu et al. 2021): dense goal probability over lane points, goal-set selection")):
        sub = models.add_parser(
            kind, help=f"learned trajectory predictor {paper.split(':')[0]}",
            description=f"Train {paper}. Split by scenario; keeps the epoch with the best validation minADE and "
            "reports minADE, minFDE and miss rate (2 m at 8 s) of the model and of Constant Velocity.",
        )
        add_data_option(sub)
        sub.add_argument("--out", required=True, type=output_file, metavar="FILE", help=f"weights file to write (e.g. {kind}.pt)")
        sub.add_argument("--epochs", type=positive_int, default=10, help="epochs (default 10)")
        sub.add_argument("--device", choices=("cpu", "cuda"), help="default: cuda when available, else cpu")
        sub.add_argument("--resume", action="store_true", help="continue from the checkpoint beside --out")
        sub.add_argument("--seed", type=non_negative_int, default=0, help="seed of the initialisation and the batch order")
        sub.add_argument("--batch-size", type=positive_int, default=32, help="agents per batch (default 32)")
        sub.add_argument("--lr", type=positive_float, default=1e-3, help="Adam learning rate (default 1e-3)")
        sub.add_argument("--hidden-size", type=positive_int, default=None, help="encoder width (default 64)")
        sub.add_argument("--val-fraction", type=probability, default=0.2, help="share of scenarios for validation (default 0.2)")
        sub.add_argument("--test-data", nargs="+", metavar="PATH",
                         help="a held-out set (every scenario tests): the best weights are scored on it too")
        add_json_option(sub)
        sub.set_defaults(func=run_trajectory_model, kind=kind)
    parser.set_defaults(func=lambda args: (parser.print_help(), 0)[1])


def run_relation(args: argparse.Namespace) -> int:
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn, TimeRemainingColumn
    from p4p_sumo.commands.progress import make_progress

    from p4p_sumo.converters.dataset import index_entries
    from p4p_sumo.converters.input_formats import read_scenario_any_at
    from p4p_sumo.models.training import resolve_device
    from p4p_sumo.relation.model import RelationModelConfig
    from p4p_sumo.relation.train import TrainConfig, build_dataset, train

    out = Path(args.out)
    if out.is_dir():
        raise InputError(f"--out {out}: is a directory; give a file name such as {out / 'relation.pt'}")
    model = RelationModelConfig() if args.hidden_size is None else RelationModelConfig(hidden_size=args.hidden_size)
    config = TrainConfig(epochs=args.epochs, batch_size=args.batch_size, learning_rate=args.lr,
                         val_fraction=args.val_fraction, seed=args.seed, model=model)
    try:
        config.validate()
    except ValueError as exc:
        raise InputError(str(exc)) from None
    device = resolve_device(args.device)
    entries = index_entries(args.data)
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(), TimeRemainingColumn())
    with make_progress(*columns, transient=True, disable=args.json) as progress:
        task = progress.add_task("labelling scenarios", total=len(entries))
        scenarios = (read_scenario_any_at(e.file, e.offset) for e in entries)
        dataset = build_dataset(scenarios, config, on_scenario=lambda _s: progress.advance(task))
        progress.remove_task(task)
        meta = {"data_files": sorted({str(e.file) for e in entries}), "device": str(device),
                "command": "p4p-sumo train relation " + " ".join(sys.argv[3:]) if len(sys.argv) > 3 else ""}
        result = train(dataset, config, out, device, resume=args.resume, progress=progress, meta=meta)
    best_val = result.best.get("val", {})
    if args.json:
        json.dump({"weights": str(out), "metrics": str(result.metrics_file), "best_epoch": result.best.get("epoch"),
                   "val": best_val, "data": result.summary}, sys.stdout)
        sys.stdout.write("\n")
    else:
        d = result.summary
        allv, hard = best_val.get("all", {}), best_val.get("non_trivial", {})
        print(f"trained on {d['train_scenarios']} scenarios ({d['train']['pairs']} pairs), "
              f"validated on {d['val_scenarios']} ({d['val']['pairs']} pairs) on {device}")
        print(f"best epoch {result.best.get('epoch')}: val accuracy {_pct(allv.get('accuracy'))} "
              f"(majority {_pct(allv.get('majority_accuracy'))}), F1 {_num(allv.get('f1'))}; "
              f"non-trivial pairs: accuracy {_pct(hard.get('accuracy'))}, F1 {_num(hard.get('f1'))}")
        print(f"weights: {out}  metrics: {result.metrics_file}")
    return 0


def run_trajectory_model(args: argparse.Namespace) -> int:
    import dataclasses

    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn, TimeRemainingColumn
    from p4p_sumo.commands.progress import make_progress

    from p4p_sumo.converters.dataset import index_entries
    from p4p_sumo.converters.input_formats import read_scenario_any_at
    from p4p_sumo.models.training import resolve_device
    from p4p_sumo.trajectory_models.train import TrainConfig, build_dataset, train
    from p4p_sumo.trajectory_models.weights import MODEL_KINDS

    out = Path(args.out)
    if out.is_dir():
        raise InputError(f"--out {out}: is a directory; give a file name such as {out / (args.kind + '.pt')}")
    model = MODEL_KINDS[args.kind].config_type()
    if args.hidden_size is not None:
        model = dataclasses.replace(model, hidden_size=args.hidden_size)
    config = TrainConfig(kind=args.kind, epochs=args.epochs, batch_size=args.batch_size, learning_rate=args.lr,
                         val_fraction=args.val_fraction, seed=args.seed, model=model)
    config.validate()
    device = resolve_device(args.device)
    entries = index_entries(args.data)
    test_entries = index_entries(args.test_data) if args.test_data else []
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(), TimeRemainingColumn())
    with make_progress(*columns, transient=True, disable=args.json) as progress:
        task = progress.add_task("reading scenarios", total=len(entries) + len(test_entries))
        step = lambda _s: progress.advance(task)  # noqa: E731
        dataset = build_dataset((read_scenario_any_at(e.file, e.offset) for e in entries), config, on_scenario=step)
        test_set = None
        if test_entries:
            test_set = build_dataset((read_scenario_any_at(e.file, e.offset) for e in test_entries), config,
                                     on_scenario=step, hold_out_all=True).val
        progress.remove_task(task)
        meta = {"data_files": sorted({str(e.file) for e in entries}),
                "test_files": sorted({str(e.file) for e in test_entries}), "device": str(device),
                "command": "p4p-sumo train " + " ".join(sys.argv[2:]) if len(sys.argv) > 2 else ""}
        result = train(dataset, config, out, device, resume=args.resume, progress=progress, meta=meta, test_set=test_set)
    best_val = result.best.get("val") or {}
    if args.json:
        json.dump({"weights": str(out), "metrics": str(result.metrics_file), "best_epoch": result.best.get("epoch"),
                   "val": best_val, "test": result.test, "data": result.summary}, sys.stdout)
        sys.stdout.write("\n")
        return 0
    d = result.summary
    print(f"trained {args.kind} on {d['train_scenarios']} scenarios ({d['train']['agents']} agents), "
          f"validated on {d['val_scenarios']} ({d['val']['scored_agents']} scored agents) on {device}")
    print(f"best epoch {result.best.get('epoch')}:")
    for name, block in (("validation", best_val), ("test", result.test)):
        if block:
            for who in ("model", "cv"):
                m = block[who]
                label = args.kind if who == "model" else "cv"
                print(f"  {name:10s} {label:8s} minADE {_num(m['min_ade_m'])} m  minFDE {_num(m['min_fde_m'])} m  "
                      f"miss rate {_pct(m['miss_rate'])}  ({m['agents']} agents)")
    print(f"weights: {out}  metrics: {result.metrics_file}")
    return 0


def _pct(v) -> str:
    return "n/a" if v is None else f"{v:.1%}"


def _num(v) -> str:
    return "n/a" if v is None else f"{v:.3f}"
