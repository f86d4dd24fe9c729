"""Two processes converting one scenario into one folder take turns (issue 17, "noticed": two
``run``s started together on an unconverted scenario raced in the cache conversion)."""

from __future__ import annotations

import threading
import time

from p4p_sumo.converters.convert import convert_scenario, network_files
from p4p_sumo.converters.scenario_index import default_cache_dir
from p4p_sumo.converters.womd_reader import decode_scenario

from p4p_sumo.process.file_lock import exclusive_file_lock, folder_lock_path
from p4p_sumo.synth.generate import generate_one


def _scenario():
    return decode_scenario(generate_one(11, 0).record)


def test_a_conversion_waits_while_another_holds_the_folder(tmp_path):
    scenario = _scenario()
    files = network_files(scenario.scenario_id, tmp_path)
    reports: list[dict] = []
    # flock locks belong to open file descriptions, so this lock also holds back a thread.
    with exclusive_file_lock(folder_lock_path(default_cache_dir() / "locks", files.folder)):
        worker = threading.Thread(target=lambda: reports.append(convert_scenario(scenario, tmp_path)))
        worker.start()
        time.sleep(1.5)
        assert not reports and not files.net.exists(), "converted while another process held the folder"
    worker.join(120)
    assert reports and not reports[0].get("skipped") and files.net.is_file()


def test_simultaneous_conversions_convert_once(tmp_path):
    scenario = _scenario()
    reports: list[dict] = []
    workers = [threading.Thread(target=lambda: reports.append(convert_scenario(scenario, tmp_path))) for _ in range(2)]
    for w in workers:
        w.start()
    for w in workers:
        w.join(120)
    assert len(reports) == 2
    assert sorted(bool(r.get("skipped")) for r in reports) == [False, True]
    # a different folder is a different lock: converting elsewhere does not wait for this one
    assert folder_lock_path(tmp_path, tmp_path / "a") != folder_lock_path(tmp_path, tmp_path / "b")
