"""Model.tessellate against the meshes `attrblocks export` writes (VTU and PLY, read back with meshio)."""
import meshio
import numpy as np
import pytest

import attrblocks
from conftest import assert_bits_equal, run_cli, source


def exported(tmp_path, path, suffix, *options):
    out = tmp_path / ("mesh" + suffix)
    run_cli("export", source(path), "-o", out, *options)
    return meshio.read(out)


@pytest.mark.parametrize(
    "path,kwargs,options",
    [
        ("examples/torus.obj", dict(attributes=["K", "H", "su"]), ["--attributes", "K,H,su"]),
        ("examples/sphere.obj", dict(tolerance=0.01, max_triangles=600), ["--tolerance", 0.01, "--max-triangles", 600]),
        ("examples/quad_mesh.obj", dict(attributes=["k1", "k2"], max_edge=0.2), ["--attributes", "k1,k2", "--max-edge", 0.2]),
        ("tests/data/cad_sample.step", dict(attributes=["H"]), ["--attributes", "H"]),
    ],
)
def test_tessellation_is_the_export(tmp_path, path, kwargs, options):
    t = attrblocks.load(source(path)).tessellate(**kwargs)
    vtu = exported(tmp_path, path, ".vtu", *options)
    assert_bits_equal(t["vertices"], vtu.points)  # Float64 in the VTU
    np.testing.assert_array_equal(t["triangles"], vtu.cells_dict["triangle"])
    assert_bits_equal(t["normal"], vtu.point_data["Normals"])
    np.testing.assert_array_equal(t["face"], vtu.point_data["face"])
    assert_bits_equal(t["uv"], np.stack([vtu.point_data["u"], vtu.point_data["v"]], axis=1))
    names = kwargs.get("attributes", ["su", "sv", "suv", "suu", "svv", "n", "K", "H", "k1", "k2"])
    for name in names:
        assert_bits_equal(t[name], vtu.point_data[name])  # Float32, as exported
    assert sorted(t) == sorted(["vertices", "triangles", "normal", "face", "uv", *names])
    ply = exported(tmp_path, path, ".ply", *options)
    assert_bits_equal(t["vertices"].astype(np.float32), ply.points.astype(np.float32))
    np.testing.assert_array_equal(t["triangles"], ply.cells_dict["triangle"])


def test_arrays_view_the_mesh_and_meshio_takes_them(tmp_path):
    t = attrblocks.load(source("examples/bicubic.obj")).tessellate(attributes=["K", "H"])
    for key in ["vertices", "triangles", "face", "K", "normal"]:
        assert not t[key].flags.owndata, key  # a view of the C++ arrays, not a copy
    assert t["vertices"].shape[1] == 3 and t["triangles"].shape[1] == 3 and t["uv"].shape == (len(t["face"]), 2)
    mesh = meshio.Mesh(t["vertices"], [("triangle", t["triangles"])], point_data={"K": t["K"], "H": t["H"]})
    mesh.write(tmp_path / "bicubic.vtu")
    back = meshio.read(tmp_path / "bicubic.vtu")
    assert_bits_equal(back.points, t["vertices"])
    np.testing.assert_array_equal(back.cells_dict["triangle"], t["triangles"])
    assert_bits_equal(back.point_data["K"], t["K"])


def test_no_attributes_and_the_cap():
    model = attrblocks.load(source("examples/torus.obj"))
    t = model.tessellate(attributes=[], max_triangles=200)
    assert sorted(t) == ["face", "normal", "triangles", "uv", "vertices"]
    assert len(t["triangles"]) <= 200
