"""Shared fixtures: the real WOMD sample (skipped with the reason when absent) and an isolated
scenario-index cache so tests never read or write the user's cache."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parent.parent
WOMD_SAMPLE = REPO_ROOT.parent / "shared" / "data" / "womd" / "motion_data_one_scenario.tfrecord"


def bundled_scenario_count() -> int:
    """How many scenarios the bundled set holds (networks/scenarios/manifest.json)."""
    import json

    return len(json.loads((REPO_ROOT / "networks" / "scenarios" / "manifest.json").read_text())["scenarios"])


@pytest.fixture(autouse=True, scope="session")
def _isolated_index_cache(tmp_path_factory):
    mp = pytest.MonkeyPatch()
    mp.setenv("P4P_SUMO_CACHE", str(tmp_path_factory.mktemp("p4p-sumo-cache")))
    yield
    mp.undo()


@pytest.fixture(scope="session")
def womd_sample_path() -> Path:
    if not WOMD_SAMPLE.is_file():
        pytest.skip(f"real WOMD sample not present at {WOMD_SAMPLE} (shared/data/womd/)")
    return WOMD_SAMPLE


@pytest.fixture(scope="session")
def womd_sample(womd_sample_path):
    from p4p_sumo.converters.womd_reader import iter_scenarios

    return next(iter_scenarios(womd_sample_path))
