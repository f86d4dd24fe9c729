"""Speed profiles along a path: the nominal one and the stop before a cross point.

Both integrate at the 0.1 s step over the 8 s horizon and return arc lengths and speeds per
future step, so a plan is ``path.xy_at(s)`` with these speeds.
"""

from __future__ import annotations

import bisect

import numpy as np

from p4p_sumo.planner.config import PlannerConfig
from p4p_sumo.planner.path import Path
from p4p_sumo.trajectory import HORIZON_STEPS, STEP_S


def nominal_profile(speed_mps: float, path: Path, config: PlannerConfig, steps: int = HORIZON_STEPS) -> tuple[np.ndarray, np.ndarray]:
    """The paper's "pre-defined trajectory": towards the lane speed limit at a_acc / a_dec,
    and slowing to a stop at the end of the path (a dead end or the end of the route).

    Returns ``(s_m, speed_mps)``, each ``(steps,)``: the state after each future step.
    """
    s = np.empty(steps)
    v = np.empty(steps)
    cur_s, cur_v = 0.0, max(float(speed_mps), 0.0)
    length = path.length_m
    # Scalar lookups in a step loop: bisect on Python lists beats numpy's per-call overhead.
    vertex_s = path.s_m.tolist()
    limits = path.speed_limit_mps.tolist()
    for k in range(steps):
        limit = limits[max(bisect.bisect_right(vertex_s, cur_s) - 1, 0)]
        room = max(length - cur_s, 0.0)
        target = min(limit, np.sqrt(2.0 * config.decel_mps2 * room))
        if cur_v < target:
            cur_v = min(target, cur_v + config.accel_mps2 * STEP_S)
        else:
            cur_v = max(target, cur_v - config.decel_mps2 * STEP_S)
        cur_s = min(cur_s + cur_v * STEP_S, length)
        s[k], v[k] = cur_s, cur_v
    return s, v


def stop_profile(speed_mps: float, stop_s_m: float, config: PlannerConfig, steps: int = HORIZON_STEPS) -> tuple[np.ndarray, np.ndarray, bool]:
    """Brake to stop at arc length ``stop_s_m`` (the cross point minus the margin).

    Emergency stop at a_emg when the stop point is closer than d_emg. Otherwise hold the current
    speed and brake at a_dec so as to stop at the point; when a_dec can no longer stop in time,
    brake at the deceleration that does, up to a_emg. Deceleration never exceeds a_emg, so a
    point too close is overshot: the plan stays physical, and the collision it leads to is what
    the metrics must see. Returns ``(s_m, speed_mps, emergency)``.
    """
    v0 = max(float(speed_mps), 0.0)
    emergency = stop_s_m < config.emergency_distance_m
    t = STEP_S * np.arange(1, steps + 1)
    if v0 <= 1e-9:
        return np.zeros(steps), np.zeros(steps), emergency
    if emergency:
        decel, cruise_s = config.emergency_decel_mps2, 0.0
    else:
        needed = v0 * v0 / (2.0 * max(stop_s_m, 1e-9))
        decel = min(max(config.decel_mps2, needed), config.emergency_decel_mps2)
        # Hold the speed until the braking point, so the stop ends at the point (or, when even
        # a_emg is not enough, brake at a_emg from now on and overshoot).
        cruise_s = max(stop_s_m - v0 * v0 / (2.0 * decel), 0.0)
    cruise_t = cruise_s / v0
    braking_t = np.clip(t - cruise_t, 0.0, v0 / decel)  # time spent braking so far
    speed = np.where(t <= cruise_t, v0, np.maximum(v0 - decel * braking_t, 0.0))
    s_m = np.minimum(t, cruise_t) * v0 + v0 * braking_t - 0.5 * decel * braking_t**2
    return s_m, speed, emergency
