"""The real WOMD sample (scenario 637f20cafde22ff8) meets the converter's targets and runs in sumo.

Skipped, with the reason, when ../shared/data/womd/motion_data_one_scenario.tfrecord is absent
(the ``womd_sample`` fixture of tests/conftest.py)."""

import json
import subprocess

import pytest
import sumolib

from p4p_sumo.converters.convert import convert_scenario, load_tls_mapping, network_files


@pytest.fixture(scope="module")
def converted(womd_sample, tmp_path_factory):
    out = tmp_path_factory.mktemp("networks")
    report = convert_scenario(womd_sample, out)
    return womd_sample, report, network_files(womd_sample.scenario_id, out)


def test_sample_meets_targets(converted):
    _, report, _ = converted
    assert report["path_error_max_m"] <= 0.05
    assert report["connectivity"] == 1.0
    assert report["conflict_coverage"] >= 0.99
    assert report["route_coverage"] >= 0.95
    # netconvert alone made 4 false foes here (162->172->190 and 170->172->190 against
    # 194.in->194->192 and 200->197->197.out) and missed one merge; converters/right_of_way.py
    # rewrites them from the WOMD conflicts.
    assert report["false_conflicts"] == 0
    assert report["conflict_coverage"] == 1.0
    assert len(report["right_of_way"]["removed_false_foes"]) == 4
    # The 2 s target is a benchmark's (benchmarks/bench_convert.py), not a timed unit test: on a
    # loaded 2-core machine this conversion took 2.5 s once; the report must carry the figure.
    assert report["seconds"] > 0.0
    for key in ("path_error_mean_m", "match_lateral_error_mean_m", "netconvert_warnings", "input_hash",
                "converter_version"):
        assert key in report


def test_sample_signals_map_every_controlled_lane(converted):
    scenario, _, files = converted
    mapping = load_tls_mapping(files)
    controlled = {int(x) for x in scenario.signals.lane_ids}
    mapped = {lane for entry in mapping.values() for lane in entry["lane_link_index"]}
    assert mapped == controlled
    net = sumolib.net.readNet(str(files.net))
    for tls_id, entry in mapping.items():
        n_links = len(net.getTLS(tls_id).getLinks())
        assert entry["num_links"] == n_links
        assert all(len(s) == n_links for s in entry["states_per_step"])


def test_sample_repairs_the_single_point_lane(converted):
    """Lane 529 is one point at the end of lane 544 (linked 544 -> 529, nothing after it, no
    signal): merged into 544, nothing to bridge, no longer dropped."""
    _, report, _ = converted
    assert report["repairs"]["merged_single_point_lanes"] == [
        {"lane": 529, "merged_into": 544, "bridged_links": [], "signal": None}]
    assert all(d["lane"] != 529 for d in report["repairs"]["dropped_lanes"])


def test_sample_runs_in_plain_sumo(converted):
    _, _, files = converted
    proc = subprocess.run([sumolib.checkBinary("sumo"), "-c", files.sumocfg.name], cwd=files.folder,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "Error" not in proc.stderr


def test_sample_report_on_disk_matches(converted):
    _, report, files = converted
    on_disk = json.loads(files.report.read_text())
    assert on_disk["path_error_max_m"] == report["path_error_max_m"]
