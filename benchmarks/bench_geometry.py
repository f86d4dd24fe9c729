"""Timing of the trajectory overlap checks at closed-loop scale (not a unit test).

Scene: one 80-step ego plan (straight, 10 m/s) against 128 agents x 6 samples x 80 steps scattered
over a 300 m x 300 m area around it, so that only a handful are close: the common case at one
closed-loop step. Prints the median wall time of each check over repeated runs.

    python benchmarks/bench_geometry.py [--agents 128] [--samples 6] [--steps 80] [--repeats 50]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from p4p_sumo.geometry import (
    make_boxes,
    trajectories_overlap_any_time,
    trajectories_overlap_same_time,
)

DT_S = 0.1


def build_scene(num_agents: int, num_samples: int, num_steps: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    t_s = DT_S * np.arange(1, num_steps + 1)
    ego_speed_mps = 10.0
    plan = make_boxes(ego_speed_mps * t_s, 0.0, 0.0, 4.8, 2.0)  # (T, 5)

    start_xy = rng.uniform(-150.0, 150.0, size=(num_agents, 1, 2))
    heading = rng.uniform(-np.pi, np.pi, size=(num_agents, 1))
    speed = rng.uniform(0.0, 15.0, size=(num_agents, 1))
    multipliers = np.array([1.0, 0.9, 1.1, 0.5, 1.5, 2.0])[:num_samples]
    dist = speed[:, :, None] * multipliers[None, :, None] * t_s  # (A, K, T)
    x = start_xy[..., 0][:, :, None] + dist * np.cos(heading)[:, :, None]
    y = start_xy[..., 1][:, :, None] + dist * np.sin(heading)[:, :, None]
    preds = make_boxes(x, y, heading[:, :, None], 4.5, 1.9)  # (A, K, T, 5)
    return plan, preds


def median_ms(fn, repeats: int) -> float:
    fn()  # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1e3 * float(np.median(times))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agents", type=int, default=128)
    parser.add_argument("--samples", type=int, default=6)
    parser.add_argument("--steps", type=int, default=80)
    parser.add_argument("--repeats", type=int, default=50)
    args = parser.parse_args()

    plan, preds = build_scene(args.agents, args.samples, args.steps)
    any_time = trajectories_overlap_any_time(plan, preds)
    same_time = trajectories_overlap_same_time(plan, preds, swept=True)
    print(
        f"scene: plan ({args.steps} steps) vs {args.agents} agents x {args.samples} samples x "
        f"{args.steps} steps; {int(any_time.overlap.sum())} samples cross the plan in space, "
        f"{int(same_time.overlap.sum())} collide with it in time"
    )
    t_any = median_ms(lambda: trajectories_overlap_any_time(plan, preds), args.repeats)
    t_same = median_ms(lambda: trajectories_overlap_same_time(plan, preds, swept=True), args.repeats)
    t_disc = median_ms(lambda: trajectories_overlap_same_time(plan, preds, swept=False), args.repeats)
    print(f"trajectories_overlap_any_time:              {t_any:7.2f} ms (median of {args.repeats})")
    print(f"trajectories_overlap_same_time swept=True:  {t_same:7.2f} ms")
    print(f"trajectories_overlap_same_time swept=False: {t_disc:7.2f} ms")


if __name__ == "__main__":
    main()
