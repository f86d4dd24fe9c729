"""The polyline subgraph's outputs kept from one closed-loop step to the next (run time).

Why: a polyline's subgraph feature (``vectornet.PolylineSubgraph``) depends on its own vectors
and vector mask alone, and at run time the same polyline, bit for bit, comes back step after
step: an agent standing still (queued at a light, parked) sees its lanes, and its standing
neighbours, in the same frame as at the last step. In the bundled scenes 25-68% of the real
polylines a TNT run feeds the subgraph were fed to it at the step before, and the subgraph is
a third to a half of the encoder.

Exact: a kept feature is the feature of the same bytes; the subgraph then runs on the new
polylines alone, gathered into a batch of their own, and a polyline's feature in that batch has
the bits of the full batch's because every operation is per vector or per polyline (LayerNorm,
ReLU, the masked max-pool) or a matrix product, which computes a row the same whatever other
rows it holds when it has ten rows or more and more than one output (MKL; the property
``trajectory_models.layers.pair_forward_rows`` relies on, ``tests/test_polyline_memo.py``
checks it for these shapes). A batch of fewer than ``MIN_POLYLINES`` new polylines is padded with
empty ones (all vectors masked out) up to that, so no product has fewer than ten rows.

Keyed by the polyline's bytes (its ``V x D`` float32 vectors and ``V`` mask bytes), not by agent
or slot, so whatever scene holds the polyline gets it. Bounded: only the polylines of the last
step (``begin_step``) and of the current one are kept (about 1 KB each: up to 9 MB more at the peak
of a 97-agent run); a step more back added next to nothing in the bundled scenes (a standing
agent's polylines recur at every step, so they stay kept). Scoped to one subgraph: fed another
one, it starts afresh; the predictor makes a new one with each lane map (each run).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

#: A batch of new polylines is padded up to this many: the pooled half of every subgraph layer
#: is a product of one row per polyline, and below ten rows MKL computes rows another way.
MIN_POLYLINES = 16


def _hash_weights(count: int) -> np.ndarray:
    """Fixed odd 64-bit multipliers: a row's hash is its 64-bit words times these, summed with
    wrap-around (integer arithmetic: the same bits wherever the row lies)."""
    return np.random.default_rng(0).integers(-(2**63), 2**63 - 1, size=count, dtype=np.int64) | 1


@dataclass
class _Call:
    """One ``features`` call's polylines as the memo keeps them: no copies, the call's own arrays."""

    words: np.ndarray  # (B * P, W) int64: every slot's vectors' bytes
    mask: np.ndarray  # (B * P, V) bool
    real: np.ndarray  # (R,) flat slots of the real polylines
    hashes: np.ndarray  # (R,) int64: their hashes
    features: torch.Tensor  # (B * P, H): every slot's feature


class PolylineMemo:
    """``features`` = ``subgraph(vectors, vector_mask) * polyline_mask`` with the polylines of the
    last step taken from it; ``begin_step`` once per step.

    A polyline is looked up by a 64-bit hash of its vectors' bytes (an integer product and a
    sorted search, a fraction of the cost of hashing the bytes in a dict), and a polyline
    found is checked against the kept bytes (vectors and mask) before its feature is used: a
    hash collision is only a polyline computed afresh. The kept polylines are the last step's
    calls' own arrays (the step's batch, alive during that step anyway), not copies."""

    def __init__(self) -> None:
        self._start(None)
        self.polylines = 0  # real polylines fed and of them found kept (for measurements)
        self.found = 0

    def _start(self, subgraph: torch.nn.Module | None) -> None:
        """Nothing kept, for ``subgraph``."""
        self._subgraph = subgraph
        self._kept: list[_Call] = []  # the last step's calls
        self._sorted_hashes = np.zeros(0, dtype=np.int64)  # their real polylines' hashes, sorted
        self._sorted_call = np.zeros(0, dtype=np.int64)  # ... the call and flat slot of each
        self._sorted_slot = np.zeros(0, dtype=np.int64)
        self._step: list[_Call] = []  # this step's calls
        self._weights = np.zeros(0, dtype=np.int64)

    def begin_step(self) -> None:
        """The polylines of the step that ends now become the kept ones (the older are dropped)."""
        self._kept, self._step = self._step, []
        hashes = np.concatenate([c.hashes for c in self._kept]) if self._kept else np.zeros(0, dtype=np.int64)
        order = np.argsort(hashes, kind="stable")
        self._sorted_hashes = hashes[order]
        self._sorted_call = np.repeat(np.arange(len(self._kept)), [c.hashes.size for c in self._kept])[order]
        self._sorted_slot = (np.concatenate([c.real for c in self._kept]) if self._kept else np.zeros(0, dtype=np.int64))[order]

    def features(self, subgraph: torch.nn.Module, vectors: torch.Tensor, vector_mask: torch.Tensor,
                 polyline_mask: torch.Tensor) -> torch.Tensor:
        """``(B, P, V, D)`` float32 vectors, ``(B, P, V)`` and ``(B, P)`` masks (CPU) -> ``(B, P, H)``
        features (zeros for padded polylines), those of kept polylines taken from the memo."""
        if subgraph is not self._subgraph:
            self._start(subgraph)
        b, p, v, d = vectors.shape
        flat_vectors = vectors.reshape(b * p, v * d)
        flat_mask = vector_mask.reshape(b * p, v)
        raw = flat_vectors.numpy().view(np.uint8)
        words = raw.view(np.int64) if raw.shape[1] % 8 == 0 else np.pad(raw, ((0, 0), (0, -raw.shape[1] % 8))).view(np.int64)
        mask = flat_mask.numpy()
        real = np.flatnonzero(polyline_mask.reshape(-1).numpy())
        if self._weights.size != words.shape[1]:
            self._weights = _hash_weights(words.shape[1])
        # The same integers as ``words @ weights`` (integer arithmetic wraps the same in any order),
        # a little sooner: numpy's integer matmul has no BLAS, and its loop is slower than einsum's.
        hashes = np.einsum("ij,j->i", words, self._weights)[real]
        # Every real slot's row is written below (found or computed): only the padded slots are zeroed.
        out = flat_vectors.new_empty(b * p, subgraph.layers[-1][0].out_features)
        if real.size < b * p:
            padded = np.ones(b * p, dtype=bool)
            padded[real] = False
            out.index_fill_(0, torch.from_numpy(np.flatnonzero(padded)), 0.0)
        found = np.zeros(real.size, dtype=bool)
        if self._sorted_hashes.size:
            # Searched in hash order (then put back in slot order): a sorted search for sorted
            # keys walks the kept hashes forward, several times faster than random keys'.
            order = np.argsort(hashes)
            at = np.empty(hashes.size, dtype=np.int64)
            at[order] = np.searchsorted(self._sorted_hashes, hashes[order])
            np.minimum(at, self._sorted_hashes.size - 1, out=at)
            match = np.flatnonzero(self._sorted_hashes[at] == hashes)
            calls, slots = self._sorted_call[at[match]], self._sorted_slot[at[match]]
            for i, call in enumerate(self._kept):
                mine = calls == i
                if not mine.any():
                    continue
                here, there = real[match[mine]], slots[mine]
                # The bytes themselves, so a hash collision is a miss; all of them at once first (the
                # usual case: every match is the same polyline), row by row only if one differs.
                # (``np.take`` along rows: a third of the time of the same fancy index.)
                kept_words, kept_mask = np.take(call.words, there, axis=0), np.take(call.mask, there, axis=0)
                these_words, these_mask = np.take(words, here, axis=0), np.take(mask, here, axis=0)
                if np.array_equal(kept_words, these_words) and np.array_equal(kept_mask, these_mask):
                    same = np.ones(there.size, dtype=bool)
                else:
                    same = (kept_words == these_words).all(axis=1) & (kept_mask == these_mask).all(axis=1)
                here, there = here[same], there[same]
                out.index_copy_(0, torch.from_numpy(here), call.features.index_select(0, torch.from_numpy(there)))
                found[match[mine][same]] = True
        new = torch.from_numpy(real[~found])
        if new.numel():
            new_vectors, new_mask = flat_vectors.index_select(0, new), flat_mask.index_select(0, new)
            if new.numel() < MIN_POLYLINES:  # padded with empty polylines (dropped)
                pad = MIN_POLYLINES - new.numel()
                new_vectors = torch.cat([new_vectors, new_vectors.new_zeros(pad, v * d)])
                new_mask = torch.cat([new_mask, new_mask.new_zeros(pad, v)])
            computed = subgraph(new_vectors.view(-1, v, d), new_mask)
            out.index_copy_(0, new, computed[: new.numel()])
        self.polylines += real.size
        self.found += int(np.count_nonzero(found))
        self._step.append(_Call(words, mask, real, hashes, out))
        return out.view(b, p, -1)
