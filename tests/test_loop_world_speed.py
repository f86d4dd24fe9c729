"""The loop's world update and step record, made cheaper, keep the old answers bit for bit:
``SumoWorld.place`` with libsumo's calls bound once and given positional arguments places an
agent exactly as the keyword calls did, and the step record's plan boxes taken from the planner
(``PlanResult.nominal_boxes``) are the ones it made itself."""

from __future__ import annotations

import math

import libsumo
import numpy as np
import pytest

from p4p_sumo.planner.config import PlannerConfig
from p4p_sumo.planner.p4p_planner import P4PPlanner
from p4p_sumo.predictors.base import Prediction
from p4p_sumo.scenario import STATE_DIM, ObjectType, StateColumn
from p4p_sumo.simulation.closed_loop import _step_record
from p4p_sumo.sumo.lane_graph import SumoLaneGraph
from p4p_sumo.sumo.world import MATCH_THRESHOLD_M, AgentSpec, SumoWorld
from p4p_sumo.trajectory import HORIZON_STEPS, NUM_SAMPLES, TRAJ_DIM, TrajColumn, trajectory_boxes
from tests.sumo_nets import build_cross_net

# (x, y, heading, vx, vy): on the route, beside it, far off every lane, standing,
# reversing, on another arm than its route.
_POSES = [(930.0, 1998.4, 0.013, 7.1, 0.09), (961.3, 1997.9, -0.02, 3.3, -0.2),
          (1050.2, 2050.0, 1.7, -0.3, 5.0), (940.0, 1998.4, 0.0, 0.0, 0.0), (975.0, 1998.0, 3.1, -1.5, 0.07),
          (1001.2, 2040.0, 1.6, 0.1, 4.0)]


def _old_place(world: SumoWorld, sumo_id: str, state: np.ndarray) -> None:
    """``SumoWorld.place`` as it was (keyword calls through ``libsumo.vehicle``)."""
    spec = world.specs[sumo_id]
    if sumo_id not in world.present:
        world._add(spec, spec.route_edges)
    row = state.tolist()
    heading = row[StateColumn.HEADING]
    half = 0.5 * spec.length_m
    x_front = row[StateColumn.X] + half * math.cos(heading)
    y_front = row[StateColumn.Y] + half * math.sin(heading)
    angle = (90.0 - math.degrees(heading)) % 360.0
    try:
        libsumo.vehicle.moveToXY(sumo_id, "", -1, x_front, y_front, angle, keepRoute=3,
                                 matchThreshold=MATCH_THRESHOLD_M)
    except libsumo.TraCIException:
        world.fallback_placements += 1
        libsumo.vehicle.moveToXY(sumo_id, "", -1, x_front, y_front, angle, keepRoute=6, matchThreshold=100.0)
    libsumo.vehicle.setSpeed(sumo_id, max(float(np.hypot(row[StateColumn.VX], row[StateColumn.VY])), 0.0))


def _run_world(net, place) -> tuple[np.ndarray, np.ndarray, int]:
    """Three steps of five agents placed by ``place`` (moved a little each step); the states
    read back after each step, the presence, and the fallback placements."""
    world = SumoWorld(net)
    try:
        ids = [str(i) for i in range(len(_POSES))]
        for sid, length in zip(ids, (4.5, 5.0, 12.0, 4.2, 0.8, 4.4)):
            kind = ObjectType.PEDESTRIAN if length < 1.0 else ObjectType.VEHICLE
            world.register(AgentSpec(sid, int(kind), length, 2.0, ("WC", "CE")))
        read, ok = [], []
        for step in range(3):
            for sid, (x, y, h, vx, vy) in zip(ids, _POSES):
                state = np.zeros(STATE_DIM)
                state[[StateColumn.X, StateColumn.Y, StateColumn.HEADING, StateColumn.VX, StateColumn.VY]] = (
                    x + 0.37 * step * vx, y + 0.1 * step * vy, h + 0.01 * step, vx, vy)
                place(world, sid, state)
            world.step()
            states, present = world.read_states(ids)
            read.append(states)
            ok.append(present)
        return np.array(read), np.array(ok), world.fallback_placements
    finally:
        world.close()


def test_place_is_the_keyword_placement_bit_for_bit(tmp_path):
    net = build_cross_net(tmp_path)
    new = _run_world(net, SumoWorld.place)
    old = _run_world(net, _old_place)
    assert new[1].all()  # everyone placed and read back
    assert np.array_equal(new[0].view(np.uint64), old[0].view(np.uint64))
    assert np.array_equal(new[1], old[1]) and new[2] == old[2]


@pytest.fixture(scope="module")
def graph(tmp_path_factory):
    return SumoLaneGraph.from_net_file(build_cross_net(tmp_path_factory.mktemp("net")))


def _ego(x, speed):
    s = np.zeros(STATE_DIM)
    s[StateColumn.X], s[StateColumn.Y], s[StateColumn.VX] = x, 1998.4, speed
    s[StateColumn.LENGTH], s[StateColumn.WIDTH] = 4.6, 1.9
    return s


@pytest.mark.parametrize("blocker_y", [1998.4, 2030.0])  # in the way (a revision), clear of it
def test_plan_result_boxes_are_the_nominal_plans_and_the_records(graph, blocker_y):
    planner = P4PPlanner(graph, PlannerConfig.from_preset("intersim"), 4.6, 1.9, np.array([1100.0, 1998.4]))
    state = _ego(920.0, 8.0)
    planner.start(state)
    nominal = planner.nominal_plan(state)
    samples = np.zeros((2, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM))
    samples[0, ..., TrajColumn.X], samples[0, ..., TrajColumn.Y] = 960.0, blocker_y
    samples[1, ..., TrajColumn.X] = np.linspace(1060.0, 990.0, HORIZON_STEPS)
    samples[1, ..., TrajColumn.Y], samples[1, ..., TrajColumn.HEADING] = 2001.6, np.pi
    prediction = Prediction(np.array([7, 8]), samples, np.full((2, NUM_SAMPLES), 1.0 / NUM_SAMPLES))
    lengths, widths = np.array([4.5, 4.8]), np.array([2.0, 1.8])
    result = planner.compute_planner_trajectory(state, nominal, prediction, lengths, widths)
    assert result.revised == (blocker_y < 2000.0)
    made = trajectory_boxes(nominal.trajectory, 4.6, 1.9)
    assert np.array_equal(result.nominal_boxes, made) and not result.nominal_boxes.flags.writeable
    # The same (standing ego's) nominal plan gets the same boxes; a new one its own.
    again = planner.compute_planner_trajectory(state, nominal, prediction, lengths, widths)
    assert again.nominal_boxes is result.nominal_boxes
    moved = planner.nominal_plan(_ego(921.0, 8.0))
    assert not np.array_equal(planner.compute_planner_trajectory(state, moved, prediction, lengths,
                                                                 widths).nominal_boxes, made)
    for keep_all in (True, False):
        mine = _step_record(10, nominal.trajectory, prediction, False, 4.6, 1.9, lengths, widths, keep_all)
        given = _step_record(10, nominal.trajectory, prediction, False, 4.6, 1.9, lengths, widths, keep_all,
                             plan_boxes=result.nominal_boxes)
        assert np.array_equal(given.ego_plan, mine.ego_plan)
        assert np.array_equal(given.agent_ids, mine.agent_ids) and np.array_equal(given.predictions, mine.predictions)
