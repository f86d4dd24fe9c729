"""Records longer than 91 steps (WOMD's 20 s split: 199 steps) and records whose current step is
not 10 (ScenarioNet exports with ``current_time_index`` 0) run from a chosen start step
(docs/scenario.md, "Long records"): the 91-step window is cut once (``Scenario.window``), and a
run of the window gives what a run of the same steps cut by hand gives."""

from __future__ import annotations

import json

import numpy as np
import pytest

from p4p_sumo.cli import main
from p4p_sumo.converters.tfrecord import write_records
from p4p_sumo.converters.womd_reader import decode_scenario
from p4p_sumo.ego import NoUsableEgoError, choose_ego
from p4p_sumo.scenario import SignalState, StartStepError, StateColumn, default_start_step
from tests.womd_builders import cut_scenario_proto, make_scenario_proto

#: 20 s at 10 Hz, as WOMD's training_20s records; the lane is long enough for the whole record.
LONG_STEPS = 199
LANE_M = 330.0


def long_proto(scenario_id: str = "long0000000199", num_steps: int = LONG_STEPS):
    return make_scenario_proto(scenario_id=scenario_id, num_steps=num_steps, lane_length_m=LANE_M)


@pytest.fixture(scope="module")
def long_record(tmp_path_factory):
    """A 199-step record and, beside it, its steps 50..140 and 140..198 cut by hand."""
    folder = tmp_path_factory.mktemp("long")
    proto = long_proto()
    files = {"long": folder / "long.tfrecord", "cut50": folder / "cut50.tfrecord", "cut140": folder / "cut140.tfrecord"}
    write_records(files["long"], [proto.SerializeToString()])
    write_records(files["cut50"], [cut_scenario_proto(proto, 50, 91, "cut_50").SerializeToString()])
    # The window of start step 150 runs past the record's end (step 198): cut what there is.
    write_records(files["cut140"], [cut_scenario_proto(proto, 140, LONG_STEPS - 140, "cut_140").SerializeToString()])
    return files


# -- the window, a pure function on the scenario ---------------------------------------------

def test_window_is_the_record_sliced_with_invalid_steps_beyond_its_ends():
    record = decode_scenario(long_proto().SerializeToString())
    assert (record.num_steps, record.current_time_index) == (LONG_STEPS, 10)  # the reader keeps it all
    window = record.window(60)
    assert (window.num_steps, window.current_time_index) == (91, 10)
    np.testing.assert_array_equal(window.tracks.states, record.tracks.states[:, 50:141])
    np.testing.assert_array_equal(window.signals.states, record.signals.states[50:141])
    np.testing.assert_array_equal(window.timestamps_seconds, record.timestamps_seconds[50:141])
    assert window.record_window.to_json() == {"first_step": 50, "last_step": 140, "record_steps": 199,
                                              "record_current_time_index": 10, "start_step_source": "--start-step"}
    assert record.record_window is None and record.num_steps == LONG_STEPS  # the record is untouched

    late = record.window(190)  # steps 180..270: 72 of them are not in the record
    assert late.tracks.valid[:, :19].all() and not late.tracks.valid[:, 19:].any()
    assert np.isnan(late.tracks.states[:, 19:]).all()
    assert (late.signals.states[19:] == SignalState.UNKNOWN).all()
    assert late.record_window.last_logged_window_step == 18
    np.testing.assert_allclose(np.diff(late.timestamps_seconds), 0.1, atol=1e-9)

    early = record.window(3)  # steps -7..83: history only from record step 0
    assert not early.tracks.valid[:, :7].any() and early.tracks.valid[:, 7:].all()


def test_default_start_step():
    assert default_start_step(91, 10) == (10, "current_time_index")  # every WOMD record runs as recorded
    assert default_start_step(199, 10) == (10, "current_time_index")
    assert default_start_step(199, 40) == (40, "current_time_index")
    assert default_start_step(120, 0) == (10, "first full history")  # ScenarioNet: all of it is future
    assert default_start_step(120, 4) == (10, "first full history")


@pytest.mark.parametrize("start, words", [(0, "leaves no history before the current step"),
                                          (198, "leaves no future after the current step"),
                                          (199, "out of range"), (5000, "out of range")])
def test_bad_start_steps_are_one_line_naming_the_option_and_the_record_length(long_record, capsys, start, words):
    record = decode_scenario(long_proto().SerializeToString())
    with pytest.raises(StartStepError, match=words):
        record.window(start)
    assert main(["run", "--data", str(long_record["long"]), "--start-step", str(start), "--max-steps", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and f"--start-step {start}" in err and words in err
    assert "199 steps" in err and "use 1..197" in err


# -- a run from a start step is the run of the same steps cut by hand --------------------------

def _run(data, out, *extra):
    assert main(["run", "--data", str(data), "--predictor", "log", "--agents", "log", "--out", str(out),
                 "--fcd", str(out / "fcd.xml"), *extra]) == 0
    return json.loads((out / "result.json").read_text())


def _same_run(a, b, result_a, result_b):
    assert (a / "steps.jsonl").read_bytes() == (b / "steps.jsonl").read_bytes()
    assert (a / "fcd.xml").read_bytes() == (b / "fcd.xml").read_bytes()
    with np.load(a / "trajectories.npz") as ta, np.load(b / "trajectories.npz") as tb:
        for key in ta.files:
            np.testing.assert_array_equal(ta[key], tb[key])
    skip = {"scenario_id", "start_step", "window", "ms_per_step", "data_source"}
    assert {k: v for k, v in result_a.items() if k not in skip} == {k: v for k, v in result_b.items() if k not in skip}


def test_start_step_run_equals_the_record_cut_by_hand(long_record, tmp_path):
    long_out, cut_out = tmp_path / "long", tmp_path / "cut"
    long_result = _run(long_record["long"], long_out, "--start-step", "60", "--max-steps", "40")
    cut_result = _run(long_record["cut50"], cut_out, "--max-steps", "40")
    assert long_result["start_step"] == 60 and long_result["steps"] == 40
    assert long_result["window"]["first_step"] == 50 and long_result["window"]["record_steps"] == 199
    assert cut_result["start_step"] == 10 and cut_result["window"]["start_step_source"] == "current_time_index"
    _same_run(long_out, cut_out, long_result, cut_result)


def test_window_past_the_record_end_stops_at_its_last_step(long_record, tmp_path):
    long_out, cut_out = tmp_path / "long", tmp_path / "cut"
    long_result = _run(long_record["long"], long_out, "--start-step", "150")
    cut_result = _run(long_record["cut140"], cut_out)  # 59 steps, current step 10
    assert long_result["steps"] == cut_result["steps"] == LONG_STEPS - 1 - 150  # nothing invented after 198
    _same_run(long_out, cut_out, long_result, cut_result)


def test_scenarionet_export_with_current_step_0_runs_from_the_first_full_history(tmp_path):
    from p4p_sumo.synth.formats import write_scenarionet

    record = decode_scenario(long_proto("sn00000000000120", num_steps=120).SerializeToString())
    record.current_time_index = 0  # a ScenarioNet export: the whole record is "future"
    write_scenarionet(tmp_path / "db", [record])
    assert main(["run", "--data", str(tmp_path / "db"), "--predictor", "log", "--agents", "log", "--max-steps", "5",
                 "--out", str(tmp_path / "run")]) == 0
    result = json.loads((tmp_path / "run" / "result.json").read_text())
    assert result["start_step"] == 10 and result["steps"] == 5
    assert result["window"] == {"first_step": 0, "last_step": 90, "record_steps": 120, "record_current_time_index": 0,
                                "start_step_source": "first full history"}


def test_compare_runs_every_scenario_from_the_start_step(long_record, tmp_path):
    out = tmp_path / "cmp"
    assert main(["compare", "--data", str(long_record["long"]), "--predictors", "log", "--agents", "log",
                 "--seeds", "1", "--max-steps", "3", "--start-step", "60", "--workers", "1", "--no-progress",
                 "--out", str(out)]) == 0
    rows = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines() if line.strip()]
    assert [(r["status"], r["start_step"], r["window"]["first_step"]) for r in rows] == [("ok", 60, 50)]


def test_render_from_a_long_run_draws_its_window(long_record, tmp_path):
    run_dir = tmp_path / "run"
    _run(long_record["long"], run_dir, "--start-step", "60", "--max-steps", "5")
    png = tmp_path / "x.png"
    assert main(["render", "--data", str(long_record["long"]), "--from-run", str(run_dir), "--out", str(png)]) == 0
    assert png.stat().st_size > 1000


# -- "no usable ego" says why ------------------------------------------------------------------

def _record_with(valid_steps: slice):
    """The long record with every track valid only over ``valid_steps``."""
    record = decode_scenario(long_proto().SerializeToString())
    keep = np.zeros(record.num_steps, dtype=bool)
    keep[valid_steps] = True
    record.tracks.valid &= keep[None, :]
    record.tracks.states[~record.tracks.valid] = np.nan
    return record


def test_no_usable_ego_without_history_before_the_current_step():
    window = _record_with(slice(100, None)).window(100)  # every track appears at the current step
    with pytest.raises(NoUsableEgoError) as err:
        choose_ego(window, seed=0)
    message = str(err.value)
    assert "no usable ego at record step 100 of 199" in message and "no history before the current step" in message
    assert "\n" not in message


def test_no_usable_ego_without_a_valid_future():
    window = _record_with(slice(None, 101)).window(100)  # every track ends at the current step
    with pytest.raises(NoUsableEgoError, match="no usable ego at record step 100 of 199.*no valid future"):
        choose_ego(window, seed=0)
    with pytest.raises(NoUsableEgoError, match="--ego 100: no usable ego at record step 100 of 199: no valid future"):
        choose_ego(window, seed=0, ego_track_id=100)


def test_no_usable_ego_off_the_lane_graph(long_record, capsys):
    # Track 102 drives 7 m beside the only lane: no lane within the planner's 4 m.
    assert main(["run", "--data", str(long_record["long"]), "--ego", "102", "--start-step", "60", "--max-steps", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "no usable ego" in err and "track 102" in err and "off the lane graph" in err


# -- the real sample inside a 20 s record ------------------------------------------------------

def test_real_sample_inside_a_20s_record_runs_as_the_sample(womd_sample_path, tmp_path):
    """The shared WOMD record as steps 60..150 of a 199-step one (nothing logged around it): from
    ``--start-step 70`` the run (reactive agents, the map's signals) is the sample's own run."""
    from p4p_sumo.converters.proto import womd_scenario_pb2 as pb
    from p4p_sumo.converters.tfrecord import iter_records
    from tests.womd_builders import embed_scenario_proto

    sample = pb.Scenario.FromString(next(iter(iter_records(womd_sample_path))).data)
    long = tmp_path / "sample20s.tfrecord"
    write_records(long, [embed_scenario_proto(sample, 60, 48, sample.scenario_id + "_20s").SerializeToString()])
    runs = {}
    for name, data, extra in (("long", long, ["--start-step", "70"]), ("sample", womd_sample_path, [])):
        out = tmp_path / name
        assert main(["run", "--data", str(data), "--predictor", "cv", "--agents", "reactive", "--max-steps", "20",
                     "--out", str(out), "--fcd", str(out / "fcd.xml"), *extra]) == 0
        runs[name] = (out, json.loads((out / "result.json").read_text()))
    assert runs["long"][1]["window"]["first_step"] == 60 and runs["long"][1]["window"]["record_steps"] == 199
    _same_run(*(runs[n][0] for n in ("long", "sample")), *(runs[n][1] for n in ("long", "sample")))


def test_real_sample_inside_a_20s_record_has_no_ego_at_its_own_current_step(womd_sample_path, tmp_path, capsys):
    from p4p_sumo.converters.proto import womd_scenario_pb2 as pb
    from p4p_sumo.converters.tfrecord import iter_records
    from tests.womd_builders import embed_scenario_proto

    sample = pb.Scenario.FromString(next(iter(iter_records(womd_sample_path))).data)
    long = tmp_path / "sample20s.tfrecord"
    write_records(long, [embed_scenario_proto(sample, 60, 48, sample.scenario_id + "_20s").SerializeToString()])
    assert main(["run", "--data", str(long), "--max-steps", "1"]) == 2  # default: its current step 10
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "no usable ego at record step 10 of 199" in err and "not valid at the current step" in err


# -- every reader keeps the whole record -------------------------------------------------------

@pytest.mark.parametrize("num_steps, current", [(LONG_STEPS, 10), (120, 0), (91, 10)])
def test_tf_example_keeps_records_of_any_length_and_current_step(tmp_path, num_steps, current):
    from p4p_sumo.converters.tf_example import decode_tf_example
    from p4p_sumo.synth.formats import tf_example_bytes

    record = decode_scenario(long_proto("tfx0000000000001", num_steps=num_steps).SerializeToString())
    record.current_time_index = current
    back = decode_tf_example(tf_example_bytes(record))
    assert (back.num_steps, back.current_time_index) == (num_steps, current)
    np.testing.assert_array_equal(back.tracks.valid, record.tracks.valid)
    np.testing.assert_allclose(back.tracks.xy, record.tracks.xy.astype(np.float32), atol=1e-3)
    np.testing.assert_array_equal(back.signals.states, record.signals.states)


def test_womd_reader_keeps_steps_beyond_the_timestamps():
    proto = long_proto()
    del proto.timestamps_seconds[91:]  # a record whose timestamps stop early: the states go on
    record = decode_scenario(proto.SerializeToString())
    assert record.num_steps == LONG_STEPS and record.tracks.valid.all()
    np.testing.assert_allclose(np.diff(record.timestamps_seconds), 0.1, atol=1e-9)


def test_a_long_tf_example_record_runs_from_its_start_step(tmp_path):
    from p4p_sumo.synth.formats import write_tf_examples

    record = decode_scenario(long_proto("tfx0000000000199").SerializeToString())
    write_tf_examples(tmp_path / "long.tfrecord", [record])
    assert main(["run", "--data", str(tmp_path / "long.tfrecord"), "--predictor", "log", "--agents", "log",
                 "--start-step", "120", "--max-steps", "3", "--out", str(tmp_path / "run")]) == 0
    result = json.loads((tmp_path / "run" / "result.json").read_text())
    assert (result["start_step"], result["window"]["record_steps"], result["steps"]) == (120, LONG_STEPS, 3)


# -- conflicts: categorised on the window a run sees -------------------------------------------

def _stand_then_replay(scenario, standing_steps: int):
    """``scenario`` after ``standing_steps`` steps in which every agent stands at its first state."""
    import dataclasses

    tracks = scenario.tracks
    first = tracks.states[:, :1].copy()
    first[..., StateColumn.VX : StateColumn.VY + 1] = 0.0
    stand = np.repeat(first, standing_steps, axis=1)
    states = np.concatenate([stand, tracks.states], axis=1)
    valid = np.concatenate([np.repeat(tracks.valid[:, :1], standing_steps, axis=1), tracks.valid], axis=1)
    n = states.shape[1]
    signals = scenario.signals
    return dataclasses.replace(
        scenario, timestamps_seconds=np.arange(n) * 0.1,
        tracks=dataclasses.replace(tracks, states=states, valid=valid),
        signals=dataclasses.replace(signals, states=np.zeros((n, signals.num_lanes), dtype=np.int8)))


def test_conflict_category_of_a_long_record_is_that_of_its_default_window():
    from p4p_sumo.evaluation.conflict_categories import ConflictCategory, categorize_scenario
    from tests.test_conflict_categories import _scenario

    crossing = _scenario([(2, 0, 10.0, 5.0), (3, 1, 5.0, 0.0)])  # non-trivial around steps 25-80
    assert categorize_scenario(crossing).category is ConflictCategory.NON_TRIVIAL
    long = _stand_then_replay(crossing, 108)  # 199 steps: both stand still until step 108
    long.validate()
    assert long.num_steps == LONG_STEPS
    # The default window (steps 0..90) shows two cars standing: no conflict; the run sees that.
    assert categorize_scenario(long).category is ConflictCategory.NONE
    assert categorize_scenario(long.window(118)).category is ConflictCategory.NON_TRIVIAL


# -- a generated 20 s record: SUMO-driven traffic, signals, reactive agents --------------------

def test_synth_writes_long_records_and_refuses_other_durations(tmp_path, capsys):
    assert main(["synth", "--out", str(tmp_path / "s"), "--count", "1", "--seed", "3", "--workers", "1",
                 "--duration-s", "19.9"]) == 0
    capsys.readouterr()
    assert main(["scenarios", "--data", str(tmp_path / "s"), "--json"]) == 0
    (entry,) = json.loads(capsys.readouterr().out)
    from p4p_sumo.converters.dataset import load_scenario

    record = load_scenario([str(tmp_path / "s")], entry["scenario_id"])
    assert record.num_steps == LONG_STEPS and 10 <= record.current_time_index <= LONG_STEPS - 81
    assert main(["synth", "--out", str(tmp_path / "x"), "--duration-s", "50"]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "--duration-s 50" in err and "9.1..40 s" in err


def test_generated_20s_record_from_a_start_step_runs_as_the_steps_cut_by_hand(tmp_path):
    """Positions, plans and every logged figure agree; SUMO's lane labels in the FCD may not: the
    agents keep the routes map-matched over the whole record, which run on past the window's end."""
    import dataclasses
    import re

    from p4p_sumo.scenario import Tracks, TrafficSignals
    from p4p_sumo.synth.generate import generate_one
    from p4p_sumo.synth.records import scenario_bytes

    result = generate_one(3, 0, num_steps=LONG_STEPS)
    record = decode_scenario(result.record)
    assert (record.num_steps, record.signals.num_lanes > 0) == (LONG_STEPS, True)
    steps, t = slice(50, 141), record.tracks
    cut = dataclasses.replace(
        record, scenario_id=record.scenario_id + "_cut", timestamps_seconds=record.timestamps_seconds[steps],
        current_time_index=10, tracks=Tracks(t.ids, t.object_types, t.states[:, steps], t.valid[:, steps]),
        signals=TrafficSignals(record.signals.lane_ids, record.signals.states[steps], record.signals.stop_points))
    write_records(tmp_path / "long.tfrecord", [result.record])
    write_records(tmp_path / "cut.tfrecord", [scenario_bytes(cut)])
    runs = {}
    for name, extra in (("long", ["--start-step", "60"]), ("cut", [])):
        out = tmp_path / name
        assert main(["run", "--data", str(tmp_path / f"{name}.tfrecord"), "--predictor", "p4p-norelation",
                     "--agents", "reactive", "--max-steps", "40", "--out", str(out), "--fcd", str(out / "fcd.xml"),
                     *extra]) == 0
        runs[name] = out
    long, cut_dir = runs["long"], runs["cut"]
    assert (long / "steps.jsonl").read_bytes() == (cut_dir / "steps.jsonl").read_bytes()
    with np.load(long / "trajectories.npz") as a, np.load(cut_dir / "trajectories.npz") as b:
        for key in a.files:
            np.testing.assert_array_equal(a[key], b[key])
    unlabelled = lambda path: re.sub(r' (pos|lane)="[^"]*"', "", path.read_text())  # noqa: E731
    assert unlabelled(long / "fcd.xml") == unlabelled(cut_dir / "fcd.xml")
