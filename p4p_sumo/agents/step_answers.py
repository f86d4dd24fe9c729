"""Answers of the reactive agents' pure pair tests, kept from one step to the next (issue 19).

Why: in a queue the agents stand still, and their plans (a stop where they are, the nominal
plan of the one behind) come out bit for bit the same step after step. On busy bundled scenes
60-65% of the "nominal plan against a stop plan" tests (``ReactivePolicy._test_against_stop``)
and 35-60% of the "is it on my path ahead" tests (``ReactivePolicy._ahead_on_path``) had the
very inputs of a test the step before, and 65% of the stop plans (``ReactivePolicy._stop_plan``)
those of a plan made the step before. These are pure functions of their inputs (the two box
trajectories, the heights under them on a map with two road levels, and the run's road levels;
the path, speed, heading and stop point), so their answers are taken from the step before where
the inputs' bytes are the same: the same answer, to the bit, for none of the work.

Only the answers of this step and the last are kept: a few dozen small entries.
"""

from __future__ import annotations

from typing import Hashable

import numpy as np


def input_bytes(*arrays: np.ndarray | None) -> tuple[tuple | None, ...]:
    """A key of the exact bits (with dtypes and shapes) of a test's input arrays (None stays None)."""
    return tuple(None if a is None else (np.asarray(a).dtype.str, np.shape(a), np.ascontiguousarray(a).tobytes())
                 for a in arrays)


class StepAnswers:
    """One pure test's answers by the bytes of its inputs, for this step and the one before."""

    def __init__(self):
        self._now: dict[Hashable, object] = {}
        self._before: dict[Hashable, object] = {}

    def next_step(self) -> None:
        """A new step: the answers of this one become the last step's; older ones are dropped."""
        self._before, self._now = self._now, {}

    def get(self, key: Hashable):
        """The answer for ``key`` made this step or the last (kept for the next one), else None."""
        answer = self._now.get(key)
        if answer is None:
            answer = self._before.get(key)
            if answer is not None:
                self._now[key] = answer
        return answer

    def put(self, key: Hashable, answer) -> None:
        """Keep ``answer`` (not None) for ``key`` this step and the next."""
        self._now[key] = answer

    def __len__(self) -> int:
        return len(self._now)
