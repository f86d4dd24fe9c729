"""Log replay with the logged future as the prediction, for every usable ego: does the loop itself
cause at-fault collisions or bad starts? (Issue 15's acceptance sweep.)

With ``--predictor log --agents log`` every other agent follows its log exactly and the ego
sees the true future, so an at-fault ego collision or a large offset of the ego from its route
is a defect of the tool (start lane, route, planner), not of a predictor.

    python scripts/log_replay_check.py [--data PATH...] [--seeds 3] [--max-steps N] [--json]

Prints one line per run with a problem (or an ego that cannot run, e.g. no lane under it) and a
summary: runs, egos without a run, at-fault collisions, other collisions, runs whose ego's route
is farther than 0.5 m from it at any step (``ego_max_route_offset_m``), the largest unexplained
2 s heading change, and the start: ``bad_starts`` counts runs where a lane within 0.5 m and
10 deg of the logged state exists but the start lane is not one (or the first step moves the
ego more than 0.5 m sideways); ``starts_off_every_close_lane`` counts runs whose ego has no lane
within 0.5 m and 10 deg (the car drives off the map's lane centre, or the map lacks its lane:
the planner then joins the lane from the logged state with a Bezier curve).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

#: A lane this close to the logged state (m, deg) "allows" a start on it (issue 15's acceptance).
CLOSE_LANE_M = 0.5
CLOSE_LANE_DEG = 10.0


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

    from p4p_sumo.scenario import StateColumn
    from p4p_sumo.sumo.lane_graph import SumoLaneGraph

    rows = []
    for entry in index_entries(args.data):
        scenario, network = prepare_scenario(args.data, entry.scenario_id)
        graph = SumoLaneGraph.from_net_file(network.net_file)
        window = scenario.window()  # the record's default start step, as the runs use
        egos = usable_egos(window)[: args.limit_egos]
        for ego in egos:
            row_i = int(np.flatnonzero(window.tracks.ids == ego)[0])
            now = window.tracks.states[row_i, window.current_time_index]
            close_lane = bool(graph.match(now[[StateColumn.X, StateColumn.Y]], float(now[StateColumn.HEADING]),
                                          max_distance_m=CLOSE_LANE_M, max_heading_error_rad=np.radians(CLOSE_LANE_DEG)))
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
                       "route_offset_m": r.ego_max_route_offset_m, "unexplained_turn_deg": r.ego_max_unexplained_turn_deg,
                       "start_lane_offset_m": r.ego_start_lane_offset_m,
                       "start_lane_heading_error_deg": r.ego_start_lane_heading_error_deg,
                       "first_step_sideways_m": r.ego_first_step_sideways_m, "close_lane": close_lane}
                row["bad_start"] = bool(
                    (close_lane and (r.ego_start_lane_offset_m > CLOSE_LANE_M or r.ego_start_lane_heading_error_deg > CLOSE_LANE_DEG))
                    or (r.ego_first_step_sideways_m or 0.0) > CLOSE_LANE_M)
                rows.append(row)
                if row["at_fault"] or row["route_offset_m"] > 0.5 or row["bad_start"]:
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
        "bad_starts": sum(r["bad_start"] for r in rows),
        "starts_off_every_close_lane": sum(not r["close_lane"] for r in rows),
        "max_first_step_sideways_m": max((r["first_step_sideways_m"] or 0.0 for r in rows), default=None),
    }
    print(json.dumps(summary) if args.json else "  ".join(f"{k} {v}" for k, v in summary.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
