"""``decoding``'s round-12 bookkeeping (the goal set's product into a kept output and in-place
uncovering; ``samples_in_world``'s carried heading by one flat ``take``) gives the bits of the
forms it replaced (a9dee8f), on a real busy batch (the bundled 95-agent scene, the shipped
weights) and on the cases the shortcuts must get right: fewer open goals than samples, tied
gains, samples that stand still at the start, half way, or all along. Closed-loop runs must stay
byte-identical (issue 19), so every comparison is of bits, not a tolerance."""

from __future__ import annotations

import numpy as np
import torch

from p4p_sumo.process.torch_inference import torch_inference
from p4p_sumo.trajectory import TrajColumn
from p4p_sumo.trajectory_models.decoding import MIN_HEADING_SPEED_MPS, samples_in_world, select_by_nms, select_goal_set
from tests.test_learned_exact import _nms_by_definition, _samples_in_world_plain, busy_inputs  # noqa: F401


def _goal_set_a9dee8f(goals_xy_m, probs, hit_radius_m, k=6, choices=64, support=128):
    """``select_goal_set`` as of a9dee8f: a new product, gain row and remaining array each step."""
    n, m = probs.shape
    g, t = min(choices, m), min(support, m)
    sup_p, sup = probs.topk(t, dim=1)
    sup_xy = torch.gather(goals_xy_m, 1, sup[..., None].expand(n, t, 2))
    distance = torch.cdist(sup_xy, sup_xy[:, :g]).cpu().numpy()
    cover_np = (distance <= distance.dtype.type(hit_radius_m)).astype(distance.dtype)
    cover = torch.from_numpy(cover_np)
    sup_np = sup.cpu().numpy()
    remaining = sup_p.cpu().numpy().copy()
    closed = ~(remaining[:, :g] > 0)
    rows = np.arange(n)
    chosen, gains = np.empty((n, k), dtype=np.int64), np.empty((n, k), dtype=remaining.dtype)
    for step in range(k):
        gain = (torch.from_numpy(remaining)[:, None, :] @ cover)[:, 0].numpy()
        gain[closed] = -1.0
        best = gain.argmax(axis=1)
        chosen[:, step] = sup_np[rows, best]
        gains[:, step] = np.maximum(gain[rows, best], 0.0)
        remaining = remaining * (1.0 - cover_np[rows, :, best])
        closed[rows, best] = True
    return torch.from_numpy(chosen), torch.from_numpy(gains)


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def test_goal_set_equals_the_a9dee8f_form(busy_inputs):  # noqa: F811
    net, inputs = busy_inputs["densetnt"]
    candidate_mask = inputs[-1]
    with torch_inference(num_threads=1):
        _, logits = net.goal_logits(*inputs)
        probs = torch.softmax(logits, dim=1) * candidate_mask
        goals = inputs[3][..., :2] * net.scale_m
        sparse = probs.clone()
        sparse[:, 3:] = 0.0  # 3 open goals for 6 samples: the closed ones are picked too
        tied = goals.clone()
        tied[:, 1::2] = tied[:, 0::2][:, : tied[:, 1::2].shape[1]]  # goals in pairs on one point
        cases = [(goals, probs, 2.0), (goals, probs, 0.7), (goals, sparse, 2.0), (tied, probs, 2.0),
                 (goals[:, :40], probs[:, :40], 2.0)]  # fewer goals than the choices
        for case in cases:
            chosen, gains = select_goal_set(*case)
            ref_chosen, ref_gains = _goal_set_a9dee8f(*case)
            assert _same_bits(chosen.numpy(), ref_chosen.numpy()) and _same_bits(gains.numpy(), ref_gains.numpy())
        assert (select_goal_set(goals, sparse, 2.0)[1][:, 3:] == 0.0).all()  # the case did pick closed goals


def _with_stops(trajectories: np.ndarray) -> np.ndarray:
    """Real trajectories, groups of agents' samples made to stand still in different ways."""
    local = trajectories.copy()
    for first, (start, stop) in enumerate(((0, 80), (0, 30), (20, 50), (40, 80), (79, 80))):
        rows = slice(3 * first, 3 * first + 3)
        # all along / stand then move off / move, stop, move on / stop half way / the last step
        anchor = local[rows, :, start - 1 : start] if start else np.zeros_like(local[rows, :, :1])
        local[rows, :, start:stop] = anchor
    return local


def test_samples_in_world_with_stops_equal_the_plain_form(busy_inputs):  # noqa: F811
    """The carried heading of samples that stand still at the start, in between, at the end or
    all along (the current heading from WOMD's range, a few at the wrap): the bits of the plain
    form (``test_learned_exact``'s, which predates the flat ``take``)."""
    net, inputs = busy_inputs["tnt"]
    with torch_inference(num_threads=1):
        scaled = net.predict(*inputs)[0] * net.scale_m
    local = _with_stops(scaled.double().numpy())
    rng = np.random.default_rng(5)
    origin_xy, heading_rad = rng.uniform(-3000.0, 3000.0, (len(local), 2)), rng.uniform(-4.7, 10.2, len(local))
    heading_rad[15:18] = (np.pi, -np.pi, np.pi / 2 - 1e-17)
    new = samples_in_world(local, origin_xy, heading_rad)
    assert _same_bits(new, _samples_in_world_plain(local, origin_xy, heading_rad))
    speed = new[..., TrajColumn.SPEED]
    assert (speed < MIN_HEADING_SPEED_MPS).any() and (speed >= MIN_HEADING_SPEED_MPS).any()  # both branches taken


def test_nms_equals_its_definition_on_the_busy_batch(busy_inputs):  # noqa: F811
    """TNT's NMS on the shipped net's scored targets of the busy batch (agents that take more
    than their 6 in the loop included), against ``test_learned_exact``'s definition."""
    net, inputs = busy_inputs["tnt"]
    with torch_inference(num_threads=1):
        agent = net.agent_feature(*inputs[:3])
        logits, offsets = net.targets(agent, inputs[3], inputs[4])
        top_logits, top = logits.topk(32, dim=1)
        targets = torch.gather(inputs[3][..., :2] + offsets, 1, top[..., None].expand(-1, -1, 2))
        trajectories = net.completion(agent, targets)
        scores = net.score(agent, trajectories).masked_fill(top_logits <= -1e8, float("-inf"))
        ends = trajectories[:, :, -1] * net.scale_m
    for distance_m, k in ((2.0, 6), (8.0, 6), (2.0, 3)):
        assert select_by_nms(ends, scores, distance_m, k=k).tolist() == _nms_by_definition(ends, scores, distance_m, k)
