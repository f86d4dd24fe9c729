"""benchmarks/bench_paired.py: old and new alternate (old first in odd rounds), and the table
gives the medians of each side and of the rounds' ratios."""

from __future__ import annotations

import importlib.util
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[1] / "benchmarks" / "bench_paired.py"


def _load():
    spec = importlib.util.spec_from_file_location("bench_paired", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_rounds_alternate_and_the_ratio_is_the_median_of_pairs(monkeypatch, capsys):
    module = _load()
    calls = []
    times = iter([10.0, 8.0, 9.0, 12.0, 20.0, 10.0])  # round 1 old, new; round 2 new, old; round 3 old, new

    def fake(old_checkout, args, predictor, max_steps):
        calls.append(("old" if old_checkout else "new", tuple(args), predictor, max_steps))
        return next(times)

    monkeypatch.setattr(module, "bench_ms_per_step", fake)
    assert module.main(["--old", "/old", "--rounds", "3", "--max-steps", "7", "--case", "busy|--scenario X|cv"]) == 0
    assert [c[0] for c in calls] == ["old", "new", "new", "old", "old", "new"]
    assert all(c[1:] == (("--scenario", "X"), "cv", 7) for c in calls)
    row = capsys.readouterr().out.strip().splitlines()[-1]
    # old 10, 12, 20 -> median 12; new 8, 9, 10 -> 9; ratios 0.8, 0.75, 0.5 -> 0.75 (0.50-0.80)
    assert row == "| busy | cv | 12.0 | 9.0 | 0.75 (0.50-0.80) |"
