"""Making the runs to draw, when ``render`` is not given saved ones: one closed-loop run per
predictor, same scenario, same seed, same options.

Why sequential in this process: libsumo holds one simulation per process, but it starts and
closes cleanly again and again (``SumoWorld`` closes it in a ``finally``), so runs one after the
other need no subprocesses, and the scenario and its network are decoded once for all of them.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

from p4p_sumo.render.recording import RunRecording
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_scenario, run_prepared


def record_runs(data, scenario_id: str | None, predictors: list[str], options: RunOptions,
                on_run_done: Callable[[str], None] | None = None) -> list[RunRecording]:
    """One ``RunRecording`` per predictor name, each run with ``options`` and that predictor;
    ``on_run_done(name)`` is called after each run (the command's progress)."""
    scenario, network = prepare_scenario(data, scenario_id)
    recordings = []
    for name in predictors:
        output = run_prepared(scenario, network, dataclasses.replace(options, predictor=name))
        recordings.append(RunRecording.from_output(output.scenario, output))  # the window the run saw
        if on_run_done is not None:
            on_run_done(name)
    return recordings
