"""Seeded percentile bootstrap of pooled (weighted) metrics, resampling scenarios.

Why scenarios: the runs of one scenario (its events, its seeds) are not independent of each
other, scenarios are. Every pooled metric of the report is a ratio of per-scenario sums,
``sum_s num[s] / sum_s den[s]`` (recall: events recalled / events; a rate: scenarios with a
collision / scenarios), so one resample draws n scenarios with replacement and recomputes the
ratio from their sums.

The same resampled scenario sets are used for every predictor (one index matrix per call), so
the intervals of two predictors describe the same resamples: a paired comparison.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

DEFAULT_RESAMPLES = 1000
DEFAULT_LEVEL = 0.95


@dataclass(frozen=True)
class Interval:
    """A point estimate and its bootstrap interval (NaN where undefined)."""

    value: float
    low: float
    high: float


def resample_indices(num_scenarios: int, resamples: int = DEFAULT_RESAMPLES, seed: int = 0) -> np.ndarray:
    """``(resamples, num_scenarios)`` scenario indices drawn with replacement."""
    rng = np.random.default_rng(seed)
    return rng.integers(0, num_scenarios, size=(resamples, num_scenarios)) if num_scenarios else np.zeros((resamples, 0), dtype=np.int64)


def ratio_interval(numerator: np.ndarray, denominator: np.ndarray, indices: np.ndarray,
                   level: float = DEFAULT_LEVEL) -> Interval:
    """Point estimate ``sum(num) / sum(den)`` and the percentile interval over resamples.

    ``numerator``/``denominator``: ``(n,)`` per-scenario sums; ``indices`` from
    ``resample_indices``. Resamples whose denominator is 0 (no scenario with the metric
    defined was drawn) are left out of the interval.
    """
    num = np.asarray(numerator, dtype=np.float64)
    den = np.asarray(denominator, dtype=np.float64)
    total = den.sum()
    if num.size == 0 or total <= 0:
        return Interval(float("nan"), float("nan"), float("nan"))
    value = float(num.sum() / total)
    rs_num = num[indices].sum(axis=1)
    rs_den = den[indices].sum(axis=1)
    ok = rs_den > 0
    if not ok.any():
        return Interval(value, float("nan"), float("nan"))
    ratios = rs_num[ok] / rs_den[ok]
    alpha = (1.0 - level) / 2.0
    low, high = np.quantile(ratios, [alpha, 1.0 - alpha])
    return Interval(value, float(low), float(high))


def paired_ratio_difference(num_a: np.ndarray, den_a: np.ndarray, num_b: np.ndarray, den_b: np.ndarray,
                            indices: np.ndarray, level: float = DEFAULT_LEVEL) -> Interval:
    """``ratio(a) - ratio(b)`` of two pooled metrics over the *same* scenarios and the same
    resamples (a paired difference: scenario difficulty cancels), with its percentile interval.

    All arrays ``(n,)`` per-scenario sums aligned by scenario; ``indices`` from
    ``resample_indices``. Resamples where either denominator is 0 are left out.
    """
    arrays = [np.asarray(x, dtype=np.float64) for x in (num_a, den_a, num_b, den_b)]
    na, da, nb, db = arrays
    if na.size == 0 or da.sum() <= 0 or db.sum() <= 0:
        return Interval(float("nan"), float("nan"), float("nan"))
    value = float(na.sum() / da.sum() - nb.sum() / db.sum())
    rs = [x[indices].sum(axis=1) for x in arrays]
    ok = (rs[1] > 0) & (rs[3] > 0)
    if not ok.any():
        return Interval(value, float("nan"), float("nan"))
    diffs = rs[0][ok] / rs[1][ok] - rs[2][ok] / rs[3][ok]
    alpha = (1.0 - level) / 2.0
    low, high = np.quantile(diffs, [alpha, 1.0 - alpha])
    return Interval(value, float(low), float(high))
