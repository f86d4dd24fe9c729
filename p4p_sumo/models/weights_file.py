"""Weights files of every learned model (relation, TNT, DenseTNT): one format, one reader.

A file is ``torch.save`` of ``{"format", "config", "state_dict", "meta", ...}`` holding only
tensors and plain values, so it loads with ``torch.load(..., weights_only=True)`` (no pickled
code runs). Whatever is wrong with a file (missing, corrupt, another model's, shapes that do
not match) is one line for the user, naming the file.
"""

from __future__ import annotations

from pathlib import Path

import torch

from p4p_sumo.errors import InputError
from p4p_sumo.models.scene_net import SceneNet


def flush_subnormals(tensor: torch.Tensor) -> torch.Tensor:
    """``tensor`` with its subnormal floats set to zero (other tensors unchanged).

    Why: training leaves a few thousand weights below float32's smallest normal (1.2e-38);
    on the CPU every multiply with one takes a slow microcode path, and one small scoring layer
    of TNT ran 56x slower because of them. Their value is nil at the model's precision: zero
    changes no prediction that matters and runs at full speed.
    """
    if not tensor.is_floating_point():
        return tensor
    return torch.where(tensor.abs() < torch.finfo(tensor.dtype).tiny, torch.zeros_like(tensor), tensor)


def write_weights_file(path: str | Path, fmt: str, net: SceneNet, meta: dict | None = None, **extra) -> None:
    """Write ``net`` (its ``config.to_dict()`` and CPU tensors, subnormals flushed to zero) as a
    weights-only-loadable file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    state = {k: flush_subnormals(v.detach().cpu().clone()) for k, v in net.state_dict().items()}
    torch.save({"format": fmt, **extra, "config": net.config.to_dict(), "state_dict": state, "meta": meta or {}}, path)


def read_weights_file(path: str | Path, fmt: str, what: str, model: str, error: type[InputError]) -> dict:
    """The checked contents of a weights file; ``what`` starts the messages ("relation
    weights"), ``model`` names the file kind expected ("relation model")."""
    path = Path(path)
    if not path.is_file():
        raise error(f"{what} {path}: no such file")
    try:
        blob = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # a corrupt or foreign file: one line, not a pickle traceback
        # torch's own message runs to several lines (advice on weights_only): keep its first.
        reason = (str(exc).strip().splitlines() or [""])[0][:200]
        raise error(f"{what} {path}: cannot load, not a weights file of this project "
                    f"({type(exc).__name__}: {reason})") from None
    if not isinstance(blob, dict) or blob.get("format") != fmt:
        raise error(f"{what} {path}: not a {model} file ({fmt})")
    return blob


def restore_net(blob: dict, net_type: type[SceneNet], what: str, path: str | Path,
                error: type[InputError]) -> tuple[SceneNet, dict]:
    """``(net in eval mode on the CPU, meta)``: ``net_type`` built from the stored config, then
    the saved tensors, subnormals flushed to zero (files written before the writer flushed them
    run at full speed too)."""
    try:
        net = net_type.from_config_dict(blob["config"])
        net.load_state_dict({k: flush_subnormals(v) for k, v in blob["state_dict"].items()})
    except (TypeError, ValueError, RuntimeError, KeyError) as exc:
        raise error(f"{what} {path}: does not match the model ({exc})") from None
    return net.eval(), dict(blob.get("meta", {}))
