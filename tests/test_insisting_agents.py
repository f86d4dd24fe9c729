"""Insisting agents and reaction time (issue 18): a share of the reactive agents do not yield to
the ego while they have right of way (a green signal, or the major road of a priority
junction), whatever the relation predictor says; an ego that cuts across an agent's path ahead
is braked for only after the reaction time, one ahead in the agent's own direction at once."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from p4p_sumo.agents.reactive import INSISTING_SHARE, REACTION_S, ReactivePolicy, _Replanned
from p4p_sumo.scenario import STEP_S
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


def _crossing_policy(prio, insisting: bool, agent_start, agent_heading=np.pi / 2, agent_goal=(1001.6, 2080.0)):
    """Agent 1 on the major road (S -> N; or as given), the ego (0) on the minor one (W -> E);
    the relation predictor says the agent yields (P = 1)."""
    policy = ReactivePolicy(insisting_share=1.0 if insisting else 0.0)
    policy.context = SimpleNamespace(ego_index=0, lane_graph=prio,
                                     scenario=SimpleNamespace(tracks=SimpleNamespace(object_types=np.ones(2, dtype=np.int8))))
    policy.lane_map = None
    policy.levels = None  # a flat map
    policy.lengths, policy.widths = np.full(2, 4.5), np.full(2, 2.0)
    policy.insisting = {1} if insisting else set()
    planner = _planner(prio, agent_start, agent_heading, agent_goal)
    policy.replanned = {1: _Replanned(planner, None)}
    policy.relation = SimpleNamespace(predict_yield_probability=lambda *a, **k: np.array([1.0]))
    policy.relation_threshold = 0.5
    policy._ego_crossing_since, policy._yielded_to_ego_at = {}, {}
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
    assert policy._yields(1, agent_plan, 0, ego_plan, now, None, None, signals={}, step=20) is yields


REACTION_STEPS = int(round(REACTION_S / STEP_S))


@pytest.mark.parametrize("insisting", [False, True])
def test_an_ego_cutting_across_the_path_ahead_is_braked_for_after_the_reaction_time(graphs, insisting):
    """The ego stands across the agent's lane 30 m ahead (it drove in from the side): the agent
    keeps going for REACTION_S, then yields; the old rule stopped it within the step."""
    prio, _ = graphs
    policy = _crossing_policy(prio, insisting, (1001.6, 1960.0))
    now = _now((1001.6, 1990.0), (1001.6, 1960.0))  # the ego's box stands in the agent's lane ahead
    ego_plan, agent_plan = _straight_plan(1001.6, 1990.0, 0.0, 0.0), _straight_plan(1001.6, 1960.0, np.pi / 2)
    first = 20
    decisions = [policy._yields(1, agent_plan, 0, ego_plan, now, None, None, signals={}, step=first + k)
                 for k in range(REACTION_STEPS + 2)]
    assert decisions == [False] * REACTION_STEPS + [True, True]


def test_an_agent_that_must_give_way_brakes_for_an_ego_across_its_path_at_once(graphs):
    """On the minor road (W -> E, SUMO state m) the agent has no right of way: it looks out, no
    reaction time."""
    prio, _ = graphs
    policy = _crossing_policy(prio, False, (960.0, 1998.4), 0.0, (1080.0, 1998.4))
    now = _now((990.0, 1998.4), (960.0, 1998.4))
    now[0, 6], now[1, 6] = np.pi / 2, 0.0  # the ego stands across the minor road ahead of the agent
    ego_plan, agent_plan = _straight_plan(990.0, 1998.4, np.pi / 2, 0.0), _straight_plan(960.0, 1998.4, 0.0)
    assert policy._yields(1, agent_plan, 0, ego_plan, now, None, None, signals={}, step=20) is True


def test_an_ego_ahead_in_the_agents_own_direction_is_braked_for_at_once(graphs):
    prio, _ = graphs
    policy = _crossing_policy(prio, True, (1001.6, 1960.0))
    now = _now((1001.6, 1990.0), (1001.6, 1960.0))
    now[0, 6] = np.pi / 2 + 0.3  # the ego heads (nearly) the agent's way, ahead of it in its lane
    ego_plan, agent_plan = _straight_plan(1001.6, 1990.0, np.pi / 2, 0.0), _straight_plan(1001.6, 1960.0, np.pi / 2)
    assert policy._yields(1, agent_plan, 0, ego_plan, now, None, None, signals={}, step=20) is True


def test_an_agent_already_giving_way_keeps_giving_way_when_the_ego_arrives(graphs):
    """No surprise: the agent yielded to the ego the step before (the relation predictor said
    so), so the ego now in its path is braked for at once."""
    prio, _ = graphs
    policy = _crossing_policy(prio, False, (1001.6, 1960.0))
    far = _now((970.0, 1998.4), (1001.6, 1960.0))
    ego_far, agent_plan = _straight_plan(970.0, 1998.4, 0.0), _straight_plan(1001.6, 1960.0, np.pi / 2)
    assert policy._yields(1, agent_plan, 0, ego_far, far, None, None, signals={}, step=19) is True
    near = _now((1001.6, 1990.0), (1001.6, 1960.0))
    assert policy._yields(1, agent_plan, 0, _straight_plan(1001.6, 1990.0, 0.0, 0.0), near, None, None,
                          signals={}, step=20) is True


def test_the_share_is_validated_and_documented():
    assert 0.0 < INSISTING_SHARE < 1.0
    assert 0.5 <= REACTION_S <= 2.5
    with pytest.raises(ValueError, match="insisting_share"):
        ReactivePolicy(insisting_share=1.5)
