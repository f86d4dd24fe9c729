"""The metrics alone, old code against new, on recorded closed-loop runs, in one process.

Why: a compare run's scoring (``metrics.evaluate`` after the step loop) is a few percent of the
run, far below the run-to-run swing of a shared machine; timed on the same recorded runs, old
and new alternated in one process, the difference shows. Each case is run once (its
``ScenarioLog`` kept, ``--save DIR`` pickles them for a later call with ``--load DIR``), then
every round evaluates a fresh log of each case with the old module and the new one, in process
CPU time; the table gives the medians, and checks that old and new agree to the bit.

    python benchmarks/bench_metrics.py --old /path/to/old/checkout --rounds 3 \\
        --case "busy|--data DIR --scenario ba7bfa2b63742653|p4p" --case "womd|--data FILE|p4p"

``--old``: a checkout of the old code; its ``p4p_sumo/evaluation/metrics.py`` is loaded as a
module of its own, with the old tree's other ``evaluation`` modules where they differ from the
new ones (the crossing search); everything else it imports, geometry included, comes from the
new tree.
"""

from __future__ import annotations

import argparse
import importlib.util
import pickle
import shlex
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from p4p_sumo.evaluation import metrics as new_metrics


def _load(name: str, path: Path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def load_old_metrics(checkout: str):
    """The old ``metrics.py``, importing the old ``evaluation`` modules where they differ from
    the new ones (the crossing search above all), the rest from the new tree."""
    old_dir, new_dir = Path(checkout) / "p4p_sumo" / "evaluation", Path(new_metrics.__file__).parent
    swapped = {}
    for path in sorted(old_dir.glob("*.py")):
        if path.stem in ("__init__", "metrics") or not (new_dir / path.name).exists():
            continue
        if path.read_bytes() != (new_dir / path.name).read_bytes():
            name = f"p4p_sumo.evaluation.{path.stem}"
            swapped[name] = sys.modules.get(name)
            sys.modules[name] = _load(f"old_{path.stem}", path)
    try:
        return _load("old_metrics", old_dir / "metrics.py")
    finally:
        for name, module in swapped.items():
            if module is None:
                del sys.modules[name]
            else:
                sys.modules[name] = module


def record(args: list[str], predictor: str):
    """Run one case and return its log's parts (run, steps, scenario id, relevance)."""
    from p4p_sumo.simulation.options import RunOptions
    from p4p_sumo.simulation.runner import run_scenario_by_id

    parser = argparse.ArgumentParser()
    parser.add_argument("--data", nargs="+")
    parser.add_argument("--scenario")
    parser.add_argument("--max-steps", type=int)
    known = parser.parse_args(args)
    out = run_scenario_by_id(known.data, known.scenario, RunOptions(predictor=predictor, max_steps=known.max_steps))
    log = out.scenario_log
    return log.run, log.steps, log.scenario_id, log.relevance


def _same(x, y) -> bool:
    if hasattr(x, "items"):
        return set(x) == set(y) and all(_same(x[k], y[k]) for k in x)
    if isinstance(x, (tuple, list)):
        return len(x) == len(y) and all(_same(a, b) for a, b in zip(x, y))
    a, b = np.asarray(x), np.asarray(y)
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


def timed(module, parts) -> tuple[float, dict]:
    log = module.ScenarioLog(*parts)
    tic = time.process_time()
    values = module.evaluate(log)
    return 1e3 * (time.process_time() - tic), {k: (v.value, v.valid, v.count, dict(v.info)) for k, v in values.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old", required=True, help="checkout of the old code")
    parser.add_argument("--case", action="append", default=[], help="LABEL|RUN ARGS (--data, --scenario, --max-steps)|PREDICTOR")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--save", help="pickle the recorded runs here")
    parser.add_argument("--load", help="time the runs pickled here (instead of --case)")
    args = parser.parse_args()
    old_metrics = load_old_metrics(args.old)
    cases = {}
    if args.load:
        for path in sorted(Path(args.load).glob("*.pkl")):
            cases[path.stem] = pickle.loads(path.read_bytes())
    for case in args.case:
        label, run_args, predictor = case.split("|")
        cases[label] = record(shlex.split(run_args), predictor)
        if args.save:
            Path(args.save).mkdir(parents=True, exist_ok=True)
            (Path(args.save) / f"{label}.pkl").write_bytes(pickle.dumps(cases[label]))
    print("| case | events | old ms | new ms | new/old | same |")
    print("|---|---|---|---|---|---|")
    totals = [0.0, 0.0]
    for label, parts in cases.items():
        old_ms, new_ms, same = [], [], True
        for r in range(args.rounds):
            order = (old_metrics, new_metrics) if r % 2 == 0 else (new_metrics, old_metrics)
            results = {module: timed(module, parts) for module in order}
            old_ms.append(results[old_metrics][0])
            new_ms.append(results[new_metrics][0])
            same &= _same(results[old_metrics][1], results[new_metrics][1])
        o, n = statistics.median(old_ms), statistics.median(new_ms)
        totals[0] += o
        totals[1] += n
        events = new_metrics.conflict_events(new_metrics.ScenarioLog(*parts)).num_events
        print(f"| {label} | {events} | {o:.1f} | {n:.1f} | {n / o:.2f} | {same} |")
    print(f"| total | | {totals[0]:.1f} | {totals[1]:.1f} | {totals[1] / totals[0]:.2f} | |")


if __name__ == "__main__":
    main()
