"""Seconds per scenario of the WOMD -> SUMO conversion on the shared sample.

    python benchmarks/bench_convert.py [--data PATH] [--repeat N]

Each repeat converts from scratch (``force=True``) into a temporary folder and prints the
total and the netconvert share; the last line is the median in seconds per scenario.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from p4p_sumo.converters.convert import convert_scenario  # noqa: E402
from p4p_sumo.converters.womd_reader import iter_scenarios  # noqa: E402

DEFAULT_DATA = REPO.parent / "shared" / "data" / "womd" / "motion_data_one_scenario.tfrecord"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=DEFAULT_DATA)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    if not args.data.exists():
        print(f"no data at {args.data}", file=sys.stderr)
        return 2
    scenarios = list(iter_scenarios(args.data))
    per_scenario = []
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.repeat):
            t0 = time.perf_counter()
            for scenario in scenarios:
                report = convert_scenario(scenario, tmp, force=True)
                print(f"repeat {r}: {scenario.scenario_id} {report['seconds']:.3f} s "
                      f"(netconvert part {report['netconvert_seconds']:.3f} s)")
            per_scenario.append((time.perf_counter() - t0) / len(scenarios))
    print(f"median {statistics.median(per_scenario):.3f} s per scenario over {args.repeat} repeats "
          f"of {len(scenarios)} scenario(s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
