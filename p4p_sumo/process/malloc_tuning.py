"""Keep freed memory in the process heap (glibc), so per-step torch tensors do not page-fault.

Why: every closed-loop step of a learned model (DenseTNT, TNT, the relation predictor of
``p4p`` and of the reactive agents) allocates a few dozen tensors of 0.1-3 MB and frees them
again. glibc serves blocks above its mmap threshold (128 KB at start, adapting upwards) with a
fresh ``mmap`` and gives them back with ``munmap`` on free, and it trims the top of the heap once
more than the trim threshold is free; either way the next step touches new pages and pays a
page fault per 4 KB. On this project's 2-core VM that was a third of DenseTNT's step on the
busiest held-out scene (median 27-35 ms -> about 22 ms, p90 32-39 -> 23-24 ms in the same
back-to-back runs; ``python benchmarks/bench_trajectory_predictors.py``). PyTorch's CPU
performance guide recommends jemalloc / tcmalloc for the same reason; two ``mallopt`` calls get
the effect without another library or an ``LD_PRELOAD``.

The cost is that up to ``TRIM_THRESHOLD_BYTES`` of freed memory stays resident in the process
instead of going back to the system (a run's working set is tens of MB). Set
``P4P_SUMO_MALLOC_TUNING=0`` to leave the allocator alone. Off glibc (macOS, musl) this does
nothing.
"""

from __future__ import annotations

import ctypes
import os
import sys

#: ``mallopt`` parameter numbers (glibc ``malloc.h``).
_M_TRIM_THRESHOLD = -1
_M_MMAP_THRESHOLD = -3

#: Blocks up to this size come from the heap, not from their own mmap (glibc's maximum on 64-bit).
MMAP_THRESHOLD_BYTES = 32 * 1024 * 1024
#: Free memory at the top of the heap is given back only beyond this.
TRIM_THRESHOLD_BYTES = 128 * 1024 * 1024

ENV_SWITCH = "P4P_SUMO_MALLOC_TUNING"

_applied: bool | None = None


def keep_freed_memory() -> bool:
    """Apply the tuning once per process; True when it is in effect."""
    global _applied
    if _applied is None:
        _applied = _apply()
    return _applied


def _apply() -> bool:
    if os.environ.get(ENV_SWITCH, "1").strip() == "0" or not sys.platform.startswith("linux"):
        return False
    try:
        mallopt = ctypes.CDLL(None).mallopt
    except (OSError, AttributeError):  # a libc without mallopt
        return False
    mallopt.argtypes = (ctypes.c_int, ctypes.c_int)
    mallopt.restype = ctypes.c_int
    # mallopt returns 1 on success; musl's stub returns 0 and changes nothing.
    return mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES) == 1 and mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES) == 1


def release_freed_memory() -> bool:
    """Hand the heap's free pages back to the system (``malloc_trim(0)``); True when glibc
    released any. For a process between two jobs: a batch worker runs up to a hundred runs, and
    with the tuning above each run's freed working set (up to ``TRIM_THRESHOLD_BYTES``) would
    stay resident into the next, on top of that run's own peak. Nothing a run computes depends
    on it. It takes 1-4 ms after a busy run (390 -> 356 MB); a full ``gc.collect()`` first would
    free 17 MB more but took 80-90 ms, 5% of a `compare`, so the collector is left to its own
    schedule, and a run must be freed by reference counting alone: no reference cycle may hold
    its step records (``tests/test_run_memory.py``; one did, and a worker grew 46 MB a run).
    Off glibc it does nothing."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        malloc_trim = ctypes.CDLL(None).malloc_trim
    except (OSError, AttributeError):
        return False
    malloc_trim.argtypes = (ctypes.c_size_t,)
    malloc_trim.restype = ctypes.c_int
    return malloc_trim(0) == 1
