"""examples/attrblocks.ipynb runs from top to bottom (nbclient, ipykernel) and makes what it says it makes."""
import json
import os
import sys

import nbclient
import nbformat

from conftest import ROOT, read_png


def test_notebook_runs(tmp_path, monkeypatch):
    # A kernel named python3 that is this interpreter (Debian's, which has the packages), with the module
    # on PYTHONPATH (inherited from this process's environment).
    kernels = tmp_path / "jupyter" / "kernels" / "python3"
    kernels.mkdir(parents=True)
    spec = {"argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
            "display_name": "Python 3", "language": "python"}
    (kernels / "kernel.json").write_text(json.dumps(spec))
    monkeypatch.setenv("JUPYTER_PATH", str(tmp_path / "jupyter"))
    monkeypatch.setenv("AB_NOTEBOOK_OUT", str(tmp_path / "out"))
    monkeypatch.setenv("MPLBACKEND", "module://matplotlib_inline.backend_inline")
    nb = nbformat.read(os.path.join(ROOT, "examples", "attrblocks.ipynb"), as_version=4)
    nbclient.NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": ROOT}}).execute()
    outputs = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    images = [o for o in outputs if o.output_type == "display_data" and "image/png" in o.data]
    assert len(images) == 2  # the curvature plot and the renders, inline
    for name in ["curvature_along_curve.png", "renders.png"]:
        assert read_png(tmp_path / "out" / name).shape[2] == 4
    assert (tmp_path / "out" / "quad_mesh.vtu").stat().st_size > 0
