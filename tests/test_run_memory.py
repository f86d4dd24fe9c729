"""A finished run leaves no reference cycle behind.

A batch worker runs one scenario after another in one process (``batch/worker.py``), and between
runs it only hands freed heap back to the system (``malloc_trim``): a full garbage collection
costs 80-90 ms a run. So a run's objects must be freed by reference counting alone. When the
loop handed its own bound method to the predictor and the agent policy (loop -> predictor ->
context -> loop), every finished run's step records (10-50 MB on a busy scene) waited for
Python's occasional full collection, and a worker's memory grew by tens of MB a run, past the
500 MiB per worker of issue 19.
"""

from __future__ import annotations

import gc
import weakref

from p4p_sumo.simulation.closed_loop import ClosedLoop
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_scenario, window_run_inputs


def _run(scenario, network) -> ClosedLoop:
    loop = ClosedLoop(scenario, network, RunOptions(predictor="p4p", max_steps=3))
    while not loop.done:
        loop.step()
    loop.close()
    return loop


def test_a_finished_run_is_freed_by_reference_counting():
    scenario, network = window_run_inputs(*prepare_scenario(None, None), None)
    # A first run imports what the predictor and the policy import lazily; importlib's frames of
    # an import that failed on the way (an optional module) hold the frame that imported, once
    # per process, which is not this test's question.
    _run(scenario, network).finish()
    gc.collect()
    gc.disable()
    try:
        loop = _run(scenario, network)
        loop_ref, predictor_ref = weakref.ref(loop), weakref.ref(loop.predictor)
        output = loop.finish()
        assert output.scenario_log.steps
        del loop
        assert loop_ref() is None, "the finished loop is held by a reference cycle"
        del output
        assert predictor_ref() is None, "the run's predictor is held by a reference cycle"
    finally:
        gc.enable()
