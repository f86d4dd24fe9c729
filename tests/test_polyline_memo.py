"""The polyline subgraph's features kept from one step to the next (``models.polyline_memo``):
the encoder's output and the predictions are bit for bit those of running the subgraph on
every polyline, on a bundled scene whose standing agents' polylines recur step after step."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from p4p_sumo.converters.dataset import load_scenario
from p4p_sumo.models import polyline_memo
from p4p_sumo.models.polyline_memo import MIN_POLYLINES, PolylineMemo
from p4p_sumo.models.scene_features import LaneMap
from p4p_sumo.predictors import load_predictor
from p4p_sumo.predictors.base import PredictionInput
from p4p_sumo.process.torch_inference import torch_inference
from p4p_sumo.trajectory_models.features import build_agent_batch
from p4p_sumo.trajectory_models.weights import load_weights

SCENE = "52496964e7a7cf4c"  # 95 agents, most of them queued: a third to two thirds of the polylines recur


@pytest.fixture(scope="module")
def scene():
    return load_scenario(None, SCENE)


def _observation(scenario, step: int) -> PredictionInput:
    tracks = scenario.tracks
    window = slice(step - 10, step + 1)
    return PredictionInput(step, tracks.ids, tracks.object_types, tracks.states[:, window], tracks.valid[:, window],
                           scenario.sdc_track_index)


def _batches(scenario, kind: str, steps) -> list[tuple[torch.Tensor, ...]]:
    """The scene inputs (vectors, vector mask, polyline mask) of every agent valid now, per step."""
    predictor = load_predictor(kind)
    lane_map = LaneMap.from_road_map(scenario.road_map, predictor.features.scene_config())
    predictor.set_lane_map(lane_map)
    out = []
    for step in steps:
        obs = _observation(scenario, step)
        rows = np.flatnonzero(obs.history_valid[:, -1])
        batch = build_agent_batch(obs.history, obs.history_valid, obs.object_types, rows, lane_map,
                                  predictor._candidate_map, predictor.features)
        out.append(tuple(batch.tensors("cpu")[:3]))
    return out


def _same_bits(a: torch.Tensor, b: torch.Tensor) -> bool:
    return a.shape == b.shape and torch.equal(a.view(torch.int32), b.view(torch.int32))


@pytest.mark.parametrize("kind", ["tnt", "densetnt"])
def test_kept_features_are_the_subgraph_bits(scene, kind):
    """Three steps in passes of 32 agents (as the predictor runs them): the kept and the freshly
    computed polylines' features equal the whole subgraph's, and polylines are found."""
    net, _ = load_weights(kind, None)
    subgraph = net.encoder.subgraph
    memo = PolylineMemo()
    with torch_inference(num_threads=1):
        for vectors, vector_mask, polyline_mask in _batches(scene, kind, (10, 11, 12)):
            memo.begin_step()
            for start in range(0, vectors.shape[0], 32):
                part = slice(start, start + 32)
                whole = subgraph(vectors[part], vector_mask[part]) * polyline_mask[part].unsqueeze(-1)
                kept = memo.features(subgraph, vectors[part], vector_mask[part], polyline_mask[part])
                assert _same_bits(whole, kept)
    assert memo.found > 0.3 * memo.polylines  # standing agents: their polylines were found kept


def test_a_few_new_polylines_are_padded_and_a_hash_collision_is_a_miss(scene, monkeypatch):
    """Fewer new polylines than ``MIN_POLYLINES`` (the subgraph runs on a padded batch), and a
    hash that is the same for every polyline (every lookup collides: the bytes decide)."""
    net, _ = load_weights("tnt", None)
    subgraph = net.encoder.subgraph
    vectors, vector_mask, polyline_mask = _batches(scene, "tnt", (10,))[0]
    vectors, vector_mask, polyline_mask = vectors[:32], vector_mask[:32], polyline_mask[:32]
    changed = vectors.clone()
    changed[:3, 1, :, :2] += 0.25  # three polylines moved: new
    for colliding, weights in ((False, polyline_memo._hash_weights), (True, lambda n: np.zeros(n, dtype=np.int64))):
        monkeypatch.setattr(polyline_memo, "_hash_weights", weights)
        memo = PolylineMemo()
        with torch_inference(num_threads=1):
            memo.features(subgraph, vectors, vector_mask, polyline_mask)
            memo.begin_step()
            calls: list[int] = []
            forward = type(subgraph).forward
            monkeypatch.setattr(type(subgraph), "forward", lambda self, v, m: calls.append(v.shape[0]) or forward(self, v, m))
            kept = memo.features(subgraph, changed, vector_mask, polyline_mask)
            monkeypatch.setattr(type(subgraph), "forward", forward)
            whole = subgraph(changed, vector_mask) * polyline_mask.unsqueeze(-1)
        assert _same_bits(whole, kept)
        real = int(polyline_mask.sum())
        if not colliding:
            assert calls == [MIN_POLYLINES] and memo.found == real - 3
        else:  # one kept polyline has the colliding hash looked up: it alone is found (where it recurs)
            assert memo.found <= 1 and calls == [real - memo.found]


@pytest.mark.parametrize("kind", ["tnt", "densetnt"])
def test_predictions_with_kept_polylines_equal_those_without(scene, kind):
    """The predictor over consecutive steps, with its memo and without one."""
    with_memo, without = load_predictor(kind), load_predictor(kind)
    for predictor in (with_memo, without):
        predictor.set_lane_map(LaneMap.from_road_map(scene.road_map, predictor.features.scene_config()))
    without._polyline_memo = None
    for step in (10, 11):
        obs = _observation(scene, step)
        a, b = with_memo.compute_predicted_trajectories(obs), without.compute_predicted_trajectories(obs)
        assert np.array_equal(a.samples, b.samples) and np.array_equal(a.probabilities, b.probabilities)
    assert with_memo._polyline_memo.found > 0


@pytest.mark.parametrize("kind", ["tnt", "densetnt"])
def test_subgraph_products_compute_a_row_the_same_in_any_batch(kind):
    """The property the memo relies on, for the subgraph's products as it computes them (the
    first Linear, and each later layer's two halves): a row gathered with any others into a
    batch of ``MIN_POLYLINES`` rows or more (vectors: ten rows per polyline) has the bits it has
    in the whole batch."""
    net, _ = load_weights(kind, None)
    generator = torch.Generator().manual_seed(0)
    layers = net.encoder.subgraph.layers
    h = layers[0][0].out_features
    products = [lambda x: torch.nn.functional.linear(x, layers[0][0].weight, layers[0][0].bias)]
    for layer in list(layers)[1:]:
        weight = layer[0].weight
        products += [lambda x, w=weight: x @ w[:, :h].T, lambda x, w=weight: x @ w[:, h:].T]
    with torch_inference(num_threads=1):
        for product in products:
            width = layers[0][0].in_features if product is products[0] else h
            x = torch.randn(3000, width, generator=generator)
            whole = product(x)
            for size in (MIN_POLYLINES, 17, 31, 100, 999, 2990):
                rows = torch.randperm(3000, generator=generator)[:size].sort().values
                assert _same_bits(product(x.index_select(0, rows)), whole.index_select(0, rows)), f"{kind}: {size} rows"
