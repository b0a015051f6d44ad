"""The viewpoint loop: the paper's simulation and its qualitative claims, the adaptive rule
against a brute-force scan of views, both view sources, tracking, stop rules, bad input."""

import math

import numpy as np
import pytest

import graspar_rs as gr
from graspar_rs import shapes
from oracles import neighbour_drop
from graspar_rs.simulation import (
    START_CAMERAS,
    FakeCamera,
    camera_start,
    paper_gripper,
    paper_mineral,
    paper_simulation,
)
from graspar_rs.viewpoint import (
    CallbackViewSource,
    MeshViewSource,
    ViewpointLoop,
    attractive_region_map,
    camera_position,
    rotation_about,
    rotation_from_view,
)


@pytest.fixture(scope="module")
def sim():
    return paper_simulation(region_map=False)


def rodrigues_oracle(axis, angle):
    # exp of the skew matrix by its series: independent of rotation_about's closed form
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]]) * angle
    out, term = np.eye(3), np.eye(3)
    for n in range(1, 30):
        term = term @ K / n
        out = out + term
    return out


def test_rotation_helpers():
    rng = np.random.default_rng(0)
    for _ in range(20):
        a, t = rng.normal(size=3), rng.uniform(-3, 3)
        np.testing.assert_allclose(rotation_about(a, t), rodrigues_oracle(a, t), atol=1e-12)
        d = rng.normal(size=3)
        r = rotation_from_view(d)
        np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(r) == pytest.approx(1.0)
        np.testing.assert_allclose(r @ (d / np.linalg.norm(d)), [0, 0, 1], atol=1e-12)
        np.testing.assert_allclose(camera_position(r), -d / np.linalg.norm(d), atol=1e-12)
    with pytest.raises(gr.InvalidInputError):
        rotation_about([0, 0, 0], 1.0)
    with pytest.raises(gr.InvalidInputError):
        rotation_from_view([np.nan, 0, 1])


# ------------------------------------------------------------------ the paper's simulation


def test_paper_simulation_fixed_schedule(sim):
    """δ falls at every 9° step until the stop; both runs end at feasible bottoms whose δ agree
    (the cone's symmetry); the paper reports 6 and 7 steps."""
    bests = []
    for res in sim.runs["fixed"]:
        assert res.reason == "delta_rose" and res.converged
        d = res.deltas
        best = res.best
        assert best is not None and best.feasible
        # falls at every step up to the best view, then one step past it (the stop)
        assert best.index == len(d) - 2
        assert np.all(np.diff(d[: best.index + 1]) < 0)
        assert d[-1] > d[-2]
        for v in res.views[:-1]:
            assert v.step == pytest.approx(math.radians(9.0))
        bests.append(best.delta)
    steps = [r.best.index for r in sim.runs["fixed"]]
    assert steps == [6, 7]
    assert abs(bests[0] - bests[1]) <= 0.01 * min(bests)


def test_moves_match_rotations(sim):
    """Each recorded orientation is the previous one turned about the recorded axis (design
    note §4: R ← Rot(axis, α) · R), the axis horizontal and unit."""
    for runs in sim.runs.values():
        for res in runs:
            for a, b in zip(res.views[:-1], res.views[1:]):
                assert a.move_axis is not None
                assert a.move_axis[2] == 0.0
                assert np.linalg.norm(a.move_axis) == pytest.approx(1.0)
                np.testing.assert_allclose(b.rotation, rodrigues_oracle(a.move_axis, a.step) @ a.rotation, atol=1e-10)
            assert res.moves == len(res.views) - 1


def brute_force_bottom(mesh, gripper, start, axis_hint=None):
    """Lowest δ of the best feasible grasp over a fine scan of camera polar angles (in the
    object's frame) — by symmetry of the cone the minimum over all views lies on that scan."""
    best = math.inf
    for polar in np.linspace(80.0, 100.0, 401):
        r = camera_start(polar, 20.0)
        plan = gr.plan_2d(gr.silhouette(mesh, r).contour(), gripper)
        if plan.best is not None:
            best = min(best, plan.best.delta)
    return best


def test_adaptive_ends_at_a_certified_bottom(sim):
    """Both paper starts: a certified bottom, feasible, within 1 % of a brute-force scan and
    never below it, and no view within 6° lowers the tracked δ by more than 0.5 % (an
    independent tracking of the bowl, oracles.neighbour_drop)."""
    bottom = brute_force_bottom(sim.mesh, sim.gripper, None)
    for fixed, adaptive in zip(sim.runs["fixed"], sim.runs["adaptive"]):
        assert adaptive.reason == "bottom" and adaptive.converged and adaptive.certified
        a = adaptive.answer
        assert a.feasible and adaptive.camera_at_answer
        assert adaptive.certificate.radius == pytest.approx(math.radians(6.0))
        assert adaptive.certificate.bound >= a.delta * (1 - 5e-3) - 1e-9
        assert a.delta <= fixed.answer.delta * (1 + 1e-3)
        assert a.delta <= bottom * (1 + 1e-2)
        assert a.delta >= bottom * (1 - 1e-4)
        ratio, where = neighbour_drop(sim.mesh, sim.gripper, a.rotation, a.grasp)
        assert ratio >= 1 - 5e-3, where
    d = [r.answer.delta for r in sim.runs["adaptive"]]
    assert abs(d[0] - d[1]) <= 1e-2 * min(d)


def test_tighter_tolerance_gets_closer():
    mesh, gripper = paper_mineral(), paper_gripper()
    r0 = camera_start(*START_CAMERAS[1])
    loose = ViewpointLoop(MeshViewSource(mesh), gripper, strategy="adaptive", tolerance=1e-2).run(r0)
    tight = ViewpointLoop(MeshViewSource(mesh), gripper, strategy="adaptive", tolerance=1e-5).run(r0)
    assert tight.best.delta <= loose.best.delta + 1e-12
    assert loose.certified and loose.certificate.tolerance == 1e-2
    assert tight.certificate.tolerance == 1e-5


def test_summary_is_json(sim):
    import json

    s = json.loads(json.dumps(sim.summary()))
    assert set(s["runs"]) == {"fixed", "adaptive"}
    assert s["runs"]["fixed"][0]["views"][0]["grasp"]["kind"] == "feasible"


# ------------------------------------------------------------------ stop rules and tracking


def test_rate_negligible_at_symmetric_view_stops():
    """Design note §6: contacts symmetric under a 120° turn about Z_g at equal depth leave the
    programme nothing to gain — the fixed schedule stops at once with 'stationary'. The
    adaptive rule does not take a stationary point for a bottom: it probes, and since this
    source shows the same outline from everywhere (δ level in every direction, where a
    squeezed object drifts), it ends uncertified and says why. Tilt the depth and the same
    outline gets a positive rate and a move."""
    t = np.linspace(0, 2 * np.pi, 300, endpoint=False)
    r = 1 + 0.1 * np.cos(3 * t)
    pts = np.c_[r * np.cos(t), r * np.sin(t)]
    gripper = gr.Gripper(3.0, 0.05)
    moves = []
    src = CallbackViewSource(lambda: (pts, 0.7), lambda a, angle: moves.append(angle))
    res = ViewpointLoop(src, gripper, strategy="fixed").run()
    assert res.reason == "stationary" and res.converged and not res.certified
    assert res.moves == 0 and moves == []
    assert res.views[0].status == "stationary" and res.views[0].axis is None
    res = ViewpointLoop(CallbackViewSource(lambda: (pts, 0.7), lambda a, angle: None), gripper, strategy="adaptive").run()
    assert res.reason == "uncertified" and not res.certified and res.answer is not None
    assert "level" in res.certificate.detail
    assert res.moves >= 2 and {v.role for v in res.views[1:]} <= {"probe", "return"}
    tilted = CallbackViewSource(lambda: (pts, lambda p: 0.3 * p[:, 0]), lambda a, angle: None)
    res = ViewpointLoop(tilted, gripper, max_views=3).run()
    assert res.views[0].status == "optimal" and res.views[0].rate > 1e-3
    assert res.moves >= 1


def test_max_views_and_no_grasp():
    mesh = paper_mineral()
    r0 = camera_start(*START_CAMERAS[0])
    res = ViewpointLoop(MeshViewSource(mesh), paper_gripper(), max_views=3).run(r0)
    assert res.reason == "max_views" and not res.converged
    assert len(res.views) == 3
    res = ViewpointLoop(MeshViewSource(mesh), paper_gripper(), strategy="adaptive", max_views=2).run(r0)
    assert res.reason == "max_views" and len(res.views) <= 2 and not res.certified
    # a gripper too small for the lump from every side: the loop searches the view sphere
    # (12 directions, then finer) before it answers no_grasp
    for strategy in ("fixed", "adaptive"):
        res = ViewpointLoop(MeshViewSource(mesh), gr.Gripper(5.0, 1.0), strategy=strategy, max_views=20).run(r0)
        assert res.reason == "no_grasp" and not res.converged and res.best is None
        # every view a search view (the adaptive rule keeps one in hand for going back)
        assert len(res.views) >= 19 and res.moves == len(res.views) - 1
        assert {v.role for v in res.views[1:]} == {"search"}
        cams = np.array([camera_position(v.rotation) for v in res.views])
        # the search spread over the sphere: views on both sides of every plane through the centre
        for axis in np.eye(3):
            assert (cams @ axis).min() < -0.3 and (cams @ axis).max() > 0.3


def test_first_view_without_feasible_grasp_searches():
    """Regression: a thin elliptic disc seen edge-on is too thin for the gripper (δ below the
    closed radius), so the first view has no feasible grasp; the loop used to answer
    no_grasp at once. It now searches and ends at a feasible grasp (face-on views)."""
    disc = shapes.ellipsoid(20.0, 15.0, 2.0, 16)
    gripper = gr.Gripper(60.0, 4.0, 1.5)
    edge_on = rotation_from_view([1.0, 0.0, 0.0])
    first = gr.plan_2d(gr.silhouette(disc, edge_on).contour(), gripper)
    assert first.best is None  # the oracle: nothing feasible edge-on
    face_on = gr.plan_2d(gr.silhouette(disc, np.eye(3)).contour(), gripper)
    assert face_on.best is not None
    for strategy in ("fixed", "adaptive"):
        res = ViewpointLoop(MeshViewSource(disc), gripper, strategy=strategy).run(edge_on)
        assert res.reason != "no_grasp", strategy
        assert res.views[0].grasp is None and res.views[1].role == "search"
        assert res.answer is not None and res.answer.feasible
        assert res.answer.grasp.within_limits and res.answer.delta >= gripper.closed_radius


def test_track_cost():
    t = np.linspace(0, 2 * np.pi, 256, endpoint=False)
    plan = gr.plan_2d(gr.Contour.from_points(np.c_[2 * np.cos(t) + 0.3 * np.cos(2 * t), 1.4 * np.sin(t)]), gr.Gripper(3, 0.1))
    g = plan.grasps
    for a in g:
        assert ViewpointLoop.track_cost(a, a) == 0.0
        for b in g:
            assert ViewpointLoop.track_cost(a, b) >= 0.0


class SwitchingSource:
    """A callback-style source whose object is replaced by another one after the first move."""

    def __init__(self):
        t = np.linspace(0, 2 * np.pi, 256, endpoint=False)
        self.shapes = [
            np.c_[2 * np.cos(t) + 0.3 * np.cos(2 * t), 1.4 * np.sin(t)],
            np.c_[1.4 * np.cos(t) + 5.0, 2.2 * np.sin(t) - 3.0],
        ]
        self.k = 0

    def observe(self):
        # a depth that varies over the plane, so the programme has a way to close the fingers
        return self.shapes[min(self.k, 1)], (lambda p: 0.4 * p[:, 0] + 0.2 * p[:, 1] ** 2)

    def rotate(self, axis, angle):
        self.k += 1


def test_vanished_bowl_is_replaced_and_marked():
    s = SwitchingSource()
    src = CallbackViewSource(s.observe, s.rotate)
    res = ViewpointLoop(src, gr.Gripper(4.0, 0.1), max_views=4).run()
    assert res.views[0].status == "optimal", res.reason
    assert len(res.views) >= 2
    assert res.views[1].switched
    assert not res.views[0].switched
    assert res.views[1].grasp is not None


# ------------------------------------------------------------------ the callback source


def test_fake_camera_loop_matches_exact_silhouette():
    """The vision path end to end: rendered, noisy images → contours → the same descent as the
    exact silhouette, δ within 0.2 % at every view."""
    mesh, gripper = paper_mineral(), paper_gripper()
    r0 = camera_start(*START_CAMERAS[0])
    cam = FakeCamera(mesh, r0, size=256, noise=3.0, seed=2)
    images = ViewpointLoop(cam.source(), gripper, strategy="fixed").run()
    exact = ViewpointLoop(MeshViewSource(mesh), gripper, strategy="fixed").run(r0)
    assert images.reason == exact.reason == "delta_rose"
    assert len(images.views) == len(exact.views)
    np.testing.assert_allclose(images.deltas, exact.deltas, rtol=2e-3)
    assert len(cam.moves) == images.moves
    assert images.views[0].observation.image.dtype == np.uint8


def test_callback_source_forms():
    mesh = paper_mineral()
    r = camera_start(60.0, 10.0)
    sil = gr.silhouette(mesh, r)
    cam = FakeCamera(mesh, r, size=200)
    depth = lambda p: np.atleast_1d(sil.depth_at(p))  # noqa: E731
    gripper = paper_gripper()
    ref = gr.plan_2d(sil.contour(), gripper).best.delta
    img, _ = cam.observe()
    mask = img > 115
    forms = {
        "contour": (sil.contour(), depth),
        "points": (np.asarray(sil.outline), depth),
        "mask": (mask, depth),
        "image": (img, depth),
        "constant depth": (sil.contour(), 10.0),
    }
    for name, (view, dep) in forms.items():
        src = CallbackViewSource(lambda v=view, d=dep: (v, d), lambda a, t: None, pixel_size=cam.pixel_size, origin=cam.origin)
        obs = src.observe()
        plan = gr.plan_2d(obs.contour, gripper)
        tol = 2e-2 if name == "mask" else 5e-3
        assert plan.best.delta == pytest.approx(ref, rel=tol), name
        c = obs.contacts(plan.best)
        if name == "constant depth":
            np.testing.assert_allclose(c.points[:, 2], 10.0)
        else:
            np.testing.assert_allclose(c.points[:, 2], sil.depth_at(plan.best.contacts), atol=0.05)
    # a depth image on the pixel grid, sampled bilinearly: a plane z = 2x + 3y + 1
    h, w = mask.shape
    rows, cols = np.mgrid[0:h, 0:w]
    xs = cam.origin[0] + cols * cam.pixel_size
    ys = cam.origin[1] + rows * cam.pixel_size
    plane = 2 * xs + 3 * ys + 1
    src = CallbackViewSource(lambda: (img, plane), lambda a, t: None, pixel_size=cam.pixel_size, origin=cam.origin)
    obs = src.observe()
    g = gr.plan_2d(obs.contour, gripper).best
    z = obs.contacts(g).points[:, 2]
    np.testing.assert_allclose(z, 2 * g.contacts[:, 0] + 3 * g.contacts[:, 1] + 1, atol=1e-9)


def test_bad_input():
    mesh = paper_mineral()
    gripper = paper_gripper()
    src = MeshViewSource(mesh)
    for kw in ({"strategy": "random"}, {"step_deg": 0.0}, {"step_deg": float("nan")}, {"max_views": 0},
               {"tolerance": -1.0}, {"direction": "up"}, {"closing": "tight"}):
        with pytest.raises(gr.InvalidInputError):
            ViewpointLoop(src, gripper, **kw)
    with pytest.raises(gr.InvalidInputError):
        ViewpointLoop(object(), gripper)
    with pytest.raises(gr.InvalidInputError):
        ViewpointLoop(src, "gripper")
    with pytest.raises(gr.InvalidInputError):
        ViewpointLoop(src, gripper).run(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(gr.InvalidInputError):
        ViewpointLoop(src, gripper).run(np.full((3, 3), np.nan))
    with pytest.raises(TypeError, match="vertices"):  # not a mesh: a wrong Python type
        MeshViewSource("mesh")
    # a failing view is never raised out of run: recorded, and the run ends view_failed
    cb = CallbackViewSource(lambda: "nonsense", lambda a, t: None)
    res = ViewpointLoop(cb, gripper, max_views=4).run()
    assert res.reason == "view_failed" and res.views == [] and res.answer is None
    assert len(res.failures) == 4 and "InvalidInputError" in res.failures[0].error
    with pytest.raises(gr.InvalidInputError):
        ViewpointLoop(src, gripper, strategy="adaptive", direction="programme")
    for kw in ({"certify_deg": 0.0}, {"retries": -1}, {"max_step_deg": float("inf")}, {"max_views": True}):
        with pytest.raises(gr.InvalidInputError):
            ViewpointLoop(src, gripper, **kw)
    cb = CallbackViewSource(lambda: (np.zeros((3, 3, 3)), 0.0), lambda a, t: None)
    with pytest.raises(gr.InvalidInputError):
        cb.observe()
    cb = CallbackViewSource(lambda: (np.zeros((50, 50), dtype=bool), 0.0), lambda a, t: None)
    with pytest.raises(gr.ImageError):
        cb.observe()
    with pytest.raises(gr.InvalidInputError):
        ViewpointLoop(CallbackViewSource(lambda: (None, 0), lambda a, t: None), gripper).run(np.eye(3))
    with pytest.raises(gr.InvalidInputError):
        CallbackViewSource(lambda: None, lambda a, t: None, pixel_size=-1.0)
    with pytest.raises(gr.InvalidInputError):
        CallbackViewSource(1, 2)
    # a depth function that gives garbage: every view fails, recorded
    t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    pts = np.c_[3 * np.cos(t), 2 * np.sin(t)]
    cb = CallbackViewSource(lambda: (pts, lambda p: np.full(len(p), np.nan)), lambda a, t: None)
    res = ViewpointLoop(cb, gr.Gripper(5, 0.1), max_views=3).run()
    assert res.reason == "view_failed" and len(res.failures) == 3 and "depth" in res.failures[0].error


# ------------------------------------------------------------------ the map and the pictures


def test_attractive_region_map_progress_and_symmetry():
    mesh = shapes.mineral_cone(1.0, 2.0, 0.2, 96)
    calls = []
    region = attractive_region_map(mesh, gr.Gripper(3.0, 0.05), polar_steps=7, azimuth_steps=6,
                                   progress=lambda done, total: calls.append((done, total)))
    assert calls[-1] == (42, 42) and len(calls) == 42
    assert region.delta.shape == (7, 6)
    # a body of revolution: δ does not depend on the azimuth (to the 96-gon's facets)
    inner = region.delta[1:-1]
    assert np.all(np.isfinite(inner))
    spread = (inner.max(axis=1) - inner.min(axis=1)) / inner.min(axis=1)
    assert spread.max() < 0.01
    # the side view (polar 90°) is the lowest
    assert np.argmin(inner.mean(axis=1)) + 1 == 3


def test_figures(tmp_path, sim):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from graspar_rs.plot import plot_delta_per_view, plot_region_map, plot_view_sphere

    region = attractive_region_map(sim.mesh, sim.gripper, polar_steps=5, azimuth_steps=4, progress=False)
    fig = plt.figure(figsize=(12, 4))
    plot_view_sphere(sim.runs["fixed"], fig.add_subplot(1, 3, 1, projection="3d"))
    plot_delta_per_view(sim.runs["adaptive"], fig.add_subplot(1, 3, 2))
    plot_region_map(region, fig.add_subplot(1, 3, 3), results=sim.runs["fixed"])
    out = tmp_path / "loop.png"
    fig.savefig(out)
    plt.close(fig)
    assert out.stat().st_size > 10_000
