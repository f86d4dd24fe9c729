"""Process-CPU ms per step of closed-loop runs, median of N, for before/after comparisons.

    python benchmarks/bench_loop_cpu.py DATA SCENARIO_ID PREDICTOR [MAX_STEPS [REPEAT]]
    PYTHONPATH=/path/to/older/checkout python benchmarks/bench_loop_cpu.py ...   # the same on older code

``p4p-sumo bench --clock cpu`` does this for the current code; this script also times checkouts
made before ``--clock`` existed (it switches their loop's timers to ``time.process_time``), so
old and new can be alternated on one loaded machine. Prints one JSON line: the median of each
part, and ``record`` (``total`` less the four parts: the step record and the step-log entry).
"""

from __future__ import annotations

import json
import statistics
import sys
import time
import types


def main() -> None:
    data, scenario_id, predictor = sys.argv[1:4]
    max_steps = int(sys.argv[4]) if len(sys.argv) > 4 else 0
    repeat = int(sys.argv[5]) if len(sys.argv) > 5 else 3
    from p4p_sumo.simulation import closed_loop

    if hasattr(closed_loop, "set_step_clock"):
        closed_loop.set_step_clock("cpu")
    else:  # older code: its timers call time.perf_counter through the module's `time`
        closed_loop.time = types.SimpleNamespace(perf_counter=time.process_time)
    from p4p_sumo.simulation.options import RunOptions
    from p4p_sumo.simulation.runner import prepare_scenario, run_prepared

    scenario, network = prepare_scenario([data], scenario_id)
    options = RunOptions(predictor=predictor, max_steps=max_steps or None)
    splits = [run_prepared(scenario, network, options).result.ms_per_step for _ in range(repeat)]
    median = {k: round(statistics.median(s[k] for s in splits), 2) for k in splits[0]}
    median["record"] = round(median["total"] - sum(median[k] for k in ("sumo", "predict", "plan", "agents")), 2)
    print(json.dumps({"scenario_id": scenario_id, "predictor": predictor, "repeat": repeat, "ms_per_step": median}))


if __name__ == "__main__":
    main()
