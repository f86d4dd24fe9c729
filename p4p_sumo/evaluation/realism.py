"""How realistic the non-ego agents of a run were (issue "reactive agents": realism, measured).

Every run reports, for the non-ego agents, over the closed-loop steps:

- ``agent_ade_to_log_m``: mean distance between each agent's run state and its logged state,
  over the steps where both exist (0 for exact log replay);
- ``agent_agent_collisions``: pairs of non-ego agents whose exact boxes overlap at some step
  while their logged boxes at that step do not (WOMD's own annotation overlaps, e.g. people
  walking in a group, are not the policy's doing); on maps with two road levels boxes
  vertically apart (``geometry.vertically_apart`` of their box-centre z) do not overlap, as in
  the collision metric and the conflict events (a car on a bridge over another is no collision);
- ``off_road_events``: agent-steps with a vehicle's or cyclist's box centre more than
  ``OFF_ROAD_MARGIN_M`` outside every lane polygon where its logged state at that step is not
  (so 0 for log replay), for agents that were on a lane at the current step (parked cars in a
  lot were never on the road: the policy did not put them there);
- ``agents_reacted``: agents whose run state left their logged one by more than
  ``REACTED_DEVIATION_M`` at some step.
"""

from __future__ import annotations

import numpy as np
import shapely

from p4p_sumo.scenario import ObjectType, StateColumn
from p4p_sumo.geometry import boxes_from_states, boxes_overlap
from p4p_sumo.sumo.lane_graph import SumoLaneGraph

OFF_ROAD_MARGIN_M = 1.0
REACTED_DEVIATION_M = 1.0


def lane_area(graph: SumoLaneGraph) -> shapely.Geometry:
    """Union of every lane's polygon (centre line buffered by half its width)."""
    polygons = [
        shapely.LineString(shape).buffer(0.5 * width, cap_style="flat") if len(shape) > 1 else shapely.Point(shape[0]).buffer(0.5 * width)
        for shape, width in zip(graph.shapes, graph.width_m)
    ]
    area = shapely.union_all(polygons)
    shapely.prepare(area)
    return area


def _off_road(area: shapely.Geometry, xy: np.ndarray) -> np.ndarray:
    """``(N,)`` bool: the points ``xy`` ``(N, 2)`` are more than ``OFF_ROAD_MARGIN_M`` from
    ``area``. A point inside it (the prepared area's point-in-polygon test, cheap) is at distance
    0; only the others get the distance, which is the slow part over a run's thousands of agent
    steps: the same answers as the distance of every point."""
    off = np.zeros(xy.shape[0], dtype=bool)
    outside = ~shapely.contains_xy(area, xy[:, 0], xy[:, 1])
    if outside.any():
        off[outside] = shapely.distance(area, shapely.points(xy[outside])) > OFF_ROAD_MARGIN_M
    return off


def realism_figures(
    realised: np.ndarray,
    realised_valid: np.ndarray,
    logged: np.ndarray,
    logged_valid: np.ndarray,
    object_types: np.ndarray,
    ego_index: int,
    first_step: int,
    last_step: int,
    area: shapely.Geometry,
    with_heights: bool = False,
) -> dict:
    """The four figures above. Arrays are ``(A, T, STATE_DIM)`` / ``(A, T)``; steps
    ``first_step..last_step`` are the closed-loop ones. ``with_heights``: the map has two road
    levels and the states' z column holds each box's height (the loop's ``RoadLevels``); without
    it the overlap test is 2-D."""
    steps = slice(first_step, last_step + 1)
    others = np.array([a for a in range(realised.shape[0]) if a != ego_index], dtype=np.int64)
    run_xy = realised[others, steps][..., [StateColumn.X, StateColumn.Y]]
    log_xy = logged[others, steps][..., [StateColumn.X, StateColumn.Y]]
    both = realised_valid[others, steps] & logged_valid[others, steps]
    dist = np.where(both, np.linalg.norm(np.nan_to_num(run_xy - log_xy), axis=-1), 0.0)
    ade = float(dist[both].mean()) if both.any() else 0.0
    reacted = int((dist > REACTED_DEVIATION_M).any(axis=1).sum())

    # Agent-agent overlaps that the log does not have.
    pairs: set[tuple[int, int]] = set()
    for t in range(first_step, last_step + 1):
        present = others[realised_valid[others, t]]
        if present.size < 2:
            continue
        boxes = boxes_from_states(realised[present, t])
        # Broad phase: only pairs closer than their half-diagonals get the exact test.
        iu = np.triu_indices(present.size, k=1)
        reach = 0.5 * np.hypot(boxes[:, 3], boxes[:, 4])
        gap = np.hypot(boxes[iu[0], 0] - boxes[iu[1], 0], boxes[iu[0], 1] - boxes[iu[1], 1])
        near = gap <= reach[iu[0]] + reach[iu[1]]
        if not near.any():
            continue
        ii, jj = iu[0][near], iu[1][near]
        z = realised[present, t, StateColumn.Z] if with_heights else None
        hit = boxes_overlap(boxes[ii], boxes[jj], z_a=None if z is None else z[ii], z_b=None if z is None else z[jj])
        for i, j in zip(ii[hit], jj[hit]):
            a, b = int(present[i]), int(present[j])
            if logged_valid[a, t] and logged_valid[b, t]:
                log_z = (logged[a, t, StateColumn.Z], logged[b, t, StateColumn.Z]) if with_heights else (None, None)
                log_hit = boxes_overlap(boxes_from_states(logged[a, t]), boxes_from_states(logged[b, t]),
                                        z_a=log_z[0], z_b=log_z[1])
                if bool(log_hit):
                    continue
            pairs.add((a, b))

    # Off-road: vehicles and cyclists that were on a lane at the current step.
    road_users = others[np.isin(object_types[others], (ObjectType.VEHICLE, ObjectType.CYCLIST))]
    start = first_step - 1
    on_road_at_start = [
        a for a in road_users
        if realised_valid[a, start]
        and area.distance(shapely.Point(realised[a, start, StateColumn.X], realised[a, start, StateColumn.Y])) <= OFF_ROAD_MARGIN_M
    ]
    off_road = 0
    if on_road_at_start:
        idx = np.array(on_road_at_start)
        ok = realised_valid[idx, steps]
        xy = realised[idx, steps][..., [StateColumn.X, StateColumn.Y]][ok]
        if xy.size:
            off = _off_road(area, xy)
            # Where the log itself leaves the road (a car turning into a driveway), so does the
            # agent: only off-road steps the log does not have count.
            log_ok = logged_valid[idx, steps][ok]
            log_xy = np.nan_to_num(logged[idx, steps][..., [StateColumn.X, StateColumn.Y]][ok])
            log_off = log_ok & _off_road(area, log_xy)
            off_road = int((off & ~log_off).sum())
    return {
        "agent_ade_to_log_m": round(ade, 4),
        "agent_agent_collisions": len(pairs),
        "off_road_events": off_road,
        "agents_reacted": reacted,
    }
