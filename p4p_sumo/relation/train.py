"""Training the relation predictor on logged scenarios (``p4p-sumo train relation``).

Data: every scenario under ``--data`` (real WOMD files or ``p4p-sumo synth`` output). Each
scenario gives examples at several anchor steps (``TrainConfig.anchor_steps``, default 10, 25,
40: the closed loop asks at every step, not only at step 10). An example is one scene in one
ego candidate's frame with all its labelled pairs as targets (``p4p_sumo.relation.labels``).
Most labelled pairs are trivial (a car following another on the same lane), so per (scenario,
anchor) every ego with a non-trivial pair is kept and at most ``max_trivial_scenes_per_anchor``
egos with trivial pairs only (a seeded choice): the model still sees those, but they do not
swamp the ambiguous crossings it exists for.

Split: by scenario, deterministic (``crc32`` of the scenario id), so a scenario's pairs never sit
on both sides and adding data does not reshuffle the old split.

Loss: cross-entropy weighted by inverse class frequency over the training pairs (the classes
are unbalanced, e.g. pedestrians mostly yield). Adam; batches of scenes in a seeded order per
epoch, so a run and a resumed run see the same batches.

Outputs, next to ``--out``:

* ``--out``: the weights of the epoch with the best validation accuracy (``model.save_weights``);
* ``<out>.ckpt``: the checkpoint after the last finished epoch (model, optimiser, history), which
  ``--resume`` continues from;
* ``<out-stem>.metrics.json``: data summary, per-epoch loss, validation accuracy / F1 / precision /
  recall (all pairs and non-trivial pairs) and the majority-class baseline.
"""

from __future__ import annotations

import dataclasses
import json
import time
import zlib
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch
from torch import nn

from p4p_sumo.errors import InputError
from p4p_sumo.scenario import Scenario
from p4p_sumo.models.checkpoint import resume_from_checkpoint, save_checkpoint
from p4p_sumo.relation.features import LaneMap, Scene, build_scene, collate
from p4p_sumo.relation.labels import label_pairs, usable_anchor_steps
from p4p_sumo.relation.model import YIELD, RelationModelConfig, RelationNet, batch_tensors, save_weights
from p4p_sumo.trajectory import HISTORY_STEPS

CHECKPOINT_FORMAT = "p4p-sumo-relation-checkpoint-v1"


class TrainingError(InputError):
    """Data or options that cannot train a model: one line for the user."""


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


def validation_split(scenario_id: str, val_fraction: float) -> bool:
    """True when ``scenario_id`` belongs to the validation set (stable across data sets)."""
    return (zlib.crc32(scenario_id.encode()) % 10_000) < val_fraction * 10_000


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
class Dataset:
    train: list[Example]
    val: list[Example]
    train_scenarios: list[str]
    val_scenarios: list[str]

    def summary(self) -> dict:
        def counts(examples):
            labels = np.concatenate([e.labels for e in examples]) if examples else np.zeros(0, dtype=np.int64)
            trivial = np.concatenate([e.trivial for e in examples]) if examples else np.zeros(0, dtype=bool)
            return {"scenes": len(examples), "pairs": int(labels.size), "yield": int(labels.sum()),
                    "pass": int(labels.size - labels.sum()), "non_trivial_pairs": int((~trivial).sum())}
        return {"train_scenarios": len(self.train_scenarios), "val_scenarios": len(self.val_scenarios),
                "train": counts(self.train), "val": counts(self.val)}


def build_dataset(scenarios: Iterable[Scenario], config: TrainConfig,
                  on_scenario: Callable[[Scenario], None] | None = None) -> Dataset:
    """Examples of every scenario, split by scenario id."""
    per_scenario: list[tuple[str, list[Example]]] = []
    for scenario in scenarios:
        per_scenario.append((scenario.scenario_id, scenario_examples(scenario, config)))
        if on_scenario is not None:
            on_scenario(scenario)
    ids = [sid for sid, _ in per_scenario]
    if len(set(ids)) != len(ids):
        raise TrainingError("the data holds a scenario id twice: pass each file once")
    is_val = {sid: validation_split(sid, config.val_fraction) for sid in ids}
    if len(ids) >= 2 and not any(is_val.values()):
        # Too few scenarios for the fraction: the one with the smallest hash validates.
        is_val[min(ids, key=lambda s: zlib.crc32(s.encode()))] = True
    if len(ids) >= 2 and all(is_val.values()):
        is_val[max(ids, key=lambda s: zlib.crc32(s.encode()))] = False
    train = [e for sid, ex in per_scenario if not is_val[sid] for e in ex]
    val = [e for sid, ex in per_scenario if is_val[sid] for e in ex]
    if not train:
        raise TrainingError(f"no labelled training pairs in {len(ids)} scenario(s): the data has no crossing agents")
    return Dataset(train, val, [s for s in ids if not is_val[s]], [s for s in ids if is_val[s]])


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


def _batches(examples: list[Example], batch_size: int, order: np.ndarray):
    for start in range(0, len(order), batch_size):
        chosen = [examples[i] for i in order[start : start + batch_size]]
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
        for batch, y, triv in _batches(examples, batch_size, np.arange(len(examples))):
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


def checkpoint_path(out: Path) -> Path:
    return out.with_name(out.name + ".ckpt")


def metrics_path(out: Path) -> Path:
    return out.with_name(out.stem + ".metrics.json")


def resolve_device(name: str | None) -> torch.device:
    if name in (None, "auto"):
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if name == "cuda" and not torch.cuda.is_available():
        raise TrainingError("--device cuda: no CUDA device is available here (use --device cpu)")
    if name not in ("cpu", "cuda"):
        raise TrainingError(f"--device {name}: expected cpu or cuda")
    return torch.device(name)


@dataclass
class TrainResult:
    best: dict
    history: list[dict]
    summary: dict
    weights: Path
    metrics_file: Path


def train(dataset: Dataset, config: TrainConfig, out: Path, device: torch.device, resume: bool = False,
          progress=None, meta: dict | None = None) -> TrainResult:
    """Train, keep the best epoch's weights in ``out``, write the checkpoint and metrics JSON.

    ``progress``: an optional ``rich.progress.Progress`` (a bar per epoch over batches).
    """
    config.validate()
    torch.manual_seed(config.seed)
    net = RelationNet(config.model).to(device)
    optimiser = torch.optim.Adam(net.parameters(), lr=config.learning_rate, weight_decay=config.weight_decay)
    loss_fn = nn.CrossEntropyLoss(weight=class_weights(dataset.train).to(device))
    history: list[dict] = []
    best: dict = {}
    start_epoch = 0
    ckpt = checkpoint_path(out)
    if resume and ckpt.is_file():
        history, best, start_epoch = resume_from_checkpoint(
            ckpt, CHECKPOINT_FORMAT, config.to_dict(), net, optimiser, TrainingError)

    summary = dataset.summary()
    for epoch in range(start_epoch, config.epochs):
        tic = time.perf_counter()
        net.train()
        order = np.random.default_rng([config.seed, epoch]).permutation(len(dataset.train))
        num_batches = (len(order) + config.batch_size - 1) // config.batch_size
        task = progress.add_task(f"epoch {epoch + 1}/{config.epochs}", total=num_batches) if progress else None
        total_loss, total_pairs = 0.0, 0
        for batch, y, _ in _batches(dataset.train, config.batch_size, order):
            logits = net(*batch_tensors(batch, device))
            loss = loss_fn(logits, torch.from_numpy(y).to(device))
            optimiser.zero_grad(set_to_none=True)
            loss.backward()
            optimiser.step()
            total_loss += float(loss.detach()) * y.size
            total_pairs += y.size
            if progress:
                progress.advance(task)
        if progress:
            progress.remove_task(task)
        val = evaluate(net, dataset.val, device)
        train_eval = evaluate(net, dataset.train, device)
        record = {"epoch": epoch + 1, "train_loss": total_loss / max(total_pairs, 1),
                  "train_accuracy": train_eval["all"]["accuracy"], "val": val,
                  "seconds": time.perf_counter() - tic}
        history.append(record)
        score = val["all"]["accuracy"] if val["all"]["accuracy"] is not None else -record["train_loss"]
        if not best or score > best["score"]:
            best = {"score": score, "epoch": epoch + 1, "val": val, "train_accuracy": record["train_accuracy"]}
            save_weights(net, out, meta={**(meta or {}), "epoch": epoch + 1, "val": val,
                                         "train_accuracy": record["train_accuracy"], "data": summary})
        save_checkpoint(ckpt, CHECKPOINT_FORMAT, config.to_dict(), epoch, net, optimiser, history, best)
        _write_metrics(out, config, summary, history, best, meta)  # after every epoch: readable while training
    # Also after a resume that had no epoch left to run, so the file names this run's options.
    _write_metrics(out, config, summary, history, best, meta)
    return TrainResult(best, history, summary, out, metrics_path(out))




def _write_metrics(out: Path, config: TrainConfig, summary: dict, history: list[dict], best: dict, meta) -> None:
    doc = {"weights": str(out), "config": config.to_dict(), "data": summary, "meta": meta or {},
           "best_epoch": best.get("epoch"), "val": best.get("val"), "train_accuracy": best.get("train_accuracy"),
           "history": history}
    metrics_path(out).write_text(json.dumps(doc, indent=2) + "\n")
