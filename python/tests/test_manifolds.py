"""The run-time manifold from Python: any product of R^n, S^2, S^3, built by name (the paper's
notation) or by *, goes through every operation the module offers (one compiled engine serves
all), and a name or a size beyond the documented limits is an error naming the value."""
import itertools
import pickle
import zlib

import numpy as np
import pytest

import riemlab
from conftest import assert_near

# The manifolds the project's own code uses, and products a user builds (issue 23).
PROJECT = ["R1", "R2", "R3", "R4", "R5", "R6", "S2", "S3", "R1xS2", "S2xR1", "R1xS3", "S2xS2",
           "R1xR2", "R3xS3", "R2xR3", "R2xR1xR3", "R3xS3xR3", "R3xS3xR3xS3", "R3xS3xS2xR1"]
USERS = ["R1xR3xS3", "R1xR3", "R7", "R1xR7", "S2xS2xS2", "R1xS2xS3", "R2xS3xS3", "R64",
         "R1xS2xS3xR2xS2xR3xS3xR1"]
ALL = PROJECT + USERS


def sub_key(m, factors):
    return "x".join(m.factors[i].key for i in factors)


def test_names_products_and_lookups():
    r1xs2 = riemlab.manifold("R1xS2")
    assert r1xs2 == riemlab.R(1) * riemlab.S2
    assert riemlab.manifold("R1 x S2") == r1xs2 == riemlab.manifold("r1*s2") == riemlab.manifold("R^1 × S^2")
    assert r1xs2.name == "R1 x S2" and r1xs2.key == "R1xS2" and str(r1xs2) == "R1xS2"
    assert (r1xs2.dim, r1xs2.ambient_dim) == (3, 4)
    assert r1xs2.factors == (riemlab.R(1), riemlab.S2)
    assert riemlab.R(3) * riemlab.S3 * riemlab.R(3) * riemlab.S3 == riemlab.manifold("R3xS3xR3xS3")
    assert (riemlab.R(1) * riemlab.S2) * riemlab.S3 == riemlab.R(1) * (riemlab.S2 * riemlab.S3)
    assert riemlab.R(1) * riemlab.R(3) * riemlab.S3 == riemlab.manifold("R1xR3xS3")
    assert riemlab.R(1) * riemlab.R(3) != riemlab.R(4)  # a product of factors, not their sum
    assert repr(riemlab.S2) == "riemlab.S2" and repr(riemlab.R(4)) == "riemlab.R(4)"
    assert repr(riemlab.R(64)) == "riemlab.R(64)" and riemlab.R(64).dim == 64
    assert repr(r1xs2) == "riemlab.manifold('R1xS2')"
    assert len({riemlab.S2, riemlab.manifold("S2"), riemlab.S3}) == 2  # hashable
    assert pickle.loads(pickle.dumps(r1xs2)) == r1xs2
    big = riemlab.manifold("x".join(["R16"] * 64))  # at the limits: 64 factors, dimension 1024
    assert len(big.factors) == riemlab.max_factors == 64 and big.dim == riemlab.max_dim == 1024
    assert riemlab.manifold("R1024").dim == riemlab.max_factor_dim == 1024
    assert pickle.loads(pickle.dumps(big)) == big
    assert riemlab.factor_kinds == "R<n> (1 <= n <= 1024), S2, S3, SPD<n> (1 <= n <= 16)"


@pytest.mark.parametrize("name, message", [
    ("R1xQ3", r"^manifold name 'R1xQ3': unknown factor 'Q3' \(factors: R<n> \(1 <= n <= 1024\), S2, "
              r"S3, SPD<n> \(1 <= n <= 16\), joined by 'x'\)$"),
    ("S4", r"^manifold name 'S4': unknown factor 'S4'"),
    ("R0", r"^manifold name 'R0': .*R0"),
    ("R1025", r"^manifold name 'R1025': factor 'R1025': R\^n needs 1 <= n <= 1024$"),
    ("", r"^manifold name '': factor 1 of 1 is empty"),
    ("R1xxS2", r"^manifold name 'R1xxS2': factor 2 of 3 is empty"),
    ("x".join(["R1"] * 65), r"^manifold name 'R1xR1xR1.*' has more than 64 factors$"),
    ("x".join(["R1"] * 10**6), r"^manifold name 'R1xR1xR1.*\.\.\.' has 2999999 characters \(at most 4096\)$"),
    ("R1024xR1", r"dimension at most 1024"),
    ("R99999999999999999999", r"^manifold name 'R99999999999999999999': factor 'R9+': R\^n needs 1 <= n <= 1024$"),
    ("R01", r"^manifold name 'R01': unknown factor 'R01'"),
    ("R-1", r"^manifold name 'R-1': unknown factor 'R-1'"),
    ("R1.5", r"^manifold name 'R1.5': unknown factor 'R1.5'"),
    ("R1x", r"^manifold name 'R1x': factor 2 of 2 is empty"),
])
def test_bad_names_are_errors_naming_the_value(name, message):
    with pytest.raises(riemlab.DimensionError, match=message):
        riemlab.manifold(name)


def test_bad_sizes_and_types():
    with pytest.raises(ValueError, match=r"^R\(d\): d: expected an integer in \[1, 1024\], got 0$"):
        riemlab.R(0)
    with pytest.raises(ValueError, match=r"^R\(d\): d: expected an integer in \[1, 1024\], got 1025$"):
        riemlab.R(1025)
    with pytest.raises(TypeError):
        riemlab.R(2.0)
    with pytest.raises(TypeError):
        riemlab.manifold(5)
    product = riemlab.R(1)
    for _ in range(63):
        product = product * riemlab.R(1)
    assert len(product.factors) == 64
    with pytest.raises(riemlab.DimensionError, match=r"^a manifold has at most 64 factors, got 65$"):
        product * riemlab.R(1)
    with pytest.raises(riemlab.DimensionError, match=r"dimension at most 1024"):
        riemlab.R(1024) * riemlab.S2


def random_points(m, n, rng, scale=0.4):
    return m.exp_e(scale * rng.standard_normal((n, m.dim)))


@pytest.mark.parametrize("key", ALL)
def test_every_manifold_through_every_operation(key):
    m = riemlab.manifold(key)
    rng = np.random.default_rng(zlib.crc32(key.encode()))
    m.check(m.origin)
    x = random_points(m, 40, rng)
    g = x[0]
    v = m.log(g, x)
    assert v.shape == (40, m.dim)
    # Exp_g(Log_g(x)) is x, or on an S3 factor possibly -x (the same rotation: Log_g(q) =
    # Log_g(-q), footnote 2), so it is compared through the logarithm at x, which is zero for both.
    assert_near(m.log(x, m.exp(g, v)), np.zeros((40, m.dim)), 1e-9, f"{key} exp(log)")
    if "S3" not in key:
        assert_near(m.exp(g, v), x, 1e-9, f"{key} exp(log)")
    assert_near(m.log(g, m.exp(g, 0.3 * v)), 0.3 * v, 1e-9, f"{key} log(exp)")
    assert_near(m.log(x, x), np.zeros((40, m.dim)), 1e-12, f"{key} log at itself")
    r = m.transport(g, x[1])
    assert_near(r @ r.T, np.eye(m.dim), 1e-9, f"{key} transport is a rotation")
    assert_near(m.distance(g, x), np.linalg.norm(v, axis=1), 1e-9, f"{key} distance = |log|")
    assert_near(m.action(g, g, x), x, 1e-12, f"{key} action A_g^g")
    assert_near(m.project(x), x, 1e-12, f"{key} project")

    sigma = 0.05 * np.eye(m.dim) + 0.01 * np.ones((m.dim, m.dim))
    gauss = riemlab.Gaussian(m, g, sigma)
    assert gauss.logpdf(g) == pytest.approx(gauss.log_normalizer, abs=1e-12)
    samples = gauss.sample(200, seed=1)
    assert samples.shape == (200, m.ambient_dim)
    m.check(samples)
    fit = riemlab.Gaussian.mle(m, samples)
    assert fit.report.converged and fit.mean.shape == (m.ambient_dim,)
    assert m.distance(fit.mean, g) < 0.1 * max(1.0, np.sqrt(m.dim / 12))  # ~ sqrt(tr Sigma / 200)
    other = riemlab.Gaussian(m, x[1], sigma)
    both = riemlab.product([gauss, other])
    assert both.report.converged
    assert_near(riemlab.product_log_likelihood([gauss, other], samples[:5]),
                gauss.logpdf(samples[:5]) + other.logpdf(samples[:5]), 1e-9, f"{key} eq. (12)")
    np.testing.assert_allclose(gauss.pdf(samples[:5]), np.exp(gauss.logpdf(samples[:5])), rtol=1e-14)
    assert_near(gauss.mahalanobis_squared(samples[:5]), -2 * (gauss.logpdf(samples[:5]) - gauss.log_normalizer),
                1e-9, f"{key} Mahalanobis")
    moved = gauss.transported_to(x[1])
    assert m.distance(moved.mean, x[1]) < 1e-12 and np.linalg.eigvalsh(moved.covariance).min() > 0
    gmm = riemlab.GMM(m, [0.5, 0.5], [gauss, riemlab.Gaussian(m, x[1], sigma)])
    assert_near(gmm.predict_proba(samples).sum(axis=1), np.ones(200), 1e-12, f"{key} responsibilities")
    assert np.all(np.isfinite(gmm.logpdf(samples)))
    frame = riemlab.TaskParameters(m, np.eye(m.dim), x[2])
    back = frame.to_local(frame.to_global(samples[:5]))  # on S3 factors possibly -q: compared as above
    assert_near(m.log(samples[:5], back), np.zeros((5, m.dim)), 1e-9, f"{key} frames")
    if "S3" not in key:
        assert_near(back, samples[:5], 1e-9, f"{key} frames")

    # Every marginal and every split (all 254 of the 8-factor product): one engine for all.
    factors = len(m.factors)
    assert gauss.marginal(list(range(factors))).manifold == m
    for n in range(1, factors + 1):
        for keep in itertools.combinations(range(factors), n):
            marginal = gauss.marginal(list(keep))
            assert marginal.manifold.key == sub_key(m, keep)
            marginal.manifold.check(marginal.mean)
    for n in range(1, factors):
        for inputs in itertools.combinations(range(factors), n):
            inputs = list(inputs)
            outputs = [i for i in range(factors) if i not in inputs]
            sub_in = gauss.marginal(inputs).manifold
            sub_out = gauss.marginal(outputs).manifold
            assert sub_in.key == sub_key(m, inputs) and sub_out.key == sub_key(m, outputs)
            values = gauss.marginal(inputs).sample(3, seed=2)
            c = gauss.condition(inputs, values)
            assert len(c) == 3 and c.manifold == sub_out and all(c.converged)
            sub_out.check(c.means)
            gmr = gmm.gmr(inputs)
            p = gmr.predict(values)
            assert p.means.shape == (3, sub_out.ambient_dim) and p.responsibilities.shape == (3, 2)
            assert gmr.input == sub_in and gmr.output == sub_out and gmr.inputs == inputs
            sub_out.check(p.means)
