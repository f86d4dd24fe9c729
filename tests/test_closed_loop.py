"""The closed loop end to end on the real WOMD sample: JSON, FCD, determinism, errors."""

from __future__ import annotations

import json

import numpy as np
import pytest
import sumolib

from p4p_sumo.scenario import ObjectType
from p4p_sumo.converters.womd_reader import decode_scenario
from p4p_sumo.cli import main
from p4p_sumo.ego import NoUsableEgoError, choose_ego
from p4p_sumo.sumo.world import SumoStartError, SumoWorld
from tests.womd_builders import make_scenario_proto

SAMPLE_ID = "637f20cafde22ff8"
REQUIRED_KEYS = {
    "scenario_id", "ego_id", "predictor", "agents", "seed", "steps", "collision", "collision_step",
    "collided_with", "progress_m", "stuck", "conflict_events", "recall_top1", "recall_top6",
    "relation_accuracy", "min_ade_m", "min_fde_m", "relevance", "fallback_events", "fallback_agents", "ms_per_step",
}


def _run_json(capsys, *args):
    assert main(["run", *args, "--json"]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1  # exactly one JSON object on stdout
    return json.loads(out[0])


@pytest.fixture(scope="module")
def sample_runs(womd_sample_path, tmp_path_factory):
    """Two identical runs (cv + log, ego 1676) with FCD and --out."""
    from p4p_sumo.commands.run import run as run_command  # noqa: F401 (import check)

    tmp = tmp_path_factory.mktemp("runs")
    results = []
    for i in range(2):
        fcd, out = tmp / f"fcd{i}.xml", tmp / f"out{i}"
        pytest.MonkeyPatch  # keep capsys out of a module fixture: call main and read result.json
        assert main(["run", "--data", str(womd_sample_path), "--scenario", SAMPLE_ID, "--predictor", "cv",
                     "--agents", "log", "--ego", "1676", "--fcd", str(fcd), "--out", str(out)]) == 0
        results.append((json.loads((out / "result.json").read_text()), fcd, out))
    return results


def test_run_json_has_every_key(sample_runs):
    result, _, _ = sample_runs[0]
    assert REQUIRED_KEYS <= set(result)
    assert result["scenario_id"] == SAMPLE_ID and result["ego_id"] == 1676
    assert set(result["ms_per_step"]) == {"sumo", "predict", "plan", "agents", "total"}
    assert result["steps"] == 80 or result["collision"]
    assert result["progress_m"] > 10.0  # the ego drives (it moved 105 m in the log)
    assert result["conflict_events"] > 0 and 0.0 <= result["recall_top6"] <= 1.0
    assert result["recall_top1"] <= result["recall_top6"]
    assert result["min_ade_m"] <= result["min_fde_m"] + 1e-9
    assert result["relevance"]["max_distance_m"] is None  # the default rule: every valid agent
    assert result["fallback_events"] == result["fallback_agents"] == 0  # cv predicts everyone itself


def test_fcd_holds_the_ego_every_step(sample_runs):
    result, fcd, _ = sample_runs[0]
    seen: dict[float, set[str]] = {}
    for ts, veh in sumolib.xml.parse_fast_nested(str(fcd), "timestep", ["time"], "vehicle", ["id"]):
        seen.setdefault(float(ts.time), set()).add(veh.id)
    times = sorted(seen)
    # Time 0.0 is WOMD step 10; one row per step until the run ends.
    assert len(times) == result["steps"] + 1
    assert np.allclose(np.diff(times), 0.1)
    assert all(str(result["ego_id"]) in seen[t] for t in times)


def test_same_seed_same_results_and_fcd_bytes(sample_runs):
    (r0, f0, o0), (r1, f1, o1) = sample_runs
    r0, r1 = dict(r0), dict(r1)
    r0.pop("ms_per_step"), r1.pop("ms_per_step")
    assert r0 == r1
    assert f0.read_bytes() == f1.read_bytes()
    assert (o0 / "steps.jsonl").read_bytes() == (o1 / "steps.jsonl").read_bytes()


def test_step_log_loads(sample_runs):
    result, _, out = sample_runs[0]
    rows = [json.loads(line) for line in (out / "steps.jsonl").read_text().splitlines()]
    assert len(rows) == result["steps"]
    assert {"step", "ego", "plan_revised", "plan_xy", "conflicts_with", "yielded_to"} <= set(rows[0])
    assert sum(len(r["conflicts_with"]) for r in rows) == result["conflict_events"]


def test_log_oracle_is_labelled(womd_sample_path, capsys):
    r = _run_json(capsys, "--data", str(womd_sample_path), "--scenario", SAMPLE_ID, "--predictor", "log",
                  "--agents", "log", "--ego", "1676", "--max-steps", "15")
    assert r["predictor_is_oracle"] is True and r["steps"] == 15


def test_bad_inputs_are_one_line_errors(womd_sample_path, capsys):
    base = ["run", "--data", str(womd_sample_path), "--scenario", SAMPLE_ID]
    assert main(base + ["--predictor", "nope"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("p4p-sumo: error:") and "unknown predictor" in err and "\n" not in err
    assert main(base + ["--ego", "999999"]) == 2
    assert "no such track" in capsys.readouterr().err
    assert main(base + ["--agents", "chaos"]) == 2
    assert "unknown agent policy" in capsys.readouterr().err
    assert main(["run", "--data", str(womd_sample_path), "--scenario", "637f20cafde22ff9"]) == 2
    assert "closest known ids: 637f20cafde22ff8" in capsys.readouterr().err


def test_no_usable_ego():
    proto = make_scenario_proto()
    for track in proto.tracks:
        track.object_type = 2  # all pedestrians
    scenario = decode_scenario(proto.SerializeToString())
    assert (scenario.tracks.object_types == ObjectType.PEDESTRIAN).all()
    with pytest.raises(NoUsableEgoError, match="no usable ego"):
        choose_ego(scenario, seed=0)


def test_broken_network_is_a_clear_error(tmp_path):
    net = tmp_path / "broken.net.xml"
    net.write_text("<net><edge id='a'")
    with pytest.raises(SumoStartError, match="broken.net.xml: SUMO cannot load this network"):
        SumoWorld(net)


def test_realism_figures_for_log_replay_and_sumo_agents(womd_sample_path, capsys):
    base = ["--data", str(womd_sample_path), "--scenario", SAMPLE_ID, "--ego", "1676", "--max-steps", "30"]
    log = _run_json(capsys, *base, "--agents", "log")
    assert log["realism_agent_ade_to_log_m"] == 0.0 and log["realism_agents_reacted"] == 0
    assert log["realism_off_road_events"] == 0
    sumo = _run_json(capsys, *base, "--agents", "sumo")
    assert sumo["agents"] == "sumo" and sumo["steps"] == 30
    # SUMO's own models drive the moving vehicles: they no longer follow their logs exactly.
    assert sumo["realism_agents_reacted"] > 0 and sumo["realism_agent_ade_to_log_m"] > 0.0
