"""Learned network building blocks shared by the project's models (relation predictor now,
TNT / DenseTNT later). Trained weights shipped with the package live in ``weights/``."""

from __future__ import annotations

from pathlib import Path

from p4p_sumo.models.vectornet import VectorNetConfig, VectorNetEncoder

WEIGHTS_DIR = Path(__file__).resolve().parent / "weights"

__all__ = ["WEIGHTS_DIR", "VectorNetConfig", "VectorNetEncoder"]
