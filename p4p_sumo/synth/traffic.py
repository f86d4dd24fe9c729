"""Vehicle and cyclist tracks from SUMO's own traffic and junction models.

Why SUMO and not hand-made trajectories: the point of the synthetic set is agents that *interact*
at the conflict points (a left turner waits for the oncoming car, a minor-road car stops and
then takes its gap). SUMO's car-following and junction right-of-way logic produce exactly that,
on the network the project's converter builds from the generated map, so what the tracks show
is consistent with what a later co-simulation on the same network would do.

One libsumo simulation runs at a time per process (libsumo's limit); parallel generation uses
one process per worker. Every vehicle is scheduled up front from the scenario's random stream,
and SUMO runs with a fixed ``--seed``, so the same seed gives the same tracks.

Units: SUMO reports the *front bumper* position and an angle clockwise from north in degrees;
``SimulatedTracks`` already holds WOMD conventions (box centre, heading CCW from +x in rad).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from p4p_sumo.scenario import STEP_S, ObjectType
from p4p_sumo.synth.maps import PRIORITY, STOP, Movement, SynthMap
from p4p_sumo.synth.signals import SignalProgramme, womd_states

#: Traffic settles (queues form, the intersection fills) before anything is recorded.
WARMUP_S = 25.0
#: Recorded span after the warm-up; the scenario's 9.1 s window is chosen inside it.
RECORD_S = 40.0

# Arrivals per incoming lane, vehicles per hour, by approach control.
_FLOW_VEH_PER_H = {"signal": (500.0, 900.0), STOP: (250.0, 450.0), PRIORITY: (450.0, 800.0)}
_TURN_WEIGHT = {"straight": 0.55, "left": 0.25, "right": 0.2}
CYCLIST_SHARE = 0.08


@dataclass
class Agent:
    """One simulated road user (vehicle or cyclist) and the movement it drives."""

    sumo_id: str
    object_type: int  # ObjectType
    movement: Movement
    length_m: float
    width_m: float
    height_m: float


@dataclass
class SimulatedTracks:
    """What the simulation recorded over ``RECORD_S`` (steps ``0..S-1``).

    ``states[a, s]`` = (x, y, heading, vx, vy) of the box centre, NaN where absent.
    ``signal_states[s, j]`` is the WOMD state of lane ``signal_lane_ids[j]``.
    """

    agents: list[Agent]
    states: np.ndarray  # (A, S, 5) float64
    valid: np.ndarray  # (A, S) bool
    signal_lane_ids: np.ndarray  # (L,) int64
    signal_states: np.ndarray  # (S, L) int8
    collisions: int  # SUMO-reported collisions during the recorded span


def _schedule(synth_map: SynthMap, rng: np.random.Generator, horizon_s: float,
              flow_scale: float = 1.0) -> list[tuple[float, Movement, bool]]:
    """(depart time, movement, is cyclist) for every road user, in depart order; arrival rates
    times ``flow_scale`` (a traffic profile's)."""
    by_lane: dict[int, list[Movement]] = {}
    for m in synth_map.movements:
        by_lane.setdefault(m.from_lane_id, []).append(m)
    demand = []
    for arm in synth_map.arms:
        lo, hi = _FLOW_VEH_PER_H[arm.control]
        for pos, lane_id in enumerate(synth_map.incoming[arm.index]):
            rate_per_s = rng.uniform(lo, hi) / 3600.0 * flow_scale
            moves = by_lane.get(lane_id, [])
            if not moves:
                continue
            weights = np.array([_TURN_WEIGHT[m.turn] for m in moves])
            weights /= weights.sum()
            rightmost = pos == len(synth_map.incoming[arm.index]) - 1
            t = float(rng.exponential(1.0 / rate_per_s)) - 10.0
            while t < horizon_s:
                if t >= 0.0:
                    move = moves[int(rng.choice(len(moves), p=weights))]
                    cyclist = rightmost and move.turn != "left" and rng.random() < CYCLIST_SHARE
                    demand.append((round(t, 1), move, bool(cyclist)))
                # Minimum headway 1.2 s: an exponential gap alone would ask for impossible inserts.
                t += 1.2 + float(rng.exponential(max(1.0 / rate_per_s - 1.2, 0.3)))
    demand.sort(key=lambda d: (d[0], d[1].lane_id))
    return demand


def _agent_size(rng: np.random.Generator, cyclist: bool) -> tuple[float, float, float]:
    """Length, width, height in metres, varied per agent like WOMD's boxes."""
    if cyclist:
        return float(rng.uniform(1.6, 1.9)), float(rng.uniform(0.6, 0.9)), float(rng.uniform(1.6, 1.9))
    if rng.random() < 0.08:  # box trucks and vans
        return float(rng.uniform(6.0, 9.5)), float(rng.uniform(2.2, 2.6)), float(rng.uniform(2.6, 3.4))
    return float(rng.uniform(4.1, 5.4)), float(rng.uniform(1.8, 2.15)), float(rng.uniform(1.4, 1.9))


def simulate(
    synth_map: SynthMap,
    programme: SignalProgramme | None,
    net_path: str | Path,
    tls_links: dict[str, dict[int, int]],
    rng: np.random.Generator,
    sumo_seed: int,
    flow_scale: float = 1.0,
) -> SimulatedTracks:
    """Run SUMO on ``net_path`` and record every road user over the recorded span.

    ``tls_links`` maps each traffic-light id of the net to {WOMD intersection lane id: link
    index} (from the converter); the programme's link states are set on it every step and read
    back for the record.
    """
    import libsumo as traci  # imported here: libsumo is loaded once per worker process
    from libsumo import constants as tc

    demand = _schedule(synth_map, rng, WARMUP_S + RECORD_S, flow_scale)
    sizes = [_agent_size(rng, cyclist) for _, _, cyclist in demand]
    warmup_steps = int(round(WARMUP_S / STEP_S))
    record_steps = int(round(RECORD_S / STEP_S))
    traci.start([
        "sumo", "-n", str(net_path), "--step-length", f"{STEP_S}", "--seed", str(sumo_seed),
        "--no-step-log", "true", "--no-warnings", "true", "--duration-log.disable", "true",
        "--collision.action", "warn", "--collision.check-junctions", "true",
        "--collision.mingap-factor", "0", "--time-to-teleport", "-1",
        "--default.speeddev", "0.1", "--begin", "0",
    ])
    try:
        traci.vehicletype.copy("DEFAULT_VEHTYPE", "car")
        traci.vehicletype.copy("DEFAULT_BIKETYPE", "bike")
        traci.vehicletype.setImperfection("car", 0.3)
        routes = set()
        edges = set(traci.edge.getIDList())
        agents: list[Agent] = []
        for n, ((depart, move, cyclist), (length, width, height)) in enumerate(zip(demand, sizes)):
            # Movements that chain several lanes share their first one (a roundabout's entry).
            rid = f"r{move.from_lane_id}-{move.to_lane_id}" if move.path_lane_ids else f"r{move.lane_id}"
            if rid not in routes:
                # A movement lane the converter made a road edge (an overpass's through lanes
                # and ramps, a roundabout's circulating lanes) is driven as an edge of its own;
                # one inside a junction is not.
                via = [str(lane) for lane in move.path if str(lane) in edges]
                traci.route.add(rid, [str(move.from_lane_id), *via, str(move.to_lane_id)])
                routes.add(rid)
            vid = f"{'b' if cyclist else 'v'}{n}"
            traci.vehicle.add(vid, rid, typeID="bike" if cyclist else "car", depart=f"{depart:.1f}",
                              departLane="0", departSpeed="desired", departPos="base")
            traci.vehicle.setLength(vid, length)
            traci.vehicle.setWidth(vid, width)
            traci.vehicle.setHeight(vid, height)
            agents.append(Agent(vid, int(ObjectType.CYCLIST if cyclist else ObjectType.VEHICLE), move,
                                length, width, height))
        index = {a.sumo_id: i for i, a in enumerate(agents)}
        half_length = np.array([a.length_m / 2.0 for a in agents])

        # Signals: the programme's lanes in each tls's link order.
        tls_order = []
        if programme is not None:
            col = {int(lid): j for j, lid in enumerate(programme.lane_ids)}
            for tls_id in sorted(tls_links):
                links = tls_links[tls_id]
                width_links = max(links.values()) + 1
                slots = np.full(width_links, -1)
                for lane_id, link in links.items():
                    if int(lane_id) in col:
                        slots[link] = col[int(lane_id)]
                tls_order.append((tls_id, slots))

        def set_signals(step: int) -> None:
            if programme is None:
                return
            chars = programme.chars_at(step)
            for tls_id, slots in tls_order:
                traci.trafficlight.setRedYellowGreenState(
                    tls_id, "".join(chars[s] if s >= 0 else "O" for s in slots))

        states = np.full((len(agents), record_steps, 5), np.nan)
        lanes = programme.lane_ids if programme is not None else np.zeros(0, dtype=np.int64)
        sig_chars = np.full((record_steps, len(lanes)), "O")
        collisions = 0
        variables = (tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED)
        for step in range(warmup_steps + record_steps):
            set_signals(step)
            traci.simulationStep()
            for vid in traci.simulation.getDepartedIDList():
                traci.vehicle.subscribe(vid, variables)
            s = step - warmup_steps
            if s < 0:
                continue
            results = traci.vehicle.getAllSubscriptionResults()
            if results:
                rows = np.array([index[v] for v in results])
                vals = np.array([(r[tc.VAR_POSITION][0], r[tc.VAR_POSITION][1], r[tc.VAR_ANGLE], r[tc.VAR_SPEED])
                                 for r in results.values()])
                heading = np.radians(90.0 - vals[:, 2])
                cos_h, sin_h = np.cos(heading), np.sin(heading)
                states[rows, s, 0] = vals[:, 0] - half_length[rows] * cos_h
                states[rows, s, 1] = vals[:, 1] - half_length[rows] * sin_h
                states[rows, s, 2] = np.mod(heading + np.pi, 2 * np.pi) - np.pi
                states[rows, s, 3] = vals[:, 3] * cos_h
                states[rows, s, 4] = vals[:, 3] * sin_h
            collisions += traci.simulation.getCollidingVehiclesNumber()
            for tls_id, slots in tls_order:
                read = traci.trafficlight.getRedYellowGreenState(tls_id)
                for link, s_col in enumerate(slots):
                    if s_col >= 0:
                        sig_chars[s, s_col] = read[link]
    finally:
        traci.close()
    valid = ~np.isnan(states[..., 0])
    signal_states = womd_states(sig_chars, programme.arrow) if programme is not None else \
        np.zeros((record_steps, 0), dtype=np.int8)
    return SimulatedTracks(agents=agents, states=states, valid=valid, signal_lane_ids=lanes,
                           signal_states=signal_states, collisions=collisions)
