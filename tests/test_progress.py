"""Long commands report progress when stderr is not a terminal (CI logs, `| tee`): a plain line
at least every P4P_SUMO_PROGRESS_S seconds and one when a task that reported ends; a command
shorter than that prints nothing (its error, if any, stays the only line)."""

from __future__ import annotations

import re

from p4p_sumo.cli import main
from p4p_sumo.commands.progress import LogProgress, make_progress


def test_log_progress_prints_plain_lines_on_schedule(capsys):
    with LogProgress(interval_s=0.0) as progress:
        task = progress.add_task("runs", total=4, failed=0)
        progress.update(task, advance=1, failed=1)
        progress.advance(task, 2)
    lines = capsys.readouterr().err.splitlines()
    assert lines[0].startswith("p4p-sumo: runs 1/4 (25%), failed 1, ")
    assert lines[1].startswith("p4p-sumo: runs 3/4 (75%), failed 1, ")
    assert re.match(r"p4p-sumo: runs 3/4 \(75%\), failed 1, done, \d+ s$", lines[-1])
    with LogProgress(interval_s=3600.0) as quiet:  # over within the interval: silent
        quiet.advance(quiet.add_task("convert", total=2))
    assert capsys.readouterr().err == ""


def test_not_a_terminal_gets_the_log_version(capsys):
    assert isinstance(make_progress(), LogProgress)  # pytest's stderr is no terminal


def test_synth_reports_progress_into_a_log(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("P4P_SUMO_PROGRESS_S", "0")
    assert main(["synth", "--out", str(tmp_path), "--count", "2", "--seed", "4", "--kinds", "priority3",
                 "--workers", "1"]) == 0
    err = capsys.readouterr().err
    assert "p4p-sumo: synth 1/2 (50%)" in err and "p4p-sumo: synth 2/2 (100%), done" in err


def test_render_reports_its_runs_and_frames_into_a_log(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("P4P_SUMO_PROGRESS_S", "0")
    out = tmp_path / "run.gif"
    assert main(["render", "--scenario", "63eea32ffa1a8e1a", "--compare", "cv,log", "--max-steps", "3",
                 "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "p4p-sumo: render runs 1/2 (50%)" in err and "p4p-sumo: render runs 2/2 (100%), done" in err
    frames = int(re.search(r"render frames (\d+)/\1 \(100%\), done", err).group(1))
    assert frames >= 3 and out.stat().st_size > 0
