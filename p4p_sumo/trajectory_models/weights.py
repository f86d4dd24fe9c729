"""Weights files of TNT and DenseTNT, and the model kinds by name.

A file is ``torch.save`` of ``{"format", "kind", "config", "state_dict", "meta"}`` holding only
tensors and plain values, so it loads with ``torch.load(..., weights_only=True)`` (no pickled
code runs). ``kind`` says which network the file is, so ``--predictor tnt --weights dense.pt``
fails with one line instead of a shape error.
"""

from __future__ import annotations

from pathlib import Path

import torch

from converters.errors import InputError
from p4p_sumo.models import WEIGHTS_DIR
from p4p_sumo.trajectory_models.densetnt import DenseTNTConfig, DenseTNTNet
from p4p_sumo.trajectory_models.tnt import TNTConfig, TNTNet

WEIGHTS_FORMAT = "p4p-sumo-trajectory-v1"

#: kind -> (config class, network class)
MODEL_KINDS = {"tnt": (TNTConfig, TNTNet), "densetnt": (DenseTNTConfig, DenseTNTNet)}


class TrajectoryWeightsError(InputError):
    """A weights file that is missing or not the asked model: one line for the user."""


def default_weights(kind: str) -> Path:
    return WEIGHTS_DIR / f"{kind}.pt"


def build_net(kind: str, config=None):
    if kind not in MODEL_KINDS:
        raise TrajectoryWeightsError(f"unknown trajectory model {kind!r} (known: {', '.join(MODEL_KINDS)})")
    config_cls, net_cls = MODEL_KINDS[kind]
    return net_cls(config if config is not None else config_cls())


def save_weights(net, path: str | Path, meta: dict | None = None) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().cpu().clone() for k, v in net.state_dict().items()}
    torch.save({"format": WEIGHTS_FORMAT, "kind": net.config.kind, "config": net.config.to_dict(),
                "state_dict": state, "meta": meta or {}}, path)


def load_weights(kind: str, path: str | Path | None = None):
    """``(net in eval mode on the CPU, meta)``; ``path`` None = the shipped weights of ``kind``."""
    path = default_weights(kind) if path is None else Path(path)
    if not path.is_file():
        raise TrajectoryWeightsError(f"{kind} weights {path}: no such file")
    try:
        blob = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # corrupt or foreign file: one line, not a pickle traceback
        raise TrajectoryWeightsError(f"{kind} weights {path}: cannot load ({type(exc).__name__}: {exc})") from None
    if not isinstance(blob, dict) or blob.get("format") != WEIGHTS_FORMAT:
        raise TrajectoryWeightsError(f"{kind} weights {path}: not a trajectory model file ({WEIGHTS_FORMAT})")
    if blob.get("kind") != kind:
        raise TrajectoryWeightsError(f"{kind} weights {path}: holds a {blob.get('kind')} model, not {kind}")
    config_cls, net_cls = MODEL_KINDS[kind]
    try:
        net = net_cls(config_cls.from_dict(blob["config"]))
        net.load_state_dict(blob["state_dict"])
    except (TypeError, ValueError, RuntimeError, KeyError) as exc:
        raise TrajectoryWeightsError(f"{kind} weights {path}: does not match the model ({exc})") from None
    net.eval()
    return net, dict(blob.get("meta", {}))
