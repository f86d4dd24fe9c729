"""The results of a batch on disk: ``DIR/results.jsonl`` (append-only) and ``DIR/settings.json``.

Why append-only JSON lines: a batch may be killed at any moment (Ctrl-C, a lost node, a full
disk); every finished run is one line written and flushed as it finishes, so nothing finished is
ever lost and a rerun resumes. A torn last line (the process died mid-write) is skipped on
reading and counted in ``torn_lines``; the next append starts on a fresh line. ``repair`` (run
once by ``compare`` before it reads) moves such lines to ``results.torn.jsonl`` and rewrites
the results without them, so a rerun reports a torn line once, not every time.

Resume rule (``runs_to_do``): a run whose latest row is ``ok`` is never run again. A run whose
latest row is ``failed`` is retried by default (a timeout on a busy machine, a bug fixed since)
and its new row is appended: the old failure stays in the file as history, and the latest row
of each key is the one that counts. ``retry_failed=False`` keeps failures as they are.

``settings.json`` holds ``BatchSettings.fingerprint()``; a directory made with other settings
(another agent policy, planner constants, step limit or predictor options) is refused, so one
results file never mixes runs that are not comparable.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from p4p_sumo.errors import InputError
from p4p_sumo.batch.jobs import Job, RunKey
from p4p_sumo.batch.worker import STATUS_OK

RESULTS_FILE = "results.jsonl"
#: Where ``repair`` keeps the lines it took out of the results (nothing is thrown away).
TORN_FILE = "results.torn.jsonl"
SETTINGS_FILE = "settings.json"


class ResultStore:
    def __init__(self, out_dir: Path | str):
        self.out_dir = Path(out_dir)
        self.results_path = self.out_dir / RESULTS_FILE
        self.settings_path = self.out_dir / SETTINGS_FILE
        self.torn_lines = 0

    def check_settings(self, fingerprint: Mapping[str, Any]) -> None:
        """Record the batch settings, or refuse a directory made with different ones."""
        self.out_dir.mkdir(parents=True, exist_ok=True)
        wanted = json.loads(json.dumps(fingerprint))  # normalised as it would read back
        if self.settings_path.is_file():
            try:
                stored = json.loads(self.settings_path.read_text())
            except json.JSONDecodeError as exc:
                raise InputError(f"{self.settings_path}: not valid JSON ({exc})") from None
            if stored != wanted:
                name = next((k for k in sorted(set(stored) | set(wanted)) if stored.get(k) != wanted.get(k)), "?")
                raise InputError(
                    f"--out {self.out_dir}: holds results made with other settings ({name}: "
                    f"{json.dumps(stored.get(name))} there, {json.dumps(wanted.get(name))} now); use another --out"
                )
            return
        self.settings_path.write_text(json.dumps(wanted, indent=1, sort_keys=True) + "\n")

    def read_rows(self) -> list[dict[str, Any]]:
        """Every row in file order; lines that do not parse are skipped and counted."""
        self.torn_lines = 0
        if not self.results_path.is_file():
            return []
        rows = []
        with open(self.results_path, encoding="utf-8") as fh:
            for line in fh:
                if not line.strip():
                    continue
                try:
                    row = json.loads(line)
                    RunKey.from_row(row)
                except (json.JSONDecodeError, KeyError, TypeError, ValueError):
                    self.torn_lines += 1
                    continue
                rows.append(row)
        return rows

    def repair(self) -> int:
        """Move the lines that do not parse as rows to ``TORN_FILE`` and rewrite the results
        without them (atomically: a temporary file, then a rename). Returns how many moved."""
        if not self.results_path.is_file():
            return 0
        good, torn = [], []
        with open(self.results_path, encoding="utf-8", errors="replace") as fh:
            for line in fh:
                if not line.strip():
                    continue
                try:
                    RunKey.from_row(json.loads(line))
                    good.append(line if line.endswith("\n") else line + "\n")
                except (json.JSONDecodeError, KeyError, TypeError, ValueError):
                    torn.append(line.rstrip("\n") + "\n")
        if not torn:
            return 0
        with open(self.out_dir / TORN_FILE, "a", encoding="utf-8") as fh:
            fh.writelines(torn)
            fh.flush()
            os.fsync(fh.fileno())
        tmp = self.results_path.with_suffix(".jsonl.tmp")
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.writelines(good)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, self.results_path)
        return len(torn)

    def latest(self) -> dict[RunKey, dict[str, Any]]:
        """The latest row of each run (later lines win)."""
        return {RunKey.from_row(row): row for row in self.read_rows()}

    def append(self, row: Mapping[str, Any]) -> None:
        """Append one row and flush it to disk before returning."""
        self.out_dir.mkdir(parents=True, exist_ok=True)
        with open(self.results_path, "a+b") as fh:
            fh.seek(0, os.SEEK_END)
            if fh.tell() > 0:
                fh.seek(-1, os.SEEK_END)
                if fh.read(1) != b"\n":
                    fh.write(b"\n")  # after a torn line: start a fresh one
            fh.write((json.dumps(row) + "\n").encode("utf-8"))
            fh.flush()
            os.fsync(fh.fileno())


def runs_to_do(jobs: Sequence[Job], latest: Mapping[RunKey, Mapping[str, Any]], retry_failed: bool = True) -> list[Job]:
    """The jobs the resume rule (module docstring) still runs, in the given order."""
    todo = []
    for job in jobs:
        row = latest.get(job.key)
        if row is None or (retry_failed and row.get("status") != STATUS_OK):
            todo.append(job)
    return todo


def rows_for(keys: Iterable[RunKey], latest: Mapping[RunKey, Mapping[str, Any]]) -> list[Mapping[str, Any]]:
    """The latest rows of the given runs (those that have one), in the given order."""
    return [latest[k] for k in keys if k in latest]
