"""What a picture of a run is drawn from: the scenario (map, signals) plus the run's own record.

Why one type for both sources: ``render`` draws a run it has just made (live) and a run saved
earlier by ``run --out`` (``--from-run DIR``). Both are turned into the same ``RunRecording``,
so the drawing code has one input and a saved run renders exactly as it did live. The saved
files are the contract (``runner.write_run_outputs``): ``result.json``, ``steps.jsonl`` and
``trajectories.npz``; the map and signals are not saved, they come from the scenario, found
again by the id in ``result.json``.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from p4p_sumo.errors import InputError
from p4p_sumo.scenario import STATE_DIM, STEP_S, Scenario



class RunDirError(InputError):
    """A ``--from-run`` directory that is missing, incomplete or from other data."""


@dataclass
class RunRecording:
    """One run, ready to draw: per closed-loop step ``t`` the states of every agent at ``t`` and
    the step record ``steps[t]`` (the plan starting at ``t``, the conflicts predicted at ``t-1``).

    ``states`` ``(A, T, STATE_DIM)`` and ``valid`` ``(A, T)`` are the run's trajectories
    (the log up to the current step, then what SUMO reported), rows as ``track_ids``.
    """

    scenario: Scenario
    result: dict
    steps: dict[int, dict]  # step -> its steps.jsonl row
    states: np.ndarray
    valid: np.ndarray
    track_ids: np.ndarray
    object_types: np.ndarray
    ego_id: int

    @property
    def predictor(self) -> str:
        return str(self.result.get("predictor", "?"))

    @property
    def step_numbers(self) -> list[int]:
        """The closed-loop steps of the run, in order (the frames of a video)."""
        return sorted(self.steps)

    @property
    def ego_index(self) -> int:
        return int(np.flatnonzero(self.track_ids == self.ego_id)[0])

    def seconds_into_run(self, step: int) -> float:
        """Time since the closed loop took over (the scenario's current step is 0.0 s)."""
        return (step - self.scenario.current_time_index) * STEP_S

    def default_step(self) -> int:
        """The step a single picture shows when none is asked for: the first where the ego's
        plan was revised for a predicted conflict, else the first with a predicted conflict,
        else the first closed-loop step. So a plain ``--out x.png`` shows something happening."""
        numbers = self.step_numbers
        for wanted in (lambda r: r.get("yielded_to") and r.get("predicted_conflicts"),
                       lambda r: r.get("predicted_conflicts")):
            for t in numbers:
                if wanted(self.steps[t]):
                    return t
        return numbers[0]

    @classmethod
    def from_output(cls, scenario: Scenario, output) -> "RunRecording":
        """From a ``simulation.records.RunOutput`` just made: the same rows ``run --out`` would save."""
        steps = {int(row["step"]): row for row in output.step_rows()}
        return cls(scenario, output.result.to_json(), steps, np.asarray(output.realised_states),
                   np.asarray(output.realised_valid), np.asarray(output.track_ids),
                   np.asarray(output.object_types), int(output.result.ego_id))

    @classmethod
    def from_run_dir(cls, run_dir: Path, data) -> "RunRecording":
        """From a directory written by ``run --out``; the scenario is looked up in ``data``
        (``--data`` paths or the defaults) by the id in ``result.json``."""
        from p4p_sumo.converters.dataset import load_scenario

        run_dir = Path(run_dir)
        if not run_dir.is_dir():
            raise RunDirError(f"--from-run {run_dir}: no such directory")
        for name in ("result.json", "steps.jsonl", "trajectories.npz"):
            if not (run_dir / name).is_file():
                raise RunDirError(f"--from-run {run_dir}: no {name} (write the run with `p4p-sumo run --out DIR`)")
        try:
            result = json.loads((run_dir / "result.json").read_text())
            steps = {}
            for n, line in enumerate((run_dir / "steps.jsonl").read_text().splitlines(), 1):
                if line.strip():
                    row = json.loads(line)
                    steps[int(row["step"])] = row
        except (json.JSONDecodeError, KeyError, TypeError, ValueError) as exc:
            raise RunDirError(f"--from-run {run_dir}: unreadable result.json/steps.jsonl ({exc})") from None
        if not steps:
            raise RunDirError(f"--from-run {run_dir}: steps.jsonl holds no steps")
        try:
            with np.load(run_dir / "trajectories.npz") as npz:
                arrays = {k: npz[k] for k in ("states", "valid", "track_ids", "object_types", "ego_id")}
        except (OSError, ValueError, KeyError) as exc:
            raise RunDirError(f"--from-run {run_dir}: unreadable trajectories.npz ({exc})") from None
        if "scenario_id" not in result:
            raise RunDirError(f"--from-run {run_dir}: result.json has no scenario_id")
        source = result.get("data_source")
        if not data and source and Path(source["file"]).is_file():
            # The run recorded where its scenario came from: no --data needed.
            from p4p_sumo.converters.input_formats import read_scenario_any_at

            scenario = read_scenario_any_at(source["file"], int(source["offset"]))
        else:
            scenario = load_scenario(data, str(result["scenario_id"]))
        # The run saw a window of its record (result.json's start_step; older runs: the default).
        start_step = result.get("start_step")
        scenario = scenario.window(int(start_step) if start_step is not None else None)
        recording = cls(scenario, result, steps, arrays["states"], arrays["valid"], arrays["track_ids"],
                        arrays["object_types"], int(arrays["ego_id"]))
        recording._check(f"--from-run {run_dir}")
        return recording

    def _check(self, where: str) -> None:
        """The saved arrays must be this scenario's: same tracks, same number of steps."""
        tracks = self.scenario.tracks
        a, t = tracks.num_tracks, tracks.num_steps
        if (self.states.shape != (a, t, STATE_DIM) or self.valid.shape != (a, t)
                or not np.array_equal(self.track_ids, tracks.ids)):
            raise RunDirError(f"{where}: its trajectories do not match scenario {self.scenario.scenario_id} "
                              "of the data given (pass the --data the run was made from)")
        if self.ego_id not in set(self.track_ids.tolist()):
            raise RunDirError(f"{where}: ego {self.ego_id} is not a track of the scenario")
        bad = [s for s in self.steps if not 0 <= s < t]
        if bad:
            raise RunDirError(f"{where}: steps.jsonl has step {bad[0]} outside the scenario's 0..{t - 1}")
