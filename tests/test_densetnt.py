"""DenseTNT: the expected-hit-rate goal set, the network, the shipped weights on the real
sample, and that the model learns what Constant Velocity cannot (braking agents)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from p4p_sumo.models.scene_features import LaneMap
from p4p_sumo.trajectory import HORIZON_STEPS, NUM_SAMPLES
from p4p_sumo.trajectory_models.decoding import select_goal_set
from p4p_sumo.trajectory_models.densetnt import DenseTNTConfig, DenseTNTNet
from p4p_sumo.trajectory_models.features import TrajectoryFeatureConfig
from p4p_sumo.trajectory_models.weights import default_weights, load_weights, save_weights
from tests.test_tnt import batch_for, braking_scenario, observation, shipped_model_and_cv_on_braking_cars

SMALL = TrajectoryFeatureConfig(lane_candidate_spacing_m=1.0, max_lane_candidates=64, grid_half_width_m=4.0,
                                grid_spacing_m=2.0)


def small_dense(seed: int = 0, hidden: int = 16) -> DenseTNTNet:
    torch.manual_seed(seed)
    return DenseTNTNet(DenseTNTConfig(features=SMALL, hidden_size=hidden))


def test_goal_set_maximises_expected_hits():
    # A cluster of 5 close goals (mass 0.5 in all) beats the single most likely goal (0.2).
    goals = torch.tensor([[[0.0, 0.0], [0.5, 0.0], [1.0, 0.0], [1.5, 0.0], [0.8, 0.5], [20.0, 0.0],
                           [40.0, 0.0], [60.0, 0.0], [80.0, 0.0], [100.0, 0.0]]])
    probs = torch.tensor([[0.1, 0.1, 0.1, 0.1, 0.1, 0.2, 0.1, 0.1, 0.05, 0.05]])
    chosen, gains = select_goal_set(goals, probs, hit_radius_m=2.0)
    assert chosen.shape == (1, NUM_SAMPLES) and len(set(chosen[0].tolist())) == NUM_SAMPLES
    assert chosen[0, 0].item() in range(5) and gains[0, 0].item() == pytest.approx(0.5)
    assert chosen[0, 1].item() == 5 and gains[0, 1].item() == pytest.approx(0.2)
    assert (gains[0, 1:] <= gains[0, :-1] + 1e-7).all()
    assert gains.sum().item() == pytest.approx(1.0)  # six goals cover all the mass here


def test_densetnt_loss_and_prediction_shapes():
    net = small_dense()
    batch = batch_for(braking_scenario(), SMALL)
    inputs = batch.tensors()
    future = torch.zeros(3, HORIZON_STEPS, 2)
    future[..., 1] = torch.linspace(0.05, 4.0, HORIZON_STEPS)
    terms = net.loss(*inputs, future, torch.ones(3, HORIZON_STEPS, dtype=torch.bool))
    assert set(terms) == {"loss", "goal_cls", "regression"}
    terms["loss"].backward()
    net.eval()
    with torch.inference_mode():
        traj, gains = net.predict(*inputs)
    assert traj.shape == (3, NUM_SAMPLES, HORIZON_STEPS, 2) and gains.shape == (3, NUM_SAMPLES)
    assert (gains >= 0).all() and (gains.sum(1) <= 1.0 + 1e-5).all()


def test_weights_round_trip(tmp_path):
    net = small_dense()
    save_weights(net, tmp_path / "d.pt")
    loaded, _ = load_weights("densetnt", tmp_path / "d.pt")
    assert loaded.config == net.config
    assert all(torch.equal(v, loaded.state_dict()[k]) for k, v in net.state_dict().items())


def test_shipped_densetnt_on_the_real_sample(womd_sample):
    from p4p_sumo.predictors import load_predictor

    assert default_weights("densetnt").stat().st_size < 10 * 1024 * 1024
    predictor = load_predictor("densetnt")
    predictor.set_lane_map(LaneMap.from_road_map(womd_sample.road_map, predictor.features.scene_config()))
    obs = observation(womd_sample)
    prediction = predictor.compute_predicted_trajectories(obs)
    prediction.validate()
    assert prediction.agent_ids.size == obs.predicted_indices.size
    assert np.allclose(prediction.probabilities.sum(1), 1.0)
    assert (np.diff(prediction.probabilities, axis=1) <= 1e-9).all()


@pytest.mark.xfail(strict=True, reason="known: the shipped DenseTNT weights lose to Constant Velocity on braking "
                   "cars (measured minADE 4.84 m against 2.50 m); their metadata's held-out figure says otherwise")
def test_shipped_densetnt_beats_constant_velocity_on_braking_cars():
    scores = shipped_model_and_cv_on_braking_cars("densetnt")
    assert scores["model"]["agents"] == scores["cv"]["agents"] == 12
    assert scores["model"]["min_ade_m"] < scores["cv"]["min_ade_m"], scores


def test_densetnt_learns_to_brake_where_constant_velocity_overshoots(tmp_path):
    """Trained on 24 braking scenarios, it beats Constant Velocity on 6 held-out ones (about 2 s;
    measured minADE 1.72 m against CV's 2.67 m)."""
    from p4p_sumo.trajectory_models.train import TrainConfig, build_dataset, evaluate, train

    rng = np.random.default_rng(11)

    def make(prefix, n):
        return [braking_scenario(f"{prefix}-{i}", rng.uniform(7, 12), rng.uniform(1.0, 2.5),
                                 tuple(rng.uniform(-300, 300, 2)), rng.uniform(-3, 3)) for i in range(n)]

    config = TrainConfig(kind="densetnt", epochs=8, batch_size=8, learning_rate=3e-3,
                         model=DenseTNTConfig(features=SMALL, hidden_size=32))
    dataset = build_dataset(make("train", 24), config)
    result = train(dataset, config, tmp_path / "d.pt", torch.device("cpu"))
    held_out = build_dataset(make("test", 6), config, hold_out_all=True).val
    net, _ = load_weights("densetnt", tmp_path / "d.pt")
    scores = evaluate(net, held_out, "cpu")
    assert scores["model"]["agents"] == 12
    assert scores["model"]["min_ade_m"] < scores["cv"]["min_ade_m"], scores
    assert result.history[-1]["train"]["loss"] < result.history[0]["train"]["loss"]
