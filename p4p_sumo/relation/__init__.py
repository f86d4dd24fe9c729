"""The learned relation predictor (paper Sec. IV-B): P(agent yields to ego) for (ego, agent)
pairs, from observed histories and lane centre lines, VectorNet-encoded.

Modules, one concept each: ``features`` (scenes batched with their (ego, target) queries; the
scene vectors themselves, from WOMD lanes or the SUMO lane graph alike, are
``p4p_sumo.models.scene_features``), ``labels`` (yield / pass from logged futures), ``model``
(the network, weights I/O and the ``RelationPredictor`` API), ``train`` (``p4p-sumo train
relation``, on the loop of ``p4p_sumo.models.training``). See ``docs/relation.md``.
"""

from __future__ import annotations

import importlib

# Lazy exports: importing the features (numpy only) must not pull in torch.
_EXPORTS = {
    "DEFAULT_WEIGHTS": "p4p_sumo.relation.model",
    "RelationModelConfig": "p4p_sumo.relation.model",
    "RelationPredictor": "p4p_sumo.relation.model",
    "RelationWeightsError": "p4p_sumo.relation.model",
}


def __getattr__(name: str):
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = sorted(_EXPORTS)
