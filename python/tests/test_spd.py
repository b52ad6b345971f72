"""riemlab.SPD(n) from Python against an independent reference: scipy.linalg's expm, logm and
sqrtm (general-matrix algorithms, none of the engine's eigendecompositions), with the maps written
out from docs/conventions.md ("SPD(n)"):

    Exp_g(u) = g^1/2 expm(W) g^1/2,   Log_g(x) = mandel(logm(g^-1/2 x g^-1/2)),
    d(g, x) = ||logm(g^-1/2 x g^-1/2)||_F,   transport: U -> E U E^T, E = (h g^-1)^1/2,

W the symmetric matrix of the Mandel coordinates u (the diagonal, then each superdiagonal, times
sqrt 2). Also: SPD(n) in products, its names and limits, and a bad point's error."""
import numpy as np
import pytest
import scipy.linalg

import riemlab
from conftest import assert_near

SIZES = [1, 2, 3, 4]


def mandel_order(n):
    return [(i, i) for i in range(n)] + [(i, i + k) for k in range(1, n) for i in range(n - k)]


def mandel(w):
    return np.array([w[i, j] if i == j else np.sqrt(2.0) * w[i, j] for i, j in mandel_order(len(w))])


def unmandel(u, n):
    w = np.zeros((n, n))
    for value, (i, j) in zip(u, mandel_order(n)):
        w[i, j] = w[j, i] = value if i == j else value / np.sqrt(2.0)
    return w


def real(m):
    """scipy's sqrtm and logm may return complex arrays with zero imaginary parts."""
    m = np.asarray(m)
    assert np.max(np.abs(np.imag(m))) < 1e-9
    return np.real(m)


def random_spd(n, rng, condition=20.0, scale=1.0):
    q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    exponents = [0.0] if n == 1 else [0.0, *rng.uniform(0, 1, n - 2), 1.0]
    eigenvalues = scale * condition ** np.array(exponents)
    s = q @ np.diag(eigenvalues) @ q.T
    return 0.5 * (s + s.T)


def cases(seed, count=25):
    rng = np.random.default_rng(seed)
    for n in SIZES:
        for _ in range(count):
            yield n, rng


def whiten(g):
    return np.linalg.inv(real(scipy.linalg.sqrtm(g)))


def test_exp_against_scipy_expm():
    for n, rng in cases(1):
        m = riemlab.SPD(n)
        g = random_spd(n, rng)
        u = rng.standard_normal(m.dim)
        root = real(scipy.linalg.sqrtm(g))
        expected = root @ scipy.linalg.expm(unmandel(u, n)) @ root
        actual = np.asarray(m.exp(g.reshape(-1), u)).reshape(n, n)
        assert_near(actual, expected, 1e-11 * np.max(np.abs(expected)), f"SPD{n} Exp")


def test_log_and_distance_against_scipy_logm():
    for n, rng in cases(2):
        m = riemlab.SPD(n)
        g, x = random_spd(n, rng), random_spd(n, rng, scale=3.0)
        w = whiten(g)
        whitened_log = real(scipy.linalg.logm(w @ x @ w))
        assert_near(m.log(g.reshape(-1), x.reshape(-1)), mandel(whitened_log), 1e-10, f"SPD{n} Log")
        distance = np.linalg.norm(whitened_log, "fro")
        assert m.distance(g.reshape(-1), x.reshape(-1)) == pytest.approx(distance, abs=1e-10)
        assert m.distance(x.reshape(-1), g.reshape(-1)) == pytest.approx(distance, abs=1e-10)


def test_transport_against_scipy_sqrtm():
    for n, rng in cases(3):
        m = riemlab.SPD(n)
        g, h = random_spd(n, rng), random_spd(n, rng, scale=2.0)
        e = real(scipy.linalg.sqrtm(h @ np.linalg.inv(g)))  # (h g^-1)^1/2
        v = rng.standard_normal(m.dim)
        root_g = real(scipy.linalg.sqrtm(g))
        ambient = root_g @ unmandel(v, n) @ root_g  # U at g
        w = whiten(h)
        expected = mandel(w @ (e @ ambient @ e.T) @ w)  # coordinates of E U E^T at h
        r = np.asarray(m.transport(g.reshape(-1), h.reshape(-1)))
        assert_near(r @ v, expected, 1e-9, f"SPD{n} transport")
        assert_near(r @ r.T, np.eye(m.dim), 1e-12, f"SPD{n} transport is orthogonal")
        assert_near(m.transport(g.reshape(-1), h.reshape(-1), v), expected, 1e-9)


def test_batches_and_products():
    rng = np.random.default_rng(4)
    m = riemlab.R(1) * riemlab.SPD(2)
    assert m == riemlab.manifold("R1xSPD2") and m.key == "R1xSPD2"
    assert (m.dim, m.ambient_dim) == (4, 5)
    assert repr(riemlab.SPD(3)) == "riemlab.SPD(3)" and riemlab.SPD(3).dim == 6
    assert riemlab.manifold("S2xSPD2").dim == 5 and riemlab.manifold("R1xR3xSPD3").dim == 10
    assert riemlab.max_spd_size == 16 and "SPD<n>" in riemlab.factor_kinds
    assert_near(riemlab.SPD(2).origin, [1.0, 0.0, 0.0, 1.0], 0.0)
    g = np.concatenate(([0.5], random_spd(2, rng).reshape(-1)))
    v = 0.5 * rng.standard_normal((50, 4))
    x = m.exp(g, v)
    assert x.shape == (50, 5)
    assert_near(m.log(g, x), v, 1e-11, "R1xSPD2 Log(Exp)")
    for row, tangent in zip(x, v):  # each row is the per-factor map
        assert row[0] == pytest.approx(g[0] + tangent[0])
        assert_near(row[1:], riemlab.SPD(2).exp(g[1:], tangent[1:]), 1e-14)
    m.check(x)


def test_names_limits_and_bad_points():
    with pytest.raises(ValueError, match="1 <= n <= 16"):
        riemlab.manifold("SPD17")
    with pytest.raises(ValueError):
        riemlab.SPD(0)
    with pytest.raises(ValueError):
        riemlab.SPD(17)
    spd2 = riemlab.SPD(2)
    with pytest.raises(riemlab.DomainError, match="smallest eigenvalue is -1"):
        spd2.log([1.0, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, -1.0])
    with pytest.raises(riemlab.DomainError, match="not symmetric"):
        spd2.log([1.0, 0.0, 0.0, 1.0], [1.0, 0.5, 0.0, 1.0])
