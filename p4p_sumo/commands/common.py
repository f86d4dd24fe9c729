"""Options shared by several subcommands, so they read and behave the same everywhere."""

from __future__ import annotations

import argparse
import os
from pathlib import Path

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


# Numeric option types: argparse turns the ArgumentTypeError into one line and exit code 2
# (``cli.OneLineParser``), so a bad value never reaches the code that would trip over it.


def _number(kind, text: str):
    try:
        value = kind(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not {'an integer' if kind is int else 'a number'}") from None
    if kind is float and value != value or value in (float("inf"), float("-inf")):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value


def positive_int(text: str) -> int:
    """An integer >= 1 (counts: --max-steps, --seeds, --workers, --limit, --count ...)."""
    value = _number(int, text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"{value} must be at least 1")
    return value


def non_negative_int(text: str) -> int:
    """An integer >= 0 (seeds: numpy's generators take no negative seed)."""
    value = _number(int, text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"{value} must be 0 or more")
    return value


def positive_float(text: str) -> float:
    """A finite number > 0 (durations in seconds: --timeout, --predictor-timeout)."""
    value = _number(float, text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"{value:g} must be positive")
    return value


def probability(text: str) -> float:
    """A number in [0, 1]."""
    value = _number(float, text)
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"{value:g} must lie in [0, 1]")
    return value


def _first_existing(path: Path) -> Path:
    for candidate in (path, *path.parents):
        if candidate.exists():
            return candidate
    return Path(".")


def output_dir(text: str) -> Path:
    """A folder to write into (created later if missing): refused now, before any work, when it
    is a file, lies below a file, or cannot be written."""
    path = Path(text).expanduser()
    if path.exists() and not path.is_dir():
        raise argparse.ArgumentTypeError(f"{text}: is a file, not a folder")
    existing = _first_existing(path.absolute())
    if not existing.is_dir():
        raise argparse.ArgumentTypeError(f"{text}: {existing} is a file, not a folder")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise argparse.ArgumentTypeError(f"{text}: {existing} is not writable")
    return path


def output_file(text: str) -> Path:
    """A file to write: refused now when it is a folder or its folder cannot be made."""
    path = Path(text).expanduser()
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"{text}: is a folder, not a file")
    output_dir(str(path.parent) if str(path.parent) else ".")
    return path
