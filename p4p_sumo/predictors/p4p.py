"""``p4p``: the physics-based samples, refined by the learned relation predictor (paper Sec. IV-B).

Per step:

1. Samples from the generator (``PhysicsPredictor``, i.e. ``p4p-norelation``).
2. Conflicts: agents with a sample whose boxes cross the ego's nominal plan in space
   (``geometry.trajectories_overlap_any_time``: a conflict is boxes that cross at any pair of
   times, docs/metrics.md). Without a nominal plan
   there is nothing to relate to and the samples are returned as they are.
3. Relation of each conflicting agent, P(agent yields to ego):
   * rule "ahead on the ego's path": the agent's box now overlaps the ego's nominal plan. No one
     passes through it, so the ego yields: P = 0;
   * rule "behind the ego on its lane": the agent is behind the ego (its centre more than half
     the ego's length behind the ego's centre, along the ego's heading), within
     ``SAME_LANE_LATERAL_M`` of its line and heading within ``SAME_LANE_HEADING_RAD``: it
     yields, P = 1 (without this, a follower predicted at constant speed would run into the ego
     from behind and make it brake);
   * otherwise the relation model (``p4p_sumo.relation``), all such agents of the step in one
     forward pass.
4. Refinement: an agent with P >= ``relation_threshold`` yields: each of its samples that
   conflicts is re-timed along its own path to stop ``YIELD_MARGIN_M`` before the point where it
   first enters the ego's path (``kinematics.stop_profile`` with ``AGENT_STOP``). If even
   firm braking cannot stop in time, the sample overshoots and the conflict stays (the ego then
   yields). Samples of agents that pass are unchanged, and the planner resolves them.

The threshold is the knob of the paper's Sec. IV-B-3: raising it means fewer agents are believed
to yield, so the ego yields more often (more conservative). ``yield_probability`` is set for
every conflicting agent (rules give 0 or 1) and NaN for the others.
"""

from __future__ import annotations

from pathlib import Path as FilePath

import numpy as np

from p4p_sumo.errors import InputError
from p4p_sumo.scenario import StateColumn
from p4p_sumo.geometry import (BoxTrajectories, any_time_first_steps_b, boxes_from_states, centre_bounds,
                               rows_whose_centres_may_meet, trajectories_overlap_any_time)
from p4p_sumo.kinematics import YIELD_MARGIN_M, AccelerationLimits, Path, stop_profiles
from p4p_sumo.predictors.base import Prediction, PredictionInput, Predictor, PredictorContext
from p4p_sumo.predictors.physics import PhysicsPredictor, trajectories_along
from p4p_sumo.models.scene_features import LaneMap
from p4p_sumo.sumo.road_levels import boxes_on_path_at_one_level, overlap_at_one_level, road_z_under_m
from p4p_sumo.trajectory import NUM_SAMPLES, TrajColumn, trajectory_boxes

DEFAULT_RELATION_THRESHOLD = 0.5
#: How a yielding agent is predicted to brake: hold speed, then a_dec = 2 m/s^2 (ordinary
#: braking); up to 4 m/s^2 when that is too late; stop points behind the agent: 4 m/s^2 at once.
AGENT_STOP = AccelerationLimits(accel_mps2=0.0, decel_mps2=2.0, emergency_decel_mps2=4.0, emergency_distance_m=0.0)
SAME_LANE_LATERAL_M = 1.8  # about half a lane width
SAME_LANE_HEADING_RAD = np.radians(30.0)
DEFAULT_LENGTH_M, DEFAULT_WIDTH_M = 4.5, 2.0

SOURCE_NONE, SOURCE_AHEAD, SOURCE_BEHIND, SOURCE_MODEL = "none", "rule-ahead", "rule-behind", "model"


def _sizes(history_now: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    length = history_now[..., StateColumn.LENGTH]
    width = history_now[..., StateColumn.WIDTH]
    return np.where(length > 0, length, DEFAULT_LENGTH_M), np.where(width > 0, width, DEFAULT_WIDTH_M)


def retime_to_stop(sample: np.ndarray, start_xy: np.ndarray, cross_step: int, speed_mps: float,
                   margin_m: float = YIELD_MARGIN_M, limits: AccelerationLimits = AGENT_STOP) -> np.ndarray:
    """``sample`` ``(H, TRAJ_DIM)`` slowed down along its own path to stop ``margin_m`` before
    its position at ``cross_step`` (the step it first enters the ego's path)."""
    return retime_all_to_stop(sample[None], np.asarray(start_xy)[None], [cross_step], [speed_mps], margin_m, limits)[0]


def retime_all_to_stop(samples: np.ndarray, start_xy: np.ndarray, cross_steps, speeds_mps,
                       margin_m: float = YIELD_MARGIN_M, limits: AccelerationLimits = AGENT_STOP) -> np.ndarray:
    """``retime_to_stop`` of each of ``samples`` ``(n, H, TRAJ_DIM)`` (from ``start_xy`` ``(n, 2)``,
    first entering the ego's path at ``cross_steps[i]``, at ``speeds_mps[i]``): the paths'
    segments, their stop profiles (``kinematics.stop_profiles``) and the new trajectories along
    them (``physics.trajectories_along``) each in one pass for all of them."""
    out = np.array(samples, dtype=np.float64)
    num, horizon = out.shape[:2]
    if num == 0:
        return out
    points = np.empty((num, horizon + 1, 2))
    points[:, 0] = start_xy
    points[:, 1:] = out[..., [TrajColumn.X, TrajColumn.Y]]
    step = points[:, 1:] - points[:, :-1]
    segment_m = np.hypot(step[..., 0], step[..., 1])  # (n, H): Path.from_points' segments
    arc_m = np.cumsum(segment_m, axis=1)  # its arc lengths, where no segment is dropped
    # Each to the segment into its cross step (one contiguous row slice each: the same sum).
    cross_s = np.array([segment_m[n, : int(cross_steps[n]) + 1].sum() for n in range(num)])
    no_limits = np.zeros(horizon + 1)
    paths, rows = [], []
    for n in range(num):
        if (segment_m[n] <= 1e-6).any():  # a standing part: Path.from_points drops its points
            path = Path.from_points(points[n], 0.0)
        else:
            path = Path(points[n], np.r_[0.0, arc_m[n]], no_limits)
        if path.length_m < 1e-3:
            continue  # the sample as it is
        paths.append(path)
        rows.append(n)
    if not rows:
        return out
    rows = np.array(rows)
    s, v = stop_profiles(np.asarray(speeds_mps, dtype=np.float64)[rows], cross_s[rows] - margin_m, limits,
                         steps=horizon, brake_as_needed=True)
    moved = trajectories_along(paths, np.arange(len(paths)), s, v, wrap_heading=False)
    # Until it moves, the agent keeps the sample's own heading: the re-timed path starts at the
    # agent, and where the sample runs along its lane centre a little beside it, the first
    # segment is the sideways step onto the centre; a sample that stands (a start-up sample
    # giving way, re-timed to stop where it is) took that heading, 90 deg across its lane.
    moved[..., TrajColumn.HEADING] = np.where(s <= 1e-9, out[rows, :1, TrajColumn.HEADING], moved[..., TrajColumn.HEADING])
    out[rows] = moved
    return out


def _distinct_samples(samples: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The samples ``(N, K, H, TRAJ_DIM)`` worth testing: every sample of an agent, or only the
    first where all of its samples are that one bit for bit (a parked agent). Returns the tested
    ``(agent, sample)`` indices ``(M,)`` each, and for every ``(N, K)`` sample the index of the
    tested one it is (itself, or its agent's first)."""
    n, k = samples.shape[:2]
    repeated = np.ones(n, dtype=bool)
    if k > 1:  # the last steps first: most moving agents' samples part by then
        last = samples[:, 1:, -1] == samples[:, :1, -1]  # (N, K-1, TRAJ_DIM)
        repeated = last.all(axis=(1, 2))
        maybe = np.flatnonzero(repeated)
        repeated[maybe] = (samples[maybe, 1:] == samples[maybe, :1]).all(axis=(1, 2, 3))
    count = np.where(repeated, 1, k)
    first = np.cumsum(count) - count  # index of each agent's first tested sample
    agent = np.repeat(np.arange(n), count)
    sample = np.arange(agent.size) - first[agent]
    tested_of = first[:, None] + np.where(repeated[:, None], 0, np.arange(k)[None, :])
    return agent, sample, tested_of


class P4PPredictor(Predictor):
    name = "p4p"
    has_relation = True

    def __init__(self, relation_weights: str | FilePath | None = None,
                 relation_threshold: float = DEFAULT_RELATION_THRESHOLD):
        threshold = float(relation_threshold)
        if not 0.0 <= threshold <= 1.0:
            raise InputError(f"--relation-threshold {relation_threshold}: must lie in [0, 1]")
        self.relation_weights = relation_weights
        self.relation_threshold = threshold
        # Load now, so a bad weights file fails before a run starts (torch is imported here
        # only: the other predictors do not need it).
        from p4p_sumo.relation.model import RelationPredictor

        self.relation = RelationPredictor.load(relation_weights)
        self.generator = PhysicsPredictor()
        self.lane_map: LaneMap | None = None
        #: Per step: agent id -> how its relation was decided (SOURCE_*), for logs and tests.
        self.last_sources: dict[int, str] = {}

    def initialize(self, context: PredictorContext) -> None:
        super().initialize(context)
        self.generator.initialize(context)
        if context.lane_graph is not None:
            self.lane_map = self.relation.lane_map_from_sumo(context.lane_graph)
        else:
            self.lane_map = LaneMap.from_polylines([], self.relation.feature_config)

    @staticmethod
    def _samples_crossing_plan(plan_boxes: np.ndarray, samples: np.ndarray, lengths_m: np.ndarray, widths_m: np.ndarray,
                               levels, plan_road_z_m: float, road_z_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(overlap, first_step_b)`` ``(M,)`` each of the any-time test (at one road level) of the
        plan ``(H, 5)`` against each of ``samples`` ``(M, H, TRAJ_DIM)`` (boxes of the given sizes,
        from the road ``road_z_m`` under each), -1 where none. Only the samples whose centres,
        widened by their box's half-diagonal, come near the plan's bounding box at all
        (``geometry.rows_that_may_meet``, the test's own first broad phase) are made boxes and
        tested: the same answers to the bit, without the per-sample set-up for the far ones (most
        of a busy scene's). On a map of one road level only each near sample's first step touching
        the plan is searched (``geometry.any_time_first_steps_b``: the test's ``first_step_b``,
        ``overlap`` where it is found, without the ``touched_*`` nobody reads here)."""
        overlap = np.zeros(samples.shape[0], dtype=bool)
        first_step_b = np.full(samples.shape[0], -1, dtype=np.int64)
        radius = 0.5 * np.sqrt(lengths_m**2 + widths_m**2)  # the test's own half-diagonal
        x = np.ascontiguousarray(samples[..., TrajColumn.X])
        y = np.ascontiguousarray(samples[..., TrajColumn.Y])
        bounds = centre_bounds(x, y)  # (M, 4): the broad phase's and the near boxes' bounding boxes
        near = np.flatnonzero(rows_whose_centres_may_meet(plan_boxes, bounds, radius))
        if near.size:
            # A sample's boxes keep its agent's size: prepared from the bounds already made
            # (``BoxTrajectories.of_one_size``, ``prepare``'s bits) instead of by the test.
            boxes = BoxTrajectories.of_one_size(trajectory_boxes(samples[near], lengths_m[near], widths_m[near]),
                                                bounds[near])
            if levels is None:  # one road level: the test's first touching sample steps alone
                first_step_b[near] = any_time_first_steps_b(plan_boxes, boxes)
                overlap[near] = first_step_b[near] >= 0
            else:
                tested = overlap_at_one_level(levels, trajectories_overlap_any_time, plan_boxes, boxes,
                                              plan_road_z_m, road_z_m[near])
                overlap[near], first_step_b[near] = tested.overlap, tested.first_step_b
        return overlap, first_step_b

    def compute_predicted_trajectories(self, observation: PredictionInput) -> Prediction:
        base = self.generator.compute_predicted_trajectories(observation)
        self.last_sources = {}
        plan = observation.ego_nominal_plan
        n = base.agent_ids.shape[0]
        if plan is None or n == 0:
            return base
        obs = observation
        ego = obs.ego_index
        rows = obs.predicted_indices  # aligned with base.agent_ids (the generator's order)
        ego_now = obs.history[ego, -1]
        ego_len, ego_wid = _sizes(ego_now)
        lengths, widths = _sizes(obs.history[rows, -1])
        plan_boxes = trajectory_boxes(plan, ego_len, ego_wid)  # (H, 5)
        # On a map with two road levels, samples on the other level than the plan do not cross it.
        levels = getattr(getattr(self, "context", None), "road_levels", None)
        road_z = road_z_under_m(obs.history[:, -1]) if levels is not None else np.full(obs.history.shape[0], np.nan)
        # Each distinct sample is tested once: a parked agent's samples are one trajectory
        # repeated (a third to a half of a busy scene's agents), and the test answers each
        # (plan, sample) pair on its own, so the copies take the answer of the first.
        tested_agent, tested_sample, tested_of = _distinct_samples(base.samples)
        overlap, first_step_b = self._samples_crossing_plan(
            plan_boxes, base.samples[tested_agent, tested_sample], lengths[tested_agent], widths[tested_agent],
            levels, road_z[ego], road_z[rows][tested_agent])
        overlap, first_step_b = overlap[tested_of], first_step_b[tested_of]  # (N, K) each
        conflicting = np.flatnonzero(overlap.any(axis=1))
        p_yield = np.full(n, np.nan)
        if conflicting.size == 0:
            return Prediction(base.agent_ids, base.samples, base.probabilities, p_yield, yield_threshold=self.relation_threshold)

        # Rule: the agent's box now on the ego's path ahead -> the ego yields.
        ahead = boxes_on_path_at_one_level(levels, plan_boxes, boxes_from_states(obs.history[rows[conflicting], -1]),
                                           road_z[ego], road_z[rows[conflicting]])
        # Rule: behind the ego, on its lane, heading its way -> the agent yields.
        rel = obs.history[rows[conflicting], -1][:, [StateColumn.X, StateColumn.Y]] - ego_now[[StateColumn.X, StateColumn.Y]]
        h = float(ego_now[StateColumn.HEADING])
        along = rel @ np.array([np.cos(h), np.sin(h)])
        across = rel @ np.array([-np.sin(h), np.cos(h)])
        dheading = np.angle(np.exp(1j * (obs.history[rows[conflicting], -1, StateColumn.HEADING] - h)))
        behind = (~ahead & (along < -0.5 * ego_len) & (np.abs(across) < SAME_LANE_LATERAL_M)
                  & (np.abs(dheading) < SAME_LANE_HEADING_RAD))
        p = np.where(ahead, 0.0, np.where(behind, 1.0, np.nan))
        ask = np.flatnonzero(~ahead & ~behind)
        if ask.size:
            p[ask] = self.relation.predict_yield_probability(
                obs.history, obs.history_valid, obs.object_types, np.full(ask.size, ego), rows[conflicting[ask]],
                self.lane_map,
            )
        p_yield[conflicting] = p
        for c, src in zip(conflicting, np.where(ahead, SOURCE_AHEAD, np.where(behind, SOURCE_BEHIND, SOURCE_MODEL))):
            self.last_sources[int(base.agent_ids[c])] = str(src)

        # The generator's samples are made for this call (``PhysicsPredictor._predicted``, also
        # under the start-up generator): re-timed in place (the copy was a fifth of a millisecond
        # a step on a busy scene); the re-timing reads its samples out (a gather) before the write.
        samples = base.samples
        yields = np.zeros(n, dtype=bool)
        yields[conflicting[p >= self.relation_threshold]] = True
        i, k = np.nonzero(overlap & yields[:, None])
        if i.size:
            samples[i, k] = retime_all_to_stop(
                base.samples[i, k], obs.history[rows[i], -1][:, [StateColumn.X, StateColumn.Y]], first_step_b[i, k],
                base.samples[i, k, 0, TrajColumn.SPEED])  # each sample's own (variant) speed
        assert samples.shape[1] == NUM_SAMPLES
        return Prediction(base.agent_ids, samples, base.probabilities, p_yield, declared_conflicts=overlap,
                          yield_threshold=self.relation_threshold)
