"""Log replay with the logged future as the prediction, for every usable ego: does the loop itself
cause at-fault collisions or bad starts? (Issue 15's acceptance sweep.)

With ``--predictor log --agents log`` every other agent follows its log exactly and the ego
sees the true future, so an at-fault ego collision or a large offset of the ego from its route
is a defect of the tool (start lane, route, planner), not of a predictor.

    python scripts/log_replay_check.py [--data PATH...] [--seeds 3] [--max-steps N] [--json]

Prints one line per run with a problem (or an ego that cannot run, e.g. no lane under it) and a
summary: runs, egos without a run, at-fault collisions, other collisions, runs whose ego's route is farther than 0.5 m from it at any step
(``ego_max_route_offset_m``), and the largest unexplained 2 s heading change.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))


def usable_egos(scenario) -> list[int]:
    from p4p_sumo.ego import NoUsableEgoError, choose_ego

    ids = []
    for track_id in scenario.tracks.ids.tolist():
        try:
            choose_ego(scenario, 0, int(track_id))
        except NoUsableEgoError:
            continue
        ids.append(int(track_id))
    return ids


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", nargs="+", default=None, help="record files or directories (default: the bundled set)")
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--max-steps", type=int, default=None)
    parser.add_argument("--limit-egos", type=int, default=None, help="at most this many egos per scenario")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)

    from p4p_sumo.converters.dataset import index_entries
    from p4p_sumo.errors import InputError
    from p4p_sumo.simulation.options import RunOptions
    from p4p_sumo.simulation.runner import prepare_scenario, run_prepared

    rows = []
    for entry in index_entries(args.data):
        scenario, network = prepare_scenario(args.data, entry.scenario_id)
        egos = usable_egos(scenario.window())[: args.limit_egos]  # at the record's default start step
        for ego in egos:
            for seed in range(args.seeds):
                options = RunOptions(predictor="log", agents="log", ego_track_id=ego, seed=seed, max_steps=args.max_steps)
                try:
                    r = run_prepared(scenario, network, options).result
                except InputError as exc:  # e.g. no drivable lane under this ego: not a run
                    rows.append({"scenario_id": scenario.scenario_id, "ego_id": ego, "seed": seed, "error": str(exc)})
                    print(json.dumps(rows[-1]), file=sys.stderr)
                    break
                row = {"scenario_id": scenario.scenario_id, "ego_id": ego, "seed": seed,
                       "collision_kinds": r.collision_kinds, "at_fault": r.at_fault_collision,
                       "route_offset_m": r.ego_max_route_offset_m, "unexplained_turn_deg": r.ego_max_unexplained_turn_deg}
                rows.append(row)
                if row["at_fault"] or row["route_offset_m"] > 0.5:
                    print(json.dumps(row), file=sys.stderr)
    errors = [r for r in rows if "error" in r]
    rows = [r for r in rows if "error" not in r]
    summary = {
        "runs": len(rows),
        "egos_without_a_run": len(errors),
        "at_fault_collisions": sum(r["at_fault"] for r in rows),
        "other_collisions": sum(bool(r["collision_kinds"]) and not r["at_fault"] for r in rows),
        "route_offset_over_0_5_m": sum(r["route_offset_m"] > 0.5 for r in rows),
        "max_route_offset_m": max((r["route_offset_m"] for r in rows), default=None),
        "max_unexplained_turn_deg": max((r["unexplained_turn_deg"] for r in rows), default=None),
    }
    print(json.dumps(summary) if args.json else "  ".join(f"{k} {v}" for k, v in summary.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
