"""The planner's braking (issue 15): the emergency stop fires on the cross point under d_emg,
ordinary braking never exceeds a_dec, the default preset stops for a standing queue that the
paper's literal constants run into, and every planner value is checked with its key named."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from p4p_sumo.commands.run import planner_config_from_args
from p4p_sumo.errors import InputError
from p4p_sumo.geometry import boxes_overlap, make_boxes
from p4p_sumo.kinematics import state_from_plan_row, stop_profile
from p4p_sumo.planner.config import PRESETS, PlannerConfig
from p4p_sumo.planner.p4p_planner import P4PPlanner
from p4p_sumo.predictors.base import Prediction
from p4p_sumo.scenario import StateColumn
from p4p_sumo.trajectory import HORIZON_STEPS, NUM_SAMPLES, TRAJ_DIM, TrajColumn
from tests.test_planner import ego_state, graph  # noqa: F401  (the cross-junction fixture)


def test_emergency_is_judged_on_the_cross_point_not_the_stop_point():
    limits = PRESETS["paper-literal"].acceleration_limits  # d_emg 2 m, margin 2 m
    # Cross point 3.5 m ahead: the stop point (1.5 m) is under d_emg, the cross point is not.
    _, _, emergency = stop_profile(1.0, 1.5, limits, cross_s_m=3.5)
    assert not emergency
    _, _, emergency = stop_profile(1.0, -0.1, limits, cross_s_m=1.9)
    assert emergency


def test_ordinary_braking_never_exceeds_a_dec():
    limits = PRESETS["default"].acceleration_limits  # a_dec 3, a_emg 6, d_emg 4
    # From 14 m/s a stop point 20 m ahead needs 4.9 m/s^2: ordinary braking stays at a_dec.
    s, v, emergency = stop_profile(14.0, 20.0, limits, cross_s_m=22.0)
    assert not emergency
    decel = -np.diff(np.concatenate([[14.0], v])) / 0.1
    assert decel.max() <= limits.decel_mps2 + 1e-9 and decel.max() >= limits.decel_mps2 - 1e-9


def _standing_queue(x0, y, n=3, gap_m=7.0):
    samples = np.zeros((n, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM))
    for i in range(n):
        samples[i, ..., TrajColumn.X] = x0 + i * gap_m
    samples[..., TrajColumn.Y] = y
    return Prediction(np.arange(100, 100 + n), samples, np.full((n, NUM_SAMPLES), 1.0 / NUM_SAMPLES))


def _drive_towards_queue(graph, config, steps=150):  # noqa: F811
    """An ego at 14 m/s on the cross net's west arm, a standing queue 60 m ahead (front bumper
    to the first car's rear), driven along its own plans; returns (touched, final speed)."""
    planner = P4PPlanner(graph, config, 4.5, 2.0, np.array([1100.0, 1998.4]))
    state = ego_state(905.0, 1998.4, 0.0, 14.0)
    planner.start(state)
    queue = _standing_queue(905.0 + 2.25 + 60.0 + 2.25, 1998.4)
    lengths, widths = np.full(3, 4.5), np.full(3, 2.0)
    queue_boxes = make_boxes(queue.samples[:, 0, 0, 0], 1998.4, 0.0, 4.5, 2.0)
    touched = False
    for _ in range(steps):
        nominal = planner.nominal_plan(state)
        plan = planner.compute_planner_trajectory(state, nominal, queue, lengths, widths)
        state = state_from_plan_row(plan.plan[0], 4.5, 2.0)
        ego_box = make_boxes(state[StateColumn.X], state[StateColumn.Y], state[StateColumn.HEADING], 4.5, 2.0)
        touched |= bool(boxes_overlap(ego_box[None], queue_boxes).any())
    return touched, float(np.hypot(state[StateColumn.VX], state[StateColumn.VY]))


def test_the_default_preset_stops_for_a_standing_queue(graph):  # noqa: F811
    touched, speed = _drive_towards_queue(graph, PRESETS["default"])
    assert not touched and speed == 0.0


def test_the_paper_literal_constants_cannot(graph):  # noqa: F811
    touched, _ = _drive_towards_queue(graph, PRESETS["paper-literal"])
    assert touched  # why the default is not the literal reading (docs/planner.md)


def _args(**kw):
    base = dict(planner_preset="default", planner_config=None, planner_set=[])
    base.update(kw)
    return argparse.Namespace(**base)


@pytest.mark.parametrize("item, words", [
    ("decel_mps2=-1", "decel_mps2=-1.0: must be > 0"),
    ("emergency_distance_m=nan", "emergency_distance_m=nan: must be finite"),
    ("accel_mps2=fast", "not a number"),
    ("respect_signals=1", "respect_signals=1.0: must be true or false"),
])
def test_planner_set_values_are_checked(item, words):
    with pytest.raises(InputError, match=words.replace(".", r"\.").replace("(", r"\(")) as exc:
        planner_config_from_args(_args(planner_set=[item]))
    assert "\n" not in str(exc.value)


@pytest.mark.parametrize("overrides, words", [
    ({"accel_mps2": -0.5}, "accel_mps2=-0.5: must be > 0"),
    ({"decel_mps2": None}, "decel_mps2=None: must be a number"),
    ({"decel_mps2": "fast"}, "decel_mps2='fast': must be a number"),
    ({"stop_margin_m": True}, "stop_margin_m=True: must be a number"),
])
def test_planner_config_file_values_are_checked(tmp_path, overrides, words):
    path = tmp_path / "planner.json"
    path.write_text(json.dumps(overrides))
    with pytest.raises(InputError, match=str(path)) as exc:
        planner_config_from_args(_args(planner_config=str(path)))
    assert words in str(exc.value) and "\n" not in str(exc.value)


def test_nan_in_a_config_file_is_rejected(tmp_path):
    path = tmp_path / "planner.json"
    path.write_text('{"decel_mps2": NaN}')  # Python's json reads NaN
    with pytest.raises(InputError, match="decel_mps2=nan: must be finite"):
        PlannerConfig.from_file(path)
