"""Conflict recall split by whether the conflicting agent was moving when it was predicted.

Why: on the bundled set the physics-based predictors (cv, p4p-norelation, p4p) find fewer of
the realised conflicts than TNT / DenseTNT, the opposite of the paper. Splitting the conflict
events (``p4p_sumo.evaluation.metrics.conflict_events``: agent a at step t conflicts when its realised
future overlaps the ego's nominal plan) by the agent's speed at t shows where: an agent standing
still at t (slower than 0.3 m/s over the last 0.1 s) is predicted to stay by the physics rules
(``docs/predictors.md``: parked agents stay where they are, the others keep their speed), so
when it then drives off into the ego's path the conflict was not predicted. Each run is the
same closed loop as ``p4p-sumo run``.

    python scripts/recall_by_motion.py [--data PATH...] [--predictors cv,p4p-norelation,densetnt]
        [--agents reactive] [--seed 0] [--limit N] [--json]
"""

from __future__ import annotations

import argparse
import collections
import json
import sys

import numpy as np

#: Speed classes at the prediction step, m/s: (name, upper bound).
SPEED_CLASSES = (("standing (< 0.3 m/s)", 0.3), ("slow (0.3-3 m/s)", 3.0), ("moving (>= 3 m/s)", np.inf))
#: Events of agents that appeared at the prediction step (no speed yet).
NO_SPEED = "appeared"
TOP_K = 6


def speed_class(speed_mps: float) -> str:
    for name, upper in SPEED_CLASSES:
        if speed_mps < upper:
            return name
    return SPEED_CLASSES[-1][0]


def events_by_motion(log) -> collections.Counter:
    """``{(speed class, hit top-6): count}`` over the conflict events the run's recall scores
    (every event except those the predictor left to a fallback, ``ConflictEvents.scored``): the
    counts add up to ``recall_top6``'s own denominator and its hits to its identified events. An
    event whose agent has no samples in the step record (not predicted, or its samples dropped
    by the loop's memory filter because they never came near the plan) is a miss, as the metric
    counts it."""
    from p4p_sumo.geometry import BoxColumn
    from p4p_sumo.evaluation.metrics import conflict_events
    from p4p_sumo.scenario import STEP_S

    events = conflict_events(log)
    run = log.run
    row = {int(a): i for i, a in enumerate(run.agent_ids.tolist())}
    xy = run.agent_boxes[..., [BoxColumn.X, BoxColumn.Y]]
    counts: collections.Counter = collections.Counter()
    for j in np.flatnonzero(events.scored):
        a, t = row[int(events.agent_id[j])], int(events.step[j])
        if t < 1 or not run.agent_valid[a, t - 1]:
            name = NO_SPEED  # appeared this step: no speed yet
        else:
            name = speed_class(float(np.hypot(*(xy[a, t] - xy[a, t - 1]))) / STEP_S)
        counts[(name, bool(events.sample_hits[j, :TOP_K].any()))] += 1
    return counts


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", nargs="+", help="scenario files (default: $P4P_SUMO_DATA, else the bundled set)")
    parser.add_argument("--predictors", default="cv,p4p-norelation,densetnt")
    parser.add_argument("--agents", default="reactive")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--limit", type=int, help="only the first N scenarios")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()

    from p4p_sumo.converters.dataset import index_entries
    from p4p_sumo.simulation.runner import run_scenario_by_id
    from p4p_sumo.simulation.options import RunOptions

    ids = [e.scenario_id for e in index_entries(args.data)][: args.limit]
    table: dict[str, collections.Counter] = {}
    for predictor in args.predictors.split(","):
        total: collections.Counter = collections.Counter()
        for sid in ids:
            out = run_scenario_by_id(args.data, sid, RunOptions(predictor=predictor, agents=args.agents, seed=args.seed))
            total.update(events_by_motion(out.scenario_log))
        table[predictor] = total
    names = [name for name, _ in SPEED_CLASSES] + [NO_SPEED]
    rows = {p: {name: {"events": c[(name, True)] + c[(name, False)], "hits": c[(name, True)]} for name in names}
            for p, c in table.items()}
    if args.json:
        json.dump({"scenarios": len(ids), "agents": args.agents, "seed": args.seed, "recall_top6": rows}, sys.stdout)
        print()
        return
    print(f"{len(ids)} scenarios, agents {args.agents}, seed {args.seed}: top-{TOP_K} recall of the scored conflict "
          "events by the agent's speed when predicted")
    print("| predictor | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(names))
    for predictor, classes in rows.items():
        cells = [f"{c['hits'] / c['events']:.1%} of {c['events']}" if c["events"] else "-" for c in classes.values()]
        print(f"| {predictor} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
