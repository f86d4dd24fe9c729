"""The ``median_uturn`` map kind: a divided road whose lefts are made as U-turns at median
crossovers downstream of the junction (a "Michigan left").

Why a module of its own: real WOMD maps hold divided arterials where a left turn at the junction
is not allowed; drivers go on, U-turn through a gap in the median 30-150 m further, and come
back. Their junction paths are a chain of road and intersection lanes across three junctions
(the crossover where they turn back, the road between, the junction where they turn right),
and what they meet there are merges, not crossings. ``maps.generate_map`` draws one
intersection box; here a main road of two one-lane carriageways, a median 5-9 m wide between
them, meets a minor road from one side (a T: through and right turns only, a stop sign on the
minor road), and each carriageway has a crossover downstream of the junction where its traffic
may U-turn into the other carriageway.

Drawn as the other kinds are: polylines at 0.5 m with z, boundaries (kerbs, the median islands
as MEDIAN road edges, the minor road's double yellow centre line), every junction movement its
own intersection lane (the U-turn one lane: into the gap, a half circle, back out), one
junction per crossover. Movements (``Movement.path_lane_ids``): through on each carriageway,
right into and out of the minor road, and the two lefts made as U-turns: from the main road
(on past the junction, U-turn, back, right into the minor road) and from the minor road (right,
U-turn, back through the junction).

Local frame: ``u`` along the main road (the carriageway on the minor road's side drives +u),
``v`` to its left; the minor road leaves the junction towards -v.
"""

from __future__ import annotations

import numpy as np

from p4p_sumo.scenario import (
    MPH_TO_MPS,
    BoundarySegment,
    Lane,
    LaneType,
    RoadEdge,
    RoadEdgeType,
    RoadLine,
    RoadLineType,
    RoadMap,
    StopSign,
)
from p4p_sumo.synth.curves import resample, segment, turn_curve
from p4p_sumo.synth.map_parts import PRIORITY, STOP, Arm, FeatureIds, Movement, SynthMap, points3

#: Median width between the carriageways' inner edges (real median U-turn roads: 5-20 m; the
#: narrow end keeps the U-turn's half circle within a car's turning circle of about 5-6 m).
MEDIAN_WIDTH_M = (5.0, 9.0)
#: Junction centre to the start of a crossover (issue 16: some 30-150 m downstream).
CROSSOVER_DISTANCE_M = (30.0, 90.0)
#: Straight run along the carriageway from a crossover's start before the U-turn's half circle.
UTURN_LEAD_M = 3.0
#: Gap between the U-turn lane and the median island's nose on either side of the opening.
NOSE_CLEARANCE_M = 1.5
#: Speed on a U-turn and on the junction's right turns.
UTURN_SPEED_MPS = 10.0 * MPH_TO_MPS
TURN_SPEED_MPS = 15.0 * MPH_TO_MPS


def generate_median_uturn(rng: np.random.Generator) -> SynthMap:
    """One median U-turn map; every random choice comes from ``rng`` (deterministic)."""
    w = float(rng.uniform(3.3, 3.8))
    median = float(rng.uniform(*MEDIAN_WIDTH_M))
    main_mph, minor_mph = float(rng.choice([35.0, 40.0, 45.0])), float(rng.choice([25.0, 30.0]))
    main_mps, minor_mps = main_mph * MPH_TO_MPS, minor_mph * MPH_TO_MPS
    theta = float(rng.uniform(-np.pi, np.pi))
    sign = rng.choice([-1.0, 1.0], size=2)
    centre = sign * rng.uniform(1500.0, 9000.0, size=2)
    z_m = float(rng.uniform(-200.0, 200.0))
    ids = FeatureIds(int(rng.integers(1, 300)))
    junction_r = w + float(rng.uniform(4.0, 6.0))  # centre to the main road's stop lines at the T
    stop_v = -(median / 2 + w + float(rng.uniform(4.0, 6.0)))  # the minor road's stop line
    rho = median / 2 + w / 2  # the U-turn's radius: inner lane centre to inner lane centre
    x0 = junction_r + float(rng.uniform(*CROSSOVER_DISTANCE_M))  # a crossover's start
    x1 = x0 + UTURN_LEAD_M + rho + NOSE_CLEARANCE_M  # and end
    half_length = x1 + float(rng.uniform(40.0, 60.0))
    minor_length = float(rng.uniform(40.0, 70.0))
    d = np.array([np.cos(theta), np.sin(theta)])
    n = np.array([-d[1], d[0]])
    road_map = RoadMap()

    def at(u, v) -> np.ndarray:
        return centre + np.multiply.outer(np.asarray(u, dtype=np.float64), d) + np.multiply.outer(
            np.asarray(v, dtype=np.float64), n)

    def add_lane(xy: np.ndarray, speed_mps: float, after: int | None = None) -> int:
        lid = ids.take()
        road_map.lanes[lid] = Lane(lid, points3(xy, z_m), LaneType.SURFACE_STREET, speed_mps, False)
        if after is not None:
            link(after, lid)
        return lid

    def link(a: int, b: int) -> None:
        road_map.lanes[a].exit_lanes.append(b)
        road_map.lanes[b].entry_lanes.append(a)

    def straight(u_from: float, u_to: float, v: float) -> np.ndarray:
        return segment(at(u_from, v), at(u_to, v))

    v_east, v_west = -rho, rho  # lane centres: the carriageway driving +u, and the one driving -u
    # Carriageway +u ("east"): road lanes and the junctions' through pieces, west end to east end.
    e_in = add_lane(straight(-half_length, -x1, v_east), main_mps)
    e_cross_w = add_lane(straight(-x1, -x0, v_east), main_mps, e_in)
    e_mid_w = add_lane(straight(-x0, -junction_r, v_east), main_mps, e_cross_w)
    e_through = add_lane(straight(-junction_r, junction_r, v_east), main_mps, e_mid_w)
    e_mid_e = add_lane(straight(junction_r, x0, v_east), main_mps, e_through)
    e_cross_e = add_lane(straight(x0, x1, v_east), main_mps, e_mid_e)
    e_out = add_lane(straight(x1, half_length, v_east), main_mps, e_cross_e)
    # Carriageway -u ("west"): past the T without a junction, between its two crossovers.
    w_in = add_lane(straight(half_length, x1, v_west), main_mps)
    w_cross_e = add_lane(straight(x1, x0, v_west), main_mps, w_in)
    w_mid = add_lane(straight(x0, -x0, v_west), main_mps, w_cross_e)
    w_cross_w = add_lane(straight(-x0, -x1, v_west), main_mps, w_mid)
    w_out = add_lane(straight(-x1, -half_length, v_west), main_mps, w_cross_w)

    # U-turns through the median openings: east crossover +u -> -u, west crossover -u -> +u.
    def uturn(u_start: float, forward: float, v_from: float) -> np.ndarray:
        """From ``(u_start, v_from)`` on along the carriageway (``forward`` = +-1), a half circle
        of radius ``rho`` round the median's gap, back to ``(u_start, -v_from)``."""
        tip = u_start + forward * UTURN_LEAD_M
        phi = np.linspace(-np.pi / 2, np.pi / 2, 181)
        circle = at(tip + forward * rho * np.cos(phi), -np.sign(v_from) * rho * np.sin(phi))
        return resample(np.vstack((at(u_start, v_from), circle, at(u_start, -v_from))))

    u_east = add_lane(uturn(x0, 1.0, v_east), UTURN_SPEED_MPS, e_mid_e)
    link(u_east, w_mid)
    u_west = add_lane(uturn(-x0, -1.0, v_west), UTURN_SPEED_MPS, w_mid)
    link(u_west, e_mid_w)

    # The minor road and the T's right turns.
    m_in = add_lane(segment(at(w / 2, stop_v - minor_length), at(w / 2, stop_v)), minor_mps)
    m_out = add_lane(segment(at(-w / 2, stop_v), at(-w / 2, stop_v - minor_length)), minor_mps)
    right_in = add_lane(turn_curve(at(-junction_r, v_east), d, at(-w / 2, stop_v), -n), TURN_SPEED_MPS, e_mid_w)
    link(right_in, m_out)
    right_out = add_lane(turn_curve(at(w / 2, stop_v), n, at(junction_r, v_east), d), TURN_SPEED_MPS, m_in)
    link(right_out, e_mid_e)

    # Road edges: the far kerb, the near kerb round the T's corners, the median islands.
    def edge(xy: np.ndarray, kind: RoadEdgeType) -> int:
        eid = ids.take()
        road_map.road_edges[eid] = RoadEdge(eid, kind, points3(resample(xy), z_m))
        return eid

    kerb_v = median / 2 + w
    far_kerb = edge(straight(half_length, -half_length, kerb_v), RoadEdgeType.BOUNDARY)
    corner_w = turn_curve(at(-junction_r, -kerb_v), d, at(-w, stop_v), -n)
    kerb_west = edge(np.vstack((straight(-half_length, -junction_r, -kerb_v)[:-1], corner_w[:-1],
                                segment(at(-w, stop_v), at(-w, stop_v - minor_length)))), RoadEdgeType.BOUNDARY)
    corner_e = turn_curve(at(w, stop_v), n, at(junction_r, -kerb_v), d)
    kerb_east = edge(np.vstack((segment(at(w, stop_v - minor_length), at(w, stop_v))[:-1], corner_e[:-1],
                                straight(junction_r, half_length, -kerb_v))), RoadEdgeType.BOUNDARY)
    gap_lo, gap_hi = x0 + UTURN_LEAD_M - NOSE_CLEARANCE_M, x1  # each median opening, from the centre

    def island(u_a: float, u_b: float) -> int:
        h = median / 2
        loop = np.vstack((straight(u_a, u_b, -h)[:-1], segment(at(u_b, -h), at(u_b, h))[:-1],
                          straight(u_b, u_a, h)[:-1], segment(at(u_a, h), at(u_a, -h))))
        return edge(loop, RoadEdgeType.MEDIAN)

    island_w, island_mid, island_e = island(-half_length, -gap_hi), island(-gap_lo, gap_lo), island(gap_hi, half_length)
    centre_line = ids.take()
    road_map.road_lines[centre_line] = RoadLine(centre_line, RoadLineType.SOLID_DOUBLE_YELLOW,
                                                points3(segment(at(0.0, stop_v), at(0.0, stop_v - minor_length)), z_m))

    def bound(lane_id: int, left: int, right: int, left_type=RoadLineType.UNKNOWN) -> None:
        lane = road_map.lanes[lane_id]
        last = len(lane.polyline) - 1
        lane.left_boundaries.append(BoundarySegment(0, last, left, left_type))
        lane.right_boundaries.append(BoundarySegment(0, last, right, RoadLineType.UNKNOWN))

    for lane_id, left, right in ((e_in, island_w, kerb_west), (e_mid_w, island_mid, kerb_west),
                                 (e_mid_e, island_mid, kerb_east), (e_out, island_e, kerb_east),
                                 (w_in, island_e, far_kerb), (w_mid, island_mid, far_kerb),
                                 (w_out, island_w, far_kerb)):
        bound(lane_id, left, right)
    bound(m_in, centre_line, kerb_east, RoadLineType.SOLID_DOUBLE_YELLOW)
    bound(m_out, centre_line, kerb_west, RoadLineType.SOLID_DOUBLE_YELLOW)
    sid = ids.take()
    sign_xy = at(w + 1.0, stop_v)
    road_map.stop_signs[sid] = StopSign(sid, [m_in], np.array([sign_xy[0], sign_xy[1], z_m]))

    # Arms (the map's entries and exits): the main road's two ends and the minor road.
    arms = [Arm(index=0, angle_rad=float(np.arctan2(-d[1], -d[0])), axis="A", lanes_in=1, lanes_out=1,
                dedicated_left=False, lane_width_m=w, speed_limit_mph=main_mph, control=PRIORITY,
                length_m=half_length - x1, crosswalk=False, median_m=median),
            Arm(index=1, angle_rad=theta, axis="A", lanes_in=1, lanes_out=1, dedicated_left=False, lane_width_m=w,
                speed_limit_mph=main_mph, control=PRIORITY, length_m=half_length - x1, crosswalk=False,
                median_m=median),
            Arm(index=2, angle_rad=float(np.arctan2(-n[1], -n[0])), axis="B", lanes_in=1, lanes_out=1,
                dedicated_left=False, lane_width_m=w, speed_limit_mph=minor_mph, control=STOP,
                length_m=minor_length, crosswalk=False)]
    movements = [
        Movement(e_cross_w, e_in, e_out, 0, 1, "straight", (e_cross_w, e_mid_w, e_through, e_mid_e, e_cross_e)),
        Movement(e_cross_w, e_in, m_out, 0, 2, "right", (e_cross_w, e_mid_w, right_in)),
        Movement(w_cross_e, w_in, w_out, 1, 0, "straight", (w_cross_e, w_mid, w_cross_w)),
        Movement(w_cross_e, w_in, m_out, 1, 2, "left", (w_cross_e, w_mid, u_west, e_mid_w, right_in)),
        Movement(right_out, m_in, e_out, 2, 1, "right", (right_out, e_mid_e, e_cross_e)),
        Movement(right_out, m_in, w_out, 2, 0, "left", (right_out, e_mid_e, u_east, w_mid, w_cross_w)),
    ]
    return SynthMap(kind="median_uturn", road_map=road_map, arms=arms, movements=movements,
                    incoming={0: [e_in], 1: [w_in], 2: [m_in]}, outgoing={0: [w_out], 1: [e_out], 2: [m_out]},
                    crosswalks=[], centre_xy=centre, elevation_m=z_m,
                    stop_radius_m={0: x1, 1: x1, 2: -stop_v}, arm_elevation_m={0: z_m, 1: z_m, 2: z_m},
                    link_road_lanes=[e_mid_w, e_mid_e, w_mid])
