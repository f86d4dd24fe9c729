"""Where scenarios come from: ``--data`` paths, the ``P4P_SUMO_DATA`` variable, the bundled set.

Every command that reads scenarios resolves its inputs here, so the rules are the same
everywhere:

1. ``--data PATH...`` (files, directories, globs) when given;
2. else the ``P4P_SUMO_DATA`` environment variable (paths separated by ``os.pathsep``);
3. else the scenarios bundled in ``networks/scenarios/`` (a fresh install runs with no download).

Lookups by scenario id go through the on-disk index (``p4p_sumo.converters.scenario_index``), so finding
one scenario among thousands of files decodes only that record.
"""

from __future__ import annotations

import difflib
import glob
import os
from collections.abc import Iterable, Sequence
from pathlib import Path

from p4p_sumo.errors import InputError
from p4p_sumo.scenario import Scenario
from p4p_sumo.converters import scenarionet
from p4p_sumo.converters.input_formats import read_scenario_any_at
from p4p_sumo.converters.scenario_index import IndexEntry, ScenarioIndex

DATA_ENV_VAR = "P4P_SUMO_DATA"
REPO_ROOT = Path(__file__).resolve().parent.parent
NETWORKS_DIR = REPO_ROOT / "networks"
BUNDLED_SCENARIOS_DIR = NETWORKS_DIR / "scenarios"

# Names that are TFRecord files; WOMD's are `*.tfrecord-00000-of-01000`, others `*.tfrecord`.
# Either record kind (Scenario or tf.Example) is told by content, not by name.
_RECORD_PATTERNS = ("*.tfrecord*", "*.tfrec", "*.tfrecords")
# ScenarioNet: one scenario per `sd_*.pkl`; a database folder lists them in its summary.
_SCENARIONET_PATTERN = "sd_*.pkl"


class DataError(InputError):
    """Bad ``--data`` input or unknown scenario id: a one-line message for the user."""


def default_data_args() -> list[str]:
    """The data paths used when ``--data`` is not given."""
    env = os.environ.get(DATA_ENV_VAR, "").strip()
    if env:
        return [p for p in env.split(os.pathsep) if p]
    if not BUNDLED_SCENARIOS_DIR.is_dir():
        raise DataError(
            f"no --data given, ${DATA_ENV_VAR} is not set, and there are no bundled scenarios "
            f"in {BUNDLED_SCENARIOS_DIR}: pass --data PATH"
        )
    return [str(BUNDLED_SCENARIOS_DIR)]


def _files_in_dir(directory: Path) -> list[Path]:
    """TFRecord files (either record kind) and ScenarioNet scenario files under ``directory``:
    the ``sd_*.pkl`` files it holds and those its databases' summaries list."""
    found: set[Path] = set()
    for pattern in (*_RECORD_PATTERNS, _SCENARIONET_PATTERN):
        found.update(p for p in directory.rglob(pattern) if p.is_file())
    for summary in directory.rglob(scenarionet.SUMMARY_FILE):
        found.update(scenarionet.database_files(summary.parent))
    return sorted(found)


def resolve_data_paths(data_args: Sequence[str] | None) -> list[Path]:
    """Expand ``--data`` arguments (or the defaults) into a sorted list of record files."""
    args = list(data_args) if data_args else default_data_args()
    files: set[Path] = set()
    for arg in args:
        matches = sorted(glob.glob(os.path.expanduser(arg))) if glob.has_magic(arg) else [arg]
        if not matches:
            raise DataError(f"--data {arg}: no file matches this pattern")
        for match in matches:
            path = Path(os.path.expanduser(match))
            if path.is_dir():
                inside = _files_in_dir(path)
                if not inside and not glob.has_magic(arg):
                    raise DataError(f"--data {arg}: directory holds no TFRecord files (*.tfrecord*) and no "
                                    f"ScenarioNet scenarios ({_SCENARIONET_PATTERN}, {scenarionet.SUMMARY_FILE})")
                files.update(p.resolve() for p in inside)
            elif path.is_file() and path.name == scenarionet.SUMMARY_FILE:
                files.update(p.resolve() for p in scenarionet.database_files(path.parent))
            elif path.is_file():
                files.add(path.resolve())
            else:
                source = "--data" if data_args else f"${DATA_ENV_VAR}"
                raise DataError(f"{source} {arg}: no such file or directory")
    if not files:
        raise DataError(f"--data {' '.join(args)}: no TFRecord files found")
    return sorted(files)


def default_scenario_id(data_args: Sequence[str] | None) -> str:
    """The scenario a command takes when no ``--scenario`` is given: the bundled set's
    designated default (``default_scenario_id`` in its manifest) when reading the bundled set,
    else the first scenario of the data."""
    if not data_args and not os.environ.get(DATA_ENV_VAR, "").strip():
        manifest = BUNDLED_SCENARIOS_DIR / "manifest.json"
        if manifest.is_file():
            import json

            chosen = json.loads(manifest.read_text()).get("default_scenario_id")
            if chosen:
                return str(chosen)
    entries = index_entries(data_args)
    if not entries:
        raise DataError(f"--data {' '.join(data_args or default_data_args())}: the data holds no scenarios")
    return entries[0].scenario_id


def index_entries(data_args: Sequence[str] | None, skip_bad: bool = False, progress=None) -> list[IndexEntry]:
    """Index summaries of every scenario under the data paths (cached on disk)."""
    return ScenarioIndex().entries(resolve_data_paths(data_args), skip_bad=skip_bad, progress=progress)


def find_entry(data_args: Sequence[str] | None, scenario_id: str) -> IndexEntry:
    """The index entry of one scenario; DataError naming the closest known ids otherwise."""
    files = resolve_data_paths(data_args)
    index = ScenarioIndex()
    unreadable = index.refresh(files, skip_bad=True)
    entry = index.lookup(files, scenario_id)
    if entry is not None:
        return entry
    if unreadable:  # the id may well be in a record that cannot be read: say that, not "unknown"
        more = f" (and {len(unreadable) - 1} more)" if len(unreadable) > 1 else ""
        raise DataError(f"scenario id {scenario_id!r} not found; a record that may hold it cannot be read: "
                        f"{unreadable[0]}{more}")
    known = index.scenario_ids(files)
    if not known:
        raise DataError(f"unknown scenario id {scenario_id!r}: the data ({len(files)} file(s)) holds no scenarios")
    close = difflib.get_close_matches(scenario_id, known, n=3, cutoff=0.3)
    if not close:
        close = sorted(known)[:3]
    hint = f"; closest known ids: {', '.join(close)}" if close else ""
    raise DataError(f"unknown scenario id {scenario_id!r} in {len(files)} data file(s){hint}")


def load_scenario(data_args: Sequence[str] | None, scenario_id: str) -> Scenario:
    """Decode one scenario by id from the data paths (or the defaults)."""
    entry = find_entry(data_args, scenario_id)
    return read_scenario_any_at(entry.file, entry.offset)


def iter_all_scenarios(data_args: Sequence[str] | None, skip_bad: bool = False) -> Iterable[Scenario]:
    """Decode every scenario under the data paths, in index order."""
    for entry in index_entries(data_args, skip_bad=skip_bad):
        yield read_scenario_any_at(entry.file, entry.offset)
