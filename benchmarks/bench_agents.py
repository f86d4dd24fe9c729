"""Compare the agent policies (log, sumo, reactive) on the bundled scenarios and the WOMD sample.

    python benchmarks/bench_agents.py [--predictor cv] [--sample PATH] [--max-steps N]

Prints one markdown table: per policy, over all scenarios, the ego collision rate, mean
progress, the realism figures of the non-ego agents (mean ADE to their logs, agent-agent
collisions, off-road events, agents that reacted) and the policy's mean ms per step.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from p4p_sumo.converters.dataset import index_entries  # noqa: E402
from p4p_sumo.simulation.runner import prepare_scenario, run_prepared  # noqa: E402
from p4p_sumo.simulation.options import RunOptions  # noqa: E402

POLICIES = ("log", "sumo", "reactive")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--predictor", default="cv")
    parser.add_argument("--sample", default=str(REPO.parent / "shared/data/womd/motion_data_one_scenario.tfrecord"))
    parser.add_argument("--max-steps", type=int)
    args = parser.parse_args()

    jobs = [(None, e.scenario_id) for e in index_entries(None)]
    if Path(args.sample).is_file():
        jobs.append(([args.sample], "637f20cafde22ff8"))
    rows = {p: [] for p in POLICIES}
    sample_rows = {}
    tic = time.perf_counter()
    for data, sid in jobs:
        scenario, network = prepare_scenario(data, sid)
        for policy in POLICIES:
            r = run_prepared(scenario, network, RunOptions(predictor=args.predictor, agents=policy, max_steps=args.max_steps)).result.to_json()
            rows[policy].append(r)
            if data is not None:
                sample_rows[policy] = r
    print(f"{len(jobs)} scenarios x {len(POLICIES)} policies, predictor {args.predictor}, "
          f"{time.perf_counter() - tic:.0f} s\n")
    print("| policy | ego collisions | progress m | agent ADE to log m | agent-agent collisions | off-road events | agents reacted | agents ms/step (mean / sample) |")
    print("|---|---|---|---|---|---|---|---|")
    for policy in POLICIES:
        rs = rows[policy]
        coll = sum(r["collision"] for r in rs)
        sample = sample_rows.get(policy, {}).get("ms_per_step", {}).get("agents")
        print(
            f"| {policy} | {coll}/{len(rs)} | {np.mean([r['progress_m'] for r in rs]):.1f} "
            f"| {np.mean([r['realism_agent_ade_to_log_m'] for r in rs]):.2f} "
            f"| {sum(r['realism_agent_agent_collisions'] for r in rs)} "
            f"| {sum(r['realism_off_road_events'] for r in rs)} "
            f"| {np.mean([r['realism_agents_reacted'] for r in rs]):.1f} "
            f"| {np.mean([r['ms_per_step']['agents'] for r in rs]):.2f} / {sample if sample is not None else 'n/a'} |"
        )


if __name__ == "__main__":
    main()
