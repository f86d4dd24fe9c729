"""The heading wrap the physics generator and the learned decoders use
(``scenario.normalize_near_range_angles``) against ``normalize_angle``,
byte for byte, on what ``np.arctan2`` gives: the ends of [-pi, pi], zeros of both signs, the
values next to them, NaN, and many random segment directions."""

import numpy as np

from p4p_sumo.scenario import normalize_angle, normalize_near_range_angles


def test_near_range_wrap_is_normalize_angle_to_the_bit():
    rng = np.random.default_rng(19)
    dx, dy = rng.normal(size=(2, 200_000)) * rng.choice([1e-9, 1.0, 1e4], size=(2, 200_000))
    edges = np.array([np.pi, -np.pi, 0.0, -0.0, np.nan, np.nextafter(np.pi, 0.0), np.nextafter(-np.pi, 0.0),
                      np.arctan2(0.0, -1.0), np.arctan2(-0.0, -1.0), np.arctan2(-0.0, 1.0), 1e-300, -1e-300])
    headings = np.concatenate([np.arctan2(dy, dx), edges])
    got = normalize_near_range_angles(headings.reshape(-1, 4))
    want = normalize_angle(headings.reshape(-1, 4))
    assert got.tobytes() == want.tobytes()
    assert normalize_near_range_angles(np.array([np.pi])).tobytes() == normalize_angle(np.array([np.pi])).tobytes()
    for one in (np.pi, -np.pi, 0.5, 7.0, -9.5, np.nan):  # one heading, as a float
        assert np.asarray(normalize_near_range_angles(one)).tobytes() == np.asarray(normalize_angle(one)).tobytes()


def test_interp_on_paths_is_np_interp_to_the_bit_with_its_nan_fallback():
    """The physics generator's one-pass interpolation (``_interp_on_paths``, both columns in one
    call) against ``np.interp`` per path, byte for byte, where numpy falls back to the segment's
    other end (infinite vertex values: the slope is inf or NaN), on vertices, at repeated arc
    lengths, at both ends and at unknown (NaN) arc lengths."""
    from p4p_sumo.predictors.physics import _interp_on_paths

    rng = np.random.default_rng(23)
    arcs = [np.array([0.0, 1.0, 1.0, 2.5, 4.0]), np.array([0.0, 3.0]), np.cumsum(np.r_[0.0, rng.uniform(0.1, 2, 30)])]
    xs = [np.array([0.0, np.inf, 2.0, -np.inf, 5.0]), np.array([np.inf, np.inf]), rng.normal(size=31) * 1e3]
    ys = [np.array([1.0, 1.0, np.nan, 3.0, 3.0]), np.array([-2.0, 7.0]), rng.normal(size=31)]
    queries = []
    for arc in arcs:
        q = np.r_[arc, rng.uniform(0.0, arc[-1], 60), 0.0, arc[-1], np.nan, 0.5 * (arc[:-1] + arc[1:])][:80]
        queries.append(np.resize(q, 80))
    s = np.stack(queries)
    first = np.cumsum([0] + [a.size for a in arcs])[:-1]
    vertex = np.stack([np.minimum(arc.searchsorted(q, side="right"), arc.size) for arc, q in zip(arcs, queries)]) - 1
    last = np.array([a.size - 1 for a in arcs])[:, None]
    at_last = vertex == last
    got_x, got_y = _interp_on_paths(s, vertex + first[:, None], at_last, np.concatenate(arcs), np.concatenate(xs),
                                    np.concatenate(ys))
    with np.errstate(all="ignore"):
        want_x = np.stack([np.interp(q, arc, x) for q, arc, x in zip(queries, arcs, xs)])
        want_y = np.stack([np.interp(q, arc, y) for q, arc, y in zip(queries, arcs, ys)])
    assert got_x.tobytes() == want_x.tobytes() and got_y.tobytes() == want_y.tobytes()
    assert np.isnan(want_x[0, 5:]).any() and np.isinf(want_x).any()  # the fallback's cases are there


def test_prediction_validate_finds_one_non_finite_value_among_finite_samples():
    """``Prediction.validate`` reads finiteness from the samples' least and greatest: a single
    NaN, +inf or -inf anywhere fails it, finite samples (huge ones too) and no agents pass."""
    import pytest

    from p4p_sumo.predictors.base import Prediction, PredictionError
    from p4p_sumo.trajectory import HORIZON_STEPS, NUM_SAMPLES, TRAJ_DIM

    rng = np.random.default_rng(5)
    samples = rng.normal(size=(3, NUM_SAMPLES, HORIZON_STEPS, TRAJ_DIM)) * 1e300
    probabilities = np.full((3, NUM_SAMPLES), 1.0 / NUM_SAMPLES)
    Prediction(np.arange(3), samples, probabilities).validate()
    Prediction(np.arange(0), samples[:0], probabilities[:0]).validate()
    for bad in (np.nan, np.inf, -np.inf):
        broken = samples.copy()
        broken[2, 4, 77, 1] = bad
        with pytest.raises(PredictionError, match="samples: must be finite"):
            Prediction(np.arange(3), broken, probabilities).validate()
