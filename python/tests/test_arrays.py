"""Arrays in and out: shapes, dtypes (float32 and integers converted, others refused), lists,
non-contiguous and misaligned arrays (copied, same results), empty batches, and messages that name
the argument and the shape expected."""
import numpy as np
import pytest

import riemlab

S2 = riemlab.S2
R1xS2 = riemlab.manifold("R1xS2")
G = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])
SIGMA = np.array([[0.09, 0.024], [0.024, 0.04]])


def points(n, seed=0):
    x = np.random.default_rng(seed).standard_normal((n, 3))
    return x / np.linalg.norm(x, axis=1, keepdims=True)


def test_shapes_batch_and_single():
    x = points(7)
    assert S2.log(G, x).shape == (7, 2)
    assert S2.log(G, x[0]).shape == (2,)
    assert S2.exp(G, np.zeros((7, 2))).shape == (7, 3)
    assert S2.exp(G, [0.0, 0.0]).shape == (3,)
    assert S2.transport(G, x[1]).shape == (2, 2)
    assert S2.transport(x[:4], x[1:5]).shape == (4, 2, 2)
    assert S2.transport(G, x[1], np.ones((5, 2))).shape == (5, 2)
    assert isinstance(S2.distance(G, x[0]), float) and S2.distance(G, x).shape == (7,)
    g = riemlab.Gaussian(S2, G, SIGMA)
    assert isinstance(g.logpdf(x[0]), float) and g.logpdf(x).shape == (7,)
    assert g.mean.shape == (3,) and g.covariance.shape == (2, 2)


def test_width_one_accepts_numbers_and_flat_batches():
    r1 = riemlab.R(1)
    assert r1.log(0.0, 2.0).shape == (1,)            # a number: one point
    assert r1.log(0.0, [2.0]).shape == (1,)          # (1,): one point
    assert r1.log(0.0, [1.0, 2.0, 3.0]).shape == (3, 1)  # (N,), N != 1: N points
    assert r1.log(0.0, np.ones((1, 1))).shape == (1, 1)  # (N, 1): N points
    joint = riemlab.Gaussian(R1xS2, np.r_[0.0, S2.project([0.72, 0.0, 0.69])],
                             [[1.0, 0.15, 0.55], [0.15, 0.08, 0.06], [0.55, 0.06, 0.36]])
    assert isinstance(joint.condition(0, 0.5), riemlab.Gaussian)
    assert len(joint.condition(0, np.linspace(-1, 1, 5))) == 5


def test_float32_and_integer_arrays_are_converted_exactly():
    x32 = points(50).astype(np.float32)  # on S2 within float32 rounding (~1e-7 < 1e-6)
    assert np.array_equal(S2.log(G, x32), S2.log(G, x32.astype(np.float64)))
    g = riemlab.Gaussian(S2, G.astype(np.float32), SIGMA.astype(np.float32))
    assert np.array_equal(g.mean, riemlab.Gaussian(S2, G.astype(np.float32).astype(float), SIGMA.astype(np.float32).astype(float)).mean)
    r3 = riemlab.R(3)
    ints = np.arange(12, dtype=np.int32).reshape(4, 3)
    assert np.array_equal(r3.log(np.zeros(3), ints), ints.astype(float))
    assert np.array_equal(r3.log([0, 0, 0], [[1, 2, 3]]), [[1.0, 2.0, 3.0]])  # lists of ints
    assert np.array_equal(r3.log(np.zeros(3, dtype=np.uint8), np.ones(3, dtype=np.float16)), np.ones(3))
    assert np.array_equal(r3.log(np.zeros(3), np.array([True, False, True])), [1.0, 0.0, 1.0])


@pytest.mark.parametrize("bad, dtype", [
    (np.ones((2, 3), dtype=np.complex128), "complex128"),
    (np.ones((2, 3), dtype=np.longdouble), "float128"),
    (np.array([["a", "b", "c"]]), "<U1"),
    (np.array([[1, 2, 3]], dtype=object), "object"),
])
def test_other_dtypes_are_refused_naming_the_argument(bad, dtype):
    with pytest.raises(TypeError, match=r"^x: expected real numbers \(float64; float32.*converted to float64\), got "
                                        r".*" + dtype):
        S2.log(G, bad)


def test_things_that_are_not_arrays_are_type_errors():
    with pytest.raises(TypeError, match=r"^x: expected real numbers.*got values of dtype <U"):
        S2.log(G, "abc")
    with pytest.raises(TypeError, match=r"^x: cannot be read as an array of numbers"):
        S2.log(G, [[1.0, 0.0, 0.0], [1.0, 0.0]])  # ragged
    with pytest.raises(TypeError, match=r"^x: expected real numbers"):
        S2.log(G, None)


def test_non_contiguous_byteswapped_and_misaligned_arrays_give_the_same_results():
    x = points(101)
    expected = S2.log(G, x)
    fortran = np.asfortranarray(x)
    assert np.array_equal(S2.log(G, fortran), expected)
    strided = np.zeros((101, 6))
    strided[:, ::2] = x
    assert np.array_equal(S2.log(G, strided[:, ::2]), expected)
    every_other = np.repeat(x, 2, axis=0)[::2]
    assert np.array_equal(S2.log(G, every_other), expected)
    assert np.array_equal(S2.log(G, x.astype(">f8")), expected)
    buffer = np.zeros(101 * 3 + 1)
    misaligned = buffer[1:].reshape(101, 3)  # C-contiguous, 8 bytes off 16
    misaligned[:] = x
    assert misaligned.ctypes.data % 16 == 8
    assert np.array_equal(S2.log(G, misaligned), expected)
    v = np.zeros(2 * 101 + 1)[1:].reshape(101, 2)
    v[:] = expected
    assert np.array_equal(S2.exp(G, v), S2.exp(G, expected))
    g = riemlab.Gaussian(S2, G, SIGMA)
    assert np.array_equal(g.logpdf(misaligned), g.logpdf(x))
    assert np.array_equal(g.logpdf(x[::-1]), g.logpdf(x)[::-1])


def test_inputs_are_not_modified_and_outputs_are_fresh():
    x = points(10)
    before = x.copy()
    out = S2.log(G, x)
    assert np.array_equal(x, before)
    out[:] = 0
    assert not np.array_equal(S2.log(G, x), out)
    g = riemlab.Gaussian(S2, G, SIGMA)
    g.mean[:] = 0  # a copy
    assert np.array_equal(g.mean, G / np.linalg.norm(G))


def test_empty_batches():
    empty = np.zeros((0, 3))
    assert S2.log(G, empty).shape == (0, 2)
    assert S2.exp(G, np.zeros((0, 2))).shape == (0, 3)
    assert S2.distance(G, empty).shape == (0,)
    assert S2.project(empty).shape == (0, 3)
    assert riemlab.R(1).log(0.0, np.zeros(0)).shape == (0, 1)
    g = riemlab.Gaussian(S2, G, SIGMA)
    assert g.logpdf(empty).shape == (0,)
    assert g.sample(0).shape == (0, 3)
    joint = riemlab.Gaussian(R1xS2, [0.0, 0.0, 0.0, 1.0], np.eye(3) * 0.1)
    assert len(joint.condition(0, np.zeros((0, 1)))) == 0
    assert joint.condition(0, np.zeros((0, 1))).means.shape == (0, 4 - 1)
    gmm = riemlab.GMM(S2, [1.0], [g])
    assert gmm.predict_proba(empty).shape == (0, 1)
    assert riemlab.Gmr(riemlab.GMM(R1xS2, [1.0], [joint]), 0).predict(np.zeros((0, 1))).means.shape == (0, 3)
    with pytest.raises(riemlab.DataError, match=r"^mle: no data points$"):
        riemlab.Gaussian.mle(S2, empty)
    with pytest.raises(riemlab.DataError, match=r"^kmeans: 0 data points for 2 clusters"):
        riemlab.GMM.fit(S2, empty, 2)
    with pytest.raises(riemlab.DataError, match=r"^init_time_based: no data points$"):
        riemlab.GMM.fit(R1xS2, np.zeros((0, 4)), 2, init="time")
    with pytest.raises(riemlab.DataError, match=r"^TpGmm::reproduce: no inputs$"):
        riemlab.TpGmm([riemlab.GMM(R1xS2, [1.0], [joint])], 0).reproduce(
            [riemlab.TaskParameters.translation(R1xS2, [0.0, 0.0, 0.0, 1.0])], np.zeros((0, 1)))
    with pytest.raises(riemlab.DataError, match=r"^product: no Gaussians to multiply$"):
        riemlab.product([])


@pytest.mark.parametrize("call, message", [
    (lambda: S2.log(G, np.ones((4, 2))), r"^x: expected an array of shape \(N, 3\) or \(3,\) \(points of S2\), got shape \(4, 2\)$"),
    (lambda: S2.log(np.ones((2, 2)), np.ones((2, 3))), r"^g: expected an array of shape \(N, 3\) or \(3,\) \(points of S2\), got shape \(2, 2\)$"),
    (lambda: S2.exp(G, np.ones(3)), r"^v: expected an array of shape \(N, 2\) or \(2,\) \(tangent vectors of S2\), got shape \(3,\)$"),
    (lambda: S2.log(G, np.ones((2, 3, 1))), r"got shape \(2, 3, 1\)$"),
    (lambda: S2.log(np.ones((3, 3)), np.ones((2, 3))), r"^g has 3 rows but x has 2"),
    (lambda: S2.action(np.ones((2, 3)), G, G), r"^g: expected one row of shape \(3,\) \(a point of S2\), got shape \(2, 3\)$"),
    (lambda: riemlab.Gaussian(S2, G, np.eye(3)), r"^covariance: expected a matrix of shape \(2, 2\) \(a covariance in the tangent space at the mean\), got shape \(3, 3\)$"),
    (lambda: riemlab.Gaussian(S2, [0.0, 1.0], SIGMA), r"^mean: expected one row of shape \(3,\)"),
    (lambda: riemlab.Gaussian.mle(S2, points(5), [1.0, 2.0]), r"^weights: expected a vector of shape \(5,\) \(one weight per point\), got shape \(2,\)$"),
    (lambda: riemlab.Gaussian(R1xS2, [0, 0, 0, 1], np.eye(3)).condition(0, np.ones((2, 3))),
     r"^values: expected an array of shape \(N, 1\), \(N,\) or \(1,\), or a number \(points of R1 \(the inputs\)\), got shape \(2, 3\)$"),
])
def test_wrong_shapes_name_the_argument_and_the_expected_shape(call, message):
    with pytest.raises(riemlab.DimensionError, match=message):
        call()
