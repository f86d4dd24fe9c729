"""Reader benchmark: decode time of the WOMD sample, and id lookup among 1,000 record files.

    python benchmarks/bench_reader.py [--sample PATH] [--files 1000]

Targets (issue 2): decoding the sample into arrays < 0.5 s; looking up one id in a directory of
1,000 record files < 1 s once the index exists. The lookup is timed twice: in-process, and as a
fresh ``python -c`` process (what a command pays, imports included).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from p4p_sumo.converters.tfrecord import write_records  # noqa: E402
from p4p_sumo.converters.womd_reader import decode_scenario  # noqa: E402
from p4p_sumo.converters.tfrecord import iter_records  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--sample", default=str(REPO.parent / "shared/data/womd/motion_data_one_scenario.tfrecord"))
    parser.add_argument("--files", type=int, default=1000)
    args = parser.parse_args()

    data = next(iter_records(args.sample)).data
    times = []
    for _ in range(10):
        t0 = time.perf_counter()
        decode_scenario(data, args.sample)
        times.append(time.perf_counter() - t0)
    t0 = time.perf_counter()
    next(iter_records(args.sample))
    read_s = time.perf_counter() - t0
    print(f"decode sample: median {sorted(times)[5] * 1e3:.1f} ms, max {max(times) * 1e3:.1f} ms "
          f"(+ {read_s * 1e3:.1f} ms to read and CRC-check the record)")

    from tests.womd_builders import make_scenario_proto

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        data_dir = tmp / "data"
        data_dir.mkdir()
        for i in range(args.files):
            records = [make_scenario_proto(scenario_id=f"f{i:04d}s{j}", num_tracks=2).SerializeToString() for j in range(2)]
            write_records(data_dir / f"part.tfrecord-{i:05d}-of-{args.files:05d}", records)
        env = dict(os.environ, P4P_SUMO_CACHE=str(tmp / "cache"))
        os.environ["P4P_SUMO_CACHE"] = str(tmp / "cache")
        from p4p_sumo.converters.dataset import find_entry

        t0 = time.perf_counter()
        find_entry([str(data_dir)], "f0000s0")
        build_s = time.perf_counter() - t0
        target = f"f{args.files - 1:04d}s1"
        t0 = time.perf_counter()
        entry = find_entry([str(data_dir)], target)
        lookup_s = time.perf_counter() - t0
        code = ("import time; t=time.perf_counter(); from p4p_sumo.converters.dataset import find_entry; "
                f"e=find_entry([{str(data_dir)!r}], {target!r}); print(time.perf_counter()-t)")
        t0 = time.perf_counter()
        out = subprocess.run([sys.executable, "-c", code], env=env, cwd=REPO, capture_output=True, text=True, check=True)
        proc_s = time.perf_counter() - t0
        print(f"index build, {args.files} files x 2 records: {build_s:.2f} s")
        print(f"lookup of {target} -> {Path(entry.file).name}:{entry.offset}: in-process {lookup_s * 1e3:.0f} ms, "
              f"fresh process {proc_s:.2f} s (of which lookup with imports {float(out.stdout):.2f} s)")


if __name__ == "__main__":
    main()
