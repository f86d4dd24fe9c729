"""Who gives way to whom at a junction, pairwise, from SUMO's junction request
(``SumoLaneGraph.must_give_way``; issue 18).

Why pairwise: where a permissive left turn is green together with the oncoming traffic, the
converter makes both links ``g`` (a WOMD GO beside a green foe), so "this link has no right of
way" said nothing about two cars, and an oncoming through car was treated like the left turner
that must wait for it. All on the real netconvert cross net (junction at (1000, 2000)).
"""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.sumo.lane_graph import SumoLaneGraph
from tests.sumo_nets import build_cross_net


def _link(graph: SumoLaneGraph, from_edge: str, to_edge: str) -> int:
    """The internal lane that starts the junction link from ``from_edge`` to ``to_edge``."""
    start = graph.index[f"{from_edge}_0"]
    for internal in graph.successors[start]:
        lane = internal
        while graph.is_internal[lane]:  # a left turn has a second internal lane (its wait position)
            nxt = graph.successors[lane]
            if not nxt:
                break
            lane = nxt[0]
        if graph.lane_ids[lane] == f"{to_edge}_0":
            return internal
    raise AssertionError(f"no link {from_edge} -> {to_edge}")


@pytest.fixture(scope="module")
def nets(tmp_path_factory):
    return {kind: SumoLaneGraph.from_net_file(build_cross_net(tmp_path_factory.mktemp(kind), **kwargs))
            for kind, kwargs in (("tl", {"traffic_light": True}), ("prio", {}),
                                 ("allway", {"node_type": "allway_stop"}))}


def _all(graph: SumoLaneGraph, char: str) -> dict[str, str]:
    (tls_id,) = {tid for tid, _ in graph.link_signal.values()}
    return {tls_id: char * (1 + max(i for _, i in graph.link_signal.values()))}


def test_a_permissive_left_turn_gives_way_to_the_oncoming_through_car_not_the_other_way(nets):
    tl = nets["tl"]
    left, oncoming = _link(tl, "WC", "CN"), _link(tl, "EC", "CW")
    green = _all(tl, "g")  # both permissive: what the converter writes for a left beside green traffic
    assert not tl.has_right_of_way(oncoming, green)  # the old, per-link answer: no right of way
    assert tl.must_give_way(left, oncoming, green)
    assert not tl.must_give_way(oncoming, left, green)
    # Either part of the left turn (the second internal lane is where it waits) answers the same.
    wait_position = tl.successors[left][0]
    assert tl.is_internal[wait_position] and tl.link_start[wait_position] == left
    assert tl.must_give_way(wait_position, oncoming, green)


def test_a_protected_green_and_a_red_foe_give_no_order(nets):
    tl = nets["tl"]
    left, oncoming = _link(tl, "WC", "CN"), _link(tl, "EC", "CW")
    assert not tl.must_give_way(left, oncoming, _all(tl, "G"))  # a protected (G) link has right of way
    (tls_id, index) = tl.link_signal[oncoming]
    states = list(_all(tl, "g")[tls_id])
    states[index] = "r"
    red_oncoming = {tls_id: "".join(states)}
    assert tl.is_red(oncoming, red_oncoming) and not tl.must_give_way(left, oncoming, red_oncoming)
    # ... unless the oncoming car is committed (in the junction, or unable to stop): it clears.
    assert tl.must_give_way(left, oncoming, red_oncoming, other_committed=True)


def test_links_a_signal_never_shows_green_together_give_no_order(nets):
    """Crossing through movements wait for each other in a signalised junction's request or not
    at all: whichever way, never both ways at once, and the rule never makes both give way."""
    tl = nets["tl"]
    east, north = _link(tl, "WC", "CE"), _link(tl, "SC", "CN")
    green = _all(tl, "g")
    assert tl.are_foes(east, north)
    assert not (tl.must_give_way(east, north, green) and tl.must_give_way(north, east, green))


def test_the_minor_road_gives_way_to_the_major_road_and_an_all_way_stop_has_no_order(nets):
    prio, allway = nets["prio"], nets["allway"]
    minor, major = _link(prio, "WC", "CE"), _link(prio, "SC", "CN")
    assert prio.link_state[minor] == "m" and prio.link_state[major] == "M"
    assert prio.must_give_way(minor, major, {}) and not prio.must_give_way(major, minor, {})
    assert not prio.are_foes(_link(prio, "WC", "CE"), _link(prio, "EC", "CW"))  # opposite through lanes
    a, b = _link(allway, "WC", "CE"), _link(allway, "SC", "CN")
    assert not allway.must_give_way(a, b, {}) and not allway.must_give_way(b, a, {})


def test_the_junction_link_of_a_pose_is_the_link_start(nets):
    tl = nets["tl"]
    left = _link(tl, "WC", "CN")
    wait_position = tl.successors[left][0]
    shape = tl.shapes[wait_position]
    mid = shape[len(shape) // 2]
    heading = float(tl.heading_at(wait_position, 0.5 * tl.length_m[wait_position]))
    assert tl.first_junction_link(np.array([[900.0, 1998.4], mid]), np.array([0.0, heading])) == left
    assert tl.first_junction_link(np.array([[900.0, 1998.4]]), np.array([0.0])) is None
