"""TNT, Target-driveN Trajectory prediction (Zhao et al. 2020), on the project's VectorNet.

Stages, for each agent (one agent-centric scene each, ``features``):

1. Encode the scene (``VectorNetEncoder``); the agent's own polyline feature after the global
   graph is its context ``x``.
2. Target prediction: for every candidate ``c`` (lane points in reach plus a grid,
   ``features.agent_candidates``) an MLP on ``[x, embed(c)]`` gives a logit (softmax over the
   candidates = P(target near c)) and an offset (the target is ``c + offset``). Trained with
   cross-entropy on the candidate nearest the logged end point, and smooth-L1 on its offset.
3. Motion estimation: a trajectory per target (``layers.TrajectoryCompletion``), trained with
   the logged end point as the target (teacher forcing).
4. Scoring and selection: an MLP on ``[x, embed(trajectory)]`` scores each completed trajectory;
   trained with cross-entropy against ``softmax(-D / T)`` over the ``train_scored_targets`` best
   targets' trajectories, ``D`` the largest distance to the logged future (the paper's target
   distribution). At inference the ``top_targets`` best targets are completed and scored, and 6
   are kept by non-maximum suppression on their end points (``decoding.select_by_nms``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import torch
from torch import nn
from torch.nn import functional as F

from p4p_sumo.models.scene_net import SceneNet, SceneNetConfig
from p4p_sumo.models.vectornet import FIRST_ROWS
from p4p_sumo.trajectory import HORIZON_STEPS, NUM_SAMPLES
from p4p_sumo.trajectory_models.decoding import select_by_nms
from p4p_sumo.trajectory_models.features import CANDIDATE_DIM, TrajectoryFeatureConfig
from p4p_sumo.trajectory_models.layers import (
    TrajectoryCompletion,
    deep_mlp,
    masked_logits,
    mlp,
    nearest_candidate,
    pair_forward,
    pair_forward_rows,
    relu,
    shared_candidates,
    trajectory_regression_loss,
)


@dataclass(frozen=True)
class TNTConfig(SceneNetConfig):
    """Network, candidate and selection sizes (stored with the weights)."""

    features: TrajectoryFeatureConfig = field(default_factory=TrajectoryFeatureConfig)
    hidden_size: int = 64
    subgraph_layers: int = 2  # VectorNet / M2I: 3; 2 halves the encoder cost (the 30 ms budget)
    attention_heads: int = 2
    global_layers: int = 1
    top_targets: int = 32  # inference: targets completed and scored (TNT: M = 50)
    train_scored_targets: int = 16  # training: trajectories the scoring loss ranks
    nms_distance_m: float = 2.0  # end points closer than this are one mode
    score_temperature_m: float = 2.0  # T of the scoring target softmax(-D / T)
    score_loss_weight: float = 0.5

    kind = "tnt"
    features_type = TrajectoryFeatureConfig

    def validate(self) -> None:
        super().validate()
        if self.top_targets < NUM_SAMPLES or self.train_scored_targets < 2:
            raise ValueError(f"TNTConfig: top_targets must be >= {NUM_SAMPLES} and train_scored_targets >= 2")


class TNTNet(SceneNet):
    config_type = TNTConfig

    def __init__(self, config: TNTConfig):
        super().__init__(config)
        h = config.hidden_size
        self.scale_m = config.features.position_scale_m
        # Two hidden layers each: with one, the candidate logits stayed near uniform for
        # hundreds of steps (the score needs a product of agent motion and candidate position).
        self.candidate_embed = mlp(CANDIDATE_DIM, h, h)
        self.target_head = deep_mlp(2 * h, h, 3)  # logit, offset x, offset y
        self.completion = TrajectoryCompletion(h)
        self.trajectory_embed = nn.Sequential(nn.Linear(HORIZON_STEPS * 2, h), relu())
        self.score_head = mlp(2 * h, h, 1)

    # -- stages ------------------------------------------------------------------------------
    def agent_feature(self, vectors, vector_mask, polyline_mask, memo=None, first_rows=None) -> torch.Tensor:
        """The agent's polyline (row 0) after the encoder. ``predict`` passes ``first_rows`` =
        ``FIRST_ROWS``: the last global layer then computes those polylines only (the other
        rows are never read; the same bits, ``VectorNetEncoder.forward``); training runs the
        full layer."""
        return self.encoder(vectors, vector_mask, polyline_mask, memo, first_rows=first_rows)[:, 0]

    def targets(self, agent, candidates, candidate_mask, share_grid: bool = False) -> tuple[torch.Tensor, torch.Tensor]:
        """``(N, M)`` masked logits and ``(N, M, 2)`` offsets (scaled).

        The head runs on the real candidates only (a third of the slots are padding), plus one
        zero candidate per agent whose output fills that agent's padded slots (``collate``
        pads with zeros): the function and the bits of the head on every slot
        (``pair_forward_rows``), for two thirds of the cost. ``share_grid`` (inference): the
        candidate embedding and the head's item half run once per distinct candidate (the
        grid every agent has, and the zero candidate, once: ``layers.shared_candidates``),
        the same bits; training embeds every row."""
        n, m = candidate_mask.shape
        real = candidate_mask.reshape(-1).nonzero().squeeze(1)  # flat slot of every real candidate
        owner = torch.cat([torch.div(real, m, rounding_mode="floor"), torch.arange(n, device=real.device)])
        real_items = candidates.reshape(n * m, -1).index_select(0, real)
        zero = candidates.new_zeros(1, candidates.shape[-1])  # the padded slots' candidate (``collate`` pads with zeros)
        shared = shared_candidates(real_items, n) if share_grid else None
        if shared is None:
            items = torch.cat([real_items, zero.expand(n, -1)])
            out = pair_forward_rows(self.target_head, agent, self.candidate_embed(items), owner)
        else:  # the grid and the zero candidate embedded once, not once per agent
            distinct, item_of_row = shared
            item_of_row = torch.cat([item_of_row, item_of_row.new_full((n,), distinct.shape[0])])
            out = pair_forward_rows(self.target_head, agent, self.candidate_embed(torch.cat([distinct, zero])), owner,
                                    item_of_row)
        r = real.numel()
        out = out[r:].repeat_interleave(m, dim=0).index_copy_(0, real, out[:r]).view(n, m, -1)
        return masked_logits(out[..., 0], candidate_mask), out[..., 1:]

    def score(self, agent, trajectories) -> torch.Tensor:
        """``(N, K, 80, 2)`` scaled trajectories -> ``(N, K)`` score logits."""
        n, k = trajectories.shape[:2]
        return pair_forward(self.score_head, agent, self.trajectory_embed(trajectories.reshape(n, k, -1)))[..., 0]

    # -- training ----------------------------------------------------------------------------
    def loss(self, vectors, vector_mask, polyline_mask, candidates, candidate_mask, future, future_valid) -> dict:
        """Loss terms; ``future`` ``(N, 80, 2)`` scaled agent-frame positions, valid at the end."""
        agent = self.agent_feature(vectors, vector_mask, polyline_mask)
        logits, offsets = self.targets(agent, candidates, candidate_mask)
        end = future[:, -1]
        label = nearest_candidate(candidates[..., :2], candidate_mask, end)
        rows = torch.arange(end.shape[0], device=end.device)
        cls = F.cross_entropy(logits, label)
        offset = F.smooth_l1_loss(offsets[rows, label] * self.scale_m, (end - candidates[rows, label, :2]) * self.scale_m,
                                  beta=1.0, reduction="none").sum(-1).mean()
        completed = self.completion(agent, end[:, None])[:, 0]
        regression = trajectory_regression_loss(completed, future, future_valid, self.scale_m)
        # Scoring: the best predicted targets' trajectories, ranked against the logged future.
        k = min(self.config.train_scored_targets, logits.shape[1])
        top = logits.detach().topk(k, dim=1).indices
        goals = (torch.gather(candidates[..., :2], 1, top[..., None].expand(-1, -1, 2))
                 + torch.gather(offsets.detach(), 1, top[..., None].expand(-1, -1, 2)))
        with torch.no_grad():
            trajectories = self.completion(agent, goals)
            dist = torch.linalg.vector_norm((trajectories - future[:, None]) * self.scale_m, dim=-1)  # (N, k, 80)
            dist = dist.masked_fill(~future_valid[:, None], 0.0).amax(dim=-1)
            target_dist = torch.softmax(-dist / self.config.score_temperature_m, dim=1)
        scores = self.score(agent, trajectories)
        scoring = -(target_dist * torch.log_softmax(scores, dim=1)).sum(1).mean()
        total = cls + offset + regression + self.config.score_loss_weight * scoring
        return {"loss": total, "target_cls": cls, "offset": offset, "regression": regression, "scoring": scoring}

    # -- inference ---------------------------------------------------------------------------
    def predict(self, vectors, vector_mask, polyline_mask, candidates, candidate_mask,
                memo=None) -> tuple[torch.Tensor, torch.Tensor]:
        """``(N, 6, 80, 2)`` scaled trajectories, best first, and ``(N, 6)`` ranking weights
        (``memo``: a ``models.polyline_memo.PolylineMemo``, the same bits)."""
        agent = self.agent_feature(vectors, vector_mask, polyline_mask, memo, first_rows=FIRST_ROWS)
        logits, offsets = self.targets(agent, candidates, candidate_mask, share_grid=True)
        k = min(self.config.top_targets, logits.shape[1])
        top_logits, top = logits.topk(k, dim=1)
        goals = (torch.gather(candidates[..., :2], 1, top[..., None].expand(-1, -1, 2))
                 + torch.gather(offsets, 1, top[..., None].expand(-1, -1, 2)))
        trajectories = self.completion(agent, goals)  # (N, k, 80, 2)
        scores = self.score(agent, trajectories).masked_fill(top_logits <= -1e8, float("-inf"))
        chosen = select_by_nms(trajectories[:, :, -1] * self.scale_m, scores, self.config.nms_distance_m)
        picked = torch.gather(trajectories, 1, chosen[..., None, None].expand(-1, -1, HORIZON_STEPS, 2))
        picked_scores = torch.gather(scores, 1, chosen)
        weights = torch.softmax(picked_scores.masked_fill(~torch.isfinite(picked_scores), -1e9), dim=1)
        return picked, weights
