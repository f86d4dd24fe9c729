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


# --- Predictors whose output breaks Prediction's contract (on every scenario, from the first
# step): the closed loop must name the predictor and the field (tests/test_bad_input.py).


class _Broken(ConstantVelocityPredictor):
    """A ``cv`` prediction with one field spoiled by ``spoil``."""

    def spoil(self, p: Prediction, observation: PredictionInput) -> Prediction:
        raise NotImplementedError

    def compute_predicted_trajectories(self, observation: PredictionInput) -> Prediction:
        return self.spoil(super().compute_predicted_trajectories(observation), observation)


def _with(p: Prediction, **changes) -> Prediction:
    import dataclasses

    return dataclasses.replace(p, **changes)


class NaNSamplesPredictor(_Broken):
    name = "nan-samples"

    def spoil(self, p, observation):
        samples = p.samples.copy()
        samples[0, 0, 5, 0] = float("nan")
        return _with(p, samples=samples)


class WrongShapePredictor(_Broken):
    name = "wrong-shape"

    def spoil(self, p, observation):
        return _with(p, samples=p.samples[:, :3])


class UnnormalisedPredictor(_Broken):
    name = "unnormalised"

    def spoil(self, p, observation):
        return _with(p, probabilities=p.probabilities * 2.0)


class NegativeProbabilityPredictor(_Broken):
    name = "negative-probability"

    def spoil(self, p, observation):
        probs = p.probabilities.copy()
        probs[:, 0] += 0.5
        probs[:, 1] -= 0.5
        return _with(p, probabilities=probs)


class YieldOutOfRangePredictor(_Broken):
    name = "yield-out-of-range"

    def spoil(self, p, observation):
        import numpy as np

        return _with(p, yield_probability=np.full(p.agent_ids.shape, 1.5))


class EgoPredictedPredictor(_Broken):
    name = "ego-predicted"

    def spoil(self, p, observation):
        ids = p.agent_ids.copy()
        ids[0] = observation.agent_ids[observation.ego_index]
        return _with(p, agent_ids=ids)


class DuplicateIdsPredictor(_Broken):
    name = "duplicate-ids"

    def spoil(self, p, observation):
        ids = p.agent_ids.copy()
        ids[1] = ids[0]
        return _with(p, agent_ids=ids)


class UnknownIdPredictor(_Broken):
    name = "unknown-id"

    def spoil(self, p, observation):
        ids = p.agent_ids.copy()
        ids[0] = 987654321
        return _with(p, agent_ids=ids)


class NotAPredictionPredictor(_Broken):
    name = "not-a-prediction"

    def spoil(self, p, observation):
        return {"agent_ids": p.agent_ids}


class NeverReturnsPredictor(ConstantVelocityPredictor):
    """Never returns, on every scenario (``--predictor-timeout`` must end it)."""

    name = "never-returns"

    def compute_predicted_trajectories(self, observation):
        while True:
            time.sleep(0.05)
