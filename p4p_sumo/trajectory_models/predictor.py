"""The run-time ``Predictor`` of TNT and DenseTNT (``--predictor tnt`` / ``densetnt``).

Per closed-loop step: every agent the run scores (``observation.scored_indices``: those its
relevance rule admits, ``evaluation.relevance``; by default every agent to predict) gets its
agent-centric scene and candidates (``features``), all of them go through the network in one
batch (one forward pass per step), and the 6 selected trajectories become world-frame samples
(``decoding.samples_in_world``), ranked, with probabilities from the model's ranking weights
(TNT: softmax of the trajectory scores; DenseTNT: the goal-set hit masses). The map is the SUMO
lane graph (``LaneMap.from_sumo_lane_graph``), built once per run, as the relation predictor
does. The lane slots and lane candidates of agents that have not moved since the last step
are kept from it (``features.FrameMemo``: the same values, without measuring the whole map
again), and so are the encoder's subgraph features of the polylines fed at the last step
(``models.polyline_memo.PolylineMemo``, keyed by the polylines' bytes: a standing agent's lanes
and standing neighbours recur bit for bit; the same bits, the subgraph runs on the new ones).

The other agents to predict (outside the rule, or beyond ``range_m`` when it is set: it bounds
the cost per step on crowded scenes) get Constant Velocity samples, so the planner still sees
them, marked ``Prediction.fallback``: they are not the model's predictions, and the result
counts those the run scores and leaves them out of this predictor's scores.

Torch runs with one thread during inference (the relation predictor's finding: one step's batch
is latency-bound and a second thread on the shared 2-core machine only slows it), inside
``process.torch_inference`` (subnormal activations flushed to zero).

A crowded step goes through the network in passes of ``AGENTS_PER_PASS`` agents
(``forward_passes``), so the memory a step takes stops growing with the agents: the network's
intermediates hold one 64-float row per vector or candidate, 5-8 MB each for a 98-agent step,
and in one pass a busy run's peak was 450-456 MB against 397-404 MB in passes of 32 (README
Benchmarks; issue 19 keeps a batch worker under 500 MiB, and real WOMD steps predict up to 128
agents). The time is the same. Every operation of the networks is per agent, so the passes give
the same values, and bit for bit the same because MKL's matrix products compute a row the same
way whatever else is in the product, as long as it is not in the product's last, partial block
of rows: every pass but the last holds a multiple of 32 agents (so a multiple of 32 rows in every
layer), the last pass's partial block is the whole batch's, and no pass is small (below about ten
rows MKL takes another path). ``tests/test_learned_passes.py`` checks the property for every
layer of the shipped nets, and the predictions.
"""

from __future__ import annotations

import numpy as np

from p4p_sumo.errors import InputError
from p4p_sumo.models.scene_features import LaneMap
from p4p_sumo.scenario import StateColumn
from p4p_sumo.trajectory import HORIZON_STEPS, NUM_SAMPLES
from p4p_sumo.predictors.base import Prediction, PredictionInput, Predictor, PredictorContext
from p4p_sumo.predictors.constant_velocity import ConstantVelocityPredictor
from p4p_sumo.trajectory_models.features import CandidateMap, FrameMemo, build_agent_batch

# torch, the networks and the decoding are imported when a predictor is built: importing the
# predictor registry (every CLI command does) must stay cheap.

#: None: the model predicts every agent the run's relevance rule admits.
DEFAULT_RANGE_M: float | None = None

#: Agents per forward pass on crowded steps (module docstring).
AGENTS_PER_PASS = 32


def forward_passes(num_agents: int, agents_per_pass: int = AGENTS_PER_PASS) -> list[slice]:
    """Consecutive slices of ``num_agents`` rows: ``agents_per_pass`` each, the last one taking
    the rest (``agents_per_pass`` to twice that less one); one slice below 2 x ``agents_per_pass``."""
    passes = max(1, num_agents // agents_per_pass)
    last = (passes - 1) * agents_per_pass
    return [slice(i * agents_per_pass, (i + 1) * agents_per_pass) for i in range(passes - 1)] + [slice(last, num_agents)]


class LearnedTrajectoryPredictor(Predictor):
    """Base of ``TNTPredictor`` and ``DenseTNTPredictor``; subclasses set ``name`` (= model kind).

    Options: ``weights`` (a weights file; default the shipped ``p4p_sumo/models/weights/<name>.pt``),
    ``range_m`` (None: every agent to predict is predicted by the model; a distance: only agents
    this close to the ego, the others are Constant Velocity fallbacks), ``device``,
    ``num_threads`` (torch threads during inference; None leaves torch's setting).
    """

    name = "unnamed-learned"
    DEFAULT_NUM_THREADS = 1

    def __init__(self, weights: str | None = None, range_m: float | None = DEFAULT_RANGE_M, device: str = "cpu",
                 num_threads: int | None = DEFAULT_NUM_THREADS):
        if range_m is not None and not range_m > 0:
            raise InputError(f"--predictor {self.name}: range_m {range_m} must be positive")
        from p4p_sumo.process.malloc_tuning import keep_freed_memory
        from p4p_sumo.trajectory_models.weights import load_weights

        keep_freed_memory()  # per-step tensors reuse heap pages (a third of the step otherwise)
        self.net, self.meta = load_weights(self.name, weights)
        self.net = self.net.to(device)
        self.device = device
        self.range_m = None if range_m is None else float(range_m)
        self.num_threads = num_threads
        self._fallback = ConstantVelocityPredictor()
        self._lane_map: LaneMap | None = None
        self._candidate_map: CandidateMap | None = None
        self._frame_memo = FrameMemo()
        self._polyline_memo = None  # a models.polyline_memo.PolylineMemo, made with the map (set_lane_map)

    @property
    def features(self):
        return self.net.config.features

    def initialize(self, context: PredictorContext) -> None:
        super().initialize(context)
        self.set_lane_map(LaneMap.from_sumo_lane_graph(context.lane_graph, self.features.scene_config()))

    def set_lane_map(self, lane_map: LaneMap) -> None:
        """The map to predict on (``initialize`` builds it from the SUMO lane graph; a caller with
        a WOMD road map may pass ``LaneMap.from_road_map(...)`` instead)."""
        self._lane_map = lane_map
        self._candidate_map = CandidateMap.from_lane_map(lane_map, self.features.lane_candidate_spacing_m)
        self._frame_memo = FrameMemo()  # its kept rows are this map's
        from p4p_sumo.models.polyline_memo import PolylineMemo

        self._polyline_memo = PolylineMemo() if self.device == "cpu" else None  # ... and its polylines

    def compute_predicted_trajectories(self, observation: PredictionInput) -> Prediction:
        if self._lane_map is None:
            raise RuntimeError(f"{self.name}: initialize() was not called")
        idx = observation.predicted_indices  # the rows of the prediction
        near = np.isin(idx, observation.scored_indices)
        if self.range_m is not None and observation.history_valid[observation.ego_index, -1]:
            now_xy = observation.history[idx, -1][:, [StateColumn.X, StateColumn.Y]]
            ego_xy = observation.history[observation.ego_index, -1, [StateColumn.X, StateColumn.Y]]
            near &= np.hypot(*(now_xy - ego_xy).T) <= self.range_m
        if not near.any():
            prediction = self._fallback.compute_predicted_trajectories(observation)
            return Prediction(prediction.agent_ids, prediction.samples, prediction.probabilities, fallback=~near)
        from p4p_sumo.process.torch_inference import torch_inference
        from p4p_sumo.trajectory_models.decoding import ranked_probabilities, samples_in_world

        rows = idx[near]
        batch = build_agent_batch(observation.history, observation.history_valid, observation.object_types, rows,
                                  self._lane_map, self._candidate_map, self.features, self._frame_memo)
        tensors = batch.tensors(self.device)
        local = np.empty((rows.size, NUM_SAMPLES, HORIZON_STEPS, 2))
        weights = np.empty((rows.size, NUM_SAMPLES))
        memo = self._polyline_memo
        if memo is not None:
            memo.begin_step()
        with torch_inference(self.num_threads):
            for part in forward_passes(rows.size):
                trajectories, scores = self.net.predict(*(t[part] for t in tensors), memo=memo)
                local[part] = (trajectories * self.net.scale_m).double().cpu().numpy()
                weights[part] = scores.double().cpu().numpy()
        model_samples = samples_in_world(local, batch.origin_xy, batch.heading_rad)
        model_probabilities = ranked_probabilities(weights)
        if near.all():  # the usual case: every row the model's, its arrays are the prediction's (no copy)
            return Prediction(observation.agent_ids[idx].copy(), model_samples, model_probabilities, fallback=~near)
        # The Constant Velocity prediction's arrays are its own: the model's rows go into them.
        prediction = self._fallback.compute_predicted_trajectories(observation)
        prediction.samples[near] = model_samples
        prediction.probabilities[near] = model_probabilities
        return Prediction(prediction.agent_ids, prediction.samples, prediction.probabilities, fallback=~near)
