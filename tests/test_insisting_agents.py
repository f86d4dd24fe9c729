"""Insisting agents (issue 18): a share of the reactive agents do not yield to the ego while
they have right of way (a green signal, or the major road of a priority junction), whatever
the relation predictor says; an ego already on their path ahead still stops them."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from p4p_sumo.agents.reactive import INSISTING_SHARE, ReactivePolicy, _Replanned
from p4p_sumo.planner.config import PRESETS
from p4p_sumo.planner.p4p_planner import P4PPlanner
from p4p_sumo.sumo.lane_graph import SumoLaneGraph
from p4p_sumo.trajectory import HORIZON_STEPS, TRAJ_DIM, TrajColumn
from tests.sumo_nets import build_cross_net
from tests.test_planner import ego_state


@pytest.fixture(scope="module")
def graphs(tmp_path_factory):
    return (SumoLaneGraph.from_net_file(build_cross_net(tmp_path_factory.mktemp("prio"))),
            SumoLaneGraph.from_net_file(build_cross_net(tmp_path_factory.mktemp("tl"), traffic_light=True)))


def _planner(graph, start, heading, goal):
    planner = P4PPlanner(graph, PRESETS["default"], 4.5, 2.0, np.array(goal))
    planner.start(ego_state(*start, heading, 8.0))
    planner.nominal_plan(ego_state(*start, heading, 8.0))
    return planner


def test_right_of_way_is_a_major_link_or_a_green_signal(graphs):
    prio, tl = graphs
    north = _planner(prio, (1001.6, 1920.0), np.pi / 2, (1001.6, 2080.0)).next_junction_link()  # S -> N, straight
    east = _planner(prio, (920.0, 1998.4), 0.0, (1080.0, 1998.4)).next_junction_link()  # W -> E, straight
    assert prio.link_state[north] == "M" and prio.has_right_of_way(north, {})
    assert prio.link_state[east] == "m" and not prio.has_right_of_way(east, {})
    link = next(iter(tl.link_signal))
    tls_id, index = tl.link_signal[link]
    state = ["r"] * 16
    for char, expected in (("G", True), ("g", False), ("r", False), ("y", False)):
        state[index] = char
        assert tl.has_right_of_way(link, {tls_id: "".join(state)}) is expected
    assert not tl.has_right_of_way(link, {})  # no signal state known: no right of way


def _crossing_policy(prio, insisting: bool, agent_start):
    """Agent 1 on the major road (S -> N), the ego (0) on the minor one (W -> E); the relation
    predictor says the agent yields (P = 1)."""
    policy = ReactivePolicy(insisting_share=1.0 if insisting else 0.0)
    policy.context = SimpleNamespace(ego_index=0, lane_graph=prio,
                                     scenario=SimpleNamespace(tracks=SimpleNamespace(object_types=np.ones(2, dtype=np.int8))))
    policy.lane_map = None
    policy.levels = None  # a flat map
    policy.lengths, policy.widths = np.full(2, 4.5), np.full(2, 2.0)
    policy.insisting = {1} if insisting else set()
    planner = _planner(prio, agent_start, np.pi / 2, (1001.6, 2080.0))
    policy.replanned = {1: _Replanned(planner, None)}
    policy.relation = SimpleNamespace(predict_yield_probability=lambda *a, **k: np.array([1.0]))
    policy.relation_threshold = 0.5
    return policy


def _straight_plan(x, y, heading, speed=8.0):
    t = np.arange(1, HORIZON_STEPS + 1) * 0.1
    plan = np.zeros((HORIZON_STEPS, TRAJ_DIM))
    plan[:, TrajColumn.X] = x + speed * t * np.cos(heading)
    plan[:, TrajColumn.Y] = y + speed * t * np.sin(heading)
    plan[:, TrajColumn.HEADING] = heading
    plan[:, TrajColumn.SPEED] = speed
    return plan


def _now(ego_xy, agent_xy):
    now = np.zeros((2, 9))
    now[0, :2], now[0, 6] = ego_xy, 0.0
    now[1, :2], now[1, 6] = agent_xy, np.pi / 2
    return now


@pytest.mark.parametrize("insisting, yields", [(False, True), (True, False)])
def test_an_insisting_agent_with_right_of_way_does_not_yield_to_the_ego(graphs, insisting, yields):
    prio, _ = graphs
    policy = _crossing_policy(prio, insisting, (1001.6, 1960.0))
    ego_plan, agent_plan = _straight_plan(970.0, 1998.4, 0.0), _straight_plan(1001.6, 1960.0, np.pi / 2)
    now = _now((970.0, 1998.4), (1001.6, 1960.0))
    assert policy._yields(1, agent_plan, 0, ego_plan, now, None, None, signals={}) is yields


def test_it_still_stops_for_an_ego_already_on_its_path(graphs):
    prio, _ = graphs
    policy = _crossing_policy(prio, True, (1001.6, 1960.0))
    now = _now((1001.6, 1990.0), (1001.6, 1960.0))  # the ego's box stands in the agent's lane ahead
    ego_plan, agent_plan = _straight_plan(1001.6, 1990.0, 0.0, 0.0), _straight_plan(1001.6, 1960.0, np.pi / 2)
    assert policy._yields(1, agent_plan, 0, ego_plan, now, None, None, signals={}) is True


def test_the_share_is_validated_and_documented():
    assert 0.0 < INSISTING_SHARE < 1.0
    with pytest.raises(ValueError, match="insisting_share"):
        ReactivePolicy(insisting_share=1.5)
