"""``P4PPlanner.nominal_plan`` returns its last plan where the inputs repeat and the planner's
state is at a fixed point (standing agents): every plan it gives is the one a planner made
afresh from the same state gives, to the bit, and it leaves the planner in the same state."""

from __future__ import annotations

import copy

import numpy as np

from p4p_sumo.planner.p4p_planner import P4PPlanner
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_scenario, run_prepared


def _state_of(planner: P4PPlanner) -> tuple:
    last_xy = planner.progress._last_xy
    return (planner.progress.progress_s, None if last_xy is None else last_xy.tobytes(),
            frozenset(planner._stopped_at), planner._path_offset_s, planner.next_junction_link())


def test_repeated_nominal_plans_are_the_plans_made_afresh(monkeypatch):
    """The reactive agents' and the ego's planners on a busy bundled scene (standing queues)."""
    memo = P4PPlanner.nominal_plan
    calls = {"all": 0, "repeated": 0}

    def both_ways(self, ego_state, signal_states=None):
        fresh = copy.deepcopy(self)  # the planner before the call, made to plan afresh
        fresh._last_nominal = None
        repeated = self._last_nominal is not None and self._last_nominal[0][2] == ego_state.tobytes()
        got = memo(self, ego_state, signal_states)
        want = fresh._make_nominal_plan(ego_state, signal_states)
        for g, w in ((got.trajectory, want.trajectory), (got.s_m, want.s_m), (got.path.points, want.path.points),
                     (got.path.s_m, want.path.s_m), (got.path.speed_limit_mps, want.path.speed_limit_mps)):
            assert g.tobytes() == w.tobytes()
        assert _state_of(self) == _state_of(fresh)
        assert not got.trajectory.flags.writeable
        calls["all"] += 1
        calls["repeated"] += repeated and got is self._last_nominal[2]
        return got

    monkeypatch.setattr(P4PPlanner, "nominal_plan", both_ways)
    scenario, network = prepare_scenario(None, "344b8c549f39d0b2")
    run_prepared(scenario, network, RunOptions(predictor="cv", agents="reactive", max_steps=40))
    assert calls["all"] > 200 and calls["repeated"] > 10  # the last plan was returned, and checked


def test_a_changed_state_makes_a_new_plan(monkeypatch):
    """The same inputs after the planner's state moved on (a stop link passed) plan afresh."""
    scenario, network = prepare_scenario(None, "344b8c549f39d0b2")
    planners = []
    plain_start = P4PPlanner.start

    def keep(self, *args, **kwargs):
        planners.append(self)
        return plain_start(self, *args, **kwargs)

    monkeypatch.setattr(P4PPlanner, "start", keep)
    run_prepared(scenario, network, RunOptions(predictor="cv", agents="reactive", max_steps=5))
    planner = planners[0]
    state = np.zeros(planner.progress._last_xy.size + 8)
    state[:2] = planner.progress._last_xy
    state[2] = float(planner.route_path.heading_at(np.array(planner.progress.progress_s)))
    first = planner.nominal_plan(state)
    assert planner.nominal_plan(state) is first  # standing: the fixed point
    planner._stopped_at.add(-1.0)
    assert planner._last_nominal is not None and planner.nominal_plan(state) is not first
