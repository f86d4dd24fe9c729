"""Small SUMO networks the tests build with the real netconvert (no WOMD conversion involved),
for testing the lane graph and the planner on their own."""

from __future__ import annotations

import subprocess
from pathlib import Path

import sumolib

_NODES = """<nodes>
  <node id="C" x="1000" y="2000" type="priority"/>
  <node id="N" x="1000" y="2100"/><node id="S" x="1000" y="1900"/>
  <node id="E" x="1100" y="2000"/><node id="W" x="900" y="2000"/>
</nodes>
"""
_EDGES = """<edges>
  <edge id="WC" from="W" to="C" numLanes="1" speed="10.0"/><edge id="CW" from="C" to="W" numLanes="1" speed="10.0"/>
  <edge id="EC" from="E" to="C" numLanes="1" speed="10.0"/><edge id="CE" from="C" to="E" numLanes="1" speed="10.0"/>
  <edge id="NC" from="N" to="C" numLanes="1" speed="10.0"/><edge id="CN" from="C" to="N" numLanes="1" speed="10.0"/>
  <edge id="SC" from="S" to="C" numLanes="1" speed="10.0"/><edge id="CS" from="C" to="S" numLanes="1" speed="10.0"/>
</edges>
"""


def build_cross_net(directory: Path, traffic_light: bool = False, node_type: str = "priority") -> Path:
    """A 4-way junction at (1000, 2000) with 100 m one-lane arms, 10 m/s limits (``node_type``:
    priority, allway_stop, ...; ``traffic_light`` gives one link per connection)."""
    directory.mkdir(parents=True, exist_ok=True)
    node_type = "traffic_light" if traffic_light else node_type
    nodes = _NODES.replace('type="priority"', f'type="{node_type}"')
    (directory / "x.nod.xml").write_text(nodes)
    (directory / "x.edg.xml").write_text(_EDGES)
    net = directory / "x.net.xml"
    subprocess.run(
        [sumolib.checkBinary("netconvert"), "-n", str(directory / "x.nod.xml"), "-e", str(directory / "x.edg.xml"),
         "-o", str(net), "--no-turnarounds", "true", "--offset.disable-normalization", "true", "--no-warnings", "true"],
        check=True, capture_output=True,
    )
    return net


def build_net(directory: Path, nodes: dict[str, tuple[float, float]], edges: list[tuple[str, str, str]],
              speed_mps: float = 10.0) -> Path:
    """A network of one-lane edges ``(id, from node, to node)`` between ``nodes`` (id -> x, y),
    built by netconvert without turnarounds (no U-turn links)."""
    directory.mkdir(parents=True, exist_ok=True)
    node_xml = "".join(f'  <node id="{n}" x="{x}" y="{y}" type="priority"/>\n' for n, (x, y) in nodes.items())
    edge_xml = "".join(f'  <edge id="{e}" from="{a}" to="{b}" numLanes="1" speed="{speed_mps}"/>\n' for e, a, b in edges)
    (directory / "g.nod.xml").write_text(f"<nodes>\n{node_xml}</nodes>\n")
    (directory / "g.edg.xml").write_text(f"<edges>\n{edge_xml}</edges>\n")
    net = directory / "g.net.xml"
    subprocess.run(
        [sumolib.checkBinary("netconvert"), "-n", str(directory / "g.nod.xml"), "-e", str(directory / "g.edg.xml"),
         "-o", str(net), "--no-turnarounds", "true", "--offset.disable-normalization", "true", "--no-warnings", "true"],
        check=True, capture_output=True,
    )
    return net
