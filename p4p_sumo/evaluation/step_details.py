"""Per-step details for looking at a run afterwards (``run --out``, ``render``): which agents'
predicted samples cross the ego's nominal plan, where (the cross point), and the relation.

Computed from the run's step records after the run, not in the step loop: it costs an any-time
overlap test per step, which only someone looking at the run needs. Which samples reveal a
conflict is the metrics' own definition (``metrics.sample_conflicts``): a sample that crossed
the plan before the predictor re-timed it to yield (p4p) is listed, as recall counts it.
"""

from __future__ import annotations

import numpy as np

from p4p_sumo.evaluation.metrics import Relation, ScenarioLog, sample_conflicts

#: Samples are stored every this many steps (0.5 s) to keep the log small.
SAMPLE_STRIDE = 5
_RELATION_NAME = {Relation.AGENT_YIELDS: "agent_yields", Relation.AGENT_PASSES: "agent_passes"}


def predicted_conflicts(log: ScenarioLog) -> dict[int, list[dict]]:
    """For each record step t: the agents with a sample that reveals a conflict with P_t
    (``metrics.sample_conflicts``, the definition recall counts).

    Each entry: ``agent_id``, ``samples_hit`` (indices of the revealing samples),
    ``samples_declared`` (those of them the predictor re-timed after they crossed P_t: the
    returned sample, in ``samples_xy``, no longer crosses), ``samples_xy`` (every returned
    sample, x/y every ``SAMPLE_STRIDE`` steps), ``cross_point`` (the ego plan's position where
    the first returned sample that crosses it first touches it; None when only re-timed samples
    revealed the conflict), ``cross_step`` (absolute step of that plan point, or None),
    ``relation`` (the relation predictor's, when the predictor has one; else from the
    top-ranked revealing sample, as ``metrics.predicted_relations``: whoever enters the crossing
    first passes).
    """
    out: dict[int, list[dict]] = {}
    for rec in log.steps:
        entries = []
        if rec.agent_ids.size:
            hits, crossing = sample_conflicts(rec)
            for i in np.flatnonzero(hits.any(axis=1)):
                top = int(np.argmax(hits[i]))  # top-ranked revealing sample (the metric's choice)
                crossed = bool(crossing.overlap[i, top])
                plan_step = int(crossing.first_step_a[i, top]) if crossed else -1
                agent_step = int(crossing.first_step_b[i, top]) if crossed else -1
                if rec.relations is not None and rec.relations[i] != Relation.UNKNOWN:
                    relation = _RELATION_NAME[Relation(int(rec.relations[i]))]
                    source = "relation_predictor"
                else:
                    relation = "agent_passes" if agent_step <= plan_step else "agent_yields"
                    source = "samples"
                shown = int(np.argmax(crossing.overlap[i])) if crossing.overlap[i].any() else None
                cross_step = None if shown is None else int(crossing.first_step_a[i, shown])
                declared = hits[i] & ~crossing.overlap[i]
                entries.append(
                    {
                        "agent_id": int(rec.agent_ids[i]),
                        "samples_hit": np.flatnonzero(hits[i]).tolist(),
                        "samples_declared": np.flatnonzero(declared).tolist(),
                        "samples_xy": rec.predictions[i, :, ::SAMPLE_STRIDE, :2].round(2).tolist(),
                        "cross_point": None if cross_step is None else rec.ego_plan[cross_step, :2].round(2).tolist(),
                        "cross_step": None if cross_step is None else rec.step + 1 + cross_step,
                        "relation": relation,
                        "relation_source": source,
                    }
                )
        out[rec.step] = entries
    return out
