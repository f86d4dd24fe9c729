"""The SUMO side of the co-simulation: one libsumo simulation, agents placed from outside.

Why a wrapper: every remote-controlled agent needs the same careful sequence (``docs/planner.md``,
"SUMO conventions handled in p4p_sumo/sumo/world.py"): add with a route, speed mode 32 and no
lane changes, then each step ``moveToXY`` with ``keepRoute=3`` and a small ``matchThreshold`` at
the *front bumper* in SUMO's angle convention, then ``setSpeed``; fall back to free placement
when an agent leaves its route; remove agents that have no state. States are read back in one
subscription call and converted to the project's box-centre ``StateColumn`` layout, so nothing
outside this module sees SUMO's conventions.

libsumo runs SUMO inside this process: one simulation per process at a time.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import libsumo
import numpy as np
import sumolib
from lxml import etree

from p4p_sumo.errors import InputError
from p4p_sumo.scenario import STATE_DIM, STEP_S, ObjectType, StateColumn, normalize_angle

_SUB_VARS = (libsumo.constants.VAR_POSITION, libsumo.constants.VAR_ANGLE, libsumo.constants.VAR_SPEED)
MATCH_THRESHOLD_M = 5.0
#: ``StateColumn`` indices as plain ints, and libsumo's two per-placement calls bound once: a
#: busy scene places ~100 agents a step, and the enum and module look-ups were a good part of
#: ``place``'s own cost.
_X, _Y, _HEADING, _VX, _VY = (int(c) for c in (StateColumn.X, StateColumn.Y, StateColumn.HEADING,
                                                StateColumn.VX, StateColumn.VY))
_move_to_xy = libsumo.vehicle.moveToXY
_set_speed = libsumo.vehicle.setSpeed
FCD_ATTRIBUTES = "x,y,angle,speed,lane,pos,acceleration"

#: SUMO vehicle class per WOMD object type. Pedestrians are vehicles of class "ignoring"
#: (SUMO's ``person.moveToXY`` has open issues, so no persons are remote-controlled); cyclists
#: ride as bicycles.
VCLASS = {
    ObjectType.VEHICLE: "passenger",
    ObjectType.PEDESTRIAN: "ignoring",
    ObjectType.CYCLIST: "bicycle",
    ObjectType.OTHER: "ignoring",
    ObjectType.UNSET: "ignoring",
}


class SumoStartError(InputError):
    """SUMO refused the network (a broken or missing net file)."""


def check_net_file(path: Path) -> None:
    """Refuse a missing or malformed net file before libsumo sees it: libsumo 1.28 crashes the
    whole process (segmentation fault) on malformed XML instead of raising."""
    if not path.is_file():
        raise SumoStartError(f"{path}: no such network file")
    try:
        root = etree.parse(str(path)).getroot()
    except etree.XMLSyntaxError as exc:
        raise SumoStartError(f"{path}: SUMO cannot load this network (malformed XML: {exc})") from None
    if root.tag != "net":
        raise SumoStartError(f"{path}: SUMO cannot load this network (root element <{root.tag}>, not <net>)")


def sumo_angle_deg(heading_rad: np.ndarray | float) -> np.ndarray:
    """Project heading (CCW from +x, rad) -> SUMO angle (clockwise from north, degrees)."""
    return np.mod(90.0 - np.degrees(heading_rad), 360.0)


def heading_from_sumo_angle(angle_deg: np.ndarray | float) -> np.ndarray:
    return normalize_angle(np.radians(90.0 - np.asarray(angle_deg, dtype=np.float64)))


@dataclass(frozen=True)
class AgentSpec:
    """What SUMO needs to know of an agent once: its id, size, class and route."""

    sumo_id: str
    object_type: int
    length_m: float
    width_m: float
    route_edges: tuple[str, ...]


class SumoWorld:
    """One running libsumo simulation with remote-controlled agents."""

    def __init__(self, net_file: str | Path, seed: int = 0, fcd_file: str | Path | None = None,
                 extra_args: list[str] | None = None):
        self.net_file = Path(net_file)
        self.fcd_file = Path(fcd_file) if fcd_file else None
        args = [
            sumolib.checkBinary("sumo"), "-n", str(self.net_file),
            "--step-length", f"{STEP_S}", "--begin", "0",
            "--seed", str(int(seed)),
            "--no-step-log", "true", "--no-warnings", "true",
            "--collision.action", "warn", "--collision.check-junctions", "true",
            "--collision.mingap-factor", "0",
            "--time-to-teleport", "-1",
        ]
        if self.fcd_file:
            self.fcd_file.parent.mkdir(parents=True, exist_ok=True)
            args += ["--fcd-output", str(self.fcd_file), "--fcd-output.attributes", FCD_ATTRIBUTES]
        args += extra_args or []
        check_net_file(self.net_file)
        try:
            libsumo.start(args)
        except libsumo.TraCIException as exc:
            raise SumoStartError(f"{self.net_file}: SUMO cannot load this network ({exc})") from None
        except Exception as exc:  # libsumo raises plain errors for unreadable files
            raise SumoStartError(f"{self.net_file}: SUMO cannot load this network ({exc})") from None
        self.specs: dict[str, AgentSpec] = {}
        self._half_lengths: dict[str, float] = {}
        self._sizes_key: tuple[str, ...] | None = None
        self._sizes = np.zeros((0, 2))
        self.present: set[str] = set()
        self.released: set[str] = set()  # driven by SUMO's own models
        self._route_count = 0
        self.fallback_placements = 0

    # -- agents ------------------------------------------------------------------------------
    def register(self, spec: AgentSpec) -> None:
        """Declare an agent (its vType and route); it enters SUMO at its first ``place``."""
        type_id = f"t_{spec.sumo_id}"
        libsumo.vehicletype.copy("DEFAULT_VEHTYPE", type_id)
        libsumo.vehicletype.setLength(type_id, max(spec.length_m, 0.1))
        libsumo.vehicletype.setWidth(type_id, max(spec.width_m, 0.1))
        libsumo.vehicletype.setMinGap(type_id, 0.0)
        libsumo.vehicletype.setVehicleClass(type_id, VCLASS.get(ObjectType(spec.object_type), "ignoring"))
        if spec.object_type == ObjectType.PEDESTRIAN:
            libsumo.vehicletype.setShapeClass(type_id, "pedestrian")
        elif spec.object_type == ObjectType.CYCLIST:
            libsumo.vehicletype.setShapeClass(type_id, "bicycle")
        self.specs[spec.sumo_id] = spec
        self._half_lengths[spec.sumo_id] = 0.5 * spec.length_m  # ``place``'s front bumper offset
        self._sizes_key = None  # ``_sizes_of`` reads the specs again

    def _add(self, spec: AgentSpec, edges: tuple[str, ...]) -> None:
        route_id = f"r_{spec.sumo_id}_{self._route_count}"
        self._route_count += 1
        libsumo.route.add(route_id, list(edges))
        libsumo.vehicle.add(spec.sumo_id, route_id, f"t_{spec.sumo_id}", depart="now",
                            departLane="best" if spec.object_type == ObjectType.VEHICLE else "first")
        # Insert it on a lane of its route first: a vehicle whose very first position is off
        # every lane (a parked car beside the road) has no lane at all, and SUMO 1.28's FCD
        # output then crashes the process. The moveToXY that follows still sets the exact pose.
        libsumo.vehicle.moveTo(spec.sumo_id, f"{edges[0]}_0", 0.0)
        libsumo.vehicle.setSpeedMode(spec.sumo_id, 32)
        libsumo.vehicle.setLaneChangeMode(spec.sumo_id, 0)
        libsumo.vehicle.subscribe(spec.sumo_id, _SUB_VARS)
        self.present.add(spec.sumo_id)

    def place(self, sumo_id: str, state: np.ndarray) -> None:
        """Put an agent at a box-centre state (``StateColumn`` layout) for the coming step."""
        if sumo_id not in self.present:
            spec = self.specs[sumo_id]
            self._add(spec, spec.route_edges)
        row = state.tolist()  # plain floats at once: numpy's scalar indexing is most of the cost here
        heading = row[_HEADING]
        half = self._half_lengths[sumo_id]
        x_front = row[_X] + half * math.cos(heading)
        y_front = row[_Y] + half * math.sin(heading)
        # ``sumo_angle_deg`` on one float, in plain Python: numpy's scalar overhead is most of a
        # placement's own cost (degrees and % round as np.degrees and np.mod do, bit for bit).
        angle = (90.0 - math.degrees(heading)) % 360.0
        try:
            _move_to_xy(sumo_id, "", -1, x_front, y_front, angle, 3, MATCH_THRESHOLD_M)  # keepRoute=3
        except libsumo.TraCIException:
            # Off its route (or off every lane): free placement keeps the exact position.
            self.fallback_placements += 1
            libsumo.vehicle.moveToXY(sumo_id, "", -1, x_front, y_front, angle, keepRoute=6,
                                     matchThreshold=100.0)
        # np.hypot, not math.hypot: they differ in the last bit now and then (libm's hypot and
        # CPython's own); the speed is >= 0 (hypot's sign), as SUMO needs it.
        _set_speed(sumo_id, float(np.hypot(row[_VX], row[_VY])))

    def release(self, sumo_id: str) -> None:
        """Hand a present agent to SUMO's car-following and junction models (from this step on
        it is driven by SUMO, along its route; idempotent)."""
        if sumo_id in self.released or sumo_id not in self.present:
            return
        libsumo.vehicle.setSpeed(sumo_id, -1.0)  # give speed control back
        libsumo.vehicle.setSpeedMode(sumo_id, 31)  # all safety checks on
        libsumo.vehicle.setMinGap(sumo_id, 2.5)
        self.released.add(sumo_id)

    def remove(self, sumo_id: str) -> None:
        """Take an agent out (no valid state at this step): it must not stand in the way."""
        if sumo_id in self.present:
            try:
                # Unsubscribe first: a removed vehicle that is still subscribed makes the next
                # simulationStep fail with "Vehicle ... is not known" (libsumo 1.28).
                libsumo.vehicle.unsubscribe(sumo_id)
                libsumo.vehicle.remove(sumo_id)
            except libsumo.TraCIException:
                pass
            self.present.discard(sumo_id)
            self.released.discard(sumo_id)

    # -- signals, stepping, read-back --------------------------------------------------------
    def set_signal_states(self, states: dict[str, str]) -> None:
        for tls_id, link_states in states.items():
            libsumo.trafficlight.setRedYellowGreenState(tls_id, link_states)

    def step(self) -> None:
        libsumo.simulationStep()
        # SUMO may drop a vehicle at the end of its route: keep `present` truthful.
        arrived = set(libsumo.simulation.getArrivedIDList())
        self.present -= arrived
        self.released -= arrived

    def read_states(self, sumo_ids: list[str]) -> tuple[np.ndarray, np.ndarray]:
        """``(N, STATE_DIM)`` box-centre states of the given agents and a ``(N,)`` presence mask.

        One pass over the subscription results gathers the agents present; the arithmetic is on
        arrays. ``math.cos``/``math.sin`` per agent, not ``np.cos`` on the array: numpy's SIMD
        kernels may round differently from libm, and the states feed every later step."""
        results = libsumo.vehicle.getAllSubscriptionResults()
        out = np.full((len(sumo_ids), STATE_DIM), np.nan)
        ok = np.zeros(len(sumo_ids), dtype=bool)
        found = [(i, r) for i, sid in enumerate(sumo_ids) if (r := results.get(sid)) and sid in self.present]
        if not found:
            return out, ok
        rows = np.array([i for i, _ in found], dtype=np.int64)
        position_var, angle_var, speed_var = _SUB_VARS
        # One pass over the results: x, y, angle, speed per agent found.
        read = np.array([(*r[position_var], r[angle_var], r[speed_var]) for _, r in found], dtype=np.float64)
        position, angle, speed = read[:, :2], read[:, 2], read[:, 3]
        sizes = self._sizes_of(sumo_ids)[rows]
        length, width = sizes[:, 0], sizes[:, 1]
        heading = heading_from_sumo_angle(angle)
        turn = np.array([(math.cos(h), math.sin(h)) for h in heading.tolist()]).reshape(-1, 2)
        cos, sin = turn[:, 0], turn[:, 1]
        half = 0.5 * length
        out[rows, StateColumn.X] = position[:, 0] - half * cos
        out[rows, StateColumn.Y] = position[:, 1] - half * sin
        out[rows, StateColumn.Z] = 0.0
        out[rows, StateColumn.LENGTH] = length
        out[rows, StateColumn.WIDTH] = width
        out[rows, StateColumn.HEIGHT] = 0.0
        out[rows, StateColumn.HEADING] = heading
        out[rows, StateColumn.VX] = speed * cos
        out[rows, StateColumn.VY] = speed * sin
        ok[rows] = True
        return out, ok

    def _sizes_of(self, sumo_ids: list[str]) -> np.ndarray:
        """``(N, 2)`` length and width of each of ``sumo_ids`` (declared once: kept between the
        read-backs of a run, which ask for the same ids every step)."""
        key = tuple(sumo_ids)
        if key != self._sizes_key:
            self._sizes = np.array([(self.specs[sid].length_m, self.specs[sid].width_m) for sid in sumo_ids],
                                   dtype=np.float64).reshape(-1, 2)
            self._sizes_key = key
        return self._sizes

    def close(self) -> None:
        libsumo.close()
        if self.fcd_file and self.fcd_file.exists():
            strip_generated_header(self.fcd_file)


_GENERATED = re.compile(rb"<!-- generated on .*?-->\s*", re.DOTALL)


def strip_generated_header(path: Path) -> None:
    """Drop the ``<!-- generated on <time> ... -->`` block SUMO writes first: it carries the wall
    clock and the output paths, so without this two identical runs differ in bytes."""
    raw = path.read_bytes()
    head, rest = raw[:65536], raw[65536:]
    path.write_bytes(_GENERATED.sub(b"", head, count=1) + rest)
