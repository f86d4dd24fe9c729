"""Procedural lane-level intersection maps, drawn the way WOMD draws them.

A map is one intersection of 3 or 4 *arms* (roads leaving the centre at some angle). Each arm
carries incoming lanes (towards the centre, ending at the stop line) and outgoing lanes (leaving
it). Inside the intersection every turning movement is its own lane (no boundaries, one entry
lane, one exit lane), as in WOMD. Lanes of one direction are left/right neighbours with the
dashed line between them as their boundary; the innermost lanes are bounded by the centre line,
the outermost by the road edge that runs around the corner to the next arm. Crosswalks lie
between the stop line and the intersection box; stop signs name the lanes they control.

Right-hand traffic. All angles are radians counter-clockwise from +x; all lengths metres. The
map sits at a large coordinate offset (thousands of metres), like real WOMD frames.

Kinds (``MAP_KINDS``):

- ``signal4``: signalised 4-way, 1-3 lanes per direction, arms within a few degrees of 90.
- ``stop4``: all-way-stop 4-way, 1-2 lanes per direction.
- ``priority3``: T-junction; the stem has a stop sign, the main road has the right of way.
- ``skew4``: 4-way whose roads cross at 55-75 degrees; two-way stop on the minor road.
- ``arterial``: multi-lane arterial (2-3 through lanes plus a dedicated left-turn lane) crossing
  a minor road; signalised with protected left-turn phases for the arterial.
- ``uturn4`` (not in ``DEFAULT_KINDS``): the all-way-stop 4-way of ``stop4`` where the
  innermost lane of every approach may also turn back (a U-turn into the innermost outgoing
  lane of its own arm), drawn as WOMD draws long junction paths: a chain of three intersection
  lanes (into the box, the half circle round the centre line, back out to the stop line), so
  every U-turn path chains three intersection lanes and merges with, or crosses, the other
  arms' movements.
- ``overpass`` (not in ``DEFAULT_KINDS``: the hard cases of real WOMD): a road on a bridge
  5-8 m above another road that it crosses, with a ramp in every quadrant (right turns that
  climb or descend; no left turns, which would cross the other level). The lanes under and over
  the bridge cross in plan only; every polyline carries its height. Through lanes and ramps are
  drawn as real road lanes (with boundary lines), so a ramp splits off before the bridge and
  merges after it, as on a freeway, and no junction joins the two levels. A ramp leaves from an
  exit lane of its own outside the through lanes and ends in an acceleration lane of its own
  (``Arm.dedicated_right``), so ramp and through traffic are a lane apart where they part and
  join (they overlapped in plan where a ramp left a shared lane).
- ``roundabout`` (not in ``DEFAULT_KINDS``; ``synth/roundabout.py``): a single-lane roundabout
  with 3 or 4 arms, one junction per arm joined by circulating road lanes; every movement
  chains an entry, ring pieces and an exit (``Movement.path_lane_ids``), entries have stop signs.
- ``junction_chain`` (not in ``DEFAULT_KINDS``; ``synth/chain.py``): 2-3 junctions 15-40 m apart
  along one main road (four-ways and Ts; signals at the four-ways, two-way stops at the rest);
  movements span every junction between their entry and exit.
- ``median_uturn`` (not in ``DEFAULT_KINDS``; ``synth/median_uturn.py``): a divided road (a median
  5-9 m wide) meeting a minor road at a T without lefts; left-turners go on to a U-turn crossover
  30-90 m downstream and come back (main road: then right into the minor road; minor road: right,
  then the U-turn).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from p4p_sumo.scenario import (
    MPH_TO_MPS,
    BoundarySegment,
    Lane,
    LaneNeighbor,
    LaneType,
    PolygonFeature,
    RoadEdge,
    RoadEdgeType,
    RoadLine,
    RoadLineType,
    RoadMap,
    StopSign,
)
from p4p_sumo.synth.chain import generate_junction_chain
from p4p_sumo.synth.curves import resample, segment, turn_curve
from p4p_sumo.synth.map_parts import (  # noqa: F401 (re-exported: the kinds' common types)
    PRIORITY,
    SIGNAL,
    STOP,
    Arm,
    CrosswalkSpan,
    Movement,
    SynthMap,
    FeatureIds,
    offset_line,
    points3,
    turn_class,
)
from p4p_sumo.synth.median_uturn import generate_median_uturn
from p4p_sumo.synth.roundabout import generate_roundabout

#: What ``synth`` makes by default (and what the bundled set holds).
DEFAULT_KINDS = ("signal4", "stop4", "priority3", "skew4", "arterial")
#: Kinds of real-WOMD hard cases, generated on request (``synth --kinds``).
HARD_KINDS = ("overpass", "uturn4", "roundabout", "junction_chain", "median_uturn")
MAP_KINDS = DEFAULT_KINDS + HARD_KINDS
#: Height of the bridge road over the road it crosses (real overpasses: 5-8 m deck to road).
OVERPASS_HEIGHT_M = (5.0, 8.0)
#: Stop line (here: the ramp split and merge points) distance from the centre on an overpass;
#: the ramps climb the bridge height along a quarter turn of this radius (grades of 8-15%).
OVERPASS_RAMP_RADIUS_M = (32.0, 42.0)

# ---------------------------------------------------------------------------------------------
# Layout of each kind: arm angles, lane counts, control.


def _angle_jitter(rng: np.random.Generator, max_deg: float) -> float:
    return float(np.radians(rng.uniform(-max_deg, max_deg)))


def _layout(kind: str, rng: np.random.Generator) -> list[dict]:
    """Arm parameters for one map of ``kind`` (angles relative to a random base)."""
    width = float(rng.uniform(3.3, 3.8))
    main_mph = float(rng.choice([25.0, 30.0, 35.0]))
    minor_mph = float(rng.choice([25.0, 30.0]))
    arms: list[dict] = []
    if kind == "signal4":
        lanes = {"A": int(rng.choice([1, 2, 2, 3])), "B": int(rng.choice([1, 2]))}
        for k in range(4):
            axis = "AB"[k % 2]
            arms.append(dict(angle=k * np.pi / 2 + _angle_jitter(rng, 6.0), axis=axis,
                             lanes_in=lanes[axis], lanes_out=lanes[axis], control=SIGNAL,
                             mph=main_mph if axis == "A" else minor_mph))
    elif kind in ("stop4", "uturn4"):
        lanes = {"A": int(rng.choice([1, 1, 2])), "B": 1}
        for k in range(4):
            axis = "AB"[k % 2]
            arms.append(dict(angle=k * np.pi / 2 + _angle_jitter(rng, 8.0), axis=axis,
                             lanes_in=lanes[axis], lanes_out=lanes[axis], control=STOP, mph=25.0))
    elif kind == "priority3":
        main = int(rng.choice([1, 2]))
        stem_angle = np.pi / 2 + _angle_jitter(rng, 20.0)
        arms.append(dict(angle=0.0, axis="A", lanes_in=main, lanes_out=main, control=PRIORITY, mph=main_mph))
        arms.append(dict(angle=stem_angle, axis="B", lanes_in=1, lanes_out=1, control=STOP, mph=minor_mph))
        arms.append(dict(angle=np.pi + _angle_jitter(rng, 5.0), axis="A", lanes_in=main, lanes_out=main,
                         control=PRIORITY, mph=main_mph))
    elif kind == "skew4":
        main = int(rng.choice([1, 2]))
        cross = float(np.radians(rng.uniform(55.0, 75.0)))
        angles = [0.0, cross, np.pi + _angle_jitter(rng, 4.0), np.pi + cross + _angle_jitter(rng, 4.0)]
        for k, angle in enumerate(angles):
            axis = "AB"[k % 2]
            arms.append(dict(angle=angle, axis=axis, lanes_in=main if axis == "A" else 1,
                             lanes_out=main if axis == "A" else 1,
                             control=PRIORITY if axis == "A" else STOP,
                             mph=main_mph if axis == "A" else minor_mph))
    elif kind == "arterial":
        through = int(rng.choice([2, 3]))
        minor = int(rng.choice([1, 2]))
        for k in range(4):
            axis = "AB"[k % 2]
            arms.append(dict(angle=k * np.pi / 2 + _angle_jitter(rng, 4.0), axis=axis,
                             lanes_in=through + 1 if axis == "A" else minor,
                             lanes_out=through if axis == "A" else minor,
                             dedicated_left=axis == "A", control=SIGNAL,
                             mph=float(rng.choice([35.0, 40.0, 45.0])) if axis == "A" else minor_mph))
    elif kind == "overpass":
        lanes = {"A": int(rng.choice([1, 2])), "B": int(rng.choice([1, 2]))}
        mph = {"A": float(rng.choice([40.0, 45.0, 50.0])), "B": main_mph}
        for k in range(4):
            axis = "AB"[k % 2]  # A: the road below, B: the bridge
            # Through lanes plus a ramp lane on each side (``Arm.dedicated_right``).
            arms.append(dict(angle=k * np.pi / 2 + _angle_jitter(rng, 5.0), axis=axis,
                             lanes_in=lanes[axis] + 1, lanes_out=lanes[axis] + 1, dedicated_right=True,
                             control=PRIORITY, mph=mph[axis]))
    else:
        raise ValueError(f"unknown map kind {kind!r}; known: {', '.join(MAP_KINDS)}")
    for spec in arms:
        spec["width"] = width
    return arms


# ---------------------------------------------------------------------------------------------
# Geometry.


def _corner_distance_m(a_m: float, b_m: float, gap_rad: float) -> float:
    """Distance from the centre, along the first arm, of the corner where its edge at lateral
    offset ``a_m`` meets the edge of the next arm (``gap_rad`` further CCW) at offset ``b_m``."""
    if gap_rad > np.radians(150.0):
        return 0.0  # nearly straight on: the roads continue into each other
    return (b_m + a_m * np.cos(gap_rad)) / np.sin(gap_rad)


def _box_radii_m(arms: list[Arm]) -> list[float]:
    """For each arm, the distance from the centre where its road meets the intersection box."""
    n = len(arms)
    radii = [0.0] * n
    for k in range(n):
        j = (k + 1) % n
        gap = float(np.mod(arms[j].angle_rad - arms[k].angle_rad, 2 * np.pi))
        a, b = arms[k].half_width_in_m, arms[j].half_width_out_m
        radii[k] = max(radii[k], _corner_distance_m(a, b, gap))
        radii[j] = max(radii[j], _corner_distance_m(b, a, gap))
    return radii


def _movement_plan(arm: Arm, arms: list[Arm], lefts: bool = True) -> list[tuple[int, int, int, str]]:
    """(incoming lane index, target arm, outgoing lane index, turn) for every movement of an arm.

    The innermost lane turns left (only left on an arterial with a dedicated lane), the
    outermost turns right, every lane of the through road goes straight to the lane of the
    same position (clipped to the outgoing lane count). With ``dedicated_right`` the outermost
    lane only turns right, into the target's outermost lane, which nothing else enters.
    """
    targets = {}
    for other in arms:
        if other.index != arm.index:
            turn = turn_class(arm, other)
            if turn is not None and turn not in targets and (lefts or turn != "left"):
                targets[turn] = other
    n = arm.lanes_in
    first_through = 1 if arm.dedicated_left else 0
    end_through = n - 1 if arm.dedicated_right else n
    plan = []
    for i in range(n):
        if "left" in targets and i == 0:
            plan.append((i, targets["left"].index, 0, "left"))
        if "straight" in targets and first_through <= i < end_through:
            out = targets["straight"]
            through_out = out.lanes_out - (1 if out.dedicated_right else 0)
            plan.append((i, out.index, min(i - first_through, through_out - 1), "straight"))
        if "right" in targets and i == n - 1:
            out = targets["right"]
            plan.append((i, out.index, out.lanes_out - 1, "right"))
    return plan


def _ramp_heights(xy: np.ndarray, z_start_m: float, z_end_m: float) -> np.ndarray:
    """Heights along a polyline going from ``z_start_m`` to ``z_end_m`` (smoothstep in arc
    length: level at both ends, steepest in the middle, as a ramp's vertical curve)."""
    arc = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))))
    u = arc / arc[-1] if arc[-1] > 0 else np.zeros_like(arc)
    return z_start_m + (z_end_m - z_start_m) * u * u * (3.0 - 2.0 * u)


#: Speed on a U-turn (WOMD maps carry the road's limit; drivers take it at walking pace).
UTURN_SPEED_MPS = 10.0 * MPH_TO_MPS


def _add_uturn_chain(road_map: RoadMap, ids: FeatureIds, arm: Arm, from_lane: int, to_lane: int,
                     turn_r: float, at, z_m: float) -> list[int]:
    """A U-turn from ``from_lane`` (incoming, innermost) back into ``to_lane`` (outgoing,
    innermost) of the same arm, as a chain of three linked intersection lanes: straight on
    from the stop line to ``turn_r`` from the centre, a half circle round the centre line,
    straight back out to the stop line. Not a traffic movement (``SynthMap.movements``): the
    map tests how the converter handles paths chaining several intersection lanes."""
    src, dst = road_map.lanes[from_lane], road_map.lanes[to_lane]
    w = arm.lane_width_m
    start, end = src.polyline[-1, :2], dst.polyline[0, :2]
    angles = np.linspace(0.0, np.pi, 181)
    half_circle = resample(np.array([at(arm, turn_r - w / 2 * np.sin(a), w / 2 * np.cos(a)) for a in angles]))
    pieces = [segment(start, half_circle[0]), half_circle, segment(half_circle[-1], end)]
    chain = [ids.take() for _ in pieces]
    for k, (lid, xy) in enumerate(zip(chain, pieces)):
        road_map.lanes[lid] = Lane(lid, points3(xy, z_m), LaneType.SURFACE_STREET, UTURN_SPEED_MPS, False,
                                   entry_lanes=[from_lane if k == 0 else chain[k - 1]],
                                   exit_lanes=[to_lane if k == 2 else chain[k + 1]])
    src.exit_lanes.append(chain[0])
    dst.entry_lanes.append(chain[-1])
    return chain


def generate_map(kind: str, rng: np.random.Generator) -> SynthMap:
    """One map of ``kind``; every random choice comes from ``rng`` (deterministic)."""
    if kind == "roundabout":  # a ring of junctions, not one intersection box: a module of its own
        return generate_roundabout(rng)
    if kind == "junction_chain":  # several junctions along one road: a module of its own
        return generate_junction_chain(rng)
    if kind == "median_uturn":  # a divided road with U-turn crossovers: a module of its own
        return generate_median_uturn(rng)
    specs = _layout(kind, rng)
    base = float(rng.uniform(-np.pi, np.pi))
    arms = [
        Arm(index=k, angle_rad=float(np.mod(base + s["angle"] + np.pi, 2 * np.pi) - np.pi), axis=s["axis"],
            lanes_in=s["lanes_in"], lanes_out=s["lanes_out"], dedicated_left=s.get("dedicated_left", False),
            lane_width_m=s["width"], speed_limit_mph=s["mph"], control=s["control"],
            length_m=float(rng.uniform(55.0, 80.0)),
            crosswalk=bool(rng.random() < (0.85 if s["control"] != PRIORITY else 0.4)) and kind != "overpass",
            dedicated_right=s.get("dedicated_right", False))
        for k, s in enumerate(specs)
    ]
    overpass = kind == "overpass"
    # Arms sorted CCW so that "next arm" means the neighbour around the corner.
    order = sorted(range(len(arms)), key=lambda k: arms[k].angle_rad)
    arms = [dataclasses.replace(arms[k], index=i) for i, k in enumerate(order)]

    sign = rng.choice([-1.0, 1.0], size=2)
    centre = sign * rng.uniform(1500.0, 9000.0, size=2)
    z_m = float(rng.uniform(-200.0, 200.0))
    bridge_m = float(rng.uniform(*OVERPASS_HEIGHT_M)) if overpass else 0.0
    level = {arm.index: z_m + (bridge_m if arm.axis == "B" else 0.0) for arm in arms}
    ids = FeatureIds(int(rng.integers(1, 300)))
    road_map = RoadMap()

    box = _box_radii_m(arms)
    corner_margin = [float(rng.uniform(3.0, 6.0)) for _ in arms]
    crosswalk_width = 4.0
    box_r = [box[k] + corner_margin[k] for k in range(len(arms))]
    stop_r = [box_r[k] + (crosswalk_width + 1.5 if arms[k].crosswalk else 1.0) for k in range(len(arms))]
    if overpass:
        ramp_r = float(rng.uniform(*OVERPASS_RAMP_RADIUS_M))
        stop_r = [ramp_r + box[k] for k in range(len(arms))]

    def at(arm: Arm, radial_m: float, lateral_m: float) -> np.ndarray:
        return centre + arm.direction * radial_m + arm.normal * lateral_m

    # Road lanes: incoming (towards the centre) and outgoing, innermost first.
    incoming: dict[int, list[int]] = {}
    outgoing: dict[int, list[int]] = {}
    for arm in arms:
        w, r0, r1 = arm.lane_width_m, stop_r[arm.index], stop_r[arm.index] + arm.length_m
        incoming[arm.index] = []
        for i in range(arm.lanes_in):
            lateral = (i + 0.5) * w
            lid = ids.take()
            incoming[arm.index].append(lid)
            road_map.lanes[lid] = Lane(lid, points3(segment(at(arm, r1, lateral), at(arm, r0, lateral)), level[arm.index]),
                                       LaneType.SURFACE_STREET, arm.speed_limit_mph * MPH_TO_MPS, False)
        outgoing[arm.index] = []
        for i in range(arm.lanes_out):
            lateral = -(i + 0.5) * w
            lid = ids.take()
            outgoing[arm.index].append(lid)
            road_map.lanes[lid] = Lane(lid, points3(segment(at(arm, r0, lateral), at(arm, r1, lateral)), level[arm.index]),
                                       LaneType.SURFACE_STREET, arm.speed_limit_mph * MPH_TO_MPS, False)

    # Intersection lanes, one per movement.
    movements: list[Movement] = []
    for arm in arms:
        for lane_index, to_index, out_index, turn in _movement_plan(arm, arms, lefts=not overpass):
            src = road_map.lanes[incoming[arm.index][lane_index]]
            dst = road_map.lanes[outgoing[to_index][out_index]]
            out_arm = arms[to_index]
            xy = turn_curve(src.polyline[-1, :2], -arm.direction, dst.polyline[0, :2], out_arm.direction)
            lid = ids.take()
            speed = min(src.speed_limit_mps, dst.speed_limit_mps) if turn == "straight" else 25.0 * MPH_TO_MPS
            if overpass and turn == "straight":
                speed = src.speed_limit_mps
            z = _ramp_heights(xy, level[arm.index], level[to_index])
            road_map.lanes[lid] = Lane(lid, points3(xy, z), LaneType.SURFACE_STREET, speed, False,
                                       entry_lanes=[src.id], exit_lanes=[dst.id])
            if overpass:  # a real road lane (through lane or ramp): lines on both sides
                last = len(xy) - 1
                for side, bounds in ((1.0, road_map.lanes[lid].left_boundaries),
                                     (-1.0, road_map.lanes[lid].right_boundaries)):
                    line_id = ids.take()
                    road_map.road_lines[line_id] = RoadLine(
                        line_id, RoadLineType.SOLID_SINGLE_WHITE,
                        points3(offset_line(xy, side * arm.lane_width_m / 2.0), z))
                    bounds.append(BoundarySegment(0, last, line_id, RoadLineType.SOLID_SINGLE_WHITE))
            src.exit_lanes.append(lid)
            dst.entry_lanes.append(lid)
            movements.append(Movement(lid, src.id, dst.id, arm.index, to_index, turn))

    lane_chains = []
    if kind == "uturn4":
        for arm in arms:
            lane_chains.append(_add_uturn_chain(road_map, ids, arm, incoming[arm.index][0], outgoing[arm.index][0],
                                                turn_r=box[arm.index], at=at, z_m=level[arm.index]))

    # Road lines: centre line and lane dividers of every arm; neighbours and boundaries.
    edge_of_side: dict[tuple[int, str], int] = {}
    for arm in arms:
        w, r0, r1 = arm.lane_width_m, stop_r[arm.index], stop_r[arm.index] + arm.length_m
        centre_id = ids.take()
        centre_type = RoadLineType.SOLID_DOUBLE_YELLOW
        road_map.road_lines[centre_id] = RoadLine(centre_id, centre_type,
                                                  points3(segment(at(arm, r0, 0.0), at(arm, r1, 0.0)),
                                                           level[arm.index]))
        for side, lane_ids in ((1.0, incoming[arm.index]), (-1.0, outgoing[arm.index])):
            dividers = []
            for i in range(len(lane_ids) - 1):
                lateral = side * (i + 1) * w
                did = ids.take()
                # solid beside a lane of its own: a dedicated left, a ramp's exit or entry lane
                solid = (arm.dedicated_left and side > 0 and i == 0) or \
                    (arm.dedicated_right and i == len(lane_ids) - 2)
                dtype = RoadLineType.SOLID_SINGLE_WHITE if solid else RoadLineType.BROKEN_SINGLE_WHITE
                xy = segment(at(arm, r1, lateral), at(arm, r0, lateral)) if side > 0 else \
                    segment(at(arm, r0, lateral), at(arm, r1, lateral))
                road_map.road_lines[did] = RoadLine(did, dtype, points3(xy, level[arm.index]))
                dividers.append((did, dtype))
            for i, lid in enumerate(lane_ids):
                lane = road_map.lanes[lid]
                last = len(lane.polyline) - 1
                if i == 0:
                    lane.left_boundaries.append(BoundarySegment(0, last, centre_id, centre_type))
                else:
                    did, dtype = dividers[i - 1]
                    lane.left_boundaries.append(BoundarySegment(0, last, did, dtype))
                    lane.left_neighbors.append(LaneNeighbor(lane_ids[i - 1], 0, last, 0, last,
                                                            [BoundarySegment(0, last, did, dtype)]))
                if i + 1 < len(lane_ids):
                    did, dtype = dividers[i]
                    lane.right_boundaries.append(BoundarySegment(0, last, did, dtype))
                    lane.right_neighbors.append(LaneNeighbor(lane_ids[i + 1], 0, last, 0, last,
                                                             [BoundarySegment(0, last, did, dtype)]))

    # Road edges: one per corner, from an arm's incoming side round to the next arm's outgoing side.
    for k, arm in enumerate(arms):
        nxt = arms[(k + 1) % len(arms)]
        a, b = arm.half_width_in_m, nxt.half_width_out_m
        # The kerb runs straight past the crosswalk and turns the corner from the stop line on,
        # like the right-turn lane it bounds.
        p_far, p_box = at(arm, stop_r[k] + arm.length_m, a), at(arm, stop_r[k], a)
        q_box, q_far = at(nxt, stop_r[nxt.index], -b), at(nxt, stop_r[nxt.index] + nxt.length_m, -b)
        approach, corner, leave = (segment(p_far, p_box)[:-1], turn_curve(p_box, -arm.direction, q_box, nxt.direction),
                                   segment(q_box, q_far))
        xy = np.vstack((approach, corner[:-1], leave))
        z = np.concatenate((np.full(len(approach), level[k]),
                            _ramp_heights(corner, level[k], level[nxt.index])[:-1],
                            np.full(len(leave), level[nxt.index])))
        eid = ids.take()
        road_map.road_edges[eid] = RoadEdge(eid, RoadEdgeType.BOUNDARY, points3(xy, z))
        edge_of_side[(k, "in")] = eid
        edge_of_side[(nxt.index, "out")] = eid
    for arm in arms:
        for side, lane_ids in (("in", incoming[arm.index]), ("out", outgoing[arm.index])):
            lane = road_map.lanes[lane_ids[-1]]
            lane.right_boundaries.append(BoundarySegment(0, len(lane.polyline) - 1, edge_of_side[(arm.index, side)],
                                                         RoadLineType.UNKNOWN))

    # Stop signs at the right kerb of every stop-controlled approach.
    for arm in arms:
        if arm.control == STOP:
            sid = ids.take()
            pos = at(arm, stop_r[arm.index], arm.half_width_in_m + 1.0)
            road_map.stop_signs[sid] = StopSign(sid, list(incoming[arm.index]), np.array([pos[0], pos[1], level[arm.index]]))

    # Crosswalks between the stop line and the box, kerb to kerb.
    spans: list[CrosswalkSpan] = []
    for arm in arms:
        if not arm.crosswalk:
            continue
        r_a, r_b = box_r[arm.index] + 0.5, box_r[arm.index] + 0.5 + crosswalk_width
        lo, hi = -arm.half_width_out_m, arm.half_width_in_m
        corners = np.array([at(arm, r_a, lo), at(arm, r_a, hi), at(arm, r_b, hi), at(arm, r_b, lo)])
        cid = ids.take()
        road_map.crosswalks[cid] = PolygonFeature(cid, points3(corners, level[arm.index]))
        mid = 0.5 * (r_a + r_b)
        spans.append(CrosswalkSpan(cid, arm.index, at(arm, mid, lo), at(arm, mid, hi)))

    return SynthMap(kind=kind, road_map=road_map, arms=arms, movements=movements, incoming=incoming,
                    outgoing=outgoing, crosswalks=spans, centre_xy=centre, elevation_m=z_m,
                    stop_radius_m={arm.index: stop_r[arm.index] for arm in arms}, arm_elevation_m=level,
                    lane_chains=lane_chains)
