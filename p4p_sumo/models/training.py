"""One training loop for every learned model (``p4p-sumo train relation|tnt|densetnt``).

The model families differ in their examples, their loss and how an epoch is scored; everything
around that is the same and lives here: the device, the split of the data by scenario, the
seeded initialisation and batch order, the optimiser, the checkpoint after every epoch and
``--resume``, the progress bars, keeping the best epoch's weights, and the metrics JSON. A family
gives its pieces as a ``ModelTraining`` (``relation.train``, ``trajectory_models.train``).

Determinism: torch is seeded with ``seed`` before the net is built, and epoch ``e`` visits the
training examples in ``default_rng([seed, e])`` order, so a run and a resumed run see the same
batches and end with the same weights.

Split: by scenario, deterministic (``crc32`` of the scenario id, ``validation_split``), so a
scenario's examples never sit on both sides, every model validates on the same scenarios, and
adding data does not reshuffle the old split.

Outputs, next to ``out``:

* ``out``: the weights of the epoch with the best score (the family's ``save_weights``);
* ``<out>.ckpt``: the checkpoint after the last finished epoch (``checkpoint``), which
  ``--resume`` continues from;
* ``<out-stem>.metrics.json``: options, data summary, the best epoch's figures and the history,
  rewritten after every epoch so it is readable while training.
"""

from __future__ import annotations

import abc
import json
import time
import zlib
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar, Protocol

import numpy as np
import torch

from p4p_sumo.errors import InputError
from p4p_sumo.models.checkpoint import resume_from_checkpoint, save_checkpoint
from p4p_sumo.models.scene_net import SceneNet
from p4p_sumo.scenario import Scenario


class TrainingError(InputError):
    """Data or options that cannot train a model: one line for the user."""


def checkpoint_path(out: Path) -> Path:
    return out.with_name(out.name + ".ckpt")


def metrics_path(out: Path) -> Path:
    return out.with_name(out.stem + ".metrics.json")


def resolve_device(name: str | None) -> torch.device:
    """``--device``: None / ``auto`` = CUDA when available, else the CPU."""
    if name in (None, "auto"):
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if name == "cuda" and not torch.cuda.is_available():
        raise TrainingError("--device cuda: no CUDA device is available here (use --device cpu)")
    if name not in ("cpu", "cuda"):
        raise TrainingError(f"--device {name}: expected cpu or cuda")
    return torch.device(name)


# --------------------------------------------------------------------------------------------
# Data, split by scenario
# --------------------------------------------------------------------------------------------


def validation_split(scenario_id: str, val_fraction: float) -> bool:
    """True when ``scenario_id`` belongs to the validation set (stable across data sets)."""
    return (zlib.crc32(scenario_id.encode()) % 10_000) < val_fraction * 10_000


@dataclass
class SplitDataset(abc.ABC):
    """A family's examples split by scenario; the family's subclass says what ``summary`` counts."""

    train: list
    val: list
    train_scenarios: list[str]
    val_scenarios: list[str]

    @staticmethod
    @abc.abstractmethod
    def counts(examples: list) -> dict:
        """Summary figures of one side of the split."""

    def summary(self) -> dict:
        return {"train_scenarios": len(self.train_scenarios), "val_scenarios": len(self.val_scenarios),
                "train": self.counts(self.train), "val": self.counts(self.val)}


def split_by_scenario(scenarios: Iterable[Scenario], examples_of: Callable[[Scenario], list], val_fraction: float,
                      dataset_type: type[SplitDataset], fallback_key: Callable[[str], object] | None = None,
                      on_scenario: Callable[[Scenario], None] | None = None, hold_out_all: bool = False) -> SplitDataset:
    """The examples of every scenario (``examples_of``), split by scenario id.

    With few scenarios the fraction may leave a side empty; then (two scenarios or more) the
    scenario first by ``fallback_key`` validates, or the last one trains (None: the data order).
    ``hold_out_all``: every scenario validates (a test set).
    """
    per_scenario: list[tuple[str, list]] = []
    for scenario in scenarios:
        per_scenario.append((scenario.scenario_id, examples_of(scenario)))
        if on_scenario is not None:
            on_scenario(scenario)
    ids = [sid for sid, _ in per_scenario]
    if len(set(ids)) != len(ids):
        raise TrainingError("the data holds a scenario id twice: pass each file once")
    is_val = {sid: hold_out_all or validation_split(sid, val_fraction) for sid in ids}
    if not hold_out_all and len(ids) >= 2:
        key = fallback_key or {sid: i for i, sid in enumerate(ids)}.__getitem__
        if not any(is_val.values()):
            is_val[min(ids, key=key)] = True
        if all(is_val.values()):
            is_val[max(ids, key=key)] = False
    train = [e for sid, ex in per_scenario if not is_val[sid] for e in ex]
    val = [e for sid, ex in per_scenario if is_val[sid] for e in ex]
    return dataset_type(train, val, [s for s in ids if not is_val[s]], [s for s in ids if is_val[s]])


# --------------------------------------------------------------------------------------------
# The loop
# --------------------------------------------------------------------------------------------


class LoopOptions(Protocol):
    """The fields of a family's ``TrainConfig`` the loop reads."""

    epochs: int
    batch_size: int
    learning_rate: float
    weight_decay: float
    seed: int

    def validate(self) -> None: ...

    def to_dict(self) -> dict: ...


@dataclass(frozen=True)
class EpochOutcome:
    """A family's verdict on one epoch."""

    record: dict  # history entry fields between "epoch" and "seconds"
    score: float  # higher is better: the best epoch's weights are kept
    best: dict  # fields kept with the best epoch besides its score and number
    weights_meta: dict  # meta written with the best weights besides the epoch and the data summary


class ModelTraining(abc.ABC):
    """The pieces one model family gives the loop; ``config`` its ``TrainConfig``."""

    checkpoint_format: ClassVar[str]
    #: Gradient norm clip before every step (None: no clipping).
    max_grad_norm: ClassVar[float | None] = None

    def __init__(self, config: LoopOptions):
        self.config = config

    @abc.abstractmethod
    def progress_label(self) -> str:
        """Start of the progress bar's text, ``"<label> 3/10"``."""

    @abc.abstractmethod
    def build_net(self) -> SceneNet:
        """A freshly initialised net (torch is seeded just before)."""

    def epoch_learning_rate(self, epoch: int) -> float | None:
        """The learning rate of ``epoch`` (0-based); None keeps the optimiser's."""
        return None

    def batch_starts(self, num_examples: int) -> list[int]:
        """Where the batches of an epoch start in its example order."""
        return list(range(0, num_examples, self.config.batch_size))

    @abc.abstractmethod
    def batch_loss(self, net: SceneNet, examples: list, device: torch.device) -> tuple[dict[str, torch.Tensor], int]:
        """Loss terms of one batch (``"loss"`` is minimised) and the batch's weight in the epoch
        means (its number of pairs or agents)."""

    @abc.abstractmethod
    def evaluate(self, net: SceneNet, examples: list, device) -> dict:
        """Figures of ``net`` on ``examples`` (the validation or test set)."""

    @abc.abstractmethod
    def epoch_outcome(self, net: SceneNet, train_means: dict[str, float], val: dict, device) -> EpochOutcome:
        """The epoch's history record, score and kept figures; ``train_means`` are the loss
        terms averaged over the epoch's batches (weighted), ``val`` is ``evaluate`` on the
        validation set."""

    @abc.abstractmethod
    def save_weights(self, net: SceneNet, path: Path, meta: dict) -> None: ...

    @abc.abstractmethod
    def load_weights(self, path: Path) -> SceneNet:
        """The net of a file written by ``save_weights`` (for the test set)."""

    def metrics_header(self) -> dict:
        """Fields of the metrics JSON between ``weights`` and ``config``."""
        return {}

    @abc.abstractmethod
    def metrics_fields(self, best: dict, test: dict | None) -> dict:
        """Fields of the metrics JSON between ``val`` and ``history``."""


@dataclass
class TrainResult:
    best: dict
    history: list[dict]
    summary: dict
    weights: Path
    metrics_file: Path
    test: dict | None = field(default=None)


def train_model(training: ModelTraining, dataset: SplitDataset, out: Path, device: torch.device, resume: bool = False,
                progress=None, meta: dict | None = None, test_set: list | None = None) -> TrainResult:
    """Train, keep the best epoch's weights in ``out``, write the checkpoint and the metrics JSON.

    ``progress``: an optional ``rich.progress.Progress`` (a bar per epoch over batches).
    ``test_set``: examples scored with the best weights after training (``metrics_fields``).
    """
    config = training.config
    config.validate()
    torch.manual_seed(config.seed)
    net = training.build_net().to(device)
    optimiser = torch.optim.Adam(net.parameters(), lr=config.learning_rate, weight_decay=config.weight_decay)
    history: list[dict] = []
    best: dict = {}
    start_epoch = 0
    ckpt = checkpoint_path(out)
    if resume and ckpt.is_file():
        history, best, start_epoch = resume_from_checkpoint(
            ckpt, training.checkpoint_format, config.to_dict(), net, optimiser, TrainingError)

    summary = dataset.summary()
    for epoch in range(start_epoch, config.epochs):
        tic = time.perf_counter()
        net.train()
        learning_rate = training.epoch_learning_rate(epoch)
        if learning_rate is not None:
            for group in optimiser.param_groups:
                group["lr"] = learning_rate
        order = np.random.default_rng([config.seed, epoch]).permutation(len(dataset.train))
        starts = training.batch_starts(len(order))
        label = f"{training.progress_label()} {epoch + 1}/{config.epochs}"
        task = progress.add_task(label, total=len(starts)) if progress else None
        totals: dict[str, float] = {}
        seen = 0
        for start in starts:
            chosen = [dataset.train[i] for i in order[start : start + config.batch_size]]
            terms, weight = training.batch_loss(net, chosen, device)
            optimiser.zero_grad(set_to_none=True)
            terms["loss"].backward()
            if training.max_grad_norm is not None:
                torch.nn.utils.clip_grad_norm_(net.parameters(), training.max_grad_norm)
            optimiser.step()
            for k, v in terms.items():
                totals[k] = totals.get(k, 0.0) + float(v.detach()) * weight
            seen += weight
            if progress:
                progress.advance(task)
        if progress:
            progress.remove_task(task)
        val = training.evaluate(net, dataset.val, device)
        outcome = training.epoch_outcome(net, {k: v / max(seen, 1) for k, v in totals.items()}, val, device)
        history.append({"epoch": epoch + 1, **outcome.record, "seconds": time.perf_counter() - tic})
        if not best or outcome.score > best["score"]:
            best = {"score": outcome.score, "epoch": epoch + 1, **outcome.best}
            training.save_weights(net, out, {**(meta or {}), "epoch": epoch + 1, **outcome.weights_meta, "data": summary})
        save_checkpoint(ckpt, training.checkpoint_format, config.to_dict(), epoch, net, optimiser, history, best)
        _write_metrics(training, out, summary, history, best, meta, None)
    test = None
    if test_set is not None:
        test = training.evaluate(training.load_weights(out).to(device), test_set, device)
    # Also after a resume that had no epoch left to run, so the file names this run's options.
    _write_metrics(training, out, summary, history, best, meta, test)
    return TrainResult(best, history, summary, out, metrics_path(out), test)


def _write_metrics(training: ModelTraining, out: Path, summary: dict, history: list[dict], best: dict, meta,
                   test: dict | None) -> None:
    doc = {"weights": str(out), **training.metrics_header(), "config": training.config.to_dict(), "data": summary,
           "meta": meta or {}, "best_epoch": best.get("epoch"), "val": best.get("val"),
           **training.metrics_fields(best, test), "history": history}
    metrics_path(out).write_text(json.dumps(doc, indent=2) + "\n")
