"""From a scenario id to a finished run: find the scenario, make sure its network exists
(converting on the fly), run the closed loop, write the outputs."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from p4p_sumo.converters.dataset import default_scenario_id, find_entry, load_scenario
from p4p_sumo.scenario import Scenario
from p4p_sumo.agents import DEFAULT_AGENT_POLICY
from p4p_sumo.simulation.closed_loop import RunOptions, RunOutput, run_closed_loop
from p4p_sumo.sumo.network_inputs import ScenarioNetwork
from p4p_sumo.planner.config import PlannerConfig
from p4p_sumo.evaluation.step_details import predicted_conflicts


def prepare_scenario(data, scenario_id: str | None) -> tuple[Scenario, ScenarioNetwork]:
    """Decode the scenario (the default one when no id is given: ``default_scenario_id``) and load its network,
    converting it first when it is missing or stale."""
    if scenario_id is None:
        scenario_id = default_scenario_id(data)
    scenario = load_scenario(data, scenario_id)
    return scenario, ScenarioNetwork.for_scenario(scenario)


def run_prepared(scenario: Scenario, network: ScenarioNetwork, *, predictor: str = "cv", agents: str = DEFAULT_AGENT_POLICY,
                 ego_track_id: int | None = None, planner: PlannerConfig | None = None,
                 planner_preset: str = "paper", seed: int = 0, fcd_file: Path | None = None,
                 max_steps: int | None = None, diverse: bool = False,
                 predictor_options: dict | None = None) -> RunOutput:
    options = RunOptions(diverse=diverse, predictor_options=dict(predictor_options or {}),
        predictor=predictor, agents=agents, ego_track_id=ego_track_id,
        planner=planner or PlannerConfig.from_preset(planner_preset), planner_preset=planner_preset,
        seed=seed, fcd_file=fcd_file, max_steps=max_steps,
    )
    return run_closed_loop(scenario, network, options)


def run_scenario_by_id(data, scenario_id: str | None, **kwargs) -> RunOutput:
    scenario, network = prepare_scenario(data, scenario_id)
    output = run_prepared(scenario, network, **kwargs)
    entry = find_entry(data, scenario.scenario_id)  # cached: tells later readers where it came from
    output.result["data_source"] = {"file": entry.file, "offset": entry.offset}
    return output


def step_rows(output: RunOutput) -> list[dict]:
    """The per-step log with each step's predicted conflicts (what ``steps.jsonl`` holds)."""
    details = predicted_conflicts(output.scenario_log)
    return [dict(entry, predicted_conflicts=details.get(entry["step"] - 1, [])) for entry in output.step_log]


def write_run_outputs(output: RunOutput, out_dir: Path) -> None:
    """Write what others load after the run:

    - ``result.json``: the run's JSON (as ``run --json`` prints it);
    - ``steps.jsonl``: one JSON object per step: the ego's state, its plan and nominal plan
      (0.1 s ahead, then every 0.5 s), whether and for whom it braked, the realised conflicts (``conflicts_with``)
      and the predicted ones (``predicted_conflicts``: samples, cross point, relation);
    - ``trajectories.npz``: the run's states (``states`` (A, T, 9) in the ``StateColumn``
      layout, ``valid``, ``track_ids``, ``object_types``, ``ego_id``, ``last_step``).
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "result.json").write_text(json.dumps(output.result, indent=2) + "\n")
    with open(out_dir / "steps.jsonl", "w") as fh:
        for row in step_rows(output):
            fh.write(json.dumps(row) + "\n")
    np.savez_compressed(
        out_dir / "trajectories.npz",
        states=output.realised_states,
        valid=output.realised_valid,
        track_ids=output.track_ids,
        object_types=output.object_types,
        ego_id=np.int64(output.result["ego_id"]),
        last_step=np.int64(output.scenario_log.run.last_step),
    )
