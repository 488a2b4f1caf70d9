"""Bad input raises attrblocks.InputError (a ValueError) with the line the CLI prints, and nothing else."""
import json

import numpy as np
import pytest

import attrblocks
from conftest import run_cli, source


def message(call):
    with pytest.raises(attrblocks.InputError) as e:
        call()
    return str(e.value)


def test_input_error_is_a_value_error():
    assert issubclass(attrblocks.InputError, ValueError)


def test_load_errors(tmp_path):
    missing = tmp_path / "missing.obj"
    assert message(lambda: attrblocks.load(missing)) == run_cli("info", missing, expect=2)
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\ncstype bspline\ndeg 3 3\nsurf 0 1 0 1 1 2\nend\n")
    assert message(lambda: attrblocks.load(bad)) == run_cli("info", bad, expect=2)
    # The CLI's option parser refuses the name before parseScheme does; the module gets parseScheme's line.
    scheme = message(lambda: attrblocks.load(source("examples/quad_mesh.obj"), scheme="bogus"))
    assert scheme == "--scheme 'bogus': expected catmark, loop or bilinear"


@pytest.mark.parametrize("path,face,uv", [("examples/torus.obj", 0, (-0.5, 0.5)), ("examples/torus.obj", 0, (0.5, 99.0)), ("examples/torus.obj", 3, (0.5, 0.5)),
                                          ("examples/quad_mesh.obj", 14, (0.5, -0.25))])
def test_probe_outside_the_domain(path, face, uv):
    model = attrblocks.load(source(path))
    line = run_cli("probe", source(path), "--face", face, "--uv", f"{uv[0]},{uv[1]}", expect=2)
    assert message(lambda: model.probe([0, face], [[0.5, 0.5], uv])) == line
    assert ":" in line and "\n" not in line


def test_argument_shapes_are_value_errors():
    model = attrblocks.load(source("examples/torus.obj"))
    with pytest.raises(ValueError):
        model.probe([0, 0], [[0.5, 0.5]])
    with pytest.raises(ValueError):
        model.closest([1.0, 2.0])


def test_tessellate_errors():
    path = source("examples/torus.obj")
    model = attrblocks.load(path)
    assert message(lambda: model.tessellate(attributes=["K", "curvature"])) == run_cli(
        "export", path, "-o", "/tmp/never.vtu", "--attributes", "K,curvature", expect=2)
    cap = message(lambda: model.tessellate(max_triangles=2))
    assert cap.startswith(path + ": max_triangles: ") and cap.split(": ", 2)[2] == run_cli(
        "export", path, "-o", "/tmp/never.vtu", "--max-triangles", 2, expect=2).split(": ", 2)[2]
    for bad in [dict(tolerance=-1), dict(tolerance=np.nan), dict(max_triangles=1)]:
        with pytest.raises(attrblocks.InputError):
            model.tessellate(**bad)


def test_scene_errors(tmp_path):
    scene = {"surface": source("examples/torus.obj"), "attributes": [{"name": "K", "ramp": "nonesuch"}]}
    written = tmp_path / "bad.scene.json"
    written.write_text(json.dumps(scene, indent=2))
    line = run_cli("render", written, "-o", tmp_path / "x.png", expect=2)
    assert message(lambda: attrblocks.render(scene)) == line.replace(str(written), "<dict>")
    assert message(lambda: attrblocks.render(written)) == line
    assert message(lambda: attrblocks.pick(written, [(0, 0)])) == run_cli("pick", written, "--pixel", "0,0", expect=2)
    torus = source("examples/torus_2x2.scene.json")
    assert message(lambda: attrblocks.pick(torus, [(5000, 1)])) == run_cli("pick", torus, "--pixel", "5000,1", expect=2)
    assert not (tmp_path / "x.png").exists()
