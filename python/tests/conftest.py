"""Shared fixtures of the Python tests: the reference numbers, the C++ crosscheck results, the
`riemlab` program, and comparisons that print both values and the largest difference.

ctest sets RIEMLAB_REFERENCE_DIR (the same folder the C++ tests read), RIEMLAB_CROSSCHECK (the
C++ helper), RIEMLAB_PROGRAM (build/app/riemlab) and RIEMLAB_SOURCE_DIR; run by hand, the paths
default to the source tree and build/.
"""
import json
import os
import pathlib
import struct
import subprocess
import zlib

import numpy as np
import pytest

SOURCE = pathlib.Path(os.environ.get("RIEMLAB_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BUILD = SOURCE / "build"


def _path(variable, default):
    return pathlib.Path(os.environ.get(variable, default))


@pytest.fixture(scope="session")
def maps():
    return json.loads((_path("RIEMLAB_REFERENCE_DIR", SOURCE / "tests/reference") / "manifold_maps.json").read_text())


@pytest.fixture(scope="session")
def statistics():
    return json.loads((_path("RIEMLAB_REFERENCE_DIR", SOURCE / "tests/reference") / "statistics.json").read_text())


@pytest.fixture(scope="session")
def crosscheck():
    """What the C++ helper python/tests/crosscheck.cpp computes (inputs and results)."""
    program = _path("RIEMLAB_CROSSCHECK", BUILD / "python/riemlab_python_crosscheck")
    out = subprocess.run([str(program)], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


@pytest.fixture(scope="session")
def program():
    """The riemlab command-line program of the same build."""
    return _path("RIEMLAB_PROGRAM", BUILD / "app/riemlab")


def cases(entry):
    """The entry's cases; an empty list would let a test pass vacuously."""
    assert len(entry) > 0
    return entry


def assert_near(actual, expected, tolerance, what=""):
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape, f"{what}: shape {actual.shape} != {expected.shape}"
    difference = float(np.max(np.abs(actual - expected))) if actual.size else 0.0
    assert difference <= tolerance, (
        f"{what}: largest difference {difference:.3g} > {tolerance:g}\n actual   {actual.tolist()}\n"
        f" expected {expected.tolist()}")


def assert_near_up_to_sign(actual, expected, tolerance, what=""):
    """For unit quaternions: q and -q are the same rotation."""
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    difference = min(np.max(np.abs(actual - expected)), np.max(np.abs(actual + expected)))
    assert difference <= tolerance, f"{what}: {actual.tolist()} vs +-{expected.tolist()} ({difference:.3g})"


def assert_identical(actual, expected, what=""):
    """Bit for bit: same shape, same doubles (NaN nowhere)."""
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape, f"{what}: shape {actual.shape} != {expected.shape}"
    differ = np.flatnonzero(actual.ravel() != expected.ravel())
    assert differ.size == 0, (
        f"{what}: {differ.size} of {actual.size} numbers differ; first at {differ[0]}: "
        f"{actual.ravel()[differ[0]]!r} != {expected.ravel()[differ[0]]!r}")


def read_png(path):
    """RGBA pixels (H, W, 4) of an 8-bit RGBA PNG (what render::write_png writes)."""
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert (depth, colour) == (8, 6), "expected 8-bit RGBA"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * 4
    out = np.zeros((height, stride), dtype=np.uint8)
    previous = np.zeros(stride, dtype=np.int32)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = np.frombuffer(raw, dtype=np.uint8, count=stride, offset=y * (stride + 1) + 1).astype(np.int32)
        if kind == 0:
            row = line
        elif kind == 2:
            row = (line + previous) & 255
        else:  # Sub, Average, Paeth: per byte (rare in our files)
            row = np.zeros(stride, dtype=np.int32)
            for i in range(stride):
                a = row[i - 4] if i >= 4 else 0
                b = previous[i]
                c = previous[i - 4] if i >= 4 else 0
                if kind == 1:
                    predictor = a
                elif kind == 3:
                    predictor = (a + b) // 2
                else:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    predictor = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                row[i] = (line[i] + predictor) & 255
        out[y] = row
        previous = row
    return out.reshape(height, width, 4)
