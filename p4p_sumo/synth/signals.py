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
from p4p_sumo.synth.map_parts import SIGNAL, SignalTurn, SynthMap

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


def _movement_turns(synth_map: SynthMap) -> list[SignalTurn]:
    """The signal lanes of a one-intersection map: every movement's lane, phased by its arm."""
    arms = {arm.index: arm for arm in synth_map.arms}
    moves = sorted(synth_map.movements, key=lambda m: m.lane_id)
    if any(arms[m.from_arm].control != SIGNAL for m in moves):
        raise ValueError("a signalised map must signal every approach")
    return [SignalTurn(m.lane_id, arms[m.from_arm].axis, m.turn,
                       arms[m.from_arm].dedicated_left and m.turn == "left") for m in moves]


def make_programme(synth_map: SynthMap, rng: np.random.Generator) -> SignalProgramme | None:
    """The fixed-time programme of a signalised map (None for unsignalised maps).

    Planned per junction: each signalised junction (``SynthMap.signal_junctions``, or the
    one intersection of a map whose arms are signalised) gets its own phases and cycle
    position. Junctions of one map share the first junction's cycle length (a coordinated
    corridor, as real signals along one road are): each later junction's green times are
    scaled to it. Lanes are ordered by id in the programme.
    """
    if not synth_map.signalised:
        return None
    junctions = synth_map.signal_junctions or [_movement_turns(synth_map)]
    parts = []
    for k, turns in enumerate(junctions):
        cycle, offset = _junction_cycle(turns, rng, parts[0][2].shape[0] if parts else None)
        parts.append((turns, np.roll(cycle, -offset, axis=0) if k else cycle, cycle, offset))
    turns = [t for part in parts for t in part[0]]
    cycle = np.concatenate([part[1] for part in parts], axis=1)
    order = np.argsort([t.lane_id for t in turns], kind="stable")
    return SignalProgramme(lane_ids=np.array([turns[j].lane_id for j in order], dtype=np.int64),
                           arrow=np.array([turns[j].protected for j in order], dtype=bool), cycle=cycle[:, order],
                           offset_steps=parts[0][3])


def _junction_cycle(turns: list[SignalTurn], rng: np.random.Generator,
                    cycle_steps: int | None) -> tuple[np.ndarray, int]:
    """One junction's cycle ``(C, L)`` of link states for ``turns`` and its cycle position at
    simulation step 0; with ``cycle_steps`` the green times are scaled so that C equals it."""
    axis = np.array([t.axis for t in turns])
    is_left = np.array([t.turn == "left" for t in turns])
    protected = np.array([t.protected for t in turns], dtype=bool)
    phases: list[list] = []  # [steps, chars, is_green]

    def phase(seconds: float, chars: np.ndarray, green: bool = False) -> None:
        phases.append([_steps(seconds), chars, green])

    for ax in ("A", "B"):
        on = axis == ax
        red = np.full(len(turns), "r")
        if (protected & on).any():
            arrow_green = np.where(protected & on, "G", "r")
            phase(rng.uniform(6.0, 10.0), arrow_green, True)
            phase(YELLOW_S, np.where(protected & on, "y", "r"))
        green = np.where(on & ~protected, np.where(is_left, "g", "G"), "r")
        phase(rng.uniform(14.0, 26.0) if ax == "A" else rng.uniform(10.0, 18.0), green, True)
        phase(YELLOW_S, np.where(on & ~protected, "y", "r"))
        phase(ALL_RED_S, red)
    if cycle_steps is not None:
        fixed = sum(n for n, _, g in phases if not g)
        greens = [k for k, (_, _, g) in enumerate(phases) if g]
        total = sum(phases[k][0] for k in greens)
        scaled = [max(int(round(phases[k][0] * (cycle_steps - fixed) / total)), 1) for k in greens]
        scaled[-1] += cycle_steps - fixed - sum(scaled)
        for k, n in zip(greens, scaled):
            phases[k][0] = n
    cycle = np.concatenate([np.repeat(chars[None, :], n, axis=0) for n, chars, _ in phases])
    return cycle, int(rng.integers(0, cycle.shape[0]))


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
