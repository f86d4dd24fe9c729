"""``p4p-sumo convert`` on the real sample: one scenario, --all, skip on re-run, bad ids."""

import json

from p4p_sumo.cli import main


def test_convert_one_scenario_json(womd_sample_path, tmp_path, capsys):
    rc = main(["convert", "--data", str(womd_sample_path), "--scenario", "637f20cafde22ff8",
               "--out", str(tmp_path), "--json"])
    assert rc == 0
    report = json.loads(capsys.readouterr().out)
    assert report["connectivity"] == 1.0 and report["skipped"] is False
    folder = tmp_path / "637f20cafde22ff8"
    for suffix in (".net.xml", ".rou.xml", ".sumocfg", ".nod.xml", ".edg.xml", ".con.xml", ".tll.xml"):
        assert (folder / f"637f20cafde22ff8{suffix}").exists()
    assert (folder / "report.json").exists()
    rc = main(["convert", "--data", str(womd_sample_path), "--scenario", "637f20cafde22ff8",
               "--out", str(tmp_path)])
    assert rc == 0
    assert "up to date (skipped)" in capsys.readouterr().out


def test_convert_all(womd_sample_path, tmp_path, capsys):
    rc = main(["convert", "--data", str(womd_sample_path), "--all", "--out", str(tmp_path), "--json"])
    assert rc == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["converted"] == 1 and summary["failed"] == 0
    assert json.loads((tmp_path / "convert_failures.json").read_text()) == []


def test_unknown_scenario_is_one_line_error(womd_sample_path, tmp_path, capsys):
    rc = main(["convert", "--data", str(womd_sample_path), "--scenario", "nope", "--out", str(tmp_path)])
    assert rc == 2
    err = capsys.readouterr().err
    assert err.startswith("p4p-sumo: error: unknown scenario id") and err.count("\n") == 1


def test_scenario_and_all_are_exclusive(capsys):
    assert main(["convert", "--scenario", "x", "--all"]) == 2
    err = capsys.readouterr().err
    assert "not allowed with argument" in err and err.count("\n") == 1
