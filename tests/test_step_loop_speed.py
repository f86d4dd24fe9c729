"""The step loop's speed-ups (issue 19: a 100-agent step) give the answers of the code they
replace, to the bit: the same-time overlap test against a brute-force one (no broad phase, no
skipped intervals), its trajectory bounding boxes against the per-step circles, the one-box path
test against the any-time test, box building and the nominal speed profile against the numpy
code they were, the reactive agents' batched log-follower test against the per-agent test, and
their answers kept from the step before and parties left unasked against asking everyone."""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo import geometry
from p4p_sumo.agents import reactive
from p4p_sumo.agents.reactive import ReactivePolicy
from p4p_sumo.geometry import (
    boxes_overlap, box_meets_path, rows_that_may_meet, swept_boxes_overlap, trajectories_overlap_any_time,
    trajectories_overlap_same_time,
)
from p4p_sumo.kinematics import AccelerationLimits, Path, nominal_profile
from p4p_sumo.scenario import STEP_S
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_scenario, run_prepared
from p4p_sumo.trajectory import TrajColumn, trajectory_boxes


def _crowd(rng: np.random.Generator, num: int, steps: int = 30, sizes_change: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """``num`` box trajectories crossing a 30 m square (many meet, some stand still, some touch
    at a step, some only between steps), a few steps invalid or NaN."""
    start = rng.uniform(-15, 15, (num, 1, 2))
    velocity = rng.uniform(-3.0, 3.0, (num, 1, 2)) * (rng.random((num, 1, 1)) < 0.8)
    xy = start + velocity * np.arange(steps)[None, :, None]
    heading = np.broadcast_to(np.arctan2(velocity[..., 1], velocity[..., 0]), (num, steps))
    size = np.broadcast_to(rng.uniform(1, 5, (num, 1, 2)), (num, steps, 2)).copy()
    if sizes_change:
        size[::3, steps // 2:] += 0.5
    boxes = np.concatenate([xy, heading[..., None], size], axis=-1)
    boxes[rng.random((num, steps)) < 0.03] = np.nan
    return boxes, rng.random((num, steps)) > 0.1


def _same_time_brute_force(plan: np.ndarray, boxes: np.ndarray, valid: np.ndarray):
    """Every step and every interval of every pair through the exact tests, nothing skipped."""
    both = valid & np.isfinite(plan).all(-1) & np.isfinite(boxes).all(-1)
    a = np.broadcast_to(plan, boxes.shape)
    hits = both & boxes_overlap(a, boxes)
    iv = both[:, :-1] & both[:, 1:]
    hits[:, :-1] |= iv & swept_boxes_overlap(a[:, :-1], a[:, 1:], boxes[:, :-1], boxes[:, 1:])
    overlap = hits.any(-1)
    return overlap, np.where(overlap, np.argmax(hits, -1), -1)


@pytest.mark.parametrize("sizes_change", [False, True])
def test_same_time_overlap_matches_brute_force(sizes_change):
    rng = np.random.default_rng(11)
    boxes, valid = _crowd(rng, 80, sizes_change=sizes_change)
    plans = _crowd(rng, 6)[0]
    for plan in plans:
        got = trajectories_overlap_same_time(plan, boxes, valid_b=valid)
        want_overlap, want_first = _same_time_brute_force(plan, boxes, valid)
        assert want_overlap.any() and not want_overlap.all()  # the case tests something
        np.testing.assert_array_equal(got.overlap, want_overlap)
        np.testing.assert_array_equal(got.first_step, want_first)
    # Several plans at once (the reactive agents' batch): row by row the same answers.
    batch = trajectories_overlap_same_time(plans[:, None], boxes, valid_b=valid)
    for i, plan in enumerate(plans):
        one = trajectories_overlap_same_time(plan, boxes, valid_b=valid)
        np.testing.assert_array_equal(batch.overlap[i], one.overlap)
        np.testing.assert_array_equal(batch.first_step[i], one.first_step)


def test_rows_far_from_the_plan_hold_no_overlap():
    """The planner's broad phase by agents: 30 agents x 6 samples, tested only where their
    samples come near the plan, give the answers of the test on all of them."""
    rng = np.random.default_rng(9)
    samples = np.stack([_crowd(rng, 6)[0] for _ in range(30)])  # (30, 6, T, 5), one size per sample
    samples[..., 3:] = rng.uniform(1, 5, (30, 1, 1, 2))  # one box size per agent
    samples[..., :2] *= 0.3  # slower (a 10 m square)
    samples[..., :2] += rng.uniform(-40, 40, (30, 1, 1, 2))  # agents spread over a 90 m square
    samples[4, 2, 7, :2] = np.nan  # a NaN centre: skipped
    samples[5, :, :, 0] = np.nan  # no centre known: the row counts as near
    radius = geometry._half_diagonal_m(samples[:, 0, 0])
    plans = _crowd(rng, 5)[0]
    plans[..., :2] *= 0.3
    for plan in plans:
        near = rows_that_may_meet(plan, samples[..., 0], samples[..., 1], radius)
        whole = trajectories_overlap_same_time(plan, samples)
        part = trajectories_overlap_same_time(plan, samples[near])
        assert whole.overlap.any() and 0 < near.sum() < near.size and near[5]
        assert not whole.overlap[~near].any()
        np.testing.assert_array_equal(part.overlap, whole.overlap[near])
        np.testing.assert_array_equal(part.first_step, whole.first_step[near])


@pytest.mark.parametrize("sizes_change", [False, True])
def test_trajectory_bounding_boxes_match_the_step_circles(sizes_change, monkeypatch):
    monkeypatch.setattr(geometry, "_AABB_BY_EXTREMES_MIN_STEPS", 0)  # the shortcut on a small crowd too
    rng = np.random.default_rng(4)
    boxes, valid = _crowd(rng, 40, sizes_change=sizes_change)
    valid[3] = False  # no valid step: an empty box
    valid = valid & np.isfinite(boxes).all(-1)
    radius = geometry._half_diagonal_m(boxes)
    radius[5] = np.nan  # a size never known, on a row with no valid step
    valid[5] = False
    for v in (valid, np.ones_like(valid) & np.isfinite(boxes).all(-1)):
        got = geometry._trajectory_aabb(boxes, v, radius)
        want = geometry._trajectory_aabb_per_step(boxes, v, radius)
        np.testing.assert_array_equal(got, want)
    assert np.isinf(geometry._trajectory_aabb(boxes, valid, radius)[[3, 5]]).all()


def test_one_box_on_a_path_matches_the_any_time_test():
    rng = np.random.default_rng(8)
    paths, _ = _crowd(rng, 12, steps=80)
    others, _ = _crowd(rng, 40, steps=1)
    answers = []
    for path in paths:
        for box in others[:, 0]:
            want = bool(trajectories_overlap_any_time(path, box[None, None]).overlap[0])
            assert box_meets_path(path, box) == want
            answers.append(want)
    assert any(answers) and not all(answers)


def test_trajectory_boxes_are_the_stacked_columns():
    rng = np.random.default_rng(2)
    traj = rng.normal(size=(7, 3, 80, 4))
    traj[0, 0, 5] = np.nan
    lengths, widths = rng.uniform(1, 5, (7, 1)), rng.uniform(1, 2, (7, 1))
    want = np.stack([traj[..., TrajColumn.X], traj[..., TrajColumn.Y], traj[..., TrajColumn.HEADING],
                     np.broadcast_to(lengths[..., None], traj.shape[:-1]),
                     np.broadcast_to(widths[..., None], traj.shape[:-1])], axis=-1)
    np.testing.assert_array_equal(trajectory_boxes(traj, lengths, widths), want)
    np.testing.assert_array_equal(trajectory_boxes(traj[0, 0], 4.5, 1.8)[:, 3:], np.tile([4.5, 1.8], (80, 1)))


def _nominal_profile_numpy(speed_mps, path, limits, steps=80):
    """The profile loop as it was, with numpy's sqrt and the products formed every step."""
    import bisect

    s, v = np.empty(steps), np.empty(steps)
    cur_s, cur_v = 0.0, max(float(speed_mps), 0.0)
    vertex_s, lane_limits = path.s_m.tolist(), path.speed_limit_mps.tolist()
    for k in range(steps):
        limit = lane_limits[max(bisect.bisect_right(vertex_s, cur_s) - 1, 0)]
        target = min(limit, np.sqrt(2.0 * limits.decel_mps2 * max(path.length_m - cur_s, 0.0)))
        if cur_v < target:
            cur_v = min(target, cur_v + limits.accel_mps2 * STEP_S)
        else:
            cur_v = max(target, cur_v - limits.decel_mps2 * STEP_S)
        cur_s = min(cur_s + cur_v * STEP_S, path.length_m)
        s[k], v[k] = cur_s, cur_v
    return s, v


def test_nominal_profile_matches_the_numpy_loop():
    rng = np.random.default_rng(6)
    limits = AccelerationLimits(1.5, 3.0, 8.0, 2.0)
    for _ in range(300):
        points = np.cumsum(rng.uniform(0, rng.choice([0.5, 5.0, 30.0]), (int(rng.integers(2, 30)), 2)), axis=0)
        path = Path.from_points(points, rng.choice([5.0, 8.33, 13.4, 20.0], len(points)))
        speed = float(rng.choice([0.0, rng.uniform(0, 25)]))
        for got, want in zip(nominal_profile(speed, path, limits), _nominal_profile_numpy(speed, path, limits)):
            np.testing.assert_array_equal(got, want)


def test_path_queries_match_the_per_call_numpy_code():
    """``Path``'s segment geometry made once per path (headings, projections) and its filled
    arrays (``xy_at``, ``sub_path``) give the bits of the per-call code they replaced."""
    rng = np.random.default_rng(8)
    for _ in range(200):
        n = int(rng.integers(2, 40))
        points = np.cumsum(rng.uniform(-3.0, 6.0, (n, 2)), axis=0)
        path = Path.from_points(points, rng.choice([5.0, 13.4], n))
        pts, s_m = path.points, path.s_m
        s = rng.uniform(-1.0, path.length_m + 1.0, 80)
        k = np.minimum(np.maximum(np.searchsorted(s_m, s, side="right") - 1, 0), len(pts) - 2)
        d = pts[k + 1] - pts[k]
        np.testing.assert_array_equal(path.heading_at(s), np.arctan2(d[..., 1], d[..., 0]))
        clipped = np.clip(s, 0.0, path.length_m)
        np.testing.assert_array_equal(path.xy_at(s), np.stack([np.interp(clipped, s_m, pts[:, 0]),
                                                                np.interp(clipped, s_m, pts[:, 1])], axis=-1))
        start = float(rng.uniform(0.0, path.length_m))
        k0 = int(np.searchsorted(s_m, start, side="right"))
        want = Path.from_points(np.vstack([path.xy_at(np.array(start)), pts[k0:]]),
                                np.concatenate([[path.speed_limit_at(np.array(start))], path.speed_limit_mps[k0:]]))
        got = path.sub_path(start)
        for field in ("points", "s_m", "speed_limit_mps"):
            np.testing.assert_array_equal(getattr(got, field), getattr(want, field))
        xy = pts[int(rng.integers(n))] + rng.normal(0.0, 2.0, 2)
        a, b = pts[:-1], pts[1:]
        ab = b - a
        denom = np.maximum((ab * ab).sum(axis=1), 1e-12)
        t = np.clip(((xy - a) * ab).sum(axis=1) / denom, 0.0, 1.0)
        dist = np.hypot(*(a + t[:, None] * ab - xy).T)
        j = int(np.argmin(dist))
        assert path.project(xy) == (float(s_m[j] + t[j] * np.sqrt(denom[j])), float(dist[j]))
        for _ in range(5):  # a window, as RouteProgress asks (some beyond the path, some empty)
            lo = float(rng.uniform(-2.0, path.length_m + 1.0))
            hi = max(lo + float(rng.choice([0.0, rng.uniform(0.0, 6.0)])), lo)
            lo_c = min(lo, path.length_m)
            hi_c = max(hi, lo_c)
            seg_len = np.sqrt(denom)
            inside = (s_m[1:] >= lo_c) & (s_m[:-1] <= hi_c)
            tw = np.minimum(np.maximum(t, (lo_c - s_m[:-1]) / seg_len), (hi_c - s_m[:-1]) / seg_len)
            tw = np.minimum(np.maximum(tw, 0.0), 1.0)
            dw = np.where(inside, np.hypot(*(a + tw[:, None] * ab - xy).T), np.inf)
            j = int(np.argmin(dw))
            assert path.project(xy, lo, hi) == (float(s_m[j] + tw[j] * np.sqrt(denom[j])), float(dw[j]))


def test_the_policy_prepares_the_futures_of_the_log_followers_only(monkeypatch):
    """A busy bundled scene: the futures made, boxed and prepared each step are those of the log
    followers present with a valid step ahead in their logs, exactly (the tests' answers for the
    others are "no overlap" or dropped), and each is the log's future of that agent as boxes."""
    views = []
    plain_observe = ReactivePolicy._observe

    def keep(self, agent_input, *args):
        view = plain_observe(self, agent_input, *args)
        views.append((self, view, self._log_followers_of(view.present)))  # who follows its log then
        return view

    monkeypatch.setattr(ReactivePolicy, "_observe", keep)
    scenario, network = prepare_scenario(None, "344b8c549f39d0b2")
    run_prepared(scenario, network, RunOptions(predictor="cv", agents="reactive", max_steps=12))
    tracks = scenario.tracks
    fewer = 0
    for policy, view, followers in views:
        ahead = np.zeros(tracks.num_tracks, dtype=bool)
        ahead[:] = [tracks.valid[a, view.step:view.step + 80].any() for a in range(tracks.num_tracks)]
        want = np.flatnonzero(followers & ahead)
        np.testing.assert_array_equal(view.future_rows, want)
        assert (view.future_index[want] == np.arange(want.size)).all() and (view.future_index >= 0).sum() == want.size
        everyone = policy.logs.after(view.step - 1, np.nan_to_num(view.now))
        np.testing.assert_array_equal(view.future_boxes.boxes,
                                      trajectory_boxes(everyone[want], policy.lengths[want], policy.widths[want]))
        held_back = ~view.future_valid[:, -1]
        assert held_back.any()  # some logs end within the horizon: their boxes hold the last state
        assert view.future_boxes.boxes.shape[0] == want.size
        fewer += want.size < tracks.num_tracks
    assert len(views) >= 10 and fewer == len(views)


@pytest.mark.parametrize("scene, runs, steps", [
    ("344b8c549f39d0b2", (False, True), 20),  # flat: stops that pull agents in; routes into log followers
    ("81feac7c119c82b1", (False,), 16),  # two road levels: the 2-D hits again with heights, in the batch too
])
def test_batched_log_follower_test_matches_the_per_agent_test(monkeypatch, scene, runs, steps):
    """Busy bundled scenes (106 tracks flat; 163 on a map with two road levels, agents
    re-planned over many steps): each batched answer (the ego's plan against everyone's futures
    and nominal plans against the log followers in one batch; nominal plans against the ego and
    each other; stop plans, for who they pull in), cut to the followers or parties of the agent's
    turn, is the per-agent test's (on two levels ``overlap_at_one_level`` one plan at a time)."""
    checked = []
    plain = ReactivePolicy._log_follower_stop_points

    def both_ways(self, a, nominal, s_plan, view, follower_hits=None):
        got = plain(self, a, nominal, s_plan, view, follower_hits)
        if follower_hits is not None:
            want = plain(self, a, nominal, s_plan, view, None)
            assert got[0] == want[0]
            np.testing.assert_array_equal(got[1], want[1])
            checked.append(bool(got[1].any()))
        return got

    pulled = []
    plain_pulled_in = ReactivePolicy._pulled_in

    def pulled_both_ways(self, a, plan, view, queued, followers_hit=None):
        got = plain_pulled_in(self, a, plan, view, queued, followers_hit)
        if followers_hit is not None:
            assert got == plain_pulled_in(self, a, plan, view, queued, None)
            pulled.append(len(got))
        return got

    parties_known = []
    plain_parties = ReactivePolicy._party_collisions

    def parties_both_ways(self, a, nominal, parties, view, known):
        got = plain_parties(self, a, nominal, parties, view, known)
        if known is not None:
            want = plain_parties(self, a, nominal, parties, view, None)
            np.testing.assert_array_equal(got.overlap, want.overlap)
            np.testing.assert_array_equal(got.first_step, want.first_step)
            parties_known.append(bool(got.overlap.any()))
        return got

    ego_known = []
    plain_ego = ReactivePolicy._newly_overlapping_the_ego

    def ego_both_ways(self, view, ego_hit=None):
        got = plain_ego(self, view, ego_hit)
        if ego_hit is not None:
            assert got == plain_ego(self, view, None)
            ego_known.append(len(got))
        return got

    stops_tested = []
    plain_stop = ReactivePolicy._test_against_stop

    def count_stop_tests(self, b, stop_plan, later, nominals, party_hits, view):
        stops_tested.append(len(later))
        return plain_stop(self, b, stop_plan, later, nominals, party_hits, view)

    taken_out = []  # on two levels: the batched 2-D hits the heights take out
    plain_levels = reactive.same_time_hits_at_one_level

    def count_taken_out(levels, hit, *args, **kwargs):
        got = plain_levels(levels, hit, *args, **kwargs)
        taken_out.append(int(hit.overlap.sum() - got.overlap.sum()))
        return got

    monkeypatch.setattr(reactive, "same_time_hits_at_one_level", count_taken_out)
    monkeypatch.setattr(ReactivePolicy, "_test_against_stop", count_stop_tests)
    monkeypatch.setattr(ReactivePolicy, "_newly_overlapping_the_ego", ego_both_ways)
    monkeypatch.setattr(ReactivePolicy, "_party_collisions", parties_both_ways)
    monkeypatch.setattr(ReactivePolicy, "_log_follower_stop_points", both_ways)
    monkeypatch.setattr(ReactivePolicy, "_pulled_in", pulled_both_ways)
    scenario, network = prepare_scenario(None, scene)
    for diverse in runs:
        run_prepared(scenario, network, RunOptions(predictor="cv", agents="reactive", diverse=diverse,
                                                   max_steps=steps))
    assert len(ego_known) == steps * len(runs) and any(ego_known)  # the ego's test in the batch, every step
    assert len(checked) >= 10 and len(pulled) >= 10 and len(parties_known) >= 10
    if scene == "81feac7c119c82b1":
        # Most 2-D hits there are cars on the other level (157 of 235 in 16 steps): the batch's
        # answers with heights are what the per-agent tests say, none of them a follower hit.
        assert sum(taken_out) >= 50 and any(parties_known)
        return
    assert not taken_out  # a flat map has no heights to take hits out
    assert any(checked) and any(pulled) and any(parties_known)
    assert any(stops_tested)  # later agents' answers against a stop plan came from its batch


def test_agents_ask_only_the_parties_that_may_stop_them_nearest(monkeypatch):
    """A busy bundled scene (queues of agents stopping for one another): an agent asks a party
    it collides with whether it yields only while that party's stop point may be the nearest one
    (the only one its plan uses), and its nearest stop point is the one of asking every party
    in order (the agent parties' answers have no memory; the ego is always asked, first)."""
    ego_answers: dict[tuple[int, int], bool] = {}
    asked = []
    plain_yields = ReactivePolicy._yields

    def keep_answers(self, a, plan_a, b, *args, **kwargs):
        got = plain_yields(self, a, plan_a, b, *args, **kwargs)
        asked.append(b)
        if b == self.context.ego_index:
            ego_answers[a, args[-1]] = got  # step: the last argument
        return got

    compared = []
    plain = ReactivePolicy._yield_stop_points

    def against_asking_all(self, a, nominal, s_plan, view, planned, party_hits=None, other_points=()):
        before = len(asked)
        got = plain(self, a, nominal, s_plan, view, planned, party_hits, other_points)
        parties = [(self.context.ego_index, view.ego_plan), *planned.items()]
        collide = self._party_collisions(a, nominal, parties, view, party_hits)
        everyone = []
        for j in np.flatnonzero(collide.overlap):
            b, plan_b = parties[j]
            if j == 0:
                yields = ego_answers.pop((a, view.step))
            else:
                yields = plain_yields(self, a, nominal, b, plan_b, view.now, view.history, view.history_valid,
                                      view.road_z_m, view.signals, view.step)
            if yields:
                everyone.append(float(s_plan[int(collide.first_step[j]) + 1]) - reactive.YIELD_MARGIN_M)
        assert bool(got + list(other_points)) == bool(everyone + list(other_points))
        if everyone or other_points:
            assert min(got + list(other_points)) == min(everyone + list(other_points))
            compared.append(int(collide.overlap.sum()) - (len(asked) - before))  # parties not asked
        return got

    monkeypatch.setattr(ReactivePolicy, "_yields", keep_answers)
    monkeypatch.setattr(ReactivePolicy, "_yield_stop_points", against_asking_all)
    scenario, network = prepare_scenario(None, "344b8c549f39d0b2")
    run_prepared(scenario, network, RunOptions(predictor="cv", agents="reactive", max_steps=20))
    assert len(compared) >= 50 and sum(compared) >= 50  # many agents stopped; many parties left unasked


def test_step_answers_live_for_their_step_and_the_next():
    """An answer is found in its step and the next (and kept on by being found), then dropped;
    keys are the exact bytes and shapes of the inputs."""
    from p4p_sumo.agents.step_answers import StepAnswers, input_bytes

    plan = np.arange(10.0).reshape(2, 5)
    answers = StepAnswers()
    answers.put(input_bytes(plan), False)
    assert answers.get(input_bytes(plan.copy())) is False  # the same bits: found
    assert answers.get(input_bytes(plan.reshape(5, 2))) is None  # other shape
    assert answers.get(input_bytes(np.nextafter(plan, np.inf))) is None  # one bit off
    answers.next_step()
    answers.put(input_bytes(plan + 1), True)
    answers.next_step()
    assert answers.get(input_bytes(plan)) is None  # two steps old: gone
    assert answers.get(input_bytes(plan + 1)) is True  # last step's: found, kept for the next
    answers.next_step()
    assert answers.get(input_bytes(plan + 1)) is True and len(answers) == 1


def test_batch_tests_the_nominal_plans_only_against_the_parties_before_them(monkeypatch):
    """A busy bundled scene (344b8c549f39d0b2, about 20 agents re-planned at once): among the
    plans of the batch (the ego's, then the nominal plans in planning order) only a nominal plan
    against the ego's and those before it is tested (an agent's parties are the ego and the
    agents planned before it): each plan against itself, the ego's against the others and each
    against a later one are left out, half the pairs. Every answer an agent takes from the batch
    is its party's and the test's (``test_batched_log_follower_test_matches_the_per_agent_test``
    checks them against the per-agent test too)."""
    in_batch = []
    left_out = []  # per batch: (plans, the pairs among them left out)
    plain_test = reactive.trajectories_overlap_same_time

    def looked_at(traj_a, traj_b, *args, skip_pairs=None, **kwargs):
        got = plain_test(traj_a, traj_b, *args, skip_pairs=skip_pairs, **kwargs)
        if in_batch and skip_pairs is not None:
            n = np.shape(traj_a)[0]
            among = np.asarray(skip_pairs)[:, -n:]
            left_out.append((n, among.copy()))
            assert not np.asarray(skip_pairs)[:, :-n].any()  # every future tested
            full = plain_test(traj_a, traj_b, *args, **kwargs)  # nothing left out
            tested = ~np.asarray(skip_pairs)
            np.testing.assert_array_equal(got.overlap[tested], full.overlap[tested])
            np.testing.assert_array_equal(got.first_step[tested], full.first_step[tested])
        return got

    plain_batch = ReactivePolicy._batched_tests
    taken = []

    def batch(self, nominals, view):
        in_batch.append(1)
        try:
            ego_hit, follower_hits, party_hits = plain_batch(self, nominals, view)
        finally:
            in_batch.pop()
        order = list(nominals)
        for i, a in enumerate(order):
            assert list(party_hits[a]) == [self.context.ego_index, *order[:i]]  # its parties, in order
            taken.append(sum(hit for _, hit, _ in party_hits[a].values()))
        return ego_hit, follower_hits, party_hits

    monkeypatch.setattr(reactive, "trajectories_overlap_same_time", looked_at)
    monkeypatch.setattr(ReactivePolicy, "_batched_tests", batch)
    scenario, network = prepare_scenario(None, "344b8c549f39d0b2")
    run_prepared(scenario, network, RunOptions(predictor="cv", agents="reactive", max_steps=12))
    assert len(left_out) >= 5 and max(n for n, _ in left_out) >= 10 and sum(taken) > 0
    for n, among in left_out:
        np.testing.assert_array_equal(among, ~np.tri(n, k=-1, dtype=bool))  # tested: below the diagonal


def test_plans_that_hit_no_log_follower_do_not_look_for_the_followers(monkeypatch):
    """344b8c549f39d0b2: almost no plan tested against the log followers in a batch hits one
    (3 of 1551 in 80 steps); for those the stop points before followers and who is pulled in are
    found without making the followers of the turn (``_log_followers``: a copy and two fancy
    assignments per call, twice per agent), and where a plan does hit one the answers are those
    of cutting to the followers first (``test_batched_log_follower_test_matches_the_per_agent_test``)."""
    looked_up = []
    plain_followers = ReactivePolicy._log_followers

    def counting(self, view, also_not=()):
        looked_up.append(1)
        return plain_followers(self, view, also_not)

    calls = []  # (method, whether its given hits hit anyone, how many times it made the followers)

    def watched(name, plain, hits_of):
        def method(self, *args):
            before = len(looked_up)
            got = plain(self, *args)
            given = hits_of(args)
            if given is not None:
                calls.append((name, bool(given.any()), len(looked_up) - before))
            return got
        return method

    stop_points = ReactivePolicy._log_follower_stop_points
    pulled_in = ReactivePolicy._pulled_in
    monkeypatch.setattr(ReactivePolicy, "_log_followers", counting)
    monkeypatch.setattr(ReactivePolicy, "_log_follower_stop_points", watched(
        "stop points", stop_points, lambda args: None if len(args) < 5 or args[4] is None else args[4].overlap))
    monkeypatch.setattr(ReactivePolicy, "_pulled_in", watched(
        "pulled in", pulled_in, lambda args: args[4] if len(args) >= 5 else None))
    scenario, network = prepare_scenario(None, "344b8c549f39d0b2")
    run_prepared(scenario, network, RunOptions(predictor="cv", agents="reactive", max_steps=12))
    for name in ("stop points", "pulled in"):
        missed = [made for method, hit, made in calls if method == name and not hit]
        assert len(missed) >= 50 and not any(missed)  # many plans hit no follower: none made them


def test_answers_kept_from_the_step_before_are_the_tests_answers(monkeypatch):
    """A bundled scene with standing queues (fe76ff5624923259): the stop-plan tests, the "on
    my path ahead" tests and the stop plans whose inputs are bit for bit the step before's take
    that step's answers (many of them do), and every answer is the one the test itself gives."""
    from p4p_sumo.kinematics import stop_profile, trajectory_along
    from p4p_sumo.agents.step_answers import StepAnswers
    from p4p_sumo.scenario import StateColumn

    taken = []
    plain_get = StepAnswers.get

    def counting_get(self, key):
        got = plain_get(self, key)
        taken.append(got is not None)
        return got

    stop_pairs = []
    plain_stop = ReactivePolicy._test_against_stop

    def stop_against_the_test(self, b, stop_plan, later, nominals, party_hits, view):
        plain_stop(self, b, stop_plan, later, nominals, party_hits, view)
        movers = np.stack([self._boxes(a, nominals[a]) for a in later])
        want = trajectories_overlap_same_time(movers[:, None], self._boxes(b, stop_plan)[None], swept=True)
        assert [party_hits[a][b][1:] for a in later] == list(zip(want.overlap[:, 0].tolist(),
                                                                 want.first_step[:, 0].tolist()))
        stop_pairs.append(bool(want.overlap.any()))

    on_path = []
    plain_path = ReactivePolicy._ahead_on_path

    def path_against_the_test(self, mover, mover_plan, other, other_state, road_z_m=None):
        got = plain_path(self, mover, mover_plan, other, other_state, road_z_m)
        box = np.array([other_state[StateColumn.X], other_state[StateColumn.Y], other_state[StateColumn.HEADING],
                        self.lengths[other], self.widths[other]])
        assert got == box_meets_path(self._boxes(mover, mover_plan), box)
        on_path.append(got)
        return got

    stop_plans = []
    plain_stop_plan = ReactivePolicy._stop_plan

    def stop_plan_made_again(self, pts, now, stop_point_m):
        got = plain_stop_plan(self, pts, now, stop_point_m)
        speed = float(np.hypot(now[StateColumn.VX], now[StateColumn.VY]))
        s, v, _ = stop_profile(speed, stop_point_m, reactive.AGENT_PLANNER.acceleration_limits, brake_as_needed=True)
        want = trajectory_along(Path.from_points(pts, 0.0), s, v, wrap_heading=False,
                                heading_on_point_rad=now[StateColumn.HEADING])
        assert got.tobytes() == want.tobytes() and got.shape == want.shape
        stop_plans.append(got)
        return got

    monkeypatch.setattr(StepAnswers, "get", counting_get)
    monkeypatch.setattr(ReactivePolicy, "_stop_plan", stop_plan_made_again)
    monkeypatch.setattr(ReactivePolicy, "_test_against_stop", stop_against_the_test)
    monkeypatch.setattr(ReactivePolicy, "_ahead_on_path", path_against_the_test)
    scenario, network = prepare_scenario(None, "fe76ff5624923259")
    run_prepared(scenario, network, RunOptions(predictor="cv", agents="reactive", max_steps=30))
    assert any(stop_pairs) and any(on_path) and len(stop_plans) >= 50  # plans that meet stops; boxes on paths
    assert len(taken) >= 100 and sum(taken) >= 0.3 * len(taken)  # 224 of 456: many inputs were the step before's


def test_prediction_id_checks_match_unique_and_isin():
    """``Prediction.validate``'s id checks by sorting and binary search name what ``np.unique``
    and ``np.isin`` named (the smallest id listed twice; the first id not valid now), or pass
    where they passed: random observations (ids unordered, some agents not valid, the ego
    anywhere) and predictions (valid ids, repeats, strays, none)."""
    import re

    from p4p_sumo.predictors.base import Prediction, PredictionError, PredictionInput
    from p4p_sumo.trajectory import HISTORY_STEPS, HORIZON_STEPS, NUM_SAMPLES, TRAJ_DIM

    rng = np.random.default_rng(5)
    outcomes = set()
    for _ in range(300):
        a = int(rng.integers(1, 12))
        agent_ids = rng.choice(1000, a, replace=False).astype(np.int64)
        valid = rng.random((a, HISTORY_STEPS)) < 0.8
        ego = int(rng.integers(a))
        obs = PredictionInput(10, agent_ids, np.ones(a, dtype=np.int8), np.zeros((a, HISTORY_STEPS, 9)), valid, ego)
        allowed = agent_ids[obs.predicted_indices]
        pool = np.concatenate([allowed, allowed, rng.choice(1000, 2)]) if allowed.size else rng.choice(1000, 3)
        ids = rng.choice(pool, int(rng.integers(0, 6))).astype(np.int64)
        ids = ids[ids != agent_ids[ego]]
        n = ids.size
        pred = Prediction(ids, np.zeros((n, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM)), np.full((n, NUM_SAMPLES), 1 / NUM_SAMPLES))
        unique, counts = np.unique(ids, return_counts=True)
        stray = ids[~np.isin(ids, allowed)]
        if (counts > 1).any():
            want = f"agent {int(unique[counts > 1][0])} is listed twice"
        elif stray.size:
            want = f"{int(stray[0])} is not an agent valid at step 10"
        else:
            want = None
        outcomes.add(want.split()[-1] if want else "ok")
        if want is None:
            pred.validate(obs)
        else:
            with pytest.raises(PredictionError, match=re.escape(want)):
                pred.validate(obs)
    assert outcomes == {"ok", "twice", "10"}  # every branch was met
