"""The deadlock behind a waiting left turner, closed loop on a generated intersection (issue 18).

Generated scenario ``d33591923de135da`` (``synth --seed 31``, its first): a car waits inside the
junction to turn left while the ego comes the other way on the same green. The car gives way to
the ego (SUMO's junction rules; in the log it stands the whole 8 s). ``p4p-norelation-plus``
used to give it start-up samples that went at once, so an ``intersim`` ego stopped for a car that
was waiting for it: 3.4 m of progress against 58.6 m for ``p4p-norelation``. Its samples now
give way to the ego where the junction's rules say so (``predictors/startup.py``, "Giving way").
"""

from __future__ import annotations

import pytest

from p4p_sumo.converters.womd_reader import decode_scenario
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_network, run_prepared
from p4p_sumo.synth.generate import generate_one


@pytest.fixture(scope="module")
def waiting_left_turner():
    scenario = decode_scenario(generate_one(31, 0).record)
    assert scenario.scenario_id == "d33591923de135da"
    return scenario, prepare_network(scenario)


def test_the_ego_no_longer_waits_for_a_car_that_waits_for_it(waiting_left_turner):
    scenario, network = waiting_left_turner
    result = run_prepared(scenario, network, RunOptions(predictor="p4p-norelation-plus", planner_preset="intersim")).result
    assert result.collision_step is None
    assert result.progress_m > 40.0  # 61.3 m now; 3.4 m before
