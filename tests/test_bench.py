"""``p4p-sumo bench``: the record line, the CPU clock and the per-agent fit of ``--sweep-agents``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from p4p_sumo.cli import main
from p4p_sumo.commands.bench import TIMED_PARTS, fit_per_agent_cost, valid_agents_per_step

SAMPLE_ID = "637f20cafde22ff8"


def test_fit_recovers_constant_and_per_agent_cost():
    agents = [10.0, 35.0, 90.0, 150.0]
    constant, per_agent = fit_per_agent_cost(agents, [2.5 + 0.2 * n for n in agents])
    assert constant == pytest.approx(2.5) and per_agent == pytest.approx(0.2)


def test_bench_reports_record_on_the_cpu_clock(womd_sample_path, capsys):
    assert main(["bench", "--data", str(womd_sample_path), "--scenario", SAMPLE_ID, "--max-steps", "3",
                 "--clock", "cpu", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    ms = report["ms_per_step"]
    assert report["clock"] == "cpu" and report["steps"] == 3
    assert ms["record"] == pytest.approx(max(ms["total"] - sum(ms[k] for k in TIMED_PARTS), 0.0), abs=2e-3)
    assert ms["record"] > 0  # the step record and the log entry take time no part counts


def test_valid_agents_per_step_counts_the_run_steps(womd_sample_path):
    from p4p_sumo.simulation.options import RunOptions
    from p4p_sumo.simulation.runner import prepare_scenario, run_prepared

    scenario, network = prepare_scenario([str(womd_sample_path)], SAMPLE_ID)
    output = run_prepared(scenario, network, RunOptions(max_steps=4))
    want = np.mean([output.realised_valid[:, t].sum() - 1 for t in range(11, 15)])
    assert valid_agents_per_step(output) == pytest.approx(want) and want > 20


def test_sweep_needs_two_scenes(womd_sample_path, capsys):
    assert main(["bench", "--data", str(womd_sample_path), "--sweep-agents", "--max-steps", "2"]) == 2
    assert "at least 2 scenarios" in capsys.readouterr().err


def test_bench_puts_the_wall_clock_back(womd_sample_path, capsys):
    from p4p_sumo.simulation import closed_loop

    main(["bench", "--data", str(womd_sample_path), "--scenario", SAMPLE_ID, "--max-steps", "1", "--clock", "cpu"])
    assert closed_loop.set_step_clock("wall") == "wall"
