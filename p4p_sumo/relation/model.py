"""The relation predictor: P(agent yields to ego) from histories and the map (paper Sec. IV-B).

``RelationNet`` is a VectorNet encoder (``p4p_sumo.models.vectornet``) over one scene per ego
frame, and an MLP head on the pair of polyline features (ego slot, target slot) giving two logits,
pass (0) and yield (1). Because the head reads the target from the encoded scene, every target
of one ego is classified from a single encoding: all conflicting agents of a closed-loop step
cost one forward pass.

``RelationPredictor`` is the API for the rest of the project (the ``p4p`` predictor and the
reactive agent policy)::

    rel = RelationPredictor.load()                       # shipped weights, or .load(path)
    lane_map = rel.lane_map_from_sumo(lane_graph)        # once per run
    p = rel.predict_yield_probability(history, history_valid, object_types,
                                      ego_indices, agent_indices, lane_map)

Pairs may have different egos (a reactive agent asks from its own frame); pairs sharing an ego
share a scene, and all scenes go through the network in one batch.

Weights file: ``torch.save`` of a plain dict ``{"format", "config", "state_dict", "meta"}``
(config and meta hold only numbers, strings, lists and dicts), so it loads with
``torch.load(..., weights_only=True)``.
"""

from __future__ import annotations

import copy

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch
from torch import nn

from p4p_sumo.errors import InputError
from p4p_sumo.process.malloc_tuning import keep_freed_memory
from p4p_sumo.process.torch_inference import torch_inference
from p4p_sumo.models import WEIGHTS_DIR
from p4p_sumo.models.scene_features import FeatureConfig, LaneMap, build_scene
from p4p_sumo.models.scene_net import SceneNet, SceneNetConfig
from p4p_sumo.models.vectornet import FIRST_ROWS
from p4p_sumo.models.weights_file import read_weights_file, restore_net, write_weights_file
from p4p_sumo.relation.features import SceneBatch, collate

WEIGHTS_FORMAT = "p4p-sumo-relation-v1"
DEFAULT_WEIGHTS = WEIGHTS_DIR / "relation.pt"
PASS, YIELD = 0, 1


class RelationWeightsError(InputError):
    """A weights file that is missing or not a relation model: one line for the user."""


@dataclass(frozen=True)
class RelationModelConfig(SceneNetConfig):
    """Everything needed to rebuild the network and its inputs (saved with the weights)."""

    features: FeatureConfig = field(default_factory=FeatureConfig)
    hidden_size: int = 64  # M2I: 128; 64 keeps 16 pairs under 10 ms on 2 shared CPU cores
    subgraph_layers: int = 3  # M2I: 3
    attention_heads: int = 2
    global_layers: int = 1

    features_type = FeatureConfig


class RelationNet(SceneNet):
    """VectorNet encoder + pair head. The ego is polyline slot 0 of every scene."""

    config_type = RelationModelConfig

    def __init__(self, config: RelationModelConfig):
        super().__init__(config)
        h = config.hidden_size
        self.head = nn.Sequential(nn.Linear(2 * h, h), nn.LayerNorm(h), nn.ReLU(), nn.Linear(h, 2))

    def forward(self, vectors, vector_mask, polyline_mask, pair_scene, pair_target_slot,
                first_rows: int | None = None) -> torch.Tensor:
        """``(n, 2)`` logits (pass, yield) for the ``n`` (scene, target slot) queries.
        ``first_rows``: the encoder's last global layer computes only the first that many
        polylines of each scene (``VectorNetEncoder.forward``); every queried slot must lie
        among them."""
        encoded = self.encoder(vectors, vector_mask, polyline_mask, first_rows=first_rows)  # (B, P or rows, H)
        ego = encoded[pair_scene, 0]
        target = encoded[pair_scene, pair_target_slot]
        return self.head(torch.cat([ego, target], dim=-1))

    def forward_batch(self, batch: SceneBatch, device: torch.device | str = "cpu") -> torch.Tensor:
        """``forward`` of ``batch`` (inference). The head reads the ego (slot 0) and the targets,
        which ``build_scene`` puts right after it, so the last global layer computes only the
        first ``query_rows(batch)`` polylines (a busy scene's 96 become 16): the same bits as
        the full encoding's rows (``vectornet.FIRST_ROWS``; ``tests/test_relation_rows.py``)."""
        return self(*batch_tensors(batch, device), first_rows=query_rows(batch))


def query_rows(batch: SceneBatch) -> int:
    """How many leading polylines per scene the head of ``batch``'s queries reads: through the
    highest target slot, and at least ``FIRST_ROWS`` (below that many rows a product can round
    differently)."""
    top = int(batch.pair_target_slot.max()) + 1 if batch.pair_target_slot.size else 1
    return max(FIRST_ROWS, top)


def batch_tensors(batch: SceneBatch, device) -> tuple[torch.Tensor, ...]:
    return (
        torch.from_numpy(batch.vectors).to(device),
        torch.from_numpy(batch.vector_mask).to(device),
        torch.from_numpy(batch.polyline_mask).to(device),
        torch.from_numpy(batch.pair_scene).to(device),
        torch.from_numpy(batch.pair_target_slot).to(device),
    )


def save_weights(net: RelationNet, path: str | Path, meta: dict | None = None) -> None:
    """Write ``net`` as a weights-only-loadable file (CPU tensors)."""
    write_weights_file(path, WEIGHTS_FORMAT, net, meta)


def load_weights(path: str | Path) -> tuple[RelationNet, dict]:
    """``(net in eval mode on the CPU, meta)`` from a file written by ``save_weights``."""
    blob = read_weights_file(path, WEIGHTS_FORMAT, "relation weights", "relation model", RelationWeightsError)
    return restore_net(blob, RelationNet, "relation weights", path, RelationWeightsError)


class _LoadedNets:
    """The relation nets this process has loaded, by file (resolved path, size, modification
    time: a file written again is loaded again) and device (``Module.to`` moves a net in place,
    so each device has its own copy). A few entries at most: a process uses one or two files."""

    MAX_ENTRIES = 4

    def __init__(self):
        self._nets: dict[tuple, tuple[RelationNet, dict]] = {}

    def get(self, path: Path, device: str) -> tuple[RelationNet, dict]:
        """``(net, a copy of its meta)`` of the weights file ``path`` on ``device``."""
        try:
            stat = path.stat()
            key = (str(path.resolve()), stat.st_size, stat.st_mtime_ns, str(device))
        except OSError:
            key = None  # load_weights names the missing file
        if key is None or key not in self._nets:
            net, meta = load_weights(path)
            if key is None:
                return net, meta
            while len(self._nets) >= self.MAX_ENTRIES:
                self._nets.pop(next(iter(self._nets)))
            self._nets[key] = (net.to(device).eval(), meta)
        net, meta = self._nets[key]
        return net, copy.deepcopy(meta)

    def clear(self) -> None:
        self._nets.clear()


_LOADED_NETS = _LoadedNets()


class RelationPredictor:
    """P(agent yields to ego) for (ego, agent) pairs of one observation."""

    #: Torch threads during inference. One step's batch is small, so it is latency-bound: on a
    #: shared 2-core machine a second thread only adds synchronisation (measured 3-5x slower
    #: under load). None leaves torch's setting alone.
    DEFAULT_NUM_THREADS = 1

    def __init__(self, net: RelationNet, meta: dict | None = None, device: str = "cpu",
                 num_threads: int | None = DEFAULT_NUM_THREADS):
        keep_freed_memory()  # per-step tensors reuse heap pages instead of page-faulting
        self.net = net.to(device).eval()
        self.meta = meta or {}
        self.device = device
        self.num_threads = num_threads

    @classmethod
    def load(cls, path: str | Path | None = None, device: str = "cpu",
             num_threads: int | None = DEFAULT_NUM_THREADS) -> "RelationPredictor":
        """From ``path``, or the weights shipped in the package when ``path`` is None.

        The loaded net is kept for the process (``_LOADED_NETS``): every closed-loop run of a
        ``compare`` worker loads the same file, for the reactive agents and again for the
        ``p4p`` predictors (4-8 ms CPU each). Inference never changes the net (eval mode,
        ``torch.inference_mode``), so the predictors of one process can share it."""
        weights = Path(DEFAULT_WEIGHTS if path is None else path)
        net, meta = _LOADED_NETS.get(weights, device)
        return cls(net, meta, device, num_threads)

    @property
    def feature_config(self) -> FeatureConfig:
        return self.net.config.features

    def lane_map_from_sumo(self, lane_graph) -> LaneMap:
        return LaneMap.from_sumo_lane_graph(lane_graph, self.feature_config)

    def lane_map_from_road_map(self, road_map) -> LaneMap:
        return LaneMap.from_road_map(road_map, self.feature_config)

    def predict_yield_probability(
        self,
        history: np.ndarray,
        history_valid: np.ndarray,
        object_types: np.ndarray,
        ego_indices: np.ndarray,
        agent_indices: np.ndarray,
        lane_map: LaneMap,
    ) -> np.ndarray:
        """``(n,)`` float64 P(agent ``agent_indices[i]`` yields to ``ego_indices[i]``).

        ``history`` ``(A, 11, STATE_DIM)``, ``history_valid`` ``(A, 11)`` and ``object_types``
        ``(A,)`` as in ``PredictionInput``; indices are rows of these arrays; every ego must be
        valid now. One forward pass for all pairs.
        """
        egos = np.asarray(ego_indices, dtype=np.int64).ravel()
        agents = np.asarray(agent_indices, dtype=np.int64).ravel()
        if egos.shape != agents.shape:
            raise ValueError("predict_yield_probability: ego_indices and agent_indices must pair up")
        if egos.size == 0:
            return np.zeros(0)
        if (egos == egos[0]).all():  # one ego (every reactive agent's query): no regrouping
            scene = build_scene(history, history_valid, object_types, int(egos[0]), agents, lane_map, self.feature_config)
            return self._yield_probability(collate([scene]))
        unique_egos = np.unique(egos)
        scenes = [
            build_scene(history, history_valid, object_types, int(e), agents[egos == e], lane_map, self.feature_config)
            for e in unique_egos
        ]
        batch = collate(scenes)
        p_yield = self._yield_probability(batch)
        # collate lists queries scene by scene, each scene's in the order of its pairs.
        out = np.empty(egos.size)
        for k, e in enumerate(unique_egos):
            out[egos == e] = p_yield[batch.pair_scene == k]
        return out

    def _yield_probability(self, batch: SceneBatch) -> np.ndarray:
        """``(n,)`` float64 P(yield) of ``batch``'s queries, in its order."""
        with torch_inference(self.num_threads):
            logits = self.net.forward_batch(batch, self.device)
            return torch.softmax(logits, dim=-1)[:, YIELD].double().cpu().numpy()
