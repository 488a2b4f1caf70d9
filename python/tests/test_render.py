"""attrblocks.render against the PNGs `attrblocks render` writes, pixel for pixel; pick against `pick`."""
import json
import os
import re

import numpy as np
import pytest

import attrblocks
from conftest import cli_records, read_png, run_cli, source


def cli_png(tmp_path, scene, *options):
    out = tmp_path / "cli.png"
    run_cli("render", scene, "-o", out, *options)
    return read_png(out)


def scene_dict(path):
    """A scene file as a dict (comments dropped), its surface path made relative to the working directory."""
    text = "\n".join(re.sub(r"^\s*//.*", "", line) for line in open(path).read().splitlines())
    scene = json.loads(text)
    scene["surface"] = os.path.relpath(os.path.join(os.path.dirname(path), scene["surface"]))
    return scene


@pytest.mark.parametrize(
    "scene,size,backend",
    [
        ("examples/torus_2x2.scene.json", None, "gl"),
        ("examples/quad_mesh_curvature.scene.json", (320, 200), "gl"),
        ("examples/cad_sample.scene.json", (300, 200), "cpu"),
        ("examples/sphere.obj", (160, 120), "gl"),  # a surface file: the default scene
    ],
)
def test_render_equals_cli(tmp_path, scene, size, backend):
    options = ["--backend", backend] + (["--width", size[0], "--height", size[1]] if size else [])
    expected = cli_png(tmp_path, source(scene), *options)
    image = attrblocks.render(source(scene), *(size or ()), backend=backend)
    assert image.dtype == np.uint8 and image.shape == expected.shape and image.shape[2] == 4
    if size:
        assert image.shape[:2] == (size[1], size[0])
    np.testing.assert_array_equal(image, expected)
    assert (image[..., :3] != 255).any()  # something was drawn


def test_render_dict_equals_file(tmp_path):
    path = source("examples/torus_2x2.scene.json")
    scene = scene_dict(path)
    scene["image"] = {"width": 240, "height": 160, "legend": True}
    expected = cli_png(tmp_path, path, "--width", 240, "--height", 160)
    np.testing.assert_array_equal(attrblocks.render(scene), expected)
    scene["tiling"]["blocks"] = [3, 2]
    assert (attrblocks.render(scene) != expected).any()  # the dict is what is drawn


def test_pick_equals_cli():
    path = source("examples/torus_2x2.scene.json")
    pixels = [(150, 300), (0, 0), (480, 320), (700, 250)]
    records = cli_records("pick", path, "--width", 800, "--height", 600, *[a for p in pixels for a in ("--pixel", f"{p[0]},{p[1]}")])
    picked = attrblocks.pick(path, pixels, width=800, height=600)
    assert picked == records
    assert picked[1] == {"pixel": [0, 0], "hit": False} and sum(p["hit"] for p in picked) >= 2
    assert attrblocks.pick(path, np.array(pixels), width=800, height=600) == records
    assert attrblocks.pick(scene_dict(path), pixels, width=800, height=600) == records
