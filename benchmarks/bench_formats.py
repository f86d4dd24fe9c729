"""Round trips through the other input formats: Scenario -> tf.Example / ScenarioNet -> Scenario -> SUMO.

    python benchmarks/bench_formats.py [--data PATH ...] [--limit N]

For every scenario (default: the bundled generated set; ``--data`` takes Scenario TFRecord files,
e.g. ``p4p-sumo synth --out /tmp/s --count 60 --seed 22`` or the real WOMD sample) the Scenario
original and its tf.Example and ScenarioNet copies are converted, and per format the script
prints: the share of the original's junction links (in-lane -> intersection lanes -> out-lane,
by WOMD lane ids) the copy's network keeps, the largest conflict_coverage difference, the largest
path_error_max_m, whether the lane graph is identical, and the decode time. The issue's targets
for tf.Example: links >= 99%, conflict_coverage within 0.01, path_error_max_m <= 0.1 m.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from p4p_sumo.converters import scenarionet, tf_example  # noqa: E402
from p4p_sumo.converters.convert import convert_scenario  # noqa: E402
from p4p_sumo.converters.dataset import BUNDLED_SCENARIOS_DIR  # noqa: E402
from p4p_sumo.converters.lane_graph import build_lane_graph  # noqa: E402
from p4p_sumo.converters.womd_reader import iter_scenarios  # noqa: E402
from p4p_sumo.synth.formats import scenarionet_dict, tf_example_bytes  # noqa: E402


def junction_links(out_dir: Path, scenario_id: str) -> set:
    data = json.loads((out_dir / scenario_id / f"{scenario_id}.lanes.json").read_text())
    return {(c["from"].split(".")[0], tuple(c["womd_lanes"]), c["to"].split(".")[0])
            for c in data["connections"] if c["womd_lanes"]}


def graph_signature(scenario) -> tuple:
    g = build_lane_graph(scenario)
    return (tuple((k, p.intersection, tuple(p.exits)) for k, p in g.lanes.items()),
            tuple((p.from_key, p.via, p.to_key, p.junction) for p in g.paths))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, nargs="+", default=sorted(BUNDLED_SCENARIOS_DIR.glob("*.tfrecord*")))
    parser.add_argument("--limit", type=int, default=0, help="at most this many scenarios (0: all)")
    args = parser.parse_args()
    scenarios = [s for path in args.data for s in iter_scenarios(path)]
    if args.limit:
        scenarios = scenarios[: args.limit]
    totals = {f: {"kept": 0, "links": 0, "cover": 0.0, "perr": 0.0, "same_graph": 0, "decode_s": []}
              for f in ("tf_example", "scenarionet")}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for scenario in scenarios:
            original = convert_scenario(scenario, tmp / "scenario", force=True)
            links = junction_links(tmp / "scenario", scenario.scenario_id)
            signature = graph_signature(scenario)
            copies = {}
            data = tf_example_bytes(scenario)
            t0 = time.perf_counter()
            copies["tf_example"] = tf_example.decode_tf_example(data)
            totals["tf_example"]["decode_s"].append(time.perf_counter() - t0)
            sd = scenarionet_dict(scenario)
            t0 = time.perf_counter()
            copies["scenarionet"] = scenarionet.scenario_from_description(sd)
            totals["scenarionet"]["decode_s"].append(time.perf_counter() - t0)
            row = [scenario.scenario_id]
            for fmt, copy in copies.items():
                report = convert_scenario(copy, tmp / fmt, force=True)
                kept = len(links & junction_links(tmp / fmt, copy.scenario_id))
                t = totals[fmt]
                t["kept"] += kept
                t["links"] += len(links)
                t["cover"] = max(t["cover"], abs(report["conflict_coverage"] - original["conflict_coverage"]))
                t["perr"] = max(t["perr"], report["path_error_max_m"])
                same = graph_signature(copy) == signature
                t["same_graph"] += same
                row.append(f"{fmt} {kept}/{len(links)} links, coverage {report['conflict_coverage']:.4f} "
                           f"(orig {original['conflict_coverage']:.4f}), path_error_max "
                           f"{report['path_error_max_m']:.3f} m, same graph {same}")
            print(" | ".join(row))
    print(f"{len(scenarios)} scenario(s)")
    for fmt, t in totals.items():
        share = t["kept"] / t["links"] if t["links"] else 1.0
        print(f"{fmt}: junction links kept {t['kept']}/{t['links']} ({100 * share:.2f}%), "
              f"max |conflict_coverage diff| {t['cover']:.4f}, max path_error_max_m {t['perr']:.3f}, "
              f"identical lane graph {t['same_graph']}/{len(scenarios)}, "
              f"decode median {1000 * statistics.median(t['decode_s']):.0f} ms")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
