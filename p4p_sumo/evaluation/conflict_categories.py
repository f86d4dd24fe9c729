"""Scenario conflict categories (paper Table I; ``docs/compare.md``, "Conflict categories").

Why this exists: the paper evaluates predictors only on scenarios whose conflict is
*non-trivial*, i.e. not settled by one agent already standing in the other's way or by a red
light. ``p4p-sumo conflicts`` prints the table, ``p4p-sumo compare --conflicts non-trivial``
selects scenarios with it. Everything is computed on the *logged* trajectories (no simulation),
from the current step (10) to the end of the log.

Pairs: the two ``objects_of_interest`` when the scenario has exactly two valid ones (WOMD
interactive split); otherwise the ego that a seed-0 run would choose (``ego.choose_ego``)
against every other agent.

Per pair, in this order (the first that applies):

- **none**: the logged paths never cross in space (``geometry.trajectories_overlap_any_time``
  over every valid box of both, steps 10..90);
- **blocking**: at the current step one agent's box already overlaps a box of the other's
  future path (steps 11..90);
- **traffic-light**: at the crossing step (the first step at which either agent enters the
  other's path) exactly one agent's signal-controlled lane shows stop (``STOP_SIGNAL_STATES``).
  An agent's lane is the controlled lane it is matched to (within ``LANE_MATCH_DISTANCE_M`` of
  the centre line, heading within ``LANE_MATCH_HEADING_RAD``) at the matched step nearest to
  when it enters the other's path, preferring earlier steps (the lane it approaches on).
  Pedestrians are never matched to lanes; an unmatched agent's lane "does not show stop";
- **non-trivial**: any other crossing.

A scenario takes its hardest pair's category (non-trivial > traffic-light > blocking > none).
A scenario with no usable pair (no two objects of interest, no usable ego) is **none**.

Results are cached per record (file, offset, size, mtime, ``CATEGORY_VERSION``) in
``$P4P_SUMO_CACHE/conflict-categories.sqlite``; bump ``CATEGORY_VERSION`` when a rule changes.
"""

from __future__ import annotations

import enum
import json
import os
import sqlite3
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from p4p_sumo.scenario import STOP_SIGNAL_STATES, ObjectType, Scenario, StartStepError, StateColumn
from p4p_sumo.converters.scenario_index import IndexEntry, default_cache_dir
from p4p_sumo.ego import NoUsableEgoError, choose_ego
from p4p_sumo.geometry import boxes_from_states, trajectories_overlap_any_time

#: Bump when a rule above changes: cached categories of older versions are recomputed.
CATEGORY_VERSION = 2  # 2: records of other lengths are categorised on their default window
LANE_MATCH_DISTANCE_M = 2.0
LANE_MATCH_HEADING_RAD = np.pi / 4


class ConflictCategory(enum.IntEnum):
    """Ordered by hardness: a scenario takes the maximum over its pairs."""

    NONE = 0
    BLOCKING = 1
    TRAFFIC_LIGHT = 2
    NON_TRIVIAL = 3

    @property
    def key(self) -> str:
        """Command-line / JSON name (``none``, ``blocking``, ``traffic-light``, ``non-trivial``)."""
        return self.name.lower().replace("_", "-")

    @property
    def label(self) -> str:
        """Row label of the paper's Table I."""
        return _LABELS[self]

    @classmethod
    def from_key(cls, key: str) -> "ConflictCategory":
        for category in cls:
            if category.key == key:
                return category
        raise ValueError(f"unknown conflict category {key!r} (known: {', '.join(c.key for c in cls)})")


_LABELS = {
    ConflictCategory.NONE: "no conflict",
    ConflictCategory.BLOCKING: "trivial, blocking",
    ConflictCategory.TRAFFIC_LIGHT: "trivial, traffic light",
    ConflictCategory.NON_TRIVIAL: "non-trivial",
}

#: The paper's Table I shares (%, WOMD interactive), in ``ConflictCategory`` order.
PAPER_SHARES_PCT = {
    "training": (13.46, 48.54, 27.27, 10.73),
    "validation": (3.12, 53.30, 29.30, 14.28),
}


@dataclass(frozen=True)
class PairCategory:
    """One pair's category; ``crossing_step`` is the absolute step at which the first of the two
    enters the other's path (None without a crossing)."""

    track_a: int
    track_b: int
    category: ConflictCategory
    crossing_step: int | None

    def to_json(self) -> dict:
        return {"track_a": self.track_a, "track_b": self.track_b, "category": self.category.key,
                "crossing_step": self.crossing_step}

    @classmethod
    def from_json(cls, d: dict) -> "PairCategory":
        return cls(int(d["track_a"]), int(d["track_b"]), ConflictCategory.from_key(d["category"]),
                   None if d["crossing_step"] is None else int(d["crossing_step"]))


@dataclass(frozen=True)
class ScenarioCategory:
    """A scenario's category and the crossing pairs behind it (pairs without a crossing are
    not kept). ``source``: ``objects_of_interest``, ``ego`` or ``no-pair``."""

    scenario_id: str
    category: ConflictCategory
    source: str
    pairs: tuple[PairCategory, ...]

    def to_json(self) -> dict:
        return {"scenario_id": self.scenario_id, "category": self.category.key, "source": self.source,
                "pairs": [p.to_json() for p in self.pairs]}

    @classmethod
    def from_json(cls, d: dict) -> "ScenarioCategory":
        return cls(d["scenario_id"], ConflictCategory.from_key(d["category"]), d["source"],
                   tuple(PairCategory.from_json(p) for p in d["pairs"]))


# --------------------------------------------------------------------------------------------
# Signal-controlled lanes
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _SignalLanes:
    """Centre-line segments of every signal-controlled lane that the map has."""

    columns: np.ndarray  # (L,) column of each lane in TrafficSignals.states
    seg_start: np.ndarray  # (S, 2)
    seg_vec: np.ndarray  # (S, 2)
    seg_heading: np.ndarray  # (S,)
    seg_lane: np.ndarray  # (S,) index into columns


def _signal_lanes(scenario: Scenario) -> _SignalLanes:
    columns, starts, vecs, lanes = [], [], [], []
    for column, lane_id in enumerate(scenario.signals.lane_ids.tolist()):
        lane = scenario.road_map.lanes.get(int(lane_id))
        if lane is None or lane.polyline.shape[0] < 2:
            continue
        xy = lane.polyline[:, :2]
        vec = np.diff(xy, axis=0)
        keep = np.hypot(vec[:, 0], vec[:, 1]) > 1e-6
        if not keep.any():
            continue
        lanes.append(np.full(int(keep.sum()), len(columns)))
        columns.append(column)
        starts.append(xy[:-1][keep])
        vecs.append(vec[keep])
    if not columns:
        empty = np.zeros((0, 2))
        return _SignalLanes(np.zeros(0, dtype=np.int64), empty, empty, np.zeros(0), np.zeros(0, dtype=np.int64))
    vec = np.concatenate(vecs)
    return _SignalLanes(np.array(columns), np.concatenate(starts), vec,
                        np.arctan2(vec[:, 1], vec[:, 0]), np.concatenate(lanes))


def _lane_per_step(lanes: _SignalLanes, states: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """``(T,)`` index into ``lanes.columns`` of the controlled lane under each state, -1 if none."""
    out = np.full(valid.shape[0], -1, dtype=np.int64)
    if lanes.columns.size == 0 or not valid.any():
        return out
    steps = np.flatnonzero(valid)
    p = states[steps][:, [StateColumn.X, StateColumn.Y]]  # (T', 2)
    rel = p[:, None, :] - lanes.seg_start[None]  # (T', S, 2)
    len2 = np.einsum("sk,sk->s", lanes.seg_vec, lanes.seg_vec)
    u = np.clip(np.einsum("tsk,sk->ts", rel, lanes.seg_vec) / len2, 0.0, 1.0)
    d = np.linalg.norm(rel - u[..., None] * lanes.seg_vec[None], axis=-1)  # (T', S)
    dh = np.abs(np.mod(states[steps, StateColumn.HEADING][:, None] - lanes.seg_heading[None] + np.pi, 2 * np.pi) - np.pi)
    d = np.where((dh <= LANE_MATCH_HEADING_RAD) & (d <= LANE_MATCH_DISTANCE_M), d, np.inf)
    best = np.argmin(d, axis=1)
    hit = np.isfinite(d[np.arange(steps.size), best])
    out[steps[hit]] = lanes.seg_lane[best[hit]]
    return out


def _lane_near_step(lane_of_step: np.ndarray, step: int) -> int:
    """The matched lane at ``step``, else at the latest earlier matched step, else the earliest
    later one; -1 when the agent is never on a controlled lane."""
    matched = np.flatnonzero(lane_of_step >= 0)
    if matched.size == 0:
        return -1
    before = matched[matched <= step]
    return int(lane_of_step[before[-1] if before.size else matched[0]])


# --------------------------------------------------------------------------------------------
# Pairs and scenarios
# --------------------------------------------------------------------------------------------


def _pairs(scenario: Scenario) -> tuple[str, list[tuple[int, int]]]:
    tracks = scenario.tracks
    t0 = scenario.current_time_index
    present = [i for i in range(tracks.num_tracks) if tracks.valid[i, t0:].any()]
    ids = tracks.ids.tolist()
    ooi = [ids.index(i) for i in scenario.objects_of_interest if i in ids]
    ooi = [i for i in dict.fromkeys(ooi) if i in present]
    if len(ooi) == 2:
        return "objects_of_interest", [(ooi[0], ooi[1])]
    try:
        ego = choose_ego(scenario, seed=0).track_index
    except NoUsableEgoError:
        return "no-pair", []
    return "ego", [(ego, j) for j in present if j != ego]


def categorize_scenario(scenario: Scenario) -> ScenarioCategory:
    """The Table I category of one scenario (rules in the module docstring), on the 91-step
    window a run of the record sees by default (``Scenario.window``: the record itself for
    WOMD's 91-step records)."""
    if scenario.record_window is None:
        try:
            scenario = scenario.window()
        except StartStepError:  # a record too short to run: no pair to categorise
            return ScenarioCategory(scenario.scenario_id, ConflictCategory.NONE, "no-pair", ())
    tracks = scenario.tracks
    t0 = scenario.current_time_index
    source, pairs = _pairs(scenario)
    if not pairs:
        return ScenarioCategory(scenario.scenario_id, ConflictCategory.NONE, source, ())
    boxes = boxes_from_states(tracks.states[:, t0:])  # (A, T', 5)
    valid = tracks.valid[:, t0:]
    a_idx = np.array([a for a, _ in pairs])
    b_idx = np.array([b for _, b in pairs])
    cross = trajectories_overlap_any_time(boxes[a_idx], boxes[b_idx], valid[a_idx], valid[b_idx])
    # Blocking: the box at the current step against the other's future boxes, both ways.
    now_a = trajectories_overlap_any_time(boxes[a_idx, :1], boxes[b_idx, 1:], valid[a_idx, :1], valid[b_idx, 1:])
    now_b = trajectories_overlap_any_time(boxes[b_idx, :1], boxes[a_idx, 1:], valid[b_idx, :1], valid[a_idx, 1:])
    signal_lanes = _signal_lanes(scenario)
    lane_cache: dict[int, np.ndarray] = {}

    def lane_at(track: int, step: int) -> int:
        if tracks.object_types[track] == ObjectType.PEDESTRIAN:
            return -1
        if track not in lane_cache:
            lane_cache[track] = _lane_per_step(signal_lanes, tracks.states[track], tracks.valid[track])
        return _lane_near_step(lane_cache[track], step)

    def shows_stop(lane: int, step: int) -> bool:
        return lane >= 0 and int(scenario.signals.states[step, signal_lanes.columns[lane]]) in STOP_SIGNAL_STATES

    found = []
    for k, (a, b) in enumerate(pairs):
        if not cross.overlap[k]:
            continue
        enter_a, enter_b = t0 + int(cross.first_step_a[k]), t0 + int(cross.first_step_b[k])
        step = min(enter_a, enter_b)
        if now_a.overlap[k] or now_b.overlap[k]:
            category = ConflictCategory.BLOCKING
        elif shows_stop(lane_at(a, enter_a), step) != shows_stop(lane_at(b, enter_b), step):
            category = ConflictCategory.TRAFFIC_LIGHT
        else:
            category = ConflictCategory.NON_TRIVIAL
        found.append(PairCategory(int(tracks.ids[a]), int(tracks.ids[b]), category, step))
    worst = max((p.category for p in found), default=ConflictCategory.NONE)
    return ScenarioCategory(scenario.scenario_id, worst, source, tuple(found))


# --------------------------------------------------------------------------------------------
# Many scenarios, cached
# --------------------------------------------------------------------------------------------


class CategoryCache:
    """SQLite cache of ``ScenarioCategory`` per record, safe for several processes."""

    def __init__(self, cache_dir: str | os.PathLike | None = None):
        self.db_path = Path(cache_dir or default_cache_dir()) / "conflict-categories.sqlite"

    def _connect(self) -> sqlite3.Connection:
        self.db_path.parent.mkdir(parents=True, exist_ok=True)
        con = sqlite3.connect(self.db_path, timeout=60)
        con.execute(
            "CREATE TABLE IF NOT EXISTS categories (path TEXT, offset INTEGER, size INTEGER, "
            "mtime_ns INTEGER, version INTEGER, data TEXT, PRIMARY KEY (path, offset))"
        )
        return con

    def get_many(self, entries: Sequence[IndexEntry]) -> dict[tuple[str, int], ScenarioCategory]:
        con = self._connect()
        try:
            out = {}
            stats: dict[str, os.stat_result] = {}
            for e in entries:
                st = stats.setdefault(e.file, os.stat(e.file))
                row = con.execute(
                    "SELECT data FROM categories WHERE path = ? AND offset = ? AND size = ? AND mtime_ns = ? "
                    "AND version = ?", (e.file, e.offset, st.st_size, st.st_mtime_ns, CATEGORY_VERSION),
                ).fetchone()
                if row is not None:
                    out[(e.file, e.offset)] = ScenarioCategory.from_json(json.loads(row[0]))
            return out
        finally:
            con.close()

    def put(self, entry: IndexEntry, category: ScenarioCategory) -> None:
        st = os.stat(entry.file)
        con = self._connect()
        try:
            with con:
                con.execute("INSERT OR REPLACE INTO categories VALUES (?, ?, ?, ?, ?, ?)",
                            (entry.file, entry.offset, st.st_size, st.st_mtime_ns, CATEGORY_VERSION,
                             json.dumps(category.to_json())))
        finally:
            con.close()


def categorize_entries(entries: Sequence[IndexEntry], progress: Callable[[int, int], None] | None = None,
                       cache: CategoryCache | None = None) -> list[ScenarioCategory]:
    """Categories of the indexed scenarios, in the order given (decoding only uncached ones)."""
    from p4p_sumo.converters.input_formats import read_scenario_any_at

    cache = cache or CategoryCache()
    known = cache.get_many(entries)
    out = []
    for done, entry in enumerate(entries):
        category = known.get((entry.file, entry.offset))
        if category is None:
            category = categorize_scenario(read_scenario_any_at(entry.file, entry.offset))
            cache.put(entry, category)
        out.append(category)
        if progress is not None:
            progress(done + 1, len(entries))
    return out


@dataclass(frozen=True)
class CategoryTable:
    """Table I: counts, shares and the scenario ids of each category (``ConflictCategory`` order)."""

    counts: dict[str, int]
    scenario_ids: dict[str, list[str]]

    @property
    def total(self) -> int:
        return sum(self.counts.values())

    def share(self, key: str) -> float:
        return self.counts[key] / self.total if self.total else 0.0

    def to_json(self) -> dict:
        return {
            "num_scenarios": self.total,
            "counts": dict(self.counts),
            "shares": {k: round(self.share(k), 6) for k in self.counts},
            "scenarios": {k: list(v) for k, v in self.scenario_ids.items()},
        }


def category_table(categories: Sequence[ScenarioCategory]) -> CategoryTable:
    ids = {c.key: [] for c in ConflictCategory}
    for item in categories:
        ids[item.category.key].append(item.scenario_id)
    return CategoryTable({k: len(v) for k, v in ids.items()}, ids)
