"""The relation network's inference path (``RelationNet.forward_batch``: the last global layer
computes only the polylines the head reads, ``query_rows``) gives the bits of the full encoding
(``forward`` without ``first_rows``, the path training uses), on the real WOMD sample's scenes."""

from __future__ import annotations

import numpy as np
import torch

from p4p_sumo.models.scene_features import build_scene
from p4p_sumo.models.vectornet import FIRST_ROWS
from p4p_sumo.process.torch_inference import torch_inference
from p4p_sumo.relation.features import collate
from p4p_sumo.relation.model import RelationPredictor, batch_tensors, query_rows
from p4p_sumo.scenario import StateColumn


def _scenes(rel, scenario, step=10):
    """``(ego, targets, scene)`` from a dozen egos of ``scenario`` at ``step``, with 1, 3, 5 and
    20 nearest targets (20 puts slots past ``FIRST_ROWS``), and a repeated target."""
    history = scenario.tracks.states[:, step - 10 : step + 1]
    valid = scenario.tracks.valid[:, step - 10 : step + 1]
    types = scenario.tracks.object_types
    lane_map = rel.lane_map_from_road_map(scenario.road_map)
    now = np.flatnonzero(valid[:, -1])
    xy = history[now, -1, StateColumn.X : StateColumn.Y + 1]
    for ego in now[:: max(1, now.size // 12)]:
        others = now != ego
        d = np.hypot(*(xy[others] - history[ego, -1, StateColumn.X : StateColumn.Y + 1]).T)
        near = now[others][np.argsort(d, kind="stable")]
        for targets in (near[:1], near[:3], near[:5], near[:20], near[[2, 0, 2]] if near.size > 2 else near[:1]):
            yield build_scene(history, valid, types, int(ego), targets, lane_map, rel.feature_config)


def test_forward_batch_gives_the_bits_of_the_full_encoding(womd_sample):
    rel = RelationPredictor.load()
    net = rel.net
    scenes = list(_scenes(rel, womd_sample))
    batches = [collate([s]) for s in scenes] + [collate(scenes[i : i + 3]) for i in range(0, len(scenes), 7)]
    shortened = past_first_rows = 0
    with torch_inference(rel.num_threads):
        for batch in batches:
            rows = query_rows(batch)
            assert rows >= FIRST_ROWS and rows > int(batch.pair_target_slot.max())
            shortened += rows < batch.vectors.shape[1]
            past_first_rows += rows > FIRST_ROWS
            fast = net.forward_batch(batch)
            full = net(*batch_tensors(batch, "cpu"))
            assert fast.dtype == full.dtype and fast.shape == full.shape
            assert torch.equal(fast, full), (batch.vectors.shape, batch.pair_target_slot)
    # The shortcut was taken (fewer rows than polylines), also with slots past FIRST_ROWS.
    assert shortened >= 40 and past_first_rows >= 5


def test_query_rows_covers_every_queried_slot():
    class Batch:
        def __init__(self, slots):
            self.pair_target_slot = np.asarray(slots, dtype=np.int64)

    assert query_rows(Batch([1, 2, 3])) == FIRST_ROWS
    assert query_rows(Batch([FIRST_ROWS - 1])) == FIRST_ROWS
    assert query_rows(Batch([3, FIRST_ROWS])) == FIRST_ROWS + 1
    assert query_rows(Batch([])) == FIRST_ROWS
