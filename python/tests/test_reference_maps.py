"""Every case of manifold_maps.json through the Python API, at the C++ tests' tolerance
(tests/engine/test_reference_maps.cpp): the maps of Table I are closed forms, 1e-12. S^3 maps are
compared exactly as given (same conventions as the reference: w first, acos* logarithm)."""
import numpy as np
import pytest

import riemlab
from conftest import assert_near, cases

MAP_TOLERANCE = 1e-12


@pytest.mark.parametrize("name, point", [("S2", "x"), ("S3", "q")])
def test_sphere_maps_match_the_reference(maps, name, point):
    m = riemlab.manifold(name)
    entry = maps[name]
    for c in cases(entry["exp_e"]):
        assert_near(m.exp_e(c["v"]), c[point], MAP_TOLERANCE, f"{name} exp_e {c}")
        assert_near(m.exp(m.origin, c["v"]), c[point], MAP_TOLERANCE, f"{name} exp at e")
    for c in cases(entry["log_e"]):
        assert_near(m.log_e(c[point]), c["v"], MAP_TOLERANCE, f"{name} log_e")
        assert_near(m.log(m.origin, c[point]), c["v"], MAP_TOLERANCE, f"{name} log at e")
    for c in cases(entry["exp_g"]):
        assert_near(m.exp(c["g"], c["v"]), c[point], MAP_TOLERANCE, f"{name} exp_g")
    for c in cases(entry["log_g"]):
        assert_near(m.log(c["g"], c[point]), c["v"], MAP_TOLERANCE, f"{name} log_g")
    for c in cases(entry["action"]):
        assert_near(m.action(c["g"], c["h"], c["p"]), c["result"], MAP_TOLERANCE, f"{name} action")
    for c in cases(entry["parallel_transport"]):
        assert_near(m.transport(c["g"], c["h"]), c["R"], MAP_TOLERANCE, f"{name} transport")
        assert_near(m.transport(c["g"], c["h"], c["v"]), c["v_transported"], MAP_TOLERANCE,
                    f"{name} transported v")


def test_sphere_maps_as_one_batch_equal_the_reference(maps):
    """The same cases stacked into batches (the batch kernels), per-row bases for exp_g/log_g."""
    s2 = riemlab.S2
    c = cases(maps["S2"]["log_g"])
    g = np.array([x["g"] for x in c])
    x = np.array([x["x"] for x in c])
    assert_near(s2.log(g, x), [x["v"] for x in c], MAP_TOLERANCE, "S2 log_g rows")
    c = cases(maps["S2"]["log_e"])
    assert_near(s2.log_e(np.array([x["x"] for x in c])), [x["v"] for x in c], MAP_TOLERANCE, "S2 log_e batch")
    c = cases(maps["S2"]["exp_e"])
    assert_near(s2.exp_e(np.array([x["v"] for x in c])), [x["x"] for x in c], MAP_TOLERANCE, "S2 exp_e batch")
    c = cases(maps["S2"]["parallel_transport"])
    r = s2.transport(np.array([x["g"] for x in c]), np.array([x["h"] for x in c]))
    assert_near(r, [x["R"] for x in c], MAP_TOLERANCE, "S2 transport rows")


def test_s3_log_g_of_negative_dot_cases_is_also_log_g_of_minus_q(maps):
    negative = 0
    for c in cases(maps["S3"]["log_g"]):
        g, q = np.array(c["g"]), np.array(c["q"])
        negative += g.dot(q) < 0
        assert_near(riemlab.S3.log(g, -q), c["v"], MAP_TOLERANCE, "S3 log_g(-q)")
    assert negative >= 1  # the reference exercises the negative-dot branch


def test_r3_maps_match_the_reference(maps):
    r3 = riemlab.R(3)
    for c in cases(maps["R3"]["all"]):
        assert_near(r3.exp(c["g"], c["v"]), c["exp_g_v"], MAP_TOLERANCE, "R3 exp")
        assert_near(r3.log(c["g"], c["x"]), c["log_g_x"], MAP_TOLERANCE, "R3 log")
        assert_near(r3.action(c["g"], c["h"], c["x"]), c["action_x_g_h"], MAP_TOLERANCE, "R3 action")
        assert_near(r3.transport(c["g"], c["h"]), c["R"], MAP_TOLERANCE, "R3 transport")


def test_r3xs3xs2xr1_maps_match_the_reference_factor_by_factor(maps):
    entry = maps["R3xS3xS2xR1"]
    p = riemlab.manifold("R3xS3xS2xR1")
    assert p.name == entry["manifold"]
    assert p == riemlab.R(3) * riemlab.S3 * riemlab.S2 * riemlab.R(1)
    for c in cases(entry["cases"]):
        x = p.exp(c["g"], c["v"])
        assert_near(x, c["exp_g_v"], MAP_TOLERANCE, "product exp")
        assert_near(p.log(c["g"], x), c["log_g_of_exp"], MAP_TOLERANCE, "product log at g")
        assert_near(p.log(c["h"], x), c["log_h_of_exp"], MAP_TOLERANCE, "product log at h")
        assert_near(p.transport(c["g"], c["h"]), c["R_g_to_h"], MAP_TOLERANCE, "product transport")
