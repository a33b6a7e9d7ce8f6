"""The Python package against the CLI and against numpy.

Run from the repository root after `pip install .`: `pytest python/tests`. The CLI binary is
GEOSTEREO_CLI, else target/release/geostereo or target/debug/geostereo (what `cargo test` builds).
"""
import os
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import geostereo

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "assets" / "example" / "motorcycle"


def cli():
    for p in [os.environ.get("GEOSTEREO_CLI"), ROOT / "target/release/geostereo", ROOT / "target/debug/geostereo"]:
        if p and Path(p).is_file():
            return str(p)
    subprocess.run(["cargo", "build", "--release", "--bin", "geostereo"], cwd=ROOT, check=True)
    return str(ROOT / "target/release/geostereo")


def read_pfm(path):
    """A PFM file as an (H, W) or (H, W, 3) array, top row first."""
    with open(path, "rb") as f:
        kind = f.readline().strip()
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        c = 3 if kind == b"PF" else 1
        data = np.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4").reshape(h, w, c)
    data = data[::-1].astype(np.float32)
    return data[:, :, 0] if c == 1 else data


def read_png(path):
    """An 8-bit RGB PNG as an (H, W, 3) uint8 array (Pillow: not the engine's own reader)."""
    from PIL import Image

    return np.asarray(Image.open(path).convert("RGB"))


@pytest.fixture(scope="module")
def model():
    return geostereo.GeoStereo()


@pytest.fixture(scope="module")
def example():
    return read_png(EXAMPLE / "im0.png"), read_png(EXAMPLE / "im1.png")


def test_predict_equals_the_cli_on_the_example_pair(model, example, tmp_path):
    left, right = example
    calib = EXAMPLE / "calib.txt"
    out = tmp_path / "out"
    subprocess.run(
        [cli(), "predict", "--left", str(EXAMPLE / "im0.png"), "--right", str(EXAMPLE / "im1.png"),
         "--intrinsics", str(calib), "--out", str(out)],
        check=True, capture_output=True, env={**os.environ, "NODEVICE_SELECT": "1"},
    )
    p = model.predict(left, right, intrinsics=str(calib))
    h, w = left.shape[:2]
    assert p["disparity"].shape == (h, w) and p["normals"].shape == (h, w, 3)
    assert p["from_normal_branch"]
    np.testing.assert_array_equal(p["disparity"], read_pfm(out / "disparity.pfm"))
    np.testing.assert_array_equal(p["normals"], read_pfm(out / "normals.pfm"))
    np.testing.assert_array_equal(p["normals_init"], read_pfm(out / "normals_init.pfm"))
    np.testing.assert_array_equal(p["depth"], read_pfm(out / "depth.pfm"))
    header = (out / "points.ply").read_bytes()[:300].decode("latin-1")
    assert f"element vertex {len(p['points'])}\n" in header
    assert p["points"].shape[1] == 3 and p["colors"].dtype == np.uint8 and len(p["colors"]) == len(p["points"])
    # Unit normals facing the camera (n_z < 0 on almost every pixel).
    lengths = np.linalg.norm(p["normals"], axis=2)
    assert np.abs(lengths - 1).max() < 1e-3
    assert (p["normals"][:, :, 2] < 0).mean() > 0.95
    assert "stereo branch, D2N, warp and normal branch" in p["timings"]


def test_inputs_as_they_come(model, example):
    left, right = example
    crop = (slice(100, 164), slice(200, 296))
    l8, r8 = left[crop], right[crop]
    base = model.predict(l8, r8, stereo_only=True)["disparity"]
    # float32 in [0, 1] and uint16 give the same images as uint8.
    lf, rf = l8.astype(np.float32) / 255, r8.astype(np.float32) / 255
    np.testing.assert_allclose(model.predict(lf, rf, stereo_only=True)["disparity"], base, atol=1e-4)
    l16, r16 = l8.astype(np.uint16) * 257, r8.astype(np.uint16) * 257
    np.testing.assert_allclose(model.predict(l16, r16, stereo_only=True)["disparity"], base, atol=1e-4)
    # RGBA: alpha dropped.
    alpha = np.full(l8.shape[:2] + (1,), 7, np.uint8)
    la, ra = np.concatenate([l8, alpha], 2), np.concatenate([r8, alpha], 2)
    np.testing.assert_array_equal(model.predict(la, ra, stereo_only=True)["disparity"], base)
    # Grey (H x W) is three equal channels.
    g = model.predict(l8[:, :, 1], r8[:, :, 1], stereo_only=True)["disparity"]
    g3 = model.predict(np.repeat(l8[:, :, 1:2], 3, 2), np.repeat(r8[:, :, 1:2], 3, 2), stereo_only=True)["disparity"]
    np.testing.assert_array_equal(g, g3)


def test_the_default_mode_is_deterministic_and_ddim_is_seeded(model, example):
    left, right = example
    crop = (slice(0, 96), slice(0, 128))
    a = model.predict(left[crop], right[crop])["normals"]
    b = model.predict(left[crop], right[crop])["normals"]
    np.testing.assert_array_equal(a, b)
    d1 = model.predict(left[crop], right[crop], normal_steps=2, normal_seed=1)["normals"]
    d1b = model.predict(left[crop], right[crop], normal_steps=2, normal_seed=1)["normals"]
    d2 = model.predict(left[crop], right[crop], normal_steps=2, normal_seed=2)["normals"]
    np.testing.assert_array_equal(d1, d1b)
    assert np.abs(d1 - d2).max() > 1e-4


def test_bad_input_raises_value_error_naming_it(model):
    ok = np.zeros((32, 48, 3), np.uint8)
    with pytest.raises(ValueError, match="the left image is 48x32 but the right image is 48x40"):
        model.predict(ok, np.zeros((40, 48, 3), np.uint8))
    nan = np.zeros((32, 48, 3), np.float32)
    nan[3, 4, 1] = np.nan
    with pytest.raises(ValueError, match="the right image .*non-finite"):
        model.predict(ok, nan)
    with pytest.raises(ValueError, match=r"left: expected an H x W x 3 array .*got shape \[32, 48, 2\]"):
        model.predict(np.zeros((32, 48, 2), np.uint8), ok)
    with pytest.raises(ValueError, match="left: expected a uint8, uint16 or float array, got dtype complex64"):
        model.predict(np.zeros((32, 48, 3), np.complex64), ok)
    with pytest.raises(ValueError, match="normal_seed needs normal_steps"):
        model.predict(ok, ok, normal_seed=3)
    with pytest.raises(ValueError, match="more than 8 times the stereo branch's range"):
        model.predict(ok, ok, max_disp=100000)
    with pytest.raises(ValueError, match="lr_check must be a number >= 0, got -1"):
        model.predict(ok, ok, lr_check=-1.0)
    with pytest.raises(ValueError, match="intrinsics: missing 'baseline'"):
        model.predict(ok, ok, intrinsics={"fx": 1.0, "fy": 1.0, "cx": 0.0, "cy": 0.0})
    with pytest.raises(OSError, match="nowhere"):
        geostereo.GeoStereo("/nowhere/stereo.safetensors")


def test_intrinsics_as_a_dict_equal_the_file(model, example):
    left, right = example
    crop = (slice(0, 64), slice(0, 96))
    # Motorcycle's calib.txt: baseline 193.001 mm.
    k = dict(fx=994.978, fy=994.978, cx=311.193, cy=254.877, baseline=0.193001, doffs=31.086)
    a = model.predict(left[crop], right[crop], intrinsics=str(EXAMPLE / "calib.txt"), stereo_only=True)
    b = model.predict(left[crop], right[crop], intrinsics=k, stereo_only=True)
    np.testing.assert_allclose(a["depth"], b["depth"], rtol=1e-5)
    assert a["depth"].shape == (64, 96) and np.isfinite(a["depth"]).any()


def test_the_subpixel_step_is_on_by_default_and_moves_the_disparity_a_little(model, example):
    left, right = example
    crop = (slice(0, 64), slice(0, 96))
    on = model.predict(left[crop], right[crop], stereo_only=True)
    off = model.predict(left[crop], right[crop], stereo_only=True, subpixel=False)
    moved = np.abs(on["disparity"] - off["disparity"])
    # Within the band (5 px) plus half a step but where the median takes a neighbour's value
    # (edges).
    assert np.mean(moved <= 5.5 + 1e-4) > 0.95 and moved.mean() > 0.01
    # N_init is D2N of the disparity returned: it follows the step.
    assert not np.array_equal(on["normals_init"], off["normals_init"])
    np.testing.assert_allclose(np.linalg.norm(on["normals_init"], axis=-1), 1.0, atol=1e-4)


def test_textureless_smoothing_changes_only_the_normal_branchs_normals(model):
    # A flat grey pair with noise: no texture anywhere, so the smoothing replaces every normal.
    rng = np.random.default_rng(3)
    left = np.clip(0.3 + 0.01 * rng.standard_normal((64, 96, 3)), 0, 1).astype(np.float32)
    right = np.clip(0.3 + 0.01 * rng.standard_normal((64, 96, 3)), 0, 1).astype(np.float32)
    on = model.predict(left, right)
    off = model.predict(left, right, smooth_textureless=False)
    assert on["from_normal_branch"] and off["from_normal_branch"]
    for k in ("disparity", "normals_init", "normals_plane"):
        np.testing.assert_array_equal(on[k], off[k])
    assert not np.array_equal(on["normals"], off["normals"])
    np.testing.assert_allclose(np.linalg.norm(on["normals"], axis=-1), 1.0, atol=1e-4)
    # A 65-pixel box mean of the normals varies less across the image than the normals do.
    assert on["normals"].reshape(-1, 3).std(0).sum() < off["normals"].reshape(-1, 3).std(0).sum()


def test_kernel_matches_numpy_forward_and_backward():
    rng = np.random.default_rng(0)
    a, b = rng.standard_normal((3, 5)).astype(np.float32), rng.standard_normal((5, 2)).astype(np.float32)
    g = rng.standard_normal((3, 2)).astype(np.float32)
    r = geostereo.kernel("matmul", {"input": a, "other": b}, grad_output=g)
    np.testing.assert_allclose(r["output"], a @ b, rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(r["grad_input"], g @ b.T, rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(r["grad_other"], a.T @ g, rtol=1e-5, atol=1e-5)
    x = rng.standard_normal((2, 7)).astype(np.float32)
    s = geostereo.kernel("softmax", {"input": x}, dim=1)["output"]
    e = np.exp(x - x.max(1, keepdims=True))
    np.testing.assert_allclose(s, e / e.sum(1, keepdims=True), rtol=1e-5, atol=1e-6)
    # A list input and a tuple attribute.
    c = geostereo.kernel("cat", {"tensors": [a, a * 2]}, dim=0)["output"]
    np.testing.assert_array_equal(c, np.concatenate([a, a * 2], 0))
    p = geostereo.kernel("permute", {"input": rng.standard_normal((2, 3, 4)).astype(np.float32)}, dims=(2, 0, 1))["output"]
    assert p.shape == (4, 2, 3)
    with pytest.raises(ValueError, match="unknown op 'nope'"):
        geostereo.kernel("nope", {"input": a})
    with pytest.raises(ValueError, match="missing tensor 'other'"):
        geostereo.kernel("matmul", {"input": a})
    with pytest.raises(ValueError, match="unknown attribute 'dimm'"):
        geostereo.kernel("softmax", {"input": x}, dimm=1)
    assert "conv2d" in geostereo.kernels()


def test_the_gil_is_released_while_the_device_works(model, example):
    left, right = example
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    t0 = time.perf_counter()
    model.predict(left, right, stereo_only=True)
    t1 = time.perf_counter()
    done.set()
    t.join()
    during = [x for x in ticks if t0 < x < t1]
    # With the GIL held for the whole call the other thread could not tick at all.
    assert t1 - t0 > 0.05 and len(during) >= 10, (t1 - t0, len(during))
