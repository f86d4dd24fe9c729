"""Per-step details for looking at a run afterwards (``run --out``, ``render``): which agents'
predicted samples cross the ego's nominal plan, where (the cross point), and the relation.

Computed from the run's step records after the run, not in the step loop: it costs an any-time
overlap test per step, which only someone looking at the run needs.
"""

from __future__ import annotations

import numpy as np

from p4p_sumo.geometry import trajectories_overlap_any_time
from p4p_sumo.evaluation.metrics import Relation, ScenarioLog

#: Samples are stored every this many steps (0.5 s) to keep the log small.
SAMPLE_STRIDE = 5
_RELATION_NAME = {Relation.AGENT_YIELDS: "agent_yields", Relation.AGENT_PASSES: "agent_passes"}


def predicted_conflicts(log: ScenarioLog) -> dict[int, list[dict]]:
    """For each record step t: the agents with a top-6 sample crossing P_t in space.

    Each entry: ``agent_id``, ``samples_hit`` (indices of the crossing samples), ``samples_xy``
    (every sample, x/y every ``SAMPLE_STRIDE`` steps), ``cross_point`` (the ego plan's position
    where the first crossing sample is first touched), ``cross_step`` (absolute step of that plan
    point), ``relation`` (the relation predictor's, when the predictor has one; else from the
    top-ranked crossing sample: whoever enters the crossing first passes).
    """
    out: dict[int, list[dict]] = {}
    for rec in log.steps:
        entries = []
        if rec.agent_ids.size:
            hit = trajectories_overlap_any_time(rec.ego_plan, rec.predictions, rec.ego_plan_valid, rec.prediction_valid)
            for i in np.flatnonzero(hit.overlap.any(axis=1)):
                k = int(np.argmax(hit.overlap[i]))  # top-ranked crossing sample
                plan_step = int(hit.first_step_a[i, k])
                agent_step = int(hit.first_step_b[i, k])
                if rec.relations is not None and rec.relations[i] != Relation.UNKNOWN:
                    relation = _RELATION_NAME[Relation(int(rec.relations[i]))]
                    source = "relation_predictor"
                else:
                    relation = "agent_passes" if agent_step <= plan_step else "agent_yields"
                    source = "samples"
                entries.append(
                    {
                        "agent_id": int(rec.agent_ids[i]),
                        "samples_hit": np.flatnonzero(hit.overlap[i]).tolist(),
                        "samples_xy": rec.predictions[i, :, ::SAMPLE_STRIDE, :2].round(2).tolist(),
                        "cross_point": rec.ego_plan[plan_step, :2].round(2).tolist(),
                        "cross_step": rec.step + 1 + plan_step,
                        "relation": relation,
                        "relation_source": source,
                    }
                )
        out[rec.step] = entries
    return out
