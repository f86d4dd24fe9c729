"""The closed loop's torch inference scope: subnormals flushed inside it, every setting restored
after it, and the shipped networks' outputs unchanged by the flushing, bit for bit, on scenes
whose activations do hold subnormal floats."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from p4p_sumo.converters.dataset import default_scenario_id, load_scenario
from p4p_sumo.models.scene_features import LaneMap
from p4p_sumo.predictors.base import PredictionInput
from p4p_sumo.process.torch_inference import subnormals_flushed, torch_inference
from p4p_sumo.trajectory_models.features import CandidateMap, build_agent_batch
from p4p_sumo.trajectory_models.weights import load_weights

TINY = torch.finfo(torch.float32).tiny


@pytest.fixture(autouse=True)
def _flush_support():
    if not torch.set_flush_denormal(True):
        pytest.skip("this CPU cannot flush subnormal floats (no SSE3)")
    torch.set_flush_denormal(False)


def test_scope_flushes_inside_and_restores_every_setting():
    threads = torch.get_num_threads()
    assert not subnormals_flushed() and not torch.is_inference_mode_enabled()
    with torch_inference(num_threads=1):
        assert subnormals_flushed() and torch.is_inference_mode_enabled()
        assert torch.get_num_threads() == 1
        assert torch.tensor([1e-39]).mul(1.0).item() == 0.0
    assert not subnormals_flushed() and torch.get_num_threads() == threads
    assert np.float32(1e-39) * np.float32(1.0) > 0  # numpy shares the CPU flag: it is back too
    with pytest.raises(RuntimeError):
        with torch_inference(num_threads=None):
            raise RuntimeError("a failing forward pass")
    assert not subnormals_flushed() and torch.get_num_threads() == threads


def test_the_probe_holds_when_imported_inside_a_flushing_scope():
    """The probe value is made from its bits, so a module first imported while subnormals are
    flushed still tells the two modes apart."""
    import importlib

    import p4p_sumo.process.torch_inference as scope_module

    torch.set_flush_denormal(True)
    try:
        fresh = importlib.reload(scope_module)
        assert fresh.subnormals_flushed()
    finally:
        torch.set_flush_denormal(False)
    assert not fresh.subnormals_flushed()


def test_a_scope_inside_a_flushing_caller_leaves_it_flushing():
    torch.set_flush_denormal(True)
    try:
        with torch_inference(num_threads=1):
            pass
        assert subnormals_flushed()
    finally:
        torch.set_flush_denormal(False)


def _scene_batch(scenario, features, step: int = 10):
    tracks = scenario.tracks
    window = slice(step - 10, step + 1)
    obs = PredictionInput(step, tracks.ids, tracks.object_types, tracks.states[:, window], tracks.valid[:, window],
                          scenario.sdc_track_index)
    lane_map = LaneMap.from_road_map(scenario.road_map, features.scene_config())
    rows = np.flatnonzero(obs.history_valid[:, -1])
    return build_agent_batch(obs.history, obs.history_valid, obs.object_types, rows, lane_map,
                             CandidateMap.from_lane_map(lane_map, features.lane_candidate_spacing_m), features)


def _subnormal_activations(net, tensors) -> int:
    """How many subnormal values the network's layers output on this batch (no flushing)."""
    count = 0

    def hook(_module, _inputs, output):
        nonlocal count
        if torch.is_tensor(output) and output.is_floating_point():
            a = output.abs()
            count += int(((a > 0) & (a < TINY)).sum())

    handles = [m.register_forward_hook(hook) for m in net.modules() if not list(m.children())]
    try:
        with torch.inference_mode():
            net.predict(*tensors)
    finally:
        for h in handles:
            h.remove()
    return count


@pytest.mark.parametrize(("kind", "source", "step"), [("tnt", "bundled", 10), ("tnt", "womd", 10), ("densetnt", "womd", 20)])
def test_flushing_changes_no_bit_of_the_shipped_models_predictions(kind, source, step, request):
    """(DenseTNT's activations are subnormal far more rarely than TNT's: 9 values at this step of
    the WOMD sample, none on the bundled default scene.)"""
    if source == "womd":
        scenario = request.getfixturevalue("womd_sample")
    else:
        scenario = load_scenario(None, default_scenario_id(None))
    net, _ = load_weights(kind, None)
    net.eval()
    tensors = _scene_batch(scenario, net.config.features, step).tensors("cpu")
    assert _subnormal_activations(net, tensors) > 0  # so flushing has something to change
    with torch.inference_mode():
        plain = net.predict(*tensors)
    with torch_inference(num_threads=1):
        flushed = net.predict(*tensors)
    for a, b in zip(plain, flushed):
        assert torch.equal(a, b)


def _flushing_seen_in_forward(net) -> list[bool]:
    seen: list[bool] = []
    net.register_forward_hook(lambda *_: seen.append(subnormals_flushed()))
    return seen


def test_the_closed_loop_predictors_run_their_networks_in_the_scope(womd_sample):
    """TNT / DenseTNT (one base class) and the relation predictor of ``p4p`` and the reactive
    agents flush subnormals during their forward pass, and only then."""
    from p4p_sumo.predictors import load_predictor
    from p4p_sumo.relation.model import RelationPredictor

    predictor = load_predictor("tnt")
    predictor.set_lane_map(LaneMap.from_road_map(womd_sample.road_map, predictor.features.scene_config()))
    seen = _flushing_seen_in_forward(predictor.net.encoder)
    tracks = womd_sample.tracks
    obs = PredictionInput(10, tracks.ids, tracks.object_types, tracks.states[:, :11], tracks.valid[:, :11],
                          womd_sample.sdc_track_index)
    predictor.compute_predicted_trajectories(obs)
    assert seen == [True] and not subnormals_flushed()

    relation = RelationPredictor.load()  # the process's shared net: the hook goes again after
    seen: list[bool] = []
    hook = relation.net.register_forward_hook(lambda *_: seen.append(subnormals_flushed()))
    ego = womd_sample.sdc_track_index
    others = [i for i in np.flatnonzero(tracks.valid[:, 10]) if i != ego][:3]
    try:
        relation.predict_yield_probability(tracks.states[:, :11], tracks.valid[:, :11], tracks.object_types,
                                           [ego] * len(others), others,
                                           relation.lane_map_from_road_map(womd_sample.road_map))
    finally:
        hook.remove()
    assert seen == [True] and not subnormals_flushed()
