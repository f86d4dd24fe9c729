"""Format detection by content and ``synth --format``: the same generated scenarios in all three
formats, each recognised without trusting file names."""

from __future__ import annotations

import gzip
import json
import shutil

import numpy as np
import pytest

from p4p_sumo.cli import main
from p4p_sumo.converters.convert import scenario_hash
from p4p_sumo.converters.input_formats import UnknownFormatError, detect_format, iter_scenarios_any
from p4p_sumo.converters.womd_reader import iter_scenarios


@pytest.fixture(scope="module")
def three_formats(tmp_path_factory):
    """One generated scenario written by `synth` in each format, files renamed to hide the kind."""
    base = tmp_path_factory.mktemp("formats")
    for fmt in ("scenario", "tf_example", "scenarionet"):
        assert main(["synth", "--out", str(base / fmt), "--count", "1", "--seed", "3", "--kinds", "priority3",
                     "--workers", "1", "--format", fmt]) == 0
    plain = base / "plain"
    plain.mkdir()
    shutil.copy(next((base / "scenario").glob("*.tfrecord*")), plain / "a.bin")
    shutil.copy(next((base / "tf_example").glob("*.tfrecord*")), plain / "b.bin")
    shutil.copy(next((base / "scenarionet").glob("sd_*.pkl")), plain / "c.bin")
    (plain / "d.bin.gz").write_bytes(gzip.compress((plain / "b.bin").read_bytes()))
    return base


def test_detect_format_by_content(three_formats):
    plain = three_formats / "plain"
    assert detect_format(plain / "a.bin") == "scenario"
    assert detect_format(plain / "b.bin") == "tf_example"
    assert detect_format(plain / "c.bin") == "scenarionet"
    assert detect_format(plain / "d.bin.gz") == "tf_example"
    assert detect_format(three_formats / "scenarionet") == "scenarionet"
    assert detect_format(three_formats / "scenarionet" / "dataset_summary.pkl") == "scenarionet"


def test_synth_formats_hold_the_same_scenario(three_formats):
    plain = three_formats / "plain"
    (original,) = list(iter_scenarios(plain / "a.bin"))
    (from_sn,) = list(iter_scenarios_any(three_formats / "scenarionet"))
    (from_tfx,) = list(iter_scenarios_any(plain / "b.bin"))
    assert scenario_hash(from_sn) == scenario_hash(original)
    assert from_tfx.scenario_id == original.scenario_id and from_tfx.provenance.format == "tf_example"
    np.testing.assert_allclose(from_tfx.tracks.states, original.tracks.states, atol=1e-3, rtol=1e-6)


def test_default_synth_output_is_unchanged(three_formats, tmp_path):
    assert main(["synth", "--out", str(tmp_path), "--count", "1", "--seed", "3", "--kinds", "priority3",
                 "--workers", "1"]) == 0
    (ours,) = tmp_path.glob("*.tfrecord*")
    (theirs,) = (three_formats / "scenario").glob("*.tfrecord*")
    assert ours.name == theirs.name and ours.read_bytes() == theirs.read_bytes()


def test_unknown_content_is_one_line(tmp_path):
    junk = tmp_path / "notes.txt"
    junk.write_text("hello, this is not a scenario file at all\n")
    with pytest.raises(UnknownFormatError) as info:
        detect_format(junk)
    assert "\n" not in str(info.value) and str(junk) in str(info.value)
    with pytest.raises(UnknownFormatError, match="dataset_summary"):
        detect_format(tmp_path)


def test_every_command_reads_every_format(three_formats, capsys):
    """`--data` takes any of the three; `scenarios --json` says which; `run` gives the same
    result (timings and source aside) from a Scenario record and from its ScenarioNet copy."""
    results = {}
    for fmt in ("scenario", "tf_example", "scenarionet"):
        assert main(["scenarios", "--data", str(three_formats / fmt), "--json"]) == 0
        (row,) = json.loads(capsys.readouterr().out)
        assert row["format"] == fmt
        assert main(["run", "--data", str(three_formats / fmt), "--scenario", row["scenario_id"], "--predictor", "cv",
                     "--agents", "log", "--max-steps", "5", "--json"]) == 0
        result = json.loads(capsys.readouterr().out)
        for key in ("ms_per_step", "data_source"):
            result.pop(key)
        results[fmt] = result
    assert results["scenario"] == results["scenarionet"]
    assert results["tf_example"]["steps"] == 5
    # The database's summary file names the whole database.
    assert main(["scenarios", "--data", str(three_formats / "scenarionet" / "dataset_summary.pkl"), "--json"]) == 0
    assert [r["format"] for r in json.loads(capsys.readouterr().out)] == ["scenarionet"]
