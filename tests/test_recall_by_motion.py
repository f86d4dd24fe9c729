"""scripts/recall_by_motion.py splits the recall metric's conflict events by the agent's speed:
its counts must add up to the metric's own."""

from __future__ import annotations

import importlib.util

from tests.conftest import REPO_ROOT


def _script():
    spec = importlib.util.spec_from_file_location("recall_by_motion", REPO_ROOT / "scripts" / "recall_by_motion.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_split_adds_up_to_the_recall_metric():
    from p4p_sumo.evaluation.metrics import conflict_events, recall_top6
    from p4p_sumo.simulation.runner import run_scenario_by_id
    from p4p_sumo.simulation.options import RunOptions

    script = _script()
    out = run_scenario_by_id(None, "f3cda31ca3a51e32", RunOptions(predictor="p4p-norelation", agents="log", max_steps=30))
    counts = script.events_by_motion(out.scenario_log)
    events = conflict_events(out.scenario_log)
    recall = recall_top6(out.scenario_log)
    assert sum(counts.values()) == int(events.predicted.sum()) > 0
    assert sum(n for (_, hit), n in counts.items() if hit) == round(recall.value * recall.count)
    assert {name for name, _ in counts} <= {name for name, _ in script.SPEED_CLASSES} | {script.NO_SPEED}
    assert script.speed_class(0.0) == script.SPEED_CLASSES[0][0] and script.speed_class(10.0) == script.SPEED_CLASSES[-1][0]
