"""Read ScenarioNet databases and ``sd_*.pkl`` files (MetaDrive ``ScenarioDescription``) as ``Scenario``.

ScenarioNet converts WOMD, nuScenes, nuPlan, Argoverse 2 and Lyft into one pickled format: a
database folder with ``dataset_summary.pkl`` (file name -> metadata), ``dataset_mapping.pkl``
(file name -> sub-folder) and one ``sd_*.pkl`` per scenario. metadrive is not needed: the files
hold plain dicts, lists, strings and numpy arrays.

Pickles can run code when loaded, so they are read through ``RestrictedUnpickler``: only the
builtins data types, numpy arrays, dtypes and scalars, and ``collections.defaultdict`` may be
constructed; anything else (a metadrive class, ``os.system`` in a ``__reduce__``) is refused
with one line naming the file and the global.

Mapping (``docs/converter.md``, "Other input formats"): string ids that are integers keep their
value (WOMD's), others are numbered in file order; headings are normalised; invalid states
become NaN; speed limits come from ``speed_limit_mph`` (else ``speed_limit_kmh``). Records at
another rate than 10 Hz are resampled to 10 Hz (linear in position, velocity and size, shortest
way round in heading, a step valid where both source steps around it are; signals take the
last source state) and ``Scenario.provenance.resampled_from_hz`` says so.
"""

from __future__ import annotations

import io
import os
import pickle
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from p4p_sumo.errors import InputError
from p4p_sumo.scenario import (
    MPH_TO_MPS,
    STATE_DIM,
    STEP_S,
    BoundarySegment,
    Lane,
    LaneNeighbor,
    LaneType,
    ObjectType,
    PolygonFeature,
    Provenance,
    RoadEdge,
    RoadEdgeType,
    RoadLine,
    RoadLineType,
    RoadMap,
    Scenario,
    SignalState,
    StateColumn,
    StopSign,
    Tracks,
    TrafficSignals,
    normalize_angle,
)

SUMMARY_FILE = "dataset_summary.pkl"
MAPPING_FILE = "dataset_mapping.pkl"
KMH_TO_MPS = 1.0 / 3.6

# ---------------------------------------------------------------------------------------------
# The restricted unpickler

_BUILTIN_TYPES = frozenset({"int", "float", "complex", "bool", "str", "bytes", "bytearray", "list", "tuple",
                            "dict", "set", "frozenset", "slice", "range"})
_NUMPY_GLOBALS = frozenset({
    ("numpy", "ndarray"), ("numpy", "dtype"),
    ("numpy.core.multiarray", "_reconstruct"), ("numpy._core.multiarray", "_reconstruct"),
    ("numpy.core.multiarray", "scalar"), ("numpy._core.multiarray", "scalar"),
    ("numpy.core.numeric", "_frombuffer"), ("numpy._core.numeric", "_frombuffer"),
})
_ALLOWED = "builtins data types, numpy arrays/dtypes/scalars and collections.defaultdict"


class ScenarioNetError(InputError):
    """A ScenarioNet file that cannot (or may not) be read: one line naming the file."""


class RestrictedUnpickler(pickle.Unpickler):
    """An unpickler that constructs only plain data (see the module docstring)."""

    def __init__(self, file, path: str | os.PathLike):
        super().__init__(file)
        self.path = os.fspath(path)

    def find_class(self, module: str, name: str):
        if module == "builtins" and name in _BUILTIN_TYPES:
            return super().find_class(module, name)
        if (module, name) in _NUMPY_GLOBALS or (module == "collections" and name == "defaultdict"):
            return super().find_class(module, name)
        if module == "numpy.dtypes" and name.endswith("DType"):
            return super().find_class(module, name)  # dtype classes (numpy 2, e.g. Float32DType)
        raise ScenarioNetError(f"{self.path}: refused to unpickle global {module}.{name} "
                               f"(only {_ALLOWED} are allowed)")


def load_pickle(path: str | os.PathLike):
    """Unpickle ``path`` through ``RestrictedUnpickler``; ScenarioNetError on anything else."""
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise ScenarioNetError(f"{path}: cannot read ({exc.strerror})") from None
    try:
        return RestrictedUnpickler(io.BytesIO(data), path).load()
    except ScenarioNetError:
        raise
    except Exception as exc:  # a truncated or foreign file: pickle raises many kinds
        raise ScenarioNetError(f"{path}: not a readable pickle ({type(exc).__name__}: {exc})") from None


def is_pickle(head: bytes) -> bool:
    """True when the bytes start like a pickle of protocol 2 or later (what ScenarioNet writes)."""
    return len(head) >= 2 and head[0] == 0x80 and 2 <= head[1] <= 5


# ---------------------------------------------------------------------------------------------
# Names used by ScenarioNet / MetaDrive

OBJECT_TYPES = {"VEHICLE": ObjectType.VEHICLE, "PEDESTRIAN": ObjectType.PEDESTRIAN, "CYCLIST": ObjectType.CYCLIST,
                "OTHER": ObjectType.OTHER, "UNSET": ObjectType.UNSET}
LANE_TYPES = {"LANE_FREEWAY": LaneType.FREEWAY, "LANE_SURFACE_STREET": LaneType.SURFACE_STREET,
              "LANE_BIKE_LANE": LaneType.BIKE_LANE, "LANE_UNKNOWN": LaneType.UNDEFINED,
              "LANE_UNDEFINED": LaneType.UNDEFINED}
ROAD_LINE_TYPES = {f"ROAD_LINE_{t.name}": t for t in RoadLineType if t != RoadLineType.UNKNOWN}
ROAD_LINE_TYPES.update({"UNKNOWN_LINE": RoadLineType.UNKNOWN, "ROAD_LINE_UNKNOWN": RoadLineType.UNKNOWN})
ROAD_EDGE_TYPES = {"ROAD_EDGE_BOUNDARY": RoadEdgeType.BOUNDARY, "ROAD_EDGE_MEDIAN": RoadEdgeType.MEDIAN,
                   "ROAD_EDGE_UNKNOWN": RoadEdgeType.UNKNOWN, "UNKNOWN_BOUNDARY": RoadEdgeType.UNKNOWN}
POLYGON_TYPES = {"CROSSWALK": "crosswalks", "SPEED_BUMP": "speed_bumps", "DRIVEWAY": "driveways"}
SIGNAL_STATES = {f"LANE_STATE_{s.name}": s for s in SignalState}


class _Ids:
    """String ids -> int64: integer strings keep their value, others are numbered in order seen
    (after the largest integer id, so the two never collide)."""

    def __init__(self, keys):
        keys = [str(k) for k in keys]
        numeric = {k: int(k) for k in keys if _is_int(k)}
        start = max(numeric.values(), default=-1) + 1
        self.map = dict(numeric)
        for k in keys:
            if k not in self.map:
                self.map[k] = start
                start += 1
        self.renumbered = len(keys) - len(numeric)

    def __call__(self, key) -> int | None:
        key = str(key)
        if key in self.map:
            return self.map[key]
        return int(key) if _is_int(key) else None


def _is_int(text: str) -> bool:
    try:
        int(text)
        return True
    except ValueError:
        return False


# ---------------------------------------------------------------------------------------------
# Description -> Scenario


def _array(value, shape_tail: tuple[int, ...], n: int, what: str, path) -> np.ndarray:
    """``value`` as float64 of shape ``(n, *shape_tail)`` (per-step scalars may come as (n, 1))."""
    arr = np.asarray(value, dtype=np.float64)
    if shape_tail == () and arr.ndim == 2 and arr.shape[1] == 1:
        arr = arr[:, 0]
    if shape_tail == (3,) and arr.ndim == 2 and arr.shape[1] == 2:  # 2-D positions: z = 0
        arr = np.column_stack([arr, np.zeros(len(arr))])
    if arr.shape != (n, *shape_tail):
        raise ScenarioNetError(f"{path}: {what} has shape {arr.shape}, expected {(n, *shape_tail)}")
    return arr


def _tracks(sd: dict, num_steps: int, track_ids: _Ids, path) -> tuple[Tracks, list[str]]:
    keys = list(sd["tracks"])
    raw = np.full((len(keys), num_steps, STATE_DIM), np.nan)
    valid = np.zeros((len(keys), num_steps), dtype=bool)
    types = np.zeros(len(keys), dtype=np.int8)
    for a, key in enumerate(keys):
        track = sd["tracks"][key]
        state = track["state"]
        what = f"tracks[{key}].state"
        raw[a, :, StateColumn.X : StateColumn.Z + 1] = _array(state["position"], (3,), num_steps,
                                                              f"{what}.position", path)
        for name, column in (("length", StateColumn.LENGTH), ("width", StateColumn.WIDTH),
                             ("height", StateColumn.HEIGHT), ("heading", StateColumn.HEADING)):
            raw[a, :, column] = _array(state[name], (), num_steps, f"{what}.{name}", path)
        raw[a, :, StateColumn.VX : StateColumn.VY + 1] = _array(state["velocity"], (2,), num_steps,
                                                                f"{what}.velocity", path)
        valid[a] = _array(state["valid"], (), num_steps, f"{what}.valid", path) > 0
        types[a] = OBJECT_TYPES.get(str(track.get("type", "OTHER")), ObjectType.OTHER)
    raw[..., StateColumn.HEADING] = normalize_angle(raw[..., StateColumn.HEADING])
    raw[..., StateColumn.HEADING][raw[..., StateColumn.HEADING] >= np.pi] = -np.pi
    valid &= np.isfinite(raw).all(axis=-1)
    raw[~valid] = np.nan
    ids = np.array([track_ids(k) for k in keys], dtype=np.int64)
    return Tracks(ids=ids, object_types=types, states=raw, valid=valid), keys


def _boundaries(items, feature_ids: _Ids) -> list[BoundarySegment]:
    out = []
    for b in items or []:
        fid = feature_ids(b.get("boundary_feature_id", b.get("id")))
        if fid is None:
            continue
        kind = str(b.get("boundary_type", ""))
        btype = ROAD_LINE_TYPES.get(kind, RoadLineType(int(kind)) if _is_int(kind) and 0 <= int(kind) <= 8
                                    else RoadLineType.UNKNOWN)
        out.append(BoundarySegment(int(b["lane_start_index"]), int(b["lane_end_index"]), fid, int(btype)))
    return out


def _neighbors(items, feature_ids: _Ids) -> list[LaneNeighbor]:
    out = []
    for n in items or []:
        if not isinstance(n, dict):  # a bare id
            fid = feature_ids(n)
            if fid is not None:
                out.append(LaneNeighbor(fid, 0, 0, 0, 0))
            continue
        fid = feature_ids(n.get("feature_id", n.get("id")))
        if fid is None:
            continue
        out.append(LaneNeighbor(fid, int(n.get("self_start_index", 0)), int(n.get("self_end_index", 0)),
                                int(n.get("neighbor_start_index", 0)), int(n.get("neighbor_end_index", 0)),
                                _boundaries(n.get("boundaries"), feature_ids)))
    return out


def _speed_limit_mps(feature: dict) -> float:
    mph = feature.get("speed_limit_mph")
    if mph is not None and np.isfinite(float(mph)):
        return float(mph) * MPH_TO_MPS
    kmh = feature.get("speed_limit_kmh")
    if kmh is not None and np.isfinite(float(kmh)):
        return float(kmh) * KMH_TO_MPS
    return 0.0


def _points(value) -> np.ndarray:
    """A point, polyline or polygon as ``(N, 3)`` float64 (z = 0 where only x, y are given)."""
    arr = np.asarray(value, dtype=np.float64)
    arr = arr[None, :] if arr.ndim == 1 else arr.reshape(-1, arr.shape[-1])
    if arr.shape[1] == 2:
        arr = np.column_stack([arr, np.zeros(len(arr))])
    return arr[:, :3]


def _road_map(sd: dict, feature_ids: _Ids) -> tuple[RoadMap, list[str]]:
    road_map = RoadMap()
    skipped: dict[str, int] = {}
    for key, feature in sd.get("map_features", {}).items():
        fid = feature_ids(key)
        kind = str(feature.get("type", ""))
        if kind in LANE_TYPES:
            road_map.lanes[fid] = Lane(
                id=fid, polyline=_points(feature["polyline"]), type=int(LANE_TYPES[kind]),
                speed_limit_mps=_speed_limit_mps(feature), interpolating=bool(feature.get("interpolating", False)),
                entry_lanes=[i for i in map(feature_ids, feature.get("entry_lanes", [])) if i is not None],
                exit_lanes=[i for i in map(feature_ids, feature.get("exit_lanes", [])) if i is not None],
                left_neighbors=_neighbors(feature.get("left_neighbor"), feature_ids),
                right_neighbors=_neighbors(feature.get("right_neighbor"), feature_ids),
                left_boundaries=_boundaries(feature.get("left_boundaries"), feature_ids),
                right_boundaries=_boundaries(feature.get("right_boundaries"), feature_ids),
            )
        elif kind in ROAD_LINE_TYPES:
            road_map.road_lines[fid] = RoadLine(fid, int(ROAD_LINE_TYPES[kind]), _points(feature["polyline"]))
        elif kind in ROAD_EDGE_TYPES:
            road_map.road_edges[fid] = RoadEdge(fid, int(ROAD_EDGE_TYPES[kind]), _points(feature["polyline"]))
        elif kind == "STOP_SIGN":
            lanes = feature.get("lane", [])
            lanes = [lanes] if isinstance(lanes, (str, int, np.integer)) else lanes
            road_map.stop_signs[fid] = StopSign(fid, [i for i in map(feature_ids, lanes) if i is not None],
                                                _points(feature["position"])[0])
        elif kind in POLYGON_TYPES:
            getattr(road_map, POLYGON_TYPES[kind])[fid] = PolygonFeature(fid, _points(feature["polygon"]))
        else:
            skipped[kind] = skipped.get(kind, 0) + 1
    return road_map, [f"{v} map feature(s) of type {k!r} skipped" for k, v in sorted(skipped.items())]


def _signals(sd: dict, num_steps: int, feature_ids: _Ids) -> TrafficSignals:
    entries = []
    for key, dms in sd.get("dynamic_map_states", {}).items():
        lane = feature_ids(dms.get("lane", key))
        if lane is None:
            continue
        states = list(dms.get("state", {}).get("object_state", []))[:num_steps]
        coded = np.array([SIGNAL_STATES.get(str(s), SignalState.UNKNOWN) for s in states], dtype=np.int8)
        stop = dms.get("stop_point")
        stop = _points(stop)[0] if stop is not None and np.size(stop) >= 2 else np.full(3, np.nan)
        entries.append((lane, np.pad(coded, (0, num_steps - coded.size)), stop))
    entries.sort(key=lambda e: e[0])
    if not entries:
        return TrafficSignals(np.zeros(0, np.int64), np.zeros((num_steps, 0), np.int8), np.zeros((0, 3)))
    return TrafficSignals(lane_ids=np.array([e[0] for e in entries], dtype=np.int64),
                          states=np.stack([e[1] for e in entries], axis=1),
                          stop_points=np.array([e[2] for e in entries], dtype=np.float64))


def _timestep_s(sd: dict, num_steps: int) -> tuple[np.ndarray, float]:
    meta = sd.get("metadata", {})
    ts = meta.get("ts")
    if ts is not None and np.size(ts) == num_steps and num_steps >= 2:
        ts = np.asarray(ts, dtype=np.float64)
        return ts, float(np.median(np.diff(ts)))
    dt = float(meta.get("timestep", STEP_S))
    return np.arange(num_steps) * dt, dt


def _resample(scenario: Scenario, source_ts: np.ndarray) -> Scenario:
    """The scenario on a 10 Hz grid over the same span (see the module docstring)."""
    t0 = source_ts[0]
    grid = t0 + np.arange(int(np.floor((source_ts[-1] - t0) / STEP_S + 1e-6)) + 1) * STEP_S
    hi = np.clip(np.searchsorted(source_ts, grid, side="left"), 1, len(source_ts) - 1)
    lo = hi - 1
    w = np.clip((grid - source_ts[lo]) / (source_ts[hi] - source_ts[lo]), 0.0, 1.0)
    exact_lo = np.isclose(w, 0.0)
    exact_hi = np.isclose(w, 1.0)
    tr = scenario.tracks
    s_lo, s_hi = tr.states[:, lo], tr.states[:, hi]
    states = s_lo + (s_hi - s_lo) * w[None, :, None]
    dh = normalize_angle(s_hi[..., StateColumn.HEADING] - s_lo[..., StateColumn.HEADING])
    states[..., StateColumn.HEADING] = normalize_angle(s_lo[..., StateColumn.HEADING] + dh * w[None, :])
    valid = (tr.valid[:, lo] | exact_hi[None, :]) & (tr.valid[:, hi] | exact_lo[None, :])
    states[:, exact_lo] = s_lo[:, exact_lo]
    states[:, exact_hi] = s_hi[:, exact_hi]
    states[..., StateColumn.HEADING][states[..., StateColumn.HEADING] >= np.pi] = -np.pi
    valid &= np.isfinite(states).all(axis=-1)
    states[~valid] = np.nan
    last = np.clip(np.searchsorted(source_ts, grid + 1e-6, side="right") - 1, 0, len(source_ts) - 1)
    sig = scenario.signals
    current = int(np.argmin(np.abs(grid - source_ts[scenario.current_time_index])))
    return Scenario(
        scenario_id=scenario.scenario_id, timestamps_seconds=grid - t0, current_time_index=current,
        sdc_track_index=scenario.sdc_track_index,
        tracks=Tracks(ids=tr.ids, object_types=tr.object_types, states=states, valid=valid),
        objects_of_interest=scenario.objects_of_interest, tracks_to_predict=scenario.tracks_to_predict,
        road_map=scenario.road_map,
        signals=TrafficSignals(sig.lane_ids, sig.states[last], sig.stop_points),
    )


def scenario_from_description(sd: dict, path: str | os.PathLike = "<dict>") -> Scenario:
    """A ScenarioNet ``ScenarioDescription`` (dict) -> validated Scenario, 10 Hz."""
    try:
        tracks_in = sd["tracks"]
        meta = sd.get("metadata", {})
        scenario_id = str(meta.get("scenario_id", sd["id"]))
    except (KeyError, TypeError):
        raise ScenarioNetError(f"{path}: not a ScenarioNet scenario (no 'id' or 'tracks')") from None
    lengths = {np.asarray(t["state"]["valid"]).shape[0] for t in tracks_in.values()}
    num_steps = int(sd.get("length", max(lengths, default=0)))
    if not tracks_in or lengths != {num_steps}:
        raise ScenarioNetError(f"{path}: scenario {scenario_id}: tracks have {sorted(lengths)} steps, "
                               f"length says {num_steps}")
    track_ids = _Ids(tracks_in)
    feature_ids = _Ids(sd.get("map_features", {}))
    tracks, keys = _tracks(sd, num_steps, track_ids, path)
    sdc_key = str(meta.get("sdc_id", ""))
    if sdc_key not in keys:
        raise ScenarioNetError(f"{path}: scenario {scenario_id}: metadata.sdc_id {sdc_key!r} is not a track")
    to_predict = meta.get("tracks_to_predict") or {}
    to_predict = list(to_predict) if isinstance(to_predict, dict) else list(to_predict)
    road_map, notes = _road_map(sd, feature_ids)
    ts, dt = _timestep_s(sd, num_steps)
    scenario = Scenario(
        scenario_id=scenario_id,
        timestamps_seconds=ts - ts[0],
        current_time_index=int(meta.get("current_time_index", 0)),
        sdc_track_index=keys.index(sdc_key),
        tracks=tracks,
        objects_of_interest=[track_ids(k) for k in meta.get("objects_of_interest", []) if str(k) in keys],
        tracks_to_predict=[keys.index(str(k)) for k in to_predict if str(k) in keys],
        road_map=road_map,
        signals=_signals(sd, num_steps, feature_ids),
    )
    resampled = None
    if abs(dt - STEP_S) > 1e-3:
        scenario = _resample(scenario, ts)
        resampled = round(1.0 / dt, 3)
        notes.append(f"resampled from {resampled:g} Hz to 10 Hz")
    if track_ids.renumbered or feature_ids.renumbered:
        notes.append(f"{track_ids.renumbered} track and {feature_ids.renumbered} map feature id(s) were not "
                     "integers and were numbered in file order")
    try:
        scenario.validate()
    except ValueError as exc:
        raise ScenarioNetError(f"{path}: {exc}") from None
    scenario.provenance = Provenance(format="scenarionet", resampled_from_hz=resampled, notes=tuple(notes))
    return scenario


def read_scenarionet_file(path: str | os.PathLike) -> Scenario:
    """One ``sd_*.pkl`` file -> Scenario."""
    sd = load_pickle(path)
    if not isinstance(sd, dict):
        raise ScenarioNetError(f"{path}: not a ScenarioNet scenario (a pickled {type(sd).__name__})")
    try:
        return scenario_from_description(sd, path)
    except (KeyError, TypeError, ValueError, IndexError) as exc:
        if isinstance(exc, InputError):
            raise
        raise ScenarioNetError(f"{path}: malformed ScenarioNet scenario ({type(exc).__name__}: {exc})") from None


def database_files(directory: str | os.PathLike) -> list[Path]:
    """The scenario files of a database folder, in summary order (located through the mapping)."""
    directory = Path(directory)
    summary = load_pickle(directory / SUMMARY_FILE)
    mapping = load_pickle(directory / MAPPING_FILE) if (directory / MAPPING_FILE).is_file() else {}
    if not isinstance(summary, dict) or not isinstance(mapping, dict):
        raise ScenarioNetError(f"{directory}: {SUMMARY_FILE} / {MAPPING_FILE} must each hold a dict")
    files = []
    for name in summary:
        path = directory / str(mapping.get(name, "")) / str(name)
        if not path.is_file():
            raise ScenarioNetError(f"{directory}: {SUMMARY_FILE} lists {name}, not found at {path}")
        files.append(path)
    return files


def iter_scenarionet(path: str | os.PathLike) -> Iterator[Scenario]:
    """Every scenario of a database folder (or of its summary file), or the one of an ``sd_*.pkl``."""
    path = Path(path)
    if path.name == SUMMARY_FILE:
        path = path.parent
    if path.is_dir():
        for file in database_files(path):
            yield read_scenarionet_file(file)
    else:
        yield read_scenarionet_file(path)
