"""Bad input cannot hurt (issue 17): a corpus of malformed inputs built from the real WOMD sample,
the generator's bundled scenarios and the test builders, run through ``scenarios``, ``convert``,
``run`` and ``compare``.

Every case must end with exit code 2, exactly one line on stderr that names the problem, no
traceback, and no file written outside the command's output folder or the cache. Each case runs
in a sandbox nested a few folders deep inside ``tmp_path`` so that an id such as ``../../../x``
would land inside ``tmp_path`` (where the test sees it) rather than somewhere unseen.
"""

from __future__ import annotations

import gzip
import re
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest

from p4p_sumo.cli import main
from p4p_sumo.converters.tfrecord import iter_records, write_records
from tests.womd_builders import make_scenario_proto

BUNDLED = Path(__file__).resolve().parent.parent / "networks" / "scenarios" / "synth-2024.tfrecord-00000-of-00001"


@dataclass
class Sandbox:
    root: Path  # tmp_path: everything the command may touch lies below it
    data: Path  # inputs, written before the command runs
    out: Path  # the command's --out
    cache: Path  # $P4P_SUMO_CACHE

    def record(self, name: str, proto) -> Path:
        """One-record TFRecord file of a builder proto."""
        path = self.data / f"{name}.tfrecord"
        write_records(path, [proto.SerializeToString()])
        return path

    def files(self) -> set[Path]:
        return {p for p in self.root.rglob("*") if p.is_file()}


@pytest.fixture
def sandbox(tmp_path, monkeypatch) -> Sandbox:
    deep = tmp_path / "a" / "b" / "c"
    box = Sandbox(tmp_path, deep / "data", deep / "out", deep / "cache")
    box.data.mkdir(parents=True)
    (deep / "cwd").mkdir()
    monkeypatch.chdir(deep / "cwd")
    monkeypatch.setenv("P4P_SUMO_CACHE", str(box.cache))
    monkeypatch.delenv("P4P_SUMO_DATA", raising=False)
    return box


def assert_named_failure(box: Sandbox, argv: list[str], capsys, *expected: str) -> str:
    """Run the CLI in-process; assert exit code 2, one stderr line holding every ``expected``
    text, no traceback, and nothing new outside ``box.out`` and ``box.cache``."""
    before = box.files()
    capsys.readouterr()
    try:
        rc = main(argv)
    except SystemExit as exc:  # argparse errors
        rc = exc.code
    captured = capsys.readouterr()
    err = captured.err
    lines = [line for line in err.splitlines() if line.strip() and "━" not in line]
    assert rc == 2, f"exit code {rc}; stderr: {err}"
    assert "Traceback" not in err + captured.out
    assert len(lines) == 1, f"expected one line, got: {err!r}"
    for text in expected:
        assert text in lines[0], f"{text!r} not in {lines[0]!r}"
    new = box.files() - before
    outside = sorted(p for p in new if box.out not in p.parents and box.cache not in p.parents)
    assert not outside, f"files written outside --out and the cache: {outside}"
    return lines[0]


# --------------------------------------------------------------------------------------------
# 1. A record's scenario_id never becomes a path outside its folder
# --------------------------------------------------------------------------------------------

UNSAFE_IDS = {
    "traversal": "../../../x",
    "absolute": None,  # filled in per test: an absolute path inside the sandbox
    "unicode": "sc\u00e9nario\u00b7\u4e00",
    "space": "637f20ca fde22ff8",
    "empty-looking": ".",
}


def _unsafe_id(name: str, box: Sandbox) -> str:
    return str(box.root / "abs-target") if name == "absolute" else UNSAFE_IDS[name]


@pytest.mark.parametrize("name", sorted(UNSAFE_IDS))
def test_convert_refuses_an_unsafe_scenario_id(name, sandbox, capsys):
    sid = _unsafe_id(name, sandbox)
    data = sandbox.record(name, make_scenario_proto(scenario_id=sid))
    argv = ["convert", "--data", str(data), "--out", str(sandbox.out)]
    assert_named_failure(sandbox, argv + ["--scenario", sid], capsys, "is not a safe file name", str(data), "offset 0")
    assert_named_failure(sandbox, argv + ["--all"], capsys, "corrupt_record", str(data))


@pytest.mark.parametrize("name", sorted(UNSAFE_IDS))
def test_run_refuses_an_unsafe_scenario_id(name, sandbox, capsys):
    sid = _unsafe_id(name, sandbox)
    data = sandbox.record(name, make_scenario_proto(scenario_id=sid))
    for argv in (["run", "--data", str(data), "--max-steps", "2"],
                 ["run", "--data", str(data), "--scenario", sid, "--max-steps", "2"]):
        assert_named_failure(sandbox, argv, capsys, "is not a safe file name", str(data))


def test_network_files_refuse_an_unsafe_id_built_in_python(tmp_path):
    """Defence in depth: a Scenario made in Python (not decoded) cannot name a folder outside."""
    from p4p_sumo.converters.convert import network_files
    from p4p_sumo.errors import InputError

    for sid in ("../x", str(tmp_path), "a/b", "", "a b"):
        with pytest.raises(InputError, match="not a safe file name"):
            network_files(sid, tmp_path)
    assert network_files("637f20cafde22ff8", tmp_path).folder == tmp_path / "637f20cafde22ff8"


def test_womd_and_generated_ids_are_accepted(womd_sample_path):
    from p4p_sumo.scenario import scenario_id_problem

    ids = [make_scenario_proto().scenario_id]
    from p4p_sumo.converters.scenario_index import summarize_record

    for path in (womd_sample_path, BUNDLED):
        ids += [summarize_record(r.data, str(path), r.offset).scenario_id for r in iter_records(path)]
    assert len(ids) >= 15
    assert all(scenario_id_problem(i) is None for i in ids)


# --------------------------------------------------------------------------------------------
# 2. A predictor's output is checked at the boundary, every step
# --------------------------------------------------------------------------------------------

BROKEN_PREDICTORS = {  # tests/crashing_predictor.py class -> the field and problem named
    "NaNSamplesPredictor": "samples: must be finite",
    "WrongShapePredictor": "samples: shape (",
    "UnnormalisedPredictor": "probabilities: each agent's row must sum to 1",
    "NegativeProbabilityPredictor": "probabilities: must lie in [0, 1]",
    "YieldOutOfRangePredictor": "yield_probability: must lie in [0, 1]",
    "EgoPredictedPredictor": "agent_ids: holds the ego",
    "DuplicateIdsPredictor": "agent_ids: agent",
    "UnknownIdPredictor": "agent_ids: 987654321 is not an agent valid",
    "NotAPredictionPredictor": "return value: must be a Prediction, got dict",
}


@pytest.mark.parametrize("cls", sorted(BROKEN_PREDICTORS))
def test_run_names_the_predictor_and_the_broken_field(cls, sandbox, capsys):
    name = f"tests.crashing_predictor:{cls}"
    out = sandbox.out / "run"
    assert_named_failure(sandbox, ["run", "--predictor", name, "--max-steps", "2", "--out", str(out)], capsys,
                         f"predictor {name} at step 10", BROKEN_PREDICTORS[cls])
    assert not out.exists()  # nothing half-written


def test_run_ends_a_predictor_that_never_returns(sandbox, capsys):
    name = "tests.crashing_predictor:NeverReturnsPredictor"
    assert_named_failure(sandbox, ["run", "--predictor", name, "--predictor-timeout", "0.3", "--max-steps", "2"],
                         capsys, f"predictor {name} at step 10: no prediction after 0.3 s")


def test_compare_records_a_broken_prediction_and_a_hang_as_failed_rows(sandbox, capsys):
    import json

    broken = "tests.crashing_predictor:UnknownIdPredictor"
    hang = "tests.crashing_predictor:NeverReturnsPredictor"
    rc = main(["compare", "--predictors", f"cv,{broken},{hang}", "--limit", "1", "--max-steps", "2", "--workers", "1",
               "--predictor-timeout", "0.3", "--bootstrap", "10", "--no-progress", "--out", str(sandbox.out)])
    assert rc == 0
    rows = {r["predictor"]: r for r in map(json.loads, (sandbox.out / "results.jsonl").read_text().splitlines())}
    assert rows["cv"]["status"] == "ok"
    assert rows[broken]["status"] == "failed"
    assert f"predictor {broken} at step 10: agent_ids: 987654321 is not an agent valid" in rows[broken]["reason"]
    assert rows[hang]["status"] == "failed" and "no prediction after 0.3 s" in rows[hang]["reason"]


def test_prediction_validate_accepts_the_contract_and_names_each_breach():
    import dataclasses

    import numpy as np

    from p4p_sumo.predictors.base import Prediction, PredictionError, PredictionInput
    from p4p_sumo.trajectory import HISTORY_STEPS, HORIZON_STEPS, NUM_SAMPLES, TRAJ_DIM

    a = 4
    valid = np.ones((a, HISTORY_STEPS), dtype=bool)
    valid[3, -1] = False  # agent 103 is not valid now
    obs = PredictionInput(10, np.arange(100, 100 + a), np.ones(a, dtype=np.int8),
                          np.zeros((a, HISTORY_STEPS, 9)), valid, ego_index=0)
    good = Prediction(np.array([101, 102]), np.zeros((2, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM)),
                      np.full((2, NUM_SAMPLES), 1 / NUM_SAMPLES), np.array([np.nan, 0.3]))
    good.validate(obs)
    Prediction.empty().validate(obs)
    for changes, text in (
        ({"agent_ids": np.array([101, 103])}, "103 is not an agent valid at step 10"),
        ({"agent_ids": np.array([101.0, 102.0])}, "agent_ids: must be a 1-D integer array"),
        ({"samples": np.full((2, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM), np.inf)}, "samples: must be finite"),
        ({"probabilities": np.full((2, NUM_SAMPLES), np.nan)}, "probabilities: must be finite"),
        ({"probabilities": [[1.0] * 6] * 2}, "probabilities: must be a numpy array, got list"),
        ({"yield_probability": np.array([0.2, -0.1])}, "yield_probability: must lie in [0, 1]"),
        ({"yield_probability": np.array([0.2, np.inf])}, "yield_probability: must lie in [0, 1]"),
        ({"yield_threshold": float("nan")}, "yield_threshold"),
        ({"declared_conflicts": np.zeros((2, 3), dtype=bool)}, "declared_conflicts"),
    ):
        with pytest.raises(PredictionError, match=re.escape(text)):
            dataclasses.replace(good, **changes).validate(obs)
