"""Oriented 2-D boxes: corners, exact overlap, swept (continuous) overlap and trajectory checks.

Everything here is plain numpy and broadcasts over leading dimensions, because the closed loop
asks the same question for 100+ agents x 6 samples x 80 steps at every 0.1 s step.

Box layout (``BoxColumn``): ``(..., 5)`` float = ``[x_m, y_m, heading_rad, length_m, width_m]``,
``x, y`` the box *centre* (as in WOMD and ``p4p_sumo.scenario``), heading counter-clockwise from
+x, length along the heading. ``boxes_from_states`` converts the ``StateColumn`` layout.

Overlap rule (``docs/metrics.md``, "Boxes and overlap": exact separating-axis test, boxes are
never shrunk):
    two boxes overlap iff their projections overlap by more than ``TOUCH_TOLERANCE_M`` on every
    separating axis. Boxes that only touch (edge to edge, corner to corner, penetration 0 up to
    float noise) do **not** overlap. The tolerance is 1 micrometre: far above the rounding noise
    of coordinates thousands of metres from the origin (~1e-12 m), far below any physical gap.

Levels (heights): boxes are 2-D, and a box's height ``z_m`` (the ``StateColumn.Z`` of its state,
m) rides beside it as a separate array, ``(...)`` for boxes and ``(..., T)`` for trajectories,
broadcast like the validity masks. Two boxes whose heights differ by more than
``VERTICAL_CLEARANCE_M`` are *vertically apart* (a car on a bridge over a road, ``vertically_apart``)
and never overlap, whatever their plan. No heights given (``None``) or a NaN height: 2-D, as before.
The converter uses the same constant for lanes (``docs/converter.md``, step 2a).

NaN never overlaps: every comparison with NaN is False, so a NaN box is "separated". Callers
should still pass validity masks, which are the documented way to exclude steps.

Trajectory checks:
    * ``trajectories_overlap_same_time``: collision in time *and* space, optionally with a
      continuous (swept) test between consecutive steps so a fast crossing between two samples
      is not missed. Used by the planner ("a predicted sample indicates a collision").
    * ``trajectories_overlap_any_time``: crossing in space at any pair of times (a *conflict*
      of the metrics, ``docs/metrics.md``: some box of one overlaps some box of the other,
      whatever the times). Uses a broad phase (trajectory bounding boxes, then per-step-pair
      bounding circles) before the exact box test, so it stays cheap when few trajectories are
      close.
"""

from __future__ import annotations

import enum
import math
from typing import NamedTuple

import numpy as np

from p4p_sumo.scenario import StateColumn

#: Penetration (m) a pair must exceed on every axis to count as overlapping; see module doc.
TOUCH_TOLERANCE_M = 1e-6

#: Two heights (m) that differ by more than this are on different levels: lanes that cross in plan
#: (the converter, ``p4p_sumo.converters.lane_graph``) and boxes that overlap in plan (everything
#: here). At-grade WOMD crossings differ by a few centimetres (the sample: at most 0.07 m over its
#: 114 crossing points), real overpasses by 4.5 m and more, and the issue's freeway map had
#: grade-separated pairs from 2 m up, so the threshold sits between (docs/converter.md, "Heights").
#: Box heights are box centres (road + half the box height), so two boxes on one road differ by
#: half their height difference (under 1 m for a car beside a truck).
VERTICAL_CLEARANCE_M = 1.5

#: Below this relative displacement (m) over a step, the sweep axis is degenerate and skipped.
_MIN_SWEEP_M = 1e-9

#: Margin (m) by which two boxes must stay farther apart at both ends of an interval than their
#: relative motion over it for the same-time test to skip the swept test of that interval. The
#: exact swept test then finds them apart on one of its axes by at least the distance over
#: sqrt(2) (its polygons' corners turn by at most 90 degrees), far above its rounding (~1e-12 m)
#: and ``TOUCH_TOLERANCE_M``: skipping changes no answer.
_SWEPT_CLEAR_MARGIN_M = 1e-3

#: Upper bound on the number of (pair, step, step) elements materialised at once in the any-time
#: broad phase (about 8 bytes x 3 arrays each), to keep memory bounded when many are close.
_PAIRWISE_CHUNK_ELEMENTS = 1 << 21


class BoxColumn(enum.IntEnum):
    """Column index of each quantity in a ``(..., 5)`` box array."""

    X = 0  # centre x, m
    Y = 1  # centre y, m
    HEADING = 2  # rad, CCW from +x
    LENGTH = 3  # along the heading, m
    WIDTH = 4  # across the heading, m


BOX_DIM = len(BoxColumn)


def boxes_from_states(states: np.ndarray) -> np.ndarray:
    """``(..., STATE_DIM)`` states in the ``StateColumn`` layout -> ``(..., 5)`` boxes."""
    states = np.asarray(states, dtype=np.float64)
    cols = [StateColumn.X, StateColumn.Y, StateColumn.HEADING, StateColumn.LENGTH, StateColumn.WIDTH]
    return states[..., cols]


def vertically_apart(z_a, z_b, clearance_m: float = VERTICAL_CLEARANCE_M) -> np.ndarray:
    """True where two heights (m, broadcast) differ by more than ``clearance_m``; False where
    either is unknown (NaN): without heights, things that meet in plan meet."""
    with np.errstate(invalid="ignore"):
        return np.abs(np.asarray(z_a, dtype=np.float64) - np.asarray(z_b, dtype=np.float64)) > clearance_m


def _at_one_level(z_a, z_b) -> np.ndarray | bool:
    """``~vertically_apart``, or True when no heights are given (the 2-D test)."""
    if z_a is None or z_b is None:
        return True
    return ~vertically_apart(z_a, z_b)


def make_boxes(x, y, heading, length, width) -> np.ndarray:
    """Stack broadcastable components into a ``(..., 5)`` box array."""
    parts = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64) for v in (x, y, heading, length, width)))
    return np.stack(parts, axis=-1)


def box_corners(x, y, heading, length, width) -> np.ndarray:
    """Corners ``(..., 4, 2)`` of oriented boxes, broadcasting over any leading shape.

    Order is counter-clockwise: front-right, front-left, rear-left, rear-right (front = the
    heading direction), so the result is a valid convex polygon for ``polygon_overlap_sat``.
    """
    x, y, heading, length, width = np.broadcast_arrays(
        *(np.asarray(v, dtype=np.float64) for v in (x, y, heading, length, width))
    )
    c, s = np.cos(heading), np.sin(heading)
    # Local corner offsets (along, across) in CCW order.
    along = np.array([0.5, 0.5, -0.5, -0.5])
    across = np.array([-0.5, 0.5, 0.5, -0.5])
    lon = length[..., None] * along  # (..., 4)
    lat = width[..., None] * across
    cx = x[..., None] + lon * c[..., None] - lat * s[..., None]
    cy = y[..., None] + lon * s[..., None] + lat * c[..., None]
    return np.stack([cx, cy], axis=-1)


def corners_of(boxes: np.ndarray) -> np.ndarray:
    """``box_corners`` of a ``(..., 5)`` box array."""
    b = np.asarray(boxes, dtype=np.float64)
    return box_corners(b[..., 0], b[..., 1], b[..., 2], b[..., 3], b[..., 4])


def _interval_overlap(lo_a, hi_a, lo_b, hi_b):
    """Length of the intersection of [lo_a, hi_a] and [lo_b, hi_b] (negative when apart)."""
    return np.minimum(hi_a, hi_b) - np.maximum(lo_a, lo_b)


def _box_sat_penetration_m(a: np.ndarray, b: np.ndarray, motion_ab: np.ndarray | None) -> np.ndarray:
    """Smallest projection overlap (m) over the separating axes of box ``a`` swept by
    ``motion_ab`` (``(..., 2)``, the displacement of ``a`` relative to ``b``) against box ``b``.

    The sweep of a box along a segment is the Minkowski sum box + segment: a convex polygon whose
    edges are parallel to the box's edges or to the segment. So the candidate axes are the two
    axes of each box plus the segment's normal, and SAT on them is exact. ``motion_ab=None``
    means no motion (the plain box-box test, four axes). Positive result = overlap; for the
    static case it is the minimum translation distance that separates the boxes.

    The axes are stacked along a leading axis and projected in one pass (the closed loop calls
    this with a few dozen boxes at a time, where numpy's per-call cost is most of it): every
    element goes through the arithmetic a per-axis pass would run, and the minimum over the
    axes is taken in their order, so the bits are the per-axis ones.
    """
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    dx = b[..., 0] - a[..., 0]
    dy = b[..., 1] - a[..., 1]
    ca, sa = np.cos(a[..., 2]), np.sin(a[..., 2])
    cb, sb = np.cos(b[..., 2]), np.sin(b[..., 2])
    hla, hwa = 0.5 * a[..., 3], 0.5 * a[..., 4]
    hlb, hwb = 0.5 * b[..., 3], 0.5 * b[..., 4]
    # Relative orientation terms: |cos(hb - ha)| and |sin(hb - ha)| are all a box needs to
    # project itself on the other box's axes.
    cos_d = np.abs(ca * cb + sa * sb)
    sin_d = np.abs(sb * ca - cb * sa)

    # The axes (a's two, b's two): each one's direction and the two boxes' half extents along it.
    axes = [(ca, sa, hla, hlb * cos_d + hwb * sin_d), (-sa, ca, hwa, hlb * sin_d + hwb * cos_d),
            (cb, sb, hla * cos_d + hwa * sin_d, hlb), (-sb, cb, hla * sin_d + hwa * cos_d, hwb)]
    if motion_ab is None:
        pen = None
        for nx, ny, ra, rb in axes:
            axis_pen = ra + rb - np.abs(dx * nx + dy * ny)  # centre gap of b minus a on the axis
            pen = axis_pen if pen is None else np.minimum(pen, axis_pen)
        return pen
    motion_ab = np.asarray(motion_ab, dtype=np.float64)
    mx, my = motion_ab[..., 0], motion_ab[..., 1]
    norm = np.hypot(mx, my)
    moving = norm > _MIN_SWEEP_M
    safe = np.where(moving, norm, 1.0)
    nx, ny = -my / safe, mx / safe  # the sweep's normal: the fifth axis
    axes.append((nx, ny, hla * np.abs(ca * nx + sa * ny) + hwa * np.abs(-sa * nx + ca * ny),
                 hlb * np.abs(cb * nx + sb * ny) + hwb * np.abs(-sb * nx + cb * ny)))
    # The five axes stacked on a leading axis (broadcast on assignment) and projected in one
    # pass: the swept test has twice the terms per axis, and numpy's per-call cost on the few
    # dozen boxes the closed loop tests at a time was most of it. Every element goes through
    # the arithmetic of a per-axis pass, and the minimum over the axes is taken in their order.
    stacked = np.empty((4, len(axes)) + dx.shape)
    for k, axis in enumerate(axes):
        for part, value in zip(stacked, axis):
            part[k] = value
    nx, ny, ra, rb = stacked
    gap = dx * nx + dy * ny  # centre gap of b minus a, and a's sweep offset, on each axis
    m = mx * nx + my * ny
    pens = _interval_overlap(np.minimum(m, 0.0) - ra, np.maximum(m, 0.0) + ra, gap - rb, gap + rb)
    pens[4] = np.where(moving, pens[4], np.inf)
    pen = pens[0]
    for k in range(1, len(axes)):
        pen = np.minimum(pen, pens[k])
    return pen


def boxes_penetration_m(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Separating-axis penetration (m) of boxes ``a`` and ``b`` (``(..., 5)``, broadcast).

    Positive: they overlap and this is the shortest translation that separates them. Zero:
    touching. Negative: separated, and its magnitude is the gap along the best separating axis
    (a lower bound on the Euclidean gap). NaN in -> NaN out.
    """
    return _box_sat_penetration_m(a, b, None)


def boxes_overlap(a: np.ndarray, b: np.ndarray, tolerance_m: float = TOUCH_TOLERANCE_M,
                  z_a=None, z_b=None) -> np.ndarray:
    """Exact oriented-box overlap ``(...)`` bool of ``(..., 5)`` boxes broadcast together.

    No shrinking. Touching boxes (penetration <= ``tolerance_m``) do not overlap. With heights
    ``z_a``/``z_b`` ``(...)``, boxes vertically apart do not overlap either.
    """
    return (_box_sat_penetration_m(a, b, None) > tolerance_m) & _at_one_level(z_a, z_b)


def path_boxes_meeting_box(path_boxes: np.ndarray, box: np.ndarray, tolerance_m: float = TOUCH_TOLERANCE_M) -> np.ndarray:
    """``(T,)`` bool: the boxes of ``path_boxes`` ``(T, 5)`` that overlap ``box`` ``(5,)``
    (``boxes_overlap``; NaN boxes never do), i.e. ``touched_a`` of ``trajectories_overlap_any_time``
    of the path against the one-box trajectory ``box[None]``, without the general test's set-up
    (most of its cost for one box). Only the path's boxes whose bounding circle meets the box's
    get the exact test (a pair whose circles are apart is apart)."""
    path_boxes = np.asarray(path_boxes, dtype=np.float64)
    box = np.asarray(box, dtype=np.float64)
    reach = _half_diagonal_m(path_boxes) + _half_diagonal_m(box)
    dx = path_boxes[:, BoxColumn.X] - box[BoxColumn.X]
    dy = path_boxes[:, BoxColumn.Y] - box[BoxColumn.Y]
    touched = np.zeros(path_boxes.shape[0], dtype=bool)
    with np.errstate(invalid="ignore"):
        near = np.flatnonzero(dx * dx + dy * dy <= reach * reach + tolerance_m)
    if near.size:
        touched[near] = boxes_overlap(path_boxes[near], box, tolerance_m)
    return touched


def box_meets_path(path_boxes: np.ndarray, box: np.ndarray, tolerance_m: float = TOUCH_TOLERANCE_M) -> bool:
    """Does ``box`` ``(5,)`` overlap any box of ``path_boxes`` ``(T, 5)``
    (``path_boxes_meeting_box`` of any step)? ``trajectories_overlap_any_time`` of a one-box
    trajectory against a path, answered as one bool: the reactive agents ask it of another
    party's box against a plan a few times per re-planned agent and step."""
    return bool(path_boxes_meeting_box(path_boxes, box, tolerance_m).any())


#: Margin (m) by which ``_separated_on_axes_of_a`` wants a gap beyond the bound: far above the
#: rounding of the SAT's own projections (~1e-12 m at map coordinates), so a pair it calls
#: separated is one the exact test calls separated too, to the bit.
_REJECT_MARGIN_M = 1e-3


def _separated_on_axes_of_a(a: np.ndarray, cos_a: np.ndarray, sin_a: np.ndarray, b: np.ndarray,
                            radius_b_m: np.ndarray, tolerance_m: float = TOUCH_TOLERANCE_M) -> np.ndarray:
    """``(n,)`` True where box ``b`` (``(n, 5)``), even as its bounding circle ``radius_b_m``, is
    apart from box ``a`` along one of ``a``'s two axes (``cos_a``, ``sin_a``: of a's headings) by
    more than ``_REJECT_MARGIN_M``.

    A cheap, exact prefilter for ``boxes_overlap``: b's projection on any axis is at most its
    half-diagonal, so such a pair is apart on that axis by more than the margin, its exact SAT
    penetration is below zero by far more than the rounding, and ``boxes_overlap`` says False
    for it. Needs only a's cos/sin (computed once per box row by the caller), none of b's. NaN
    never rejects (the exact test then says False itself)."""
    return _apart_on_axes_of_a(b[:, 0] - a[:, 0], b[:, 1] - a[:, 1], cos_a, sin_a, 0.5 * a[:, BoxColumn.LENGTH],
                               0.5 * a[:, BoxColumn.WIDTH], radius_b_m, tolerance_m)


def _apart_on_axes_of_a(dx, dy, cos_a, sin_a, half_length_a_m, half_width_a_m, radius_b_m,
                        tolerance_m: float = TOUCH_TOLERANCE_M) -> np.ndarray:
    """``_separated_on_axes_of_a`` from its parts: the centre offsets ``dx``, ``dy`` of b from a
    and a's frame and half sizes (the any-time test gathers them per step pair, not whole boxes)."""
    bound = radius_b_m + (_REJECT_MARGIN_M + tolerance_m)
    with np.errstate(invalid="ignore"):
        return (np.abs(dx * cos_a + dy * sin_a) > half_length_a_m + bound) | (
            np.abs(dy * cos_a - dx * sin_a) > half_width_a_m + bound
        )


def swept_boxes_overlap(
    a0: np.ndarray,
    a1: np.ndarray,
    b0: np.ndarray,
    b1: np.ndarray,
    tolerance_m: float = TOUCH_TOLERANCE_M,
) -> np.ndarray:
    """Do boxes ``a`` and ``b`` touch at any time while moving from step 0 to step 1?

    Positions are interpolated linearly between the two steps. For a translation the test is
    exact *in time*: ``a(s)`` and ``b(s)`` meet for some s in [0, 1] iff box ``a0`` swept by the
    relative displacement ``(a1 - a0) - (b1 - b0)`` meets box ``b0``. Two agents that pass the same
    spot a fraction of a step apart are therefore not reported (a hull-of-both-steps test would
    report them, and would also flag a car following another closer than speed x 0.1 s).

    Rotation during the step is handled by running the test twice, with the orientations of
    step 0 and of step 1 held (both endpoints are then exact); in between the orientation error
    is at most the heading change over the step (about 0.05 rad at 0.5 rad/s), which moves a
    5 m car's corner by about 0.1 m.
    """
    a0, a1, b0, b1 = (np.asarray(v, dtype=np.float64) for v in (a0, a1, b0, b1))
    motion = (a1[..., :2] - a0[..., :2]) - (b1[..., :2] - b0[..., :2])
    # Both halves in one elementwise pass: the same arithmetic per element, half the numpy calls
    # (the closed loop calls this with a few dozen pairs at a time, where the calls dominate).
    shape = motion.shape[:-1]

    def halves(first, second, dim=BOX_DIM):
        both = np.empty((2,) + shape + (dim,))
        both[0], both[1] = first, second  # broadcast on assignment
        return both

    pen = _box_sat_penetration_m(halves(a0, a1), halves(b0, b1), halves(motion, -motion, 2))
    return (pen[0] > tolerance_m) | (pen[1] > tolerance_m)


def polygon_overlap_sat(
    poly_a: np.ndarray, poly_b: np.ndarray, tolerance_m: float = TOUCH_TOLERANCE_M
) -> np.ndarray:
    """Overlap of convex polygons ``(..., N, 2)`` and ``(..., M, 2)`` by the separating axis test.

    Vertices in order (either orientation). Repeated vertices are allowed: zero-length edges
    give no axis. Same touching rule as ``boxes_overlap``. For non-convex input the result is
    that of the convex hulls only when every hull edge is a polygon edge, so pass convex
    polygons.
    """
    pa = np.asarray(poly_a, dtype=np.float64)
    pb = np.asarray(poly_b, dtype=np.float64)
    # Centre both on a common point so large map offsets do not cost precision.
    origin = pa[..., :1, :]
    pa = pa - origin
    pb = pb - origin

    def normals(p):
        edge = np.roll(p, -1, axis=-2) - p
        length = np.hypot(edge[..., 0], edge[..., 1])
        ok = length > _MIN_SWEEP_M
        safe = np.where(ok, length, 1.0)
        n = np.stack([-edge[..., 1] / safe, edge[..., 0] / safe], axis=-1)
        return n, ok

    na, oka = normals(pa)
    nb, okb = normals(pb)
    lead = np.broadcast_shapes(na.shape[:-2], nb.shape[:-2])
    axes = np.concatenate(
        [np.broadcast_to(na, lead + na.shape[-2:]), np.broadcast_to(nb, lead + nb.shape[-2:])], axis=-2
    )
    axis_ok = np.concatenate(
        [np.broadcast_to(oka, lead + oka.shape[-1:]), np.broadcast_to(okb, lead + okb.shape[-1:])], axis=-1
    )
    proj_a = np.einsum("...nd,...kd->...kn", pa, axes)  # (..., axes, N)
    proj_b = np.einsum("...md,...kd->...km", pb, axes)
    pen = _interval_overlap(proj_a.min(-1), proj_a.max(-1), proj_b.min(-1), proj_b.max(-1))
    pen = np.where(axis_ok, pen, np.inf)
    return pen.min(axis=-1) > tolerance_m


# --------------------------------------------------------------------------------------------
# Trajectories
# --------------------------------------------------------------------------------------------


class SameTimeOverlap(NamedTuple):
    """Result of ``trajectories_overlap_same_time``.

    ``first_step`` (int64, -1 if none): the first step k at which the two touch, or during the
    interval (k, k+1) when the swept test is on. It is the last sampled step *before* contact
    begins (or the contact step itself when they already touch there), which is the
    conservative reference for a stop point.
    """

    overlap: np.ndarray  # (...) bool
    first_step: np.ndarray  # (...) int64


class AnyTimeOverlap(NamedTuple):
    """Result of ``trajectories_overlap_any_time`` (crossing in space at any pair of times).

    ``touched_a[..., i]``: box ``a[i]`` overlaps some valid box of ``b`` (the part of ``a``'s path
    in the crossing region); ``touched_b`` likewise. ``first_step_a``/``first_step_b``: the
    first such step of each (-1 if none), i.e. when each first enters the other's path.
    ``cross_pair[..., :]`` = ``(first_step_a, j)`` with j the first step of ``b`` overlapping
    ``a[first_step_a]``: the first cross point along ``a`` ((-1, -1) if none).
    """

    overlap: np.ndarray  # (...) bool
    first_step_a: np.ndarray  # (...) int64
    first_step_b: np.ndarray  # (...) int64
    cross_pair: np.ndarray  # (..., 2) int64
    touched_a: np.ndarray  # (..., Ta) bool
    touched_b: np.ndarray  # (..., Tb) bool


def _valid_or_finite(traj: np.ndarray, valid: np.ndarray | None) -> np.ndarray:
    """Caller's mask AND "no NaN/inf in the row". The row sum by a matrix-vector product is a
    NaN/inf detector about 7x faster than ``isfinite(...).all(-1)`` on the strided last axis."""
    finite = np.isfinite(traj @ np.ones(traj.shape[-1]))
    return finite if valid is None else np.asarray(valid, dtype=bool) & finite


def _broadcast_read_only(x: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
    """``np.broadcast_to(x, shape)``: a read-only view of ``x`` (``x`` itself, viewed, where it has
    the shape already: the same array without broadcast_to's Python-level cost, a few
    microseconds a call, several calls per overlap test)."""
    if x.shape != shape:
        return np.broadcast_to(x, shape)
    view = x.view()
    view.flags.writeable = False
    return view


def _half_diagonal_m(boxes: np.ndarray) -> np.ndarray:
    """Radius of the circle around each box: a safe bound for the broad phase."""
    return 0.5 * np.sqrt(boxes[..., BoxColumn.LENGTH] ** 2 + boxes[..., BoxColumn.WIDTH] ** 2)


class _FlatPair(NamedTuple):
    """Both sides flattened over their own leading shapes, plus the map from each element of
    the broadcast batch to its trajectory on each side. Broadcasting happens on indices, so a
    single ego plan is never copied once per agent sample."""

    a: np.ndarray  # (Na, Ta, 5)
    valid_a: np.ndarray  # (Na, Ta)
    b: np.ndarray  # (Nb, Tb, 5)
    valid_b: np.ndarray  # (Nb, Tb)
    ia_of: np.ndarray  # (N,) index into a for each batch element
    ib_of: np.ndarray  # (N,)
    lead: tuple[int, ...]  # broadcast batch shape, N = prod(lead)
    z_a: np.ndarray | None = None  # (Na, Ta) box heights, None: 2-D
    z_b: np.ndarray | None = None  # (Nb, Tb)

    def at_one_level(self, ia: np.ndarray, i: np.ndarray, ib: np.ndarray, j: np.ndarray) -> np.ndarray | bool:
        """Step ``i`` of a-trajectory ``ia`` and step ``j`` of b-trajectory ``ib`` are not
        vertically apart (True everywhere without heights)."""
        if self.z_a is None or self.z_b is None:
            return True
        return ~vertically_apart(self.z_a[ia, i], self.z_b[ib, j])


def _flat_heights(z, lead: tuple[int, ...], num_steps: int) -> np.ndarray | None:
    if z is None:
        return None
    return np.broadcast_to(np.asarray(z, dtype=np.float64), lead + (num_steps,)).reshape(-1, num_steps)


class BoxTrajectories(NamedTuple):
    """``(N, T, 5)`` box trajectories with what every overlap test derives from them (validity
    including "no NaN", step radii, bounding boxes) computed once.

    The reactive policy tests one plan after another against the same everyone's-future boxes
    several times a step; passing them prepared as ``traj_b`` (with ``valid_b=None``) spares each
    call those passes over all ``N x T`` boxes. ``only(rows)`` restricts them to some rows: the
    same results as passing ``valid & rows[:, None]`` to the plain test.
    """

    boxes: np.ndarray  # (N, T, 5)
    valid: np.ndarray  # (N, T) bool: the caller's mask AND finite
    radius_m: np.ndarray  # (N, T) half-diagonals (``_half_diagonal_m``)
    aabb: np.ndarray  # (N, 4) ``_trajectory_aabb`` over the valid steps

    @classmethod
    def prepare(cls, boxes: np.ndarray, valid: np.ndarray | None = None,
                leading_aabb: np.ndarray | None = None) -> BoxTrajectories:
        """``leading_aabb`` ``(k, 4)``: the bounding boxes of the first k rows, known already
        (``window_aabbs`` of the trajectories they are windows of); the others are made."""
        boxes = np.asarray(boxes, dtype=np.float64)
        if boxes.ndim != 3 or boxes.shape[-1] != BOX_DIM:
            raise ValueError(f"prepared box trajectories must be (N, T, {BOX_DIM}), got {boxes.shape}")
        ok = _broadcast_read_only(_valid_or_finite(boxes, valid), boxes.shape[:-1])
        radius = _half_diagonal_m(boxes)
        if leading_aabb is None:
            return cls(boxes, ok, radius, _trajectory_aabb(boxes, ok, radius))
        known = leading_aabb.shape[0]
        aabb = np.empty((boxes.shape[0], 4))
        aabb[:known] = leading_aabb
        aabb[known:] = _trajectory_aabb(boxes[known:], ok[known:], radius[known:])
        return cls(boxes, ok, radius, aabb)

    @classmethod
    def of_one_size(cls, boxes: np.ndarray, centre_bounds_m: np.ndarray | None = None) -> BoxTrajectories:
        """``prepare(boxes)`` of ``(N, T, 5)`` trajectories whose boxes keep the size of their
        first step (``trajectory.trajectory_boxes`` of one size per trajectory: an agent's
        samples), to the bit, for fewer passes over the ``N x T`` steps: each radius from the
        first step (read-only, broadcast along the steps), and with ``centre_bounds_m`` ``(N, 4)``
        (``centre_bounds`` of the centres) each bounding box without a pass: the extremes of the
        centres widened by the radius, as ``_trajectory_aabb`` makes it (rounding is monotone, so
        ``min(x - r)`` is ``min(x) - r``). Trajectories with a NaN or infinite step are
        ``prepare``'s (predicted samples never are: ``Prediction.validate``)."""
        boxes = np.asarray(boxes, dtype=np.float64)
        if boxes.ndim != 3 or boxes.shape[-1] != BOX_DIM:
            raise ValueError(f"prepared box trajectories must be (N, T, {BOX_DIM}), got {boxes.shape}")
        ok = _valid_or_finite(boxes, None)
        if not ok.all():  # a NaN size is no size of the trajectory's: every step's own, as prepare
            return cls.prepare(boxes)
        radius = np.broadcast_to(_half_diagonal_m(boxes[:, :1]), ok.shape)
        if centre_bounds_m is None or boxes.shape[1] == 0:
            return cls(boxes, ok, radius, _trajectory_aabb(boxes, ok, radius))
        bounds = np.asarray(centre_bounds_m, dtype=np.float64).reshape(boxes.shape[0], 4)
        r = radius[:, :1]
        aabb = np.empty((boxes.shape[0], 4))
        aabb[:, :2] = bounds[:, :2] - r
        aabb[:, 2:] = bounds[:, 2:] + r
        return cls(boxes, ok, radius, aabb)

    @property
    def shape(self) -> tuple[int, ...]:
        """The boxes' shape: the trajectories stand for their boxes (``np.shape`` of them)."""
        return self.boxes.shape

    def column(self) -> BoxTrajectories:
        """The same trajectories with an axis of one after the first (boxes ``(N, 1, T, 5)``),
        as ``traj_a`` of ``trajectories_overlap_same_time``: each of them against every one of
        ``traj_b``, its set-up (validity, radii, bounding boxes) already made."""
        return BoxTrajectories(self.boxes[:, None], self.valid[:, None], self.radius_m[:, None], self.aabb[:, None])

    def only(self, rows: np.ndarray) -> BoxTrajectories:
        """The same trajectories with every step of the rows not in ``rows`` (``(N,)`` bool)
        invalid (their bounding boxes empty, as ``_trajectory_aabb`` makes them)."""
        rows = np.asarray(rows, dtype=bool)
        empty = np.array([np.inf, np.inf, -np.inf, -np.inf])
        return self._replace(valid=self.valid & rows[:, None], aabb=np.where(rows[:, None], self.aabb, empty))


def _flatten_pair(traj_a, traj_b, valid_a, valid_b, z_a=None, z_b=None) -> _FlatPair:
    if isinstance(traj_b, BoxTrajectories):
        if valid_b is not None:
            raise ValueError("prepared box trajectories carry their own validity: restrict them with only()")
        b, vb = traj_b.boxes, traj_b.valid  # already "valid and finite"
    else:
        b = np.asarray(traj_b, dtype=np.float64)
        vb = None
    a = np.asarray(traj_a, dtype=np.float64)
    if a.shape[-1] != BOX_DIM or b.shape[-1] != BOX_DIM or a.ndim < 2 or b.ndim < 2:
        raise ValueError(f"trajectories must be (..., T, {BOX_DIM}), got {a.shape} and {b.shape}")
    va = _valid_or_finite(a, valid_a)
    vb = _valid_or_finite(b, valid_b) if vb is None else vb
    ta, tb = a.shape[-2], b.shape[-2]
    lead_a = _lead_shape(a.shape[:-2], va.shape[:-1], z_a)
    lead_b = _lead_shape(b.shape[:-2], vb.shape[:-1], z_b)
    lead = lead_a if lead_a == lead_b else np.broadcast_shapes(lead_a, lead_b)
    return _FlatPair(
        a=_flat_rows(a, lead_a, (ta, BOX_DIM)),
        valid_a=_flat_rows(va, lead_a, (ta,)),
        b=_flat_rows(b, lead_b, (tb, BOX_DIM)),
        valid_b=_flat_rows(vb, lead_b, (tb,)),
        ia_of=_batch_index(lead_a, lead),
        ib_of=_batch_index(lead_b, lead),
        lead=lead,
        z_a=None if z_b is None else _flat_heights(z_a, lead_a, ta),
        z_b=None if z_a is None else _flat_heights(z_b, lead_b, tb),
    )


# The closed loop flattens a few dozen small pairs per step; these skip numpy's broadcasting
# calls (several microseconds each) where the shapes already agree, with the same arrays out.
def _lead_shape(boxes_lead: tuple[int, ...], valid_lead: tuple[int, ...], z) -> tuple[int, ...]:
    """The leading (batch) shape of one side: its boxes', validity's and heights' broadcast."""
    z_lead = () if z is None else np.shape(z)[:-1]
    if boxes_lead == valid_lead and (z is None or z_lead == boxes_lead):
        return boxes_lead
    return np.broadcast_shapes(boxes_lead, valid_lead, z_lead)


def _flat_rows(x: np.ndarray, lead: tuple[int, ...], tail: tuple[int, ...]) -> np.ndarray:
    """``x`` broadcast to ``lead + tail`` as ``(prod(lead),) + tail`` rows, read-only (a view
    unless ``x`` itself had to be broadcast)."""
    if x.shape != lead + tail:
        x = np.broadcast_to(x, lead + tail)
    rows = x.reshape((-1,) + tail)
    if rows.flags.writeable:
        rows = rows.view()
        rows.flags.writeable = False
    return rows


def _batch_index(own: tuple[int, ...], lead: tuple[int, ...]) -> np.ndarray:
    """``(prod(lead),)`` index of one side's trajectory for each element of the broadcast batch."""
    if own == lead:
        return np.arange(math.prod(own))
    index = np.empty(lead, dtype=np.int64)  # filled by broadcast on assignment: np.broadcast_to's
    index[...] = np.arange(math.prod(own)).reshape(own)  # values, without its Python-level cost
    return index.reshape(-1)


def _b_radius_and_aabb(fp: _FlatPair, traj_b) -> tuple[np.ndarray, np.ndarray]:
    """The b side's step radii and trajectory bounding boxes: the prepared ones when ``traj_b``
    is ``BoxTrajectories`` (and was not broadcast to more rows), else computed here."""
    if isinstance(traj_b, BoxTrajectories) and fp.b.shape[0] == traj_b.boxes.shape[0]:
        return traj_b.radius_m, traj_b.aabb
    rb_all = _half_diagonal_m(fp.b)
    return rb_all, _trajectory_aabb(fp.b, fp.valid_b, rb_all)


def _a_radius_and_aabb(fp: _FlatPair, prepared_a: BoxTrajectories | None) -> tuple[np.ndarray, np.ndarray]:
    """The a side's step radii and trajectory bounding boxes of the same-time test: the prepared
    ones (flattened as ``_flatten_pair`` flattens the boxes) when ``traj_a`` was
    ``BoxTrajectories`` and was not broadcast to more rows, else computed here. The same bits:
    a row's radii and bounding box are its own (``BoxTrajectories.prepare``)."""
    if prepared_a is not None and fp.a.shape[0] == math.prod(prepared_a.boxes.shape[:-2]):
        return prepared_a.radius_m.reshape(fp.a.shape[:-1]), prepared_a.aabb.reshape(-1, 4)
    ra_all = _half_diagonal_m(fp.a)
    return ra_all, _trajectory_aabb(fp.a, fp.valid_a, ra_all)


def centre_bounds(x_m: np.ndarray, y_m: np.ndarray) -> np.ndarray:
    """``(..., 4)`` = xmin, ymin, xmax, ymax over the last axis of centres ``x_m``, ``y_m``
    ``(..., T)`` (``np.fmin`` / ``np.fmax``: NaN centres skipped, NaN where all are). The bounds
    of a group of trajectories are those of their bounds (``np.fmin`` over them), to the bit."""
    x, y = np.asarray(x_m, dtype=np.float64), np.asarray(y_m, dtype=np.float64)
    return np.stack([np.fmin.reduce(x, axis=-1), np.fmin.reduce(y, axis=-1), np.fmax.reduce(x, axis=-1),
                     np.fmax.reduce(y, axis=-1)], axis=-1)


def rows_that_may_meet(traj_a: np.ndarray, x_b_m: np.ndarray, y_b_m: np.ndarray, radius_b_m: np.ndarray) -> np.ndarray:
    """``(N,)`` rows of box trajectories ``b`` (``(N, ..., T)`` centres ``x_b_m``, ``y_b_m``: an
    agent's samples) that can hold a trajectory meeting ``traj_a`` ``(T, 5)`` (one plan) at all.
    ``radius_b_m`` ``(N,)``: at least the half-diagonal of every box of the row (its agent's box).

    A broad phase by rows for ``trajectories_overlap_same_time`` and ``_any_time``: a row whose
    centres, widened by its radius, stay clear of the plan's trajectory bounding box (the one
    those tests use) holds no trajectory whose bounding box meets it, so those tests would find
    nothing in it. Testing only the other rows gives their answers to the bit, for one pass over
    the rows' centres instead of every per-trajectory pass (the planner's 100 agents x 6 samples
    x 80 steps, of which a few agents come near). NaN centres are skipped, as the tests skip
    them; a row with none known, or a NaN radius, counts as near."""
    rows = x_b_m.shape[0]
    x = np.ascontiguousarray(x_b_m, dtype=np.float64).reshape(rows, -1)
    y = np.ascontiguousarray(y_b_m, dtype=np.float64).reshape(rows, -1)
    if x.shape[1] == 0:
        return np.zeros(rows, dtype=bool)
    return rows_whose_centres_may_meet(traj_a, centre_bounds(x, y), radius_b_m)


def rows_whose_centres_may_meet(traj_a: np.ndarray, centre_bounds_b_m: np.ndarray, radius_b_m: np.ndarray) -> np.ndarray:
    """``rows_that_may_meet`` from each row's ``centre_bounds`` ``(N, 4)`` (of all its centres),
    when the caller has them (the closed loop makes the samples' once a step)."""
    a = np.asarray(traj_a, dtype=np.float64)
    aabb_a = _trajectory_aabb(a, _valid_or_finite(a, None), _half_diagonal_m(a))
    bounds = np.asarray(centre_bounds_b_m, dtype=np.float64)
    radius = np.asarray(radius_b_m, dtype=np.float64)
    lo_x, lo_y, hi_x, hi_y = bounds[:, 0], bounds[:, 1], bounds[:, 2], bounds[:, 3]
    meet = ((lo_x - radius <= aabb_a[2]) & (aabb_a[0] <= hi_x + radius)
            & (lo_y - radius <= aabb_a[3]) & (aabb_a[1] <= hi_y + radius))
    return meet | np.isnan(lo_x + lo_y + radius)


def _aabb_candidates(aabb_a: np.ndarray, aabb_b: np.ndarray, ia_of, ib_of) -> np.ndarray:
    """Flat batch indices whose two trajectory bounding boxes intersect."""
    box_a = aabb_a[ia_of]
    box_b = aabb_b[ib_of]
    return np.flatnonzero(
        (box_a[:, 0] <= box_b[:, 2])
        & (box_b[:, 0] <= box_a[:, 2])
        & (box_a[:, 1] <= box_b[:, 3])
        & (box_b[:, 1] <= box_a[:, 3])
    )


def trajectories_overlap_same_time(
    traj_a: np.ndarray,
    traj_b: np.ndarray,
    valid_a: np.ndarray | None = None,
    valid_b: np.ndarray | None = None,
    swept: bool = True,
    tolerance_m: float = TOUCH_TOLERANCE_M,
    z_a: np.ndarray | None = None,
    z_b: np.ndarray | None = None,
    skip_pairs: np.ndarray | None = None,
) -> SameTimeOverlap:
    """Do two box trajectories ``(..., T, 5)`` collide at the same step (time and space)?

    Leading dimensions broadcast (e.g. one ego plan ``(T, 5)`` against predictions
    ``(A, K, T, 5)``). ``valid_*`` ``(..., T)`` bool (default: rows without NaN). A step counts
    when both are valid there; with ``swept=True`` each interval (k, k+1) where both are valid
    at both ends is also checked continuously (``swept_boxes_overlap``). Heights ``z_*``
    ``(..., T)`` (default None: 2-D): a step whose boxes are vertically apart is no contact, an
    interval only when they are apart at both its ends. ``skip_pairs`` (bool, broadcast to the
    result's shape; default None: none): pairs the caller does not read, left untested (no
    overlap, first step -1), e.g. each plan against itself when a batch tests plans against
    themselves; every other pair's answer is the same to the bit (a pair's answer depends on its
    two trajectories alone). Either side may be ``BoxTrajectories`` (with its ``valid_*`` None):
    its set-up is taken, not made again (``BoxTrajectories.column`` for each of several
    trajectories against every one of the other side).

    Broad phase: trajectories whose bounding boxes (of the step circles, which also contain
    everything swept between steps) do not meet are dropped whole; for the rest, a step or an
    interval gets the exact test only if the centres are within the sum of the half-diagonals
    (plus twice the relative displacement, for an interval).
    """
    prepared_a = None
    if isinstance(traj_a, BoxTrajectories):
        if valid_a is not None:
            raise ValueError("prepared box trajectories carry their own validity: restrict them with only()")
        prepared_a, traj_a, valid_a = traj_a, traj_a.boxes, traj_a.valid  # valid: "valid and finite" already
    fp = _flatten_pair(traj_a, traj_b, valid_a, valid_b, z_a, z_b)
    num_steps = fp.a.shape[-2]
    if fp.b.shape[-2] != num_steps:
        raise ValueError(f"same-time check needs equal horizons, got {num_steps} and {fp.b.shape[-2]}")
    ra_all, aabb_a = _a_radius_and_aabb(fp, prepared_a)
    rb_all, aabb_b = _b_radius_and_aabb(fp, traj_b)
    cand = _aabb_candidates(aabb_a, aabb_b, fp.ia_of, fp.ib_of)
    if skip_pairs is not None:
        cand = cand[~np.broadcast_to(np.asarray(skip_pairs, dtype=bool), fp.lead).reshape(-1)[cand]]
    num_pairs = fp.ia_of.size
    overlap = np.zeros(num_pairs, dtype=bool)
    first = np.full(num_pairs, -1, dtype=np.int64)
    if cand.size:
        ia, ib = fp.ia_of[cand], fp.ib_of[cand]
        # One a trajectory (the planner's and the reactive policy's one plan against many): its
        # rows ``(1, T, ...)`` broadcast against the candidates' instead of copied once per
        # candidate, and its box rows gathered by step alone: the same values, element for element.
        one_a = fp.a.shape[0] == 1
        of_a = slice(0, 1) if one_a else ia
        a, b = fp.a[of_a], fp.b[ib]  # (n or 1, T, 5), (n, T, 5): candidates only
        a_rows, b_rows = a.reshape(-1, BOX_DIM), b.reshape(-1, BOX_DIM)
        both = fp.valid_a[of_a] & fp.valid_b[ib]
        steps = np.arange(num_steps)
        level = fp.at_one_level(ia[:, None], steps, ib[:, None], steps)  # (n, T) or True
        reach = ra_all[of_a] + rb_all[ib]
        dist = np.hypot(b[..., 0] - a[..., 0], b[..., 1] - a[..., 1])
        hits = np.zeros(both.shape, dtype=bool)

        with np.errstate(invalid="ignore"):
            near = both & level & (dist <= reach + tolerance_m)
        idx = np.nonzero(near)
        # A lower bound (m) on the distance between the two boxes at each step: their circles'
        # (negative where those meet), or better, the separation the exact test found on its
        # axes (NaN where a box is).
        gap_m = dist - reach
        if idx[0].size:
            rows = idx[0] * num_steps + idx[1]  # flat rows: np.take gathers faster than 2-D indexing
            penetration = _box_sat_penetration_m(np.take(a_rows, idx[1] if one_a else rows, axis=0),
                                                 np.take(b_rows, rows, axis=0), None)
            hits[idx] = penetration > tolerance_m  # ``boxes_overlap``
            gap_m[idx] = np.maximum(gap_m[idx], -penetration)

        if swept and num_steps > 1:
            both_iv = both[:, :-1] & both[:, 1:]
            if level is not True:
                both_iv = both_iv & (level[:, :-1] | level[:, 1:])
            # The relative motion over each interval, one coordinate at a time (the same
            # differences as on the (n, T, 2) slices, without their two-wide inner loop).
            ax, ay, bx, by = a[..., 0], a[..., 1], b[..., 0], b[..., 1]
            rel_m = np.hypot((ax[:, 1:] - ax[:, :-1]) - (bx[:, 1:] - bx[:, :-1]),
                             (ay[:, 1:] - ay[:, :-1]) - (by[:, 1:] - by[:, :-1]))
            reach_iv = np.maximum(reach[:, :-1], reach[:, 1:])
            with np.errstate(invalid="ignore"):
                near_iv = both_iv & (dist[:, :-1] <= reach_iv + 2.0 * rel_m + tolerance_m)
            # An interval from a pair's first contact at a step on changes neither answer (they
            # touch; the first step is that one or an earlier interval's): only earlier ones count.
            touched = hits.any(axis=-1)
            if touched.any():
                first_contact = np.where(touched, np.argmax(hits, axis=-1), num_steps)
                near_iv &= steps[:-1] < first_contact[:, None]
            # A box swept by the relative motion stays within that distance of where it began:
            # boxes farther apart than it (by ``_SWEPT_CLEAR_MARGIN_M``) at both ends of an
            # interval do not meet during it, and the exact swept test would say so.
            with np.errstate(invalid="ignore"):
                near_iv &= ~(np.minimum(gap_m[:, :-1], gap_m[:, 1:]) > rel_m + _SWEPT_CLEAR_MARGIN_M)
            p, k = np.nonzero(near_iv)
            if p.size:
                rows = p * num_steps + k
                rows_a = k if one_a else rows
                hits[p, k] |= swept_boxes_overlap(np.take(a_rows, rows_a, axis=0), np.take(a_rows, rows_a + 1, axis=0),
                                                  np.take(b_rows, rows, axis=0), np.take(b_rows, rows + 1, axis=0),
                                                  tolerance_m)

        any_hit = hits.any(axis=-1)
        overlap[cand] = any_hit
        first[cand] = np.where(any_hit, np.argmax(hits, axis=-1), -1)
    return SameTimeOverlap(overlap.reshape(fp.lead), first.reshape(fp.lead))


#: Margin (m) ``same_time_steps_read`` adds to the reaches of the same-time test: its bound
#: must hold whatever the rounding of the test's own arithmetic.
_STEPS_READ_MARGIN_M = 0.5


def same_time_steps_read(traj_a: np.ndarray, traj_b: np.ndarray, swept: bool = True,
                         tolerance_m: float = TOUCH_TOLERANCE_M) -> np.ndarray:
    """``(...)`` int64: for pairs of box trajectories ``(..., T, 5)`` (broadcast), how many
    leading steps' heights ``trajectories_overlap_same_time`` (with the same ``swept`` and
    ``tolerance_m``) may read; heights after them change none of its answers.

    The test reads the heights of a step only where it may count: a step whose centres are
    within the sum of the half-diagonals (plus the tolerance), or an end of an interval whose
    start is within that plus twice the relative displacement (``swept``). Those are its own
    filters, widened here by ``_STEPS_READ_MARGIN_M``, so the bound holds to the bit: any heights
    after it (NaN included: "unknown") give the same answers. Invalid (NaN) steps read none."""
    a, b = np.asarray(traj_a, dtype=np.float64), np.asarray(traj_b, dtype=np.float64)
    steps = a.shape[-2]
    ax, ay, bx, by = a[..., 0], a[..., 1], b[..., 0], b[..., 1]
    reach = _half_diagonal_m(a) + _half_diagonal_m(b) + tolerance_m + _STEPS_READ_MARGIN_M
    dist = np.hypot(bx - ax, by - ay)
    with np.errstate(invalid="ignore"):
        read = dist <= reach
        if swept and steps > 1:
            rel_m = np.hypot((ax[..., 1:] - ax[..., :-1]) - (bx[..., 1:] - bx[..., :-1]),
                             (ay[..., 1:] - ay[..., :-1]) - (by[..., 1:] - by[..., :-1]))
            interval = dist[..., :-1] <= np.maximum(reach[..., :-1], reach[..., 1:]) + 2.0 * rel_m
            read[..., :-1] |= interval
            read[..., 1:] |= interval
    return np.where(read.any(axis=-1), steps - np.argmax(read[..., ::-1], axis=-1), 0)


def any_time_steps_read(overlap: AnyTimeOverlap) -> tuple[np.ndarray, np.ndarray]:
    """``(...)`` int64 each, for ``a`` and ``b``: how many leading steps' heights the any-time
    test of the same pairs reads, given its 2-D answer ``overlap``: through each side's last
    step that meets the other in plan. Heights count only where boxes meet in plan (a pair of
    steps crosses when they meet *and* are at one level), and a step touching nothing in plan
    touches nothing at any height, so heights after those steps (NaN included) change none of
    the answers."""
    def through_last(touched: np.ndarray) -> np.ndarray:
        steps = touched.shape[-1]
        return np.where(touched.any(axis=-1), steps - np.argmax(touched[..., ::-1], axis=-1), 0)

    return through_last(overlap.touched_a), through_last(overlap.touched_b)


#: Below this many steps (all trajectories together) ``_trajectory_aabb`` takes the per-step
#: circles: its own checks and copies cost more than they save on a few plans.
_AABB_BY_EXTREMES_MIN_STEPS = 4096


def _trajectory_aabb(boxes: np.ndarray, valid: np.ndarray, radius_m: np.ndarray) -> np.ndarray:
    """``(..., 4)`` = xmin, ymin, xmax, ymax of the step circles over valid steps (empty, i.e.
    min > max, when no step is valid).

    Where every valid step of a trajectory has one radius (a trajectory's box keeps its size:
    ``trajectory_boxes``), its box is the extremes of the centres widened by that radius, found by
    reductions over contiguous centre columns: the same bits as the per-step circles (rounding is
    monotone, so ``min(x - r)`` is ``min(x) - r`` to the bit) for a fraction of the passes over
    the ``(..., T)`` steps (a plan against 100 agents x 6 samples x 80 steps, every
    step). A trajectory whose size changes, and a few trajectories, take the per-step circles."""
    if boxes.ndim < 2 or boxes.shape[-2] == 0 or boxes[..., 0].size < _AABB_BY_EXTREMES_MIN_STEPS:
        return _trajectory_aabb_per_step(boxes, valid, radius_m)
    valid = _broadcast_read_only(np.asarray(valid, dtype=bool), boxes.shape[:-1])
    radius_m = _broadcast_read_only(radius_m, boxes.shape[:-1])
    first_radius = radius_m[..., :1]
    if not ((radius_m == first_radius) | ~valid).all():
        return _trajectory_aabb_per_step(boxes, valid, radius_m)
    centres = np.ascontiguousarray(np.moveaxis(boxes[..., :2], -1, 0))  # (2, ..., T)
    if valid.all():
        lo, hi = centres.min(axis=-1), centres.max(axis=-1)
    else:
        lo = np.where(valid, centres, np.inf).min(axis=-1)
        hi = np.where(valid, centres, -np.inf).max(axis=-1)
    # No valid step: lo = inf, hi = -inf, widened by 0 (the radius there may be NaN).
    radius = np.where(valid.any(axis=-1), first_radius[..., 0], 0.0)
    aabb = np.empty(boxes.shape[:-2] + (4,))
    aabb[..., 0], aabb[..., 1] = lo[0] - radius, lo[1] - radius
    aabb[..., 2], aabb[..., 3] = hi[0] + radius, hi[1] + radius
    return aabb


def _trajectory_aabb_per_step(boxes: np.ndarray, valid: np.ndarray, radius_m: np.ndarray) -> np.ndarray:
    """``_trajectory_aabb`` from every step's own circle (trajectories whose box size changes)."""
    x, y = boxes[..., 0], boxes[..., 1]
    # One masked reduction for all four (a max is the negated min of the negated values, exactly).
    # Invalid steps are set to +inf first: a masked reduction (where=) is several times slower.
    ends = np.stack([x - radius_m, y - radius_m, -(x + radius_m), -(y + radius_m)], axis=-2)  # (..., 4, T)
    np.copyto(ends, np.inf, where=~np.asarray(valid, dtype=bool)[..., None, :])
    aabb = ends.min(axis=-1, initial=np.inf)
    aabb[..., 2:] = -aabb[..., 2:]
    return aabb


def window_aabbs(boxes: np.ndarray, valid: np.ndarray, window: int) -> np.ndarray:
    """``(T, N, 4)``: for each start step s, ``_trajectory_aabb`` of the steps s .. s + window - 1
    (cut at the end) of box trajectories ``boxes`` ``(N, T, 5)``, the valid (``valid`` ``(N, T)``)
    finite steps counting, as ``BoxTrajectories.prepare`` counts them.

    The reactive policy prepares the log followers' futures every step: windows of one log,
    whose bounding boxes are most of the preparing. Here they come for every step at once
    (van Herk / Gil-Werman): in blocks of ``window`` steps, running minima forwards and
    backwards; a window's minimum is the backward one at its start and the forward one at its
    end. The minimum of a set of non-NaN values is one of them whatever the order, so each is the
    per-step circles' value (up to the sign of a zero, which no comparison sees)."""
    boxes = np.asarray(boxes, dtype=np.float64)
    rows, steps = boxes.shape[:2]
    ok = _valid_or_finite(boxes, valid)
    radius = _half_diagonal_m(boxes)
    x, y = boxes[..., 0], boxes[..., 1]
    blocks = -(-(steps + window - 1) // window)  # padded: the last window's end lies past the last step
    ends = np.full((4, rows, blocks * window), np.inf)
    ends[0, :, :steps], ends[1, :, :steps] = x - radius, y - radius
    ends[2, :, :steps], ends[3, :, :steps] = -(x + radius), -(y + radius)  # a max is the negated min of the negated
    np.copyto(ends[..., :steps], np.inf, where=~ok)
    by_block = ends.reshape(4, rows, blocks, window)
    forward = np.minimum.accumulate(by_block, axis=-1).reshape(ends.shape)
    backward = np.minimum.accumulate(by_block[..., ::-1], axis=-1)[..., ::-1].reshape(ends.shape)
    aabb = np.minimum(backward[..., :steps], forward[..., window - 1 : window - 1 + steps])  # (4, N, T)
    aabb[2:] = -aabb[2:]
    return np.ascontiguousarray(aabb.transpose(2, 1, 0))


def _circles_meet_aabb(boxes: np.ndarray, radius_m: np.ndarray, aabb: np.ndarray) -> np.ndarray:
    """``(n, T)``: does the circle of each step of ``boxes`` ``(n, T, 5)`` meet ``aabb`` ``(n, 4)``?"""
    x, y = boxes[..., 0], boxes[..., 1]
    with np.errstate(invalid="ignore"):
        return (
            (x + radius_m >= aabb[:, None, 0])
            & (x - radius_m <= aabb[:, None, 2])
            & (y + radius_m >= aabb[:, None, 1])
            & (y - radius_m <= aabb[:, None, 3])
        )


#: Steps per block of the any-time test's block broad phase (``_near_step_pairs``).
_BLOCK_STEPS = 8


def _in_blocks(values: np.ndarray, fill) -> np.ndarray:
    """``(n, T, ...)`` as ``(n, B, _BLOCK_STEPS, ...)``, T padded with ``fill`` to whole blocks."""
    n, t = values.shape[:2]
    pad = -t % _BLOCK_STEPS
    if pad:
        values = np.concatenate([values, np.full((n, pad) + values.shape[2:], fill, dtype=values.dtype)], axis=1)
    return values.reshape((n, -1, _BLOCK_STEPS) + values.shape[2:])


def _block_bounds(boxes: np.ndarray, radius_m: np.ndarray, steps: np.ndarray) -> np.ndarray:
    """``(n, B, 4)`` = xmin, ymin, -xmax, -ymax of the step circles of ``boxes`` ``(n, T, 5)``
    over each block of ``_BLOCK_STEPS`` steps, counting only the ``steps`` ``(n, T)`` taken part
    (+inf where a block has none, so it meets nothing). T is padded to whole blocks.

    The four ends are laid out as their own ``(n, T)`` planes (one elementwise pass each, masked
    by ``putmask``) and each block's minimum is a chain of ``np.minimum`` over its 8 step columns:
    a minimum is exact whatever the order, so the same bits as a reduction over an ``(n, B, 8, 4)``
    view, for a fifth of its cost (a strided 8-element reduction per output, and ``copyto`` with a
    broadcast mask, were most of it). A view of a ``(4, n, B)`` array."""
    n, t = steps.shape
    padded = -(-t // _BLOCK_STEPS) * _BLOCK_STEPS
    ends = np.empty((4, n, padded))
    ends[:, :, t:] = np.inf
    x, y, part = boxes[..., 0], boxes[..., 1], ends[:, :, :t]
    np.subtract(x, radius_m, out=part[0])
    np.subtract(y, radius_m, out=part[1])
    # Not in place on the strided planes: numpy 2.4 negates such a view of (n, 1) steps wrongly.
    np.negative(x + radius_m, out=part[2])
    np.negative(y + radius_m, out=part[3])
    left_out = ~np.asarray(steps, dtype=bool)
    for plane in part:
        np.putmask(plane, left_out, np.inf)
    low = least_over_columns(ends.reshape(-1, _BLOCK_STEPS))
    return np.moveaxis(low.reshape(4, n, padded // _BLOCK_STEPS), 0, -1)


def least_over_columns(values: np.ndarray) -> np.ndarray:
    """``(U,)``: the least of each row of ``values`` ``(U, S)`` (``S`` >= 1, a block's few steps),
    as a chain of ``np.minimum`` over its columns. A minimum is exact whatever the order (NaN
    wins either way), so these are the bits of ``values.min(axis=1)``, for a fraction of its
    cost on a short axis (numpy's reduction then costs per output row; the chain is ``S - 1``
    elementwise passes). The block bounds of the any-time test and of the metrics' crossing
    search both take their block minima here."""
    if values.shape[1] == 1:
        return values[:, 0].copy()
    low = np.minimum(values[:, 0], values[:, 1])
    for k in range(2, values.shape[1]):
        np.minimum(low, values[:, k], out=low)
    return low


class _AxisFrames(NamedTuple):
    """Per box row of the a side (flat ``(Na * Ta,)``): the centre, the axes (cos/sin of the
    heading) and the half sizes; per box row of the b side: the centre and the bounding-circle
    radius. What the bounding-circle-on-a's-axes test (``_apart_on_axes_of_a``) reads."""

    ax: np.ndarray
    ay: np.ndarray
    cos_a: np.ndarray
    sin_a: np.ndarray
    half_length_a_m: np.ndarray
    half_width_a_m: np.ndarray
    bx: np.ndarray
    by: np.ndarray
    radius_b_m: np.ndarray


def _near_step_pairs(boxes_a, radius_a, steps_a, boxes_b, radius_b, steps_b, margin_m: float,
                     frames: _AxisFrames, rows_a: np.ndarray, rows_b: np.ndarray, tolerance_m: float):
    """The (pair, i, j) of the taking-part steps ``steps_a[pair, i]`` and ``steps_b[pair, j]``
    (``(n, T*)`` of the pairs' trajectories ``boxes_*`` ``(n, T*, 5)``, circle radii
    ``radius_*``) whose boxes the exact test must see, each once, sorted by pair, then block pair.

    Steps are grouped in blocks of ``_BLOCK_STEPS``, and only the block pairs whose circle bounds
    come within ``margin_m`` of each other are looked at: a step pair left out has circles more
    than ``margin_m`` apart on x or y, so its boxes are apart. Inside a block pair, each of a's
    steps first meets the oriented rectangle holding b's boxes of the whole block on a's axes
    (``_apart_from_block_rectangle_on_axes_of_a``, exact: a's own axis separates it from every one
    of those boxes), then the step pairs of the a steps it does not put apart get b's bounding
    circle against a's box on a's axes (``_apart_on_axes_of_a``, exact: such a pair is apart in the
    box test too). ``frames`` holds the rows' values, ``rows_a``/``rows_b`` ``(n,)`` the first flat
    row of each pair's trajectories in it."""
    meet = _meeting_blocks(boxes_a, radius_a, steps_a, boxes_b, radius_b, steps_b, margin_m)
    q, blk_a, blk_b = np.nonzero(meet)
    rects_b = _block_rectangles(boxes_b, steps_b, meet.any(axis=1)) if q.size >= _BLOCK_FILTER_MIN_PAIRS else None
    return _step_pairs_in_blocks(q, blk_a, blk_b, boxes_a.shape[1], steps_a, boxes_b.shape[1], steps_b, frames,
                                 rows_a, rows_b, tolerance_m, rects_b)


def _meeting_blocks(boxes_a, radius_a, steps_a, boxes_b, radius_b, steps_b, margin_m: float):
    """``(n, Ba, Bb)`` bool: the block pairs of ``_near_step_pairs`` whose circle bounds come
    within ``margin_m`` of each other (only their step pairs can meet)."""
    lo_a = _block_bounds(boxes_a, radius_a, steps_a)  # (n, Ba, 4)
    lo_b = _block_bounds(boxes_b, radius_b, steps_b)
    with np.errstate(invalid="ignore"):
        meet = (
            (lo_a[:, :, None, 0] <= margin_m - lo_b[:, None, :, 2])
            & (lo_b[:, None, :, 0] <= margin_m - lo_a[:, :, None, 2])
            & (lo_a[:, :, None, 1] <= margin_m - lo_b[:, None, :, 3])
            & (lo_b[:, None, :, 1] <= margin_m - lo_a[:, :, None, 3])
        )
    return meet


#: Slack (m) added to the bound of ``_apart_from_block_rectangle_on_axes_of_a``: far above the
#: rounding of its rectangle's construction and projections (~1e-11 m at map coordinates), so an
#: a step it puts apart from a block is apart on one of its own axes from every box of the block
#: by more than ``_REJECT_MARGIN_M``: the exact test says False for each of those step pairs.
_BLOCK_BOUND_SLACK_M = 1e-6


#: Fewer block pairs than this skip ``_apart_from_block_rectangle_on_axes_of_a``
#: (``_step_pairs_in_blocks``): its set-up (``_block_rectangles``) costs more than it spares on a
#: few block pairs (the WOMD sample's calls have 3-100, the busy scenes' 500-1700).
_BLOCK_FILTER_MIN_PAIRS = 128

#: Columns of ``_block_rectangles``.
_RECT_DIM = 6  # centre x, centre y, cos and sin of the length axis, half length, half width


def _block_rectangles(boxes: np.ndarray, steps: np.ndarray, used: np.ndarray | None = None) -> np.ndarray:
    """``(n, B, 6)``: per block of ``_BLOCK_STEPS`` steps of ``boxes`` ``(n, T, 5)``, an oriented
    rectangle holding the boxes of every step taking part (``steps`` ``(n, T)``): centre x, y,
    the cos and sin of its length axis (the heading of the block's first taking-part step) and its
    half length and width (NaN or empty where a block has no such step: it then puts nothing
    apart). Each box's projection on the rectangle's axes is its centre's, widened by
    ``half_length |cos d| + half_width |sin d|`` (``d`` the angle between the two), exactly as
    the SAT projects it, so the rectangle holds every box to within rounding (~1e-12 m).
    ``used`` ``(n, B)`` bool: only those blocks are worked out (the others are NaN).

    Why oriented: a block of a sample on the lane beside the plan is a thin strip along its lane
    (a car's 2 m across); the map-axis rectangle around its bounding circles is 5 m across at
    least, and far more on a lane at an angle to the map's axes: it reached the plan's boxes two
    lanes over on the busy uturn4 scene, where this one puts two thirds of those a steps apart."""
    n, t = steps.shape
    num_blocks = -(-t // _BLOCK_STEPS)
    part = _in_blocks(steps, False).reshape(-1, _BLOCK_STEPS)  # (n * B, 8)
    in_blocks = _in_blocks(boxes, np.nan).reshape(-1, _BLOCK_STEPS, BOX_DIM)
    rects = np.full((n * num_blocks, _RECT_DIM), np.nan)
    which = np.arange(n * num_blocks) if used is None else np.flatnonzero(used)
    part, in_blocks = part[which], in_blocks[which]  # (U, 8), (U, 8, 5)
    heading = in_blocks[..., BoxColumn.HEADING]
    reference = np.take_along_axis(heading, np.argmax(part, axis=1)[:, None], axis=1)  # (U, 1)
    cos_r, sin_r = np.cos(reference), np.sin(reference)
    cos_h, sin_h = np.cos(heading), np.sin(heading)
    cos_d = np.abs(cos_h * cos_r + sin_h * sin_r)
    sin_d = np.abs(sin_h * cos_r - cos_h * sin_r)
    half_length, half_width = 0.5 * in_blocks[..., BoxColumn.LENGTH], 0.5 * in_blocks[..., BoxColumn.WIDTH]
    x, y = in_blocks[..., BoxColumn.X], in_blocks[..., BoxColumn.Y]
    along, across = x * cos_r + y * sin_r, y * cos_r - x * sin_r
    reach_along = half_length * cos_d + half_width * sin_d
    reach_across = half_length * sin_d + half_width * cos_d
    left_out = ~part
    lo_along = _least_over_block(along - reach_along, left_out)
    hi_along = -_least_over_block(-(along + reach_along), left_out)
    lo_across = _least_over_block(across - reach_across, left_out)
    hi_across = -_least_over_block(-(across + reach_across), left_out)
    cos_r, sin_r = cos_r[:, 0], sin_r[:, 0]
    with np.errstate(invalid="ignore"):  # empty blocks: inf - inf
        mid_along, mid_across = 0.5 * (lo_along + hi_along), 0.5 * (lo_across + hi_across)
        rects[which, 0] = mid_along * cos_r - mid_across * sin_r
        rects[which, 1] = mid_along * sin_r + mid_across * cos_r
        rects[which, 2], rects[which, 3] = cos_r, sin_r
        rects[which, 4] = 0.5 * (hi_along - lo_along)
        rects[which, 5] = 0.5 * (hi_across - lo_across)
    return rects.reshape(n, num_blocks, _RECT_DIM)


def _least_over_block(values: np.ndarray, left_out: np.ndarray) -> np.ndarray:
    """``(U,)``: the least of each row of ``values`` ``(U, 8)`` over the steps not ``left_out``
    (+inf where all are; ``least_over_columns``). ``values`` is overwritten."""
    np.putmask(values, left_out, np.inf)
    return least_over_columns(values)


def _apart_from_block_rectangle_on_axes_of_a(rects: np.ndarray, frames: _AxisFrames, first_a: np.ndarray,
                                             blocks_a: np.ndarray, ta: int, tolerance_m: float) -> np.ndarray:
    """``(Q, 8)`` True where a's box at each step of block ``blocks_a`` ``(Q,)`` of the a
    trajectory starting at flat row ``first_a`` ``(Q,)`` (horizon ``ta``) is apart, along one of
    its two axes, from the oriented rectangle ``rects`` ``(Q, 6)`` (``_block_rectangles``: a block
    of b's boxes) by more than ``_REJECT_MARGIN_M`` plus the tolerance and
    ``_BLOCK_BOUND_SLACK_M``. Each of the block's boxes lies in the rectangle, so its projection on
    a's axis lies in the rectangle's: that axis, one of the SAT's own, puts a's box apart from each
    of them by more than the margin (far above the rounding of either computation), and the exact
    test says False for every step pair of that a step and the block."""
    def of_a(values):
        return _block_of_rows(values, first_a, blocks_a, ta)

    cos_a, sin_a = of_a(frames.cos_a), of_a(frames.sin_a)
    centre_x, centre_y, cos_r, sin_r, half_length, half_width = (rects[:, k : k + 1] for k in range(_RECT_DIM))
    return _rectangle_apart_on_axes_of_a(centre_x - of_a(frames.ax), centre_y - of_a(frames.ay), cos_a, sin_a,
                                         of_a(frames.half_length_a_m), of_a(frames.half_width_a_m), half_length,
                                         half_width, np.abs(cos_a * cos_r + sin_a * sin_r),
                                         np.abs(sin_r * cos_a - cos_r * sin_a),
                                         _REJECT_MARGIN_M + tolerance_m + _BLOCK_BOUND_SLACK_M)


def _step_pairs_in_blocks(q: np.ndarray, blk_a: np.ndarray, blk_b: np.ndarray, ta: int, steps_a: np.ndarray, tb: int,
                          steps_b: np.ndarray, frames: _AxisFrames, rows_a: np.ndarray, rows_b: np.ndarray,
                          tolerance_m: float, rects_b: np.ndarray | None = None):
    """``_near_step_pairs``'s (pair, i, j) inside the block pairs ``(q, blk_a, blk_b)`` (of
    ``_meeting_blocks``; ``ta``, ``tb``: the horizons): every taking-part step pair of each, less
    those b's bounding circle puts apart from a's box on a's axes, and less those of the a steps
    put apart from b's whole block, sorted by block pair, then i, then j (every pair left out is
    apart in the exact test).

    With b's block rectangles ``rects_b`` (``(n, Bb, 6)``, ``_block_rectangles``) and at least
    ``_BLOCK_FILTER_MIN_PAIRS`` block pairs: each a step of a block pair first meets the oriented
    rectangle holding b's boxes of the block on a's axes
    (``_apart_from_block_rectangle_on_axes_of_a``), and only the a steps it does not put apart are
    paired with b's 8 steps: a ``(Q, 8)`` test that spares two thirds of the ``(Q, 8, 8)`` one on
    the busy uturn4 scene (a plan passing samples on the lanes beside it or crossing its blocks at
    an angle)."""
    if q.size == 0:
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty, empty
    block = np.arange(_BLOCK_STEPS)
    step_a = blk_a[:, None] * _BLOCK_STEPS + block  # (Q, 8) steps of each block pair's a-block
    # Flat rows of those steps (the padding past the horizon reads the last step; never taken part).
    row_a = rows_a[q][:, None] + np.minimum(step_a, ta - 1)
    # Gathers by flat index (np.take), several times faster than 2-D fancy indexing here.
    num_blocks_a, num_blocks_b = -(-ta // _BLOCK_STEPS), -(-tb // _BLOCK_STEPS)
    part_a = np.take(_in_blocks(steps_a, False).reshape(-1, _BLOCK_STEPS), q * num_blocks_a + blk_a, axis=0)  # (Q, 8)
    part_b = np.take(_in_blocks(steps_b, False).reshape(-1, _BLOCK_STEPS), q * num_blocks_b + blk_b, axis=0)
    if rects_b is not None and q.size >= _BLOCK_FILTER_MIN_PAIRS:
        part_a &= ~_apart_from_block_rectangle_on_axes_of_a(
            np.take(rects_b.reshape(-1, _RECT_DIM), q * num_blocks_b + blk_b, axis=0), frames, rows_a[q], blk_a, ta,
            tolerance_m)
    left = np.flatnonzero(part_a)  # the a steps left (flat in (Q, 8)), by block pair, then step
    r = left // _BLOCK_STEPS
    at_a = np.take(row_a, left)[:, None]  # (K, 1)
    first_b = np.take(rows_b[q], r)  # (K,) each a step's b trajectory's first flat row, and b's block
    block_b = np.take(blk_b, r)
    apart = _circle_b_apart_on_axes_of_a(frames, at_a, first_b, block_b, tb, tolerance_m)
    k, jj = np.nonzero(np.take(part_b, r, axis=0) & ~apart)
    r = np.take(r, k)
    return np.take(q, r), np.take(step_a, np.take(left, k)), np.take(block_b, k) * _BLOCK_STEPS + jj


def _block_of_rows(values: np.ndarray, first_rows: np.ndarray, blocks: np.ndarray, t: int) -> np.ndarray:
    """``(K, 8)``: ``values`` (flat per box row, ``(N * t,)``) at the steps of block ``blocks``
    ``(K,)`` of the trajectories (horizon ``t``) that start at flat rows ``first_rows`` ``(K,)``
    (each a multiple of ``t``: a trajectory's first row); steps past the horizon read the last
    step. Where ``t`` is a whole number of blocks (the 80-step horizon), a block is then 8
    adjacent values at a multiple of 8: one gather of rows, several times faster than one of
    values."""
    if t % _BLOCK_STEPS == 0:
        return np.take(values.reshape(-1, _BLOCK_STEPS), first_rows // _BLOCK_STEPS + blocks, axis=0)
    steps = np.minimum(blocks[:, None] * _BLOCK_STEPS + np.arange(_BLOCK_STEPS), t - 1)
    return np.take(values, first_rows[:, None] + steps)


def _circle_b_apart_on_axes_of_a(frames: _AxisFrames, at_a: np.ndarray, first_b: np.ndarray, block_b: np.ndarray,
                                 tb: int, tolerance_m: float) -> np.ndarray:
    """``(K, 8)``: ``_apart_on_axes_of_a`` of a's box at the flat rows ``at_a`` ``(K, 1)``
    against the bounding circles of b's 8 steps of block ``block_b`` ``(K,)`` of the trajectory
    starting at flat row ``first_b`` ``(K,)`` (horizon ``tb``): the dense step-pair test of
    ``_step_pairs_in_blocks``. The same arithmetic, operation for operation, as
    ``_apart_on_axes_of_a`` (so the same bits), done in place on a few ``(K, 8)`` buffers: the
    busy scenes' tens of thousands of step pairs a call made a dozen fresh temporaries of it."""
    cos_a, sin_a = np.take(frames.cos_a, at_a), np.take(frames.sin_a, at_a)
    dx = _block_of_rows(frames.bx, first_b, block_b, tb)
    dx -= np.take(frames.ax, at_a)
    dy = _block_of_rows(frames.by, first_b, block_b, tb)
    dy -= np.take(frames.ay, at_a)
    bound = _block_of_rows(frames.radius_b_m, first_b, block_b, tb)
    bound += _REJECT_MARGIN_M + tolerance_m
    with np.errstate(invalid="ignore"):
        along = dx * cos_a
        along += dy * sin_a
        np.abs(along, out=along)
        across = dy * cos_a
        dx *= sin_a
        across -= dx
        np.abs(across, out=across)
        apart = along > bound + np.take(frames.half_length_a_m, at_a)
        bound += np.take(frames.half_width_a_m, at_a)
        apart |= across > bound
    return apart


def _repeats_previous_step(boxes: np.ndarray, valid: np.ndarray, z: np.ndarray | None) -> np.ndarray:
    """``(N, T)`` bool: step t is valid, step t-1 is valid, and its box (and height, when heights
    are given) is bit-identical to step t-1's: a stopped car's, or a plan that holds still."""
    same = np.zeros(valid.shape, dtype=bool)
    if valid.shape[1] > 1:
        # Two valid (finite) boxes are equal iff every column's difference is zero (exact for finite
        # floats), i.e. iff the sum of the differences' magnitudes is: a matrix-vector product, a
        # fraction of the cost of ``(...== ...).all(axis=-1)`` over the strided 5-column axis.
        # Invalid steps (NaN, inf) are masked out by ``valid`` whatever their difference says.
        with np.errstate(invalid="ignore", over="ignore"):  # inf - inf, or a huge difference
            change = boxes[:, 1:] - boxes[:, :-1]
            np.abs(change, out=change)
            same[:, 1:] = valid[:, 1:] & valid[:, :-1] & (change @ np.ones(boxes.shape[-1]) == 0.0)
        if z is not None:
            same[:, 1:] &= z[:, 1:] == z[:, :-1]
    return same


def _repeats_in_rows(boxes: np.ndarray, valid: np.ndarray, z: np.ndarray | None, rows: np.ndarray) -> np.ndarray:
    """``_repeats_previous_step`` of the trajectories ``rows`` of ``boxes`` ``(N, T, 5)``; False
    in every other row. ``rows`` sorted and unique (``np.unique``): where they are every row (all
    the p4p predictor's near samples are candidates), the trajectories are taken as they are,
    not gathered (a copy of every box): the same values."""
    if rows.size == valid.shape[0]:  # sorted, unique and as many as the rows: every row
        return _repeats_previous_step(boxes, valid, z)
    repeats = np.zeros(valid.shape, dtype=bool)
    repeats[rows] = _repeats_previous_step(boxes[rows], valid[rows], None if z is None else z[rows])
    return repeats


def _spread_over_repeats(touched: np.ndarray, repeats: np.ndarray) -> np.ndarray:
    """``touched`` ``(N, T)`` computed on the first step of each run of repeated steps only
    (``_repeats_previous_step``), copied to the whole run: identical boxes give identical tests."""
    steps = np.arange(touched.shape[1])
    first_of_run = np.maximum.accumulate(np.where(repeats, 0, steps), axis=1)
    return np.take_along_axis(touched, first_of_run, axis=1)


#: Fewer step pairs than this reach the exact test in one go (``_hits_that_decide``): the two
#: rounds' set-up (a dozen whole-array passes) costs more than testing them all.
_DECIDING_ROUNDS_MIN_PAIRS = 256


def _centre_offsets(frames: _AxisFrames, row_a: np.ndarray, row_b: np.ndarray):
    """``dx``, ``dy`` and the squared distance of b's box centres (flat rows ``row_b``) from a's
    (``row_a``): the two-round exact tests' nearest-pair key and their axes filter's input."""
    dx = np.take(frames.bx, row_b) - np.take(frames.ax, row_a)
    dy = np.take(frames.by, row_b) - np.take(frames.ay, row_a)
    return dx, dy, dx * dx + dy * dy


def _least_per_key(values: np.ndarray, keys: np.ndarray, size: int) -> np.ndarray:
    """``(size,)``: the least of ``values`` at each key of ``keys`` (``(n,)`` ints in
    ``[0, size)``), +inf at a key none has: ``np.minimum.at(np.full(size, inf), keys, values)``
    to the bit (a minimum is exact whatever the order; NaN wins either way, as in
    ``np.minimum``), by one sort of the keys and ``np.minimum.reduceat`` over each key's run.
    The two-round exact tests take each step's nearest step pair here: ``np.minimum.at`` cost
    ~70 ns an element on their centre distances (0.5 ms a call on the busy scenes); keys that
    fit 16 bits sort by radix (``kind="stable"``), a fraction of that."""
    least = np.full(size, np.inf)
    if keys.size == 0:
        return least
    order = np.argsort(keys.astype(np.uint16) if size <= 1 << 16 else keys, kind="stable")
    sorted_keys = keys[order]
    starts = np.flatnonzero(np.r_[True, sorted_keys[1:] != sorted_keys[:-1]])
    least[sorted_keys[starts]] = np.minimum.reduceat(values[order], starts)
    return least


def _exact_hits_past_box_filter(a_rows: np.ndarray, b_rows: np.ndarray, frames: _AxisFrames, row_a: np.ndarray,
                                row_b: np.ndarray, dx: np.ndarray, dy: np.ndarray, tolerance_m: float) -> np.ndarray:
    """``(n,)`` bool: ``boxes_overlap`` of the step pairs at the flat rows ``row_a`` / ``row_b``
    (centre offsets ``dx``, ``dy``), the exact test only on the pairs that
    ``_apart_on_axes_of_a_as_boxes`` (exact) does not put apart: the second round of
    ``_hits_that_decide`` and ``_last_hits``."""
    hit = np.zeros(row_a.size, dtype=bool)
    boxes_b = np.take(b_rows, row_b, axis=0)
    apart = _apart_on_axes_of_a_as_boxes(dx, dy, np.take(frames.cos_a, row_a), np.take(frames.sin_a, row_a),
                                         np.take(frames.half_length_a_m, row_a), np.take(frames.half_width_a_m, row_a),
                                         boxes_b, tolerance_m)
    near = np.flatnonzero(~apart)
    hit[near] = boxes_overlap(np.take(a_rows, row_a[near], axis=0), boxes_b[near], tolerance_m)
    return hit


def _hits_that_decide(a_rows: np.ndarray, b_rows: np.ndarray, frames: _AxisFrames, row_a: np.ndarray,
                      row_b: np.ndarray, p: np.ndarray, i: np.ndarray, j: np.ndarray, num_pairs: int, ta: int,
                      tb: int, tolerance_m: float) -> np.ndarray:
    """``(n,)`` bool over the step pairs ``(p, i, j)`` (boxes at the flat rows ``row_a`` of
    ``a_rows`` and ``row_b`` of ``b_rows``) that reach the exact test: True for the hits that
    the any-time result (``touched_*``, ``first_a``, ``pair_b`` of each of ``num_pairs`` pairs)
    is made of; a hit it does not need may be left False.

    The exact test runs in two rounds. Round one: for each step of either side, its step pair
    whose centres are nearest (ties all taken). Round two: the rest, less each pair whose two
    steps round one's hits already touched and that comes after their earliest touch
    (``first_a``, then ``pair_b``): whatever the test says of it, the result stays as it is. A
    sample that runs along the plan (a car queued ahead on the ego's lane) overlaps it at every
    step pair of a wide band (20,000 hits a step on a bundled scene), and one near pair per step
    already touches the whole band. Round two's pairs first meet b as its own box (not its
    bounding circle) on a's two axes (``_apart_on_axes_of_a_as_boxes``, exact): the circle lets
    through every step pair of a sample on the lane beside the plan (its circle, 2.4 m, spans
    the gap; its box's half width, 1 m, does not), 9 of 10 exact tests on a busy two-level
    scene. The same result to the bit, for a fraction of the box tests. Fewer than
    ``_DECIDING_ROUNDS_MIN_PAIRS`` pairs are all tested at once (every hit found)."""
    n = p.size
    if n < _DECIDING_ROUNDS_MIN_PAIRS:  # the rounds' own set-up would cost more than they save
        return boxes_overlap(np.take(a_rows, row_a, axis=0), np.take(b_rows, row_b, axis=0), tolerance_m)
    hit = np.zeros(n, dtype=bool)
    dx, dy, gap = _centre_offsets(frames, row_a, row_b)
    key_a, key_b = p * ta + i, p * tb + j
    nearest_a = _least_per_key(gap, key_a, num_pairs * ta)
    nearest_b = _least_per_key(gap, key_b, num_pairs * tb)
    first = np.flatnonzero((gap == nearest_a[key_a]) | (gap == nearest_b[key_b]) | np.isnan(gap))
    hit[first] = boxes_overlap(np.take(a_rows, row_a[first], axis=0), np.take(b_rows, row_b[first], axis=0),
                               tolerance_m)
    hp, hi, hj = p[hit], i[hit], j[hit]
    touched_a = np.zeros(num_pairs * ta, dtype=bool)
    touched_b = np.zeros(num_pairs * tb, dtype=bool)
    touched_a[hp * ta + hi] = True
    touched_b[hp * tb + hj] = True
    first_a = np.full(num_pairs, ta, dtype=np.int64)
    np.minimum.at(first_a, hp, hi)
    pair_b = np.full(num_pairs, tb, dtype=np.int64)
    at_first = hi == first_a[hp]
    np.minimum.at(pair_b, hp[at_first], hj[at_first])
    fa, pb = first_a[p], pair_b[p]
    rest = ~(touched_a[key_a] & touched_b[key_b] & ((i > fa) | ((i == fa) & (j > pb))))
    rest[first] = False
    rest = np.flatnonzero(rest)
    if rest.size:
        hit[rest] = _exact_hits_past_box_filter(a_rows, b_rows, frames, row_a[rest], row_b[rest], dx[rest], dy[rest],
                                                tolerance_m)
    return hit


def _apart_on_axes_of_a_as_boxes(dx, dy, cos_a, sin_a, half_length_a_m, half_width_a_m, boxes_b: np.ndarray,
                                 tolerance_m: float) -> np.ndarray:
    """``(n,)`` True where box ``boxes_b`` ``(n, 5)`` (centre offsets ``dx``, ``dy`` from a's)
    overlaps box a (its axes ``cos_a``, ``sin_a``, its half sizes) along one of a's two axes by
    less than ``tolerance_m - _REJECT_MARGIN_M``: the SAT's own first two axes, with b's true
    projection on them (not its bounding circle). The SAT's penetration is the least over its
    axes, so it is at most the tolerance there and ``boxes_overlap`` says False for every pair
    rejected here (the margin is far above the rounding of either computation). NaN never
    rejects."""
    heading_b = boxes_b[:, BoxColumn.HEADING]
    cb, sb = np.cos(heading_b), np.sin(heading_b)
    return _rectangle_apart_on_axes_of_a(dx, dy, cos_a, sin_a, half_length_a_m, half_width_a_m,
                                         0.5 * boxes_b[:, BoxColumn.LENGTH], 0.5 * boxes_b[:, BoxColumn.WIDTH],
                                         np.abs(cos_a * cb + sin_a * sb), np.abs(sb * cos_a - cb * sin_a),
                                         _REJECT_MARGIN_M - tolerance_m)


def _rectangle_apart_on_axes_of_a(dx, dy, cos_a, sin_a, half_length_a_m, half_width_a_m, half_length_b_m,
                                  half_width_b_m, cos_d, sin_d, slack_m) -> np.ndarray:
    """True where a rectangle b (centre offsets ``dx``, ``dy`` from box a's centre, half sizes
    ``half_*_b_m``, ``cos_d`` / ``sin_d`` the absolute cosine and sine of the angle between its
    length axis and a's) is apart from box a along one of a's two axes by more than ``slack_m``:
    b's projection on a's length axis is ``half_length_b cos_d + half_width_b sin_d`` about its
    centre (and the other way round on a's width axis). NaN never says apart."""
    with np.errstate(invalid="ignore"):
        return (np.abs(dx * cos_a + dy * sin_a) > half_length_a_m + half_length_b_m * cos_d + half_width_b_m * sin_d
                + slack_m) | (
            np.abs(dy * cos_a - dx * sin_a) > half_width_a_m + half_length_b_m * sin_d + half_width_b_m * cos_d
            + slack_m)


class _AnyTimeSetUp(NamedTuple):
    """What ``trajectories_overlap_any_time`` (and ``any_time_steps_read_b``) prepare before
    their step pairs: the flattened pair, step radii, trajectory bounding boxes, the candidate
    trajectory pairs (bounding boxes meet), the runs of repeated steps, the box rows and a's
    axis frames."""

    fp: _FlatPair
    ra_all: np.ndarray
    rb_all: np.ndarray
    aabb_a: np.ndarray
    aabb_b: np.ndarray
    cand: np.ndarray
    repeats_a: np.ndarray
    repeats_b: np.ndarray
    first_a_of_run: np.ndarray
    first_b_of_run: np.ndarray
    a_rows: np.ndarray
    b_rows: np.ndarray
    frames: _AxisFrames


def _any_time_set_up(traj_a, traj_b, valid_a, valid_b, z_a, z_b) -> _AnyTimeSetUp:
    """``_AnyTimeSetUp`` of the any-time test's inputs."""
    fp = _flatten_pair(traj_a, traj_b, valid_a, valid_b, z_a, z_b)
    a_flat, va_flat, b_flat, vb_flat = fp.a, fp.valid_a, fp.b, fp.valid_b
    ia_of, ib_of = fp.ia_of, fp.ib_of
    # Broad phase 1: trajectory bounding boxes.
    ra_all = _half_diagonal_m(a_flat)
    rb_all, aabb_b = _b_radius_and_aabb(fp, traj_b)
    aabb_a = _trajectory_aabb(a_flat, va_flat, ra_all)
    cand = _aabb_candidates(aabb_a, aabb_b, ia_of, ib_of)

    # Only the first step of each run of identical boxes takes part in the step pairs.
    # Only the trajectories of candidate pairs are looked at (the reactive policy's prepared
    # everyone's-future boxes have far more rows than candidates).
    repeats_a = _repeats_in_rows(a_flat, va_flat, fp.z_a, np.unique(ia_of[cand]))
    repeats_b = _repeats_in_rows(b_flat, vb_flat, fp.z_b, np.unique(ib_of[cand]))
    first_a_of_run, first_b_of_run = va_flat & ~repeats_a, vb_flat & ~repeats_b

    a_rows, b_rows = a_flat.reshape(-1, BOX_DIM), b_flat.reshape(-1, BOX_DIM)
    # a's axes per box row, for the exact prefilter before the box test; only the rows of
    # candidate pairs (usually one plan) are worth the cos/sin. Centres as their own contiguous
    # columns: the prefilter gathers only these (and the radii, sizes) per block of steps.
    frame_rows = np.zeros(a_rows.shape[0], dtype=bool).reshape(a_flat.shape[:2])
    frame_rows[np.unique(ia_of[cand])] = True
    frame_rows = np.flatnonzero(frame_rows)
    cos_a_rows, sin_a_rows = np.zeros(a_rows.shape[0]), np.zeros(a_rows.shape[0])
    cos_a_rows[frame_rows] = np.cos(a_rows[frame_rows, BoxColumn.HEADING])
    sin_a_rows[frame_rows] = np.sin(a_rows[frame_rows, BoxColumn.HEADING])
    frames = _AxisFrames(
        ax=np.ascontiguousarray(a_rows[:, 0]), ay=np.ascontiguousarray(a_rows[:, 1]),
        cos_a=cos_a_rows, sin_a=sin_a_rows,
        half_length_a_m=0.5 * a_rows[:, BoxColumn.LENGTH], half_width_a_m=0.5 * a_rows[:, BoxColumn.WIDTH],
        bx=np.ascontiguousarray(b_rows[:, 0]), by=np.ascontiguousarray(b_rows[:, 1]), radius_b_m=rb_all.ravel(),
    )
    return _AnyTimeSetUp(fp, ra_all, rb_all, aabb_a, aabb_b, cand, repeats_a, repeats_b, first_a_of_run,
                         first_b_of_run, a_rows, b_rows, frames)


def _block_margin_m(tolerance_m: float) -> float:
    """How near (m) two blocks' circle bounds must come for their step pairs to be looked at:
    boxes that overlap have bounding circles that meet; the margin keeps rounding (and the
    tolerance, far below it) out of the blocks' decision."""
    return math.sqrt(max(tolerance_m, 0.0)) + _REJECT_MARGIN_M


class _Chunk(NamedTuple):
    """One chunk of ``_candidate_chunks``: the batch indices ``pairs`` of its candidate pairs,
    each side's trajectory ``ia``, ``ib``, the steps of each side that take part, and each side's
    boxes ``(n, T*, 5)`` and step radii ``(n, T*)`` of those trajectories (``_rows_of``)."""

    pairs: np.ndarray
    ia: np.ndarray
    ib: np.ndarray
    steps_a: np.ndarray
    steps_b: np.ndarray
    boxes_a: np.ndarray
    radius_a: np.ndarray
    boxes_b: np.ndarray
    radius_b: np.ndarray


def _rows_of(values: np.ndarray, rows: np.ndarray, every_pair: bool) -> np.ndarray:
    """``values[rows]`` (one side's trajectories ``(N*, ...)`` of a chunk's pairs, ``rows`` their
    indices), read-only, without the copy where it is not needed: a broadcast view of the one row
    of a side with one trajectory (the plan against every sample, else copied once per sample,
    twice a call), and ``values`` itself where ``every_pair`` (the chunk holds every pair of the
    batch, in order) and the side has one trajectory per pair (its batch indices are then
    ``arange``, ``_batch_index``). The same values either way; nothing writes to them."""
    if values.shape[0] == 1:
        return np.broadcast_to(values[0], (rows.size,) + values.shape[1:])
    if every_pair and values.shape[0] == rows.size:
        return values
    return values[rows]


def _candidate_chunks(su: _AnyTimeSetUp):
    """The candidate trajectory pairs of ``su`` in chunks of at most ``_PAIRWISE_CHUNK_ELEMENTS``
    step pairs (``_Chunk``), with (broad phase 2) the steps of each side that take part: the
    first of a run, whose circle meets the other side's trajectory bounding box."""
    fp = su.fp
    ta, tb = fp.a.shape[-2], fp.b.shape[-2]
    chunk = max(1, _PAIRWISE_CHUNK_ELEMENTS // (ta * tb))
    for start in range(0, su.cand.size, chunk):
        pairs = su.cand[start : start + chunk]
        ia, ib = fp.ia_of[pairs], fp.ib_of[pairs]
        every_pair = pairs.size == fp.ia_of.size  # cand is sorted: then pairs is arange
        boxes_a, radius_a = _rows_of(fp.a, ia, every_pair), _rows_of(su.ra_all, ia, every_pair)
        boxes_b, radius_b = _rows_of(fp.b, ib, every_pair), _rows_of(su.rb_all, ib, every_pair)
        steps_a = su.first_a_of_run[ia] & _circles_meet_aabb(boxes_a, radius_a, su.aabb_b[ib])
        steps_b = su.first_b_of_run[ib] & _circles_meet_aabb(boxes_b, radius_b, su.aabb_a[ia])
        yield _Chunk(pairs, ia, ib, steps_a, steps_b, boxes_a, radius_a, boxes_b, radius_b)


def trajectories_overlap_any_time(
    traj_a: np.ndarray,
    traj_b: np.ndarray,
    valid_a: np.ndarray | None = None,
    valid_b: np.ndarray | None = None,
    tolerance_m: float = TOUCH_TOLERANCE_M,
    z_a: np.ndarray | None = None,
    z_b: np.ndarray | None = None,
) -> AnyTimeOverlap:
    """Does some box of ``traj_a`` ``(..., Ta, 5)`` overlap some box of ``traj_b`` ``(..., Tb, 5)``?

    Crossing in space at any pair of times (the metrics' conflict, ``docs/metrics.md``, "Boxes
    and overlap"). Leading dimensions broadcast; the horizons may differ. Only the sampled boxes
    are compared, as the conflict is defined: an agent that moves more than its own length per
    step can step over a thin crossing. Heights ``z_*`` ``(..., T*)`` (default None: 2-D): a pair
    of boxes vertically apart does not cross (a road under a bridge).

    Cost: per-trajectory bounding boxes (O(T) each, computed on the un-broadcast inputs), then
    for the trajectory pairs whose bounding boxes meet, blocks of 8 steps whose circle bounds
    meet, then on each of their step pairs b's bounding circle against a's box on a's axes, then
    the exact box test on the surviving step pairs (every filter rejects only boxes that are
    apart by far more than rounding, so the filters change the cost, never the answer). A run of steps whose boxes are
    bit-identical (a stopped car or ego: most of a busy scene's steps) is tested at its first
    step only and the answer copied to the run: the same results to the bit, for far fewer pairs.
    """
    su = _any_time_set_up(traj_a, traj_b, valid_a, valid_b, z_a, z_b)
    fp, repeats_a, repeats_b, a_rows, b_rows, frames = (
        su.fp, su.repeats_a, su.repeats_b, su.a_rows, su.b_rows, su.frames)
    a_flat, b_flat = fp.a, fp.b
    ia_of, ib_of, lead = fp.ia_of, fp.ib_of, fp.lead
    ta, tb = a_flat.shape[-2], b_flat.shape[-2]
    num_pairs = ia_of.size

    touched_a = np.zeros((num_pairs, ta), dtype=bool)
    touched_b = np.zeros((num_pairs, tb), dtype=bool)
    first_a = np.full(num_pairs, ta, dtype=np.int64)
    pair_b = np.full(num_pairs, tb, dtype=np.int64)

    block_margin_m = _block_margin_m(tolerance_m)
    for chunk in _candidate_chunks(su):
        pairs, ia, ib = chunk.pairs, chunk.ia, chunk.ib
        # Broad phase 3: blocks of steps, then b's bounding circle against a's box on a's axes.
        p, i, j = _near_step_pairs(chunk.boxes_a, chunk.radius_a, chunk.steps_a, chunk.boxes_b, chunk.radius_b,
                                   chunk.steps_b, block_margin_m, frames, ia * ta, ib * tb, tolerance_m)
        if p.size == 0:
            continue
        # Gathers go through flat row indices (np.take), several times faster than 2-D fancy
        # indexing here.
        row_a = ia[p] * ta + i
        row_b = ib[p] * tb + j
        level = fp.at_one_level(ia[p], i, ib[p], j)
        if level is not True:
            p, i, j, row_a, row_b = p[level], i[level], j[level], row_a[level], row_b[level]
        # The exact box test on the rest, where its answer can change the result.
        hit = _hits_that_decide(a_rows, b_rows, frames, row_a, row_b, p, i, j, pairs.size, ta, tb, tolerance_m)
        p, i, j = p[hit], i[hit], j[hit]
        if p.size == 0:
            continue
        gp = pairs[p]
        touched_a[gp, i] = True
        touched_b[gp, j] = True
        np.minimum.at(first_a, gp, i)
        at_first = i == first_a[gp]
        np.minimum.at(pair_b, gp[at_first], j[at_first])

    # The first step of a run is the run's earliest, so first_a and pair_b (earliest touching
    # steps) are already exact; touched_* only need copying along the runs.
    if repeats_a.any():
        touched_a = _spread_over_repeats(touched_a, repeats_a[ia_of])
    if repeats_b.any():
        touched_b = _spread_over_repeats(touched_b, repeats_b[ib_of])
    overlap = touched_a.any(axis=-1)
    first_a = np.where(overlap, first_a, -1)
    first_b = np.where(overlap, np.argmax(touched_b, axis=-1), -1)
    pair_b = np.where(overlap, pair_b, -1)
    cross = np.stack([first_a, pair_b], axis=-1)
    return AnyTimeOverlap(
        overlap=overlap.reshape(lead),
        first_step_a=first_a.reshape(lead),
        first_step_b=first_b.reshape(lead),
        cross_pair=cross.reshape(lead + (2,)),
        touched_a=touched_a.reshape(lead + (ta,)),
        touched_b=touched_b.reshape(lead + (tb,)),
    )


def any_time_steps_read_b(traj_a: np.ndarray, traj_b: np.ndarray, tolerance_m: float = TOUCH_TOLERANCE_M) -> np.ndarray:
    """``(...)`` int64: ``any_time_steps_read(trajectories_overlap_any_time(traj_a, traj_b,
    tolerance_m=tolerance_m))[1]`` to the bit (2-D, every finite step valid), without the rest of
    the test: for each trajectory of ``traj_b`` ``(..., Tb, 5)``, how many leading steps reach
    its last step whose box meets some box of ``traj_a`` ``(..., Ta, 5)`` (0: none meets). The
    step record asks only this of its samples (how far to follow their heights,
    ``RoadLevels.plan_touch_steps``).

    The same broad phases and exact box test as the any-time test; only the last touching step
    of each pair is searched for, so most exact tests are left out. First the block pairs of each
    pair's highest b-block that meets a block of a: a pair touching there has its last step there
    (no higher block can meet), and only the others are searched in their other blocks. In each
    search the exact test goes first to each b step's nearest a step (by centres), then only to
    the step pairs after the last hit so far (``_last_hits``): a hit at or before it changes no
    answer. A run of repeated b steps counts as touched through its end, as the test copies it."""
    su = _any_time_set_up(traj_a, traj_b, None, None, None, None)
    fp, tb = su.fp, su.fp.b.shape[-2]
    last = _extreme_touching_steps_b(su, tolerance_m, last=True)
    steps = np.zeros(fp.ia_of.size, dtype=np.int64)
    hit = np.flatnonzero(last >= 0)
    if hit.size:
        # Through the end of the run of repeated steps the last touching step starts.
        after = np.arange(tb) > last[hit, None]
        ends_run = after & ~su.repeats_b[fp.ib_of[hit]]
        steps[hit] = np.where(ends_run.any(axis=1), np.argmax(ends_run, axis=1), tb)
    return steps.reshape(fp.lead)


def any_time_first_steps_b(traj_a: np.ndarray, traj_b: np.ndarray | BoxTrajectories,
                           tolerance_m: float = TOUCH_TOLERANCE_M) -> np.ndarray:
    """``(...)`` int64: ``trajectories_overlap_any_time(traj_a, traj_b,
    tolerance_m=tolerance_m).first_step_b`` to the bit (2-D, every finite step valid; ``traj_b``
    plain or prepared ``BoxTrajectories``), without the rest of the test: for each trajectory
    of ``traj_b`` ``(..., Tb, 5)`` its first step whose box meets some box of ``traj_a``
    ``(..., Ta, 5)``, -1 where none does (so ``>= 0`` is the test's ``overlap``). The ``p4p``
    predictor asks only this of its samples against the plan on a map of one road level.

    ``any_time_steps_read_b``'s search the other way round: first the block pairs of each
    pair's lowest b-block that meets a block of a (a pair touching there has its first step
    there), the others in their other blocks; in each, each b step's nearest a step first, then
    only the step pairs before the first hit so far. The first step of a run of repeated b steps
    is the run's earliest, so the first touching step is one the test pairs."""
    su = _any_time_set_up(traj_a, traj_b, None, None, None, None)
    return _extreme_touching_steps_b(su, tolerance_m, last=False).reshape(su.fp.lead)


def _extreme_touching_steps_b(su: _AnyTimeSetUp, tolerance_m: float, last: bool) -> np.ndarray:
    """``(N,)`` int64 per pair of ``su``: the last (``last``) or first touching first-of-run b
    step (-1: none), by the broad phases and exact box test of the any-time test, searched in the
    pair's highest (lowest) meeting b-block first and then nearest-first (``_last_hits``). The
    first is searched as the last of the steps counted backwards (``tb - 1 - j``): the same
    rounds, mirrored."""
    fp, a_rows, b_rows, frames = su.fp, su.a_rows, su.b_rows, su.frames
    ta, tb = fp.a.shape[-2], fp.b.shape[-2]
    extreme = np.full(fp.ia_of.size, -1, dtype=np.int64)  # per pair, in the searched direction
    block_margin_m = _block_margin_m(tolerance_m)
    for chunk in _candidate_chunks(su):
        pairs, ia, ib, steps_a, steps_b = chunk.pairs, chunk.ia, chunk.ib, chunk.steps_a, chunk.steps_b
        meet = _meeting_blocks(chunk.boxes_a, chunk.radius_a, steps_a, chunk.boxes_b, chunk.radius_b, steps_b,
                               block_margin_m)
        rects_b = (_block_rectangles(chunk.boxes_b, steps_b, meet.any(axis=1))
                   if meet.sum() >= _BLOCK_FILTER_MIN_PAIRS else None)
        b_meets = meet.any(axis=1)  # (n, Bb)
        found = np.full(pairs.size, -1, dtype=np.int64)
        if last:
            top = b_meets.shape[1] - 1 - np.argmax(b_meets[:, ::-1], axis=1)
            at_top = meet & (np.arange(b_meets.shape[1]) == top[:, None])[:, None, :]
            rounds = (at_top, None)
        else:
            rounds = (meet,)
        for blocks in rounds:
            if blocks is None:  # the pairs not touching in their top block: all their other blocks
                blocks = meet & ~at_top & (found < 0)[:, None, None]
            p, i, j = _step_pairs_in_blocks(*np.nonzero(blocks), ta, steps_a, tb, steps_b, frames, ia * ta, ib * tb,
                                            tolerance_m, rects_b)
            if p.size:
                np.maximum(found, _last_hits(a_rows, b_rows, frames, ia[p] * ta + i, ib[p] * tb + j, p,
                                             j if last else tb - 1 - j, pairs.size, tb, tolerance_m), out=found)
        extreme[pairs] = found
    if not last:
        extreme = np.where(extreme >= 0, tb - 1 - extreme, -1)
    return extreme


def _last_hits(a_rows: np.ndarray, b_rows: np.ndarray, frames: _AxisFrames, row_a: np.ndarray, row_b: np.ndarray,
               p: np.ndarray, j: np.ndarray, num_pairs: int, tb: int, tolerance_m: float) -> np.ndarray:
    """``(num_pairs,)`` the last b step ``j`` among the step pairs ``(p, ·, j)`` (boxes at the flat
    rows ``row_a`` of ``a_rows`` and ``row_b`` of ``b_rows``) whose boxes overlap
    (``boxes_overlap``), -1 for a pair with none: each b step's nearest pair by centres first,
    then only the pairs after the last hit so far (through ``_apart_on_axes_of_a_as_boxes``,
    exact), as ``_hits_that_decide`` orders its rounds."""
    last = np.full(num_pairs, -1, dtype=np.int64)
    if p.size < _DECIDING_ROUNDS_MIN_PAIRS:
        hit = boxes_overlap(np.take(a_rows, row_a, axis=0), np.take(b_rows, row_b, axis=0), tolerance_m)
        np.maximum.at(last, p[hit], j[hit])
        return last
    dx, dy, gap = _centre_offsets(frames, row_a, row_b)
    key = p * tb + j
    nearest = _least_per_key(gap, key, num_pairs * tb)
    first = (gap == nearest[key]) | np.isnan(gap)
    tested = np.flatnonzero(first)
    hit = boxes_overlap(np.take(a_rows, row_a[tested], axis=0), np.take(b_rows, row_b[tested], axis=0), tolerance_m)
    np.maximum.at(last, p[tested[hit]], j[tested[hit]])
    rest = np.flatnonzero(~first & (j > last[p]))
    if rest.size:
        hit = rest[_exact_hits_past_box_filter(a_rows, b_rows, frames, row_a[rest], row_b[rest], dx[rest], dy[rest],
                                               tolerance_m)]
        np.maximum.at(last, p[hit], j[hit])
    return last
