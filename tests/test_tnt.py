"""TNT and what it shares with DenseTNT: agent-centric features and candidates, NMS selection,
the network, weights files, the run-time predictor, and the ``train tnt`` command."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
import torch

from p4p_sumo.scenario import STATE_DIM, Lane, LaneType, RoadMap, Scenario, StateColumn, Tracks, TrafficSignals
from p4p_sumo.evaluation.relevance import RelevanceRule
from p4p_sumo.predictors.base import PredictionInput
from p4p_sumo.models.scene_features import LaneMap, VectorColumn
from p4p_sumo.trajectory import HORIZON_STEPS, NUM_SAMPLES, TrajColumn
from p4p_sumo.trajectory_models.decoding import ranked_probabilities, samples_in_world, select_by_nms
from p4p_sumo.trajectory_models.features import (
    CandidateMap,
    TrajectoryFeatureConfig,
    agent_candidates,
    build_agent_scenes,
    collate_agents,
    thin_to_cap,
    thin_to_cap_per_agent,
    to_agent_frame,
    to_world_frame,
)
from p4p_sumo.trajectory_models.tnt import TNTConfig, TNTNet
from p4p_sumo.trajectory_models.weights import TrajectoryWeightsError, default_weights, load_weights, save_weights

STEPS = 91


def braking_scenario(scenario_id="brake", speed_mps=10.0, decel_mps2=1.5, offset=(0.0, 0.0), heading_rad=0.0) -> Scenario:
    """Track 0 drives along a straight lane at ``speed_mps``; track 1 on a parallel lane brakes
    at ``decel_mps2`` from step 0 until it stops (Constant Velocity overshoots it); track 2 is
    a standing pedestrian. ``offset`` / ``heading_rad`` move and turn the whole scene."""
    t = np.arange(STEPS) * 0.1
    c, s = np.cos(heading_rad), np.sin(heading_rad)

    def along(start, lateral, dist, speed, length=4.5, width=2.0):
        states = np.zeros((STEPS, STATE_DIM))
        x, y = start + dist, np.full(STEPS, lateral)
        states[:, StateColumn.X] = offset[0] + c * x - s * y
        states[:, StateColumn.Y] = offset[1] + s * x + c * y
        states[:, StateColumn.HEADING] = heading_rad
        states[:, StateColumn.VX], states[:, StateColumn.VY] = c * speed, s * speed
        states[:, StateColumn.LENGTH], states[:, StateColumn.WIDTH], states[:, StateColumn.HEIGHT] = length, width, 1.5
        return states

    v_brake = np.maximum(speed_mps - decel_mps2 * t, 0.0)
    d_brake = np.concatenate([[0.0], np.cumsum(0.5 * (v_brake[1:] + v_brake[:-1]) * 0.1)])
    states = np.stack([
        along(-60.0, 0.0, speed_mps * t, np.full(STEPS, speed_mps)),
        along(-40.0, 3.5, d_brake, v_brake),
        along(10.0, 8.0, 0.0 * t, np.zeros(STEPS), 0.6, 0.6),
    ])
    tracks = Tracks(np.array([7, 8, 9]), np.array([1, 1, 2], dtype=np.int8), states, np.ones((3, STEPS), dtype=bool))
    line = np.linspace(-150.0, 150.0, 601)
    lanes = {}
    for lane_id, lateral in ((1, 0.0), (2, 3.5)):
        x, y = line, np.full_like(line, lateral)
        pts = np.stack([offset[0] + c * x - s * y, offset[1] + s * x + c * y, np.zeros_like(line)], axis=1)
        lanes[lane_id] = Lane(lane_id, pts, LaneType.SURFACE_STREET, 15.0, False)
    signals = TrafficSignals(np.zeros(0, dtype=np.int64), np.zeros((STEPS, 0), dtype=np.int8), np.zeros((0, 3)))
    scenario = Scenario(scenario_id, t, 10, 0, tracks, [7, 8], [0, 1], RoadMap(lanes=lanes), signals)
    scenario.validate()
    return scenario


def observation(scenario: Scenario, step: int = 10) -> PredictionInput:
    tr = scenario.tracks
    w = slice(step - 10, step + 1)
    return PredictionInput(step, tr.ids, tr.object_types, tr.states[:, w], tr.valid[:, w], scenario.sdc_track_index)


SMALL = TrajectoryFeatureConfig(max_lane_candidates=48, grid_half_width_m=6.0)


def small_tnt(seed: int = 0, hidden: int = 16) -> TNTNet:
    torch.manual_seed(seed)
    return TNTNet(TNTConfig(features=SMALL, hidden_size=hidden, top_targets=12, train_scored_targets=6))


def batch_for(scenario: Scenario, config: TrajectoryFeatureConfig, rows=(0, 1, 2)):
    lane_map = LaneMap.from_road_map(scenario.road_map, config.scene_config())
    cmap = CandidateMap.from_lane_map(lane_map, config.lane_candidate_spacing_m)
    obs = observation(scenario)
    scenes = build_agent_scenes(obs.history, obs.history_valid, obs.object_types, np.array(rows), lane_map, cmap, config)
    return collate_agents(scenes, config.position_scale_m)


# -- frames and candidates --------------------------------------------------------------------


def test_agent_frame_round_trip_and_heading_along_plus_y():
    rng = np.random.default_rng(0)
    origin, heading = rng.uniform(-1000, 1000, (5, 2)), rng.uniform(-np.pi, np.pi, 5)
    pts = rng.uniform(-50, 50, (5, 7, 2)) + origin[:, None]
    assert np.allclose(to_world_frame(to_agent_frame(pts, origin, heading), origin, heading), pts)
    ahead = origin + 10.0 * np.stack([np.cos(heading), np.sin(heading)], -1)
    assert np.allclose(to_agent_frame(ahead[:, None], origin, heading)[:, 0], [0.0, 10.0])


def test_candidates_on_lanes_in_reach_plus_grid():
    scenario = braking_scenario(offset=(500.0, -300.0), heading_rad=0.7)
    config = TrajectoryFeatureConfig()
    lane_map = LaneMap.from_road_map(scenario.road_map, config.scene_config())
    cmap = CandidateMap.from_lane_map(lane_map, 1.0)
    gaps = np.hypot(*np.diff(cmap.points_xy, axis=0).T)
    assert np.median(gaps) == pytest.approx(1.0, abs=0.05)  # 2 m chunks cut at 1 m
    now = scenario.tracks.states[:, 10]
    cands = agent_candidates(cmap, now[:, :2], now[:, StateColumn.HEADING], np.array([10.0, 8.5, 0.0]), config)
    grid = len(config.grid_points_m())
    for c, lateral in zip(cands, (0.0, 3.5, 8.0)):
        lane, rest = c[c[:, 2] > 0], c[c[:, 2] == 0]
        assert len(rest) == grid and 0 < len(lane) <= config.max_lane_candidates
        assert (lane[:, 1] >= -config.behind_limit_m).all()  # never far behind
        assert np.isin(np.round(np.abs(lane[:, 0]), 1), [lateral, abs(3.5 - lateral)]).all()  # on the two lanes
    assert np.hypot(*cands[2][cands[2][:, 2] > 0, :2].T).max() <= config.min_reach_m + 1e-6


def test_thinning_spreads_points_evenly_under_the_cap():
    xy = np.stack(np.meshgrid(np.arange(0, 100.0), np.arange(0, 4.0)), -1).reshape(-1, 2)
    order = np.argsort(np.hypot(*xy.T), kind="stable")
    kept = order[thin_to_cap(xy[order], 1.0, 60)]
    assert len(kept) <= 60 and len(np.unique(kept)) == len(kept)
    assert xy[kept, 0].max() > 90  # far points survive, not only the nearest


def test_thinning_all_agents_at_once_keeps_what_thinning_each_agent_keeps():
    """``thin_to_cap_per_agent`` (run time: one sort per cell size for every agent) against
    ``thin_to_cap`` agent by agent: agents under the cap, thinned at the first cell size, at a
    later one, and dense enough to fall back to their first ``cap`` points; with no points; along a
    lane and back, where a cell's first point is that of its first run of points, not its second."""
    rng = np.random.default_rng(5)
    line = np.stack([np.arange(0, 300.0, 0.5), np.zeros(600)], -1)  # along a lane: first guess fits
    blob = rng.uniform(-100.0, 100.0, (500, 2))  # spread in 2D: needs larger cells than the first guess
    spread = rng.uniform(-1e4, 1e4, (400, 2))  # over 60 cells even at 64 spacings: the first ``cap`` points
    there_and_back = np.concatenate([line[:300], line[:300][::-1] + [0.0, 0.7]])  # a U-turn: each cell in two runs
    agents = [rng.uniform(-80, 80, (30, 2)), line, np.zeros((0, 2)), blob, spread, line[::-1] + 3.3, there_and_back]
    owner = np.concatenate([np.full(len(p), i) for i, p in enumerate(agents)])
    keep = thin_to_cap_per_agent(owner, np.concatenate(agents), len(agents), 2.0, 60)
    for i, points in enumerate(agents):
        assert np.flatnonzero(keep[owner == i]).tolist() == thin_to_cap(points, 2.0, 60).tolist(), f"agent {i}"
    assert keep[owner == 4].tolist() == [True] * 60 + [False] * 340 and keep[owner == 3].sum() <= 60


def test_agent_scene_puts_the_agent_in_slot_0_of_its_own_frame():
    batch = batch_for(braking_scenario(heading_rad=1.2, offset=(30.0, 40.0)), TrajectoryFeatureConfig())
    assert batch.vectors.shape[0] == 3 and batch.candidates.shape[-1] == 3
    end = batch.vectors[:, 0, -1, 2:4]  # the agent's last history vector ends at its position now
    assert np.allclose(end, 0.0, atol=1e-5)
    assert np.allclose(batch.vectors[:, 0, -1, 4:6], [0.0, 1.0], atol=1e-5)  # heading along +y


def test_batched_features_match_the_per_agent_scenes(womd_sample):
    """The run-time batch builder gives the training path's vectors and candidates."""
    from p4p_sumo.trajectory_models.features import build_agent_batch

    config = TrajectoryFeatureConfig()
    for scenario in (womd_sample, braking_scenario(heading_rad=2.5, offset=(-70.0, 10.0))):
        obs = observation(scenario)
        lane_map = LaneMap.from_road_map(scenario.road_map, config.scene_config())
        cmap = CandidateMap.from_lane_map(lane_map, config.lane_candidate_spacing_m)
        rows = np.flatnonzero(obs.history_valid[:, -1])
        scenes = build_agent_scenes(obs.history, obs.history_valid, obs.object_types, rows, lane_map, cmap, config)
        batch = build_agent_batch(obs.history, obs.history_valid, obs.object_types, rows, lane_map, cmap, config)
        slots = config.max_agents
        for i, scene in enumerate(scenes):
            n_agents = int((scene.vectors[:, :, VectorColumn.IS_LANE].max(axis=1) == 0).sum())
            assert np.allclose(batch.vectors[i, :n_agents], scene.vectors[:n_agents], atol=1e-5)
            assert not batch.vector_mask[i, n_agents:slots].any()
            lanes = scene.vectors.shape[0] - n_agents
            assert np.allclose(batch.vectors[i, slots : slots + lanes], scene.vectors[n_agents:], atol=1e-5)
            assert np.array_equal(batch.vector_mask[i, slots : slots + lanes], scene.vector_mask[n_agents:])
            k = scene.candidates.shape[0]
            assert np.allclose(batch.candidates[i, :k, :2] * config.position_scale_m, scene.candidates[:, :2], atol=1e-4)
            assert batch.candidate_mask[i].sum() == k
        torch.manual_seed(0)
        net = TNTNet(TNTConfig()).eval()
        packed = collate_agents(scenes, config.position_scale_m)
        with torch.inference_mode():
            a = net.agent_feature(*packed.tensors()[:3])
            b = net.agent_feature(*batch.tensors()[:3])
        assert torch.allclose(a, b, atol=1e-5)


# -- selection and samples ----------------------------------------------------------------------


def test_nms_keeps_distinct_end_points_in_score_order():
    ends = torch.tensor([[[0.0, 50.0], [0.5, 50.0], [10.0, 40.0], [0.0, 49.0], [-10.0, 40.0], [0.0, 20.0],
                          [0.0, 0.0], [5.0, 5.0], [30.0, 30.0]]])
    scores = torch.tensor([[9.0, 8.0, 7.0, 6.0, 5.0, 4.0, 3.0, 2.0, float("-inf")]])
    chosen = select_by_nms(ends, scores, distance_m=2.0)[0].tolist()
    assert chosen == [0, 2, 4, 5, 6, 7]  # 1 and 3 are 0's mode; 8 is absent
    few = select_by_nms(ends[:, :4], scores[:, :4], distance_m=2.0, k=3)[0].tolist()
    assert few == [0, 2, 1]  # fill with the best suppressed one


def test_samples_in_world_follow_the_positions():
    local = np.zeros((1, NUM_SAMPLES, HORIZON_STEPS, 2))
    local[..., 1] = 1.0 * np.arange(1, HORIZON_STEPS + 1)  # 10 m/s along the agent's heading
    local[0, 1] = 0.0  # standing still: keeps the current heading
    out = samples_in_world(local, np.array([[100.0, 200.0]]), np.array([np.pi / 2]))
    assert np.allclose(out[0, 0, -1, [TrajColumn.X, TrajColumn.Y]], [100.0, 280.0])
    assert np.allclose(out[0, 0, :, TrajColumn.SPEED], 10.0) and np.allclose(out[0, 0, :, TrajColumn.HEADING], np.pi / 2)
    assert np.allclose(out[0, 1, :, TrajColumn.SPEED], 0.0) and np.allclose(out[0, 1, :, TrajColumn.HEADING], np.pi / 2)
    p = ranked_probabilities(np.array([[0.5, 0.2, 0.3, 0.0, 0.0, 0.0]]))
    assert p.sum() == pytest.approx(1.0) and (np.diff(p[0]) <= 1e-12).all()


# -- the network -------------------------------------------------------------------------------


def test_tnt_loss_and_prediction_shapes():
    net = small_tnt()
    batch = batch_for(braking_scenario(), SMALL)
    inputs = batch.tensors()
    future = torch.zeros(3, HORIZON_STEPS, 2)
    future[..., 1] = torch.linspace(0.05, 4.0, HORIZON_STEPS)
    terms = net.loss(*inputs, future, torch.ones(3, HORIZON_STEPS, dtype=torch.bool))
    assert set(terms) == {"loss", "target_cls", "offset", "regression", "scoring"}
    terms["loss"].backward()
    assert all(torch.isfinite(p.grad).all() for p in net.parameters() if p.grad is not None)
    net.eval()
    with torch.inference_mode():
        traj, weights = net.predict(*inputs)
    assert traj.shape == (3, NUM_SAMPLES, HORIZON_STEPS, 2) and weights.shape == (3, NUM_SAMPLES)
    assert torch.allclose(weights.sum(1), torch.ones(3))


def test_batching_and_padding_do_not_change_predictions():
    net = small_tnt().eval()
    scenario = braking_scenario()
    alone = batch_for(scenario, SMALL, rows=(1,))
    together = batch_for(scenario, SMALL, rows=(0, 1, 2))
    with torch.inference_mode():
        a, _ = net.predict(*alone.tensors())
        b, _ = net.predict(*together.tensors())
    assert torch.allclose(a[0], b[1], atol=1e-5)


def test_weights_round_trip_and_bad_files(tmp_path):
    net = small_tnt()
    save_weights(net, tmp_path / "t.pt", meta={"note": "x"})
    loaded, meta = load_weights("tnt", tmp_path / "t.pt")
    assert meta["note"] == "x" and loaded.config == net.config
    assert all(torch.equal(v, loaded.state_dict()[k]) for k, v in net.state_dict().items())
    with pytest.raises(TrajectoryWeightsError, match="holds a tnt model"):
        load_weights("densetnt", tmp_path / "t.pt")
    with pytest.raises(TrajectoryWeightsError, match="no such file"):
        load_weights("tnt", tmp_path / "missing.pt")
    for junk in (b"junk", b"garbage\n"):  # the second makes torch's unpickler print a long advice
        (tmp_path / "junk.pt").write_bytes(junk)
        with pytest.raises(TrajectoryWeightsError, match="cannot load") as caught:
            load_weights("tnt", tmp_path / "junk.pt")
        assert "\n" not in str(caught.value) and "junk.pt" in str(caught.value)


# -- the predictor ------------------------------------------------------------------------------


def test_tnt_predictor_with_shipped_weights_ranks_six_samples_per_agent():
    from p4p_sumo.predictors import load_predictor

    assert default_weights("tnt").stat().st_size < 10 * 1024 * 1024
    scenario = braking_scenario(offset=(1000.0, 2000.0), heading_rad=-2.0)
    predictor = load_predictor("tnt", range_m=30.0)
    predictor.set_lane_map(LaneMap.from_road_map(scenario.road_map, predictor.features.scene_config()))
    obs = observation(scenario)
    first = predictor.compute_predicted_trajectories(obs)
    first.validate()
    assert first.agent_ids.tolist() == [8, 9]
    assert np.allclose(first.probabilities.sum(1), 1.0) and (np.diff(first.probabilities, axis=1) <= 1e-9).all()
    again = predictor.compute_predicted_trajectories(obs)
    assert np.array_equal(first.samples, again.samples)  # deterministic
    # The pedestrian is 70 m from the ego, out of range: Constant Velocity (standing still),
    # marked as a fallback (the result counts it and leaves it out of TNT's scores).
    assert np.allclose(first.samples[1, :, :, :2], obs.history[2, -1, :2])
    assert first.fallback.tolist() == [False, True]
    # By default the model predicts every agent the relevance rule admits: no fallback.
    every = load_predictor("tnt")
    every.set_lane_map(predictor._lane_map)
    by_model = every.compute_predicted_trajectories(obs)
    by_model.validate(obs)
    assert by_model.agent_ids.tolist() == [8, 9] and not by_model.fallback.any()
    np.testing.assert_allclose(by_model.samples[0], first.samples[0], atol=1e-3)  # the same model output
    assert not np.allclose(by_model.samples[1, :, :, :2], obs.history[2, -1, :2])  # the model's, not CV's
    # A run whose relevance rule stops at 30 m scores only the near agent: the model predicts it;
    # the pedestrian is still predicted (the planner sees it), by Constant Velocity, as a fallback.
    ruled = dataclasses.replace(obs, relevance=RelevanceRule(max_distance_m=30.0))
    assert obs.agent_ids[ruled.scored_indices].tolist() == [8]
    near_only = every.compute_predicted_trajectories(ruled)
    assert near_only.agent_ids.tolist() == [8, 9] and near_only.fallback.tolist() == [False, True]
    np.testing.assert_allclose(near_only.samples, first.samples, atol=1e-3)


def shipped_model_and_cv_on_braking_cars(kind: str) -> dict:
    """minADE/minFDE of the shipped ``kind`` weights and of Constant Velocity on six hand-built
    scenarios of cars braking to a stop (random speeds, decelerations, places and headings, fixed
    seed): measured here, not read back from the weights file's own metadata."""
    from p4p_sumo.trajectory_models.train import TrainConfig, build_dataset, evaluate

    rng = np.random.default_rng(5)
    scenarios = [braking_scenario(f"brake-{i}", rng.uniform(7, 12), rng.uniform(1.0, 2.5),
                                  tuple(rng.uniform(-300, 300, 2)), rng.uniform(-3, 3)) for i in range(6)]
    net, _ = load_weights(kind, None)
    held_out = build_dataset(scenarios, TrainConfig(kind=kind, model=net.config), hold_out_all=True).val
    return evaluate(net, held_out, "cpu")


def test_shipped_tnt_beats_constant_velocity_on_braking_cars():
    """A braking car is what Constant Velocity cannot predict (it holds the speed); measured
    0.72 m against CV's 2.50 m minADE (12 agents)."""
    scores = shipped_model_and_cv_on_braking_cars("tnt")
    assert scores["model"]["agents"] == scores["cv"]["agents"] == 12
    assert scores["model"]["min_ade_m"] < scores["cv"]["min_ade_m"], scores


def test_unknown_option_is_one_line(capsys):
    from p4p_sumo.predictors import UnknownPredictorError, load_predictor

    with pytest.raises(UnknownPredictorError):
        load_predictor("tnt", relation_threshold=0.3)


# -- the training command ----------------------------------------------------------------------


def write_braking(path, count, seed):
    from p4p_sumo.synth.records import scenario_bytes
    from p4p_sumo.converters.tfrecord import write_records

    rng = np.random.default_rng(seed)
    write_records(path, [
        scenario_bytes(braking_scenario(f"brake-{seed}-{i}", rng.uniform(7.0, 12.0), rng.uniform(1.0, 2.5),
                                        tuple(rng.uniform(-500, 500, 2)), rng.uniform(-np.pi, np.pi)))
        for i in range(count)
    ])


def test_train_tnt_command_writes_weights_metrics_and_resumes(tmp_path, capsys):
    from p4p_sumo.cli import main

    data = tmp_path / "brake.tfrecord"
    write_braking(data, 8, seed=1)
    out = tmp_path / "m" / "tnt.pt"
    args = ["train", "tnt", "--data", str(data), "--out", str(out), "--hidden-size", "16", "--device", "cpu",
            "--batch-size", "4"]
    assert main(args + ["--epochs", "1"]) == 0
    assert "minADE" in capsys.readouterr().out
    metrics = json.loads((tmp_path / "m" / "tnt.metrics.json").read_text())
    assert metrics["data"]["train_scenarios"] + metrics["data"]["val_scenarios"] == 8
    assert {"min_ade_m", "min_fde_m", "miss_rate"} <= set(metrics["val"]["model"]) and metrics["val"]["cv"]["agents"] > 0
    first = metrics["history"][0]
    assert main(args + ["--epochs", "2", "--resume", "--json"]) == 0
    json.loads(capsys.readouterr().out)
    metrics = json.loads((tmp_path / "m" / "tnt.metrics.json").read_text())
    assert [h["epoch"] for h in metrics["history"]] == [1, 2] and metrics["history"][0] == first
    net, _ = load_weights("tnt", out)
    assert net.config.hidden_size == 16
    assert main(args + ["--epochs", "3", "--resume", "--lr", "0.01"]) != 0
    assert "other options" in capsys.readouterr().err
    assert main(["train", "tnt", "--data", str(tmp_path / "none"), "--out", str(out)]) != 0
    assert "no such file" in capsys.readouterr().err


def test_training_is_deterministic_and_the_loss_falls(tmp_path):
    from p4p_sumo.trajectory_models.train import TrainConfig, build_dataset, train

    rng = np.random.default_rng(5)
    scenarios = [braking_scenario(f"det-{i}", rng.uniform(7, 12), rng.uniform(1, 2.5), tuple(rng.uniform(-99, 99, 2)),
                                  rng.uniform(-3, 3)) for i in range(6)]
    model = dataclasses.replace(TNTConfig(features=SMALL, top_targets=12, train_scored_targets=6), hidden_size=16)
    config = TrainConfig(kind="tnt", epochs=4, batch_size=4, learning_rate=3e-3, model=model)
    first = train(build_dataset(scenarios, config), config, tmp_path / "a.pt", torch.device("cpu"))
    second = train(build_dataset(scenarios, config), config, tmp_path / "b.pt", torch.device("cpu"))
    losses = [h["train"]["loss"] for h in first.history]
    assert losses == [h["train"]["loss"] for h in second.history]
    assert losses[-1] < 0.7 * losses[0]


def test_near_range_angle_normalization_is_normalize_angle_bit_for_bit():
    """``scenario.normalize_near_range_angles`` skips the ``mod`` for angles already in range:
    the bits of ``scenario.normalize_angle`` on in-range, out-of-range and edge values (+-pi,
    their neighbours, signed zeros, subnormals, huge values, infinities, NaN)."""
    from p4p_sumo.scenario import normalize_angle
    from p4p_sumo.scenario import normalize_near_range_angles

    rng = np.random.default_rng(5)
    edges = np.array([np.pi, -np.pi, 0.0, -0.0, 2 * np.pi, -2 * np.pi, 3 * np.pi, -3 * np.pi, np.pi / 2, 5e-324, -5e-324,
                      1e300, -1e300, np.inf, -np.inf, np.nan])
    x = np.concatenate([rng.uniform(-np.pi, np.pi, 20_000), rng.uniform(-40.0, 40.0, 5_000), edges])
    x = np.concatenate([x, np.nextafter(x, np.inf), np.nextafter(x, -np.inf)]).reshape(3, -1)
    with np.errstate(invalid="ignore"):
        expected = normalize_angle(x)
    got = normalize_near_range_angles(x)
    assert got.shape == x.shape and np.array_equal(got.view(np.int64), expected.view(np.int64))
