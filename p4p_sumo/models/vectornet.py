"""VectorNet encoder (Gao et al. 2020) as used by M2I's relation predictor (Sun et al. 2022).

Why its own module: the relation predictor uses it now, TNT / DenseTNT will reuse it later; the
encoder knows nothing about what a vector means, only that a scene is a set of polylines, each a
short sequence of fixed-width vectors.

Shapes (B scenes, P polylines per scene, V vectors per polyline, D features per vector):

* ``vectors`` ``(B, P, V, D)`` float32, ``vector_mask`` ``(B, P, V)`` bool (True = real vector),
  ``polyline_mask`` ``(B, P)`` bool (True = real polyline, i.e. at least one real vector).
* Output ``(B, P, H)``: one feature per polyline after the global attention graph, H the hidden
  size. Padded polylines get zeros and never take part in attention.

Architecture (M2I sizes are the defaults: hidden 128, 3 subgraph layers):

1. Polyline subgraph, per layer: ``Linear -> LayerNorm -> ReLU`` on every vector, then each
   vector's output is concatenated with the max-pool of the outputs over its polyline (masked),
   so a vector sees its whole polyline. The polyline feature is the max-pool of the last layer's
   per-vector output (H wide).
2. Global interaction graph: multi-head self-attention over the polylines of a scene (masked),
   with a residual connection and LayerNorm, so every polyline sees the agents and lanes near it.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING

import torch
from torch import nn
from torch.nn import functional as F

if TYPE_CHECKING:
    from p4p_sumo.models.polyline_memo import PolylineMemo

#: Attention logit of a padded polyline: zero weight after the softmax.
_MASKED = -1e4

#: Polylines per scene the last global layer computes when a caller reads only the first ones
#: (TNT reads the agent's, row 0): 16 rows per scene keep every product at 16 rows or more,
#: where MKL computes a row the same whatever other rows the product holds (fewer can round
#: differently, ``models.polyline_memo``).
FIRST_ROWS = 16


@dataclass(frozen=True)
class VectorNetConfig:
    """Sizes of the encoder. ``vector_dim`` is fixed by the feature layout of the caller."""

    vector_dim: int
    hidden_size: int = 128
    subgraph_layers: int = 3
    attention_heads: int = 2
    global_layers: int = 1

    def validate(self) -> None:
        if self.vector_dim < 1 or self.hidden_size < 1 or self.subgraph_layers < 1 or self.global_layers < 1:
            raise ValueError(f"VectorNetConfig: sizes must be positive, got {self}")
        if self.hidden_size % self.attention_heads:
            raise ValueError(f"VectorNetConfig: hidden_size {self.hidden_size} not divisible by {self.attention_heads} heads")

    def to_dict(self) -> dict:
        return asdict(self)


def masked_max(x: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Max-pool ``x`` ``(..., V, H)`` over its vectors (axis -2) where ``mask`` ``(..., V)`` is
    True; 0 for a polyline with no vector masked in.

    ``x`` must be non-negative (every caller pools ReLU outputs): then zeroing the padded
    vectors and taking ``amax`` is exactly the masked max, and it is the fast form on CPU:
    ``masked_fill`` with a broadcast mask and ``max(dim)`` (which also computes indices) were
    10x and 27x slower than a multiply and ``amax`` on one step's batch, and the subgraph's
    pooling was the largest cost of TNT / DenseTNT inference. ``PolylineSubgraph`` pools this
    way with the zeroing done once per layer (``zero_padded``).
    """
    return (x * mask.unsqueeze(-1)).amax(dim=-2)


def zero_padded(x: torch.Tensor, keep: torch.Tensor) -> torch.Tensor:
    """``x`` ``(..., V, H)`` times ``keep`` ``(..., V, 1)`` (1.0 for a real vector, 0.0 for a
    padded one): the padded vectors' rows set to zero, the real rows unchanged, so ``amax`` over
    V is ``masked_max``.

    In place when no gradient is recorded (inference): a layer's output is a fresh tensor, and
    not allocating and writing a second one per layer made the subgraph a fifth cheaper on
    bundled-scene batches. With autograd on (training) it is a copy, as ReLU's backward reads
    the output it would overwrite.
    """
    return x * keep if torch.is_grad_enabled() else x.mul_(keep)


class PolylineSubgraph(nn.Module):
    """Per-polyline subgraph: vectors -> one H-wide feature per polyline."""

    def __init__(self, vector_dim: int, hidden_size: int, num_layers: int):
        super().__init__()
        self.layers = nn.ModuleList()
        width = vector_dim
        for _ in range(num_layers):
            # ReLU in place on the LayerNorm's fresh output (LayerNorm's backward does not read it)
            self.layers.append(nn.Sequential(nn.Linear(width, hidden_size), nn.LayerNorm(hidden_size), nn.ReLU(inplace=True)))
            width = 2 * hidden_size  # own output ++ max-pool over the polyline

    def forward(self, vectors: torch.Tensor, vector_mask: torch.Tensor) -> torch.Tensor:
        # Each layer's output has its padded vectors zeroed (they matter nowhere but in the pool,
        # and a real vector's row does not depend on them), so every pool is a plain amax.
        keep = vector_mask.unsqueeze(-1).to(vectors.dtype)
        out = zero_padded(self.layers[0](vectors), keep)  # (..., V, H)
        for i in range(1, len(self.layers)):  # (slicing a ModuleList builds a new ModuleList every call)
            layer = self.layers[i]
            pooled = out.amax(dim=-2)  # (..., H), = masked_max(out, vector_mask)
            # Linear on [out, pooled broadcast over V], without building the concatenation:
            # the pooled half is the same for every vector of a polyline, so it is computed once
            # per polyline. The same function and weights as the concatenated form.
            linear, norm, act = layer
            h = out.shape[-1]
            y = out @ linear.weight[:, :h].T
            y += (pooled @ linear.weight[:, h:].T + linear.bias).unsqueeze(-2)
            out = zero_padded(act(norm(y)), keep)
        return out.amax(dim=-2)


class GlobalGraph(nn.Module):
    """Masked multi-head self-attention over polylines, residual + LayerNorm."""

    def __init__(self, hidden_size: int, num_heads: int):
        super().__init__()
        self.num_heads = num_heads
        self.qkv = nn.Linear(hidden_size, 3 * hidden_size)
        self.out = nn.Linear(hidden_size, hidden_size)
        self.norm = nn.LayerNorm(hidden_size)

    def forward(self, x: torch.Tensor, polyline_mask: torch.Tensor, rows: int | None = None) -> torch.Tensor:
        """``(B, P, H)`` -> ``(B, P, H)``; with ``rows``, the outputs of the first ``rows``
        polylines of each scene only, ``(B, min(rows, P), H)``: their query projection,
        attention, ``out`` and LayerNorm run on those rows alone (keys and values still come
        from every polyline). The same bits as the rows of the full output: each step is per
        row or a matrix product, whose rows do not depend on its other rows when it holds ten
        or more (``FIRST_ROWS``; ``tests/test_learned_shortcuts.py`` checks it on real scenes)."""
        b, p, h = x.shape
        d = h // self.num_heads
        if rows is None or rows >= p:
            q, k, v = self.qkv(x).view(b, p, 3, self.num_heads, d).permute(2, 0, 3, 1, 4)  # (B, heads, P, d) each
            r = p
        else:
            r = rows
            weight, bias = self.qkv.weight, self.qkv.bias  # rows: q, k, v projections
            q = F.linear(x[:, :r], weight[:h], bias[:h]).view(b, r, self.num_heads, d).transpose(1, 2)
            k, v = F.linear(x, weight[h:], bias[h:]).view(b, p, 2, self.num_heads, d).permute(2, 0, 3, 1, 4)
        scores = (q @ k.transpose(-1, -2)) / math.sqrt(d)  # (B, heads, r, P)
        scores = scores.masked_fill(~polyline_mask[:, None, None, :], _MASKED)
        attended = torch.softmax(scores, dim=-1) @ v  # (B, heads, r, d)
        attended = attended.transpose(1, 2).reshape(b, r, h)
        y = self.norm(x[:, :r] + self.out(attended))
        return y * polyline_mask[:, :r].unsqueeze(-1)


class VectorNetEncoder(nn.Module):
    """Subgraph per polyline, then the global graph: ``(B, P, V, D) -> (B, P, H)``."""

    def __init__(self, config: VectorNetConfig):
        super().__init__()
        config.validate()
        self.config = config
        self.subgraph = PolylineSubgraph(config.vector_dim, config.hidden_size, config.subgraph_layers)
        self.global_graph = nn.ModuleList(
            GlobalGraph(config.hidden_size, config.attention_heads) for _ in range(config.global_layers)
        )

    def forward(self, vectors: torch.Tensor, vector_mask: torch.Tensor, polyline_mask: torch.Tensor,
                memo: PolylineMemo | None = None, first_rows: int | None = None) -> torch.Tensor:
        """``memo``: the subgraph features of polylines seen at the last step taken from it (run
        time; the same bits, ``polyline_memo``). ``first_rows``: only the first that many
        polylines' outputs are returned, ``(B, min(first_rows, P), H)``, the last global layer
        computing only those (``GlobalGraph.forward``; the same bits as the full output's)."""
        if memo is None:
            x = self.subgraph(vectors, vector_mask) * polyline_mask.unsqueeze(-1)
        else:
            x = memo.features(self.subgraph, vectors, vector_mask, polyline_mask)
        last = len(self.global_graph) - 1
        for i, layer in enumerate(self.global_graph):
            x = layer(x, polyline_mask, first_rows if i == last else None)
        return x
