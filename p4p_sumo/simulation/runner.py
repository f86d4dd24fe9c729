"""From a scenario id to a finished run: find the scenario, make sure its network exists
(converting on the fly), run the closed loop, write the outputs."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from xml.etree.ElementTree import ParseError
from xml.sax import SAXException

import numpy as np

from p4p_sumo.converters.convert import convert_scenario, ensure_converted, is_up_to_date, network_files, scenario_hash
from p4p_sumo.converters.sumo_network import NetworkFiles
from p4p_sumo.converters.dataset import NETWORKS_DIR, default_scenario_id, find_entry, load_scenario
from p4p_sumo.converters.scenario_index import default_cache_dir
from p4p_sumo.scenario import Scenario
from p4p_sumo.simulation import scene_cache
from p4p_sumo.simulation.closed_loop import run_closed_loop
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.records import RunOutput
from p4p_sumo.sumo.network_inputs import ScenarioNetwork
from p4p_sumo.sumo.world import SumoStartError, check_net_file


def prepare_network(scenario: Scenario) -> ScenarioNetwork:
    """The converted network of ``scenario``, converting it first when missing or stale.

    A network under ``networks/<id>/`` (the bundled set, or one converted there with
    ``p4p-sumo convert``) is used in place when it is a complete conversion of this very
    scenario by this converter version and its files parse. Otherwise it is named on stderr
    and left alone (never rewritten in the checkout), and the scenario is converted into the
    cache (``$P4P_SUMO_CACHE/networks``), where every other scenario goes too, so runs on your
    own WOMD data never write into the repository. A cached network that does not parse
    (a truncated ``.net.xml``) is rebuilt once; if it still does not, that is an InputError.
    """
    bundled = network_files(scenario.scenario_id, NETWORKS_DIR)
    unused = network_problem(bundled, scenario) if bundled.folder.is_dir() else None
    if bundled.folder.is_dir() and unused is None:
        return load_network(bundled)
    cache_dir = default_cache_dir() / "networks"
    files = ensure_converted(scenario, cache_dir)
    if network_problem(files, scenario) is not None:
        convert_scenario(scenario, cache_dir, force=True)
        problem = network_problem(files, scenario)
        if problem is not None:
            raise SumoStartError(f"{files.folder}: {problem}")
    if unused is not None:  # said once the scenario did convert (an error above says enough)
        print(f"p4p-sumo: note: {bundled.folder} is not used: {unused}; converted into {files.folder}", file=sys.stderr)
    return load_network(files)


#: What reading a damaged network folder raises (truncated XML or JSON, missing keys).
_DAMAGED = (SumoStartError, ValueError, KeyError, TypeError, OSError, ParseError, SAXException)


def network_problem(files: NetworkFiles, scenario: Scenario) -> str | None:
    """Why the folder cannot serve as this scenario's network (stale or unreadable), or None."""
    if not is_up_to_date(files, scenario_hash(scenario)):
        return "it does not match the scenario (report.json's input hash or converter version differs, or files are missing)"
    try:
        check_net_file(files.net)
        load_network(files)
    except _DAMAGED as exc:
        return f"its files do not load ({' '.join(str(exc).split())})"
    return None


def load_network(files: NetworkFiles) -> ScenarioNetwork:
    return ScenarioNetwork.from_files(files.net, files.rou, files.tls_json, files.lanes_json)


def prepare_scenario(data, scenario_id: str | None) -> tuple[Scenario, ScenarioNetwork]:
    """Decode the scenario (the default one when no id is given: ``default_scenario_id``) and
    load its network, converting it first when it is missing or stale."""
    if scenario_id is None:
        scenario_id = default_scenario_id(data)
    scenario = load_scenario(data, scenario_id)
    return scenario, prepare_network(scenario)


def prepare_scenario_kept(data, scenario_id: str) -> tuple[Scenario, ScenarioNetwork]:
    """``prepare_scenario`` in a long-lived process (a batch worker): the last scene's scenario
    and network are kept for its next run while the data paths and the network folder's files
    are unchanged (``scene_cache``)."""
    return scene_cache.prepared(list(data), scenario_id, _network_folder_files,
                                lambda: prepare_scenario(list(data), scenario_id))


def _network_folder_files(network: ScenarioNetwork) -> list[Path]:
    """Every file of the folder a network was loaded from (net, routes, signals, lanes, report)."""
    return sorted(Path(network.net_file).parent.iterdir())


def window_run_inputs(scenario: Scenario, network: ScenarioNetwork,
                      start_step: int | None) -> tuple[Scenario, ScenarioNetwork]:
    """The 91-step window of a record that a run starts from ``start_step`` sees, and its network
    on the same steps (docs/scenario.md, "Long records"). The one place a run is windowed: the
    loop, the predictors, the agents, the metrics and the replay floor all get these."""
    windowed = scenario.window(start_step)
    return windowed, network.window(windowed.record_window.first_step, windowed.num_steps)


def run_prepared(scenario: Scenario, network: ScenarioNetwork, options: RunOptions) -> RunOutput:
    """Run the record ``scenario`` (as read: any length, any current step) from
    ``options.start_step`` in closed loop; ``network`` is the record's converted network."""
    return run_closed_loop(*window_run_inputs(scenario, network, options.start_step), options)


def run_scenario_by_id(data, scenario_id: str | None, options: RunOptions) -> RunOutput:
    """Find, prepare and run one scenario; the result says where the scenario was read from."""
    scenario, network = prepare_scenario(data, scenario_id)
    output = run_prepared(scenario, network, options)
    entry = find_entry(data, scenario.scenario_id)  # cached: tells later readers where it came from
    output.result = output.result.with_data_source(entry.file, entry.offset)
    return output


def write_run_outputs(output: RunOutput, out_dir: Path) -> None:
    """Write what others load after the run:

    - ``result.json``: the run's JSON (as ``run --json`` prints it);
    - ``steps.jsonl``: one JSON object per step: the ego's state, its plan and nominal plan
      (0.1 s ahead, then every 0.5 s), whether and for whom it braked, the realised conflicts (``conflicts_with``)
      and the predicted ones (``predicted_conflicts``: samples, cross point, relation);
    - ``trajectories.npz``: the run's states (``states`` (A, T, 9) in the ``StateColumn``
      layout, ``valid``, ``track_ids``, ``object_types``, ``ego_id``, ``last_step``).
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "result.json").write_text(json.dumps(output.result.to_json(), indent=2) + "\n")
    with open(out_dir / "steps.jsonl", "w") as fh:
        for row in output.step_rows():
            fh.write(json.dumps(row) + "\n")
    np.savez_compressed(
        out_dir / "trajectories.npz",
        states=output.realised_states,
        valid=output.realised_valid,
        track_ids=output.track_ids,
        object_types=output.object_types,
        ego_id=np.int64(output.result.ego_id),
        last_step=np.int64(output.scenario_log.run.last_step),
    )
