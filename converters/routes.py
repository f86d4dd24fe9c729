"""Map-match every logged WOMD track to a connected SUMO edge sequence and write the ``.rou.xml``.

Why our own matcher (and not sumolib's ``mapTrace``): the net is ours, so we match on the WOMD
geometry it was built from (identical within 2.5 cm), treat each junction *path* (in-lane ->
intersection lanes -> out-lane) as a state of its own, and do it vectorised within the 2 s
budget. The method is a hidden-Markov (Viterbi) matcher in the spirit of Newson & Krumm:

- states: the road edges and junction paths within ``CANDIDATE_RADIUS_M`` of a track sample
  whose direction agrees with the agent's heading;
- emission cost: squared lateral distance; transition cost: how much the distance along the
  lane graph between two samples differs from the straight distance the agent moved (a move that
  needs no lane-graph connection, e.g. to a parallel lane, is impossible, so routes stay
  connected: SUMO's one-lane edges have no lane changes);
- the winning state sequence, with gaps filled by shortest lane-graph paths, is the route.

Pedestrians get a one-edge route on the nearest edge and ``vClass="ignoring"`` (any lane), as
the co-simulation moves them with moveToXY anyway; cyclists are matched like vehicles on bike
and vehicle lanes, and fall back to the pedestrian treatment when no route fits.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely import STRtree

from p4p_sumo.converters.lane_graph import LaneGraph, make_lines, path_polyline
from p4p_sumo.scenario import STEP_S, ObjectType, Scenario, StateColumn

#: Track samples are taken every this many metres of movement (and at the first and last step).
SAMPLE_SPACING_M = 1.0
#: States farther than this from a sample are not considered.
CANDIDATE_RADIUS_M = 5.0
#: A track matches when every valid centre lies within this of its route's lanes (a lane and a
#: half: a vehicle may straddle lanes while it changes lanes, which a route cannot follow).
MATCH_RADIUS_M = 3.0
#: Lane-direction disagreement beyond which a lane is no candidate for a moving agent.
MAX_HEADING_DIFF_RAD = np.deg2rad(75.0)
#: A vehicle whose centre never gets farther than this from its first position is parked.
MOVING_DISPLACEMENT_M = 2.0
EMISSION_SIGMA_M = 1.0
TRANSITION_BETA_M = 2.0
#: Lane-graph distances are searched up to this far ahead of a state.
GRAPH_SEARCH_M = 150.0


@dataclass
class MatchElements:
    """What a track can be matched to: road edges and junction paths, with their geometry."""

    kinds: list[str]  # "edge" or "path"
    refs: list  # edge key or index into graph.paths
    xy: list[np.ndarray]
    lengths_m: np.ndarray
    bike_only: np.ndarray  # bool: only bicycles may use it
    lines: np.ndarray  # shapely LineStrings
    successors: list[list[int]]
    gap_m: np.ndarray  # (E, E) lane-graph distance from the end of a to the start of b
    next_hop: np.ndarray  # (E, E) first element after a on the shortest way to b (-1: none)
    edge_index: dict[str, int] = field(default_factory=dict)


def build_elements(graph: LaneGraph) -> MatchElements:
    kinds, refs, xys, bike = [], [], [], []
    edge_index: dict[str, int] = {}
    for key in graph.road_keys:
        edge_index[key] = len(kinds)
        kinds.append("edge")
        refs.append(key)
        xys.append(graph.lanes[key].xy)
        bike.append(graph.lanes[key].is_bike)
    path_index: dict[int, int] = {}
    for i, path in enumerate(graph.paths):
        if not path.via:
            continue
        path_index[i] = len(kinds)
        kinds.append("path")
        refs.append(i)
        xys.append(path_polyline(graph.lanes, path))
        bike.append(all(graph.lanes[k].is_bike for k in path.via))
    n = len(kinds)
    succ: list[list[int]] = [[] for _ in range(n)]
    for i, path in enumerate(graph.paths):
        a, b = edge_index[path.from_key], edge_index[path.to_key]
        if path.via:
            p = path_index[i]
            succ[a].append(p)
            succ[p].append(b)
        else:
            succ[a].append(b)
    lengths = np.array([float(np.sum(np.linalg.norm(np.diff(x, axis=0), axis=1))) for x in xys])
    gap = np.full((n, n), np.inf)
    hop = np.full((n, n), -1, dtype=np.int64)
    for src in range(n):
        # Dijkstra over "distance from the end of src to the start of x".
        dist = {}
        heap = [(0.0, s, s) for s in succ[src]]
        heapq.heapify(heap)
        while heap:
            d, x, first = heapq.heappop(heap)
            if x in dist or d > GRAPH_SEARCH_M:
                continue
            dist[x] = d
            gap[src, x] = d
            hop[src, x] = first
            for y in succ[x]:
                if y not in dist:
                    heapq.heappush(heap, (d + lengths[x], y, first))
    return MatchElements(kinds, refs, xys, lengths, np.array(bike, dtype=bool), make_lines(xys),
                         succ, gap, hop, edge_index)


def _element_directions(elements: MatchElements, elem: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Direction (rad) of each element at arc length s."""
    lines = elements.lines[elem]
    lo = shapely.line_interpolate_point(lines, np.maximum(s - 0.25, 0.0))
    hi = shapely.line_interpolate_point(lines, s + 0.25)
    d = shapely.get_coordinates(hi) - shapely.get_coordinates(lo)
    return np.arctan2(d[:, 1], d[:, 0])


@dataclass
class TrackMatch:
    """The route of one track and how well it fits."""

    track_index: int
    edges: list[str]
    matched: bool  # whole valid track within MATCH_RADIUS_M of a connected route
    moving: bool
    lateral_errors_m: np.ndarray  # per valid step, distance to the route's lanes
    depart_step: int
    depart_pos_m: float
    depart_speed_mps: float
    vclass: str
    reason: str = ""


def _select_samples(xy: np.ndarray) -> np.ndarray:
    """Indices (into the valid steps) every SAMPLE_SPACING_M of movement, first and last kept."""
    keep = [0]
    last = xy[0]
    for i in range(1, len(xy)):
        if np.linalg.norm(xy[i] - last) >= SAMPLE_SPACING_M:
            keep.append(i)
            last = xy[i]
    if keep[-1] != len(xy) - 1:
        keep.append(len(xy) - 1)
    return np.array(keep)


def _viterbi(samples_xy, cands, elements: MatchElements):
    """Best state sequence; cands[k] = (elem (C,), s (C,), cost (C,)). Returns list of (e, s)."""
    segments = []
    prev = None  # (elem, s, total, back pointers list)
    history = []
    for k, (elem, s, cost) in enumerate(cands):
        if len(elem) == 0:
            continue
        if prev is None:
            total = cost.copy()
            history = [(elem, s, np.full(len(elem), -1))]
            prev = (elem, s, total, k)
            continue
        pe, ps, ptotal, pk = prev
        straight = float(np.linalg.norm(samples_xy[k] - samples_xy[pk]))
        same = pe[:, None] == elem[None, :]
        along = np.where(
            same,
            s[None, :] - ps[:, None],
            (elements.lengths_m[pe] - ps)[:, None] + elements.gap_m[pe][:, elem] + s[None, :],
        )
        feasible = np.isfinite(along) & (along > -1.0)
        trans = np.where(feasible, np.abs(along - straight) / TRANSITION_BETA_M, np.inf)
        score = ptotal[:, None] + trans
        best_prev = np.argmin(score, axis=0)
        best = score[best_prev, np.arange(len(elem))]
        if not np.isfinite(best).any():
            segments.append(_backtrack(history, ptotal))
            total = cost.copy()
            history = [(elem, s, np.full(len(elem), -1))]
            prev = (elem, s, total, k)
            continue
        total = best + cost
        history.append((elem, s, best_prev))
        prev = (elem, s, total, k)
    if prev is not None:
        segments.append(_backtrack(history, prev[2]))
    return segments


def _backtrack(history, total):
    i = int(np.argmin(total))
    out = []
    for elem, s, back in reversed(history):
        out.append((int(elem[i]), float(s[i])))
        i = int(back[i]) if back[i] >= 0 else i
    return out[::-1]


def _fill(elements: MatchElements, seq: list[int]) -> list[int] | None:
    """Element sequence with lane-graph gaps filled; None when two elements are not connected."""
    out = [seq[0]]
    for b in seq[1:]:
        a = out[-1]
        if a == b:
            continue
        guard = 0
        while a != b:
            nxt = int(elements.next_hop[a, b])
            if nxt < 0 or guard > 200:
                return None
            out.append(nxt)
            a = nxt
            guard += 1
    return out


def _edges_of(elements: MatchElements, graph: LaneGraph, seq: list[int]) -> list[str]:
    edges: list[str] = []
    for e in seq:
        if elements.kinds[e] == "edge":
            keys = [elements.refs[e]]
        else:
            path = graph.paths[elements.refs[e]]
            keys = [path.from_key, path.to_key]
        for k in keys:
            if not edges or edges[-1] != k:
                edges.append(k)
    return edges


def _route_lines(elements: MatchElements, graph: LaneGraph, edges: list[str]):
    geoms = [elements.lines[elements.edge_index[k]] for k in edges]
    pairs = {(p.from_key, p.to_key): i for i, p in enumerate(graph.paths)}
    path_elem = {ref: i for i, (kind, ref) in enumerate(zip(elements.kinds, elements.refs)) if kind == "path"}
    for a, b in zip(edges[:-1], edges[1:]):
        i = pairs.get((a, b))
        if i is not None and i in path_elem:
            geoms.append(elements.lines[path_elem[i]])
    return shapely.multilinestrings(geoms) if len(geoms) > 1 else geoms[0]


def match_tracks(scenario: Scenario, graph: LaneGraph, elements: MatchElements | None = None) -> list[TrackMatch]:
    """A route for every track with at least one valid state (tracks in index order)."""
    elements = elements or build_elements(graph)
    tracks = scenario.tracks
    tree = STRtree(elements.lines)
    edge_speed = {k: graph.lanes[k].speed_limit_mps for k in graph.road_keys}
    out: list[TrackMatch] = []
    if not elements.kinds:
        return out
    for a in range(tracks.num_tracks):
        valid = np.flatnonzero(tracks.valid[a])
        if valid.size == 0:
            continue
        st = tracks.states[a, valid]
        xy = st[:, StateColumn.X : StateColumn.Y + 1]
        heading = st[:, StateColumn.HEADING]
        speed = np.hypot(st[:, StateColumn.VX], st[:, StateColumn.VY])
        otype = int(tracks.object_types[a])
        moving = bool(np.max(np.linalg.norm(xy - xy[0], axis=1)) > MOVING_DISPLACEMENT_M)
        if otype == ObjectType.PEDESTRIAN:
            out.append(_nearest_edge_match(a, valid, xy, speed, elements, graph, tree, "ignoring", moving, "pedestrian"))
            continue
        allow_bike = otype == ObjectType.CYCLIST
        idx = _select_samples(xy) if moving else np.array([0])
        pts = shapely.points(xy[idx])
        pi, ei = tree.query(pts, predicate="dwithin", distance=CANDIDATE_RADIUS_M)
        if not allow_bike:
            keep = ~elements.bike_only[ei]
            pi, ei = pi[keep], ei[keep]
        cands = []
        if pi.size:
            s = shapely.line_locate_point(elements.lines[ei], pts[pi])
            d = shapely.distance(elements.lines[ei], pts[pi])
            direction = _element_directions(elements, ei, s)
            dh = np.abs(np.angle(np.exp(1j * (direction - heading[idx][pi]))))
            ok = dh <= MAX_HEADING_DIFF_RAD
            cost = 0.5 * (d / EMISSION_SIGMA_M) ** 2 + 2.0 * (1.0 - np.cos(dh))
            pi, ei, s, cost = pi[ok], ei[ok], s[ok], cost[ok]
        else:
            s = cost = np.empty(0)
        order = np.argsort(pi, kind="stable")
        pi, ei, s, cost = pi[order], ei[order], s[order], cost[order]
        bounds = np.searchsorted(pi, np.arange(len(idx) + 1))
        for k in range(len(idx)):
            lo, hi = bounds[k], bounds[k + 1]
            cands.append((ei[lo:hi], s[lo:hi], cost[lo:hi]))
        segments = _viterbi(xy[idx], cands, elements)
        if not segments:
            vclass = "ignoring" if allow_bike else "passenger"
            m = _nearest_edge_match(a, valid, xy, speed, elements, graph, tree, vclass, moving, "no lane near the track")
            out.append(m)
            continue
        # Join segments where the lane graph connects them; else keep the longest.
        seq_states = segments[0]
        reason = ""
        joined = [e for e, _ in segments[0]]
        for seg in segments[1:]:
            trial = _fill(elements, [joined[-1], seg[0][0]])
            if trial is None:
                reason = "track leaves the lane graph"
                break
            joined += [e for e, _ in seg]
        if reason:
            seq_states = max(segments, key=len)
            joined = [e for e, _ in seq_states]
        filled = _fill(elements, joined)
        if filled is None:  # cannot happen for one Viterbi segment; keep the first element
            filled, reason = [joined[0]], "route not connected"
        edges = _edges_of(elements, graph, filled)
        first_e, first_s = seq_states[0]
        if elements.kinds[first_e] == "edge":
            depart_pos = first_s
        else:
            depart_pos = float(elements.lengths_m[elements.edge_index[edges[0]]])
        route_geom = _route_lines(elements, graph, edges)
        lateral = shapely.distance(route_geom, shapely.points(xy))
        matched = not reason and bool(np.all(lateral <= MATCH_RADIUS_M))
        if not matched and not reason:
            reason = f"track strays {float(np.max(lateral)):.1f} m from its route"
        vclass = "bicycle" if allow_bike else "passenger"
        if allow_bike and not matched:
            vclass = "ignoring"
        out.append(TrackMatch(
            a, edges, matched, moving, lateral, int(valid[0]), depart_pos,
            float(min(speed[0], edge_speed.get(edges[0]) or speed[0])), vclass, reason,
        ))
    return out


def _nearest_edge_match(a, valid, xy, speed, elements, graph, tree, vclass, moving, reason) -> TrackMatch:
    edge_elems = np.array([i for i, k in enumerate(elements.kinds) if k == "edge"])
    pt = shapely.points(xy[0])
    d = shapely.distance(elements.lines[edge_elems], pt)
    e = int(edge_elems[int(np.argmin(d))])
    key = elements.refs[e]
    s = float(shapely.line_locate_point(elements.lines[e], pt))
    lateral = shapely.distance(elements.lines[e], shapely.points(xy))
    return TrackMatch(a, [key], False, moving, lateral, int(valid[0]), s, 0.0, vclass, reason)


# --------------------------------------------------------------------------------------------
# rou.xml

_GUI_SHAPE = {"passenger": "passenger", "bicycle": "bicycle", "ignoring": "pedestrian"}


def write_routes(scenario: Scenario, graph: LaneGraph, matches: list[TrackMatch], path) -> None:
    """One vType per (class, length, width), one route and vehicle per track, by departure."""
    tracks = scenario.tracks
    edge_len = {k: graph.lanes[k].length_m for k in graph.road_keys}
    vtypes: dict[str, tuple] = {}
    vehicles = []
    for m in matches:
        st = tracks.states[m.track_index, tracks.valid[m.track_index]]
        length = float(np.clip(np.median(st[:, StateColumn.LENGTH]), 0.3, 30.0))
        width = float(np.clip(np.median(st[:, StateColumn.WIDTH]), 0.3, 5.0))
        otype = int(tracks.object_types[m.track_index])
        if otype == ObjectType.PEDESTRIAN:
            vclass = "ignoring"
        else:
            vclass = m.vclass
        kind = {ObjectType.PEDESTRIAN: "ped", ObjectType.CYCLIST: "cyc"}.get(otype, "veh")
        tid = f"{kind}_{vclass}_{length:.2f}x{width:.2f}"
        speeds = np.hypot(st[:, StateColumn.VX], st[:, StateColumn.VY])
        vmax = max(float(np.max(speeds)) * 1.2, 2.0)
        if tid not in vtypes:
            vtypes[tid] = (vclass, length, width, kind)
        # Front bumper, kept 0.1 m inside the edge: SUMO's lane (simplified shape) is a few mm shorter.
        front = min(m.depart_pos_m + (length / 2 if m.moving else 0.0), edge_len[m.edges[0]] - 0.1)
        vehicles.append((m.depart_step, int(tracks.ids[m.track_index]), tid, m, max(front, 0.0), vmax))
    vehicles.sort(key=lambda v: (v[0], v[1]))
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>"]
    for tid in sorted(vtypes):
        vclass, length, width, kind = vtypes[tid]
        extra = ' maxSpeed="3.0"' if kind == "ped" else ""
        lines.append(
            f'    <vType id="{tid}" vClass="{vclass}" length="{length:.2f}" width="{width:.2f}" '
            f'minGap="0.5" guiShape="{_GUI_SHAPE[vclass] if kind != "cyc" else "bicycle"}"{extra}/>'
        )
    for step, track_id, tid, m, front, vmax in vehicles:
        lines.append(
            f'    <vehicle id="{track_id}" type="{tid}" depart="{step * STEP_S:.1f}" departLane="0" '
            f'departPos="{front:.2f}" departSpeed="{max(m.depart_speed_mps, 0.0):.2f}">'
        )
        lines.append(f'        <route edges="{" ".join(m.edges)}"/>')
        lines.append(f'        <param key="womd_track_index" value="{m.track_index}"/>')
        lines.append("    </vehicle>")
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n")
