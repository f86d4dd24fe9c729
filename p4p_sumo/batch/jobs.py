"""What one run of a batch is, and what every run of the batch shares.

A run is identified by ``RunKey`` = (scenario, predictor, seed): that is the row key of
``results.jsonl`` and the resume rule. Everything else that changes a result (agent policy,
planner constants, step limit, predictor options) is the same for the whole batch and lives in
``BatchSettings`` (the batch's ``RunOptions`` and each predictor's options); its
``fingerprint`` is stored beside the results so a directory never mixes runs made with
different settings.

Everything here is a frozen, picklable dataclass: jobs cross process boundaries (spawned
workers, Ray tasks) by pickling.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from p4p_sumo.simulation.options import RunOptions


@dataclass(frozen=True, order=True)
class RunKey:
    scenario_id: str
    predictor: str
    seed: int

    @classmethod
    def from_row(cls, row: Mapping[str, Any]) -> "RunKey":
        return cls(str(row["scenario_id"]), str(row["predictor"]), int(row["seed"]))

    @property
    def label(self) -> str:
        return f"{self.scenario_id} {self.predictor} seed {self.seed}"


@dataclass(frozen=True)
class BatchSettings:
    """What every run of a batch shares.

    ``data``: the resolved record files (absolute paths), so workers find the scenarios
    whatever their working directory or environment. ``options``: the run options every run
    shares (its ``predictor``, ``seed``, ``predictor_options`` and ``fcd_file`` are each job's).
    ``predictor_options``: keyword options for ``load_predictor`` per predictor name (only
    predictors that take them have an entry).
    """

    data: tuple[str, ...]
    options: RunOptions = field(default_factory=RunOptions)
    predictor_options: tuple[tuple[str, tuple[tuple[str, Any], ...]], ...] = ()

    def options_for(self, predictor: str) -> dict[str, Any]:
        return dict(dict(self.predictor_options).get(predictor, ()))

    def run_options(self, job: "Job") -> RunOptions:
        """The options of one job's run."""
        key = job.key
        return dataclasses.replace(self.options, predictor=key.predictor, seed=key.seed,
                                   predictor_options=self.options_for(key.predictor),
                                   fcd_file=Path(job.fcd_file) if job.fcd_file else None)

    def fingerprint(self) -> dict[str, Any]:
        """The settings that change results (JSON-able): runs of one results file share them.
        The data files are left out: a scenario id names the same scenario wherever it is read.
        ``start_step`` is there only when set, so results files of records run from their
        default start keep the fingerprint they had before the option existed."""
        o = self.options
        chosen = {} if o.start_step is None else {"start_step": o.start_step}
        return chosen | {
            "agents": o.agents,
            "diverse": o.diverse,
            "planner_preset": o.planner_preset,
            "planner": dataclasses.asdict(o.planner),
            "max_steps": o.max_steps,
            "predictor_options": {name: {k: _jsonable(v) for k, v in opts} for name, opts in self.predictor_options},
        }


def _jsonable(value: Any) -> Any:
    return str(value) if isinstance(value, Path) else value


@dataclass(frozen=True)
class Job:
    key: RunKey
    fcd_file: str | None = None  # where the run's FCD trace goes (None: no trace)
    run_dir: str | None = None  # where the run's result.json / steps.jsonl / trajectories.npz go (None: not kept)


_UNSAFE = re.compile(r"[^A-Za-z0-9._-]+")


def run_stem(key: RunKey) -> str:
    """``<scenario>__<predictor>__seed<N>``, the name of a run's files; characters unsafe in
    file names (the ``:`` of ``package.module:Class``) become ``_``."""
    return f"{_UNSAFE.sub('_', key.scenario_id)}__{_UNSAFE.sub('_', key.predictor)}__seed{key.seed}"


def fcd_file_name(key: RunKey) -> str:
    return run_stem(key) + ".fcd.xml"


def make_jobs(scenario_ids: Sequence[str], predictors: Sequence[str], seeds: Iterable[int],
              fcd_dir: Path | None = None, runs_dir: Path | None = None) -> list[Job]:
    """Every (scenario, predictor, seed), scenario-major: a partial batch then covers whole
    scenarios for every predictor, which is what the paired comparison needs."""
    seeds = list(seeds)
    jobs = []
    for scenario_id in scenario_ids:
        for seed in seeds:
            for predictor in predictors:
                key = RunKey(scenario_id, predictor, seed)
                fcd = str(Path(fcd_dir) / fcd_file_name(key)) if fcd_dir is not None else None
                run_dir = str(Path(runs_dir) / run_stem(key)) if runs_dir is not None else None
                jobs.append(Job(key, fcd, run_dir))
    return jobs


def heaviest_scenes_first(jobs: Sequence[Job], scene_size: Mapping[str, int]) -> list[Job]:
    """The same jobs with whole scenes kept together and in their order (scene-major, as
    ``make_jobs`` made them: a worker's scene cache relies on it), the scenes by decreasing
    ``scene_size`` (a cheap known size, e.g. the track count; ties and unknown scenes keep
    their order, unknown ones last). Busy scenes' runs take longest, so starting with them
    leaves short runs for the end of the batch, when one worker may be waiting for the other.
    Only the order the runs go out in changes, not what each run does."""
    first_index: dict[str, int] = {}
    for job in jobs:
        first_index.setdefault(job.key.scenario_id, len(first_index))
    return sorted(jobs, key=lambda job: (-scene_size.get(job.key.scenario_id, -1), first_index[job.key.scenario_id]))
