"""Progress of long commands, in a terminal and in a log alike.

Why: rich's live bars draw nothing when stderr is not a terminal (CI logs, ``| tee``, a batch
job's log file), so ``train`` used to print nothing for 18 minutes there. ``make_progress``
gives a rich ``Progress`` in a terminal and otherwise a ``LogProgress`` with the same small API
(``add_task``, ``update``, ``advance``, ``remove_task``, ``console``) that prints one plain line
per task at least every ``P4P_SUMO_PROGRESS_S`` seconds (default 30), and a last one when a task
that has reported ends. A command shorter than that prints nothing, so a failing one still ends
with exactly its one error line.
"""

from __future__ import annotations

import os
import sys
import time
from typing import Any

#: Seconds between the progress lines written when stderr is not a terminal.
PROGRESS_ENV_VAR = "P4P_SUMO_PROGRESS_S"
DEFAULT_PROGRESS_S = 30.0


def progress_interval_s() -> float:
    value = os.environ.get(PROGRESS_ENV_VAR, "")
    try:
        return max(float(value), 0.0) if value else DEFAULT_PROGRESS_S
    except ValueError:
        return DEFAULT_PROGRESS_S


class LogProgress:
    """rich ``Progress``'s task API, written as plain lines to stderr (see the module docstring)."""

    def __init__(self, interval_s: float | None = None):
        from rich.console import Console

        self.interval_s = progress_interval_s() if interval_s is None else interval_s
        self.console = Console(stderr=True, highlight=False, soft_wrap=True)
        self._tasks: dict[int, dict[str, Any]] = {}
        self._next_id = 0
        self._last_line = time.monotonic()

    def __enter__(self) -> LogProgress:
        return self

    def __exit__(self, *exc) -> None:
        for task_id in list(self._tasks):
            self.remove_task(task_id)

    def add_task(self, description: str, total: float | None = None, **fields) -> int:
        task_id = self._next_id
        self._next_id += 1
        self._tasks[task_id] = {"description": description, "total": total, "completed": 0,
                                "started": time.monotonic(), "fields": dict(fields), "reported": False}
        return task_id

    def update(self, task_id: int, *, total: float | None = None, completed: float | None = None,
               advance: float | None = None, description: str | None = None, **fields) -> None:
        task = self._tasks.get(task_id)
        if task is None:
            return
        if total is not None:
            task["total"] = total
        if completed is not None:
            task["completed"] = completed
        if advance is not None:
            task["completed"] += advance
        if description is not None:
            task["description"] = description
        task["fields"].update(fields)
        self._maybe_report()

    def advance(self, task_id: int, advance: float = 1) -> None:
        self.update(task_id, advance=advance)

    def remove_task(self, task_id: int) -> None:
        task = self._tasks.pop(task_id, None)
        if task is not None and task["reported"]:
            self._print(task, done=True)

    def _maybe_report(self) -> None:
        now = time.monotonic()
        if now - self._last_line < self.interval_s:
            return
        self._last_line = now
        for task in self._tasks.values():
            self._print(task)

    def _print(self, task: dict[str, Any], done: bool = False) -> None:
        completed, total = task["completed"], task["total"]
        amount = f"{completed:g}/{total:g}" if total else f"{completed:g}"
        if total:
            amount += f" ({100.0 * completed / total:.0f}%)"
        extra = "".join(f", {k} {v}" for k, v in task["fields"].items() if v not in ("", None))
        elapsed = time.monotonic() - task["started"]
        task["reported"] = True
        state = "done, " if done else ""
        print(f"p4p-sumo: {task['description']} {amount}{extra}, {state}{elapsed:.0f} s", file=sys.stderr, flush=True)


def make_progress(*columns, disable: bool = False, transient: bool = False):
    """A rich ``Progress`` with ``columns`` when stderr is a terminal (or when ``disable``d: then
    it shows nothing), else a ``LogProgress``."""
    from rich.console import Console
    from rich.progress import Progress

    if disable or sys.stderr.isatty():
        return Progress(*columns, console=Console(stderr=True), transient=transient, disable=disable)
    return LogProgress()
