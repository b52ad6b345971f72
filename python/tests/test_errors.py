"""The engine's exceptions as Python exceptions: the class hierarchy, and each error raised with
the engine's own message (the texts of engine/*.hpp)."""
import numpy as np
import pytest

import riemlab

S2 = riemlab.S2
R1xS2 = riemlab.manifold("R1xS2")
SIGMA = np.array([[0.09, 0.024], [0.024, 0.04]])


def test_the_hierarchy():
    assert issubclass(riemlab.Error, Exception)
    for cls in (riemlab.DomainError, riemlab.CovarianceError, riemlab.DimensionError, riemlab.DataError,
                riemlab.JsonError, riemlab.SceneError):
        assert issubclass(cls, riemlab.Error) and issubclass(cls, ValueError), cls
        assert not issubclass(cls, RuntimeError)
    assert issubclass(riemlab.ConvergenceError, riemlab.Error)
    assert issubclass(riemlab.ConvergenceError, RuntimeError)
    assert not issubclass(riemlab.ConvergenceError, ValueError)
    assert issubclass(riemlab.ParseError, riemlab.JsonError)
    assert issubclass(riemlab.IoError, riemlab.Error) and issubclass(riemlab.IoError, OSError)
    assert riemlab.DomainError.__module__ == "riemlab"
    assert "cut locus" in riemlab.DomainError.__doc__


def raised(call, cls):
    with pytest.raises(cls) as info:
        call()
    assert type(info.value) is cls
    return str(info.value)


def test_domain_errors_carry_the_engine_messages():
    assert raised(lambda: riemlab.Gaussian(S2, [2.0, 0.0, 0.0], SIGMA), riemlab.DomainError) == (
        "Gaussian on S2: mean: (2, 0, 0) is not a point of S2: its norm is 2 (must be 1 within 1e-06)")
    assert raised(lambda: S2.log([0, 0, 1], [0, 0, -1]), riemlab.DomainError) == (
        "log_many: point 0: S2 Log_g: x = (0, 0, -1) is the antipode of the base point (the cut locus) "
        "g = (0, 0, 1), where no unique logarithm exists")
    assert raised(lambda: S2.exp([0, 0, 1], [[0.1, 0.0], [np.nan, 0.0]]), riemlab.DomainError) == (
        "exp_many: point 1: S2 Exp_g: tangent vector (nan, 0) is not finite")
    assert raised(lambda: riemlab.S3.log([1, 0, 0, 0], [1, 1, 0, 0]), riemlab.DomainError).startswith(
        "log_many: point 0: S3 Log_g: argument q: (1, 1, 0, 0) is not a unit quaternion: its norm is 1.41421356237")
    assert raised(lambda: riemlab.Gaussian(R1xS2, [0, 0, 0, 3], np.eye(3)), riemlab.DomainError) == (
        "Gaussian on R1 x S2: mean: (0, 0, 3) is not a point of S2: its norm is 3 (must be 1 within "
        "1e-06) (factor 1, S2, of R1 x S2)")
    assert raised(lambda: S2.project([0, 0, 0]), riemlab.DomainError) == (
        "project: point 0: (0, 0, 0) has no nearest point on S2")


def test_covariance_errors():
    assert raised(lambda: riemlab.Gaussian(S2, [0, 0, 1], [[1, 0], [0, -1]]), riemlab.CovarianceError) == (
        "Gaussian on S2: covariance [[1, 0], [0, -1]] is not positive definite (smallest eigenvalue -1)")
    assert "is not symmetric" in raised(lambda: riemlab.Gaussian(S2, [0, 0, 1], [[1, 0.5], [0, 1]]),
                                        riemlab.CovarianceError)
    assert "has non-finite entries" in raised(lambda: riemlab.Gaussian(S2, [0, 0, 1], [[np.inf, 0], [0, 1]]),
                                              riemlab.CovarianceError)
    assert raised(lambda: riemlab.Gaussian.mle(S2, [[0, 0, 1], [0, 0, 1]]), riemlab.CovarianceError).startswith(
        "mle: the estimated covariance is singular (degenerate data: points all equal, or fewer than "
        "the dimension allows); use a regularization.")


def test_dimension_errors():
    g2 = riemlab.Gaussian(S2, [0, 0, 1], SIGMA)
    g3 = riemlab.Gaussian(riemlab.S3, [1, 0, 0, 0], np.eye(3))
    assert raised(lambda: riemlab.product([g2, g3]), riemlab.DimensionError) == (
        "gaussians[1]: a Gaussian on S3 among Gaussians on S2")
    assert raised(lambda: riemlab.GMM(S2, [0.5, 0.5], [g2]), riemlab.DimensionError) == (
        "Gmm on S2: 2 priors for 1 components")
    joint = riemlab.Gaussian(R1xS2, [0, 0, 0, 1], np.eye(3) * 0.1)
    assert raised(lambda: joint.condition([0, 1], [0.0, 0, 0, 1]), riemlab.DimensionError) == (
        "condition: inputs: every factor of R1xS2 is an input; at least one must remain as the output")
    assert raised(lambda: joint.condition(2, 0.0), riemlab.DimensionError) == (
        "inputs: R1xS2 has no factor 2 (its factors: 0 (R1), 1 (S2))")
    assert raised(lambda: joint.marginal([1, 0]), riemlab.DimensionError).startswith(
        "factors: list the factors in increasing order")
    assert raised(lambda: g2.condition(0, [0, 0, 1]), riemlab.DimensionError) == (
        "condition: inputs: every factor of S2 is an input; at least one must remain as the output")
    tp = riemlab.TaskParameters.translation(R1xS2, [0, 0, 0, 1])
    assert raised(lambda: riemlab.TpGmm([riemlab.GMM(R1xS2, [1.0], [joint])] * 2, 0).reproduce([tp], 0.5),
                  riemlab.DimensionError) == "TpGmm: 1 task parameters for 2 frames"


def test_run_time_products_check_splits_and_widths_before_any_work():
    m = riemlab.manifold("R1xR3xS3")
    joint = riemlab.Gaussian(m, [0.0, 0, 0, 0, 1, 0, 0, 0], np.eye(7) * 0.1)
    gmm = riemlab.GMM(m, [1.0], [joint])
    # The split is read before the values: garbage values do not matter yet.
    assert raised(lambda: joint.condition([0, 0], "not read"), riemlab.DimensionError) == (
        "inputs: factor 0 is listed twice")
    assert raised(lambda: joint.condition([0, 3], "not read"), riemlab.DimensionError) == (
        "inputs: R1xR3xS3 has no factor 3 (its factors: 0 (R1), 1 (R3), 2 (S3))")
    assert raised(lambda: joint.condition([2, 0], "not read"), riemlab.DimensionError).startswith(
        "inputs: list the factors in increasing order")
    assert raised(lambda: joint.condition([0, 1, 2], "not read"), riemlab.DimensionError) == (
        "condition: inputs: every factor of R1xR3xS3 is an input; at least one must remain as the output")
    assert raised(lambda: riemlab.Gmr(gmm, [1, 1]), riemlab.DimensionError) == "inputs: factor 1 is listed twice"
    assert raised(lambda: gmm.gmr(7), riemlab.DimensionError).startswith("inputs: R1xR3xS3 has no factor 7")
    assert raised(lambda: joint.marginal([2, 2]), riemlab.DimensionError) == "factors: factor 2 is listed twice"
    assert raised(lambda: riemlab.TpGmm([gmm], [0, 0]), riemlab.DimensionError) == "inputs: factor 0 is listed twice"
    # Points of the wrong width, named with the shape expected.
    assert raised(lambda: riemlab.Gaussian(m, np.zeros(7), np.eye(7)), riemlab.DimensionError) == (
        "mean: expected one row of shape (8,) (a point of R1xR3xS3), got shape (7,)")
    assert raised(lambda: riemlab.Gaussian(m, joint.mean, np.eye(8)), riemlab.DimensionError) == (
        "covariance: expected a matrix of shape (7, 7) (a covariance in the tangent space at the mean), "
        "got shape (8, 8)")
    assert raised(lambda: joint.logpdf(np.zeros((5, 7))), riemlab.DimensionError) == (
        "x: expected an array of shape (N, 8) or (8,) (points of R1xR3xS3), got shape (5, 7)")
    assert raised(lambda: joint.condition([0, 2], np.zeros((2, 4))), riemlab.DimensionError) == (
        "values: expected an array of shape (N, 5) or (5,) (points of R1xS3 (the inputs)), got shape (2, 4)")
    assert raised(lambda: m.exp(joint.mean, np.zeros(8)), riemlab.DimensionError) == (
        "v: expected an array of shape (N, 7) or (7,) (tangent vectors of R1xR3xS3), got shape (8,)")
    assert raised(lambda: riemlab.Gmr(gmm, [0, 2]).predict(np.zeros(3)), riemlab.DimensionError).startswith(
        "values: expected an array of shape (N, 5) or (5,) (points of R1xS3 (the inputs))")


def test_data_errors():
    x = [[0, 0, 1], [0, 1, 0]]
    assert raised(lambda: riemlab.Gaussian.mle(S2, x, [1.0, -1.0]), riemlab.DataError) == (
        "mle: weight 1 is -1 (weights must be finite and >= 0)")
    assert raised(lambda: riemlab.Gaussian.mle(S2, x, [0.0, 0.0]), riemlab.DataError) == (
        "mle: the weights sum to zero")
    assert raised(lambda: riemlab.Gaussian.mle(S2, x, [np.nan, 1.0]), riemlab.DataError) == (
        "mle: weight 0 is nan (weights must be finite and >= 0)")
    g = riemlab.Gaussian(S2, [0, 0, 1], SIGMA)
    assert raised(lambda: riemlab.GMM(S2, [0.7, 0.7], [g, g]), riemlab.DataError) == (
        "Gmm on S2: the priors sum to 1.4 (must be 1 within 1e-06)")
    assert raised(lambda: riemlab.GMM.fit(S2, [[0, 0, 1]] * 5, 2), riemlab.DataError).startswith(
        "kmeans: the data have fewer than 2 distinct points")
    assert raised(lambda: riemlab.GMM.fit(S2, [[0, 0, 1]], 3), riemlab.DataError) == (
        "kmeans: 1 data points for 3 clusters (need at least one point per cluster)")
    assert raised(lambda: riemlab.GMM.fit(S2, x, 0), riemlab.DataError) == (
        "kmeans: the number of clusters must be >= 1 (got 0)")
    assert raised(lambda: riemlab.TaskParameters(R1xS2, np.zeros((3, 3)), [0, 0, 0, 1]), riemlab.DataError) == (
        "TaskParameters on R1 x S2: A [[0, 0, 0], [0, 0, 0], [0, 0, 0]] is not invertible")


def test_convergence_errors_and_reports():
    g = [riemlab.Gaussian(S2, [0, 0, 1], SIGMA), riemlab.Gaussian(S2, [0, 0.6, 0.8], SIGMA)]
    message = raised(lambda: riemlab.product(g, tolerance=1e-300, max_iterations=2), riemlab.ConvergenceError)
    assert message.startswith("product: Gauss-Newton did not converge: NOT converged in 2 iterations, "
                              "final |Delta| = ") and message.endswith("(tolerance 1e-300)")
    last = riemlab.product(g, tolerance=1e-300, max_iterations=2, raise_if_not_converged=False)
    assert not last.report.converged and last.report.iterations == 2 and len(last.report.steps) == 2
    assert repr(last.report).startswith("ConvergenceReport(NOT converged in 2 iterations")


def test_option_errors_are_plain_riemlab_errors():
    g = [riemlab.Gaussian(S2, [0, 0, 1], SIGMA)]
    assert raised(lambda: riemlab.product(g, tolerance=0.0), riemlab.Error) == (
        "product: Gauss-Newton needs tolerance > 0 and max_iterations >= 1 (got 0, 100)")
    data = riemlab.Gaussian(S2, [0, 0, 1], SIGMA).sample(50)
    assert raised(lambda: riemlab.GMM.fit(S2, data, 1, max_steps=-1), riemlab.Error).startswith(
        "EM: needs tolerance >= 0, max_steps >= 0")
    with pytest.raises(ValueError, match=r"^threads: expected an integer in \[0, 256\], got -1$"):
        S2.log([0, 0, 1], [0, 0, 1], threads=-1)
    with pytest.raises(ValueError, match=r"shrinkage: expected l in \[0, 1\], got 2"):
        riemlab.Regularization.shrinkage(2.0)


def test_json_and_scene_errors():
    assert raised(lambda: riemlab.render("{"), riemlab.ParseError).startswith("<scene>:1:2:")
    message = raised(lambda: riemlab.render({"bogus": 1}), riemlab.SceneError)
    assert "bogus" in message
    message = raised(lambda: riemlab.render({"gaussians": [{"name": "a", "mean": [0, 0, 1], "covariance": [[1, 0], [0, -1]]}]}),
                     riemlab.SceneError)
    assert message == ("gaussians[0].covariance: Gaussian on S2: covariance [[1, 0], [0, -1]] is not positive "
                       "definite (smallest eigenvalue -1)")
    assert "expected" in raised(lambda: riemlab.render({"camera": {"distance": "far"}}), riemlab.JsonError)
    with pytest.raises(ValueError, match=r"^scene: cannot be written as JSON"):
        riemlab.render({"camera": {"distance": float("nan")}})
    with pytest.raises(ValueError, match=r"^no figure 'fig10' \(the figures: fig1a, fig1b"):
        riemlab.figure("fig10")
    config = {"kind": "figure", "figure": "fig9", "parameters": {"joint": {"mean": {"t": 0, "x": [0, 0, 1]},
              "covariance": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}, "t_range": [-1, 1], "steps": 5}}
    assert raised(lambda: riemlab.figure("fig9", config=config, size=(64, 64)), riemlab.CovarianceError).startswith(
        "<config>: fig9: ")
