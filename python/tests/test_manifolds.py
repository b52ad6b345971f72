"""The manifold table: every supported manifold works through every operation the module offers
(each is its own template instantiation), products are found by name and by *, and anything else
is a clear error listing what exists."""
import itertools
import zlib

import numpy as np
import pytest

import riemlab
from conftest import assert_near

ALL = riemlab.manifolds()
PROJECT_PRODUCTS = ["R1xS2", "R1xR2", "R2xR1xR3", "S2xR1", "S2xS2", "R3xS3", "R1xS3",
                    "R3xS3xR3xS3", "R3xS3xS2xR1", "R3xS3xR3"]


def test_the_table_holds_the_basic_manifolds_and_every_product_the_project_uses():
    for key in ["R1", "R2", "R3", "R4", "R5", "R6", "S2", "S3"] + PROJECT_PRODUCTS:
        assert key in ALL
    assert len(set(ALL)) == len(ALL)


def sub_key(m, factors):
    return "x".join(m.factors[i].key for i in factors)


def test_the_project_splits_are_supported():
    # (manifold, inputs) of the engine's own uses: the toy example, the tests, the bimanual model.
    for key, inputs in [("R1xS2", [0]), ("S2xR1", [0]), ("S2xS2", [0]), ("R1xS3", [0]), ("R1xR2", [0]),
                        ("R2xR1xR3", [1]), ("R3xS3xR3xS3", [0, 1, 2])]:
        m = riemlab.manifold(key)
        outputs = [i for i in range(len(m.factors)) if i not in inputs]
        assert sub_key(m, inputs) in ALL and sub_key(m, outputs) in ALL, key


def test_names_products_and_lookups():
    r1xs2 = riemlab.manifold("R1xS2")
    assert r1xs2 is not None and r1xs2 == riemlab.R(1) * riemlab.S2
    assert riemlab.manifold("R1 x S2") == r1xs2 == riemlab.manifold("r1*s2") == riemlab.manifold("R^1 × S^2")
    assert r1xs2.name == "R1 x S2" and r1xs2.key == "R1xS2" and str(r1xs2) == "R1xS2"
    assert (r1xs2.dim, r1xs2.ambient_dim) == (3, 4)
    assert r1xs2.factors == (riemlab.R(1), riemlab.S2)
    assert riemlab.R(3) * riemlab.S3 * riemlab.R(3) * riemlab.S3 == riemlab.manifold("R3xS3xR3xS3")
    assert (riemlab.R(1) * riemlab.S2) * riemlab.S3 == riemlab.R(1) * (riemlab.S2 * riemlab.S3)
    assert repr(riemlab.S2) == "riemlab.S2" and repr(riemlab.R(4)) == "riemlab.R(4)"
    assert repr(r1xs2) == "riemlab.manifold('R1xS2')"
    assert len({riemlab.S2, riemlab.manifold("S2"), riemlab.S3}) == 2  # hashable
    import pickle
    assert pickle.loads(pickle.dumps(r1xs2)) == r1xs2


def test_unknown_manifolds_are_errors_listing_what_exists():
    with pytest.raises(ValueError, match=r"no manifold 'S4'.*available: R1, R2.*R1xS2"):
        riemlab.manifold("S4")
    with pytest.raises(ValueError, match=r"R\(d\): d = 7 is not available; R\(1\) to R\(6\)"):
        riemlab.R(7)
    with pytest.raises(ValueError, match=r"expected an integer in \[1, 1000\], got 0"):
        riemlab.R(0)
    with pytest.raises(TypeError):
        riemlab.R(2.0)
    five = riemlab.S2 * riemlab.S2 * riemlab.S2 * riemlab.S2 * riemlab.S2  # a product not supported:
    assert "not supported" in repr(five)                                  # usable only to multiply on
    with pytest.raises(ValueError, match=r"no manifold S2xS2xS2xS2xS2 in riemlab \(available: R1"):
        five.dim
    with pytest.raises(ValueError, match=r"no manifold S2xS2xS2xS2xS2"):
        riemlab.Gaussian(five, [0, 0, 1] * 5, np.eye(10))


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
    assert m.distance(fit.mean, g) < 0.1
    both = riemlab.product([gauss, riemlab.Gaussian(m, x[1], sigma)])
    assert both.report.converged
    gmm = riemlab.GMM(m, [0.5, 0.5], [gauss, riemlab.Gaussian(m, x[1], sigma)])
    assert_near(gmm.predict_proba(samples).sum(axis=1), np.ones(200), 1e-12, f"{key} responsibilities")
    assert np.all(np.isfinite(gmm.logpdf(samples)))
    frame = riemlab.TaskParameters(m, np.eye(m.dim), x[2])
    assert_near(frame.to_local(frame.to_global(samples[:5])), samples[:5], 1e-9, f"{key} frames")

    factors = len(m.factors)
    assert gauss.marginal(list(range(factors))).manifold == m
    for n in range(1, factors + 1):
        for keep in itertools.combinations(range(factors), n):
            if sub_key(m, keep) in ALL:
                assert gauss.marginal(list(keep)).manifold.key == sub_key(m, keep)
            else:
                with pytest.raises(riemlab.DimensionError, match="is not one of riemlab's manifolds"):
                    gauss.marginal(list(keep))
    for n in range(1, factors):
        for inputs in itertools.combinations(range(factors), n):
            inputs = list(inputs)
            outputs = [i for i in range(factors) if i not in inputs]
            if sub_key(m, inputs) not in ALL or sub_key(m, outputs) not in ALL:
                with pytest.raises(riemlab.DimensionError, match=r"is not one of riemlab's manifolds; the "
                                                                 r"inputs it supports on " + key):
                    gauss.condition(inputs, np.zeros(0))
                with pytest.raises(riemlab.DimensionError, match="the inputs it supports"):
                    gmm.gmr(inputs)
                continue
            sub_in = gauss.marginal(inputs).manifold
            sub_out = gauss.marginal(outputs).manifold
            values = gauss.marginal(inputs).sample(3, seed=2)
            c = gauss.condition(inputs, values)
            assert len(c) == 3 and c.manifold == sub_out and all(c.converged)
            p = gmm.gmr(inputs).predict(values)
            assert p.means.shape == (3, sub_out.ambient_dim) and p.responsibilities.shape == (3, 2)
            assert gmm.gmr(inputs).input == sub_in
