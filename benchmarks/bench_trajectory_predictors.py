"""Timing of TNT / DenseTNT inference at closed-loop scale (not a unit test).

One closed-loop step: every agent valid now within 50 m of the ego (the SDC) is predicted, all
in one batch, by ``compute_predicted_trajectories`` (agent-centric scenes and candidates,
one forward pass, selection of 6, world-frame samples). The map is the scenario's WOMD lanes
(``LaneMap.from_road_map``), the same vectors the SUMO lane graph gives in a run. Default scene:
the real WOMD sample at step 10 (83 agents); ``--data`` takes a generated file instead (its
first scenario, or the busiest of the first ``--scan`` ones). The issue's target: at most 30 ms
per step on this CPU, torch single-threaded like the relation predictor.

    python benchmarks/bench_trajectory_predictors.py [--models tnt densetnt] [--repeats 50]
        [--data FILE] [--scan N] [--range-m 50] [--sweep]

``--sweep`` times every one of the ``--scan`` scenarios instead (``--repeats`` calls each) and
fits milliseconds = fixed + per-agent x agents within range, so the cost of a busier scene than
any measured here (a crowded WOMD intersection) can be read off.
"""

from __future__ import annotations

import argparse
import itertools
import time
from pathlib import Path

import numpy as np

DEFAULT_DATA = Path(__file__).resolve().parent.parent.parent / "shared" / "data" / "womd" / "motion_data_one_scenario.tfrecord"


def _observation(scenario):
    from p4p_sumo.predictors.base import PredictionInput

    tracks, t = scenario.tracks, scenario.current_time_index
    window = slice(t - 10, t + 1)
    return PredictionInput(t, tracks.ids, tracks.object_types, tracks.states[:, window], tracks.valid[:, window],
                           scenario.sdc_track_index)


def _agents_in_range(obs, range_m: float) -> int:
    idx = obs.predicted_indices
    ego = obs.history[obs.ego_index, -1, :2]
    return int((np.hypot(*(obs.history[idx, -1, :2] - ego).T) <= range_m).sum())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--models", nargs="+", default=["tnt", "densetnt"])
    parser.add_argument("--repeats", type=int, default=50)
    parser.add_argument("--data", default=str(DEFAULT_DATA))
    parser.add_argument("--scan", type=int, default=1, help="take the busiest of the first N scenarios")
    parser.add_argument("--range-m", type=float, default=50.0)
    parser.add_argument("--sweep", action="store_true", help="time every scanned scenario and fit ms per agent")
    args = parser.parse_args()

    from p4p_sumo.converters.dataset import iter_all_scenarios
    from p4p_sumo.predictors import load_predictor
    from p4p_sumo.models.scene_features import LaneMap

    scenarios = list(itertools.islice(iter_all_scenarios([args.data]), max(args.scan, 1)))
    if args.sweep:
        _sweep(scenarios, args)
        return
    scenario = max(scenarios, key=lambda s: _agents_in_range(_observation(s), args.range_m))
    obs = _observation(scenario)
    n = _agents_in_range(obs, args.range_m)
    print(f"scenario {scenario.scenario_id}: {obs.predicted_indices.size} agents to predict, "
          f"{n} within {args.range_m:g} m of the ego")
    for name in args.models:
        predictor = load_predictor(name, range_m=args.range_m)
        predictor.set_lane_map(LaneMap.from_road_map(scenario.road_map, predictor.features.scene_config()))
        for _ in range(5):  # warm-up
            predictor.compute_predicted_trajectories(obs)
        times = []
        for _ in range(args.repeats):
            tic = time.perf_counter()
            prediction = predictor.compute_predicted_trajectories(obs)
            times.append(time.perf_counter() - tic)
        prediction.validate()
        ms = 1e3 * np.array(times)
        params = sum(p.numel() for p in predictor.net.parameters())
        print(f"{name}: median {np.median(ms):.1f} ms, p90 {np.percentile(ms, 90):.1f} ms, max {ms.max():.1f} ms "
              f"per step ({n} agents, hidden {predictor.net.config.hidden_size}, {params} parameters, "
              f"{predictor.num_threads} torch thread(s); target <= 30 ms)")


def _median_ms(predictor, obs, repeats: int) -> float:
    for _ in range(3):  # warm-up
        predictor.compute_predicted_trajectories(obs)
    times = []
    for _ in range(repeats):
        tic = time.perf_counter()
        predictor.compute_predicted_trajectories(obs)
        times.append(time.perf_counter() - tic)
    return 1e3 * float(np.median(times))


def _sweep(scenarios, args) -> None:
    from p4p_sumo.predictors import load_predictor
    from p4p_sumo.models.scene_features import LaneMap

    observations = [(_observation(s), s) for s in scenarios]
    counts = np.array([_agents_in_range(obs, args.range_m) for obs, _ in observations])
    print(f"{len(scenarios)} scenarios, {counts.min()}-{counts.max()} agents within {args.range_m:g} m of the ego")
    for name in args.models:
        predictor = load_predictor(name, range_m=args.range_m)
        ms = []
        for obs, scenario in observations:
            predictor.set_lane_map(LaneMap.from_road_map(scenario.road_map, predictor.features.scene_config()))
            ms.append(_median_ms(predictor, obs, args.repeats))
        ms = np.array(ms)
        per_agent, fixed = np.polyfit(counts, ms, 1)
        worst = int(np.argmax(ms))
        print(f"{name}: {fixed:.1f} ms + {per_agent:.2f} ms per agent (least squares over {len(ms)} scenes); "
              f"slowest {ms[worst]:.1f} ms at {counts[worst]} agents; 30 ms is reached at about "
              f"{(30.0 - fixed) / per_agent:.0f} agents")


if __name__ == "__main__":
    main()
