"""``p4p-sumo study``: paired differences, verdicts per claim on hand-built result rows (the
expected verdicts follow from the rule in p4p_sumo/report/study.py), and one small end-to-end
study that resumes."""

from __future__ import annotations

import json

import numpy as np
import pytest

from p4p_sumo.batch.jobs import RunKey
from p4p_sumo.batch.worker import ROW_METRICS
from p4p_sumo.cli import main
from p4p_sumo.report import tables
from p4p_sumo.report.bootstrap import Interval, paired_ratio_difference, resample_indices
from p4p_sumo.report.study import FAILS, HOLDS, NOT_SEPARABLE, NOT_TESTED, judge_claims, pair_verdict


def _row(sid, predictor, values: dict, seed=0):
    metrics = {name: {"value": 0.5, "valid": True, "count": 4} for name in ROW_METRICS}
    for name, value in values.items():
        metrics[name] = {"value": value, "valid": True, "count": 4 if name not in ("progress_m", "stuck") else 1}
    return {"status": "ok", "reason": None, "scenario_id": sid, "predictor": predictor, "seed": seed, "metrics": metrics}


def test_paired_difference_is_the_difference_of_pooled_ratios():
    idx = resample_indices(3, 200, 0)
    # a: 3/4, 1/4, 2/4 -> 6/12 = 0.5; b: 1/4 each -> 0.25; a - b per scenario 0.5, 0, 0.25
    diff = paired_ratio_difference(np.array([3.0, 1, 2]), np.full(3, 4.0), np.ones(3), np.full(3, 4.0), idx)
    assert diff.value == pytest.approx(0.25)
    assert 0.0 <= diff.low <= 0.25 <= diff.high <= 0.5
    same = paired_ratio_difference(np.ones(3), np.full(3, 2.0), np.ones(3), np.full(3, 2.0), idx)
    assert (same.value, same.low, same.high) == (0.0, 0.0, 0.0)
    empty = paired_ratio_difference(np.zeros(3), np.zeros(3), np.ones(3), np.ones(3), idx)
    assert np.isnan(empty.value)


@pytest.mark.parametrize("low, high, direction, verdict", [
    (0.1, 0.4, +1, HOLDS), (0.1, 0.4, -1, FAILS), (-0.4, -0.1, -1, HOLDS), (-0.1, 0.3, +1, NOT_SEPARABLE),
    (0.0, 0.0, +1, NOT_SEPARABLE), (float("nan"), float("nan"), +1, NOT_SEPARABLE)])
def test_pair_verdict_needs_the_whole_interval_on_one_side(low, high, direction, verdict):
    assert pair_verdict(Interval(0.5 * (low + high), low, high), direction) == verdict


def _claims(rows, predictors):
    latest = {RunKey.from_row(r): r for r in rows}
    sids = sorted({r["scenario_id"] for r in rows})
    comparison = tables.compare(latest, sids, predictors, [0], resamples=300)
    return {v.claim.key: v for v in judge_claims(comparison, latest, 300, 0, 0.95)}


def test_claims_hold_fail_or_are_not_separable_as_the_rows_say():
    rows = []
    for k in range(8):
        sid = f"s{k}"
        # (a) holds: tnt's errors are lower on every scenario; (b) fails: tnt recalls more;
        # (d): p4p progresses more on half the scenarios and less on the others -> not separable.
        rows.append(_row(sid, "tnt", {"min_ade_m": 1.0, "min_fde_m": 2.0, "recall_top6": 0.9, "relation_accuracy": 0.5}))
        for name in ("cv", "p4p-norelation", "p4p"):
            progress = 10.0 + (3.0 if (name == "p4p" and k % 2) else -3.0 if name == "p4p" else 0.0)
            rows.append(_row(sid, name, {"min_ade_m": 3.0, "min_fde_m": 7.0, "recall_top6": 0.6,
                                         "relation_accuracy": 0.5, "progress_m": progress}))
    claims = _claims(rows, ["cv", "tnt", "p4p-norelation", "p4p"])
    assert claims["a"].verdict == HOLDS and len(claims["a"].tests) == 3 * 2  # 1 learned x 3 physics x 2 metrics
    assert claims["b"].verdict == FAILS
    assert claims["d"].verdict == NOT_SEPARABLE
    assert claims["d+"].verdict == NOT_TESTED and not claims["d+"].tests
    recall = next(t for t in claims["b"].tests if t.better == "cv" and t.metric == "recall_top6")
    assert recall.difference.value == pytest.approx(0.6 - 0.9)


def test_a_small_study_writes_its_tables_and_resumes(tmp_path, capsys):
    argv = ["study", "--out", str(tmp_path), "--predictors", "cv,p4p-norelation", "--presets", "default,intersim",
            "--limit", "2", "--seeds", "1", "--max-steps", "4", "--workers", "1", "--bootstrap", "50", "--no-progress"]
    assert main(argv) == 0
    md = (tmp_path / "study.md").read_text()
    study = json.loads((tmp_path / "study.json").read_text())
    assert study["presets"] == ["default", "intersim"] and study["scenarios"] == 2
    assert {v["claim"] for v in study["verdicts"]["default"]} == {"a", "b", "c", "d", "d+"}
    # cv and p4p-norelation are both physics-based: no claim compares them
    assert all(v["verdict"] == NOT_TESTED for vs in study["verdicts"].values() for v in vs)
    assert "(paper 17.29)" in md  # cv's minFDE in the paper, beside ours
    # The standing false-alarm rate (beyond the paper) stands beside recall, with no paper value.
    table_ii = md[md.index("## Table II: prediction, planner preset `default`"):md.index("## Table III: planning, planner preset `default`")]
    header = [h.strip() for h in table_ii.splitlines()[2].split("|")[1:-1]]
    column = header.index("standing false alarms")
    assert header[column - 1] == "recall top-6"
    cv_cells = [c.strip() for c in next(l for l in table_ii.splitlines() if l.startswith("| cv ")).split("|")[1:-1]]
    assert "(paper" in cv_cells[column - 1] and "(paper" not in cv_cells[column]
    assert sum(study["table_one"].values()) == 2
    for preset in ("default", "intersim"):
        assert len((tmp_path / preset / "results.jsonl").read_text().splitlines()) == 4
        assert (tmp_path / preset / "summary.md").is_file()
    capsys.readouterr()
    assert main(argv) == 0  # resumes: nothing runs again
    assert capsys.readouterr().err.count("4 already in") == 2
    assert main(["study", "--out", str(tmp_path / "x"), "--presets", "fast"]) == 2
    assert main(["study", "--out", str(tmp_path / "x"), "--planner-preset", "default"]) == 2
