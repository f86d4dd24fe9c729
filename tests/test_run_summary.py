"""The one-line summary ``p4p-sumo run`` prints names the collision's kind and the standing
false-alarm rate (the study's figures a user checks one run against)."""

from __future__ import annotations

from p4p_sumo.commands.run import format_summary


def _result(**overrides):
    r = dict(scenario_id="s", ego_id=1, predictor="cv", agents="reactive", seed=0, collision=False,
             collision_step=None, collided_with=[], collision_kinds=[], progress_m=12.3, stuck=False,
             conflict_events=10, recall_top1=0.5, recall_top6=0.9, relation_accuracy=1.0,
             standing_false_alarm_rate=0.25, standing_alarms=8, min_ade_m=1.0, min_fde_m=2.0, steps=80,
             ms_per_step={"total": 10.0})
    r.update(overrides)
    return r


def test_the_summary_names_the_collision_kind_and_the_standing_false_alarms():
    line = format_summary(_result(collision=True, collision_step=42, collided_with=[7], collision_kinds=["at_fault"]))
    assert "COLLISION (at_fault) at step 42 with [7]" in line
    assert "standing false alarms 25.0% of 8" in format_summary(_result())
    assert "standing false alarms n/a of 0" in format_summary(_result(standing_false_alarm_rate=None, standing_alarms=0))
