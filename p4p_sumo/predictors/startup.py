"""``p4p-norelation-plus`` and ``p4p-plus``: the physics predictors, and waiting agents may go.

Beyond the paper. The paper's physics rules predict a standing agent to stay where it is (the
"parked" rule of ``p4p-norelation``, docs/predictors.md). On the bundled set that rule misses
every conflict with a car that waits at a stop line, at the head of a queue or inside a junction
and then drives into the ego's path (README, "What it measures"). Here a standing vehicle or
cyclist is first classified:

- **waiting** when it stands on a lane centre (within ``ON_LANE_M``) and is inside a junction,
  or at a stop line (its lane meets a junction link within ``STOP_LINE_REACH_M`` ahead), or in
  a queue (another agent stands or drives within ``QUEUE_GAP_M`` ahead of it on its path), or
  it moved during its history (it has just stopped);
- **parked** otherwise: off the lane centre (by the kerb, in a parking row), or standing through
  its whole history with no lead vehicle, no stop line and no junction.

A parked agent stays, as before. A waiting agent keeps a static top-1 sample; its other five
samples start from rest along its lane-graph routes (straightest first) at ``START_ACCEL_MPS2``
up to the lane's speed limit, with start delays of 0, 1, 2, ... s where it has fewer routes
than samples. A red (or red-yellow) signal on the route's first junction link ahead, however far
back in the queue the agent stands, holds it on that route: it may close up, its front stopping
``RED_STOP_GAP_M`` before the link (a queue head at the line stays static). The light may change
within the horizon: where a red route repeats, every second repeat starts after a change at the
quartiles of the horizon instead (``RED_CHANGE_DELAYS_S``: 2 s, 6 s). A stop sign delays
every start by ``STOP_SIGN_DELAY_S``. (The hold once applied only within ``STOP_LINE_REACH_M`` of
the link, so the cars queued behind a red head "started" through it, and an ego waiting beside the
queue was stuck for the whole run.)

**Giving way**: where the ego's nominal plan crosses a waiting agent's route at a junction and the
junction's rules make the agent give way to the ego (``SumoLaneGraph.must_give_way``), its samples
on that route hold before the crossing (even repeats) or time their start to reach it
``GIVE_WAY_AFTER_S`` after the plan has cleared it; a red route's "may change" samples likewise
wait for an ego crossing on a foe link's green (``EgoCrossing``). Without it a car that waited
for the ego had samples that started at once, and the ego waited for it: a deadlock.

A vehicle or cyclist **pulling away** (slower than ``PULLING_AWAY_MAX_MPS`` and faster by
``PULLING_AWAY_GAIN_MPS`` than ``PULLING_AWAY_WINDOW_S`` ago: a queue starting at a green) keeps
its constant-speed top-1 sample; its other five go on accelerating from its speed along its
lane-graph routes (``PULLING_AWAY_ACCELS_MPS2`` in turn on a repeated route). Without it the
physics rule kept such a car at walking pace for 8 s: on 20 evaluation scenarios, 48 of the 67
conflict events ``p4p-norelation-plus`` missed were agents at 0.3-3 m/s (docs/predictors.md).

``p4p-plus`` is the ``p4p`` predictor (the learned relation predictor on top) with this
generator. ``p4p`` and ``p4p-norelation`` stay the paper's literal versions.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path as FilePath

import numpy as np

from p4p_sumo.kinematics import Path, join_routes_with_bezier
from p4p_sumo.predictors.base import Prediction, PredictionInput
from p4p_sumo.predictors.p4p import DEFAULT_RELATION_THRESHOLD, P4PPredictor
from p4p_sumo.predictors.physics import LANE_MATCH_DISTANCE_M, PARKED_SPEED_MPS, PhysicsPredictor, route_lane_paths, trajectories_along
from p4p_sumo.scenario import STEP_S, ObjectType, StateColumn, wrap_angle
from p4p_sumo.trajectory import HORIZON_STEPS, HORIZON_TIMES_S, NUM_SAMPLES, TRAJ_DIM, TrajColumn

#: Start-up acceleration of a waiting car: 1.5 m/s^2 is a typical comfortable urban start
#: (measured queue discharge is 1-2.5 m/s^2); it reaches 12 m/s after 8 s.
START_ACCEL_MPS2 = 1.5
#: Start delays (s) when an agent has fewer routes than samples: route j of n, delay k // n.
START_DELAY_STEP_S = 1.0
#: A stop sign in front: every start waits this long more (the stop itself).
STOP_SIGN_DELAY_S = 2.0
#: Farther than this from its lane's centre line, a standing car is parked (kerb, parking row).
ON_LANE_M = 1.0
#: Its lane meets a junction link within this distance ahead: it stands at a stop line.
STOP_LINE_REACH_M = 8.0
#: Another agent within this distance ahead on its path (and within ``QUEUE_LATERAL_M`` of it):
#: the standing car is in a queue.
QUEUE_GAP_M = 15.0
QUEUE_LATERAL_M = 1.5
#: Faster than this at any valid step of its history: it moved, so it has just stopped.
MOVED_SPEED_MPS = 1.0
#: A red light for the link: SUMO link states red, red-yellow (``u``) and traffic-light stop.
RED_STATES = frozenset("rRu")
#: Behind a red link a waiting agent may close up, its front stopping this far before the link.
RED_STOP_GAP_M = 1.0
#: A red light may turn green within the 8 s horizon (predictors see only its state now): on a
#: red route, every second repeat of the route (odd ``turn``) starts after one of these delays
#: instead of being held: the quartiles of a change time uniform over the horizon (2 s, 6 s),
#: chosen a priori, not fitted.
RED_CHANGE_DELAYS_S = (0.25 * HORIZON_TIMES_S[-1], 0.75 * HORIZON_TIMES_S[-1])
#: Giving way to the ego: a waiting agent whose junction link must give way to the ego's where
#: the ego's nominal plan crosses its route (``SumoLaneGraph.must_give_way``) holds its front this
#: far before the crossing on every second repeat of the route (even ``turn``); on the others it
#: times its start to reach the crossing ``GIVE_WAY_AFTER_S`` after the nominal plan has cleared
#: it: SUMO's junction model default (``jmTimegapMinor``, the time gap a minor-road driver keeps
#: behind a priority vehicle).
GIVE_WAY_STOP_GAP_M = 1.0
GIVE_WAY_AFTER_S = 1.0
#: The agent's route and the ego's nominal plan cross where their centre lines come within half
#: the two widths plus this slack.
CROSSING_SLACK_M = 0.3
#: The ego's junction link at the crossing: a lane matched within this of a nominal plan point.
EGO_LINK_MATCH_M = 1.5
#: Used when a lane has no speed limit (0) in the network (30 mph).
FALLBACK_LIMIT_MPS = 13.4
#: Start-up routes reach this far (the 8 s from rest at START_ACCEL_MPS2 is 48 m).
ROUTE_REACH_M = 0.5 * START_ACCEL_MPS2 * (HORIZON_TIMES_S[-1] ** 2) + 10.0


#: A vehicle or cyclist slower than this that has gained speed over the last
#: ``PULLING_AWAY_WINDOW_S`` by more than ``PULLING_AWAY_GAIN_MPS`` is pulling away (a queue
#: starting at a green, a car leaving a stop sign): the physics rule's constant speed would
#: keep it at walking pace for 8 s.
PULLING_AWAY_MAX_MPS = 3.0
PULLING_AWAY_WINDOW_S = 0.5
PULLING_AWAY_GAIN_MPS = 0.25
#: Accelerations of a pulling-away agent's samples on the same route, in turn (measured queue
#: discharge is 1-2.5 m/s^2): its samples differ in how briskly it goes, not in when.
PULLING_AWAY_ACCELS_MPS2 = (START_ACCEL_MPS2, 2.5, 1.0)


def start_up_profile(delay_s, limit_mps, length_m, speed0_mps=0.0,
                     accel_mps2=START_ACCEL_MPS2) -> tuple[np.ndarray, np.ndarray]:
    """``(s_m, speed_mps)`` per future step of an agent that waits ``delay_s``, then accelerates
    from ``speed0_mps`` (rest by default) at ``accel_mps2`` to ``limit_mps`` and holds it (an
    agent already at or over the limit holds its speed); it stops at the path's end. Floats give
    ``(H,)`` each; columns ``(n, 1)`` (broadcast) give ``(n, H)``, row i the profile of row i's
    values, to the bit (the same elementwise arithmetic): an agent's samples in one pass."""
    top = np.maximum(limit_mps, speed0_mps)
    moving_t = np.maximum(HORIZON_TIMES_S - delay_s, 0.0)  # np.clip's values (t - d is never -0.0), without its overhead
    t_up = (top - speed0_mps) / accel_mps2
    accel_t = np.minimum(moving_t, t_up)
    s = speed0_mps * accel_t + 0.5 * accel_mps2 * accel_t**2 + top * (moving_t - accel_t)
    v = np.where(moving_t > 0.0, speed0_mps + accel_mps2 * accel_t, np.where(np.asarray(delay_s) <= 0.0, speed0_mps, 0.0))
    at_end = s >= length_m
    return np.minimum(s, length_m), np.where(at_end, 0.0, v)


@dataclass(frozen=True)
class EgoCrossing:
    """The ego's nominal plan across a waiting agent's start-up path at a junction."""

    crossing_s_m: float  # along the agent's path, where the two first come close
    ego_clear_s: float  # when the nominal plan has left the crossing
    #: the agent's link must give way to the ego's (``SumoLaneGraph.must_give_way``)
    gives_way: bool
    #: the ego crosses on a signal that is not red now, on a link that is a foe of the agent's:
    #: the agent's red cannot turn green before the ego has cleared
    ego_on_green_foe: bool

    def go_after_s(self, limit_mps: float) -> float:
        """The start delay at which a start from rest (``START_ACCEL_MPS2`` up to ``limit_mps``)
        reaches the crossing ``GIVE_WAY_AFTER_S`` after the ego has cleared it: the driver who
        gives way times its start to the gap (a later start would leave the crossing unshown
        within the horizon, an earlier one meets the ego)."""
        limit_mps = max(limit_mps, 0.1)
        ramp_m = 0.5 * limit_mps**2 / START_ACCEL_MPS2
        if self.crossing_s_m <= ramp_m:
            travel_s = float(np.sqrt(2.0 * self.crossing_s_m / START_ACCEL_MPS2))
        else:
            travel_s = limit_mps / START_ACCEL_MPS2 + (self.crossing_s_m - ramp_m) / limit_mps
        return max(0.0, self.ego_clear_s + GIVE_WAY_AFTER_S - travel_s)


@dataclass(frozen=True)
class StartUpSamples:
    """An agent's K-1 start-up samples before they are driven: sample k runs along
    ``paths[path_of[k]]`` with the arc lengths ``s_m[k]`` and speeds ``speed_mps[k]`` (``(K-1,
    H)``), ``trajectory_along`` of them (``physics.trajectories_along`` drives a step's all at once)."""

    paths: list[Path]
    path_of: np.ndarray  # (K-1,) int
    s_m: np.ndarray  # (K-1, H)
    speed_mps: np.ndarray  # (K-1, H)


@dataclass(frozen=True)
class StartRoute:
    """One lane-graph route a standing agent may start along, as far as it follows from where
    the agent stands (not from the step's plan, signals or neighbours)."""

    straightness_rad: float  # its heading 20 m ahead against the agent's: the ranking
    last_lane_id: str  # the tie-break of the ranking
    path: Path
    link_lane: int | None  # the first junction link ahead on it
    link_ahead_m: float  # how far ahead that link begins (inf: none)
    limit_mps: float  # the start lane's speed limit
    route: list[int]
    own_link: int | None  # its first junction link (internal lane), or None (``_ego_crossing``)

    @cached_property
    def probe_s_m(self) -> np.ndarray:
        """The arc lengths, 0.5 m apart, at which ``_ego_crossing`` looks for the plan."""
        return np.arange(0.0, self.path.length_m + 1e-9, 0.5)

    @cached_property
    def probe_xy(self) -> np.ndarray:
        return self.path.xy_at(self.probe_s_m)

    @cached_property
    def probe_blocks(self) -> ReachBlocks:
        return ReachBlocks.of(self.probe_xy)

    @cached_property
    def vertex_bounds(self) -> tuple[list[float], list[float]]:
        """The bounding box (lo, hi), ``[x, y]`` each, of the path's vertices (``out_of_reach``)."""
        return self.path.points.min(axis=0).tolist(), self.path.points.max(axis=0).tolist()


@dataclass(frozen=True)
class StartPlace:
    """What a standing (or pulling-away) agent's position and heading alone decide of its
    start-up samples: its lane, its routes (``ranked``: straightest first, at most K-1), whether
    it stands in a junction or at a stop line. A pure function of the position, the heading and
    the lane graph, so it is made once for an agent that does not move between steps (most
    standing agents of a busy scene; their lane matching and route search were most of the
    start-up generator's time)."""

    ranked: list[StartRoute]
    first: StartRoute  # the first route in the lane graph's order (the queue test's)
    in_junction: bool
    at_stop_line: bool


#: Points per block in ``within_reach``'s broad phase.
_REACH_BLOCK = 8


@dataclass(frozen=True)
class ReachBlocks:
    """Points ``(P, 2)`` in blocks of ``_REACH_BLOCK`` consecutive ones (the last point repeated
    to fill the last block), with each block's bounding box: ``within_reach``'s broad phase,
    made once for points asked about many times (the step's plan, a standing agent's path)."""

    points: np.ndarray  # (P, 2)
    rows: np.ndarray  # (B, _REACH_BLOCK) int: the points of each block
    lo: np.ndarray  # (B, 2)
    hi: np.ndarray  # (B, 2)

    @classmethod
    def of(cls, points: np.ndarray) -> ReachBlocks:
        b = _REACH_BLOCK
        if len(points) == 0:
            empty = np.zeros((0, 2))
            return cls(points, np.zeros((0, b), dtype=np.int64), empty, empty)
        rows = np.minimum(np.arange(-(-len(points) // b) * b), len(points) - 1).reshape(-1, b)  # last row repeated
        return cls(points, rows, points[rows].min(axis=1), points[rows].max(axis=1))


def within_reach(points: np.ndarray, others: np.ndarray, reach_m: float) -> np.ndarray:
    """``(P, Q)`` bool: ``hypot`` of point ``points[i]`` minus ``others[j]`` (``(P, 2)``,
    ``(Q, 2)``) at most ``reach_m``. Distances are taken only between blocks of
    ``_REACH_BLOCK`` consecutive points whose bounding boxes come within reach (plus 1e-6 m) of
    each other: any other pair is farther apart on x or y alone, so False; the rest are the same
    ``hypot`` of the same differences (a path and a plan run side by side over a few blocks)."""
    return blocks_within_reach(ReachBlocks.of(points), ReachBlocks.of(others), reach_m)


def blocks_within_reach(p: ReachBlocks, q: ReachBlocks, reach_m: float) -> np.ndarray:
    """``within_reach(p.points, q.points, reach_m)`` from points already in blocks."""
    points, others = p.points, q.points
    num_p, num_q = len(points), len(others)
    near = np.zeros((num_p, num_q), dtype=bool)
    if num_p == 0 or num_q == 0:
        return near
    rows_p, lo_p, hi_p = p.rows, p.lo, p.hi
    rows_q, lo_q, hi_q = q.rows, q.lo, q.hi
    margin = reach_m + 1e-6
    meet = ((lo_p[:, None] - margin <= hi_q[None]) & (lo_q[None] - margin <= hi_p[:, None])).all(axis=-1)
    bp, bq = np.nonzero(meet)
    if bp.size:
        i, j = rows_p[bp][:, :, None], rows_q[bq][:, None, :]  # (n, b, 1), (n, 1, b)
        gap_x = points[i, 0] - others[j, 0]
        gap_y = points[i, 1] - others[j, 1]
        near[i, j] = np.hypot(gap_x, gap_y) <= reach_m
    return near


def out_of_reach(lo_v, hi_v, lo, hi, reach_m: float) -> bool:
    """Is the bounding box ``lo_v``, ``hi_v`` (``[x, y]`` each) of a path's vertices farther than
    ``reach_m`` (plus 1e-6 m) from the box ``lo``, ``hi`` on x or y? Then no point of the path
    (each between two vertices, up to rounding far below the slack) is within reach of any point
    in the box: ``within_reach`` of its points and the points in the box is all False. Four
    float comparisons (the same IEEE differences as numpy's on arrays, at a tenth of the cost:
    it is asked for every route of every waiting agent each step the ego moves)."""
    margin = reach_m + 1e-6
    return (lo_v[0] - margin > hi[0] or lo_v[1] - margin > hi[1]
            or lo[0] - margin > hi_v[0] or lo[1] - margin > hi_v[1])


def start_place(graph, xy: np.ndarray, heading: float, lane_matches: list) -> StartPlace | None:
    """The ``StartPlace`` of an agent standing at ``xy`` with ``heading`` (``lane_matches``: its
    ``graph.match`` within ``LANE_MATCH_DISTANCE_M``), or None when it is parked by where it
    stands: off the lane centre, or with no route to start along."""
    if not lane_matches or lane_matches[0].distance_m > ON_LANE_M:
        return None  # off the lane centre: parked
    best = lane_matches[0]
    routes = graph.routes_from(best.lane, best.s_m, ROUTE_REACH_M, max_routes=12)
    kept = route_lane_paths(graph, routes, best.s_m)
    paths = [lane_path for _, lane_path in kept]
    if best.distance_m > 0.2 or best.heading_error_rad > 0.05:  # off the lane centre: joined by a curve
        paths = join_routes_with_bezier(xy, heading, paths, [min(4.0, p.length_m) for p in paths])
    candidates = []
    for (route, _), path in zip(kept, paths):
        starts = graph.route_lane_starts(route, best.s_m)
        # The first junction link ahead on this route: its signal and stop sign decide.
        link = next((i for i, lane in enumerate(route) if graph.is_internal[lane] and starts[i] > 0.0), None)
        link_lane = route[link] if link is not None else None
        link_ahead_m = float(starts[link]) if link is not None else np.inf
        limit = float(graph.speed_limit_mps[best.lane]) or FALLBACK_LIMIT_MPS
        straightness = abs(wrap_angle(float(path.heading_at(np.array(min(20.0, path.length_m)))) - heading))
        own_link = next((lane for lane in route if graph.is_internal[lane]), None)
        candidates.append(StartRoute(straightness, graph.lane_ids[route[-1]], path, link_lane, link_ahead_m, limit, route,
                                     own_link))
    if not candidates:
        return None
    ranked = sorted(candidates, key=lambda c: (c.straightness_rad, c.last_lane_id))[: NUM_SAMPLES - 1]
    return StartPlace(ranked, candidates[0], bool(graph.is_internal[best.lane]),
                      any(c.link_ahead_m <= STOP_LINE_REACH_M for c in candidates))


@dataclass
class KeptStart:
    """A standing agent's start-up samples, kept for the next step: ``_start_up_samples`` of a
    waiting standing agent is a function of its ``place`` (its routes), ``key``
    (``_start_key``: the ego crossings of its routes, their signal states, its length) and
    nothing else, so while those are the same (an agent that stands where it stood, the ego's
    plan far away or still: half the standing agents' steps on the WOMD sample) the samples and
    their trajectories (``driven``, once made) are the same too."""

    place: StartPlace
    key: tuple
    started: StartUpSamples
    driven: np.ndarray | None = None  # (K-1, H, TRAJ_DIM)


def _start_key(graph, place: StartPlace, crossings: list, signals: dict[str, str], length_m: float) -> tuple:
    """What a standing agent's start-up samples depend on beyond its ``place``: each route's ego
    crossing (its floats as hex: bits, not values, so -0.0 is not 0.0) and the state its first
    junction link's signal shows, and the agent's length."""
    marks = []
    for candidate, crossing in zip(place.ranked, crossings):
        signal = graph.link_signal.get(candidate.link_lane) if candidate.link_lane is not None else None
        states = signals.get(signal[0], "") if signal is not None else ""
        marks.append((None if crossing is None else (crossing.crossing_s_m.hex(), crossing.ego_clear_s.hex(),
                                                     crossing.gives_way, crossing.ego_on_green_foe),
                      states[signal[1]] if signal is not None and signal[1] < len(states) else None))
    return tuple(marks), float(length_m).hex()


class StartUpPhysicsPredictor(PhysicsPredictor):
    """``p4p-norelation`` whose waiting (not parked) standing vehicles and cyclists may start."""

    name = "p4p-norelation-plus"

    def compute_predicted_trajectories(self, observation: PredictionInput) -> Prediction:
        idx = observation.predicted_indices
        if idx.size == 0:
            return super().compute_predicted_trajectories(observation)
        now = observation.history[idx, -1]
        speed = np.hypot(now[:, StateColumn.VX], now[:, StateColumn.VY])
        kinds = observation.object_types[idx]
        drivers = np.isin(kinds, (ObjectType.VEHICLE, ObjectType.CYCLIST))
        standing = (speed < PARKED_SPEED_MPS) & drivers
        pulling_away = ((speed >= PARKED_SPEED_MPS) & (speed < PULLING_AWAY_MAX_MPS) & drivers
                        & (speed - self._speed_before(observation, idx) > PULLING_AWAY_GAIN_MPS))
        if not (standing.any() or pulling_away.any()):
            return super().compute_predicted_trajectories(observation)
        rows = np.flatnonzero(standing | pulling_away)
        places = self._start_places(observation, idx[rows])
        # An agent pulling away from a place always gets start-up samples 1..K-1 (it is going,
        # so waiting): of its physics samples only the top-1 is kept, so only that one is driven.
        replaced = np.zeros(idx.size, dtype=bool)
        replaced[[row for row, place in zip(rows.tolist(), places) if place is not None and pulling_away[row]]] = True
        base = self._predicted(observation, top_only=replaced)
        signals = self._signal_states(observation.step)
        samples = base.samples  # made for this call: written in place (a copy was a tenth of a millisecond a step)
        self._plan_links: dict[int, int | None] | None = None  # plan step -> its junction link, as asked, this step
        self._plan_xy: np.ndarray | None = None  # the nominal plan's positions, this step
        self._plan_blocks: ReachBlocks | None = None  # the nominal plan's positions in blocks, this step
        self._crossings = self._crossings_this_step(observation, signals)
        started_rows, kept_of_rows, paths, path_of, s_m, speed_mps = [], [], [], [], [], []
        for row, place in zip(rows.tolist(), places):
            started = None if place is None else self._start_up_samples(
                observation, int(idx[row]), signals, float(speed[row]) if pulling_away[row] else 0.0, place)
            if started is None:
                continue
            kept = self._kept_starts.get(int(observation.agent_ids[idx[row]])) if not pulling_away[row] else None
            if kept is not None and kept.started is not started:
                kept = None
            if kept is not None and kept.driven is not None:  # the same samples as last step's: driven then
                samples[row, 1:] = kept.driven
                continue
            started_rows.append(row)
            kept_of_rows.append(kept)
            path_of.extend(k + len(paths) for k in started.path_of)
            paths.extend(started.paths)
            s_m.append(started.s_m)
            speed_mps.append(started.speed_mps)
        if started_rows:  # all agents' start-up samples driven along their paths at once
            driven = trajectories_along(paths, np.array(path_of), np.concatenate(s_m), np.concatenate(speed_mps))
            driven = driven.reshape(len(started_rows), NUM_SAMPLES - 1, HORIZON_STEPS, TRAJ_DIM)
            samples[started_rows, 1:] = driven
            for kept, rows_driven in zip(kept_of_rows, driven):
                if kept is not None:  # each row is its own samples' trajectory_along: the same bits alone
                    kept.driven = rows_driven.copy()  # its own: a view would keep the whole batch
        return Prediction(base.agent_ids, samples, base.probabilities)

    def initialize(self, context) -> None:
        super().initialize(context)
        #: agent id -> (its position and heading as bytes, its StartPlace or None): the last
        #: step's, reused while the agent stands bit for bit where it stood.
        self._places: dict[int, tuple[bytes, StartPlace | None]] = {}
        #: agent id -> its last start-up samples of a standing agent (``_start_up_samples``).
        self._kept_starts: dict[int, KeptStart] = {}
        self._last_plan_links = None
        self._last_crossings = None

    def _crossings_this_step(self, observation: PredictionInput, signals: dict[str, str]) -> dict:
        """The step's ``_ego_crossing`` answers, ``(id(route), agent width) -> (route, answer)``:
        the last step's where the ego's nominal plan, the ego's size and the signal states are
        that step's bit for bit (a stopped ego: 24 of 40 steps on the busy uturn4 scene), else a
        new, empty one. An answer is a function of those, the route (a standing agent's own,
        kept with its ``StartPlace`` while it stands where it stood) and the agent's width alone,
        so a kept answer is the one ``_ego_crossing`` would find again."""
        plan = observation.ego_nominal_plan
        if plan is None:
            return {}
        ego = observation.history[observation.ego_index, -1]
        key = (np.ascontiguousarray(plan).tobytes(), ego[[StateColumn.WIDTH, StateColumn.LENGTH]].tobytes(), dict(signals))
        last = getattr(self, "_last_crossings", None)
        if last is not None and last[0] == key:
            return last[1]
        self._last_crossings = (key, {})
        return self._last_crossings[1]

    def _start_places(self, observation: PredictionInput, agents: np.ndarray) -> list[StartPlace | None]:
        """``StartPlace`` (None: parked by where it stands) of each of ``agents`` (rows of the
        observation): the last step's where an agent's position and heading are that one's bit
        for bit, the rest from one batch of lane matches (GEOS calls)."""
        states = observation.history[agents, -1][:, [StateColumn.X, StateColumn.Y, StateColumn.HEADING]]
        cache = self.__dict__.setdefault("_places", {})
        ids = observation.agent_ids[agents].tolist()
        keys = [row.tobytes() for row in states]
        out: list = [None] * len(ids)
        missing = []
        for i, (agent_id, key) in enumerate(zip(ids, keys)):
            cached = cache.get(agent_id)
            if cached is not None and cached[0] == key:
                out[i] = cached[1]
            else:
                missing.append(i)
        if missing:
            graph = self.context.lane_graph
            matches = graph.match_many(states[missing, :2], states[missing, 2], max_distance_m=LANE_MATCH_DISTANCE_M)
            for i, lane_matches in zip(missing, matches):
                out[i] = start_place(graph, states[i, :2], float(states[i, 2]), lane_matches)
                cache[ids[i]] = (keys[i], out[i])
        return out

    @staticmethod
    def _speed_before(observation: PredictionInput, idx: np.ndarray) -> np.ndarray:
        """``(N,)`` speed ``PULLING_AWAY_WINDOW_S`` before now (inf where that step is not valid:
        no gain can be seen)."""
        back = -1 - int(round(PULLING_AWAY_WINDOW_S / STEP_S))
        then = observation.history[idx, back]
        speed = np.hypot(then[:, StateColumn.VX], then[:, StateColumn.VY])
        return np.where(observation.history_valid[idx, back], speed, np.inf)

    def _signal_states(self, step: int) -> dict[str, str]:
        lookup = self.context.signal_states
        return lookup(step) if lookup is not None else {}

    # -- is it waiting? ------------------------------------------------------------------------
    def _moved_in_history(self, observation: PredictionInput, a: int) -> bool:
        h, ok = observation.history[a], observation.history_valid[a]
        speeds = np.hypot(h[ok, StateColumn.VX], h[ok, StateColumn.VY])
        return bool(speeds.size and speeds.max() >= MOVED_SPEED_MPS)

    def _queued(self, observation: PredictionInput, a: int, path: Path) -> bool:
        """Another valid agent within ``QUEUE_GAP_M`` ahead on ``path`` (lateral within
        ``QUEUE_LATERAL_M`` of the path, so a car on the next lane is not a lead)."""
        others = np.flatnonzero(observation.history_valid[:, -1])
        others = others[others != a]
        if others.size == 0:
            return False
        xy = observation.history[others, -1][:, [StateColumn.X, StateColumn.Y]]
        own = observation.history[a, -1][[StateColumn.X, StateColumn.Y]]
        near = np.hypot(*(xy - own).T) <= QUEUE_GAP_M + 5.0
        if not near.any():
            return False
        s, lateral = path.project_many(xy[near])  # each near agent's ``path.project``, all at once
        return bool(((0.5 < s) & (s <= QUEUE_GAP_M) & (lateral <= QUEUE_LATERAL_M)).any())

    # -- the samples -----------------------------------------------------------------------------
    def _start_up_samples(self, observation: PredictionInput, a: int, signals: dict[str, str], speed0_mps: float,
                          place: StartPlace) -> StartUpSamples | None:
        """The K-1 start-up samples of a waiting agent (standing: ``speed0_mps``
        0) or of one pulling away at ``speed0_mps``, from its ``place`` (``start_place``), or
        None when it is parked (standing with nothing to wait for). A pulling-away agent is
        already going: no start delays (it still stops before a red link); its samples on one
        route differ in acceleration (``PULLING_AWAY_ACCELS_MPS2``)."""
        graph = self.context.lane_graph
        state = observation.history[a, -1]
        waiting = (speed0_mps > 0.0 or place.in_junction or place.at_stop_line or self._moved_in_history(observation, a)
                   or self._queued(observation, a, place.first.path))
        if not waiting:
            return None
        candidates = place.ranked
        # Each sample's start: its delay, speed limit, reach (how far it may go) and acceleration.
        delay_s, limit_mps, reach_of_m, accel_mps2 = np.empty((4, NUM_SAMPLES - 1, 1))
        length_m = float(state[StateColumn.LENGTH])
        width_m = float(state[StateColumn.WIDTH])
        # Where the ego's nominal plan crosses each route (a pulling-away agent is already going).
        crossings = [None if speed0_mps > 0.0 else self._ego_crossing(observation, c, signals, width_m)
                     for c in candidates]
        if speed0_mps <= 0.0:  # standing: the last step's samples where all they depend on is as it was
            agent_id = int(observation.agent_ids[a])
            key = _start_key(graph, place, crossings, signals, length_m)
            kept = self._kept_starts.get(agent_id)
            if kept is not None and kept.place is place and kept.key == key:
                return kept.started
        for k in range(NUM_SAMPLES - 1):
            candidate = candidates[k % len(candidates)]
            path, link_lane, link_ahead_m, limit = candidate.path, candidate.link_lane, candidate.link_ahead_m, candidate.limit_mps
            crossing = crossings[k % len(candidates)]
            turn = k // len(candidates)
            reach_m, delay = path.length_m, START_DELAY_STEP_S * turn
            if crossing is not None and crossing.gives_way:
                if turn % 2 == 0:  # it waits for the ego before the crossing ...
                    reach_m = min(reach_m, crossing.crossing_s_m - 0.5 * length_m - GIVE_WAY_STOP_GAP_M)
                else:  # ... or times its start to reach the crossing once the ego has passed
                    delay = max(delay, crossing.go_after_s(limit))
            if link_lane is not None:
                signal = graph.link_signal.get(link_lane)
                if signal is not None:
                    states = signals.get(signal[0], "")
                    if signal[1] < len(states) and states[signal[1]] in RED_STATES:
                        if turn % 2 == 0 or speed0_mps > 0.0:
                            # It may close up, but its front stops RED_STOP_GAP_M before the red link.
                            reach_m = min(reach_m, link_ahead_m - 0.5 * length_m - RED_STOP_GAP_M)
                        else:  # the light may change within the horizon ...
                            delay = RED_CHANGE_DELAYS_S[min(turn // 2, len(RED_CHANGE_DELAYS_S) - 1)]
                            if crossing is not None and crossing.ego_on_green_foe:
                                # ... but the ego, crossing on the green it has now, clears first
                                delay = max(delay, crossing.go_after_s(limit))
                if link_ahead_m <= STOP_LINE_REACH_M and link_lane in graph.stop_links:
                    delay += STOP_SIGN_DELAY_S
            limit_mps[k] = limit
            if speed0_mps > 0.0:  # already going: no start delay, its samples differ in acceleration
                delay_s[k], reach_of_m[k] = 0.0, max(reach_m, 0.0)
                accel_mps2[k] = PULLING_AWAY_ACCELS_MPS2[turn % len(PULLING_AWAY_ACCELS_MPS2)]
            else:
                delay_s[k], reach_of_m[k], accel_mps2[k] = delay, reach_m, START_ACCEL_MPS2
        # All samples' profiles in one pass; a standing sample with no way to go stays where it is.
        s_m, speed_mps = start_up_profile(delay_s, limit_mps, reach_of_m, speed0_mps, accel_mps2)
        if speed0_mps <= 0.0:
            stays = reach_of_m[:, 0] <= 0.0
            s_m[stays], speed_mps[stays] = 0.0, 0.0
        # Every candidate path has a length (its lane part at least 0.5 m): no heading to make up.
        started = StartUpSamples([c.path for c in candidates], np.arange(NUM_SAMPLES - 1) % len(candidates), s_m, speed_mps)
        if speed0_mps <= 0.0:
            self._kept_starts[agent_id] = KeptStart(place, key, started)
        return started

    def _ego_link_at(self, plan: np.ndarray, step: int) -> int | None:
        """The junction link the ego's nominal plan is on at ``step``, or the last one before it
        within 3 s (a crossing just past a junction, on the lane the link leads to), looked for
        every second step. A plan step's link is matched when first asked for, the steps of one
        question in one batch, and kept for the step (a busy scene has dozens of waiting agents,
        each with routes to check; the crossings they ask about lie on a few of the plan's 80
        steps). Each pose's link is its own (``junction_links_at`` matches each on its own), so
        matching only the asked ones gives the same links."""
        if getattr(self, "_plan_links", None) is None:
            poses = plan[:, [TrajColumn.X, TrajColumn.Y, TrajColumn.HEADING]]
            last = getattr(self, "_last_plan_links", None)  # a plan that holds still (a stopped ego): last step's links
            if last is not None and last[0] == poses.tobytes():
                self._plan_links = last[1]
            else:
                self._plan_links = {}
                self._last_plan_links = (poses.tobytes(), self._plan_links)
            self._plan_poses = poses
        steps = range(step, max(-1, step - 31), -2)
        links = self._plan_links
        wanted = [j for j in steps if j not in links]
        if wanted:
            poses = self._plan_poses[wanted]
            links.update(zip(wanted, self.context.lane_graph.junction_links_at(poses[:, :2], poses[:, 2], EGO_LINK_MATCH_M)))
        return next((links[j] for j in steps if links[j] is not None), None)

    def _ego_crossing(self, observation: PredictionInput, start: StartRoute,
                      signals: dict[str, str], width_m: float) -> EgoCrossing | None:
        """Where the ego's nominal plan crosses the agent's start-up path ``start.path`` (on
        ``start.route``) at a junction, and who goes first there by the junction's rules; None
        where the plan does not come within half the two widths (plus ``CROSSING_SLACK_M``) of
        the path, or the agent's route or the ego's plan passes no junction link
        (docs/predictors.md, "Giving way"). Kept for the step's answers (``_crossings_this_step``)."""
        memo = getattr(self, "_crossings", None)
        if memo is None:
            return self._ego_crossing_found(observation, start, signals, width_m)
        kept = memo.get((id(start), width_m))
        if kept is not None and kept[0] is start:
            return kept[1]
        crossing = self._ego_crossing_found(observation, start, signals, width_m)
        memo[(id(start), width_m)] = (start, crossing)  # the route kept with it: its id is not reused meanwhile
        return crossing

    def _ego_crossing_found(self, observation: PredictionInput, start: StartRoute, signals: dict[str, str],
                            width_m: float) -> EgoCrossing | None:
        """``_ego_crossing`` worked out."""
        plan = observation.ego_nominal_plan
        graph = self.context.lane_graph
        own_link = start.own_link
        if plan is None or own_link is None:
            return None
        ego = observation.history[observation.ego_index, -1]
        reach_m = 0.5 * (width_m + float(ego[StateColumn.WIDTH])) + CROSSING_SLACK_M
        if getattr(self, "_plan_xy", None) is None:
            self._plan_xy = plan[:, [TrajColumn.X, TrajColumn.Y]]
            self._plan_bounds = (self._plan_xy.min(axis=0).tolist(), self._plan_xy.max(axis=0).tolist())
        if out_of_reach(*start.vertex_bounds, *self._plan_bounds, reach_m):
            return None  # as within_reach's all-False answer below gives
        if getattr(self, "_plan_blocks", None) is None:
            self._plan_blocks = ReachBlocks.of(self._plan_xy)
        s = start.probe_s_m
        near = blocks_within_reach(start.probe_blocks, self._plan_blocks, reach_m)  # (path points, plan steps)
        on_path = near.any(axis=1)
        if not on_path.any():
            return None
        first = int(np.argmax(on_path))
        zone = s <= s[first] + 2.0 * reach_m + float(ego[StateColumn.LENGTH])
        steps_in_zone = np.flatnonzero(near[zone].any(axis=0))
        ego_link = self._ego_link_at(plan, int(steps_in_zone[0]))
        if ego_link is None:
            return None
        return EgoCrossing(
            crossing_s_m=float(s[first]), ego_clear_s=float(HORIZON_TIMES_S[steps_in_zone[-1]]),
            # the nominal plan stops for a red it can stop for: through the crossing, it is committed
            gives_way=graph.must_give_way(own_link, ego_link, signals, other_committed=True),
            ego_on_green_foe=(graph.is_signalised(ego_link) and not graph.is_red(ego_link, signals)
                              and graph.are_foes(own_link, ego_link)))


class P4PPlusPredictor(P4PPredictor):
    """``p4p`` (relation predictor on top) with the start-up generator."""

    name = "p4p-plus"

    def __init__(self, relation_weights: str | FilePath | None = None,
                 relation_threshold: float = DEFAULT_RELATION_THRESHOLD):
        super().__init__(relation_weights, relation_threshold)
        self.generator = StartUpPhysicsPredictor()
