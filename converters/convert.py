"""Public API of the WOMD -> SUMO converter: one scenario in, one folder of SUMO files out.

``convert_scenario(scenario, out_dir)`` writes ``out_dir/<id>/``:

- ``<id>.net.xml`` (netconvert output), ``<id>.rou.xml`` (one map-matched route per track),
  ``<id>.sumocfg`` (step 0.1 s; runs in ``sumo`` and opens in ``sumo-gui``),
  ``<id>.poly.xml`` (crosswalk and speed-bump polygons), the plain XML netconvert read
  (``.nod/.edg/.con/.tll.xml``);
- ``<id>.tls.json``: per traffic light, WOMD lane id -> link index and the SUMO state string of
  every WOMD step (for ``trafficlight.setRedYellowGreenState``);
- ``<id>.lanes.json``: WOMD lane id -> SUMO edge / internal lanes, and each track's route;
- ``report.json``: fidelity figures, repairs, netconvert warnings, timing, and the input hash
  that lets ``ensure_converted`` skip an unchanged scenario.

Network files are deterministic (same scenario and converter version -> same bytes);
``report.json`` also holds timings, so it is not.
"""

from __future__ import annotations

import hashlib
import json
import time
from dataclasses import fields, is_dataclass
from pathlib import Path

import numpy as np

from p4p_sumo.converters import fidelity
from p4p_sumo.converters.dataset import NETWORKS_DIR
from p4p_sumo.converters.scenario_index import default_cache_dir
from p4p_sumo.errors import InputError
from p4p_sumo.process.file_lock import exclusive_file_lock, folder_lock_path
from p4p_sumo.converters.lane_graph import build_lane_graph
from p4p_sumo.converters.right_of_way import rewrite_junction_logic
from p4p_sumo.converters.routes import build_elements, match_tracks, write_routes
from p4p_sumo.scenario import STEP_S, ObjectType, Scenario, scenario_id_problem
from p4p_sumo.converters.sumo_network import (
    NetworkFiles,
    run_netconvert,
    write_crosswalk_polygons,
    write_plain_xml,
)

#: Bump whenever the output for an unchanged scenario changes: forces re-conversion.
CONVERTER_VERSION = "1.1.0"


class ConversionError(InputError):
    """A scenario that cannot be converted (message names the scenario and the reason)."""

    def __init__(self, message: str, reason: str = "conversion_failed") -> None:
        super().__init__(message)
        self.reason = reason


def network_files(scenario_id: str, out_dir: Path | str | None = None) -> NetworkFiles:
    """Where the files of ``scenario_id`` live (``out_dir`` defaults to the repo's networks/).

    InputError for an id that is not a plain file name (``scenario_id_problem``): the folder
    must stay inside ``out_dir`` whatever the record says."""
    problem = scenario_id_problem(scenario_id)
    if problem:
        raise InputError(problem)
    base = Path(out_dir) if out_dir is not None else NETWORKS_DIR
    return NetworkFiles(base / scenario_id, scenario_id)


def scenario_hash(scenario: Scenario) -> str:
    """SHA-256 over every field of the scenario (arrays by bytes), independent of dict order."""
    h = hashlib.sha256()

    def feed(obj) -> None:
        if isinstance(obj, np.ndarray):
            h.update(str(obj.dtype).encode() + str(obj.shape).encode())
            h.update(np.ascontiguousarray(obj).tobytes())
        elif is_dataclass(obj):
            h.update(type(obj).__name__.encode())
            for f in fields(obj):
                h.update(f.name.encode())
                feed(getattr(obj, f.name))
        elif isinstance(obj, dict):
            h.update(b"{")
            for k in sorted(obj, key=str):
                h.update(str(k).encode())
                feed(obj[k])
            h.update(b"}")
        elif isinstance(obj, (list, tuple)):
            h.update(b"[")
            for x in obj:
                feed(x)
            h.update(b"]")
        else:
            h.update(repr(obj).encode())

    feed(scenario)
    return h.hexdigest()


def write_sumocfg(files: NetworkFiles, end_s: float) -> None:
    files.sumocfg.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        "<configuration>\n"
        "    <input>\n"
        f'        <net-file value="{files.net.name}"/>\n'
        f'        <route-files value="{files.rou.name}"/>\n'
        f'        <additional-files value="{files.poly.name}"/>\n'
        "    </input>\n"
        "    <time>\n"
        '        <begin value="0"/>\n'
        f'        <end value="{end_s:.1f}"/>\n'
        f'        <step-length value="{STEP_S}"/>\n'
        "    </time>\n"
        "    <processing>\n"
        '        <ignore-route-errors value="true"/>\n'
        '        <collision.action value="warn"/>\n'
        '        <collision.mingap-factor value="0"/>\n'
        '        <time-to-teleport value="-1"/>\n'
        "    </processing>\n"
        "    <report>\n"
        '        <no-step-log value="true"/>\n'
        "    </report>\n"
        "</configuration>\n"
    )


def _read_report(files: NetworkFiles) -> dict | None:
    try:
        return json.loads(files.report.read_text())
    except (OSError, ValueError):
        return None


def is_up_to_date(files: NetworkFiles, input_hash: str) -> bool:
    """True when the folder holds a complete conversion of this input by this converter."""
    report = _read_report(files)
    return bool(
        report
        and report.get("input_hash") == input_hash
        and report.get("converter_version") == CONVERTER_VERSION
        and all(p.exists() for p in (files.net, files.rou, files.sumocfg, files.tls_json))
    )


def convert_scenario(scenario: Scenario, out_dir: Path | str | None = None, force: bool = False) -> dict:
    """Convert one scenario; returns the report (also written to ``report.json``).

    One process at a time converts into a given folder (a lock in the cache's ``locks/``,
    ``p4p_sumo.process.file_lock``): a second one waits, then finds the conversion done and
    skips it, instead of writing the same files at the same moment.
    """
    folder = network_files(scenario.scenario_id, out_dir).folder
    with exclusive_file_lock(folder_lock_path(default_cache_dir() / "locks", folder)):
        return _convert_scenario_unlocked(scenario, out_dir, force)


def _convert_scenario_unlocked(scenario: Scenario, out_dir: Path | str | None, force: bool) -> dict:
    """``convert_scenario`` without the lock.

    Skipped (the stored report is returned with ``"skipped": true``) when the folder already
    holds a conversion of the same input by the same converter version, unless ``force``.
    Raises ConversionError (an InputError) naming the scenario when it cannot be converted.
    """
    files = network_files(scenario.scenario_id, out_dir)
    input_hash = scenario_hash(scenario)
    if not force and is_up_to_date(files, input_hash):
        report = _read_report(files) or {}
        report["skipped"] = True
        return report
    t0 = time.perf_counter()
    try:
        graph = build_lane_graph(scenario)
    except ValueError as exc:
        raise ConversionError(f"scenario {scenario.scenario_id}: bad map: {exc}", "bad_map") from None
    if not graph.road_keys:
        raise ConversionError(f"scenario {scenario.scenario_id}: the map has no usable lanes", "no_lanes")
    plan = write_plain_xml(scenario, graph, files)
    write_crosswalk_polygons(scenario, files)
    warnings = run_netconvert(files)
    t_net = time.perf_counter()
    right_of_way = rewrite_junction_logic(files.net, graph.paths, plan["conflicts"])

    elements = build_elements(graph)
    matches = match_tracks(scenario, graph, elements)
    write_routes(scenario, graph, matches, files.rou)
    write_sumocfg(files, end_s=scenario.num_steps * STEP_S + 60.0)

    net = fidelity.read_net(files.net)
    chains = fidelity.sumo_chains(net, graph)
    errors = fidelity.path_errors_m(graph, chains)
    conn, missing_links = fidelity.connectivity(graph, chains, fidelity.womd_links(scenario))
    cover, missed = fidelity.conflict_coverage(graph, chains, plan["conflicts"], files.net)
    false_foes = fidelity.false_conflicts(graph, chains, files.net)
    _write_tls_json(files, plan["tls"])
    _write_lanes_json(files, graph, chains, matches, scenario)

    vehicles = [
        m for m in matches
        if int(scenario.tracks.object_types[m.track_index]) == ObjectType.VEHICLE and m.moving
    ]
    matched = [m for m in vehicles if m.matched]
    lateral = np.concatenate([m.lateral_errors_m for m in matched]) if matched else np.empty(0)
    finite = errors[np.isfinite(errors)]
    report = {
        "scenario_id": scenario.scenario_id,
        "converter_version": CONVERTER_VERSION,
        "input_hash": input_hash,
        "path_error_max_m": _r(finite.max()) if finite.size else 0.0,
        "path_error_mean_m": _r(finite.mean()) if finite.size else 0.0,
        "connectivity": _r(conn, 6),
        "conflict_coverage": _r(cover, 6),
        "false_conflicts": len(false_foes),
        "route_coverage": _r(len(matched) / len(vehicles), 6) if vehicles else 1.0,
        "match_lateral_error_mean_m": _r(lateral.mean()) if lateral.size else 0.0,
        "netconvert_warnings": len(warnings),
        "seconds": _r(time.perf_counter() - t0, 3),
        "netconvert_seconds": _r(t_net - t0, 3),
        "counts": {
            "lanes": len(scenario.road_map.lanes),
            "road_edges": len(graph.road_keys),
            "intersection_lanes": len(graph.intersection_keys),
            "junctions": len(graph.junction_lanes),
            "junction_paths": sum(1 for p in graph.paths if p.via),
            "direct_links": sum(1 for p in graph.paths if not p.via),
            "conflicting_path_pairs": len(plan["conflicts"]),
            "grade_separated_lane_pairs": len(graph.grade_separated_pairs),
            "traffic_lights": len(plan["tls"]),
            "stop_junctions": len(plan["stops"]),
            "moving_vehicles": len(vehicles),
            "matched_moving_vehicles": len(matched),
            "tracks_routed": len(matches),
        },
        "missing_links": [list(x) for x in missing_links],
        "missed_conflicts": [
            {"a": _path_name(graph.paths[i]), "b": _path_name(graph.paths[j]), "kind": k}
            for i, j, k in missed
        ],
        "false_conflict_pairs": [
            {"a": _path_name(graph.paths[i]), "b": _path_name(graph.paths[j])} for i, j in false_foes
        ],
        "unmatched_vehicles": [
            {"track_id": int(scenario.tracks.ids[m.track_index]), "reason": m.reason}
            for m in vehicles if not m.matched
        ],
        "repairs": graph.repairs,
        "right_of_way": right_of_way.as_report(lambda i: _path_name(graph.paths[i])),
        "warnings": warnings,
        "files": {k: p.name for k, p in _file_map(files).items()},
    }
    files.report.write_text(json.dumps(report, indent=1, sort_keys=True) + "\n")
    report["skipped"] = False
    return report


def ensure_converted(scenario: Scenario, out_dir: Path | str | None = None) -> NetworkFiles:
    """The network files of ``scenario``, converting first when they are missing or stale.

    What the co-simulation calls: ``files.net``, ``files.rou``, ``files.sumocfg`` and
    ``files.tls_json`` are then ready to load.
    """
    files = network_files(scenario.scenario_id, out_dir)
    convert_scenario(scenario, out_dir)
    return files


def load_tls_mapping(files: NetworkFiles) -> dict:
    """``{tls_id: {"lane_link_index": {womd_lane_id: index}, "states_per_step": [...], ...}}``."""
    data = json.loads(files.tls_json.read_text())
    for entry in data.values():
        entry["lane_link_index"] = {int(k): v for k, v in entry["lane_link_index"].items()}
    return data


def _file_map(files: NetworkFiles) -> dict[str, Path]:
    return {
        "net": files.net, "rou": files.rou, "sumocfg": files.sumocfg, "poly": files.poly,
        "nod": files.nod, "edg": files.edg, "con": files.con, "tll": files.tll,
        "tls_json": files.tls_json, "lanes_json": files.lanes_json,
    }


def _path_name(path) -> str:
    return "->".join((path.from_key, *path.via, path.to_key))


def _r(x, digits: int = 4) -> float:
    return round(float(x), digits)


def _write_tls_json(files: NetworkFiles, tls: dict) -> None:
    data = {}
    for tls_id, plan in sorted(tls.items()):
        data[tls_id] = {
            "lane_link_index": {str(k): v for k, v in sorted(plan.lane_link_index.items())},
            "uncontrolled_link_indices": plan.uncontrolled_links,
            "num_links": len(plan.states_per_step[0]) if plan.states_per_step else 0,
            "states_per_step": plan.states_per_step,
            "state_chars": {
                "GO": "G (g where a conflicting link is green too)", "ARROW_GO": "G",
                "CAUTION/ARROW_CAUTION": "y", "STOP/ARROW_STOP": "r", "FLASHING_STOP": "s",
                "FLASHING_CAUTION": "o", "UNKNOWN/uncontrolled": "O",
            },
        }
    files.tls_json.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")


def _write_lanes_json(files: NetworkFiles, graph, chains, matches, scenario: Scenario) -> None:
    edges = {}
    for key in graph.road_keys:
        p = graph.lanes[key]
        edges[key] = {"womd_lane_id": p.womd_id, "s_range_m": [round(x, 3) for x in p.s_range_m]}
    connections = []
    for path, chain in zip(graph.paths, chains):
        connections.append({
            "from": path.from_key, "to": path.to_key, "junction": path.junction,
            "womd_lanes": [graph.lanes[k].womd_id for k in path.via],
            "sumo_internal_lanes": chain.internal_lanes if chain else None,
        })
    routes = {
        str(int(scenario.tracks.ids[m.track_index])): {
            "edges": m.edges, "matched": m.matched, "vclass": m.vclass, "depart_step": m.depart_step,
        }
        for m in matches
    }
    data = {"edges": edges, "connections": connections, "routes": routes,
            "junction_of_womd_lane": {k: v for k, v in graph.junction_of_lane.items()}}
    files.lanes_json.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")
