"""Generated scenarios: real schema, SUMO-made tracks, interacting pair, determinism, CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest

from p4p_sumo.scenario import ObjectType, StateColumn
from p4p_sumo.synth.generate import generate_one, write_scenarios
from p4p_sumo.synth.interaction import crossing_conflict
from p4p_sumo.synth.maps import DEFAULT_KINDS
from p4p_sumo.converters.womd_reader import decode_scenario, iter_scenarios
from p4p_sumo.cli import main

SEED = 11


@pytest.fixture(scope="module")
def results():
    """One scenario of every kind (index i gets kind i)."""
    return [generate_one(SEED, i) for i in range(len(DEFAULT_KINDS))]


def test_every_kind_reads_like_real_data(results):
    assert [r.kind for r in results] == list(DEFAULT_KINDS)
    for r in results:
        s = decode_scenario(r.record)
        assert s.scenario_id == r.scenario_id and len(s.scenario_id) == 16
        assert s.num_steps == 91 and s.current_time_index == 10
        assert np.allclose(np.diff(s.timestamps_seconds), 0.1)
        t = s.tracks
        assert t.valid[s.sdc_track_index, 10] and s.sdc_track_index == t.num_tracks - 1
        assert t.object_types[s.sdc_track_index] == ObjectType.VEHICLE
        assert 2 <= len(s.tracks_to_predict) <= 8 and len(set(s.tracks_to_predict)) == len(s.tracks_to_predict)
        assert s.sdc_track_index not in s.tracks_to_predict
        assert all(t.valid[i, 10] for i in s.tracks_to_predict)
        assert len(s.objects_of_interest) == 2
        pair = [t.index_of(i) for i in s.objects_of_interest]
        assert pair == s.tracks_to_predict[:2]
        assert len(set(t.ids.tolist())) == t.num_tracks
        # Sizes vary per agent.
        lengths = t.states[t.valid][:, StateColumn.LENGTH]
        assert np.unique(np.round(lengths, 3)).size > 3
        signalised = r.kind in ("signal4", "arterial")
        assert (s.signals.num_lanes > 0) == signalised
        if signalised:
            assert set(s.signals.lane_ids.tolist()) <= set(s.road_map.lanes)
        else:
            assert s.road_map.stop_signs


def test_tracks_are_box_centres_moving_along_their_heading(results):
    for r in results:
        t = decode_scenario(r.record).tracks
        vehicles = t.object_types != ObjectType.PEDESTRIAN
        xy, v = t.xy[vehicles], t.valid[vehicles]
        both = v[:, 1:] & v[:, :-1]
        step = np.diff(xy, axis=1)[both]
        vel = t.states[vehicles][:, 1:, StateColumn.VX:StateColumn.VY + 1][both]
        moving = np.hypot(*vel.T) > 3.0
        # Displacement over a step equals the logged velocity times 0.1 s (SUMO's Euler update).
        assert np.allclose(step[moving], 0.1 * vel[moving], atol=0.15)
        heading = t.heading[vehicles][:, 1:][both][moving]
        assert np.allclose(np.cos(heading) * vel[moving, 0] + np.sin(heading) * vel[moving, 1],
                           np.hypot(*vel[moving].T), rtol=1e-3, atol=1e-3)


def test_agents_stay_on_the_map_lanes(results):
    import shapely

    for r in results:
        s = decode_scenario(r.record)
        lanes = shapely.MultiLineString([l.polyline[:, :2] for l in s.road_map.lanes.values()])
        t = s.tracks
        sel = t.valid & (t.object_types != ObjectType.PEDESTRIAN)[:, None]
        d = shapely.distance(lanes, shapely.points(t.xy[sel]))
        # Box centres ride the lane centre lines (SUMO follows the converted WOMD shapes).
        assert np.percentile(d, 99) < 0.3, r.kind


def test_same_seed_same_bytes_and_different_seed_differs(results):
    again = generate_one(SEED, 2)
    assert again.record == results[2].record
    assert generate_one(SEED + 1, 2).record != results[2].record


def test_conflict_measure_matches_generation(results):
    for r in results:
        s = decode_scenario(r.record)
        assert crossing_conflict(s) == r.conflict
    assert sum(r.conflict for r in results) >= 3


def test_cli_writes_listable_identical_files(tmp_path, capsys):
    out1, out2 = tmp_path / "a", tmp_path / "b"
    assert main(["synth", "--out", str(out1), "--count", "5", "--seed", "1", "--workers", "1"]) == 0
    assert main(["synth", "--out", str(out2), "--count", "5", "--seed", "1", "--workers", "2",
                 "--per-file", "3"]) == 0
    files1 = sorted(out1.iterdir())
    assert [f.name for f in files1] == ["synth-1.tfrecord-00000-of-00001"]
    capsys.readouterr()
    assert main(["scenarios", "--data", str(out1), "--json"]) == 0
    listed = json.loads(capsys.readouterr().out)
    assert len(listed) == 5
    recs1 = [s.scenario_id for s in iter_scenarios(files1[0])]
    recs2 = [s.scenario_id for f in sorted(out2.iterdir()) for s in iter_scenarios(f)]
    assert recs1 == recs2 == [e["scenario_id"] for e in listed]
    # Byte-identical: rewriting the same shards from the second run's records matches the first.
    write_scenarios(tmp_path / "c", 5, 1, workers=1)
    assert (tmp_path / "c" / files1[0].name).read_bytes() == files1[0].read_bytes()


def test_cli_rejects_bad_count(tmp_path, capsys):
    assert main(["synth", "--out", str(tmp_path), "--count", "0"]) == 2
    assert "--count" in capsys.readouterr().err
