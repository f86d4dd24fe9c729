"""DenseTNT (Gu et al. 2021): anchor-free goal prediction over dense lane points.

Differences from TNT (``tnt``), as in the paper:

* goals are *dense* (lane points every 1 m in reach, plus a 3 m grid around the agent for
  agents off the lanes) and are the predictions themselves: no offsets, no anchors;
* each goal gets its own feature by attending to the agent's scene (the encoded lanes and
  agents), so whether a point is reachable depends on the map around it, not only on where it
  lies relative to the agent; a softmax over all goals is the dense goal probability, trained
  with cross-entropy on the goal nearest the logged end point;
* no trajectory scoring: the 6 goals are the set that maximises the expected hit rate (mass
  within 2 m) under that distribution (``decoding.select_goal_set``), ranked by the mass each
  adds; a trajectory is completed per goal (``layers.TrajectoryCompletion``, teacher-forced
  with the logged end point in training).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import torch
from torch import nn
from torch.nn import functional as F

from p4p_sumo.models.scene_net import SceneNet, SceneNetConfig
from p4p_sumo.trajectory_models.decoding import select_goal_set
from p4p_sumo.trajectory_models.features import CANDIDATE_DIM, TrajectoryFeatureConfig
from p4p_sumo.trajectory_models.layers import (
    MASKED_LOGIT,
    TrajectoryCompletion,
    deep_mlp,
    mlp,
    nearest_candidate,
    pair_forward_rows,
    trajectory_regression_loss,
)


def dense_features() -> TrajectoryFeatureConfig:
    """DenseTNT's goal set: lane points at 1 m (up to 256 in reach, thinned evenly beyond) and the grid."""
    return TrajectoryFeatureConfig(lane_candidate_spacing_m=1.0, max_lane_candidates=256)


@dataclass(frozen=True)
class DenseTNTConfig(SceneNetConfig):
    features: TrajectoryFeatureConfig = field(default_factory=dense_features)
    hidden_size: int = 64
    subgraph_layers: int = 2  # VectorNet / M2I: 3; 2 halves the encoder cost (the 30 ms budget)
    attention_heads: int = 2
    global_layers: int = 1
    hit_radius_m: float = 2.0  # the miss-rate threshold the goal set optimises

    kind = "densetnt"
    features_type = TrajectoryFeatureConfig

    def validate(self) -> None:
        super().validate()
        if self.hit_radius_m <= 0:
            raise ValueError("DenseTNTConfig: hit_radius_m must be positive")


class GoalAttention(nn.Module):
    """Each goal point attends over the encoded polylines of its scene (one head, residual)."""

    def __init__(self, hidden: int):
        super().__init__()
        self.q = nn.Linear(hidden, hidden)
        self.kv = nn.Linear(hidden, 2 * hidden)
        self.norm = nn.LayerNorm(hidden)

    def forward(self, goals: torch.Tensor, slots: torch.Tensor, num_slots: int, scene: torch.Tensor,
                polyline_mask: torch.Tensor) -> torch.Tensor:
        """``goals`` ``(R, H)``: the real goals, goal ``r`` at flat slot ``slots[r]`` of the
        ``(N, num_slots)`` layout; ``scene`` ``(N, P, H)`` -> ``(R, H)``.

        Only the attention products need the ``(N, M)`` layout (one matrix product per scene);
        the query projection, the residual and the LayerNorm run on the real goals alone (a
        third of the slots are padding). Padded slots get a zero query, so a finite row that
        is dropped: the real rows are the bits of running every slot (a product's row does not
        depend on its other rows, ``layers.pair_forward_rows``)."""
        n, h = scene.shape[0], goals.shape[-1]
        k, v = self.kv(scene).chunk(2, dim=-1)  # (N, P, H)
        q = goals.new_zeros(n * num_slots, h).index_copy_(0, slots, self.q(goals)).view(n, num_slots, h)
        # The (N, M, P) scores and the (R, H) sum are updated in place: fresh tensors that nothing
        # else reads (the same operations; a third of the slots are padding, so they are large).
        scores = q @ k.transpose(1, 2)
        scores /= math.sqrt(h)  # (N, M, P)
        # Padded polylines get MASKED_LOGIT added (every scene has its agent's polyline, so no row
        # is all padding): the same softmax as masked_fill, 7x cheaper than a broadcast fill.
        scores += (~polyline_mask[:, None, :]).to(scores.dtype) * MASKED_LOGIT
        attended = (torch.softmax(scores, dim=-1) @ v).view(n * num_slots, h).index_select(0, slots)
        attended += goals  # = goals + attended
        return self.norm(attended)


class DenseTNTNet(SceneNet):
    config_type = DenseTNTConfig

    def __init__(self, config: DenseTNTConfig):
        super().__init__(config)
        h = config.hidden_size
        self.scale_m = config.features.position_scale_m
        self.goal_embed = mlp(CANDIDATE_DIM, h, h)
        self.goal_attention = GoalAttention(h)
        self.goal_head = deep_mlp(2 * h, h, 1)  # two hidden layers, as TNT's target head
        self.completion = TrajectoryCompletion(h)

    def goal_logits(self, vectors, vector_mask, polyline_mask, candidates, candidate_mask, memo=None):
        """Agent feature ``(N, H)`` and masked goal logits ``(N, M)`` (``memo``: a
        ``models.polyline_memo.PolylineMemo``, the same bits)."""
        scene = self.encoder(vectors, vector_mask, polyline_mask, memo)
        agent = scene[:, 0]
        # The per-goal layers run on the real goals only (a third of a batch's slots are padding);
        # the attention products need the (N, M) layout. Same function as running them on every
        # slot. Real goals are addressed by their flat slot (index_copy / index_select are much
        # cheaper than the (agent, slot) tuple indexing on CPU).
        n, m = candidate_mask.shape
        real = candidate_mask.reshape(-1).nonzero().squeeze(1)  # flat slot of every real goal
        owner = torch.div(real, m, rounding_mode="floor")  # its agent
        embedded = self.goal_embed(candidates.reshape(n * m, -1).index_select(0, real))  # (R, H)
        goals = self.goal_attention(embedded, real, m, scene, polyline_mask)  # (R, H)
        x = pair_forward_rows(self.goal_head, agent, goals, owner)  # the head reads [agent, goal]
        logits = torch.full((n * m,), MASKED_LOGIT, dtype=x.dtype, device=x.device).index_copy_(0, real, x[:, 0])
        logits = logits.view(n, m)
        return agent, logits

    def loss(self, vectors, vector_mask, polyline_mask, candidates, candidate_mask, future, future_valid) -> dict:
        agent, logits = self.goal_logits(vectors, vector_mask, polyline_mask, candidates, candidate_mask)
        end = future[:, -1]
        label = nearest_candidate(candidates[..., :2], candidate_mask, end)
        goal = F.cross_entropy(logits, label)
        completed = self.completion(agent, end[:, None])[:, 0]
        regression = trajectory_regression_loss(completed, future, future_valid, self.scale_m)
        return {"loss": goal + regression, "goal_cls": goal, "regression": regression}

    def predict(self, vectors, vector_mask, polyline_mask, candidates, candidate_mask,
                memo=None) -> tuple[torch.Tensor, torch.Tensor]:
        """``(N, 6, 80, 2)`` scaled trajectories, best first, and ``(N, 6)`` hit masses."""
        agent, logits = self.goal_logits(vectors, vector_mask, polyline_mask, candidates, candidate_mask, memo)
        probs = torch.softmax(logits, dim=1) * candidate_mask
        chosen, gains = select_goal_set(candidates[..., :2] * self.scale_m, probs, self.config.hit_radius_m)
        goals = torch.gather(candidates[..., :2], 1, chosen[..., None].expand(-1, -1, 2))
        trajectories = self.completion(agent, goals)
        return trajectories, gains
