"""Timing of relation inference at closed-loop scale (not a unit test).

Scene: the real WOMD sample (83 agents, 199 lanes) at step 10, or a generated scenario with
``--data``; the ego is the SDC and the pairs are (ego, the N nearest other agents valid now):
one closed-loop step of the ``p4p`` predictor asking about N conflicting agents. Times the whole
call (features from histories and the lane map, one batched forward pass) with the shipped
weights, or ``--weights``. The issue's target: at most 10 ms for 16 pairs.

    python benchmarks/bench_relation.py [--pairs 16] [--repeats 200] [--data FILE] [--weights FILE]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

DEFAULT_DATA = Path(__file__).resolve().parent.parent.parent / "shared" / "data" / "womd" / "motion_data_one_scenario.tfrecord"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=16)
    parser.add_argument("--repeats", type=int, default=200)
    parser.add_argument("--data", default=str(DEFAULT_DATA))
    parser.add_argument("--weights", default=None, help="default: the weights shipped in the package")
    args = parser.parse_args()

    from p4p_sumo.converters.dataset import iter_all_scenarios
    from p4p_sumo.models.scene_features import build_scene
    from p4p_sumo.relation.model import RelationPredictor

    scenario = next(iter(iter_all_scenarios([args.data])))
    rel = RelationPredictor.load(args.weights)
    lane_map = rel.lane_map_from_road_map(scenario.road_map)
    tracks = scenario.tracks
    t = scenario.current_time_index
    history, valid = tracks.states[:, t - 10 : t + 1], tracks.valid[:, t - 10 : t + 1]
    ego = scenario.sdc_track_index
    others = np.flatnonzero(valid[:, -1])
    others = others[others != ego]
    d = np.hypot(*(tracks.xy[others, t] - tracks.xy[ego, t]).T)
    agents = others[np.argsort(d, kind="stable")][: args.pairs]
    egos = np.full(agents.size, ego)

    def call():
        return rel.predict_yield_probability(history, valid, tracks.object_types, egos, agents, lane_map)

    for _ in range(10):  # warm-up
        call()
    times, feat = [], []
    for _ in range(args.repeats):
        tic = time.perf_counter()
        call()
        times.append(time.perf_counter() - tic)
        tic = time.perf_counter()
        build_scene(history, valid, tracks.object_types, ego, agents, lane_map, rel.feature_config)
        feat.append(time.perf_counter() - tic)
    times_ms, feat_ms = 1e3 * np.array(times), 1e3 * np.array(feat)
    cfg = rel.net.config
    params = sum(p.numel() for p in rel.net.parameters())
    print(f"scenario {scenario.scenario_id}: {agents.size} pairs, hidden {cfg.hidden_size}, {params} parameters, "
          f"{rel.num_threads} torch thread(s)")
    print(f"relation inference (features + forward): median {np.median(times_ms):.2f} ms, "
          f"p90 {np.percentile(times_ms, 90):.2f} ms, max {times_ms.max():.2f} ms  (target <= 10 ms)")
    print(f"  of which features: median {np.median(feat_ms):.2f} ms")


if __name__ == "__main__":
    main()
