"""Round 12's inference shortcuts of TNT give the bits of the plain forms, on a real busy
batch (the bundled 95-agent scene's first 40 agents, the shipped weights) cut to several pass
sizes, as closed-loop runs must stay byte-identical (issue 19): TNT's last global layer on the
first polylines only, the candidate grid embedded once per batch. Every comparison is
``torch.equal``."""

from __future__ import annotations

import pytest
import torch

from p4p_sumo.models.vectornet import FIRST_ROWS
from p4p_sumo.process.torch_inference import torch_inference
from p4p_sumo.trajectory_models.layers import MIN_DISTINCT_ROWS, shared_candidates
from tests.test_learned_exact import busy_inputs  # noqa: F401  (the fixture)

PASS_SIZES = (1, 2, 5, 9, 17, 32, 40)


def _cut(inputs, agents: int):
    return tuple(t[:agents] for t in inputs)


def _same_bits(a: torch.Tensor, b: torch.Tensor) -> bool:
    return a.dtype == b.dtype and a.shape == b.shape and torch.equal(a.view(torch.int32), b.view(torch.int32))


@pytest.mark.parametrize("kind", ["tnt", "densetnt"])
def test_encoder_first_rows_are_the_rows_of_the_full_output(kind, busy_inputs):  # noqa: F811
    net, inputs = busy_inputs[kind]
    with torch_inference(num_threads=1):
        for agents in PASS_SIZES:
            vectors, vector_mask, polyline_mask = _cut(inputs, agents)[:3]
            full = net.encoder(vectors, vector_mask, polyline_mask)
            first = net.encoder(vectors, vector_mask, polyline_mask, first_rows=FIRST_ROWS)
            assert first.shape == (agents, FIRST_ROWS, full.shape[-1]) < full.shape
            assert _same_bits(first, full[:, :FIRST_ROWS]), f"{kind}: {agents} agents"
            assert torch.equal(net.encoder(vectors, vector_mask, polyline_mask, first_rows=10_000), full)


def test_shared_candidates_rebuild_every_row_and_refuse_what_is_not_one_grid(busy_inputs):  # noqa: F811
    _, (*_, candidates, candidate_mask) = busy_inputs["tnt"]
    n, m = candidate_mask.shape
    items = candidates.reshape(n * m, -1)[candidate_mask.reshape(-1)]
    distinct, item_of_row = shared_candidates(items, n)
    assert _same_bits(distinct.index_select(0, item_of_row), items)
    grid = int((items[:, 2] == 0).sum()) // n
    assert distinct.shape[0] == items.shape[0] - (n - 1) * grid  # the grid kept once
    moved = items.clone()
    moved[torch.nonzero(moved[:, 2] == 0)[-1], 0] += 1.0  # one agent's grid point differs
    assert shared_candidates(moved, n) is None
    assert shared_candidates(items[items[:, 2] == 0][: MIN_DISTINCT_ROWS - 1], 1) is None  # too few rows
    assert shared_candidates(items, n + 1) is None  # not one block per agent


def test_tnt_targets_with_the_grid_shared_equal_the_plain_targets(busy_inputs):  # noqa: F811
    net, inputs = busy_inputs["tnt"]
    with torch_inference(num_threads=1):
        for agents in PASS_SIZES:
            vectors, vector_mask, polyline_mask, candidates, candidate_mask = _cut(inputs, agents)
            agent = net.agent_feature(vectors, vector_mask, polyline_mask)
            assert _same_bits(net.agent_feature(vectors, vector_mask, polyline_mask, first_rows=FIRST_ROWS), agent)
            n, m = candidate_mask.shape
            assert shared_candidates(candidates.reshape(n * m, -1)[candidate_mask.reshape(-1)], n) is not None
            plain = net.targets(agent, candidates, candidate_mask)
            shared = net.targets(agent, candidates, candidate_mask, share_grid=True)
            for a, b in zip(plain, shared):
                assert _same_bits(a.contiguous(), b.contiguous()), f"{agents} agents"
