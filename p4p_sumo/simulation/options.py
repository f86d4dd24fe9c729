"""What a closed-loop run is asked to do, besides which scenario: one record with one set of
defaults, passed unchanged from the command line through the runner to the batch worker.

Why one record: the options used to be listed four times (CLI, runner, batch settings, loop),
and the defaults drifted apart (``agents`` defaulted to ``log`` in two places and ``reactive``
in another). Every entry point now builds a ``RunOptions`` and every default lives here.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from p4p_sumo.planner.config import PlannerConfig


@dataclass(frozen=True)
class RunOptions:
    """Everything that shapes one closed-loop run of a scenario.

    ``planner`` defaults to the constants of ``planner_preset``; pass a config to override them
    (``--planner-config`` / ``--planner-set``). ``predictor_options`` are keyword options of the
    predictor (``weights`` for tnt / densetnt; ``relation_weights``, ``relation_threshold`` for
    p4p). ``fcd_file`` is where SUMO writes the run's FCD trace (None: no trace); it does not
    change the result.
    """

    predictor: str = "cv"
    agents: str = "reactive"
    ego_track_id: int | None = None
    planner_preset: str = "default"
    planner: PlannerConfig | None = None
    seed: int = 0
    #: Reactive agents take seeded random feasible routes and Bezier joins.
    diverse: bool = False
    predictor_options: dict = field(default_factory=dict)
    #: Stop after this many closed-loop steps (tests, benchmarks); None: to the end of the log.
    max_steps: int | None = None
    fcd_file: Path | None = None
    #: A predictor call taking longer ends the run (``PredictorTimeoutError``); None: no limit.
    predictor_timeout_s: float | None = None
    #: The record step the run starts from (its current step) in a record longer than 91 steps or
    #: with another current step; None: ``scenario.default_start_step`` (docs/scenario.md, "Long records").
    start_step: int | None = None

    def __post_init__(self) -> None:
        if self.planner is None:
            object.__setattr__(self, "planner", PlannerConfig.from_preset(self.planner_preset))
        object.__setattr__(self, "predictor_options", dict(self.predictor_options))

    @property
    def agent_policy_options(self) -> dict:
        """Keyword options of the agent policy (only the reactive policy takes ``diverse``)."""
        return {"diverse": True} if self.diverse else {}


#: The defaults, for option parsers that show them (``p4p-sumo run --help``).
DEFAULT_RUN_OPTIONS = RunOptions()
