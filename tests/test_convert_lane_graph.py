"""Lane classification, junction grouping, splits and repairs (no netconvert needed)."""

import numpy as np

from tests import convert_maps as cm
from p4p_sumo.converters.lane_graph import UnionFind, build_lane_graph, path_conflicts


def test_four_way_is_one_junction_with_every_movement():
    g = build_lane_graph(cm.four_way())
    assert list(g.junction_lanes) == ["J0"]
    assert len(g.junction_lanes["J0"]) == 12  # every turning lane is an intersection lane
    assert sorted(g.road_keys, key=int) == [str(k) for k in (10, 11, 12, 13, 20, 21, 22, 23)]
    movements = {(p.from_key, p.to_key) for p in g.paths}
    assert movements == {(str(10 + i), str(20 + j)) for i in range(4) for j in range(4) if i != j}
    assert all(len(p.via) == 1 for p in g.paths)


def test_four_way_conflicts_cross_and_merge():
    g = build_lane_graph(cm.four_way())
    conflicts = path_conflicts(g.lanes, g.paths)
    kinds = {k for *_, k in conflicts}
    assert kinds == {"cross", "merge"}
    names = {(g.paths[i].via[0], g.paths[j].via[0]) for i, j, _ in conflicts}
    # W->E straight (120) crosses S->N straight (131).
    assert ("120", "131") in names or ("131", "120") in names
    # Paths from one in-lane never conflict with each other.
    assert all(g.paths[i].from_key != g.paths[j].from_key for i, j, _ in conflicts)


def test_split_and_merge_outside_intersection_make_no_junction():
    g = build_lane_graph(cm.split_merge())
    assert g.junction_lanes == {}
    assert all(not p.intersection for p in g.lanes.values())
    # The split is one node (end of 1 = start of 2 and 3), the merge another.
    assert g.to_node["1"] == g.from_node["2"] == g.from_node["3"]
    assert g.to_node["2"] == g.to_node["3"] == g.from_node["4"]
    assert {(p.from_key, p.to_key) for p in g.paths} == {("1", "2"), ("1", "3"), ("2", "4"), ("3", "4")}


def test_through_lane_is_cut_into_stubs_and_an_intersection_part():
    g = build_lane_graph(cm.through_lane())
    assert g.repairs["split_through_lanes"] == [1]
    assert {"1.in", "1", "1.out"} <= set(g.lanes)
    assert g.lanes["1"].intersection and not g.lanes["1.in"].intersection
    assert g.junction_of_lane["1"] == g.junction_of_lane["11"]
    part = g.lanes["1"]
    # The stubs and the middle part cover the WOMD lane exactly.
    assert g.lanes["1.in"].s_range_m[1] == part.s_range_m[0]
    assert part.s_range_m[1] == g.lanes["1.out"].s_range_m[0]
    assert abs(g.lanes["1.out"].s_range_m[1] - 100.0) < 1e-6
    assert {(p.from_key, p.via, p.to_key) for p in g.paths} == {("1.in", ("1",), "1.out"), ("10", ("11",), "12")}


def test_crosswalk_piece_with_boundaries_joins_its_junction():
    g = build_lane_graph(cm.crosswalk_split())
    assert g.repairs["joined_into_junction"] == ["200"]
    assert g.lanes["200"].intersection
    assert any(p.via == ("120", "200", "201") and (p.from_key, p.to_key) == ("12", "20") for p in g.paths)


def test_dead_ends_keep_their_lanes():
    g = build_lane_graph(cm.dead_end())
    assert set(g.road_keys) == {"1", "2", "3", "4"}
    assert not any(p.from_key in ("2", "4") for p in g.paths)


def test_bike_lane_is_a_road_lane():
    g = build_lane_graph(cm.bike_lane())
    assert g.lanes["2"].is_bike and not g.lanes["2"].intersection


def test_signal_lanes_are_intersection_lanes():
    s = cm.four_way(signalised=True)
    g = build_lane_graph(s)
    for lid in ("120", "102", "131", "113"):
        assert g.lanes[lid].signalised and g.lanes[lid].intersection


def test_broken_geometry_is_repaired_and_reported():
    g = build_lane_graph(cm.broken_map())
    dropped = {d["lane"] for d in g.repairs["dropped_lanes"]}
    assert dropped == {3, 4}
    assert g.repairs["removed_points"] >= 3  # the NaN and the duplicated points
    assert g.repairs["removed_links"] >= 3  # 999, 777 and the link from dropped lane 3
    assert g.repairs["symmetrised_links"] >= 1  # 2 -> 5 was known to 2 only
    assert np.all(np.isfinite(g.lanes["1"].xy))
    steps = np.linalg.norm(np.diff(g.lanes["1"].xy, axis=0), axis=1)
    assert steps.min() > 1e-3
    assert g.lanes["5"].entries == ["2"]


def test_union_find_is_deterministic():
    uf = UnionFind()
    uf.union(("L", "5"), ("L", "3"))
    uf.union(("L", "9"), ("L", "5"))
    assert uf.find(("L", "9")) == uf.find(("L", "3")) == ("L", "3")
