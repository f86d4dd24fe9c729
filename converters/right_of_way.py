"""Make SUMO's junction logic (``<request foes/response>``) say what the WOMD map says.

Why a post-edit of netconvert's net: netconvert decides which connections of a node are foes
from the order of the edges around the node (their directions), not from the connection shapes
we give it. At WOMD intersections whose lanes do not meet at one point (a skewed four-way, a
wide junction whose turns run 3 m and more apart) it makes foes of paths that never meet
(the sample: ``162->172->190`` and ``194.in->194->192``) and misses paths that merge into a
shared intersection lane and part again. None of its options (connection ``pass``,
``uncontrolled``, junction ``type``, ``--junctions.*``) takes the conflict list from outside:
``pass`` only drops a link's own yielding, ``<prohibition>`` only adds yielding. So after
netconvert the converter rewrites, per junction, the foe bits from its own conflict list
(``lane_graph.path_conflicts``: paths from different in-lanes that cross at one level or merge):

- a pair netconvert made foes but the map does not: foe and response bits cleared both ways,
  and the other link's internal lanes dropped from an internal junction's ``intLanes`` (the
  lanes a vehicle waiting inside the junction watches);
- a conflicting pair netconvert missed: foe bits set both ways, and the response bit of the
  link that yields (``_yielder``); both yield at an ``allway_stop`` (SUMO then serves the
  first to arrive, as netconvert does there);
- a pair both agree on keeps netconvert's response (its priority and turn rules);
- pairs from the same in-lane keep netconvert's bits (they never meet ahead of the stop line).

A link whose response becomes all zero (or non-zero) at a priority junction gets state ``M``
(``m``) on its connection: SUMO lets an upper-case link pass without looking at foes. (The
connections of internal lanes keep theirs: netconvert writes ``m`` there only towards an
internal junction, whose own foes are its ``intLanes``.)

Bits in a ``foes``/``response`` string run from the highest request index (left) to index 0
(right), as in netconvert's output.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from lxml import etree

from p4p_sumo.converters.lane_graph import JunctionPath

#: Link states of SUMO connections that rank highest to lowest when one of two links must yield
#: (``M`` major, ``m`` minor, ``=`` equal, ``s`` stop, ``w`` all-way stop; traffic-light states
#: rank as uncontrolled, the signal decides there).
_STATE_RANK = {"M": 3, "O": 2, "o": 2, "m": 1, "=": 1, "s": 0, "w": 0}


@dataclass
class RightOfWayEdit:
    """What the rewrite changed in one net (path index pairs into ``LaneGraph.paths``)."""

    removed: list[tuple[int, int]] = field(default_factory=list)  # false foes netconvert set
    added: list[tuple[int, int]] = field(default_factory=list)  # conflicts netconvert missed
    unmapped_paths: list[int] = field(default_factory=list)  # paths without a SUMO link

    def as_report(self, name_of) -> dict:
        return {
            "removed_false_foes": [[name_of(i), name_of(j)] for i, j in self.removed],
            "added_missed_foes": [[name_of(i), name_of(j)] for i, j in self.added],
            "paths_without_link": [name_of(i) for i in self.unmapped_paths],
        }


@dataclass
class _Link:
    junction: str
    index: int  # request index
    state: str
    from_priority: int
    straight: bool


def _request_links(root, paths: list[JunctionPath]) -> dict[int, _Link]:
    """``path index -> its SUMO link`` (request index of its junction), read from the net.

    A link is named in its junction's ``intLanes`` by its last internal lane where an internal
    junction splits it, so the chain of internal lanes is followed from the connection's ``via``.
    """
    int_index: dict[str, tuple[str, int]] = {}
    for j in root.iterfind("junction"):
        if j.get("type") == "internal":
            continue
        for i, lane in enumerate((j.get("intLanes") or "").split()):
            int_index[lane] = (j.get("id"), i)
    priority = {e.get("id"): int(e.get("priority", "0")) for e in root.iterfind("edge")
                if e.get("function") != "internal"}
    by_pair: dict[tuple[str, str], etree._Element] = {}
    next_via: dict[str, str] = {}
    for c in root.iterfind("connection"):
        frm = c.get("from")
        if frm.startswith(":"):
            if c.get("via"):
                next_via[f"{frm}_{c.get('fromLane')}"] = c.get("via")
        elif c.get("via"):
            by_pair[(frm, c.get("to"))] = c
    out: dict[int, _Link] = {}
    for k, path in enumerate(paths):
        conn = by_pair.get((path.from_key, path.to_key))
        if conn is None:
            continue
        lane, guard = conn.get("via"), 0
        while lane not in int_index and lane in next_via and guard < 16:
            lane, guard = next_via[lane], guard + 1
        if lane in int_index:
            jid, idx = int_index[lane]
            out[k] = _Link(jid, idx, conn.get("state", "M"), priority.get(path.from_key, 0),
                           conn.get("dir") == "s")
    return out


def _yielder(a: _Link, b: _Link, allway: bool) -> tuple[bool, bool]:
    """Whether link ``a`` (and ``b``) yields to the other on a conflict netconvert missed.

    Lower link state (stop before minor before major), then lower in-edge priority, then a turn
    before a straight movement; a full tie goes to the lower request index. At all-way stops
    both yield (first come, first served)."""
    if allway:
        return True, True
    ka = (_STATE_RANK.get(a.state, 1), a.from_priority, a.straight, -a.index)
    kb = (_STATE_RANK.get(b.state, 1), b.from_priority, b.straight, -b.index)
    return (ka < kb), (kb < ka)


def _bit(row: list[str], i: int) -> str:
    return row[len(row) - 1 - i]


def _set(row: list[str], i: int, value: str) -> None:
    row[len(row) - 1 - i] = value


def rewrite_junction_logic(net_path: Path | str, paths: list[JunctionPath],
                           conflicts: list[tuple[int, int, str]]) -> RightOfWayEdit:
    """Rewrite the foe/response bits of ``net_path`` in place from ``conflicts`` (module doc)."""
    tree = etree.parse(str(net_path))
    root = tree.getroot()
    links = _request_links(root, paths)
    edit = RightOfWayEdit(unmapped_paths=[k for k in range(len(paths)) if k not in links])
    want = {(i, j) for i, j, _ in conflicts}
    by_junction: dict[str, list[int]] = defaultdict(list)
    for k, link in links.items():
        by_junction[link.junction].append(k)
    junctions = {j.get("id"): j for j in root.iterfind("junction")}
    internal_of: dict[str, dict[int, etree._Element]] = defaultdict(dict)
    for jid, j in junctions.items():
        if j.get("type") != "internal":
            continue
        # An internal junction is named after the link's last internal lane (the intLanes entry).
        main = jid[1:].rsplit("_", 2)[0]
        lanes = (junctions.get(main).get("intLanes") or "").split() if main in junctions else []
        if jid in lanes:
            internal_of[main][lanes.index(jid)] = j
    conn_of = {(c.get("from"), c.get("to")): c for c in root.iterfind("connection")
               if not c.get("from").startswith(":")}
    for jid in sorted(by_junction):
        node = junctions[jid]
        requests = {int(r.get("index")): r for r in node.iterfind("request")}
        foes = {i: list(r.get("foes")) for i, r in requests.items()}
        resp = {i: list(r.get("response")) for i, r in requests.items()}
        allway = node.get("type") == "allway_stop"
        members = sorted(by_junction[jid])
        changed = False
        for a_pos, ka in enumerate(members):
            for kb in members[a_pos + 1:]:
                pa, pb = paths[ka], paths[kb]
                la, lb = links[ka], links[kb]
                if pa.from_key == pb.from_key or la.index == lb.index:
                    continue
                is_foe = _bit(foes[la.index], lb.index) == "1" or _bit(foes[lb.index], la.index) == "1"
                conflict = (min(ka, kb), max(ka, kb)) in want
                if is_foe and not conflict:
                    for x, y in ((la, lb), (lb, la)):
                        _set(foes[x.index], y.index, "0")
                        _set(resp[x.index], y.index, "0")
                    edit.removed.append((min(ka, kb), max(ka, kb)))
                    changed = True
                elif conflict and not is_foe:
                    ya, yb = _yielder(la, lb, allway)
                    for x, y, yields in ((la, lb, ya), (lb, la, yb)):
                        _set(foes[x.index], y.index, "1")
                        if yields:
                            _set(resp[x.index], y.index, "1")
                    edit.added.append((min(ka, kb), max(ka, kb)))
                    changed = True
        if not changed:
            continue
        for i, r in requests.items():
            r.set("response", "".join(resp[i]))
            r.set("foes", "".join(foes[i]))
        lanes = (node.get("intLanes") or "").split()
        for own, ij in internal_of.get(jid, {}).items():
            kept = [lane for lane in (ij.get("intLanes") or "").split()
                    if lane not in lanes or _bit(foes[own], lanes.index(lane)) == "1"]
            ij.set("intLanes", " ".join(kept))
        if node.get("type") in ("priority", "priority_stop"):
            for k in members:
                path = paths[k]
                conn = conn_of.get((path.from_key, path.to_key))
                state = conn.get("state") if conn is not None else None
                yields = "1" in resp[links[k].index]
                if (state == "M" and yields) or (state == "m" and not yields):
                    conn.set("state", "m" if yields else "M")
    edit.removed.sort()
    edit.added.sort()
    if edit.removed or edit.added:
        # netconvert's own declaration line, so an edited net looks like any other.
        Path(net_path).write_bytes(b'<?xml version="1.0" encoding="UTF-8"?>\n\n'
                                   + etree.tostring(root, encoding="UTF-8") + b"\n")
    return edit
