"""The cached scenario index, data-path resolution and the `scenarios` command."""

from __future__ import annotations

import json
import multiprocessing
import os
import sqlite3

import pytest

from p4p_sumo.converters import dataset
from p4p_sumo.converters.dataset import DataError, find_entry, load_scenario, resolve_data_paths
from p4p_sumo.converters.scenario_index import ScenarioIndex
from p4p_sumo.converters.tfrecord import RecordError, write_records
from p4p_sumo.cli import main
from tests.womd_builders import make_scenario_proto, make_tf_example_bytes


def _write(path, ids):
    return write_records(path, [make_scenario_proto(scenario_id=i).SerializeToString() for i in ids])


def test_resolve_files_dirs_and_globs(tmp_path):
    _write(tmp_path / "a.tfrecord", ["a1"])
    (tmp_path / "sub").mkdir()
    _write(tmp_path / "sub" / "b.tfrecord-00000-of-00001", ["b1"])
    (tmp_path / "notes.txt").write_text("not data")
    assert [p.name for p in resolve_data_paths([str(tmp_path)])] == ["a.tfrecord", "b.tfrecord-00000-of-00001"]
    assert [p.name for p in resolve_data_paths([str(tmp_path / "*.tfrecord")])] == ["a.tfrecord"]
    with pytest.raises(DataError, match="no such file"):
        resolve_data_paths([str(tmp_path / "missing")])
    with pytest.raises(DataError, match="no file matches"):
        resolve_data_paths([str(tmp_path / "*.nothing")])


def test_env_var_is_the_default(tmp_path, monkeypatch):
    _write(tmp_path / "a.tfrecord", ["envscen"])
    monkeypatch.setenv(dataset.DATA_ENV_VAR, str(tmp_path))
    assert load_scenario(None, "envscen").scenario_id == "envscen"


def test_lookup_and_closest_ids(tmp_path):
    offsets = _write(tmp_path / "a.tfrecord", ["alpha01", "alpha02", "beta01"])
    entry = find_entry([str(tmp_path)], "alpha02")
    assert entry.offset == offsets[1] and entry.file.endswith("a.tfrecord")
    with pytest.raises(DataError) as info:
        find_entry([str(tmp_path)], "alpha03")
    assert "alpha03" in str(info.value) and "alpha01" in str(info.value)


def test_index_is_invalidated_when_a_file_changes(tmp_path):
    path = tmp_path / "a.tfrecord"
    _write(path, ["old1"])
    index = ScenarioIndex(tmp_path / "cache")
    assert [e.scenario_id for e in index.entries([path])] == ["old1"]
    _write(path, ["new1", "new2"])
    os.utime(path, ns=(1, 1))  # a different mtime even on coarse clocks
    assert [e.scenario_id for e in index.entries([path])] == ["new1", "new2"]


def _open_index_together(cache_dir, record_path, barrier, answers):
    barrier.wait()  # every process opens the fresh cache at the same moment
    try:
        answers.put([e.scenario_id for e in ScenarioIndex(cache_dir).entries([record_path])])
    except Exception as exc:  # reported to the test, which fails on it
        answers.put(repr(exc))


def test_processes_opening_a_fresh_index_together(tmp_path):
    """``compare`` workers or runs started together on a new machine all create the index at
    once; before the creation took the write lock, 20 of 20 tries of 6 processes had one fail
    with "table files already exists"."""
    path = tmp_path / "a.tfrecord"
    _write(path, ["s1", "s2"])
    ctx = multiprocessing.get_context("fork")
    for attempt in range(3):
        cache = tmp_path / f"cache{attempt}"
        barrier, answers = ctx.Barrier(6), ctx.Queue()
        workers = [ctx.Process(target=_open_index_together, args=(cache, path, barrier, answers)) for _ in range(6)]
        for w in workers:
            w.start()
        got = [answers.get(timeout=60) for _ in workers]
        for w in workers:
            w.join()
        assert got == [["s1", "s2"]] * 6


def test_an_index_of_an_older_schema_is_rebuilt(tmp_path):
    path = tmp_path / "a.tfrecord"
    _write(path, ["s1"])
    cache = tmp_path / "cache"
    cache.mkdir()
    con = sqlite3.connect(cache / "scenario-index.sqlite")
    con.execute("CREATE TABLE files (path TEXT PRIMARY KEY, size INTEGER, mtime_ns INTEGER, errors TEXT)")
    con.execute("CREATE TABLE scenarios (path TEXT, offset INTEGER, scenario_id TEXT)")  # no format column
    con.execute("INSERT INTO files VALUES (?, ?, ?, '')", (str(path), path.stat().st_size, path.stat().st_mtime_ns))
    con.execute("PRAGMA user_version=1")
    con.commit()
    con.close()
    assert [e.scenario_id for e in ScenarioIndex(cache).entries([path])] == ["s1"]


def test_lookup_does_not_decode_once_indexed(tmp_path, monkeypatch):
    path = tmp_path / "a.tfrecord"
    _write(path, ["x1", "x2"])
    index = ScenarioIndex(tmp_path / "cache")
    index.entries([path])

    def fail(*args, **kwargs):
        raise AssertionError("the index re-read a record it had already indexed")

    monkeypatch.setattr("p4p_sumo.converters.scenario_index.index_file", fail)
    assert index.lookup([path], "x2").scenario_id == "x2"


def test_bad_record_in_index(tmp_path):
    path = tmp_path / "m.tfrecord"
    good = make_scenario_proto(scenario_id="good1").SerializeToString()
    write_records(path, [good, make_tf_example_bytes()])
    index = ScenarioIndex(tmp_path / "cache")
    with pytest.raises(RecordError, match="tf.Example"):
        index.entries([path])
    assert [e.scenario_id for e in index.entries([path], skip_bad=True)] == ["good1"]
    # The problem found by the tolerant run is remembered, not silently forgotten.
    with pytest.raises(RecordError, match="tf.Example"):
        index.entries([path])


def test_scenarios_json_on_sample(womd_sample_path, capsys):
    assert main(["scenarios", "--data", str(womd_sample_path.parent), "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert rows == [
        {
            "scenario_id": "637f20cafde22ff8",
            "file": str(womd_sample_path.resolve()),
            "offset": 0,
            "num_tracks": 83,
            "num_lanes": 199,
            "has_signals": True,
            "objects_of_interest": [],
            "format": "scenario",
        }
    ]


def test_scenarios_cli_errors_are_one_line(tmp_path, capsys):
    path = tmp_path / "tf.tfrecord"
    write_records(path, [make_tf_example_bytes()])
    assert main(["scenarios", "--data", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("p4p-sumo: error:") and "tf.Example" in err and "\n" not in err
    assert main(["scenarios", "--data", str(tmp_path / "nope")]) == 2
    assert "no such file" in capsys.readouterr().err


def test_scenarios_skip_bad(tmp_path, capsys):
    path = tmp_path / "m.tfrecord"
    good = make_scenario_proto(scenario_id="good1").SerializeToString()
    offsets = write_records(path, [good, b"garbage", good])
    raw = bytearray(path.read_bytes())
    raw[offsets[2] + 20] ^= 0xFF
    path.write_bytes(bytes(raw))
    assert main(["scenarios", "--data", str(path), "--json"]) == 2
    capsys.readouterr()
    assert main(["scenarios", "--data", str(path), "--json", "--skip-bad"]) == 0
    out = capsys.readouterr()
    assert [r["scenario_id"] for r in json.loads(out.out)] == ["good1"]
    assert out.err.count("skipped:") == 2


def test_version_and_help(capsys):
    assert main(["--version"]) == 0 and "p4p-sumo" in capsys.readouterr().out
    assert main(["--help"]) == 0
    assert "scenarios" in capsys.readouterr().out
