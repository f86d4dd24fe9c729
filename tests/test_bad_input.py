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
