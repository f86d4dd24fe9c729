"""The paper's Table II (prediction) and Table III (planning) per predictor, from result rows.

Pooling is the metrics' own (``docs/metrics.md``, "Results, registry, pooling";
``p4p_sumo.evaluation.metrics.aggregate``, weights from each row's ``metrics``):
recall and relation accuracy over *events* (weight = conflict events / relation events of the
run), minADE/minFDE over agents, collision, progress and stuck over runs (one per scenario and
seed). With several seeds a scenario contributes each of its seeds' runs.

Every predictor is scored on the same agents (the run's relevance rule, ``evaluation.relevance``);
agents a predictor left to a fallback (``Prediction.fallback``) are not in its scores, and Table
II counts them beside the scores (``fallback_events`` / ``fallback_agents`` of the runs).

Paired comparison: the tables use only the scenarios where *every* predictor has an ``ok`` row
for *every* seed, so each row of a table describes the same scenarios. Scenarios left out
(a failed or missing run) are listed with the reason. Intervals: ``bootstrap.ratio_interval``
over those scenarios, the same resamples for every predictor.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from p4p_sumo.evaluation import metrics as metric_lib
from p4p_sumo.batch.jobs import RunKey
from p4p_sumo.batch.worker import STATUS_OK
from p4p_sumo.report.bootstrap import DEFAULT_LEVEL, DEFAULT_RESAMPLES, Interval, ratio_interval, resample_indices


@dataclass(frozen=True)
class MetricColumn:
    name: str  # key in a row's ``metrics``
    label: str  # column header
    table: str  # "II" or "III"
    percent: bool  # a share, printed as %
    pooled_over: str  # what the weights count


COLUMNS: tuple[MetricColumn, ...] = (
    MetricColumn("min_fde_m", "minFDE m", "II", False, "agents"),
    MetricColumn("min_ade_m", "minADE m", "II", False, "agents"),
    MetricColumn("recall_top1", "recall top-1", "II", True, "conflict events"),
    MetricColumn("recall_top6", "recall top-6", "II", True, "conflict events"),
    # Beyond the paper (issue 18): how often a predicted conflict of a standing agent is a false
    # alarm (docs/metrics.md, ``standing_false_alarm_rate``); lower is better.
    MetricColumn("standing_false_alarm_rate", "standing false alarms", "II", True, "standing alarms"),
    MetricColumn("relation_accuracy", "relation acc.", "II", True, "relation events"),
    # Table III's collision rate counts the ego's at-fault collisions (nuPlan-style, docs/metrics.md
    # "Collisions"); the others stand beside it, and the raw fact stays in the CSV.
    MetricColumn("at_fault_collision", "collision (at fault)", "III", True, "runs"),
    MetricColumn("not_at_fault_collision", "not at fault", "III", True, "runs"),
    MetricColumn("data_collision", "data", "III", True, "runs"),
    MetricColumn("collision", "any collision", "III", True, "runs"),
    MetricColumn("progress_m", "progress m", "III", False, "runs"),
    MetricColumn("stuck", "stuck", "III", True, "runs"),
)


@dataclass(frozen=True)
class Estimate:
    value: float  # pooled as metrics.aggregate pools (NaN where no run defines it)
    low: float  # bootstrap interval
    high: float
    weight: int  # total pooled weight (events, agents or runs)
    scenarios: int  # scenarios where the metric is defined


#: Run keys that count what a predictor left to a fallback (``RunResult``), as Table II shows them.
FALLBACK_COUNTS = ("fallback_events", "fallback_agents")


@dataclass(frozen=True)
class PredictorRow:
    predictor: str
    label: str  # the name, marked "(oracle)" for oracles
    runs_ok: int  # over every selected scenario, not only the common ones
    runs_failed: int
    estimates: Mapping[str, Estimate]
    #: ``FALLBACK_COUNTS`` key -> the sum over the tables' runs: conflict events and first-step
    #: agents the predictor left to a fallback, left out of its scores; None where a row was
    #: written before the count existed.
    fallback: Mapping[str, int | None]
    #: Agents that left their logs (``realism_agents_reacted``): the mean per run and the share of
    #: runs with at least one, over the tables' runs (how much ``--diverse`` / reactive agents
    #: changed the scene); None where a row lacks the figure.
    agents_left_log: tuple[float, float] | None = None


@dataclass(frozen=True)
class Comparison:
    predictors: tuple[PredictorRow, ...]
    scenario_ids: tuple[str, ...]  # the common scenarios the tables describe
    seeds: tuple[int, ...]
    excluded: tuple[tuple[str, str], ...]  # (scenario id, why it is left out)
    failures: tuple[Mapping[str, Any], ...]  # latest failed rows
    missing_runs: int  # selected runs with no row yet (interrupted, or not run)
    resamples: int
    bootstrap_seed: int
    level: float


def _metric_result(row: Mapping[str, Any], name: str) -> metric_lib.MetricResult:
    m = row["metrics"].get(name)
    if m is None:  # a row written before the metric existed (a resumed comparison)
        return metric_lib.MetricResult(float("nan"), False, None)
    return metric_lib.MetricResult(float("nan") if m["value"] is None else float(m["value"]), bool(m["valid"]), m["count"])


def _weighted(result: metric_lib.MetricResult) -> tuple[float, float]:
    """(value x weight, weight) of one run, zero where it does not count (as aggregate)."""
    if not bool(result.valid) or (result.count is not None and result.count <= 0):
        return 0.0, 0.0
    weight = 1.0 if result.count is None else float(result.count)
    return float(result.value) * weight, weight


def compare(latest: Mapping[RunKey, Mapping[str, Any]], scenario_ids: Sequence[str], predictors: Sequence[str],
            seeds: Sequence[int], resamples: int = DEFAULT_RESAMPLES, bootstrap_seed: int = 0,
            level: float = DEFAULT_LEVEL) -> Comparison:
    """Tables II and III for the selected runs (``latest``: the latest row per run)."""
    excluded, common = [], []
    for sid in scenario_ids:
        problems = []
        for predictor in predictors:
            for seed in seeds:
                row = latest.get(RunKey(sid, predictor, seed))
                if row is None:
                    problems.append(f"{predictor} seed {seed}: not run")
                elif row.get("status") != STATUS_OK:
                    problems.append(f"{predictor} seed {seed}: {row.get('reason')}")
        if problems:
            excluded.append((sid, "; ".join(problems)))
        else:
            common.append(sid)
    indices = resample_indices(len(common), resamples, bootstrap_seed)
    selected = [latest.get(RunKey(s, p, seed)) for s in scenario_ids for p in predictors for seed in seeds]
    rows_out = []
    for predictor in predictors:
        mine = [latest.get(RunKey(s, predictor, seed)) for s in scenario_ids for seed in seeds]
        ok = [r for r in mine if r is not None and r.get("status") == STATUS_OK]
        oracle = any(r.get("predictor_is_oracle") for r in ok)
        estimates = {}
        for column in COLUMNS:
            results, num, den = [], np.zeros(len(common)), np.zeros(len(common))
            for i, sid in enumerate(common):
                for seed in seeds:
                    result = _metric_result(latest[RunKey(sid, predictor, seed)], column.name)
                    results.append(result)
                    a, b = _weighted(result)
                    num[i] += a
                    den[i] += b
            pooled = metric_lib.aggregate(results)
            interval = ratio_interval(num, den, indices, level)
            estimates[column.name] = Estimate(
                float(pooled.value) if pooled.valid else float("nan"), interval.low, interval.high,
                int(pooled.count or 0), int((den > 0).sum()),
            )
        table_rows = [latest[RunKey(sid, predictor, seed)] for sid in common for seed in seeds]
        fallback = {key: (None if any(r.get(key) is None for r in table_rows) else sum(int(r[key]) for r in table_rows))
                    for key in FALLBACK_COUNTS}
        reacted = [r.get("realism_agents_reacted") for r in table_rows]
        left_log = None if not reacted or any(v is None for v in reacted) else \
            (float(np.mean(reacted)), float(np.mean([v > 0 for v in reacted])))
        rows_out.append(PredictorRow(predictor, f"{predictor} (oracle)" if oracle else predictor, len(ok),
                                     sum(1 for r in mine if r is not None and r.get("status") != STATUS_OK),
                                     estimates, fallback, left_log))
    failures = tuple(r for r in selected if r is not None and r.get("status") != STATUS_OK)
    return Comparison(tuple(rows_out), tuple(common), tuple(seeds), tuple(excluded), failures,
                      sum(1 for r in selected if r is None), resamples, bootstrap_seed, level)


# --------------------------------------------------------------------------------------------
# Text outputs
# --------------------------------------------------------------------------------------------


def format_estimate(e: Estimate | Interval, percent: bool) -> str:
    """``value [low, high]`` (shares as %); the interval only where it is known."""
    if not np.isfinite(e.value):
        return "n/a"
    scale, spec, suffix = (100.0, ".2f", "%") if percent else (1.0, ".2f", "")
    text = f"{e.value * scale:{spec}}{suffix}"
    if np.isfinite(e.low) and np.isfinite(e.high):
        text += f" [{e.low * scale:{spec}}, {e.high * scale:{spec}}]"
    return text


def _markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return lines


def to_markdown(c: Comparison, settings: Mapping[str, Any] | None = None) -> str:
    pct = round(100 * c.level)
    seeds = ", ".join(map(str, c.seeds))
    out = ["# Predictor comparison", ""]
    out.append(
        f"{len(c.scenario_ids)} scenarios (those where every predictor finished every seed), "
        f"seeds {seeds}. Brackets: {pct}% bootstrap interval over scenarios ({c.resamples} resamples, "
        f"seed {c.bootstrap_seed}, the same resamples for every predictor). Recall and relation accuracy "
        f"are pooled over events, minADE/minFDE over agents, collision/progress/stuck over runs. "
        f"Every predictor is scored on the same agents; those a predictor left to a fallback (another "
        f"predictor's samples) are left out of its scores and counted in Table II (fallback). "
        f"Collision: the ego's at-fault collisions; not at fault (rear-ended, hit while standing) and "
        f"data (a track that appeared on the ego) beside it. Standing false alarms (beyond the paper): of "
        f"the predicted conflicts of agents standing at the step (the standing alarms), the share whose "
        f"realised future did not cross the ego's plan; pooled over those alarms."
    )
    if settings:
        out += ["", "Settings: " + ", ".join(f"{k} {v}" for k, v in settings.items() if k != "planner")]
    for table, title in (("II", "Table II: prediction"), ("III", "Table III: planning")):
        cols = [col for col in COLUMNS if col.table == table]
        header = ["predictor", *[col.label for col in cols], "scenarios"]
        header += ["conflict events scored", "standing alarms", "fallback events / agents"] if table == "II" else ["runs"]
        rows = []
        for p in c.predictors:
            extra = [str(p.estimates["recall_top1"].weight), str(p.estimates["standing_false_alarm_rate"].weight)] \
                if table == "II" else [str(p.estimates["progress_m"].weight)]
            if table == "II":
                extra.append(" / ".join("n/a" if p.fallback[k] is None else str(p.fallback[k]) for k in FALLBACK_COUNTS))
            rows.append([p.label, *[format_estimate(p.estimates[col.name], col.percent) for col in cols],
                         str(len(c.scenario_ids)), *extra])
        out += ["", f"## {title}", "", *_markdown_table(header, rows)]
    def left_log(p: PredictorRow) -> list[str]:
        if p.agents_left_log is None:
            return ["n/a", "n/a"]
        return [f"{p.agents_left_log[0]:.2f}", f"{100 * p.agents_left_log[1]:.0f}%"]

    out += ["", "## Runs", "", *_markdown_table(
        ["predictor", "ok", "failed", "agents that left their logs, per run", "runs where any did"],
        [[p.label, str(p.runs_ok), str(p.runs_failed), *left_log(p)] for p in c.predictors])]
    if c.missing_runs:
        out += ["", f"{c.missing_runs} selected run(s) have no result yet (interrupted or not run): rerun to resume."]
    if c.excluded:
        out += ["", "## Scenarios left out of the tables", ""]
        out += [f"- {sid}: {why}" for sid, why in c.excluded]
    if c.failures:
        out += ["", "## Failed runs (latest row of each)", "", *_markdown_table(
            ["scenario", "predictor", "seed", "reason"],
            [[str(r["scenario_id"]), str(r["predictor"]), str(r["seed"]), str(r.get("reason")).replace("|", "/")]
             for r in c.failures])]
    return "\n".join(out) + "\n"


def to_csv(c: Comparison) -> str:
    """One line per predictor; shares as fractions (not %), intervals as ``_low``/``_high``."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    header = ["predictor", "label", "scenarios", "runs_ok", "runs_failed"]
    for col in COLUMNS:
        header += [col.name, f"{col.name}_low", f"{col.name}_high", f"{col.name}_weight"]
    header += list(FALLBACK_COUNTS)
    writer.writerow(header)
    for p in c.predictors:
        line: list[Any] = [p.predictor, p.label, len(c.scenario_ids), p.runs_ok, p.runs_failed]
        for col in COLUMNS:
            e = p.estimates[col.name]
            line += [_num(e.value), _num(e.low), _num(e.high), e.weight]
        line += ["" if p.fallback[k] is None else p.fallback[k] for k in FALLBACK_COUNTS]
        writer.writerow(line)
    return buf.getvalue()


PER_SCENARIO_FIELDS = ("scenario_id", "predictor", "seed", "status", "reason", "ego_id", "steps", "collision",
                       "at_fault_collision", "collision_kinds", "collision_step", "deferred_placements", "progress_m", "stuck", "conflict_events", "recall_top1", "recall_top6",
                       "standing_false_alarm_rate", "standing_alarms", "relation_accuracy", "relation_events", "min_ade_m", "min_fde_m", *FALLBACK_COUNTS, "wall_s")


def per_scenario_csv(rows: Sequence[Mapping[str, Any]]) -> str:
    """Every selected run, sorted by (scenario, predictor, seed)."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(PER_SCENARIO_FIELDS)
    for row in sorted(rows, key=lambda r: (str(r["scenario_id"]), str(r["predictor"]), int(r["seed"]))):
        writer.writerow([_cell(row.get(f)) for f in PER_SCENARIO_FIELDS])
    return buf.getvalue()


def _cell(value: Any) -> str:
    """A per-scenario CSV cell: numbers as ``_num``, lists (``collision_kinds``) joined by ';'."""
    if value is None:
        return ""
    if isinstance(value, float):
        return _num(value)
    if isinstance(value, (list, tuple)):
        return ";".join(map(str, value))
    return value


def _num(x: float) -> str:
    return "" if x is None or not np.isfinite(x) else f"{x:.6g}"


def to_json(c: Comparison) -> dict[str, Any]:
    def est(e: Estimate) -> dict[str, Any]:
        f = lambda x: None if not np.isfinite(x) else round(float(x), 6)  # noqa: E731
        return {"value": f(e.value), "low": f(e.low), "high": f(e.high), "weight": e.weight, "scenarios": e.scenarios}

    return {
        "scenarios": list(c.scenario_ids),
        "seeds": list(c.seeds),
        "predictors": [{"predictor": p.predictor, "label": p.label, "runs_ok": p.runs_ok, "runs_failed": p.runs_failed,
                        "metrics": {k: est(v) for k, v in p.estimates.items()}, "fallback": dict(p.fallback),
                        "agents_left_log": None if p.agents_left_log is None else
                        {"mean_per_run": round(p.agents_left_log[0], 4), "share_of_runs": round(p.agents_left_log[1], 4)}}
                       for p in c.predictors],
        "excluded": [{"scenario_id": s, "why": w} for s, w in c.excluded],
        "failed_runs": len(c.failures),
        "missing_runs": c.missing_runs,
        "bootstrap": {"resamples": c.resamples, "seed": c.bootstrap_seed, "level": c.level},
    }
