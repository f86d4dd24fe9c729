"""Write a ``LaneGraph`` as SUMO plain XML (nod/edg/con/tll) and build the net with netconvert.

Why plain XML and these options (measured; ``docs/converter.md``, "Design", steps 5-9): every
road lane is a one-lane edge with ``spreadType="center"`` and the WOMD polyline as shape, every
junction path a ``<connection>`` whose ``shape`` is the WOMD intersection-lane polyline, one node
per intersection; netconvert then keeps the geometry (``--offset.disable-normalization``,
``--geometry.remove false``, ``--plain.extend-edge-shape false``, ``--junctions.endpoint-shape``)
and computes the junction logic (which connections are foes) from those shapes.

Signals: every WOMD signal-controlled lane is one traffic-light link index of its junction;
connections through a controlled lane share its index. The program written to the ``.tll.xml``
replays the logged WOMD states (one phase per run of identical steps), so a plain ``sumo`` run
shows the logged lights; a co-simulation sets each step's state from ``<id>.tls.json``.
"""

from __future__ import annotations

import os
import re
import subprocess
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import shapely
import sumolib

from p4p_sumo.errors import InputError
from p4p_sumo.converters.lane_graph import LaneGraph, make_lines, path_conflicts, path_polyline
from p4p_sumo.scenario import STEP_S, Scenario, SignalState

#: Douglas-Peucker tolerance for shapes: under 1 cm deviation, a quarter of the points.
SIMPLIFY_TOLERANCE_M = 0.02
#: Speed where WOMD has none (0 mph): 50 km/h for roads, 20 km/h for bike lanes.
DEFAULT_SPEED_MPS = 13.89
DEFAULT_BIKE_SPEED_MPS = 5.56

NETCONVERT_OPTIONS = (
    "--offset.disable-normalization", "true",
    "--no-turnarounds", "true",
    "--geometry.remove", "false",
    "--junctions.endpoint-shape", "true",
    "--plain.extend-edge-shape", "false",
    # On by default: shifts lane ends sideways where WOMD lanes overlap at a junction (1.5 m).
    "--geometry.avoid-overlap", "false",
    "--tls.discard-simple", "false",
    "--no-warnings", "false",
)

#: WOMD signal state -> SUMO link state. GO is 'G' unless a conflicting link is green too
#: (then 'g': yield, as a permissive turn does); UNKNOWN and uncontrolled links are 'O'
#: (no signal: the junction's own right of way).
_SIGNAL_CHAR = {
    SignalState.UNKNOWN: "O",
    SignalState.ARROW_STOP: "r",
    SignalState.ARROW_CAUTION: "y",
    SignalState.ARROW_GO: "G",
    SignalState.STOP: "r",
    SignalState.CAUTION: "y",
    SignalState.GO: "G",
    SignalState.FLASHING_STOP: "s",
    SignalState.FLASHING_CAUTION: "o",
}


class NetconvertError(InputError):
    """netconvert rejected the generated plain XML (message names the scenario)."""


@dataclass
class NetworkFiles:
    """Paths of one converted network (all in one folder, named after the scenario)."""

    folder: Path
    scenario_id: str

    def _p(self, suffix: str) -> Path:
        return self.folder / f"{self.scenario_id}{suffix}"

    @property
    def nod(self) -> Path:
        return self._p(".nod.xml")

    @property
    def edg(self) -> Path:
        return self._p(".edg.xml")

    @property
    def con(self) -> Path:
        return self._p(".con.xml")

    @property
    def tll(self) -> Path:
        return self._p(".tll.xml")

    @property
    def net(self) -> Path:
        return self._p(".net.xml")

    @property
    def rou(self) -> Path:
        return self._p(".rou.xml")

    @property
    def poly(self) -> Path:
        return self._p(".poly.xml")

    @property
    def sumocfg(self) -> Path:
        return self._p(".sumocfg")

    @property
    def tls_json(self) -> Path:
        return self._p(".tls.json")

    @property
    def lanes_json(self) -> Path:
        return self._p(".lanes.json")

    @property
    def report(self) -> Path:
        return self.folder / "report.json"


@dataclass
class TlsPlan:
    """Link indices and per-step states of one signalised junction."""

    tls_id: str
    lane_link_index: dict[int, int]  # WOMD controlled lane id -> link index
    path_link_index: dict[int, int]  # index into LaneGraph.paths -> link index
    uncontrolled_links: list[int]
    states_per_step: list[str] = field(default_factory=list)


def _fmt(v: float) -> str:
    return f"{v:.3f}".rstrip("0").rstrip(".") if v == v else "nan"


def shape_str(xy: np.ndarray) -> str:
    return " ".join(f"{_fmt(x)},{_fmt(y)}" for x, y in xy)


def simplify(xy: np.ndarray, tolerance_m: float = SIMPLIFY_TOLERANCE_M) -> np.ndarray:
    """Douglas-Peucker simplification keeping the end points."""
    if len(xy) <= 2:
        return xy
    line = shapely.simplify(shapely.linestrings(xy), tolerance_m, preserve_topology=False)
    out = shapely.get_coordinates(line)
    return out if len(out) >= 2 else xy[[0, -1]]


def edge_id(key: str) -> str:
    """SUMO edge id of a road lane: the WOMD lane id (``"<id>.in"``/``".out"`` for stubs)."""
    return key


# --------------------------------------------------------------------------------------------
# signals and stop signs


def plan_signals(scenario: Scenario, graph: LaneGraph, conflicts) -> dict[str, TlsPlan]:
    """Which junctions get a traffic light, the link index of every path, the logged states."""
    sig = scenario.signals
    sig_ids = [int(x) for x in np.asarray(sig.lane_ids).tolist()]
    col_of = {lid: j for j, lid in enumerate(sig_ids)}
    # Controlling WOMD lane of each path: the first signalised lane on it, else a signalised
    # single-point lane merged into one of its links (lane_graph.merge_single_point_lanes),
    # else its in-lane when signalised.
    controller: dict[int, int | None] = {}
    for i, path in enumerate(graph.paths):
        chain = (path.from_key, *path.via, path.to_key)
        ctrl = next((graph.lanes[k].womd_id for k in path.via if graph.lanes[k].signalised), None)
        if ctrl is None:
            ctrl = next((graph.lanes[a].link_signals[b] for a, b in zip(chain[:-1], chain[1:])
                         if b in graph.lanes[a].link_signals), None)
        if ctrl is None and graph.lanes[path.from_key].signalised:
            ctrl = graph.lanes[path.from_key].womd_id
        controller[i] = ctrl
    by_node: dict[str, list[int]] = defaultdict(list)
    for i, path in enumerate(graph.paths):
        by_node[path.junction].append(i)
    plans: dict[str, TlsPlan] = {}
    conflict_of: dict[int, set[int]] = defaultdict(set)
    for i, j, _ in conflicts:
        conflict_of[i].add(j)
        conflict_of[j].add(i)
    for node in sorted(by_node):
        idx = by_node[node]
        lanes = sorted({controller[i] for i in idx if controller[i] is not None})
        if not lanes:
            continue
        lane_link = {lid: k for k, lid in enumerate(lanes)}
        path_link: dict[int, int] = {}
        uncontrolled = []
        n = len(lanes)
        for i in idx:
            if controller[i] is not None:
                path_link[i] = lane_link[controller[i]]
            else:
                path_link[i] = n
                uncontrolled.append(n)
                n += 1
        link_conflicts: dict[int, set[int]] = defaultdict(set)
        for i in idx:
            for j in conflict_of[i]:
                if j in path_link and path_link[j] != path_link[i]:
                    link_conflicts[path_link[i]].add(path_link[j])
        states = []
        raw = np.asarray(sig.states)
        for t in range(raw.shape[0]):
            chars = ["O"] * n
            for lid, k in lane_link.items():
                chars[k] = _SIGNAL_CHAR.get(SignalState(int(raw[t, col_of[lid]])), "O")
            green = {k for k, c in enumerate(chars) if c == "G"}
            for lid, k in lane_link.items():
                if chars[k] == "G" and int(raw[t, col_of[lid]]) == SignalState.GO:
                    if link_conflicts[k] & green:
                        chars[k] = "g"
            states.append("".join(chars))
        plans[node] = TlsPlan(node, lane_link, path_link, uncontrolled, states)
    return plans


def plan_stops(graph: LaneGraph) -> dict[str, tuple[str, set[str]]]:
    """Node -> (SUMO node type, stop-controlled in-edges) for stop-sign junctions."""
    controlled_in: dict[str, set[str]] = defaultdict(set)
    incoming: dict[str, set[str]] = defaultdict(set)
    for path in graph.paths:
        incoming[path.junction].add(path.from_key)
        keys = (path.from_key, *path.via)
        if any(graph.lanes[k].stop_controlled for k in keys):
            controlled_in[path.junction].add(path.from_key)
    out = {}
    for node, edges in controlled_in.items():
        kind = "allway_stop" if edges >= incoming[node] else "priority_stop"
        out[node] = (kind, edges)
    return out


# --------------------------------------------------------------------------------------------
# plain XML


def write_plain_xml(scenario: Scenario, graph: LaneGraph, files: NetworkFiles) -> dict:
    """Write nod/edg/con/tll files; returns what later steps need (tls plans, conflicts)."""
    files.folder.mkdir(parents=True, exist_ok=True)
    conflicts = path_conflicts(graph.lanes, graph.paths)
    tls = plan_signals(scenario, graph, conflicts)
    stops = plan_stops(graph)
    road = graph.road_keys

    # Node positions: mean of the attached lane ends (the junction shape comes from the ends).
    ends: dict[str, list[np.ndarray]] = defaultdict(list)
    node_lanes: dict[str, list[np.ndarray]] = defaultdict(list)
    for k in road:
        ends[graph.from_node[k]].append(graph.lanes[k].xy[0])
        ends[graph.to_node[k]].append(graph.lanes[k].xy[-1])
        node_lanes[graph.from_node[k]].append(simplify(graph.lanes[k].xy))
        node_lanes[graph.to_node[k]].append(simplify(graph.lanes[k].xy))
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<nodes>"]
    for node in sorted(ends, key=_node_sort_key):
        x, y = np.mean(np.array(ends[node]), axis=0)
        shape = node_shape(np.array([x, y]), node_lanes[node])
        attrs = f'id="{node}" x="{_fmt(x)}" y="{_fmt(y)}" shape="{shape_str(shape)}"'
        if node in tls:
            attrs += f' type="traffic_light" tl="{node}"'
        elif node in stops:
            attrs += f' type="{stops[node][0]}"'
        else:
            attrs += ' type="priority"'
        lines.append(f"    <node {attrs}/>")
    lines.append("</nodes>")
    files.nod.write_text("\n".join(lines) + "\n")

    minor = {e for node, (kind, edges) in stops.items() if kind == "priority_stop" for e in edges}
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<edges>"]
    for k in road:
        p = graph.lanes[k]
        speed = p.speed_limit_mps or (DEFAULT_BIKE_SPEED_MPS if p.is_bike else DEFAULT_SPEED_MPS)
        perm = 'allow="bicycle"' if p.is_bike else 'disallow="pedestrian"'
        lines.append(
            f'    <edge id="{edge_id(k)}" from="{graph.from_node[k]}" to="{graph.to_node[k]}" '
            f'priority="{1 if k in minor else 2}" numLanes="1" speed="{_fmt(speed)}" '
            f'width="{_fmt(p.width_m)}" spreadType="center" {perm} '
            f'shape="{shape_str(simplify(p.xy))}">'
        )
        lines.append(f'        <param key="womd_lane_id" value="{p.womd_id}"/>')
        lines.append("    </edge>")
    lines.append("</edges>")
    files.edg.write_text("\n".join(lines) + "\n")

    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<connections>"]
    has_out = set()
    for path in graph.paths:
        has_out.add(path.from_key)
        attrs = f'from="{edge_id(path.from_key)}" to="{edge_id(path.to_key)}" fromLane="0" toLane="0"'
        if path.via:
            attrs += f' shape="{shape_str(simplify(path_polyline(graph.lanes, path)))}"'
        lines.append(f"    <connection {attrs}/>")
    for k in road:
        if k not in has_out:  # a dead end: forbid netconvert's guessed turns
            lines.append(f'    <connection from="{edge_id(k)}"/>')
    lines.append("</connections>")
    files.con.write_text("\n".join(lines) + "\n")

    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<tlLogics>"]
    for node, plan in tls.items():
        lines.append(f'    <tlLogic id="{node}" type="static" programID="womd" offset="0">')
        for state, count in _runs(plan.states_per_step):
            lines.append(f'        <phase duration="{_fmt(count * STEP_S)}" state="{state}"/>')
        lines.append("    </tlLogic>")
    for i, path in enumerate(graph.paths):
        plan = tls.get(path.junction)
        if plan is None:
            continue
        lines.append(
            f'    <connection from="{edge_id(path.from_key)}" to="{edge_id(path.to_key)}" '
            f'fromLane="0" toLane="0" tl="{plan.tls_id}" linkIndex="{plan.path_link_index[i]}"/>'
        )
    lines.append("</tlLogics>")
    files.tll.write_text("\n".join(lines) + "\n")
    return {"tls": tls, "conflicts": conflicts, "stops": stops}


#: Half size of the small square used as every junction's shape.
NODE_SQUARE_HALF_SIZE_M = 0.01
#: netconvert extends lane ends by this much when looking for the node shape (NBEdge::startShapeAt).
NETCONVERT_EXTENSION_M = 100.0


def node_shape(centre: np.ndarray, lanes: list[np.ndarray]) -> np.ndarray:
    """A 2 cm square junction shape that no attached lane, nor its 100 m extension, touches
    except a lane that ends right at it.

    Why: netconvert cuts every lane where it enters its nodes' shapes, and extends a lane whose
    end segment, extrapolated by 100 m, hits the shape. Its own shapes (even
    ``--junctions.endpoint-shape``) and star polygons through the lane ends swallowed whole
    edges at WOMD merges and at slip lanes inside big intersections (path errors up to 28 m on
    the sample). A tiny square cuts nothing; the right of way does not depend on the junction
    shape (netconvert derives it from the lane directions and the connection shapes).
    """
    h = NODE_SQUARE_HALF_SIZE_M
    square = np.array([[-h, -h], [h, -h], [h, h], [-h, h]])
    ext = []
    for xy in lanes:
        if len(xy) < 2:
            continue
        d0 = xy[0] - xy[1]
        d1 = xy[-1] - xy[-2]
        n0, n1 = np.linalg.norm(d0), np.linalg.norm(d1)
        if n0 > 0:
            ext.append(np.vstack([xy[0], xy[0] + d0 / n0 * NETCONVERT_EXTENSION_M]))
        if n1 > 0:
            ext.append(np.vstack([xy[-1], xy[-1] + d1 / n1 * NETCONVERT_EXTENSION_M]))
    lanes_geom = make_lines([np.asarray(x) for x in lanes]) if lanes else np.empty(0)
    ext_geom = make_lines(ext) if ext else np.empty(0)
    ends = np.array([p for xy in lanes for p in (xy[0], xy[-1])]) if lanes else np.empty((0, 2))
    # Candidate centres: the given one, then a spiral of growing offsets (deterministic).
    for k in range(200):
        if k == 0:
            c = centre
        else:
            r = 0.05 * k
            a = 2.39996 * k  # golden angle
            c = centre + r * np.array([np.cos(a), np.sin(a)])
        poly = shapely.polygons(c + square)
        near_end = len(ends) and np.min(np.linalg.norm(ends - c, axis=1)) <= 2 * h
        hits_lane = len(lanes_geom) and shapely.intersects(lanes_geom, poly).any()
        hits_ext = len(ext_geom) and shapely.intersects(ext_geom, poly).any()
        if near_end or not (hits_lane or hits_ext):
            return c + square
    return centre + square


def _runs(states: list[str]):
    out: list[list] = []
    for s in states:
        if out and out[-1][0] == s:
            out[-1][1] += 1
        else:
            out.append([s, 1])
    return [tuple(r) for r in out] or [("O", 1)]


def _node_sort_key(node: str):
    return (node[0], int(node[1:]))


def write_crosswalk_polygons(scenario: Scenario, files: NetworkFiles) -> None:
    """Crosswalks (and speed bumps) as polygons in an additional file, shown by sumo-gui."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<additional>"]
    groups = (("crosswalk", scenario.road_map.crosswalks, "255,255,255"),
              ("speed_bump", scenario.road_map.speed_bumps, "255,200,0"))
    for kind, feats, color in groups:
        for fid in sorted(feats):
            poly = np.asarray(feats[fid].polygon, dtype=np.float64)
            xy = poly[:, :2][np.all(np.isfinite(poly[:, :2]), axis=1)] if poly.size else poly
            if len(xy) < 3:
                continue
            lines.append(
                f'    <poly id="{kind}_{fid}" type="{kind}" color="{color}" fill="1" layer="1" '
                f'shape="{shape_str(np.vstack([xy, xy[:1]]))}"/>'
            )
    lines.append("</additional>")
    files.poly.write_text("\n".join(lines) + "\n")


# --------------------------------------------------------------------------------------------
# netconvert

_HEADER = re.compile(r"<!--.*?-->\s*", re.S)


def run_netconvert(files: NetworkFiles) -> list[str]:
    """Build ``<id>.net.xml``; returns netconvert's warnings. NetconvertError on failure."""
    binary = sumolib.checkBinary("netconvert")
    cmd = [
        binary,
        "--node-files", files.nod.name,
        "--edge-files", files.edg.name,
        "--connection-files", files.con.name,
        "--tllogic-files", files.tll.name,
        "--output-file", files.net.name,
        *NETCONVERT_OPTIONS,
    ]
    env = dict(os.environ)
    env.setdefault("SUMO_HOME", str(Path(binary).resolve().parent.parent))
    proc = subprocess.run(cmd, cwd=files.folder, capture_output=True, text=True, env=env)
    messages = (proc.stderr + proc.stdout).splitlines()
    if proc.returncode != 0 or not files.net.exists():
        errors = [m for m in messages if m.startswith("Error")] or messages[-3:] or ["no output"]
        raise NetconvertError(
            f"scenario {files.scenario_id}: netconvert failed: {' | '.join(errors)[:500]}"
        )
    # Drop netconvert's header comment (it holds the date), so equal input gives equal bytes.
    text = files.net.read_text()
    head, sep, rest = text.partition("<net ")
    files.net.write_text(_HEADER.sub("", head) + sep + rest)
    return [m for m in messages if m.startswith("Warning")]
