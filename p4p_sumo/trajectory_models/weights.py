"""Weights files of TNT and DenseTNT, and the model kinds by name.

The file format is ``p4p_sumo.models.weights_file``'s, plus ``kind``: which network the file is, so ``--predictor tnt --weights dense.pt``
fails with one line instead of a shape error.
"""

from __future__ import annotations

from pathlib import Path

from p4p_sumo.errors import InputError
from p4p_sumo.models import WEIGHTS_DIR
from p4p_sumo.models.weights_file import read_weights_file, restore_net, write_weights_file
from p4p_sumo.trajectory_models.densetnt import DenseTNTConfig, DenseTNTNet
from p4p_sumo.trajectory_models.tnt import TNTConfig, TNTNet

WEIGHTS_FORMAT = "p4p-sumo-trajectory-v1"

#: kind -> network class (its config class is ``config_type``)
MODEL_KINDS = {TNTConfig.kind: TNTNet, DenseTNTConfig.kind: DenseTNTNet}


class TrajectoryWeightsError(InputError):
    """A weights file that is missing or not the asked model: one line for the user."""


def default_weights(kind: str) -> Path:
    return WEIGHTS_DIR / f"{kind}.pt"


def save_weights(net, path: str | Path, meta: dict | None = None) -> None:
    write_weights_file(path, WEIGHTS_FORMAT, net, meta, kind=net.config.kind)


def load_weights(kind: str, path: str | Path | None = None):
    """``(net in eval mode on the CPU, meta)``; ``path`` None = the shipped weights of ``kind``."""
    path = default_weights(kind) if path is None else Path(path)
    what = f"{kind} weights"
    blob = read_weights_file(path, WEIGHTS_FORMAT, what, "trajectory model", TrajectoryWeightsError)
    if blob.get("kind") != kind:
        raise TrajectoryWeightsError(f"{what} {path}: holds a {blob.get('kind')} model, not {kind}")
    return restore_net(blob, MODEL_KINDS[kind], what, path, TrajectoryWeightsError)
