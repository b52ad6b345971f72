"""Hostile inputs: none may crash the interpreter, hang, or return a silent NaN. Each gets a Python
exception (the engine's, or TypeError / ValueError / MemoryError from the argument checks)."""
import threading

import numpy as np
import pytest

import riemlab

S2 = riemlab.S2
R1xS2 = riemlab.manifold("R1xS2")
SIGMA = np.array([[0.09, 0.024], [0.024, 0.04]])
G = riemlab.Gaussian(S2, [0, 0, 1], SIGMA)
NAN, INF = float("nan"), float("inf")


@pytest.mark.parametrize("bad", [[NAN, 0, 1], [INF, 0, 0], [0, 0, 0], [1e300, 1e300, 1e300], [1e-300, 0, 0]])
def test_non_points_everywhere_are_domain_errors(bad):
    for call in (lambda: S2.log(bad, [0, 0, 1]), lambda: S2.log([0, 0, 1], bad), lambda: S2.exp(bad, [0, 0]),
                 lambda: S2.action(bad, [0, 0, 1], [0, 0, 1]), lambda: S2.action([0, 0, 1], [0, 0, 1], bad),
                 lambda: S2.transport(bad, [0, 0, 1]), lambda: S2.distance(bad, [0, 0, 1]),
                 lambda: G.logpdf(bad), lambda: G.pdf([[0, 0, 1], bad]), lambda: riemlab.Gaussian(S2, bad, SIGMA),
                 lambda: riemlab.Gaussian.mle(S2, [[0, 0, 1], bad]), lambda: G.transported_to(bad),
                 lambda: riemlab.GMM(S2, [1.0], [G]).predict_proba(bad), lambda: S2.check(bad),
                 lambda: riemlab.TaskParameters.translation(S2, bad)):
        with pytest.raises(riemlab.DomainError):
            call()


def test_nan_and_infinite_tangents_options_and_weights():
    with pytest.raises(riemlab.DomainError):
        S2.exp([0, 0, 1], [INF, 0])
    with pytest.raises(riemlab.DomainError):
        riemlab.R(3).exp([0, 0, 0], [NAN, 0, 0])
    with pytest.raises(riemlab.CovarianceError):
        riemlab.Gaussian(S2, [0, 0, 1], [[NAN, 0], [0, 1]])
    with pytest.raises(riemlab.DataError):
        riemlab.Gaussian.mle(S2, [[0, 0, 1], [0, 1, 0]], [INF, 1])
    with pytest.raises(riemlab.Error):
        riemlab.product([G], tolerance=NAN)
    with pytest.raises(riemlab.Error):
        riemlab.product([G], max_iterations=0)
    with pytest.raises(TypeError):
        riemlab.product([G], max_iterations=2**40)
    with pytest.raises(ValueError):
        riemlab.Regularization.min_eigenvalue(NAN)
    with pytest.raises(riemlab.Error):
        riemlab.GMM.fit(S2, G.sample(50), 2, min_component_weight=NAN)


def test_huge_sizes_are_refused_before_any_allocation():
    with pytest.raises(MemoryError, match=r"sample\(n\) would need .* GB, more than half of this machine's memory"):
        G.sample(10**15)
    with pytest.raises(MemoryError):
        G.sample(2**62)
    with pytest.raises(ValueError, match=r"^n: expected an integer in \[0, 9223372036854775807\], got -1$"):
        G.sample(-1)
    with pytest.raises(ValueError):
        G.sample(2**64)
    with pytest.raises(TypeError):
        G.sample(1.5)
    with pytest.raises(TypeError):
        G.sample("3")
    with pytest.raises(ValueError):
        G.sample(3, seed=-1)
    with pytest.raises(ValueError, match="more than 4096 x 4096"):
        riemlab.figure("fig1a", size=(8192, 8192))
    with pytest.raises(ValueError):
        riemlab.figure("fig1a", size=(0, 100))
    with pytest.raises(TypeError):
        riemlab.figure("fig1a", size=(100,))
    with pytest.raises(riemlab.DataError):
        riemlab.GMM.fit(S2, G.sample(10), 2**31 - 1)
    with pytest.raises(ValueError):
        riemlab.toy_example(points_per_demonstration=10**9)


def test_garbage_arguments_are_type_errors():
    for call in (lambda: riemlab.product(G), lambda: riemlab.product([G, "G"]), lambda: riemlab.product("GG"),
                 lambda: riemlab.GMM(S2, [1.0], [S2]), lambda: G.marginal("0"), lambda: G.condition(None, 0),
                 lambda: riemlab.TpGmm(None, 0), lambda: riemlab.TpGmm([G], 0),
                 lambda: riemlab.Gaussian.mle(S2, [[0, 0, 1]], regularization="shrinkage"),
                 lambda: riemlab.figure("fig1a", size="big"), lambda: riemlab.render(object()),
                 lambda: riemlab.render({"camera": object()}), lambda: riemlab.render({(1, 2): 3})):
        with pytest.raises(TypeError):
            call()


def test_pathological_scene_documents():
    deep = []
    for _ in range(100000):
        deep = [deep]
    with pytest.raises((RecursionError, riemlab.ParseError, ValueError)):
        riemlab.render({"points": deep})
    loop = {}
    loop["self"] = loop
    with pytest.raises(ValueError, match="Circular reference"):
        riemlab.render(loop)
    with pytest.raises(riemlab.ParseError):
        riemlab.render("[" * 100000)
    with pytest.raises((riemlab.JsonError, riemlab.SceneError)):
        riemlab.render([1, 2, 3])
    with pytest.raises(riemlab.ParseError):
        riemlab.render("\x00")


def test_the_cut_locus_and_the_edge_of_the_sphere_tolerance():
    with pytest.raises(riemlab.DomainError, match="cut locus"):
        riemlab.Gaussian(S2, [0, 0, 1], SIGMA).logpdf([0, 0, -1])
    almost = np.array([0, 0, 1 + 0.9e-6])
    assert np.isfinite(G.logpdf(almost))  # within the tolerance: accepted
    with pytest.raises(riemlab.DomainError):
        G.logpdf([0, 0, 1 + 1.1e-6])


def test_non_convergence_is_reported_not_hidden():
    joint = riemlab.Gaussian(R1xS2, np.r_[0.0, S2.project([0.72, 0.0, 0.69])],
                             [[1.0, 0.15, 0.55], [0.15, 0.08, 0.06], [0.55, 0.06, 0.36]])
    out = joint.condition(0, np.linspace(-30, 30, 7), parallel_transport=False, max_iterations=5,
                          raise_if_not_converged=False)
    assert len(out) == 7 and out.iterations.max() <= 5
    assert np.all(np.isfinite(out.means))
    with pytest.raises(riemlab.ConvergenceError):
        joint.condition(0, np.linspace(-30, 30, 7), parallel_transport=False, max_iterations=5)


def test_concurrent_calls_from_threads_give_the_same_results():
    x = G.sample(200000, seed=5)
    expected = G.logpdf(x)
    results, errors = [None] * 4, []

    def work(i):
        try:
            results[i] = G.logpdf(x, threads=2)
            S2.log([0, 0, 1], [0, 0, -1])
        except riemlab.DomainError:
            pass
        except Exception as e:  # pragma: no cover
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    for r in results:
        assert np.array_equal(r, expected)


def test_large_batches_with_many_threads():
    x = G.sample(70000, seed=9)
    expected = S2.log([0, 0, 1], x)
    for threads in (0, 2, 3, 64, 256):
        assert np.array_equal(S2.log([0, 0, 1], x, threads=threads), expected)
    x[65000] = [0, 0, -1]  # the cut locus in a late task: the error of the first bad point
    with pytest.raises(riemlab.DomainError, match=r"^log_many: point 65000: "):
        S2.log([0, 0, 1], x, threads=2)
