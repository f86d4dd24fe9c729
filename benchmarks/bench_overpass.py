"""Fidelity of the converter on generated overpasses, with heights and as a 2-D converter.

    python benchmarks/bench_overpass.py [--maps 20]

Converts the maps of ``synth`` kind ``overpass`` (seeds 0..N-1, map only) twice: as shipped,
and with ``lane_graph.VERTICAL_CLEARANCE_M = inf`` (what the converter did before heights),
whose false conflicts are then counted in 3-D. Prints one JSON line: the height differences of
the grade-separated lane pairs (what the clearance threshold must separate), the report figures,
and the 2-D converter's junction lanes and false conflicts per map.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from p4p_sumo.converters import fidelity, lane_graph as lg  # noqa: E402
from p4p_sumo.converters.convert import convert_scenario, network_files  # noqa: E402
from p4p_sumo.synth.generate import _map_only_scenario  # noqa: E402
from p4p_sumo.synth.maps import generate_map  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--maps", type=int, default=20)
    N = parser.parse_args().maps
    rows = []; dz_sep = []; old_false = []; old_junction_lanes = []
    for seed in range(N):
        m = generate_map("overpass", np.random.default_rng(seed))
        sc = _map_only_scenario(f"ov{seed:014d}", m, None)
        pieces, _ = lg.repair_lanes(sc); sep = set(); lg.find_crossings(pieces, sep)
        for a, b in sep:
            dz_sep.append(abs(sc.road_map.lanes[int(a)].polyline[0, 2] - sc.road_map.lanes[int(b)].polyline[0, 2]))
        with tempfile.TemporaryDirectory() as t:
            r = convert_scenario(sc, t, force=True); rows.append(r)
            saved = lg.VERTICAL_CLEARANCE_M; lg.VERTICAL_CLEARANCE_M = np.inf
            g_old = lg.build_lane_graph(sc); convert_scenario(sc, t, force=True)
            lg.VERTICAL_CLEARANCE_M = saved
            f = network_files(sc.scenario_id, t)
            chains = fidelity.sumo_chains(fidelity.read_net(f.net), g_old)
            old_false.append(len(fidelity.false_conflicts(g_old, chains, f.net)))
            old_junction_lanes.append(len(g_old.intersection_keys))
    k = lambda key: [x[key] for x in rows]
    print(json.dumps({"maps": N, "grade_separated_dz_m": [round(min(dz_sep), 2), round(max(dz_sep), 2)],
      "path_error_max_m": max(k("path_error_max_m")), "connectivity_min": min(k("connectivity")),
      "conflict_coverage_min": min(k("conflict_coverage")), "false_conflicts": sum(k("false_conflicts")),
      "seconds_max": max(k("seconds")), "junctions": sum(x["counts"]["junctions"] for x in rows),
      "2d_false_conflicts_per_map": [min(old_false), max(old_false)], "2d_junction_lanes": [min(old_junction_lanes), max(old_junction_lanes)]}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
