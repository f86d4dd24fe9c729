"""Options shared by several subcommands, so they read and behave the same everywhere."""

from __future__ import annotations

import argparse

from p4p_sumo.converters.dataset import DATA_ENV_VAR


def add_data_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--data",
        nargs="+",
        metavar="PATH",
        help=(
            "TFRecord files, directories or globs of WOMD Scenario records "
            f"(default: ${DATA_ENV_VAR}, else the bundled scenarios)"
        ),
    )


def add_json_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print machine-readable JSON on stdout")
