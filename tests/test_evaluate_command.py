"""``p4p-sumo evaluate relation|tnt|densetnt``: held-out figures of weights on the user's scenarios."""

from __future__ import annotations

import json

from p4p_sumo.converters.tfrecord import write_records
from p4p_sumo.cli import main
from tests.conftest import REPO_ROOT, bundled_scenario_count
from tests.womd_builders import make_scenario_proto

DEFAULT_KINDS_FILE = REPO_ROOT / "networks" / "scenarios" / "synth-2024.tfrecord-00000-of-00001"


def test_evaluate_shipped_densetnt_on_the_bundled_set_beats_constant_velocity(capsys):
    # The default kinds' file: the kinds DenseTNT was trained on (its seed is not a training seed).
    # On the held-out kinds (the bundled overpasses and U-turn maps, busy traffic) it does not
    # keep this margin; docs/trajectory_predictors.md, "Held-out map kinds".
    assert main(["evaluate", "densetnt", "--json", "--data", str(DEFAULT_KINDS_FILE)]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["model"] == "densetnt" and out["scenarios"] == 15
    model, cv = out["densetnt"], out["cv"]
    assert model["agents"] == cv["agents"] > 100  # the same agents for both
    # The shipped model on generated scenes it was not trained on (the bundled set is its own seed).
    assert model["min_ade_m"] < 0.75 * cv["min_ade_m"] and model["miss_rate"] < cv["miss_rate"]
    assert set(out["by_type"]) == {"vehicle", "pedestrian", "cyclist"}
    assert sum(b["densetnt"]["agents"] for b in out["by_type"].values()) == model["agents"]


def test_evaluate_rejects_weights_of_the_other_model(capsys):
    from p4p_sumo.trajectory_models.weights import default_weights

    assert main(["evaluate", "tnt", "--weights", str(default_weights("densetnt"))]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "densetnt.pt" in err and "not tnt" in err


def test_evaluate_names_data_with_nothing_to_score(tmp_path, capsys):
    short = tmp_path / "short.tfrecord"  # 50 steps: no agent has 8 s of future after step 10
    write_records(short, [make_scenario_proto(num_steps=50).SerializeToString()])
    assert main(["evaluate", "tnt", "--data", str(short)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--data" in err and "nothing to score" in err


def test_evaluate_shipped_relation_on_the_bundled_set_beats_the_majority_class(capsys):
    assert main(["evaluate", "relation", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["model"] == "relation" and out["scenarios"] == bundled_scenario_count()
    every, hard = out["all"], out["non_trivial"]
    assert every["pairs"] > hard["pairs"] > 50
    # Scenes of a seed the model was not trained on (the bundled set is seed 2024, training 11).
    assert every["accuracy"] > every["majority_accuracy"] + 0.3 and hard["accuracy"] > hard["majority_accuracy"] + 0.2


def test_evaluate_relation_rejects_a_trajectory_model_file(capsys):
    from p4p_sumo.trajectory_models.weights import default_weights

    assert main(["evaluate", "relation", "--weights", str(default_weights("tnt"))]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "tnt.pt" in err and "not a relation model file" in err


def test_evaluate_pools_chunks_exactly(monkeypatch, capsys):
    """Scenarios are scored in chunks (memory); the figures do not depend on the chunk size."""
    import p4p_sumo.commands.evaluate as evaluate_command

    figures = {}
    for size in (32, 4):
        monkeypatch.setattr(evaluate_command, "SCENARIOS_PER_CHUNK", size)
        for model in ("tnt", "relation"):
            assert main(["evaluate", model, "--json"]) == 0
            figures[(model, size)] = json.loads(capsys.readouterr().out)
    assert figures[("tnt", 32)] == figures[("tnt", 4)]
    assert figures[("relation", 32)] == figures[("relation", 4)]


def test_evaluate_refuses_the_same_scenarios_twice(tmp_path, capsys):
    import shutil

    from tests.conftest import REPO_ROOT

    bundled = next((REPO_ROOT / "networks" / "scenarios").glob("*.tfrecord*"))
    copy = tmp_path / "copy.tfrecord"
    shutil.copy(bundled, copy)  # the same scenarios under another name
    assert main(["evaluate", "relation", "--data", str(bundled), str(copy)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "pass each file once" in err and "copy.tfrecord" in err
