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
import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest

from p4p_sumo.cli import main
from p4p_sumo.converters.tfrecord import iter_records, write_records
from tests.womd_builders import make_scenario_proto, make_tf_example_bytes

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
    rc = main(argv)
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


# --------------------------------------------------------------------------------------------
# 3-4. The corpus: damaged files, damaged records, damaged maps, bad option values
# --------------------------------------------------------------------------------------------
# Each builder writes one data file into the sandbox and returns it. The sample and the bundled
# (generated) records are damaged as bytes or as protos; the builders' straight road is used
# where a small scenario is enough.


def _sample_bytes(womd_sample_path) -> bytes:
    return next(iter_records(womd_sample_path)).data


def _sample_proto(womd_sample_path):
    from p4p_sumo.converters.proto import womd_scenario_pb2 as pb

    return pb.Scenario.FromString(_sample_bytes(womd_sample_path))


def _bundled_proto(index: int = 0):
    from p4p_sumo.converters.proto import womd_scenario_pb2 as pb

    return pb.Scenario.FromString(list(iter_records(BUNDLED))[index].data)


def _write_bytes(box: Sandbox, name: str, data: bytes) -> Path:
    path = box.data / f"{name}.tfrecord"
    path.write_bytes(data)
    return path


def _framed(box: Sandbox, name: str, payload: bytes) -> Path:
    path = box.data / f"{name}.tfrecord"
    write_records(path, [payload])
    return path


def _damaged(box, name, proto, damage: Callable) -> Path:
    damage(proto)
    return box.record(name, proto)


def _first_lane(proto):
    return next(f.lane for f in proto.map_features if f.WhichOneof("feature_data") == "lane")


def _set_point(points, index, x=None, y=None):
    if x is not None:
        points[index].x = x
    if y is not None:
        points[index].y = y


def _one_point_lanes(proto):
    for f in proto.map_features:
        if f.WhichOneof("feature_data") == "lane":
            del f.lane.polyline[1:]


def _clear_lanes(proto):
    keep = [f for f in proto.map_features if f.WhichOneof("feature_data") != "lane"]
    del proto.map_features[:]
    proto.map_features.extend(keep)


def _duplicate_track_ids(proto):
    proto.tracks[1].id = proto.tracks[0].id


#: Files whose framing or protobuf is broken: every reading command must name file and offset.
#: name -> (builder(box, sample_path) -> data file, text the error line must hold)
FRAMING_CASES: dict[str, tuple[Callable, str]] = {}


def framing_case(expected: str):
    def register(builder):
        FRAMING_CASES[builder.__name__.removeprefix("file_").replace("_", "-")] = (builder, expected)
        return builder
    return register


def _sample_file_bytes(box: Sandbox, sample) -> bytes:
    full = box.data / "sample-copy.bin"  # not *.tfrecord*: never read as data itself
    write_records(full, [_sample_bytes(sample)])
    return full.read_bytes()


@framing_case("holds no scenarios")
def file_empty(box, sample):
    return _write_bytes(box, "empty", b"")


@framing_case("record at byte offset 0: gzip stream cut short")
def file_gzip_cut_in_first_record(box, sample):
    return _write_bytes(box, "cut", BUNDLED.read_bytes()[:40_000])


@framing_case("record at byte offset 0: gzip stream cut short or corrupt")
def file_gzip_garbage_inside(box, sample):
    data = gzip.compress(_sample_file_bytes(box, sample))
    return _write_bytes(box, "garbled", data[:200] + bytes(64) + data[264:])


@framing_case("record at byte offset 0: truncated record")
def file_truncated_record(box, sample):
    data = _sample_file_bytes(box, sample)
    return _write_bytes(box, "trunc", data[: len(data) // 2])


@framing_case("record at byte offset 0")
def file_random_bytes(box, sample):
    return _write_bytes(box, "random", bytes(range(256)) * 8)


@framing_case("record at byte offset 0: data CRC mismatch")
def file_data_crc(box, sample):
    data = _sample_file_bytes(box, sample)
    return _write_bytes(box, "crc", data[:100] + bytes([data[100] ^ 0xFF]) + data[101:])


@framing_case("tf.Example record")
def file_tf_example(box, sample):
    return _framed(box, "tfex", make_tf_example_bytes())


@framing_case("not a WOMD Scenario record")
def file_not_a_scenario(box, sample):
    return _framed(box, "junk", b"\xff\xff\xff\xff garbage")


@framing_case("no scenario_id")
def file_no_scenario_id(box, sample):
    return _damaged(box, "noid", _sample_proto(sample), lambda p: p.ClearField("scenario_id"))


@framing_case("is not a safe file name")
def file_traversal_id(box, sample):
    return _damaged(box, "trav", _sample_proto(sample), lambda p: setattr(p, "scenario_id", "../../../x"))


#: Records that frame and parse but whose content is unusable: `convert` and `run` name them.
CONTENT_CASES = {
    "duplicate-track-ids": (lambda p: _duplicate_track_ids(p), "is used by 2 tracks"),
    "sdc-index-out-of-range": (lambda p: setattr(p, "sdc_track_index", len(p.tracks) + 5), "sdc_track_index"),
    "current-time-out-of-range": (lambda p: setattr(p, "current_time_index", 500), "current_time_index 500 out of range"),
    "negative-current-time": (lambda p: setattr(p, "current_time_index", -1), "current_time_index -1 out of range"),
    "tracks-to-predict-out-of-range": (lambda p: p.tracks_to_predict.add(track_index=9999), "tracks_to_predict"),
    "no-tracks": (lambda p: p.ClearField("tracks"), "sdc_track_index"),
    "no-lanes": (_clear_lanes, "the map has no usable lanes"),
    "one-point-lanes": (_one_point_lanes, "the map has no usable lanes"),
    "nan-lane-coordinate": (lambda p: _set_point(_first_lane(p).polyline, 3, x=math.nan), "polyline point 3 is not finite"),
    "inf-lane-coordinate": (lambda p: _set_point(_first_lane(p).polyline, 0, y=math.inf), "polyline point 0 is not finite"),
}

#: Scenarios damaged as protos, each from the real sample and from a generated (bundled) one.
CONTENT_SOURCES = {"womd": _sample_proto, "generated": lambda sample: _bundled_proto(2)}


@pytest.mark.parametrize("case", sorted(FRAMING_CASES))
def test_every_reading_command_names_a_broken_file(case, sandbox, womd_sample_path, capsys):
    builder, expected = FRAMING_CASES[case]
    data = str(builder(sandbox, womd_sample_path))
    out = str(sandbox.out)
    for argv in (["scenarios", "--data", data],
                 ["convert", "--data", data, "--all", "--out", out],
                 ["convert", "--data", data, "--scenario", "637f20cafde22ff8", "--out", out],
                 ["run", "--data", data, "--max-steps", "2", "--out", out],
                 ["compare", "--data", data, "--predictors", "cv", "--max-steps", "2", "--out", out, "--no-progress"]):
        assert_named_failure(sandbox, argv, capsys, expected)


@pytest.mark.parametrize("source", sorted(CONTENT_SOURCES))
@pytest.mark.parametrize("case", sorted(CONTENT_CASES))
def test_convert_and_run_name_an_unusable_scenario(case, source, sandbox, womd_sample_path, capsys):
    damage, expected = CONTENT_CASES[case]
    proto = CONTENT_SOURCES[source](womd_sample_path)
    sid = proto.scenario_id
    data = str(_damaged(sandbox, case, proto, damage))
    for argv in (["convert", "--data", data, "--scenario", sid, "--out", str(sandbox.out)],
                 ["run", "--data", data, "--scenario", sid, "--max-steps", "2", "--out", str(sandbox.out / "run")]):
        assert_named_failure(sandbox, argv, capsys, expected)


def test_convert_all_counts_unreadable_records_as_failures(sandbox, capsys):
    """A gzip file cut in half (a download that stopped): its whole records convert, the cut one
    is a failure naming file and offset, and the exit code (1: some failed) says so."""
    import json

    data = _write_bytes(sandbox, "half", BUNDLED.read_bytes()[: BUNDLED.stat().st_size // 2])
    rc = main(["convert", "--data", str(data), "--all", "--out", str(sandbox.out), "--json"])
    assert rc == 1
    summary = json.loads(capsys.readouterr().out)
    assert summary["converted"] == 8 and summary["failed"] == 1
    (failure,) = json.loads((sandbox.out / "convert_failures.json").read_text())
    assert failure["reason"] == "corrupt_record" and failure["file"] == str(data)
    assert f"record at byte offset {failure['offset']}: gzip stream cut short" in failure["message"]


#: Option values that must be refused before any work (argparse or the command's own checks).
OPTION_CASES = {
    "run-seed-negative": (["run", "--seed", "-1"], "argument --seed: -1 must be 0 or more"),
    "run-max-steps-zero": (["run", "--max-steps", "0"], "argument --max-steps: 0 must be at least 1"),
    "run-max-steps-text": (["run", "--max-steps", "ten"], "argument --max-steps: 'ten' is not an integer"),
    "run-predictor-timeout-negative": (["run", "--predictor-timeout", "-2"], "argument --predictor-timeout: -2 must be positive"),
    "run-relation-threshold-high": (["run", "--predictor", "p4p", "--relation-threshold", "1.5"],
                                    "argument --relation-threshold: 1.5 must lie in [0, 1]"),
    "run-unknown-predictor": (["run", "--predictor", "nope"], "--predictor nope"),
    "run-unknown-agents": (["run", "--agents", "nobody"], "--agents nobody"),
    "run-unknown-scenario": (["run", "--scenario", "0123456789abcdef"], "unknown scenario id '0123456789abcdef'"),
    "run-unknown-ego": (["run", "--ego", "999999", "--max-steps", "2"], "999999"),
    "run-out-is-a-file": (["run", "--out", "{file}"], "is a file, not a folder"),
    "run-fcd-is-a-folder": (["run", "--fcd", "{out}"], "is a folder, not a file"),
    "convert-out-is-a-file": (["convert", "--all", "--out", "{file}"], "is a file, not a folder"),
    "compare-out-is-a-file": (["compare", "--predictors", "cv", "--out", "{file}"], "is a file, not a folder"),
    "compare-seeds-zero": (["compare", "--predictors", "cv", "--seeds", "0", "--out", "{out}"], "argument --seeds: 0"),
    "compare-workers-negative": (["compare", "--predictors", "cv", "--workers", "-1", "--out", "{out}"], "argument --workers"),
    "compare-timeout-nan": (["compare", "--predictors", "cv", "--timeout", "nan", "--out", "{out}"], "argument --timeout"),
    "compare-limit-zero": (["compare", "--predictors", "cv", "--limit", "0", "--out", "{out}"], "argument --limit"),
    "synth-count-zero": (["synth", "--count", "0", "--out", "{out}"], "argument --count: 0 must be at least 1"),
}


@pytest.mark.parametrize("case", sorted(OPTION_CASES))
def test_bad_option_values_are_one_line(case, sandbox, capsys):
    argv, expected = OPTION_CASES[case]
    a_file = sandbox.data / "a-file"
    a_file.write_text("not a folder\n")
    sandbox.out.mkdir()
    argv = [a.format(file=a_file, out=sandbox.out) for a in argv]
    assert_named_failure(sandbox, argv, capsys, expected)


def test_a_truncated_cached_network_is_rebuilt(sandbox, womd_sample_path, capsys):
    argv = ["run", "--data", str(womd_sample_path), "--max-steps", "2", "--json"]
    assert main(argv) == 0
    (net,) = (sandbox.cache / "networks").glob("*/*.net.xml")
    whole = net.read_bytes()
    net.write_bytes(whole[: len(whole) // 2])
    capsys.readouterr()
    assert main(argv) == 0
    assert net.read_bytes() == whole  # rebuilt, byte-identical (the converter is deterministic)


def test_a_stale_bundled_network_is_named_and_left_alone(sandbox, capsys, monkeypatch):
    """A bundled network whose report.json no longer matches is not used and not rewritten in
    the checkout: the scenario converts into the cache, with one note naming the folder."""
    import shutil

    import p4p_sumo.simulation.runner as runner

    networks = sandbox.root / "networks"
    shutil.copytree(runner.NETWORKS_DIR / "f3cda31ca3a51e32", networks / "f3cda31ca3a51e32")
    report = networks / "f3cda31ca3a51e32" / "report.json"
    report.write_text(report.read_text().replace('"converter_version": "', '"converter_version": "0.0-old-'))
    before = {p: p.read_bytes() for p in networks.rglob("*") if p.is_file()}
    monkeypatch.setattr(runner, "NETWORKS_DIR", networks)
    assert main(["run", "--scenario", "f3cda31ca3a51e32", "--max-steps", "2", "--json"]) == 0
    err = capsys.readouterr().err
    assert f"{networks / 'f3cda31ca3a51e32'} is not used: it does not match the scenario" in err
    assert before == {p: p.read_bytes() for p in networks.rglob("*") if p.is_file()}
    assert (sandbox.cache / "networks" / "f3cda31ca3a51e32" / "f3cda31ca3a51e32.net.xml").is_file()


def test_a_closed_pipe_is_not_a_traceback(sandbox):
    """`p4p-sumo scenarios --json | head`: the reader leaves early; no BrokenPipeError."""
    import subprocess
    import sys

    with subprocess.Popen([sys.executable, "-m", "p4p_sumo.cli", "scenarios", "--json"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE) as proc:
        proc.stdout.close()  # before the command writes a byte
        err = proc.stderr.read().decode()
        rc = proc.wait()
    assert rc == 0 and "Traceback" not in err and "BrokenPipe" not in err, err


def test_the_corpus_has_at_least_40_malformed_inputs():
    assert len(FRAMING_CASES) + len(CONTENT_CASES) * len(CONTENT_SOURCES) + len(UNSAFE_IDS) + \
        len(BROKEN_PREDICTORS) + len(OPTION_CASES) >= 40
