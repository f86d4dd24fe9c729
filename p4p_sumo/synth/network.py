"""The SUMO network a synthetic map's traffic runs on, built by the project's converter.

Why no conversion code here: the traffic must run on the very network ``p4p-sumo convert``
builds from the finished record (same lane graph, same junction logic, same traffic-light link
indices), so this module only calls ``p4p_sumo.converters.convert.convert_scenario`` and hands back what
the simulation needs: the net file, per traffic light which link index each WOMD intersection
lane drives, and the converter's fidelity figures for the map.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from p4p_sumo.converters.convert import convert_scenario, load_tls_mapping, network_files
from p4p_sumo.scenario import Scenario

#: The converter's fidelity targets; every generated map must meet them.
FIDELITY_TARGETS = {"path_error_max_m": ("<=", 0.05), "connectivity": (">=", 1.0),
                    "conflict_coverage": (">=", 0.99), "route_coverage": (">=", 0.95)}


@dataclass(frozen=True)
class BuiltNetwork:
    net_path: Path
    tls_links: dict[str, dict[int, int]]  # tls id -> {WOMD lane id: link index}
    fidelity: dict[str, float]  # the FIDELITY_TARGETS keys of the converter's report


def meets_targets(report: dict) -> list[str]:
    """The fidelity figures of a converter report that miss their target (empty: all met)."""
    missed = []
    for key, (op, target) in FIDELITY_TARGETS.items():
        value = float(report[key])
        if (op == "<=" and value > target) or (op == ">=" and value < target):
            missed.append(f"{key} {value} (target {op} {target})")
    return missed


def build_network(scenario: Scenario, out_dir: Path) -> BuiltNetwork:
    """Convert ``scenario``'s map into ``out_dir/<id>/`` with the project's converter."""
    report = convert_scenario(scenario, out_dir, force=True)
    files = network_files(scenario.scenario_id, out_dir)
    tls = {tls_id: {int(lane): int(link) for lane, link in entry["lane_link_index"].items()}
           for tls_id, entry in load_tls_mapping(files).items()}
    return BuiltNetwork(net_path=files.net, tls_links=tls,
                        fidelity={key: report[key] for key in FIDELITY_TARGETS})
