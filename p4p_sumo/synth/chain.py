"""The ``junction_chain`` map kind: two or three closely spaced junctions along one road.

Why a module of its own: real WOMD maps often hold junctions 15-40 m apart (a side street just
past a crossing, a T beside a four-way), so junction paths and queues span junctions, and a car
that turns at one junction is already queueing at the next. ``maps.generate_map`` draws one
intersection; here a main road runs through 2-3 of them, joined by *link* road lanes (each the
outgoing lane of one junction and the incoming lane of the next), with a minor road crossing
(a four-way) or meeting it (a T) at each.

Drawn as ``maps.generate_map`` draws one intersection: one lane per direction, polylines at
0.5 m with z, boundaries (the double yellow centre line, the kerbs: one road edge per corner),
every turning movement its own intersection lane, crosswalks on some minor arms, and a two-way
stop: the minor road stops, the main road has the right of way; except at the chain's four-ways
(or its first junction where it has none), which are signalised (``SynthMap.signal_junctions``,
one list of turns per junction: the main road's turns on one phase, the minor road's on the
other, lefts permissive; ``signals.py`` plans each junction's phases, on a common cycle). A traffic movement drives from
a road entering the map to one leaving it, through every junction between
(``Movement.path_lane_ids``: turn, link lane, turn, ...).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from p4p_sumo.scenario import (
    MPH_TO_MPS,
    BoundarySegment,
    Lane,
    LaneType,
    PolygonFeature,
    RoadEdge,
    RoadEdgeType,
    RoadLine,
    RoadLineType,
    RoadMap,
    StopSign,
)
from p4p_sumo.synth.curves import resample, segment, turn_curve
from p4p_sumo.synth.map_parts import (
    PRIORITY,
    SIGNAL,
    STOP,
    Arm,
    CrosswalkSpan,
    Movement,
    SignalTurn,
    SynthMap,
    FeatureIds,
    offset_line,
    points3,
    turn_class,
)

#: Link road length between two junctions' stop lines (issue 16: 15-40 m apart).
LINK_LENGTH_M = (15.0, 40.0)
#: Stop line distance past the corners: room for a 4 m crosswalk (as ``maps.generate_map``).
CROSSWALK_SPACE_M = 5.5
#: Share of the main road's two ends (where it leaves the map) with a driveway into the
#: parking area beside them; its lane's width, speed, and how far past the kerb it ends (in the
#: parking rows of ``parked.py``, which begin 2.5 m past the kerb).
DRIVEWAY_SHARE = 0.7
DRIVEWAY_WIDTH_M = 3.0
DRIVEWAY_SPEED_MPS = 5.0 * MPH_TO_MPS
DRIVEWAY_DEPTH_M = 6.0


def generate_junction_chain(rng: np.random.Generator) -> SynthMap:
    """One chain of 2-3 junctions; every random choice comes from ``rng`` (deterministic)."""
    n_junctions = int(rng.choice([2, 3]))
    width = float(rng.uniform(3.3, 3.8))
    main_mph, minor_mph = float(rng.choice([25.0, 30.0, 35.0])), float(rng.choice([20.0, 25.0]))
    theta = float(rng.uniform(-np.pi, np.pi))  # the main road's direction, junction 0 -> last
    sign = rng.choice([-1.0, 1.0], size=2)
    origin = sign * rng.uniform(1500.0, 9000.0, size=2)
    z_m = float(rng.uniform(-200.0, 200.0))
    ids = FeatureIds(int(rng.integers(1, 300)))
    road_map = RoadMap()
    d_main = np.array([np.cos(theta), np.sin(theta)])

    # Junctions: centre, minor arms (+1 left of the main road, -1 right), stop radius.
    sides_choices = [(1, -1), (1,), (-1,)]
    junctions = []
    for j in range(n_junctions):
        sides = sides_choices[int(rng.choice([0, 0, 1, 2]))]
        minor = {s: theta + s * np.pi / 2 + np.radians(rng.uniform(-8.0, 8.0)) for s in sides}
        box_r = width + float(rng.uniform(3.0, 5.0))  # where the corners' kerbs leave the arms
        junctions.append(dict(centre=origin.copy(), minor=minor, box_r=box_r, stop_r=box_r + CROSSWALK_SPACE_M))
    # Signalised junctions: the four-ways (the busiest crossings), else the first junction.
    signalised = [j for j, junc in enumerate(junctions) if len(junc["minor"]) == 2] or [0]
    for j in range(1, n_junctions):  # stop line to stop line: the link's length
        gap = junctions[j - 1]["stop_r"] + junctions[j]["stop_r"] + float(rng.uniform(*LINK_LENGTH_M))
        junctions[j]["centre"] = junctions[j - 1]["centre"] + d_main * gap

    # Arms: the map's entries and exits (main road ends, minor roads) plus the links, each
    # as seen from the junction it leaves.
    arms: list[Arm] = []
    arm_junction: list[int] = []
    arm_centre: list[np.ndarray] = []

    def add_arm(j: int, angle: float, mph: float, control: str, length: float, crosswalk: bool) -> Arm:
        arm = Arm(index=len(arms), angle_rad=float(np.mod(angle + np.pi, 2 * np.pi) - np.pi), axis="A",
                  lanes_in=1, lanes_out=1, dedicated_left=False, lane_width_m=width, speed_limit_mph=mph,
                  control=control, length_m=length, crosswalk=crosswalk)
        arms.append(arm)
        arm_junction.append(j)
        arm_centre.append(junctions[j]["centre"])
        return arm

    junction_arms: list[list[Arm]] = [[] for _ in junctions]
    link_pairs = []  # (arm of junction j towards j+1, arm of junction j+1 towards j)
    for j, junc in enumerate(junctions):
        if j == 0:
            junction_arms[j].append(add_arm(j, theta + np.pi, main_mph, PRIORITY, float(rng.uniform(55.0, 80.0)), False))
        for angle in junc["minor"].values():
            junction_arms[j].append(add_arm(j, angle, minor_mph, SIGNAL if j in signalised else STOP,
                                            float(rng.uniform(40.0, 70.0)), bool(rng.random() < 0.6)))
        if j + 1 < n_junctions:
            link_length = float(np.hypot(*(junctions[j + 1]["centre"] - junc["centre"]))) - junc["stop_r"] \
                - junctions[j + 1]["stop_r"]
            a = add_arm(j, theta, main_mph, PRIORITY, link_length, False)
            junction_arms[j].append(a)
            link_pairs.append((a, j))
        else:
            junction_arms[j].append(add_arm(j, theta, main_mph, PRIORITY, float(rng.uniform(55.0, 80.0)), False))
        if j > 0:
            junction_arms[j].append(add_arm(j, theta + np.pi, main_mph, PRIORITY, 0.0, False))  # link, seen back

    def at(arm: Arm, radial_m: float, lateral_m: float) -> np.ndarray:
        return arm_centre[arm.index] + arm.direction * radial_m + arm.normal * lateral_m

    def add_lane(xy: np.ndarray, mph: float) -> int:
        lid = ids.take()
        road_map.lanes[lid] = Lane(lid, points3(xy, z_m), LaneType.SURFACE_STREET, mph * MPH_TO_MPS, False)
        return lid

    # Road lanes: an arm's incoming lane ends at its junction's stop line, its outgoing lane
    # starts there. A link's lanes are shared: the outgoing lane of junction j towards j+1 is
    # the incoming lane of j+1 from j (and the other way round).
    incoming_of: dict[int, int] = {}
    outgoing_of: dict[int, int] = {}
    back_arm = {}  # link arm of j -> the arm of j+1 pointing back along it
    for a, j in link_pairs:
        back_arm[a.index] = next(b for b in junction_arms[j + 1] if b.length_m == 0.0)
    for arm in arms:
        if arm.length_m == 0.0:
            continue  # a link seen from its far junction: its lanes are its twin's
        r0 = junctions[arm_junction[arm.index]]["stop_r"]
        r1 = r0 + arm.length_m
        incoming_of[arm.index] = add_lane(segment(at(arm, r1, width / 2), at(arm, r0, width / 2)), arm.speed_limit_mph)
        outgoing_of[arm.index] = add_lane(segment(at(arm, r0, -width / 2), at(arm, r1, -width / 2)), arm.speed_limit_mph)
        if arm.index in back_arm:
            back = back_arm[arm.index]
            incoming_of[back.index], outgoing_of[back.index] = outgoing_of[arm.index], incoming_of[arm.index]

    # Intersection lanes: every turn at every junction (no U-turns).
    turns: dict[int, list[tuple[int, int, str]]] = {}  # incoming lane -> (turn lane, out-lane, turn)
    signal_turns: dict[int, list[SignalTurn]] = {j: [] for j in signalised}  # junction -> its turns
    for j, junc_arms in enumerate(junction_arms):
        for arm in junc_arms:
            for out in junc_arms:
                turn = turn_class(arm, out) if out.index != arm.index else None
                if turn is None:
                    continue
                src, dst = road_map.lanes[incoming_of[arm.index]], road_map.lanes[outgoing_of[out.index]]
                xy = turn_curve(src.polyline[-1, :2], -arm.direction, dst.polyline[0, :2], out.direction)
                mph = min(arm.speed_limit_mph, out.speed_limit_mph) if turn == "straight" else 15.0
                lid = add_lane(xy, mph)
                road_map.lanes[lid].entry_lanes.append(src.id)
                road_map.lanes[lid].exit_lanes.append(dst.id)
                src.exit_lanes.append(lid)
                dst.entry_lanes.append(lid)
                turns.setdefault(src.id, []).append((lid, dst.id, turn))
                if j in signal_turns:
                    signal_turns[j].append(SignalTurn(lid, "A" if arm.control == PRIORITY else "B", turn, False))

    # Movements: from every lane entering the map to every lane leaving it, through the links.
    link_lanes = sorted({outgoing_of[a.index] for a, _ in link_pairs} | {incoming_of[a.index] for a, _ in link_pairs})
    entries = [a for a in arms if a.length_m > 0.0 and a.index not in back_arm]
    exit_arm_of = {outgoing_of[a.index]: a for a in entries}
    movements: list[Movement] = []
    for arm in entries:
        stack = [(incoming_of[arm.index], ())]
        while stack:
            lane, path = stack.pop()
            for turn_lane, out_lane, _ in sorted(turns.get(lane, [])):
                if out_lane in exit_arm_of:
                    to = exit_arm_of[out_lane]
                    turn = turn_class(arm, to) or "straight"
                    full = (*path, turn_lane)
                    movements.append(Movement(full[0], incoming_of[arm.index], out_lane, arm.index, to.index, turn,
                                              full if len(full) > 1 else ()))
                elif out_lane in link_lanes:
                    stack.append((out_lane, (*path, turn_lane, out_lane)))
    movements.sort(key=lambda m: (m.from_lane_id, m.to_lane_id, m.path))

    # Road lines: the centre line of every road lane pair; boundaries.
    def bound(lane_id: int, side: str, feature_id: int, kind: RoadLineType) -> None:
        lane = road_map.lanes[lane_id]
        (lane.left_boundaries if side == "left" else lane.right_boundaries).append(
            BoundarySegment(0, len(lane.polyline) - 1, feature_id, kind))

    for arm in arms:
        if arm.length_m == 0.0:
            continue
        r0 = junctions[arm_junction[arm.index]]["stop_r"]
        cid = ids.take()
        road_map.road_lines[cid] = RoadLine(cid, RoadLineType.SOLID_DOUBLE_YELLOW,
                                            points3(segment(at(arm, r0, 0.0), at(arm, r0 + arm.length_m, 0.0)), z_m))
        bound(incoming_of[arm.index], "left", cid, RoadLineType.SOLID_DOUBLE_YELLOW)
        bound(outgoing_of[arm.index], "left", cid, RoadLineType.SOLID_DOUBLE_YELLOW)

    # Road edges: at every junction one kerb per corner (an arm's incoming side round to the
    # next arm's outgoing side), or straight on along the main road where a T has no minor arm.
    kerb_of: dict[tuple[int, str], int] = {}
    link_length = {a.index: a.length_m for a, _ in link_pairs}
    link_length.update({back_arm[a.index].index: a.length_m for a, _ in link_pairs})

    def reach(arm: Arm) -> float:
        """How far out a corner's kerb runs along an arm: a link's half (the far junction's
        corner kerb takes the other half), a road leaving the map all of it."""
        return link_length[arm.index] / 2.0 if arm.index in link_length else arm.length_m

    for j, junc_arms in enumerate(junction_arms):
        r0 = junctions[j]["stop_r"]
        ordered = sorted(junc_arms, key=lambda a: np.mod(a.angle_rad - theta, 2 * np.pi))
        for k, arm in enumerate(ordered):
            nxt = ordered[(k + 1) % len(ordered)]
            far_a, far_b = reach(arm), reach(nxt)
            p_far, p_box = at(arm, r0 + far_a, width), at(arm, r0, width)
            q_box, q_far = at(nxt, r0, -width), at(nxt, r0 + far_b, -width)
            corner = turn_curve(p_box, -arm.direction, q_box, nxt.direction)
            xy = np.vstack((segment(p_far, p_box)[:-1], corner[:-1], segment(q_box, q_far)))
            eid = ids.take()
            road_map.road_edges[eid] = RoadEdge(eid, RoadEdgeType.BOUNDARY, points3(xy, z_m))
            kerb_of[(arm.index, "in")] = eid
            kerb_of[(nxt.index, "out")] = eid
    for arm in arms:
        if arm.length_m == 0.0:
            continue
        lane_in, lane_out = road_map.lanes[incoming_of[arm.index]], road_map.lanes[outgoing_of[arm.index]]
        if arm.index not in back_arm:
            bound(lane_in.id, "right", kerb_of[(arm.index, "in")], RoadLineType.UNKNOWN)
            bound(lane_out.id, "right", kerb_of[(arm.index, "out")], RoadLineType.UNKNOWN)
            continue
        # A link: each lane has the kerb of the junction it leaves over its first half and that
        # of the junction it reaches over the second.
        back = back_arm[arm.index]
        for lane, first, second in ((lane_out, kerb_of[(arm.index, "out")], kerb_of[(back.index, "in")]),
                                    (lane_in, kerb_of[(back.index, "out")], kerb_of[(arm.index, "in")])):
            last = len(lane.polyline) - 1
            lane.right_boundaries += [BoundarySegment(0, last // 2, first, RoadLineType.UNKNOWN),
                                      BoundarySegment(last // 2, last, second, RoadLineType.UNKNOWN)]

    # Stop signs on the minor roads (not at the signalised junction); crosswalks across some
    # minor roads, just behind the stop line.
    spans = []
    for arm in arms:
        if arm.control not in (STOP, SIGNAL):
            continue
        r0 = junctions[arm_junction[arm.index]]["stop_r"]
        if arm.control == STOP:
            sid = ids.take()
            pos = at(arm, r0, width + 1.0)
            road_map.stop_signs[sid] = StopSign(sid, [incoming_of[arm.index]], np.array([pos[0], pos[1], z_m]))
        if arm.crosswalk:
            r_a = junctions[arm_junction[arm.index]]["box_r"] + 0.5
            r_b = r_a + 4.0
            corners = np.array([at(arm, r_a, -width), at(arm, r_a, width), at(arm, r_b, width), at(arm, r_b, -width)])
            cid = ids.take()
            road_map.crosswalks[cid] = PolygonFeature(cid, points3(corners, z_m))
            mid = 0.5 * (r_a + r_b)
            spans.append(CrosswalkSpan(cid, arm.index, at(arm, mid, -width), at(arm, mid, width)))

    map_arms = [a for a in arms if a.length_m > 0.0 and a.index not in back_arm]
    # Driveways into the parking area beside the main road where it leaves the map.
    driveway_lanes = []
    for arm in [a for a in map_arms if a.control == PRIORITY]:  # the main road's two ends
        if rng.random() >= DRIVEWAY_SHARE:
            continue
        r0 = junctions[arm_junction[arm.index]]["stop_r"]
        first, _, drive = _add_driveway(road_map, ids, arm, at, outgoing_of[arm.index],
                                        kerb_of[(arm.index, "out")], r0 + float(rng.uniform(15.0, 25.0)), width, z_m)
        driveway_lanes.append(drive)
        movements = [_through(mv, first, road_map.lanes[first].exit_lanes[0]) if mv.to_lane_id == first else mv
                     for mv in movements]
    return SynthMap(kind="junction_chain", road_map=road_map, arms=map_arms, movements=movements,
                    incoming={a.index: [incoming_of[a.index]] for a in map_arms},
                    outgoing={a.index: [outgoing_of[a.index]] for a in map_arms},
                    crosswalks=spans, centre_xy=junctions[0]["centre"], elevation_m=z_m,
                    stop_radius_m={a.index: junctions[arm_junction[a.index]]["stop_r"] for a in map_arms},
                    arm_elevation_m={a.index: z_m for a in map_arms}, link_road_lanes=link_lanes,
                    arm_origin_xy={a.index: arm_centre[a.index] for a in map_arms}, driveway_lanes=driveway_lanes,
                    signal_junctions=[signal_turns[j] for j in signalised])


def _through(mv: Movement, first: int, rest: int) -> Movement:
    """``mv`` driving on past a driveway's split: its out-lane's first piece joins its path."""
    return dataclasses.replace(mv, path_lane_ids=(*mv.path, first), to_lane_id=rest)


def _add_driveway(road_map: RoadMap, ids: FeatureIds, arm: Arm, at, lane_id: int, kerb_id: int, radial_m: float,
                  width: float, z_m: float) -> tuple[int, int, int]:
    """A driveway off outgoing lane ``lane_id`` of ``arm`` at ``radial_m`` from the junction:
    the lane is split there (WOMD splits a lane where another leaves it; the first piece keeps
    the id), a short road lane turns right off it across the kerb into the parking area, the
    kerb ``kerb_id`` breaks for its mouth, and a driveway polygon covers the sidewalk there.
    Returns (first piece, rest of the lane, driveway lane)."""
    lane = road_map.lanes[lane_id]
    radial = (lane.polyline[:, :2] - at(arm, 0.0, 0.0)) @ arm.direction
    k = int(np.argmin(np.abs(radial - radial_m)))
    rest_id = ids.take()
    rest = Lane(rest_id, lane.polyline[k:].copy(), lane.type, lane.speed_limit_mps, False,
                entry_lanes=[lane_id], exit_lanes=list(lane.exit_lanes))
    road_map.lanes[rest_id] = rest
    centre_line = lane.left_boundaries[0]
    lane.polyline = lane.polyline[: k + 1].copy()
    lane.exit_lanes = [rest_id]
    lane.left_boundaries = [BoundarySegment(0, k, centre_line.boundary_feature_id, centre_line.boundary_type)]
    rest.left_boundaries = [BoundarySegment(0, len(rest.polyline) - 1, centre_line.boundary_feature_id,
                                            centre_line.boundary_type)]
    # The driveway: a right turn across the sidewalk, ending in the parking rows beyond it.
    start = lane.polyline[-1, :2]
    end = at(arm, radial_m + 7.0, -(width + DRIVEWAY_DEPTH_M))
    xy = turn_curve(start, arm.direction, end, -arm.normal)
    drive_id = ids.take()
    drive = Lane(drive_id, points3(xy, z_m), LaneType.SURFACE_STREET, DRIVEWAY_SPEED_MPS, False, entry_lanes=[lane_id])
    road_map.lanes[drive_id] = drive
    lane.exit_lanes.append(drive_id)
    last = len(xy) - 1
    for side, bounds in ((1.0, drive.left_boundaries), (-1.0, drive.right_boundaries)):
        eid = ids.take()
        road_map.road_edges[eid] = RoadEdge(eid, RoadEdgeType.BOUNDARY,
                                            points3(resample(offset_line(xy, side * DRIVEWAY_WIDTH_M / 2)), z_m))
        bounds.append(BoundarySegment(0, last, eid, RoadLineType.UNKNOWN))
    # The kerb breaks for the driveway's mouth: its first part bounds the first piece of the
    # lane, a new road edge the rest.
    kerb = road_map.road_edges[kerb_id].polyline
    off = kerb[:, :2] - at(arm, 0.0, 0.0)
    along, across = off @ arm.direction, off @ arm.normal
    on_side = np.abs(across + width) < 0.05
    before = ~on_side | (along < radial_m - 1.0)
    after = on_side & (along > radial_m + 9.0)
    cut = int(np.flatnonzero(~before)[0])
    road_map.road_edges[kerb_id] = RoadEdge(kerb_id, RoadEdgeType.BOUNDARY, kerb[:cut].copy())
    rest_kerb = ids.take()
    road_map.road_edges[rest_kerb] = RoadEdge(rest_kerb, RoadEdgeType.BOUNDARY, kerb[after].copy())
    lane.right_boundaries = [BoundarySegment(0, k, kerb_id, RoadLineType.UNKNOWN)]
    rest.right_boundaries = [BoundarySegment(0, len(rest.polyline) - 1, rest_kerb, RoadLineType.UNKNOWN)]
    apron = ids.take()
    road_map.driveways[apron] = PolygonFeature(apron, points3(np.array([
        at(arm, radial_m + 1.0, -width), at(arm, radial_m + 8.0, -width),
        at(arm, radial_m + 8.0, -(width + 2.0)), at(arm, radial_m + 1.0, -(width + 2.0))]), z_m))
    for other in rest.exit_lanes:
        entries = road_map.lanes[other].entry_lanes
        entries[entries.index(lane_id)] = rest_id
    return lane_id, rest_id, drive_id
