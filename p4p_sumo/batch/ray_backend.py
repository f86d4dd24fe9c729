"""``--backend ray``: the same jobs as Ray tasks, on an existing cluster or a local one.

Each task is ``isolated.run_isolated``: the run happens in a child process of the Ray worker,
so a segfault, an ``os._exit`` or a hang gives a failed row (and the Ray worker lives on), and
libsumo gets a fresh process per simulation. Tasks ask for one CPU each and are never retried
by Ray (``max_retries=0``): a retry would hide a crash that the results must show.

At most ``max_in_flight`` tasks are submitted at a time (default: the cluster's CPUs), so a
batch of many thousands of runs does not sit in Ray's object store all at once, and rows
stream back as tasks finish.

On a multi-node cluster every node needs p4p-sumo installed in the same environment, the data
files at the same paths, and ``--fcd-dir`` on a shared file system (each run writes its own FCD
file where it runs). ``$P4P_SUMO_CACHE`` / ``$P4P_SUMO_DATA`` of the driver are passed on to
the tasks.
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Sequence

from p4p_sumo.errors import InputError
from p4p_sumo.batch.isolated import run_isolated
from p4p_sumo.batch.jobs import BatchSettings, Job
from p4p_sumo.batch.worker import failed_row

_PASSED_ENV = ("P4P_SUMO_CACHE", "P4P_SUMO_DATA")


def import_ray():
    try:
        import ray
    except ImportError:
        raise InputError("--backend ray: Ray is not installed (pip install 'p4p-sumo[ray]')") from None
    return ray


def run_ray(settings: BatchSettings, jobs: Sequence[Job], *, timeout_s: float | None = None,
            address: str | None = None, max_in_flight: int | None = None) -> Iterator[dict]:
    """Yield one row per job, in completion order. Starts a local Ray (``num_cpus`` =
    ``max_in_flight``) unless ``address`` names a cluster (``auto``, ``ray://host:10001``) or
    Ray is already initialised; shuts down only what it started."""
    ray = import_ray()
    started = False
    if not ray.is_initialized():
        env = {k: os.environ[k] for k in _PASSED_ENV if k in os.environ}
        kwargs = dict(log_to_driver=False, include_dashboard=False)
        if env:
            kwargs["runtime_env"] = {"env_vars": env}
        try:
            if address:
                ray.init(address=address, **kwargs)
            else:
                ray.init(num_cpus=max_in_flight, **kwargs)
        except (ConnectionError, RuntimeError, ValueError) as exc:
            raise InputError(f"--backend ray: cannot start or reach Ray ({exc})") from None
        started = True
    try:
        limit = max_in_flight or max(1, int(ray.cluster_resources().get("CPU", 1)))
        task = ray.remote(num_cpus=1, max_retries=0)(run_isolated)
        pending = list(jobs)
        pending.reverse()
        in_flight: dict = {}
        try:
            while pending or in_flight:
                while pending and len(in_flight) < limit:
                    job = pending.pop()
                    in_flight[task.remote(settings, job, timeout_s)] = job
                done, _ = ray.wait(list(in_flight), num_returns=1)
                for ref in done:
                    job = in_flight.pop(ref)
                    try:
                        row = ray.get(ref)
                    except ray.exceptions.RayError as exc:
                        first = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
                        row = failed_row(job.key, f"ray task failed: {type(exc).__name__}: {first}",
                                         agents=settings.options.agents, detail=str(exc), fcd_file=job.fcd_file)
                    yield row
        finally:
            for ref in in_flight:
                ray.cancel(ref, force=True)
    finally:
        if started:
            ray.shutdown()
