"""The gmr, tp_transform_R1xS2, tpgmm_reproduction_R1xS2 and em_R1xS2 entries of statistics.json
through the Python API, at the tolerances of tests/mixture/test_mixture_reference.cpp: closed forms
1e-10, "tight" 1e-8, "oracle" 1e-3 (3e-3 for the oracle's TP-GMM product), EM after the
initialisation and after one step 1e-10, the final EM model 1e-3 (1e-8 with the reference's
extra M step)."""
import numpy as np
import pytest

import riemlab
from conftest import assert_near, assert_near_up_to_sign, cases

CLOSED_FORM = 1e-10
TIGHT = 1e-8
ORACLE = 1e-3
ORACLE_PRODUCT = 3e-3
REFERENCE_MLE = 1e-4
# The reference's GMR: tight loops, and its shortcut for components with h_i < 1e-5.
TIGHT_GMR = dict(tolerance=1e-12, max_iterations=200, marginal_below=1e-5)

R1xS2 = riemlab.manifold("R1xS2")


def gmm_of(m, g):
    return riemlab.GMM(m, g["priors"], [riemlab.Gaussian(m, mu, s) for mu, s in zip(g["mus"], g["sigmas"])])


def gmm_difference(a, b):
    assert len(a) == len(b)
    return max(np.max(np.abs(a.priors - b.priors)), np.max(np.abs(a.means - b.means)),
               np.max(np.abs(a.covariances - b.covariances)))


def test_tp_transform_equals_the_reference_per_component(statistics):
    for c in cases(statistics["tp_transform_R1xS2"]["cases"]):
        frame = riemlab.TaskParameters(R1xS2, c["A"], c["b"])
        moved = frame.to_global(gmm_of(R1xS2, c["gmm"]))
        expected = gmm_of(R1xS2, c["result"])
        assert_near(moved.priors, expected.priors, 1e-15, "priors")
        assert_near(moved.means, expected.means, CLOSED_FORM, "means")
        assert_near(moved.covariances, expected.covariances, CLOSED_FORM, "covariances")
        for k in range(len(moved)):  # one Gaussian at a time: the same
            g = frame.to_global(gmm_of(R1xS2, c["gmm"])[k])
            assert np.array_equal(g.mean, moved.means[k])


@pytest.mark.parametrize("key", ["R1xS2", "R1xS3"])
def test_gmr_equals_the_reference(statistics, key):
    e = statistics["gmr"][key]
    m = riemlab.manifold(key)
    assert e["input_index"] == 0 and e["output_index"] == 1
    for c in cases(e["cases"]):
        gmm = gmm_of(m, c["gmm"])
        assert len(gmm) == e["K"]
        gmr = riemlab.Gmr(gmm, 0, **TIGHT_GMR)
        assert gmr.input == riemlab.R(1) and gmr.output == m.factors[1]
        queries = cases(c["queries"])
        batch = gmr.predict(np.array([q["t"] for q in queries]))
        assert len(batch) == len(queries)
        for i, q in enumerate(queries):
            r = batch[i]
            what = f"{key} t = {q['t']}"
            assert_near(r.responsibilities, q["h"], CLOSED_FORM, what + " h")
            near = assert_near_up_to_sign if key == "R1xS3" else assert_near
            near(r.mean, q["tight"]["mu"], TIGHT, what + " tight mean")
            assert_near(r.covariance, q["tight"]["sigma"], TIGHT, what + " tight covariance")
            assert r.report.converged
            assert r.report.iterations <= q["tight"]["iterations_mean"] + 1
            near(r.mean, q["oracle"]["mu"], ORACLE, what + " oracle mean")
            assert_near(r.covariance, q["oracle"]["sigma"], ORACLE, what + " oracle covariance")
            single = gmr.predict(q["t"])  # one input: one Gaussian, the same numbers
            assert np.array_equal(single.mean, r.mean)
        assert_near(batch.responsibilities, [q["h"] for q in queries], CLOSED_FORM, "all h")


def test_tpgmm_reproduction_equals_the_reference(statistics):
    for c in cases(statistics["tpgmm_reproduction_R1xS2"]["cases"]):
        local = [gmm_of(R1xS2, f["gmm_local"]) for f in c["frames"]]
        frames = [riemlab.TaskParameters(R1xS2, f["A"], f["b"]) for f in c["frames"]]
        times = np.array([s["t"] for s in c["steps"]])
        model = riemlab.TpGmm(local, 0, **TIGHT_GMR)
        out = model.reproduce(frames, times)
        for j, f in enumerate(c["frames"]):
            assert gmm_difference(out.global_models[j], gmm_of(R1xS2, f["gmm_global"])) <= CLOSED_FORM
        for s, step in enumerate(c["steps"]):
            for kind in ("tight", "oracle"):
                tol = TIGHT if kind == "tight" else ORACLE
                product_tol = TIGHT if kind == "tight" else ORACLE_PRODUCT
                r = step[kind]
                for j in range(len(frames)):
                    what = f"step {s}, {kind}, frame {j}"
                    assert_near(out.frame_gmr[j].means[s], r["gmr_frame"][j]["mu"], tol, what)
                    assert_near(out.frame_gmr[j].covariances[s], r["gmr_frame"][j]["sigma"], tol, what)
                assert_near(out.product.means[s], r["product"]["mu"], product_tol, f"step {s} product")
                assert_near(out.product.covariances[s], r["product"]["sigma"], product_tol, f"step {s}")


def reference_initial_gmm(data, k):
    return riemlab.GMM.time_based(R1xS2, data, k, regularization=riemlab.Regularization.shrinkage(1e-3),
                                  bins="reference", start=R1xS2.origin, tolerance=REFERENCE_MLE)


REFERENCE_EM = dict(tolerance=1e-5, max_steps=100, min_steps=5,
                    regularization=riemlab.Regularization.shrinkage(1e-3), mle_tolerance=REFERENCE_MLE)


def test_em_settings_are_the_ones_reproduced(statistics):
    assert statistics["em_R1xS2"]["settings"] == (
        "init_time_based(t, data, reg_lambda=1e-3, SHRINKAGE); fit(data, convthres=1e-5, "
        "maxsteps=100, minsteps=5, reg_lambda=1e-3, SHRINKAGE)")


def test_em_initialisation_and_one_step_equal_the_reference(statistics):
    e = statistics["em_R1xS2"]
    for c in cases(e["cases"]):
        data = np.array(c["data"])
        assert len(data) == c["n_demos"] * c["points_per_demo"]
        init = reference_initial_gmm(data, e["K"])
        assert gmm_difference(init, gmm_of(R1xS2, c["after_init_time_based"])) <= CLOSED_FORM
        step = init.em(data, **{**REFERENCE_EM, "max_steps": 1})
        assert step.report.steps == 1
        assert gmm_difference(step, gmm_of(R1xS2, c["after_1_em_step"])) <= CLOSED_FORM
        # The reference's trace holds the NEGATIVE average log-likelihood.
        trace = step.report.average_log_likelihood
        assert abs(trace[0] + c["avg_neg_loglik_trace"][0]) <= 1e-10
        assert abs(trace[1] + c["avg_neg_loglik_trace"][1]) <= 1e-10


def test_em_to_convergence_equals_the_reference_trace_and_final_model(statistics):
    e = statistics["em_R1xS2"]
    for c in cases(e["cases"]):
        data = np.array(c["data"])
        fit = reference_initial_gmm(data, e["K"]).em(data, **REFERENCE_EM)
        assert fit.report.converged and fit.report.stop == "converged"
        ours = fit.report.average_log_likelihood
        ref = -np.array(c["avg_neg_loglik_trace"])
        assert len(ours) == len(ref) + 1  # the reference does not keep its last likelihood
        assert_near(ours[:len(ref)], ref, 1e-10, "trace")
        assert np.all(np.diff(ours) >= 0)
        expected = gmm_of(R1xS2, c["final"])
        assert gmm_difference(fit, expected) <= ORACLE
        extra = fit.em(data, **{**REFERENCE_EM, "max_steps": 1})
        assert gmm_difference(extra, expected) <= TIGHT
