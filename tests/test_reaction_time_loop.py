"""A missed conflict is punished (issue 18), in real libsumo: on a T junction an ego on the minor
road turns left across the major road just ahead of a car that has right of way.

- An ego whose predictor shows it nothing drives across; the car, which does not expect it
  (``REACTION_S``), hits it: an at-fault collision (the ego cut across its right of way,
  ``RunRecord.cut_off_by_ego``). With an instant reaction (the rule before) the car stops in
  time and the blind ego is never punished.
- An ego fed by constant velocity sees the car coming and gives way: no collision.
- At a signal where the left turn is green together with the oncoming traffic, both links are
  permissive ``g`` (the converter's GO beside a green foe), and the oncoming car still has right
  of way over the ego's left turn (``SumoLaneGraph.must_give_way``): an insisting car drives on
  and hits a blind ego that turns across it (at fault). The rule that read right of way off the
  car's own link alone (``G`` only) gave it none, so it gave way and the blind ego went
  unpunished (measured: no collision at car offsets -14 to -6 m).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import p4p_sumo.agents.reactive as reactive
from p4p_sumo.agents.reactive import ReactivePolicy
from p4p_sumo.planner.config import PlannerConfig
from p4p_sumo.scenario import ObjectType, SignalState, TrafficSignals
from p4p_sumo.simulation.closed_loop import ClosedLoop
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_network
from tests.convert_maps import NUM_STEPS, four_way_lanes, make_scenario, make_tracks, stop_sign_t, track_along
from tests.test_ego_collisions import SeesNobody


def _path(lanes, in_xy, out_xy, turns, i, j):
    return np.vstack([in_xy[i], lanes[turns[(i, j)]].polyline[1:, :2], out_xy[j][1:]])


@pytest.fixture(scope="module")
def t_junction():
    """Ego (100) from the north stop-sign arm turning left to the east at 6 m/s; car (101) on the
    major road east -> west at 10 m/s, 1.0 s behind the conflict point the ego reaches."""
    lanes, in_xy, out_xy, turns = four_way_lanes()
    ego_xy, ego_heading = track_along(_path(lanes, in_xy, out_xy, turns, 1, 0), 6.0)
    car_xy, car_heading = track_along(_path(lanes, in_xy, out_xy, turns, 0, 2), 10.0, start_offset_m=-10.0)
    tracks = make_tracks([(ObjectType.VEHICLE, ego_xy, ego_heading, 4.5, 1.9),
                          (ObjectType.VEHICLE, car_xy, car_heading, 4.5, 1.9)])
    scenario = dataclasses.replace(stop_sign_t(), tracks=tracks, sdc_track_index=0, tracks_to_predict=[0],
                                   objects_of_interest=[100])
    return scenario, prepare_network(scenario)


@pytest.fixture(scope="module")
def permissive_left():
    """Ego (100) from the west turning left to the north at 6 m/s on a green it shares with the
    oncoming traffic; car (101) east -> west at 10 m/s, 8 m further back than the ego's conflict
    point timing of its log. East-west lanes green, north-south red for the whole record."""
    lanes, in_xy, out_xy, turns = four_way_lanes()
    ego_xy, ego_heading = track_along(_path(lanes, in_xy, out_xy, turns, 2, 1), 6.0)
    car_xy, car_heading = track_along(_path(lanes, in_xy, out_xy, turns, 0, 2), 10.0, start_offset_m=-8.0)
    east_west = [turns[(i, j)] for i in (0, 2) for j in range(4) if j != i]
    north_south = [turns[(i, j)] for i in (1, 3) for j in range(4) if j != i]
    states = np.zeros((NUM_STEPS, len(east_west) + len(north_south)), dtype=np.int8)
    states[:, : len(east_west)], states[:, len(east_west):] = SignalState.GO, SignalState.STOP
    signals = TrafficSignals(np.array(east_west + north_south, dtype=np.int64), states,
                             np.zeros((len(east_west) + len(north_south), 3)))
    agents = [(ObjectType.VEHICLE, ego_xy, ego_heading, 4.5, 1.9), (ObjectType.VEHICLE, car_xy, car_heading, 4.5, 1.9)]
    scenario = make_scenario("permissive_left", lanes, agents, signals)
    scenario = dataclasses.replace(scenario, sdc_track_index=0, tracks_to_predict=[0], objects_of_interest=[100])
    return scenario, prepare_network(scenario)


def _run(t_junction, predictor=None, predictor_name="cv"):
    scenario, network = t_junction
    # The ego does not stop at its sign (a planner that runs it is what a missed conflict looks like).
    options = RunOptions(agents="reactive", ego_track_id=100, predictor=predictor_name,
                         planner=PlannerConfig.from_preset("intersim", respect_stop_signs=False))
    loop = ClosedLoop(scenario, network, options, predictor=predictor, policy=ReactivePolicy(insisting_share=1.0))
    try:
        while not loop.done:
            loop.step()
    finally:
        loop.close()
    return loop.finish().result


def test_a_blind_ego_that_cuts_across_a_car_with_right_of_way_collides_at_fault(t_junction):
    result = _run(t_junction, predictor=SeesNobody())
    assert result.collided_with == [101] and result.collision_kinds == ["at_fault"]


def test_with_an_instant_reaction_the_car_stopped_and_the_blind_ego_went_unpunished(t_junction, monkeypatch):
    monkeypatch.setattr(reactive, "REACTION_S", 0.0)
    result = _run(t_junction, predictor=SeesNobody())
    assert result.collision_step is None


def test_an_ego_that_sees_the_car_gives_way(t_junction):
    result = _run(t_junction, predictor_name="cv")
    assert result.collision_step is None and result.progress_m > 20.0


def test_at_a_shared_green_the_oncoming_car_has_right_of_way_over_a_blind_left_turning_ego(permissive_left):
    scenario, network = permissive_left
    from p4p_sumo.sumo.lane_graph import SumoLaneGraph

    graph = SumoLaneGraph.from_net_file(network.net_file)
    assert {network.signal_states(scenario, 10)[tls][i] for tls, i in graph.link_signal.values()} >= {"g"}
    result = _run(permissive_left, predictor=SeesNobody())
    assert result.collided_with == [101] and result.collision_kinds == ["at_fault"]


def test_at_a_shared_green_an_ego_that_sees_the_oncoming_car_gives_way(permissive_left):
    result = _run(permissive_left, predictor_name="cv")
    assert result.collision_step is None and result.progress_m > 20.0
