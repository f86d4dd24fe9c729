"""Round 12 (second wave) rewrites of two run-time paths, checked against what they replaced:
``PolylineMemo.features``' lookup (einsum hashes, a search in hash order, row takes, padded
slots alone zeroed) finds exactly the polylines whose bytes recur from the last step, and
``build_agent_batch``'s vectors (one array, the memo's kept lanes gathered into its lane slots)
have the bytes of concatenating the agent slots and the lane slots."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from p4p_sumo.converters.dataset import load_scenario
from p4p_sumo.models import polyline_memo
from p4p_sumo.models.polyline_memo import PolylineMemo
from p4p_sumo.models.scene_features import LaneMap
from p4p_sumo.predictors import load_predictor
from p4p_sumo.predictors.base import PredictionInput
from p4p_sumo.process.torch_inference import torch_inference
from p4p_sumo.scenario import StateColumn
from p4p_sumo.trajectory_models.features import CandidateMap, FrameMemo, build_agent_batch, lane_vectors
from p4p_sumo.trajectory_models.weights import load_weights

SCENE = "52496964e7a7cf4c"  # 95 agents, most of them queued


def _observation(scenario, step: int) -> PredictionInput:
    tracks = scenario.tracks
    window = slice(step - 10, step + 1)
    return PredictionInput(step, tracks.ids, tracks.object_types, tracks.states[:, window], tracks.valid[:, window],
                           scenario.sdc_track_index)


@pytest.fixture(scope="module")
def steps():
    """(features config, lane map, candidate map, [(observation, rows)]) for four steps, the last two
    with a different set of agents (some new to the memos)."""
    scenario = load_scenario(None, SCENE)
    features = load_predictor("tnt").features
    lane_map = LaneMap.from_road_map(scenario.road_map, features.scene_config())
    cmap = CandidateMap.from_lane_map(lane_map, features.lane_candidate_spacing_m)
    out = []
    for step, pick in ((10, slice(0, 60)), (11, slice(0, 60)), (12, slice(20, None)), (13, slice(20, None))):
        obs = _observation(scenario, step)
        out.append((obs, np.flatnonzero(obs.history_valid[:, -1])[pick]))
    return features, lane_map, cmap, out


def test_batch_vectors_are_the_agent_slots_then_the_lane_slots(steps):
    features, lane_map, cmap, observed = steps
    sc = features.scene_config()
    memo = FrameMemo()
    gathered_in_place = 0
    for obs, rows in observed:
        batch = build_agent_batch(obs.history, obs.history_valid, obs.object_types, rows, lane_map, cmap, features, memo)
        plain = build_agent_batch(obs.history, obs.history_valid, obs.object_types, rows, lane_map, cmap, features)
        now = obs.history[rows, -1]
        a = np.pi / 2.0 - now[:, StateColumn.HEADING].astype(np.float64)
        lanes, _ = lane_vectors(lane_map, now[:, [StateColumn.X, StateColumn.Y]].astype(np.float64), np.cos(a), np.sin(a), sc)
        concatenated = np.concatenate([plain.vectors[:, : sc.max_agents], lanes], axis=1)
        for made in (batch.vectors, plain.vectors):
            assert made.flags.c_contiguous and made.dtype == np.float32
            assert made.shape == concatenated.shape and made.tobytes() == concatenated.tobytes()
        gathered_in_place += np.shares_memory(memo._last[0], batch.vectors)
    assert gathered_in_place >= 2  # the steps with kept agents gathered their lanes into the batch


def _bytes_of_real_polylines(vectors: torch.Tensor, vector_mask: torch.Tensor, polyline_mask: torch.Tensor) -> list[bytes]:
    b, p = polyline_mask.shape
    flat_v, flat_m = vectors.reshape(b * p, -1).numpy(), vector_mask.reshape(b * p, -1).numpy()
    return [flat_v[i].tobytes() + flat_m[i].tobytes() for i in np.flatnonzero(polyline_mask.reshape(-1).numpy())]


def test_memo_finds_exactly_the_polylines_that_recur(steps, monkeypatch):
    """Passes of 32 agents, as the predictor runs them: a polyline is found kept if and only if its
    bytes were a real polyline's at the step before (counted by brute force), the hashes are the
    integer product ``words @ weights`` they were defined as, and the features are the subgraph's."""
    features, lane_map, cmap, observed = steps
    subgraph = load_weights("tnt", None)[0].encoder.subgraph
    memo, frame_memo = PolylineMemo(), FrameMemo()
    hashes_checked = 0
    weights_of = polyline_memo._hash_weights
    last_step: set[bytes] = set()
    expected_found = 0
    with torch_inference(num_threads=1):
        for obs, rows in observed:
            batch = build_agent_batch(obs.history, obs.history_valid, obs.object_types, rows, lane_map, cmap, features,
                                      frame_memo)
            vectors, vector_mask, polyline_mask = batch.tensors("cpu")[:3]
            memo.begin_step()
            this_step: set[bytes] = set()
            for start in range(0, vectors.shape[0], 32):
                part = slice(start, start + 32)
                kept = memo.features(subgraph, vectors[part], vector_mask[part], polyline_mask[part])
                whole = subgraph(vectors[part], vector_mask[part]) * polyline_mask[part].unsqueeze(-1)
                assert torch.equal(kept.view(torch.int32), whole.view(torch.int32))
                polylines = _bytes_of_real_polylines(vectors[part], vector_mask[part], polyline_mask[part])
                expected_found += sum(key in last_step for key in polylines)
                this_step.update(polylines)
                call = memo._step[-1]
                assert np.array_equal(call.hashes, (call.words @ weights_of(call.words.shape[1]))[call.real])
                hashes_checked += call.hashes.size
            last_step = this_step
    assert hashes_checked and memo.found == expected_found and memo.found > 0.3 * memo.polylines
