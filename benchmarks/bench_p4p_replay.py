"""A P4P predictor's own CPU time per step, replayed in one process (not a unit test).

    python benchmarks/bench_p4p_replay.py [--predictor p4p] [--data PATH] [--scenario ID] [--max-steps 40] [--passes 5]

Runs the closed loop once (``--predictor``: ``p4p`` by default, or ``p4p-norelation``,
``p4p-norelation-plus``, ``p4p-plus``; reactive agents) and keeps every observation the predictor
was given; then calls the predictor again on each of them ``--passes`` times and prints the CPU
ms per step of each pass and their minimum. The predictions of a replay are the run's own (the
predictor keeps no state between steps that changes its answers), so old and new code, whose
runs are byte-identical, replay the very same observations: on a loaded machine this compares
them far more steadily than whole-loop timings, whose other parts (SUMO, the agents) swing with
the load. Default scene: the busy generated uturn4 junction of ``bench_step_targets.py``.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import time

from p4p_sumo.cli import main as cli_main
from p4p_sumo.predictors import predictor_class


def recorded_observations(data: str, scenario: str, max_steps: int, predictor: str = "p4p") -> list:
    """``(predictor, observation)`` of every step of one ``p4p-sumo bench`` run of ``predictor``
    (the observations the loop gave the predictor itself, not those its parts pass on)."""
    seen = []
    cls = predictor_class(predictor)
    original = cls.__dict__.get("compute_predicted_trajectories")

    def recording(self, observation):
        if type(self) is cls:
            seen.append((self, observation))
        return cls_method(self, observation)

    cls_method = cls.compute_predicted_trajectories
    cls.compute_predicted_trajectories = recording
    try:
        with contextlib.redirect_stdout(io.StringIO()):
            cli_main(["bench", "--data", data, "--scenario", scenario, "--predictor", predictor,
                      "--max-steps", str(max_steps), "--clock", "cpu"])
    finally:
        if original is None:
            del cls.compute_predicted_trajectories
        else:
            cls.compute_predicted_trajectories = original
    return seen


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--predictor", default="p4p")
    parser.add_argument("--data", default="/tmp/speed2-busy")
    parser.add_argument("--scenario", default="ba7bfa2b63742653")
    parser.add_argument("--max-steps", type=int, default=40)
    parser.add_argument("--passes", type=int, default=5)
    args = parser.parse_args()
    steps = recorded_observations(args.data, args.scenario, args.max_steps, args.predictor)
    per_pass = []
    for _ in range(args.passes):
        tic = time.process_time()
        for predictor, observation in steps:
            predictor.compute_predicted_trajectories(observation)
        per_pass.append(1000.0 * (time.process_time() - tic) / len(steps))
    print(f"{args.scenario} {args.predictor} prediction, CPU ms/step over {len(steps)} steps, {args.passes} passes: "
          + " ".join(f"{ms:.2f}" for ms in per_pass) + f"; min {min(per_pass):.2f}")


if __name__ == "__main__":
    main()
