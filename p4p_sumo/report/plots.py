"""PNG plots of a comparison (matplotlib, Agg backend: no display needed).

- ``metrics.png``: one panel per metric of Tables II and III, a bar per predictor with its
  bootstrap interval;
- ``per_scenario.png``: per scenario (the common scenarios, sorted by the first predictor's
  progress), each predictor's progress (collisions marked x) and top-6 recall, so a predictor
  that fails on a few scenarios is visible beside the pooled numbers.

PNG metadata carries no software version, so the same results give the same bytes.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from p4p_sumo.batch.jobs import RunKey
from p4p_sumo.report.tables import COLUMNS, Comparison

_METADATA = {"Software": None}


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def prepare() -> None:
    """Import matplotlib now (about 0.6 s), ahead of the plots: ``compare`` calls this while its
    last run is still going, on the core that run leaves free, instead of after it."""
    _pyplot()


def plot_comparison(c: Comparison, latest: Mapping[RunKey, Mapping[str, Any]], metrics_path: Path,
                    per_scenario_path: Path) -> None:
    """``plot_metrics`` and ``plot_per_scenario``, the second drawn in a forked child while this
    process draws the first (they take about 1.0 and 0.4 s on this project's machine: the end of
    a ``compare`` is this process alone, one core of two idle).

    Forked only where that is safe: a POSIX ``fork`` and this process running one thread (a
    fork copies the calling thread alone, so a lock another thread held would stay held in the
    child). Drawing is deterministic, so the files are the bytes of drawing both here. A child
    that fails leaves its plot to this process, which then raises what goes wrong."""
    _pyplot()  # imported before the fork: the child has it
    child = os.fork() if hasattr(os, "fork") and threading.active_count() == 1 else None
    if child == 0:  # the child: draw, and leave without running this process's exit handlers
        status = 1
        try:
            plot_per_scenario(c, latest, per_scenario_path)
            status = 0
        finally:
            os._exit(status)
    plot_metrics(c, metrics_path)
    if child is None or os.waitpid(child, 0)[1] != 0:
        plot_per_scenario(c, latest, per_scenario_path)


def plot_metrics(c: Comparison, path: Path) -> None:
    plt = _pyplot()
    labels = [p.label for p in c.predictors]
    fig, axes = plt.subplots(2, 4, figsize=(16, 7.5), constrained_layout=True)
    x = np.arange(len(labels))
    colors = [f"C{i % 10}" for i in range(len(labels))]
    for ax, col in zip(axes.ravel(), COLUMNS):
        scale = 100.0 if col.percent else 1.0
        values = np.array([p.estimates[col.name].value for p in c.predictors]) * scale
        low = np.array([p.estimates[col.name].low for p in c.predictors]) * scale
        high = np.array([p.estimates[col.name].high for p in c.predictors]) * scale
        shown = np.nan_to_num(values)
        err = np.vstack([np.nan_to_num(values - low, nan=0.0), np.nan_to_num(high - values, nan=0.0)])
        ax.bar(x, shown, color=colors, yerr=np.clip(err, 0, None), capsize=4)
        for xi, v in zip(x, values):
            if not np.isfinite(v):
                ax.text(xi, 0, "n/a", ha="center", va="bottom", fontsize=8)
        ax.set_xticks(x, labels, rotation=30, ha="right", fontsize=8)
        ax.set_title(f"{col.label}{' (%)' if col.percent else ''} - Table {col.table}", fontsize=10)
        ax.grid(axis="y", alpha=0.3)
    pct = round(100 * c.level)
    fig.suptitle(f"{len(c.scenario_ids)} scenarios, seeds {list(c.seeds)}; bars: pooled value, "
                 f"whiskers: {pct}% bootstrap interval over scenarios")
    fig.savefig(path, dpi=100, metadata=_METADATA)
    plt.close(fig)


def plot_per_scenario(c: Comparison, latest: Mapping[RunKey, Mapping[str, Any]], path: Path) -> None:
    plt = _pyplot()
    sids = list(c.scenario_ids)
    fig, (ax_p, ax_r) = plt.subplots(2, 1, figsize=(max(8.0, 0.45 * len(sids) + 3), 8), constrained_layout=True,
                                     sharex=True)
    if not sids or not c.predictors:
        ax_p.text(0.5, 0.5, "no scenario finished by every predictor", ha="center", transform=ax_p.transAxes)
        fig.savefig(path, dpi=100, metadata=_METADATA)
        plt.close(fig)
        return

    def mean_over_seeds(predictor: str, sid: str, field: str) -> float:
        vals = [latest[RunKey(sid, predictor, s)].get(field) for s in c.seeds]
        vals = [float(v) for v in vals if v is not None]
        return float(np.mean(vals)) if vals else float("nan")

    first = c.predictors[0].predictor
    order = sorted(sids, key=lambda s: (mean_over_seeds(first, s, "progress_m"), s))
    x = np.arange(len(order))
    n = len(c.predictors)
    offsets = (np.arange(n) - (n - 1) / 2) * min(0.8 / max(n, 1), 0.2)
    for i, p in enumerate(c.predictors):
        color = f"C{i % 10}"
        progress = np.array([mean_over_seeds(p.predictor, s, "progress_m") for s in order])
        collided = np.array([mean_over_seeds(p.predictor, s, "collision") > 0 for s in order])
        recall = np.array([mean_over_seeds(p.predictor, s, "recall_top6") for s in order]) * 100.0
        ax_p.scatter(x[~collided] + offsets[i], progress[~collided], color=color, marker="o", s=24, label=p.label)
        ax_p.scatter(x[collided] + offsets[i], progress[collided], color=color, marker="x", s=40)
        ax_r.scatter(x + offsets[i], recall, color=color, marker="o", s=24, label=p.label)
    ax_p.set_ylabel("ego progress (m); x = collision")
    ax_r.set_ylabel("recall top-6 (%); none = no conflict event")
    ax_r.set_ylim(-5, 105)
    ax_r.set_xticks(x, order, rotation=60, ha="right", fontsize=7)
    ax_p.legend(fontsize=8, loc="upper left")
    for ax in (ax_p, ax_r):
        ax.grid(alpha=0.3)
    ax_p.set_title("per scenario (mean over seeds), sorted by the first predictor's progress")
    fig.savefig(path, dpi=100, metadata=_METADATA)
    plt.close(fig)
