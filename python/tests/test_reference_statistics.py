"""The gaussian_logpdf, mle, product and conditioning entries of statistics.json through the
Python API, at the tolerances of tests/engine/test_reference_statistics.cpp:
Log_mu(x) 1e-12, log-density 1e-10, "tight" results 1e-8 (Gauss-Newton to |Delta| < 1e-12, as the
reference), "oracle" results 1e-3 (the reference library's own early-stopped loops).
S^3 means are compared up to sign."""
import numpy as np
import pytest

import riemlab
from conftest import assert_near, assert_near_up_to_sign, cases

MAP = 1e-12
LOG_DENSITY = 1e-10
TIGHT = 1e-8
ORACLE = 1e-3
TIGHT_GN = dict(tolerance=1e-12, max_iterations=1000)


def manifold_of(entry):
    m = riemlab.manifold(entry["manifold"])
    assert m.name == entry["manifold"]
    return m


def near_mean(m, actual, expected, tolerance, what):
    if m == riemlab.S3:
        assert_near_up_to_sign(actual, expected, tolerance, what)
    else:
        assert_near(actual, expected, tolerance, what)


@pytest.mark.parametrize("key", ["S2", "S3", "R3", "R1xS2", "R3xS3"])
def test_log_density_matches_the_reference(statistics, key):
    entry = statistics["gaussian_logpdf"][key]
    m = manifold_of(entry)
    for c in cases(entry["cases"]):
        g = riemlab.Gaussian(m, c["mu"], c["sigma"])
        x = np.array(c["x"])
        assert_near(m.log(g.mean, x), c["log_mu_x"], MAP, f"{key} Log_mu(x)")
        assert_near(g.logpdf(x), c["log_pdf"], LOG_DENSITY, f"{key} logpdf")
        assert_near(g.pdf(x), c["pdf"], LOG_DENSITY, f"{key} pdf")
        for i, xi in enumerate(x):  # one point at a time gives floats, the same numbers
            assert isinstance(g.logpdf(xi), float)
            assert abs(g.logpdf(xi) - c["log_pdf"][i]) <= LOG_DENSITY


def regularization_of(key, entry):
    if entry["regularization"] == "None":
        return None
    assert entry["regularization"] == "RegularizationType.SHRINKAGE"
    return riemlab.Regularization.shrinkage(float(key.split("shrinkage_")[1]))


@pytest.mark.parametrize("key", ["S2_unweighted", "S2_weighted", "S2_shrinkage_1e-3", "S3_unweighted",
                                 "R1xS2_unweighted"])
def test_weighted_mle_matches_the_reference(statistics, key):
    entry = statistics["mle"][key]
    m = manifold_of(entry)
    for c in cases(entry["cases"]):
        t = riemlab.Gaussian.mle(m, c["x"], c["weights"], initial=c["init_mu"], **TIGHT_GN)
        assert c["tight"]["converged"] and t.report.converged
        near_mean(m, t.mean, c["tight"]["mu"], TIGHT, f"{key} tight mean")
        assert_near(t.covariance, c["tight"]["sigma_unregularized"], TIGHT, f"{key} tight covariance")
        o = riemlab.Gaussian.mle(m, c["x"], c["weights"], initial=c["init_mu"],
                                 regularization=regularization_of(key, entry))
        near_mean(m, o.mean, c["oracle"]["mu"], ORACLE, f"{key} oracle mean")
        assert_near(o.covariance, c["oracle"]["sigma"], ORACLE, f"{key} oracle covariance")


@pytest.mark.parametrize("key", ["S2_two", "S2_three", "S3_two", "R1xS2_two"])
def test_product_matches_the_reference_with_and_without_transport(statistics, key):
    entry = statistics["product"][key]
    m = manifold_of(entry)
    for c in cases(entry["cases"]):
        factors = [riemlab.Gaussian(m, mu, sigma) for mu, sigma in zip(c["mus"], c["sigmas"])]
        assert c["tight"]["init"] == "mus[0]"
        for transport in (True, False):
            ref = c["tight" if transport else "tight_without_parallel_transport"]
            t = riemlab.product(factors, parallel_transport=transport, **TIGHT_GN)
            assert ref["converged"] and t.report.converged
            near_mean(m, t.mean, ref["mu"], TIGHT, f"{key} mean, transport {transport}")
            assert_near(t.covariance, ref["sigma"], TIGHT, f"{key} covariance, transport {transport}")
        if "oracle" in c:
            o = riemlab.product(factors)
            near_mean(m, o.mean, c["oracle"]["mu"], ORACLE, f"{key} oracle mean")
            assert_near(o.covariance, c["oracle"]["sigma"], ORACLE, f"{key} oracle covariance")


def test_product_of_three_is_joint_not_pairwise(statistics):
    for c in cases(statistics["product"]["S2_three"]["cases"]):
        g = [riemlab.Gaussian(riemlab.S2, mu, s) for mu, s in zip(c["mus"], c["sigmas"])]
        sequential = c["oracle_sequential_(g1*g2)*g3"]
        pairwise = riemlab.product([riemlab.product(g[:2]), g[2]])
        assert_near(pairwise.mean, sequential["mu"], ORACLE, "pairwise mean")
        assert_near(pairwise.covariance, sequential["sigma"], ORACLE, "pairwise covariance")
        joint = riemlab.product(g, **TIGHT_GN)
        assert riemlab.S2.distance(joint.mean, pairwise.mean) > 5e-4
        assert riemlab.S2.distance(joint.mean, sequential["mu"]) > 5e-4


@pytest.mark.parametrize("key", ["R1xS2_time_to_S2", "S2xR1_S2_to_R1", "S2xS2_S2_to_S2", "R1xS3_time_to_S3"])
def test_conditioning_matches_the_reference_with_and_without_transport(statistics, key):
    entry = statistics["conditioning"][key]
    m = manifold_of(entry)
    assert entry["input_index"] == 0 and entry["output_index"] == 1
    out = m.factors[1]
    for c in cases(entry["cases"]):
        joint = riemlab.Gaussian(m, c["mu"], c["sigma"])
        for q in cases(c["queries"]):
            for transport in (True, False):
                ref = q.get("tight" if transport else "tight_without_parallel_transport")
                if ref is None:  # S2 x R1 -> R1: transport is the identity on R1
                    continue
                if ref["converged"]:
                    t = joint.condition(0, q["x_in"], parallel_transport=transport, **TIGHT_GN)
                    assert t.report.converged
                    assert t.manifold == out
                    near_mean(out, t.mean, ref["mu"], TIGHT, f"{key} mean, transport {transport}")
                    assert_near(t.covariance, ref["sigma"], TIGHT, f"{key} covariance")
                else:  # the reference capped its loop: we must report the same failure
                    t = joint.condition(0, q["x_in"], parallel_transport=transport,
                                        max_iterations=ref["iterations"], raise_if_not_converged=False)
                    assert not t.report.converged
                    assert t.report.iterations == ref["iterations"]
            o = joint.condition(0, q["x_in"])
            near_mean(out, o.mean, q["oracle"]["mu"], ORACLE, f"{key} oracle mean")
            assert_near(o.covariance, q["oracle"]["sigma"], ORACLE, f"{key} oracle covariance")


def test_conditioning_many_inputs_at_once_equals_one_at_a_time(statistics):
    entry = statistics["conditioning"]["R1xS2_time_to_S2"]
    m = manifold_of(entry)
    c = entry["cases"][0]
    joint = riemlab.Gaussian(m, c["mu"], c["sigma"])
    values = np.array([q["x_in"] for q in c["queries"]])
    batch = joint.condition(0, values)
    assert len(batch) == len(values)
    for i, v in enumerate(values):
        one = joint.condition(0, v)
        assert np.array_equal(batch.means[i], one.mean)
        assert np.array_equal(batch.covariances[i], one.covariance)
        assert batch[i].report.iterations == one.report.iterations
