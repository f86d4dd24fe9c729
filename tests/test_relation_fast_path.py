"""The relation predictor's one-ego path and the scene features' type lookup give the same bits
as the code they replaced (kept here as the reference), on the real WOMD sample."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from p4p_sumo.models import scene_features
from p4p_sumo.models.scene_features import Scene, VectorColumn, agent_vectors, build_scene
from p4p_sumo.process.torch_inference import torch_inference
from p4p_sumo.relation.features import SceneBatch, collate
from p4p_sumo.relation.model import YIELD, RelationPredictor
from p4p_sumo.scenario import ObjectType, StateColumn


def _padded_collate(scenes) -> SceneBatch:
    """``collate`` as it was for one scene too: copied into a zeroed padded batch. The padded
    path of ``collate`` itself, with a one-polyline scene after the longest as the second scene
    (so nothing is padded beyond the first), the first scene's rows cut out again."""
    if len(scenes) > 1:
        return collate(scenes)
    (s,) = scenes
    stub = Scene(s.vectors[:1], s.vector_mask[:1], np.zeros(0, dtype=np.int64), s.agent_indices[:1])
    both = collate([s, stub])
    n = s.target_slots.size
    return SceneBatch(both.vectors[:1], both.vector_mask[:1], both.polyline_mask[:1], both.pair_scene[:n],
                      both.pair_target_slot[:n])


def _reference_yield_probability(rel, history, valid, types, egos, agents, lane_map) -> np.ndarray:
    """``predict_yield_probability`` as it was: scenes grouped by ego, padded collate."""
    egos, agents = np.asarray(egos, dtype=np.int64), np.asarray(agents, dtype=np.int64)
    unique_egos = np.unique(egos)
    scenes = [build_scene(history, valid, types, int(e), agents[egos == e], lane_map, rel.feature_config)
              for e in unique_egos]
    batch = _padded_collate(scenes)
    with torch_inference(rel.num_threads):
        logits = rel.net.forward_batch(batch)
        p_yield = torch.softmax(logits, dim=-1)[:, YIELD].double().cpu().numpy()
    out = np.empty(egos.size)
    for k, e in enumerate(unique_egos):
        out[egos == e] = p_yield[batch.pair_scene == k]
    return out


def _womd_queries(scenario, step=10):
    history = scenario.tracks.states[:, step - 10 : step + 1]
    valid = scenario.tracks.valid[:, step - 10 : step + 1]
    now = np.flatnonzero(valid[:, -1])
    xy = history[now, -1, StateColumn.X : StateColumn.Y + 1]
    return history, valid, now, xy


def test_one_ego_queries_give_the_bits_of_the_grouped_path(womd_sample):
    rel = RelationPredictor.load()
    lane_map = rel.lane_map_from_road_map(womd_sample.road_map)
    types = womd_sample.tracks.object_types
    history, valid, now, xy = _womd_queries(womd_sample)
    checked = 0
    for ego in now[:: max(1, now.size // 12)]:
        d = np.hypot(*(xy - history[ego, -1, StateColumn.X : StateColumn.Y + 1]).T)
        near = now[(now != ego)][np.argsort(d[now != ego], kind="stable")]
        for targets in (near[:1], near[:3], near[:5], near[[2, 0, 2]] if near.size > 2 else near[:1]):
            egos = np.full(targets.size, ego)
            fast = rel.predict_yield_probability(history, valid, types, egos, targets, lane_map)
            ref = _reference_yield_probability(rel, history, valid, types, egos, targets, lane_map)
            assert fast.dtype == ref.dtype and fast.shape == ref.shape
            assert fast.tobytes() == ref.tobytes(), (ego, targets)
            checked += 1
    assert checked >= 20
    # Several egos still take the grouped path, with the same bits as before.
    egos = np.repeat(now[:3], 2)
    targets = np.array([now[3], now[4], now[4], now[5], now[0], now[6]])
    assert (rel.predict_yield_probability(history, valid, types, egos, targets, lane_map).tobytes()
            == _reference_yield_probability(rel, history, valid, types, egos, targets, lane_map).tobytes())


def test_one_scene_collate_equals_the_padded_copy(womd_sample):
    rel = RelationPredictor.load()
    lane_map = rel.lane_map_from_road_map(womd_sample.road_map)
    history, valid, now, _ = _womd_queries(womd_sample)
    scene = build_scene(history, valid, womd_sample.tracks.object_types, int(now[0]), now[1:4], lane_map,
                        rel.feature_config)
    as_float64 = Scene(scene.vectors.astype(np.float64), scene.vector_mask, scene.target_slots, scene.agent_indices)
    for one in (scene, as_float64):
        fast, ref = collate([one]), _padded_collate([one])
        for name in SceneBatch.__dataclass_fields__:
            a, b = getattr(fast, name), getattr(ref, name)
            assert a.dtype == b.dtype and a.shape == b.shape and np.array_equal(a, b), name
            assert a.flags.c_contiguous, name


def test_type_columns_equal_the_enum_lookup():
    codes = np.array([0, 1, 2, 3, 4, 1, 3, 2], dtype=np.int8)
    expected = [scene_features._TYPE_COLUMN.get(ObjectType(int(t)), VectorColumn.OTHER_AGENT) for t in codes]
    assert scene_features._type_columns(codes).tolist() == [int(c) for c in expected]
    assert scene_features._type_columns(np.zeros(0, dtype=np.int8)).shape == (0,)
    for bad in (5, -1):
        with pytest.raises(ValueError):
            scene_features._type_columns(np.array([1, bad]))


def test_agent_vectors_one_hot_types(womd_sample):
    """Every agent row carries exactly its type's one-hot column where its vectors are real."""
    history, valid, now, _ = _womd_queries(womd_sample)
    types = womd_sample.tracks.object_types[now]
    out, mask = agent_vectors(history[now], valid[now], types, now == now[0], history[now[0], -1, StateColumn.X : StateColumn.Y + 1],
                              float(history[now[0], -1, StateColumn.HEADING]), scene_features.FeatureConfig())
    one_hot = out[..., VectorColumn.VEHICLE : VectorColumn.OTHER_AGENT + 1]
    assert np.array_equal(one_hot.sum(axis=-1), mask.astype(np.float32))
    for row, t in enumerate(types):
        col = scene_features._TYPE_COLUMN.get(ObjectType(int(t)), VectorColumn.OTHER_AGENT)
        assert np.all(out[row, mask[row], col] == 1.0)
