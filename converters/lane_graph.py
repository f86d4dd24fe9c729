"""The WOMD lane graph reshaped for SUMO "design B": road lanes, intersections and the paths through them.

Why this shape (``docs/converter.md``, "Design"): lanes outside intersections become
one-lane SUMO edges, while the lanes inside an intersection become *connections* of one SUMO
junction per physical intersection, so SUMO's junction logic sees every crossing of turning
movements. This module decides, from the WOMD map alone (no SUMO involved):

1. ``repair_lanes``: which lanes are usable (NaN, duplicate and single points, zero length,
   dangling or one-sided links are repaired or dropped, every action logged);
2. ``classify``: which lanes are intersection lanes (no boundaries, ``interpolating``, named in
   the signal states, or crossing a lane that is neither a neighbour nor linked to it);
3. lanes that run *through* an intersection without a split, or that start or end inside one,
   are cut into a road stub and an intersection part, so every intersection lane has a way in
   and a way out;
4. ``group``: union-find over intersection lanes joined by links *and* by geometric contact
   (topology alone splits one physical intersection into overlapping junctions);
5. road lanes whose both ends fall in the same junction (a lane split at a crosswalk inside the
   intersection) join that junction;
6. the paths of intersection lanes from every in-lane to every out-lane, and which pairs of them
   conflict geometrically (crossing or merging), which is what SUMO must know as foes.

All coordinates are the WOMD frame, metres. Plan geometry is 2-D (x, y); the WOMD polyline
height ``z`` rides along each lane (``LanePiece.z``) so that lanes crossing in plan but apart in
height at the crossing (a bridge over a road) are neither crossings, nor in contact, nor
conflicts (``VERTICAL_CLEARANCE_M``). Maps without heights behave as 2-D.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely import STRtree

from p4p_sumo import geometry
from p4p_sumo.geometry import VERTICAL_CLEARANCE_M  # lanes on different levels: defined once, there
from p4p_sumo.scenario import LaneType, Scenario

#: Points closer than this to their predecessor are duplicates (WOMD samples about every 0.5 m).
DUPLICATE_POINT_TOLERANCE_M = 1e-3
#: Lanes shorter than this carry no usable direction and are dropped.
MIN_LANE_LENGTH_M = 0.05
#: Intersection lanes closer than this belong to the same physical intersection.
CONTACT_DISTANCE_M = 1.0
#: A crossing counts only this far (arc length) from both lanes' ends: ends touch at splits/merges.
CROSSING_END_MARGIN_M = 0.5
#: Road stub cut this far before the first (after the last) crossing of a through lane.
THROUGH_LANE_STUB_CLEARANCE_M = 1.0
#: Shortest stub worth cutting off a through lane.
MIN_STUB_LENGTH_M = 0.5
#: A single-point lane touches a lane whose end (start) lies this close to its point.
SINGLE_POINT_TOUCH_M = 0.5
#: Paths longer than this many intersection lanes are not followed (guards against cycles).
MAX_PATH_LANES = 16


class UnionFind:
    """Disjoint sets over hashable items; ``find`` with path halving, union by smaller root."""

    def __init__(self) -> None:
        self.parent: dict = {}

    def add(self, item) -> None:
        self.parent.setdefault(item, item)

    def find(self, item):
        self.add(item)
        parent = self.parent
        while parent[item] != item:
            parent[item] = parent[parent[item]]
            item = parent[item]
        return item

    def union(self, a, b) -> None:
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            # Deterministic root: the smaller item (items of one kind compare cleanly).
            if _sort_key(rb) < _sort_key(ra):
                ra, rb = rb, ra
            self.parent[rb] = ra

    def groups(self) -> dict:
        out: dict = defaultdict(list)
        for item in self.parent:
            out[self.find(item)].append(item)
        return out


def _sort_key(item):
    return tuple(str(x) for x in item) if isinstance(item, tuple) else (str(item),)


@dataclass
class LanePiece:
    """A usable lane: a whole WOMD lane, or a part of one cut at an intersection boundary.

    ``key`` is the WOMD id as text for a whole lane, ``"<id>.in"`` / ``"<id>.out"`` for the road
    stubs cut off a through lane, ``"<id>"`` staying on the intersection part. ``s_range_m`` is
    the piece's arc-length range on the WOMD lane.
    """

    key: str
    womd_id: int
    xy: np.ndarray  # (N, 2) m
    lane_type: int  # LaneType
    speed_limit_mps: float
    width_m: float
    entries: list[str] = field(default_factory=list)
    exits: list[str] = field(default_factory=list)
    neighbors: set[int] = field(default_factory=set)  # WOMD ids of left/right neighbours
    has_boundaries: bool = False
    interpolating: bool = False
    signalised: bool = False  # named in the WOMD signal states
    stop_controlled: bool = False  # named by a WOMD stop sign
    intersection: bool = False
    why_intersection: str = ""
    s_range_m: tuple[float, float] = (0.0, 0.0)
    z: np.ndarray | None = None  # (N,) m, aligned with xy; None: the map has no heights
    #: successor key -> WOMD id of a signalised single-point lane merged into the link to it
    #: (``merge_single_point_lanes``): that lane's signal controls the movement over the link.
    link_signals: dict[str, int] = field(default_factory=dict)

    @property
    def length_m(self) -> float:
        return float(np.sum(np.linalg.norm(np.diff(self.xy, axis=0), axis=1)))

    @property
    def is_bike(self) -> bool:
        return self.lane_type == LaneType.BIKE_LANE


@dataclass
class JunctionPath:
    """One way through a junction: in-lane -> intersection lanes -> out-lane (keys)."""

    from_key: str
    via: tuple[str, ...]  # intersection lane keys in driving order (empty: direct link)
    to_key: str
    junction: str  # node id


@dataclass
class LaneGraph:
    """The classified, grouped and repaired lane graph of one scenario."""

    scenario_id: str
    lanes: dict[str, LanePiece]  # keys sorted
    junction_of_lane: dict[str, str]  # intersection lane key -> junction id
    junction_lanes: dict[str, list[str]]  # junction id -> intersection lane keys
    paths: list[JunctionPath]
    repairs: dict
    crossing_pairs: list[tuple[str, str]]  # intersection lane pairs that cross (keys, sorted)
    grade_separated_pairs: list[tuple[str, str]]  # lane pairs crossing in plan on different levels
    from_node: dict[str, str]  # road lane key -> SUMO node at its start
    to_node: dict[str, str]  # road lane key -> SUMO node at its end

    @property
    def road_keys(self) -> list[str]:
        return [k for k, p in self.lanes.items() if not p.intersection]

    @property
    def intersection_keys(self) -> list[str]:
        return [k for k, p in self.lanes.items() if p.intersection]


# --------------------------------------------------------------------------------------------
# 1. repairs


def _clean_polyline(poly: np.ndarray) -> tuple[np.ndarray, np.ndarray | None, int]:
    """Finite x, y with consecutive duplicates removed; returns (xy, z, number of points removed).

    ``z`` is the height of each kept point, None when the polyline has no finite height at all
    (a 2-D map); single missing heights are filled from their neighbours along the lane.
    """
    pts = np.asarray(poly, dtype=np.float64).reshape(-1, poly.shape[-1] if poly.ndim == 2 else 3)
    n0 = len(pts)
    pts = pts[np.all(np.isfinite(pts[:, :2]), axis=1)]
    if len(pts) > 1:
        step = np.linalg.norm(np.diff(pts[:, :2], axis=0), axis=1)
        keep = np.concatenate([[True], step > DUPLICATE_POINT_TOLERANCE_M])
        pts = pts[keep]
    xy = pts[:, :2]
    z = None
    if pts.shape[1] >= 3 and np.isfinite(pts[:, 2]).any():
        z = pts[:, 2].copy()
        bad = ~np.isfinite(z)
        if bad.any():
            s = _cum_length(xy)
            z[bad] = np.interp(s[bad], s[~bad], z[~bad])
    return xy, z, n0 - len(xy)


def height_at(z: np.ndarray | None, xy: np.ndarray, s_m) -> np.ndarray:
    """Height of a polyline at arc lengths ``s_m`` (NaN everywhere when it has no heights)."""
    s_m = np.atleast_1d(np.asarray(s_m, dtype=np.float64))
    if z is None:
        return np.full(s_m.shape, np.nan)
    return np.interp(s_m, _cum_length(xy), z)


def vertically_apart(za, zb) -> np.ndarray:
    """True where two heights differ by more than ``VERTICAL_CLEARANCE_M`` (False where either
    is unknown: without heights lanes that meet in plan meet)."""
    return geometry.vertically_apart(za, zb, VERTICAL_CLEARANCE_M)


def _lane_width_m(lane, scenario: Scenario, xy: np.ndarray) -> float | None:
    """Lane width from the distance of the centre line to its boundary road lines, else None."""
    lines = scenario.road_map.road_lines
    sides = []
    for boundaries in (lane.left_boundaries, lane.right_boundaries):
        dists = []
        for seg in boundaries:
            line = lines.get(seg.boundary_feature_id)
            if line is None or len(line.polyline) < 2:
                continue
            lo = max(0, min(seg.lane_start_index, len(xy) - 1))
            hi = max(lo, min(seg.lane_end_index, len(xy) - 1))
            pts = xy[lo : hi + 1 : 4]
            bxy = line.polyline[:, :2]
            if not np.all(np.isfinite(bxy)):
                continue
            d = shapely.distance(shapely.points(pts), shapely.linestrings(bxy))
            dists.append(d)
        if dists:
            sides.append(float(np.median(np.concatenate(dists))))
    if not sides:
        return None
    width = sum(sides) if len(sides) == 2 else 2.0 * sides[0]
    if not 2.0 <= width <= 6.0:
        return None
    return width


def repair_lanes(scenario: Scenario, default_width_m: float = 3.5) -> tuple[dict[str, LanePiece], dict]:
    """Usable lanes keyed by WOMD id (as text) plus a log of every repair made."""
    repairs = {
        "dropped_lanes": [],  # {"lane": id, "reason": ...}
        "removed_points": 0,
        "removed_links": 0,  # links to lanes that do not exist (or were dropped)
        "symmetrised_links": 0,  # links known to one side only
        "default_width_lanes": 0,
    }
    road_map = scenario.road_map
    signal_ids = set(int(x) for x in np.asarray(scenario.signals.lane_ids).tolist())
    stop_ids = {int(l) for s in road_map.stop_signs.values() for l in s.lanes}
    pieces: dict[str, LanePiece] = {}
    single_points: dict[int, np.ndarray] = {}  # WOMD id -> its one point (x, y)
    for lane_id in sorted(road_map.lanes):
        lane = road_map.lanes[lane_id]
        poly = np.asarray(lane.polyline, dtype=np.float64)
        if poly.size == 0:
            repairs["dropped_lanes"].append({"lane": int(lane_id), "reason": "no points"})
            continue
        xy, z, removed = _clean_polyline(poly.reshape(len(poly), -1))
        repairs["removed_points"] += removed
        if len(xy) < 2:
            single_points[int(lane_id)] = xy[0]
            continue
        length = float(np.sum(np.linalg.norm(np.diff(xy, axis=0), axis=1)))
        if length < MIN_LANE_LENGTH_M:
            repairs["dropped_lanes"].append({"lane": int(lane_id), "reason": "zero length"})
            continue
        width = _lane_width_m(lane, scenario, xy)
        if width is None:
            width = default_width_m
            repairs["default_width_lanes"] += 1
        speed = float(lane.speed_limit_mps) if np.isfinite(lane.speed_limit_mps) else 0.0
        pieces[str(lane_id)] = LanePiece(
            key=str(lane_id),
            womd_id=int(lane_id),
            xy=xy,
            lane_type=int(lane.type),
            speed_limit_mps=max(speed, 0.0),
            width_m=width,
            entries=[str(int(x)) for x in lane.entry_lanes],
            exits=[str(int(x)) for x in lane.exit_lanes],
            neighbors={int(n.feature_id) for n in (*lane.left_neighbors, *lane.right_neighbors)},
            has_boundaries=bool(lane.left_boundaries or lane.right_boundaries),
            interpolating=bool(lane.interpolating),
            signalised=int(lane_id) in signal_ids,
            stop_controlled=int(lane_id) in stop_ids,
            s_range_m=(0.0, length),
            z=z,
        )
    repairs["merged_single_point_lanes"] = merge_single_point_lanes(
        pieces, single_points, road_map, signal_ids, repairs)
    # Links: drop those to unknown lanes, then make both sides agree.
    for piece in pieces.values():
        for attr in ("entries", "exits"):
            links = getattr(piece, attr)
            kept = sorted({k for k in links if k in pieces and k != piece.key}, key=int)
            repairs["removed_links"] += len(links) - len(kept)
            setattr(piece, attr, kept)
    for piece in pieces.values():
        for succ in piece.exits:
            if piece.key not in pieces[succ].entries:
                pieces[succ].entries.append(piece.key)
                repairs["symmetrised_links"] += 1
        for pred in piece.entries:
            if piece.key not in pieces[pred].exits:
                pieces[pred].exits.append(piece.key)
                repairs["symmetrised_links"] += 1
    for piece in pieces.values():
        piece.entries.sort(key=int)
        piece.exits.sort(key=int)
    return pieces, repairs


def merge_single_point_lanes(pieces: dict[str, LanePiece], single_points: dict[int, np.ndarray], road_map,
                             signal_ids: set[int], repairs: dict) -> list[dict]:
    """Merge each single-point WOMD lane into the lanes it touches instead of dropping it.

    A lane of one point has no direction, so it cannot be an edge or a connection; but its links
    and its signal matter (real WOMD: a single-point lane between an approach and the
    intersection carried the signal of that movement). Its predecessors are linked straight to
    its successors (the movement it stood for is kept), and a signal it carried moves onto those
    bridged links (``LanePiece.link_signals``), or, without any, onto the links leaving (entering)
    the lane whose end (start) it touches. It is merged into the lane it touches: a linked lane
    whose end or start lies within ``SINGLE_POINT_TOUCH_M`` of the point, else any lane passing
    that close. One that touches no lane is dropped, as before. Returns one report entry per
    lane: ``{"lane", "merged_into", "bridged_links", "signal"}``.
    """
    merged = []
    for pid in sorted(single_points):
        pt, lane, key = single_points[pid], road_map.lanes[pid], str(pid)
        preds = sorted({str(int(x)) for x in lane.entry_lanes if str(int(x)) in pieces}
                       | {k for k, p in pieces.items() if key in p.exits}, key=int)
        succs = sorted({str(int(x)) for x in lane.exit_lanes if str(int(x)) in pieces}
                       | {k for k, p in pieces.items() if key in p.entries}, key=int)
        touch = [k for k in preds if np.linalg.norm(pieces[k].xy[-1] - pt) <= SINGLE_POINT_TOUCH_M]
        touch += [k for k in succs if np.linalg.norm(pieces[k].xy[0] - pt) <= SINGLE_POINT_TOUCH_M]
        if not touch:
            near = sorted((float(shapely.distance(shapely.points(pt), shapely.linestrings(p.xy))), k)
                          for k, p in pieces.items())
            touch = [k for d, k in near[:1] if d <= SINGLE_POINT_TOUCH_M]
        if not touch:
            repairs["dropped_lanes"].append({"lane": pid, "reason": "single point touching no lane"})
            continue
        into = touch[0]
        bridged = [(a, b) for a in preds for b in succs if a != b]
        for a, b in bridged:
            if b not in pieces[a].exits:
                pieces[a].exits.append(b)
            if a not in pieces[b].entries:
                pieces[b].entries.append(a)
        signal = None
        if pid in signal_ids:
            links = bridged
            if not links and np.linalg.norm(pieces[into].xy[-1] - pt) <= SINGLE_POINT_TOUCH_M:
                links = [(into, b) for b in pieces[into].exits if b != key]
            elif not links:
                links = [(a, into) for a in pieces[into].entries if a != key]
            for a, b in links:
                pieces[a].link_signals[b] = pid
            signal = {"moved_to_links": [[int(a.split(".")[0]), int(b.split(".")[0])] for a, b in links]}
        merged.append({"lane": pid, "merged_into": int(into), "bridged_links": [[int(a), int(b)] for a, b in bridged],
                       "signal": signal})
    return merged


# --------------------------------------------------------------------------------------------
# 2. classification


def make_lines(polylines: list[np.ndarray]) -> np.ndarray:
    """Shapely LineStrings of a list of (N_i, 2) arrays, built in one vectorised call."""
    if not polylines:
        return np.empty(0, dtype=object)
    coords = np.vstack(polylines)
    index = np.repeat(np.arange(len(polylines)), [len(p) for p in polylines])
    return shapely.linestrings(coords, indices=index)


def _cum_length(xy: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])


def find_crossings(pieces: dict[str, LanePiece],
                   grade_separated: set[tuple[str, str]] | None = None) -> dict[tuple[str, str], list[tuple[float, float]]]:
    """Interior crossings between lanes that are neither neighbours nor linked.

    Returns ``{(key_a, key_b): [(s_a, s_b), ...]}`` with ``key_a < key_b`` (string order) and the
    arc lengths of each crossing point on both lanes. Contacts within ``CROSSING_END_MARGIN_M``
    of a lane end are splits and merges, not crossings; plan crossings where the lanes are
    ``vertically_apart`` (one passes over the other) are not crossings either and are added to
    ``grade_separated`` when given.
    """
    keys = list(pieces)
    lines = make_lines([pieces[k].xy for k in keys])
    tree = STRtree(lines)
    left, right = tree.query(lines, predicate="intersects")
    mask = left < right
    left, right = left[mask], right[mask]
    out: dict[tuple[str, str], list[tuple[float, float]]] = {}
    if left.size == 0:
        return out
    inter = shapely.intersection(lines[left], lines[right])
    lengths = np.array([pieces[k].length_m for k in keys])
    for i, j, geom in zip(left.tolist(), right.tolist(), inter):
        a, b = pieces[keys[i]], pieces[keys[j]]
        if a.womd_id == b.womd_id:
            continue
        if b.womd_id in a.neighbors or a.womd_id in b.neighbors:
            continue
        if b.key in a.exits or b.key in a.entries:
            continue
        pts = shapely.get_coordinates(geom)
        if len(pts) == 0:
            continue
        sa = shapely.line_locate_point(lines[i], shapely.points(pts))
        sb = shapely.line_locate_point(lines[j], shapely.points(pts))
        interior = (
            (sa > CROSSING_END_MARGIN_M)
            & (sa < lengths[i] - CROSSING_END_MARGIN_M)
            & (sb > CROSSING_END_MARGIN_M)
            & (sb < lengths[j] - CROSSING_END_MARGIN_M)
        )
        apart = vertically_apart(height_at(a.z, a.xy, sa), height_at(b.z, b.xy, sb))
        if grade_separated is not None and (interior & apart).any():
            grade_separated.add(tuple(sorted((a.key, b.key))))
        interior &= ~apart
        if interior.any():
            ka, kb = sorted((a.key, b.key))
            sa_i, sb_i = sa[interior], sb[interior]
            if ka != a.key:
                sa_i, sb_i = sb_i, sa_i
            out[(ka, kb)] = sorted(zip(sa_i.tolist(), sb_i.tolist()))
    return out


def classify(pieces: dict[str, LanePiece], crossings) -> None:
    """Mark intersection lanes in place (``intersection``, ``why_intersection``)."""
    crossing_keys = {k for pair in crossings for k in pair}
    for piece in pieces.values():
        reasons = []
        if not piece.has_boundaries:
            reasons.append("no boundaries")
        if piece.interpolating:
            reasons.append("interpolating")
        if piece.signalised:
            reasons.append("signalised")
        if piece.key in crossing_keys:
            reasons.append("crosses another lane")
        piece.intersection = bool(reasons)
        piece.why_intersection = ", ".join(reasons)


# --------------------------------------------------------------------------------------------
# 3. lanes without a way in or out


def _slice_polyline(xy: np.ndarray, s0: float, s1: float, z: np.ndarray | None = None):
    """The part of ``xy`` between arc lengths ``s0 < s1`` (end points interpolated); with ``z``
    given, returns ``(xy, z)`` with the heights of the kept points."""
    cum = _cum_length(xy)
    inside = (cum > s0) & (cum < s1)
    s = np.concatenate([[s0], cum[inside], [s1]])
    out = np.column_stack([np.interp(s, cum, xy[:, 0]), np.interp(s, cum, xy[:, 1])])
    step = np.linalg.norm(np.diff(out, axis=0), axis=1)
    keep = np.concatenate([[True], step > DUPLICATE_POINT_TOLERANCE_M])
    if z is None:
        return out[keep]
    return out[keep], np.interp(s, cum, z)[keep]


def _slice_piece(piece: LanePiece, s0: float, s1: float) -> tuple[np.ndarray, np.ndarray | None]:
    if piece.z is None:
        return _slice_polyline(piece.xy, s0, s1), None
    return _slice_polyline(piece.xy, s0, s1, piece.z)


def open_dead_intersection_lanes(pieces: dict[str, LanePiece], crossings, repairs: dict) -> None:
    """Give every intersection lane a way in and out.

    An intersection lane without predecessors (successors) cannot be a junction connection. If
    it crosses other lanes it runs *through* the intersection without a split at the stop line:
    cut a road stub off its start (end) just before its first (after its last) crossing. If it
    crosses nothing it is a lane of its own and becomes a road lane.
    """
    cross_s: dict[str, list[float]] = defaultdict(list)
    for (ka, kb), pts in crossings.items():
        for sa, sb in pts:
            cross_s[ka].append(sa)
            cross_s[kb].append(sb)
    repairs.setdefault("split_through_lanes", [])
    repairs.setdefault("promoted_to_road", [])
    for key in list(pieces):
        piece = pieces[key]
        if not piece.intersection:
            continue
        need_in, need_out = not piece.entries, not piece.exits
        if not (need_in or need_out):
            continue
        length = piece.length_m
        s = sorted(cross_s.get(key, []))
        s_in = s[0] - THROUGH_LANE_STUB_CLEARANCE_M if s else None
        s_out = s[-1] + THROUGH_LANE_STUB_CLEARANCE_M if s else None
        can_in = s_in is not None and s_in >= MIN_STUB_LENGTH_M
        can_out = s_out is not None and length - s_out >= MIN_STUB_LENGTH_M
        if (need_in and not can_in) or (need_out and not can_out) or (
            need_in and need_out and s_in >= s_out
        ):
            piece.intersection = False
            repairs["promoted_to_road"].append(piece.womd_id)
            continue
        lo = s_in if need_in else 0.0
        hi = s_out if need_out else length
        base = piece.s_range_m[0]
        if need_in:
            xy_in, z_in = _slice_piece(piece, 0.0, lo)
            stub = LanePiece(
                key=f"{key}.in", womd_id=piece.womd_id, xy=xy_in, z=z_in,
                lane_type=piece.lane_type, speed_limit_mps=piece.speed_limit_mps,
                width_m=piece.width_m, entries=[], exits=[key], neighbors=set(piece.neighbors),
                has_boundaries=piece.has_boundaries, stop_controlled=piece.stop_controlled,
                s_range_m=(base, base + lo),
            )
            pieces[stub.key] = stub
            piece.entries = [stub.key]
        if need_out:
            xy_out, z_out = _slice_piece(piece, hi, length)
            stub = LanePiece(
                key=f"{key}.out", womd_id=piece.womd_id, xy=xy_out, z=z_out,
                lane_type=piece.lane_type, speed_limit_mps=piece.speed_limit_mps,
                width_m=piece.width_m, entries=[key], exits=[], neighbors=set(piece.neighbors),
                has_boundaries=piece.has_boundaries, s_range_m=(base + hi, base + length),
            )
            pieces[stub.key] = stub
            piece.exits = [stub.key]
        piece.xy, piece.z = _slice_piece(piece, lo, hi)
        piece.s_range_m = (base + lo, base + hi)
        repairs["split_through_lanes"].append(piece.womd_id)


# --------------------------------------------------------------------------------------------
# 4./5. grouping into junctions and nodes


def _contact_at_one_level(a: LanePiece, b: LanePiece, line_a, line_b) -> bool:
    """Whether lanes ``a`` and ``b`` (in plan within ``CONTACT_DISTANCE_M``) come that close
    somewhere at the same level: the vertices of each within the contact distance of the other,
    compared in height with the other's nearest point. A lane on a bridge over another is
    close in plan but never at one level."""
    if a.z is None or b.z is None:
        return True
    for p, q, line_q in ((a, b, line_b), (b, a, line_a)):
        pts = shapely.points(p.xy)
        near = shapely.distance(pts, line_q) <= CONTACT_DISTANCE_M
        if not near.any():
            continue
        s_q = shapely.line_locate_point(line_q, pts[near])
        if (~vertically_apart(p.z[near], height_at(q.z, q.xy, s_q))).any():
            return True
    return False


def _group_intersections(pieces: dict[str, LanePiece]) -> UnionFind:
    uf = UnionFind()
    inter = [k for k, p in pieces.items() if p.intersection]
    for k in inter:
        uf.add(("L", k))
        for succ in pieces[k].exits:
            if pieces[succ].intersection:
                uf.union(("L", k), ("L", succ))
    if inter:
        lines = make_lines([pieces[k].xy for k in inter])
        tree = STRtree(lines)
        a, b = tree.query(lines, predicate="dwithin", distance=CONTACT_DISTANCE_M)
        for i, j in zip(a.tolist(), b.tolist()):
            if i < j and _contact_at_one_level(pieces[inter[i]], pieces[inter[j]], lines[i], lines[j]):
                uf.union(("L", inter[i]), ("L", inter[j]))
    return uf


def assign_nodes(pieces: dict[str, LanePiece]) -> tuple[dict[str, str], dict[str, str], dict[str, str]]:
    """SUMO node of every road lane's start and end and of every intersection lane.

    Union-find over lane ends: an intersection cluster is one node; a road lane's end joins the
    node of each of its successors' starts (road or intersection), which makes lane splits and
    merges outside intersections single nodes too. Returns (from_node, to_node, node_of_lane).
    """
    uf = _group_intersections(pieces)
    for key, piece in pieces.items():
        if piece.intersection:
            continue
        uf.add(("S", key))
        uf.add(("E", key))
        for succ in piece.exits:
            target = ("L", succ) if pieces[succ].intersection else ("S", succ)
            uf.union(("E", key), target)
        for pred in piece.entries:
            if pieces[pred].intersection:
                uf.union(("S", key), ("L", pred))
    # Name the groups deterministically: junctions (with intersection lanes) "J<n>", others "n<n>".
    groups = uf.groups()
    roots = sorted(groups, key=lambda r: min(int(_womd_of(m[1])) * 10 + _kind_rank(m[0]) for m in groups[r]))
    name: dict = {}
    nj = nn = 0
    for root in roots:
        members = groups[root]
        if any(m[0] == "L" for m in members):
            name[root] = f"J{nj}"
            nj += 1
        else:
            name[root] = f"n{nn}"
            nn += 1
    from_node, to_node, node_of_lane = {}, {}, {}
    for key, piece in pieces.items():
        if piece.intersection:
            node_of_lane[key] = name[uf.find(("L", key))]
        else:
            from_node[key] = name[uf.find(("S", key))]
            to_node[key] = name[uf.find(("E", key))]
    return from_node, to_node, node_of_lane


def _womd_of(key: str) -> str:
    return key.split(".")[0]


def _kind_rank(kind: str) -> int:
    return {"L": 0, "S": 1, "E": 2}[kind]


# --------------------------------------------------------------------------------------------
# 6. paths


def enumerate_paths(pieces: dict[str, LanePiece], from_node, to_node, node_of_lane) -> tuple[list[JunctionPath], list]:
    """Every in-lane -> intersection lanes -> out-lane path, plus direct road-to-road links.

    Where two paths join the same in- and out-lane (SUMO allows one connection per lane pair)
    the shorter one is kept; the others are returned as the second value.
    """
    paths: list[JunctionPath] = []
    for key in (k for k, p in pieces.items() if not p.intersection):
        piece = pieces[key]
        for succ in piece.exits:
            if not pieces[succ].intersection:
                paths.append(JunctionPath(key, (), succ, to_node[key]))
                continue
            stack = [(succ, (succ,))]
            while stack:
                lane, via = stack.pop()
                for nxt in pieces[lane].exits:
                    if not pieces[nxt].intersection:
                        paths.append(JunctionPath(key, via, nxt, node_of_lane[via[0]]))
                    elif nxt not in via and len(via) < MAX_PATH_LANES:
                        stack.append((nxt, via + (nxt,)))
    best: dict[tuple[str, str], JunctionPath] = {}
    dropped = []
    for path in paths:
        pair = (path.from_key, path.to_key)
        length = sum(pieces[k].length_m for k in path.via)
        if pair in best:
            old = best[pair]
            old_len = sum(pieces[k].length_m for k in old.via)
            if (length, path.via) < (old_len, old.via):
                best[pair], path = path, old
            dropped.append(path)
        else:
            best[pair] = path
    kept = sorted(best.values(), key=lambda p: (p.junction, p.from_key, p.to_key))
    return kept, dropped


def _path_keys(path: JunctionPath, with_ends: bool) -> list[str]:
    return ([path.from_key] if with_ends else []) + list(path.via) + ([path.to_key] if with_ends else [])


def path_polyline(pieces: dict[str, LanePiece], path: JunctionPath, with_ends: bool = False) -> np.ndarray:
    """The concatenated WOMD polylines of a path (optionally with its in- and out-lane)."""
    return path_polyline_z(pieces, path, with_ends)[0]


def path_polyline_z(pieces: dict[str, LanePiece], path: JunctionPath,
                    with_ends: bool = False) -> tuple[np.ndarray, np.ndarray | None]:
    """``path_polyline`` and the height of each of its points (None where a lane has none)."""
    keys = _path_keys(path, with_ends)
    if not keys:
        a, b = pieces[path.from_key], pieces[path.to_key]
        z = None if a.z is None or b.z is None else np.array([a.z[-1], b.z[0]])
        return np.vstack([a.xy[-1], b.xy[0]]), z
    xy = np.vstack([pieces[k].xy for k in keys])
    heights = [pieces[k].z for k in keys]
    z = None if any(h is None for h in heights) else np.concatenate(heights)
    step = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    keep = np.concatenate([[True], step > DUPLICATE_POINT_TOLERANCE_M])
    return xy[keep], (None if z is None else z[keep])


def cross_at_one_level(xy_a: np.ndarray, z_a, xy_b: np.ndarray, z_b, line_a=None, line_b=None) -> bool:
    """Whether two polylines meet in plan at a point where they are not ``vertically_apart``
    (in plan alone when either has no heights)."""
    line_a = shapely.linestrings(xy_a) if line_a is None else line_a
    line_b = shapely.linestrings(xy_b) if line_b is None else line_b
    if not shapely.intersects(line_a, line_b):
        return False
    if z_a is None or z_b is None:
        return True
    pts = shapely.get_coordinates(shapely.intersection(line_a, line_b))
    if len(pts) == 0:
        return True  # touching without a point (numerically): treat as meeting
    points = shapely.points(pts)
    za = height_at(z_a, xy_a, shapely.line_locate_point(line_a, points))
    zb = height_at(z_b, xy_b, shapely.line_locate_point(line_b, points))
    return bool((~vertically_apart(za, zb)).any())


def paths_meet(pieces: dict[str, LanePiece], pi: JunctionPath, pj: JunctionPath, geom_i=None, geom_j=None) -> str | None:
    """How two junction paths meet: ``"merge"`` (same out-lane or a shared intersection lane),
    ``"cross"`` (their intersection-lane polylines cross at one level), ``"diverge"`` (same
    in-lane) or None (they never meet in 3-D). ``geom_*`` are optional prebuilt
    ``(xy, z, line)`` of the paths."""
    if pi.from_key == pj.from_key:
        return "diverge"
    if pi.to_key == pj.to_key or set(pi.via) & set(pj.via):
        return "merge"
    xy_i, z_i, line_i = geom_i if geom_i is not None else (*path_polyline_z(pieces, pi), None)
    xy_j, z_j, line_j = geom_j if geom_j is not None else (*path_polyline_z(pieces, pj), None)
    return "cross" if cross_at_one_level(xy_i, z_i, xy_j, z_j, line_i, line_j) else None


def path_conflicts(pieces: dict[str, LanePiece], paths: list[JunctionPath]) -> list[tuple[int, int, str]]:
    """Pairs of paths of one junction, entering from different lanes, that cross or merge.

    These are the pairs SUMO's junction logic must treat as foes. Returns ``(i, j, kind)`` with
    ``i < j`` indices into ``paths`` and kind ``"merge"`` (same out-lane, or paths that share an
    intersection lane) or ``"cross"`` (their intersection-lane polylines intersect at one level:
    a path over another on a bridge is no conflict).
    """
    by_junction: dict[str, list[int]] = defaultdict(list)
    for i, p in enumerate(paths):
        by_junction[p.junction].append(i)
    out: list[tuple[int, int, str]] = []
    for idx in by_junction.values():
        if len(idx) < 2:
            continue
        geoms = [path_polyline_z(pieces, paths[i]) for i in idx]
        lines = make_lines([g[0] for g in geoms])
        tree = STRtree(lines)
        a, b = tree.query(lines, predicate="intersects")
        touching = {(i, j) for i, j in zip(a.tolist(), b.tolist()) if i < j}
        for i in range(len(idx)):
            for j in range(i + 1, len(idx)):
                pi, pj = paths[idx[i]], paths[idx[j]]
                if pi.from_key == pj.from_key:
                    continue
                if pi.to_key == pj.to_key or set(pi.via) & set(pj.via):
                    out.append((idx[i], idx[j], "merge"))
                elif (i, j) in touching and cross_at_one_level(geoms[i][0], geoms[i][1], geoms[j][0], geoms[j][1],
                                                               lines[i], lines[j]):
                    out.append((idx[i], idx[j], "cross"))
    return sorted(out)


# --------------------------------------------------------------------------------------------
# driver


def build_lane_graph(scenario: Scenario, default_width_m: float = 3.5) -> LaneGraph:
    """Repair, classify, split, group and connect the lanes of ``scenario``."""
    pieces, repairs = repair_lanes(scenario, default_width_m)
    grade_separated: set[tuple[str, str]] = set()
    crossings = find_crossings(pieces, grade_separated)
    classify(pieces, crossings)
    open_dead_intersection_lanes(pieces, crossings, repairs)
    repairs.setdefault("joined_into_junction", [])
    # Road lanes with both ends in one junction (split at a crosswalk inside it) join it; repeat
    # because joining can merge junctions.
    for _ in range(len(pieces) + 1):
        from_node, to_node, node_of_lane = assign_nodes(pieces)
        loops = [
            k for k, p in pieces.items()
            if not p.intersection and from_node[k] == to_node[k] and from_node[k].startswith("J")
            and p.entries and p.exits
        ]
        if not loops:
            break
        for k in loops:
            pieces[k].intersection = True
            pieces[k].why_intersection = "both ends inside one junction"
            repairs["joined_into_junction"].append(k)
    pieces = dict(sorted(pieces.items(), key=lambda kv: _piece_sort_key(kv[0])))
    paths, dropped = enumerate_paths(pieces, from_node, to_node, node_of_lane)
    repairs["ambiguous_paths_dropped"] = len(dropped)
    junction_lanes: dict[str, list[str]] = defaultdict(list)
    for k, j in node_of_lane.items():
        junction_lanes[j].append(k)
    crossing_pairs = sorted(
        (a, b) for (a, b) in crossings
        if a in pieces and b in pieces and pieces[a].intersection and pieces[b].intersection
    )
    graph = LaneGraph(
        scenario_id=scenario.scenario_id,
        lanes=pieces,
        junction_of_lane=dict(sorted(node_of_lane.items())),
        junction_lanes={j: sorted(v, key=_piece_sort_key) for j, v in sorted(junction_lanes.items())},
        paths=paths,
        repairs=repairs,
        crossing_pairs=crossing_pairs,
        grade_separated_pairs=sorted(grade_separated),
        from_node=from_node,
        to_node=to_node,
    )
    return graph


def _piece_sort_key(key: str):
    base, _, part = key.partition(".")
    return (int(base), part)
