"""What the project's learned models (the relation predictor, TNT, DenseTNT) share, below both
model packages: the scene vectors (``scene_features``, numpy only), the VectorNet encoder
(``vectornet``), nets built from a stored config (``scene_net``), weights files
(``weights_file``), the training loop (``training``, with its checkpoints in ``checkpoint``).
Trained weights shipped with the package live in ``weights/``.

Nothing here imports ``p4p_sumo.relation``, ``p4p_sumo.trajectory_models`` or the predictors,
and importing the package does not import torch (the scene features serve torch-free callers).
"""

from __future__ import annotations

from pathlib import Path

WEIGHTS_DIR = Path(__file__).resolve().parent / "weights"

__all__ = ["WEIGHTS_DIR"]
