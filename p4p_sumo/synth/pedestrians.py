"""Pedestrians: walk along the sidewalk to a crosswalk, wait for a gap, cross, walk on.

Why not SUMO: the converter's networks carry no sidewalks or walking areas (its edges disallow
pedestrians; crosswalks are drawn only as polygons), and SUMO's remote-controlled persons have
open issues. So pedestrians are kinematic walkers that take gaps in the *simulated* traffic:
a pedestrian starts across only when no vehicle is on or near the crosswalk for the whole time
it needs (known exactly, the vehicle tracks are recorded before pedestrians are placed), and at
a signalised arm only while the traffic leaving that arm has red. Vehicles therefore never have
to yield to them, which keeps the SUMO-made vehicle interactions unchanged.

All times in seconds from the start of the recorded span, positions in the map frame (m).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from p4p_sumo.scenario import STEP_S
from p4p_sumo.synth.maps import SIGNAL, SynthMap
from p4p_sumo.synth.signals import SignalProgramme

#: Vehicle centres within this distance of a crosswalk occupy it (half a car length and margin).
OCCUPY_BUFFER_M = 3.5
#: Extra free time a pedestrian wants after it would have finished crossing.
SAFETY_MARGIN_S = 2.0
#: Sidewalk lies this far beyond the kerb.
SIDEWALK_OFFSET_M = 1.0
MAX_PEDESTRIANS = 5


@dataclass
class Pedestrians:
    """``states[p, s]`` = (x, y, heading, vx, vy), NaN where absent; sizes per pedestrian."""

    states: np.ndarray  # (P, S, 5)
    valid: np.ndarray  # (P, S)
    length_m: np.ndarray  # (P,)
    width_m: np.ndarray
    height_m: np.ndarray


def _occupancy(polygon_xy: np.ndarray, vehicle_xy: np.ndarray, vehicle_valid: np.ndarray) -> np.ndarray:
    """(S,) bool: some vehicle centre is on or near the crosswalk at that step."""
    zone = shapely.Polygon(polygon_xy).buffer(OCCUPY_BUFFER_M)
    x = np.where(vehicle_valid, vehicle_xy[..., 0], np.nan)
    y = np.where(vehicle_valid, vehicle_xy[..., 1], np.nan)
    inside = shapely.contains_xy(zone, np.nan_to_num(x, nan=1e12), np.nan_to_num(y, nan=1e12))
    return inside.any(axis=0) if inside.ndim == 2 else np.zeros(vehicle_valid.shape[-1], dtype=bool)


def walk_pedestrians(
    synth_map: SynthMap,
    programme: SignalProgramme | None,
    programme_step0: int,
    vehicle_xy: np.ndarray,
    vehicle_valid: np.ndarray,
    rng: np.random.Generator,
    max_pedestrians: int = MAX_PEDESTRIANS,
    group_size: tuple[int, int] = (1, 1),
) -> Pedestrians:
    """Place up to ``max_pedestrians`` walkers over the recorded span, each with
    ``group_size`` - 1 companions (drawn from the inclusive range) walking beside it.

    ``programme_step0`` is the simulation step of recorded step 0 (for the signal states);
    ``vehicle_xy`` ``(A, S, 2)`` and ``vehicle_valid`` ``(A, S)`` are the recorded vehicles.
    """
    num_steps = vehicle_valid.shape[1]
    spans = synth_map.crosswalks
    count = int(rng.integers(0, max_pedestrians + 1)) if spans else 0
    states = np.full((count, num_steps, 5), np.nan)
    companions: list[np.ndarray] = []
    arms = {a.index: a for a in synth_map.arms}
    lane_col: dict[int, int] = {}
    if programme is not None:
        lane_col = {int(l): j for j, l in enumerate(programme.lane_ids)}
    occupancy = {c.feature_id: _occupancy(synth_map.road_map.crosswalks[c.feature_id].polygon[:, :2],
                                          vehicle_xy, vehicle_valid) for c in spans}
    t_axis = np.arange(num_steps) * STEP_S
    for p in range(count):
        span = spans[int(rng.integers(len(spans)))]
        arm = arms[span.arm]
        start, end = (span.start_xy, span.end_xy) if rng.random() < 0.5 else (span.end_xy, span.start_xy)
        across = (end - start) / np.linalg.norm(end - start)
        kerb0, kerb1 = start - across * SIDEWALK_OFFSET_M, end + across * SIDEWALK_OFFSET_M
        speed = float(rng.uniform(1.0, 1.6))
        approach = kerb0 + arm.direction * rng.uniform(3.0, 15.0)
        leave = kerb1 + arm.direction * rng.uniform(3.0, 15.0)
        t0 = float(rng.uniform(-8.0, num_steps * STEP_S - 4.0))
        t_kerb = t0 + np.linalg.norm(kerb0 - approach) / speed
        cross_s = np.linalg.norm(kerb1 - kerb0) / speed
        need = int(np.ceil((cross_s + SAFETY_MARGIN_S) / STEP_S))
        busy = occupancy[span.feature_id].copy()
        if arm.control == SIGNAL and programme is not None:
            cols = [lane_col[m.lane_id] for m in synth_map.movements if m.from_arm == arm.index]
            steps = programme_step0 + np.arange(num_steps)
            chars = programme.cycle[(steps + programme.offset_steps) % programme.cycle.shape[0]][:, cols]
            busy |= (chars != "r").any(axis=1)
        # First step at or after arrival with `need` free steps ahead (cumulative-sum window).
        free_run = np.convolve(~busy, np.ones(need, dtype=int), mode="full")[need - 1:]
        first = max(int(np.ceil(t_kerb / STEP_S)), 0)
        ok = np.flatnonzero(free_run[first:] >= need)
        t_cross = (first + int(ok[0])) * STEP_S if ok.size else np.inf
        knots_t = np.array([t0, t_kerb, t_cross, t_cross + cross_s,
                            t_cross + cross_s + np.linalg.norm(leave - kerb1) / speed])
        knots_xy = np.array([approach, kerb0, kerb0, kerb1, leave])
        finite = np.isfinite(knots_t)
        kt, kxy = knots_t[finite], knots_xy[finite]
        # A pedestrian that never finds a gap waits at the kerb to the end of the span.
        present = t_axis >= t0
        if ok.size:
            present &= t_axis <= kt[-1]
        x = np.interp(t_axis, kt, kxy[:, 0])
        y = np.interp(t_axis, kt, kxy[:, 1])
        seg = np.clip(np.searchsorted(kt, t_axis, side="right") - 1, 0, len(kt) - 2)
        seg_vec = kxy[seg + 1] - kxy[seg]
        moving = (np.hypot(*seg_vec.T) > 1e-6) & (t_axis <= kt[-1])
        # While waiting face across the road; otherwise along the walk.
        direction = np.where(moving[:, None], seg_vec, across[None, :])
        heading = np.arctan2(direction[:, 1], direction[:, 0])
        vel = np.where(moving[:, None], direction / np.maximum(np.hypot(*direction.T), 1e-9)[:, None] * speed, 0.0)
        states[p, present] = np.column_stack((x, y, heading, vel))[present]
        if group_size[1] > 1:
            companions += _companions(states[p], arm.direction, int(rng.integers(group_size[0], group_size[1] + 1)) - 1, rng)
    if companions:
        states = np.concatenate([states, np.stack(companions)])
    total = len(states)
    valid = ~np.isnan(states[..., 0])
    return Pedestrians(states=states, valid=valid, length_m=rng.uniform(0.5, 0.9, total),
                       width_m=rng.uniform(0.5, 0.9, total), height_m=rng.uniform(1.5, 1.9, total))


#: Companions walk this far apart, side by side, along the road.
COMPANION_SPACING_M = 0.75
#: A companion trails its walker by up to this many steps.
COMPANION_MAX_LAG_STEPS = 4


def _companions(leader: np.ndarray, along_road: np.ndarray, count: int, rng: np.random.Generator) -> list[np.ndarray]:
    """``count`` walkers beside ``leader`` ``(S, 5)``: its walk shifted sideways along the road
    (alternating sides, ``COMPANION_SPACING_M`` apart) and a few steps behind in time, so a group
    crosses together in the gap the walker found."""
    out = []
    for k in range(count):
        side = (k // 2 + 1) * COMPANION_SPACING_M * (1.0 if k % 2 == 0 else -1.0)
        lag = int(rng.integers(0, COMPANION_MAX_LAG_STEPS + 1))
        walk = np.full_like(leader, np.nan)
        walk[lag:] = leader[: len(leader) - lag]
        walk[:, 0] += side * along_road[0]
        walk[:, 1] += side * along_road[1]
        out.append(walk)
    return out
