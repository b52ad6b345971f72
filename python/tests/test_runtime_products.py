"""MLE, conditioning and GMR on products a user builds (issue 23): R1xR3xS3, R1xR3, R7, R1xR7,
S2xS2xS2, R1xS2xS3, R2xS3xS3, R64 and an 8-factor product, each the one run-time engine.

Checked against numpy, not against the engine: on R^n the closed forms (the weighted mean and
scatter; Sigma_OI Sigma_II^-1 for conditioning; GMR's h_i, weighted mean and covariance, eqs.
19-25 with R = I); on curved products the equations the estimates solve, written in numpy from the
maps of Table I alone: the MLE's sum_i h_i Log_mu(x_i) = 0 (eq. 7), the conditioning's
Lambda||_OO Log_xO(mu_O) + Lambda||_OI Log_xI(mu_I) = 0 with Sigma_O|I = (Lambda||_OO)^-1 (eqs.
16-18), and GMR at a component's input mean with one dominant component equal to that component's
conditional. Plus: points on the manifold, covariances symmetric positive definite."""
import numpy as np
import pytest

import riemlab
from conftest import assert_near

EIGHT = "R1xS2xS3xR2xS2xR3xS3xR1"
# (manifold, input factors of the conditioning and the GMR). R64 is one factor: splitting its
# coordinates is splitting the product R1xR63 (the same space), which is tested too.
CASES = [("R1xR3xS3", [0]), ("R1xR3xS3", [0, 2]), ("R1xR3", [0]), ("R7", None), ("R1xR7", [0]),
         ("S2xS2xS2", [0, 2]), ("R1xS2xS3", [0]), ("R2xS3xS3", [1]), ("R64", None),
         ("R1xR63", [0]), (EIGHT, [0, 3, 7]), (EIGHT, [1, 2, 4, 6])]
NAMES = ["R1xR3xS3", "R1xR3", "R7", "R1xR7", "S2xS2xS2", "R1xS2xS3", "R2xS3xS3", "R64", EIGHT]
SPLITS = [c for c in CASES if c[1] is not None]


def euclidean(m):
    return all(f.key.startswith("R") for f in m.factors)


def coordinates(m, factors, tangent):
    """The coordinates the factors take in a tangent vector (or a point)."""
    out, start = [], 0
    for i, f in enumerate(m.factors):
        size = f.dim if tangent else f.ambient_dim
        if i in factors:
            out.extend(range(start, start + size))
        start += size
    return np.array(out, dtype=int)


def spd(dim, rng, scale):
    a = rng.standard_normal((dim, dim))
    return scale * (a @ a.T / dim + 0.2 * np.eye(dim))


def joint_gaussian(m, seed, scale=0.05):
    rng = np.random.default_rng(seed)
    mean = m.exp_e(0.4 * rng.standard_normal(m.dim))
    return riemlab.Gaussian(m, mean, spd(m.dim, rng, scale))


def assert_spd(sigma, what):
    sigma = np.atleast_2d(sigma)
    assert_near(sigma, sigma.T, 0.0, what + " symmetric")
    assert np.linalg.eigvalsh(sigma).min() > 0, what + " positive definite"


def log_normal(x, mean, sigma):
    r = np.linalg.solve(np.linalg.cholesky(sigma), x - mean)
    return -0.5 * (len(mean) * np.log(2 * np.pi) + np.linalg.slogdet(sigma)[1] + r @ r)


@pytest.mark.parametrize("name", NAMES)
def test_the_manifold_is_built_by_name_and_by_product(name):
    m = riemlab.manifold(name)
    parts = [riemlab.S2 if k == "S2" else riemlab.S3 if k == "S3" else riemlab.R(int(k[1:]))
             for k in name.split("x")]
    product = parts[0]
    for p in parts[1:]:
        product = product * p
    assert product == m and m.key == name and len(m.factors) == len(parts)
    assert m.dim == sum(p.dim for p in parts) and m.ambient_dim == sum(p.ambient_dim for p in parts)


@pytest.mark.parametrize("name", NAMES)
def test_mle(name):
    m = riemlab.manifold(name)
    truth = joint_gaussian(m, 1)
    x = truth.sample(500, seed=2)
    w = np.random.default_rng(3).uniform(0.1, 1.0, len(x))
    fit = riemlab.Gaussian.mle(m, x, w)
    assert fit.report.converged
    m.check(fit.mean)
    assert_spd(fit.covariance, name + " MLE covariance")
    v = m.log(fit.mean, x)                                      # eq. (7) at the estimate:
    assert np.linalg.norm(w @ v / w.sum()) < 1e-9               # sum_i h_i Log_mu(x_i) = 0
    assert_near(fit.covariance, (w[:, None] * v).T @ v / w.sum(), 1e-12, name + " scatter")
    assert m.distance(fit.mean, truth.mean) < 0.1
    if euclidean(m):
        assert_near(fit.mean, np.average(x, axis=0, weights=w), 1e-12, name + " weighted mean")
        assert_near(fit.covariance, np.cov(x.T, aweights=w, bias=True), 1e-12, name + " covariance")


def check_stationary(m, joint, inputs, x_in, conditional):
    """eqs. (16)-(18) at the returned x = (x_I, mu_O|I): Delta = 0 and Sigma_O|I = (Lambda||_OO)^-1."""
    outputs = [i for i in range(len(m.factors)) if i not in inputs]
    x = np.empty(m.ambient_dim)
    x[coordinates(m, inputs, False)] = x_in
    x[coordinates(m, outputs, False)] = conditional.mean
    eps = m.log(x, joint.mean)                                  # Log_x(mu)
    r = m.transport(joint.mean, x)
    lam = r @ np.linalg.inv(joint.covariance) @ r.T             # Lambda|| (eq. 18)
    ti, to = coordinates(m, inputs, True), coordinates(m, outputs, True)
    delta = np.linalg.solve(lam[np.ix_(to, to)], lam[np.ix_(to, to)] @ eps[to] + lam[np.ix_(to, ti)] @ eps[ti])
    assert np.linalg.norm(delta) < 1e-8
    assert_near(conditional.covariance, np.linalg.inv(lam[np.ix_(to, to)]), 1e-10, "Sigma_O|I")


@pytest.mark.parametrize("name, inputs", SPLITS)
def test_condition(name, inputs):
    m = riemlab.manifold(name)
    joint = joint_gaussian(m, 4)
    outputs = [i for i in range(len(m.factors)) if i not in inputs]
    values = joint.marginal(inputs).sample(6, seed=5)
    c = joint.condition(inputs, values)
    assert len(c) == 6 and all(c.converged)
    assert c.manifold == joint.marginal(outputs).manifold
    c.manifold.check(c.means)
    s = joint.covariance
    ti, to = coordinates(m, inputs, True), coordinates(m, outputs, True)
    schur = s[np.ix_(to, to)] - s[np.ix_(to, ti)] @ np.linalg.solve(s[np.ix_(ti, ti)], s[np.ix_(ti, to)])
    for i in range(len(c)):
        assert_spd(c[i].covariance, f"{name} Sigma_O|I {i}")
        check_stationary(m, joint, inputs, values[i], c[i])
    at_mean = joint.condition(inputs, joint.mean[coordinates(m, inputs, False)])  # x_I = mu_I:
    assert_near(at_mean.mean, joint.mean[coordinates(m, outputs, False)], 1e-12, "mu_O")  # mu_O,
    assert_near(at_mean.covariance, schur, 1e-10, "the Schur complement")                 # and it
    if euclidean(m):
        gain = s[np.ix_(to, ti)] @ np.linalg.inv(s[np.ix_(ti, ti)])
        expected = joint.mean[to] + (values - joint.mean[ti]) @ gain.T
        assert_near(c.means, expected, 1e-10, name + " Sigma_OI Sigma_II^-1 (x_I - mu_I)")
        assert_near(c.covariances, np.broadcast_to(schur, c.covariances.shape), 1e-10, name)


def two_components(m, inputs, far, scale):
    """A GMM of two Gaussians whose input parts are `far` apart (tangent units at the first), the
    second of covariance ~ `scale`."""
    g0 = joint_gaussian(m, 6)
    rng = np.random.default_rng(7)
    shift = np.zeros(m.dim)
    ti = coordinates(m, inputs, True)
    shift[ti] = far * rng.choice([-1.0, 1.0], len(ti)) / np.sqrt(len(ti))
    g1 = riemlab.Gaussian(m, m.exp(g0.mean, shift), spd(m.dim, rng, scale))
    return riemlab.GMM(m, [0.6, 0.4], [g0, g1])


@pytest.mark.parametrize("name, inputs", SPLITS)
def test_gmr_at_a_dominant_component_is_its_conditional(name, inputs):
    m = riemlab.manifold(name)
    gmm = two_components(m, inputs, far=1.5, scale=0.002)   # h_1 ~ exp(-100) at mu_0
    gmr = riemlab.Gmr(gmm, inputs)
    x_in = gmm[0].mean[coordinates(m, inputs, False)]
    p = gmr.predict(x_in)
    assert p.responsibilities[0] > 1 - 1e-9 and p.report.converged
    expected = gmm[0].condition(inputs, x_in)
    gmr.output.check(p.mean)
    assert gmr.output.distance(p.mean, expected.mean) < 1e-8
    assert_near(p.covariance, expected.covariance, 1e-8, name + " covariance")
    assert_spd(p.covariance, name + " GMR covariance")
    batch = gmr.predict(gmm[0].marginal(inputs).sample(5, seed=8))
    assert_near(batch.responsibilities.sum(axis=1), np.ones(5), 1e-12, "h sums to 1")
    gmr.output.check(batch.means)
    for i in range(5):
        assert_spd(batch[i].covariance, f"{name} GMR covariance {i}")


@pytest.mark.parametrize("name, inputs", [c for c in SPLITS if euclidean(riemlab.manifold(c[0]))])
def test_gmr_closed_form_on_euclidean_products(name, inputs):
    m = riemlab.manifold(name)
    gmm = two_components(m, inputs, far=0.3, scale=0.05)       # overlapping: both contribute
    ti = coordinates(m, inputs, True)
    to = np.setdiff1d(np.arange(m.dim), ti)
    between = 0.5 * (gmm[0].mean[ti] + gmm[1].mean[ti])
    values = between + 0.05 * np.random.default_rng(9).standard_normal((7, len(ti)))
    p = riemlab.Gmr(gmm, inputs).predict(values)
    for n, x_in in enumerate(values):
        log_h = np.array([np.log(pi) + log_normal(x_in, g.mean[ti], g.covariance[np.ix_(ti, ti)])
                          for pi, g in zip(gmm.priors, gmm.components)])
        h = np.exp(log_h - log_h.max())
        h /= h.sum()                                            # eq. (21)
        means, covariances = [], []
        for g in gmm.components:
            s = g.covariance
            gain = s[np.ix_(to, ti)] @ np.linalg.inv(s[np.ix_(ti, ti)])
            means.append(g.mean[to] + gain @ (x_in - g.mean[ti]))
            covariances.append(s[np.ix_(to, to)] - gain @ s[np.ix_(ti, to)])
        assert_near(p[n].responsibilities, h, 1e-12, "h")
        assert 1e-6 < h.min()
        assert_near(p[n].mean, h @ np.array(means), 1e-10, "eqs. (22)-(23)")
        assert_near(p[n].covariance, np.einsum("i,ijk->jk", h, np.array(covariances)), 1e-10, "eqs. (24)-(25)")


@pytest.mark.parametrize("name", NAMES)
def test_mixtures_fit_with_kmeans_and_time(name):
    m = riemlab.manifold(name)
    a, b = joint_gaussian(m, 10, 0.01), joint_gaussian(m, 11, 0.01)
    x = np.concatenate([a.sample(150, seed=12), b.sample(150, seed=13)])
    fit = riemlab.GMM.fit(m, x, 2, seed=1)
    trace = fit.report.average_log_likelihood
    assert np.all(np.diff(trace) >= 0) and len(trace) == fit.report.steps + 1
    h = fit.predict_proba(x)
    assert h.shape == (300, 2)
    assert_near(h.sum(axis=1), np.ones(300), 1e-12, "responsibilities")
    labels = h.argmax(axis=1)
    assert len(set(labels[:150])) == 1 and len(set(labels[150:])) == 1 and labels[0] != labels[-1]
    for g in fit.components:
        m.check(g.mean)
        assert_spd(g.covariance, name + " component")
    if m.factors[0] == riemlab.R(1) and len(m.factors) > 1:    # the time-based initialisation
        t = np.linspace(0, 1, len(x))
        x[:, 0] = t
        timed = riemlab.GMM.fit(m, x, 3, init="time")
        assert len(timed) == 3 and np.all(np.diff(timed.report.average_log_likelihood) >= 0)


def test_tpgmm_on_r1xr3xs3_reproduces_on_the_output_manifold():
    m = riemlab.manifold("R1xR3xS3")
    g = joint_gaussian(m, 14, 0.02)
    x = g.sample(200, seed=15)
    x[:, 0] = np.linspace(0, 2, 200)
    frames = [riemlab.TaskParameters.translation(m, m.exp_e(0.2 * np.ones(m.dim) * s)) for s in (1, -1)]
    local = [f.to_local(x) for f in frames]
    models = [riemlab.GMM.fit(m, xl, 3, init="time") for xl in local]
    out = riemlab.TpGmm(models, 0).reproduce(frames, np.linspace(0, 2, 20))
    assert out.product.manifold.key == "R3xS3" and all(out.product.converged)
    out.product.manifold.check(out.product.means)
    gmr = [riemlab.Gmr(f.to_global(gm), 0).predict(np.linspace(0, 2, 20)) for f, gm in zip(frames, models)]
    for j in range(2):
        assert np.array_equal(out.frame_gmr[j].means, gmr[j].means)
    for s in range(20):
        expected = riemlab.product([gmr[0][s], gmr[1][s]])
        assert np.array_equal(out.product.means[s], expected.mean)
