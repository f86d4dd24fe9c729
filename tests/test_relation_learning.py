"""The relation head learns: trained on generated scenarios (``p4p-sumo synth``), it beats the
majority class on held-out generated scenarios by a clear margin. Kept small (36 scenarios,
hidden size 32, 3 epochs): about 45 s on two idle CPU cores (measured 93.7% held-out accuracy
against a 52.0% majority class)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from p4p_sumo.relation.model import RelationModelConfig
from p4p_sumo.relation.train import TrainConfig, build_dataset, evaluate, train

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def generated_scenarios(tmp_path_factory):
    from p4p_sumo.converters.dataset import iter_all_scenarios
    from p4p_sumo.synth.generate import write_scenarios

    out = tmp_path_factory.mktemp("synth")
    write_scenarios(out, 36, seed=3, workers=2)
    return list(iter_all_scenarios([str(out)]))


def test_relation_head_beats_the_majority_class(generated_scenarios, tmp_path):
    config = TrainConfig(epochs=3, batch_size=16, seed=0, val_fraction=0.25,
                         model=RelationModelConfig(hidden_size=32))
    dataset = build_dataset(generated_scenarios, config)
    assert dataset.val_scenarios and not set(dataset.val_scenarios) & set(dataset.train_scenarios)
    result = train(dataset, config, tmp_path / "rel.pt", torch.device("cpu"))
    val = result.best["val"]["all"]
    assert val["pairs"] >= 30
    assert val["accuracy"] >= val["majority_accuracy"] + 0.15, val
    assert val["f1"] > 0.6
    from p4p_sumo.relation.model import load_weights

    net, meta = load_weights(tmp_path / "rel.pt")
    assert meta["val"] == result.best["val"]
    assert evaluate(net, dataset.val, "cpu")["all"]["accuracy"] == pytest.approx(val["accuracy"])
    assert np.isfinite(result.history[-1]["train_loss"])
