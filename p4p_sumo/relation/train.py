"""Training the relation predictor on logged scenarios (``p4p-sumo train relation``).

Data: every scenario under ``--data`` (real WOMD files or ``p4p-sumo synth`` output). Each
scenario gives examples at several anchor steps (``TrainConfig.anchor_steps``, default 10, 25,
40: the closed loop asks at every step, not only at step 10). An example is one scene in one
ego candidate's frame with all its labelled pairs as targets (``p4p_sumo.relation.labels``).
Most labelled pairs are trivial (a car following another on the same lane), so per (scenario,
anchor) every ego with a non-trivial pair is kept and at most ``max_trivial_scenes_per_anchor``
egos with trivial pairs only (a seeded choice): the model still sees those, but they do not
swamp the ambiguous crossings it exists for.

Split: by scenario (``p4p_sumo.models.training.validation_split``, ``crc32`` of the id), so a
scenario's pairs never sit on both sides and adding data does not reshuffle the old split; with
too few scenarios for the fraction, the one with the smallest hash validates.

Loss: cross-entropy weighted by inverse class frequency over the training pairs (the classes
are unbalanced, e.g. pedestrians mostly yield). Batches of scenes; the loop (seeded order,
Adam, checkpoint and ``--resume``) is ``p4p_sumo.models.training``'s.

Outputs, next to ``--out``: the weights of the epoch with the best validation accuracy
(``model.save_weights``), the checkpoint ``<out>.ckpt`` and ``<out-stem>.metrics.json`` (data
summary, per-epoch loss, validation accuracy / F1 / precision / recall over all pairs and the
non-trivial ones, and the majority-class baseline).
"""

from __future__ import annotations

import dataclasses
import zlib
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch
from torch import nn

from p4p_sumo.models.scene_features import LaneMap, Scene, build_scene
from p4p_sumo.models.training import (
    EpochOutcome,
    ModelTraining,
    SplitDataset,
    TrainingError,
    TrainResult,
    split_by_scenario,
    train_model,
)
from p4p_sumo.relation.features import collate
from p4p_sumo.relation.labels import label_pairs, usable_anchor_steps
from p4p_sumo.relation.model import (
    YIELD,
    RelationModelConfig,
    RelationNet,
    batch_tensors,
    load_weights,
    save_weights,
)
from p4p_sumo.scenario import Scenario
from p4p_sumo.trajectory import HISTORY_STEPS

CHECKPOINT_FORMAT = "p4p-sumo-relation-checkpoint-v1"


@dataclass(frozen=True)
class TrainConfig:
    epochs: int = 10
    batch_size: int = 32  # scenes per batch
    learning_rate: float = 1e-3
    weight_decay: float = 1e-4
    val_fraction: float = 0.2
    seed: int = 0
    anchor_steps: tuple[int, ...] = (10, 25, 40)
    max_trivial_scenes_per_anchor: int = 2
    model: RelationModelConfig = field(default_factory=RelationModelConfig)

    def validate(self) -> None:
        if self.epochs < 1 or self.batch_size < 1:
            raise TrainingError(f"--epochs {self.epochs} / batch size {self.batch_size}: must be at least 1")
        if not 0.0 < self.val_fraction < 1.0:
            raise TrainingError(f"validation fraction {self.val_fraction}: must lie in (0, 1)")
        if self.learning_rate <= 0:
            raise TrainingError("learning rate must be positive")
        self.model.validate()

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["anchor_steps"] = list(self.anchor_steps)
        d["model"] = self.model.to_dict()
        return d


# --------------------------------------------------------------------------------------------
# Examples
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Example:
    """One scene (ego frame) with its labelled targets."""

    scenario_id: str
    scene: Scene
    labels: np.ndarray  # (n,) int64, 1 = the agent yields to the ego
    trivial: np.ndarray  # (n,) bool

    def validate(self) -> None:
        self.scene.validate()
        if self.labels.shape != self.scene.target_slots.shape or self.trivial.shape != self.labels.shape:
            raise ValueError("example: one label and one trivial flag per target")


def scenario_examples(scenario: Scenario, config: TrainConfig) -> list[Example]:
    """The examples of one scenario (see the module doc for which scenes are kept)."""
    tracks = scenario.tracks
    lane_map = LaneMap.from_road_map(scenario.road_map, config.model.features)
    rng = np.random.default_rng([config.seed, zlib.crc32(scenario.scenario_id.encode())])
    examples = []
    for t in usable_anchor_steps(scenario, config.anchor_steps):
        by_ego: dict[int, list] = {}
        for label in label_pairs(scenario, t):
            by_ego.setdefault(label.ego_index, []).append(label)
        hard = [e for e in sorted(by_ego) if any(not p.trivial for p in by_ego[e])]
        easy = [e for e in sorted(by_ego) if e not in hard]
        if len(easy) > config.max_trivial_scenes_per_anchor:
            easy = sorted(rng.choice(easy, config.max_trivial_scenes_per_anchor, replace=False).tolist())
        window = slice(t - HISTORY_STEPS + 1, t + 1)
        history, valid = tracks.states[:, window], tracks.valid[:, window]
        for ego in hard + easy:
            pairs = by_ego[ego]
            targets = np.array([p.agent_index for p in pairs], dtype=np.int64)
            scene = build_scene(history, valid, tracks.object_types, ego, targets, lane_map, config.model.features)
            examples.append(Example(
                scenario.scenario_id, scene,
                np.array([int(p.agent_yields) for p in pairs], dtype=np.int64),
                np.array([p.trivial for p in pairs], dtype=bool),
            ))
    return examples


@dataclass
class Dataset(SplitDataset):
    train: list[Example]
    val: list[Example]

    @staticmethod
    def counts(examples: list[Example]) -> dict:
        labels = np.concatenate([e.labels for e in examples]) if examples else np.zeros(0, dtype=np.int64)
        trivial = np.concatenate([e.trivial for e in examples]) if examples else np.zeros(0, dtype=bool)
        return {"scenes": len(examples), "pairs": int(labels.size), "yield": int(labels.sum()),
                "pass": int(labels.size - labels.sum()), "non_trivial_pairs": int((~trivial).sum())}


def build_dataset(scenarios: Iterable[Scenario], config: TrainConfig,
                  on_scenario: Callable[[Scenario], None] | None = None) -> Dataset:
    """Examples of every scenario, split by scenario id."""
    dataset = split_by_scenario(scenarios, lambda s: scenario_examples(s, config), config.val_fraction, Dataset,
                                fallback_key=lambda sid: zlib.crc32(sid.encode()), on_scenario=on_scenario)
    if not dataset.train:
        n = len(dataset.train_scenarios) + len(dataset.val_scenarios)
        raise TrainingError(f"no labelled training pairs in {n} scenario(s): the data has no crossing agents")
    return dataset


# --------------------------------------------------------------------------------------------
# Metrics
# --------------------------------------------------------------------------------------------


def binary_metrics(labels: np.ndarray, predicted: np.ndarray) -> dict:
    """Accuracy, precision / recall / F1 of the yield class, and the majority-class accuracy."""
    labels, predicted = np.asarray(labels, dtype=bool), np.asarray(predicted, dtype=bool)
    n = int(labels.size)
    if n == 0:
        return {"pairs": 0, "accuracy": None, "precision": None, "recall": None, "f1": None, "majority_accuracy": None}
    tp = int((labels & predicted).sum())
    fp = int((~labels & predicted).sum())
    fn = int((labels & ~predicted).sum())
    precision = tp / (tp + fp) if tp + fp else 0.0
    recall = tp / (tp + fn) if tp + fn else 0.0
    f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
    majority = max(labels.mean(), 1.0 - labels.mean())
    return {"pairs": n, "accuracy": float((labels == predicted).mean()), "precision": precision, "recall": recall,
            "f1": f1, "majority_accuracy": float(majority)}


def _batches(examples: list[Example], batch_size: int):
    for start in range(0, len(examples), batch_size):
        chosen = examples[start : start + batch_size]
        batch = collate([e.scene for e in chosen])
        yield batch, np.concatenate([e.labels for e in chosen]), np.concatenate([e.trivial for e in chosen])


def pair_predictions(net: RelationNet, examples: list[Example], device,
                     batch_size: int = 64) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(labels, predicted yield at P >= 0.5, trivial)`` per labelled pair, bool arrays."""
    if not examples:
        return np.zeros(0, dtype=bool), np.zeros(0, dtype=bool), np.zeros(0, dtype=bool)
    net.eval()
    labels, preds, trivial = [], [], []
    with torch.inference_mode():
        for batch, y, triv in _batches(examples, batch_size):
            p = torch.softmax(net(*batch_tensors(batch, device)), dim=-1)[:, YIELD].cpu().numpy()
            labels.append(y.astype(bool)), preds.append(p >= 0.5), trivial.append(triv)
    return np.concatenate(labels), np.concatenate(preds), np.concatenate(trivial)


def pair_metrics(labels: np.ndarray, predicted: np.ndarray, trivial: np.ndarray) -> dict:
    return {"all": binary_metrics(labels, predicted), "non_trivial": binary_metrics(labels[~trivial], predicted[~trivial])}


def evaluate(net: RelationNet, examples: list[Example], device, batch_size: int = 64) -> dict:
    """Validation metrics at the 0.5 threshold, over all pairs and the non-trivial ones."""
    return pair_metrics(*pair_predictions(net, examples, device, batch_size))


# --------------------------------------------------------------------------------------------
# Training
# --------------------------------------------------------------------------------------------


def class_weights(examples: list[Example]) -> torch.Tensor:
    """Inverse-frequency weights (pass, yield), normalised to mean 1; a missing class gets 1."""
    labels = np.concatenate([e.labels for e in examples])
    counts = np.bincount(labels, minlength=2).astype(np.float64)
    w = np.where(counts > 0, labels.size / (2.0 * np.maximum(counts, 1.0)), 1.0)
    return torch.tensor(w, dtype=torch.float32)


class RelationTraining(ModelTraining):
    """The relation predictor's pieces of the training loop: class-weighted cross-entropy over
    the pairs of a batch of scenes, the best epoch by validation accuracy."""

    checkpoint_format = CHECKPOINT_FORMAT

    def __init__(self, config: TrainConfig, dataset: Dataset, device: torch.device):
        super().__init__(config)
        self.dataset = dataset
        self.loss_fn = nn.CrossEntropyLoss(weight=class_weights(dataset.train).to(device))

    def progress_label(self) -> str:
        return "epoch"

    def build_net(self) -> RelationNet:
        return RelationNet(self.config.model)

    def batch_loss(self, net, examples, device):
        labels = np.concatenate([e.labels for e in examples])
        logits = net(*batch_tensors(collate([e.scene for e in examples]), device))
        return {"loss": self.loss_fn(logits, torch.from_numpy(labels).to(device))}, labels.size

    def evaluate(self, net, examples, device) -> dict:
        return evaluate(net, examples, device)

    def epoch_outcome(self, net, train_means, val, device) -> EpochOutcome:
        train_loss = train_means.get("loss", 0.0)
        train_accuracy = evaluate(net, self.dataset.train, device)["all"]["accuracy"]
        score = val["all"]["accuracy"] if val["all"]["accuracy"] is not None else -train_loss
        return EpochOutcome({"train_loss": train_loss, "train_accuracy": train_accuracy, "val": val}, score,
                            {"val": val, "train_accuracy": train_accuracy},
                            {"val": val, "train_accuracy": train_accuracy})

    def save_weights(self, net, path, meta) -> None:
        save_weights(net, path, meta)

    def load_weights(self, path) -> RelationNet:
        return load_weights(path)[0]

    def metrics_fields(self, best, test) -> dict:
        return {"train_accuracy": best.get("train_accuracy")}


def train(dataset: Dataset, config: TrainConfig, out: Path, device: torch.device, resume: bool = False,
          progress=None, meta: dict | None = None) -> TrainResult:
    """Train, keep the best epoch's weights in ``out``, write the checkpoint and metrics JSON
    (``p4p_sumo.models.training.train_model``)."""
    return train_model(RelationTraining(config, dataset, device), dataset, out, device, resume, progress, meta)
