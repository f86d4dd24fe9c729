"""``p4p-sumo conflicts``: the paper's Table I (scenario conflict categories) for the data.

Rules in ``p4p_sumo/evaluation/conflict_categories.py``; ``compare --conflicts CATEGORY`` selects with the
same (cached) categories.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from p4p_sumo.errors import InputError
from p4p_sumo.commands.common import add_data_option, add_json_option


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "conflicts",
        help="Table I: scenarios by conflict category (none, blocking, traffic light, non-trivial)",
        description="Categorise every scenario by the conflict of its two objects of interest (or of "
        "the ego and every other agent) on the logged trajectories: no conflict, trivial blocking, "
        "trivial traffic light, non-trivial (paper Table I). Categories are cached per record.",
    )
    add_data_option(parser)
    add_json_option(parser)
    parser.add_argument("--write-list", metavar="FILE",
                        help='write {"category": [scenario ids]} as JSON to FILE')
    parser.add_argument("--details", action="store_true", help="--json: add each scenario's crossing pairs")
    parser.set_defaults(func=run)


def format_table(table) -> str:
    from p4p_sumo.evaluation.conflict_categories import PAPER_SHARES_PCT, ConflictCategory

    lines = [f"Table I: scenario conflict categories, {table.total} scenario(s)",
             f"{'category':<24} {'count':>6} {'share':>7}   paper train / val."]
    for category in ConflictCategory:
        key = category.key
        train = PAPER_SHARES_PCT["training"][category]
        val = PAPER_SHARES_PCT["validation"][category]
        lines.append(f"{category.label:<24} {table.counts[key]:>6} {100 * table.share(key):>6.1f}%   "
                     f"{train:5.2f}% / {val:5.2f}%")
    lines.append("")
    for category in ConflictCategory:
        ids = table.scenario_ids[category.key]
        lines.append(f"{category.key} ({len(ids)}): {' '.join(ids) if ids else '-'}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    from p4p_sumo.converters.dataset import index_entries
    from p4p_sumo.evaluation.conflict_categories import categorize_entries, category_table

    entries = index_entries(args.data)
    categories = categorize_entries(entries)
    table = category_table(categories)
    if args.write_list:
        path = Path(args.write_list)
        try:
            path.write_text(json.dumps(table.scenario_ids, indent=1) + "\n")
        except OSError as exc:
            raise InputError(f"--write-list {path}: {exc.strerror}") from None
    if args.json:
        out = table.to_json()
        if args.details:
            out["per_scenario"] = [c.to_json() for c in categories]
        json.dump(out, sys.stdout)
        sys.stdout.write("\n")
    else:
        print(format_table(table))
    return 0
