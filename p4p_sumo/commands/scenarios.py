"""``p4p-sumo scenarios``: list the scenarios under the data paths (through the cached index)."""

from __future__ import annotations

import argparse
import json
import sys

from p4p_sumo.converters.dataset import DataError, resolve_data_paths
from p4p_sumo.converters.scenario_index import ScenarioIndex
from p4p_sumo.commands.common import add_data_option, add_json_option


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "scenarios",
        help="list scenarios (id, file, offset, tracks, lanes, signals, objects of interest)",
        description="List every scenario under the data paths. The id -> (file, offset) index "
        "is cached on disk and refreshed when a file's size or modification time changes.",
    )
    add_data_option(parser)
    add_json_option(parser)
    parser.add_argument(
        "--skip-bad",
        action="store_true",
        help="skip corrupt or truncated records (each is reported on stderr) instead of stopping",
    )
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    files = resolve_data_paths(args.data)
    index = ScenarioIndex()
    for problem in index.refresh(files, skip_bad=args.skip_bad):
        print(f"p4p-sumo: skipped: {problem}", file=sys.stderr)
    entries = index.entries(files, refresh=False)
    if not entries:
        raise DataError(f"--data {' '.join(map(str, files))}: the data holds no scenarios")
    if args.json:
        json.dump([e.to_json() for e in entries], sys.stdout)
        sys.stdout.write("\n")
        return 0
    print(f"{'scenario_id':<18} {'tracks':>6} {'lanes':>5} {'signals':>7}  objects_of_interest  file:offset")
    for e in entries:
        ooi = ",".join(map(str, e.objects_of_interest)) or "-"
        print(
            f"{e.scenario_id:<18} {e.num_tracks:>6} {e.num_lanes:>5} "
            f"{'yes' if e.has_signals else 'no':>7}  {ooi:<19}  {e.file}:{e.offset}"
        )
    print(f"{len(entries)} scenario(s) in {len(files)} file(s)")
    return 0
