"""Shared fixtures of the attrblocks module's tests: the CLI they compare with, its outputs parsed.

CTest runs these with Debian's /usr/bin/python3, PYTHONPATH=build/python and AB_CLI naming the executable
(tests/CMakeLists.txt); by hand: PYTHONPATH=build/python AB_CLI=build/attrblocks /usr/bin/python3 -m pytest
python/tests.
"""
import json
import os
import subprocess

import numpy as np
import pytest
from PIL import Image

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("AB_CLI", os.path.join(ROOT, "build", "attrblocks"))


def source(path):
    """A path of the source tree, relative to the working directory (ROOT: tests chdir there)."""
    return os.path.relpath(os.path.join(ROOT, path))


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    # The CLI and the module get the same relative paths, so their messages name the same files.
    monkeypatch.chdir(ROOT)


def run_cli(*args, expect=0):
    """The CLI's stdout (expect=0) or its stderr line (expect=2)."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, check=False)
    assert p.returncode == expect, (args, p.returncode, p.stderr)
    return p.stdout if expect == 0 else p.stderr.strip()


def cli_records(*args):
    """One dict per JSON line the CLI prints (null -> None, as json.loads gives it)."""
    return [json.loads(line) for line in run_cli(*args).splitlines()]


def column(records, key):
    """The key's values as a float array, None (JSON null) -> NaN."""
    return np.array([np.nan if r[key] is None else r[key] for r in records], dtype=float)


def assert_bits_equal(a, b):
    """Same values bit for bit: equal, NaN where the other is NaN, same sign of zero."""
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape and a.dtype == b.dtype, (a.shape, b.shape, a.dtype, b.dtype)
    np.testing.assert_array_equal(np.isnan(a), np.isnan(b))
    ok = ~np.isnan(a)
    np.testing.assert_array_equal(a[ok], b[ok])
    np.testing.assert_array_equal(np.signbit(a[ok]), np.signbit(b[ok]))


def read_png(path):
    """RGBA uint8 (H, W, 4) through Pillow: a decoder independent of ours (stb)."""
    with Image.open(path) as im:
        return np.asarray(im.convert("RGBA"))
