"""Colours, line widths and sizes of every layer, in one place so pictures stay consistent.

The choices follow the paper's figures: the ego is blue, an agent the ego must let pass is red
(its conflict is what the planner has to see), an agent taken to yield is green. Agent fill
colours say the object type; conflict colours are drawn on top as box edges, samples, cross
points and labels, so type and relation can both be read from one box.
"""

from __future__ import annotations

from p4p_sumo.scenario import ObjectType, RoadLineType, SignalState

#: Output width in pixels (the issue's legibility target); the height follows the layout.
WIDTH_PX = 1280
DPI = 100

BACKGROUND = "#f7f7f5"

# Map
LANE_CENTRE = "#c9ced6"
LANE_CENTRE_WIDTH = 0.8
ROAD_EDGE = "#3c3f44"
ROAD_EDGE_WIDTH = 1.6
ROAD_LINE_WHITE = "#8d9199"
ROAD_LINE_YELLOW = "#d9a400"
ROAD_LINE_WIDTH = 1.0
CROSSWALK_FACE = "#e4e4e4"
CROSSWALK_EDGE = "#9a9a9a"
SPEED_BUMP_FACE = "#f3d9b1"
DRIVEWAY_FACE = "#ececec"
# The upper level where roads cross on two (a bridge): a deck over the map below, stop signs and
# agents still above it (zorder 3.5: over road lines and edges at 3, under stop signs at 4).
UPPER_DECK_FACE = "#fbfbf8"
UPPER_DECK_EDGE = "#3c3f44"
UPPER_DECK_EDGE_WIDTH = 1.4
UPPER_DECK_WIDTH_M = 3.6  # one lane
UPPER_LANE_CENTRE = "#8e99a8"
UPPER_LANE_CENTRE_WIDTH = 1.0
UPPER_LANE_STYLE = (0, (6, 3))
UPPER_LEVEL_ZORDER = 3.5
STOP_SIGN = "#a01818"
STOP_SIGN_SIZE = 110  # points^2

YELLOW_LINES = frozenset({
    RoadLineType.BROKEN_SINGLE_YELLOW, RoadLineType.BROKEN_DOUBLE_YELLOW, RoadLineType.SOLID_SINGLE_YELLOW,
    RoadLineType.SOLID_DOUBLE_YELLOW, RoadLineType.PASSING_DOUBLE_YELLOW,
})
BROKEN_LINES = frozenset({
    RoadLineType.BROKEN_SINGLE_WHITE, RoadLineType.BROKEN_SINGLE_YELLOW, RoadLineType.BROKEN_DOUBLE_YELLOW,
})

# Signals, by meaning (arrow or not, flashing or not: the colour is what the driver must do)
SIGNAL_STOP = "#e0241b"
SIGNAL_CAUTION = "#f5b800"
SIGNAL_GO = "#21a336"
SIGNAL_UNKNOWN = "#b5b5b5"
SIGNAL_COLOURS = {
    SignalState.UNKNOWN: SIGNAL_UNKNOWN,
    SignalState.ARROW_STOP: SIGNAL_STOP, SignalState.STOP: SIGNAL_STOP, SignalState.FLASHING_STOP: SIGNAL_STOP,
    SignalState.ARROW_CAUTION: SIGNAL_CAUTION, SignalState.CAUTION: SIGNAL_CAUTION,
    SignalState.FLASHING_CAUTION: SIGNAL_CAUTION,
    SignalState.ARROW_GO: SIGNAL_GO, SignalState.GO: SIGNAL_GO,
}
SIGNAL_MARKER_SIZE = 55  # points^2

# Agents
TYPE_COLOURS = {
    ObjectType.VEHICLE: "#9fb3c8",
    ObjectType.PEDESTRIAN: "#f0a04b",
    ObjectType.CYCLIST: "#4cb8a5",
    ObjectType.OTHER: "#b58ad6",
    ObjectType.UNSET: "#b58ad6",
}
AGENT_EDGE = "#4a5560"
AGENT_EDGE_WIDTH = 0.6
AGENT_ID_SIZE = 7
#: The smallest box drawn, so a pedestrian stays visible in a wide view.
MIN_BOX_M = 0.8

EGO_FACE = "#1f5fd6"
EGO_EDGE = "#0b2a66"
PLAN = "#1f5fd6"
PLAN_WIDTH = 2.4
NOMINAL = "#7fa6ec"
NOMINAL_WIDTH = 1.4

# Relations (who goes first at a predicted conflict)
PASSES = "#d62728"  # the agent passes first: the ego has to yield
YIELDS = "#2ca02c"  # the agent yields: the ego may pass
RELATION_COLOURS = {"agent_passes": PASSES, "agent_yields": YIELDS}
RELATION_WORDS = {"agent_passes": "passes", "agent_yields": "yields"}
CONFLICT_EDGE_WIDTH = 2.2
SAMPLE_HIT_WIDTH = 1.6
SAMPLE_MISS_WIDTH = 0.9
CROSS_MARKER_SIZE = 110  # points^2

TITLE_SIZE = 11
STATUS_SIZE = 9
LABEL_SIZE = 7.5
