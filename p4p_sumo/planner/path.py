"""Geometric paths: polylines parameterised by arc length, and cubic Bezier joins.

A plan is a path (where) times a speed profile (when). Keeping the two apart lets the planner
revise the speed along the same path when a predicted sample says "collision", exactly as the
paper's planner does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Path:
    """A polyline ``points`` (M, 2) with cumulative arc length ``s_m`` (M,) and, per vertex, the
    speed limit ``speed_limit_mps`` (M,) of the lane it lies on."""

    points: np.ndarray
    s_m: np.ndarray
    speed_limit_mps: np.ndarray

    @classmethod
    def from_points(cls, points: np.ndarray, speed_limit_mps: np.ndarray | float) -> "Path":
        points = np.asarray(points, dtype=np.float64)
        limits = np.broadcast_to(np.asarray(speed_limit_mps, dtype=np.float64), (len(points),))
        seg = np.hypot(*np.diff(points, axis=0).T)
        keep = np.concatenate([[True], seg > 1e-6])
        points, limits = points[keep], limits[keep]
        s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
        return cls(points, s, np.array(limits))

    @property
    def length_m(self) -> float:
        return float(self.s_m[-1])

    def xy_at(self, s: np.ndarray) -> np.ndarray:
        """``(..., 2)`` points at arc lengths ``s`` (clipped to the path)."""
        s = np.clip(s, 0.0, self.length_m)
        return np.stack([np.interp(s, self.s_m, self.points[:, 0]), np.interp(s, self.s_m, self.points[:, 1])], axis=-1)

    def heading_at(self, s: np.ndarray) -> np.ndarray:
        """Direction of the segment holding each ``s`` (rad)."""
        if len(self.points) < 2:
            return np.zeros(np.shape(s))
        k = np.clip(np.searchsorted(self.s_m, s, side="right") - 1, 0, len(self.points) - 2)
        d = self.points[k + 1] - self.points[k]
        return np.arctan2(d[..., 1], d[..., 0])

    def speed_limit_at(self, s: np.ndarray) -> np.ndarray:
        k = np.clip(np.searchsorted(self.s_m, s, side="right") - 1, 0, len(self.points) - 1)
        return self.speed_limit_mps[k]

    def project(self, xy: np.ndarray) -> tuple[float, float]:
        """(arc length, distance) of the closest point of the path to ``xy``."""
        a, b = self.points[:-1], self.points[1:]
        ab = b - a
        denom = np.maximum((ab * ab).sum(axis=1), 1e-12)
        t = np.clip(((xy - a) * ab).sum(axis=1) / denom, 0.0, 1.0)
        closest = a + t[:, None] * ab
        d = np.hypot(*(closest - xy).T)
        k = int(np.argmin(d))
        return float(self.s_m[k] + t[k] * np.sqrt(denom[k])), float(d[k])

    def sub_path(self, start_s_m: float) -> "Path":
        """The path from ``start_s_m`` on, re-parameterised from 0."""
        k = int(np.searchsorted(self.s_m, start_s_m, side="right"))
        first = self.xy_at(np.array(start_s_m))
        limit0 = self.speed_limit_at(np.array(start_s_m))
        points = np.vstack([first, self.points[k:]])
        limits = np.concatenate([[limit0], self.speed_limit_mps[k:]])
        return Path.from_points(points, limits)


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
    ``join_s_m`` smoothly, then follows it (InterSim's construction, spec "Planner"):
    p1 = position, p2 = p1 + min(7 m, d/2) along the heading, p4 = the lane point at the join,
    p3 = p4 - d/4 along the lane direction there, d = |p4 - p1|."""
    p1 = np.asarray(position, dtype=np.float64)
    p4 = lane_path.xy_at(np.array(join_s_m))
    d = float(np.hypot(*(p4 - p1)))
    lane_dir = lane_path.heading_at(np.array(join_s_m))
    p2 = p1 + min(7.0, d / 2.0) * np.array([np.cos(heading_rad), np.sin(heading_rad)])
    p3 = p4 - (d / 4.0) * np.array([np.cos(lane_dir), np.sin(lane_dir)])
    curve = cubic_bezier(p1, p2, p3, p4)
    rest = lane_path.sub_path(join_s_m)
    limit0 = float(lane_path.speed_limit_at(np.array(join_s_m)))
    points = np.vstack([curve, rest.points[1:]])
    limits = np.concatenate([np.full(len(curve), limit0), rest.speed_limit_mps[1:]])
    return Path.from_points(points, limits)
