"""``p4p-sumo study``: the whole evaluation in one command. One ``compare`` batch per planner
preset (all seven predictors, several seeds, resumable, local pool or Ray), then the paper's
Tables I-III beside the paper's values, paired differences and a verdict per claim (a)-(d).

Outputs in ``--out DIR``: ``DIR/<preset>/`` (each preset's compare outputs: results.jsonl,
summary.md, ...), ``DIR/study.md`` and ``DIR/study.json``. See docs/compare.md, "The study".
"""

from __future__ import annotations

import argparse
import copy
import json
import sys
import time
from pathlib import Path

from p4p_sumo.errors import InputError

#: Every registered predictor but the oracle: the paper's five and the two start-up variants.
STUDY_PREDICTORS = "cv,tnt,densetnt,p4p-norelation,p4p,p4p-norelation-plus,p4p-plus"
STUDY_PRESETS = "default,intersim"
STUDY_SEEDS = 3


def register(subparsers) -> None:
    from p4p_sumo.commands.compare import add_batch_options
    from p4p_sumo.planner.config import PRESETS

    parser = subparsers.add_parser(
        "study",
        help="the whole evaluation: every predictor x planner preset x seed, Tables I-III and a verdict per claim",
        description="Runs one resumable compare batch per planner preset (DIR/<preset>/) and writes "
        "DIR/study.md and DIR/study.json: Table I (conflict categories of the scenarios), Tables II "
        "and III per preset with 95%% bootstrap intervals beside the paper's values, paired "
        "differences between predictors over the same scenarios, and a verdict per claim of the paper "
        "(holds, fails, or not separable at this n). Rerun the same command to resume.",
    )
    add_batch_options(parser, default_predictors=STUDY_PREDICTORS)
    parser.add_argument("--presets", default=STUDY_PRESETS, metavar="NAME,...",
                        help=f"planner presets, one batch each: {', '.join(sorted(PRESETS))} (default: {STUDY_PRESETS})")
    parser.set_defaults(func=run, seeds=STUDY_SEEDS, planner_preset=None)


def _presets(text: str) -> list[str]:
    from p4p_sumo.commands.compare import _split
    from p4p_sumo.planner.config import PRESETS

    presets = _split(text, "--presets")
    for name in presets:
        if name not in PRESETS:
            raise InputError(f"--presets: unknown planner preset {name!r} (known: {', '.join(sorted(PRESETS))})")
    return presets


def run(args: argparse.Namespace) -> int:
    from p4p_sumo.commands.compare import execute

    if args.planner_preset is not None:
        raise InputError("--planner-preset: the study runs every preset of --presets; give those instead")
    presets = _presets(args.presets)
    out_dir = Path(args.out)
    tic = time.perf_counter()
    outcomes = {}
    for preset in presets:
        batch_args = copy.copy(args)
        batch_args.planner_preset = preset
        batch_args.out = str(out_dir / preset)
        (out_dir / preset).mkdir(parents=True, exist_ok=True)
        print(f"study: planner preset {preset} -> {batch_args.out}", file=sys.stderr)
        outcomes[preset] = execute(batch_args)
        if outcomes[preset].interrupted:
            raise KeyboardInterrupt
    wall_s = time.perf_counter() - tic
    study = build_study(args, outcomes, wall_s)
    (out_dir / "study.json").write_text(json.dumps(study["json"], indent=1) + "\n")
    (out_dir / "study.md").write_text(study["markdown"])
    if args.json:
        json.dump(study["json"], sys.stdout)
        sys.stdout.write("\n")
    else:
        print(study["markdown"].split("## Table I")[0].rstrip())
        print(f"\nreports: {out_dir / 'study.md'}, {out_dir / 'study.json'}")
    return 0


def _table_one(scenario_ids: list[str], data) -> tuple[list[str], dict]:
    """Table I: the conflict categories of the study's scenarios beside the paper's shares."""
    from p4p_sumo.converters.dataset import index_entries
    from p4p_sumo.evaluation.conflict_categories import PAPER_SHARES_PCT, ConflictCategory, categorize_entries

    entries = {}
    for e in index_entries(data):
        entries.setdefault(e.scenario_id, e)
    categories = categorize_entries([entries[s] for s in scenario_ids if s in entries])
    counts = {c: sum(1 for s in categories if s.category == c) for c in ConflictCategory}
    n = max(len(categories), 1)
    lines = ["| category | scenarios | share | paper (WOMD validation) |", "|---|---|---|---|"]
    for c in ConflictCategory:
        lines.append(f"| {c.key} | {counts[c]} | {100 * counts[c] / n:.1f}% | {PAPER_SHARES_PCT['validation'][int(c)]:.2f}% |")
    return lines, {c.key: counts[c] for c in ConflictCategory}


def build_study(args: argparse.Namespace, outcomes: dict, wall_s: float) -> dict:
    """The study's markdown and JSON from each preset's batch outcome."""
    from p4p_sumo.report.study import claims_markdown, judge_claims, side_by_side_rows, verdicts_json
    from p4p_sumo.report.tables import COLUMNS, to_json

    first = next(iter(outcomes.values()))
    table_one, categories = _table_one(first.scenario_ids, args.data)
    verdicts = {preset: judge_claims(o.comparison, o.latest, args.bootstrap, args.bootstrap_seed, o.comparison.level)
                for preset, o in outcomes.items()}
    md = ["# Study: predictors x planner presets", ""]
    md.append(f"{len(first.scenario_ids)} scenarios x {len(first.predictors)} predictors x {len(first.seeds)} seeds x "
              f"{len(outcomes)} planner presets ({', '.join(outcomes)}); agents {args.agents}"
              f"{' (diverse)' if args.diverse else ''}; {wall_s:.0f} s for this invocation (runs already done are "
              f"not run again). Brackets: 95% bootstrap intervals over scenarios ({args.bootstrap} resamples, "
              f"seed {args.bootstrap_seed}). Paper values: WOMD validation, non-trivial conflicts; the paper's "
              "collision rate stands beside this project's at-fault collision rate.")
    md += ["", "## Verdicts", ""]
    md.append("A pair test holds when the whole 95% interval of the paired difference lies on the claimed side of 0, "
              "fails when it lies wholly on the other, and is not separable otherwise; a claim holds when all its "
              "pair tests hold and fails when any fails (p4p_sumo/report/study.py).")
    for preset, vs in verdicts.items():
        md += ["", f"### Planner preset `{preset}`", "", *claims_markdown(vs)]
    md += ["", "## Table I: conflict categories of the study's scenarios", "", *table_one]
    for preset, o in outcomes.items():
        for table, title in (("II", "Table II: prediction"), ("III", "Table III: planning")):
            metrics = [c.name for c in COLUMNS if c.table == table]
            labels = [c.label for c in COLUMNS if c.table == table]
            rows = side_by_side_rows(o.comparison, metrics)
            md += ["", f"## {title}, planner preset `{preset}`", "",
                   "| predictor | " + " | ".join(labels) + " |", "|---" * (len(labels) + 1) + "|"]
            md += ["| " + " | ".join(r) + " |" for r in rows]
        if o.comparison.excluded:
            md += ["", f"{len(o.comparison.excluded)} scenario(s) left out under `{preset}` (a failed or missing run): "
                   f"see {Path(args.out) / preset / 'summary.md'}."]
    payload = {
        "scenarios": len(first.scenario_ids), "predictors": first.predictors, "seeds": first.seeds,
        "presets": list(outcomes), "agents": args.agents, "diverse": bool(args.diverse), "wall_s": round(wall_s, 1),
        "table_one": categories,
        "verdicts": {preset: verdicts_json(vs) for preset, vs in verdicts.items()},
        "tables": {preset: to_json(o.comparison) for preset, o in outcomes.items()},
    }
    return {"markdown": "\n".join(md) + "\n", "json": payload}
