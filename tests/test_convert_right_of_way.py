"""SUMO's junction logic follows the WOMD conflicts, not netconvert's guess from edge directions.

The case: the generated skewed four-way of the bundled set (seed 2024, index 3, scenario
467cf55a342b7731), where netconvert makes foes of two left turns, ``168->176->175`` and
``172->182->171``, whose WOMD paths never meet (the real sample has four such pairs; the
bundled set three in 15). On today's code before the rewrite (``converters/right_of_way.py``)
the report reads ``false_conflicts`` 1 and in SUMO one of the two turning cars waits for the
other; after it, neither waits for the other, while a true foe still makes a car wait. And
the other way round: on a two-lane skewed four-way netconvert misses crossings; after the
rewrite a car yields where before both drove on.
"""

from __future__ import annotations

import libsumo
import pytest
from lxml import etree

from p4p_sumo.converters import convert as convert_module
from p4p_sumo.converters.convert import convert_scenario, network_files
from p4p_sumo.converters.lane_graph import build_lane_graph, path_conflicts
from p4p_sumo.converters.right_of_way import RightOfWayEdit, rewrite_junction_logic
from p4p_sumo.converters.womd_reader import decode_scenario
from p4p_sumo.synth.generate import generate_one

FALSE_PAIR = ("168->176->175", "172->182->171")


@pytest.fixture(scope="module")
def skew4():
    return decode_scenario(generate_one(2024, 3).record)


def _convert_both(scenario, tmp_path_factory):
    """The converted net, and the same conversion with netconvert's request table left as is."""
    fixed = tmp_path_factory.mktemp("fixed")
    raw = tmp_path_factory.mktemp("raw")
    report = convert_scenario(scenario, fixed)
    mp = pytest.MonkeyPatch()
    mp.setattr(convert_module, "rewrite_junction_logic", lambda *a, **k: RightOfWayEdit())
    try:
        raw_report = convert_scenario(scenario, raw)
    finally:
        mp.undo()
    return ((report, network_files(scenario.scenario_id, fixed)),
            (raw_report, network_files(scenario.scenario_id, raw)))


@pytest.fixture(scope="module")
def nets(skew4, tmp_path_factory):
    return _convert_both(skew4, tmp_path_factory)


def _pair_names(report):
    return {(p["a"], p["b"]) for p in report["false_conflict_pairs"]}


def test_netconvert_alone_makes_a_false_foe(nets):
    _, (raw_report, _) = nets
    assert raw_report["false_conflicts"] == 1 and _pair_names(raw_report) == {FALSE_PAIR}


def test_rewritten_net_has_no_false_and_no_missed_foe(nets):
    (report, files), _ = nets
    assert report["false_conflicts"] == 0 and report["false_conflict_pairs"] == []
    assert report["conflict_coverage"] == 1.0
    assert report["right_of_way"]["removed_false_foes"] == [list(FALSE_PAIR)]
    assert report["path_error_max_m"] <= 0.05 and report["connectivity"] == 1.0


def test_rewrite_is_idempotent_and_deterministic(nets, skew4, tmp_path):
    (_, files), _ = nets
    graph = build_lane_graph(skew4)
    before = files.net.read_bytes()
    edit = rewrite_junction_logic(files.net, graph.paths, path_conflicts(graph.lanes, graph.paths))
    assert edit.removed == [] and edit.added == []
    assert files.net.read_bytes() == before
    again = convert_scenario(skew4, tmp_path)
    assert network_files(skew4.scenario_id, tmp_path).net.read_bytes() == before
    assert again["false_conflicts"] == 0


def _junction_rows(net_path):
    root = etree.parse(str(net_path)).getroot()
    return {(j.get("id"), int(r.get("index"))): (r.get("foes"), r.get("response"))
            for j in root.iterfind("junction") for r in j.iterfind("request")}


def test_only_the_false_pair_bits_change(nets):
    (_, fixed), (_, raw) = nets
    a, b = _junction_rows(fixed.net), _junction_rows(raw.net)
    assert a.keys() == b.keys()
    changed = {k for k in a if a[k] != b[k]}
    assert len(changed) == 2  # the two links of the false pair, nothing else


def _arrival_s(files, vehicles: dict[str, tuple[str, str]], probe: str) -> float:
    """Seconds until ``probe`` enters its out-edge; ``probe`` departs 25 m before the junction,
    the others 35 m (they reach it 1.25 s later: a car that yields to them must wait), all at
    8 m/s on their ``(in-edge, out-edge)``."""
    length = {lane.get("id"): float(lane.get("length"))
              for lane in etree.parse(str(files.net)).getroot().iter("lane")}
    routes = files.folder / "probe.rou.xml"
    lines = ['<routes>', '<vType id="car" length="4.5" minGap="2" sigma="0"/>']
    for vid, (frm, to) in vehicles.items():
        lines.append(f'<route id="r_{vid}" edges="{frm} {to}"/>')
    for vid, (frm, _) in vehicles.items():
        pos = max(0.0, length[f"{frm}_0"] - (25.0 if vid == probe else 35.0))
        lines.append(f'<vehicle id="{vid}" type="car" route="r_{vid}" depart="0" '
                     f'departPos="{pos:.2f}" departSpeed="8"/>')
    lines.append("</routes>")
    routes.write_text("\n".join(lines))
    libsumo.start(["sumo", "-n", str(files.net), "-r", str(routes), "--step-length", "0.1",
                   "--no-step-log", "true", "--no-warnings", "true", "--collision.action", "none"])
    try:
        target = vehicles[probe][1]
        for step in range(600):
            libsumo.simulationStep()
            if probe in libsumo.vehicle.getIDList() and libsumo.vehicle.getRoadID(probe) == target:
                return step * 0.1
        return float("inf")
    finally:
        libsumo.close()


def _edges(name: str) -> tuple[str, str]:
    parts = name.split("->")
    return parts[0], parts[-1]


def _delays_s(files, pair: tuple[str, str]) -> list[float]:
    """How much later each path's car leaves the junction when the other path's car comes too."""
    a, b = _edges(pair[0]), _edges(pair[1])
    delays = []
    for probe, mine, other in (("a", a, b), ("b", b, a)):
        alone = _arrival_s(files, {probe: mine}, probe)
        both = _arrival_s(files, {probe: mine, "other": other}, probe)
        delays.append(both - alone)
    return delays


@pytest.mark.parametrize("which", ["raw", "fixed"])
def test_false_foe_makes_a_car_wait_only_in_netconvert_net(nets, which):
    (_, fixed), (_, raw) = nets
    delays = _delays_s(raw if which == "raw" else fixed, FALSE_PAIR)
    if which == "raw":
        assert max(delays) >= 1.5  # one of the two left turns waits for the other
    else:
        assert max(delays) <= 0.1  # neither does


def test_a_true_foe_still_makes_a_car_wait(nets, skew4):
    (_, files), _ = nets
    graph = build_lane_graph(skew4)
    root = etree.parse(str(files.net)).getroot()
    state = {(c.get("from"), c.get("to")): c.get("state") for c in root.iterfind("connection")}
    # A crossing of a minor link (state m) with a major one (M): the minor car must wait.
    for i, j, kind in path_conflicts(graph.lanes, graph.paths):
        pi, pj = graph.paths[i], graph.paths[j]
        si, sj = state.get((pi.from_key, pi.to_key)), state.get((pj.from_key, pj.to_key))
        if kind == "cross" and {si, sj} == {"m", "M"}:
            minor, major = (pi, pj) if si == "m" else (pj, pi)
            break
    else:
        pytest.fail("no minor/major crossing in the skewed four-way")
    mine, other = (minor.from_key, minor.to_key), (major.from_key, major.to_key)
    alone = _arrival_s(files, {"a": mine}, "a")
    both = _arrival_s(files, {"a": mine, "other": other}, "a")
    assert both - alone >= 1.5


#: A two-lane skewed four-way of the bundled set (seed 2024, index 13): netconvert alone misses
#: 4 crossings of its turns (conflict_coverage 0.88; ``synth`` used to reject such a map and
#: draw another). This pair: a left turn across the opposite approach's path.
MISSED_PAIR = ("264->277->272", "270->283->269")


@pytest.fixture(scope="module")
def skew4_two_lane_nets(tmp_path_factory):
    return _convert_both(decode_scenario(generate_one(2024, 13).record), tmp_path_factory)


def test_a_missed_crossing_is_added_and_one_car_yields(skew4_two_lane_nets):
    (report, fixed), (raw_report, raw) = skew4_two_lane_nets
    assert raw_report["conflict_coverage"] < 0.99
    assert {"a": MISSED_PAIR[0], "b": MISSED_PAIR[1], "kind": "cross"} in raw_report["missed_conflicts"]
    assert report["conflict_coverage"] == 1.0 and list(MISSED_PAIR) in report["right_of_way"]["added_missed_foes"]
    assert max(_delays_s(raw, MISSED_PAIR)) <= 0.1  # netconvert's table: both drive on
    assert max(_delays_s(fixed, MISSED_PAIR)) >= 1.5  # rewritten: one waits for the other
