"""In plain ``sumo`` on a converted overpass, the road below loses no time to the bridge (issue 16).

The generated ``overpass`` map (p4p_sumo.synth.maps, seed 0): the road 162 -> 178 -> 172 (and
170 -> 190 -> 164 the other way) runs 5.4 m under the bridge 166 -> 184 -> 176 (174 -> 196 ->
168). Flows drive both roads for 5 minutes; SUMO's tripinfo ``timeLoss`` of the lower road's
vehicles is compared with a run on the same network without the upper road (netconvert
``--keep-edges.explicit`` of the lower road) carrying only the lower flows. The issue's bound:
no more than 10% more time lost. A 2-D converter (``VERTICAL_CLEARANCE_M = inf``: the
converter before heights) puts both roads into one junction, and the lower road's cars wait for
the bridge's (measured: 1.78 times the time lost, 1.03 s against 0.58 s a car).
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest
import sumolib

from p4p_sumo.converters import lane_graph
from p4p_sumo.converters.convert import convert_scenario, network_files
from p4p_sumo.synth.generate import _map_only_scenario
from p4p_sumo.synth.maps import generate_map

LOWER_ROAD = (("162", "178", "172"), ("170", "190", "164"))  # WOMD lane ids = SUMO edge ids here
UPPER_ROAD = (("166", "184", "176"), ("174", "196", "168"))
VEHICLES_PER_HOUR = 720  # per direction: a car every 5 s
FLOW_S = 300
MAX_EXTRA_TIME_LOSS = 0.10


def _converted_overpass(out_dir: Path) -> Path:
    scenario = _map_only_scenario("overpass00000000", generate_map("overpass", np.random.default_rng(0)), None)
    convert_scenario(scenario, out_dir, force=True)
    return network_files(scenario.scenario_id, out_dir).net


def _lower_road_time_loss_s(net: Path, chains, work: Path, tag: str) -> tuple[float, int]:
    """Mean tripinfo timeLoss (s) of the lower road's vehicles and their number, running ``sumo``
    on ``net`` with one flow per chain of ``chains`` (the lower road's first)."""
    flows = "".join(
        f'  <flow id="f{i}" begin="0" end="{FLOW_S}" vehsPerHour="{VEHICLES_PER_HOUR}" from="{chain[0]}" '
        f'to="{chain[-1]}" departSpeed="max" departLane="best"/>\n'
        for i, chain in enumerate(chains)
    )
    routes = work / f"{tag}.rou.xml"
    routes.write_text(f"<routes>\n{flows}</routes>\n")
    tripinfo = work / f"{tag}.tripinfo.xml"
    subprocess.run([sumolib.checkBinary("sumo"), "-n", str(net), "-r", str(routes), "--tripinfo-output", str(tripinfo),
                    "--no-step-log", "true", "--no-warnings", "true", "--seed", "0", "--end", str(FLOW_S + 100)],
                   check=True, capture_output=True)
    lower_flows = {f"f{i}" for i in range(len(LOWER_ROAD))}
    loss = [float(trip.timeLoss) for trip in sumolib.xml.parse_fast(str(tripinfo), "tripinfo", ["id", "timeLoss"])
            if trip.id.split(".")[0] in lower_flows]
    return float(np.mean(loss)), len(loss)


@pytest.fixture(scope="module")
def without_upper_road(tmp_path_factory) -> tuple[float, int]:
    """The reference: the lower road alone (the converted net with only its edges kept)."""
    work = tmp_path_factory.mktemp("lower_only")
    net = _converted_overpass(work)
    lower_only = work / "lower_only.net.xml"
    subprocess.run([sumolib.checkBinary("netconvert"), "-s", str(net), "-o", str(lower_only), "--keep-edges.explicit",
                    ",".join(edge for chain in LOWER_ROAD for edge in chain), "--no-warnings", "true"],
                   check=True, capture_output=True)
    return _lower_road_time_loss_s(lower_only, LOWER_ROAD, work, "without")


def test_the_lower_road_loses_no_time_to_the_bridge(without_upper_road, tmp_path):
    net = _converted_overpass(tmp_path)
    loss_s, cars = _lower_road_time_loss_s(net, LOWER_ROAD + UPPER_ROAD, tmp_path, "with")
    reference_s, reference_cars = without_upper_road
    assert cars == reference_cars >= 100  # every lower-road car arrived in both runs
    assert loss_s <= (1.0 + MAX_EXTRA_TIME_LOSS) * reference_s


def test_a_2d_converter_makes_the_lower_road_wait(without_upper_road, tmp_path, monkeypatch):
    """The measurement sees the failure it guards against."""
    monkeypatch.setattr(lane_graph, "VERTICAL_CLEARANCE_M", np.inf)
    net = _converted_overpass(tmp_path)
    loss_s, _ = _lower_road_time_loss_s(net, LOWER_ROAD + UPPER_ROAD, tmp_path, "with_2d")
    assert loss_s > (1.0 + MAX_EXTRA_TIME_LOSS) * without_upper_road[0]
