"""How faithful a built SUMO net is to the WOMD map it came from (the report's network figures).

Checked on the net.xml netconvert wrote, read back with sumolib, never on our own plain XML,
so anything netconvert changed (cut shapes, dropped connections, merged foes) shows:

- ``path_error_max_m`` / ``path_error_mean_m``: Hausdorff distance between each WOMD chain
  in-lane -> intersection lanes -> out-lane and the SUMO lane chain a vehicle follows (in-edge
  lane, the connection's internal lanes via ``via``, out-edge lane). Target <= 0.05 m.
- ``connectivity``: share of WOMD successor links (between usable lanes) that SUMO can drive.
- ``conflict_coverage``: share of pairs of junction paths from different in-lanes whose WOMD
  polylines cross (at one level, ``lane_graph.VERTICAL_CLEARANCE_M``) or merge that the
  junction's ``<request foes=...>`` marks as foes.
- ``false_conflicts``: pairs of paths SUMO marks as foes (either way) whose WOMD paths never
  meet in 3-D (2-D for maps without heights): neither cross at one level, nor merge, nor share
  their in-lane. A bridge over a road merged into the road's junction shows here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
import sumolib
from lxml import etree

from p4p_sumo.converters.lane_graph import LaneGraph, make_lines, path_polyline, path_polyline_z, paths_meet

#: Hausdorff densification: compare points at most this share of a segment apart.
HAUSDORFF_DENSIFY = 0.25


@dataclass
class SumoChain:
    """The SUMO lanes a vehicle drives for one junction path."""

    from_lane: str
    internal_lanes: list[str]
    to_lane: str
    xy: np.ndarray  # (N, 2) concatenated shapes


def read_net(net_path) -> sumolib.net.Net:
    return sumolib.net.readNet(str(net_path), withInternal=True)


def sumo_chains(net: sumolib.net.Net, graph: LaneGraph) -> list[SumoChain | None]:
    """For every ``graph.paths`` entry the SUMO lane chain, or None where SUMO has no connection."""
    out: list[SumoChain | None] = []
    for path in graph.paths:
        if not (net.hasEdge(path.from_key) and net.hasEdge(path.to_key)):
            out.append(None)
            continue
        from_lane = net.getEdge(path.from_key).getLane(0)
        to_lane = net.getEdge(path.to_key).getLane(0)
        conn = next((c for c in from_lane.getOutgoing() if c.getToLane() is to_lane), None)
        if conn is None:
            out.append(None)
            continue
        internal = []
        shapes = [np.asarray(from_lane.getShape())]
        via = conn.getViaLaneID()
        guard = 0
        while via and guard < 8:
            guard += 1
            lane = net.getLane(via)
            internal.append(via)
            shapes.append(np.asarray(lane.getShape()))
            nxt = [c for c in lane.getOutgoing() if c.getToLane() is to_lane]
            via = nxt[0].getViaLaneID() if nxt else ""
        shapes.append(np.asarray(to_lane.getShape()))
        xy = np.vstack([s[:, :2] for s in shapes])
        out.append(SumoChain(from_lane.getID(), internal, to_lane.getID(), xy))
    return out


def path_errors_m(graph: LaneGraph, chains: list[SumoChain | None]) -> np.ndarray:
    """Hausdorff distance per path (NaN where SUMO lacks the connection)."""
    errors = np.full(len(graph.paths), np.nan)
    idx = [i for i, c in enumerate(chains) if c is not None]
    if not idx:
        return errors
    womd = make_lines([path_polyline(graph.lanes, graph.paths[i], with_ends=True) for i in idx])
    sumo = make_lines([chains[i].xy for i in idx])
    errors[idx] = shapely.hausdorff_distance(womd, sumo, densify=HAUSDORFF_DENSIFY)
    return errors


def connectivity(graph: LaneGraph, chains: list[SumoChain | None], womd_links: list[tuple[int, int]]) -> tuple[float, list]:
    """Share of WOMD lane links ``(a, b)`` that a SUMO connection drives; and the missing ones."""
    present = [c is not None for c in chains]
    last_piece: dict[int, str] = {}
    first_piece: dict[int, str] = {}
    for key, piece in graph.lanes.items():
        if key.endswith(".in"):
            first_piece[piece.womd_id] = key
        elif key.endswith(".out"):
            last_piece[piece.womd_id] = key
        else:
            first_piece.setdefault(piece.womd_id, key)
            last_piece.setdefault(piece.womd_id, key)
    driven: set[tuple[str, str]] = set()
    for path, ok in zip(graph.paths, present):
        if not ok:
            continue
        seq = (path.from_key, *path.via, path.to_key)
        driven.update(zip(seq[:-1], seq[1:]))
    missing = []
    total = 0
    for a, b in womd_links:
        ka, kb = last_piece.get(a), first_piece.get(b)
        if ka is None or kb is None:  # a dropped lane (reported under repairs)
            continue
        total += 1
        if (ka, kb) not in driven:
            missing.append((a, b))
    return (1.0 if total == 0 else 1.0 - len(missing) / total), missing


def junction_foes(net_path) -> tuple[dict[str, tuple[int, str]], dict[str, list[str]]]:
    """``internal lane -> (request index, junction)`` and ``junction -> foes strings by index``."""
    lane_index: dict[str, tuple[int, str]] = {}
    foes: dict[str, list[str]] = {}
    for _, elem in etree.iterparse(str(net_path), tag="junction"):
        jid = elem.get("id")
        if elem.get("type") == "internal":
            elem.clear()
            continue
        int_lanes = (elem.get("intLanes") or "").split()
        reqs = elem.findall("request")
        by_index = {int(r.get("index")): r.get("foes") for r in reqs}
        foes[jid] = [by_index.get(i, "") for i in range(len(by_index))]
        for i, lane in enumerate(int_lanes):
            lane_index[lane] = (i, jid)
        elem.clear()
    return lane_index, foes


def _links(chains, lane_index) -> list[tuple[int, str] | None]:
    """``(request index, junction)`` of every path's SUMO link (None where it has none)."""

    def link_of(chain):
        if chain is None:
            return None
        # intLanes names a link's last internal lane where an internal junction splits it.
        for lane in chain.internal_lanes:
            if lane in lane_index:
                return lane_index[lane]
        return None

    return [link_of(c) for c in chains]


def _is_foe(foes, li, lj) -> bool:
    """Whether SUMO's request row of link ``li`` marks ``lj`` (same junction) as a foe."""
    row = foes[li[1]][li[0]]
    return bool(row) and row[len(row) - 1 - lj[0]] == "1"


def false_conflicts(graph: LaneGraph, chains, net_path) -> list[tuple[int, int]]:
    """Path pairs SUMO treats as foes whose WOMD paths never meet in 3-D (``paths_meet``)."""
    lane_index, foes = junction_foes(net_path)
    links = _links(chains, lane_index)
    by_junction: dict[str, list[int]] = {}
    for i, link in enumerate(links):
        if link is not None:
            by_junction.setdefault(link[1], []).append(i)
    geoms: dict[int, tuple] = {}

    def geom(i):
        if i not in geoms:
            xy, z = path_polyline_z(graph.lanes, graph.paths[i])
            geoms[i] = (xy, z, shapely.linestrings(xy))
        return geoms[i]

    out = []
    for idx in by_junction.values():
        for a in range(len(idx)):
            for b in range(a + 1, len(idx)):
                i, j = idx[a], idx[b]
                if not (_is_foe(foes, links[i], links[j]) or _is_foe(foes, links[j], links[i])):
                    continue
                if paths_meet(graph.lanes, graph.paths[i], graph.paths[j], geom(i), geom(j)) is None:
                    out.append((min(i, j), max(i, j)))
    return sorted(out)


def conflict_coverage(graph: LaneGraph, chains, conflicts, net_path) -> tuple[float, list]:
    """Share of WOMD-conflicting path pairs that SUMO treats as foes; and the missed pairs."""
    lane_index, foes = junction_foes(net_path)
    links = _links(chains, lane_index)
    missed = []
    for i, j, kind in conflicts:
        li, lj = links[i], links[j]
        ok = bool(li and lj and li[1] == lj[1]) and _is_foe(foes, li, lj)
        if not ok:
            missed.append((i, j, kind))
    total = len(conflicts)
    return (1.0 if total == 0 else 1.0 - len(missed) / total), missed


def womd_links(scenario) -> list[tuple[int, int]]:
    """Every successor link ``(a, b)`` of the WOMD map between lanes that exist."""
    lanes = scenario.road_map.lanes
    links = set()
    for lid, lane in lanes.items():
        for b in lane.exit_lanes:
            if int(b) in lanes and int(b) != lid:
                links.add((int(lid), int(b)))
        for a in lane.entry_lanes:
            if int(a) in lanes and int(a) != lid:
                links.add((int(a), int(lid)))
    return sorted(links)
