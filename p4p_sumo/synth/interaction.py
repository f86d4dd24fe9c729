"""Which two agents interact, and whether their paths really cross in time.

WOMD's interactive split names in ``objects_of_interest`` two agents that interact. Here the
pair is found, not asserted: two road users whose movements cross at a conflict point of the
map and who pass that point within ``PET_MAX_S`` of each other (post-encroachment time), both
present at the current step and both passing after it, so a predictor has to get the
interaction right. The scenario's 9.1 s window is then placed around that interaction.

``crossing_conflict`` measures the same thing on a finished scenario from its tracks alone (no
map knowledge), which is how the share of scenarios with a crossing conflict is reported.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from p4p_sumo.scenario import STEP_S, WOMD_CURRENT_TIME_INDEX, WOMD_NUM_STEPS, Scenario
from p4p_sumo.converters.lane_graph import VERTICAL_CLEARANCE_M
from p4p_sumo.synth.maps import SynthMap

#: Two agents pass the same point at most this far apart in time to count as a conflict.
PET_MAX_S = 5.0
#: Paths meeting at less than this angle merge or follow rather than cross.
MIN_CROSSING_ANGLE_RAD = np.radians(15.0)


def _height_at(polyline: np.ndarray, line, pts_xy: np.ndarray) -> np.ndarray:
    """Heights of a lane polyline (N, 3) at points on it."""
    arc = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(polyline[:, :2], axis=0).T))))
    return np.interp(shapely.line_locate_point(line, shapely.points(pts_xy)), arc, polyline[:, 2])


def _lane_crossing(synth_map: SynthMap, la: int, lb: int) -> np.ndarray | None:
    """The first at-grade point (along ``la``) where two lanes cross in plan, or None.

    Lanes that leave one lane or join one touch only there, at a split or a merge; lanes that
    follow each other touch at their shared end: neither is a crossing, so those pairs are None.
    """
    lanes = synth_map.road_map.lanes
    a, b = lanes[la], lanes[lb]
    if la == lb or la in b.entry_lanes or la in b.exit_lanes or \
            set(a.entry_lanes) & set(b.entry_lanes) or set(a.exit_lanes) & set(b.exit_lanes):
        return None
    line_a, line_b = shapely.LineString(a.polyline[:, :2]), shapely.LineString(b.polyline[:, :2])
    hit = line_a.intersection(line_b)
    if hit.is_empty:
        return None
    pts = shapely.get_coordinates(hit)
    # A crossing in plan only (one lane on a bridge over the other) is no conflict point.
    at_grade = np.abs(_height_at(a.polyline, line_a, pts) - _height_at(b.polyline, line_b, pts)) <= VERTICAL_CLEARANCE_M
    return pts[np.argmax(at_grade)] if at_grade.any() else None


def _merge_point(synth_map: SynthMap, path_a: tuple[int, ...], path_b: tuple[int, ...]) -> np.ndarray | None:
    """Where two paths join inside the map: the start of the first lane of ``path_a`` that
    ``path_b`` also drives and that the two reach from different lanes (a roundabout's entry
    joining the circulating traffic, a turn joining the main road of a junction chain)."""
    before_b = {lane: path_b[k - 1] for k, lane in enumerate(path_b) if k > 0}
    for k in range(1, len(path_a)):
        lane = path_a[k]
        if lane in before_b and before_b[lane] != path_a[k - 1]:
            return synth_map.road_map.lanes[lane].polyline[0, :2].copy()
    return None


def conflict_points(synth_map: SynthMap) -> dict[tuple[tuple[int, ...], tuple[int, ...]], np.ndarray]:
    """(path a, path b) -> conflict point xy for movements whose paths meet (``Movement.path``,
    a < b): where they cross, else where they join.

    Every intersection lane of one movement's path is compared with every one of the other's
    (a roundabout's entry, ring pieces and exit; each turn of a junction chain), not only the
    first, so a crossing at any junction a movement drives through is a candidate; the point is
    the first along path a. Paths without a crossing that join inside the map (a lane both
    drive, reached from different lanes: the merges of a roundabout, whose single-lane ring has
    no crossing at all) meet where they join. Movements from the same entry or into the same
    exit part or join at the map's own lanes (the one-junction kinds' merges into an out-lane),
    which is not counted, so those pairs are left out.
    """
    road_lanes = set(synth_map.link_road_lanes)
    moves = sorted(synth_map.movements, key=lambda m: m.path)
    junction_lanes = [[lane for lane in m.path if lane not in road_lanes] for m in moves]
    cache: dict[tuple[int, int], np.ndarray | None] = {}
    out: dict[tuple[tuple[int, ...], tuple[int, ...]], np.ndarray] = {}
    for i, a in enumerate(moves):
        for j in range(i + 1, len(moves)):
            b = moves[j]
            if a.from_lane_id == b.from_lane_id or a.to_lane_id == b.to_lane_id:
                continue
            for la in junction_lanes[i]:
                hits = [cache.setdefault((la, lb), _lane_crossing(synth_map, la, lb)) for lb in junction_lanes[j]]
                hits = [h for h in hits if h is not None]
                if hits:
                    out[(a.path, b.path)] = hits[0]
                    break
            else:
                joined = _merge_point(synth_map, a.path, b.path)
                if joined is not None:
                    out[(a.path, b.path)] = joined
    return out


def path_polyline(synth_map: SynthMap, path: tuple[int, ...]) -> np.ndarray:
    """``(N, 2)`` plan polyline of a movement's path: its lanes' centre lines end to end (each
    lane's first point, the previous lane's last, left out after the first lane)."""
    lanes = synth_map.road_map.lanes
    return np.concatenate([lanes[lane].polyline[(0 if k == 0 else 1):, :2] for k, lane in enumerate(path)])


def path_progress_m(path_xy: np.ndarray, xy: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """(S,) arc length along ``path_xy`` of each valid position of a track (NaN elsewhere).

    The arc length of the nearest path vertex: paths are sampled every 0.5 m, so this is within
    0.25 m of the exact projection at a fraction of its cost (it runs for every agent).
    """
    arc = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(path_xy, axis=0).T))))
    out = np.full(len(valid), np.nan)
    if valid.any():
        d2 = ((xy[valid][:, None, :] - path_xy[None, :, :]) ** 2).sum(axis=-1)
        out[valid] = arc[np.argmin(d2, axis=1)]
    return out


def pass_step(progress_m: np.ndarray, point_arc_m: float) -> int | None:
    """First step at which an agent has reached ``point_arc_m`` along its path, if it was seen
    before it (an agent already past the point at its first state did not pass it here)."""
    seen = np.flatnonzero(~np.isnan(progress_m))
    if seen.size == 0 or progress_m[seen[0]] >= point_arc_m:
        return None
    past = seen[progress_m[seen] >= point_arc_m]
    return int(past[0]) if past.size else None


@dataclass(frozen=True)
class Interaction:
    """Two agents (indices into the simulated agents) and the window that shows them."""

    agent_a: int
    agent_b: int
    window_start: int  # first recorded step of the 91-step window
    pet_s: float
    conflict: bool  # False when no crossing pair fit a window: the fallback pair


def choose_interaction(
    movement_of_agent: list[tuple[int, ...]],
    path_of_agent: list[np.ndarray],
    xy: np.ndarray,
    valid: np.ndarray,
    points: dict[tuple[int, int], np.ndarray],
    eligible: np.ndarray,
) -> Interaction:
    """The crossing pair with the smallest post-encroachment time that a window can show.

    ``movement_of_agent[a]`` is the path (``Movement.path``, the keys of ``points``) agent ``a``
    drives, ``path_of_agent[a]`` that path's polyline ``(N, 2)`` (positions before it project
    onto its start, after it onto its end, so "reached the point" still reads right); ``xy``
    ``(A, S, 2)``, ``valid``
    ``(A, S)``; ``eligible[a]`` marks agents that may be chosen. Window constraints: both agents
    valid at the current step and both passing the conflict point after it and inside the window.
    """
    num_steps = valid.shape[1]
    by_lane: dict[tuple[int, ...], list[int]] = {}
    for a, path in enumerate(movement_of_agent):
        if eligible[a]:
            by_lane.setdefault(path, []).append(a)
    progress: dict[int, np.ndarray] = {}

    def passed(agent: int, point: np.ndarray) -> int | None:
        if agent not in progress:
            progress[agent] = path_progress_m(path_of_agent[agent], xy[agent], valid[agent])
        arc = path_progress_m(path_of_agent[agent], point[None, :], np.ones(1, dtype=bool))[0]
        return pass_step(progress[agent], float(arc))

    best: tuple | None = None
    for (la, lb), point in sorted(points.items()):
        for a in by_lane.get(la, []):
            ta = passed(a, point)
            if ta is None:
                continue
            for b in by_lane.get(lb, []):
                tb = passed(b, point)
                if tb is None:
                    continue
                pet = abs(ta - tb) * STEP_S
                if pet > PET_MAX_S:
                    continue
                # Window starts w with current step c = w + 10 < min(ta, tb), max(ta, tb) <= w + 90.
                lo = max(max(ta, tb) - (WOMD_NUM_STEPS - 1), 0)
                hi = min(min(ta, tb) - WOMD_CURRENT_TIME_INDEX - 1, num_steps - WOMD_NUM_STEPS)
                starts = [w for w in range(lo, hi + 1)
                          if valid[a, w + WOMD_CURRENT_TIME_INDEX] and valid[b, w + WOMD_CURRENT_TIME_INDEX]]
                if not starts:
                    continue
                key = (pet, a, b)
                if best is None or key < best[0]:
                    best = (key, starts[len(starts) // 2])
    if best is not None:
        (pet, a, b), start = best
        return Interaction(a, b, start, pet, True)
    # Fallback: the two eligible agents closest to each other at the current step of the last window.
    start = num_steps - WOMD_NUM_STEPS
    c = start + WOMD_CURRENT_TIME_INDEX
    present = np.flatnonzero(valid[:, c] & eligible)
    if present.size < 2:
        present = np.flatnonzero(valid[:, c])
    d = np.hypot(*(xy[present, c][:, None] - xy[present, c][None]).transpose(2, 0, 1))
    d[np.diag_indices_from(d)] = np.inf
    i, j = np.unravel_index(int(np.argmin(d)), d.shape)
    return Interaction(int(present[min(i, j)]), int(present[max(i, j)]), start, float("inf"), False)


def crossing_conflict(scenario: Scenario, pet_max_s: float = PET_MAX_S) -> bool:
    """True when the two ``objects_of_interest`` cross paths within ``pet_max_s``.

    From the tracks alone: the valid centre paths intersect at a point where their headings
    differ by at least ``MIN_CROSSING_ANGLE_RAD`` (so followers and merges do not count), and
    both agents pass that point no more than ``pet_max_s`` apart.
    """
    if len(scenario.objects_of_interest) < 2:
        return False
    tracks = scenario.tracks
    idx = [tracks.index_of(i) for i in scenario.objects_of_interest[:2]]
    xy = [tracks.xy[a][tracks.valid[a]] for a in idx]
    times = [scenario.timestamps_seconds[tracks.valid[a]] for a in idx]
    heading = [tracks.heading[a][tracks.valid[a]] for a in idx]
    if min(len(p) for p in xy) < 2:
        return False
    hit = shapely.LineString(xy[0]).intersection(shapely.LineString(xy[1]))
    for point in shapely.get_coordinates(hit):
        k = [int(np.argmin(np.hypot(*(p - point).T))) for p in xy]
        turn = abs(float(np.mod(heading[0][k[0]] - heading[1][k[1]] + np.pi, 2 * np.pi) - np.pi))
        if turn < MIN_CROSSING_ANGLE_RAD or turn > np.pi - MIN_CROSSING_ANGLE_RAD:
            continue
        if abs(times[0][k[0]] - times[1][k[1]]) <= pet_max_s:
            return True
    return False
