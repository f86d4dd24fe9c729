"""Reactive agents react: behind an ego forced to brake hard they slow down and do not drive
through it, where log replay does (issue "reactive agents", done-when)."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.scenario import StateColumn
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_scenario, run_prepared

# A bundled (generated) scenario whose ego has a follower: with log replay the follower runs
# into the braking ego.
SCENARIO = "6a9af8ba45680db8"
PHANTOM = "tests.phantom_predictor:PhantomAhead"


@pytest.fixture(scope="module")
def braking_runs():
    scenario, network = prepare_scenario(None, SCENARIO)
    runs = {
        agents: run_prepared(scenario, network, RunOptions(predictor=PHANTOM, agents=agents, planner_preset="intersim"))
        for agents in ("log", "reactive")
    }
    return scenario, runs


def test_log_replay_drives_through_the_braking_ego(braking_runs):
    _, runs = braking_runs
    log = runs["log"].result.to_json()
    assert log["collision"] and log["collided_with"]
    assert log["progress_m"] < 10.0  # the ego really braked


def test_reactive_agents_stop_behind_it(braking_runs):
    scenario, runs = braking_runs
    log, reactive = runs["log"], runs["reactive"]
    assert not reactive.result.to_json()["collision"]
    assert reactive.result.to_json()["realism_agents_reacted"] >= 1
    assert reactive.result.to_json()["realism_agent_agent_collisions"] == 0
    # The follower that hit the ego under log replay is slower than its log where it hit.
    follower = log.result.to_json()["collided_with"][0]
    row = scenario.tracks.index_of(follower)
    t = log.result.to_json()["collision_step"]
    logged_speed = float(np.hypot(*scenario.tracks.states[row, t, [StateColumn.VX, StateColumn.VY]]))
    ran_speed = float(np.hypot(*reactive.realised_states[row, t, [StateColumn.VX, StateColumn.VY]]))
    assert ran_speed < logged_speed - 1.0
    ego = scenario.tracks.index_of(reactive.result.to_json()["ego_id"])
    gap = np.hypot(*(reactive.realised_states[row, t, :2] - reactive.realised_states[ego, t, :2]))
    lengths = reactive.realised_states[[row, ego], t, StateColumn.LENGTH]
    assert gap > 0.5 * lengths.sum()  # centres farther apart than the boxes are long: no overlap


def test_reactive_is_deterministic(braking_runs):
    scenario, runs = braking_runs
    network = prepare_scenario(None, SCENARIO)[1]
    again = run_prepared(scenario, network, RunOptions(predictor=PHANTOM, agents="reactive", planner_preset="intersim"))
    a, b = runs["reactive"].result.to_json(), again.result.to_json()
    a.pop("ms_per_step"), b.pop("ms_per_step")
    assert a == b
    assert np.array_equal(np.nan_to_num(runs["reactive"].realised_states), np.nan_to_num(again.realised_states))
