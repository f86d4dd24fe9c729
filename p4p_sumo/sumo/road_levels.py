"""The height of the road under each agent during a run, on maps where roads cross on two levels.

Why here and not from SUMO: the converted network's edge shapes are 2-D (docs/converter.md,
"Limits"), so libsumo's ``vehicle.getPosition3D`` says z = 0 everywhere, and a WOMD track's
logged z is where the *logged* car was, not where the simulated one is. The WOMD lane polylines
do carry z, and a car does not jump between levels: so each agent's road height is *followed*
from step to step, starting from its logged box at the current step. At every step it is the
height of the WOMD lane sample that is best in plan distance plus height change from the step
before (``LEVEL_COST_PER_M``): under a bridge the road below wins (same height, the deck is 5 m
up), on a ramp the ramp's own samples win as it climbs.

Box heights in the loop are box centres, as in WOMD (``StateColumn.Z`` = road + half the box
height), so they compare with the logged history; ``geometry.vertically_apart`` tells levels
apart. ``RoadLevels.for_scenario`` is None on maps without grade separation (the converter's own
test: lanes that cross in plan more than ``VERTICAL_CLEARANCE_M`` apart in height): there the
loop stays 2-D and its outputs are what they were before heights.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from p4p_sumo.converters.lane_graph import find_crossings, repair_lanes
from p4p_sumo.geometry import SameTimeOverlap, trajectories_overlap_same_time
from p4p_sumo.scenario import Scenario

#: Lane samples farther than this in plan from an agent's box centre are not its road (a lane
#: is 3-4 m wide; a parked car at the kerb is about 3 m from the centre line).
SEARCH_RADIUS_M = 4.0
#: Metres of plan distance one metre of height change costs when choosing the road under an
#: agent: a deck 5 m up "costs" 5 m, far more than the road below; a ramp climbing 0.1 m a step
#: costs next to nothing.
LEVEL_COST_PER_M = 1.0


@dataclass(frozen=True)
class RoadLevels:
    """The WOMD lane samples of a grade-separated map: plan positions and road heights."""

    xy: np.ndarray  # (N, 2) m
    road_z_m: np.ndarray  # (N,) m
    tree: shapely.STRtree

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
        return cls(xy, z, shapely.STRtree(shapely.points(xy)))

    def follow(self, xy: np.ndarray, previous_road_z_m: np.ndarray) -> np.ndarray:
        """``(M,)`` road heights under ``(M, 2)`` positions, each the sample that minimises plan
        distance + ``LEVEL_COST_PER_M`` x height change from ``previous_road_z_m`` (NaN: plan
        distance alone). NaN where no lane sample lies within ``SEARCH_RADIUS_M`` or the position
        is NaN: off the roads, no level is known."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        out = np.full(xy.shape[0], np.nan)
        ok = np.flatnonzero(np.isfinite(xy).all(axis=1))
        if ok.size == 0:
            return out
        query, sample = self.tree.query(shapely.points(xy[ok]), predicate="dwithin", distance=SEARCH_RADIUS_M)
        if query.size == 0:
            return out
        plan_m = np.hypot(*(self.xy[sample] - xy[ok][query]).T)
        prev = np.asarray(previous_road_z_m, dtype=np.float64).reshape(-1)[ok][query]
        rise = np.where(np.isnan(prev), 0.0, np.abs(self.road_z_m[sample] - np.nan_to_num(prev)))
        cost = plan_m + LEVEL_COST_PER_M * rise
        order = np.lexsort((sample, cost, query))  # per agent the cheapest first (ties: lowest index)
        first = order[np.r_[True, query[order][1:] != query[order][:-1]]]
        out[ok[query[first]]] = self.road_z_m[sample[first]]
        return out

    def follow_paths(self, xy: np.ndarray, start_road_z_m: np.ndarray) -> np.ndarray:
        """Road heights ``(..., H)`` along paths ``(..., H, 2)`` (plans, predicted samples), each
        followed from ``start_road_z_m`` ``(...)`` (the road under the agent now) step by step, as
        the loop follows the agents. A step with no road under it keeps the height before.

        One tree query per step: call it for the few paths a 2-D test already found touching
        (``same_time_hits_at_one_level``), not for every sample."""
        xy = np.asarray(xy, dtype=np.float64)
        lead, steps = xy.shape[:-2], xy.shape[-2]
        road = np.broadcast_to(np.asarray(start_road_z_m, dtype=np.float64), lead).reshape(-1).copy()
        flat = xy.reshape(-1, steps, 2)
        out = np.empty((flat.shape[0], steps))
        for k in range(steps):
            found = self.follow(flat[:, k], road)
            road = np.where(np.isnan(found), road, found)
            out[:, k] = road
        return out.reshape(lead + (steps,))


def same_time_hits_at_one_level(levels: RoadLevels, hit: SameTimeOverlap, plan_boxes: np.ndarray,
                                sample_boxes: np.ndarray, plan_road_z_m: float, sample_road_z_m: np.ndarray,
                                swept: bool = True) -> SameTimeOverlap:
    """``hit`` (``trajectories_overlap_same_time`` of one plan ``(H, 5)`` against samples
    ``(N, K, H, 5)``, in 2-D) with the pairs on different levels taken out: the road heights are
    followed along the plan from ``plan_road_z_m`` and along each touching sample from its
    agent's ``sample_road_z_m`` ``(N,)``, and those pairs tested again with them. Only the 2-D
    hits are followed, so a step without contact costs nothing."""
    if not hit.overlap.any():
        return hit
    i, k = np.nonzero(hit.overlap)
    paths = np.concatenate([plan_boxes[None, :, :2], sample_boxes[i, k, :, :2]])
    road = levels.follow_paths(paths, np.r_[plan_road_z_m, np.asarray(sample_road_z_m, dtype=np.float64)[i]])
    again = trajectories_overlap_same_time(plan_boxes, sample_boxes[i, k], swept=swept, z_a=road[0], z_b=road[1:])
    overlap, first = hit.overlap.copy(), hit.first_step.copy()
    overlap[i, k], first[i, k] = again.overlap, again.first_step
    return SameTimeOverlap(overlap, first)
