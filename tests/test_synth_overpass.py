"""The generator's ``overpass`` ramps (issue 16): a ramp leaves and joins the road in a lane of
its own, so the generated traffic on ramp and through lanes never overlaps in the log itself.

Before, a ramp split off the outermost through lane at the stop line and merged into the
outermost out-lane: the two lanes overlap in plan for metres there, SUMO (separate edges) does
not see one from the other, and the logged boxes touched (bundled ``81feac7c119c82b1``: a car
queued 1.4 m ahead of another at 11 m/s)."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from p4p_sumo.converters.womd_reader import decode_scenario
from p4p_sumo.geometry import boxes_overlap, make_boxes
from p4p_sumo.scenario import ObjectType, Scenario, StateColumn
from p4p_sumo.sumo.road_levels import road_z_under_m
from p4p_sumo.synth.generate import generate_one
from p4p_sumo.synth.maps import generate_map


def logged_contacts(scenario: Scenario) -> list[tuple[int, int, int]]:
    """(step, track id, track id) of every two vehicles or cyclists whose logged boxes overlap
    at one road level (``boxes_overlap`` with the road heights under the boxes, as the loop)."""
    t = scenario.tracks
    rows = np.flatnonzero(np.isin(t.object_types, [ObjectType.VEHICLE, ObjectType.CYCLIST]))
    found = []
    for step in range(t.num_steps):
        r = rows[t.valid[rows, step]]
        st = t.states[r, step]
        boxes = make_boxes(st[:, StateColumn.X], st[:, StateColumn.Y], st[:, StateColumn.HEADING],
                           st[:, StateColumn.LENGTH], st[:, StateColumn.WIDTH])
        road_z = road_z_under_m(st)
        i, j = np.triu_indices(len(r), 1)
        hit = boxes_overlap(boxes[i], boxes[j], z_a=road_z[i], z_b=road_z[j])
        found += [(step, int(t.ids[r[a]]), int(t.ids[r[b]])) for a, b in zip(i[hit], j[hit])]
    return found


# Seed 2025 is the bundled hard file's: its scenarios 0 and 2 (81feac7c119c82b1) had contacts.
@pytest.mark.parametrize("index", [0, 2, 4])
def test_busy_overpass_traffic_has_no_logged_contacts(index):
    scenario = decode_scenario(generate_one(2025, index, kinds=("overpass",), traffic_profile="busy").record)
    assert logged_contacts(scenario) == []


@pytest.mark.parametrize("seed", range(6))
def test_ramps_part_from_and_join_the_through_lanes_a_lane_apart(seed):
    m = generate_map("overpass", np.random.default_rng(seed))
    lanes = m.road_map.lanes
    width = m.arms[0].lane_width_m
    ramps = [mv for mv in m.movements if mv.turn == "right"]
    through = [mv for mv in m.movements if mv.turn == "straight"]
    assert len(ramps) == 4 and through
    for ramp in ramps:
        # the ramp's own lanes: nothing else leaves its exit lane or enters its acceleration lane
        assert lanes[ramp.from_lane_id].exit_lanes == [ramp.lane_id]
        assert lanes[ramp.to_lane_id].entry_lanes == [ramp.lane_id]
        ramp_line = shapely.LineString(lanes[ramp.lane_id].polyline[:, :2])
        for mv in through:
            if mv.from_arm == ramp.from_arm or mv.to_arm == ramp.to_arm:
                # same level where they part or join: centre lines a lane width apart or more
                gap = ramp_line.distance(shapely.LineString(lanes[mv.lane_id].polyline[:, :2]))
                assert gap >= width - 1e-6, (seed, ramp.lane_id, mv.lane_id, gap)
