"""scripts/recall_by_motion.py splits the recall metric's conflict events by the agent's speed:
every scored event counts, so its split adds up to the metric's own denominator.

A hand-built run (the geometry of ``tests/test_metrics``: the ego drives +x at 1 m/s from x = 0
at step 10, crossers drive +y across x = 20): one crossing agent per speed class, each with a
known outcome, so the expected split follows from the definitions.
"""

from __future__ import annotations

import dataclasses
import importlib.util

import numpy as np

from p4p_sumo.evaluation.metrics import get_metric
from p4p_sumo.geometry import make_boxes
from tests.conftest import REPO_ROOT
from tests.test_metrics import CROSS_X, HALF_PI, H, T, crossing_agent, ego_track, future, log_of, plan_at, run_record, step_record


def _script():
    spec = importlib.util.spec_from_file_location("recall_by_motion", REPO_ROOT / "scripts" / "recall_by_motion.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _log():
    """At step 10, each agent's speed (from its boxes at steps 9 and 10) and prediction:

    1 slow (2 m/s), predicted on its true future: hit;
    2 moving (5 m/s), its samples drove away and the loop dropped them (memory filter): miss;
    3 standing (still at steps 9-10, then drives off into the ego's path), predicted standing: miss;
    4 appeared at step 10 (no speed), predicted on its true future: hit;
    5 slow, left to a fallback: not scored.
    """
    slow, fast = crossing_agent(-5.0, speed=0.2), crossing_agent(-15.0, speed=0.5)  # m per 0.1 s step
    s = np.arange(T)
    starter = make_boxes(CROSS_X, -8.0 + 1.5 * np.maximum(s - 10, 0), HALF_PI, 4.0, 2.0)
    appeared = crossing_agent(-12.0)
    fallback = crossing_agent(-14.0)
    valid = np.ones((5, T), dtype=bool)
    valid[3, :10] = False
    run = run_record(ego_track(), [slow, fast, starter, appeared, fallback], ids=[1, 2, 3, 4, 5], agent_valid=valid)
    standing = np.repeat(starter[10:11], H, axis=0)
    rec = step_record(10, plan_at(10), [1, 3, 4, 5],
                      [[future(slow, 10, H)], [standing], [future(appeared, 10, H)], [future(fallback, 10, H)]])
    # Agent 2 was predicted, but its samples are not in the record: only its id is.
    rec = dataclasses.replace(rec, predicted_ids=np.array([1, 2, 3, 4, 5]), fallback_ids=np.array([5]))
    return log_of(run, [rec])


def test_every_scored_event_is_in_the_split():
    script = _script()
    log = _log()
    counts = script.events_by_motion(log)
    standing, slow, moving = (name for name, _ in script.SPEED_CLASSES)
    assert counts == {(slow, True): 1, (moving, False): 1, (standing, False): 1, (script.NO_SPEED, True): 1}
    recall = get_metric("recall_top6")(log)
    assert sum(counts.values()) == recall.count == 4
    assert sum(n for (_, hit), n in counts.items() if hit) == recall.info["identified"] == 2


def test_speed_classes():
    script = _script()
    assert script.speed_class(0.0) == script.SPEED_CLASSES[0][0]
    assert script.speed_class(0.3) == script.SPEED_CLASSES[1][0]
    assert script.speed_class(10.0) == script.SPEED_CLASSES[-1][0]
