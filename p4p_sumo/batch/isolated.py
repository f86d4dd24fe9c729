"""One job in a fresh child process, with a timeout: a crash or a hang becomes a failed row.

This is what a Ray task runs (``ray_backend``): a Ray worker process is reused for many tasks
and must survive a run that segfaults or hangs, and libsumo must see a fresh process for every
simulation. The child is ``python -m p4p_sumo.batch.isolated ROW_FILE``: it reads the pickled
``(settings, job)`` on stdin and writes the row as JSON to ROW_FILE (not stdout: SUMO prints
there). The child gets this process's ``sys.path`` as ``PYTHONPATH``, so a user predictor
named ``package.module:Class`` imports in the child as it does here.
"""

from __future__ import annotations

import json
import os
import pickle
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from p4p_sumo.batch.jobs import BatchSettings, Job
from p4p_sumo.batch.local_pool import death_reason
from p4p_sumo.batch.worker import execute, failed_row


def run_isolated(settings: BatchSettings, job: Job, timeout_s: float | None = None) -> dict:
    """The job's row; never raises for anything the run does."""
    tic = time.monotonic()
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    with tempfile.TemporaryDirectory(prefix="p4p-sumo-run-") as tmp:
        row_file = Path(tmp) / "row.json"
        try:
            proc = subprocess.run(
                [sys.executable, "-m", "p4p_sumo.batch.isolated", str(row_file)],
                input=pickle.dumps((settings, job)), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                timeout=timeout_s, env=env, check=False,
            )
        except subprocess.TimeoutExpired:
            return failed_row(job.key, f"timeout: no result after {timeout_s:g} s (process killed)",
                              agents=settings.options.agents, wall_s=time.monotonic() - tic, fcd_file=job.fcd_file)
        if row_file.is_file():
            return json.loads(row_file.read_text())
        stderr = proc.stderr.decode(errors="replace") if proc.stderr else None
        return failed_row(job.key, death_reason(proc.returncode), agents=settings.options.agents,
                          wall_s=time.monotonic() - tic, detail=stderr, fcd_file=job.fcd_file)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    row_file = Path(argv[0])
    settings, job = pickle.loads(sys.stdin.buffer.read())
    row = execute(settings, job)
    row["worker_pid"] = os.getpid()
    tmp = row_file.with_suffix(".tmp")
    tmp.write_text(json.dumps(row))
    tmp.replace(row_file)  # atomic: a half-written row is never read
    return 0


if __name__ == "__main__":
    sys.exit(main())
