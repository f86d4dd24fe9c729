"""How far the shipped TNT / DenseTNT networks' own arithmetic leaves issue 19's 30 ms/step target.

    python benchmarks/bench_learned_floor.py [--scene NAME=DATA:SCENARIO_ID ...]
        [--predictors tnt,densetnt] [--max-steps 40] [--json]

Why: a step of a learned predictor is the network's arithmetic (matrix products, LayerNorm,
ReLU, softmax: what the weights' sizes and the number of agents and candidates fix), the work
around it (building the agents' scenes and candidates, copies, indexing, decoding, Python), and
the rest of the loop (SUMO, the planner, the reactive agents, the step record). Only the second
and third can be made cheaper with the same results; the first is the floor of the model as
shipped. This benchmark measures it, so a target below it is known to need a smaller model
(fewer candidates, a narrower or shallower network: new weights, new results), not more
speed-ups.

Each (scene, predictor): one closed-loop run timed by process CPU time (``bench --clock cpu``'s
split), then the same run under ``torch.profiler``, whose dense-arithmetic ops (``DENSE_OPS``)
give the arithmetic's milliseconds a step; the floor is those plus the rest of the step (all but
the prediction). The profiler's op times are wall clock, so run it on a quiet machine (on a
loaded one they grow by the load, and the floor with them); its bookkeeping around each op
inflates the profiled run's prediction (printed in ``--json``), not the ops. Scenes as
``bench_step_targets.py`` (the generated busy uturn4, 97 valid agents a step, and the WOMD
sample when ``../shared`` holds it).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_step_targets import TARGET_MS_PER_STEP, parse_scenes, scene_parser  # noqa: E402

#: The network's arithmetic: the ops whose work the weights' sizes and the inputs' counts fix.
#: Left out, so the floor is if anything low (about a millisecond a step on the busy scene): the
#: subgraph's max-pools (``aten::amax``) and the elementwise adds and multiplies of split layers
#: and masks, which the same ops also serve elsewhere.
DENSE_OPS = ("aten::addmm", "aten::mm", "aten::bmm", "aten::native_layer_norm", "aten::clamp_min_",
             "aten::clamp_min", "aten::relu_", "aten::relu", "aten::_softmax")
OTHER_PARTS = ("sumo", "plan", "agents")


def measure(data: str, scenario_id: str, predictor: str, max_steps: int) -> dict:
    from torch.profiler import ProfilerActivity, profile

    from p4p_sumo.cli import build_parser
    from p4p_sumo.commands.run import run_options_from_args
    from p4p_sumo.simulation.closed_loop import set_step_clock
    from p4p_sumo.simulation.runner import prepare_scenario, run_prepared

    args = build_parser().parse_args(["bench", "--data", data, "--scenario", scenario_id, "--predictor", predictor,
                                      "--max-steps", str(max_steps)])
    scenario, network = prepare_scenario(args.data, args.scenario)
    options = run_options_from_args(args)
    previous = set_step_clock("cpu")
    try:
        cpu = run_prepared(scenario, network, options).result
        with profile(activities=[ProfilerActivity.CPU]) as prof:
            profiled = run_prepared(scenario, network, options).result
    finally:
        set_step_clock(previous)
    dense_us = sum(e.self_cpu_time_total for e in prof.key_averages() if e.key in DENSE_OPS)
    m = cpu.ms_per_step
    dense_ms = min(dense_us / 1000.0 / profiled.steps, m["predict"])
    rest = m["total"] - m["predict"]
    return {"scenario_id": scenario_id, "predictor": predictor, "steps": cpu.steps, "ms_per_step": m,
            "profiled_predict_ms_per_step": profiled.ms_per_step["predict"],
            "dense_share_of_predict": round(dense_ms / m["predict"], 3), "dense_ms_per_step": round(dense_ms, 2),
            "rest_of_step_ms": round(rest, 2), "floor_ms_per_step": round(dense_ms + rest, 2)}


def main(argv: list[str] | None = None) -> int:
    parser = scene_parser(__doc__, "tnt,densetnt")
    args = parser.parse_args(argv)
    rows = []
    for name, data, scenario_id in parse_scenes(args.scene):
        for predictor in args.predictors.split(","):
            rows.append({"scene": name, **measure(data, scenario_id, predictor, args.max_steps)})
    if args.json:
        print(json.dumps(rows))
        return 0
    print("| scene | predictor | CPU ms/step | predict | of it the network's arithmetic | rest of the step "
          "(sumo, plan, agents, record) | floor: arithmetic + rest | target |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        m = r["ms_per_step"]
        target = TARGET_MS_PER_STEP.get(r["predictor"])
        print(f"| {r['scene']} | {r['predictor']} | {m['total']:.1f} | {m['predict']:.1f} | {r['dense_ms_per_step']:.1f} "
              f"({100 * r['dense_share_of_predict']:.0f}%) | {r['rest_of_step_ms']:.1f} | {r['floor_ms_per_step']:.1f} | "
              f"{'-' if target is None else f'<= {target:g}'} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
