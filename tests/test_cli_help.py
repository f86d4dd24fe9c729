"""`--help` lists the values of the choice options, and those lists are the registries'."""

from __future__ import annotations

import pytest

from p4p_sumo.agents import AGENT_POLICIES
from p4p_sumo.cli import main
from p4p_sumo.commands.run import AGENT_POLICY_NAMES, PREDICTOR_NAMES
from p4p_sumo.planner.config import PRESETS
from p4p_sumo.predictors import PREDICTORS


def test_the_listed_names_are_the_registered_ones():
    assert set(PREDICTOR_NAMES) == set(PREDICTORS)
    assert set(AGENT_POLICY_NAMES) == set(AGENT_POLICIES)


@pytest.mark.parametrize("command", ["run", "bench", "render", "compare"])
def test_help_lists_predictors_policies_and_presets(command, capsys):
    assert main([command, "--help"]) == 0
    text = " ".join(capsys.readouterr().out.split())
    for name in (*AGENT_POLICY_NAMES, *PRESETS):
        assert name in text
    for name in PREDICTOR_NAMES:
        assert name in text
