"""The reactive agents' nominal plans made cheaper, to the bit: a sub path's wrapped heading table
from its parent's (``Path._wrapped_headings_by_vertex_count``, ``kinematics._wrapped_heading``)
and ``nominal_profile``'s step loop stopping at a fixed point (``_NominalSteps.run``), against
the whole-table wrap and the plain loop, on edge values, random paths and a closed-loop run."""

from __future__ import annotations

import math

import numpy as np

from p4p_sumo import kinematics
from p4p_sumo.kinematics import AccelerationLimits, Path, nominal_profile
from p4p_sumo.planner import p4p_planner
from p4p_sumo.scenario import normalize_angle, normalize_near_range_angles
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_scenario, run_prepared
from tests.test_kinematics_floats import _trajectory_along_as_it_was, plain_nominal_loop


def test_wrapped_heading_is_the_array_wrap_to_the_bit():
    """Edge values (pi wraps to -pi; -pi, zeros of both signs, NaN, infinities) and arctan2's."""
    rng = np.random.default_rng(30)
    edges = [math.pi, -math.pi, np.nextafter(math.pi, 0.0), np.nextafter(-math.pi, 0.0), 0.0, -0.0,
             math.nan, math.inf, -math.inf, 3.0 * math.pi, -7.0, 1e-300]
    angles = edges + list(np.arctan2(rng.normal(size=2000), rng.normal(size=2000)))
    angles += [float(np.arctan2(y, x)) for y in (0.0, -0.0) for x in (-1.0, -1e-300, 1.0)]
    for h in angles:
        got = kinematics._wrapped_heading(float(h))
        want = normalize_near_range_angles(np.array([h]))[0]
        assert np.float64(got).tobytes() == want.tobytes(), h
        if math.isfinite(h):
            assert np.float64(got).tobytes() == normalize_angle(np.array([h]))[0].tobytes(), h


def _paths(rng) -> list[Path]:
    """Random polylines, and ones whose first segments point exactly west (heading pi or -pi)."""
    paths = []
    for _ in range(150):
        n = int(rng.integers(3, 30))
        points = np.cumsum(rng.normal(size=(n, 2)) * rng.choice([0.5, 3.0, 30.0]), axis=0)
        paths.append(Path.from_points(points, 13.4))
    for y in (0.0, -0.0):
        points = np.array([[10.0, y], [5.0, y], [0.0, y], [-4.0, 3.0], [-4.0, 9.0]])
        paths.append(Path.from_points(points, 13.4))
    return paths


def test_a_sub_paths_wrapped_table_is_the_wrap_of_its_headings():
    """The inherited table (first segment wrapped in floats, the rest the parent's wrapped
    entries) against ``normalize_angle`` of the headings made from the sub path's own points."""
    rng = np.random.default_rng(31)
    inherited = 0
    for path in _paths(rng):
        starts = [float(rng.uniform(0.0, path.length_m)) for _ in range(4)] + [0.0, 1e-3, float(path.s_m[1])]
        for start in starts:
            sub = path.sub_path(start)
            if len(sub.points) < 2:
                continue
            inherited += "_heading_origin" in sub.__dict__
            d = sub.points[1:] - sub.points[:-1]
            h = np.arctan2(d[:, 1], d[:, 0])
            want = normalize_angle(np.concatenate([h[:1], h, h[-1:]]))
            assert sub._wrapped_headings_by_vertex_count.tobytes() == want.tobytes()
            assert sub._headings_by_vertex_count.tobytes() == np.concatenate([h[:1], h, h[-1:]]).tobytes()
    assert inherited > 500


def test_nominal_profile_at_a_fixed_point_is_theplain_nominal_loop(monkeypatch):
    """Paths that end within the horizon (the loop stops at the end and stays): the same bits as
    the plain loop, with the loop's steps after the fixed point not run."""
    rng = np.random.default_rng(32)
    steps_run = []
    plain_step = kinematics._NominalSteps._step

    def counted(self, cur_s, cur_v):
        steps_run.append(1)
        return plain_step(self, cur_s, cur_v)

    for _ in range(300):
        n = int(rng.integers(2, 12))
        points = np.cumsum(rng.uniform(0.0, rng.choice([0.2, 1.0, 4.0]), (n, 2)), axis=0)
        path = Path.from_points(points, rng.choice([5.0, 8.33, 13.4], n))
        accel = AccelerationLimits(float(rng.choice([0.5, 1.5, 3.0])), float(rng.choice([1.0, 3.0, 0.0])), 8.0, 2.0)
        v0 = float(rng.choice([0.0, -0.0, rng.uniform(0.0, 15.0)]))
        want = plain_nominal_loop(v0, path, accel, 80)
        monkeypatch.setattr(kinematics._NominalSteps, "_step", counted)
        got = nominal_profile(v0, path, accel, 80)
        monkeypatch.setattr(kinematics._NominalSteps, "_step", plain_step)
        assert got[0].tobytes() == want[0].tobytes() and got[1].tobytes() == want[1].tobytes()
    assert len(steps_run) < 300 * 80 // 2  # the fixed points cut the loops short


def test_a_closed_loop_runs_nominal_plans_are_the_plain_ones(monkeypatch):
    """Every nominal profile and planner trajectory of a reactive run on a bundled scene (agents
    stopping at their routes' ends, sub paths of the routes) against the plain loop and
    ``trajectory_along`` as it was."""
    seen = {"profiles": 0, "trajectories": 0, "inherited": 0}
    plain_profile, plain_along = p4p_planner.nominal_profile, p4p_planner.trajectory_along

    def checked_profile(speed_mps, path, limits, steps=kinematics.HORIZON_STEPS):
        got = plain_profile(speed_mps, path, limits, steps)
        want = plain_nominal_loop(speed_mps, path, limits, steps)
        assert got[0].tobytes() == want[0].tobytes() and got[1].tobytes() == want[1].tobytes()
        seen["profiles"] += 1
        return got

    def checked_along(path, s_m, speed_mps, **kwargs):
        got = plain_along(path, s_m, speed_mps, **kwargs)
        assert got.tobytes() == _trajectory_along_as_it_was(path, s_m, speed_mps, **kwargs).tobytes()
        seen["trajectories"] += 1
        seen["inherited"] += "_heading_origin" in path.__dict__
        return got

    monkeypatch.setattr(p4p_planner, "nominal_profile", checked_profile)
    monkeypatch.setattr(p4p_planner, "trajectory_along", checked_along)
    scenario, network = prepare_scenario(None, None)
    run_prepared(scenario, network, RunOptions(predictor="cv", agents="reactive", max_steps=30))
    assert seen["profiles"] > 100 and seen["trajectories"] > 100 and seen["inherited"] > 50
