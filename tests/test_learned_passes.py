"""TNT / DenseTNT predict a crowded step in passes of ``AGENTS_PER_PASS`` agents
(``trajectory_models/predictor.py``: a step's memory stops growing with its agents): the passes
cover every agent once, and the predictions are bit for bit those of one pass, because the
matrix products' rows do not depend on the rest of the product when it is cut at multiples of
32 rows (checked here for every layer of the shipped nets)."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from torch.nn import functional as F

from p4p_sumo.converters.dataset import load_scenario
from p4p_sumo.models.scene_features import LaneMap
from p4p_sumo.predictors import load_predictor
from p4p_sumo.predictors.base import PredictionInput
from p4p_sumo.process.torch_inference import torch_inference
from p4p_sumo.trajectory_models import predictor as learned
from p4p_sumo.trajectory_models.predictor import AGENTS_PER_PASS, forward_passes
from p4p_sumo.trajectory_models.weights import load_weights


@pytest.mark.parametrize("n", [1, 5, 31, 32, 63, 64, 97, 98, 128, 300])
def test_passes_cover_every_agent_once_in_whole_blocks(n):
    passes = forward_passes(n)
    rows = np.concatenate([np.arange(n)[p] for p in passes])
    assert rows.tolist() == list(range(n))
    sizes = [p.stop - p.start for p in passes]
    if n < 2 * AGENTS_PER_PASS:
        assert sizes == [n]  # one pass, as before the passes existed
    else:
        assert set(sizes[:-1]) == {AGENTS_PER_PASS} and AGENTS_PER_PASS <= sizes[-1] < 2 * AGENTS_PER_PASS


@pytest.mark.parametrize("kind", ["tnt", "densetnt"])
def test_matrix_rows_do_not_depend_on_the_rest_of_the_product(kind):
    """The property the passes rely on, for every Linear of the shipped network: a product of
    M rows cut at multiples of 32 rows (the last part ending at M) gives the whole product's
    rows. Per-agent layers multiply one row per agent, the others a whole number of rows per
    agent (vectors, polylines, candidates, goals), so a pass of 32 agents is a multiple of 32
    rows in every layer. Cut elsewhere, a layer with one output can round the cut's last row
    differently (seen at 21 and 33 rows)."""
    net, _ = load_weights(kind, None)
    generator = torch.Generator().manual_seed(0)
    with torch_inference(num_threads=1):
        for name, layer in net.named_modules():
            if not isinstance(layer, torch.nn.Linear):
                continue
            for total in (33, 98, 3137, 21 * 215):
                x = torch.randn(total, layer.in_features, generator=generator)
                whole = F.linear(x, layer.weight, layer.bias)
                cuts = sorted({0, total, *range(32, total - 31, 32 * max(1, total // 320))})
                for start, stop in zip(cuts[:-1], cuts[1:]):
                    assert torch.equal(F.linear(x[start:stop], layer.weight, layer.bias), whole[start:stop]), \
                        f"{kind} {name}: rows {start}-{stop} of {total} differ"


def _observation(scenario, step: int = 10) -> PredictionInput:
    tracks = scenario.tracks
    window = slice(step - 10, step + 1)
    return PredictionInput(step, tracks.ids, tracks.object_types, tracks.states[:, window], tracks.valid[:, window],
                           scenario.sdc_track_index)


@pytest.mark.parametrize("kind", ["tnt", "densetnt"])
@pytest.mark.parametrize(("source", "agents_per_pass"), [("52496964e7a7cf4c", AGENTS_PER_PASS), ("womd", 16)])
def test_predictions_in_passes_equal_one_pass_bit_for_bit(kind, source, agents_per_pass, request, monkeypatch):
    """A busy bundled scene (95 agents: passes of 32 and 63) and the WOMD sample (passes of 16)."""
    scenario = request.getfixturevalue("womd_sample") if source == "womd" else load_scenario(None, source)
    predictor = load_predictor(kind)
    predictor.set_lane_map(LaneMap.from_road_map(scenario.road_map, predictor.features.scene_config()))
    obs = _observation(scenario)
    assert obs.scored_indices.size >= 2 * agents_per_pass
    predictor._polyline_memo = None  # every pass computes all its polylines (tests/test_polyline_memo.py keeps some)
    calls: list[int] = []
    predict = predictor.net.predict
    monkeypatch.setattr(predictor.net, "predict", lambda *t, **k: calls.append(t[0].shape[0]) or predict(*t, **k))
    monkeypatch.setattr(learned.forward_passes, "__defaults__", (10_000,))
    whole = predictor.compute_predicted_trajectories(obs)
    monkeypatch.setattr(learned.forward_passes, "__defaults__", (agents_per_pass,))
    parts = predictor.compute_predicted_trajectories(obs)
    assert len(calls) >= 3 and calls[0] == sum(calls[1:]) and set(calls[1:-1]) == {agents_per_pass}
    assert np.array_equal(whole.samples, parts.samples) and np.array_equal(whole.probabilities, parts.probabilities)
