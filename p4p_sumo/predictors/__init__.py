"""Predictors by name, and loading a user's predictor from ``package.module:ClassName``."""

from __future__ import annotations

import importlib

from converters.errors import InputError
from p4p_sumo.predictors.base import Prediction, PredictionInput, Predictor, PredictorContext
from p4p_sumo.predictors.constant_velocity import ConstantVelocityPredictor
from p4p_sumo.predictors.log_oracle import LogOraclePredictor
from p4p_sumo.predictors.physics import PhysicsPredictor

#: Built-in predictors by command-line name.
PREDICTORS: dict[str, type[Predictor]] = {
    ConstantVelocityPredictor.name: ConstantVelocityPredictor,
    LogOraclePredictor.name: LogOraclePredictor,
    PhysicsPredictor.name: PhysicsPredictor,
}


class UnknownPredictorError(InputError):
    pass


def load_predictor(name: str) -> Predictor:
    """A predictor instance from a built-in name or ``package.module:ClassName``."""
    if name in PREDICTORS:
        return PREDICTORS[name]()
    if ":" in name:
        module_name, _, class_name = name.partition(":")
        try:
            module = importlib.import_module(module_name)
        except ImportError as exc:
            raise UnknownPredictorError(f"--predictor {name}: cannot import {module_name} ({exc})") from None
        cls = getattr(module, class_name, None)
        if cls is None:
            raise UnknownPredictorError(f"--predictor {name}: {module_name} has no {class_name}")
        if not callable(getattr(cls, "compute_predicted_trajectories", None)):
            raise UnknownPredictorError(
                f"--predictor {name}: {class_name} does not follow the predictor protocol "
                "(no compute_predicted_trajectories)"
            )
        return cls()
    known = ", ".join(sorted(PREDICTORS))
    raise UnknownPredictorError(
        f"--predictor {name}: unknown predictor (known: {known}; or package.module:ClassName)"
    )


__all__ = ["PREDICTORS", "Prediction", "PredictionInput", "Predictor", "PredictorContext", "load_predictor"]
