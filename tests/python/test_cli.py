"""The command line: the demo writes its figures and summary, `plan` reads PNG and .npy
images, and every failure has its message and exit code."""

import json
import subprocess
import sys

import numpy as np
import pytest

from graspar_rs.__main__ import main
from graspar_rs.simulation import FakeCamera, camera_start, paper_mineral

# the gripper's radii are required (there is no default gripper): a closed radius and a
# finger radius in plane units
RADII = ["--closed-radius", 0.5, "--finger-radius", 0.5]


def run(args, capsys):
    code = main([str(a) for a in args])
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.fixture(scope="module")
def camera_image():
    cam = FakeCamera(paper_mineral(), camera_start(60.0, 10.0), size=160, noise=2.0)
    return cam.render(), cam.pixel_size


def test_demo_writes_figures_and_summary(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    out = tmp_path / "demo"
    code, stdout, _ = run(["demo", "--out", out], capsys)
    assert code == 0
    for name in ("views_start1.png", "views_start2.png", "view_sphere.png", "delta_per_view.png", "region_map.png",
                 "lump_mineral.png"):
        f = out / name
        assert f.exists() and f.stat().st_size > 10_000, name
    summary = json.loads((out / "summary.json").read_text())
    assert len(summary["runs"]["fixed"]) == 2 and len(summary["runs"]["adaptive"]) == 2
    assert np.isfinite(np.array(summary["region_map"]["delta"], dtype=float)).any()
    for run_ in summary["runs"]["fixed"]:
        assert run_["converged"] and run_["best_delta"] > 0
    assert "fixed" in stdout and "adaptive" in stdout and "delta_rose" in stdout


def test_demo_without_plots(tmp_path, capsys):
    code, _, _ = run(["demo", "--out", tmp_path, "--no-plots"], capsys)
    assert code == 0
    assert (tmp_path / "summary.json").exists()
    assert not list(tmp_path.glob("*.png"))


def test_plan_png_and_npy(tmp_path, capsys, camera_image):
    mpimg = pytest.importorskip("matplotlib.image")
    img, ps = camera_image
    png = tmp_path / "lump.png"
    mpimg.imsave(png, img, cmap="gray", vmin=0, vmax=255)
    npy = tmp_path / "lump.npy"
    np.save(npy, img)
    deltas = []
    for path in (png, npy):
        out = tmp_path / ("out_" + path.suffix[1:])
        code, stdout, _ = run(["plan", path, "--pixel-size", ps, "--out", out, "--closed-radius", 0.5, "--finger-radius", 1.5], capsys)
        assert code == 0, stdout
        assert (out / "plan.png").stat().st_size > 10_000
        result = json.loads((out / "plan.json").read_text())
        assert result["best"]["kind"] == "feasible"
        deltas.append(result["best"]["delta"])
    # the PNG goes through an 8-bit colour map and back: the same plan to a fraction of a pixel
    assert deltas[0] == pytest.approx(deltas[1], abs=0.2 * ps)
    code, stdout, _ = run(["plan", npy, "--pixel-size", ps, "--json", "--closed-radius", 0.5, "--finger-radius", 0], capsys)
    assert code == 0
    assert json.loads(stdout)["best"]["delta"] == pytest.approx(deltas[1] - 1.5, rel=1e-3)


def test_plan_failures_have_exit_codes(tmp_path, capsys, camera_image):
    img, ps = camera_image
    npy = tmp_path / "lump.npy"
    np.save(npy, img)
    code, _, err = run(["plan", tmp_path / "missing.png", "--pixel-size", 1, *RADII], capsys)
    assert code == 3 and "no such file" in err
    bad = tmp_path / "broken.png"
    bad.write_bytes(b"not an image at all")
    code, _, err = run(["plan", bad, "--pixel-size", 1, *RADII], capsys)
    assert code == 3 and "cannot read" in err
    code, _, err = run(["plan", tmp_path, "--pixel-size", 1, *RADII], capsys)
    assert code == 3 and "directory" in err
    code, _, err = run(["plan", npy, "--pixel-size", 0, *RADII], capsys)
    assert code == 2 and "pixel-size" in err
    code, _, err = run(["plan", npy], capsys)
    assert code == 2
    # the radii are asked for
    code, _, err = run(["plan", npy, "--pixel-size", 1], capsys)
    assert code == 2 and "--closed-radius" in err and "--finger-radius" in err
    empty = tmp_path / "empty.npy"
    np.save(empty, np.zeros((64, 64), dtype=np.uint8))
    code, _, err = run(["plan", empty, "--pixel-size", 1, *RADII], capsys)
    assert code == 2 and "error:" in err
    cube = tmp_path / "cube.npy"
    np.save(cube, np.zeros((4, 4, 4, 4)))
    code, _, err = run(["plan", cube, "--pixel-size", 1, *RADII], capsys)
    assert code == 2
    # a gripper that cannot close on the lump: no feasible grasp is exit code 1
    code, stdout, err = run(["plan", npy, "--pixel-size", ps, "--open-radius", 2.0, *RADII], capsys)
    assert code == 1 and "no feasible grasp" in err
    code, stdout, _ = run(["plan", npy, "--pixel-size", ps, "--open-radius", 2.0, "--json", *RADII], capsys)
    assert code == 1 and json.loads(stdout)["best"] is None


def test_module_entry_point(tmp_path):
    r = subprocess.run([sys.executable, "-m", "graspar_rs", "plan", str(tmp_path / "nope.npy"), "--pixel-size", "1", *map(str, RADII)],
                       capture_output=True, text=True)
    assert r.returncode == 3 and "no such file" in r.stderr
    r = subprocess.run([sys.executable, "-m", "graspar_rs"], capture_output=True, text=True)
    assert r.returncode == 2
