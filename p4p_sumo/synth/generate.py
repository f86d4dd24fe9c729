"""From a seed to WOMD records: map -> SUMO network -> simulated traffic -> scenario record.

Each scenario ``index`` of a run with ``seed`` draws every random choice from its own stream,
``SeedSequence([seed, index])``, so a scenario does not depend on which worker made it or on
the other scenarios: the same seed and options give byte-identical files, with one worker or
many. Kinds are dealt round-robin, so any ``count >= len(kinds)`` covers every kind.

The network the traffic runs on is built by the project's converter from the generated map,
the same conversion ``p4p-sumo convert`` applies to the finished record.
"""

from __future__ import annotations

import hashlib
import multiprocessing
import os
import tempfile
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from p4p_sumo.scenario import (
    STATE_DIM,
    STEP_S,
    WOMD_CURRENT_TIME_INDEX,
    WOMD_NUM_STEPS,
    ObjectType,
    Scenario,
    StateColumn,
    Tracks,
    TrafficSignals,
)
from p4p_sumo.synth import fragments, interaction, pedestrians, signals, traffic
from p4p_sumo.synth import parked as parked_cars
from p4p_sumo.synth.maps import DEFAULT_KINDS, SynthMap, generate_map
from p4p_sumo.synth.network import build_network, meets_targets
from p4p_sumo.synth.profiles import DEFAULT_TRAFFIC, TRAFFIC_PROFILES
from p4p_sumo.synth.records import scenario_bytes
from p4p_sumo.converters.tfrecord import write_records

MAX_TRACKS_TO_PREDICT = 8
MAX_MAP_ATTEMPTS = 8


@dataclass(frozen=True)
class SynthResult:
    """One generated scenario: the record and what was measured while making it."""

    index: int
    kind: str
    scenario_id: str
    record: bytes
    conflict: bool  # objects_of_interest cross within interaction.PET_MAX_S
    pet_s: float
    collisions: int  # SUMO-reported collisions in the recorded span
    map_attempts: int  # maps drawn until one met the converter's fidelity targets


def scenario_id_for(seed: int, index: int) -> str:
    """A 16-hex-digit id like WOMD's, fixed by (seed, index)."""
    return hashlib.sha256(f"p4p-synth:{seed}:{index}".encode()).hexdigest()[:16]


def _map_only_scenario(scenario_id: str, synth_map: SynthMap, programme) -> Scenario:
    """The map (and signal lanes) as a typed scenario, for converting before traffic exists."""
    lane_ids, states, stops = _signal_arrays(synth_map, programme, np.zeros((WOMD_NUM_STEPS, 0), dtype=np.int8))
    if programme is not None:
        chars = np.array([programme.chars_at(t) for t in range(WOMD_NUM_STEPS)])
        states = signals.womd_states(chars, programme.arrow)
    return Scenario(
        scenario_id=scenario_id,
        timestamps_seconds=np.round(np.arange(WOMD_NUM_STEPS) * STEP_S, 6),
        current_time_index=WOMD_CURRENT_TIME_INDEX,
        sdc_track_index=0,
        tracks=Tracks(ids=np.zeros(0, dtype=np.int64), object_types=np.zeros(0, dtype=np.int8),
                      states=np.zeros((0, WOMD_NUM_STEPS, STATE_DIM)), valid=np.zeros((0, WOMD_NUM_STEPS), dtype=bool)),
        objects_of_interest=[],
        tracks_to_predict=[],
        road_map=synth_map.road_map,
        signals=TrafficSignals(lane_ids=lane_ids, states=states, stop_points=stops),
    )


def _signal_arrays(synth_map: SynthMap, programme, window_states: np.ndarray):
    """Signal lane ids, (T, L) states and stop points (the intersection lane's first point)."""
    if programme is None:
        return np.zeros(0, dtype=np.int64), np.zeros((window_states.shape[0], 0), dtype=np.int8), np.zeros((0, 3))
    stops = np.array([synth_map.road_map.lanes[int(l)].polyline[0] for l in programme.lane_ids])
    return programme.lane_ids.copy(), window_states, stops


def _choose_sdc(valid: np.ndarray, types: np.ndarray, exclude: set[int], rng: np.random.Generator,
                current: int = WOMD_CURRENT_TIME_INDEX) -> int:
    """A vehicle present over the whole window (the log's recording car), else the most present."""
    vehicles = [a for a in range(len(types)) if types[a] == ObjectType.VEHICLE and a not in exclude]
    full = [a for a in vehicles if valid[a].all()]
    if full:
        return int(full[int(rng.integers(len(full)))])
    candidates = [a for a in vehicles if valid[a, current]] or vehicles or list(range(len(types)))
    return int(max(candidates, key=lambda a: (int(valid[a].sum()), -a)))


def generate_one(seed: int, index: int, kinds: Sequence[str] = DEFAULT_KINDS,
                 num_steps: int = WOMD_NUM_STEPS, traffic_profile: str = DEFAULT_TRAFFIC) -> SynthResult:
    """Generate scenario ``index`` of the run with ``seed`` (kinds dealt round-robin) with the
    traffic of ``traffic_profile`` (``profiles.TRAFFIC_PROFILES``).

    ``num_steps`` > 91 makes a long record (WOMD's 20 s records hold 199 steps) of the same
    traffic: it holds the 91-step window of the chosen interaction, and its current step is that
    window's current step (10 when the record starts with the window; later when the record has
    to start earlier to fit in the simulated ``traffic.RECORD_S``). The map and the traffic are
    those of the 91-step scenario of the same seed and index; the track ids and order are not
    (they are drawn for the tracks present in the longer record)."""
    if not WOMD_NUM_STEPS <= num_steps <= int(round(traffic.RECORD_S / STEP_S)):
        raise ValueError(f"num_steps {num_steps}: must lie in {WOMD_NUM_STEPS}..{int(round(traffic.RECORD_S / STEP_S))}")
    kind = kinds[index % len(kinds)]
    profile = TRAFFIC_PROFILES[traffic_profile]
    profile.validate()
    # Streams 6-7 serve only what a profile adds; the first five are those of the original
    # generator (SeedSequence children do not depend on how many are spawned).
    rng_map, rng_signal, rng_traffic, rng_ped, rng_pick, rng_parked, rng_fragment = (
        np.random.default_rng(s) for s in np.random.SeedSequence([seed, index]).spawn(7))
    scenario_id = scenario_id_for(seed, index)
    with tempfile.TemporaryDirectory(prefix="p4p-synth-") as tmp:
        # A map the converter cannot reproduce within its fidelity targets is drawn again from
        # the same stream (deterministic). Before the converter rewrote netconvert's right of
        # way (converter 1.1.0) about 1 in 12 two-lane skewed crossings lost a few junction
        # foes; since then none of 40 needed it (benchmarks/bench_synth.py --count 40).
        for attempt in range(MAX_MAP_ATTEMPTS):
            synth_map = generate_map(kind, rng_map)
            programme = signals.make_programme(synth_map, rng_signal)
            net = build_network(_map_only_scenario(scenario_id, synth_map, programme), Path(tmp))
            missed = meets_targets(net.fidelity)
            if not missed:
                break
        else:
            raise RuntimeError(f"scenario {scenario_id} ({kind}): {MAX_MAP_ATTEMPTS} maps in a row miss the "
                               f"converter's fidelity targets, last: {', '.join(missed)}")
        sim = traffic.simulate(synth_map, programme, net.net_path, net.tls_links, rng_traffic,
                               sumo_seed=int(rng_pick.integers(1, 2**31 - 1)), flow_scale=profile.flow_scale)

    # The interacting pair and the window that shows it.
    movement_of_agent = [a.movement.path for a in sim.agents]
    xy = sim.states[..., :2]
    eligible = np.ones(len(sim.agents), dtype=bool)
    path_xy = {path: interaction.path_polyline(synth_map, path) for path in set(movement_of_agent)}
    paths = [path_xy[path] for path in movement_of_agent]
    chosen = interaction.choose_interaction(movement_of_agent, paths, xy, sim.valid,
                                            interaction.conflict_points(synth_map), eligible)
    w0 = min(chosen.window_start, sim.valid.shape[1] - num_steps)
    w1 = w0 + num_steps
    c = WOMD_CURRENT_TIME_INDEX + chosen.window_start - w0
    warmup_steps = int(round(traffic.WARMUP_S / STEP_S))
    peds = pedestrians.walk_pedestrians(synth_map, programme, warmup_steps, xy, sim.valid, rng_ped,
                                        max_pedestrians=profile.max_pedestrians, group_size=profile.group_size)
    parked = parked_cars.park_cars(synth_map, rng_parked, profile.parking_side_share,
                                   lambda rng: traffic._agent_size(rng, cyclist=False))

    # Every agent present in the window: vehicles and cyclists, pedestrians, then parked cars.
    veh = [a for a in range(len(sim.agents)) if sim.valid[a, w0:w1].any()]
    ped = [p for p in range(peds.valid.shape[0]) if peds.valid[p, w0:w1].any()]
    n = len(veh) + len(ped) + len(parked.states)
    raw = np.full((n, num_steps, STATE_DIM), np.nan)
    valid = np.zeros((n, num_steps), dtype=bool)
    types = np.zeros(n, dtype=np.int8)
    for row, a in enumerate(veh):
        agent = sim.agents[a]
        types[row] = agent.object_type
        ground = _ground_height_m(synth_map, agent.movement, sim.states[a, w0:w1, :2])
        _fill(raw[row], sim.states[a, w0:w1], agent.length_m, agent.width_m, agent.height_m, ground)
        valid[row] = sim.valid[a, w0:w1]
    for k, p in enumerate(ped):
        row = len(veh) + k
        types[row] = ObjectType.PEDESTRIAN
        _fill(raw[row], peds.states[p, w0:w1], peds.length_m[p], peds.width_m[p], peds.height_m[p],
              synth_map.elevation_m)
        valid[row] = peds.valid[p, w0:w1]
    parked_rows = set(range(len(veh) + len(ped), n))
    for k, row in enumerate(sorted(parked_rows)):
        types[row] = ObjectType.VEHICLE
        _fill(raw[row], np.repeat(parked.states[k][None], num_steps, axis=0), parked.length_m[k],
              parked.width_m[k], parked.height_m[k], parked.ground_m[k])
        valid[row] = True
    raw[~valid] = np.nan
    pair_rows = [veh.index(chosen.agent_a), veh.index(chosen.agent_b)]
    sdc = _choose_sdc(valid, types, set(pair_rows) | parked_rows, rng_pick, c)
    raw, valid, types, _ = fragments.fragment_tracks(raw, valid, types, set(pair_rows) | {sdc},
                                                     profile.fragmented_share, rng_fragment)
    n = len(types)

    # Track order: shuffled like a log, ids ascending, the recording car last as in WOMD.
    order = [int(i) for i in rng_pick.permutation(n) if i != sdc] + [sdc]
    ids = np.sort(rng_pick.choice(np.arange(1, 5000), size=n, replace=False))
    position = {old: new for new, old in enumerate(order)}
    tracks = Tracks(ids=ids.astype(np.int64), object_types=types[order], states=raw[order], valid=valid[order])

    # Tracks to predict: the pair, then others present now and over most of the future that move.
    moved = np.nan_to_num(np.hypot(*(np.nanmax(raw[..., :2], 1) - np.nanmin(raw[..., :2], 1)).T))
    others = [r for r in range(n) if r not in pair_rows and r != sdc and valid[r, c]
              and valid[r, c + 1:].sum() >= 60 and moved[r] > 2.0]
    others = [others[i] for i in rng_pick.permutation(len(others))][: MAX_TRACKS_TO_PREDICT - 2]
    to_predict = [position[r] for r in pair_rows + others]

    lane_ids, states, stops = _signal_arrays(synth_map, programme, sim.signal_states[w0:w1])
    scenario = Scenario(
        scenario_id=scenario_id,
        timestamps_seconds=np.round(np.arange(num_steps) * STEP_S, 6),
        current_time_index=c,
        sdc_track_index=n - 1,
        tracks=tracks,
        objects_of_interest=[int(ids[position[r]]) for r in pair_rows],
        tracks_to_predict=to_predict,
        road_map=synth_map.road_map,
        signals=TrafficSignals(lane_ids=lane_ids, states=states, stop_points=stops),
    )
    return SynthResult(index, kind, scenario_id, scenario_bytes(scenario),
                       interaction.crossing_conflict(scenario), chosen.pet_s, sim.collisions, attempt + 1)


def _ground_height_m(synth_map: SynthMap, movement, xy: np.ndarray) -> np.ndarray:
    """(S,) height of the road under each position of an agent driving ``movement``: the height
    of the nearest point of its in-lane, movement lane and out-lane (on an overpass the bridge
    road is 5-8 m above the road below, and a ramp climbs between them). NaN rows stay NaN."""
    lanes = synth_map.road_map.lanes
    pts = np.vstack([lanes[k].polyline for k in (movement.from_lane_id, movement.lane_id, movement.to_lane_id)])
    out = np.full(len(xy), synth_map.elevation_m)
    ok = np.isfinite(xy).all(axis=1)
    if ok.any():
        d2 = ((xy[ok, None, :] - pts[None, :, :2]) ** 2).sum(axis=-1)
        out[ok] = pts[np.argmin(d2, axis=1), 2]
    return out


def _fill(out: np.ndarray, state5: np.ndarray, length_m: float, width_m: float, height_m: float,
          elevation_m) -> None:
    """Write (x, y, heading, vx, vy) rows plus the box size into the StateColumn layout."""
    out[:, StateColumn.X] = state5[:, 0]
    out[:, StateColumn.Y] = state5[:, 1]
    out[:, StateColumn.Z] = elevation_m + height_m / 2.0
    out[:, StateColumn.LENGTH] = length_m
    out[:, StateColumn.WIDTH] = width_m
    out[:, StateColumn.HEIGHT] = height_m
    out[:, StateColumn.HEADING] = state5[:, 2]
    out[:, StateColumn.VX] = state5[:, 3]
    out[:, StateColumn.VY] = state5[:, 4]


def _worker(job: tuple[int, int, tuple[str, ...], int, str]) -> SynthResult:
    return generate_one(*job)


def iter_generate(count: int, seed: int, kinds: Sequence[str] = DEFAULT_KINDS,
                  workers: int | None = None, num_steps: int = WOMD_NUM_STEPS,
                  traffic_profile: str = DEFAULT_TRAFFIC) -> Iterator[SynthResult]:
    """Scenarios ``0..count-1`` in index order, made by ``workers`` processes (libsumo allows
    one simulation per process). ``workers=1`` runs in this process. ``num_steps``: see
    ``generate_one``."""
    jobs = [(seed, i, tuple(kinds), num_steps, traffic_profile) for i in range(count)]
    workers = min(workers or os.cpu_count() or 1, max(count, 1))
    if workers <= 1:
        for job in jobs:
            yield _worker(job)
        return
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(workers) as pool:
        yield from pool.imap(_worker, jobs, chunksize=1)


def write_scenarios(out_dir: str | os.PathLike, count: int, seed: int, kinds: Sequence[str] = DEFAULT_KINDS,
                    per_file: int = 100, workers: int | None = None, progress=None,
                    compress: bool = False, num_steps: int = WOMD_NUM_STEPS,
                    traffic_profile: str = DEFAULT_TRAFFIC) -> list[SynthResult]:
    """Generate ``count`` scenarios into TFRecord files of ``per_file`` records each, named like
    WOMD's (``synth-<seed>.tfrecord-00000-of-00001``; gzip-compressed with ``compress``, which
    the reader recognises by content). Returns every result in index order."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    results: list[SynthResult] = []
    for result in iter_generate(count, seed, kinds, workers, num_steps=num_steps, traffic_profile=traffic_profile):
        results.append(result)
        if progress is not None:
            progress(result)
    shards = max(1, -(-count // per_file))
    for k in range(shards):
        chunk = results[k * per_file:(k + 1) * per_file]
        write_records(out / f"synth-{seed}.tfrecord-{k:05d}-of-{shards:05d}", (r.record for r in chunk),
                      compress=compress)
    return results
