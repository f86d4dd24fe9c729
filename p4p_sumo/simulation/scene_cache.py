"""What the runs of one scene share in a long-lived process (a ``compare`` worker), kept between runs.

A batch worker runs job after job, and ``batch.jobs.make_jobs`` orders them scene-major (every
predictor of a scene, then the next scene): consecutive runs of a worker are mostly of one
scene. Each of them read the same scenario record, parsed the same network files and built the
same lane graph and lane area (about 4% of a worker's time over the bundled set, issue 19). Here
the last scene's are kept and handed to the next run of that scene:

- ``prepared``: the decoded scenario and its loaded network, keyed by the scenario id and the
  path, size and modification time of every data path and network file (a file rewritten in
  between is read again);
- ``lane_graph``: the lane graph of a net file (same key), and ``lane_area`` its lane polygons'
  union (the realism metric's off-road test).

The runs only read these objects (the loop copies the states it changes; the lane graph's own
memos are pure functions of the graph), so a run's results are those of a fresh process. One
scene at a time: the entry of the previous scene is dropped before the next one is built, so
a worker's peak holds one scene's network, as without the cache.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Hashable, Iterable
from pathlib import Path
from typing import Any

import shapely

from p4p_sumo.evaluation.realism import lane_area as build_lane_area
from p4p_sumo.sumo.lane_graph import SumoLaneGraph


def file_key(path: str | Path) -> tuple[str, int, int] | tuple[str, None, None]:
    """``(path, size, mtime_ns)`` of a file or folder (``(path, None, None)`` when missing)."""
    try:
        st = os.stat(path)
    except OSError:
        return (str(path), None, None)
    return (str(path), st.st_size, st.st_mtime_ns)


class LastScene:
    """One kept value and its key: ``get(key, build)`` returns the kept value when the key is
    the same, else drops it and keeps ``build()``'s."""

    def __init__(self) -> None:
        self.key: Hashable | None = None
        self.value: Any = None

    def get(self, key: Hashable, build: Callable[[], Any]) -> Any:
        if self.key is not None and self.key == key:
            return self.value
        self.key, self.value = None, None  # the old scene goes before the new one is built
        value = build()
        self.key, self.value = key, value
        return value

    def clear(self) -> None:
        self.key, self.value = None, None


_PREPARED = LastScene()
_LANE_GRAPH = LastScene()


def prepared(data: Iterable[str], scenario_id: str, files_of: Callable[[Any], Iterable[Path]],
             build: Callable[[], tuple[Any, Any]]) -> tuple[Any, Any]:
    """``build()``'s (scenario, network) for ``scenario_id`` in the data paths ``data``, kept
    while the data paths and the network's files (``files_of(network)``) are unchanged."""
    def kept() -> tuple[Any, Any, tuple]:
        scenario, network = build()
        return scenario, network, tuple(file_key(p) for p in files_of(network))

    key = (scenario_id, tuple(file_key(p) for p in data))
    scenario, network, files = _PREPARED.get(key, kept)
    if files != tuple(file_key(p) for p in files_of(network)):  # rewritten since: read again
        _PREPARED.clear()
        scenario, network, _ = _PREPARED.get(key, kept)
    return scenario, network


def lane_graph(net_file: str | Path) -> SumoLaneGraph:
    """The lane graph of ``net_file`` (``SumoLaneGraph.from_net_file``), kept for the next run."""
    return _LANE_GRAPH.get(file_key(net_file), lambda: [SumoLaneGraph.from_net_file(net_file), None])[0]


def lane_area(graph: SumoLaneGraph) -> shapely.Geometry:
    """``realism.lane_area(graph)``, kept with the graph when it is the kept one (else built)."""
    entry = _LANE_GRAPH.value
    if entry is None or entry[0] is not graph:
        return build_lane_area(graph)
    if entry[1] is None:
        entry[1] = build_lane_area(graph)
    return entry[1]


def clear() -> None:
    """Forget every kept scene (tests; a process that changes files under a running batch)."""
    for kept in (_PREPARED, _LANE_GRAPH):
        kept.clear()
