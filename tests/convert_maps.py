"""Hand-built WOMD maps for the converter tests (``Scenario`` objects made directly in Python).

Polylines are sampled every 0.5 m like WOMD's. Right-hand traffic, metres, lane width 3.5 m.
Each builder returns a ``Scenario`` whose lane ids are documented in its docstring, so tests
can name the lanes they check.
"""

from __future__ import annotations

import numpy as np

from p4p_sumo.scenario import (
    BoundarySegment,
    Lane,
    LaneType,
    ObjectType,
    PolygonFeature,
    RoadMap,
    Scenario,
    SignalState,
    StateColumn,
    STATE_DIM,
    StopSign,
    Tracks,
    TrafficSignals,
)

SPACING_M = 0.5
NUM_STEPS = 91
HALF_LANE_M = 1.75


def resample(xy: np.ndarray, spacing_m: float = SPACING_M) -> np.ndarray:
    """Points every ``spacing_m`` along a polyline (end point kept)."""
    xy = np.asarray(xy, dtype=float)
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])
    s = np.append(np.arange(0.0, cum[-1], spacing_m), cum[-1])
    if len(s) > 2 and s[-1] - s[-2] < 1e-6:
        s = s[:-1]
    return np.column_stack([np.interp(s, cum, xy[:, 0]), np.interp(s, cum, xy[:, 1])])


def line(p0, p1) -> np.ndarray:
    return resample(np.array([p0, p1], dtype=float))


def bezier(p0, d0, p3, d3) -> np.ndarray:
    """Cubic Bezier from p0 (leaving along unit d0) to p3 (arriving along unit d3)."""
    p0, p3, d0, d3 = (np.asarray(v, dtype=float) for v in (p0, p3, d0, d3))
    k = np.linalg.norm(p3 - p0) / 3.0
    t = np.linspace(0.0, 1.0, 400)[:, None]
    p1, p2 = p0 + k * d0, p3 - k * d3
    pts = (1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t**2 * p2 + t**3 * p3
    return resample(pts)


def lane(lane_id: int, xy, entries=(), exits=(), boundaries: bool = True,
         lane_type: int = LaneType.SURFACE_STREET, speed_mps: float = 11.0,
         interpolating: bool = False) -> Lane:
    xy = np.asarray(xy, dtype=float)
    poly = np.column_stack([xy, np.zeros(len(xy))]) if xy.ndim == 2 and xy.shape[1] == 2 else xy
    segs = [BoundarySegment(0, max(len(xy) - 1, 0), 0, 2)] if boundaries else []
    return Lane(
        id=lane_id, polyline=poly, type=int(lane_type), speed_limit_mps=speed_mps,
        interpolating=interpolating, entry_lanes=list(entries), exit_lanes=list(exits),
        left_boundaries=list(segs), right_boundaries=list(segs),
    )


def link(lanes: dict[int, Lane]) -> None:
    """Fill entry lanes from exit lanes (builders only list exits)."""
    for l in lanes.values():
        l.entry_lanes = []
    for l in lanes.values():
        for e in l.exit_lanes:
            if e in lanes and l.id not in lanes[e].entry_lanes:
                lanes[e].entry_lanes.append(l.id)


def track_along(xy_path: np.ndarray, speed_mps: float, start_step: int = 0, num_steps: int = NUM_STEPS,
                start_offset_m: float = 0.0):
    """(T, 2) centres and (T,) headings of an agent moving along ``xy_path`` at constant speed.

    Steps after the path's end are invalid (NaN)."""
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy_path, axis=0), axis=1))])
    xy = np.full((num_steps, 2), np.nan)
    heading = np.full(num_steps, np.nan)
    seg_heading = np.arctan2(np.diff(xy_path[:, 1]), np.diff(xy_path[:, 0]))
    for t in range(start_step, num_steps):
        s = start_offset_m + (t - start_step) * 0.1 * speed_mps
        if s > cum[-1]:
            break
        xy[t] = [np.interp(s, cum, xy_path[:, 0]), np.interp(s, cum, xy_path[:, 1])]
        k = min(np.searchsorted(cum, s, side="right") - 1, len(seg_heading) - 1)
        heading[t] = seg_heading[max(k, 0)]
    return xy, heading


def make_tracks(agents: list[tuple[int, np.ndarray, np.ndarray, float, float]], num_steps: int = NUM_STEPS) -> Tracks:
    """agents: (ObjectType, xy (T,2) NaN where invalid, heading (T,), length, width)."""
    a = len(agents)
    states = np.full((a, num_steps, STATE_DIM), np.nan)
    valid = np.zeros((a, num_steps), dtype=bool)
    for i, (_, xy, heading, length, width) in enumerate(agents):
        ok = np.all(np.isfinite(xy), axis=1)
        valid[i] = ok
        states[i, ok, StateColumn.X] = xy[ok, 0]
        states[i, ok, StateColumn.Y] = xy[ok, 1]
        states[i, ok, StateColumn.Z] = 0.0
        states[i, ok, StateColumn.LENGTH] = length
        states[i, ok, StateColumn.WIDTH] = width
        states[i, ok, StateColumn.HEIGHT] = 1.5
        h = np.mod(heading[ok] + np.pi, 2 * np.pi) - np.pi
        states[i, ok, StateColumn.HEADING] = h
        # Velocity from the positions (WOMD logs both).
        v = np.gradient(xy, axis=0) / 0.1 if len(xy) > 1 else np.zeros_like(xy)
        v = np.where(np.isfinite(v), v, 0.0)
        states[i, ok, StateColumn.VX] = v[ok, 0]
        states[i, ok, StateColumn.VY] = v[ok, 1]
    return Tracks(
        ids=np.arange(100, 100 + a, dtype=np.int64),
        object_types=np.array([t for t, *_ in agents], dtype=np.int8),
        states=states, valid=valid,
    )


def make_scenario(scenario_id: str, lanes: dict[int, Lane], agents=(), signals: TrafficSignals | None = None,
                  stop_signs=None, crosswalks=None) -> Scenario:
    if not agents:
        # A parked car on the first lane keeps every scenario with one track.
        first = next(iter(lanes.values())).polyline[:, :2]
        xy = np.tile(first[min(2, len(first) - 1)], (NUM_STEPS, 1))
        agents = [(ObjectType.VEHICLE, xy, np.zeros(NUM_STEPS), 4.5, 1.9)]
    tracks = make_tracks(list(agents))
    if signals is None:
        signals = TrafficSignals(np.zeros(0, dtype=np.int64), np.zeros((NUM_STEPS, 0), dtype=np.int8), np.zeros((0, 3)))
    road_map = RoadMap(lanes=lanes, stop_signs=stop_signs or {}, crosswalks=crosswalks or {})
    scenario = Scenario(
        scenario_id=scenario_id, timestamps_seconds=np.arange(NUM_STEPS) * 0.1, current_time_index=10,
        sdc_track_index=0, tracks=tracks, objects_of_interest=[], tracks_to_predict=[],
        road_map=road_map, signals=signals,
    )
    scenario.validate()
    return scenario


# ------------------------------------------------------------------------------------------
# maps

ARM_ANGLES_DEG = (0.0, 90.0, 180.0, 270.0)  # east, north, west, south arms


def _unit(deg: float) -> np.ndarray:
    return np.array([np.cos(np.deg2rad(deg)), np.sin(np.deg2rad(deg))])


def _right(u: np.ndarray) -> np.ndarray:
    return np.array([u[1], -u[0]])


def four_way_lanes(arm_length_m: float = 40.0, box_half_m: float = 10.0):
    """A 4-way intersection: per arm k (0 E, 1 N, 2 W, 3 S) in-lane ``10+k`` (towards the centre)
    and out-lane ``20+k``; turning lanes ``100 + 10*i + j`` from arm i to arm j (no boundaries).
    Returns (lanes, in_xy, out_xy, turn ids by (i, j))."""
    lanes: dict[int, Lane] = {}
    in_xy, out_xy, turns = {}, {}, {}
    for k, ang in enumerate(ARM_ANGLES_DEG):
        axis = _unit(ang)
        u_in = -axis
        off_in = _right(u_in) * HALF_LANE_M
        p_far, p_near = axis * arm_length_m + off_in, axis * box_half_m + off_in
        in_xy[k] = line(p_far, p_near)
        u_out = axis
        off_out = _right(u_out) * HALF_LANE_M
        out_xy[k] = line(axis * box_half_m + off_out, axis * arm_length_m + off_out)
    for i in range(4):
        for j in range(4):
            if i == j:
                continue
            tid = 100 + 10 * i + j
            d_in = -_unit(ARM_ANGLES_DEG[i])
            d_out = _unit(ARM_ANGLES_DEG[j])
            turns[(i, j)] = tid
            lanes[tid] = lane(tid, bezier(in_xy[i][-1], d_in, out_xy[j][0], d_out), exits=[20 + j], boundaries=False)
    for k in range(4):
        lanes[10 + k] = lane(10 + k, in_xy[k], exits=[turns[(k, j)] for j in range(4) if j != k])
        lanes[20 + k] = lane(20 + k, out_xy[k])
    link(lanes)
    return lanes, in_xy, out_xy, turns


def four_way(signalised: bool = False, with_tracks: bool = True) -> Scenario:
    """4-way intersection (see ``four_way_lanes``); vehicles drive straight W->E, S->N and turn
    left E->S. With ``signalised`` the E-W straight lanes (120, 102) are green for steps 0-44,
    then red, and the N-S ones (131, 113) the other way round."""
    lanes, in_xy, out_xy, turns = four_way_lanes()
    agents = []
    if with_tracks:
        for i, j, start in ((2, 0, 0), (3, 1, 5), (0, 3, 10)):
            path = np.vstack([in_xy[i], lanes[turns[(i, j)]].polyline[1:, :2], out_xy[j][1:]])
            xy, h = track_along(path, 8.0, start_step=start, start_offset_m=5.0)
            agents.append((ObjectType.VEHICLE, xy, h, 4.5, 1.9))
    signals = None
    if signalised:
        ids = np.array([120, 102, 131, 113], dtype=np.int64)
        states = np.zeros((NUM_STEPS, 4), dtype=np.int8)
        states[:45, :2], states[45:, :2] = SignalState.GO, SignalState.STOP
        states[:45, 2:], states[45:, 2:] = SignalState.STOP, SignalState.GO
        signals = TrafficSignals(ids, states, np.zeros((4, 3)))
    return make_scenario("fourway_sig" if signalised else "fourway", lanes, agents, signals)


def split_merge() -> Scenario:
    """Outside any intersection: lane 1 (0..30 m) splits into 2 (straight) and 3 (swerves 3.5 m
    left and back), both merge into 4 (60..90 m). A vehicle follows 1 -> 3 -> 4."""
    l1 = line((0, 0), (30, 0))
    l2 = line((30, 0), (60, 0))
    t = np.linspace(0, 1, 200)
    swerve = np.column_stack([30 + 30 * t, 3.5 * np.sin(np.pi * t) ** 2])
    l3 = resample(swerve)
    l4 = line((60, 0), (90, 0))
    lanes = {1: lane(1, l1, exits=[2, 3]), 2: lane(2, l2, exits=[4]), 3: lane(3, l3, exits=[4]), 4: lane(4, l4)}
    link(lanes)
    path = np.vstack([l1, l3[1:], l4[1:]])
    xy, h = track_along(path, 10.0, start_offset_m=3.0)
    return make_scenario("splitmerge", lanes, [(ObjectType.VEHICLE, xy, h, 4.5, 1.9)])


def through_lane() -> Scenario:
    """Lane 1 runs W->E from x=-50 to 50 through an intersection with no split (no predecessor,
    no successor); the N-S movement 10 -> 11 (intersection lane, no boundaries) -> 12 crosses it."""
    l1 = line((-50, -HALF_LANE_M), (50, -HALF_LANE_M))
    l10 = line((HALF_LANE_M, -50), (HALF_LANE_M, -10))
    l11 = line((HALF_LANE_M, -10), (HALF_LANE_M, 10))
    l12 = line((HALF_LANE_M, 10), (HALF_LANE_M, 50))
    lanes = {1: lane(1, l1), 10: lane(10, l10, exits=[11]), 11: lane(11, l11, exits=[12], boundaries=False),
             12: lane(12, l12)}
    link(lanes)
    xy, h = track_along(l1, 10.0, start_offset_m=2.0)
    path = np.vstack([l10, l11[1:], l12[1:]])
    xy2, h2 = track_along(path, 8.0, start_offset_m=2.0)
    return make_scenario("through", lanes, [(ObjectType.VEHICLE, xy, h, 4.5, 1.9), (ObjectType.VEHICLE, xy2, h2, 4.5, 1.9)])


def crosswalk_split() -> Scenario:
    """4-way intersection whose W->E straight lane is split at a crosswalk into 120 (no
    boundaries), 200 (a 3 m piece *with* boundaries on the crosswalk) and 201 (no boundaries).
    Lane 200 lies inside the intersection and must join its junction. A crosswalk polygon 300."""
    lanes, in_xy, out_xy, turns = four_way_lanes()
    straight = lanes.pop(120).polyline[:, :2]
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(straight, axis=0), axis=1))])
    a, b = np.searchsorted(cum, [1.0, 3.0])
    lanes[120] = lane(120, straight[: a + 1], exits=[200], boundaries=False)
    lanes[200] = lane(200, straight[a : b + 1], exits=[201], boundaries=True)
    lanes[201] = lane(201, straight[b:], exits=[20], boundaries=False)
    lanes[12].exit_lanes = [120 if x == 120 else x for x in lanes[12].exit_lanes]
    link(lanes)
    path = np.vstack([in_xy[2], straight[1:], out_xy[0][1:]])
    xy, h = track_along(path, 8.0, start_offset_m=5.0)
    cw = np.array([[-9.0, -4.0, 0], [-7.0, -4.0, 0], [-7.0, 4.0, 0], [-9.0, 4.0, 0]])
    return make_scenario("crosswalk", lanes, [(ObjectType.VEHICLE, xy, h, 4.5, 1.9)],
                         crosswalks={300: PolygonFeature(300, cw)})


def dead_end() -> Scenario:
    """Lane 1 (0..30 m) continues into 2 (30..45 m), which ends (no successor: a dead end);
    lane 3 starts from nowhere and leads into 1's parallel neighbour 4, which is a dead end too.
    A vehicle drives 1 -> 2 and stops at the end."""
    l1 = line((0, 0), (30, 0))
    l2 = line((30, 0), (45, 0))
    l3 = line((0, 10), (20, 10))
    l4 = line((20, 10), (25, 10))
    lanes = {1: lane(1, l1, exits=[2]), 2: lane(2, l2), 3: lane(3, l3, exits=[4]), 4: lane(4, l4)}
    link(lanes)
    path = np.vstack([l1, l2[1:]])
    xy, h = track_along(path, 8.0, start_offset_m=2.0)
    return make_scenario("deadend", lanes, [(ObjectType.VEHICLE, xy, h, 4.5, 1.9)])


def bike_lane() -> Scenario:
    """Road lane 1 (y=0) and bike lane 2 (type BIKE_LANE, y=-2.5) side by side, each continuing
    into 3 / 4. A cyclist rides on the bike lane, a car on the road lane, a pedestrian walks."""
    lanes = {
        1: lane(1, line((0, 0), (40, 0)), exits=[3]),
        3: lane(3, line((40, 0), (80, 0))),
        2: lane(2, line((0, -2.5), (40, -2.5)), exits=[4], lane_type=LaneType.BIKE_LANE, speed_mps=0.0),
        4: lane(4, line((40, -2.5), (80, -2.5)), lane_type=LaneType.BIKE_LANE, speed_mps=0.0),
    }
    link(lanes)
    bike_path = np.vstack([lanes[2].polyline[:, :2], lanes[4].polyline[1:, :2]])
    xy_b, h_b = track_along(bike_path, 5.0, start_offset_m=1.0)
    car_path = np.vstack([lanes[1].polyline[:, :2], lanes[3].polyline[1:, :2]])
    xy_c, h_c = track_along(car_path, 9.0, start_offset_m=1.0)
    ped = np.column_stack([np.full(NUM_STEPS, 20.0), np.linspace(-6.0, 2.0, NUM_STEPS)])
    agents = [
        (ObjectType.CYCLIST, xy_b, h_b, 1.8, 0.8),
        (ObjectType.VEHICLE, xy_c, h_c, 4.5, 1.9),
        (ObjectType.PEDESTRIAN, ped, np.full(NUM_STEPS, np.pi / 2), 0.6, 0.6),
    ]
    return make_scenario("bike", lanes, agents)


def stop_sign_t() -> Scenario:
    """A T junction (arms 0 E, 1 N, 2 W of ``four_way_lanes`` without arm 3) where the north
    in-lane 11 has a stop sign: the junction becomes priority_stop."""
    lanes, in_xy, out_xy, turns = four_way_lanes()
    for tid in [t for (i, j), t in turns.items() if i == 3 or j == 3]:
        lanes.pop(tid)
    lanes.pop(13)
    lanes.pop(23)
    for l in lanes.values():
        l.exit_lanes = [e for e in l.exit_lanes if e in lanes]
    link(lanes)
    stops = {500: StopSign(500, [11], np.array([HALF_LANE_M * -1, 10.0, 0.0]))}
    return make_scenario("stopt", lanes, stop_signs=stops)


def broken_map() -> Scenario:
    """Lanes with NaN points, duplicated points, a single point, zero length and links to lane
    ids that do not exist, around a usable chain 1 -> 2."""
    l1 = line((0, 0), (30, 0))
    l1_dup = np.vstack([l1[:10], l1[9:10], l1[9:10], l1[10:]])  # duplicated points
    l1_nan = l1_dup.copy()
    l1_nan[5] = np.nan
    lanes = {
        1: lane(1, l1_nan, exits=[2, 999]),
        2: lane(2, line((30, 0), (60, 0)), exits=[5]),
        3: lane(3, np.array([[10.0, 10.0]]), exits=[1]),  # single point
        4: lane(4, np.array([[5.0, 5.0], [5.0, 5.0]])),  # zero length
        5: lane(5, line((60, 0), (70, 0)), exits=[]),
    }
    lanes[2].entry_lanes = [1, 777]
    lanes[5].entry_lanes = []  # one-sided link 2 -> 5
    lanes[1].entry_lanes = [3]
    return make_scenario("broken", lanes)
