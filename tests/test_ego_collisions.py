"""Ego collisions, nuPlan-style (issue 15): at fault (the ego drove into the other's box), not at
fault (rear-ended while standing), data (a fragmented WOMD track re-appearing on the ego), and the
deferred placement of a track whose first state lies on the ego's box.

The loop runs in ``IdealWorld`` (tests/test_closed_loop_object.py) on the bundled default
scenario with its tracks edited into each case, so every collision is exactly the one built."""

from __future__ import annotations

import copy

import numpy as np
import pytest

from p4p_sumo.predictors.base import Prediction, Predictor
from p4p_sumo.scenario import STATE_DIM, ObjectType, StateColumn
from p4p_sumo.simulation.closed_loop import ClosedLoop, run_closed_loop
from p4p_sumo.evaluation.metrics import AT_FAULT, DATA, NOT_AT_FAULT, classify_ego_collision
from p4p_sumo.geometry import boxes_from_states
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_scenario
from p4p_sumo.trajectory import HORIZON_STEPS, NUM_SAMPLES, TRAJ_DIM
from tests.phantom_predictor import PhantomAhead
from tests.test_closed_loop_object import CrashingWorld, IdealWorld


class SeesNobody(Predictor):
    """Predicts no agent at all: the ego plans as if the road were empty."""

    name = "sees-nobody"

    def compute_predicted_trajectories(self, observation):
        return Prediction(np.zeros(0, dtype=np.int64), np.zeros((0, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM)),
                          np.zeros((0, NUM_SAMPLES)))


@pytest.fixture(scope="module")
def base():
    scenario, network = prepare_scenario(None, None)
    probe = ClosedLoop(scenario, network, RunOptions(agents="log", max_steps=1), world=IdealWorld())
    probe.close()
    return scenario, network, probe.ego_i


def _state(x, y, heading, speed, length=4.5, width=2.0):
    s = np.zeros(STATE_DIM)
    s[StateColumn.X], s[StateColumn.Y], s[StateColumn.HEADING] = x, y, heading
    s[StateColumn.VX], s[StateColumn.VY] = speed * np.cos(heading), speed * np.sin(heading)
    s[StateColumn.LENGTH], s[StateColumn.WIDTH] = length, width
    return s


def _edited(scenario, ego, other_rows):
    """A copy with every track but the ego and ``other_rows`` taken out, so only the case's agents
    can touch the ego."""
    sc = copy.deepcopy(scenario)
    tracks = sc.tracks
    for a in range(tracks.num_tracks):
        if a != ego and a not in other_rows:
            tracks.valid[a] = False
            tracks.states[a] = np.nan
    return sc


def _others(tracks, ego, n):
    return [a for a in range(tracks.num_tracks) if a != ego][:n]


def _along(ego_now, distance_m):
    h = ego_now[StateColumn.HEADING]
    return ego_now[StateColumn.X] + distance_m * np.cos(h), ego_now[StateColumn.Y] + distance_m * np.sin(h), h


def _kind(ego, other, other_was_present=True):
    velocity = lambda s: s[[StateColumn.VX, StateColumn.VY]]  # noqa: E731
    return classify_ego_collision(boxes_from_states(ego), velocity(ego), boxes_from_states(other),
                                  velocity(other) if other_was_present else None)


def test_the_rules_on_hand_built_states():
    ego_moving, ego_standing = _state(0, 0, 0.0, 5.0), _state(0, 0, 0.0, 0.0)
    ahead_standing = _state(4.0, 0, 0.0, 0.0)
    behind_fast = _state(-4.0, 0, 0.0, 9.0)
    side = _state(0.5, 1.5, np.pi / 2, 3.0)
    assert _kind(ego_moving, ahead_standing) == AT_FAULT
    assert _kind(ego_standing, behind_fast) == NOT_AT_FAULT
    assert _kind(_state(0, 0, 0.0, 4.0), behind_fast) == NOT_AT_FAULT  # slower than its follower
    # Contact at the ego's rear is never the ego's, however fast it was (nuPlan: active rear).
    assert _kind(_state(0, 0, 0.0, 12.0), behind_fast) == NOT_AT_FAULT
    assert _kind(ego_standing, side) == NOT_AT_FAULT
    assert _kind(ego_moving, side) == AT_FAULT  # it drove sideways into a car driving away
    # A crossing car hits the moving ego's side, behind its centre: the crosser closed in.
    crosser = _state(-1.5, -2.0, np.pi / 2, 6.0)
    assert _kind(_state(0, 0, 0.0, 2.0), crosser) == NOT_AT_FAULT
    # The ego's front runs into a crossing car's side: the ego's.
    assert _kind(_state(0, 0, 0.0, 8.0), _state(3.5, 0.0, np.pi / 2, 3.0)) == AT_FAULT
    assert _kind(ego_moving, ahead_standing, other_was_present=False) == DATA
    # The log itself has the contact (generated lanes overlapping at a ramp split; annotation
    # overlaps): data, however the boxes meet.
    velocity = lambda s: s[[StateColumn.VX, StateColumn.VY]]  # noqa: E731
    assert classify_ego_collision(boxes_from_states(ego_moving), velocity(ego_moving), boxes_from_states(ahead_standing),
                                  velocity(ahead_standing), logged_contact=True) == DATA


def test_cutting_across_an_agents_right_of_way_is_the_egos_fault():
    """A crossing car with right of way hits the moving ego's side: by the boxes alone the
    crosser closed in (not at fault), but the ego had cut across its path (the reactive policy's
    judgement, RunRecord.cut_off_by_ego): the ego failed to give way. A standing ego stays not at
    fault, a follower rear-ending it too."""
    velocity = lambda s: s[[StateColumn.VX, StateColumn.VY]]  # noqa: E731

    def kind(ego, other, cut_off):
        return classify_ego_collision(boxes_from_states(ego), velocity(ego), boxes_from_states(other), velocity(other),
                                      cut_off_by_ego=cut_off)

    ego, crosser = _state(0, 0, 0.0, 2.0), _state(-1.5, -2.0, np.pi / 2, 6.0)
    assert kind(ego, crosser, False) == NOT_AT_FAULT
    assert kind(ego, crosser, True) == AT_FAULT
    assert kind(_state(0, 0, 0.0, 0.0), crosser, True) == NOT_AT_FAULT
    assert kind(_state(0, 0, 0.0, 12.0), _state(-4.0, 0, 0.0, 14.0), False) == NOT_AT_FAULT


def test_a_contact_the_log_already_has_is_a_data_collision():
    """The collision metric reads ``RunRecord.logged_contact``: the same overlap is at fault
    without it and data with it (bundled 81feac7c119c82b1: every predictor "drove into" a car
    its own log overlapped at the first step)."""
    from p4p_sumo.evaluation.metrics import RunRecord, ScenarioLog, get_metric

    t = 13
    ego = np.zeros((t, 5))
    ego[:, 0], ego[:, 3], ego[:, 4] = np.arange(t) * 1.0, 4.5, 2.0  # 10 m/s along x
    other = np.zeros((1, t, 5))
    other[0, :, 0], other[0, :, 3], other[0, :, 4] = 13.0, 4.5, 2.0  # standing; reached at step 11
    valid = np.ones(t, dtype=bool)

    def kinds(contact):
        run = RunRecord(1, ego, valid, np.array([2]), other, valid[None].copy(), last_step=t - 1, current_step=10,
                        logged_contact=contact)
        return get_metric("collision")(ScenarioLog(run, (), "x")).info["kinds"]

    contact = np.zeros((1, t), dtype=bool)
    assert kinds(None) == (AT_FAULT,) and kinds(contact) == (AT_FAULT,)
    contact[0, 9:] = True
    assert kinds(contact) == (DATA,)


def test_a_fragmented_track_on_the_ego_is_deferred_not_a_collision(base):
    """Track B ends its first fragment elsewhere and comes back, under its id, on the box the
    ego holds: it enters the world only once the ego has left that box."""
    scenario, network, ego = base
    t0 = scenario.current_time_index
    (b,) = _others(scenario.tracks, ego, 1)
    sc = _edited(scenario, ego, [b])
    tracks = sc.tracks
    tracks.valid[b] = False
    tracks.states[b] = np.nan
    tracks.states[b, t0 + 1:] = _state(*_along(tracks.states[ego, t0], 0.0), 0.0)
    tracks.valid[b, t0 + 1:] = True
    output = run_closed_loop(sc, network, RunOptions(agents="log", max_steps=40), world=IdealWorld(),
                             predictor=SeesNobody())
    result = output.result
    assert not result.collision and result.deferred_placements == 1
    # It did enter, once clear, standing where its log says.
    entered = np.flatnonzero(output.realised_valid[b, t0 + 1:])
    assert entered.size and entered[0] > 0


def test_a_box_appearing_on_the_ego_is_a_data_collision(base):
    scenario, network, ego = base
    (b,) = _others(scenario.tracks, ego, 1)
    sc = _edited(scenario, ego, [])  # b is never in the log: the world alone puts it there
    tracks = sc.tracks
    world = CrashingWorld(str(int(tracks.ids[ego])), str(int(tracks.ids[b])), at=3)
    result = run_closed_loop(sc, network, RunOptions(agents="log"), world=world, predictor=SeesNobody()).result
    assert result.collision and result.collided_with == [int(tracks.ids[b])]
    assert result.collision_kinds == [DATA] and not result.at_fault_collision
    assert result.to_json()["at_fault_collision"] is False


def test_the_ego_driving_into_a_standing_car_is_at_fault(base):
    scenario, network, ego = base
    t0 = scenario.current_time_index
    (b,) = _others(scenario.tracks, ego, 1)
    sc = _edited(scenario, ego, [b])
    tracks = sc.tracks
    assert tracks.speed_mps[ego, t0] > 2.0  # the case: the ego is moving
    tracks.states[b] = _state(*_along(tracks.states[ego, t0], 12.0), 0.0)
    tracks.valid[b] = True
    # The log stops its ego behind B (a real log never drives through a car); the planner, fed a
    # predictor that sees nobody, does not.
    behind = _state(*_along(tracks.states[ego, t0], 4.0), 0.0, tracks.states[ego, t0, StateColumn.LENGTH],
                    tracks.states[ego, t0, StateColumn.WIDTH])
    tracks.states[ego, t0 + 1:] = behind
    result = run_closed_loop(sc, network, RunOptions(agents="log"), world=IdealWorld(), predictor=SeesNobody()).result
    assert result.collision and result.collided_with == [int(tracks.ids[b])]
    assert result.collision_kinds == [AT_FAULT] and result.at_fault_collision


def test_a_follower_rear_ending_the_standing_ego_is_not_its_fault(base):
    """The ego stands (its history made stationary; a phantom 8 m ahead keeps it there); car B
    comes from 20 m behind at 8 m/s along the ego's heading and runs into it."""
    scenario, network, ego = base
    t0 = scenario.current_time_index
    (b,) = _others(scenario.tracks, ego, 1)
    sc = _edited(scenario, ego, [b])
    tracks = sc.tracks
    now = tracks.states[ego, t0].copy()
    tracks.states[ego, : t0 + 1] = _state(now[StateColumn.X], now[StateColumn.Y], now[StateColumn.HEADING], 0.0,
                                          now[StateColumn.LENGTH], now[StateColumn.WIDTH])
    for t in range(tracks.num_steps):
        tracks.states[b, t] = _state(*_along(now, -20.0 + 8.0 * 0.1 * t), 8.0)
    tracks.valid[b] = True
    result = run_closed_loop(sc, network, RunOptions(agents="log"), world=IdealWorld(), predictor=PhantomAhead()).result
    assert result.collision and result.collided_with == [int(tracks.ids[b])]
    assert result.collision_kinds == [NOT_AT_FAULT] and not result.at_fault_collision


def test_a_bundled_scene_whose_log_drives_through_a_car_is_a_data_collision():
    """Bundled busy overpass 81feac7c119c82b1, edited as the generator once made it (its ramps
    overlapped the through lanes, issue 16): the recording car's log drives at 13 m/s into a car
    standing 2 m ahead of it at the current step: no planner can avoid it, and the log has the
    contact."""
    scenario, network = prepare_scenario(None, "81feac7c119c82b1")
    ego, t0 = scenario.sdc_track_index, scenario.current_time_index
    car = next(a for a in range(scenario.tracks.num_tracks)
               if a != ego and scenario.tracks.object_types[a] == ObjectType.VEHICLE)
    sc = _edited(scenario, ego, [car])
    standing = sc.tracks.states[ego, t0 + 5].copy()  # where the ego's log is 0.5 s on
    standing[[StateColumn.VX, StateColumn.VY]] = 0.0
    sc.tracks.states[car], sc.tracks.valid[car] = standing, True
    result = run_closed_loop(sc, network, RunOptions(agents="log", max_steps=4)).result
    assert result.collision and result.collision_kinds == [DATA] * len(result.collided_with)
    assert not result.at_fault_collision
