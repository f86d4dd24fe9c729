"""Synthetic-scenario generator benchmark: scenarios per second and the crossing-conflict share.

    python benchmarks/bench_synth.py [--count 40] [--seed 0] [--workers N]

Target (issue): at least 2 scenarios/s on a 2-core machine. Times ``write_scenarios`` end to end
(map, conversion with netconvert, SUMO simulation, record encoding, file writing, worker start
included), then reports the share of scenarios whose two objects_of_interest cross paths within
``interaction.PET_MAX_S`` (target: at least half), per kind too.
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

from p4p_sumo.synth.generate import write_scenarios  # noqa: E402
from p4p_sumo.synth.interaction import PET_MAX_S  # noqa: E402
from p4p_sumo.synth.maps import MAP_KINDS  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--count", type=int, default=40)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=None)
    args = parser.parse_args()
    workers = args.workers or os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        results = write_scenarios(out, args.count, args.seed, workers=workers)
        elapsed = time.perf_counter() - t0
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


if __name__ == "__main__":
    main()
