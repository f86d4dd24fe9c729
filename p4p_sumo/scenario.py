"""Typed in-memory WOMD scenario: tracks as arrays with an explicit state layout, plus the map.

Why a layout of its own: arrays from WOMD, from SUMO and from a predictor all look like
``(agents, steps, k)`` floats. Naming every column once here (``StateColumn``) means code says
``states[..., StateColumn.HEADING]`` and never a bare ``7``, so they cannot be mixed up silently.

Conventions (``docs/scenario.md``, "Conventions"): SI units (m, m/s, rad); ``x, y`` is the WOMD
box *centre* in the scenario's own frame (offsets of thousands of metres are kept); heading is
counter-clockwise from +x, normalised to [-pi, pi); 10 Hz steps, 91 of them, step 10 "now".
A record of another length or current step (WOMD's 20 s records, ScenarioNet exports) is kept
whole; a run sees the 91-step window ``Scenario.window(start_step)`` cuts from it
(``docs/scenario.md``, "Long records").

Invalid states never leak as positions: wherever ``valid`` is False every state column is NaN.
"""

from __future__ import annotations

import enum
import math
import re
import warnings
from dataclasses import dataclass, field

import numpy as np

from p4p_sumo.errors import InputError

#: Seconds per step: WOMD records at 10 Hz, and SUMO and the closed loop step at the same rate.
STEP_S = 0.1
#: Steps of a WOMD scenario (9.1 s): history steps 0..10, then 80 steps of future.
WOMD_NUM_STEPS = 91
#: Index of WOMD's "current" step, the last step of the 1.1 s history a predictor sees.
WOMD_CURRENT_TIME_INDEX = 10


#: What a scenario id may look like. The id names the scenario's files and folders
#: (``networks/<id>/<id>.net.xml``, the cache, batch lock and run files), so it must be a plain
#: file name that cannot climb out of its directory: ASCII letters, digits, ``_`` and ``-``, at most
#: 64 characters. Every WOMD id (16 hex digits) and every generated id matches; anything else
#: (``../x``, ``/abs``, spaces, unicode, an empty id) is refused naming the record, never mapped.
SCENARIO_ID_RE = re.compile(r"[A-Za-z0-9_-]{1,64}")


def scenario_id_problem(scenario_id: object) -> str | None:
    """Why ``scenario_id`` cannot be used as a file name, or None when it can."""
    if not isinstance(scenario_id, str) or not SCENARIO_ID_RE.fullmatch(scenario_id):
        return (f"scenario_id {scenario_id!r} is not a safe file name (allowed: ASCII letters, digits, "
                "'_' and '-', 1 to 64 characters; WOMD ids are 16 hex digits)")
    return None


class StateColumn(enum.IntEnum):
    """Column index of each quantity in ``Tracks.states[..., column]``."""

    X = 0  # box centre x, m
    Y = 1  # box centre y, m
    Z = 2  # box centre z, m
    LENGTH = 3  # box length along the heading, m
    WIDTH = 4  # box width, m
    HEIGHT = 5  # box height, m
    HEADING = 6  # yaw, rad, counter-clockwise from +x, in [-pi, pi)
    VX = 7  # velocity x, m/s
    VY = 8  # velocity y, m/s


STATE_DIM = len(StateColumn)


class ObjectType(enum.IntEnum):
    """WOMD ``Track.ObjectType``."""

    UNSET = 0
    VEHICLE = 1
    PEDESTRIAN = 2
    CYCLIST = 3
    OTHER = 4


class LaneType(enum.IntEnum):
    """WOMD ``LaneCenter.LaneType``."""

    UNDEFINED = 0
    FREEWAY = 1
    SURFACE_STREET = 2
    BIKE_LANE = 3


class RoadLineType(enum.IntEnum):
    """WOMD ``RoadLine.RoadLineType`` (also the type of a lane boundary segment)."""

    UNKNOWN = 0
    BROKEN_SINGLE_WHITE = 1
    SOLID_SINGLE_WHITE = 2
    SOLID_DOUBLE_WHITE = 3
    BROKEN_SINGLE_YELLOW = 4
    BROKEN_DOUBLE_YELLOW = 5
    SOLID_SINGLE_YELLOW = 6
    SOLID_DOUBLE_YELLOW = 7
    PASSING_DOUBLE_YELLOW = 8


class RoadEdgeType(enum.IntEnum):
    """WOMD ``RoadEdge.RoadEdgeType``."""

    UNKNOWN = 0
    BOUNDARY = 1
    MEDIAN = 2


class SignalState(enum.IntEnum):
    """WOMD ``TrafficSignalLaneState.State``."""

    UNKNOWN = 0
    ARROW_STOP = 1
    ARROW_CAUTION = 2
    ARROW_GO = 3
    STOP = 4
    CAUTION = 5
    GO = 6
    FLASHING_STOP = 7
    FLASHING_CAUTION = 8


#: Signal states that mean "stop here". A crossing where exactly one of the two agents' lanes shows
#: one of them is a trivial traffic-light conflict (``docs/compare.md``, "Conflict categories").
STOP_SIGNAL_STATES = frozenset(
    {SignalState.ARROW_STOP, SignalState.STOP, SignalState.FLASHING_STOP}
)

MPH_TO_MPS = 0.44704


def normalize_angle(angle_rad: np.ndarray | float) -> np.ndarray:
    """Wrap angles to [-pi, pi). Real WOMD headings range over about [-4.7, 10.2] rad."""
    return np.mod(np.asarray(angle_rad, dtype=np.float64) + np.pi, 2.0 * np.pi) - np.pi


def normalize_near_range_angles(angle_rad: np.ndarray | float) -> np.ndarray:
    """``normalize_angle`` bit for bit, for angles that are mostly in range already (``arctan2``
    outputs): ``mod(a + pi, 2 pi) - pi``, with the ``mod`` only where ``a + pi`` is outside
    ``[0, 2 pi)``, since there it returns its argument unchanged (``fmod`` of a smaller
    non-negative number keeps it and its sign; a zero comes out +0.0 after the ``- pi`` either
    way). ``np.mod`` costs about 17 ns an element, the comparisons 1-2: it was a third of
    ``samples_in_world`` and most of the physics generator's heading wrap. NaN and infinities
    take the ``mod``. An array always (of one angle too). ``tests/test_tnt.py`` and
    ``tests/test_physics_heading_wrap.py`` check edge values bit for bit."""
    shifted = np.asarray(np.asarray(angle_rad, dtype=np.float64) + np.pi)  # an array, also of one angle
    wrap = ~((shifted >= 0.0) & (shifted < 2.0 * np.pi))
    if wrap.any():
        with np.errstate(invalid="ignore"):  # NaN / inf give NaN, as normalize_angle's mod (which warns)
            shifted[wrap] = np.mod(shifted[wrap], 2.0 * np.pi)
    shifted -= np.pi
    return shifted


def wrap_angle(angle_rad: float) -> float:
    """``normalize_angle`` of one float, in Python arithmetic: the same IEEE sum, and Python's
    float ``%`` is numpy's ``mod`` (fmod, then the divisor's sign), so the same bits, without
    numpy's per-call cost (the lane match ranks every candidate lane of every agent each step,
    the physics generator every route)."""
    return (float(angle_rad) + math.pi) % (2.0 * math.pi) - math.pi


@dataclass
class Tracks:
    """All agents of a scenario over all steps.

    ``states`` is ``(num_tracks, num_steps, STATE_DIM)`` float64 in the ``StateColumn`` layout,
    NaN wherever ``valid`` (``(num_tracks, num_steps)`` bool) is False.
    """

    ids: np.ndarray  # (A,) int64, WOMD track ids
    object_types: np.ndarray  # (A,) int8, ObjectType values
    states: np.ndarray  # (A, T, STATE_DIM) float64
    valid: np.ndarray  # (A, T) bool

    @property
    def num_tracks(self) -> int:
        return int(self.ids.shape[0])

    @property
    def num_steps(self) -> int:
        return int(self.states.shape[1])

    def column(self, col: StateColumn) -> np.ndarray:
        """``(A, T)`` view of one state column."""
        return self.states[..., col]

    @property
    def xy(self) -> np.ndarray:
        """``(A, T, 2)`` box centres."""
        return self.states[..., StateColumn.X : StateColumn.Y + 1]

    @property
    def heading(self) -> np.ndarray:
        return self.states[..., StateColumn.HEADING]

    @property
    def speed_mps(self) -> np.ndarray:
        """``(A, T)`` speed from the logged velocity (NaN where invalid)."""
        return np.hypot(self.states[..., StateColumn.VX], self.states[..., StateColumn.VY])

    def index_of(self, track_id: int) -> int:
        """Index of the track with WOMD id ``track_id``; KeyError naming the id otherwise."""
        hits = np.flatnonzero(self.ids == track_id)
        if hits.size == 0:
            raise KeyError(f"no track with id {track_id}")
        return int(hits[0])

    def validate(self) -> None:
        """Raise ValueError when shapes or the NaN-where-invalid rule are broken."""
        a, t = self.valid.shape
        if self.ids.shape != (a,) or self.object_types.shape != (a,):
            raise ValueError("tracks: ids/object_types must have one entry per track")
        unique, counts = np.unique(self.ids, return_counts=True)
        if (counts > 1).any():  # SUMO names vehicles by track id: a repeat would be fatal there
            raise ValueError(f"tracks: track id {int(unique[counts > 1][0])} is used by {int(counts.max())} tracks")
        if self.states.shape != (a, t, STATE_DIM):
            raise ValueError(f"tracks: states shape {self.states.shape} != {(a, t, STATE_DIM)}")
        if self.states.dtype != np.float64 or self.valid.dtype != np.bool_:
            raise ValueError("tracks: states must be float64 and valid bool")
        if not np.all(np.isnan(self.states[~self.valid])):
            raise ValueError("tracks: invalid states must be NaN")
        if np.isnan(self.states[self.valid]).any():
            raise ValueError("tracks: valid states must be finite")
        h = self.heading[self.valid]
        if h.size and (h.min() < -np.pi or h.max() >= np.pi):
            raise ValueError("tracks: headings must lie in [-pi, pi)")


def agent_sizes(tracks: Tracks) -> tuple[np.ndarray, np.ndarray]:
    """Per-track box ``(length_m, width_m)``, each ``(A,)``: the median of its valid logged sizes
    (WOMD sizes jitter per step; SUMO knows one size per vehicle), 4.5 x 2.0 m where none is valid
    (a track of the record that the run's window does not show)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN rows: the defaults below
        length = np.nanmedian(np.where(tracks.valid, tracks.states[..., StateColumn.LENGTH], np.nan), axis=1)
        width = np.nanmedian(np.where(tracks.valid, tracks.states[..., StateColumn.WIDTH], np.nan), axis=1)
    return np.nan_to_num(length, nan=4.5), np.nan_to_num(width, nan=2.0)


@dataclass
class BoundarySegment:
    """Part of a lane (``lane_start_index..lane_end_index`` of its polyline) bounded by a line."""

    lane_start_index: int
    lane_end_index: int
    boundary_feature_id: int
    boundary_type: int  # RoadLineType


@dataclass
class LaneNeighbor:
    """A lane beside this one over an index range of both polylines."""

    feature_id: int
    self_start_index: int
    self_end_index: int
    neighbor_start_index: int
    neighbor_end_index: int
    boundaries: list[BoundarySegment] = field(default_factory=list)


@dataclass
class Lane:
    """A WOMD lane centre line. ``polyline`` is ``(N, 3)`` x, y, z in metres."""

    id: int
    polyline: np.ndarray
    type: int  # LaneType
    speed_limit_mps: float  # converted from WOMD mph; 0.0 where the record has none
    interpolating: bool
    entry_lanes: list[int] = field(default_factory=list)
    exit_lanes: list[int] = field(default_factory=list)
    left_neighbors: list[LaneNeighbor] = field(default_factory=list)
    right_neighbors: list[LaneNeighbor] = field(default_factory=list)
    left_boundaries: list[BoundarySegment] = field(default_factory=list)
    right_boundaries: list[BoundarySegment] = field(default_factory=list)


@dataclass
class RoadLine:
    id: int
    type: int  # RoadLineType
    polyline: np.ndarray  # (N, 3)


@dataclass
class RoadEdge:
    id: int
    type: int  # RoadEdgeType
    polyline: np.ndarray  # (N, 3)


@dataclass
class StopSign:
    id: int
    lanes: list[int]  # ids of the lanes it controls
    position: np.ndarray  # (3,)


@dataclass
class PolygonFeature:
    """Crosswalk, speed bump or driveway: a closed polygon ``(N, 3)``."""

    id: int
    polygon: np.ndarray


@dataclass
class RoadMap:
    """The static map, every feature keyed by its WOMD feature id."""

    lanes: dict[int, Lane] = field(default_factory=dict)
    road_lines: dict[int, RoadLine] = field(default_factory=dict)
    road_edges: dict[int, RoadEdge] = field(default_factory=dict)
    stop_signs: dict[int, StopSign] = field(default_factory=dict)
    crosswalks: dict[int, PolygonFeature] = field(default_factory=dict)
    speed_bumps: dict[int, PolygonFeature] = field(default_factory=dict)
    driveways: dict[int, PolygonFeature] = field(default_factory=dict)

    def validate(self) -> None:
        """Raise ValueError naming the first feature with a coordinate that is NaN or infinite.

        The record decoder calls it: a WOMD record never holds such a point, so one is a corrupt
        record, named as such. ``Scenario.validate`` does not: a map built in Python may still
        carry them to the lane graph, which drops such points and reports the repair."""
        groups = (("lane", self.lanes, "polyline"), ("road line", self.road_lines, "polyline"),
                  ("road edge", self.road_edges, "polyline"), ("stop sign", self.stop_signs, "position"),
                  ("crosswalk", self.crosswalks, "polygon"), ("speed bump", self.speed_bumps, "polygon"),
                  ("driveway", self.driveways, "polygon"))
        for kind, features, attr in groups:
            for fid, feature in features.items():
                points = np.asarray(getattr(feature, attr), dtype=np.float64)
                bad = np.flatnonzero(~np.isfinite(points.reshape(-1, points.shape[-1] if points.ndim else 1)).all(axis=1))
                if bad.size:
                    raise ValueError(f"map: {kind} {fid}: {attr} point {int(bad[0])} is not finite")


@dataclass
class TrafficSignals:
    """Per-step signal states of the signal-controlled lanes.

    ``states[t, j]`` is the ``SignalState`` of lane ``lane_ids[j]`` at step ``t``
    (``SignalState.UNKNOWN`` where the record says nothing of that lane at that step);
    ``stop_points[j]`` is the lane's stop point (x, y, z), NaN if never given.
    """

    lane_ids: np.ndarray  # (L,) int64
    states: np.ndarray  # (T, L) int8
    stop_points: np.ndarray  # (L, 3) float64

    @property
    def num_lanes(self) -> int:
        return int(self.lane_ids.shape[0])

    def state_of(self, lane_id: int, step: int) -> SignalState:
        hits = np.flatnonzero(self.lane_ids == lane_id)
        if hits.size == 0:
            return SignalState.UNKNOWN
        return SignalState(int(self.states[step, hits[0]]))

    def validate(self, num_steps: int) -> None:
        n = self.lane_ids.shape[0]
        if self.states.shape != (num_steps, n) or self.stop_points.shape != (n, 3):
            raise ValueError("signals: states must be (steps, lanes) and stop_points (lanes, 3)")


@dataclass(frozen=True)
class Provenance:
    """Which input format a scenario was read from and what its reader had to infer.

    A WOMD Scenario record carries everything; a tf.Example record has no lane links, neighbours,
    boundaries or speed limits, and a ScenarioNet pickle may run at another rate than 10 Hz. The
    fidelity report reads this to say which figures rest on inferred data.
    """

    format: str = "scenario"  # "scenario" | "tf_example" | "scenarionet"
    inferred: tuple[str, ...] = ()  # e.g. "lane_links", "lane_neighbors", "lane_boundaries", "speed_limits"
    map_cut_at_edge: bool = False  # the record's roadgraph filled every slot: the map ends abruptly
    resampled_from_hz: float | None = None  # the source rate when the tracks were resampled to 10 Hz
    notes: tuple[str, ...] = ()  # one line each, for the report


SCENARIO_PROVENANCE = Provenance()


@dataclass
class Scenario:
    """One WOMD scenario, decoded. ``tracks_to_predict`` are track *indices*,
    ``objects_of_interest`` track *ids* (as in WOMD).

    ``provenance`` (a ``Provenance``) is deliberately not a dataclass field: it describes the
    source, not the scenario, so field-wise hashing (``converters.convert.scenario_hash``) and
    comparison see the same scenario whichever format it came from.
    """

    scenario_id: str
    timestamps_seconds: np.ndarray  # (T,) float64
    current_time_index: int
    sdc_track_index: int
    tracks: Tracks
    objects_of_interest: list[int]
    tracks_to_predict: list[int]
    road_map: RoadMap
    signals: TrafficSignals

    @property
    def num_steps(self) -> int:
        return int(self.timestamps_seconds.shape[0])

    @property
    def provenance(self) -> Provenance:
        return self.__dict__.get("_provenance", SCENARIO_PROVENANCE)

    @provenance.setter
    def provenance(self, value: Provenance) -> None:
        self.__dict__["_provenance"] = value

    @property
    def record_window(self) -> "RecordWindow | None":
        """Which steps of its record this scenario shows (``window``), None for a record as read.
        Not a field, like ``provenance``: the network of a record does not depend on the window."""
        return self.__dict__.get("_record_window")

    def window(self, start_step: int | None = None) -> "Scenario":
        """The 91-step window on record step ``start_step`` (``window_scenario``)."""
        return window_scenario(self, start_step)

    def validate(self) -> None:
        """Raise ValueError naming the scenario and the broken field."""
        problem = scenario_id_problem(self.scenario_id)
        if problem:
            raise ValueError(problem)
        try:
            self.tracks.validate()
            if self.tracks.num_steps != self.num_steps:
                raise ValueError("tracks and timestamps_seconds disagree on the number of steps")
            self.signals.validate(self.num_steps)
            if not 0 <= self.current_time_index < self.num_steps:
                raise ValueError(f"current_time_index {self.current_time_index} out of range")
            if not 0 <= self.sdc_track_index < self.tracks.num_tracks:
                raise ValueError(f"sdc_track_index {self.sdc_track_index} out of range")
            bad = [i for i in self.tracks_to_predict if not 0 <= i < self.tracks.num_tracks]
            if bad:
                raise ValueError(f"tracks_to_predict indices out of range: {bad}")
        except ValueError as exc:
            raise ValueError(f"scenario {self.scenario_id}: {exc}") from None


# ---------------------------------------------------------------------------------------------
# Windows of long records
# ---------------------------------------------------------------------------------------------

#: Steps of history before the current step in a window (WOMD's layout: 10 past steps + current).
WINDOW_HISTORY_STEPS = WOMD_CURRENT_TIME_INDEX
#: Steps of future after the current step in a window (8 s).
WINDOW_FUTURE_STEPS = WOMD_NUM_STEPS - WOMD_CURRENT_TIME_INDEX - 1


class StartStepError(InputError):
    """A start step the record cannot serve: outside it, or leaving no history or no future."""


@dataclass(frozen=True)
class RecordWindow:
    """Which steps of a record a windowed (91-step) scenario shows.

    Step ``k`` of the window is step ``first_step + k`` of the record; the window's current step
    (``WOMD_CURRENT_TIME_INDEX``) is record step ``start_step``. Window steps outside the record
    (``first_step < 0`` or ``last_step >= record_steps``) hold invalid states, never invented ones.
    ``source`` says how the start step was chosen: ``--start-step``, ``current_time_index`` (the
    record's own current step) or ``first full history`` (a record whose own current step has
    under 10 steps of history, such as a ScenarioNet export with ``current_time_index`` 0).
    """

    start_step: int
    record_steps: int
    record_current_time_index: int
    source: str

    @property
    def first_step(self) -> int:
        return self.start_step - WINDOW_HISTORY_STEPS

    @property
    def last_step(self) -> int:
        return self.start_step + WINDOW_FUTURE_STEPS

    @property
    def last_logged_window_step(self) -> int:
        """The window step of the record's last step (the window's last step when it ends inside)."""
        return min(self.last_step, self.record_steps - 1) - self.first_step

    def to_json(self) -> dict:
        return {"first_step": self.first_step, "last_step": self.last_step, "record_steps": self.record_steps,
                "record_current_time_index": self.record_current_time_index, "start_step_source": self.source}


def default_start_step(num_steps: int, current_time_index: int) -> tuple[int, str]:
    """The start step of a record run without ``--start-step``, and why.

    The record's own current step when it has a full history (>= 10 steps) before it, so every
    91-step WOMD record and every 20 s WOMD record (current step 10) runs as recorded; otherwise
    the first step with a full history, step 10 (a ScenarioNet export whose current step is 0
    and whose whole record is "future")."""
    if current_time_index >= WINDOW_HISTORY_STEPS:
        return current_time_index, "current_time_index"
    return min(WINDOW_HISTORY_STEPS, max(num_steps - 2, 0)), "first full history"


def _window_indices(first_step: int, record_steps: int) -> tuple[np.ndarray, np.ndarray]:
    """Record index of every window step (clipped into the record) and whether it lies inside."""
    steps = first_step + np.arange(WOMD_NUM_STEPS)
    inside = (steps >= 0) & (steps < record_steps)
    return np.clip(steps, 0, max(record_steps - 1, 0)), inside


def window_scenario(scenario: Scenario, start_step: int | None = None) -> Scenario:
    """The 91-step scenario (WOMD's layout, current step 10) centred on record step ``start_step``
    (None: ``default_start_step``): 10 steps of history before it, 80 of future after it.

    A pure function: the tracks, timestamps and signals are sliced (copies), the map, the SDC, the
    tracks to predict and the objects of interest are kept. Window steps outside the record are
    invalid (NaN states, unknown signals); timestamps there continue at ``STEP_S``. The result
    carries its ``RecordWindow`` (``record_window``). Raises ``StartStepError`` (one line naming
    the option and the record's length) for a start step outside the record or leaving no
    history before it or no future after it.
    """
    num_steps = scenario.num_steps
    source = "--start-step"
    if start_step is None:
        start_step, source = default_start_step(num_steps, scenario.current_time_index)
    what = f"--start-step {start_step}" if source == "--start-step" else f"start step {start_step} (default: {source})"
    usable = f"use 1..{num_steps - 2}" if num_steps >= 3 else "the record is too short to run"
    record = f"scenario {scenario.scenario_id}'s record has {num_steps} steps (0..{num_steps - 1}); {usable}"
    if not 0 <= start_step < num_steps:
        raise StartStepError(f"{what}: out of range: {record}")
    if start_step == 0:
        raise StartStepError(f"{what}: leaves no history before the current step: {record}")
    if start_step == num_steps - 1:
        raise StartStepError(f"{what}: leaves no future after the current step: {record}")
    window = RecordWindow(int(start_step), num_steps, scenario.current_time_index, source)
    index, inside = _window_indices(window.first_step, num_steps)
    tracks = scenario.tracks
    valid = tracks.valid[:, index] & inside[None, :]
    states = np.where(valid[..., None], tracks.states[:, index], np.nan)
    ts = scenario.timestamps_seconds
    timestamps = np.where(inside, ts[index], 0.0)
    if not inside.all():  # continue the record's clock at STEP_S beyond either end
        steps = window.first_step + np.arange(WOMD_NUM_STEPS)
        before, after = steps < 0, steps >= num_steps
        timestamps[before] = ts[0] + steps[before] * STEP_S
        timestamps[after] = ts[-1] + (steps[after] - (num_steps - 1)) * STEP_S
    signals = scenario.signals
    windowed = Scenario(
        scenario_id=scenario.scenario_id,
        timestamps_seconds=timestamps,
        current_time_index=WOMD_CURRENT_TIME_INDEX,
        sdc_track_index=scenario.sdc_track_index,
        tracks=Tracks(ids=tracks.ids.copy(), object_types=tracks.object_types.copy(), states=states, valid=valid),
        objects_of_interest=list(scenario.objects_of_interest),
        tracks_to_predict=list(scenario.tracks_to_predict),
        road_map=scenario.road_map,
        signals=TrafficSignals(signals.lane_ids.copy(),
                               np.where(inside[:, None], signals.states[index], SignalState.UNKNOWN).astype(np.int8),
                               signals.stop_points.copy()),
    )
    windowed.provenance = scenario.provenance
    windowed.__dict__["_record_window"] = window
    windowed.validate()
    return windowed
