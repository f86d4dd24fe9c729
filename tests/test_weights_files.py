"""Weights files hold no subnormal floats: they make CPU inference many times slower (one TNT
scoring layer ran 56x slower) for no difference in what the model predicts."""

from __future__ import annotations

import pytest
import torch

from p4p_sumo.models import WEIGHTS_DIR
from p4p_sumo.models.weights_file import flush_subnormals
from p4p_sumo.trajectory_models.weights import load_weights, save_weights

TINY = torch.finfo(torch.float32).tiny  # the smallest normal float32, 1.2e-38


def _subnormal_count(state_dict) -> int:
    return sum(int(((v != 0) & (v.abs() < TINY)).sum()) for v in state_dict.values() if v.is_floating_point())


@pytest.mark.parametrize("name", ["relation", "tnt", "densetnt"])
def test_no_shipped_weight_is_subnormal(name):
    blob = torch.load(WEIGHTS_DIR / f"{name}.pt", map_location="cpu", weights_only=True)
    assert _subnormal_count(blob["state_dict"]) == 0


def test_flush_sets_only_subnormals_to_zero():
    t = torch.tensor([0.0, TINY / 4, -TINY / 2, TINY, -1e-30, 3.5, -2.0])
    expected = t.clone()
    expected[1:3] = 0.0
    assert torch.equal(flush_subnormals(t), expected)
    ints = torch.tensor([1, 2, 3])
    assert flush_subnormals(ints) is ints


def test_saving_and_loading_flush_subnormals(tmp_path):
    net, meta = load_weights("tnt")
    with torch.no_grad():
        first = next(p for p in net.parameters() if p.numel() > 4)
        first.view(-1)[:3] = torch.tensor([TINY / 8, -TINY / 3, 0.25])
    assert _subnormal_count(net.state_dict()) == 2
    old = {"state_dict": net.state_dict()}
    path = tmp_path / "tnt.pt"
    save_weights(net, path, meta)
    assert _subnormal_count(torch.load(path, weights_only=True)["state_dict"]) == 0
    # A file written before the writer flushed them: loading flushes them.
    blob = torch.load(path, weights_only=True)
    blob["state_dict"] = old["state_dict"]
    torch.save(blob, path)
    assert _subnormal_count(torch.load(path, weights_only=True)["state_dict"]) == 2
    loaded, _ = load_weights("tnt", path)
    assert _subnormal_count(loaded.state_dict()) == 0
    assert next(p for p in loaded.parameters() if p.numel() > 4).view(-1)[2].item() == 0.25
