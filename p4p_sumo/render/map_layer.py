"""The map under a run: drawn once per panel, then only the signal colours change per step.

Why collections: a WOMD map holds hundreds of polylines (the sample: ~200 lanes, 10k points).
One ``LineCollection`` per kind is drawn in one call, and it is drawn once: videos keep it in a
cached background (``frames.py``), so per frame only the agents and signals are drawn.

Levels: where roads cross on two levels (``RoadLevels.upper_lane_ids``: the lanes passing over
another), the upper lanes are drawn last, over the road lines and edges below, on a bridge deck
(a lane-wide band with dark sides) with their own centre-line style, so a picture shows which
road passes over which. Flat maps are drawn as before.
"""

from __future__ import annotations

import numpy as np
import shapely
from matplotlib.collections import LineCollection, PolyCollection

from p4p_sumo.scenario import RoadLineType, Scenario, SignalState
from p4p_sumo.render import style
from p4p_sumo.sumo.road_levels import RoadLevels

#: ``gid`` of the collections of the upper level (the tests and anyone editing a figure find them).
UPPER_DECK_GID = "upper-level-deck"
UPPER_LANES_GID = "upper-level-lanes"


def draw_static_map(ax, scenario: Scenario) -> None:
    """Lanes, road edges, road lines, crosswalks, speed bumps, driveways and stop signs."""
    road_map = scenario.road_map
    polygons = [
        (road_map.driveways, style.DRIVEWAY_FACE, "none", None),
        (road_map.crosswalks, style.CROSSWALK_FACE, style.CROSSWALK_EDGE, "////"),
        (road_map.speed_bumps, style.SPEED_BUMP_FACE, "none", None),
    ]
    for features, face, edge, hatch in polygons:
        shapes = [f.polygon[:, :2] for f in features.values() if len(f.polygon) >= 3]
        if shapes:
            ax.add_collection(PolyCollection(shapes, facecolors=face, edgecolors=edge, linewidths=0.6,
                                             hatch=hatch, zorder=1))

    levels = RoadLevels.for_scenario(scenario)
    upper_ids = levels.upper_lane_ids if levels is not None else frozenset()
    lanes = [lane.polyline[:, :2] for lane_id, lane in road_map.lanes.items()
             if len(lane.polyline) >= 2 and lane_id not in upper_ids]
    if lanes:
        ax.add_collection(LineCollection(lanes, colors=style.LANE_CENTRE, linewidths=style.LANE_CENTRE_WIDTH,
                                         zorder=2))

    for yellow in (False, True):
        for broken in (False, True):
            lines = [
                line.polyline[:, :2] for line in road_map.road_lines.values()
                if len(line.polyline) >= 2
                and (_as_line_type(line.type) in style.YELLOW_LINES) == yellow
                and (_as_line_type(line.type) in style.BROKEN_LINES) == broken
            ]
            if lines:
                ax.add_collection(LineCollection(
                    lines, colors=style.ROAD_LINE_YELLOW if yellow else style.ROAD_LINE_WHITE,
                    linewidths=style.ROAD_LINE_WIDTH, linestyles=(0, (4, 4)) if broken else "solid", zorder=3))

    edges = [edge.polyline[:, :2] for edge in road_map.road_edges.values() if len(edge.polyline) >= 2]
    if edges:
        ax.add_collection(LineCollection(edges, colors=style.ROAD_EDGE, linewidths=style.ROAD_EDGE_WIDTH, zorder=3))

    upper = [road_map.lanes[i].polyline[:, :2] for i in sorted(upper_ids) if len(road_map.lanes[i].polyline) >= 2]
    if upper:
        _draw_upper_level(ax, upper)

    if road_map.stop_signs:
        xy = np.array([s.position[:2] for s in road_map.stop_signs.values()])
        ax.scatter(xy[:, 0], xy[:, 1], s=style.STOP_SIGN_SIZE, marker="8", c=style.STOP_SIGN, edgecolors="white",
                   linewidths=1.2, zorder=4)
        for x, y in xy:
            ax.text(x, y, "S", ha="center", va="center", fontsize=6, fontweight="bold", color="white", zorder=4,
                    clip_on=True)


def _draw_upper_level(ax, lanes: list[np.ndarray]) -> None:
    """The lanes passing over others: a deck (the lanes buffered to ``style.UPPER_DECK_WIDTH_M``,
    flat ends, merged) over everything of the map below, then their centre lines on it."""
    bands = shapely.buffer([shapely.LineString(xy) for xy in lanes], 0.5 * style.UPPER_DECK_WIDTH_M, cap_style="flat")
    deck = shapely.union_all(bands)  # one outline per bridge, not one per lane
    shapes = [shapely.get_coordinates(part.exterior) for part in getattr(deck, "geoms", [deck])]
    ax.add_collection(PolyCollection(shapes, facecolors=style.UPPER_DECK_FACE, edgecolors=style.UPPER_DECK_EDGE,
                                     linewidths=style.UPPER_DECK_EDGE_WIDTH, zorder=style.UPPER_LEVEL_ZORDER,
                                     gid=UPPER_DECK_GID))
    ax.add_collection(LineCollection(lanes, colors=style.UPPER_LANE_CENTRE, linewidths=style.UPPER_LANE_CENTRE_WIDTH,
                                     linestyles=style.UPPER_LANE_STYLE, zorder=style.UPPER_LEVEL_ZORDER + 0.1,
                                     gid=UPPER_LANES_GID))


def _as_line_type(value: int):
    try:
        return RoadLineType(int(value))
    except ValueError:
        return RoadLineType.UNKNOWN


class SignalLayer:
    """One marker per signal-controlled lane at its stop point, coloured by the lane's state at
    the step shown (WOMD's states: the closed loop gives SUMO exactly these)."""

    def __init__(self, ax, scenario: Scenario):
        signals = scenario.signals
        self._states = signals.states
        points, columns = [], []
        for j, lane_id in enumerate(signals.lane_ids.tolist()):
            point = signals.stop_points[j, :2]
            if not np.all(np.isfinite(point)):  # no stop point given: the controlled lane's start
                lane = scenario.road_map.lanes.get(int(lane_id))
                if lane is None or not len(lane.polyline):
                    continue
                point = lane.polyline[0, :2]
            points.append(point)
            columns.append(j)
        self._columns = np.array(columns, dtype=np.int64)
        xy = np.array(points).reshape(-1, 2)
        self.artist = ax.scatter(xy[:, 0], xy[:, 1], s=style.SIGNAL_MARKER_SIZE, marker="o",
                                 c=[style.SIGNAL_UNKNOWN] * len(xy), edgecolors="#222222",
                                 linewidths=0.8, zorder=5) if len(xy) else None

    def update(self, step: int) -> None:
        if self.artist is None:
            return
        states = self._states[step, self._columns]
        colours = [style.SIGNAL_COLOURS.get(_as_signal(s), style.SIGNAL_UNKNOWN) for s in states.tolist()]
        self.artist.set_facecolors(colours)


def _as_signal(value: int) -> SignalState:
    try:
        return SignalState(int(value))
    except ValueError:
        return SignalState.UNKNOWN
