"""The simulated perspective RGB-D camera against closed forms, and the viewpoint loop run
through it (image → contour → plan → contacts from the depth image → step → move) against
the exact orthographic mesh source."""

import math

import numpy as np
import pytest

import graspar_rs as gr
from graspar_rs import shapes
from graspar_rs.simulation import paper_gripper, random_rotations, real_like_meshes
from graspar_rs.viewpoint import MeshViewSource, RgbdViewSource, ViewpointLoop, rgbd_observation
from oracles import neighbour_drop

CAM = gr.CameraModel(1600.0, 1600.0, 127.5, 127.5)


def test_a_sphere_in_perspective_matches_the_closed_form():
    r, d = 20.0, 400.0
    mesh = shapes.icosphere(r, 48)
    grey, depth = gr.render_rgbd(mesh, np.eye(3), CAM, width=256, height=256, distance=d)
    # the image of a sphere: a disc of angular radius asin(r / d)
    r_px = 1600.0 * math.tan(math.asin(r / d))
    covered = ((grey - 40.0) / 160.0).sum()
    assert covered == pytest.approx(math.pi * r_px**2, rel=5e-3)
    # the depth along each pixel's ray: the near intersection with the sphere
    rows, cols = np.nonzero(np.isfinite(depth))
    k = np.linspace(0, len(rows) - 1, 400).astype(int)
    u, v = cols[k], rows[k]
    dx, dy = (u - 127.5) / 1600.0, (v - 127.5) / 1600.0
    # ray p = t (dx, dy, 1) from (0, 0, -d): |p - (0, 0, d)|^2 = r^2
    a, b, c = dx**2 + dy**2 + 1.0, -2.0 * d, d * d - r * r
    t = (-b - np.sqrt(b * b - 4 * a * c)) / (2 * a)
    # the polyhedral sphere lies inside the true one by at most its sagitta
    np.testing.assert_allclose(depth[v, u], t, atol=0.02 * r)
    # noise and missing depths
    g2, d2 = gr.render_rgbd(mesh, np.eye(3), CAM, width=256, height=256, distance=d, noise=3.0, missing=0.2, seed=4)
    on = np.isfinite(depth)
    assert np.mean(np.isnan(d2[on])) == pytest.approx(0.2, abs=0.02)
    assert np.std(g2[:40, :40]) == pytest.approx(3.0, rel=0.05)  # background far from the disc
    with pytest.raises(gr.InvalidInputError, match="missing"):
        gr.render_rgbd(mesh, np.eye(3), CAM, distance=d, missing=1.0)
    with pytest.raises(gr.InvalidInputError, match="distance"):
        gr.render_rgbd(mesh, np.eye(3), CAM, distance=-1.0)


@pytest.mark.parametrize("size, depth_tol, scale_tol", [(64, 0.5, 1.5e-3), (128, 0.25, 6e-4), (256, 0.1, 6e-4)])
@pytest.mark.parametrize("noisy", [False, True])
def test_the_rim_depth_of_a_sphere_at_camera_sizes(size, depth_tol, scale_tol, noisy):
    # a sphere of radius r at distance d, seen by a pinhole at the origin: its silhouette is
    # the circle of tangent points, at depth d - r^2 / d and of radius r sqrt(1 - r^2 / d^2)
    # (radius 20, 40 and 80 px here). No pixel sees the rim itself; the one next to it sees
    # the surface about 1.6 mm in front, which put the contour 0.3-0.4 % small.
    r, d = 20.0, 400.0
    f = 1600.0 * size / 256
    cam = gr.CameraModel(f, f, (size - 1) / 2, (size - 1) / 2)
    noise = dict(noise=2.0, depth_noise=0.05, missing=0.05, seed=3) if noisy else {}
    grey, depth = gr.render_rgbd(shapes.icosphere(r, 64), np.eye(3), cam, width=size, height=size, distance=d, **noise)
    obs = rgbd_observation(grey, depth, cam)
    err = obs.depth(obs.contour.sample(300)) - (d - r * r / d)
    assert abs(float(np.median(err))) <= depth_tol
    assert float(np.abs(err).max()) <= 0.7
    radius = math.sqrt(obs.contour.area / math.pi)
    assert radius == pytest.approx(r * math.sqrt(1.0 - (r / d) ** 2), rel=scale_tol)


def test_an_rgbd_observation_places_the_contour_at_the_rims_depth():
    meshes = dict(real_like_meshes())
    r0 = random_rotations(1, seed=3)[0]
    for name in ("pebble 1", "lump 3"):
        exact = MeshViewSource(meshes[name], r0).observe()
        grey, depth = gr.render_rgbd(meshes[name], r0, CAM, width=256, height=256, distance=400.0)
        obs = rgbd_observation(grey, depth, CAM)
        # one nominal depth would be off by the object's depth range (a few %); the rim's own
        # depth leaves the perspective rim's difference, (r / Z)^2 / 2 per length here
        assert obs.contour.area == pytest.approx(exact.contour.area, rel=0.01)
        # contact depths from the depth image (along the optical axis from the camera),
        # extrapolated to the rim: the perspective rim is up to r^2 / Z = 1 mm nearer the
        # camera than the orthographic one (the deepest pixel next to the silhouette, which
        # the observation took before, was 1-2 mm further in front)
        g = gr.plan_2d(exact.contour, paper_gripper()).best
        z_img = obs.depth(np.asarray(g.contacts)) - 400.0
        z_rim = exact.silhouette.depth_at(np.asarray(g.contacts))
        np.testing.assert_allclose(z_img, z_rim, atol=1.5)
        assert np.all(z_img <= z_rim + 0.5)
    with pytest.raises(gr.InvalidInputError, match="depth"):
        rgbd_observation(grey, depth[:10], CAM)


# smooth pebbles and lumps at 256² (the object's radius about 80 px), a faceted rock at 512²
# (its silhouette's corners need the finer pixels: see docs/limitations.md and
# benches/rgbd_agreement.py for every mesh)
@pytest.mark.parametrize(
    "name, seed, size",
    [
        ("pebble 0", 40, 256),
        ("pebble 1", 40, 256),
        ("pebble 5", 40, 256),
        ("lump 0", 40, 256),
        ("lump 3", 42, 256),
        ("lump 5", 40, 256),
        ("faceted 4", 40, 512),
    ],
)
def test_the_loop_through_the_rgbd_camera_reaches_the_exact_sources_bottom(name, seed, size):
    mesh = dict(real_like_meshes())[name]
    g = paper_gripper()
    cam_model = gr.CameraModel(1600.0 * size / 256, 1600.0 * size / 256, (size - 1) / 2, (size - 1) / 2)
    for r0 in random_rotations(2, seed=seed):
        exact = ViewpointLoop(MeshViewSource(mesh), g, strategy="adaptive").run(r0)
        assert exact.reason == "bottom"
        source = RgbdViewSource(mesh, cam_model, width=size, height=size, distance=400.0)
        cam = ViewpointLoop(source, g, strategy="adaptive").run(r0)
        # the camera's measurement noise may leave the certificate short ("max_views"), but
        # the bowl bottom reached is the exact source's, or a lower one: on a rugged floor an
        # uncertified camera run can wander on past the radius of the exact run's certificate
        assert cam.answer is not None and cam.answer.feasible
        assert cam.answer.delta == pytest.approx(exact.answer.delta, rel=0.01) or cam.answer.delta < exact.answer.delta


@pytest.mark.parametrize("name", ["pebble 1", "pebble 4", "lump 5"])
def test_a_bottom_the_camera_certifies_is_one_for_the_exact_source(name):
    # 128² puts the object's radius at about 40 px; the camera's gradients are estimates
    # (rim depths from the depth image), its certificates must hold all the same: the exact
    # source's bowl, followed by the oracle's own tracking, falls by at most the tolerance
    # within the certificate's radius of the camera's answer
    mesh = dict(real_like_meshes())[name]
    g = paper_gripper()
    cam_model = gr.CameraModel(800.0, 800.0, 63.5, 63.5)
    certified = 0
    for r0 in random_rotations(2, seed=40):
        source = RgbdViewSource(mesh, cam_model, width=128, height=128, distance=400.0)
        cam = ViewpointLoop(source, g, strategy="adaptive").run(r0)
        if not cam.certified:
            continue
        certified += 1
        plan = gr.plan_2d(MeshViewSource(mesh, cam.answer.rotation).observe().contour, g)
        exact = min((q for q in plan.grasps if str(q.kind) == "feasible" and q.within_limits), key=lambda q: abs(q.delta - cam.answer.delta))
        assert exact.delta == pytest.approx(cam.answer.delta, rel=5e-3)
        ratio, where = neighbour_drop(mesh, g, cam.answer.rotation, exact)
        assert ratio >= 1.0 - 5e-3, (name, where)
    assert certified >= 1


@pytest.mark.parametrize("name", ["pebble 1", "lump 5"])
def test_the_loop_through_a_noisy_rgbd_camera_with_holes(name):
    mesh = dict(real_like_meshes())[name]
    g = paper_gripper()
    for r0 in random_rotations(2, seed=40):
        exact = ViewpointLoop(MeshViewSource(mesh), g, strategy="adaptive").run(r0)
        src = RgbdViewSource(mesh, CAM, width=256, height=256, distance=400.0, noise=2.0, depth_noise=0.05, missing=0.05, seed=1)
        cam = ViewpointLoop(src, g, strategy="adaptive").run(r0)
        assert cam.answer is not None and cam.answer.feasible
        assert cam.answer.delta == pytest.approx(exact.answer.delta, rel=0.01)
