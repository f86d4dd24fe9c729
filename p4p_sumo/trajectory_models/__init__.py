"""Learned target-driven trajectory predictors, TNT (Zhao et al. 2020) and DenseTNT (Gu et al.
2021), on the project's VectorNet encoder (``p4p_sumo.models.vectornet``).

Both work agent-centric: every predicted agent gets its own small scene (its history, its
nearest neighbours and the nearest lane chunks) in a frame centred on it with its heading along
+y, and all agents of a step go through the network as one batch. They differ in how they pick
where the agent will be in 8 s:

* TNT scores a sparse set of target candidates (lane centre-line points plus a coarse grid
  around the agent), regresses an offset per candidate, completes a trajectory per top target,
  scores the trajectories and keeps 6 by non-maximum suppression on their end points;
* DenseTNT scores a dense set of goal points (lane points at 1 m, plus the grid) with
  attention to the scene, without anchors or offsets, then picks the 6 goals that maximise the
  expected hit rate under that goal distribution, and completes a trajectory per goal.

Modules, one concept each: ``features`` (agent-centric scenes, candidates and futures),
``tnt`` and ``densetnt`` (the networks and their losses), ``decoding`` (selection of 6 and
samples in the world frame), ``metrics`` (minADE / minFDE / miss rate), ``weights`` (files),
``predictor`` (the run-time ``Predictor``), ``train`` (``p4p-sumo train tnt|densetnt``).
See ``docs/trajectory_predictors.md``.
"""

from __future__ import annotations

import importlib

# Lazy exports: importing the package (e.g. the features, numpy only) must not pull in torch.
_EXPORTS = {
    "TrajectoryFeatureConfig": "p4p_sumo.trajectory_models.features",
    "TNTConfig": "p4p_sumo.trajectory_models.tnt",
    "TNTNet": "p4p_sumo.trajectory_models.tnt",
    "DenseTNTConfig": "p4p_sumo.trajectory_models.densetnt",
    "DenseTNTNet": "p4p_sumo.trajectory_models.densetnt",
    "load_weights": "p4p_sumo.trajectory_models.weights",
    "save_weights": "p4p_sumo.trajectory_models.weights",
    "LearnedTrajectoryPredictor": "p4p_sumo.trajectory_models.predictor",
}


def __getattr__(name: str):
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = sorted(_EXPORTS)
