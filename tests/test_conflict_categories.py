"""Scenario conflict categories (paper Table I): the rules on hand-built intersections, the
bundled set's table, the cache and the ``conflicts`` command."""

from __future__ import annotations

import json

import numpy as np
import pytest

from p4p_sumo.scenario import ObjectType, SignalState, TrafficSignals
from p4p_sumo.evaluation import conflict_categories as cc
from p4p_sumo.cli import main
from p4p_sumo.evaluation.conflict_categories import ConflictCategory, categorize_scenario
from tests.convert_maps import NUM_STEPS, four_way_lanes, make_scenario, track_along

# four_way_lanes: arm 0 E, 1 N, 2 W, 3 S; turning lane 100 + 10*i + j from arm i to arm j.
WE, SN, EW = 120, 131, 102


def _path(lanes, in_xy, out_xy, i, j):
    return np.vstack([in_xy[i], lanes[100 + 10 * i + j].polyline[1:, :2], out_xy[j][1:]])


def _scenario(agents_spec, signals=None, ooi=(100, 101)):
    """agents_spec: (arm_from, arm_to, speed m/s, start offset m) per vehicle, ids 100, 101, ..."""
    lanes, in_xy, out_xy, _ = four_way_lanes()
    agents = []
    for i, j, speed, offset in agents_spec:
        xy, h = track_along(_path(lanes, in_xy, out_xy, i, j), speed, start_offset_m=offset)
        agents.append((ObjectType.VEHICLE, xy, h, 4.5, 1.9))
    scenario = make_scenario("cat_test", lanes, agents, signals)
    scenario.objects_of_interest = list(ooi)
    return scenario


def _signals(we_state_until_44, sn_state_until_44):
    """W->E and S->N straight lanes: one state for steps 0-44, the other afterwards."""
    states = np.zeros((NUM_STEPS, 2), dtype=np.int8)
    states[:45, 0], states[45:, 0] = we_state_until_44, sn_state_until_44
    states[:45, 1], states[45:, 1] = sn_state_until_44, we_state_until_44
    return TrafficSignals(np.array([WE, SN], dtype=np.int64), states, np.zeros((2, 3)))


def test_parallel_opposite_lanes_do_not_conflict():
    result = categorize_scenario(_scenario([(2, 0, 8.0, 5.0), (0, 2, 8.0, 5.0)]))
    assert result.category is ConflictCategory.NONE
    assert result.source == "objects_of_interest" and result.pairs == ()


def test_crossing_without_signals_is_non_trivial():
    # W->E fast (at the centre around step 35), S->N slow (around step 80).
    result = categorize_scenario(_scenario([(2, 0, 10.0, 5.0), (3, 1, 5.0, 0.0)]))
    assert result.category is ConflictCategory.NON_TRIVIAL
    (pair,) = result.pairs
    assert (pair.track_a, pair.track_b) == (100, 101)
    assert 25 <= pair.crossing_step <= 40  # the W->E car reaches the S->N path first


def test_crossing_with_a_red_for_one_agent_is_traffic_light():
    # At the crossing step (~30) W->E shows GO and S->N shows STOP: the light settles it.
    signals = _signals(SignalState.GO, SignalState.STOP)
    result = categorize_scenario(_scenario([(2, 0, 10.0, 5.0), (3, 1, 5.0, 0.0)], signals))
    assert result.category is ConflictCategory.TRAFFIC_LIGHT


def test_crossing_with_both_green_is_non_trivial():
    states = np.full((NUM_STEPS, 2), SignalState.GO, dtype=np.int8)
    signals = TrafficSignals(np.array([WE, SN], dtype=np.int64), states, np.zeros((2, 3)))
    result = categorize_scenario(_scenario([(2, 0, 10.0, 5.0), (3, 1, 5.0, 0.0)], signals))
    assert result.category is ConflictCategory.NON_TRIVIAL


def test_arrow_stop_and_flashing_stop_count_as_stop():
    for stop in (SignalState.ARROW_STOP, SignalState.FLASHING_STOP):
        signals = _signals(SignalState.GO, stop)
        result = categorize_scenario(_scenario([(2, 0, 10.0, 5.0), (3, 1, 5.0, 0.0)], signals))
        assert result.category is ConflictCategory.TRAFFIC_LIGHT, stop


def test_leader_on_the_followers_path_is_blocking():
    # Same path, the leader 15 m ahead: at the current step it stands on the follower's future path.
    result = categorize_scenario(_scenario([(2, 0, 8.0, 20.0), (2, 0, 8.0, 5.0)]))
    assert result.category is ConflictCategory.BLOCKING


def test_without_objects_of_interest_the_ego_meets_everyone_and_the_hardest_wins():
    # No objects of interest: the ego (the SDC, track 100) against every other agent; one
    # agent blocks it (its leader), another crosses it: non-trivial wins.
    scenario = _scenario([(2, 0, 8.0, 5.0), (2, 0, 8.0, 20.0), (3, 1, 4.0, 0.0), (0, 2, 8.0, 5.0)], ooi=())
    result = categorize_scenario(scenario)
    assert result.source == "ego"
    by_other = {p.track_b: p.category for p in result.pairs}
    assert by_other == {101: ConflictCategory.BLOCKING, 102: ConflictCategory.NON_TRIVIAL}
    assert result.category is ConflictCategory.NON_TRIVIAL


def test_category_keys_round_trip_and_order_by_hardness():
    assert [c.key for c in ConflictCategory] == ["none", "blocking", "traffic-light", "non-trivial"]
    assert all(ConflictCategory.from_key(c.key) is c for c in ConflictCategory)
    with pytest.raises(ValueError, match="known: none, blocking"):
        ConflictCategory.from_key("trivial")


def _write_one_of_each(path):
    """Five hand-built scenarios whose categories follow from the rules above (same cases as the
    tests before): none, blocking, traffic light and two non-trivial ones. Returns their ids by
    category."""
    from p4p_sumo.converters.tfrecord import write_records
    from p4p_sumo.synth.records import scenario_bytes

    cases = {
        "cat-none": ([(2, 0, 8.0, 5.0), (0, 2, 8.0, 5.0)], None),
        "cat-blocking": ([(2, 0, 8.0, 20.0), (2, 0, 8.0, 5.0)], None),
        "cat-light": ([(2, 0, 10.0, 5.0), (3, 1, 5.0, 0.0)], _signals(SignalState.GO, SignalState.STOP)),
        "cat-cross-1": ([(2, 0, 10.0, 5.0), (3, 1, 5.0, 0.0)], None),
        "cat-cross-2": ([(0, 2, 10.0, 5.0), (1, 3, 5.0, 0.0)], None),
    }
    records = []
    for sid, (spec, signals) in cases.items():
        scenario = _scenario(spec, signals)
        scenario.scenario_id = sid
        records.append(scenario_bytes(scenario))
    write_records(path, records)
    return {"none": ["cat-none"], "blocking": ["cat-blocking"], "traffic-light": ["cat-light"],
            "non-trivial": ["cat-cross-1", "cat-cross-2"]}


def test_table_one_counts_each_category_and_caches(tmp_path, monkeypatch):
    from p4p_sumo.converters.dataset import index_entries

    path = tmp_path / "cases.tfrecord"
    expected = _write_one_of_each(path)
    entries = index_entries([str(path)])
    cache = cc.CategoryCache(tmp_path / "cache")
    table = cc.category_table(cc.categorize_entries(entries, cache=cache))
    assert table.scenario_ids == expected
    assert table.counts == {"none": 1, "blocking": 1, "traffic-light": 1, "non-trivial": 2}
    assert table.share("non-trivial") == pytest.approx(2 / 5)
    # A second pass comes from the cache: nothing is decoded or recomputed.
    monkeypatch.setattr(cc, "categorize_scenario", lambda s: pytest.fail("recomputed a cached category"))
    again = cc.category_table(cc.categorize_entries(entries, cache=cache))
    assert again == table


def test_conflicts_command_json_and_list(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("P4P_SUMO_CACHE", str(tmp_path / "cache"))
    path = tmp_path / "cases.tfrecord"
    expected = _write_one_of_each(path)
    listing = tmp_path / "categories.json"
    rc = main(["conflicts", "--data", str(path), "--json", "--write-list", str(listing)])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    assert out["num_scenarios"] == 5
    assert out["counts"] == {k: len(v) for k, v in expected.items()}
    assert out["scenarios"] == expected
    assert json.loads(listing.read_text()) == out["scenarios"]
    rc = main(["conflicts", "--data", str(path)])
    text = capsys.readouterr().out
    assert rc == 0 and "trivial, traffic light" in text and "non-trivial (2):" in text


def test_every_bundled_scenario_is_categorised():
    """The bundled set (docs/compare.md lists its table): every scenario gets one category."""
    from p4p_sumo.converters.dataset import index_entries

    entries = index_entries(None)
    table = cc.category_table(cc.categorize_entries(entries))
    assert table.total == len(entries) > 0
    assert sorted(sid for ids in table.scenario_ids.values() for sid in ids) == sorted(e.scenario_id for e in entries)
