"""The SUMO lane graph as arrays: lane shapes, lengths, speed limits and successor lanes.

Why its own module: the planner (ego routes), the physics-based predictor (every successor route
of an agent) and the reactive agents all ask the same two questions, "which lane is this box on,
heading-compatible?" and "which lane sequences lead on from here for d metres?". Internal
(junction) lanes are part of the graph, so a route is a chain of lanes a vehicle really drives,
and the polyline of a route is the concatenation of its lanes' shapes (which the converter made
the WOMD polylines).

The net is read with sumolib once per run; the nearest-lane query uses a shapely STRtree.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import shapely
import sumolib

from p4p_sumo.kinematics import interp_xy_floats
from p4p_sumo.scenario import STEP_S, StateColumn, wrap_angle

#: Ranking lanes for a box: a heading error costs this many metres of lateral distance per rad.
HEADING_PENALTY_M_PER_RAD = 2.0
#: Start lanes whose score is within this of the best explain the agent equally well
#: (overlapping junction lanes, the two lanes of a diverge); only among those may the goal decide.
EQUALLY_GOOD_M = 0.5
#: The last second of motion gives a direction of travel once the agent moved this far in it.
MOTION_MIN_M = 1.0


@dataclass(frozen=True)
class LaneMatch:
    """A box position projected on a lane: lane index, arc length ``s_m``, lateral distance."""

    lane: int
    s_m: float
    distance_m: float
    heading_error_rad: float


#: SUMO link states of a red signal: red, red-yellow (``u``).
RED_LINK_STATES = frozenset("rRu")


class SumoLaneGraph:
    """Lanes of a SUMO network, indexed 0..N-1 (``lane_ids[i]`` is the SUMO lane id)."""

    def __init__(self, net: sumolib.net.Net):
        lanes = [lane for edge in net.getEdges(withInternal=True) for lane in edge.getLanes()]
        lanes.sort(key=lambda lane: lane.getID())  # a stable order: determinism
        self.lane_ids: list[str] = [lane.getID() for lane in lanes]
        self.index: dict[str, int] = {lid: i for i, lid in enumerate(self.lane_ids)}
        self.edge_ids: list[str] = [lane.getEdge().getID() for lane in lanes]
        self.is_internal = np.array([lane.getEdge().getFunction() == "internal" for lane in lanes])
        self.speed_limit_mps = np.array([lane.getSpeed() for lane in lanes], dtype=np.float64)
        self.width_m = np.array([lane.getWidth() for lane in lanes], dtype=np.float64)
        self.shapes: list[np.ndarray] = [np.asarray(lane.getShape(), dtype=np.float64)[:, :2] for lane in lanes]
        self.cum_length: list[np.ndarray] = []
        for shape in self.shapes:
            seg = np.hypot(*np.diff(shape, axis=0).T) if len(shape) > 1 else np.zeros(0)
            self.cum_length.append(np.concatenate([[0.0], np.cumsum(seg)]))
        self.length_m = np.array([c[-1] for c in self.cum_length])
        self._cum_list: list[list[float]] = [c.tolist() for c in self.cum_length]
        self._segment_heading: list[list[float]] = [
            np.arctan2(d[:, 1], d[:, 0]).tolist() for d in (np.diff(shape, axis=0) for shape in self.shapes)]
        self.successors: list[list[int]] = []
        #: Signal of the junction link a lane starts: internal lane index -> (tls id, link index).
        self.link_signal: dict[int, tuple[str, int]] = {}
        #: Junction links behind a stop sign (SUMO link state 's' or all-way stop 'w').
        self.stop_links: set[int] = set()
        #: SUMO's link state of each junction link (internal lane index -> 'M' major, 'm' minor,
        #: 's' stop, 'w' all-way stop, '=' equal, 'o' / 'O' signal off or uncontrolled, ...);
        #: a signalised link's right of way is its signal state at the step instead.
        self.link_state: dict[int, str] = {}
        #: The internal lane that starts each junction link, for every internal lane of it (a
        #: left turn's wait position inside the junction is a second internal lane), and each
        #: link's connection (its junction request: whom it must give way to).
        self.link_start: dict[int, int] = {}
        self._link_connection: dict[int, sumolib.net.connection.Connection] = {}
        self._waits: dict[tuple[int, int], bool] = {}  # (link, other) -> _waits_in_request
        for lane in lanes:
            nxt = []
            for conn in lane.getOutgoing():
                via = conn.getViaLaneID()
                target = via if via else conn.getToLane().getID()
                if via and via in self.index:
                    from_internal = lane.getEdge().getFunction() == "internal"
                    start = self.link_start.get(self.index[lane.getID()], self.index[lane.getID()]) if from_internal \
                        else self.index[via]
                    self.link_start[self.index[via]] = start
                    if not from_internal:
                        self._link_connection[self.index[via]] = conn
                if conn.getTLSID() and target in self.index:
                    self.link_signal[self.index[target]] = (conn.getTLSID(), int(conn.getTLLinkIndex()))
                if conn.getState() in ("s", "w") and via and target in self.index:
                    self.stop_links.add(self.index[target])
                if via and target in self.index:
                    self.link_state[self.index[target]] = conn.getState()
                if target in self.index and self.index[target] not in nxt:
                    nxt.append(self.index[target])
            self.successors.append(sorted(nxt, key=lambda i: self.lane_ids[i]))
        self._lines = [shapely.LineString(s) if len(s) > 1 else shapely.Point(s[0]) for s in self.shapes]
        self._tree = shapely.STRtree(self._lines)
        #: route (lane tuple) -> its points after the first lane (``_route_rest``).
        self._rest_cache: dict[tuple[int, ...], tuple[tuple[float, float], np.ndarray]] = {}
        self._tail_cache: dict[tuple[tuple[int, ...], int], tuple[np.ndarray, np.ndarray | None]] = {}
        #: The same geometries as an array (vectorised GEOS calls: the same functions the
        #: geometries' methods call, one call for all candidates of a match).
        self._line_array = np.array(self._lines, dtype=object)
        self._is_line = np.array([isinstance(line, shapely.LineString) for line in self._lines], dtype=bool)

    @classmethod
    def from_net_file(cls, path: str | Path) -> "SumoLaneGraph":
        return cls(sumolib.net.readNet(str(path), withInternal=True))

    def __len__(self) -> int:
        return len(self.lane_ids)

    # -- positions on lanes ------------------------------------------------------------------
    def heading_at(self, lane: int, s_m: float) -> float:
        """Direction of lane ``lane`` at arc length ``s_m`` (rad, CCW from +x): that of the
        segment holding ``s_m`` (the first or last one beyond the lane's ends). The segments'
        directions are worked out once, and the segment found by bisection on a list: matching
        a hundred agents asks this for every candidate lane of each, every step."""
        headings = self._segment_heading[lane]
        if not headings:
            return 0.0
        k = min(max(bisect.bisect_right(self._cum_list[lane], s_m) - 1, 0), len(headings) - 1)
        return headings[k]

    def point_at(self, lane: int, s_m: float) -> np.ndarray:
        shape, cum = self.shapes[lane], self.cum_length[lane]
        return np.array([np.interp(s_m, cum, shape[:, 0]), np.interp(s_m, cum, shape[:, 1])])

    def match(
        self,
        xy: np.ndarray,
        heading_rad: float,
        max_distance_m: float = 3.0,
        max_heading_error_rad: float = np.pi / 3,
        allow_internal: bool = True,
    ) -> list[LaneMatch]:
        """Heading-compatible lanes within ``max_distance_m`` of ``xy``, best first.

        Ranked by lateral distance plus a heading penalty (2 m per rad), so on overlapping
        junction lanes the one pointing the agent's way wins.
        """
        point = shapely.Point(float(xy[0]), float(xy[1]))
        candidates = self._tree.query(point, predicate="dwithin", distance=max_distance_m)
        if not allow_internal:
            candidates = candidates[~np.asarray(self.is_internal, dtype=bool)[candidates]]
        lines = self._line_array[candidates]
        along = np.zeros(candidates.size)
        on_line = self._is_line[candidates]
        along[on_line] = shapely.line_locate_point(lines[on_line], point)
        dist = shapely.distance(lines, point)
        return self._ranked_matches(candidates, along, dist, heading_rad, max_heading_error_rad)

    def _ranked_matches(self, candidates: np.ndarray, along: np.ndarray, dist: np.ndarray, heading_rad: float,
                        max_heading_error_rad: float) -> list[LaneMatch]:
        """``match``'s answer from the candidate lanes, their arc lengths and distances."""
        out = []
        for i, s, d in zip(candidates.tolist(), along.tolist(), dist.tolist()):
            err = abs(wrap_angle(heading_rad - self.heading_at(i, s)))
            if err <= max_heading_error_rad:
                out.append(LaneMatch(i, s, d, err))
        out.sort(key=lambda m: (m.distance_m + 2.0 * m.heading_error_rad, self.lane_ids[m.lane]))
        return out

    def match_many(self, xy: np.ndarray, heading_rad: np.ndarray, max_distance_m: float = 3.0,
                   max_heading_error_rad: float = np.pi / 3) -> list[list[LaneMatch]]:
        """``match`` of each of ``(n, 2)`` positions with its heading, internal lanes allowed:
        the same answers, with one tree query and one GEOS call of each kind for all of them (a
        predictor matches a hundred agents a step)."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        points = shapely.points(xy)
        which, candidates = self._tree.query(points, predicate="dwithin", distance=max_distance_m)
        order = np.argsort(which, kind="stable")  # grouped by point (a match's order is its own sort)
        which, candidates = which[order], candidates[order]
        lines = self._line_array[candidates]
        along = np.zeros(candidates.size)
        on_line = self._is_line[candidates]
        along[on_line] = shapely.line_locate_point(lines[on_line], points[which[on_line]])
        dist = shapely.distance(lines, points[which])
        bounds = np.searchsorted(which, np.arange(len(xy) + 1))
        return [self._ranked_matches(candidates[lo:hi], along[lo:hi], dist[lo:hi], float(h), max_heading_error_rad)
                for lo, hi, h in zip(bounds[:-1], bounds[1:], np.asarray(heading_rad, dtype=np.float64).tolist())]

    def start_lanes(self, xy: np.ndarray, heading_rad: float, motion_heading_rad: float | None = None,
                    max_distance_m: float = 4.0) -> list[LaneMatch]:
        """The lanes that best explain an agent's logged state, best first: every heading-
        compatible lane within ``max_distance_m`` scored by lateral distance plus the heading
        penalty (both for the logged heading and, when known, for the direction of its last
        second of motion), and only those within ``EQUALLY_GOOD_M`` of the best kept.

        Why not let the goal choose among all nearby lanes: arc lengths to the goal measured from
        different lanes are not comparable, so a neighbour lane 2-4 m away at 40 deg won the
        choice and the agent jumped sideways at its first step (issue 15). The goal may only
        break ties between lanes that explain the agent equally well.
        """
        return self.best_start_lanes(self.match(xy, heading_rad, max_distance_m=max_distance_m), motion_heading_rad)

    def best_start_lanes(self, matches: list[LaneMatch], motion_heading_rad: float | None = None) -> list[LaneMatch]:
        """``start_lanes`` from the agent's ``match`` list (as ``match_many`` gives it)."""
        if not matches:
            return []

        def score(m: LaneMatch) -> float:
            value = m.distance_m + HEADING_PENALTY_M_PER_RAD * m.heading_error_rad
            if motion_heading_rad is not None:
                motion_err = abs(wrap_angle(motion_heading_rad - self.heading_at(m.lane, m.s_m)))
                value += HEADING_PENALTY_M_PER_RAD * motion_err
            return value

        scored = sorted(((score(m), self.lane_ids[m.lane], m) for m in matches), key=lambda t: (t[0], t[1]))
        best = scored[0][0]
        return [m for value, _, m in scored if value <= best + EQUALLY_GOOD_M]

    def best_start_lane_many(self, xy: np.ndarray, heading_rad: np.ndarray, motion_heading_rad: list[float | None],
                             max_distance_m: float = 3.0, max_heading_error_rad: float = np.pi / 3
                             ) -> list[LaneMatch | None]:
        """``best_start_lanes(match_many(xy, heading_rad, ...)[i], motion_heading_rad[i])[0]`` of
        each of ``(n, 2)`` positions (None where no lane matches), to the bit, without making
        every candidate's ``LaneMatch`` or sorting twice: the physics generator starts each agent
        on its best start lane alone, and the per-candidate objects, heading lookups and sorts
        were a sixth of its time on a busy scene. The candidates' headings, errors and scores are
        the same IEEE operations elementwise (``_lane_headings``; numpy's ``mod`` is Python's
        float ``%``), and the least (score, lane) is the sorts' first (lane order is lane id
        order); a point whose scores hold a NaN (no order to sort by) takes the per-match path."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        out: list[LaneMatch | None] = [None] * len(xy)
        if not len(xy):
            return out
        points = shapely.points(xy)
        which, candidates = self._tree.query(points, predicate="dwithin", distance=max_distance_m)
        lines = self._line_array[candidates]
        along = np.zeros(candidates.size)
        on_line = self._is_line[candidates]
        along[on_line] = shapely.line_locate_point(lines[on_line], points[which[on_line]])
        dist = shapely.distance(lines, points[which])
        lane_heading = self._lane_headings(candidates, along)
        headings = np.asarray(heading_rad, dtype=np.float64).reshape(-1)
        motion = np.array([np.nan if m is None else m for m in motion_heading_rad], dtype=np.float64)
        err = np.abs(np.mod(headings[which] - lane_heading + math.pi, 2.0 * math.pi) - math.pi)
        keep = err <= max_heading_error_rad
        value = dist + HEADING_PENALTY_M_PER_RAD * err
        has_motion = np.array([m is not None for m in motion_heading_rad], dtype=bool)[which]
        motion_err = np.abs(np.mod(motion[which] - lane_heading + math.pi, 2.0 * math.pi) - math.pi)
        value = np.where(has_motion, value + HEADING_PENALTY_M_PER_RAD * motion_err, value)
        all_which, all_candidates, all_along, all_dist = which, candidates, along, dist
        which, candidates, along, dist, err, value = (a[keep] for a in (which, candidates, along, dist, err, value))
        order = np.lexsort((candidates, value, which))  # by point, then score, then lane (id order)
        sorted_which = which[order]
        first = order[np.flatnonzero(np.concatenate([[True], sorted_which[1:] != sorted_which[:-1]]))] if order.size else order
        unordered = set(which[np.isnan(value)].tolist())
        for n, lane, s, d, e in zip(which[first].tolist(), candidates[first].tolist(), along[first].tolist(),
                                    dist[first].tolist(), err[first].tolist()):
            if n in unordered:  # the per-match path, candidates in match_many's order
                mine = all_which == n
                matches = self._ranked_matches(all_candidates[mine], all_along[mine], all_dist[mine],
                                               float(headings[n]), max_heading_error_rad)
                best = self.best_start_lanes(matches, motion_heading_rad[n])
                out[n] = best[0] if best else None
            else:
                out[n] = LaneMatch(lane, s, d, e)
        return out

    def _lane_headings(self, lanes: np.ndarray, s_m: np.ndarray) -> np.ndarray:
        """``heading_at(lanes[i], s_m[i])`` of each element, to the bit: ``bisect_right`` on each
        lane's cumulative lengths as one vectorised bisection over all of them (the same
        comparisons, so the same segment, NaN included: it runs to the end), then the segment's
        direction from the same table."""
        flat_cum, first_cum, num_cum, flat_heading, first_heading, num_heading = self._heading_tables
        lanes = np.asarray(lanes, dtype=np.int64)
        s = np.asarray(s_m, dtype=np.float64)
        lo = first_cum[lanes]
        hi = lo + num_cum[lanes]
        base = lo
        for _ in range(self._heading_bisection_steps):  # enough to close every lane's interval
            mid = (lo + hi) // 2  # at most hi: the tables end on a spare entry
            left = s < flat_cum[mid]
            hi = np.where(left, mid, hi)
            lo = np.minimum(np.where(left, lo, mid + 1), hi)  # a closed interval stays closed
        segments = num_heading[lanes]
        k = np.minimum(np.maximum(lo - base - 1, 0), segments - 1)
        return np.where(segments > 0, flat_heading[np.maximum(first_heading[lanes] + k, 0)], 0.0)

    @cached_property
    def _heading_tables(self) -> tuple[np.ndarray, ...]:
        """Every lane's cumulative lengths and segment directions (``_cum_list``,
        ``_segment_heading``) concatenated, with each lane's first index and count in them."""
        num_cum = np.array([len(c) for c in self._cum_list], dtype=np.int64)
        num_heading = np.array([len(h) for h in self._segment_heading], dtype=np.int64)
        flat_cum = np.array([v for c in self._cum_list for v in c] + [0.0], dtype=np.float64)
        flat_heading = np.array([v for h in self._segment_heading for v in h] + [0.0], dtype=np.float64)
        return (flat_cum, np.cumsum(num_cum) - num_cum, num_cum,
                flat_heading, np.cumsum(num_heading) - num_heading, num_heading)

    @cached_property
    def _heading_bisection_steps(self) -> int:
        """The halvings that close a bisection over the longest lane's cumulative lengths."""
        return int(max((len(c) for c in self._cum_list), default=0)).bit_length()

    # -- routes ------------------------------------------------------------------------------
    def routes_from(self, lane: int, s_m: float, distance_m: float, max_routes: int = 64) -> list[list[int]]:
        """Every lane sequence starting on ``lane`` at ``s_m`` that covers ``distance_m``
        (or ends at a dead end first), in a deterministic depth-first order."""
        routes: list[list[int]] = []
        stack = [([lane], self.length_m[lane] - s_m)]
        while stack and len(routes) < max_routes:
            route, covered = stack.pop()
            nxt = self.successors[route[-1]]
            if covered >= distance_m or not nxt:
                routes.append(route)
                continue
            for succ in reversed(nxt):
                if succ not in route:  # no loops
                    stack.append((route + [succ], covered + self.length_m[succ]))
        return routes

    def route_polyline(self, route: list[int], start_s_m: float = 0.0) -> np.ndarray:
        """``(M, 2)`` polyline of a lane chain, starting at ``start_s_m`` on its first lane."""
        return self.route_polylines([route], start_s_m)[0]

    def route_polylines(self, routes: list[list[int]], start_s_m: float = 0.0) -> list[np.ndarray]:
        """``route_polyline`` of each of ``routes``, which all start on the same lane (the
        ``routes_from`` of one position): the part on the first lane, which depends on
        ``start_s_m``, is cut once, and the rest of each route comes from a per-route cache (it
        does not depend on where on the first lane the agent is)."""
        return [polyline for polyline, _ in self.measured_route_polylines(routes, start_s_m)]

    def measured_route_polylines(self, routes: list[list[int]], start_s_m: float = 0.0
                                 ) -> list[tuple[np.ndarray, np.ndarray | None]]:
        """``route_polylines``, each with its segment lengths (``hypot`` of consecutive
        differences, all longer than 1e-6 m), or None where a repeated point was dropped from it:
        the predictors' paths along the routes need those lengths and would measure them again."""
        parts = self.route_tails(routes, start_s_m)
        if parts is None:
            # Past the lane's last vertex (the head is the start point alone), or no arc length:
            # the polylines made whole.
            k = int(np.searchsorted(self.cum_length[start_lane := routes[0][0]], start_s_m, side="right"))
            head = np.vstack([self.point_at(start_lane, start_s_m), self.shapes[start_lane][k:]])
            return [self.measured_polyline(np.concatenate([head, self._route_rest_after(route, head[-1])])) for route in routes]
        (sx, sy), segment_0, tails = parts
        out = []
        for poly, segment in tails:
            poly = poly.copy()
            poly[0] = sx, sy
            if segment is None or not segment_0 > 1e-6:
                out.append(self.measured_polyline(poly))
            else:
                segment = segment.copy()
                segment[0] = segment_0
                out.append((poly, segment))
        return out

    def route_tails(self, routes: list[list[int]], start_s_m: float
                    ) -> tuple[tuple[float, float], float, list[tuple[np.ndarray, np.ndarray | None]]] | None:
        """The parts ``measured_route_polylines`` puts together, for callers that put many
        routes' together at once: the start point ``(x, y)`` (``point_at(lane, start_s_m)``), the
        length of its segment to the next vertex, and each route's kept polyline and segment
        lengths (``_route_tail``: read-only, their first row and first length left for the start
        point's). None where the start is past the first lane's last vertex or not finite (then
        the polylines are made whole). ``routes``: all start on one lane (or none: ``[]``)."""
        if not routes:
            return (0.0, 0.0), 0.0, []
        lane = routes[0][0]
        if any(route[0] != lane for route in routes):
            raise ValueError("route_polylines: the routes must start on one lane")
        start_s = float(start_s_m)
        k = bisect.bisect_right(self._cum_list[lane], start_s)
        if k == len(self.shapes[lane]) or not math.isfinite(start_s):
            return None
        # point_at(lane, start_s) in plain floats, to the bit (np.interp's own steps)
        sx, sy = interp_xy_floats(self.shapes[lane], self._cum_list[lane], start_s, k)
        # The start point's segment, to the lane's vertex k: the same for every route (all of
        # them start on this lane), so measured once.
        tx, ty = self.shapes[lane][k].tolist()
        segment_0 = float(np.hypot(tx - sx, ty - sy))  # poly[1] - poly[0]'s, as a difference of the rows
        return (sx, sy), segment_0, [self._route_tail(tuple(route), k)[:2] for route in routes]

    def _route_tail(self, route: tuple[int, ...], k: int) -> tuple[np.ndarray, np.ndarray | None, tuple[float, float]]:
        """A route polyline from its first lane's vertex ``k`` on (``k`` < the lane's vertex
        count), one row ahead of it left for the start point, with its segment lengths, the
        first left for the start point's (None where one is not longer than 1e-6 m), and its
        first point. Why kept: an agent driving along its lane asks for the same routes step
        after step, and everything of their polylines after the start point, whose arc length
        moves, is the same (the head ends on the lane's last vertex, so whether the next lane's
        first point repeats it does not depend on the start): only the start point and its
        segment are new. The same differences and ``hypot`` of the same numbers, so the same
        bits. Read-only: callers copy."""
        key = (route, k)
        cached = self._tail_cache.get(key)
        if cached is None:
            tail = self.shapes[route[0]][k:]
            if len(route) > 1:
                tail = np.concatenate([tail, self._route_rest_after(route, tail[-1])])
            poly = np.zeros((len(tail) + 1, 2))
            poly[1:] = tail
            step = tail[1:] - tail[:-1]
            segment = np.zeros(len(tail))
            segment[1:] = np.hypot(step[:, 0], step[:, 1])
            for array in (poly, segment):
                array.flags.writeable = False
            cached = self._tail_cache[key] = (poly, segment if (segment[1:] > 1e-6).all() else None,
                                              tuple(tail[0].tolist()))
        return cached

    def _route_rest_after(self, route: list[int] | tuple[int, ...], end_xy: np.ndarray) -> np.ndarray:
        """The points of ``route`` after its first lane, following a first-lane part that ends
        at ``end_xy``: the second lane's first point dropped where it repeats that end."""
        if len(route) < 2:
            return np.empty((0, 2))
        start_xy, rest = self._route_rest(tuple(route))
        # np.allclose(end, start, atol=1e-6) on the two coordinates, written out: the numpy
        # call cost 45 us, a fifth of the route polylines the predictors build each step.
        (ex, ey), (sx, sy) = end_xy.tolist(), start_xy
        if abs(ex - sx) <= 1e-6 + 1e-5 * abs(sx) and abs(ey - sy) <= 1e-6 + 1e-5 * abs(sy):
            rest = rest[1:]
        return rest

    @staticmethod
    def measured_polyline(poly: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        """``(poly, its segment lengths)``, or ``(poly less its repeated points, None)``: the
        measuring every route polyline goes through, also for the physics generator's routes
        that ``route_lane_paths_many`` cannot batch."""
        step = poly[1:] - poly[:-1]
        segment = np.hypot(step[:, 0], step[:, 1])
        long = segment > 1e-6
        if long.all():
            return poly, segment
        return poly[np.concatenate([[True], long])], None

    def _route_rest(self, route: tuple[int, ...]) -> tuple[tuple[float, float], np.ndarray]:
        """The points of ``route`` after its first lane, each lane's first point dropped where it
        repeats the previous lane's last (the second lane's is kept: whether it repeats depends
        on the first lane's part, ``route_polylines`` decides), with the second lane's first point."""
        cached = self._rest_cache.get(route)
        if cached is None:
            parts = [self.shapes[route[1]]]
            for lane in route[2:]:
                shape = self.shapes[lane]
                (ex, ey), (sx, sy) = parts[-1][-1].tolist(), shape[0].tolist()
                if abs(ex - sx) <= 1e-6 + 1e-5 * abs(sx) and abs(ey - sy) <= 1e-6 + 1e-5 * abs(sy):
                    shape = shape[1:]
                parts.append(shape)
            cached = self._rest_cache[route] = (tuple(parts[0][0].tolist()), np.vstack(parts))
        return cached

    def route_lane_starts(self, route: list[int], start_s_m: float = 0.0) -> np.ndarray:
        """Arc length along ``route_polyline(route, start_s_m)`` at which each lane begins."""
        starts = np.empty(len(route))
        starts[0] = -start_s_m
        for i in range(1, len(route)):
            starts[i] = starts[i - 1] + self.length_m[route[i - 1]]
        return starts

    def has_right_of_way(self, link: int, signal_states: dict[str, str] | None) -> bool:
        """Whether junction link ``link`` (an internal lane) has right of way now: green
        ('G', not the permissive 'g') on a signalised link, a major link ('M') otherwise."""
        if link in self.link_signal:
            return self._signal_char(link, signal_states) == "G"
        return self.link_state.get(link) == "M"

    def _signal_char(self, link: int, signal_states: dict[str, str] | None) -> str:
        """The SUMO state character signalised link ``link`` shows now ('' when unknown)."""
        tls_id, index = self.link_signal[link]
        states = (signal_states or {}).get(tls_id, "")
        return states[index] if index < len(states) else ""

    def is_signalised(self, link: int) -> bool:
        """A signal controls junction link ``link`` (any part of it)."""
        return self.link_start.get(link, link) in self.link_signal

    def is_red(self, link: int, signal_states: dict[str, str] | None) -> bool:
        """Junction link ``link``'s signal shows red (or red-yellow) now; False where no signal
        controls it."""
        start = self.link_start.get(link, link)
        return start in self.link_signal and self._signal_char(start, signal_states) in RED_LINK_STATES

    def must_give_way(self, link: int, other: int, signal_states: dict[str, str] | None,
                      other_committed: bool = False) -> bool:
        """Whether a vehicle on junction link ``link`` must give way to one on ``other`` now (both
        internal lanes, any part of their links): ``link`` has no right of way of its own (not a
        green ``G`` or major ``M`` link), ``other`` is not at red (or is ``other_committed``:
        already in the junction or unable to stop, so it clears on a red), and SUMO's junction request
        makes ``link`` wait for ``other`` but not the other way round (its ``response``: how
        SUMO's own junction model decides). Why pairwise: where a permissive left turn is green
        with the oncoming traffic, both are ``g`` (the converter's GO next to a green foe), so
        "has no right of way" alone says nothing about the two cars: the left turn yields to the
        oncoming through car, the through car to neither. Links that wait for each other in the
        request (a signal never shows both green) and an all-way stop (``w``, first come first
        served) give no order: False."""
        a, b = self.link_start.get(link, link), self.link_start.get(other, other)
        if a == b or self.link_state.get(a) == "w" or self.has_right_of_way(a, signal_states):
            return False
        if not other_committed and self.is_red(b, signal_states):
            return False
        return self._waits_in_request(a, b) and not self._waits_in_request(b, a)

    def are_foes(self, link: int, other: int) -> bool:
        """Junction links ``link`` and ``other`` (any part of them) cross or merge: SUMO's
        junction request lists them as foes."""
        a, b = self.link_start.get(link, link), self.link_start.get(other, other)
        conn_a, conn_b = self._link_connection.get(a), self._link_connection.get(b)
        if a == b or conn_a is None or conn_b is None or conn_a.getJunction() is not conn_b.getJunction():
            return False
        return conn_a.getJunction().areFoes(conn_a.getJunctionIndex(), conn_b.getJunctionIndex())

    def _waits_in_request(self, a: int, b: int) -> bool:
        """Link ``a``'s junction request (its ``response``) makes it wait for link ``b``."""
        key = (a, b)
        if key not in self._waits:
            conn_a, conn_b = self._link_connection.get(a), self._link_connection.get(b)
            self._waits[key] = bool(
                conn_a is not None and conn_b is not None and conn_a.getJunction() is conn_b.getJunction()
                and conn_a.getJunction().forbids(conn_b, conn_a))
        return self._waits[key]

    def junction_links_at(self, xy: np.ndarray, heading_rad: np.ndarray, max_distance_m: float = 1.5) -> list[int | None]:
        """For each of the poses ``xy`` (N, 2), ``heading_rad`` (N,): the junction link (the
        internal lane that starts it) it drives on, the best heading-compatible internal lane
        within ``max_distance_m``, or None when it is on no internal lane. One batch of GEOS
        calls for all of them, on the internal lanes only: ``match_many``'s ranking is one sort
        key per lane (the distance, the heading error, the lane id), so its first internal lane
        is the best of the internal lanes matched on their own (on a busy map most lanes near a
        junction are the approaches, not the links)."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        lanes = self._internal_lanes
        links: list[int | None] = [None] * len(xy)
        if lanes.size == 0:
            return links
        points = shapely.points(xy)
        which, found = self._internal_tree.query(points, predicate="dwithin", distance=max_distance_m)
        order = np.argsort(which, kind="stable")
        which, candidates = which[order], lanes[found[order]]
        lines = self._line_array[candidates]
        along = np.zeros(candidates.size)
        on_line = self._is_line[candidates]
        along[on_line] = shapely.line_locate_point(lines[on_line], points[which[on_line]])
        dist = shapely.distance(lines, points[which])
        headings = np.asarray(heading_rad, dtype=np.float64).reshape(-1)[which].tolist()
        # _ranked_matches' first lane, without making every match: the least (score, lane id).
        best: dict[int, tuple[float, str, int]] = {}
        for n, lane, s, d, h in zip(which.tolist(), candidates.tolist(), along.tolist(), dist.tolist(), headings):
            err = abs(wrap_angle(h - self.heading_at(lane, s)))
            if err <= np.pi / 3:
                key = (d + 2.0 * err, self.lane_ids[lane], lane)
                if n not in best or key < best[n]:
                    best[n] = key
        for n, (_, _, lane) in best.items():
            links[n] = self.link_start.get(lane, lane)
        return links

    @cached_property
    def _internal_lanes(self) -> np.ndarray:
        """The internal (junction) lanes' indices, in order (``_internal_tree``'s geometries)."""
        return np.flatnonzero(np.asarray(self.is_internal, dtype=bool))

    @cached_property
    def _internal_tree(self) -> shapely.STRtree:
        return shapely.STRtree(self._line_array[self._internal_lanes])

    def first_junction_link(self, xy: np.ndarray, heading_rad: np.ndarray, max_distance_m: float = 1.5) -> int | None:
        """The junction link of the first of the poses that drives on one (``junction_links_at``),
        or None when none does."""
        return next((link for link in self.junction_links_at(xy, heading_rad, max_distance_m) if link is not None), None)

    def route_edges(self, route: list[int]) -> list[str]:
        """The normal (non-internal) edge ids of a lane chain, for ``vehicle.setRoute``."""
        edges: list[str] = []
        for lane in route:
            if not self.is_internal[lane]:
                edge = self.edge_ids[lane]
                if not edges or edges[-1] != edge:
                    edges.append(edge)
        return edges


def motion_heading(history: np.ndarray, valid: np.ndarray) -> float | None:
    """Direction of an agent's last second of motion (rad) from its ``(T, STATE_DIM)`` history
    (the last row is now), or None when it moved less than ``MOTION_MIN_M`` in it (standing,
    creeping: then its logged heading alone must do)."""
    steps = int(round(1.0 / STEP_S))
    rows = np.flatnonzero(valid[-(steps + 1):])
    if rows.size < 2 or not valid[-1]:
        return None
    window = history[-(steps + 1):]
    d = window[rows[-1], [StateColumn.X, StateColumn.Y]] - window[rows[0], [StateColumn.X, StateColumn.Y]]
    if float(np.hypot(*d)) < MOTION_MIN_M:
        return None
    return float(np.arctan2(d[1], d[0]))


def motion_headings(history: np.ndarray, valid: np.ndarray) -> list[float | None]:
    """``motion_heading`` of each agent ``(N, T, STATE_DIM)`` / ``(N, T)`` at once, to the bit."""
    steps = int(round(1.0 / STEP_S))
    window_valid = np.asarray(valid[:, -(steps + 1):], dtype=bool)
    n, w = window_valid.shape
    window = history[:, -(steps + 1):]
    first = np.argmax(window_valid, axis=1)
    last = w - 1 - np.argmax(window_valid[:, ::-1], axis=1)
    rows = np.arange(n)
    d = window[rows, last][:, [StateColumn.X, StateColumn.Y]] - window[rows, first][:, [StateColumn.X, StateColumn.Y]]
    moving = (window_valid.sum(axis=1) >= 2) & window_valid[:, -1] & ~(np.hypot(d[:, 0], d[:, 1]) < MOTION_MIN_M)
    heading = np.arctan2(d[:, 1], d[:, 0])
    return [float(h) if m else None for h, m in zip(heading.tolist(), moving.tolist())]
