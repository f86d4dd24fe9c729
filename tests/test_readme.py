"""The README's promises that code can check: its predictor example runs as written."""

from __future__ import annotations

import re
import sys
import types

from tests.conftest import REPO_ROOT


def _python_blocks(text: str) -> list[str]:
    return re.findall(r"```python\n(.*?)```", text, flags=re.DOTALL)


def test_readme_predictor_example_runs(monkeypatch):
    readme = (REPO_ROOT / "README.md").read_text()
    block = next(b for b in _python_blocks(readme) if "class StandStill" in b)
    module = types.ModuleType("my_predictors")
    exec(compile(block, "README.md", "exec"), module.__dict__)
    monkeypatch.setitem(sys.modules, "my_predictors", module)
    from p4p_sumo.simulation.runner import run_scenario_by_id
    from p4p_sumo.simulation.options import RunOptions

    output = run_scenario_by_id(None, None, RunOptions(predictor="my_predictors:StandStill", max_steps=5))
    assert output.result.predictor == "my_predictors:StandStill" and output.result.steps == 5
    assert "p4p-sumo run --predictor my_predictors:StandStill" in readme


def test_readme_python_example_runs(capsys):
    readme = (REPO_ROOT / "README.md").read_text()
    block = next(b for b in _python_blocks(readme) if "ClosedLoop(" in b)
    namespace: dict = {}
    exec(compile(block, "README.md", "exec"), namespace)
    output = namespace["output"]
    assert output.result.steps == 20 and output.result.predictor == "p4p-norelation"
    assert [e.step for e in output.step_log][-1] == 30
    printed = capsys.readouterr().out.split()
    assert float(printed[0]) == output.result.progress_m


def test_readme_names_the_two_commands():
    readme = (REPO_ROOT / "README.md").read_text()
    ci = (REPO_ROOT / ".ci" / "run").read_text()
    assert "pip install torch==2.13.0 && pip install -e . && p4p-sumo run" in readme
    assert "pip install torch==2.13.0 && pip install -e '.[test]' && python -m pytest -q" in readme
    for step in ("pip install torch==2.13.0", "pip install -e '.[test]'", "python -m pytest -q"):
        assert step in ci
