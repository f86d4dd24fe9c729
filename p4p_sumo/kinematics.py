"""Kinematics: paths, speed profiles along them, and the trajectories and states they make.

A plan is a path (where) times a speed profile (when). Keeping the two apart lets the planner
revise the speed along the same path when a predicted sample says "collision", exactly as the
paper's planner does; the physics predictor, the ``p4p`` re-timing and the reactive agents drive
their paths the same way, so all of them share this module:

- ``Path``: a polyline parameterised by arc length, with the lane speed limit per vertex;
  ``cubic_bezier`` / ``join_with_bezier`` build the smooth join onto a lane;
- speed profiles: ``constant_speed_profile``, ``nominal_profile`` (towards the lane limit),
  ``stop_profile`` (brake to stop at a point), each giving arc lengths per future step;
- ``trajectory_along``: a path and a profile -> ``TrajColumn`` rows;
- ``state_from_plan_row``: one ``TrajColumn`` row -> a ``StateColumn`` state (where an agent is
  placed after the step).

Core layer: imports only the scenario model, the trajectory layout and numpy.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from p4p_sumo.scenario import STATE_DIM, STEP_S, StateColumn, normalize_angle, normalize_near_range_angles
from p4p_sumo.trajectory import HORIZON_STEPS, TRAJ_DIM, TrajColumn

#: How far before a conflict point a yielding road user stops (the reactive agents, and the p4p
#: predictor's re-timed samples of agents it expects to yield).
YIELD_MARGIN_M = 2.0

#: A trajectory's heading is that of the path this far ahead of each point: at a vertex (and
#: when standing still) it is the direction the agent is about to take, not the one behind it.
HEADING_LOOKAHEAD_M = 0.05


def interp_xy_floats(points: np.ndarray, arc_m: list[float], s: float, k: int) -> tuple[float, float]:
    """``(np.interp(s, arc_m, points[:, 0]), np.interp(s, arc_m, points[:, 1]))`` for one finite
    ``s``, to the bit, in plain floats: the steps of np.interp's own loop (the vertex at or before
    ``s``, then ``slope * (s - s_j) + f_j``, from the other end where that is NaN; before the
    polyline its first point, from its last vertex on its last). ``points`` ``(M, 2)``, ``arc_m``
    their arc lengths as a list, ``k`` the number of vertices at or before ``s`` (``bisect_right``
    of ``arc_m``). Why: a single point looked up per call (a path's sub-path start, a route's
    start point) costs a few numpy calls' set-up, more than the arithmetic."""
    j = k - 1
    if j < 0:
        return float(points[0, 0]), float(points[0, 1])
    if j == len(arc_m) - 1 or arc_m[j] == s:
        return float(points[j, 0]), float(points[j, 1])
    xy = []
    for f in (points[j:j + 2, 0].tolist(), points[j:j + 2, 1].tolist()):
        slope = (f[1] - f[0]) / (arc_m[j + 1] - arc_m[j])
        value = slope * (s - arc_m[j]) + f[0]
        if value != value:
            value = slope * (s - arc_m[j + 1]) + f[1]
            if value != value and f[0] == f[1]:
                value = f[0]
        xy.append(value)
    return xy[0], xy[1]


# -- paths ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Path:
    """A polyline ``points`` (M, 2) with cumulative arc length ``s_m`` (M,) and, per vertex, the
    speed limit ``speed_limit_mps`` (M,) of the lane it lies on."""

    points: np.ndarray
    s_m: np.ndarray
    speed_limit_mps: np.ndarray

    @classmethod
    def from_points(cls, points: np.ndarray, speed_limit_mps: np.ndarray | float) -> Path:
        # Built several times per route and step (the physics generator's lane paths and joins):
        # plain slices and ufuncs, not np.diff / np.broadcast_to / np.concatenate, the same bits.
        points = np.asarray(points, dtype=np.float64)
        if type(speed_limit_mps) is float:
            limits = np.full(len(points), speed_limit_mps)
        else:
            limits = np.asarray(speed_limit_mps, dtype=np.float64)
            if limits.ndim == 0:
                limits = np.full(len(points), float(limits))
            elif limits.shape != (len(points),):
                limits = np.broadcast_to(limits, (len(points),))
        step = points[1:] - points[:-1]
        seg = np.hypot(step[:, 0], step[:, 1])
        short = seg <= 1e-6
        if short.any():  # drop repeated points, then measure the kept ones' segments
            keep = np.concatenate([[True], ~short])
            points, limits = points[keep], limits[keep]
            step = points[1:] - points[:-1]
            seg = np.hypot(step[:, 0], step[:, 1])
        return cls(points, _arc_lengths(seg), np.array(limits))

    @classmethod
    def from_measured_points(cls, points: np.ndarray, segment_m: np.ndarray, speed_limit_mps: float) -> Path:
        """``from_points(points, speed_limit_mps)`` of points ``(M, 2)`` whose segment lengths
        ``segment_m`` ``(M-1,)`` (``hypot`` of consecutive differences) are known and all longer
        than 1e-6 m (nothing to drop): the lane graph measures its route polylines anyway."""
        return cls(points, _arc_lengths(segment_m), np.full(len(points), float(speed_limit_mps)))

    @property
    def length_m(self) -> float:
        return float(self.s_m[-1])

    def xy_at(self, s: np.ndarray) -> np.ndarray:
        """``(..., 2)`` points at arc lengths ``s`` (clipped to the path)."""
        s = np.minimum(np.maximum(s, 0.0), self.length_m)  # np.clip, without its per-call overhead
        out = np.empty(np.shape(s) + (2,))  # filled column by column: np.stack's bits, not its cost
        out[..., 0] = np.interp(s, self.s_m, self.points[:, 0])
        out[..., 1] = np.interp(s, self.s_m, self.points[:, 1])
        return out

    def heading_at(self, s: np.ndarray) -> np.ndarray:
        """Direction of the segment holding each ``s`` (rad)."""
        if len(self.points) < 2:
            return np.zeros(np.shape(s))
        return self._headings_by_vertex_count[self.s_m.searchsorted(s, side="right")]

    @cached_property
    def _segment_headings_rad(self) -> np.ndarray:
        """``(M-1,)`` the direction of each segment: arctan2 of consecutive vertices' differences."""
        d = self.points[1:] - self.points[:-1]
        return np.arctan2(d[..., 1], d[..., 0])

    @cached_property
    def _headings_by_vertex_count(self) -> np.ndarray:
        """``(M+1,)`` the heading ``heading_at`` gives to an arc length with ``n`` vertices at or
        before it (``searchsorted(s, side="right")``): segment ``n - 1``'s, the first segment's
        for ``n = 0`` and the last one's for ``n = M``, so the index needs no clip. Made once per
        path (every plan step asks for one). Needs ``M >= 2``.

        A ``sub_path`` from inside segment ``k - 1`` of its parent (``_heading_origin``) has
        the parent's vertices from ``k`` on, so its segments past the first are the parent's
        from ``k`` on, the same differences of the same numbers: their headings (entries 2 on)
        are the parent's table from ``k + 1`` on; only the first segment's is new."""
        origin = self.__dict__.get("_heading_origin")
        if origin is not None:
            parent, k = origin
            table = np.empty(len(self.points) + 1)
            table[:2] = self._first_segment_heading_rad
            table[2:] = parent._headings_by_vertex_count[k + 1:]
            return table
        h = self._segment_headings_rad
        table = np.empty(len(h) + 2)
        table[0] = h[0]
        table[1:-1] = h
        table[-1] = h[-1]
        return table

    @cached_property
    def _wrapped_headings_by_vertex_count(self) -> np.ndarray:
        """``normalize_angle`` of ``_headings_by_vertex_count`` (elementwise: the same bits for
        the same heading; ``normalize_near_range_angles``, as arctan2's headings are in range),
        made once per path, not once per trajectory point.

        A ``sub_path`` (``_heading_origin``) takes its entries 2 on from its parent's wrapped
        table, as ``_headings_by_vertex_count`` does from the unwrapped one (elementwise: the
        same bits), and wraps only its first segment's heading (``_wrapped_heading``): the
        planner cuts a fresh sub path each step and wraps its plan's headings, where wrapping
        the whole table was a fifth of ``trajectory_along``."""
        origin = self.__dict__.get("_heading_origin")
        if origin is not None:
            parent, k = origin
            table = np.empty(len(self.points) + 1)
            table[:2] = _wrapped_heading(float(self._first_segment_heading_rad[0]))
            table[2:] = parent._wrapped_headings_by_vertex_count[k + 1:]
            return table
        return normalize_near_range_angles(self._headings_by_vertex_count)

    @cached_property
    def _first_segment_heading_rad(self) -> np.ndarray:
        """``(1,)`` the first segment's direction, as ``_segment_headings_rad[:1]``."""
        d = self.points[1:2] - self.points[:1]
        return np.arctan2(d[..., 1], d[..., 0])

    def speed_limit_at(self, s: np.ndarray) -> np.ndarray:
        k = np.minimum(np.maximum(np.searchsorted(self.s_m, s, side="right") - 1, 0), len(self.points) - 1)
        return self.speed_limit_mps[k]

    def project(self, xy: np.ndarray, s_min_m: float | None = None, s_max_m: float | None = None) -> tuple[float, float]:
        """(arc length, distance) of the closest point of the path to ``xy``; with ``s_min_m`` /
        ``s_max_m``, the closest point of the part of the path between those arc lengths (a
        route that passes near itself must not be projected onto its later part)."""
        if len(self.points) < 2:
            return 0.0, float(np.hypot(*(self.points[0] - xy)))
        if s_min_m is not None or s_max_m is not None:
            lo = -math.inf if s_min_m is None else min(float(s_min_m), self.length_m)
            hi = math.inf if s_max_m is None else max(float(s_max_m), lo)
            window = self._project_window(xy, lo, hi)
            if window is not None:
                return window
        a, ab, denom = self._segments
        # np.minimum / np.maximum: np.clip without its per-call overhead (the same values; a zero
        # may lose its sign, which no sum or product below keeps).
        t = np.minimum(np.maximum(((xy - a) * ab).sum(axis=1) / denom, 0.0), 1.0)
        if s_min_m is not None or s_max_m is not None:
            seg_len = self._segment_lengths_m
            inside = (self.s_m[1:] >= lo) & (self.s_m[:-1] <= hi)
            t = np.minimum(np.maximum(t, (lo - self.s_m[:-1]) / seg_len), (hi - self.s_m[:-1]) / seg_len)
            t = np.minimum(np.maximum(t, 0.0), 1.0)
        closest = a + t[:, None] * ab
        d = np.hypot(*(closest - xy).T)
        if s_min_m is not None or s_max_m is not None:
            d = np.where(inside, d, np.inf)
        k = int(np.argmin(d))
        return float(self.s_m[k] + t[k] * np.sqrt(denom[k])), float(d[k])

    def _project_window(self, xy: np.ndarray, lo: float, hi: float) -> tuple[float, float] | None:
        """``project`` between arc lengths ``lo`` and ``hi``, to the bit, on the segments inside
        them only, in plain floats: the route progress projects each agent every step onto a
        window of a few metres (one to three segments), where the whole path's two dozen numpy
        calls were most of the cost. The same operations per segment in the same order (the
        dot product ``dx * ab_x + dy * ab_y``, the clips as ``min`` / ``max``, which agree with
        np.minimum / np.maximum on finite values); only the distance is np.hypot (``math.hypot``
        rounds differently). The first closest segment wins, as np.argmin. None (the caller
        runs the arrays) where the window holds no segment or a value is not finite (NaN
        orders differently in ``min`` / ``max`` and ``argmin``)."""
        x, y = float(xy[0]), float(xy[1])
        floats = self._segment_floats
        if floats is None or not (math.isfinite(x) and math.isfinite(y) and lo == lo and hi == hi):
            return None
        s, ax, ay, abx, aby, denom, seg_len = floats
        # Segment j is inside where s[j + 1] >= lo and s[j] <= hi: a run of consecutive segments.
        first = bisect.bisect_left(s, lo, 1) - 1
        last = min(bisect.bisect_right(s, hi) - 1, len(s) - 2)
        if first > last:
            return None
        best = None
        for j in range(first, last + 1):
            t = min(max(((x - ax[j]) * abx[j] + (y - ay[j]) * aby[j]) / denom[j], 0.0), 1.0)
            t = min(max(t, (lo - s[j]) / seg_len[j]), (hi - s[j]) / seg_len[j])
            t = min(max(t, 0.0), 1.0)
            d = float(np.hypot((ax[j] + t * abx[j]) - x, (ay[j] + t * aby[j]) - y))
            if best is None or d < best[0]:
                best = (d, j, t)
        d, j, t = best
        return s[j] + t * seg_len[j], d

    @cached_property
    def _segment_floats(self) -> tuple[list[float], ...] | None:
        """``_project_window``'s arrays as Python lists, made once per path: the arc lengths, the
        segment starts (x, y), vectors (x, y), squared lengths and lengths; None where any is
        not finite."""
        a, ab, denom = self._segments
        arrays = (self.s_m, a[:, 0], a[:, 1], ab[:, 0], ab[:, 1], denom, self._segment_lengths_m)
        if not all(np.isfinite(v).all() for v in arrays):
            return None
        return tuple(v.tolist() for v in arrays)

    def project_many(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``project`` (no arc-length bounds) of each of ``(Q, 2)`` points, as ``(Q,)`` arc
        lengths and ``(Q,)`` distances, to the bit: the same arithmetic on one ``(Q, M)`` array
        (the start-up rule's queue test projects every agent near a standing one on its path)."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        if len(self.points) < 2:
            return np.zeros(len(xy)), np.hypot(self.points[0, 0] - xy[:, 0], self.points[0, 1] - xy[:, 1])
        a, ab, denom = self._segments
        t = np.minimum(np.maximum(((xy[:, None] - a) * ab).sum(axis=2) / denom, 0.0), 1.0)  # (Q, M-1)
        gap = a + t[..., None] * ab - xy[:, None]
        d = np.hypot(gap[..., 0], gap[..., 1])
        k = np.argmin(d, axis=1)
        rows = np.arange(len(xy))
        return self.s_m[k] + t[rows, k] * np.sqrt(denom[k]), d[rows, k]

    @cached_property
    def _segments(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``project``'s segment starts, vectors and squared lengths (at least 1e-12), made once
        per path: a route is projected on every step of a run."""
        a = self.points[:-1]
        ab = self.points[1:] - a
        return a, ab, np.maximum((ab * ab).sum(axis=1), 1e-12)

    @cached_property
    def _segment_lengths_m(self) -> np.ndarray:
        return np.sqrt(self._segments[2])

    def sub_path(self, start_s_m: float) -> Path:
        """The path from ``start_s_m`` on, re-parameterised from 0.

        ``from_points`` of the point at ``start_s_m`` and the vertices past it, to the bit, made
        from what the path knows: the first point is ``xy_at`` / ``speed_limit_at`` in plain
        floats (``_interp_floats``), the segment lengths past it are this path's own (the same
        np.hypot of the same differences, ``_vertex_gaps_m``); only the first segment and the
        running sum are new. The planner and every re-planned agent cut their route here each
        step, where the numpy calls of the general construction were most of its cost. Where a
        segment is short enough for ``from_points`` to drop a point, or the arc length is not
        finite, the general construction runs."""
        start = float(start_s_m)
        floats = self._segment_floats
        k = bisect.bisect_right(floats[0], start) if floats is not None else 0
        if floats is None or len(floats[0]) < 2 or not math.isfinite(start) or self._last_short_gap >= k:
            return self._sub_path_from_points(start_s_m)
        rest = len(self.points) - k
        points = np.empty((rest + 1, 2))  # the point at start_s_m, then the vertices past it
        on_path = min(max(start, 0.0), floats[0][-1])  # xy_at's clip
        points[0] = self._interp_floats(on_path, k if on_path == start else bisect.bisect_right(floats[0], on_path))
        points[1:] = self.points[k:]
        limits = np.empty(rest + 1)
        limits[0] = self.speed_limit_mps[min(max(k - 1, 0), len(self.points) - 1)]
        limits[1:] = self.speed_limit_mps[k:]
        segment_m = np.empty(rest)
        if rest:
            segment_m[0] = np.hypot(points[1, 0] - points[0, 0], points[1, 1] - points[0, 1])
            if not segment_m[0] > 1e-6:
                return self._sub_path_from_points(start_s_m)
            segment_m[1:] = self._vertex_gaps_m[k:]
        sub = Path(points, _arc_lengths(segment_m), limits)
        # Its heading tables come from this path's (``_headings_by_vertex_count``); one level only,
        # so that a sub path of a sub path holds no chain of paths alive and recurses no deeper.
        if rest >= 2 and "_heading_origin" not in self.__dict__:
            sub.__dict__["_heading_origin"] = (self, k)
        return sub

    def _interp_floats(self, s: float, k: int) -> tuple[float, float]:
        """``xy_at(s)`` for one finite ``s`` in [0, length], to the bit (``interp_xy_floats``).
        ``k``: the number of vertices at or before ``s`` (``bisect_right`` of the arc lengths)."""
        return interp_xy_floats(self.points, self._segment_floats[0], s, k)

    @cached_property
    def _vertex_gaps_m(self) -> np.ndarray:
        """``(M-1,)`` the np.hypot of consecutive vertices' differences (``from_points``' segment
        lengths), made once per path for ``sub_path``."""
        step = self.points[1:] - self.points[:-1]
        return np.hypot(step[:, 0], step[:, 1])

    @cached_property
    def _last_short_gap(self) -> int:
        """The index of the last vertex gap of 1e-6 m or less (``from_points`` drops the point
        after it), -1 where none is."""
        short = np.flatnonzero(~(self._vertex_gaps_m > 1e-6))
        return int(short[-1]) if short.size else -1

    def _sub_path_from_points(self, start_s_m: float) -> Path:
        """``sub_path`` by the general construction."""
        k = int(self.s_m.searchsorted(start_s_m, side="right"))
        rest = len(self.points) - k
        points = np.empty((rest + 1, 2))
        points[0] = self.xy_at(np.array(start_s_m))
        points[1:] = self.points[k:]
        limits = np.empty(rest + 1)
        limits[0] = self.speed_limit_at(np.array(start_s_m))
        limits[1:] = self.speed_limit_mps[k:]
        return Path.from_points(points, limits)


def _wrapped_heading(heading_rad: float) -> float:
    """``normalize_near_range_angles`` of one heading, to the bit, in plain floats where it is in
    range (``heading + pi`` in ``[0, 2 pi)``: the same IEEE sum and difference, no ``mod``);
    the array function otherwise (NaN, infinities, and pi itself, which wraps to -pi)."""
    shifted = heading_rad + math.pi
    if 0.0 <= shifted < 2.0 * math.pi:
        return shifted - math.pi
    return float(normalize_near_range_angles(heading_rad)[()])


def _arc_lengths(segment_m: np.ndarray) -> np.ndarray:
    """``(M,)`` cumulative arc length from 0 over segments ``(M-1,)`` (np.cumsum's running sum:
    np.add.accumulate is what np.cumsum runs, without its Python wrapper, which was most of the
    cost for the few dozen segments of a path made every step)."""
    s = np.empty(len(segment_m) + 1)
    s[:1] = 0.0
    np.add.accumulate(segment_m, out=s[1:])
    return s


def cubic_bezier(p1: np.ndarray, p2: np.ndarray, p3: np.ndarray, p4: np.ndarray, spacing_m: float = 0.5) -> np.ndarray:
    """Points of the cubic Bezier with control points p1..p4, about ``spacing_m`` apart."""
    approx = np.hypot(*(p2 - p1)) + np.hypot(*(p3 - p2)) + np.hypot(*(p4 - p3))
    n = max(int(np.ceil(approx / spacing_m)), 2)
    t = np.linspace(0.0, 1.0, n + 1)[:, None]
    return ((1 - t) ** 3) * p1 + 3 * ((1 - t) ** 2) * t * p2 + 3 * (1 - t) * (t**2) * p3 + (t**3) * p4


def join_with_bezier(
    position: np.ndarray,
    heading_rad: float,
    lane_path: Path,
    join_s_m: float,
) -> Path:
    """A path that leaves ``position`` along ``heading_rad`` and joins ``lane_path`` at
    ``join_s_m`` smoothly, then follows it (InterSim's construction, docs/planner.md):
    p1 = position, p2 = p1 + min(7 m, d/2) along the heading, p4 = the lane point at the join,
    p3 = p4 - d/4 along the lane direction there, d = |p4 - p1|."""
    return join_routes_with_bezier(position, heading_rad, [lane_path], [join_s_m])[0]


def join_routes_with_bezier(position: np.ndarray, heading_rad: float, lane_paths: list[Path],
                            join_s_m: list[float]) -> list[Path]:
    """``join_with_bezier(position, heading_rad, lane_paths[i], join_s_m[i])`` for each i, to the
    bit (``join_agents_routes_with_bezier`` of one agent)."""
    return join_agents_routes_with_bezier(np.asarray(position, dtype=np.float64).reshape(1, 2), [heading_rad],
                                          [lane_paths], [join_s_m])[0]


def join_agents_routes_with_bezier(positions: np.ndarray, headings_rad: list[float], lane_paths: list[list[Path]],
                                   join_s_m: list[list[float]]) -> list[list[Path]]:
    """``join_routes_with_bezier(positions[a], headings_rad[a], lane_paths[a], join_s_m[a])`` of
    each agent a, to the bit, every curve of every agent in one vectorised build.

    Per agent, the curve, the join point and the lane's direction and speed limit there depend
    only on the lane path up to the join (its points, arc lengths and limits through the first
    vertex past it), so they are built once for all of its lane paths that agree there bit for
    bit: its routes out of one start lane, joined on that lane (the curve was a third of the
    physics generator's time on the WOMD sample). The curves of all agents are then one
    elementwise pass (``_BezierJoin.build_many``) and the joined paths one measuring pass
    (``_BezierJoin.onto_many``): per join, a dozen numpy calls on a few dozen points each were
    most of the cost (elementwise numpy gives the same bits whatever the batch's shape)."""
    keys: dict[tuple, int] = {}
    join_position: list[int] = []  # per distinct join: the agent
    join_lane: list[Path] = []
    join_at: list[float] = []
    uses: list[tuple[Path, int, int]] = []  # per path asked for: (lane path, vertex past the join, join)
    for agent, (paths, joins_s) in enumerate(zip(lane_paths, join_s_m)):
        for lane_path, join_s in zip(paths, joins_s):
            k = int(lane_path.s_m.searchsorted(join_s, side="right"))  # the first vertex past the join
            # Bytes, not values: -0.0 and 0.0 are equal but may not give the same bits downstream.
            key = (agent, float(join_s), k, lane_path.points[: k + 1].tobytes(), lane_path.s_m[: k + 1].tobytes(),
                   lane_path.speed_limit_mps[: k + 1].tobytes())
            join = keys.get(key)
            if join is None:
                join = keys[key] = len(join_lane)
                join_position.append(agent)
                join_lane.append(lane_path)
                join_at.append(join_s)
            uses.append((lane_path, k, join))
    joins = _BezierJoin.build_many(np.asarray(positions, dtype=np.float64).reshape(-1, 2)[join_position],
                                   [headings_rad[a] for a in join_position], join_lane, join_at)
    joined = iter(_BezierJoin.onto_many([(joins[j], lane_path, k) for lane_path, k, j in uses]))
    return [[next(joined) for _ in paths] for paths in lane_paths]


@dataclass(frozen=True)
class _BezierJoin:
    """The part of ``join_with_bezier``'s path before the lane: the curve ``(C, 2)``, the lane
    point at the join and the lane's speed limit there."""

    curve: np.ndarray
    join_xy: np.ndarray
    join_limit_mps: float

    @classmethod
    def build(cls, position: np.ndarray, heading_rad: float, lane_path: Path, join_s_m: float) -> _BezierJoin:
        """One join, numpy call by numpy call: the reference ``build_many`` reproduces, and what
        it falls back on for a join it cannot take (an arc length or position not finite, a path
        of one point)."""
        p1 = np.asarray(position, dtype=np.float64)
        p4 = lane_path.xy_at(np.array(join_s_m))
        d = float(np.hypot(*(p4 - p1)))
        lane_dir = lane_path.heading_at(np.array(join_s_m))
        p2 = p1 + min(7.0, d / 2.0) * np.array([np.cos(heading_rad), np.sin(heading_rad)])
        p3 = p4 - (d / 4.0) * np.array([np.cos(lane_dir), np.sin(lane_dir)])
        return cls(cubic_bezier(p1, p2, p3, p4), p4, float(lane_path.speed_limit_at(np.array(join_s_m))))

    @classmethod
    def build_many(cls, positions: np.ndarray, headings_rad: list[float], lane_paths: list[Path],
                   join_s_m: list[float]) -> list[_BezierJoin]:
        """``build(positions[i], headings_rad[i], lane_paths[i], join_s_m[i])`` of each i, to the
        bit: the lane lookups in plain floats (the join point as ``interp_xy_floats``, the lane
        direction from its segment's difference, the limit by index), then ``build``'s
        arithmetic and ``cubic_bezier``'s on ``(J,)`` / ``(P, 2)`` arrays, each element the same
        operations on the same numbers (the same ``np.linspace`` steps: ``i * (1 / n) + 0``, the
        last 1), so the same bits."""
        n = len(lane_paths)
        out: list[_BezierJoin | None] = [None] * n
        p4 = np.empty((n, 2))
        lane_step = np.empty((n, 2))  # the difference of the lane segment holding the join
        limits = [0.0] * n
        batched = []
        for i, (path, s) in enumerate(zip(lane_paths, join_s_m)):
            s = float(s)
            m = len(path.points)
            if m < 2 or not math.isfinite(s):
                continue
            k = int(path.s_m.searchsorted(s, side="right"))
            on_path = min(max(s, 0.0), float(path.s_m[-1]))  # xy_at's clip
            k_on = k if on_path == s else int(path.s_m.searchsorted(on_path, side="right"))
            p4[i] = interp_xy_floats(path.points, path.s_m, on_path, k_on)
            j = min(max(k - 1, 0), m - 2)  # heading_at's segment
            lane_step[i] = path.points[j + 1] - path.points[j]
            limits[i] = float(path.speed_limit_mps[min(max(k - 1, 0), m - 1)])
            batched.append(i)
        rows = np.array(batched, dtype=np.int64)
        p1, p4b, step = positions[rows], p4[rows], lane_step[rows]
        heading = np.array([float(headings_rad[i]) for i in batched])
        gap = p4b - p1
        d = np.hypot(gap[:, 0], gap[:, 1])
        lane_dir = np.arctan2(step[:, 1], step[:, 0])
        finite = np.isfinite(d) & np.isfinite(heading) & np.isfinite(lane_dir)
        if not finite.all():  # only finite numbers below (min, ceil and int treat the others their own way)
            rows, p1, p4b, heading, d, lane_dir = (v[finite] for v in (rows, p1, p4b, heading, d, lane_dir))
            batched = rows.tolist()
        if len(batched) < n:
            for i in sorted(set(range(n)) - set(batched)):
                out[i] = cls.build(positions[i], headings_rad[i], lane_paths[i], join_s_m[i])
        if not batched:
            return out
        ahead = np.minimum(d / 2.0, 7.0)  # min(7.0, d / 2.0) of finite numbers
        p2 = np.empty_like(p1)
        p2[:, 0], p2[:, 1] = np.cos(heading), np.sin(heading)
        p2 = p1 + ahead[:, None] * p2
        p3 = np.empty_like(p1)
        p3[:, 0], p3[:, 1] = np.cos(lane_dir), np.sin(lane_dir)
        p3 = p4b - (d / 4.0)[:, None] * p3
        # cubic_bezier, all curves at once: point counts, then the curve points side by side.
        legs = [q - p for p, q in ((p1, p2), (p2, p3), (p3, p4b))]
        approx = np.hypot(legs[0][:, 0], legs[0][:, 1]) + np.hypot(legs[1][:, 0], legs[1][:, 1])
        approx = approx + np.hypot(legs[2][:, 0], legs[2][:, 1])
        segments = np.maximum(np.ceil(approx / 0.5), 2.0).astype(np.int64)  # max(int(ceil(.)), 2)
        counts = segments + 1
        curve_of = np.repeat(np.arange(rows.size), counts)
        first = np.cumsum(counts) - counts
        t = (np.arange(curve_of.size) - first[curve_of]).astype(np.float64)
        t *= (1.0 / segments)[curve_of]  # np.linspace's y *= step (delta 1.0 / div)
        t += 0.0
        t[first + segments] = 1.0  # its last point, stop itself
        t = t[:, None]
        curves = ((1 - t) ** 3) * p1[curve_of] + 3 * ((1 - t) ** 2) * t * p2[curve_of] \
            + 3 * (1 - t) * (t**2) * p3[curve_of] + (t**3) * p4b[curve_of]
        for c, i in enumerate(batched):
            out[i] = cls(curves[first[c]:first[c] + counts[c]], p4[i], limits[i])
        return out

    def onto(self, lane_path: Path, k: int) -> Path:
        """The curve, then ``lane_path`` from its vertex ``k`` (the first past the join) on:
        ``Path.sub_path`` of the lane at the join, its first point replaced by the curve."""
        rest = Path.from_points(np.vstack([self.join_xy, lane_path.points[k:]]),
                                np.concatenate([[self.join_limit_mps], lane_path.speed_limit_mps[k:]]))
        points = np.vstack([self.curve, rest.points[1:]])
        limits = np.concatenate([np.full(len(self.curve), self.join_limit_mps), rest.speed_limit_mps[1:]])
        return Path.from_points(points, limits)

    @staticmethod
    def onto_many(requests: list[tuple[_BezierJoin, Path, int]]) -> list[Path]:
        """``join.onto(lane_path, k)`` of each request, to the bit, measured in one pass: where no
        point is dropped (every segment of the curve and of the lane from ``k`` on longer than
        1e-6 m, as ``from_points`` tests), both of ``onto``'s ``from_points`` keep every point,
        so the path is the curve's points then the lane's from ``k``, with the same ``np.hypot``
        of the same differences and the same running sum; the rest (a point to drop, a value
        not finite) run ``onto`` itself."""
        if not requests:
            return []
        pieces = []
        limit_pieces = []
        for join, lane_path, k in requests:
            pieces += (join.curve, lane_path.points[k:])
            limit_pieces += (np.full(len(join.curve), join.join_limit_mps), lane_path.speed_limit_mps[k:])
        points = np.concatenate(pieces)
        limits = np.concatenate(limit_pieces)
        step = points[1:] - points[:-1]
        gaps = np.hypot(step[:, 0], step[:, 1])  # across two paths' boundary: never read
        lengths = np.array([len(p) for p in pieces[1::2]]) + np.array([len(p) for p in pieces[::2]])
        ends = np.cumsum(lengths)
        long = gaps > 1e-6
        out = []
        for (join, lane_path, k), end, size in zip(requests, ends.tolist(), lengths.tolist()):
            lo = end - size
            if size < 2 or not long[lo:end - 1].all():
                out.append(join.onto(lane_path, k))
                continue
            out.append(Path(points[lo:end], _arc_lengths(gaps[lo:end - 1]), limits[lo:end]))
        return out


# -- speed profiles ---------------------------------------------------------------------------
# Each integrates at the 0.1 s step over the horizon and returns the arc length (and speed)
# after each future step, so a trajectory is ``trajectory_along(path, s, speed)``.
@dataclass(frozen=True)
class AccelerationLimits:
    """How hard a speed profile speeds up and brakes (the planner's a_acc, a_dec, a_emg, d_emg).

    Its own record, not the planner's config: the predictors and agents brake with limits of
    their own and must not depend on the planner."""

    accel_mps2: float  # a_acc: towards a higher lane speed limit
    decel_mps2: float  # a_dec: towards a lower limit, and for ordinary stops
    emergency_decel_mps2: float  # a_emg: the hardest braking
    emergency_distance_m: float  # d_emg: a stop point closer than this is an emergency stop


def _step_times(steps: int) -> np.ndarray:
    """``STEP_S * np.arange(1, steps + 1)``, the time after each future step, made once per
    horizon length (read-only: every profile reads it, none writes it)."""
    t = _STEP_TIMES.get(steps)
    if t is None:
        t = _STEP_TIMES[steps] = STEP_S * np.arange(1, steps + 1)
        t.setflags(write=False)
    return t


_STEP_TIMES: dict[int, np.ndarray] = {}


def constant_speed_profile(speed_mps: np.ndarray | float, path_length_m: float, steps: int = HORIZON_STEPS) -> np.ndarray:
    """Arc lengths ``(..., steps)`` after each future step at each constant ``speed_mps``
    (scalar or ``(...,)``), held at the end of a path ``path_length_m`` long."""
    t = _step_times(steps)
    return np.minimum(np.asarray(speed_mps, dtype=np.float64)[..., None] * t, path_length_m)


def nominal_profile(speed_mps: float, path: Path, limits: AccelerationLimits, steps: int = HORIZON_STEPS) -> tuple[np.ndarray, np.ndarray]:
    """The paper's "pre-defined trajectory": towards the lane speed limit at a_acc / a_dec,
    and slowing to a stop at the end of the path (a dead end or the end of the route).

    Returns ``(s_m, speed_mps)``, each ``(steps,)``: the state after each future step.

    The rule is a step loop (each step's target speed depends on where the last one ended);
    ``_NominalSteps`` runs it, most steps in blocks of numpy reductions that give the same bits.
    """
    return _NominalSteps(speed_mps, path, limits).run(steps)


class _NominalSteps:
    """``nominal_profile``'s step loop. Per step: the target is the lane limit where the agent
    is, or less where the end of the path is near (it must stop there at a_dec); the speed moves
    towards it by at most a_acc or a_dec times the step; the arc length grows by speed times the
    step, up to the path's end.

    While the target stays one value L (one lane limit, the end far), the speeds are a running
    sum of +a_acc*dt (or -a_dec*dt) clipped at L, and the arc lengths a running sum of speed*dt:
    ``np.cumsum`` adds in the loop's order, so a block of steps comes out of a few array calls
    with the loop's bits. A block is computed on that assumption, then checked step by step
    (the target each step would really have from where the block put the step before); the
    steps up to the first that fails are kept, and the next block starts there. The first step
    of a block always holds (its target is L by definition), so each block gains a step at least;
    near the path's end (the target falls every step) and after ``MAX_BLOCKS`` the rest runs as
    the plain loop."""

    MAX_BLOCKS = 4

    def __init__(self, speed_mps: float, path: Path, limits: AccelerationLimits):
        self.v0 = max(float(speed_mps), 0.0)
        self.length = path.length_m
        self.vertex_s = path.s_m
        self.lane_limits = path.speed_limit_mps
        self.two_decel = 2.0 * limits.decel_mps2
        self.speed_up = limits.accel_mps2 * STEP_S
        self.slow_down = limits.decel_mps2 * STEP_S

    def _lane_limit(self, cur_s: float) -> float:
        return self._limit_list[max(bisect.bisect_right(self._vertex_list, cur_s) - 1, 0)]

    def _target(self, cur_s: float) -> float:
        return min(self._lane_limit(cur_s), math.sqrt(self.two_decel * max(self.length - cur_s, 0.0)))

    def _step(self, cur_s: float, cur_v: float) -> tuple[float, float]:
        """One step of the loop, in plain floats (math.sqrt is IEEE sqrt, as np.sqrt)."""
        target = self._target(cur_s)
        if cur_v < target:
            cur_v = min(target, cur_v + self.speed_up)
        else:
            cur_v = max(target, cur_v - self.slow_down)
        return min(cur_s + cur_v * STEP_S, self.length), cur_v

    def _near_the_end(self, cur_s: float) -> bool:
        """The end of the path sets the target from ``cur_s`` on (it changes every step: the
        plain loop is cheaper than blocks of one step)."""
        return self._target(cur_s) < self._lane_limit(cur_s)

    def _block(self, cur_s: float, cur_v: float, steps: int) -> tuple[np.ndarray, np.ndarray]:
        """Up to ``steps`` steps from ``(cur_s, cur_v)`` that hold with the target fixed at the
        first step's (at least one)."""
        target = self._target(cur_s)
        # Running sums from the current value (arrays filled in place, not np.r_: its per-call
        # cost was a tenth of a nominal plan's).
        terms = np.empty(steps + 1)  # np.full, without its Python-level wrapper
        terms.fill(self.speed_up if cur_v < target else -self.slow_down)
        terms[0] = cur_v
        # np.add.accumulate: the running sum np.cumsum runs, without the method's overhead.
        if cur_v < target:
            v = np.minimum(np.add.accumulate(terms)[1:], target)
        else:
            v = np.maximum(np.add.accumulate(terms)[1:], target)
        terms[0] = cur_s
        np.multiply(v, STEP_S, out=terms[1:])
        s = np.add.accumulate(terms)  # s[k]: before step k, then after it
        if target >= 0.0 and math.isfinite(target) and math.isfinite(cur_s) and cur_v >= 0.0 and self.two_decel >= 0.0:
            keep = self._first_failing_step(s.tolist(), target, steps)
        else:
            # The loop's own target at each step, from where the block put the step before.
            lane = np.maximum(self.vertex_s.searchsorted(s[:-1], side="right") - 1, 0)
            actual = np.minimum(self.lane_limits[lane], np.sqrt(self.two_decel * np.maximum(self.length - s[:-1], 0.0)))
            holds = (actual == target) & (s[1:] <= self.length)
            keep = int(np.argmin(holds)) if not holds.all() else steps
        if keep == 0:  # the path's end within this step: the loop's own step
            one_s, one_v = self._step(cur_s, cur_v)
            return np.array([one_s]), np.array([one_v])
        return s[1:keep + 1], v[:keep]

    def _end_target(self, cur_s: float) -> float:
        """The target the end of the path sets at ``cur_s`` (``_target``'s second term)."""
        return math.sqrt(self.two_decel * max(self.length - cur_s, 0.0))

    def _first_failing_step(self, s: list[float], target: float, steps: int) -> int:
        """The first step ``k`` of a block (``steps`` long, arc lengths ``s``: before each step,
        then after the last) whose own target is not ``target`` or whose step ends past the
        path's end; ``steps`` where none is. The block's arrays checked step by step were most
        of its cost; here the failures are searched for: the speeds are >= 0, so ``s`` never
        falls, and the end's target (``_end_target``, correctly rounded steps of monotone
        functions) never rises with it: its first step below ``target`` and the first step past
        the end are bisections; before them a step holds where its lane's limit is ``target``
        (or more, where the end's target is exactly ``target``), tried run by run of
        vertices with one limit."""
        arc = self._vertex_list
        past_end = bisect.bisect_right(s, self.length, 1) - 1  # the first k with s[k + 1] > length
        lo, hi = 0, steps  # the first k with _end_target(s[k]) < target
        while lo < hi:
            mid = (lo + hi) // 2
            if self._end_target(s[mid]) < target:
                hi = mid
            else:
                lo = mid + 1
        limit = min(past_end, lo, steps)
        limits = self._limit_list
        k = 0
        while k < limit:
            lane = max(bisect.bisect_right(arc, s[k]) - 1, 0)
            lane_limit = limits[lane]
            if lane_limit == target:
                later = lane + 1  # the next vertex with another limit
                while later < len(arc) and limits[later] == target:
                    later += 1
                if later == len(arc):
                    return limit
                k = bisect.bisect_left(s, arc[later], k + 1, limit)  # the first step that reaches it
            elif lane_limit > target and self._end_target(s[k]) == target:
                k += 1
            else:
                return k
        return limit

    def run(self, steps: int) -> tuple[np.ndarray, np.ndarray]:
        self._vertex_list = self.vertex_s.tolist()
        self._limit_list = self.lane_limits.tolist()
        s_parts, v_parts = [], []
        cur_s, cur_v, done = 0.0, self.v0, 0
        for _ in range(self.MAX_BLOCKS):
            if done == steps or not math.isfinite(cur_v) or self._near_the_end(cur_s):
                break
            s, v = self._block(cur_s, cur_v, steps - done)
            s_parts.append(s)
            v_parts.append(v)
            done += s.size
            cur_s, cur_v = float(s[-1]), float(v[-1])
        if done == steps and s_parts:  # the blocks cover the horizon (most plans): no loop, no empty part
            if len(s_parts) == 1:
                return s_parts[0], v_parts[0]
            return np.concatenate(s_parts), np.concatenate(v_parts)
        rest_s, rest_v = [], []
        remaining = steps - done
        while len(rest_s) < remaining:
            next_s, next_v = self._step(cur_s, cur_v)
            if _same_float(next_s, cur_s) and _same_float(next_v, cur_v):
                # A fixed point (stopped at the path's end): a step is a pure function of the
                # state, so every later one gives it again (most of a standing agent's loop).
                rest_s.extend([cur_s] * (remaining - len(rest_s)))
                rest_v.extend([cur_v] * (remaining - len(rest_v)))
                break
            cur_s, cur_v = next_s, next_v
            rest_s.append(cur_s)
            rest_v.append(cur_v)
        return (np.concatenate(s_parts + [np.array(rest_s, dtype=np.float64)]),
                np.concatenate(v_parts + [np.array(rest_v, dtype=np.float64)]))


def _same_float(a: float, b: float) -> bool:
    """``a`` and ``b`` have the same bits (equal, and zeros of one sign; NaN never)."""
    return a == b and math.copysign(1.0, a) == math.copysign(1.0, b)


def stop_profile(speed_mps: float, stop_s_m: float, limits: AccelerationLimits, steps: int = HORIZON_STEPS, *,
                 cross_s_m: float | None = None, brake_as_needed: bool = False) -> tuple[np.ndarray, np.ndarray, bool]:
    """Brake to stop at arc length ``stop_s_m`` (the cross point ``cross_s_m`` minus the margin).

    Emergency stop at a_emg when the cross point (the paper's and the spec's reading; the stop
    point itself when no cross point is given) is closer than d_emg. Otherwise ordinary braking:
    hold the current speed and brake at a_dec so as to stop at the point; when a_dec can no
    longer stop in time, brake at a_dec from now on: ordinary braking never exceeds a_dec, and
    the point comes closer until the emergency stop takes over. ``brake_as_needed`` brakes as hard
    as the stop needs, up to a_emg: for a line the vehicle must not pass (a red link, a stop
    sign), and for the other road users (reactive agents yielding, the ``p4p`` predictor's
    re-timed samples), which are not the planner's ordinary braking. Deceleration never exceeds a_emg, so a point too close is overshot:
    the plan stays physical, and the collision it leads to is what the metrics must see.
    Returns ``(s_m, speed_mps, emergency)``.
    """
    v0 = max(float(speed_mps), 0.0)
    emergency = (stop_s_m if cross_s_m is None else cross_s_m) < limits.emergency_distance_m
    t = _step_times(steps)
    if v0 <= 1e-9:
        return np.zeros(steps), np.zeros(steps), emergency
    if emergency:
        decel, cruise_s = limits.emergency_decel_mps2, 0.0
    else:
        needed = v0 * v0 / (2.0 * max(stop_s_m, 1e-9))
        ceiling = limits.emergency_decel_mps2 if brake_as_needed else limits.decel_mps2
        decel = min(max(limits.decel_mps2, needed), ceiling)
        # Hold the speed until the braking point, so the stop ends at the point (or, when the
        # deceleration allowed is not enough, brake at it from now on and overshoot).
        cruise_s = max(stop_s_m - v0 * v0 / (2.0 * decel), 0.0)
    cruise_t = cruise_s / v0
    braking_t = np.minimum(np.maximum(t - cruise_t, 0.0), v0 / decel)  # time spent braking so far (np.clip)
    speed = np.where(t <= cruise_t, v0, np.maximum(v0 - decel * braking_t, 0.0))
    s_m = np.minimum(t, cruise_t) * v0 + v0 * braking_t - 0.5 * decel * braking_t**2
    return s_m, speed, emergency


def stop_profiles(speeds_mps: np.ndarray, stop_s_m: np.ndarray, limits: AccelerationLimits,
                  steps: int = HORIZON_STEPS, *, brake_as_needed: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """``stop_profile(speeds_mps[i], stop_s_m[i], limits, steps, brake_as_needed=...)[:2]`` of
    every row at once, ``(n, steps)`` each, to the bit (the same operations elementwise; NaN
    behaves as Python's ``max``/``min`` there). The ``p4p`` predictor re-times a dozen or more
    samples per step, where per-row calls were most of the re-timing's cost."""
    speed = np.asarray(speeds_mps, dtype=np.float64)
    stop_s = np.asarray(stop_s_m, dtype=np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        v0 = np.maximum(speed, 0.0)[:, None]  # max(v, 0.0): NaN stays NaN
        emergency = (stop_s < limits.emergency_distance_m)[:, None]
        ceiling = limits.emergency_decel_mps2 if brake_as_needed else limits.decel_mps2
        needed = v0 * v0 / (2.0 * np.maximum(stop_s, 1e-9)[:, None])
        # Python's max(a_dec, needed) keeps a_dec where needed is NaN: fmax.
        decel = np.where(emergency, limits.emergency_decel_mps2, np.minimum(np.fmax(limits.decel_mps2, needed), ceiling))
        cruise_s = np.where(emergency, 0.0, np.maximum(stop_s[:, None] - v0 * v0 / (2.0 * decel), 0.0))
        t = _step_times(steps)
        cruise_t = cruise_s / v0
        braking_t = np.minimum(np.maximum(t - cruise_t, 0.0), v0 / decel)
        speed_out = np.where(t <= cruise_t, v0, np.maximum(v0 - decel * braking_t, 0.0))
        s_out = np.minimum(t, cruise_t) * v0 + v0 * braking_t - 0.5 * decel * braking_t**2
    standing = v0[:, 0] <= 1e-9
    s_out[standing], speed_out[standing] = 0.0, 0.0
    return s_out, speed_out


# -- trajectories and states ------------------------------------------------------------------
def trajectory_along(path: Path, s_m: np.ndarray, speed_mps: np.ndarray | float, *,
                     wrap_heading: bool = True, heading_on_point_rad: float | None = None) -> np.ndarray:
    """``(..., TRAJ_DIM)`` rows at arc lengths ``s_m`` ``(...)`` along ``path`` with speeds
    ``speed_mps`` (broadcast against ``s_m``); the heading is the path's just ahead of each point.

    A path's headings lie in [-pi, pi] already; ``wrap_heading`` passes them through
    ``normalize_angle`` (exactly [-pi, pi), as ``TrajColumn`` says), which also rounds them
    differently in the last bit. The planner and the physics predictor wrap; the reactive agents
    and the ``p4p`` re-timing never did, and pass False so their runs stay bit-identical (the
    realised states of reactive runs differ by 1e-14 m otherwise). A path that is a single point
    has no direction: there the heading is ``heading_on_point_rad`` (the agent's current one), and
    a caller that can meet such a path must give it (it used to default to 0, east: an agent at
    the end of its route turned its box there), so it is a ValueError to leave it out then.
    """
    s_m = np.asarray(s_m, dtype=np.float64)
    out = np.empty(s_m.shape + (TRAJ_DIM,))
    length = path.length_m
    if path.s_m[0] == 0.0:
        # Path.xy_at, straight into the columns; without its clip: np.interp gives the first
        # (last) vertex below (above) the arc lengths, as at 0 (the length) itself, and NaN stays.
        out[..., TrajColumn.X] = np.interp(s_m, path.s_m, path.points[:, 0])
        out[..., TrajColumn.Y] = np.interp(s_m, path.s_m, path.points[:, 1])
    else:
        out[..., :TrajColumn.HEADING] = path.xy_at(s_m)
    if length > 0:
        # Path.heading_at of the look-ahead arc lengths (held at the path's end), wrapped or not,
        # from its per-path tables. The hold is the index's: past the end, as at it, every
        # vertex is at or before the arc length (and NaN sorts last).
        out[..., TrajColumn.HEADING] = (path._wrapped_headings_by_vertex_count if wrap_heading else path._headings_by_vertex_count)[
            path.s_m.searchsorted(s_m + HEADING_LOOKAHEAD_M, side="right")]
    else:
        if heading_on_point_rad is None:
            raise ValueError("trajectory_along: a single-point path has no direction; pass heading_on_point_rad")
        heading = np.full(s_m.shape, heading_on_point_rad)
        out[..., TrajColumn.HEADING] = normalize_angle(heading) if wrap_heading else heading
    out[..., TrajColumn.SPEED] = speed_mps
    return out


def state_from_plan_row(row: np.ndarray, length_m: float, width_m: float) -> np.ndarray:
    """The ``(STATE_DIM,)`` state of an agent at one plan row ``(TRAJ_DIM,)``: its position and
    heading, its velocity along the heading, its box size; z and height 0 (SUMO works in 2-D)."""
    state = np.zeros(STATE_DIM)
    state[StateColumn.X] = row[TrajColumn.X]
    state[StateColumn.Y] = row[TrajColumn.Y]
    state[StateColumn.HEADING] = row[TrajColumn.HEADING]
    state[StateColumn.VX] = row[TrajColumn.SPEED] * np.cos(row[TrajColumn.HEADING])
    state[StateColumn.VY] = row[TrajColumn.SPEED] * np.sin(row[TrajColumn.HEADING])
    state[StateColumn.LENGTH] = length_m
    state[StateColumn.WIDTH] = width_m
    return state
