"""``Path.project`` in a window, ``Path.sub_path`` and ``nominal_profile``'s block check, done in
plain floats (``kinematics``), against the numpy code they replaced, to the bit."""

from __future__ import annotations

import math

import numpy as np

from p4p_sumo import kinematics
from p4p_sumo.kinematics import AccelerationLimits, Path, nominal_profile


def _project_arrays(path: Path, xy: np.ndarray, s_min_m, s_max_m) -> tuple[float, float]:
    """``project`` with bounds as it was: every segment, in arrays."""
    a = path.points[:-1]
    ab = path.points[1:] - a
    denom = np.maximum((ab * ab).sum(axis=1), 1e-12)
    t = np.clip(((xy - a) * ab).sum(axis=1) / denom, 0.0, 1.0)
    seg_len = np.sqrt(denom)
    lo = -np.inf if s_min_m is None else min(float(s_min_m), path.length_m)
    hi = np.inf if s_max_m is None else max(float(s_max_m), lo)
    inside = (path.s_m[1:] >= lo) & (path.s_m[:-1] <= hi)
    t = np.clip(np.clip(t, (lo - path.s_m[:-1]) / seg_len, None), None, (hi - path.s_m[:-1]) / seg_len)
    t = np.clip(t, 0.0, 1.0)
    d = np.where(inside, np.hypot(*(a + t[:, None] * ab - xy).T), np.inf)
    k = int(np.argmin(d))
    return float(path.s_m[k] + t[k] * np.sqrt(denom[k])), float(d[k])


def _random_path(rng, n: int | None = None) -> Path:
    n = int(rng.integers(2, 40)) if n is None else n
    scale = rng.choice([0.01, 0.5, 3.0, 30.0])
    points = np.cumsum(rng.normal(size=(n, 2)) * scale, axis=0) + rng.choice([0.0, 1000.0, -5e3])
    return Path.from_points(points, rng.choice([5.0, 8.33, 13.4], n))


def _bits(*values) -> tuple[bytes, ...]:
    return tuple(np.float64(v).tobytes() for v in values)


def test_project_in_a_window_is_the_arrays_to_the_bit():
    """Windows of a few metres round a point's arc length (the route progress's), windows open
    on one side, empty ones (past the end, before the start: the arrays run then), points on
    vertices, far away and NaN."""
    rng = np.random.default_rng(11)
    windowed = 0
    for _ in range(400):
        path = _random_path(rng)
        for _ in range(6):
            s = rng.uniform(-2.0, path.length_m + 2.0)
            xy = path.xy_at(np.array(s)) + rng.normal(size=2) * rng.choice([0.0, 0.3, 3.0, 50.0])
            if rng.random() < 0.1:
                xy = path.points[int(rng.integers(len(path.points)))].copy()
            lo = max(s - 2.0, 0.0) if rng.random() < 0.8 else None
            hi = s + rng.uniform(0.0, 4.0) if rng.random() < 0.8 else None
            if rng.random() < 0.05:
                lo, hi = path.length_m + 5.0, path.length_m + 9.0  # nothing inside
            if lo is None and hi is None:
                continue
            windowed += path._project_window(xy, -math.inf if lo is None else min(lo, path.length_m),
                                             math.inf if hi is None else max(hi, -math.inf if lo is None else
                                                                             min(lo, path.length_m))) is not None
            assert _bits(*path.project(xy, lo, hi)) == _bits(*_project_arrays(path, xy, lo, hi))
    assert windowed > 1500  # the float path ran, not only the arrays
    nan = np.array([np.nan, 1.0])
    path = _random_path(rng, 10)
    assert _bits(*path.project(nan, 0.0, 3.0)) == _bits(*_project_arrays(path, nan, 0.0, 3.0))


def test_sub_path_is_from_points_to_the_bit():
    """From arc lengths inside segments, on vertices, before 0, at and past the end; paths with a
    short gap (``from_points`` drops a point: the general construction runs) and made without
    ``from_points`` (``from_measured_points``)."""
    rng = np.random.default_rng(12)
    for trial in range(400):
        path = _random_path(rng)
        if trial % 7 == 0:
            points = path.points.copy()
            points[len(points) // 2] += 1e-7  # a gap of 1e-7 m, kept by a raw Path
            seg = np.hypot(*(points[1:] - points[:-1]).T)
            path = Path(points, kinematics._arc_lengths(seg), path.speed_limit_mps)
        elif trial % 7 == 1:
            seg = np.hypot(*(path.points[1:] - path.points[:-1]).T)
            path = Path.from_measured_points(path.points, seg, 13.4)
        starts = [-1.0, 0.0, path.length_m, path.length_m + 3.0, *path.s_m[1:-1],
                  *rng.uniform(0.0, path.length_m, 8), np.float64(rng.uniform(0.0, path.length_m))]
        for start in starts:
            got, want = path.sub_path(start), path._sub_path_from_points(start)
            for g, w in ((got.points, want.points), (got.s_m, want.s_m), (got.speed_limit_mps, want.speed_limit_mps)):
                assert g.dtype == w.dtype and g.shape == w.shape and g.tobytes() == w.tobytes(), (trial, start)
            # Just after a vertex: the first segment is short, from_points drops the vertex.
            nudged = path.s_m[len(path.s_m) // 2] - 1e-7
            got, want = path.sub_path(nudged), path._sub_path_from_points(nudged)
            assert got.points.tobytes() == want.points.tobytes() and got.s_m.tobytes() == want.s_m.tobytes()


def _first_failing_step_arrays(steps_: kinematics._NominalSteps, s: np.ndarray, target: float, steps: int) -> int:
    """The block check as it was: every step's own target, in arrays."""
    lane = np.maximum(steps_.vertex_s.searchsorted(s[:-1], side="right") - 1, 0)
    actual = np.minimum(steps_.lane_limits[lane], np.sqrt(steps_.two_decel * np.maximum(steps_.length - s[:-1], 0.0)))
    holds = (actual == target) & (s[1:] <= steps_.length)
    return int(np.argmin(holds)) if not holds.all() else steps


def test_the_block_check_finds_the_arrays_first_failing_step(monkeypatch):
    """Each block's first failing step (a new lane limit, the end's target below the block's,
    a step past the end) is the one the per-step arrays find, on paths whose limits change at
    vertices, and the profiles stay the loop's (``test_step_loop_speed`` checks them too)."""
    rng = np.random.default_rng(13)
    checked = []
    search = kinematics._NominalSteps._first_failing_step

    def both(self, s, target, steps):
        got = search(self, s, target, steps)
        checked.append((got, _first_failing_step_arrays(self, np.array(s), target, steps)))
        return got

    monkeypatch.setattr(kinematics._NominalSteps, "_first_failing_step", both)
    for _ in range(600):
        n = int(rng.integers(2, 40))
        points = np.cumsum(rng.uniform(0.0, rng.choice([0.5, 3.0, 20.0]), (n, 2)), axis=0)
        limits = np.repeat(rng.choice([5.0, 8.33, 13.4, 20.0], n), rng.integers(1, 4, n))[:n]
        path = Path.from_points(points, limits)
        accel = AccelerationLimits(float(rng.choice([0.5, 1.5, 3.0])), float(rng.choice([1.0, 3.0])), 8.0, 2.0)
        nominal_profile(float(rng.choice([0.0, rng.uniform(0.0, 25.0)])), path, accel)
    assert len(checked) > 500 and any(0 < k < 80 for k, _ in checked) and any(k == 80 for k, _ in checked)
    assert all(got == want for got, want in checked)


def _trajectory_along_as_it_was(path: Path, s_m, speed_mps, *, wrap_heading=True, heading_on_point_rad=None):
    """``trajectory_along`` before its per-path heading tables: ``xy_at`` with its clip, then
    ``heading_at`` of the look-ahead from every segment's arctan2, wrapped per point."""
    from p4p_sumo.scenario import normalize_angle
    from p4p_sumo.trajectory import TRAJ_DIM

    s_m = np.asarray(s_m, dtype=np.float64)
    out = np.empty(s_m.shape + (TRAJ_DIM,))
    s = np.clip(s_m, 0.0, path.length_m)
    out[..., 0] = np.interp(s, path.s_m, path.points[:, 0])
    out[..., 1] = np.interp(s, path.s_m, path.points[:, 1])
    if path.length_m > 0:
        d = path.points[1:] - path.points[:-1]
        headings = np.arctan2(d[..., 1], d[..., 0])
        ahead = np.minimum(s_m + kinematics.HEADING_LOOKAHEAD_M, path.length_m)
        k = np.clip(path.s_m.searchsorted(ahead, side="right") - 1, 0, len(path.points) - 2)
        heading = headings[k]
    else:
        heading = np.full(s_m.shape, heading_on_point_rad)
    out[..., 2] = normalize_angle(heading) if wrap_heading else heading
    out[..., 3] = speed_mps
    return out


def _profiles(rng, path: Path) -> list[np.ndarray]:
    """Arc lengths a trajectory is asked at: a plan's (80 steps from 0, held at the end), a
    block of them, the vertices, and values before 0, past the end and NaN."""
    plan = np.minimum(np.cumsum(rng.uniform(0.0, 2.0, 80)), path.length_m)
    odd = np.concatenate([path.s_m, [-1.0, -0.0, path.length_m + 1.0, np.nan], path.s_m - 1e-9])
    return [plan, plan.reshape(4, 20), odd, np.float64(rng.uniform(0.0, path.length_m))]


def test_trajectory_along_is_as_it_was_to_the_bit():
    """On paths from ``from_points``, on sub paths (their heading tables from the parent's, also
    a sub path's sub path) and on single-point paths, wrapped and not."""
    rng = np.random.default_rng(14)
    inherited = 0
    for trial in range(300):
        path = _random_path(rng)
        paths = [path]
        for _ in range(3):
            start = float(rng.uniform(-1.0, paths[-1].length_m + 0.5))
            paths.append(paths[-1].sub_path(start))
        paths.append(path.sub_path(float(path.s_m[len(path.s_m) // 2])))  # from a vertex
        for p in paths:
            inherited += "_heading_origin" in p.__dict__
            for s in _profiles(rng, p):
                for wrap in (True, False):
                    got = kinematics.trajectory_along(p, s, 3.0, wrap_heading=wrap, heading_on_point_rad=0.7)
                    want = _trajectory_along_as_it_was(p, s, 3.0, wrap_heading=wrap, heading_on_point_rad=0.7)
                    assert got.shape == want.shape and got.tobytes() == want.tobytes(), (trial, wrap)
            if len(p.points) >= 2:
                s = _profiles(rng, p)[2]
                d = p.points[1:] - p.points[:-1]
                k = np.clip(p.s_m.searchsorted(s, side="right") - 1, 0, len(p.points) - 2)
                assert p.heading_at(s).tobytes() == np.arctan2(d[:, 1], d[:, 0])[k].tobytes()
    assert inherited > 500  # the tables came from parents, not only from the points


def test_step_times_are_the_arange_and_read_only():
    for steps in (1, 80, 80, 17):
        t = kinematics._step_times(steps)
        assert t.tobytes() == (kinematics.STEP_S * np.arange(1, steps + 1)).tobytes() and not t.flags.writeable


def test_arc_lengths_and_the_block_sums_are_cumsum_to_the_bit():
    """``np.add.accumulate`` (``_arc_lengths``, ``nominal_profile``'s blocks) against np.cumsum,
    on segment lengths and on a block's terms (a speed, then +-a*dt; an arc length, then v*dt)."""
    rng = np.random.default_rng(15)
    for n in (1, 2, 7, 80, 81, 300):
        for scale in (1e-3, 0.5, 40.0):
            seg = rng.uniform(0.0, scale, n)
            want = np.concatenate([[0.0], np.cumsum(seg)])
            assert kinematics._arc_lengths(seg).tobytes() == want.tobytes()
            terms = np.full(n + 1, rng.choice([0.15, -0.3, 0.1 * 1.5]))
            terms[0] = rng.uniform(0.0, 20.0)
            assert np.add.accumulate(terms).tobytes() == terms.cumsum().tobytes()



def plain_nominal_loop(v0: float, path: Path, accel: AccelerationLimits, steps: int) -> tuple[np.ndarray, np.ndarray]:
    """``nominal_profile`` as the plain step loop, every step (``_NominalSteps._step``): the
    reference its blocks and shortcuts must give to the bit."""
    loop = kinematics._NominalSteps(v0, path, accel)
    loop._vertex_list, loop._limit_list = path.s_m.tolist(), path.speed_limit_mps.tolist()
    cur, s, v = (0.0, loop.v0), [], []
    for _ in range(steps):
        cur = loop._step(*cur)
        s.append(cur[0])
        v.append(cur[1])
    return np.array(s, dtype=np.float64), np.array(v, dtype=np.float64)

def test_nominal_profile_is_the_step_loop_to_the_bit():
    """``nominal_profile`` (blocks of running sums; one block's arrays returned as they are)
    against its own plain loop (``_NominalSteps._step`` every step) on paths whose limits change."""
    rng = np.random.default_rng(16)
    for _ in range(300):
        n = int(rng.integers(2, 30))
        points = np.cumsum(rng.uniform(0.0, rng.choice([0.5, 3.0, 20.0]), (n, 2)), axis=0)
        path = Path.from_points(points, np.repeat(rng.choice([5.0, 8.33, 13.4], n), 2)[:n])
        accel = AccelerationLimits(float(rng.choice([0.5, 1.5, 3.0])), float(rng.choice([1.0, 3.0])), 8.0, 2.0)
        v0 = float(rng.choice([0.0, rng.uniform(0.0, 25.0)]))
        for steps in (0, 1, 80):
            s, v = nominal_profile(v0, path, accel, steps)
            want_s, want_v = plain_nominal_loop(v0, path, accel, steps)
            assert s.dtype == np.float64 and s.shape == (steps,) and v.shape == (steps,)
            assert s.tobytes() == want_s.tobytes() and v.tobytes() == want_v.tobytes()
