"""Round 13's speed-ups of the reactive policy's step (issue 19) give the answers of the code they
replace: the futures' bounding boxes from the log's windows (``window_aabbs``) against the
per-step circles and against preparing the futures, the stacked separating-axis test against
the per-axis one (to the bit), the history's NaN as 0 against ``np.nan_to_num``, and the batch
index against ``np.broadcast_to``'s."""

from __future__ import annotations

import math

import numpy as np
import pytest

from p4p_sumo import geometry
from p4p_sumo.agents import reactive
from p4p_sumo.geometry import BoxTrajectories, window_aabbs
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_scenario, run_prepared


def _random_boxes(rng: np.random.Generator, rows: int, steps: int) -> np.ndarray:
    boxes = np.concatenate([rng.normal(0.0, 50.0, (rows, steps, 3)), rng.uniform(1.0, 5.0, (rows, steps, 2))], axis=-1)
    boxes[rng.random((rows, steps)) < 0.05, rng.integers(0, 5)] = np.nan
    return boxes


@pytest.mark.parametrize("steps, window", [(91, 80), (200, 80), (10, 80), (80, 80), (81, 80), (7, 3), (1, 80)])
def test_window_bounding_boxes_are_each_windows_own(steps, window):
    rng = np.random.default_rng(steps * 100 + window)
    boxes = _random_boxes(rng, 12, steps)
    valid = rng.random((12, steps)) < 0.8
    valid[0] = False  # a track never valid: empty boxes
    table = window_aabbs(boxes, valid, window)
    assert table.shape == (steps, 12, 4)
    for start in range(steps):
        part = boxes[:, start:start + window]
        ok = geometry._valid_or_finite(part, valid[:, start:start + window])
        want = geometry._trajectory_aabb_per_step(part, ok, geometry._half_diagonal_m(part))
        np.testing.assert_array_equal(table[start], want)
    assert np.isinf(table[:, 0]).all()


def test_the_policy_prepares_its_futures_as_a_plain_prepare(monkeypatch):
    """A busy bundled scene: the batch the policy prepares each step with the futures' bounding
    boxes from the log's windows is the plain ``prepare`` of the same boxes."""
    plain_prepare = BoxTrajectories.prepare.__func__
    checked = []

    def check(cls, boxes, valid=None, leading_aabb=None):
        got = plain_prepare(cls, boxes, valid, leading_aabb)
        if leading_aabb is not None:
            want = plain_prepare(cls, boxes, valid)
            for part_got, part_want in zip(got, want):
                np.testing.assert_array_equal(part_got, part_want)
            checked.append(leading_aabb.shape[0])
        return got

    monkeypatch.setattr(BoxTrajectories, "prepare", classmethod(check))
    scenario, network = prepare_scenario(None, "344b8c549f39d0b2")
    run_prepared(scenario, network, RunOptions(predictor="cv", agents="reactive", max_steps=15))
    assert len(checked) >= 14 and min(checked) > 10


def _per_axis_penetration_m(a, b, motion_ab):
    """The separating-axis test one axis at a time (as it was before the axes were stacked)."""
    dx, dy = b[..., 0] - a[..., 0], b[..., 1] - a[..., 1]
    ca, sa, cb, sb = np.cos(a[..., 2]), np.sin(a[..., 2]), np.cos(b[..., 2]), np.sin(b[..., 2])
    hla, hwa, hlb, hwb = 0.5 * a[..., 3], 0.5 * a[..., 4], 0.5 * b[..., 3], 0.5 * b[..., 4]
    cos_d, sin_d = np.abs(ca * cb + sa * sb), np.abs(sb * ca - cb * sa)
    mx, my = (None, None) if motion_ab is None else (motion_ab[..., 0], motion_ab[..., 1])

    def axis(nx, ny, ra, rb):
        gap = dx * nx + dy * ny
        if mx is None:
            return ra + rb - np.abs(gap)
        m = mx * nx + my * ny
        return np.minimum(np.maximum(m, 0.0) + ra, gap + rb) - np.maximum(np.minimum(m, 0.0) - ra, gap - rb)

    pen = axis(ca, sa, hla, hlb * cos_d + hwb * sin_d)
    pen = np.minimum(pen, axis(-sa, ca, hwa, hlb * sin_d + hwb * cos_d))
    pen = np.minimum(pen, axis(cb, sb, hla * cos_d + hwa * sin_d, hlb))
    pen = np.minimum(pen, axis(-sb, cb, hla * sin_d + hwa * cos_d, hwb))
    if mx is not None:
        norm = np.hypot(mx, my)
        moving = norm > geometry._MIN_SWEEP_M
        safe = np.where(moving, norm, 1.0)
        nx, ny = -my / safe, mx / safe
        ra = hla * np.abs(ca * nx + sa * ny) + hwa * np.abs(-sa * nx + ca * ny)
        rb = hlb * np.abs(cb * nx + sb * ny) + hwb * np.abs(-sb * nx + cb * ny)
        pen = np.minimum(pen, np.where(moving, axis(nx, ny, ra, rb), np.inf))
    return pen


@pytest.mark.parametrize("shape", [(), (1,), (30,), (2, 17)])
def test_stacked_axes_give_the_per_axis_penetration_to_the_bit(shape):
    rng = np.random.default_rng(len(shape) * 10 + sum(shape))
    for _ in range(20):
        a = _random_boxes(rng, 1, math.prod(shape)).reshape(shape + (5,))
        b = _random_boxes(rng, 1, math.prod(shape)).reshape(shape + (5,))
        b[..., :2] = a[..., :2] + rng.normal(0.0, 3.0, shape + (2,))  # many pairs meet
        motion = rng.normal(0.0, 1.0, shape + (2,)) * (rng.random(shape + (1,)) < 0.8)  # some stand still
        for m in (None, motion):
            got = geometry._box_sat_penetration_m(a, b, m)
            want = _per_axis_penetration_m(a, b, m)
            assert np.shape(got) == np.shape(want)
            assert np.asarray(got).tobytes() == np.asarray(want).tobytes()
    # One box against many (broadcast), as the one-box path test asks it.
    many = _random_boxes(rng, 1, 40)[0]
    assert geometry._box_sat_penetration_m(many, many[3], None).tobytes() == _per_axis_penetration_m(many, many[3], None).tobytes()


def test_nan_as_zero_is_nan_to_num():
    rng = np.random.default_rng(3)
    states = rng.normal(0.0, 10.0, (20, 11, 10))
    states[rng.random((20, 11)) < 0.3] = np.nan
    states[0, 0, 0] = -0.0
    got = reactive._nan_as_zero(states)
    assert np.isnan(states).any() and got is not states
    assert got.tobytes() == np.nan_to_num(states).tobytes()
    states[1, 2, 3], states[2, 3, 4] = np.inf, -np.inf
    assert reactive._nan_as_zero(states).tobytes() == np.nan_to_num(states).tobytes()


@pytest.mark.parametrize("own, lead", [((7, 1), (7, 99)), ((99,), (7, 99)), ((1,), (5,)), ((3, 1, 2), (3, 4, 2))])
def test_batch_index_is_broadcast_to(own, lead):
    got = geometry._batch_index(own, lead)
    want = np.broadcast_to(np.arange(math.prod(own)).reshape(own), lead).ravel()
    assert got.dtype == want.dtype and np.array_equal(got, want)
