"""Predictors by name, and loading a user's predictor from ``package.module:ClassName``."""

from __future__ import annotations

import importlib
import os
import sys
import inspect

from p4p_sumo.errors import InputError
from p4p_sumo.predictors.base import Prediction, PredictionInput, Predictor, PredictorContext
from p4p_sumo.predictors.constant_velocity import ConstantVelocityPredictor
from p4p_sumo.predictors.log_oracle import LogOraclePredictor
from p4p_sumo.predictors.physics import PhysicsPredictor

#: Built-in predictors by command-line name: a class, or ``"module:Class"`` for the learned ones,
#: imported when first asked for. So a run with ``cv`` never imports torch, and importing a model
#: module first (``p4p_sumo.trajectory_models.predictor``) never meets a half-built registry.
PREDICTORS: dict[str, type[Predictor] | str] = {
    ConstantVelocityPredictor.name: ConstantVelocityPredictor,
    LogOraclePredictor.name: LogOraclePredictor,
    PhysicsPredictor.name: PhysicsPredictor,
    "p4p": "p4p_sumo.predictors.p4p:P4PPredictor",
    "p4p-norelation-plus": "p4p_sumo.predictors.startup:StartUpPhysicsPredictor",
    "p4p-plus": "p4p_sumo.predictors.startup:P4PPlusPredictor",
    "tnt": "p4p_sumo.predictors.tnt:TNTPredictor",
    "densetnt": "p4p_sumo.predictors.densetnt:DenseTNTPredictor",
}


def predictor_class(name: str) -> type[Predictor]:
    """The class of a built-in predictor (importing a learned one on first use)."""
    entry = PREDICTORS[name]
    if isinstance(entry, str):
        module_name, _, class_name = entry.partition(":")
        entry = getattr(importlib.import_module(module_name), class_name)
        PREDICTORS[name] = entry
    return entry


class UnknownPredictorError(InputError):
    pass


def _instantiate(name: str, cls, options: dict) -> Predictor:
    """``cls(**options)``; an option the class does not take is the user's error, named."""
    try:
        accepted = inspect.signature(cls).parameters
    except (TypeError, ValueError):
        accepted = {}
    takes_any = any(p.kind is inspect.Parameter.VAR_KEYWORD for p in accepted.values())
    unknown = [k for k in options if k not in accepted and not takes_any]
    if unknown:
        flag = "--" + unknown[0].replace("_", "-")
        takers = {"--relation-weights": "p4p", "--relation-threshold": "p4p", "--weights": "tnt and densetnt"}
        hint = f" (it is for {takers[flag]})" if flag in takers else ""
        raise UnknownPredictorError(f"--predictor {name}: does not take {flag}{hint}")
    return cls(**options)


def _import_user_module(module_name: str):
    """Import a user's module; the working directory counts as on the path (as for
    ``python -m``), so ``p4p-sumo run --predictor my_predictors:Mine`` finds ./my_predictors.py."""
    try:
        return importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        cwd = os.getcwd()
        if cwd in sys.path or not (exc.name and module_name.startswith(exc.name)):
            raise
        sys.path.append(cwd)
        return importlib.import_module(module_name)


def load_predictor(name: str, **options) -> Predictor:
    """A predictor instance from a built-in name or ``package.module:ClassName``.

    ``options`` are keyword arguments for the predictor's constructor; ``None`` values mean
    "not given" and are dropped, so callers may pass every option they have. ``p4p`` takes
    ``relation_weights`` (a weights file; default: the shipped weights) and
    ``relation_threshold`` (P(yield) at or above which an agent is taken to yield; default 0.5).
    ``tnt`` and ``densetnt`` take ``weights`` (a weights file; default: the shipped weights),
    ``range_m`` (default None: the model predicts every agent the run's relevance rule admits;
    a distance: only agents within it of the ego, the rest are Constant Velocity fallbacks,
    counted and left out of the scores), ``device`` and ``num_threads``.
    """
    options = {k: v for k, v in options.items() if v is not None}
    if name in PREDICTORS:
        return _instantiate(name, predictor_class(name), options)
    if ":" in name:
        module_name, _, class_name = name.partition(":")
        try:
            module = _import_user_module(module_name)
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
        return _instantiate(name, cls, options)
    known = ", ".join(sorted(PREDICTORS))
    raise UnknownPredictorError(
        f"--predictor {name}: unknown predictor (known: {known}; or package.module:ClassName)"
    )


__all__ = ["PREDICTORS", "Prediction", "PredictionInput", "Predictor", "PredictorContext", "load_predictor", "predictor_class"]
