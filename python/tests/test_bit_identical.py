"""Python results equal the C++ results bit for bit on the same inputs.

The C++ side is python/tests/crosscheck.cpp (the engine called as a C++ user calls it; inputs and
results written as shortest round-trip JSON) and the engine's own toy example
(riemlab::toy::make_toy_example, through riemlab.toy_example()); the Python side recomputes every
result from the same inputs through the module. Compared with == (assert_identical)."""
import math

import numpy as np
import pytest

import riemlab
from conftest import assert_identical

R1xS2 = riemlab.manifold("R1xS2")
R3xS3 = riemlab.manifold("R3xS3")


def gaussian_of(m, g):
    return riemlab.Gaussian(m, g["mean"], g["covariance"])


def same_gaussian(actual, expected, what):
    assert_identical(actual.mean, expected["mean"], what + " mean")
    assert_identical(actual.covariance, expected["covariance"], what + " covariance")
    if "report" in expected:
        assert actual.report.iterations == expected["report"]["iterations"], what
        assert actual.report.final_step == expected["report"]["final_step"], what
        assert actual.report.converged == expected["report"]["converged"], what


def same_gmm(actual, expected, what):
    assert_identical(actual.priors, expected["priors"], what + " priors")
    for k, c in enumerate(expected["components"]):
        same_gaussian(actual[k], c, f"{what} component {k}")


@pytest.mark.parametrize("threads", [1, 2, 0])
def test_s2_maps(crosscheck, threads):
    c = crosscheck["s2_maps"]
    s2 = riemlab.S2
    assert_identical(s2.log(c["g"], c["x"], threads=threads), c["log"], "log")
    assert_identical(s2.exp(c["g"], c["v"], threads=threads), c["exp"], "exp")
    assert_identical(s2.distance(c["g"], c["x"]), c["distance"], "distance")
    assert_identical(s2.action(c["g"], c["h"], np.array(c["x"])[:50]), c["action"], "action")
    assert_identical(s2.transport(c["g"], c["h"]), c["transport"], "transport")


def test_s2_gaussian_logpdf_pdf_sample_mle(crosscheck):
    c = crosscheck["s2_gaussian"]
    g = gaussian_of(riemlab.S2, c["gaussian"])
    assert_identical(g.logpdf(c["x"]), c["logpdf"], "logpdf")
    assert_identical(g.logpdf(c["x"], threads=2), c["logpdf"], "logpdf, 2 threads")
    assert_identical(g.pdf(c["x"]), c["pdf"], "pdf")
    samples = g.sample(1000, seed=42)
    assert_identical(samples, c["samples_seed_42"], "sample(1000, seed=42)")
    same_gaussian(riemlab.Gaussian.mle(riemlab.S2, samples, c["weights"]), c["mle_weighted"], "mle")
    same_gaussian(riemlab.Gaussian.mle(riemlab.S2, samples,
                                       regularization=riemlab.Regularization.shrinkage(1e-3)),
                  c["mle_shrinkage"], "mle, shrinkage")


def test_s2_products(crosscheck):
    c = crosscheck["s2_products"]
    g = [gaussian_of(riemlab.S2, x) for x in c["gaussians"]]
    same_gaussian(riemlab.product(g[:2]), c["product2"], "product of 2")
    same_gaussian(riemlab.product(g), c["product3"], "product of 3")
    same_gaussian(riemlab.product(g, parallel_transport=False), c["product3_without_transport"],
                  "product of 3 without transport")


def test_r1xs2_conditioning_with_and_without_transport(crosscheck):
    c = crosscheck["r1xs2_conditioning"]
    joint = gaussian_of(R1xS2, c["joint"])
    same_gaussian(joint.marginal(1), c["marginal_1"], "marginal")
    for key, transport in (("with_transport", True), ("without_transport", False)):
        expected = c[key]
        if all("error" not in e for e in expected):
            batch = joint.condition(0, np.array(c["t"]), parallel_transport=transport,
                                    raise_if_not_converged=False)
            for i, e in enumerate(expected):
                same_gaussian(batch[i], e, f"{key} t = {c['t'][i]}")
        for t, e in zip(c["t"], expected):  # one at a time, errors included
            if "error" in e:
                with pytest.raises(riemlab.ConvergenceError):
                    joint.condition(0, t, parallel_transport=transport, raise_if_not_converged=False)
            else:
                same_gaussian(joint.condition(0, t, parallel_transport=transport,
                                              raise_if_not_converged=False), e, f"{key} t = {t}")


def test_r3xs3_maps_sample_mle_condition(crosscheck):
    c = crosscheck["r3xs3"]
    assert_identical(R3xS3.log(c["g"], c["x"]), c["log_pairs"], "log, one base per row")
    assert_identical(R3xS3.log(c["g"][0], c["x"]), c["log_at_first"], "log at one base")
    assert_identical(R3xS3.transport(c["g"][0], c["g"][1]), c["transport_0_1"], "transport")
    g = gaussian_of(R3xS3, c["gaussian"])
    samples = g.sample(300, seed=7)
    assert_identical(samples, c["samples_seed_7"], "sample(300, seed=7)")
    same_gaussian(riemlab.Gaussian.mle(R3xS3, samples), c["mle"], "mle")
    same_gaussian(g.condition(0, np.array(c["x"][1][:3])), c["condition_on_0"], "condition")


def test_mixtures_kmeans_em_gmr(crosscheck):
    c = crosscheck["mixtures"]
    data = riemlab.toy_example()["local_data"][0]
    kmeans = riemlab.GMM.kmeans(R1xS2, data, 3, seed=11)
    same_gmm(kmeans, c["kmeans_seed_11"], "k-means")
    fit = kmeans.em(data)
    same_gmm(fit, c["em"], "EM")
    assert_identical(fit.report.average_log_likelihood, c["em_trace"], "EM trace")
    assert fit.report.steps == c["em_steps"]
    same_gmm(riemlab.GMM.fit(R1xS2, data, 3, init="kmeans++", seed=11), c["em"], "GMM.fit")
    assert_identical(fit.predict_proba(data).ravel(), c["responsibilities"], "predict_proba")
    assert_identical(fit.logpdf(data), c["logpdf"], "logpdf")
    predictions = riemlab.Gmr(fit, 0).predict(np.array(c["gmr_t"]))
    for i, e in enumerate(c["gmr"]):
        same_gaussian(predictions[i], e, f"GMR {i}")
        assert_identical(predictions[i].responsibilities, e["responsibilities"], f"GMR h {i}")


def test_r1xr3xs3_a_product_no_compile_time_type_names(crosscheck):
    """The run-time engine on R1xR3xS3 from C++ (crosscheck.cpp) and from Python: sampling, MLE,
    conditioning on [0] and [0, 2], k-means++, EM and GMR, bit for bit."""
    c = crosscheck["r1xr3xs3"]
    m = riemlab.manifold("R1xR3xS3")
    g = gaussian_of(m, c["gaussian"])
    samples = g.sample(300, seed=5)
    assert_identical(samples, c["samples_seed_5"], "sample(300, seed=5)")
    same_gaussian(riemlab.Gaussian.mle(m, samples), c["mle"], "mle")
    for inputs, values, key in (([0], c["t"], "condition_on_0"), ([0, 2], c["time_and_rotation"], "condition_on_0_2")):
        batch = g.condition(inputs, np.array(values))
        for i, e in enumerate(c[key]):
            same_gaussian(batch[i], e, f"{key} {i}")
    kmeans = riemlab.GMM.kmeans(m, samples, 2, seed=3)
    same_gmm(kmeans, c["kmeans_seed_3"], "k-means")
    fit = kmeans.em(samples)
    same_gmm(fit, c["em"], "EM")
    assert_identical(fit.report.average_log_likelihood, c["em_trace"], "EM trace")
    predictions = riemlab.Gmr(fit, 0).predict(np.array(c["t"]))
    for i, e in enumerate(c["gmr_on_0"]):
        same_gaussian(predictions[i], e, f"GMR {i}")
        assert_identical(predictions[i].responsibilities, e["responsibilities"], f"GMR h {i}")


def start_and_end_frames(start, end):
    """riemlab::toy::start_and_end_frames, in Python (math.* is the same libm as std::)."""
    s2 = riemlab.S2

    def frame_at(origin, direction):
        theta = math.atan2(direction[1], direction[0])
        a = np.eye(3)
        a[1:, 1:] = [[math.cos(theta), -math.sin(theta)], [math.sin(theta), math.cos(theta)]]
        return riemlab.TaskParameters(R1xS2, a, np.r_[0.0, origin])

    return [frame_at(start, s2.log(start, end)), frame_at(end, -s2.log(end, start))]


def test_toy_example_learnt_and_reproduced_in_python_equals_cpp():
    """Fig. 5: the C++ toy example's demonstrations and frames; local data, EM, the new frames
    and the TP-GMM reproduction done from Python."""
    toy = riemlab.toy_example()
    demos, frames = toy["demonstrations"], toy["demo_frames"]
    local = [np.concatenate([f[j].to_local(d) for f, d in zip(frames, demos)]) for j in range(2)]
    assert_identical(local, toy["local_data"], "local data")
    models = [riemlab.GMM.fit(R1xS2, x, 3, init="time",
                              regularization=riemlab.Regularization.min_eigenvalue(1e-6)) for x in local]
    for ours, theirs in zip(models, toy["local_models"]):
        assert_identical(ours.priors, theirs.priors, "priors")
        assert_identical(ours.means, theirs.means, "means")
        assert_identical(ours.covariances, theirs.covariances, "covariances")
        assert_identical(ours.report.average_log_likelihood, theirs.report.average_log_likelihood, "EM trace")
    # ToyExampleOptions' new_start and new_end.
    new = start_and_end_frames(riemlab.S2.exp_e([-0.2, 0.7]), riemlab.S2.exp_e([0.75, -0.1]))
    for ours, theirs in zip(new, toy["new_frames"]):
        assert_identical(ours.A, theirs.A, "new frame A")
        assert_identical(ours.b, theirs.b, "new frame b")
    reproduction = riemlab.TpGmm(models, 0).reproduce(new, toy["times"])
    expected = toy["reproduction"]
    for j in range(2):
        assert_identical(reproduction.global_models[j].means, expected.global_models[j].means, "moved GMM")
        assert_identical(reproduction.frame_gmr[j].means, expected.frame_gmr[j].means, f"frame {j} GMR")
        assert_identical(reproduction.frame_gmr[j].covariances, expected.frame_gmr[j].covariances, "GMR")
    assert_identical(reproduction.product.means, expected.product.means, "reproduction means")
    assert_identical(reproduction.product.covariances, expected.product.covariances, "covariances")
    assert_identical(reproduction.product.iterations, expected.product.iterations, "iterations")
