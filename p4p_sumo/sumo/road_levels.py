"""The height of the road under each agent during a run, on maps where roads cross on two levels.

Why here and not from SUMO: the converted network's edge shapes are 2-D (docs/converter.md,
"Limits"), so libsumo's ``vehicle.getPosition3D`` says z = 0 everywhere, and a WOMD track's
logged z is where the *logged* car was, not where the simulated one is. The WOMD lane polylines
do carry z, and a car does not jump between levels: so each agent's road height is *followed*
from step to step, starting from its logged box at the current step. At every step it is the
height of the WOMD lane sample that is best in plan distance, in direction
(``HEADING_COST_M_PER_RAD``) and in height change from the step before beyond a tolerance
(``LEVEL_COST_PER_M``, ``LEVEL_TOLERANCE_M``): under a bridge the road below wins (same height,
the deck is 5 m up), where a ramp leaves its road the one the car's heading keeps to, and on a
ramp its own samples as it climbs.

Box heights in the loop are box centres, as in WOMD (``StateColumn.Z`` = road + half the box
height), so they compare with the logged history; ``geometry.vertically_apart`` tells levels
apart. ``RoadLevels.for_scenario`` is None on maps without grade separation (the converter's own
test: lanes that cross in plan more than ``VERTICAL_CLEARANCE_M`` apart in height): there the
loop stays 2-D and its outputs are what they were before heights.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import shapely

from p4p_sumo.converters.lane_graph import LanePiece, find_crossings, height_at, repair_lanes
from p4p_sumo.geometry import BoxColumn
from p4p_sumo.scenario import Scenario, StateColumn, Tracks

#: Lane samples farther than this in plan from an agent's box centre are not its road (a lane
#: is 3-4 m wide; a parked car at the kerb is about 3 m from the centre line).
SEARCH_RADIUS_M = 4.0
#: Metres of plan distance one metre of height change (beyond ``LEVEL_TOLERANCE_M``) costs when
#: choosing the road under an agent: a deck 5 m up "costs" 4.5 m, far more than the road below
#: is away in plan (a car off its lane centre: 1-2 m).
LEVEL_COST_PER_M = 1.0
#: Height change (m) from the step before that costs nothing: a road climbs at most about 0.3 m
#: in one 0.1 s step (30 m/s on a 10% grade), so a climbing ramp is followed by plan distance
#: alone, while two levels (more than ``VERTICAL_CLEARANCE_M`` = 1.5 m apart) never look alike.
#: Without it a ramp diverging slowly from the road below was lost to that road for 1.3 m of
#: climb (generated overpasses, seeds 3 and 4).
LEVEL_TOLERANCE_M = 0.5
#: Metres of plan distance one radian between an agent's heading and a lane's costs: where a
#: ramp leaves the road (the two overlap in plan for a few metres while the ramp climbs), the car
#: that keeps straight stays on the road, the one that turns off takes the ramp. 10 degrees cost
#: 0.7 m. Without it a car 0.5 m off its lane centre could follow a ramp 2 m up (generated
#: overpasses, seeds 0-9).
HEADING_COST_M_PER_RAD = 4.0


def road_z_under_m(states: np.ndarray) -> np.ndarray:
    """Height of the road under boxes in the ``StateColumn`` layout: the box centre's z less half
    the box height (NaN heights count 0)."""
    states = np.asarray(states, dtype=np.float64)
    return states[..., StateColumn.Z] - 0.5 * np.nan_to_num(states[..., StateColumn.HEIGHT])


def logged_box_heights_m(tracks: Tracks) -> np.ndarray:
    """``(A,)`` each track's median logged box height (0 where never logged): the height its box
    keeps in the loop, as the length and width do (``scenario.agent_sizes``)."""
    if tracks.num_tracks == 0:
        return np.zeros(0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN rows: never logged
        heights = np.nanmedian(np.where(tracks.valid, tracks.states[..., StateColumn.HEIGHT], np.nan), axis=1)
    return np.nan_to_num(heights)


@dataclass(frozen=True)
class RoadLevels:
    """The WOMD lane samples of a grade-separated map: plan positions and road heights."""

    xy: np.ndarray  # (N, 2) m
    road_z_m: np.ndarray  # (N,) m
    heading_rad: np.ndarray  # (N,) the lane's direction at each sample
    tree: shapely.STRtree
    #: WOMD ids of the lanes that pass *over* another lane (the upper side of each pair of lanes
    #: crossing in plan on different levels): what a picture draws as a bridge deck.
    upper_lane_ids: frozenset[int] = frozenset()

    @classmethod
    def for_scenario(cls, scenario: Scenario) -> RoadLevels | None:
        """The map's levels, or None when no two lanes cross in plan on different levels."""
        pieces, _ = repair_lanes(scenario)
        grade_separated: set[tuple[str, str]] = set()
        find_crossings(pieces, grade_separated)
        if not grade_separated:
            return None
        with_z = [p for p in pieces.values() if p.z is not None]
        xy = np.concatenate([p.xy for p in with_z])
        z = np.concatenate([p.z for p in with_z]).astype(np.float64)
        heading = np.concatenate([_directions_rad(p.xy) for p in with_z])
        upper = {_upper_of(pieces[a], pieces[b]) for a, b in grade_separated}
        return cls(xy, z, heading, shapely.STRtree(shapely.points(xy)), frozenset(upper - {None}))

    def _candidates(self, xy: np.ndarray, heading_rad: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every (position row, lane sample, plan cost m) within ``SEARCH_RADIUS_M`` of the
        ``(M, 2)`` positions (NaN positions have none), from one tree query. Plan cost: the
        distance, plus ``HEADING_COST_M_PER_RAD`` x the angle between the row's heading (NaN:
        none) and the lane's."""
        ok = np.flatnonzero(np.isfinite(xy).all(axis=1))
        if ok.size == 0:
            empty = np.zeros(0, dtype=np.int64)
            return empty, empty, np.zeros(0)
        query, sample = self.tree.query(shapely.points(xy[ok]), predicate="dwithin", distance=SEARCH_RADIUS_M)
        rows = ok[query]
        turn = np.abs(np.angle(np.exp(1j * (self.heading_rad[sample] - heading_rad[rows]))))
        # Coordinates gathered column by column (np.take): the same differences as gathering the
        # (n, 2) rows, three times faster on the hundreds of thousands of pairs of a busy overpass.
        dx = np.take(self.xy[:, 0], sample) - np.take(xy[:, 0], rows)
        dy = np.take(self.xy[:, 1], sample) - np.take(xy[:, 1], rows)
        return rows, sample, np.hypot(dx, dy) + HEADING_COST_M_PER_RAD * np.nan_to_num(turn)

    def _choose(self, road_z_m: np.ndarray, rows: np.ndarray, sample: np.ndarray, plan_m: np.ndarray) -> None:
        """Set ``road_z_m[row]`` to the height of the row's cheapest candidate: plan distance +
        ``LEVEL_COST_PER_M`` x the height change from ``road_z_m[row]`` beyond
        ``LEVEL_TOLERANCE_M`` (NaN: plan distance alone; ties: the lowest sample index). Rows
        without a candidate keep their height."""
        if rows.size == 0:
            return
        prev = road_z_m[rows]
        rise = np.where(np.isnan(prev), 0.0,
                        np.maximum(np.abs(self.road_z_m[sample] - np.nan_to_num(prev)) - LEVEL_TOLERANCE_M, 0.0))
        cost = plan_m + LEVEL_COST_PER_M * rise  # finite: positions without a finite xy have no candidates
        # The cheapest candidate of each row, ties to the lowest sample index: two unbuffered
        # minimum reductions per row (the order a lexsort by row, cost, sample gives, without
        # sorting; the follow loop makes this choice once per step of every followed path).
        best = np.full(road_z_m.shape, np.inf)
        np.minimum.at(best, rows, cost)
        tied = cost == best[rows]
        lowest = np.full(road_z_m.shape, self.road_z_m.size)
        np.minimum.at(lowest, rows[tied], sample[tied])
        chosen = np.flatnonzero(lowest < self.road_z_m.size)
        road_z_m[chosen] = self.road_z_m[lowest[chosen]]

    def follow(self, xy: np.ndarray, heading_rad: np.ndarray, previous_road_z_m: np.ndarray) -> np.ndarray:
        """``(M,)`` road heights under ``(M, 2)`` positions heading ``heading_rad`` ``(M,)`` (NaN:
        unknown), each the lane sample cheapest in plan cost (``_candidates``) + height change
        from ``previous_road_z_m`` (``_choose``). NaN where no lane sample lies within
        ``SEARCH_RADIUS_M`` or the position is NaN: off the roads, no level is known."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        road = np.asarray(previous_road_z_m, dtype=np.float64).reshape(-1).copy()
        rows, sample, plan_m = self._candidates(xy, np.asarray(heading_rad, dtype=np.float64).reshape(-1))
        self._choose(road, rows, sample, plan_m)
        road[np.setdiff1d(np.arange(xy.shape[0]), rows)] = np.nan
        return road

    def follow_paths(self, xy: np.ndarray, heading_rad: np.ndarray, start_road_z_m: np.ndarray) -> np.ndarray:
        """Road heights ``(..., H)`` along paths ``(..., H, 2)`` heading ``(..., H)`` (plans,
        predicted samples), each followed from ``start_road_z_m`` ``(...)`` (the road under the
        agent now) step by step, as the loop follows the agents. A step with no road under it
        keeps the height before.

        One tree query for all points, then one choice per step: cheap for the few paths a 2-D
        test found touching (``overlap_at_one_level``), not meant for every sample.

        A path standing still (a stopped car's samples, a plan holding still) settles: once a
        step repeats the step before's position, heading *and* starting height, its choice is the
        step before's to the bit (the choice depends on nothing else), so it is not made again
        until the path moves."""
        xy = np.asarray(xy, dtype=np.float64)
        lead, steps = xy.shape[:-2], xy.shape[-2]
        road = np.broadcast_to(np.asarray(start_road_z_m, dtype=np.float64), lead).reshape(-1).copy()
        heading = np.broadcast_to(heading_rad, lead + (steps,)).reshape(-1, steps)
        flat_xy = xy.reshape(-1, steps, 2)
        # same_input[:, k]: step k has step k-1's position and heading, bit for bit.
        same_input = np.zeros((road.size, steps), dtype=bool)
        same_input[:, 1:] = (flat_xy[:, 1:] == flat_xy[:, :-1]).all(axis=-1) & (heading[:, 1:] == heading[:, :-1])
        # One tree query for the points that differ from the step before; a repeated point that
        # has not settled yet gets its (identical) candidates again at its step.
        queried = np.flatnonzero(~same_input.ravel())
        rows, sample, plan_m = self._candidates(flat_xy.reshape(-1, 2)[queried], heading.ravel()[queried])
        path, step = np.divmod(queried[rows], steps)
        order = np.argsort(step, kind="stable")
        bounds = np.searchsorted(step[order], np.arange(steps + 1))
        out = np.empty((road.size, steps))
        before = road.copy()  # the height each path started step k-1 from
        for k in range(steps):
            at = order[bounds[k]: bounds[k + 1]]
            rows_k, sample_k, plan_k = path[at], sample[at], plan_m[at]
            if k > 0:
                settled = same_input[:, k] & ((road == before) | (np.isnan(road) & np.isnan(before)))
                before = road.copy()
                again = np.flatnonzero(same_input[:, k] & ~settled)
                if again.size:
                    r, s, m = self._candidates(flat_xy[again, k], heading[again, k])
                    rows_k, sample_k, plan_k = np.r_[rows_k, again[r]], np.r_[sample_k, s], np.r_[plan_k, m]
            self._choose(road, rows_k, sample_k, plan_k)
            out[:, k] = road
        return out.reshape(lead + (steps,))


def _directions_rad(xy: np.ndarray) -> np.ndarray:
    """``(N,)`` the direction of a polyline at each point (of the segment it starts; the last
    point: of the last segment)."""
    d = np.diff(xy, axis=0)
    heading = np.arctan2(d[:, 1], d[:, 0])
    return np.r_[heading, heading[-1:]] if heading.size else np.zeros(len(xy))


def _upper_of(a: LanePiece, b: LanePiece) -> int | None:
    """The WOMD id of the lane of ``a`` and ``b`` that is higher where they cross in plan."""
    line_a, line_b = shapely.LineString(a.xy), shapely.LineString(b.xy)
    points = shapely.get_coordinates(shapely.intersection(line_a, line_b))
    if points.size == 0:
        return None
    at = points[:1]
    za = height_at(a.z, a.xy, shapely.line_locate_point(line_a, shapely.points(at)))[0]
    zb = height_at(b.z, b.xy, shapely.line_locate_point(line_b, shapely.points(at)))[0]
    if not np.isfinite(za - zb):
        return None
    return a.womd_id if za > zb else b.womd_id


def overlap_at_one_level(levels: RoadLevels | None, test, plan_boxes: np.ndarray, boxes: np.ndarray,
                         plan_road_z_m: float | None, road_z_m, valid_b: np.ndarray | None = None, **kwargs):
    """``test`` (``geometry.trajectories_overlap_same_time`` or ``_any_time``) of one plan
    ``(H, 5)`` against trajectories ``(..., T, 5)``, with the pairs on different road levels taken
    out: the 2-D test first, then its hits again with the road heights followed along the plan from
    ``plan_road_z_m`` and along each hit trajectory from its ``road_z_m`` (broadcast to the
    result's shape: the road under each agent now). Only 2-D hits are followed, so a step
    without contact costs nothing more. Without ``levels`` (a flat map) or heights: the 2-D test.
    ``valid_b`` ``(..., T)`` is the test's mask for ``boxes``; ``kwargs`` go to ``test``."""
    hit = test(plan_boxes, boxes, valid_b=valid_b, **kwargs)
    if levels is None or plan_road_z_m is None or road_z_m is None or not hit.overlap.any():
        return hit
    idx = np.nonzero(hit.overlap)
    hit_boxes = np.broadcast_to(boxes, hit.overlap.shape + boxes.shape[-2:])[idx]
    start = np.broadcast_to(np.asarray(road_z_m, dtype=np.float64), hit.overlap.shape)[idx]
    if hit_boxes.shape[-2] == plan_boxes.shape[-2]:  # one pass for the plan and the hits
        both = np.concatenate([plan_boxes[None], hit_boxes])
        road = levels.follow_paths(both[..., :2], both[..., BoxColumn.HEADING], np.r_[plan_road_z_m, start])
        plan_z, hit_z = road[0], road[1:]
    else:
        plan_z = levels.follow_paths(plan_boxes[:, :2], plan_boxes[:, BoxColumn.HEADING], plan_road_z_m)
        hit_z = levels.follow_paths(hit_boxes[..., :2], hit_boxes[..., BoxColumn.HEADING], start)
    hit_valid = None if valid_b is None else np.broadcast_to(valid_b, hit.overlap.shape + boxes.shape[-2:-1])[idx]
    again = test(plan_boxes, hit_boxes, valid_b=hit_valid, z_a=plan_z, z_b=hit_z, **kwargs)
    fields = [np.array(f, copy=True) for f in hit]
    for whole, part in zip(fields, again):
        whole[idx] = part
    return type(hit)(*fields)
