"""The ``p4p-sumo`` command line.

Each subcommand lives in its own module with a ``register(subparsers)`` function that adds its
parser and sets ``func`` (``args -> exit code``). Errors that are the user's input
(``p4p_sumo.errors.InputError``) print as one line with a non-zero exit code; anything else is a
bug and keeps its traceback.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from p4p_sumo.errors import InputError
from p4p_sumo import __version__
from p4p_sumo.process.malloc_tuning import keep_freed_memory

# Modules that provide subcommands, in --help order. Each has register(subparsers).
_COMMAND_MODULES = (
    "p4p_sumo.commands.scenarios",
    "p4p_sumo.commands.convert",
    "p4p_sumo.commands.synth",
    "p4p_sumo.commands.run",
    "p4p_sumo.commands.bench",
    "p4p_sumo.commands.train",
    "p4p_sumo.commands.evaluate",
    "p4p_sumo.commands.conflicts",
    "p4p_sumo.commands.compare",
    "p4p_sumo.commands.study",
    "p4p_sumo.commands.render",
)


class OneLineParser(argparse.ArgumentParser):
    """An argument parser whose errors are one line (``p4p-sumo run: error: argument --seed: -1
    must be 0 or more``) and exit code 2, like every other input error; subcommand parsers
    inherit it."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {' '.join(message.split())} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(
        prog="p4p-sumo",
        description=(
            "Closed-loop SUMO co-simulation for testing motion predictors by the conflicts they "
            "reveal (P4P). Data: --data PATH, else $P4P_SUMO_DATA, else the bundled scenarios."
        ),
    )
    parser.add_argument("--version", action="version", version=f"p4p-sumo {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    import importlib

    for name in _COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:  # a real missing dependency, not a command still to come
                raise
            continue
        module.register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help, --version, or an option argparse refused (one line printed)
        return exc.code if isinstance(exc.code, int) else 2
    keep_freed_memory()
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    try:
        return int(args.func(args) or 0)
    except InputError as exc:
        print(f"p4p-sumo: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("p4p-sumo: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # `p4p-sumo scenarios --json | head`: the reader left, nothing to report
        _silence_stdout()
        return 0


def _silence_stdout() -> None:
    """Point stdout at /dev/null so the interpreter's final flush into the closed pipe does not
    print a second BrokenPipeError at exit."""
    import os

    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (OSError, ValueError):  # stdout replaced by something without a descriptor (tests)
        pass


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
