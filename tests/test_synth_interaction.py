"""The generator's interacting pair on maps whose movements chain several lanes (issue 16).

A roundabout's and a junction chain's movements drive several intersection lanes
(``Movement.path``). Comparing only each movement's first lane, the generator found no crossing
past a chain's first junction and nothing at all on a roundabout (whose entries never cross),
and fell back to the closest pair at the current step."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from p4p_sumo.synth.generate import generate_one
from p4p_sumo.synth.interaction import PET_MAX_S, conflict_points, path_polyline
from p4p_sumo.synth.maps import generate_map


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_chain_crossings_past_the_first_junction_are_candidates(seed):
    m = generate_map("junction_chain", np.random.default_rng(seed))
    lanes = m.road_map.lanes
    points = conflict_points(m)
    later = 0
    for (path_a, path_b), xy in points.items():
        for path in (path_a, path_b):  # the point lies on both paths
            assert shapely.LineString(path_polyline(m, path)).distance(shapely.Point(xy)) < 1e-6
        on_first = [shapely.LineString(lanes[p[0]].polyline[:, :2]).distance(shapely.Point(xy)) < 1e-6
                    for p in (path_a, path_b)]
        later += not all(on_first)
    assert later > 0  # some pair meets at a junction after the first of one of them


def test_roundabout_paths_meet_where_an_entry_joins_the_ring():
    m = generate_map("roundabout", np.random.default_rng(0))
    lanes = m.road_map.lanes
    points = conflict_points(m)
    assert points
    for (path_a, path_b), xy in points.items():
        # no crossing on a single-lane ring: every point is the start of a lane both paths drive
        shared = [lane for lane in path_a if lane in path_b and np.allclose(lanes[lane].polyline[0, :2], xy)]
        assert shared, (path_a, path_b)


@pytest.mark.parametrize("kind, index", [("junction_chain", 0), ("junction_chain", 2), ("roundabout", 0)])
def test_generated_pair_is_a_real_interaction(kind, index):
    result = generate_one(16, index, kinds=(kind,), traffic_profile="busy")
    assert result.pet_s <= PET_MAX_S  # a chosen conflict, not the closest-pair fallback (pet inf)
    if kind == "junction_chain":
        assert result.conflict  # the tracks themselves cross within PET_MAX_S
