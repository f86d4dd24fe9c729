"""SUMO's read-back and placement, vectorised, keep the exact numbers of the per-agent formulas
(every later step reads them): a placed agent reads back at its box centre, heading and speed."""

from __future__ import annotations

import math

import numpy as np

from p4p_sumo.sumo.world import heading_from_sumo_angle, sumo_angle_deg


def test_plain_python_sumo_angle_is_numpys_bit_for_bit():
    headings = np.random.default_rng(1).normal(0.0, 4.0, 20000)
    plain = np.array([(90.0 - math.degrees(h)) % 360.0 for h in headings.tolist()])
    np.testing.assert_array_equal(plain, sumo_angle_deg(headings))


def test_heading_round_trip_on_arrays_equals_one_at_a_time():
    angles = np.random.default_rng(2).uniform(0.0, 360.0, 500)
    np.testing.assert_array_equal(heading_from_sumo_angle(angles),
                                  [float(heading_from_sumo_angle(a)) for a in angles])


def test_read_back_is_the_per_agent_formula(tmp_path):
    """Agents placed on a real SUMO network read back at the box centre the one-agent-at-a-time
    formula gives from SUMO's own front position, angle and speed; an absent one is NaN."""
    import libsumo

    from p4p_sumo.scenario import STATE_DIM, ObjectType, StateColumn
    from p4p_sumo.sumo.world import AgentSpec, SumoWorld
    from tests.sumo_nets import build_cross_net

    world = SumoWorld(build_cross_net(tmp_path))
    try:
        ids = ["a", "b", "c"]
        for sid, length in zip(ids, (4.5, 5.0, 12.0)):
            world.register(AgentSpec(sid, int(ObjectType.VEHICLE), length, 2.0, ("WC", "CE")))
        for sid, x in (("a", 930.0), ("b", 960.0)):
            state = np.zeros(STATE_DIM)
            state[[StateColumn.X, StateColumn.Y, StateColumn.HEADING, StateColumn.VX]] = x, 1998.4, 0.01, 7.0
            world.place(sid, state)
        world.step()
        states, ok = world.read_states(ids)
        assert ok.tolist() == [True, True, False] and np.isnan(states[2]).all()
        results = libsumo.vehicle.getAllSubscriptionResults()
        for i, sid in enumerate(ids[:2]):
            r = results[sid]
            heading = float(heading_from_sumo_angle(r[libsumo.constants.VAR_ANGLE]))
            fx, fy = r[libsumo.constants.VAR_POSITION]
            half = 0.5 * world.specs[sid].length_m
            speed = r[libsumo.constants.VAR_SPEED]
            assert states[i, StateColumn.X] == fx - half * math.cos(heading)
            assert states[i, StateColumn.Y] == fy - half * math.sin(heading)
            assert states[i, StateColumn.HEADING] == heading and states[i, StateColumn.LENGTH] == world.specs[sid].length_m
            assert states[i, StateColumn.VX] == speed * math.cos(heading) and speed > 0
    finally:
        world.close()
