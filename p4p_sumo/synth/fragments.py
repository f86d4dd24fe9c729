"""Track fragmentation, as WOMD's perception produces it: a track ends and the same car comes
back under a new id, a step or two later, its box shifted a little.

Why generate it: a fragment's new track appears *on* the car's last position, so a closed loop
that places every new track into SUMO as it appears meets boxes that overlap their old selves
and whatever stands next to them (issue 15: "data" collisions, deferred placements). The
generator's own tracks never broke, so the tool was never tested against this.
"""

from __future__ import annotations

import numpy as np

from p4p_sumo.scenario import ObjectType, StateColumn

#: Each part keeps at least this many valid steps.
MIN_PART_STEPS = 8
#: Steps with neither id between the two parts (0: the new id starts the step after the old ends).
GAP_STEPS = (0, 2)
#: Standard deviation of the new track's position offset (m): a re-detected box.
SHIFT_SIGMA_M = 0.15
MIN_MOVED_M = 2.0


def fragment_tracks(states: np.ndarray, valid: np.ndarray, types: np.ndarray, protected: set[int],
                    share: float, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[tuple[int, int]]]:
    """Split a share of the moving vehicle tracks (rows of ``states`` ``(N, T, STATE_DIM)``, not
    those in ``protected``) into two: the old row keeps the steps before the break, a new row
    (appended) holds the rest. Returns the new arrays and ``(old row, new row)`` per split."""
    if share <= 0.0:
        return states, valid, types, []
    xy = np.where(valid[..., None], states[..., [StateColumn.X, StateColumn.Y]], np.nan)
    moved = np.nan_to_num(np.hypot(*(np.nanmax(xy, axis=1) - np.nanmin(xy, axis=1)).T)) if len(xy) else np.zeros(0)
    new_states, new_valid, new_types, splits = [], [], [], []
    states, valid = states.copy(), valid.copy()
    for row in range(len(types)):
        if row in protected or types[row] != ObjectType.VEHICLE or moved[row] < MIN_MOVED_M:
            continue
        steps = np.flatnonzero(valid[row])
        if len(steps) < 2 * MIN_PART_STEPS + GAP_STEPS[1] or rng.random() >= share:
            continue
        cut = int(steps[int(rng.integers(MIN_PART_STEPS, len(steps) - MIN_PART_STEPS - GAP_STEPS[1] + 1))])
        gap = int(rng.integers(GAP_STEPS[0], GAP_STEPS[1] + 1))
        shift = rng.normal(0.0, SHIFT_SIGMA_M, size=2)
        part = states[row].copy()
        part_valid = valid[row].copy()
        part_valid[: cut + gap] = False
        part[:, StateColumn.X] += shift[0]
        part[:, StateColumn.Y] += shift[1]
        part[~part_valid] = np.nan
        valid[row, cut:] = False
        states[row, cut:] = np.nan
        new_states.append(part)
        new_valid.append(part_valid)
        new_types.append(types[row])
        splits.append((row, len(types) + len(new_types) - 1))
    if not splits:
        return states, valid, types, []
    return (np.concatenate([states, np.stack(new_states)]), np.concatenate([valid, np.stack(new_valid)]),
            np.concatenate([types, np.array(new_types, dtype=types.dtype)]), splits)
