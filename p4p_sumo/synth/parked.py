"""Parked cars: rows of standing vehicles off the lane graph, beside the road.

Why off the lanes: in WOMD most parked cars stand in lots, driveways and parking bays that the
map does not draw as lanes. They are the cars a tool must place into SUMO off its network and
must never take as an ego. A row lies beyond the sidewalk (``pedestrians.SIDEWALK_OFFSET_M``
past the kerb, where walkers go), parallel to the road (a bay) or at right angles to it (a lot),
from a little past the crosswalk to the end of the arm, with some spaces empty. A car whose box
would come within half a lane width of any lane, or touch a crosswalk or another parked car, is
left out. Arms above the ground (an overpass's bridge) get no rows.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from p4p_sumo.geometry import box_corners
from p4p_sumo.synth.maps import SynthMap
from p4p_sumo.synth.pedestrians import SIDEWALK_OFFSET_M

#: Clear space between the sidewalk walkers' line and a row's near edge (m).
ROW_CLEARANCE_M = 1.5
#: First space this far past the arm's stop line (clear of the crosswalk and the corner).
ROW_START_M = 10.0
FILL_SHARE = 0.8
PERPENDICULAR_SHARE = 0.4


@dataclass
class ParkedCars:
    """``states[p]`` = (x, y, heading, vx = 0, vy = 0) of each car, standing the whole record."""

    states: np.ndarray  # (P, 5)
    length_m: np.ndarray  # (P,)
    width_m: np.ndarray
    height_m: np.ndarray
    ground_m: np.ndarray  # road height under each car


def _box(xy: np.ndarray, heading: float, length: float, width: float) -> shapely.Polygon:
    return shapely.Polygon(box_corners(xy[0], xy[1], heading, length, width))


def park_cars(synth_map: SynthMap, rng: np.random.Generator, side_share: float, car_size) -> ParkedCars:
    """Rows of parked cars on a share ``side_share`` of the road sides; ``car_size(rng)`` gives
    (length, width, height) of one car."""
    lanes = synth_map.road_map.lanes
    half_lane_m = 0.5 * max(arm.lane_width_m for arm in synth_map.arms)
    keep_off = [shapely.LineString(lane.polyline[:, :2]).buffer(half_lane_m) for lane in lanes.values()
                if len(lane.polyline) >= 2]
    keep_off += [shapely.Polygon(cw.polygon[:, :2]) for cw in synth_map.road_map.crosswalks.values()]
    obstacles = shapely.STRtree(keep_off)
    placed: list[shapely.Polygon] = []
    rows, lengths, widths, heights, ground = [], [], [], [], []
    for arm in synth_map.arms:
        level = synth_map.arm_elevation_m.get(arm.index, synth_map.elevation_m)
        if abs(level - synth_map.elevation_m) > 0.5:
            continue
        for side in (+1.0, -1.0):  # +normal: the incoming side; -normal: the outgoing side
            if rng.random() >= side_share:
                continue
            perpendicular = rng.random() < PERPENDICULAR_SHARE
            kerb = arm.half_width_in_m if side > 0 else arm.half_width_out_m
            near_edge = kerb + SIDEWALK_OFFSET_M + ROW_CLEARANCE_M
            road_heading = arm.angle_rad + (np.pi if side > 0 else 0.0)  # traffic on that side
            r = synth_map.stop_radius_m.get(arm.index, 0.0) + ROW_START_M
            r_end = synth_map.stop_radius_m.get(arm.index, 0.0) + arm.length_m - 3.0
            while r < r_end:
                length, width, height = car_size(rng)
                if perpendicular:
                    heading = arm.angle_rad + side * np.pi / 2 + (np.pi if rng.random() < 0.5 else 0.0)
                    lateral, step = near_edge + 0.5 * length, width + float(rng.uniform(0.6, 1.0))
                else:
                    heading = road_heading
                    lateral, step = near_edge + 0.5 * width + float(rng.uniform(0.0, 0.6)), length + float(rng.uniform(0.8, 2.5))
                centre = synth_map.arm_origin_xy.get(arm.index, synth_map.centre_xy) + arm.direction * (r + 0.5 * step) + arm.normal * side * lateral
                filled = rng.random() < FILL_SHARE
                r += step
                if not filled:
                    continue
                box = _box(centre, heading, length, width)
                if len(obstacles.query(box, predicate="intersects")) or any(box.intersects(p) for p in placed[-3:]):
                    continue
                placed.append(box)
                rows.append([centre[0], centre[1], float(np.mod(heading + np.pi, 2 * np.pi) - np.pi), 0.0, 0.0])
                lengths.append(length)
                widths.append(width)
                heights.append(height)
                ground.append(level)
    arr = np.array(rows, dtype=np.float64).reshape(-1, 5)
    return ParkedCars(arr, np.array(lengths), np.array(widths), np.array(heights), np.array(ground))

