"""What every synthetic map kind is made of: arms, movements, crosswalk spans, the ``SynthMap``,
and the small drawing helpers the kinds share.

Why a module of its own: the one-intersection kinds (``maps.py``), the roundabout
(``roundabout.py``) and the junction chain (``chain.py``) all build these, and ``maps.generate_map``
dispatches to the other two, so the shared parts sit below all three (no import cycle).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from p4p_sumo.scenario import RoadMap
from p4p_sumo.synth.curves import left_normal, unit

# Arm control: how traffic entering from the arm is regulated.
SIGNAL, STOP, PRIORITY = "signal", "stop", "priority"


@dataclass(frozen=True)
class Arm:
    """One road leaving the intersection centre."""

    index: int
    angle_rad: float  # outward direction, CCW from +x
    axis: str  # "A" or "B": arms of one road share an axis (signal phases go by axis)
    lanes_in: int
    lanes_out: int
    dedicated_left: bool  # innermost incoming lane turns left only (arterial)
    lane_width_m: float
    speed_limit_mph: float
    control: str  # SIGNAL, STOP or PRIORITY
    length_m: float  # stop line to the map border
    crosswalk: bool
    #: The outermost lane on each side is a ramp's own: the incoming one only turns right (an
    #: exit lane, one lane width outside the through lanes where the ramp leaves them), the
    #: outgoing one is only entered by the ramp from the arm before (an acceleration lane), so
    #: ramp and through traffic never share a lane where they part or join (``overpass``).
    dedicated_right: bool = False
    #: Width of a median between the two directions' lanes (``median_uturn``); 0: the centre
    #: line divides them.
    median_m: float = 0.0

    @property
    def direction(self) -> np.ndarray:
        return unit(self.angle_rad)

    @property
    def normal(self) -> np.ndarray:
        return left_normal(self.direction)

    @property
    def half_width_in_m(self) -> float:
        """Centre line to the outer edge on the incoming side (+normal)."""
        return self.median_m / 2 + self.lanes_in * self.lane_width_m

    @property
    def half_width_out_m(self) -> float:
        """Centre line to the outer edge on the outgoing side (-normal)."""
        return self.median_m / 2 + self.lanes_out * self.lane_width_m


@dataclass(frozen=True)
class Movement:
    """A turning movement: one intersection lane from an incoming to an outgoing lane."""

    lane_id: int  # the intersection lane
    from_lane_id: int
    to_lane_id: int
    from_arm: int
    to_arm: int
    turn: str  # "left", "straight" or "right"
    #: Every lane driven between ``from_lane_id`` and ``to_lane_id`` in order, starting with
    #: ``lane_id``, when the movement chains several (a roundabout's entry, ring pieces and
    #: exit); empty: ``lane_id`` alone.
    path_lane_ids: tuple[int, ...] = ()

    @property
    def path(self) -> tuple[int, ...]:
        """The lanes between the in-lane and the out-lane, in driving order."""
        return self.path_lane_ids or (self.lane_id,)


@dataclass(frozen=True)
class CrosswalkSpan:
    """A crosswalk and the two kerb points pedestrians walk between."""

    feature_id: int
    arm: int
    start_xy: np.ndarray  # kerb on the outgoing side (-normal)
    end_xy: np.ndarray  # kerb on the incoming side (+normal)


@dataclass(frozen=True)
class SignalTurn:
    """One signal-controlled intersection lane of a signalised junction and how it is phased."""

    lane_id: int
    axis: str  # the road it comes in on ("A" or "B"): phases go by axis
    turn: str  # "left", "straight" or "right"
    protected: bool  # a left-arrow phase of its own (arterial lefts)


@dataclass
class SynthMap:
    """A generated map: the WOMD road map plus what traffic generation needs to know of it."""

    kind: str
    road_map: RoadMap
    arms: list[Arm]
    movements: list[Movement]
    incoming: dict[int, list[int]]  # arm -> incoming lane ids, innermost first
    outgoing: dict[int, list[int]]  # arm -> outgoing lane ids, innermost first
    crosswalks: list[CrosswalkSpan]
    centre_xy: np.ndarray
    elevation_m: float  # ground level (the lower road of an overpass)
    stop_radius_m: dict[int, float] = field(default_factory=dict)  # arm -> stop line distance
    arm_elevation_m: dict[int, float] = field(default_factory=dict)  # arm -> height of its road
    #: Intersection paths drawn as chains of several lanes and not used by traffic (``uturn4``).
    lane_chains: list[tuple[int, ...]] = field(default_factory=list)
    #: Road lanes between two junctions of the map that movements drive through (a roundabout's
    #: circulating lanes), neither incoming nor outgoing lanes of an arm.
    link_road_lanes: list[int] = field(default_factory=list)
    #: arm -> centre of the junction it leaves, where that is not ``centre_xy`` (a junction
    #: chain's arms leave different junctions).
    arm_origin_xy: dict[int, np.ndarray] = field(default_factory=dict)
    #: Short road lanes from a road into a parking area (dead ends; ``junction_chain``).
    driveway_lanes: list[int] = field(default_factory=list)
    #: The signal-controlled lanes of each signalised junction, for maps whose signalised
    #: junction is not simply "every movement's first lane" (``junction_chain``: one of its
    #: junctions); empty: ``signals.py`` phases the movements of the signalised arms.
    signal_junctions: list[list[SignalTurn]] = field(default_factory=list)

    @property
    def signalised(self) -> bool:
        return bool(self.signal_junctions) or any(arm.control == SIGNAL for arm in self.arms)


def turn_class(from_arm: Arm, to_arm: Arm) -> str | None:
    """Left/straight/right for driving in along ``from_arm`` and out along ``to_arm``."""
    travel = from_arm.angle_rad + np.pi
    delta = float(np.mod(to_arm.angle_rad - travel + np.pi, 2 * np.pi) - np.pi)
    if abs(delta) < np.radians(45.0):
        return "straight"
    if abs(delta) > np.radians(160.0):
        return None  # a U-turn: not generated
    return "left" if delta > 0 else "right"


class FeatureIds:
    """Sequential WOMD feature ids (one id space for every feature kind, as in WOMD)."""

    def __init__(self, start: int):
        self.next = start

    def take(self) -> int:
        self.next += 1
        return self.next - 1


def points3(xy: np.ndarray, z_m) -> np.ndarray:
    """(N, 3) points: ``xy`` at height ``z_m`` (a number, or one height per point)."""
    return np.column_stack((xy, np.broadcast_to(np.asarray(z_m, dtype=np.float64), (len(xy),))))


def offset_line(xy: np.ndarray, lateral_m: float) -> np.ndarray:
    """A polyline offset sideways by ``lateral_m`` (positive: left of the driving direction)."""
    d = np.gradient(xy, axis=0)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return xy + lateral_m * np.column_stack((-d[:, 1], d[:, 0]))
