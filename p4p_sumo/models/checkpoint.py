"""Training checkpoints shared by every training command (relation, TNT, DenseTNT).

One checkpoint per output file (``<out>.ckpt``) after every finished epoch: the model, the
optimiser, the epoch, the history and the best epoch so far, plus the training options. A
resumed run must have the same options except the epoch count (it may be raised), so a resumed
run equals an uninterrupted one. Loaded with ``weights_only=True`` like the weights.
"""

from __future__ import annotations

from pathlib import Path

import torch

from p4p_sumo.errors import InputError


def resumable_options(config_dict) -> dict | None:
    """The options a resumed run must share with its checkpoint (all but the epoch count)."""
    if not isinstance(config_dict, dict):
        return None
    return {k: v for k, v in config_dict.items() if k != "epochs"}


def save_checkpoint(path: Path, fmt: str, config_dict: dict, epoch: int, net: torch.nn.Module,
                    optimiser: torch.optim.Optimizer, history: list[dict], best: dict) -> None:
    torch.save({"format": fmt, "config": config_dict, "epoch": epoch,
                "model": {k: v.detach().cpu() for k, v in net.state_dict().items()},
                "optimizer": optimiser.state_dict(), "history": history, "best": best}, path)


def resume_from_checkpoint(path: Path, fmt: str, config_dict: dict, net: torch.nn.Module,
                           optimiser: torch.optim.Optimizer, error: type[InputError] = InputError
                           ) -> tuple[list[dict], dict, int]:
    """Load ``path`` into ``net`` and ``optimiser``; returns (history, best, first epoch to run).

    Raises ``error`` (one line) when the checkpoint was written with other options.
    """
    blob = torch.load(path, map_location="cpu", weights_only=True)
    if blob.get("format") != fmt or resumable_options(blob.get("config")) != resumable_options(config_dict):
        raise error(f"--resume: {path} was written with other options; remove it or match them")
    net.load_state_dict(blob["model"])
    optimiser.load_state_dict(blob["optimizer"])
    return list(blob["history"]), dict(blob["best"]), int(blob["epoch"]) + 1
