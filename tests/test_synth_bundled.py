"""The bundled scenario set: every kind, listed by default, networks meeting the fidelity targets;
and (slow) every freshly generated scenario converting within the targets."""

from __future__ import annotations

import json

import pytest

from p4p_sumo.converters.dataset import BUNDLED_SCENARIOS_DIR, NETWORKS_DIR, resolve_data_paths
from p4p_sumo.synth.maps import DEFAULT_KINDS, HARD_KINDS
from p4p_sumo.synth.network import meets_targets
from p4p_sumo.converters.womd_reader import iter_scenarios

MANIFEST = BUNDLED_SCENARIOS_DIR / "manifest.json"


@pytest.fixture(scope="module")
def manifest():
    if not MANIFEST.is_file():
        pytest.skip("no bundled set (run scripts/make_bundled.sh)")
    return json.loads(MANIFEST.read_text())


def test_bundled_set_covers_every_kind_and_is_the_default(manifest, monkeypatch):
    monkeypatch.delenv("P4P_SUMO_DATA", raising=False)
    files = resolve_data_paths(None)
    assert all(f.parent == BUNDLED_SCENARIOS_DIR.resolve() for f in files)
    ids = [s.scenario_id for f in files for s in iter_scenarios(f)]
    assert 10 <= len(ids) <= 20
    assert ids == [s["scenario_id"] for s in manifest["scenarios"]]
    # every default kind and some of the hard ones (scripts/make_bundled.sh's HARD_KINDS: the
    # kinds added later, roundabout and junction_chain, are made on request only)
    kinds = {s["kind"] for s in manifest["scenarios"]}
    assert set(DEFAULT_KINDS) < kinds <= set(DEFAULT_KINDS) | set(HARD_KINDS)
    # the hard kinds come with busy traffic (parked rows, fragmented tracks, pedestrian groups)
    assert {s["traffic"] for s in manifest["scenarios"] if s["kind"] in HARD_KINDS} == {"busy"}
    assert manifest["conflict_share"] >= 0.5
    assert sum(f.stat().st_size for f in files) < 3_000_000


def test_bundled_networks_meet_fidelity_targets(manifest):
    for s in manifest["scenarios"]:
        folder = NETWORKS_DIR / s["scenario_id"]
        report = json.loads((folder / "report.json").read_text())
        assert (folder / f"{s['scenario_id']}.net.xml").is_file()
        assert meets_targets(report) == [], s["scenario_id"]


@pytest.mark.slow
def test_generated_scenarios_convert_within_targets(tmp_path):
    from p4p_sumo.converters.convert import convert_scenario
    from p4p_sumo.synth.generate import write_scenarios

    write_scenarios(tmp_path / "s", 10, seed=5, workers=2)
    for f in sorted((tmp_path / "s").iterdir()):
        for scenario in iter_scenarios(f):
            report = convert_scenario(scenario, tmp_path / "nets")
            assert meets_targets(report) == [], scenario.scenario_id
