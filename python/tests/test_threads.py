"""Calls from several Python threads at once give the serial results, and long calls release the GIL."""
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import attrblocks
from conftest import assert_bits_equal, source


def test_concurrent_probes_closest_and_tessellations_match_serial():
    model = attrblocks.load(source("tests/data/cad_sample.step"))
    rng = np.random.default_rng(3)
    domains = np.array([f["domain"] for f in model.info()["face_list"]])
    jobs = []
    for seed in range(8):
        face = rng.integers(0, model.faces, 300)
        d = domains[face]
        uv = np.stack([d[:, 0] + rng.random(300) * (d[:, 1] - d[:, 0]), d[:, 2] + rng.random(300) * (d[:, 3] - d[:, 2])], 1)
        jobs.append((face, uv, rng.random((20, 3)) * 50))
    serial = [(model.probe(f, uv), model.closest(p)) for f, uv, p in jobs]
    with ThreadPoolExecutor(4) as pool:
        parallel = list(pool.map(lambda job: (model.probe(job[0], job[1]), model.closest(job[2])), jobs))
        meshes = list(pool.map(lambda _: model.tessellate(attributes=["K"]), range(3)))
    for (a, b), (c, d) in zip(serial, parallel):
        for key in a:
            assert_bits_equal(a[key], c[key])
        for key in b:
            assert_bits_equal(b[key], d[key])
    for m in meshes[1:]:
        assert_bits_equal(m["vertices"], meshes[0]["vertices"])
        assert_bits_equal(m["K"], meshes[0]["K"])


def test_concurrent_renders_match_serial():
    scene = source("examples/quad_mesh_curvature.scene.json")
    serial = attrblocks.render(scene, 200, 140)
    with ThreadPoolExecutor(2) as pool:
        images = list(pool.map(lambda _: attrblocks.render(scene, 200, 140), range(2)))
    for image in images:
        np.testing.assert_array_equal(image, serial)


def test_long_calls_release_the_gil():
    # A thread that only counts runs while another is inside a long call exactly when that call released
    # the GIL: with the GIL held the counter would stand still for the whole call.
    model = attrblocks.load(source("tests/data/cad_sample.step"))
    model.closest([[0.0, 0.0, 0.0]])  # builds the finder: the measured call only projects
    points = np.random.default_rng(1).random((20000, 3)) * 60
    stamps, done = [], threading.Event()

    def count():
        while not done.is_set():
            stamps.append(time.monotonic())

    counter = threading.Thread(target=count)
    counter.start()
    time.sleep(0.05)
    t0 = time.monotonic()
    model.closest(points)
    t1 = time.monotonic()
    done.set()
    counter.join()
    inside = np.array([t for t in stamps if t0 <= t <= t1])
    gaps = np.diff(np.concatenate([[t0], inside, [t1]]))
    assert t1 - t0 > 0.1, "the call is too short to tell"
    assert gaps.max() < 0.5 * (t1 - t0), (gaps.max(), t1 - t0)
