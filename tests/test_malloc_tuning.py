"""The allocator tuning (p4p_sumo/process/malloc_tuning.py): with it, a DenseTNT step reuses heap pages
instead of page-faulting on fresh mmaps; P4P_SUMO_MALLOC_TUNING=0 turns it off.

Each case runs in its own process: the tuning is process-wide and applied once."""

from __future__ import annotations

import os
import platform
import subprocess
import sys

import pytest

from tests.conftest import REPO_ROOT

# Minor page faults per predictor step after warm-up (the cost the tuning removes).
_SCRIPT = """
import resource, sys
from p4p_sumo.converters.dataset import iter_all_scenarios
from p4p_sumo.process.malloc_tuning import keep_freed_memory
from p4p_sumo.predictors import load_predictor
from p4p_sumo.predictors.base import PredictionInput
from p4p_sumo.models.scene_features import LaneMap
sc = next(iter_all_scenarios([sys.argv[1]]))
t = sc.current_time_index
window = slice(t - 10, t + 1)
obs = PredictionInput(t, sc.tracks.ids, sc.tracks.object_types, sc.tracks.states[:, window],
                      sc.tracks.valid[:, window], sc.sdc_track_index)
p = load_predictor("densetnt")
p.set_lane_map(LaneMap.from_road_map(sc.road_map, p.features.scene_config()))
for _ in range(5):
    p.compute_predicted_trajectories(obs)
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
for _ in range(10):
    p.compute_predicted_trajectories(obs)
print(keep_freed_memory(), (resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before) / 10)
"""


def _faults_per_step(switch: str) -> tuple[bool, float]:
    env = dict(os.environ, P4P_SUMO_MALLOC_TUNING=switch)
    out = subprocess.run([sys.executable, "-c", _SCRIPT, str(REPO_ROOT / "networks" / "scenarios")], env=env,
                         cwd=REPO_ROOT, capture_output=True, text=True, check=True).stdout.split()
    return out[0] == "True", float(out[1])


@pytest.mark.skipif(platform.system() != "Linux" or platform.libc_ver()[0] != "glibc",
                    reason="mallopt tuning applies to glibc on Linux only")
def test_tuning_removes_the_page_faults_of_a_densetnt_step():
    applied, tuned = _faults_per_step("1")
    disabled, untuned = _faults_per_step("0")
    assert applied and not disabled
    # Measured on the bundled default: ~1,400 faults per step untuned, 0 tuned.
    assert tuned <= 0.25 * untuned, (tuned, untuned)


_RELEASE_SCRIPT = """
from p4p_sumo.process.malloc_tuning import keep_freed_memory, release_freed_memory
import numpy as np

def rss_mb():
    return int(open("/proc/self/status").read().split("VmRSS:")[1].split()[0]) / 1024

assert keep_freed_memory()
base = rss_mb()
blocks = [np.ones(2**17) for _ in range(100)]  # 100 x 1 MiB: heap blocks under the tuned mmap threshold
held = rss_mb()
del blocks
freed = rss_mb()
released = release_freed_memory()
print(round(held - base), round(freed - base), round(rss_mb() - base), released)
"""


@pytest.mark.skipif(platform.system() != "Linux" or platform.libc_ver()[0] != "glibc",
                    reason="mallopt tuning applies to glibc on Linux only")
def test_release_hands_a_finished_jobs_heap_back():
    """With the tuning, 100 MiB freed stays resident (glibc trims the heap's top only beyond the
    128 MiB threshold); the release between two batch jobs hands it back, so a worker's next
    run starts from its base, not from the last run's heap."""
    out = subprocess.run([sys.executable, "-c", _RELEASE_SCRIPT], cwd=REPO_ROOT, capture_output=True, text=True,
                         check=True).stdout.split()
    held, freed, after, released = int(out[0]), int(out[1]), int(out[2]), out[3] == "True"
    assert held >= 95 and freed >= 0.9 * held, (held, freed)  # what the tuning keeps
    assert released and after <= 0.1 * held, (held, freed, after)
