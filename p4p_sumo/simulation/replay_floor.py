"""The cost floor of a closed-loop step: the same agents moved by ``moveToXY`` from the log,
with no prediction and no planning. ``p4p-sumo bench`` reports a run's step time against it."""

from __future__ import annotations

import time

import numpy as np

from p4p_sumo.scenario import Scenario, agent_sizes
from p4p_sumo.simulation.closed_loop import register_agents
from p4p_sumo.sumo.network_inputs import ScenarioNetwork
from p4p_sumo.sumo.lane_graph import SumoLaneGraph
from p4p_sumo.sumo.world import SumoWorld


def replay_floor_ms_per_step(scenario: Scenario, network: ScenarioNetwork, max_steps: int | None = None) -> float:
    """Mean milliseconds per step of placing every logged agent, stepping and reading back."""
    tracks = scenario.tracks
    t0 = scenario.current_time_index
    last = tracks.num_steps - 1 if max_steps is None else min(tracks.num_steps - 1, t0 + max_steps)
    graph = SumoLaneGraph.from_net_file(network.net_file)
    lengths, widths = agent_sizes(tracks)
    world = SumoWorld(network.net_file)
    times = []
    try:
        ids = register_agents(world, scenario, network, graph, lengths, widths)
        for t in range(t0, last + 1):
            tic = time.perf_counter()
            for a in range(tracks.num_tracks):
                if tracks.valid[a, t]:
                    world.place(ids[a], tracks.states[a, t])
                else:
                    world.remove(ids[a])
            world.set_signal_states(network.signal_states(scenario, t))
            world.step()
            world.read_states(ids)
            if t > t0:
                times.append(time.perf_counter() - tic)
    finally:
        world.close()
    return 1e3 * float(np.mean(times)) if times else 0.0
