"""On-disk scenario index: scenario id -> (file, byte offset) plus a summary per scenario.

Why: WOMD comes as thousands of TFRecord files of hundreds of scenarios each. Finding one id by
decoding everything would take minutes; with the index it is a few ``stat`` calls and one SQLite
query. Each file is indexed once; its rows are invalidated when the file's size or modification
time changes. The cache is one SQLite database (safe for several worker processes) at
``$P4P_SUMO_CACHE/scenario-index.sqlite`` (default ``~/.cache/p4p-sumo``).
"""

from __future__ import annotations

import json
import os
import sqlite3
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

from p4p_sumo.converters import scenarionet, tf_example
from p4p_sumo.converters.input_formats import is_pickle_file
from p4p_sumo.converters.tfrecord import RecordError, iter_records
from p4p_sumo.converters.womd_reader import parse_scenario_proto
from p4p_sumo.errors import InputError
from p4p_sumo.process.file_lock import exclusive_file_lock
from p4p_sumo.scenario import Scenario

CACHE_ENV_VAR = "P4P_SUMO_CACHE"
_SCHEMA_VERSION = 2  # 2: the format column


@dataclass(frozen=True)
class IndexEntry:
    """What ``p4p-sumo scenarios`` lists for one scenario (exactly these keys in ``--json``)."""

    scenario_id: str
    file: str
    offset: int
    num_tracks: int
    num_lanes: int
    has_signals: bool
    objects_of_interest: list[int]
    #: ``scenario`` (WOMD Scenario record), ``tf_example`` (WOMD tf.Example record) or
    #: ``scenarionet`` (one ``sd_*.pkl``; offset 0).
    format: str = "scenario"

    def to_json(self) -> dict:
        return asdict(self)


def default_cache_dir() -> Path:
    env = os.environ.get(CACHE_ENV_VAR)
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "p4p-sumo"


def _entry_of(scenario: Scenario, path: str, offset: int, fmt: str) -> IndexEntry:
    return IndexEntry(
        scenario_id=scenario.scenario_id,
        file=path,
        offset=offset,
        num_tracks=scenario.tracks.num_tracks,
        num_lanes=len(scenario.road_map.lanes),
        has_signals=bool(scenario.signals.lane_ids.size),
        objects_of_interest=[int(i) for i in scenario.objects_of_interest],
        format=fmt,
    )


def summarize_record(data: bytes, path: str, offset: int) -> IndexEntry:
    """Index entry of one record. A WOMD Scenario record is only parsed (no arrays built); a
    tf.Example record is decoded (its map is samples: the lanes exist only once built)."""
    if tf_example.is_tf_example_record(data):
        return _entry_of(tf_example.decode_tf_example(data, path, offset), path, offset, "tf_example")
    message = parse_scenario_proto(data, path, offset)
    num_lanes = sum(1 for f in message.map_features if f.WhichOneof("feature_data") == "lane")
    has_signals = any(len(d.lane_states) > 0 for d in message.dynamic_map_states)
    return IndexEntry(
        scenario_id=message.scenario_id,
        file=path,
        offset=offset,
        num_tracks=len(message.tracks),
        num_lanes=num_lanes,
        has_signals=has_signals,
        objects_of_interest=[int(i) for i in message.objects_of_interest],
    )


def index_file(path: str, skip_bad: bool = False) -> tuple[list[IndexEntry], list[RecordError]]:
    """Summaries of every record of one file, and the bad records skipped (``skip_bad``). A
    ScenarioNet ``sd_*.pkl`` holds one scenario (offset 0); its database's summary and mapping
    files hold none."""
    errors: list[RecordError] = []
    entries = []
    if is_pickle_file(path):
        if Path(path).name in (scenarionet.SUMMARY_FILE, scenarionet.MAPPING_FILE):
            return [], []
        try:
            return [_entry_of(scenarionet.read_scenarionet_file(path), path, 0, "scenarionet")], []
        except InputError as exc:
            if not skip_bad:
                raise
            return [], [RecordError(path, 0, str(exc))]
    for record in iter_records(path, skip_bad=skip_bad, errors=errors):
        try:
            entries.append(summarize_record(record.data, path, record.offset))
        except RecordError as exc:
            if not skip_bad:
                raise
            errors.append(exc)
    return entries, errors


def _is_set_up(con: sqlite3.Connection) -> bool:
    return (con.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
            and con.execute("PRAGMA user_version").fetchone()[0] == _SCHEMA_VERSION)


def _create_tables(con: sqlite3.Connection) -> None:
    """(Re)create the index's tables unless the schema version read in the write transaction
    says another process just did (its journal mode, read before, can be stale: a process that
    trusted it dropped the rows another had just indexed). One transaction (SQLite's DDL is
    transactional), so a process killed half-way leaves the old version, which the next one
    rebuilds."""
    con.isolation_level = None  # an explicit transaction: executescript would COMMIT it
    try:
        con.execute("BEGIN IMMEDIATE")
        if con.execute("PRAGMA user_version").fetchone()[0] == _SCHEMA_VERSION:
            con.execute("COMMIT")
            return
        for statement in (
            "DROP TABLE IF EXISTS files",
            "DROP TABLE IF EXISTS scenarios",
            "CREATE TABLE files (path TEXT PRIMARY KEY, size INTEGER, mtime_ns INTEGER, errors TEXT)",
            "CREATE TABLE scenarios (path TEXT, offset INTEGER, scenario_id TEXT, num_tracks INTEGER, "
            "num_lanes INTEGER, has_signals INTEGER, objects_of_interest TEXT, format TEXT, "
            "PRIMARY KEY (path, offset))",
            "CREATE INDEX scenarios_by_id ON scenarios (scenario_id)",
            f"PRAGMA user_version={_SCHEMA_VERSION}",
        ):
            con.execute(statement)
        con.execute("COMMIT")
    except BaseException:
        if con.in_transaction:
            con.execute("ROLLBACK")
        raise
    finally:
        con.isolation_level = ""  # back to the module's implicit transactions


class ScenarioIndex:
    """The cached index. Methods take the list of record files to consider."""

    def __init__(self, cache_dir: str | os.PathLike | None = None):
        self.cache_dir = Path(cache_dir) if cache_dir else default_cache_dir()
        self.db_path = self.cache_dir / "scenario-index.sqlite"

    def _connect(self) -> sqlite3.Connection:
        """A connection to the index, its file set up first if it is new or of another schema.

        The set-up runs under a lock file, its version checked again in the write transaction:
        several processes open a fresh cache at once (``compare`` workers, runs started together), and without it one
        process's DROP ran between another's DROP and CREATE ("table files already exists"),
        or two switches to WAL deadlocked, which SQLite answers at once with "database is
        locked" whatever the timeout."""
        self.cache_dir.mkdir(parents=True, exist_ok=True)
        con = sqlite3.connect(self.db_path, timeout=60)
        if not _is_set_up(con):
            with exclusive_file_lock(self.cache_dir / "locks" / "scenario-index.lock"):
                con.execute("PRAGMA journal_mode=WAL")
                _create_tables(con)
        return con

    def refresh(
        self,
        files: Sequence[Path],
        skip_bad: bool = False,
        progress: Callable[[int, int], None] | None = None,
    ) -> list[RecordError]:
        """Index every file that is new or changed since it was indexed.

        Returns the bad records of the given files (skipped with ``skip_bad``; without it the
        first one is raised, also when it was found by an earlier, tolerant run).
        """
        con = self._connect()
        try:
            known = {
                row[0]: (row[1], row[2], row[3])
                for row in con.execute("SELECT path, size, mtime_ns, errors FROM files")
            }
            stale = []
            problems: list[RecordError] = []
            for f in files:
                st = os.stat(f)
                cached = known.get(str(f))
                if cached is None or cached[0] != st.st_size or cached[1] != st.st_mtime_ns:
                    stale.append((str(f), st))
                elif cached[2]:
                    problems.extend(RecordError(str(f), e["offset"], e["reason"]) for e in json.loads(cached[2]))
            if problems and not skip_bad:
                raise problems[0]
            for done, (path, st) in enumerate(stale):
                entries, errors = index_file(path, skip_bad=skip_bad)
                problems.extend(errors)
                with con:
                    con.execute("DELETE FROM scenarios WHERE path = ?", (path,))
                    con.executemany(
                        "INSERT OR REPLACE INTO scenarios VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                        [
                            (path, e.offset, e.scenario_id, e.num_tracks, e.num_lanes,
                             int(e.has_signals), json.dumps(e.objects_of_interest), e.format)
                            for e in entries
                        ],
                    )
                    con.execute(
                        "INSERT OR REPLACE INTO files VALUES (?, ?, ?, ?)",
                        (path, st.st_size, st.st_mtime_ns,
                         json.dumps([{"offset": e.offset, "reason": e.reason} for e in errors])
                         if errors else None),
                    )
                if progress is not None:
                    progress(done + 1, len(stale))
            return problems
        finally:
            con.close()

    @staticmethod
    def _entry(row) -> IndexEntry:
        return IndexEntry(
            scenario_id=row[2],
            file=row[0],
            offset=row[1],
            num_tracks=row[3],
            num_lanes=row[4],
            has_signals=bool(row[5]),
            objects_of_interest=json.loads(row[6]),
            format=row[7],
        )

    def entries(
        self,
        files: Sequence[Path],
        skip_bad: bool = False,
        progress: Callable[[int, int], None] | None = None,
        refresh: bool = True,
    ) -> list[IndexEntry]:
        """Every scenario of the given files, ordered by file then offset (``refresh=False``:
        the caller has just refreshed them)."""
        if refresh:
            self.refresh(files, skip_bad=skip_bad, progress=progress)
        wanted = [str(f) for f in files]
        con = self._connect()
        try:
            out = []
            for path in wanted:
                rows = con.execute(
                    "SELECT * FROM scenarios WHERE path = ? ORDER BY offset", (path,)
                ).fetchall()
                out.extend(self._entry(r) for r in rows)
            return out
        finally:
            con.close()

    def lookup(self, files: Sequence[Path], scenario_id: str) -> IndexEntry | None:
        """The entry of ``scenario_id`` among the given files, or None."""
        self.refresh(files, skip_bad=True)
        wanted = {str(f) for f in files}
        con = self._connect()
        try:
            rows = con.execute(
                "SELECT * FROM scenarios WHERE scenario_id = ? ORDER BY path, offset", (scenario_id,)
            ).fetchall()
        finally:
            con.close()
        for row in rows:
            if row[0] in wanted:
                return self._entry(row)
        return None

    def scenario_ids(self, files: Sequence[Path]) -> list[str]:
        """Every scenario id among the given (already indexed) files."""
        wanted = {str(f) for f in files}
        con = self._connect()
        try:
            rows = con.execute("SELECT path, scenario_id FROM scenarios").fetchall()
        finally:
            con.close()
        return sorted({sid for path, sid in rows if path in wanted})


__all__ = ["IndexEntry", "ScenarioIndex", "index_file", "summarize_record"]
