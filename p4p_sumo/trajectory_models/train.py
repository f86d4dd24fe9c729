"""Training TNT / DenseTNT on logged scenarios (``p4p-sumo train tnt|densetnt``).

Examples: at each anchor step ``t`` (default 10, WOMD's "now"; a step needs 10 steps of history
and 80 of future inside the scenario), every agent valid at ``t`` and at ``t + 80`` is one
example: its agent-centric scene and candidates (``features``) and its logged future in its own
frame (steps in between may be missing; they are left out of the loss and the metrics).

Split: by scenario with the rule every model uses (``models.training.validation_split``,
``crc32`` of the id), so the same scenarios validate for every model and adding data does not
reshuffle; with too few scenarios for the fraction, the first one validates. Validation (and the optional ``--test-data`` set, all of whose scenarios are held
out) scores every example agent except the SDC (in the closed loop the ego is not predicted)
with the full inference path (6 selected samples) and, with the same metric code
(``metrics``), the Constant Velocity predictor (``predictors.constant_velocity``) on the same
agents.

Batches of agents, the learning rate decaying per epoch, gradients clipped at norm 5; the loop
(seeded order, Adam, checkpoint and ``--resume``) is ``p4p_sumo.models.training``'s. Outputs next
to ``--out``: the weights of the epoch with the best validation minADE, the checkpoint
``<out>.ckpt`` after the last finished epoch (``--resume``), and ``<out-stem>.metrics.json``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from p4p_sumo.models.scene_features import LaneMap
from p4p_sumo.models.training import (
    EpochOutcome,
    ModelTraining,
    SplitDataset,
    TrainingError,
    TrainResult,
    split_by_scenario,
    train_model,
)
from p4p_sumo.predictors.base import PredictionInput
from p4p_sumo.predictors.constant_velocity import ConstantVelocityPredictor
from p4p_sumo.scenario import ObjectType, Scenario
from p4p_sumo.trajectory import HISTORY_STEPS, HORIZON_STEPS, TrajColumn
from p4p_sumo.trajectory_models.features import (
    AgentScene,
    CandidateMap,
    build_agent_scenes,
    collate_agents,
    future_in_agent_frame,
    to_agent_frame,
)
from p4p_sumo.trajectory_models.metrics import per_agent_errors, summarise
from p4p_sumo.trajectory_models.weights import MODEL_KINDS, load_weights, save_weights

CHECKPOINT_FORMAT = "p4p-sumo-trajectory-checkpoint-v1"


@dataclass(frozen=True)
class TrainConfig:
    kind: str = "tnt"
    epochs: int = 10
    batch_size: int = 32  # agents per batch
    learning_rate: float = 1e-3
    lr_decay_per_epoch: float = 0.9  # lr of epoch e = learning_rate * decay**e (resumable as is)
    weight_decay: float = 1e-4
    val_fraction: float = 0.2
    seed: int = 0
    anchor_steps: tuple[int, ...] = (10,)
    model: object = None  # TNTConfig / DenseTNTConfig; None = the kind's defaults

    def __post_init__(self):
        if self.kind not in MODEL_KINDS:
            raise TrainingError(f"unknown model {self.kind!r} (known: {', '.join(MODEL_KINDS)})")
        if self.model is None:
            object.__setattr__(self, "model", MODEL_KINDS[self.kind].config_type())

    def validate(self) -> None:
        if self.epochs < 1 or self.batch_size < 2:
            raise TrainingError(f"--epochs {self.epochs} / batch size {self.batch_size}: need at least 1 epoch and 2 agents a batch")
        if not 0.0 < self.val_fraction < 1.0:
            raise TrainingError(f"validation fraction {self.val_fraction}: must lie in (0, 1)")
        if self.learning_rate <= 0 or not 0 < self.lr_decay_per_epoch <= 1:
            raise TrainingError("learning rate must be positive and its decay per epoch in (0, 1]")
        try:
            self.model.validate()
        except ValueError as exc:
            raise TrainingError(str(exc)) from None

    def to_dict(self) -> dict:
        d = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        d["anchor_steps"] = list(self.anchor_steps)
        d["model"] = self.model.to_dict()
        return d


# --------------------------------------------------------------------------------------------
# Examples
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Example:
    """One agent at one anchor step. ``cv_xy`` (``(6, 80, 2)``, agent frame) is the Constant
    Velocity prediction, kept for scored agents (not the SDC) so baselines use the same agents."""

    scenario_id: str
    scene: AgentScene
    future_xy: np.ndarray  # (80, 2) float32, agent frame, metres
    future_valid: np.ndarray  # (80,) bool, last step True
    object_type: int
    is_sdc: bool
    cv_xy: np.ndarray | None


def usable_anchors(scenario: Scenario, anchors: Iterable[int]) -> list[int]:
    return [t for t in anchors if HISTORY_STEPS - 1 <= t and t + HORIZON_STEPS < scenario.num_steps]


def scenario_examples(scenario: Scenario, config: TrainConfig) -> list[Example]:
    features = config.model.features
    lane_map = LaneMap.from_road_map(scenario.road_map, features.scene_config())
    candidate_map = CandidateMap.from_lane_map(lane_map, features.lane_candidate_spacing_m)
    tracks = scenario.tracks
    cv = ConstantVelocityPredictor()
    out = []
    for t in usable_anchors(scenario, config.anchor_steps):
        rows = np.flatnonzero(tracks.valid[:, t] & tracks.valid[:, t + HORIZON_STEPS])
        if rows.size == 0:
            continue
        window = slice(t - HISTORY_STEPS + 1, t + 1)
        history, valid = tracks.states[:, window], tracks.valid[:, window]
        scenes = build_agent_scenes(history, valid, tracks.object_types, rows, lane_map, candidate_map, features)
        future = slice(t + 1, t + 1 + HORIZON_STEPS)
        origin = np.stack([s.origin_xy for s in scenes])
        heading = np.array([s.heading_rad for s in scenes])
        fut_valid = tracks.valid[rows, future]
        fut_xy = future_in_agent_frame(tracks.states[rows, future], fut_valid, origin, heading)
        obs = PredictionInput(t, tracks.ids, tracks.object_types, history, valid, scenario.sdc_track_index)
        cv_pred = cv.compute_predicted_trajectories(obs)
        cv_row = {int(a): i for i, a in enumerate(cv_pred.agent_ids.tolist())}
        for i, row in enumerate(rows.tolist()):
            is_sdc = row == scenario.sdc_track_index
            cv_xy = None
            if not is_sdc and int(tracks.ids[row]) in cv_row:
                world = cv_pred.samples[cv_row[int(tracks.ids[row])]][..., [TrajColumn.X, TrajColumn.Y]]
                cv_xy = to_agent_frame(world.reshape(1, -1, 2), origin[i : i + 1], heading[i : i + 1]).reshape(world.shape)
            out.append(Example(scenario.scenario_id, scenes[i], fut_xy[i], fut_valid[i].copy(),
                               int(tracks.object_types[row]), is_sdc, cv_xy))
    return out


@dataclass
class Dataset(SplitDataset):
    train: list[Example]
    val: list[Example]

    @staticmethod
    def counts(examples: list[Example]) -> dict:
        types = np.array([e.object_type for e in examples], dtype=np.int64)
        return {"agents": len(examples), "scored_agents": sum(e.cv_xy is not None for e in examples),
                **{ObjectType(k).name.lower(): int((types == k).sum()) for k in
                   (ObjectType.VEHICLE, ObjectType.PEDESTRIAN, ObjectType.CYCLIST)}}


def build_dataset(scenarios: Iterable[Scenario], config: TrainConfig,
                  on_scenario: Callable[[Scenario], None] | None = None, hold_out_all: bool = False) -> Dataset:
    """Examples of every scenario, split by scenario id (``hold_out_all``: every scenario
    validates, for a test set)."""
    dataset = split_by_scenario(scenarios, lambda s: scenario_examples(s, config), config.val_fraction, Dataset,
                                on_scenario=on_scenario, hold_out_all=hold_out_all)
    if not hold_out_all and not dataset.train:
        n = len(dataset.train_scenarios) + len(dataset.val_scenarios)
        raise TrainingError(f"no training agents in {n} scenario(s): no agent is seen for 8 s after step 10")
    return dataset


# --------------------------------------------------------------------------------------------
# Batches, evaluation
# --------------------------------------------------------------------------------------------


def batch_inputs(examples: list[Example], scale_m: float, device) -> tuple[tuple, torch.Tensor, torch.Tensor]:
    batch = collate_agents([e.scene for e in examples], scale_m)
    future = torch.from_numpy(np.stack([e.future_xy for e in examples]) / np.float32(scale_m)).to(device)
    valid = torch.from_numpy(np.stack([e.future_valid for e in examples])).to(device)
    return batch.tensors(device), future, valid


def predict_local(net, examples: list[Example], device, batch_size: int = 128) -> np.ndarray:
    """``(N, 6, 80, 2)`` agent-frame samples (m) of the full inference path."""
    net.eval()
    out = []
    with torch.inference_mode():
        for start in range(0, len(examples), batch_size):
            chunk = examples[start : start + batch_size]
            inputs, _, _ = batch_inputs(chunk, net.scale_m, device)
            trajectories, _ = net.predict(*inputs)
            out.append((trajectories * net.scale_m).double().cpu().numpy())
    return np.concatenate(out) if out else np.zeros((0, 6, HORIZON_STEPS, 2))


@dataclass
class AgentErrors:
    """Per scored agent: minADE / minFDE (m) of the model and of Constant Velocity, and its type.
    Kept per agent so figures of many chunks of data pool exactly (``concatenate``, ``summary``)."""

    model_ade: np.ndarray
    model_fde: np.ndarray
    cv_ade: np.ndarray
    cv_fde: np.ndarray
    object_type: np.ndarray

    @classmethod
    def empty(cls) -> "AgentErrors":
        return cls(*(np.zeros(0) for _ in range(4)), np.zeros(0, dtype=np.int64))

    @classmethod
    def concatenate(cls, parts: list["AgentErrors"]) -> "AgentErrors":
        parts = [cls.empty()] + list(parts)
        return cls(*(np.concatenate([getattr(p, f.name) for p in parts]) for f in dataclasses.fields(cls)))

    def summary(self) -> dict:
        """minADE / minFDE / miss rate of the model and of CV, overall and per agent type."""
        by_type = {}
        for t in (ObjectType.VEHICLE, ObjectType.PEDESTRIAN, ObjectType.CYCLIST):
            m = self.object_type == t
            if m.any():
                by_type[t.name.lower()] = {"model": summarise(self.model_ade[m], self.model_fde[m]),
                                           "cv": summarise(self.cv_ade[m], self.cv_fde[m])}
        return {"model": summarise(self.model_ade, self.model_fde), "cv": summarise(self.cv_ade, self.cv_fde),
                "by_type": by_type}


def agent_errors(net, examples: list[Example], device) -> AgentErrors:
    """The errors of the model (full inference path) and of Constant Velocity on the scored agents."""
    scored = [e for e in examples if e.cv_xy is not None]
    if not scored:
        return AgentErrors.empty()
    future = np.stack([e.future_xy for e in scored]).astype(np.float64)
    valid = np.stack([e.future_valid for e in scored])
    model_ade, model_fde = per_agent_errors(predict_local(net, scored, device), future, valid)
    cv_ade, cv_fde = per_agent_errors(np.stack([e.cv_xy for e in scored]), future, valid)
    return AgentErrors(model_ade, model_fde, cv_ade, cv_fde, np.array([e.object_type for e in scored], dtype=np.int64))


def evaluate(net, examples: list[Example], device) -> dict:
    """minADE / minFDE / miss rate of the model and of Constant Velocity on the scored agents,
    overall and per agent type."""
    return agent_errors(net, examples, device).summary()


# --------------------------------------------------------------------------------------------
# Training
# --------------------------------------------------------------------------------------------


class TrajectoryTraining(ModelTraining):
    """TNT's / DenseTNT's pieces of the training loop: the network's own loss terms over a batch
    of agents, the best epoch by validation minADE."""

    checkpoint_format = CHECKPOINT_FORMAT
    max_grad_norm = 5.0

    def progress_label(self) -> str:
        return f"{self.config.kind} epoch"

    def build_net(self):
        return MODEL_KINDS[self.config.kind](self.config.model)

    def epoch_learning_rate(self, epoch: int) -> float:
        return self.config.learning_rate * self.config.lr_decay_per_epoch ** epoch

    def batch_starts(self, num_examples: int) -> list[int]:
        # A batch of one agent breaks nothing but wastes a step: drop a trailing singleton.
        return [s for s in super().batch_starts(num_examples) if num_examples - s >= 2 or s == 0]

    def batch_loss(self, net, examples, device):
        inputs, future, valid = batch_inputs(examples, net.scale_m, device)
        return net.loss(*inputs, future, valid), len(examples)

    def evaluate(self, net, examples, device) -> dict:
        return evaluate(net, examples, device)

    def epoch_outcome(self, net, train_means, val, device) -> EpochOutcome:
        ade = val["model"]["min_ade_m"]
        score = -ade if ade is not None else -train_means["loss"]
        return EpochOutcome({"train": train_means, "val": val}, score, {"val": val},
                            {"val": {"model": val["model"], "cv": val["cv"]}})

    def save_weights(self, net, path, meta) -> None:
        save_weights(net, path, meta)

    def load_weights(self, path):
        return load_weights(self.config.kind, path)[0]

    def metrics_header(self) -> dict:
        return {"model": self.config.kind}

    def metrics_fields(self, best, test) -> dict:
        return {"test": test}


def train(dataset: Dataset, config: TrainConfig, out: Path, device: torch.device, resume: bool = False,
          progress=None, meta: dict | None = None, test_set: list[Example] | None = None) -> TrainResult:
    """Train, keep the best epoch (validation minADE) in ``out``, write checkpoint and metrics
    (``p4p_sumo.models.training.train_model``); ``test_set`` is scored with the best weights."""
    return train_model(TrajectoryTraining(config), dataset, out, device, resume, progress, meta, test_set)
