"""The inference shortcuts of TNT / DenseTNT give the bits of the plain forms they replace, on a
real busy batch (the bundled 95-agent scene, the shipped weights): heads on the real candidates
only, DenseTNT's goal attention on the real goals only, NMS and the goal set's bookkeeping in
numpy. Closed-loop runs must stay byte-identical (issue 19), so every comparison is
``torch.equal``, not a tolerance."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
from torch.nn import functional as F

from p4p_sumo.converters.dataset import load_scenario
from p4p_sumo.models.scene_features import LaneMap
from p4p_sumo.predictors import load_predictor
from p4p_sumo.process.torch_inference import torch_inference
from p4p_sumo.trajectory_models.decoding import select_by_nms, select_goal_set
from p4p_sumo.trajectory_models.features import CandidateMap, build_agent_batch
from p4p_sumo.models.vectornet import masked_max
from p4p_sumo.trajectory_models.layers import MASKED_LOGIT, masked_logits, pair_forward
from p4p_sumo.trajectory_models.weights import load_weights
from tests.test_learned_passes import _observation

BUSY_SCENE = "52496964e7a7cf4c"  # bundled, 95 agents to predict


@pytest.fixture(scope="module")
def busy_inputs():
    """``{kind: (net, batch tensors of the scene's first 40 agents)}``."""
    scenario = load_scenario(None, BUSY_SCENE)
    obs = _observation(scenario)
    out = {}
    for kind in ("tnt", "densetnt"):
        predictor = load_predictor(kind)
        features = predictor.features
        lane_map = LaneMap.from_road_map(scenario.road_map, features.scene_config())
        cmap = CandidateMap.from_lane_map(lane_map, features.lane_candidate_spacing_m)
        rows = obs.scored_indices[:40]
        batch = build_agent_batch(obs.history, obs.history_valid, obs.object_types, rows, lane_map, cmap, features)
        assert not batch.candidate_mask.all()  # padded slots present: the shortcut has work to skip
        out[kind] = (predictor.net, batch.tensors())
    return out


def test_product_rows_do_not_depend_on_which_rows_are_with_them():
    """What the real-rows-only heads rely on: a Linear with more than one output gives a row
    the same bits whatever rows share the product and wherever the row lies in it, from ten
    rows up (one-output layers do not: ``test_learned_passes``)."""
    generator = torch.Generator().manual_seed(1)
    for kind in ("tnt", "densetnt"):
        net, _ = load_weights(kind, None)
        with torch_inference(num_threads=1):
            for name, layer in net.named_modules():
                if not isinstance(layer, torch.nn.Linear) or layer.out_features == 1:
                    continue
                x = torch.randn(3137, layer.in_features, generator=generator)
                whole = F.linear(x, layer.weight, layer.bias)
                for size in (11, 97, 2000):
                    rows = torch.randperm(3137, generator=generator)[:size].sort().values
                    assert torch.equal(F.linear(x[rows], layer.weight, layer.bias), whole[rows]), f"{kind} {name} {size}"


def _subgraph_pooling_every_layer(subgraph, vectors, vector_mask):
    """The polyline subgraph as it was before it zeroed padded rows in place: ``masked_max``
    (a masked copy) at every pool, the layers' outputs left as they are."""
    out = subgraph.layers[0](vectors)
    for linear, norm, act in subgraph.layers[1:]:
        h = out.shape[-1]
        pooled = masked_max(out, vector_mask)
        out = act(norm(out @ linear.weight[:, :h].T + (pooled @ linear.weight[:, h:].T + linear.bias).unsqueeze(-2)))
    return masked_max(out, vector_mask)


def test_subgraph_with_padded_rows_zeroed_equals_masked_max_pooling(busy_inputs):
    """The encoder zeroes each layer's padded rows once (in place at inference, a copy under
    autograd) and pools with a plain amax: the bits of pooling with ``masked_max``, for both
    nets and the relation predictor's encoder, in inference and with gradients on (training)."""
    from p4p_sumo.relation.model import DEFAULT_WEIGHTS, load_weights as load_relation_weights

    relation, _ = load_relation_weights(DEFAULT_WEIGHTS)
    for kind in ("tnt", "densetnt"):
        net, (vectors, vector_mask, *_) = busy_inputs[kind]
        for subgraph in (net.encoder.subgraph, relation.encoder.subgraph):
            with torch_inference(num_threads=1):
                assert torch.equal(subgraph(vectors, vector_mask), _subgraph_pooling_every_layer(subgraph, vectors, vector_mask))
            with torch.enable_grad():
                trained = subgraph(vectors, vector_mask)
                trained.sum().backward()  # ReLU's saved outputs were not overwritten
                with torch.no_grad():
                    assert torch.equal(trained, _subgraph_pooling_every_layer(subgraph, vectors, vector_mask))
            subgraph.zero_grad()


def test_tnt_target_head_on_real_candidates_equals_the_head_on_every_slot(busy_inputs):
    net, (vectors, vector_mask, polyline_mask, candidates, candidate_mask) = busy_inputs["tnt"]
    with torch_inference(num_threads=1):
        agent = net.agent_feature(vectors, vector_mask, polyline_mask)
        every_slot = pair_forward(net.target_head, agent, net.candidate_embed(candidates))
        logits, offsets = net.targets(agent, candidates, candidate_mask)
    assert torch.equal(logits, masked_logits(every_slot[..., 0], candidate_mask))
    assert torch.equal(offsets, every_slot[..., 1:])  # padded slots included


def _goal_logits_on_every_slot(net, vectors, vector_mask, polyline_mask, candidates, candidate_mask):
    """DenseTNT's goal logits with the goal attention run on the whole ``(N, M)`` layout."""
    scene = net.encoder(vectors, vector_mask, polyline_mask)
    agent = scene[:, 0]
    n, m = candidate_mask.shape
    h = agent.shape[-1]
    real = candidate_mask.reshape(-1).nonzero().squeeze(1)
    owner = torch.div(real, m, rounding_mode="floor")
    embedded = candidates.new_zeros(n * m, h).index_copy_(0, real, net.goal_embed(candidates.reshape(n * m, -1)[real]))
    goals = embedded.view(n, m, h)
    attention = net.goal_attention
    k, v = attention.kv(scene).chunk(2, dim=-1)
    scores = attention.q(goals) @ k.transpose(1, 2) / math.sqrt(h)
    scores = scores + (~polyline_mask[:, None, :]).to(scores.dtype) * MASKED_LOGIT
    attended = attention.norm(goals + torch.softmax(scores, dim=-1) @ v).reshape(n * m, h)[real]
    first = net.goal_head[0]
    x = attended @ first.weight[:, h:].T + (agent @ first.weight[:, :h].T + first.bias)[owner]
    for layer in list(net.goal_head)[1:]:
        x = layer(x)
    return torch.full((n * m,), MASKED_LOGIT).index_copy_(0, real, x[:, 0]).view(n, m)


def test_densetnt_goal_attention_on_real_goals_equals_the_attention_on_every_slot(busy_inputs):
    net, inputs = busy_inputs["densetnt"]
    with torch_inference(num_threads=1):
        _, logits = net.goal_logits(*inputs)
        assert torch.equal(logits, _goal_logits_on_every_slot(net, *inputs))


def _nms_by_definition(ends: torch.Tensor, scores: torch.Tensor, distance_m: float, k: int) -> list[list[int]]:
    """``select_by_nms`` as its docstring says, one agent at a time in plain Python."""
    out = []
    for e, s in zip(ends.tolist(), scores.tolist()):
        order = sorted(range(len(s)), key=lambda i: -s[i])  # stable: equal scores keep index order
        kept = []
        for i in order:
            far = all(math.dist(e[i], e[j]) > distance_m for j in kept)
            if math.isfinite(s[i]) and far and len(kept) < k:
                kept.append(i)
        out.append(kept + [i for i in order if i not in kept][: k - len(kept)])
    return out


def test_nms_equals_its_definition_with_ties_and_absent_targets():
    generator = torch.Generator().manual_seed(3)
    ends = torch.randint(0, 6, (64, 32, 2), generator=generator).to(torch.float32)  # many within 2 m, on a grid
    scores = torch.randint(0, 5, (64, 32), generator=generator).to(torch.float32)  # many equal scores
    scores[torch.rand(64, 32, generator=generator) < 0.2] = float("-inf")
    scores[0] = float("-inf")  # an agent with no target at all
    for k in (6, 3):
        chosen = select_by_nms(ends, scores, distance_m=2.0, k=k)
        assert chosen.tolist() == _nms_by_definition(ends, scores, 2.0, k)


def _goal_set_in_torch(goals_xy_m, probs, hit_radius_m, k=6, choices=64, support=128):
    """The greedy goal set with every step in torch (the form before the numpy bookkeeping)."""
    n, m = probs.shape
    g, t = min(choices, m), min(support, m)
    sup_p, sup = probs.topk(t, dim=1)
    sup_xy = torch.gather(goals_xy_m, 1, sup[..., None].expand(n, t, 2))
    cover = (torch.cdist(sup_xy, sup_xy[:, :g]) <= hit_radius_m).to(probs.dtype)
    remaining, open_, rows = sup_p.clone(), sup_p[:, :g] > 0, torch.arange(n)
    chosen, gains = [], []
    for _ in range(k):
        gain = (remaining[:, None, :] @ cover)[:, 0].masked_fill(~open_, -1.0)
        best = gain.argmax(dim=1)
        chosen.append(sup[rows, best])
        gains.append(gain[rows, best].clamp(min=0.0))
        remaining = remaining * (1.0 - cover[rows, :, best])
        open_ = open_.clone()
        open_[rows, best] = False
    return torch.stack(chosen, 1), torch.stack(gains, 1)


def test_goal_set_equals_the_torch_form(busy_inputs):
    net, (vectors, vector_mask, polyline_mask, candidates, candidate_mask) = busy_inputs["densetnt"]
    with torch_inference(num_threads=1):
        _, logits = net.goal_logits(vectors, vector_mask, polyline_mask, candidates, candidate_mask)
        probs = torch.softmax(logits, dim=1) * candidate_mask
        goals = candidates[..., :2] * net.scale_m
        generator = torch.Generator().manual_seed(4)
        few = torch.rand(8, 20, generator=generator) * (torch.rand(8, 20, generator=generator) < 0.3)  # few real goals
        for case in ((goals, probs, 2.0), (goals, probs, 0.7), (goals[:8, :20], few, 2.0)):
            chosen, gains = select_goal_set(*case)
            ref_chosen, ref_gains = _goal_set_in_torch(*case)
            assert torch.equal(chosen, ref_chosen) and torch.equal(gains, ref_gains)


@pytest.mark.parametrize("kind", ["tnt", "densetnt"])
def test_frame_memo_gives_the_batches_built_from_scratch(kind):
    """``FrameMemo`` keeps the lane slots and lane candidates of agents whose origin, heading and
    speed did not change since the last step: over consecutive logged steps of the busy bundled
    scene (parked and queued cars stand still, the others move; at the third step a different
    set of agents is predicted, some of them new to the memo) the batches equal the ones built
    without it, array for array, and the memo did keep rows."""
    from p4p_sumo.trajectory_models.features import FrameMemo

    scenario = load_scenario(None, BUSY_SCENE)
    features = load_predictor(kind).features
    lane_map = LaneMap.from_road_map(scenario.road_map, features.scene_config())
    cmap = CandidateMap.from_lane_map(lane_map, features.lane_candidate_spacing_m)
    memo = FrameMemo()
    reused = 0
    for step, pick in ((10, slice(0, 60)), (11, slice(0, 60)), (12, slice(20, None)), (13, slice(20, None))):
        obs = _observation(scenario, step)
        rows = obs.scored_indices[pick]
        kept = set(memo._entries)
        fresh = build_agent_batch(obs.history, obs.history_valid, obs.object_types, rows, lane_map, cmap, features)
        remembered = build_agent_batch(obs.history, obs.history_valid, obs.object_types, rows, lane_map, cmap, features,
                                       memo)
        for name in ("vectors", "vector_mask", "polyline_mask", "candidates", "candidate_mask", "origin_xy", "heading_rad"):
            assert np.array_equal(getattr(fresh, name), getattr(remembered, name)), (step, name)
        reused += len(kept & set(memo._entries))
    assert reused > 40  # the memo was used, not only filled
    # A map without lanes: no lane slots and only the grid as candidates, with the memo as without.
    from p4p_sumo.scenario import RoadMap

    bare = LaneMap.from_road_map(RoadMap(), features.scene_config())
    bare_cmap = CandidateMap.from_lane_map(bare, features.lane_candidate_spacing_m)
    for _ in range(2):
        with_memo = build_agent_batch(obs.history, obs.history_valid, obs.object_types, rows, bare, bare_cmap, features, memo)
    plain = build_agent_batch(obs.history, obs.history_valid, obs.object_types, rows, bare, bare_cmap, features)
    assert with_memo.vectors.shape[1] == features.max_agents
    assert np.array_equal(with_memo.vectors, plain.vectors) and np.array_equal(with_memo.candidates, plain.candidates)


def _samples_in_world_plain(local_xy_m, origin_xy, heading_rad):
    """``samples_in_world`` as it was before its sums went in place and its angles skipped the
    ``mod`` where in range (round 7)."""
    from p4p_sumo.scenario import STEP_S, normalize_angle
    from p4p_sumo.trajectory_models.decoding import MIN_HEADING_SPEED_MPS

    n, k, h, _ = local_xy_m.shape
    a = np.pi / 2.0 - np.asarray(heading_rad, dtype=np.float64)
    c, s = np.cos(a)[:, None, None], np.sin(a)[:, None, None]
    lx, ly = local_xy_m[..., 0], local_xy_m[..., 1]
    wx = c * lx + s * ly + origin_xy[:, 0, None, None]
    wy = c * ly - s * lx + origin_xy[:, 1, None, None]
    dx = np.diff(wx, axis=2, prepend=np.broadcast_to(origin_xy[:, 0, None, None], (n, k, 1)))
    dy = np.diff(wy, axis=2, prepend=np.broadcast_to(origin_xy[:, 1, None, None], (n, k, 1)))
    speed = np.hypot(dx, dy) / STEP_S
    last = np.maximum.accumulate(np.where(speed >= MIN_HEADING_SPEED_MPS, np.arange(h)[None, None, :], -1), axis=2)
    carried = np.take_along_axis(np.arctan2(dy, dx), np.maximum(last, 0), axis=2)
    heading = np.where(last >= 0, carried, np.asarray(heading_rad)[:, None, None])
    return np.stack([wx, wy, normalize_angle(heading), speed], axis=-1)


def test_samples_in_world_equal_the_plain_form(busy_inputs):
    """The shipped TNT's trajectories of the busy batch, and a few standing still (the current
    heading carried, from WOMD's heading range), to the world: the bits of the plain form."""
    from p4p_sumo.trajectory_models.decoding import samples_in_world

    net, inputs = busy_inputs["tnt"]
    with torch_inference(num_threads=1):
        trajectories, _ = net.predict(*inputs)
    local = (trajectories * net.scale_m).double().numpy()
    local[:5, :, 40:] = local[:5, :, 39:40]  # stop half way
    local[5:8] = 0.0  # never move
    rng = np.random.default_rng(2)
    origin, heading = rng.uniform(-3000.0, 3000.0, (local.shape[0], 2)), rng.uniform(-4.7, 10.2, local.shape[0])
    heading[:3] = (np.pi, -np.pi, np.pi / 2 - 1e-17)
    assert np.array_equal(samples_in_world(local, origin, heading), _samples_in_world_plain(local, origin, heading))


def test_nearest_point_distances_equal_measuring_every_point_within_the_radius():
    """The chunks' bounding boxes skip the far chunks: within the radius the distances are those of
    measuring every point of every chunk, bit for bit; beyond it both are out of range. Agents of
    the busy bundled scene, one on a chunk's end point, and one far off the map; at the map radius
    (most chunks near: every point measured) and at 5 m (a few near: the near chunks gathered)."""
    from p4p_sumo.trajectory_models.features import nearest_point_distances

    scenario = load_scenario(None, BUSY_SCENE)
    lane_map = LaneMap.from_road_map(scenario.road_map, load_predictor("tnt").features.scene_config())
    pts = lane_map.points
    obs = _observation(scenario)
    origin = np.concatenate([obs.history[obs.scored_indices, -1, :2], pts[3, -1:], [[1e5, -1e5]]])
    every = np.hypot(pts[None, :, :, 0] - origin[:, None, None, 0], pts[None, :, :, 1] - origin[:, None, None, 1]).min(axis=2)
    for radius in (60.0, 5.0):
        fast = nearest_point_distances(pts, origin, radius)
        within = every <= radius
        assert 0 < within.sum() < within.size
        assert np.array_equal(fast[within], every[within]) and (fast[~within] > radius).all()
    assert (nearest_point_distances(pts, origin, 5.0)[-1] > 5.0).all()


def test_candidate_layout_scaled_equals_scaling_the_layout_in_metres():
    """``build_agent_batch`` asks ``candidate_layout`` for positions divided by the position scale
    (float32, on the real points): the bits of dividing the metre layout's ``[..., :2]`` afterwards."""
    from p4p_sumo.trajectory_models.features import candidate_layout, lane_candidates

    scenario = load_scenario(None, BUSY_SCENE)
    features = load_predictor("densetnt").features
    lane_map = LaneMap.from_road_map(scenario.road_map, features.scene_config())
    cmap = CandidateMap.from_lane_map(lane_map, features.lane_candidate_spacing_m)
    obs = _observation(scenario)
    now = obs.history[obs.scored_indices, -1]
    from p4p_sumo.scenario import StateColumn as C

    owner, x, y = lane_candidates(cmap, now[:, [C.X, C.Y]], now[:, C.HEADING], np.hypot(now[:, C.VX], now[:, C.VY]), features)
    metres, counts = candidate_layout(owner, x, y, now.shape[0], features)
    scaled, scaled_counts = candidate_layout(owner, x, y, now.shape[0], features, features.position_scale_m)
    metres[..., :2] /= features.position_scale_m
    assert np.array_equal(counts, scaled_counts) and metres.dtype == scaled.dtype
    assert np.array_equal(metres.view(np.uint32), scaled.view(np.uint32))  # bits, signed zeros included
