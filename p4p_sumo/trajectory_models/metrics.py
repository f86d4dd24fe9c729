"""Open-loop displacement metrics of K-sample predictions: minADE, minFDE and miss rate.

One function for every predictor (TNT, DenseTNT and Constant Velocity are scored by the same
code on the same agents). Definitions (Argoverse / WOMD style):

* minADE: per agent, the smallest over the K samples of the mean distance to the logged
  position over the valid future steps; averaged over agents;
* minFDE: per agent, the smallest over the samples of the distance at the last step (8 s),
  which must be valid (the training examples are chosen so); averaged over agents;
* miss rate: share of agents whose minFDE exceeds ``MISS_THRESHOLD_M`` (2 m at 8 s).
"""

from __future__ import annotations

import numpy as np

MISS_THRESHOLD_M = 2.0


def per_agent_errors(samples_xy: np.ndarray, future_xy: np.ndarray, future_valid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(N, K, H, 2)`` samples, ``(N, H, 2)`` logged positions, ``(N, H)`` validity (last step
    valid) -> per-agent minADE and minFDE ``(N,)`` in metres."""
    err = np.linalg.norm(samples_xy - future_xy[:, None], axis=-1)  # (N, K, H)
    w = future_valid[:, None, :].astype(np.float64)
    ade = (err * w).sum(-1) / np.maximum(w.sum(-1), 1.0)  # (N, K)
    return ade.min(axis=1), err[..., -1].min(axis=1)


def summarise(min_ade_m: np.ndarray, min_fde_m: np.ndarray) -> dict:
    """Mean minADE / minFDE and the miss rate of per-agent errors (None when there are none)."""
    n = int(min_ade_m.size)
    if n == 0:
        return {"agents": 0, "min_ade_m": None, "min_fde_m": None, "miss_rate": None}
    return {"agents": n, "min_ade_m": float(min_ade_m.mean()), "min_fde_m": float(min_fde_m.mean()),
            "miss_rate": float((min_fde_m > MISS_THRESHOLD_M).mean())}
