"""The default backend: a pool of spawned worker processes, one run at a time each.

Why not ``concurrent.futures.ProcessPoolExecutor``: when one of its workers dies the whole pool
breaks and every pending future fails, with no way to tell which job killed it; and it cannot
stop a single run that hangs. Here each worker gets one job at a time over its own pipe, so the
parent always knows which job a worker holds:

- the worker answers: the row is yielded (a failed row for a Python error; the worker then
  exits and is replaced);
- the worker process dies without answering (segfault, ``os._exit``, killed): a failed row
  says how (``killed by SIGSEGV``, ``exited with code 3``) and a new worker is started;
- no answer within ``timeout_s`` of the worker starting the run (it says ``STARTED`` when it
  takes the job, so a fresh worker's start-up does not count): the worker is killed and the
  row says ``timeout``.

Workers are started with the ``spawn`` method (a fresh interpreter: no libsumo state, no
threads or locks inherited from the parent) and reused for ``max_runs_per_worker`` runs, which
saves the ~1 s of interpreter start and imports per run. A worker builds the batch's predictors
once (``preload_predictors``: torch and weights for the learned ones) before its first job, and
``start_workers`` starts them ahead of ``run``, so the batch owner can do its own checks while
they import (``compare`` does: ``close`` stops them when a check fails).
"""

from __future__ import annotations

import multiprocessing
import signal
import time
from collections import deque
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from multiprocessing.connection import wait
from typing import Any

from p4p_sumo.batch.jobs import BatchSettings, Job
from p4p_sumo.batch.worker import STARTED, STATUS_OK, failed_row, serve

_STOP_GRACE_S = 5.0


def death_reason(exitcode: int | None) -> str:
    """One line for a worker process that ended without answering."""
    if exitcode is None:
        return "worker process ended without a result"
    if exitcode < 0:
        try:
            name = signal.Signals(-exitcode).name
        except ValueError:
            name = f"signal {-exitcode}"
        return f"worker process crashed: killed by {name}"
    return f"worker process exited with code {exitcode} without a result"


@dataclass
class _Worker:
    process: Any  # multiprocessing.Process (spawn context)
    conn: Any  # parent end of the pipe
    job: Job | None = None
    started_s: float = 0.0
    runs: int = 0


class LocalPool:
    def __init__(self, workers: int, timeout_s: float | None = None, max_runs_per_worker: int = 100,
                 start_method: str = "spawn", preload_predictors: Sequence[str] = ()):
        if workers < 1:
            raise ValueError("workers must be at least 1")
        self.workers = workers
        self.timeout_s = timeout_s
        self.max_runs_per_worker = max_runs_per_worker
        self.preload_predictors = tuple(preload_predictors)
        self._ctx = multiprocessing.get_context(start_method)
        self._started: list[_Worker] = []  # started ahead of ``run``, no job yet

    def _start(self) -> _Worker:
        parent, child = self._ctx.Pipe(duplex=True)
        process = self._ctx.Process(target=serve, args=(child, self.preload_predictors), daemon=True,
                                    name="p4p-sumo-worker")
        process.start()
        child.close()
        return _Worker(process, parent)

    def start_workers(self, count: int) -> None:
        """Start up to ``count`` (at most ``workers``) worker processes now; ``run`` gives them
        its first jobs. Their interpreter start and imports (1-2 s) then overlap whatever the
        caller does before ``run``."""
        while len(self._started) < min(count, self.workers):
            self._started.append(self._start())

    def close(self) -> None:
        """Stop the workers started ahead that no ``run`` took (a batch that stopped before
        its first run)."""
        started, self._started = self._started, []
        for worker in started:
            self._stop(worker)

    @staticmethod
    def _stop(worker: _Worker, kill: bool = False) -> None:
        if kill:
            worker.process.kill()
        else:
            try:
                worker.conn.send(None)
            except (BrokenPipeError, OSError):
                pass
        worker.process.join(_STOP_GRACE_S)
        if worker.process.is_alive():
            worker.process.kill()
            worker.process.join()
        worker.conn.close()

    def run(self, settings: BatchSettings, jobs: Sequence[Job]) -> Iterator[dict]:
        """Yield one row per job, in completion order. Closing the generator (or an exception
        in the consumer, e.g. Ctrl-C) stops every worker; unfinished jobs yield nothing."""
        pending = deque(jobs)
        idle, self._started = self._started, []
        busy: list[_Worker] = []
        try:
            while pending or busy:
                while pending and len(busy) < self.workers:
                    worker = idle.pop() if idle else self._start()
                    worker.job = pending.popleft()
                    worker.started_s = time.monotonic()
                    try:
                        worker.conn.send((settings, worker.job))
                    except (BrokenPipeError, OSError):
                        pass  # it died already; noticed below through its sentinel
                    busy.append(worker)
                ready = set(wait([w.conn for w in busy] + [w.process.sentinel for w in busy], self._wait_s(busy)))
                now = time.monotonic()
                for worker in list(busy):
                    row, reusable = None, False
                    if worker.conn in ready or worker.process.sentinel in ready:
                        row, ended = self._receive(worker)
                        if row is None and not ended and worker.process.sentinel not in ready:
                            continue  # it only said it started the run
                        if row is None:
                            worker.process.join(_STOP_GRACE_S)
                            row = failed_row(worker.job.key, death_reason(worker.process.exitcode),
                                             agents=settings.options.agents, wall_s=now - worker.started_s,
                                             fcd_file=worker.job.fcd_file)
                        else:
                            reusable = row.get("status") == STATUS_OK
                    elif self.timeout_s is not None and now - worker.started_s > self.timeout_s:
                        self._stop(worker, kill=True)
                        row = failed_row(worker.job.key, f"timeout: no result after {self.timeout_s:g} s (worker killed)",
                                         agents=settings.options.agents, wall_s=now - worker.started_s,
                                         fcd_file=worker.job.fcd_file)
                    if row is None:
                        continue
                    busy.remove(worker)
                    worker.job = None
                    worker.runs += 1
                    if reusable and worker.runs < self.max_runs_per_worker:
                        idle.append(worker)
                    elif not worker.conn.closed:
                        self._stop(worker)
                    yield row
        finally:
            for worker in busy:
                self._stop(worker, kill=True)
            for worker in idle:
                self._stop(worker)

    @staticmethod
    def _receive(worker: _Worker) -> tuple[dict | None, bool]:
        """(the row if one arrived, whether the pipe ended). A ``STARTED`` message restarts
        the worker's timeout clock: a fresh worker's interpreter start and imports are not
        the run's time."""
        try:
            while worker.conn.poll():
                message = worker.conn.recv()
                if message == STARTED:
                    worker.started_s = time.monotonic()
                    continue
                return message, False
        except (EOFError, OSError):
            return None, True
        return None, False

    def _wait_s(self, busy: list[_Worker]) -> float | None:
        if self.timeout_s is None or not busy:
            return None
        oldest = min(w.started_s for w in busy)
        return max(0.0, oldest + self.timeout_s - time.monotonic()) + 0.01
