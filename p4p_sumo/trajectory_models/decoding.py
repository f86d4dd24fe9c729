"""From scored candidates to the 6 ranked samples a predictor returns.

* ``select_by_nms`` (TNT): trajectories sorted by score; greedily keep the best one whose end
  point is further than ``distance_m`` from every kept end point; if fewer than 6 survive, the
  best suppressed ones fill up (so there are always 6, still in score order).
* ``select_goal_set`` (DenseTNT): the goal set that maximises the expected hit rate under the
  dense goal distribution, i.e. the probability mass within ``hit_radius_m`` (the 2 m miss
  threshold) of at least one chosen goal. That objective is monotone submodular, so greedy
  selection is within (1 - 1/e) of the optimum; its marginal gains are non-increasing, which
  gives the ranking and the sample probabilities for free. DenseTNT (Gu et al. 2021) optimises
  the same kind of objective offline to teach a goal-set predictor; here it runs online, which
  is cheap at a few hundred goals.
* ``samples_in_world``: agent-frame positions -> ``TrajColumn`` samples (x, y, heading, speed)
  in the world frame, heading and speed from the position differences.

All selection runs batched over agents in torch.
"""

from __future__ import annotations

import numpy as np
import torch

from p4p_sumo.scenario import STEP_S, normalize_near_range_angles
from p4p_sumo.trajectory import NUM_SAMPLES, TRAJ_DIM, TrajColumn

#: DenseTNT picks its goal set among this many most likely goals (of a few hundred).
GOAL_SET_CHOICES = 64
#: ... and covers the probability mass of this many most likely goals.
GOAL_SET_SUPPORT = 128
#: Below this speed (m/s) a sample's heading is carried over instead of taken from its motion.
MIN_HEADING_SPEED_MPS = 0.5


def select_by_nms(end_xy_m: torch.Tensor, scores: torch.Tensor, distance_m: float,
                  k: int = NUM_SAMPLES) -> torch.Tensor:
    """``(N, T, 2)`` end points, ``(N, T)`` scores (``-inf`` = absent) -> ``(N, k)`` indices into T."""
    n, t = scores.shape
    order = torch.argsort(scores, dim=1, descending=True, stable=True)  # (N, T)
    ends = torch.gather(end_xy_m, 1, order[..., None].expand(n, t, 2))
    distance = torch.cdist(ends, ends).cpu().numpy()
    close = distance <= distance.dtype.type(distance_m)  # (N, T, T); compared in float32, as torch does
    # The greedy pass is pure logic on small boolean arrays: numpy, where each of its 32 x 4
    # operations costs a microsecond instead of torch's several (the same decisions).
    # An agent that has its k keeps taking in the loop (no ``count < k`` test): what it takes
    # after its k-th comes after it in score order, so its first k kept ones do not change.
    suppressed = ~torch.isfinite(torch.gather(scores, 1, order)).cpu().numpy()
    kept = np.zeros((t, n), dtype=bool)  # target-major: a step writes one contiguous row
    count = np.zeros(n, dtype=np.int64)
    for j in range(t):  # T is small (the top targets); agents stay batched
        take = ~suppressed[:, j]
        kept[j] = take
        count += take
        if j >= k - 1 and count.min() >= k:  # every agent has its k: the rest cannot change it
            break
        suppressed |= close[:, j] & take[:, None]
    # Rank: the first k kept ones (in score order), then the rest in score order.
    chosen = np.argsort(~kept.T, axis=1, kind="stable")[:, :k]
    return torch.gather(order, 1, torch.from_numpy(chosen).to(order.device))


def select_goal_set(goals_xy_m: torch.Tensor, probs: torch.Tensor, hit_radius_m: float,
                    k: int = NUM_SAMPLES, choices: int = GOAL_SET_CHOICES,
                    support: int = GOAL_SET_SUPPORT) -> tuple[torch.Tensor, torch.Tensor]:
    """Greedy expected-hit-rate goal set: ``(N, M, 2)`` goals, ``(N, M)`` probabilities (0 on
    padding) -> ``(N, k)`` goal indices and ``(N, k)`` their marginal hit mass (non-increasing).

    Goals are chosen among the ``choices`` most likely ones, and the mass they cover is that of
    the ``support`` most likely goals (the tail of a few hundred dense goals adds little mass,
    and the greedy loop's cost is ``choices x support`` per agent and step).
    """
    n, m = probs.shape
    g, t = min(choices, m), min(support, m)
    sup_p, sup = probs.topk(t, dim=1)  # (N, T), sorted: the first G are the choices
    sup_xy = torch.gather(goals_xy_m, 1, sup[..., None].expand(n, t, 2))
    # cover[n, j, i]: choice i covers support goal j. Laid out (T, G) so that the mass each
    # choice would newly cover is a row vector times a matrix, which is 6x faster on CPU than
    # the matrix times a column vector of the (G, T) layout (same numbers).
    distance = torch.cdist(sup_xy, sup_xy[:, :g]).cpu().numpy()
    cover_np = (distance <= distance.dtype.type(hit_radius_m)).astype(distance.dtype)  # (N, T, G)
    cover = torch.from_numpy(cover_np)
    # The products stay torch's (their sums set the gains' bits); the comparisons and the
    # bookkeeping between the products are numpy on small arrays, where each operation costs
    # a microsecond or a few and torch's take several to tens (a float comparison with a bool
    # result was 5x slower in torch). The same arithmetic: the comparison in the distances'
    # float32, 1 - cover is exact, a product is one rounding either way.
    # Per step: one product into a kept output, the chosen column's goals uncovered in place, and
    # the indices and clamped gains read out once after the loop (the same values, 6 steps'
    # worth of small numpy calls fewer).
    remaining_np = sup_p.cpu().numpy().copy()  # (N, T) mass not yet covered
    remaining = torch.from_numpy(remaining_np)[:, None, :]  # (N, 1, T), sharing remaining_np's memory
    closed = ~(remaining_np[:, :g] > 0)
    rows = np.arange(n)
    best = np.empty((n, k), dtype=np.int64)  # positions among the choices
    gains = np.empty((n, k), dtype=remaining_np.dtype)
    gain_out = torch.empty((n, 1, g), dtype=remaining.dtype)
    gain = gain_out.numpy()[:, 0]  # (N, G): mass newly covered, a view of the product's output
    for step in range(k):
        torch.bmm(remaining, cover, out=gain_out)
        np.copyto(gain, -1.0, where=closed)
        best[:, step] = pick = gain.argmax(axis=1)  # the first of equal gains, as torch's argmax
        gains[:, step] = gain[rows, pick]
        remaining_np *= 1.0 - cover_np[rows, :, pick]
        closed[rows, pick] = True  # never twice, even when nothing is left to cover
    np.maximum(gains, 0.0, out=gains)
    chosen = np.take_along_axis(sup.cpu().numpy(), best, axis=1)
    return torch.from_numpy(chosen).to(probs.device), torch.from_numpy(gains).to(probs.device)


def ranked_probabilities(weights: np.ndarray) -> np.ndarray:
    """``(N, K)`` non-negative, non-increasing weights -> rows summing to 1 (uniform if all 0)."""
    w = np.maximum(np.asarray(weights, dtype=np.float64), 0.0) + 1e-9
    w = np.minimum.accumulate(w, axis=1)  # guard the ranking against round-off
    return w / w.sum(axis=1, keepdims=True)


def samples_in_world(local_xy_m: np.ndarray, origin_xy: np.ndarray, heading_rad: np.ndarray) -> np.ndarray:
    """``(N, K, H, 2)`` agent-frame positions -> ``(N, K, H, TRAJ_DIM)`` world samples.

    Heading is the direction of motion between steps (from the current position for the first),
    carried over while slower than ``MIN_HEADING_SPEED_MPS``; speed is step length / 0.1 s.
    """
    n, k, h, _ = local_xy_m.shape
    # ``features.to_world_frame`` written out on (N, K, H) arrays (this runs every step), the
    # sums in place in the same order: (c x + s y) + origin.
    a = np.pi / 2.0 - np.asarray(heading_rad, dtype=np.float64)
    c, s = np.cos(a)[:, None, None], np.sin(a)[:, None, None]
    ox, oy = origin_xy[:, 0, None, None], origin_xy[:, 1, None, None]
    lx, ly = local_xy_m[..., 0], local_xy_m[..., 1]
    wx = c * lx
    wx += s * ly
    wx += ox
    wy = c * ly
    wy -= s * lx
    wy += oy
    # np.diff with the current position prepended, without the concatenation.
    dx, dy = np.empty_like(wx), np.empty_like(wy)
    np.subtract(wx[..., :1], ox, out=dx[..., :1])
    np.subtract(wx[..., 1:], wx[..., :-1], out=dx[..., 1:])
    np.subtract(wy[..., :1], oy, out=dy[..., :1])
    np.subtract(wy[..., 1:], wy[..., :-1], out=dy[..., 1:])
    speed = np.hypot(dx, dy)
    speed /= STEP_S
    moving = speed >= MIN_HEADING_SPEED_MPS
    # Carry the last moving heading forward (the current heading before the first move): each
    # sample's heading options are its current heading, then each step's motion heading,
    # and a step picks the one of its last moving step (0 before any), by one flat ``take``
    # (a third of the time of the take_along_axis and two wheres it replaces; the same values).
    heading_options = np.empty((n, k, h + 1))
    heading_options[..., 0] = np.asarray(heading_rad, dtype=np.float64)[:, None]
    np.arctan2(dy, dx, out=heading_options[..., 1:])
    pick = moving * np.arange(1, h + 1)  # (N, K, H) int
    np.maximum.accumulate(pick, axis=2, out=pick)
    pick += np.arange(0, n * k * (h + 1), h + 1).reshape(n, k, 1)  # into the flattened options
    heading = heading_options.reshape(-1).take(pick)
    out = np.empty((n, k, h, TRAJ_DIM))
    out[..., TrajColumn.X], out[..., TrajColumn.Y] = wx, wy
    out[..., TrajColumn.HEADING] = normalize_near_range_angles(heading)
    out[..., TrajColumn.SPEED] = speed
    return out
