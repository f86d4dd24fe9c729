"""ScenarioNet pickles: read through a restricted unpickler, mapped to the same Scenario."""

from __future__ import annotations

import os
import pickle

import numpy as np
import pytest

from p4p_sumo.converters import scenarionet as sn
from p4p_sumo.converters.convert import convert_scenario, scenario_hash
from p4p_sumo.converters.lane_graph import build_lane_graph
from p4p_sumo.errors import InputError
from p4p_sumo.synth.formats import scenarionet_dict, write_scenarionet
from tests.test_tf_example import SIGNAL_ID, SMALL_ID, _bundled


class _RunsCode:
    """Unpickling this would call os.system (the classic pickle exploit)."""

    def __init__(self, marker):
        self.marker = marker

    def __reduce__(self):
        return os.system, (f"touch {self.marker}",)


def test_generated_scenarios_round_trip_to_the_same_scenario_and_network(tmp_path):
    originals = [_bundled(SMALL_ID), _bundled(SIGNAL_ID)]
    files = write_scenarionet(tmp_path / "db", originals)
    assert sorted(p.name for p in (tmp_path / "db").iterdir()) == sorted(
        [f.name for f in files] + ["dataset_summary.pkl", "dataset_mapping.pkl"])
    back = list(sn.iter_scenarionet(tmp_path / "db"))
    assert [s.scenario_id for s in back] == [SMALL_ID, SIGNAL_ID]
    for o, b in zip(originals, back):
        assert b.provenance.format == "scenarionet" and b.provenance.resampled_from_hz is None
        assert scenario_hash(b) == scenario_hash(o)  # every array and field identical
        np.testing.assert_array_equal(b.tracks.states, o.tracks.states)
        go, gb = build_lane_graph(o), build_lane_graph(b)
        assert [(p.from_key, p.via, p.to_key) for p in gb.paths] == [(p.from_key, p.via, p.to_key) for p in go.paths]
    ro = convert_scenario(originals[0], tmp_path / "a")
    rb = convert_scenario(back[0], tmp_path / "b")
    net = f"{SMALL_ID}/{SMALL_ID}.net.xml"
    assert (tmp_path / "a" / net).read_bytes() == (tmp_path / "b" / net).read_bytes()
    assert ro["input_hash"] == rb["input_hash"]


def test_real_womd_sample_round_trips(womd_sample, tmp_path):
    path = write_scenarionet(tmp_path, [womd_sample])[0]
    back = sn.read_scenarionet_file(path)
    assert scenario_hash(back) == scenario_hash(womd_sample)


def test_pickle_that_runs_code_is_refused(tmp_path):
    marker = tmp_path / "pwned"
    path = tmp_path / "sd_evil.pkl"
    path.write_bytes(pickle.dumps({"id": "x", "tracks": _RunsCode(marker)}))
    with pytest.raises(InputError) as info:
        sn.read_scenarionet_file(path)
    message = str(info.value)
    assert "\n" not in message and str(path) in message and "system" in message and "refused" in message
    assert not marker.exists()


def test_metadrive_class_is_refused(tmp_path):
    path = tmp_path / "sd_old.pkl"
    path.write_bytes(b"\x80\x02cmetadrive.scenario.scenario_description\nScenarioDescription\n)\x81.")
    with pytest.raises(InputError, match="metadrive.scenario.scenario_description.ScenarioDescription"):
        sn.read_scenarionet_file(path)


def _as_scenarionet_writes_it(sd: dict) -> dict:
    """ScenarioNet's own conventions: float32 track arrays, raw headings, token ids."""
    for track in sd["tracks"].values():
        st = track["state"]
        for key in ("position", "velocity", "length", "width", "height"):
            st[key] = st[key].astype(np.float32)
        st["heading"] = (st["heading"] + 2 * np.pi).astype(np.float32)  # not normalised
    return sd


def test_scenarionet_conventions_are_mapped(tmp_path):
    original = _bundled(SMALL_ID)
    sd = _as_scenarionet_writes_it(scenarionet_dict(original))
    # nuScenes-style token ids for the tracks.
    tokens = {k: f"tok{k}a" for k in sd["tracks"]}
    sd["tracks"] = {tokens[k]: v for k, v in sd["tracks"].items()}
    meta = sd["metadata"]
    meta["sdc_id"] = tokens[meta["sdc_id"]]
    meta["objects_of_interest"] = [tokens[k] for k in meta["objects_of_interest"]]
    meta["tracks_to_predict"] = {tokens[k]: v for k, v in meta["tracks_to_predict"].items()}
    path = tmp_path / "sd_tokens.pkl"
    path.write_bytes(pickle.dumps(sd))
    back = sn.read_scenarionet_file(path)
    assert back.tracks.num_tracks == original.tracks.num_tracks
    assert back.sdc_track_index == original.sdc_track_index
    assert back.tracks_to_predict == original.tracks_to_predict
    assert len(back.objects_of_interest) == len(original.objects_of_interest)
    h = back.tracks.heading[back.tracks.valid]
    assert h.min() >= -np.pi and h.max() < np.pi
    np.testing.assert_allclose(back.tracks.xy, original.tracks.xy, atol=1e-3)
    assert any("numbered in file order" in n for n in back.provenance.notes)


def test_2hz_record_is_resampled_to_10hz(tmp_path):
    """nuScenes runs at 2 Hz: the reader interpolates to 10 Hz and says so."""
    original = _bundled(SMALL_ID)
    sd = scenarionet_dict(original)
    keep = np.arange(0, original.num_steps, 5)  # 0, 0.5, ..., 9.0 s
    for track in sd["tracks"].values():
        track["state"] = {k: v[keep] for k, v in track["state"].items()}
    for dms in sd["dynamic_map_states"].values():
        dms["state"]["object_state"] = [dms["state"]["object_state"][i] for i in keep]
    sd["length"] = keep.size
    sd["metadata"].update(ts=original.timestamps_seconds[keep], timestep=0.5, current_time_index=2)
    path = tmp_path / "sd_2hz.pkl"
    path.write_bytes(pickle.dumps(sd))
    back = sn.read_scenarionet_file(path)
    assert back.provenance.resampled_from_hz == 2.0
    assert any("resampled from 2 Hz" in n for n in back.provenance.notes)
    assert back.num_steps == 91 and back.current_time_index == 10
    np.testing.assert_allclose(np.diff(back.timestamps_seconds), 0.1, atol=1e-9)
    # At the source steps the states are the source's; in between, linear interpolation stays
    # close to the 10 Hz original where the agent was valid throughout.
    both = back.tracks.valid[:, keep] & original.tracks.valid[:, keep]
    np.testing.assert_allclose(back.tracks.xy[:, keep][both], original.tracks.xy[:, keep][both], atol=1e-9)
    full = back.tracks.valid & original.tracks.valid
    err = np.linalg.norm(back.tracks.xy - original.tracks.xy, axis=-1)[full]
    assert err.max() < 0.5
    np.testing.assert_array_equal(back.signals.states[keep], original.signals.states[keep])


def test_database_listing_a_missing_file_is_one_line(tmp_path):
    write_scenarionet(tmp_path, [_bundled(SMALL_ID)])
    (tmp_path / f"sd_p4p_synth_{SMALL_ID}.pkl").unlink()
    with pytest.raises(InputError, match="not found") as info:
        list(sn.iter_scenarionet(tmp_path))
    assert "\n" not in str(info.value)
