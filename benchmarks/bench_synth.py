"""Synthetic-scenario generator benchmark: scenarios per second and the crossing-conflict share.

    python benchmarks/bench_synth.py [--count 40] [--seed 0] [--workers N] [--traffic busy]

Target (issue): at least 2 scenarios/s on a 2-core machine. Times ``write_scenarios`` end to end
(map, conversion with netconvert, SUMO simulation, record encoding, file writing, worker start
included), then reports the share of scenarios whose two objects_of_interest cross paths within
``interaction.PET_MAX_S`` (target: at least half), per kind too, and the scenes' sizes: tracks
per scenario, valid agents per step, pedestrians, parked cars (vehicles standing through the
record more than 3 m from every lane centre) and fragmented tracks (a vehicle track that ends
inside the record and a new one of the same size starting within 3 steps on its position).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

import numpy as np  # noqa: E402
import shapely  # noqa: E402

from p4p_sumo.converters.womd_reader import decode_scenario  # noqa: E402
from p4p_sumo.scenario import ObjectType, StateColumn  # noqa: E402
from p4p_sumo.synth.generate import write_scenarios  # noqa: E402
from p4p_sumo.synth.profiles import DEFAULT_TRAFFIC, TRAFFIC_PROFILES  # noqa: E402
from p4p_sumo.synth.interaction import PET_MAX_S  # noqa: E402
from p4p_sumo.synth.maps import MAP_KINDS  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--count", type=int, default=40)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument("--traffic", choices=sorted(TRAFFIC_PROFILES), default=DEFAULT_TRAFFIC)
    args = parser.parse_args()
    workers = args.workers or os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        results = write_scenarios(out, args.count, args.seed, workers=workers, traffic_profile=args.traffic)
        elapsed = time.perf_counter() - t0
    print(f"traffic profile: {args.traffic}")
    by_kind = defaultdict(list)
    for r in results:
        by_kind[r.kind].append(r.conflict)
    print(f"{len(results)} scenarios, {workers} worker(s), {os.cpu_count()} CPU(s): {elapsed:.2f} s, "
          f"{len(results) / elapsed:.2f} scenarios/s")
    share = sum(r.conflict for r in results) / len(results)
    print(f"crossing conflict (objects_of_interest, PET <= {PET_MAX_S:g} s): {share:.0%}")
    for kind in MAP_KINDS:
        if by_kind[kind]:
            v = by_kind[kind]
            print(f"  {kind:<10} {sum(v)}/{len(v)}")
    print(f"SUMO-reported collisions: {sum(r.collisions for r in results)} in "
          f"{sum(r.collisions > 0 for r in results)} scenario(s); "
          f"maps redrawn for fidelity: {sum(r.map_attempts - 1 for r in results)}")
    sizes = np.array([scene_size(decode_scenario(r.record)) for r in results])
    for k, name in enumerate(("tracks", "valid agents per step (mean)", "pedestrians", "parked cars",
                              "fragmented tracks")):
        column = sizes[:, k]
        print(f"{name}: min {column.min():.0f}, median {np.median(column):.0f}, max {column.max():.0f}")


def scene_size(scenario) -> tuple[float, ...]:
    t = scenario.tracks
    lanes = shapely.MultiLineString([lane.polyline[:, :2] for lane in scenario.road_map.lanes.values()
                                     if len(lane.polyline) >= 2])
    xy = [StateColumn.X, StateColumn.Y]
    speed = np.hypot(t.states[..., StateColumn.VX], t.states[..., StateColumn.VY])
    vehicle = t.object_types == ObjectType.VEHICLE
    parked = sum(1 for i in np.flatnonzero(vehicle & t.valid.all(axis=1))
                 if np.all(speed[i] == 0.0) and lanes.distance(shapely.Point(t.states[i, 0][xy])) > 3.0)
    last = np.array([np.flatnonzero(v)[-1] for v in t.valid])
    first = np.array([np.flatnonzero(v)[0] for v in t.valid])
    fragments = 0
    for a in np.flatnonzero(vehicle & (last < t.valid.shape[1] - 1)):
        for b in np.flatnonzero((first > last[a]) & (first <= last[a] + 3)):
            ahead = t.states[a, last[a]][xy] + (first[b] - last[a]) * 0.1 * t.states[a, last[a]][[StateColumn.VX, StateColumn.VY]]
            if np.hypot(*(t.states[b, first[b]][xy] - ahead)) < 1.0:
                fragments += 1
                break
    return (t.num_tracks, t.valid.sum(axis=0).mean(), int((t.object_types == ObjectType.PEDESTRIAN).sum()), parked,
            fragments)


if __name__ == "__main__":
    main()
