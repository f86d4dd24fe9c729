"""``p4p-norelation``: P4P's physics-based trajectory generator on its own (docs/predictors.md,
"p4p-norelation").

Vehicles and cyclists: every lane route out of the agent's start lane (the one that best explains
its position, heading and last second of motion, ``SumoLaneGraph.start_lanes``) far
enough for 8 s at its current speed, driven at that constant speed; the agent joins its route
with a cubic Bezier from where it actually is. Routes are ranked by how well they agree with
where the agent is heading (its heading and yaw rate extrapolated 1 s ahead); with fewer than 6
routes, speed variants of the best routes fill the rest (multipliers 0.7, 1.3, 0.4, 1.6, in that
order). Pedestrians: constant speed with the heading turned by 0, +-10, +-20 deg, plus one at
half speed. Parked agents (slower than 0.3 m/s) stay where they are. An agent on no lane falls
back to the pedestrian rule's shape (constant speed, perturbed headings).

Every conflict these samples show is kept: with this predictor the planner yields to all.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from p4p_sumo.scenario import (STEP_S, ObjectType, StateColumn, normalize_angle, normalize_near_range_angles,
                               wrap_angle)
from p4p_sumo.kinematics import HEADING_LOOKAHEAD_M, Path, join_agents_routes_with_bezier
from p4p_sumo.sumo.lane_graph import LaneMatch, motion_headings
from p4p_sumo.predictors.base import Prediction, PredictionInput, Predictor
from p4p_sumo.trajectory import HORIZON_STEPS, HORIZON_TIMES_S, NUM_SAMPLES, TRAJ_DIM, TrajColumn

PARKED_SPEED_MPS = 0.3
FILL_SPEED_MULTIPLIERS = (0.7, 1.3, 0.4, 1.6)
PEDESTRIAN_TURNS_DEG = (0.0, 10.0, -10.0, 20.0, -20.0)
PEDESTRIAN_SLOW_FACTOR = 0.5
LANE_MATCH_DISTANCE_M = 3.0
#: A route is followed from a lane point this far ahead (at least), joined by a Bezier.
JOIN_AHEAD_S = 1.0
MIN_JOIN_AHEAD_M = 4.0
#: Every agent's sample probabilities: falling linearly from 2 to 1 over the ranks, normalised
#: (made once: the same two linspaces and division every step gave the same bits).
SAMPLE_PROBABILITIES = np.linspace(2.0, 1.0, NUM_SAMPLES) / np.linspace(2.0, 1.0, NUM_SAMPLES).sum()


def _straight(x, y, heading, speed) -> np.ndarray:
    """``(..., 80, TRAJ_DIM)``: straight on from ``(x, y)`` along ``heading`` at the constant
    ``speed`` (all broadcast to one shape ``(...)``: every parked agent and pedestrian sample of
    a step in one call)."""
    x, y, heading, speed = (np.asarray(v, dtype=np.float64)[..., None] for v in np.broadcast_arrays(x, y, heading, speed))
    out = np.empty(np.broadcast_shapes(x.shape, heading.shape)[:-1] + (HORIZON_STEPS, TRAJ_DIM))
    out[..., TrajColumn.X] = x + speed * HORIZON_TIMES_S * np.cos(heading)
    out[..., TrajColumn.Y] = y + speed * HORIZON_TIMES_S * np.sin(heading)
    out[..., TrajColumn.HEADING] = normalize_near_range_angles(heading)
    out[..., TrajColumn.SPEED] = speed
    return out


def _standing(state: np.ndarray) -> np.ndarray:
    """``(P, TRAJ_DIM)``: the one row that every step of ``_straight(x, y, heading, 0.0)`` is, of
    each of ``P`` agents' states ``(P, STATE_DIM)``: at speed 0 the displacement ``(0.0 * t) *
    cos(heading)`` is ``0.0 * cos(heading)`` at every (positive) time ``t``, so the same sums to
    the bit, made once per agent and broadcast over its samples and steps (building all 80 steps
    first and copying them to the K samples was a twelfth of the physics generator's time on a
    busy scene, two thirds of whose agents are parked)."""
    heading = state[:, StateColumn.HEADING]
    out = np.empty((len(state), TRAJ_DIM))
    out[:, TrajColumn.X] = state[:, StateColumn.X] + 0.0 * np.cos(heading)
    out[:, TrajColumn.Y] = state[:, StateColumn.Y] + 0.0 * np.sin(heading)
    out[:, TrajColumn.HEADING] = normalize_near_range_angles(heading)
    out[:, TrajColumn.SPEED] = 0.0
    return out


@dataclass(frozen=True)
class SampleRoutes:
    """An agent's samples as paths driven at constant speeds: sample k drives
    ``paths[path_of[k]]`` at ``speed_mps[k]`` (``(K,)`` each)."""

    paths: list[Path]
    path_of: np.ndarray  # (K,) int
    speed_mps: np.ndarray  # (K,) float


@dataclass
class _LaneRoutes:
    """An agent's routes along its lanes (``routes``, lane index chains) and their ``paths``,
    from its position ``xy`` ``(2,)``; ``join_s_m``: where each path is to be joined from the
    agent by a Bezier (None: it is on its lane's centre line, the paths are driven as they are)."""

    xy: np.ndarray
    routes: list[list[int]]
    paths: list[Path]
    join_s_m: list[float] | None


#: The pedestrian rule's heading turns (rad), made once: the same np.radians of the same numbers.
PEDESTRIAN_TURNS_RAD = np.radians(np.array(PEDESTRIAN_TURNS_DEG))


def _pedestrian_samples(speeds: np.ndarray, headings: np.ndarray) -> np.ndarray:
    """``(R, K, 2)``: the heading (rad) and speed (m/s) of each pedestrian-rule sample of each of
    ``R`` agents, to be driven straight on (``_straight``): the turned headings at the agent's
    speed, then its own heading at ``PEDESTRIAN_SLOW_FACTOR`` of it. For every such agent of a
    step at once (a few numpy calls per agent, ``np.r_``'s set-up among them, cost more than
    their arithmetic); elementwise, so each agent's the same bits as on its own."""
    speeds = np.asarray(speeds, dtype=np.float64)
    headings = np.asarray(headings, dtype=np.float64)
    turns = PEDESTRIAN_TURNS_RAD.size
    out = np.empty((speeds.size, turns + 1, 2))
    out[:, :turns, 0] = headings[:, None] + PEDESTRIAN_TURNS_RAD
    out[:, turns, 0] = headings
    out[:, :turns, 1] = speeds[:, None]
    out[:, turns, 1] = PEDESTRIAN_SLOW_FACTOR * speeds
    return out


def drive_paths(paths: list[Path], path_of: np.ndarray, speeds_mps: np.ndarray) -> np.ndarray:
    """``(S, 80, TRAJ_DIM)``: sample i drives ``paths[path_of[i]]`` at the constant speed
    ``speeds_mps[i]``, stopping (speed 0) at its end: ``trajectory_along(path,
    constant_speed_profile(v, L), where(s < L, v, 0))`` to the bit, for every sample of every agent
    of a step at once (``trajectories_along``).

    Each distinct (path, speed) is driven once, in path order, and copied to the samples that
    ask for it: an agent with one route asks for one of its speed variants twice, and in path
    order ``trajectories_along`` has no rows to reorder for its per-path lookups. The same
    elementwise work on the same numbers per row, so the same bits."""
    path_of = np.asarray(path_of, dtype=np.int64)
    speeds = np.asarray(speeds_mps, dtype=np.float64)
    # The speeds' bits, not their values, tell samples apart (-0.0 and 0.0 drive alike only in value).
    first_of: dict[tuple[int, int], int] = {}
    sample_of = [first_of.setdefault(key, len(first_of)) for key in zip(path_of.tolist(), speeds.view(np.int64).tolist())]
    distinct = sorted(first_of, key=lambda key: key[0])  # path order (stable: the order they came in)
    rank_of = {key: rank for rank, key in enumerate(distinct)}
    first_rank = [0] * len(distinct)
    for key, index in first_of.items():
        first_rank[index] = rank_of[key]
    rows = np.array([first_rank[i] for i in sample_of], dtype=np.int64)
    driven_path = np.array([key[0] for key in distinct], dtype=np.int64)
    speed = np.array([key[1] for key in distinct], dtype=np.int64).view(np.float64)[:, None]
    length_of = np.array([path.length_m for path in paths])[driven_path][:, None]
    s = np.minimum(speed * HORIZON_TIMES_S, length_of)  # constant_speed_profile
    driven = trajectories_along(paths, driven_path, s, np.where(s < length_of, speed, 0.0))
    return driven[rows] if len(distinct) < len(sample_of) or bool((rows[1:] < rows[:-1]).any()) else driven


def trajectories_along(paths: list[Path], path_of: np.ndarray, s_m: np.ndarray, speed_mps: np.ndarray,
                       wrap_heading: bool = True) -> np.ndarray:
    """``(S, T, TRAJ_DIM)``: row i is ``trajectory_along(paths[path_of[i]], s_m[i], speed_mps[i],
    wrap_heading=wrap_heading)`` to the bit (``s_m``, ``speed_mps`` ``(S, T)``; every path with a
    length), for many paths at once: per path only the lookups that need its own arrays
    (``np.interp``, ``np.searchsorted``) run, the rest is one elementwise pass (per-path calls of
    the whole chain were a third of the physics generator's time on a busy scene)."""
    path_of = np.asarray(path_of, dtype=np.int64)
    counts = np.bincount(path_of, minlength=len(paths))
    ends = np.cumsum(counts)
    length = np.array([path.length_m for path in paths])
    num_points = np.array([len(path.points) for path in paths])
    first_point = np.cumsum(num_points) - num_points
    length_of = length[path_of][:, None]
    s = np.asarray(s_m, dtype=np.float64)
    s_xy = np.minimum(np.maximum(s, 0.0), length_of)  # Path.xy_at's clip
    s_heading = np.minimum(s + HEADING_LOOKAHEAD_M, length_of)
    # The lookups per path need its samples side by side: in path order (the re-timing's rows
    # already are), their answers put back into the caller's; every other step is elementwise,
    # so it runs in the caller's order (no reordering of the samples, in or out).
    in_path_order = path_of.size < 2 or bool((path_of[1:] >= path_of[:-1]).all())
    order = None if in_path_order else np.argsort(path_of, kind="stable")
    # Both lookups of a path's samples (its vertex for the position, its segment for the
    # heading) in one search: the two arc lengths of each sample side by side.
    queries = np.stack([s_xy, s_heading], axis=1)  # (S, 2, T)
    if order is not None:
        queries = queries[order]
    found = np.empty(queries.shape, dtype=np.int64)
    for p, path in enumerate(paths):
        lo, hi = ends[p] - counts[p], ends[p]
        if lo == hi:
            continue
        if num_points[p] < 2 or not path.length_m > 0:
            raise ValueError("trajectories_along: every path needs a length (two points or more)")
        found[lo:hi] = path.s_m.searchsorted(queries[lo:hi], side="right")
    if order is not None:
        found[order] = found.copy()
    vertex, segment = found[:, 0], found[:, 1]
    points = np.concatenate([path.points for path in paths])
    px, py = np.ascontiguousarray(points[:, 0]), np.ascontiguousarray(points[:, 1])
    # Path.xy_at: np.interp's steps on all paths at once, from each point's vertex.
    first_of, last_of = first_point[path_of][:, None], num_points[path_of][:, None] - 1
    arc = np.concatenate([path.s_m for path in paths])
    vertex -= 1
    at_last = vertex == last_of
    vertex += first_of
    x, y = _interp_on_paths(s_xy, vertex, at_last, arc, px, py)
    # Path.heading_at: the direction of the segment holding each point, on all paths at once,
    # looked up in a table of every segment's direction (wrapped when asked: elementwise, so the
    # same bits as wrapping each point's), made once for the few hundred segments, not for each
    # of the thousands of points (the differences across two paths' boundary are never looked up).
    k = np.minimum(np.maximum(segment - 1, 0), last_of - 1) + first_of
    step = points[1:] - points[:-1]
    segment_heading = np.arctan2(step[:, 1], step[:, 0])
    if wrap_heading:
        segment_heading = normalize_near_range_angles(segment_heading)
    out = np.empty(s.shape + (TRAJ_DIM,))
    out[..., TrajColumn.X] = x
    out[..., TrajColumn.Y] = y
    out[..., TrajColumn.HEADING] = np.take(segment_heading, k)
    out[..., TrajColumn.SPEED] = speed_mps
    return out


def route_lane_paths(graph, routes: list[list[int]], start_s_m: float) -> list[tuple[list[int], Path]]:
    """``(route, path)`` of each of ``routes`` (``graph.routes_from`` of one position) whose
    polyline from ``start_s_m`` on is at least 0.5 m long (a shorter one has no direction to
    follow), in their order (``route_lane_paths_many`` of one position)."""
    return route_lane_paths_many(graph, [(routes, start_s_m)])[0]


def route_lane_paths_many(graph, starts: list[tuple[list[int], float]]) -> list[list[tuple[list[int], Path]]]:
    """``route_lane_paths(graph, routes, start_s_m)`` of each ``(routes, start_s_m)`` (every
    agent of a step), to the bit: the routes' kept polylines (``graph.route_tails``) laid side by
    side in zero-padded rows, their start points and first segments set in one go, and every
    route's arc lengths from one ``np.add.accumulate`` along the rows, each path's arrays views
    of its row (per route, copying and measuring its polyline was a sixth of the physics
    generator's time on a busy scene). An accumulate is a running sum along each row whatever
    the rows beside it, so each row's the same sums as ``_arc_lengths`` of the route alone. A
    start that ``route_tails`` cannot cut, and a route with a repeated point, take the
    per-route path (``measured_route_polylines``)."""
    out: list[list[tuple[list[int], Path | None]]] = []
    tails: list[np.ndarray] = []
    segments: list[np.ndarray] = []
    heads: list[tuple[float, float, float]] = []  # per batched route: start x, y, first segment
    slots: list[tuple[int, int]] = []  # per batched route: (position, route) in ``out``
    for routes, start_s_m in starts:
        parts = graph.route_tails(routes, start_s_m)
        if parts is None:
            out.append(_measured_lane_paths(routes, graph.measured_route_polylines(routes, start_s_m)))
            continue
        (sx, sy), segment_0, kept = parts
        mine: list[tuple[list[int], Path | None]] = []
        for route, (tail, segment) in zip(routes, kept):
            if segment is None or not segment_0 > 1e-6:  # a point to drop: measured on its own
                poly = tail.copy()
                poly[0] = sx, sy
                mine.extend(_measured_lane_paths([route], [graph.measured_polyline(poly)]))
                continue
            slots.append((len(out), len(mine)))
            mine.append((route, None))
            tails.append(tail)
            segments.append(segment)
            heads.append((sx, sy, segment_0))
        out.append(mine)
    if tails:
        num_points = np.array([len(tail) for tail in tails])
        width = int(num_points.max())
        points = np.zeros((len(tails), width, 2))
        points[np.arange(width) < num_points[:, None]] = np.concatenate(tails)
        head = np.array(heads)
        points[:, 0] = head[:, :2]
        gaps = np.zeros((len(tails), width - 1))
        gaps[np.arange(width - 1) < num_points[:, None] - 1] = np.concatenate(segments)
        gaps[:, 0] = head[:, 2]
        arc = np.empty((len(tails), width))
        arc[:, 0] = 0.0
        np.add.accumulate(gaps, axis=1, out=arc[:, 1:])
        limits = np.full((len(tails), width), 1.0)
        for row, ((at, index), n, length) in enumerate(zip(slots, num_points.tolist(), arc[np.arange(len(tails)), num_points - 1].tolist())):
            route = out[at][index][0]
            out[at][index] = (route, None if length < 0.5 else Path(points[row, :n], arc[row, :n], limits[row, :n]))
    return [[(route, path) for route, path in mine if path is not None] for mine in out]


def _measured_lane_paths(routes: list[list[int]], measured: list[tuple[np.ndarray, np.ndarray | None]]
                         ) -> list[tuple[list[int], Path | None]]:
    """``(route, path)`` of each route's ``measured_route_polylines`` entry, the path None where
    it is shorter than 0.5 m."""
    paths = (Path.from_points(polyline, 1.0) if segment is None else Path.from_measured_points(polyline, segment, 1.0)
             for polyline, segment in measured)
    return [(route, None if path.length_m < 0.5 else path) for route, path in zip(routes, paths)]


def _headings_at(path: Path, s_m: tuple[float, ...]) -> list[float]:
    """``path.heading_at(np.array(s_m)).tolist()`` of a path of two points or more
    (``_headings_at_many`` of one path)."""
    return _headings_at_many([path], [s_m])[0]


def _headings_at_many(paths: list[Path], s_m: list[tuple[float, ...]]) -> list[list[float]]:
    """``path.heading_at(np.array(s)).tolist()`` of each path (two points or more) and its arc
    lengths ``s``: the direction (``arctan2``: elementwise, the same bits in any batch) of the
    segment holding each arc length, the first segment's before the path and the last one's at
    its end, worked out for those segments alone, from their differences in plain floats, with
    one ``arctan2`` for all paths. The ranking asks two headings of each route path of every
    agent, new every step (the start moves), where ``heading_at`` made the path's whole table of
    segment headings for them (a tenth of the per-agent route work's time), and one call per path was most
    of the rest."""
    dx: list[float] = []
    dy: list[float] = []
    for path, s in zip(paths, s_m):
        last = len(path.points) - 2
        points = path.points
        for vertices in path.s_m.searchsorted(s, side="right").tolist():
            k = min(max(vertices - 1, 0), last)
            (x0, y0), (x1, y1) = points[k:k + 2].tolist()
            dx.append(x1 - x0)
            dy.append(y1 - y0)
    headings = np.arctan2(np.array(dy), np.array(dx)).tolist()
    out = []
    at = 0
    for s in s_m:
        out.append(headings[at:at + len(s)])
        at += len(s)
    return out


def _interp_on_paths(s_m: np.ndarray, vertex: np.ndarray, at_last: np.ndarray, arc_m: np.ndarray,
                     *values: np.ndarray) -> list[np.ndarray]:
    """``np.interp(s_m, path.s_m, path_values)`` of each element on its own path, to the bit (the
    steps of numpy's own loop, elementwise), for each of ``values`` (the x and the y of the
    vertices): ``vertex`` is the index, in the concatenated vertex arrays ``arc_m`` / ``values``,
    of the path's last vertex at or before ``s_m`` (0 <= s_m <= the path's length), ``at_last``
    whether that is the path's last vertex.

    What depends on the arc lengths alone (the segment's ends and length, which elements sit on
    a vertex) is worked out once for all of ``values``, and numpy's NaN fallback (from the
    segment's other end) only for the elements that need it: a NaN off a vertex. An element on a
    vertex takes the vertex's value, and an unknown ``s_m`` stays NaN, whatever the slope gave
    (the samples held at their path's end are all 0/0 there). The same operations on the same
    numbers wherever they decide the answer, so the same bits as ``np.interp``."""
    after = np.where(at_last, vertex, vertex + 1)
    s0, s1 = np.take(arc_m, vertex), np.take(arc_m, after)
    on_vertex = at_last | (s0 == s_m)
    unknown = np.isnan(s_m)
    any_unknown = bool(unknown.any())
    out = []
    with np.errstate(all="ignore"):
        segment_m = s1 - s0
        from_s0 = s_m - s0
        for column in values:
            f0, f1 = np.take(column, vertex), np.take(column, after)
            slope = f1 - f0
            slope /= segment_m
            at = slope * from_s0
            at += f0
            redo = np.flatnonzero(np.isnan(at) & ~on_vertex)
            if redo.size:  # numpy's fallback: from the segment's other end
                start, end = np.take(f0, redo), np.take(f1, redo)  # flat indices, as np.put's
                again = np.take(slope, redo) * (np.take(s_m, redo) - np.take(s1, redo)) + end
                np.put(at, redo, np.where(np.isnan(again) & (start == end), start, again))
            np.copyto(at, f0, where=on_vertex)
            if any_unknown:
                np.copyto(at, s_m, where=unknown)
            out.append(at)
    return out


def _yaw_rates(history: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Mean yaw rate (rad/s) of each agent ``(N, T, STATE_DIM)`` / ``(N, T)`` over the valid part
    of its last 0.5 s (0 with fewer than two valid steps there), all agents at once (per agent,
    a dozen small numpy calls were a tenth of the generator's time)."""
    window = np.asarray(valid[:, -6:], dtype=bool)
    n, w = window.shape
    first = np.argmax(window, axis=1)
    last = w - 1 - np.argmax(window[:, ::-1], axis=1)
    heading = history[:, -6:, StateColumn.HEADING]
    rows = np.arange(n)
    dh = normalize_angle(heading[rows, last] - heading[rows, first])
    moved = window.sum(axis=1) >= 2
    return np.where(moved, dh / (np.where(moved, last - first, 1) * STEP_S), 0.0)


class PhysicsPredictor(Predictor):
    name = "p4p-norelation"

    # -- per agent: the lane routes (``_predicted`` runs these for all agents at once) -------
    def _start_routes(self, start: LaneMatch, speed: float) -> list[list[int]]:
        """The lane chains out of the agent's start lane ``start`` long enough for its horizon
        and the join ahead."""
        reach_m = speed * HORIZON_STEPS * STEP_S + 5.0
        join_ahead = max(MIN_JOIN_AHEAD_M, speed * JOIN_AHEAD_S)
        return self.context.lane_graph.routes_from(start.lane, start.s_m, reach_m + join_ahead, max_routes=12)

    @staticmethod
    def _routes_along_lanes(xy: np.ndarray, start: LaneMatch, speed: float,
                            kept: list[tuple[list[int], Path]]) -> _LaneRoutes:
        """The agent's routes along its lanes, not yet joined from where it is (``_predicted``
        joins every agent's at once), from its start lane and its kept ``(route, path)``
        (``route_lane_paths_many`` of its ``_start_routes``)."""
        lane_paths = [lane_path for _, lane_path in kept]
        join_s = None
        if start.distance_m > 0.2 or start.heading_error_rad > 0.05:  # off the lane centre: joined by a curve
            join_ahead = max(MIN_JOIN_AHEAD_M, speed * JOIN_AHEAD_S)
            join_s = [min(join_ahead, p.length_m) for p in lane_paths]
        return _LaneRoutes(xy, [route for route, _ in kept], lane_paths, join_s)

    @staticmethod
    def _ranking_probes(routes: _LaneRoutes, speed: float) -> list[tuple[float, float]]:
        """Per path, the arc lengths whose headings the ranking compares: 1 s and 3 s ahead."""
        probe_s = max(speed * 1.0, 2.0)
        return [(min(probe_s, path.length_m), min(3 * probe_s, path.length_m)) for path in routes.paths]

    def _ranked(self, routes: _LaneRoutes, speed: float, heading: float, yaw_rate: float,
                probe_headings: list[list[float]] | None = None) -> SampleRoutes | None:
        """The agent's (joined) routes ranked, as its samples (``drive_paths`` drives them).
        ``probe_headings``: ``_headings_at`` of each path at its ``_ranking_probes`` when
        already made (``_headings_at_many`` for all agents at once)."""
        graph = self.context.lane_graph
        # Where the agent is heading in 1 s, from its yaw rate: the ranking reference.
        expected = heading + yaw_rate * 1.0
        if probe_headings is None:
            probe_headings = _headings_at_many(routes.paths, self._ranking_probes(routes, speed))
        ranked = []
        for route, path, (along, far) in zip(routes.routes, routes.paths, probe_headings):
            # The path's heading 1 s and 3 s ahead, against the expected one.
            off_along, off_far = wrap_angle(along - expected), wrap_angle(far - expected - yaw_rate * 2.0)
            score = abs(off_along) + 0.5 * abs(off_far)
            ranked.append((score, graph.lane_ids[route[-1]], path))
        if not ranked:
            return None
        ranked.sort(key=lambda r: (r[0], r[1]))
        paths = [r[2] for r in ranked[:NUM_SAMPLES]]
        # Sample k < len(paths) drives path k at the agent's speed; the rest fill up with speed
        # variants: fill j drives path (j // 4) % len(paths) at FILL_SPEED_MULTIPLIERS[j % 4].
        path_of = list(range(len(paths)))
        speed_of = [speed] * len(paths)
        for fill in range(NUM_SAMPLES - len(paths)):
            path_of.append((fill // len(FILL_SPEED_MULTIPLIERS)) % len(paths))
            speed_of.append(speed * FILL_SPEED_MULTIPLIERS[fill % len(FILL_SPEED_MULTIPLIERS)])
        return SampleRoutes(paths, np.array(path_of), np.array(speed_of))

    def compute_predicted_trajectories(self, observation: PredictionInput) -> Prediction:
        return self._predicted(observation)

    def _predicted(self, observation: PredictionInput, top_only: np.ndarray | None = None) -> Prediction:
        """The prediction; ``top_only`` ``(N,)`` bool (rows of ``predicted_indices``): rows whose
        samples 1..K-1 the caller replaces (the start-up generator's agents pulling away), NaN
        there (so a row the caller missed fails ``Prediction.validate``): of an agent on its
        lanes only the top-1 sample is driven (driving the
        others was a sixth of the start-up generator's driving on a busy scene)."""
        idx = observation.predicted_indices
        out = np.empty((idx.size, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM))
        now = observation.history[idx, -1]
        speeds = np.hypot(now[:, StateColumn.VX], now[:, StateColumn.VY])
        # The moving vehicles and cyclists: started on their lanes.
        kinds = observation.object_types[idx]
        on_lane_kind = (kinds == ObjectType.VEHICLE) | (kinds == ObjectType.CYCLIST)  # np.isin's answer, without its set-up
        on_lanes = (speeds >= PARKED_SPEED_MPS) & on_lane_kind
        # Yaw rates and motion headings of every agent predicted, in one pass each.
        yaw_rates = _yaw_rates(observation.history[idx], observation.history_valid[idx]).tolist()
        moving_headings = motion_headings(observation.history[idx], observation.history_valid[idx])
        # Parked agents (a third to two thirds of a busy scene's): one sample each, standing,
        # copied to all K (the same values the K identical samples would get).
        parked = speeds < PARKED_SPEED_MPS
        if parked.any():
            out[parked] = _standing(now[parked])[:, None, None, :]
        straight_rows: list[int] = []
        driven_rows: list[int] = []  # all K samples driven
        top_rows: list[int] = []  # the top-1 sample driven (``top_only``)
        top_only = top_only.tolist() if top_only is not None else [False] * idx.size
        paths: list[Path] = []
        path_of: list[np.ndarray] = []
        speed_of: list[np.ndarray] = []
        top_path_of: list[int] = []
        top_speed: list[float] = []
        # Every moving vehicle's and cyclist's lane routes, then all their Bezier joins in one
        # build (``join_agents_routes_with_bezier``), then each agent's ranking.
        moving = np.flatnonzero(~parked).tolist()
        speed_list, heading_list = speeds.tolist(), now[:, StateColumn.HEADING].tolist()
        # Every moving vehicle's and cyclist's best start lane in one batch of GEOS calls, then
        # all their routes' lane paths in one build (``route_lane_paths_many``).
        lane_rows = np.flatnonzero(on_lanes).tolist()
        starts = dict(zip(lane_rows, self.context.lane_graph.best_start_lane_many(
            now[on_lanes][:, [StateColumn.X, StateColumn.Y]], now[on_lanes, StateColumn.HEADING],
            [moving_headings[row] for row in lane_rows], max_distance_m=LANE_MATCH_DISTANCE_M))) if lane_rows else {}
        started = [row for row in lane_rows if starts[row] is not None]
        kept = route_lane_paths_many(self.context.lane_graph, [
            (self._start_routes(starts[row], speed_list[row]), starts[row].s_m) for row in started])
        now_xy = now[:, [StateColumn.X, StateColumn.Y]]
        lane_routes: dict[int, _LaneRoutes] = {
            row: self._routes_along_lanes(now_xy[row], starts[row], speed_list[row], row_kept)
            for row, row_kept in zip(started, kept)}
        to_join = [row for row, routes in lane_routes.items() if routes.join_s_m is not None]
        if to_join:
            joined = join_agents_routes_with_bezier(
                np.array([lane_routes[row].xy for row in to_join]), [heading_list[row] for row in to_join],
                [lane_routes[row].paths for row in to_join], [lane_routes[row].join_s_m for row in to_join])
            for row, row_paths in zip(to_join, joined):
                lane_routes[row].paths = row_paths
        # The ranking's headings of every agent's paths, in one pass.
        probes = {row: self._ranking_probes(routes, speed_list[row]) for row, routes in lane_routes.items()}
        headings = iter(_headings_at_many([path for routes in lane_routes.values() for path in routes.paths],
                                          [pair for pairs in probes.values() for pair in pairs]))
        probe_headings = {row: [next(headings) for _ in pairs] for row, pairs in probes.items()}
        for row in moving:
            speed, heading = speed_list[row], heading_list[row]
            routes = None
            if row in lane_routes:
                routes = self._ranked(lane_routes[row], speed, heading, yaw_rates[row], probe_headings[row])
            if routes is None:
                straight_rows.append(row)
                continue
            # Driven below, all agents' routes at once.
            if top_only[row]:
                top_rows.append(row)
                top_path_of.append(int(routes.path_of[0]) + len(paths))
                top_speed.append(float(routes.speed_mps[0]))
            else:
                driven_rows.append(row)
                path_of.append(routes.path_of + len(paths))
                speed_of.append(routes.speed_mps)
            paths.extend(routes.paths)
        if straight_rows:  # pedestrians and agents on no lane, all at once
            rows = np.array(straight_rows)
            hv = _pedestrian_samples(speeds[rows], now[rows, StateColumn.HEADING])  # (R, K, 2)
            xy = now[rows][:, None, [StateColumn.X, StateColumn.Y]]
            out[rows] = _straight(xy[..., 0], xy[..., 1], hv[..., 0], hv[..., 1])
        if paths:
            samples = drive_paths(paths, np.concatenate(path_of + [np.array(top_path_of, dtype=np.int64)]),
                                  np.concatenate(speed_of + [np.array(top_speed)]))
            full = len(driven_rows) * NUM_SAMPLES
            out[driven_rows] = samples[:full].reshape(len(driven_rows), NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM)
            out[top_rows, 0] = samples[full:]
            out[top_rows, 1:] = np.nan  # the caller's to fill: NaN, not leftover memory, if it did not
        probs = np.tile(SAMPLE_PROBABILITIES, (idx.size, 1))
        return Prediction(observation.agent_ids[idx].copy(), out, probs)
