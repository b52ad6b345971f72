"""riemlab.track: the batch LQR of docs/control.md from Python.

On R^3 the answer must equal the closed-form batch solution u = (Su' Q Su + R)^-1 Su' Q (mu - Sx x0),
written out here in numpy; on S^2 and S^3 the trajectory stays on the manifold, starts at the
start point and passes near the tight means; the receding horizon over the whole horizon is the
batch; bad arguments raise with the value named.
"""
import numpy as np
import pytest

import riemlab as rl


def closed_form(x0, means, covariances, dt, r):
    """The states (T, d) of the Euclidean batch LQR for a double integrator, from rest at x0."""
    steps, d = means.shape
    n = 2 * d
    a = np.eye(n)
    a[:d, d:] = dt * np.eye(d)
    b = np.vstack([0.5 * dt * dt * np.eye(d), dt * np.eye(d)])
    sx = np.zeros((n * steps, n))
    su = np.zeros((n * steps, d * (steps - 1)))
    for t in range(steps):
        sx[n * t:n * (t + 1)] = np.linalg.matrix_power(a, t)
        for k in range(t):
            su[n * t:n * (t + 1), d * k:d * (k + 1)] = np.linalg.matrix_power(a, t - k - 1) @ b
    q = np.zeros((n * steps, n * steps))
    mu = np.zeros(n * steps)
    for t in range(steps):
        q[n * t:n * t + d, n * t:n * t + d] = np.linalg.inv(covariances[t])
        mu[n * t:n * t + d] = means[t]
    start = np.concatenate([x0, np.zeros(d)])
    u = np.linalg.solve(su.T @ q @ su + r * np.eye(su.shape[1]), su.T @ q @ (mu - sx @ start))
    x = sx @ start + su @ u
    return x.reshape(steps, n)[:, :d], u.reshape(steps - 1, d)


def euclidean_reference(steps, seed):
    rng = np.random.default_rng(seed)
    s = np.linspace(0.0, 1.0, steps)[:, None]
    means = s * np.array([1.0, -0.5, 0.3]) + 0.2 * np.sin(3 * s)
    covariances = np.empty((steps, 3, 3))
    for t in range(steps):
        g = 0.1 * rng.standard_normal((3, 3))
        covariances[t] = 0.04 * np.eye(3) + g @ g.T
    covariances[[10, steps - 1]] = 1e-4 * np.eye(3)
    return means, covariances


def test_euclidean_tracking_equals_the_closed_form():
    means, covariances = euclidean_reference(40, seed=3)
    x0 = np.array([0.3, 0.1, -0.2])
    result = rl.track(rl.R(3), x0, means, covariances, dt=0.05, control_cost=1e-2)
    states, controls = closed_form(x0, means, covariances, 0.05, 1e-2)
    assert result.report.converged
    assert result.states.shape == (40, 3) and result.controls.shape == (39, 3)
    np.testing.assert_allclose(result.states, states, rtol=0, atol=1e-10)
    np.testing.assert_allclose(result.controls, controls, rtol=0, atol=1e-8)
    assert result.cost > 0


def sphere_reference(steps):
    """Means along a great circle of S^2 through (0, 0, 1), loose except at the end."""
    angle = np.linspace(0.0, 1.2, steps)
    means = np.stack([np.sin(angle), np.zeros(steps), np.cos(angle)], axis=1)
    covariances = np.tile(0.05 * np.eye(2), (steps, 1, 1))
    covariances[-1] = 1e-5 * np.eye(2)
    return means, covariances


def test_s2_tracking_stays_on_the_sphere_and_reaches_the_tight_mean():
    means, covariances = sphere_reference(60)
    start = np.array([0.0, 0.6, 0.8])
    result = rl.track(rl.S2, start, means, covariances, dt=0.05, control_cost=1e-3)
    assert result.report.converged
    np.testing.assert_allclose(np.linalg.norm(result.states, axis=1), 1.0, atol=1e-12)
    np.testing.assert_array_equal(result.states[0], start)
    end = result.states[-1] @ means[-1]
    assert np.arccos(min(end, 1.0)) < 0.01
    assert "S2" in repr(result)


def test_s3_and_products_track_too():
    m = rl.R(1) * rl.S3
    steps = 30
    angle = np.linspace(0.0, 0.8, steps)
    means = np.stack([np.linspace(0, 1, steps), np.cos(angle / 2), np.sin(angle / 2),
                      np.zeros(steps), np.zeros(steps)], axis=1)
    covariances = np.tile(0.01 * np.eye(4), (steps, 1, 1))
    start = np.array([0.0, 0.0, 0.0, 0.0, 1.0])
    result = rl.track(m, start, means, covariances, dt=0.05)
    np.testing.assert_allclose(np.linalg.norm(result.states[:, 1:], axis=1), 1.0, atol=1e-12)
    assert result.velocities.shape == (steps, 4)


def test_receding_horizon_over_the_whole_reference_is_the_batch():
    means, covariances = euclidean_reference(30, seed=4)
    x0 = np.array([0.3, 0.1, -0.2])
    batch = rl.track(rl.R(3), x0, means, covariances, dt=0.05, control_cost=1e-2)
    receding = rl.track(rl.R(3), x0, means, covariances, dt=0.05, control_cost=1e-2, horizon=30)
    np.testing.assert_allclose(receding.states, batch.states, atol=1e-9)
    assert receding.options["horizon"] == 30


def test_a_short_receding_horizon_on_s2_stays_on_the_sphere():
    means, covariances = sphere_reference(25)
    start = np.array([0.0, 0.6, 0.8])
    short = rl.track(rl.S2, start, means, covariances, dt=0.05, horizon=10)
    assert short.states.shape == (25, 3)
    np.testing.assert_allclose(np.linalg.norm(short.states, axis=1), 1.0, atol=1e-12)
    np.testing.assert_array_equal(short.states[0], start)


@pytest.mark.parametrize("kwargs, message", [
    (dict(dt=0.0), "dt"),
    (dict(control_cost=-1.0), "control"),
    (dict(horizon=1), "horizon"),
    (dict(horizon=26), "horizon"),
])
def test_bad_options_are_refused(kwargs, message):
    means, covariances = sphere_reference(25)
    with pytest.raises((ValueError, TypeError, rl.Error), match=message):
        rl.track(rl.S2, [0.0, 0.0, 1.0], means, covariances, **kwargs)


def test_bad_arrays_are_refused_with_their_shapes():
    means, covariances = sphere_reference(25)
    with pytest.raises(ValueError, match="24 covariances"):
        rl.track(rl.S2, [0.0, 0.0, 1.0], means, covariances[:24])
    with pytest.raises(ValueError, match=r"\(N, 2, 2\)"):
        rl.track(rl.S2, [0.0, 0.0, 1.0], means, np.ones((25, 3, 3)))
    with pytest.raises(ValueError, match="norm"):
        rl.track(rl.S2, [0.0, 0.0, 2.0], means, covariances)
    bad = covariances.copy()
    bad[3] = -np.eye(2)
    with pytest.raises(ValueError):
        rl.track(rl.S2, [0.0, 0.0, 1.0], means, bad)
