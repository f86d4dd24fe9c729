"""What the co-simulation takes from a converted network: the net file, each agent's
map-matched route, and the traffic-light states of every step.

The converter (``p4p_sumo.converters.convert``) writes these next to the net; this module is the one
place that reads them, so the loop never parses converter files itself.
"""

from __future__ import annotations

import json
import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import sumolib

from p4p_sumo.scenario import Scenario, StateColumn
from p4p_sumo.sumo.lane_graph import SumoLaneGraph


@dataclass
class ScenarioNetwork:
    net_file: Path
    routes: dict[int, tuple[str, ...]] = field(default_factory=dict)  # track id -> edge ids
    tls_states: dict[str, list[str]] = field(default_factory=dict)  # tls id -> state string per step
    #: Tracks whose whole valid track the converter matched to a connected route.
    matched_track_ids: frozenset[int] | None = None

    @classmethod
    def from_files(cls, net_file: Path, rou_file: Path | None, tls_json: Path | None,
                   lanes_json: Path | None = None) -> "ScenarioNetwork":
        routes: dict[int, tuple[str, ...]] = {}
        if rou_file is not None and rou_file.exists():
            for vehicle in sumolib.xml.parse(str(rou_file), "vehicle"):
                edges = tuple(vehicle.route[0].edges.split()) if vehicle.route else ()
                try:
                    track_id = int(vehicle.id)
                except ValueError:
                    continue
                if edges:
                    routes[track_id] = edges
        tls: dict[str, list[str]] = {}
        if tls_json is not None and tls_json.exists():
            raw = json.loads(tls_json.read_text())
            for tls_id, entry in raw.get("tls", raw).items():
                tls[tls_id] = list(entry["states_per_step"])
        matched = None
        if lanes_json is not None and lanes_json.exists():
            side = json.loads(lanes_json.read_text()).get("routes", {})
            matched = frozenset(int(k) for k, v in side.items() if v.get("matched"))
        return cls(Path(net_file), routes, tls, matched)

    def route_for(self, track_id: int, graph: SumoLaneGraph, state: np.ndarray | None) -> tuple[str, ...]:
        """The agent's map-matched route; for an agent the converter could not match, the edge
        under its first state (placement falls back to free moves when it leaves it)."""
        if track_id in self.routes:
            return self.routes[track_id]
        if state is not None:
            xy = state[[StateColumn.X, StateColumn.Y]]
            matches = graph.match(xy, float(state[StateColumn.HEADING]), max_distance_m=10.0, allow_internal=False)
            if not matches:
                matches = graph.match(xy, float(state[StateColumn.HEADING]), max_distance_m=50.0,
                                      max_heading_error_rad=np.pi, allow_internal=False)
            if matches:
                return (graph.edge_ids[matches[0].lane],)
        normal = [e for e, internal in zip(graph.edge_ids, graph.is_internal) if not internal]
        return (normal[0],)

    def window(self, first_step: int, num_steps: int) -> "ScenarioNetwork":
        """The same network for a window of its record (``scenario.window_scenario``): step ``k``
        of the window takes the signal states of record step ``first_step + k`` (the first or last
        record step beyond either end, as ``signal_states`` does past the end). The routes are the
        record's: a network is converted once per record, whatever the window."""
        def cut(states: list[str]) -> list[str]:
            if not states:
                return states
            index = np.clip(first_step + np.arange(num_steps), 0, len(states) - 1)
            return [states[i] for i in index]

        return dataclasses.replace(self, tls_states={tls: cut(states) for tls, states in self.tls_states.items()})

    def signal_states(self, scenario: Scenario, step: int) -> dict[str, str]:
        """SUMO link states of every traffic light at ``step`` (from the WOMD signal states)."""
        out = {}
        for tls_id, states in self.tls_states.items():
            if states:
                out[tls_id] = states[min(step, len(states) - 1)]
        return out
