"""Model.probe and Model.closest against `attrblocks probe` bit for bit; Model.info against `info`."""
import re

import numpy as np
import pytest

import attrblocks
from conftest import assert_bits_equal, cli_records, column, run_cli, source

# A NURBS torus and sphere (poles: NaN), a Catmull-Clark limit surface, a trimmed STEP part (holes: inside false).
FILES = ["examples/torus.obj", "examples/sphere.obj", "examples/quad_mesh.obj", "tests/data/cad_sample.step"]
ATTRIBUTES = ["su", "sv", "suv", "suu", "svv", "n", "K", "H", "k1", "k2"]


def domains(model):
    listed = model.info()["face_list"]
    if listed is None:  # a large control mesh: face-local (s, t) in [0, 1]^2
        return np.tile([0.0, 1.0, 0.0, 1.0], (model.faces, 1))
    return np.array([f["domain"] for f in listed])


def random_queries(model, n, seed):
    rng = np.random.default_rng(seed)
    d = domains(model)
    face = rng.integers(0, model.faces, n)
    s, t = rng.random(n), rng.random(n)
    # Domain corners and edges too: a pole of the sphere, a seam of the torus.
    s[:8], t[:8] = [0, 1, 0, 1, 0.5, 0, 1, 0.5], [0, 0, 1, 1, 0, 0.5, 0.5, 1]
    uv = np.stack([d[face, 0] + s * (d[face, 1] - d[face, 0]), d[face, 2] + t * (d[face, 3] - d[face, 2])], axis=1)
    return face, uv


def assert_records_equal(result, records):
    assert_bits_equal(result["point"], np.array([r["point"] for r in records], dtype=float))
    normal = np.array([[np.nan if x is None else x for x in r["normal"]] for r in records], dtype=float)
    assert_bits_equal(result["normal"], normal)
    for key in ATTRIBUTES:
        assert_bits_equal(result[key], column(records, key))
    np.testing.assert_array_equal(result["inside"], [r["inside"] for r in records])
    assert result["inside"].dtype == bool


@pytest.mark.parametrize("path", FILES)
def test_probe_equals_cli(path, tmp_path):
    model = attrblocks.load(source(path))
    face, uv = random_queries(model, 200, seed=len(path))
    queries = tmp_path / "queries.txt"
    queries.write_text("".join(f"{f} {float(u)!r} {float(v)!r}\n" for f, (u, v) in zip(face, uv)))
    records = cli_records("probe", source(path), "--uv-file", queries)
    result = model.probe(face, uv)
    assert sorted(result) == sorted(["point", "normal", "inside", *ATTRIBUTES])
    assert result["point"].shape == (200, 3) and result["K"].shape == (200,)
    assert_records_equal(result, records)
    if path.endswith("sphere.obj"):
        assert np.isnan(result["K"]).any()  # the poles: null in the CLI, NaN here
    if path.endswith(".step"):
        assert not result["inside"].all()  # some queries fall into trimmed-away parts


def test_probe_one_face_int_and_dtypes():
    model = attrblocks.load(source("examples/quad_mesh.obj"))
    uv = np.array([[0.5, 0.5], [0.25, 0.75]], dtype=np.float32)  # converted, as any array-like
    a = model.probe(14, uv)
    b = model.probe(np.array([14, 14], dtype=np.int16), uv.astype(float).tolist())
    for key in ["point", "K"]:
        assert_bits_equal(a[key], b[key])
    records = cli_records("probe", source("examples/quad_mesh.obj"), "--face", 14, "--uv", "0.5,0.5", "--uv", "0.25,0.75")
    assert_records_equal(a, records)


@pytest.mark.parametrize("path", ["examples/torus.obj", "examples/quad_mesh.obj", "tests/data/cad_sample.step"])
def test_closest_equals_cli(path, tmp_path):
    model = attrblocks.load(source(path))
    box = np.array(model.info()["bounding_box"])
    rng = np.random.default_rng(7)
    points = box[0] + rng.random((40, 3)) * (box[1] - box[0]) * 1.2 - 0.1 * (box[1] - box[0])
    listing = tmp_path / "points.txt"
    listing.write_text("".join(f"{float(x)!r} {float(y)!r} {float(z)!r}\n" for x, y, z in points))
    records = cli_records("probe", source(path), "--point-file", listing)
    result = model.closest(points)
    assert_records_equal(result, records)
    np.testing.assert_array_equal(result["face"], [r["face"] for r in records])
    assert_bits_equal(result["uv"], np.array([[r["u"], r["v"]] for r in records]))
    assert_bits_equal(result["distance"], column(records, "distance"))


def test_closest_on_one_face():
    path = source("examples/quad_mesh.obj")
    model = attrblocks.load(path)
    records = cli_records("probe", path, "--face", 3, "--point", "0.1,0.2,0.3", "--point", "2,1,0")
    result = model.closest([[0.1, 0.2, 0.3], [2, 1, 0]], face=3)
    assert (result["face"] == 3).all()
    assert_records_equal(result, records)
    assert_bits_equal(result["distance"], column(records, "distance"))


def numbers(text):
    return [float(x) for x in re.findall(r"-?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:e[-+]?[0-9]+)?|-?nan|-?inf", text)]


@pytest.mark.parametrize("path", ["examples/bicubic.obj", "examples/quad_mesh.obj", "tests/data/cad_sample.step"])
def test_info_is_what_info_prints(path):
    model = attrblocks.load(source(path))
    info = model.info()
    text = run_cli("info", source(path)).splitlines()
    assert text[0] == f"file: {info['file']}" and info["file"] == source(path)
    assert text[1] == f"faces: {model.faces}" == f"faces: {info['faces']}"
    assert text[2] == f"unit: {info['unit']}"
    for key, value in info["properties"].items():
        assert f"{key}: {value}" in text
    box = next(line for line in text if line.startswith("bounding box: "))
    assert numbers(box) == [x for corner in info["bounding_box"] for x in corner]
    faces = [line for line in text if line.startswith("face ")]
    if info["face_list"] is None:
        assert faces == [] and text[-1] == f"({info['face_list_note']})"
        return
    assert len(faces) == len(info["face_list"]) == model.faces
    for line, f in zip(faces, info["face_list"]):
        assert line.startswith(f"face {f['face']}") and f": {f['kind']}" in line
        assert numbers(line.split(", domain ")[1].split("],")[0]) == f["domain"]
        assert ("untrimmed" in line) == (f["trim_loops"] == 0)
    knots = [numbers(line.split(":")[1]) for line in text if line.startswith("  knots ")]
    assert knots == [k for f in info["face_list"] if "knots_u" in f for k in (f["knots_u"], f["knots_v"])]
    assert all("knots_u" not in f for f in model.info(knots=False)["face_list"])
