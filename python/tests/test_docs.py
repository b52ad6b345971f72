"""The walk-throughs of docs/python.md run as written (every ```python block, in order), and so
does the example of the README's Python section."""
import re

import pytest

from conftest import SOURCE

BLOCKS = re.findall(r"```python\n(.*?)```", (SOURCE / "docs/python.md").read_text(), re.S)
README_PYTHON = (SOURCE / "README.md").read_text().split("\n## Python\n", 1)[-1].split("\n## ", 1)[0]


def test_there_are_walk_throughs():
    assert len(BLOCKS) >= 2


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_walk_through_runs(index, capsys):
    namespace = {}
    exec(compile(BLOCKS[index], f"docs/python.md block {index}", "exec"), namespace)
    printed = capsys.readouterr().out
    assert printed
    if "toy" in namespace:  # Fig. 5: the reproduction equals the C++ example's to rounding
        difference = float(printed.rsplit("apart from the C++ toy example:", 1)[1].split()[0])
        assert difference < 1e-12
    if "with_transport" in namespace:  # Fig. 9: on the geodesic with transport, off it without
        lines = dict(line.split(":", 1) for line in printed.splitlines() if ":" in line)
        assert float(lines["off the geodesic, with transport"]) < 1e-12
        assert float(lines["off the geodesic, without transport"]) > 1e-3
        assert float(lines["apart from the closed form"]) < 1e-12
    if "same" in namespace:  # own demonstrations: the model file reads back, GMR converges
        assert namespace["same"] and namespace["out"].converged.all()
        assert len(namespace["model"].info["fit"]["bic"]) == 5
        assert "priors, means and covariances loaded bit for bit: True" in printed


def test_the_readme_example_runs(capsys):
    blocks = re.findall(r"```python\n(.*?)```", README_PYTHON, re.S)
    assert len(blocks) == 1, "the README's Python section holds one Python example"
    namespace = {}
    exec(compile(blocks[0], "README.md, Python", "exec"), namespace)
    assert capsys.readouterr().out
    assert namespace["image"].shape == (1024, 1024, 4) and namespace["fit"].report.converged
