"""Test-only predictors that take their worker process down on one scenario, loaded by the
batch tests as ``tests.crashing_predictor:ClassName`` (the predictor loader's user-class path).

Each behaves like ``cv`` everywhere except on ``TARGET_SCENARIO`` (a bundled scenario), where
its first prediction kills, exits, hangs or raises. That is what a segfault in SUMO or a
broken user predictor looks like to the batch: the batch must record that one run as failed
with its reason and keep every other result.
"""

from __future__ import annotations

import os
import signal
import time

from p4p_sumo.predictors.base import Prediction, PredictionInput
from p4p_sumo.predictors.constant_velocity import ConstantVelocityPredictor

#: A bundled scenario (networks/scenarios), the third in index order.
TARGET_SCENARIO = "09594baded13baf5"


class _OnTarget(ConstantVelocityPredictor):
    def _misbehave(self) -> None:
        raise NotImplementedError

    def compute_predicted_trajectories(self, observation: PredictionInput) -> Prediction:
        if self.context.scenario.scenario_id == TARGET_SCENARIO:
            self._misbehave()
        return super().compute_predicted_trajectories(observation)


class SigkillPredictor(_OnTarget):
    """Kills its own process with SIGKILL (as the OOM killer would)."""

    name = "sigkill"

    def _misbehave(self) -> None:
        os.kill(os.getpid(), signal.SIGKILL)


class ExitPredictor(_OnTarget):
    """Leaves with ``os._exit(3)``: no exception, no cleanup, no result."""

    name = "exit"

    def _misbehave(self) -> None:
        os._exit(3)


class HangingPredictor(_OnTarget):
    """Never returns (until the batch's --timeout kills it)."""

    name = "hang"

    def _misbehave(self) -> None:
        time.sleep(3600)


class RaisingPredictor(_OnTarget):
    """Raises a Python error: a failed row with the error, from the worker itself."""

    name = "raise"

    def _misbehave(self) -> None:
        raise RuntimeError("deliberate test failure")
