"""The generator's ``busy`` traffic profile (issue 16, "Traffic"): more tracks, pedestrian
groups, rows of parked cars off the lanes, and fragmented tracks as WOMD has them; the
``normal`` profile is the original generator's, byte for byte."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from p4p_sumo.converters.womd_reader import decode_scenario
from p4p_sumo.scenario import ObjectType, StateColumn
from p4p_sumo.synth.fragments import fragment_tracks
from p4p_sumo.synth.generate import generate_one
from p4p_sumo.synth.profiles import TRAFFIC_PROFILES, TrafficProfile

XY = [StateColumn.X, StateColumn.Y]


@pytest.fixture(scope="module")
def busy_and_normal():
    # arterial: the kind with the most lanes and arms' length (index 4 of the default deal)
    return (decode_scenario(generate_one(5, 4, traffic_profile="busy").record),
            decode_scenario(generate_one(5, 4, traffic_profile="normal").record))


def _speed(states):
    return np.hypot(states[..., StateColumn.VX], states[..., StateColumn.VY])


def _lanes(scenario) -> shapely.MultiLineString:
    return shapely.MultiLineString([lane.polyline[:, :2] for lane in scenario.road_map.lanes.values()
                                    if len(lane.polyline) >= 2])


def _parked_rows(scenario) -> list[int]:
    """Vehicles that stand still through the whole record more than 3 m from every lane centre
    (a queued car stands on its lane)."""
    t, lanes = scenario.tracks, _lanes(scenario)
    return [i for i in range(t.num_tracks) if t.object_types[i] == ObjectType.VEHICLE and t.valid[i].all()
            and np.all(_speed(t.states[i]) == 0.0) and np.ptp(t.states[i][:, XY], axis=0).max() == 0.0
            and lanes.distance(shapely.Point(t.states[i, 0][XY])) > 3.0]


def test_busy_is_deterministic_and_much_busier(busy_and_normal):
    busy, normal = busy_and_normal
    assert generate_one(5, 4, traffic_profile="busy").record == generate_one(5, 4, traffic_profile="busy").record
    assert busy.tracks.num_tracks >= 2 * normal.tracks.num_tracks
    assert busy.tracks.valid.sum(axis=0).min() >= 90  # the benchmark scene issue 19 asks for


def test_parked_cars_stand_off_every_lane_and_are_never_the_ego(busy_and_normal):
    busy, normal = busy_and_normal
    parked = _parked_rows(busy)
    assert len(parked) >= 20 and _parked_rows(normal) == []
    assert busy.sdc_track_index not in parked
    # no parked box touches a lane: centre line to box centre at least half a lane (1.5 m of the
    # narrowest) plus half the car's width, whichever way the car stands
    lanes = _lanes(busy)
    for i in parked:
        centre = busy.tracks.states[i, 0]
        assert lanes.distance(shapely.Point(centre[XY])) >= 1.5 + centre[StateColumn.WIDTH] / 2


def test_busy_has_fragmented_tracks():
    """A vehicle track that ends inside the record and a new id of the same size that starts
    within three steps on its position (the stop4 scene of seed 5 has three)."""
    t = decode_scenario(generate_one(5, 1, traffic_profile="busy").record).tracks
    last = np.array([np.flatnonzero(v)[-1] for v in t.valid])
    first = np.array([np.flatnonzero(v)[0] for v in t.valid])
    size = [StateColumn.LENGTH, StateColumn.WIDTH]
    pairs = []
    for a in np.flatnonzero((t.object_types == ObjectType.VEHICLE) & (last < t.valid.shape[1] - 1)):
        for b in np.flatnonzero((first > last[a]) & (first <= last[a] + 3)):
            steps = first[b] - last[a]
            ahead = t.states[a, last[a]][XY] + steps * 0.1 * t.states[a, last[a]][[StateColumn.VX, StateColumn.VY]]
            if np.hypot(*(t.states[b, first[b]][XY] - ahead)) < 1.0 and np.allclose(t.states[a, last[a]][size], t.states[b, first[b]][size]):
                pairs.append((a, b))
    assert len(pairs) >= 2


def test_fragment_tracks_splits_a_moving_car_into_two_ids():
    states = np.zeros((2, 40, 9))
    states[:, :, StateColumn.X] = np.arange(40.0)
    states[:, :, StateColumn.VX] = 10.0
    valid = np.ones((2, 40), dtype=bool)
    types = np.array([ObjectType.VEHICLE, ObjectType.VEHICLE], dtype=np.int8)
    out, out_valid, out_types, splits = fragment_tracks(states, valid, types, {1}, 1.0, np.random.default_rng(0))
    assert len(splits) == 1 and splits[0][0] == 0 and len(out_types) == 3  # row 1 is protected
    old, new = out_valid[0], out_valid[2]
    assert not (old & new).any() and old.sum() >= 8 and new.sum() >= 8
    assert np.flatnonzero(new)[0] - np.flatnonzero(old)[-1] in (1, 2, 3)
    assert np.array_equal(out_valid[1], valid[1])
    assert fragment_tracks(states, valid, types, set(), 0.0, np.random.default_rng(0))[3] == []


def test_profiles_validate():
    for profile in TRAFFIC_PROFILES.values():
        profile.validate()
    with pytest.raises(ValueError, match="fragmented_share"):
        TrafficProfile("x", fragmented_share=1.5).validate()
