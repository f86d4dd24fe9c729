"""The ``roundabout`` map kind: a single-lane roundabout with 3 or 4 arms, drawn as WOMD draws one.

Why a module of its own: a roundabout is not one intersection box with a turning lane per
movement (``maps.generate_map``) but a ring of junctions, one per arm, joined by circulating
road lanes; a movement from one arm to another drives an entry, part of the ring and an exit,
so its junction paths chain several lanes and span several junctions (issue 16: conflicts along
long junction paths must be foes).

Layout (right-hand traffic, so traffic circulates counter-clockwise). At arm ``k`` (outward
angle ``theta``) the ring's centre line (radius ``R``) passes three points: ``Q0`` at
``theta - phi`` where the exit leaves, ``Q1`` at ``theta + phi`` where the entry joins, ``Q2`` a
few metres on, where the merge ends. Lanes:

- the arm's incoming lane (ends at the yield line) and outgoing lane (starts there), road lanes
  with the double yellow centre line and the kerb as boundaries;
- intersection lanes (no boundaries, one entry and one exit each): the exit ``Q0 -> outgoing
  lane``, the entry ``incoming lane -> Q1``, the ring pieces ``Q0 -> Q1`` (past the arm's
  mouth) and ``Q1 -> Q2`` (the merge, shared by circulating and entering traffic);
- a circulating road lane from ``Q2`` of arm ``k`` to ``Q0`` of the next arm, bounded by the
  central island (a road edge of type MEDIAN) and the outer kerb.

So the converter makes one junction per arm: circulating traffic ``ring -> Q0Q1 -> Q1Q2 ->
ring`` and entering traffic ``incoming -> entry -> Q1Q2 -> ring`` chain two intersection lanes
each and merge into the shared piece (a conflict the converter must keep); leaving traffic
``ring -> exit -> outgoing`` one. Entries yield: WOMD has no yield signs, so the map carries the
right of way the only way WOMD can, a stop sign on every entry (the converter makes the arm's
junction ``priority_stop`` with the ring as the major road).
"""

from __future__ import annotations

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

#: Ring centre-line radius (inscribed circle diameter about 36-50 m, single-lane roundabouts).
RING_RADIUS_M = (16.0, 22.0)
#: Length of the merge piece ``Q1 -> Q2`` after an entry joins the ring.
MERGE_LENGTH_M = 3.5
#: Shortest circulating road lane between two arms' junctions.
MIN_RING_LANE_M = 5.0
#: Yield line distance outside the ring's outer edge.
YIELD_LINE_GAP_M = (4.0, 7.0)


def _arc(centre: np.ndarray, radius_m: float, a0_rad: float, a1_rad: float) -> np.ndarray:
    """Counter-clockwise arc from angle ``a0`` to ``a1`` (``a1 > a0``), sampled as WOMD lanes."""
    angles = np.linspace(a0_rad, a1_rad, max(int((a1_rad - a0_rad) * radius_m / 0.05), 16))
    return resample(centre + radius_m * np.column_stack((np.cos(angles), np.sin(angles))))


def _tangent(angle_rad: float) -> np.ndarray:
    """Counter-clockwise driving direction on the ring at ``angle_rad``."""
    return np.array([-np.sin(angle_rad), np.cos(angle_rad)])


def generate_roundabout(rng: np.random.Generator) -> SynthMap:
    """One roundabout map; every random choice comes from ``rng`` (deterministic)."""
    n_arms = int(rng.choice([3, 4, 4]))
    width = float(rng.uniform(3.5, 4.0))
    radius = float(rng.uniform(*RING_RADIUS_M))
    arm_mph = float(rng.choice([25.0, 30.0]))
    ring_mps = float(rng.choice([15.0, 20.0])) * MPH_TO_MPS
    base = float(rng.uniform(-np.pi, np.pi))
    if n_arms == 4:
        offsets = [k * np.pi / 2 + np.radians(rng.uniform(-6.0, 6.0)) for k in range(4)]
    else:
        offsets = [0.0, 2 * np.pi / 3 + np.radians(rng.uniform(-15.0, 15.0)),
                   4 * np.pi / 3 + np.radians(rng.uniform(-15.0, 15.0))]
    angles = sorted(float(np.mod(base + o + np.pi, 2 * np.pi) - np.pi) for o in offsets)
    arms = [Arm(index=k, angle_rad=a, axis="AB"[k % 2], lanes_in=1, lanes_out=1, dedicated_left=False,
                lane_width_m=width, speed_limit_mph=arm_mph, control=STOP, length_m=float(rng.uniform(55.0, 80.0)),
                crosswalk=bool(rng.random() < 0.7))
            for k, a in enumerate(angles)]
    sign = rng.choice([-1.0, 1.0], size=2)
    centre = sign * rng.uniform(1500.0, 9000.0, size=2)
    z_m = float(rng.uniform(-200.0, 200.0))
    ids = FeatureIds(int(rng.integers(1, 300)))
    flare = [float(rng.uniform(2.0, 3.0)) for _ in arms]
    yield_r = radius + width / 2 + float(rng.uniform(*YIELD_LINE_GAP_M))
    road_map = RoadMap()

    def at(arm: Arm, radial_m: float, lateral_m: float) -> np.ndarray:
        return centre + arm.direction * radial_m + arm.normal * lateral_m

    def on_ring(angle_rad: float) -> np.ndarray:
        return centre + radius * np.array([np.cos(angle_rad), np.sin(angle_rad)])

    def add_lane(xy: np.ndarray, speed_mps: float) -> int:
        lid = ids.take()
        road_map.lanes[lid] = Lane(lid, points3(xy, z_m), LaneType.SURFACE_STREET, speed_mps, False)
        return lid

    def link(a: int, b: int) -> None:
        road_map.lanes[a].exit_lanes.append(b)
        road_map.lanes[b].entry_lanes.append(a)

    # Angles of Q0 (exit), Q1 (entry), Q2 (merge end) per arm, unwrapped to increase CCW.
    phi = [float(np.arcsin((width / 2 + flare[k]) / radius)) for k in range(n_arms)]
    q0 = [arm.angle_rad - phi[k] for k, arm in enumerate(arms)]
    q1 = [arm.angle_rad + phi[k] for k, arm in enumerate(arms)]
    q2 = [q1[k] + MERGE_LENGTH_M / radius for k in range(n_arms)]
    for k in range(n_arms):
        gap = float(np.mod(q0[(k + 1) % n_arms] - q2[k], 2 * np.pi))
        if gap * radius < MIN_RING_LANE_M:
            raise ValueError(f"roundabout arms {k} and {(k + 1) % n_arms} too close ({gap * radius:.1f} m of ring)")

    incoming: dict[int, list[int]] = {}
    outgoing: dict[int, list[int]] = {}
    entry, exit_, mouth, merge = {}, {}, {}, {}
    arm_mps = arm_mph * MPH_TO_MPS
    for arm in arms:
        k, r1 = arm.index, yield_r + arm.length_m
        incoming[k] = [add_lane(segment(at(arm, r1, width / 2), at(arm, yield_r, width / 2)), arm_mps)]
        outgoing[k] = [add_lane(segment(at(arm, yield_r, -width / 2), at(arm, r1, -width / 2)), arm_mps)]
        entry[k] = add_lane(turn_curve(at(arm, yield_r, width / 2), -arm.direction, on_ring(q1[k]), _tangent(q1[k])),
                            ring_mps)
        exit_[k] = add_lane(turn_curve(on_ring(q0[k]), _tangent(q0[k]), at(arm, yield_r, -width / 2), arm.direction),
                            ring_mps)
        mouth[k] = add_lane(_arc(centre, radius, q0[k], q1[k]), ring_mps)
        merge[k] = add_lane(_arc(centre, radius, q1[k], q2[k]), ring_mps)
    ring = {}
    for k in range(n_arms):
        nxt = (k + 1) % n_arms
        end = q2[k] + float(np.mod(q0[nxt] - q2[k], 2 * np.pi))
        ring[k] = add_lane(_arc(centre, radius, q2[k], end), ring_mps)
    for k in range(n_arms):
        prev = (k - 1) % n_arms
        link(incoming[k][0], entry[k])
        link(entry[k], merge[k])
        link(ring[prev], mouth[k])
        link(mouth[k], merge[k])
        link(merge[k], ring[k])
        link(ring[prev], exit_[k])
        link(exit_[k], outgoing[k][0])

    # Movements: every arm to every other (no U-turns), entry -> merge -> ring ... -> exit.
    movements = []
    for arm in arms:
        for to in arms:
            turn = turn_class(arm, to)
            if to.index == arm.index or turn is None:
                continue
            path = [entry[arm.index], merge[arm.index], ring[arm.index]]
            m = (arm.index + 1) % n_arms
            while m != to.index:
                path += [mouth[m], merge[m], ring[m]]
                m = (m + 1) % n_arms
            path.append(exit_[to.index])
            movements.append(Movement(entry[arm.index], incoming[arm.index][0], outgoing[to.index][0], arm.index,
                                      to.index, turn, tuple(path)))

    # Road lines and edges: the arms' centre lines, the central island, the outer kerbs.
    def boundary(lane_id: int, side: str, feature_id: int, kind: RoadLineType) -> None:
        lane = road_map.lanes[lane_id]
        bounds = lane.left_boundaries if side == "left" else lane.right_boundaries
        bounds.append(BoundarySegment(0, len(lane.polyline) - 1, feature_id, kind))

    for arm in arms:
        cid = ids.take()
        xy = segment(at(arm, yield_r, 0.0), at(arm, yield_r + arm.length_m, 0.0))
        road_map.road_lines[cid] = RoadLine(cid, RoadLineType.SOLID_DOUBLE_YELLOW, points3(xy, z_m))
        boundary(incoming[arm.index][0], "left", cid, RoadLineType.SOLID_DOUBLE_YELLOW)
        boundary(outgoing[arm.index][0], "left", cid, RoadLineType.SOLID_DOUBLE_YELLOW)
    island = ids.take()
    road_map.road_edges[island] = RoadEdge(island, RoadEdgeType.MEDIAN,
                                           points3(_arc(centre, radius - width / 2, 0.0, 2 * np.pi), z_m))
    for k in range(n_arms):
        boundary(ring[k], "left", island, RoadLineType.UNKNOWN)
    for k in range(n_arms):
        nxt = (k + 1) % n_arms
        chain = [incoming[k][0], entry[k], merge[k], ring[k], exit_[nxt], outgoing[nxt][0]]
        centre_line = np.vstack([road_map.lanes[lid].polyline[(1 if i else 0):, :2] for i, lid in enumerate(chain)])
        eid = ids.take()
        road_map.road_edges[eid] = RoadEdge(eid, RoadEdgeType.BOUNDARY,
                                            points3(resample(offset_line(centre_line, -width / 2)), z_m))
        for lid in (incoming[k][0], ring[k], outgoing[nxt][0]):
            boundary(lid, "right", eid, RoadLineType.UNKNOWN)

    # Stop signs on every entry (the right of way WOMD can carry); crosswalks a car length back.
    for arm in arms:
        sid = ids.take()
        pos = at(arm, yield_r, width + 1.0)
        road_map.stop_signs[sid] = StopSign(sid, list(incoming[arm.index]), np.array([pos[0], pos[1], z_m]))
    spans = []
    for arm in arms:
        if not arm.crosswalk:
            continue
        r_a = yield_r + float(rng.uniform(5.0, 7.0))
        r_b = r_a + 4.0
        corners = np.array([at(arm, r_a, -width), at(arm, r_a, width), at(arm, r_b, width), at(arm, r_b, -width)])
        cid = ids.take()
        road_map.crosswalks[cid] = PolygonFeature(cid, points3(corners, z_m))
        mid = 0.5 * (r_a + r_b)
        spans.append(CrosswalkSpan(cid, arm.index, at(arm, mid, -width), at(arm, mid, width)))

    return SynthMap(kind="roundabout", road_map=road_map, arms=arms, movements=movements, incoming=incoming,
                    outgoing=outgoing, crosswalks=spans, centre_xy=centre, elevation_m=z_m,
                    stop_radius_m={arm.index: yield_r for arm in arms},
                    arm_elevation_m={arm.index: z_m for arm in arms},
                    link_road_lanes=[ring[k] for k in range(n_arms)])
