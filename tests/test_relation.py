"""Relation predictor: features, labels, the network and its weights, the training command."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from p4p_sumo.scenario import (
    STATE_DIM, Lane, LaneType, RoadMap, Scenario, StateColumn, Tracks, TrafficSignals,
)
from p4p_sumo.models.scene_features import (
    VECTOR_DIM, FeatureConfig, LaneMap, VectorColumn, build_scene, resample_polyline,
)
from p4p_sumo.relation.features import collate
from p4p_sumo.relation.labels import label_pairs
from p4p_sumo.relation.model import (
    DEFAULT_WEIGHTS, RelationModelConfig, RelationNet, RelationPredictor, RelationWeightsError, load_weights,
    save_weights,
)

STEPS = 91


def _track(start_xy, heading_rad, speed_mps, length_m=4.5, width_m=2.0):
    t = np.arange(STEPS) * 0.1
    states = np.zeros((STEPS, STATE_DIM))
    d = np.array([np.cos(heading_rad), np.sin(heading_rad)])
    states[:, StateColumn.X] = start_xy[0] + speed_mps * t * d[0]
    states[:, StateColumn.Y] = start_xy[1] + speed_mps * t * d[1]
    states[:, StateColumn.HEADING] = heading_rad
    states[:, StateColumn.VX], states[:, StateColumn.VY] = speed_mps * d
    states[:, StateColumn.LENGTH], states[:, StateColumn.WIDTH], states[:, StateColumn.HEIGHT] = length_m, width_m, 1.5
    return states


def crossing_scenario(scenario_id="cross", east_speed=10.0, north_speed=5.0, offset=(0.0, 0.0)) -> Scenario:
    """Track 0 drives east along y=0, track 1 north along x=0, both from 40 m before (0, 0);
    track 2 is a pedestrian standing off both roads. ``offset`` moves the whole scene."""
    ox, oy = offset
    states = np.stack([
        _track((ox - 40.0, oy), 0.0, east_speed),
        _track((ox, oy - 40.0), np.pi / 2, north_speed),
        _track((ox + 20.0, oy + 20.0), 0.0, 0.0, 0.6, 0.6),
    ])
    tracks = Tracks(np.array([7, 8, 9]), np.array([1, 1, 2], dtype=np.int8), states, np.ones((3, STEPS), dtype=bool))
    line = np.linspace(-100.0, 100.0, 401)
    zeros = np.zeros_like(line)
    lanes = {
        1: Lane(1, np.stack([line + ox, zeros + oy, zeros], axis=1), LaneType.SURFACE_STREET, 10.0, False),
        2: Lane(2, np.stack([zeros + ox, line + oy, zeros], axis=1), LaneType.SURFACE_STREET, 10.0, False),
    }
    signals = TrafficSignals(np.zeros(0, dtype=np.int64), np.zeros((STEPS, 0), dtype=np.int8), np.zeros((0, 3)))
    scenario = Scenario(scenario_id, np.arange(STEPS) * 0.1, 10, 0, tracks, [7, 8], [0, 1], RoadMap(lanes=lanes), signals)
    scenario.validate()
    return scenario


# -- features ---------------------------------------------------------------------------------


def test_resample_and_chunk_lanes():
    pts = resample_polyline(np.array([[0.0, 0.0], [0.0, 0.0], [25.0, 0.0]]), 2.0)
    assert pts[0].tolist() == [0.0, 0.0] and pts[-1].tolist() == [25.0, 0.0]
    assert np.allclose(np.diff(pts[:, 0]), 25.0 / 13)
    lane_map = LaneMap.from_polylines([np.array([[0.0, 0.0], [25.0, 0.0]]), np.array([[1.0, 1.0]])], FeatureConfig())
    assert len(lane_map) == 2 and lane_map.num_vectors.tolist() == [10, 3]  # 13 segments: 10 + 3
    assert lane_map.points.shape == (2, 11, 2)
    assert lane_map.nearest_chunks(np.array([24.0, 0.0]), 80.0, 5).tolist() == [1, 0]
    assert lane_map.nearest_chunks(np.array([500.0, 0.0]), 80.0, 5).size == 0


def test_scene_is_in_the_ego_frame():
    """Ego (east-bound) at the origin facing +y: the north-bound car south of the junction is
    to its right (+x); lanes and histories are masked where they should be."""
    s = crossing_scenario(offset=(3000.0, -2000.0))
    config = FeatureConfig()
    hist, valid = s.tracks.states[:, 0:11].copy(), s.tracks.valid[:, 0:11].copy()
    valid[2, :10] = False  # the pedestrian is seen only now
    hist[2, :10] = np.nan
    scene = build_scene(hist, valid, s.tracks.object_types, 0, np.array([1]), LaneMap.from_road_map(s.road_map, config), config)
    scene.validate()
    assert scene.agent_indices.tolist() == [0, 1, 2] and scene.target_slots.tolist() == [1]
    v = scene.vectors
    assert v.shape[1:] == (10, VECTOR_DIM) and v.dtype == np.float32
    ego_end = v[0, -1, [VectorColumn.X_END, VectorColumn.Y_END]]
    assert np.allclose(ego_end, 0.0, atol=1e-5)
    assert v[0, -1, VectorColumn.COS_HEADING] == pytest.approx(0.0, abs=1e-6) and v[0, -1, VectorColumn.SIN_HEADING] == pytest.approx(1.0)
    assert v[0, :, VectorColumn.IS_EGO].all() and not v[1, :, VectorColumn.IS_EGO].any()
    # Agent 1 is 35 m south of the junction, the ego 30 m west of it: 35 m to its right, 30 m ahead.
    other_end = v[1, -1, [VectorColumn.X_END, VectorColumn.Y_END]] * config.position_scale_m
    ego_world = hist[0, -1, :2]
    rel = hist[1, -1, :2] - ego_world
    assert np.allclose(other_end, [-rel[1], rel[0]], atol=1e-4)  # a +90 deg turn of the frame
    assert other_end[0] > 0  # to the ego's right
    # The pedestrian seen only now: one zero-length vector.
    assert scene.vector_mask[2].tolist() == [False] * 9 + [True]
    assert v[2, -1, VectorColumn.PEDESTRIAN] == 1.0
    lanes = v[3:]
    assert lanes.shape[0] > 0 and (lanes[scene.vector_mask[3:]][:, VectorColumn.IS_LANE] == 1.0).all()
    assert not np.isnan(v).any()


def test_lane_maps_from_womd_and_sumo_agree(womd_sample):
    """Train-time (WOMD lanes) and run-time (SUMO lane graph) chunks lie on the same lines."""
    from p4p_sumo.simulation.runner import prepare_network
    from p4p_sumo.sumo.lane_graph import SumoLaneGraph

    config = FeatureConfig()
    graph = SumoLaneGraph.from_net_file(prepare_network(womd_sample).net_file)
    womd = LaneMap.from_road_map(womd_sample.road_map, config)
    sumo = LaneMap.from_sumo_lane_graph(graph, config)
    ego_xy = womd_sample.tracks.xy[womd_sample.sdc_track_index, 10]
    pick = sumo.nearest_chunks(ego_xy, config.map_radius_m, config.max_map_polylines)
    sumo_pts = sumo.points[pick].reshape(-1, 2)
    womd_pts = womd.points.reshape(-1, 2)
    gap = np.min(np.hypot(*(sumo_pts[:, None] - womd_pts[None]).transpose(2, 0, 1)), axis=1)
    assert np.median(gap) < 1.0 and np.mean(gap < 2.5) > 0.9


# -- labels -----------------------------------------------------------------------------------


def test_first_to_the_crossing_passes():
    labels = {(p.ego_index, p.agent_index): p for p in label_pairs(crossing_scenario(), 10)}
    assert set(labels) == {(0, 1), (1, 0)}  # the standing pedestrian crosses nobody
    assert labels[(0, 1)].agent_yields and not labels[(1, 0)].agent_yields  # the faster east-bound car is first
    assert not labels[(0, 1)].trivial
    for p in labels.values():
        p.validate()
    flipped = {(p.ego_index, p.agent_index): p.agent_yields for p in label_pairs(crossing_scenario(east_speed=6.0, north_speed=10.0), 10)}
    assert flipped == {(0, 1): False, (1, 0): True}


def test_following_on_one_lane_is_trivial():
    s = crossing_scenario()
    # Track 1 now follows track 0 along y = 0, 15 m behind.
    s.tracks.states[1] = _track((-55.0, 0.0), 0.0, 10.0)
    labels = {(p.ego_index, p.agent_index): p for p in label_pairs(s, 10)}
    assert labels[(0, 1)].agent_yields and labels[(0, 1)].trivial  # the follower yields
    assert not labels[(1, 0)].agent_yields and labels[(1, 0)].trivial


# -- the network ------------------------------------------------------------------------------


def _small_net(seed=0):
    torch.manual_seed(seed)
    return RelationNet(RelationModelConfig(hidden_size=16))


def test_pairs_batched_in_one_pass_match_one_by_one():
    s = crossing_scenario()
    hist, valid = s.tracks.states[:, 0:11], s.tracks.valid[:, 0:11]
    rel = RelationPredictor(_small_net())
    lane_map = rel.lane_map_from_road_map(s.road_map)
    egos, agents = np.array([0, 0, 1]), np.array([1, 2, 0])
    together = rel.predict_yield_probability(hist, valid, s.tracks.object_types, egos, agents, lane_map)
    alone = [rel.predict_yield_probability(hist, valid, s.tracks.object_types, egos[i:i + 1], agents[i:i + 1], lane_map)[0]
             for i in range(3)]
    assert together.shape == (3,) and ((together > 0) & (together < 1)).all()
    assert np.allclose(together, alone, atol=1e-5)
    assert rel.predict_yield_probability(hist, valid, s.tracks.object_types, [], [], lane_map).shape == (0,)


def test_padding_does_not_change_the_result():
    s = crossing_scenario()
    hist, valid = s.tracks.states[:, 0:11], s.tracks.valid[:, 0:11]
    config = FeatureConfig()
    lane_map = LaneMap.from_road_map(s.road_map, config)
    small = build_scene(hist, valid, s.tracks.object_types, 0, np.array([1]), lane_map, FeatureConfig(max_map_polylines=2))
    big = build_scene(hist, valid, s.tracks.object_types, 1, np.array([0]), lane_map, config)
    net = _small_net().eval()
    with torch.inference_mode():
        padded = net.forward_batch(collate([small, big]))[0]
        own = net.forward_batch(collate([small]))[0]
    assert torch.allclose(padded, own, atol=1e-5)


def test_weights_round_trip_and_bad_files(tmp_path):
    net = _small_net(3)
    path = tmp_path / "r.pt"
    save_weights(net, path, meta={"note": "test"})
    blob = torch.load(path, weights_only=True)
    assert blob["config"]["hidden_size"] == 16 and blob["meta"]["note"] == "test"
    loaded, meta = load_weights(path)
    for k, v in net.state_dict().items():
        assert torch.equal(v, loaded.state_dict()[k])
    (tmp_path / "junk.pt").write_bytes(b"not a model")
    with pytest.raises(RelationWeightsError, match="cannot load"):
        load_weights(tmp_path / "junk.pt")
    with pytest.raises(RelationWeightsError, match="no such file"):
        load_weights(tmp_path / "missing.pt")
    torch.save({"format": "other"}, tmp_path / "other.pt")
    with pytest.raises(RelationWeightsError, match="not a relation model"):
        load_weights(tmp_path / "other.pt")


def test_shipped_weights_are_small_and_documented():
    assert DEFAULT_WEIGHTS.is_file()
    assert DEFAULT_WEIGHTS.stat().st_size < 5 * 1024 * 1024
    rel = RelationPredictor.load()
    s = crossing_scenario()
    p = rel.predict_yield_probability(s.tracks.states[:, :11], s.tracks.valid[:, :11], s.tracks.object_types,
                                      [0, 1], [1, 0], rel.lane_map_from_road_map(s.road_map))
    assert np.isfinite(p).all()


def test_shipped_relation_model_on_hand_built_crossings():
    """Two cars 40 m before an unsignalised crossing at constant speeds (ratio >= 1.5, both
    ways round): by the label's definition the one that reaches the crossing first passes and
    the other yields. Measured, not read back from the weights' metadata: 23 of 36 decisions
    right; every case where the east-bound car arrives first is right, most where the
    north-bound one does are wrong (the model mostly lets the east-bound car pass)."""
    import itertools

    rel = RelationPredictor.load()
    right = total = 0
    for east, north in itertools.permutations((3.0, 5.0, 8.0, 12.0, 15.0), 2):
        if max(east, north) / min(east, north) < 1.5:
            continue
        s = crossing_scenario(east_speed=east, north_speed=north)
        p = rel.predict_yield_probability(s.tracks.states[:, :11], s.tracks.valid[:, :11], s.tracks.object_types,
                                          [0, 1], [1, 0], rel.lane_map_from_road_map(s.road_map))
        # p[0]: P(north-bound yields to east-bound); p[1]: P(east-bound yields to north-bound).
        right += int((p[0] >= 0.5) == (east > north)) + int((p[1] >= 0.5) == (north > east))
        total += 2
    assert total == 36
    assert right / total > 0.5  # better than a coin on balanced labels


# -- the training command ---------------------------------------------------------------------


def _write_crossings(path, count, seed):
    from p4p_sumo.synth.records import scenario_bytes
    from p4p_sumo.converters.tfrecord import write_records

    rng = np.random.default_rng(seed)
    records = [
        scenario_bytes(crossing_scenario(f"cross-{seed}-{i}", *rng.uniform(6.0, 12.0, 2), offset=tuple(rng.uniform(-500, 500, 2))))
        for i in range(count)
    ]
    write_records(path, records)


def test_train_command_writes_weights_metrics_and_resumes(tmp_path, capsys):
    from p4p_sumo.cli import main

    data = tmp_path / "cross.tfrecord"
    _write_crossings(data, 12, seed=1)
    out = tmp_path / "model" / "rel.pt"
    args = ["train", "relation", "--data", str(data), "--out", str(out), "--hidden-size", "16", "--device", "cpu"]
    assert main(args + ["--epochs", "1"]) == 0
    assert "val accuracy" in capsys.readouterr().out
    metrics = json.loads((tmp_path / "model" / "rel.metrics.json").read_text())
    assert metrics["data"]["train_scenarios"] + metrics["data"]["val_scenarios"] == 12
    assert metrics["data"]["val_scenarios"] >= 1 and len(metrics["history"]) == 1
    assert {"accuracy", "f1", "majority_accuracy"} <= set(metrics["val"]["all"])
    first_epoch = metrics["history"][0]
    # Resume: epoch 1 is not redone, epoch 2 is added.
    assert main(args + ["--epochs", "2", "--resume", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    metrics = json.loads((tmp_path / "model" / "rel.metrics.json").read_text())
    assert [h["epoch"] for h in metrics["history"]] == [1, 2] and metrics["history"][0] == first_epoch
    assert result["best_epoch"] in (1, 2)
    rel = RelationPredictor.load(out)
    assert rel.net.config.hidden_size == 16
    # A resume with other options is refused in one line.
    assert main(args[:-2] + ["--epochs", "3", "--resume", "--lr", "0.01"]) != 0
    assert "other options" in capsys.readouterr().err


def test_training_is_deterministic(tmp_path):
    from p4p_sumo.relation.train import TrainConfig, build_dataset, train

    rng = np.random.default_rng(4)
    scenarios = [crossing_scenario(f"det-{i}", *rng.uniform(6.0, 12.0, 2)) for i in range(6)]
    config = TrainConfig(epochs=1, batch_size=4, model=RelationModelConfig(hidden_size=16))
    first = train(build_dataset(scenarios, config), config, tmp_path / "a.pt", torch.device("cpu"))
    second = train(build_dataset(scenarios, config), config, tmp_path / "b.pt", torch.device("cpu"))
    assert [h["train_loss"] for h in first.history] == [h["train_loss"] for h in second.history]
    a, _ = load_weights(tmp_path / "a.pt")
    b, _ = load_weights(tmp_path / "b.pt")
    assert all(torch.equal(v, b.state_dict()[k]) for k, v in a.state_dict().items())


def test_train_command_rejects_bad_input(tmp_path, capsys):
    from p4p_sumo.cli import main

    assert main(["train", "relation", "--data", str(tmp_path / "nothing"), "--out", str(tmp_path / "r.pt")]) != 0
    assert "no such file" in capsys.readouterr().err
    assert main(["train", "relation", "--data", str(tmp_path), "--out", str(tmp_path), "--epochs", "0"]) != 0


def test_subgraph_split_linear_equals_the_concatenated_form():
    """The subgraph computes Linear([h, maxpool(h)]) without the concatenation: same numbers."""
    import torch

    from p4p_sumo.models.vectornet import PolylineSubgraph, masked_max

    torch.manual_seed(0)
    sub = PolylineSubgraph(vector_dim=7, hidden_size=16, num_layers=3).eval()
    vectors = torch.randn(2, 5, 4, 7)
    mask = torch.rand(2, 5, 4) > 0.3
    with torch.no_grad():
        x, out = vectors, None
        for i, layer in enumerate(sub.layers):  # the textbook (concatenated) form
            out = layer(x)
            if i + 1 < len(sub.layers):
                pooled = masked_max(out, mask)
                x = torch.cat([out, pooled.unsqueeze(-2).expand_as(out)], dim=-1)
        reference = masked_max(out, mask)
        assert torch.allclose(sub(vectors, mask), reference, atol=1e-5)


def test_masked_max_equals_the_textbook_masked_max_on_relu_outputs():
    """masked_max zeroes padded vectors and takes amax: for the non-negative (ReLU) outputs it
    pools, that is exactly the max over the real vectors, and 0 for a polyline with none."""
    import torch

    from p4p_sumo.models.vectornet import masked_max

    torch.manual_seed(1)
    x = torch.relu(torch.randn(3, 6, 5, 8))
    mask = torch.rand(3, 6, 5) > 0.4
    mask[0, 0] = False  # a polyline with no real vector
    mask[1, 2] = True
    reference = torch.where(mask[..., None], x, torch.tensor(float("-inf"))).max(dim=-2).values
    reference = torch.where(mask.any(-1, keepdim=True), reference, torch.zeros(()))
    assert torch.equal(masked_max(x, mask), reference)
    assert torch.equal(masked_max(x, mask)[0, 0], torch.zeros(8))


def _imported_modules(package_dir) -> dict[str, set[str]]:
    """``{file: modules it imports}`` for every module under ``package_dir``, function-level
    imports included."""
    import ast

    found = {}
    for path in sorted(package_dir.rglob("*.py")):
        names = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names |= {a.name for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.module:
                names.add(node.module)
                names |= {f"{node.module}.{a.name}" for a in node.names}  # from p4p_sumo import relation
        found[str(path.relative_to(package_dir.parent))] = names
    return found


def test_model_packages_import_only_the_shared_models_package():
    """relation and trajectory_models share their scene vectors, nets and training loop through
    p4p_sumo.models, not through each other; p4p_sumo.models is below both (and the predictors)."""
    import p4p_sumo

    root = Path(p4p_sumo.__file__).parent
    rules = {"models": ("p4p_sumo.relation", "p4p_sumo.trajectory_models", "p4p_sumo.predictors"),
             "relation": ("p4p_sumo.trajectory_models",), "trajectory_models": ("p4p_sumo.relation",)}
    for package, forbidden in rules.items():
        for file, modules in _imported_modules(root / package).items():
            bad = sorted(m for m in modules if m.startswith(forbidden))
            assert not bad, f"{file} imports {bad}"


def test_scene_features_import_without_torch():
    import subprocess
    import sys

    code = "import sys, p4p_sumo.models.scene_features, p4p_sumo.relation.features; print('torch' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip() == "False"


def test_a_weights_file_is_read_once_per_process_until_it_changes(tmp_path, monkeypatch):
    """Every closed-loop run of a compare worker loads the relation weights (the reactive agents,
    the p4p predictors): the second load of an unchanged file shares the first's net, whose
    answers are those of a fresh load; a file written again is read again."""
    import os

    from p4p_sumo.relation import model

    path = tmp_path / "rel.pt"
    save_weights(_small_net(1), path)
    reads = []
    monkeypatch.setattr(model, "load_weights", lambda p: reads.append(p) or load_weights(p))
    first, second = RelationPredictor.load(path), RelationPredictor.load(path)
    assert len(reads) == 1 and second.net is first.net
    s = crossing_scenario()
    args = (s.tracks.states[:, :11], s.tracks.valid[:, :11], s.tracks.object_types, [0, 1], [1, 0])
    fresh = RelationPredictor(*load_weights(path))
    p_fresh = fresh.predict_yield_probability(*args, fresh.lane_map_from_road_map(s.road_map))
    assert np.array_equal(second.predict_yield_probability(*args, second.lane_map_from_road_map(s.road_map)), p_fresh)
    save_weights(_small_net(2), path)
    os.utime(path, ns=(1, 1))  # another modification time for certain, however coarse the clock
    third = RelationPredictor.load(path)
    assert len(reads) == 2 and third.net is not first.net
    assert not torch.equal(third.net.head[0].weight, first.net.head[0].weight)
