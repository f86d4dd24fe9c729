"""Fixed-time signal programmes for synthetic signalised intersections, and the mapping between
SUMO link states and WOMD lane states.

The programme is what the traffic simulation runs (each step its link states are set on SUMO's
traffic light); the WOMD states written to the record are read back from SUMO and mapped with
``womd_states``, so the record shows exactly the lights the simulated drivers obeyed.

Phases go by road *axis* (the two arms of one road): the axis's through and right movements get
``G``, its left turns ``g`` (permissive: they yield to oncoming traffic), then yellow and an
all-red clearance. On an arterial the left turns of the main road are protected instead: a
left-arrow phase of their own, and red during the through phase.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from p4p_sumo.scenario import STEP_S, SignalState
from p4p_sumo.synth.maps import SIGNAL, SynthMap

YELLOW_S = 3.0
ALL_RED_S = 1.5


@dataclass(frozen=True)
class SignalProgramme:
    """One cycle of link states for the signal-controlled intersection lanes.

    ``cycle[t, j]`` is the SUMO link state character (``G g y r``) of lane ``lane_ids[j]`` at
    step ``t`` of the cycle; ``arrow[j]`` marks lanes whose light is an arrow (protected turns).
    """

    lane_ids: np.ndarray  # (L,) int64, intersection lane ids
    arrow: np.ndarray  # (L,) bool
    cycle: np.ndarray  # (C, L) '<U1'
    offset_steps: int  # cycle position at simulation step 0

    def chars_at(self, step: int) -> np.ndarray:
        """Link state characters of every lane at simulation step ``step``."""
        return self.cycle[(step + self.offset_steps) % self.cycle.shape[0]]


def _steps(seconds: float) -> int:
    return int(round(seconds / STEP_S))


def make_programme(synth_map: SynthMap, rng: np.random.Generator) -> SignalProgramme | None:
    """The fixed-time programme of a signalised map (None for unsignalised maps)."""
    if not synth_map.signalised:
        return None
    arms = {arm.index: arm for arm in synth_map.arms}
    moves = sorted(synth_map.movements, key=lambda m: m.lane_id)
    lane_ids = np.array([m.lane_id for m in moves], dtype=np.int64)
    axis = np.array([arms[m.from_arm].axis for m in moves])
    is_left = np.array([m.turn == "left" for m in moves])
    protected = np.array([arms[m.from_arm].dedicated_left for m in moves]) & is_left
    if any(arms[m.from_arm].control != SIGNAL for m in moves):
        raise ValueError("a signalised map must signal every approach")

    phases: list[tuple[int, np.ndarray]] = []

    def phase(seconds: float, chars: np.ndarray) -> None:
        phases.append((_steps(seconds), chars))

    for ax in ("A", "B"):
        on = axis == ax
        red = np.full(len(moves), "r")
        if (protected & on).any():
            arrow_green = np.where(protected & on, "G", "r")
            phase(rng.uniform(6.0, 10.0), arrow_green)
            phase(YELLOW_S, np.where(protected & on, "y", "r"))
        green = np.where(on & ~protected, np.where(is_left, "g", "G"), "r")
        phase(rng.uniform(14.0, 26.0) if ax == "A" else rng.uniform(10.0, 18.0), green)
        phase(YELLOW_S, np.where(on & ~protected, "y", "r"))
        phase(ALL_RED_S, red)
    cycle = np.concatenate([np.repeat(chars[None, :], n, axis=0) for n, chars in phases])
    return SignalProgramme(lane_ids=lane_ids, arrow=protected, cycle=cycle,
                           offset_steps=int(rng.integers(0, cycle.shape[0])))


_CIRCULAR = {"G": SignalState.GO, "g": SignalState.GO, "y": SignalState.CAUTION, "Y": SignalState.CAUTION,
             "r": SignalState.STOP, "u": SignalState.STOP, "s": SignalState.STOP,
             "o": SignalState.FLASHING_CAUTION, "O": SignalState.UNKNOWN}
_ARROW = {"G": SignalState.ARROW_GO, "g": SignalState.ARROW_GO, "y": SignalState.ARROW_CAUTION,
          "Y": SignalState.ARROW_CAUTION, "r": SignalState.ARROW_STOP, "u": SignalState.ARROW_STOP,
          "s": SignalState.ARROW_STOP, "o": SignalState.FLASHING_CAUTION, "O": SignalState.UNKNOWN}


def womd_states(chars: np.ndarray, arrow: np.ndarray) -> np.ndarray:
    """SUMO link state characters ``(..., L)`` -> WOMD ``SignalState`` values (int8)."""
    circ = np.vectorize(lambda c: int(_CIRCULAR[c]), otypes=[np.int8])(chars)
    arr = np.vectorize(lambda c: int(_ARROW[c]), otypes=[np.int8])(chars)
    return np.where(arrow, arr, circ).astype(np.int8)
