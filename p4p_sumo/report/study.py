"""The study report: the paper's Tables I-III beside the paper's values, paired differences
between predictors per scenario, and a verdict per claim of the paper.

The paper's claims (Sec. IV-B; issue 18):

- (a) learned predictors (TNT, DenseTNT) have lower minADE/minFDE than the physics-based ones;
- (b) physics-based predictors (Constant Velocity, P4P-NoRelation, P4P) reveal more conflicts
  (recall top-6) and infer relations better (relation accuracy);
- (c) a planner fed by physics-based predictors collides less (at-fault collisions) and
  progresses more;
- (d) P4P beats P4P-NoRelation on progress and stuck rate.

How a claim is judged: every claim is a set of *pair tests* "predictor X is better than Y on
metric M" (for (a)-(c) every learned x physics pair present in the study, for (d) the one
pair; the start-up variants get their own line, (d+)). A pair test takes the paired difference
of the pooled metric, ``M(X) - M(Y)`` over the same scenarios and the same bootstrap resamples
(``bootstrap.paired_ratio_difference``), and says **holds** when the whole 95% interval lies on
the claimed side of 0, **fails** when it lies wholly on the other side, and **not separable at
this n** otherwise. A claim holds when every pair test of it holds, fails when any fails, and is
not separable otherwise; "not tested" when the study lacks the predictors it names.

Why pooled differences over scenarios and not a test per run: the runs of one scenario share
its events, agents and map, and are not independent; scenarios are (``report.bootstrap``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from p4p_sumo.batch.jobs import RunKey
from p4p_sumo.report.bootstrap import Interval, paired_ratio_difference, resample_indices
from p4p_sumo.report.tables import COLUMNS, Comparison, _metric_result, _weighted, format_estimate

HOLDS, FAILS, NOT_SEPARABLE, NOT_TESTED = "holds", "fails", "not separable at this n", "not tested"

LEARNED = ("tnt", "densetnt")
PHYSICS = ("cv", "p4p-norelation", "p4p")

#: The paper's Tables II and III (WOMD validation, non-trivial conflicts; docs/p4p-spec.md), by
#: this project's predictor name and metric key. Shares as fractions. The paper's collision
#: rate is set beside this project's at-fault collision rate.
PAPER_RESULTS: dict[str, dict[str, float]] = {
    "cv": {"min_fde_m": 17.29, "min_ade_m": 6.53, "recall_top1": 0.4408, "recall_top6": 0.7540,
           "relation_accuracy": 0.6901, "at_fault_collision": 0.0129, "progress_m": 24.50, "stuck": 0.0355},
    "tnt": {"min_fde_m": 16.02, "min_ade_m": 4.70, "recall_top1": 0.1613, "recall_top6": 0.2349,
            "relation_accuracy": 0.3846, "at_fault_collision": 0.1410, "progress_m": 24.58, "stuck": 0.0208},
    "densetnt": {"min_fde_m": 3.65, "min_ade_m": 1.74, "recall_top1": 0.1401, "recall_top6": 0.2211,
                 "relation_accuracy": 0.5732, "at_fault_collision": 0.1249, "progress_m": 21.59, "stuck": 0.0400},
    "p4p-norelation": {"min_fde_m": 16.85, "min_ade_m": 6.22, "recall_top1": 0.5773, "recall_top6": 0.8934,
                       "relation_accuracy": 0.6952, "at_fault_collision": 0.0159, "progress_m": 24.57, "stuck": 0.0334},
    "p4p": {"min_fde_m": 15.67, "min_ade_m": 5.87, "recall_top1": 0.5820, "recall_top6": 0.9707,
            "relation_accuracy": 0.7178, "at_fault_collision": 0.0139, "progress_m": 24.84, "stuck": 0.0307},
}


@dataclass(frozen=True)
class Claim:
    key: str  # "a", "b", "c", "d", "d+"
    text: str
    better: tuple[str, ...]  # predictors claimed better ...
    worse: tuple[str, ...]  # ... than these
    metrics: tuple[tuple[str, int], ...]  # (metric, +1: higher is better / -1: lower is better)


CLAIMS: tuple[Claim, ...] = (
    Claim("a", "learned predictors have lower minADE/minFDE", LEARNED, PHYSICS,
          (("min_ade_m", -1), ("min_fde_m", -1))),
    Claim("b", "physics-based predictors reveal more conflicts and infer relations better", PHYSICS, LEARNED,
          (("recall_top6", +1), ("relation_accuracy", +1))),
    Claim("c", "a planner fed by physics-based predictors collides less and progresses more", PHYSICS, LEARNED,
          (("at_fault_collision", -1), ("progress_m", +1))),
    Claim("d", "P4P beats P4P-NoRelation on progress and stuck rate", ("p4p",), ("p4p-norelation",),
          (("progress_m", +1), ("stuck", -1))),
    Claim("d+", "(start-up variants, beyond the paper) P4P-plus beats P4P-NoRelation-plus on progress and stuck rate",
          ("p4p-plus",), ("p4p-norelation-plus",), (("progress_m", +1), ("stuck", -1))),
)


@dataclass(frozen=True)
class PairTest:
    better: str
    worse: str
    metric: str
    direction: int
    difference: Interval  # M(better) - M(worse), pooled, with its paired bootstrap interval
    verdict: str


@dataclass(frozen=True)
class ClaimVerdict:
    claim: Claim
    verdict: str
    tests: tuple[PairTest, ...]


def scenario_sums(latest: Mapping[RunKey, Mapping[str, Any]], scenario_ids: Sequence[str], predictor: str,
                  seeds: Sequence[int], metric: str) -> tuple[np.ndarray, np.ndarray]:
    """Per scenario, the pooled metric's numerator and denominator over its seeds (as the
    tables pool it: events, agents or runs)."""
    num, den = np.zeros(len(scenario_ids)), np.zeros(len(scenario_ids))
    for i, sid in enumerate(scenario_ids):
        for seed in seeds:
            row = latest.get(RunKey(sid, predictor, seed))
            if row is None:
                continue
            a, b = _weighted(_metric_result(row, metric))
            num[i] += a
            den[i] += b
    return num, den


def pair_verdict(difference: Interval, direction: int) -> str:
    low, high = direction * difference.low, direction * difference.high
    if not (np.isfinite(low) and np.isfinite(high)):
        return NOT_SEPARABLE
    low, high = min(low, high), max(low, high)
    if low > 0:
        return HOLDS
    if high < 0:
        return FAILS
    return NOT_SEPARABLE


def judge_claims(comparison: Comparison, latest: Mapping[RunKey, Mapping[str, Any]], resamples: int,
                 bootstrap_seed: int, level: float) -> tuple[ClaimVerdict, ...]:
    """Every claim of ``CLAIMS`` on the common scenarios of ``comparison``."""
    present = {p.predictor for p in comparison.predictors}
    common = list(comparison.scenario_ids)
    seeds = list(comparison.seeds)
    indices = resample_indices(len(common), resamples, bootstrap_seed)
    out = []
    for claim in CLAIMS:
        tests = []
        for better in claim.better:
            for worse in claim.worse:
                if better not in present or worse not in present:
                    continue
                for metric, direction in claim.metrics:
                    a = scenario_sums(latest, common, better, seeds, metric)
                    b = scenario_sums(latest, common, worse, seeds, metric)
                    diff = paired_ratio_difference(*a, *b, indices, level)
                    tests.append(PairTest(better, worse, metric, direction, diff, pair_verdict(diff, direction)))
        if not tests:
            verdict = NOT_TESTED
        elif any(t.verdict == FAILS for t in tests):
            verdict = FAILS
        elif all(t.verdict == HOLDS for t in tests):
            verdict = HOLDS
        else:
            verdict = NOT_SEPARABLE
        out.append(ClaimVerdict(claim, verdict, tuple(tests)))
    return tuple(out)


# --------------------------------------------------------------------------------------------
# Text
# --------------------------------------------------------------------------------------------

_LABELS = {c.name: (c.label, c.percent) for c in COLUMNS}


def _value(x: float | None, percent: bool) -> str:
    return format_estimate(Interval(float("nan") if x is None else x, float("nan"), float("nan")), percent)


def side_by_side_rows(comparison: Comparison, metrics: Sequence[str]) -> list[list[str]]:
    """One row per predictor: each metric as "ours [interval] (paper X)"."""
    rows = []
    for p in comparison.predictors:
        cells = [p.label]
        for metric in metrics:
            _, percent = _LABELS[metric]
            e = p.estimates[metric]
            text = format_estimate(e, percent)
            paper = PAPER_RESULTS.get(p.predictor, {}).get(metric)
            if paper is not None:
                text += f" (paper {_value(paper, percent)})"
            cells.append(text)
        rows.append(cells)
    return rows


def claims_markdown(verdicts: Sequence[ClaimVerdict]) -> list[str]:
    """The verdict per claim, then every pair test behind them."""
    lines = ["| claim | verdict | pair tests: hold / fail / not separable |", "|---|---|---|"]
    for v in verdicts:
        counts = [sum(t.verdict == k for t in v.tests) for k in (HOLDS, FAILS, NOT_SEPARABLE)]
        detail = " / ".join(map(str, counts)) if v.tests else "the study lacks these predictors"
        lines.append(f"| ({v.claim.key}) {v.claim.text} | **{v.verdict}** | {detail} |")
    tests = [(v.claim.key, t) for v in verdicts for t in v.tests]
    if tests:
        lines += ["", "| claim | better | worse | metric | better - worse [95%] | verdict |", "|---|---|---|---|---|---|"]
        for key, t in tests:
            label, percent = _LABELS[t.metric]
            side = "higher" if t.direction > 0 else "lower"
            lines.append(f"| ({key}) | {t.better} | {t.worse} | {label} ({side} is better) | "
                         f"{format_estimate(t.difference, percent)} | {t.verdict} |")
    return lines


def verdicts_json(verdicts: Sequence[ClaimVerdict]) -> list[dict[str, Any]]:
    def f(x):
        return None if x is None or not np.isfinite(x) else round(float(x), 6)

    return [{"claim": v.claim.key, "text": v.claim.text, "verdict": v.verdict,
             "tests": [{"better": t.better, "worse": t.worse, "metric": t.metric,
                        "higher_is_better": t.direction > 0, "difference": f(t.difference.value),
                        "low": f(t.difference.low), "high": f(t.difference.high), "verdict": t.verdict}
                       for t in v.tests]} for v in verdicts]
