"""Building blocks TNT and DenseTNT share: an MLP, the goal-conditioned trajectory completion,
and the losses of the goal classification and of trajectory regression.

Units: network inputs and outputs are agent-frame positions divided by ``position_scale_m``
(order 1); the losses convert back to metres so their size means something (a smooth-L1 of
1 = about 1 m of error).
"""

from __future__ import annotations

import torch
from torch import nn
from torch.nn import functional as F

from p4p_sumo.trajectory import HORIZON_STEPS

#: Logit of a padded candidate: never chosen, zero probability.
MASKED_LOGIT = -1e9


def relu() -> nn.ReLU:
    """The heads' ReLU, in place: it always follows a Linear or a LayerNorm, whose fresh output
    nothing else reads (neither one's backward needs its output), so no second tensor per layer
    is allocated and written. The same values as ``nn.ReLU()``."""
    return nn.ReLU(inplace=True)


def mlp(in_dim: int, hidden: int, out_dim: int) -> nn.Sequential:
    """Linear -> LayerNorm -> ReLU -> Linear, as TNT's heads."""
    return nn.Sequential(nn.Linear(in_dim, hidden), nn.LayerNorm(hidden), relu(), nn.Linear(hidden, out_dim))


def deep_mlp(in_dim: int, hidden: int, out_dim: int) -> nn.Sequential:
    """Two hidden layers (Linear -> LayerNorm -> ReLU each), then a Linear."""
    return nn.Sequential(nn.Linear(in_dim, hidden), nn.LayerNorm(hidden), relu(),
                         nn.Linear(hidden, hidden), nn.LayerNorm(hidden), relu(), nn.Linear(hidden, out_dim))


def pair_forward(head: nn.Sequential, per_agent: torch.Tensor, per_item: torch.Tensor) -> torch.Tensor:
    """``head(cat([per_agent broadcast to every item, per_item], -1))`` without building the
    concatenation: the first Linear is split into its agent and item halves, so the agent half
    is computed once per agent instead of once per candidate. Exactly the same function (and
    the same weights) as the concatenated form; it is what keeps hundreds of candidates per
    agent cheap. ``per_agent`` ``(N, A)``, ``per_item`` ``(N, M, B)``, ``head[0]`` a Linear
    on A + B inputs -> ``(N, M, out)``: ``pair_forward_rows`` of the N x M items in order (a
    matrix product of ``(N, M, B)`` is that of its ``(N * M, B)`` rows)."""
    n, m = per_item.shape[:2]
    owner = torch.arange(n, device=per_item.device).repeat_interleave(m)
    return pair_forward_rows(head, per_agent, per_item.reshape(n * m, -1), owner).view(n, m, -1)


def pair_forward_rows(head: nn.Sequential, per_agent: torch.Tensor, per_item: torch.Tensor,
                      owner: torch.Tensor, item_of_row: torch.Tensor | None = None) -> torch.Tensor:
    """``pair_forward`` on a flat list of items: ``per_item`` ``(R, B)``, item ``r`` belonging
    to agent ``owner[r]`` -> ``(R, out)``. For heads that run on the real candidates or goals
    only (a third of a batch's ``(N, M)`` slots are padding): the same bits as ``pair_forward``
    on the padded layout when R is ten rows or more and every layer has more than one output,
    as such a matrix product computes a row the same whatever other rows it holds and wherever
    the row lies (``tests/test_learned_passes.py``), and the agent half is added elementwise
    either way. A one-output layer (DenseTNT's goal head, which has always run this way)
    rounds a row depending on its neighbours.

    ``item_of_row`` ``(R,)``: ``per_item`` holds distinct items (``shared_candidates``), row
    ``r`` reading item ``item_of_row[r]``: the item half is computed once per distinct item
    (the same bits, by that row property) and gathered."""
    first = head[0]
    a = per_agent.shape[-1]
    x = per_item @ first.weight[:, a:].T
    if item_of_row is not None:
        x = x.index_select(0, item_of_row)
    x += (per_agent @ first.weight[:, :a].T + first.bias).index_select(0, owner)  # a row copy, cheaper than [owner]
    for layer in list(head)[1:]:
        x = layer(x)
    return x


#: Fewest distinct candidates ``shared_candidates`` embeds in one product (MKL computes a
#: row of a product with fewer rows another way, ``pair_forward_rows``).
MIN_DISTINCT_ROWS = 16


def shared_candidates(items: torch.Tensor, num_agents: int) -> tuple[torch.Tensor, torch.Tensor] | None:
    """``(distinct, item_of_row)`` with ``distinct[item_of_row]`` the bytes of ``items``: the
    real candidates ``(R, 3)`` with the grid (``features.candidate_layout``: the non-lane rows,
    the same G points after every agent's lane points) kept once instead of once per agent.
    Why: the grid is half of a busy pass's candidates, and the candidate embedding of a row
    depends on that row alone (per-row LayerNorm and ReLU, and products whose row bits do not
    depend on the other rows from ten rows up, ``pair_forward_rows``), so embedding the
    distinct rows and gathering gives the bits of embedding every row. ``None`` (embed every
    row) when the non-lane rows are not ``num_agents`` copies, byte for byte, of one block,
    or the distinct rows are fewer than ``MIN_DISTINCT_ROWS``."""
    lane = items[:, 2] != 0
    grid_at = (~lane).nonzero().squeeze(1)
    g = grid_at.numel() // max(num_agents, 1)
    if g == 0 or g * num_agents != grid_at.numel():
        return None
    grid = items.index_select(0, grid_at).view(num_agents, g, -1)
    bits = grid.view(torch.int32)
    if not torch.equal(bits, bits[:1].expand_as(bits)):
        return None
    lane_at = lane.nonzero().squeeze(1)
    num_lane = lane_at.numel()
    if num_lane + g < MIN_DISTINCT_ROWS:
        return None
    arange = torch.arange(num_lane + g, device=items.device)
    item_of_row = torch.empty(items.shape[0], dtype=torch.long, device=items.device)
    item_of_row.index_copy_(0, lane_at, arange[:num_lane])
    item_of_row.index_copy_(0, grid_at, arange[num_lane:].repeat(num_agents))  # agent-major, G each
    return torch.cat([items.index_select(0, lane_at), grid[0]]), item_of_row


class TrajectoryCompletion(nn.Module):
    """``(agent feature, goal)`` -> the 80 positions leading there (TNT stage 2, DenseTNT's
    completion). Goal-conditioned and deterministic: one trajectory per goal."""

    def __init__(self, hidden: int):
        super().__init__()
        self.goal_embed = nn.Sequential(nn.Linear(2, hidden), relu())
        self.head = nn.Sequential(nn.Linear(2 * hidden, 2 * hidden), nn.LayerNorm(2 * hidden), relu(),
                                  nn.Linear(2 * hidden, HORIZON_STEPS * 2))

    def forward(self, agent: torch.Tensor, goals: torch.Tensor) -> torch.Tensor:
        """``agent`` ``(N, H)``, ``goals`` ``(N, K, 2)`` scaled -> ``(N, K, 80, 2)`` scaled."""
        n, k, _ = goals.shape
        return pair_forward(self.head, agent, self.goal_embed(goals)).view(n, k, HORIZON_STEPS, 2)


def nearest_candidate(candidates_xy: torch.Tensor, candidate_mask: torch.Tensor, end_xy: torch.Tensor) -> torch.Tensor:
    """Index of the real candidate nearest to each ``end_xy`` ``(N, 2)``: the classification label."""
    d = torch.linalg.vector_norm(candidates_xy - end_xy[:, None], dim=-1)
    return d.masked_fill(~candidate_mask, float("inf")).argmin(dim=1)


def masked_logits(logits: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    return logits.masked_fill(~mask, MASKED_LOGIT)


def trajectory_regression_loss(pred: torch.Tensor, target: torch.Tensor, valid: torch.Tensor, scale_m: float) -> torch.Tensor:
    """Smooth-L1 (1 m) over the valid steps, metres; ``pred`` / ``target`` ``(N, 80, 2)`` scaled."""
    err = F.smooth_l1_loss(pred * scale_m, target * scale_m, reduction="none", beta=1.0).sum(-1)  # (N, 80)
    w = valid.to(err.dtype)
    return (err * w).sum() / w.sum().clamp(min=1.0)
