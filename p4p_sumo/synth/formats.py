"""Write a typed ``Scenario`` in WOMD's other formats: tf.Example records and ScenarioNet pickles.

Why: the readers of those formats (``converters/tf_example.py``, ``converters/scenarionet.py``)
must be measured against a known original. The generator's scenarios, written here and read back,
give that round trip (``benchmarks/bench_formats.py``).

- **tf.Example** (``tf_example_bytes``): the fixed-size tensors of WOMD's ``tf_example`` files.
  Map features are resampled every ``ROADGRAPH_SPACING_M`` from their start as WOMD samples
  them (the true end can fall up to one spacing short; ``dir`` is the unit vector to the next
  sample, 0 at the last), nearest to the recording car first until the 20,000 slots are full.
  Lane links, neighbours, boundaries, speed limits and driveways are not in the format and are
  not written. Agents beyond 128 slots: the recording car, the tracks to predict, the objects of
  interest, then the nearest.
- **ScenarioNet** (``scenarionet_dict`` / ``write_scenarionet``): MetaDrive's
  ``ScenarioDescription`` as plain dicts and numpy arrays (no metadrive classes), one
  ``sd_<dataset>_<id>.pkl`` per scenario plus ``dataset_summary.pkl`` and ``dataset_mapping.pkl``.
"""

from __future__ import annotations

import os
import pickle
from collections.abc import Iterable
from pathlib import Path

import numpy as np

from p4p_sumo.converters import scenarionet as sn
from p4p_sumo.converters import tf_example as tfx
from p4p_sumo.converters.proto import womd_scenario_pb2 as pb
from p4p_sumo.converters.tfrecord import write_records
from p4p_sumo.scenario import MPH_TO_MPS, LaneType, Scenario, StateColumn

#: WOMD's tf.Example roadgraph spacing.
ROADGRAPH_SPACING_M = 0.5


# ---------------------------------------------------------------------------------------------
# tf.Example


def sample_polyline(points: np.ndarray, spacing_m: float = ROADGRAPH_SPACING_M) -> np.ndarray:
    """``(N, 3)`` points at arc lengths 0, spacing, 2 spacing, ... up to the polyline's length
    (a length short of a whole spacing by under 1 mm counts as whole: rounding, not geometry)."""
    points = np.asarray(points, dtype=np.float64)
    if len(points) < 2:
        return points.copy()
    arc = np.concatenate(([0.0], np.cumsum(np.linalg.norm(np.diff(points[:, :2], axis=0), axis=1))))
    s = np.minimum(np.arange(0.0, arc[-1] + 1e-3, spacing_m), arc[-1])
    return np.column_stack([np.interp(s, arc, points[:, k]) for k in range(3)])


def _roadgraph_items(scenario: Scenario) -> list[tuple[int, int, np.ndarray]]:
    """(feature id, roadgraph type, (N, 3) samples) of every map feature the format holds."""
    rm = scenario.road_map
    lane_code = {v: k for k, v in tfx.ROADGRAPH_LANE_TYPES.items()}
    line_code = {int(v): k for k, v in tfx.ROADGRAPH_ROAD_LINE_TYPES.items()}
    edge_code = {int(v): k for k, v in tfx.ROADGRAPH_ROAD_EDGE_TYPES.items()}
    items = []
    for fid, lane in rm.lanes.items():
        items.append((fid, lane_code[LaneType(lane.type)], sample_polyline(lane.polyline)))
    for fid, line in rm.road_lines.items():
        items.append((fid, line_code.get(int(line.type), line_code[1]), sample_polyline(line.polyline)))
    for fid, edge in rm.road_edges.items():
        items.append((fid, edge_code.get(int(edge.type), 15), sample_polyline(edge.polyline)))
    for fid, sign in rm.stop_signs.items():
        items.append((fid, tfx.ROADGRAPH_STOP_SIGN, np.asarray(sign.position, dtype=np.float64)[None, :]))
    for group, code in ((rm.crosswalks, tfx.ROADGRAPH_CROSSWALK), (rm.speed_bumps, tfx.ROADGRAPH_SPEED_BUMP)):
        for fid, poly in group.items():
            items.append((fid, code, np.asarray(poly.polygon, dtype=np.float64)))
    return items


def _sdc_xy(scenario: Scenario) -> np.ndarray:
    xy = scenario.tracks.xy[scenario.sdc_track_index]
    ok = np.isfinite(xy).all(axis=1)
    return xy[scenario.current_time_index] if ok[scenario.current_time_index] else (xy[ok][0] if ok.any() else np.zeros(2))


def _roadgraph(scenario: Scenario) -> dict[str, np.ndarray]:
    """The five roadgraph tensors, nearest features to the recording car first."""
    centre = _sdc_xy(scenario)
    items = sorted(_roadgraph_items(scenario),
                   key=lambda it: (float(np.min(np.linalg.norm(it[2][:, :2] - centre, axis=1))), it[0]))
    n = tfx.ROADGRAPH_SLOTS
    xyz = np.zeros((n, 3), dtype=np.float32)
    direction = np.zeros((n, 3), dtype=np.float32)
    ids = np.full(n, -1, dtype=np.int64)
    types = np.full(n, -1, dtype=np.int64)
    valid = np.zeros(n, dtype=np.int64)
    pos = 0
    for fid, code, pts in items:
        take = min(len(pts), n - pos)
        if take <= 0:
            break
        pts = pts[:take]
        d = np.zeros_like(pts)
        if take > 1:
            step = np.diff(pts, axis=0)
            norm = np.linalg.norm(step, axis=1, keepdims=True)
            d[:-1] = np.divide(step, norm, out=np.zeros_like(step), where=norm > 0)
        sl = slice(pos, pos + take)
        xyz[sl], direction[sl], ids[sl], types[sl], valid[sl] = pts, d, fid, code, 1
        pos += take
    return {"roadgraph_samples/xyz": xyz, "roadgraph_samples/dir": direction, "roadgraph_samples/id": ids,
            "roadgraph_samples/type": types, "roadgraph_samples/valid": valid}


def _agent_slots(scenario: Scenario) -> list[int]:
    """Track indices written, at most 128: sdc, to-predict, of-interest, then nearest."""
    tracks = scenario.tracks
    first = [scenario.sdc_track_index, *scenario.tracks_to_predict,
             *(tracks.index_of(i) for i in scenario.objects_of_interest)]
    chosen = list(dict.fromkeys(first))
    if tracks.num_tracks > tfx.NUM_AGENT_SLOTS:
        centre = _sdc_xy(scenario)
        dist = np.nanmin(np.linalg.norm(tracks.xy - centre, axis=-1), axis=1)
        rest = [int(a) for a in np.argsort(np.nan_to_num(dist, nan=np.inf), kind="stable") if a not in chosen]
    else:
        rest = [a for a in range(tracks.num_tracks) if a not in chosen]
    return sorted((chosen + rest)[: tfx.NUM_AGENT_SLOTS])


def tf_example_features(scenario: Scenario) -> dict[str, np.ndarray | list[bytes]]:
    """``{key: values}`` of the tf.Example of a scenario: WOMD's 10 past, 1 current and 80 future
    steps for a 91-step scenario with current step 10; the scenario's own past and future lengths
    otherwise (the reader measures them back)."""
    tracks = scenario.tracks
    slots = _agent_slots(scenario)
    a, t = tfx.NUM_AGENT_SLOTS, scenario.num_steps
    spans = (("past", scenario.current_time_index), ("current", 1), ("future", t - scenario.current_time_index - 1))
    states = np.full((a, t, len(StateColumn)), -1.0)
    valid = np.zeros((a, t), dtype=bool)
    states[: len(slots)] = np.where(tracks.valid[slots][..., None], tracks.states[slots], -1.0)
    valid[: len(slots)] = tracks.valid[slots]
    out: dict[str, np.ndarray | list[bytes]] = {tfx.SCENARIO_ID_KEY: [scenario.scenario_id.encode()]}
    per_agent = {key: np.full(a, -1.0) for key in tfx.AGENT_KEYS}
    per_agent["state/id"][: len(slots)] = tracks.ids[slots]
    per_agent["state/type"][: len(slots)] = tracks.object_types[slots]
    for key, chosen in (("state/is_sdc", [scenario.sdc_track_index]), ("state/tracks_to_predict", scenario.tracks_to_predict),
                        ("state/objects_of_interest", [tracks.index_of(i) for i in scenario.objects_of_interest])):
        per_agent[key][: len(slots)] = [1 if s in chosen else 0 for s in slots]
    for key in tfx.AGENT_KEYS:
        out[key] = per_agent[key].astype(np.float32 if key in ("state/id", "state/type") else np.int64)
    micros = np.rint(scenario.timestamps_seconds * 1e6).astype(np.int64)
    lo = 0
    for span, n in spans:
        sl = slice(lo, lo + n)
        for name, column in tfx.STATE_FLOAT_FIELDS.items():
            out[f"state/{span}/{name}"] = states[:, sl, column].astype(np.float32)
        out[f"state/{span}/valid"] = valid[:, sl].astype(np.int64)
        out[f"state/{span}/timestamp_micros"] = np.where(valid[:, sl], micros[sl], -1).astype(np.int64)
        out.update(_signal_span(scenario, span, sl))
        lo += n
    out.update(_roadgraph(scenario))
    return out


def _signal_span(scenario: Scenario, span: str, steps: slice) -> dict[str, np.ndarray]:
    sig = scenario.signals
    n = steps.stop - steps.start
    k = tfx.NUM_SIGNAL_SLOTS
    lanes = sig.lane_ids[:k]
    ids = np.full((n, k), -1, dtype=np.int64)
    state = np.full((n, k), -1, dtype=np.int64)
    valid = np.zeros((n, k), dtype=np.int64)
    xyz = np.full((n, k, 3), -1.0, dtype=np.float32)
    present = np.ones((n, lanes.size), dtype=bool)  # every controlled lane, every step (UNKNOWN too)
    ids[:, : lanes.size] = np.where(present, lanes, -1)
    state[:, : lanes.size] = np.where(present, sig.states[steps, : lanes.size], -1)
    valid[:, : lanes.size] = present
    xyz[:, : lanes.size] = np.where(present[..., None], np.nan_to_num(sig.stop_points[: lanes.size], nan=-1.0), -1.0)
    prefix = f"traffic_light_state/{span}"
    out = {f"{prefix}/id": ids, f"{prefix}/state": state, f"{prefix}/valid": valid,
           f"{prefix}/x": xyz[..., 0], f"{prefix}/y": xyz[..., 1], f"{prefix}/z": xyz[..., 2]}
    return out


def tf_example_bytes(scenario: Scenario) -> bytes:
    """The serialized ``tf.train.Example`` (deterministic bytes)."""
    example = pb.TfExample()
    feature = example.features.feature
    for key, values in tf_example_features(scenario).items():
        if isinstance(values, list):
            feature[key].bytes_list.value.extend(values)
        elif values.dtype.kind == "f":
            feature[key].float_list.value.extend(values.ravel().tolist())
        else:
            feature[key].int64_list.value.extend(values.ravel().tolist())
    return example.SerializeToString(deterministic=True)


def write_tf_examples(path: str | os.PathLike, scenarios: Iterable[Scenario], compress: bool = False) -> list[int]:
    """A TFRecord file of tf.Example records; returns each record's offset."""
    return write_records(path, (tf_example_bytes(s) for s in scenarios), compress=compress)


# ---------------------------------------------------------------------------------------------
# ScenarioNet

#: The dataset name in file names and metadata.
SCENARIONET_DATASET = "p4p_synth"


def _type_name(table: dict, value: int, default: str) -> str:
    names = {int(v): k for k, v in reversed(list(table.items()))}  # the first name of each value wins
    return names.get(int(value), default)


def _boundary_dicts(segments) -> list[dict]:
    # ScenarioNet stores every boundary field as a string.
    return [{"lane_start_index": str(b.lane_start_index), "lane_end_index": str(b.lane_end_index),
             "boundary_type": _type_name(sn.ROAD_LINE_TYPES, b.boundary_type, "UNKNOWN_LINE"),
             "boundary_feature_id": str(b.boundary_feature_id)} for b in segments]


def _neighbor_dicts(neighbors) -> list[dict]:
    return [{"id": str(n.feature_id), "feature_id": str(n.feature_id),
             "self_start_index": str(n.self_start_index), "self_end_index": str(n.self_end_index),
             "neighbor_start_index": str(n.neighbor_start_index), "neighbor_end_index": str(n.neighbor_end_index),
             "boundaries": _boundary_dicts(n.boundaries)} for n in neighbors]


def _map_features(scenario: Scenario) -> dict[str, dict]:
    rm = scenario.road_map
    out: dict[str, dict] = {}
    for fid, lane in rm.lanes.items():
        out[str(fid)] = {
            "type": _type_name(sn.LANE_TYPES, lane.type, "LANE_UNKNOWN"),
            "polyline": np.asarray(lane.polyline, dtype=np.float64),
            "speed_limit_mph": lane.speed_limit_mps / MPH_TO_MPS if lane.speed_limit_mps else None,
            "speed_limit_kmh": lane.speed_limit_mps * 3.6 if lane.speed_limit_mps else None,
            "interpolating": bool(lane.interpolating),
            "entry_lanes": [int(i) for i in lane.entry_lanes], "exit_lanes": [int(i) for i in lane.exit_lanes],
            "left_neighbor": _neighbor_dicts(lane.left_neighbors),
            "right_neighbor": _neighbor_dicts(lane.right_neighbors),
            "left_boundaries": _boundary_dicts(lane.left_boundaries),
            "right_boundaries": _boundary_dicts(lane.right_boundaries),
        }
    for fid, line in rm.road_lines.items():
        out[str(fid)] = {"type": _type_name(sn.ROAD_LINE_TYPES, line.type, "UNKNOWN_LINE"),
                         "polyline": np.asarray(line.polyline, dtype=np.float64)}
    for fid, edge in rm.road_edges.items():
        out[str(fid)] = {"type": _type_name(sn.ROAD_EDGE_TYPES, edge.type, "ROAD_EDGE_BOUNDARY"),
                         "polyline": np.asarray(edge.polyline, dtype=np.float64)}
    for fid, sign in rm.stop_signs.items():
        out[str(fid)] = {"type": "STOP_SIGN", "lane": [int(i) for i in sign.lanes],
                         "position": np.asarray(sign.position, dtype=np.float64)}
    for kind, attr in sn.POLYGON_TYPES.items():
        for fid, poly in getattr(rm, attr).items():
            out[str(fid)] = {"type": kind, "polygon": np.asarray(poly.polygon, dtype=np.float64)}
    return dict(sorted(out.items(), key=lambda kv: int(kv[0])))


def _track_dicts(scenario: Scenario) -> dict[str, dict]:
    """Tracks as ScenarioNet holds them, invalid states zero. float64 throughout (ScenarioNet's
    own WOMD files hold float32, which the reader takes as well): normalised headings are not
    float32 values, and the round trip must give back the same arrays."""
    tr = scenario.tracks
    states = np.where(tr.valid[..., None], tr.states, 0.0)
    out = {}
    for a in range(tr.num_tracks):
        s = states[a]
        out[str(int(tr.ids[a]))] = {
            "type": _type_name(sn.OBJECT_TYPES, tr.object_types[a], "OTHER"),
            "state": {
                "position": s[:, StateColumn.X : StateColumn.Z + 1].copy(),
                "heading": s[:, StateColumn.HEADING].copy(),
                "velocity": s[:, StateColumn.VX : StateColumn.VY + 1].copy(),
                "length": s[:, StateColumn.LENGTH].copy(),
                "width": s[:, StateColumn.WIDTH].copy(),
                "height": s[:, StateColumn.HEIGHT].copy(),
                "valid": tr.valid[a].copy(),
            },
            "metadata": {"track_length": scenario.num_steps, "object_id": str(int(tr.ids[a])),
                         "type": _type_name(sn.OBJECT_TYPES, tr.object_types[a], "OTHER"),
                         "dataset": SCENARIONET_DATASET},
        }
    return out


def _dynamic_map_states(scenario: Scenario) -> dict[str, dict]:
    sig = scenario.signals
    names = {int(v): k for k, v in sn.SIGNAL_STATES.items()}
    out = {}
    for j, lane in enumerate(sig.lane_ids.tolist()):
        out[str(lane)] = {"type": "TRAFFIC_LIGHT", "lane": str(lane),
                          "state": {"object_state": [names[int(v)] for v in sig.states[:, j]]},
                          "stop_point": np.asarray(sig.stop_points[j], dtype=np.float64),
                          "metadata": {"track_length": scenario.num_steps, "type": "TRAFFIC_LIGHT",
                                       "object_id": str(lane), "dataset": SCENARIONET_DATASET}}
    return out


def scenarionet_dict(scenario: Scenario) -> dict:
    """The ``ScenarioDescription`` of ``scenario`` as plain dicts, lists and numpy arrays."""
    scenario.validate()
    tr = scenario.tracks
    ids = [str(int(i)) for i in tr.ids]
    metadata = {
        "scenario_id": scenario.scenario_id, "dataset": SCENARIONET_DATASET, "coordinate": "waymo",
        "timestep": 0.1, "ts": np.asarray(scenario.timestamps_seconds, dtype=np.float64),
        "current_time_index": int(scenario.current_time_index),
        "sdc_id": ids[scenario.sdc_track_index], "sdc_track_index": int(scenario.sdc_track_index),
        "objects_of_interest": [str(int(i)) for i in scenario.objects_of_interest],
        "tracks_to_predict": {ids[i]: {"track_index": int(i), "track_id": ids[i], "difficulty": 0,
                                       "object_type": _type_name(sn.OBJECT_TYPES, tr.object_types[i], "OTHER")}
                              for i in scenario.tracks_to_predict},
        "source_file": scenario.scenario_id, "track_length": scenario.num_steps, "metadrive_processed": False,
    }
    return {"id": scenario.scenario_id, "version": "2023-05-10", "length": scenario.num_steps,
            "tracks": _track_dicts(scenario), "dynamic_map_states": _dynamic_map_states(scenario),
            "map_features": _map_features(scenario), "metadata": metadata}


def scenarionet_file_name(scenario_id: str) -> str:
    return f"sd_{SCENARIONET_DATASET}_{scenario_id}.pkl"


def write_scenarionet(out_dir: str | os.PathLike, scenarios: Iterable[Scenario]) -> list[Path]:
    """A ScenarioNet database folder: one ``sd_*.pkl`` per scenario, ``dataset_summary.pkl``
    (file name -> metadata) and ``dataset_mapping.pkl`` (file name -> sub-folder, "" here).
    Returns the scenario files written."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    summary, mapping, files = {}, {}, []
    for scenario in scenarios:
        sd = scenarionet_dict(scenario)
        name = scenarionet_file_name(scenario.scenario_id)
        (out / name).write_bytes(pickle.dumps(sd, protocol=4))
        summary[name] = sd["metadata"]
        mapping[name] = ""
        files.append(out / name)
    (out / sn.SUMMARY_FILE).write_bytes(pickle.dumps(summary, protocol=4))
    (out / sn.MAPPING_FILE).write_bytes(pickle.dumps(mapping, protocol=4))
    return files


# ---------------------------------------------------------------------------------------------
# Generated scenarios in any format

#: What ``p4p-sumo synth --format`` writes.
OUTPUT_FORMATS = ("scenario", "tf_example", "scenarionet")


def write_generated(out_dir: str | os.PathLike, count: int, seed: int, output_format: str = "scenario",
                    kinds=None, per_file: int = 100, workers: int | None = None,
                    compress: bool = False, progress=None, num_steps: int | None = None,
                    traffic_profile: str = "normal") -> list:
    """``synth``'s scenarios written as WOMD Scenario records (``generate.write_scenarios``,
    unchanged), as tf.Example TFRecord files (``synth-<seed>.tf_example.tfrecord-KKKKK-of-NNNNN``,
    ``per_file`` records each) or as one ScenarioNet database folder. The same seed gives the
    same scenarios in every format; ``num_steps`` (default 91) makes long records
    (``generate.generate_one``). Returns the ``SynthResult`` of every scenario."""
    from p4p_sumo.converters.womd_reader import decode_scenario
    from p4p_sumo.synth.generate import iter_generate, write_scenarios
    from p4p_sumo.scenario import WOMD_NUM_STEPS
    from p4p_sumo.synth.maps import DEFAULT_KINDS

    kinds = list(kinds or DEFAULT_KINDS)
    num_steps = num_steps or WOMD_NUM_STEPS
    if output_format == "scenario":
        return write_scenarios(out_dir, count, seed, kinds=kinds, per_file=per_file, workers=workers,
                               compress=compress, progress=progress, num_steps=num_steps,
                               traffic_profile=traffic_profile)
    if output_format not in OUTPUT_FORMATS:
        raise ValueError(f"unknown output format {output_format!r}")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    results = []
    for result in iter_generate(count, seed, kinds, workers, num_steps=num_steps, traffic_profile=traffic_profile):
        results.append(result)
        if progress is not None:
            progress(result)
    scenarios = [decode_scenario(r.record) for r in results]
    if output_format == "scenarionet":
        write_scenarionet(out, scenarios)
        return results
    shards = max(1, -(-count // per_file))
    for k in range(shards):
        write_tf_examples(out / f"synth-{seed}.tf_example.tfrecord-{k:05d}-of-{shards:05d}",
                          scenarios[k * per_file:(k + 1) * per_file], compress=compress)
    return results
