"""Where each step's nominal plan first crosses box trajectories, for a whole run at once.

The metrics read, of each any-time test of a plan against a trajectory (``docs/metrics.md``,
"Cost of the metrics"), only whether they cross, the plan's first step touching the trajectory
and the trajectory's first step touching the plan. ``geometry.trajectories_overlap_any_time``
answers one step record at a time and finds every touching pair of steps (its ``touched_*``
masks): a sample or a realised car that follows the plan touches it at most of its step pairs.

``first_crossings`` answers the three values for every (plan, trajectory) pair of a run in one
call, each pair looking at its own steps of shared trajectories (a realised future is a window
of the agent's run-long boxes), and stops looking at a pair once its answer is known: the plan's
steps are visited in order, a ``BLOCK_STEPS``-step block at a time (each round every open pair's
next block), each against the trajectory's steps in the blocks whose circle bounds come near its
own; the first with a touching pair gives the plan's first step (and that the pair crosses), the
exact test asked first at the pair's first step that passes the filters; then the trajectory's
steps likewise give its first step, looking only at the plan's steps from its first on and the
trajectory's steps before the first sweep's earliest hit there. Each step pair tested gets the any-time test's exact test
(``geometry.boxes_overlap``, an elementwise function: the same bits for a pair whatever else is
in the batch; at one road level where heights are given), and the filters before it (trajectory
and block circle bounds, then each box's bounding circle against the other box on the other's
axes) drop only pairs apart by more than ``MARGIN_M``, far more than rounding: the same hit set,
hence the same three values to the bit. As in the any-time test, a step whose box (and height)
repeats the step before it is not looked at where that step is: its answer is that step's.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from p4p_sumo.geometry import BOX_DIM, TOUCH_TOLERANCE_M, BoxColumn, boxes_overlap, least_over_columns, vertically_apart

#: Steps per block of the block broad phase.
BLOCK_STEPS = 8

#: Pairs one sweep takes (``first_crossings`` answers more in groups of this many): the sweeps'
#: arrays hold a few kB per pair (single-step trajectories padded to a block most), so a group
#: stays within about 15 MB; a run's worker stays under its 500 MiB (issue 19).
PAIRS_PER_SEARCH = 1024

#: Two steps whose bounding circles are farther apart than this (m) are never handed to the exact
#: test: their boxes are apart by far more than its rounding and ``TOUCH_TOLERANCE_M``.
MARGIN_M = math.sqrt(TOUCH_TOLERANCE_M) + 1e-3


class FirstCrossings(NamedTuple):
    """Per (plan, trajectory) pair: ``overlap`` (some box of one overlaps some box of the other),
    ``first_step_a`` (the plan's first step touching the trajectory) and ``first_step_b`` (the
    trajectory's first step touching the plan), -1 where they do not cross: the
    ``overlap``/``first_step_a``/``first_step_b`` of ``geometry.AnyTimeOverlap``."""

    overlap: np.ndarray  # (N,) bool
    first_step_a: np.ndarray  # (N,) int64
    first_step_b: np.ndarray  # (N,) int64


class _Side(NamedTuple):
    """One side's trajectories ``(n, T, 5)`` (T padded to whole blocks) as flat step rows."""

    rows: np.ndarray  # (n * T, 5) boxes
    x: np.ndarray  # (n * T,) centre x, contiguous
    y: np.ndarray
    radius_m: np.ndarray  # (n * T,) half-diagonals
    z_m: np.ndarray  # (n * T,) heights, NaN: unknown (the 2-D test)
    cos: np.ndarray  # (n * T,) of the headings
    sin: np.ndarray
    half_length_m: np.ndarray  # (n * T,)
    half_width_m: np.ndarray
    ok: np.ndarray  # (n, T) bool: valid and finite
    repeat: np.ndarray  # (n, T) bool: ok, the step before ok, and the same box and height
    # (n, B, 4) xmin, ymin, -xmax, -ymax of each block's circles over all its ok steps (repeats
    # too: a pair whose steps begin at a repeat looks at it, its predecessor being outside them)
    bounds: np.ndarray
    num_steps: int  # T
    #: Steps of a block that can be real: BLOCK_STEPS, or fewer for trajectories shorter than one
    #: block (a single box, as the crossing-region searches ask), whose padding is not tested.
    block_width: int


def _valid_and_finite(boxes: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """The caller's mask and "no NaN/inf in the box" (as the any-time test reads validity)."""
    return np.asarray(valid, dtype=bool) & np.isfinite(boxes @ np.ones(BOX_DIM))


def _radius(boxes: np.ndarray) -> np.ndarray:
    """``(n, T)`` half-diagonals (the bounding circles' radii) of ``(n, T, 5)`` boxes."""
    return 0.5 * np.sqrt(boxes[..., BoxColumn.LENGTH] ** 2 + boxes[..., BoxColumn.WIDTH] ** 2)


def _circle_extents(boxes: np.ndarray, ok: np.ndarray, radius: np.ndarray) -> np.ndarray:
    """``(n, 4)`` xmin, ymin, xmax, ymax of the circles (``radius``) of each trajectory's ``ok``
    steps (empty, min > max, where none is)."""
    x, y = boxes[..., BoxColumn.X], boxes[..., BoxColumn.Y]
    reach = np.where(ok, radius, 0.0).max(axis=1, initial=0.0)
    out = np.empty((boxes.shape[0], 4))
    out[:, 0] = np.where(ok, x, np.inf).min(axis=1, initial=np.inf) - reach
    out[:, 1] = np.where(ok, y, np.inf).min(axis=1, initial=np.inf) - reach
    out[:, 2] = np.where(ok, x, -np.inf).max(axis=1, initial=-np.inf) + reach
    out[:, 3] = np.where(ok, y, -np.inf).max(axis=1, initial=-np.inf) + reach
    return out


def _padded(values: np.ndarray, pad: int, fill) -> np.ndarray:
    if not pad:
        return values
    return np.concatenate([values, np.full((values.shape[0], pad) + values.shape[2:], fill, dtype=values.dtype)], axis=1)


def _side(boxes: np.ndarray, ok: np.ndarray, z_m: np.ndarray | None, radius: np.ndarray) -> _Side:
    """The side of trajectories ``boxes`` ``(n, T, 5)`` (``ok`` steps, heights ``z_m`` or None,
    the boxes' ``_radius``)."""
    n, t = boxes.shape[:2]
    block_width = min(t, BLOCK_STEPS)
    pad = -t % BLOCK_STEPS
    z = np.full((n, t), np.nan) if z_m is None else np.asarray(z_m, dtype=np.float64)
    repeat = np.zeros_like(ok)
    if t > 1:
        # Column by column: one comparison of (n, T-1) each, not a reduction over 5 values.
        same = ok[:, 1:] & ok[:, :-1]
        for column in range(BOX_DIM):
            same &= boxes[:, 1:, column] == boxes[:, :-1, column]
        if z_m is not None:
            same &= (z[:, 1:] == z[:, :-1]) | (np.isnan(z[:, 1:]) & np.isnan(z[:, :-1]))
        repeat[:, 1:] = same
    boxes, z, radius = _padded(boxes, pad, 0.0), _padded(z, pad, np.nan), _padded(radius, pad, 0.0)
    ok, repeat = _padded(ok, pad, False), _padded(repeat, pad, False)
    t += pad
    x, y = boxes[..., BoxColumn.X], boxes[..., BoxColumn.Y]
    bounds = np.empty((n, t // BLOCK_STEPS, 4))
    with np.errstate(invalid="ignore"):
        for column, ends in enumerate((x - radius, y - radius, -(x + radius), -(y + radius))):
            np.copyto(ends, np.inf, where=~ok)
            bounds[..., column] = least_over_columns(ends.reshape(-1, BLOCK_STEPS)).reshape(n, -1)
    rows = boxes.reshape(-1, BOX_DIM)
    heading = rows[:, BoxColumn.HEADING]
    return _Side(rows, np.ascontiguousarray(x).ravel(), np.ascontiguousarray(y).ravel(), radius.ravel(), z.ravel(),
                 np.cos(heading), np.sin(heading), 0.5 * rows[:, BoxColumn.LENGTH], 0.5 * rows[:, BoxColumn.WIDTH],
                 ok, repeat, bounds, t, block_width)


def _taking_part(side: _Side, of: np.ndarray, steps: np.ndarray | None) -> np.ndarray:
    """``(N, T)``: the steps of trajectory ``of[n]`` that pair n looks at: valid, finite, among
    the pair's ``steps`` (None: all), and not a repeat of the step before where that one is
    looked at too (a repeat's answer is its predecessor's, which comes first)."""
    ok = side.ok[of]
    if steps is not None:
        ok &= _padded(np.asarray(steps, dtype=bool), side.num_steps - steps.shape[1], False)
    before = np.zeros_like(ok)
    before[:, 1:] = ok[:, :-1]
    return ok & ~(side.repeat[of] & before)


def first_crossings(plans: np.ndarray, plan_valid: np.ndarray, plan_z_m: np.ndarray | None,
                    boxes: np.ndarray, valid: np.ndarray, z_m: np.ndarray | None,
                    plan_of: np.ndarray, traj_of: np.ndarray | None = None,
                    steps_a: np.ndarray | None = None, steps_b: np.ndarray | None = None,
                    first_b_of: np.ndarray | None = None, stop_with: np.ndarray | None = None) -> FirstCrossings:
    """For each pair n, plan ``plan_of[n]`` of ``plans`` ``(S, Ta, 5)`` (``plan_valid``, heights
    ``plan_z_m`` or None) against trajectory ``traj_of[n]`` (default: n) of ``boxes`` ``(M, Tb, 5)``
    (``valid``, ``z_m``), looking only at the pair's plan steps ``steps_a`` ``(N, Ta)`` and
    trajectory steps ``steps_b`` ``(N, Tb)`` (None: all): the ``FirstCrossings`` of
    ``geometry.trajectories_overlap_any_time`` of the plan and the trajectory with those steps'
    validity ANDed in, to the bit (steps counted from each trajectory's start). A NaN height is
    unknown (the pair is tested in plan view), as there.

    ``first_b_of`` ``(N,)`` bool: the pairs whose ``first_step_b`` is wanted (None: all); the
    others answer -1 for it (their ``overlap`` and ``first_step_a`` as ever) and skip the second
    sweep, which is most of the cost of a pair that crosses (a standing alarm reads only whether
    a sample crosses).

    ``stop_with`` ``(N,)`` int: pairs sharing a value stop being searched once one of them crosses,
    for a caller that reads only whether any of them does (an alarm: whether any of an agent's
    top-6 samples crosses P_t); those stopped answer no crossing. Where no pair of a value
    crosses, every one was searched to the end, so "any of them crosses" is exact. Give pairs
    that must be answered on their own a value of their own (None: every pair)."""
    plans = np.asarray(plans, dtype=np.float64)
    boxes = np.asarray(boxes, dtype=np.float64)
    plan_of = np.asarray(plan_of, dtype=np.int64)
    own_trajectories = traj_of is None
    traj_of = np.arange(plan_of.shape[0]) if traj_of is None else np.asarray(traj_of, dtype=np.int64)
    total = plan_of.shape[0]
    overlap = np.zeros(total, dtype=bool)
    first_a = np.full(total, -1, dtype=np.int64)
    first_b = np.full(total, -1, dtype=np.int64)
    if total == 0 or plans.shape[1] == 0 or boxes.shape[1] == 0:
        return FirstCrossings(overlap, first_a, first_b)
    # Only the pairs whose trajectories' circle extents meet can cross.
    ok_a, ok_b = _valid_and_finite(plans, plan_valid), _valid_and_finite(boxes, valid)
    radius_a, radius_b = _radius(plans), _radius(boxes)
    box_a, box_b = _circle_extents(plans, ok_a, radius_a)[plan_of], _circle_extents(boxes, ok_b, radius_b)[traj_of]
    near = np.flatnonzero((box_a[:, 0] <= box_b[:, 2] + MARGIN_M) & (box_b[:, 0] <= box_a[:, 2] + MARGIN_M)
                          & (box_a[:, 1] <= box_b[:, 3] + MARGIN_M) & (box_b[:, 1] <= box_a[:, 3] + MARGIN_M))
    if near.size == 0:
        return FirstCrossings(overlap, first_a, first_b)
    if own_trajectories:  # traj_of is n: the near pairs' trajectories, in order
        used, traj = near, np.arange(near.size)
    else:
        used, traj = np.unique(traj_of[near], return_inverse=True)
    a = _side(plans, ok_a, plan_z_m, radius_a)
    b = _side(boxes[used], ok_b[used], None if z_m is None else np.asarray(z_m)[used], radius_b[used])
    # The pairs in groups of PAIRS_PER_SEARCH: each pair's answer is its own, and the sweeps'
    # arrays grow with the pairs (a run's crossing-region search has thousands).
    for start in range(0, near.size, PAIRS_PER_SEARCH):
        group = near[start : start + PAIRS_PER_SEARCH]
        part_a = _taking_part(a, plan_of[group], None if steps_a is None else np.asarray(steps_a)[group])
        part_b = _taking_part(b, traj[start : start + PAIRS_PER_SEARCH],
                              None if steps_b is None else np.asarray(steps_b)[group])
        found = _first_crossings(a, b, plan_of[group], traj[start : start + PAIRS_PER_SEARCH], part_a, part_b,
                                 None if first_b_of is None else np.asarray(first_b_of, dtype=bool)[group],
                                 None if stop_with is None else np.asarray(stop_with)[group])
        overlap[group], first_a[group], first_b[group] = found
    return FirstCrossings(overlap, first_a, first_b)


def _first_crossings(a: _Side, b: _Side, plan_of: np.ndarray, traj_of: np.ndarray, part_a: np.ndarray,
                     part_b: np.ndarray, first_b_of: np.ndarray | None, stop_with: np.ndarray | None) -> FirstCrossings:
    """``first_crossings`` of the prepared sides and the pairs' taking-part steps."""
    num = plan_of.shape[0]
    first_a = np.full(num, -1, dtype=np.int64)
    first_b = np.full(num, -1, dtype=np.int64)
    lo_a, lo_b = a.bounds[plan_of], b.bounds[traj_of]  # (N, Ba, 4), (N, Bb, 4)
    with np.errstate(invalid="ignore"):
        near = ((lo_a[:, :, None, 0] <= MARGIN_M - lo_b[:, None, :, 2])
                & (lo_b[:, None, :, 0] <= MARGIN_M - lo_a[:, :, None, 2])
                & (lo_a[:, :, None, 1] <= MARGIN_M - lo_b[:, None, :, 3])
                & (lo_b[:, None, :, 1] <= MARGIN_M - lo_a[:, :, None, 3]))  # (N, Ba, Bb)
    pairs = _Pairs(a, b, plan_of, traj_of, part_a, part_b,
                   bool(np.isfinite(a.z_m).any() and np.isfinite(b.z_m).any()))
    # The plan's steps in order, a block at a time: the first with a hit is the plan's first step
    # (and says the pair crosses); each is tested against the trajectory's steps in the blocks
    # near its own. The hits at that step also bound the trajectory's first step.
    bound_b = _sweep(pairs, _near_blocks(near, part_a, part_b), along_a=True, found=first_a,
                     open_=np.ones(num, dtype=bool), stop_with=stop_with)
    overlap = first_a >= 0
    # The trajectory's steps in order, likewise, for the pairs that cross (and want it), below
    # the bound: no plan step before the plan's first one touches any of them (the first sweep
    # tested those against all), and the bound is a touching step.
    open_ = overlap.copy() if first_b_of is None else overlap & first_b_of
    first_b[open_] = bound_b[open_]
    steps_a, steps_b = np.arange(part_a.shape[1]), np.arange(part_b.shape[1])
    part_a = part_a & (steps_a >= first_a[:, None])
    part_b = part_b & (steps_b < np.where(open_, bound_b, 0)[:, None])
    _sweep(pairs._replace(part_a=part_a, part_b=part_b), _near_blocks(near, part_a, part_b), along_a=False,
           found=first_b, open_=open_)
    return FirstCrossings(overlap, first_a, first_b)


def _near_blocks(near: np.ndarray, part_a: np.ndarray, part_b: np.ndarray) -> np.ndarray:
    """``near`` ``(N, Ba, Bb)`` less the block pairs without a taking-part step on both sides."""
    return near & (_blocks_with_a_step(part_a)[:, :, None] & _blocks_with_a_step(part_b)[:, None, :])


def _blocks_with_a_step(part: np.ndarray) -> np.ndarray:
    """``(N, B)``: the blocks of ``part`` ``(N, B * BLOCK_STEPS)`` bool with a True step. A block of
    8 bools is read as one 64-bit word (nonzero iff some step is True): numpy's ``any`` over an
    axis of 8 costs far more (0.7 ms against 0.01 ms for 1,024 pairs of 10 blocks)."""
    if BLOCK_STEPS == 8:
        return np.ascontiguousarray(part).view(np.uint64) != 0
    return part.reshape(part.shape[0], -1, BLOCK_STEPS).any(axis=2)


def _sweep(pairs: "_Pairs", near: np.ndarray, along_a: bool, found: np.ndarray, open_: np.ndarray,
           stop_with: np.ndarray | None = None) -> np.ndarray:
    """One side's steps in order (a's if ``along_a``, else b's), a block at a time, for the
    ``open_`` pairs: each block against the other side's steps in the blocks ``near`` it, until a
    pair's first touching step, written into ``found``. Returns, per pair, the other side's first
    step touching that first step (-1 where none was found). ``stop_with``: as in
    ``first_crossings``, pairs that stop with the first of their value that touches.

    Each round takes every open pair's next block that has a near block: few, large rounds (each
    costs about a hundred numpy calls whatever its size; on nine busy runs 745 rounds, where
    4-step groups for all pairs in step took 2,807), and a pair stops at its first block with a
    hit. (Several blocks of a pair in one round, or rounds of more than about 10^5 step pairs,
    were slower: the later blocks of a pair that crosses, and arrays past the cache.)"""
    num = found.shape[0]
    near_side = near.any(axis=2 if along_a else 1)  # (N, B) of the swept side
    open_ = open_ & near_side.any(axis=1)
    other = np.full(num, -1, dtype=np.int64)
    blocks = np.arange(near_side.shape[1])
    next_block = np.zeros(num, dtype=np.int64)
    if stop_with is not None:
        values, value_of = np.unique(stop_with, return_inverse=True)
        crossed = np.zeros(values.size, dtype=bool)
    width_a, width_b = np.arange(pairs.a.block_width), np.arange(pairs.b.block_width)
    width_swept, width_across = (width_a, width_b) if along_a else (width_b, width_a)
    while True:
        n = np.flatnonzero(open_)
        if n.size == 0:
            return other
        ahead = near_side[n] & (blocks >= next_block[n][:, None])  # (n, B)
        take = ahead & (np.cumsum(ahead, axis=1) == 1)
        q, blk = np.nonzero(take)
        next_block[n[q]] = blk + 1
        if along_a:
            r, other_blk = np.nonzero(near[n[q], blk, :])
        else:
            r, other_blk = np.nonzero(near[n[q], :, blk])
        swept = blk[r][:, None] * BLOCK_STEPS + width_swept
        across = other_blk[:, None] * BLOCK_STEPS + width_across
        pair = n[q[r]]
        hit, first, at = pairs.first_hits(pair, *((swept, across) if along_a else (across, swept)), along_a)
        found[hit], other[hit] = first, at
        open_[hit] = False
        if stop_with is not None and hit.size:
            crossed[value_of[hit]] = True
            open_ &= ~crossed[value_of]
        open_[n] &= (ahead & ~take).any(axis=1)


class _Pairs(NamedTuple):
    """The prepared sides and, per pair, its plan, its trajectory and their taking-part steps."""

    a: _Side
    b: _Side
    plan_of: np.ndarray  # (N,) into a
    traj_of: np.ndarray  # (N,) into b
    part_a: np.ndarray  # (N, Ta)
    part_b: np.ndarray  # (N, Tb)
    heights: bool  # some step of each side has a height (else every pair is at one level)

    def first_hits(self, n: np.ndarray, i: np.ndarray, j: np.ndarray,
                   along_a: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Of the touching step pairs among plan steps ``i`` ``(Q, m)`` x trajectory steps ``j``
        ``(Q, p)`` of pairs ``n`` ``(Q,)`` (non-decreasing; a pair may take several rows), per
        pair with one: the pair, its first touching step of the swept side (a's if ``along_a``)
        and the other side's first step touching that one.

        Touching: both taking part (a step that does not has a reach of -inf), b's circle within ``MARGIN_M`` of a's box on a's axes and a's
        circle of b's box on b's axes (farther, the boxes are apart on that axis and the exact
        test says False), at one level, and ``boxes_overlap`` (the exact test, on the pairs'
        boxes as contiguous rows). The exact test is asked first of each pair's first swept step
        that passes the filters, then of the rest only for the pairs without a hit there (a
        sample that follows the plan touches it at most step pairs of a block: one decides)."""
        a, b = self.a, self.b
        row_a = self.plan_of[n][:, None] * a.num_steps + i
        row_b = self.traj_of[n][:, None] * b.num_steps + j

        def of_a(values):
            return np.take(values, row_a)[:, :, None]  # (Q, m, 1)

        def of_b(values):
            return np.take(values, row_b)[:, None, :]  # (Q, 1, p)

        # A step not taking part gets a reach of -inf: no box is within it (NaN boxes neither).
        part_a = np.take(self.part_a, n[:, None] * self.part_a.shape[1] + i)[:, :, None]
        part_b = np.take(self.part_b, n[:, None] * self.part_b.shape[1] + j)[:, None, :]
        half_length_a = np.where(part_a, of_a(a.half_length_m), -np.inf)
        reach = np.where(part_b, of_b(b.radius_m), -np.inf) + MARGIN_M
        dx, dy = of_b(b.x) - of_a(a.x), of_b(b.y) - of_a(a.y)
        cos_a, sin_a = of_a(a.cos), of_a(a.sin)
        with np.errstate(invalid="ignore"):
            near = ((np.abs(dx * cos_a + dy * sin_a) <= half_length_a + reach)
                    & (np.abs(dy * cos_a - dx * sin_a) <= of_a(a.half_width_m) + reach))
        q, ii, jj = np.nonzero(near)
        if q.size == 0:
            return _NO_HITS
        ra, rb = row_a[q, ii], row_b[q, jj]
        # ... and a's bounding circle against b's box on b's axes, on the survivors.
        dx, dy = np.take(b.x, rb) - np.take(a.x, ra), np.take(b.y, rb) - np.take(a.y, ra)
        cos_b, sin_b, reach = np.take(b.cos, rb), np.take(b.sin, rb), np.take(a.radius_m, ra) + MARGIN_M
        with np.errstate(invalid="ignore"):
            keep = ((np.abs(dx * cos_b + dy * sin_b) <= np.take(b.half_length_m, rb) + reach)
                    & (np.abs(dy * cos_b - dx * sin_b) <= np.take(b.half_width_m, rb) + reach))
        if self.heights:
            keep &= ~vertically_apart(np.take(a.z_m, ra), np.take(b.z_m, rb))
        q, ra, rb = q[keep], ra[keep], rb[keep]
        if q.size == 0:
            return _NO_HITS
        pair = n[q]
        step_a, step_b = i[q, ii[keep]], j[q, jj[keep]]
        swept, across = (step_a, step_b) if along_a else (step_b, step_a)
        # Each pair's first swept step among the candidates, then the exact test: there first,
        # and on the rest for the pairs it left without a hit.
        size = int(n.max()) + 1
        first = np.full(size, _BIG, dtype=np.int64)
        np.minimum.at(first, pair, swept)
        ask = swept == first[pair]
        hit = np.zeros(q.size, dtype=bool)
        hit[ask] = boxes_overlap(np.take(a.rows, ra[ask], axis=0), np.take(b.rows, rb[ask], axis=0), TOUCH_TOLERANCE_M)
        decided = np.zeros(size, dtype=bool)
        decided[pair[hit]] = True
        ask = ~ask & ~decided[pair]
        if ask.any():
            hit[ask] = boxes_overlap(np.take(a.rows, ra[ask], axis=0), np.take(b.rows, rb[ask], axis=0),
                                     TOUCH_TOLERANCE_M)
        pair, swept, across = pair[hit], swept[hit], across[hit]
        if pair.size == 0:
            return _NO_HITS
        first = np.full(size, _BIG, dtype=np.int64)
        np.minimum.at(first, pair, swept)
        at = swept == first[pair]
        other = np.full(size, _BIG, dtype=np.int64)
        np.minimum.at(other, pair[at], across[at])
        hit_pairs = np.flatnonzero(first < _BIG)
        return hit_pairs, first[hit_pairs], other[hit_pairs]


_BIG = np.iinfo(np.int64).max
_NO_HITS = (np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64))
