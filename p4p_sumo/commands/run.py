"""``p4p-sumo run``: one closed-loop run of one scenario."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from p4p_sumo.errors import InputError
from p4p_sumo.commands.common import add_data_option, add_json_option, non_negative_int, output_dir, output_file, positive_float, positive_int, probability
from p4p_sumo.planner.config import PRESETS, PlannerConfig
from p4p_sumo.simulation.options import DEFAULT_RUN_OPTIONS, RunOptions


def add_run_options(parser: argparse.ArgumentParser) -> None:
    """Options of one run: ``run``, ``bench`` and ``render`` (``run_options_from_args`` reads
    them); the defaults are ``RunOptions``'."""
    defaults = DEFAULT_RUN_OPTIONS
    add_data_option(parser)
    parser.add_argument("--scenario", metavar="ID", help="scenario id (default: the bundled default, or the first scenario of --data)")
    parser.add_argument("--predictor", default=defaults.predictor,
                        help=f"{', '.join(PREDICTOR_NAMES)} (log: the logged future, an oracle), or "
                        f"package.module:ClassName (default: {defaults.predictor})")
    parser.add_argument("--ego", type=int, metavar="TRACK_ID", help="ego track id (default: a seeded choice, docs/planner.md \"Per run\")")
    parser.add_argument("--seed", type=non_negative_int, default=defaults.seed)
    add_shared_run_options(parser)


#: The built-in names, spelled here so that building the parser imports no predictor or policy
#: (``tests/test_cli_help.py`` checks them against the registries).
PREDICTOR_NAMES = ("cv", "p4p-norelation", "p4p", "p4p-norelation-plus", "p4p-plus", "tnt", "densetnt", "log")
AGENT_POLICY_NAMES = ("reactive", "sumo", "log")


def add_shared_run_options(parser: argparse.ArgumentParser) -> None:
    """Options every run of a command shares, one run (``run``) or many (``compare``)."""
    defaults = DEFAULT_RUN_OPTIONS
    parser.add_argument("--agents", default=defaults.agents,
                        help=f"agent policy: {', '.join(AGENT_POLICY_NAMES)} (default: {defaults.agents})")
    parser.add_argument("--diverse", action="store_true",
                        help="reactive agents take random feasible routes and Bezier joins (seeded), so seeds differ more")
    parser.add_argument("--planner-preset", default=defaults.planner_preset, choices=sorted(PRESETS))
    parser.add_argument("--planner-config", metavar="FILE", help="JSON object of planner constants overriding the preset")
    parser.add_argument("--planner-set", nargs="+", default=[], metavar="NAME=VALUE",
                        help="override planner constants, e.g. decel_mps2=1.0")
    parser.add_argument("--predictor-timeout", type=positive_float, metavar="S",
                        help="end the run when one predictor call takes longer than S seconds (default: no limit)")
    parser.add_argument("--start-step", type=non_negative_int, metavar="N",
                        help="the record step to start from (its current step) in a record longer than 91 steps "
                        "or with another current step: 10 steps of history before it, 80 of future after it "
                        "(default: the record's current_time_index when it has 10 steps of history before it, "
                        "else step 10; docs/scenario.md \"Long records\")")
    parser.add_argument("--max-steps", type=positive_int, metavar="N",
                        help="stop each run after N closed-loop steps (quick looks and tests; not the paper's setting)")
    parser.add_argument("--weights", metavar="FILE",
                        help="tnt / densetnt: model weights (default: the weights shipped in the package)")
    parser.add_argument("--relation-weights", metavar="FILE",
                        help="p4p: relation predictor weights (default: the weights shipped in the package)")
    parser.add_argument("--relation-threshold", type=probability, metavar="P",
                        help="p4p: an agent with P(yield) >= P is taken to yield (default 0.5; "
                        "higher = fewer agents assumed to yield = a more conservative ego)")


def run_options_from_args(args: argparse.Namespace, **overrides) -> RunOptions:
    """The ``RunOptions`` the command line asks for; ``overrides`` set fields the command
    decides itself (``fcd_file``)."""
    fields = dict(
        predictor=args.predictor, agents=args.agents, ego_track_id=args.ego,
        planner_preset=args.planner_preset, planner=planner_config_from_args(args), seed=args.seed,
        diverse=args.diverse, predictor_options=predictor_options_from_args(args), max_steps=args.max_steps,
        predictor_timeout_s=args.predictor_timeout, start_step=args.start_step,
    )
    fields.update(overrides)
    return RunOptions(**fields)


def predictor_options_from_args(args: argparse.Namespace) -> dict:
    """Keyword options for ``load_predictor`` (only those given on the command line)."""
    options = {"relation_weights": getattr(args, "relation_weights", None),
               "relation_threshold": getattr(args, "relation_threshold", None),
               "weights": getattr(args, "weights", None)}
    if options["relation_threshold"] is not None and not 0.0 <= options["relation_threshold"] <= 1.0:
        raise InputError(f"--relation-threshold {options['relation_threshold']}: must lie in [0, 1]")
    return {k: v for k, v in options.items() if v is not None}


def planner_config_from_args(args: argparse.Namespace) -> PlannerConfig:
    config = PlannerConfig.from_file(args.planner_config, args.planner_preset) if args.planner_config else PlannerConfig.from_preset(args.planner_preset)
    overrides = {}
    for item in args.planner_set:
        name, sep, value = item.partition("=")
        if not sep:
            raise InputError(f"--planner-set {item}: expected NAME=VALUE")
        if value.lower() in ("true", "false", "on", "off", "yes", "no"):
            overrides[name] = value.lower() in ("true", "on", "yes")
            continue
        try:
            overrides[name] = float(value)
        except ValueError:
            raise InputError(f"--planner-set {item}: {value!r} is not a number or true/false") from None
    if overrides:
        import dataclasses

        known = {f.name for f in dataclasses.fields(PlannerConfig)}
        bad = sorted(set(overrides) - known)
        if bad:
            raise InputError(f"--planner-set {bad[0]}: unknown planner constant (known: {', '.join(sorted(known))})")
        config = dataclasses.replace(config, **overrides)
        config.validate("--planner-set")
    return config


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "run",
        help="run one scenario in closed loop and print its metrics",
        description="Closed-loop run: the P4P planner drives the ego from the predictor's output, "
        "the agent policy moves every other agent, libsumo steps the world at 0.1 s.",
    )
    add_run_options(parser)
    add_json_option(parser)
    parser.add_argument("--out", type=output_dir, metavar="DIR", help="write result.json and the per-step log steps.jsonl here")
    parser.add_argument("--fcd", type=output_file, metavar="FILE", help="write SUMO's FCD trace of the run (every agent, every step)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from p4p_sumo.simulation.runner import run_scenario_by_id

    options = run_options_from_args(args, fcd_file=Path(args.fcd) if args.fcd else None)
    output = run_scenario_by_id(args.data, args.scenario, options)
    result = output.result.to_json()
    if args.out:
        from p4p_sumo.simulation.runner import write_run_outputs

        write_run_outputs(output, Path(args.out))
    if args.json:
        json.dump(result, sys.stdout)
        sys.stdout.write("\n")
    else:
        print(format_summary(result))
    return 0


def _fmt(value, spec=".2f", suffix=""):
    return "n/a" if value is None else f"{value:{spec}}{suffix}"


def format_summary(r: dict) -> str:
    kinds = ", ".join(r.get("collision_kinds") or [])
    outcome = (f"COLLISION ({kinds}) at step {r['collision_step']} with {r['collided_with']}" if r["collision"]
               else "no collision")
    oracle = " (oracle)" if r.get("predictor_is_oracle") else ""
    return (
        f"{r['scenario_id']} ego {r['ego_id']} predictor {r['predictor']}{oracle} agents {r['agents']} seed {r['seed']}: "
        f"{outcome}, progress {_fmt(r['progress_m'], '.1f', ' m')}{' (stuck)' if r['stuck'] else ''}, "
        f"{r['conflict_events']} conflict events, recall top-1 {_fmt(r['recall_top1'], '.1%')} "
        f"top-6 {_fmt(r['recall_top6'], '.1%')}, relation acc. {_fmt(r['relation_accuracy'], '.1%')}, "
        f"standing false alarms {_fmt(r.get('standing_false_alarm_rate'), '.1%')} of {r.get('standing_alarms', 0)}, "
        f"minADE {_fmt(r['min_ade_m'], '.2f', ' m')} minFDE {_fmt(r['min_fde_m'], '.2f', ' m')}, "
        f"{r['steps']} steps at {r['ms_per_step']['total']:.1f} ms/step"
    )
