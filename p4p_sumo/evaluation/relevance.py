"""Which agents a run scores: one relevance rule for every predictor (``docs/metrics.md``,
"Scored agents").

Why one rule, on the evaluation side: a predictor that predicts only some agents with its own
model (TNT and DenseTNT once predicted only agents within 50 m of the ego and handed the rest
to Constant Velocity) must not be scored on a different set of agents than the others, nor on
another predictor's samples under its own name. The rule says which agents count at a step;
the metrics score exactly those (conflict events, minADE/minFDE), and every predictor is told
them (``PredictionInput.scored_indices``; it still predicts every valid agent, as the planner
plans on all of them), so one that economises predicts the scored ones with its own model.
Scored agents a predictor still leaves to a fallback are marked by it (``Prediction.fallback``),
counted in the result and left out of its scores.

The default admits every agent valid at the step (the spec's definitions: a conflict event is
any agent whose realised future crosses the ego's plan; minADE/minFDE average over every agent
valid at the first step), so the default changes nothing a run scored before except which
samples the learned models' rows are made of. ``max_distance_m`` narrows it to agents whose
centre is within that distance of the ego's centre at the step; the agents outside are scored by
no predictor (their conflict events are not events, their displacement errors not averaged),
while the planner still plans on their predictions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class RelevanceRule:
    """The agents a step scores: valid at the step, not the ego, and (when ``max_distance_m`` is
    set) with their centre within ``max_distance_m`` of the ego's centre at that step.

    When the ego itself is not valid at the step there is nothing to measure a distance from and
    every valid agent is admitted.
    """

    max_distance_m: float | None = None

    def validate(self) -> None:
        d = self.max_distance_m
        if d is not None and not (isinstance(d, (int, float)) and math.isfinite(d) and d > 0):
            raise ValueError(f"relevance rule: max_distance_m {d!r} must be a positive number or None")

    def admits(self, agent_xy: np.ndarray, agent_valid: np.ndarray, ego_xy: np.ndarray, ego_valid: bool) -> np.ndarray:
        """``(A,)`` bool: which of the agents (centres ``agent_xy`` ``(A, 2)``, validity
        ``agent_valid`` ``(A,)`` at one step) the rule admits, given the ego's centre ``ego_xy``
        ``(2,)`` at the same step. The caller leaves the ego itself out."""
        admitted = np.asarray(agent_valid, dtype=bool).copy()
        if self.max_distance_m is None or not ego_valid:
            return admitted
        distance_m = np.hypot(*(np.asarray(agent_xy, dtype=np.float64) - np.asarray(ego_xy, dtype=np.float64)).T)
        return admitted & (distance_m <= self.max_distance_m)

    def admits_at_steps(self, agent_xy: np.ndarray, agent_valid: np.ndarray, ego_xy: np.ndarray,
                        ego_valid: np.ndarray) -> np.ndarray:
        """``(A, S)`` bool: ``admits`` at S steps at once (centres ``agent_xy`` ``(A, S, 2)``,
        validity ``agent_valid`` ``(A, S)``, the ego's ``ego_xy`` ``(S, 2)`` and ``ego_valid``
        ``(S,)``), step by step the same values (the distance is elementwise)."""
        admitted = np.asarray(agent_valid, dtype=bool).copy()
        if self.max_distance_m is None:
            return admitted
        offset = np.asarray(agent_xy, dtype=np.float64) - np.asarray(ego_xy, dtype=np.float64)[None]
        near = np.hypot(offset[..., 0], offset[..., 1]) <= self.max_distance_m
        return admitted & (near | ~np.asarray(ego_valid, dtype=bool)[None])

    @property
    def distance_limit_m(self) -> float:
        """``max_distance_m``, or infinity where the rule has no distance limit."""
        return math.inf if self.max_distance_m is None else float(self.max_distance_m)

    def to_json(self) -> dict[str, Any]:
        """What ``result.json`` records (``relevance``)."""
        return {"agents": "valid at the step, not the ego", "max_distance_m": self.max_distance_m}


#: The rule runs use unless told otherwise: every valid agent (the spec's definitions).
DEFAULT_RELEVANCE = RelevanceRule()
