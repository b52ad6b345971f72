"""riemlab.figure and riemlab.render: the same pixels and numbers as the `riemlab` program writes
(`riemlab figures`, `riemlab render`) for the same figure or scene at the same size, and the Fig. 9
numbers equal to the Python API's conditioning of the same Gaussian."""
import json
import subprocess

import numpy as np
import pytest

import riemlab
from conftest import SOURCE, assert_identical, read_png


def test_the_figure_list():
    names = [name for name, _ in riemlab.figures()]
    assert names[:2] == ["fig1a", "fig1b"] and names[15] == "fig9" and len(names) == 18
    assert names[16:] == ["s2_tracking", "spd_gmr"]  # beyond the paper, after its figures
    assert all(caption for _, caption in riemlab.figures())


@pytest.mark.parametrize("name", ["fig3a", "fig5c", "fig9"])
def test_figure_equals_what_the_program_writes(tmp_path, program, name):
    subprocess.run([str(program), "figures", "--only", name, "--size", "320x256", "--out", str(tmp_path),
                    "--quiet"], check=True, capture_output=True)
    image, numbers = riemlab.figure(name, size=(320, 256))
    assert image.shape == (256, 320, 4) and image.dtype == np.uint8
    assert np.array_equal(image, read_png(tmp_path / f"{name}.png"))
    assert numbers == json.loads((tmp_path / f"{name}.json").read_text())


def test_render_equals_what_the_program_writes(tmp_path, program):
    scene = SOURCE / "assets/scenes/product_of_three.json"
    out = tmp_path / "p.png"
    subprocess.run([str(program), "render", str(scene), "-o", str(out), "--size", "200x150"], check=True,
                   capture_output=True)
    expected = read_png(out)
    document = json.loads(scene.read_text())
    assert np.array_equal(riemlab.render(document, size=(200, 150)), expected)
    assert np.array_equal(riemlab.render(scene.read_text(), size=(200, 150)), expected)  # JSON text
    small = dict(document, size=[96, 64])
    assert riemlab.render(small).shape == (64, 96, 4)


def test_a_figure_scene_renders_as_the_figure():
    config = json.loads((SOURCE / "assets/figures/fig1a.json").read_text())
    image, _ = riemlab.figure("fig1a", size=(128, 128), config=config)
    assert np.array_equal(riemlab.render(config, size=(128, 128)), image)
    assert np.array_equal(riemlab.figure("fig1a", size=(128, 128))[0], image)


def test_fig9_numbers_equal_the_python_conditioning():
    config = json.loads((SOURCE / "assets/figures/fig9.json").read_text())
    config["parameters"]["steps"] = 7
    image, numbers = riemlab.figure("fig9", size=(64, 64), config=config)
    p = config["parameters"]
    x = riemlab.S2.project(p["joint"]["mean"]["x"])  # as the figure reads a direction: x / |x|
    joint = riemlab.Gaussian(riemlab.manifold("R1xS2"), np.r_[p["joint"]["mean"]["t"], x],
                             p["joint"]["covariance"])
    t = np.array(numbers["t"])
    assert len(t) == 7
    with_transport = joint.condition(0, t)
    assert_identical(with_transport.means, [e["mean"] for e in numbers["with_transport"]["means"]], "with transport")
    for i, e in enumerate(numbers["without_transport"]["means"]):
        if "mean" in e:
            c = joint.condition(0, t[i], parallel_transport=False, raise_if_not_converged=False)
            assert_identical(c.mean, e["mean"], f"without transport, t = {t[i]}")
            assert c.report.iterations == e["report"]["iterations"]
    assert_identical(joint.marginal(1).mean, numbers["marginal_x"]["mean"], "marginal")
