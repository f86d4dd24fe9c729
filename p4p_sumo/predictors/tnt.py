"""``tnt``: TNT (Zhao et al. 2020) on the VectorNet encoder, shipped weights by default.

The model is ``p4p_sumo.trajectory_models.tnt``; the run-time logic (agent-centric scenes of
every agent within 50 m of the ego, one batch per step) is
``p4p_sumo.trajectory_models.predictor``. Options: ``weights``, ``range_m``, ``device``,
``num_threads``. See ``docs/trajectory_predictors.md``.
"""

from __future__ import annotations

from p4p_sumo.trajectory_models.predictor import LearnedTrajectoryPredictor


class TNTPredictor(LearnedTrajectoryPredictor):
    name = "tnt"
