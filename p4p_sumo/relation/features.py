"""The relation predictor's batches: scenes (``p4p_sumo.models.scene_features``) padded to a
common size, with every (scene, target agent) pair as one query for the pair head.

Why here and not with the scenes: only the relation predictor asks about target agents of a
scene; TNT / DenseTNT batch their agent scenes with candidates instead
(``p4p_sumo.trajectory_models.features``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from p4p_sumo.models.scene_features import VECTOR_DIM, Scene


@dataclass(frozen=True)
class SceneBatch:
    """Scenes padded to a common number of polylines, plus the (scene, target slot) queries."""

    vectors: np.ndarray  # (B, P, V, VECTOR_DIM) float32
    vector_mask: np.ndarray  # (B, P, V) bool
    polyline_mask: np.ndarray  # (B, P) bool
    pair_scene: np.ndarray  # (n,) int64
    pair_target_slot: np.ndarray  # (n,) int64


def collate(scenes: list[Scene]) -> SceneBatch:
    """Pad ``scenes`` to the longest and list every target of every scene as one query.

    One scene (every closed-loop query of one ego) needs no padding: its arrays are used as
    they are (``build_scene``'s are float32 and contiguous already), without the copy into a
    zeroed batch: the same values."""
    if len(scenes) == 1:
        s = scenes[0]
        vectors = np.ascontiguousarray(s.vectors, dtype=np.float32)[None]
        mask = np.ascontiguousarray(s.vector_mask, dtype=bool)[None]
        return SceneBatch(vectors, mask, mask.any(axis=-1),
                          np.zeros(s.target_slots.size, dtype=np.int64), s.target_slots.astype(np.int64))
    p = max(s.num_polylines for s in scenes)
    v = scenes[0].vectors.shape[1]
    vectors = np.zeros((len(scenes), p, v, VECTOR_DIM), dtype=np.float32)
    mask = np.zeros((len(scenes), p, v), dtype=bool)
    for i, s in enumerate(scenes):
        vectors[i, : s.num_polylines] = s.vectors
        mask[i, : s.num_polylines] = s.vector_mask
    pair_scene = np.concatenate([np.full(s.target_slots.size, i, dtype=np.int64) for i, s in enumerate(scenes)])
    pair_slot = np.concatenate([s.target_slots for s in scenes]).astype(np.int64)
    return SceneBatch(vectors, mask, mask.any(axis=-1), pair_scene, pair_slot)
