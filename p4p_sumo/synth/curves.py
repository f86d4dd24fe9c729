"""Centre-line construction for synthetic maps: straight segments and turning curves, sampled
the way WOMD samples lane polylines (a point about every 0.5 m).

Why a module of its own: every feature of a synthetic map (lanes, road lines, road edges) is a
polyline built from the same two primitives, and the 0.5 m sampling rule must hold for all of
them so that the converter sees what it would see in real data.
"""

from __future__ import annotations

import numpy as np

#: WOMD samples lane centre lines about every 0.5 m.
SAMPLE_SPACING_M = 0.5


def resample(points_xy: np.ndarray, spacing_m: float = SAMPLE_SPACING_M) -> np.ndarray:
    """Resample a dense polyline ``(N, 2)`` to equally spaced points (ends kept exactly).

    The number of intervals is ``ceil(length / spacing)``, so the real spacing is at most
    ``spacing_m`` and never collapses to a single point.
    """
    seg = np.hypot(*np.diff(points_xy, axis=0).T)
    arc = np.concatenate(([0.0], np.cumsum(seg)))
    length = arc[-1]
    count = max(int(np.ceil(length / spacing_m - 1e-9)), 1) + 1
    target = np.linspace(0.0, length, count)
    return np.column_stack((np.interp(target, arc, points_xy[:, 0]), np.interp(target, arc, points_xy[:, 1])))


def segment(start_xy: np.ndarray, end_xy: np.ndarray, spacing_m: float = SAMPLE_SPACING_M) -> np.ndarray:
    """A straight polyline from ``start_xy`` to ``end_xy`` sampled at ``spacing_m``."""
    return resample(np.vstack((start_xy, end_xy)), spacing_m)


def turn_curve(
    start_xy: np.ndarray,
    start_dir: np.ndarray,
    end_xy: np.ndarray,
    end_dir: np.ndarray,
    spacing_m: float = SAMPLE_SPACING_M,
) -> np.ndarray:
    """A smooth curve leaving ``start_xy`` along ``start_dir`` and reaching ``end_xy`` along
    ``end_dir`` (unit vectors): a cubic Bezier whose handle length grows with the turn angle,
    which keeps curvature moderate for turns from about 30 to 150 degrees and gives an exact
    straight line when the two ends are aligned.
    """
    chord = float(np.hypot(*(end_xy - start_xy)))
    cos_turn = float(np.clip(np.dot(start_dir, end_dir), -1.0, 1.0))
    # Handle length: 0.55 * chord for a right angle (close to a circular arc), shorter for
    # gentle turns so nearly straight movements stay nearly straight.
    handle = chord * (0.33 + 0.22 * (1.0 - cos_turn))
    c1 = start_xy + start_dir * handle
    c2 = end_xy - end_dir * handle
    t = np.linspace(0.0, 1.0, max(int(chord / 0.05), 16))[:, None]
    dense = (
        (1 - t) ** 3 * start_xy
        + 3 * (1 - t) ** 2 * t * c1
        + 3 * (1 - t) * t**2 * c2
        + t**3 * end_xy
    )
    return resample(dense, spacing_m)


def unit(angle_rad: float) -> np.ndarray:
    """Unit vector at ``angle_rad`` counter-clockwise from +x."""
    return np.array([np.cos(angle_rad), np.sin(angle_rad)])


def left_normal(direction: np.ndarray) -> np.ndarray:
    """The unit vector 90 degrees counter-clockwise of ``direction``."""
    return np.array([-direction[1], direction[0]])
