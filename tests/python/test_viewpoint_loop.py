"""The viewpoint loop's guarantees: certified bottoms checked by an independent tracking of
the bowl, honest stop reasons, no bouncing, failing views skipped, the chart's exact gradient
against finite differences, one run's state not leaking into the next."""

import math

import numpy as np
import pytest

import graspar_rs as gr
from graspar_rs import shapes
from graspar_rs.simulation import paper_gripper, random_rotations, real_like_meshes
from graspar_rs.viewpoint import (
    REASONS,
    CallbackViewSource,
    Chart,
    MeshViewSource,
    ResettableViewSource,
    ViewpointLoop,
    ViewSource,
    rotation_about,
    rotation_from_view,
)
from oracles import neighbour_drop


@pytest.fixture(scope="module")
def meshes():
    return dict(real_like_meshes())


# ------------------------------------------------------------------ the chart


def test_chart_round_trip_and_exact_gradient():
    """Chart coordinates invert the exponential; the exact gradient moved into the chart
    matches central differences of δ over view directions (design note §6), on a smooth
    ellipsoid, at a view and at a view 8° away moved back to the first one's chart."""
    rng = np.random.default_rng(1)
    chart = Chart(rng.normal(size=3))
    for _ in range(10):
        r = rng.normal(size=2) * 0.4
        np.testing.assert_allclose(chart.coords(chart.direction(r)), r, atol=1e-12)
    mesh = shapes.ellipsoid(20.0, 15.0, 11.0, 64)
    gripper = paper_gripper()
    r0 = rotation_about([0.3, -0.5, 0.8], 0.7)

    def delta_at(d):
        rot = rotation_from_view(d)
        return gr.plan_2d(gr.silhouette(mesh, rot).contour(), gripper).best.delta

    chart = Chart(r0[2, :])
    for r1 in (r0, rotation_about([1.0, 0.0, 0.0], math.radians(8.0)) @ r0):
        plan = gr.plan_2d(gr.silhouette(mesh, r1).contour(), gripper)
        grad = gr.delta_gradient(gr.contacts_3d(plan.best, gr.silhouette(mesh, r1)))
        g = chart.gradient(r1, grad)
        # finite differences in the chart of the first view, about the second view's point
        p = chart.coords(r1[2, :])
        h = 5e-3
        fd = np.array([(delta_at(chart.direction(p + h * e)) - delta_at(chart.direction(p - h * e))) / (2 * h) for e in np.eye(2)])
        np.testing.assert_allclose(g, fd, rtol=0.03, atol=1e-3 * plan.best.delta)


# ------------------------------------------------------------------ certified bottoms


def test_certified_bottoms_on_real_like_meshes(meshes):
    """For every certified bottom: the answer is feasible and within the gripper's limits,
    and no view within 6° lowers the tracked δ by more than 0.5 % (oracles.neighbour_drop,
    its own tracking). Every stop reason is one of REASONS; converged runs end feasible."""
    gripper = paper_gripper()
    names = ["pebble 1", "pebble 5", "faceted 2", "faceted 4", "lump 3", "lump 6"]
    certified = 0
    for k, name in enumerate(names):
        for r0 in random_rotations(2, seed=40 + k):
            res = ViewpointLoop(MeshViewSource(meshes[name]), gripper, strategy="adaptive").run(r0)
            assert res.reason in REASONS
            if res.converged:
                assert res.answer.feasible
            if not res.certified:
                continue
            certified += 1
            a = res.answer
            assert a.feasible and a.grasp.within_limits
            assert res.certificate.passed and res.certificate.bound >= a.delta * (1 - 5e-3) - 1e-9
            ratio, where = neighbour_drop(meshes[name], gripper, a.rotation, a.grasp)
            assert ratio >= 1 - 5e-3, (name, where, ratio)
    assert certified >= 9


def test_no_run_ends_converged_on_a_trap(meshes):
    """Both strategies, many starts: a converged run's answer is feasible and within the
    limits; a run that is not converged still answers with the lowest feasible view seen."""
    gripper = paper_gripper()
    for name in ("pebble 2", "pebble 3", "faceted 6", "lump 1"):
        for r0 in random_rotations(3, seed=7):
            for strategy in ("fixed", "adaptive"):
                res = ViewpointLoop(MeshViewSource(meshes[name]), gripper, strategy=strategy).run(r0)
                if res.answer is not None:
                    assert res.answer.feasible and res.answer.grasp.kind == "feasible"
                if res.converged:
                    assert res.reason in ("bottom", "delta_rose", "stationary")
                if res.reason in ("trap", "max_views", "uncertified"):
                    assert not res.converged
                    low = res.lowest
                    assert res.answer is not None and low is not None
                    assert res.answer.delta <= low.delta * (1 + 1e-9) or res.reason == "uncertified"
                # the adaptive base only falls: views taken as better are strictly lower
                if strategy == "adaptive" and res.certified:
                    assert res.answer.delta <= min(v.delta for v in res.views if v.feasible and v.bowl == res.answer.bowl) * (1 + 5e-3)


def test_a_kink_does_not_hide_the_downhill_direction(meshes):
    """Regression: from this start on faceted rock 2 the descent certified a view at a kink
    (its own gradient 5.7 δ-units per radian) by the cutting planes of views on other sides;
    5° away in the view's downhill direction δ was 0.73 % lower (oracles.neighbour_drop).
    Now a view in that direction is required, and the run either certifies a true bottom
    or says it did not."""
    mesh, gripper = meshes["faceted 2"], paper_gripper()
    r0 = random_rotations(3, seed=1009)[0]
    res = ViewpointLoop(MeshViewSource(mesh), gripper, strategy="adaptive").run(r0)
    assert res.answer is not None and res.answer.feasible
    if res.certified:
        ratio, where = neighbour_drop(mesh, gripper, res.answer.rotation, res.answer.grasp)
        assert ratio >= 1 - 5e-3, (where, ratio)
    else:
        assert res.reason in ("uncertified", "max_views")


def test_the_move_back_finds_the_answer_of_a_given_up_bowl(meshes):
    """On pebble 2 every descent ends in traps and the bowls are given up; the run still
    answers with the best feasible view it saw and moves back to it: the view it sees there
    is the answer's bowl (once it was lost, as given up, and the camera stood at a view
    without a grasp)."""
    r0 = random_rotations(3, seed=1002)[1]
    res = ViewpointLoop(MeshViewSource(meshes["pebble 2"]), paper_gripper(), strategy="adaptive").run(r0)
    assert not res.certified and res.answer is not None and res.answer.feasible
    back = res.views[-1]
    assert back.role == "return"
    assert res.camera_at_answer and res.answer is back
    assert back.grasp is not None and back.delta == pytest.approx(res.lowest.delta, rel=1e-6)


# ------------------------------------------------------------------ regressions


#: A view of faceted rock 5 (object → gripper) whose best-but-one bowl (δ 11.361 mm) has a
#: barrier of 0.37 % of δ beside a bowl 3 % lower, and the path of views (chart coordinates
#: about that view, degrees) by which a descent once reached it and certified it.
SHALLOW_VIEW = [
    [0.166050945662, 0.230539922174, 0.958790085331],
    [-0.120403353158, 0.96975342728, -0.212323627575],
    [-0.978739043869, -0.080185002103, 0.188786253325],
]
SHALLOW_PATH = [
    (-8.5499, 2.5543), (7.7127, -5.165), (-4.5137, 0.6291), (3.7562, -2.9235), (-2.7198, -0.1434),
    (1.5842, -1.4576), (-2.2309, -0.2929), (0.0, 0.0), (3.1586, 1.7272),
]


def test_a_shallow_bowl_beside_a_lower_one_is_not_certified(meshes, monkeypatch):
    """Regression: the views of this path, each tracking the bowl from the one before,
    surround the centre and their tangent planes bound δ within the tolerance, so the
    certificate passed; yet 4° away the bowl merges with its lower neighbour and the tracked
    δ jumps 2 % down (oracles.neighbour_drop). A bowl whose barrier is below two tolerances
    beside a lower bowl is refused, and so is the cutting planes' bound on these views."""
    from graspar_rs.viewpoint import horizontal_turn, model
    from graspar_rs.viewpoint.session import Session

    mesh, gripper = meshes["faceted 5"], paper_gripper()
    u, _, vt = np.linalg.svd(np.array(SHALLOW_VIEW))
    center_rot = u @ vt
    chart = Chart(center_rot[2, :])
    first = chart.direction(np.radians(SHALLOW_PATH[0]))
    axis, angle = horizontal_turn(center_rot, first)
    src = MeshViewSource(mesh)
    src.reset(rotation_about(axis, angle) @ center_rot)
    session = Session(src, ViewpointLoop(MeshViewSource(mesh), gripper, strategy="adaptive").settings)
    view = session.look("start", None)
    session.take(view, min(view.plan.grasps, key=lambda g: abs(g.delta - 11.5195)))
    to_run = view.rotation  # object frame → the run's frame (the first view's)
    views = [view]
    for r in SHALLOW_PATH[1:]:
        view = session.go_to(to_run @ chart.direction(np.radians(r)), "step", view)
        views.append(view)
    center = views[7]
    assert center.delta == pytest.approx(11.3613, abs=1e-3) and all(v.bowl == center.bowl for v in views)
    ratio, _ = neighbour_drop(mesh, gripper, center.rotation, center.grasp)
    assert ratio < 1 - 1e-2  # the oracle: more than 1 % lower within 6°
    rho = math.radians(6.0)
    refused = model.check(center, session.chain(center.bowl), rho, 5e-3).certificate
    assert not refused.passed and "barrier" in refused.detail
    # the curvature allowance of the cutting planes refuses the same views on its own too
    monkeypatch.setattr(model, "SHALLOW", 0.0)
    alone = model.check(center, session.chain(center.bowl), rho, 5e-3).certificate
    assert not alone.passed and "lower within the radius" in alone.detail


def test_max_views_only_at_the_limit():
    """Regression: at a tight tolerance a step could ask for the view the camera was
    already at; the rule then looped without moving until its pass limit and reported
    max_views after 11 of 30 views. A run ends max_views only when every view is used."""
    from graspar_rs.simulation import START_CAMERAS, camera_start, paper_mineral

    res = ViewpointLoop(MeshViewSource(paper_mineral()), paper_gripper(), strategy="adaptive", tolerance=1e-3).run(
        camera_start(*START_CAMERAS[1])
    )
    assert res.reason in REASONS
    if res.reason == "max_views":
        assert len(res.views) + len(res.failures) == 30
    assert res.answer is not None and res.answer.feasible


class TwoRegions:
    """A camera whose object shows one outline for view directions with x ≥ 0 and another,
    elsewhere in the image, for x < 0, each with a depth tilted so that the slope points to
    the other region: the tracked bowl vanishes at every crossing (the oscillation case)."""

    def __init__(self):
        t = np.linspace(0, 2 * np.pi, 256, endpoint=False)
        self.a = np.c_[2 * np.cos(t) + 0.3 * np.cos(2 * t), 1.4 * np.sin(t)]
        self.b = np.c_[1.4 * np.cos(t) + 6.0, 2.2 * np.sin(t) - 4.0]
        self.rot = rotation_about([0.0, 1.0, 0.0], 0.04)
        self.seen = []

    def observe(self):
        x = self.rot[2, 0]
        self.seen.append("a" if x >= 0 else "b")
        if x >= 0:
            return self.a, (lambda p: -0.8 * p[:, 0])
        return self.b, (lambda p: 0.8 * (p[:, 0] - 6.0))

    def rotate(self, axis, angle):
        self.rot = rotation_about(axis, angle) @ self.rot


def test_no_bouncing_between_two_views():
    """Regression: this source made the loop bounce between two views 9° apart, switching
    bowls at every view, until max_views. Now a bowl that vanished is given up for good and
    the adaptive base only falls: no run alternates between the regions more than once."""
    gripper = gr.Gripper(4.0, 0.1)
    for strategy in ("fixed", "adaptive"):
        cam = TwoRegions()
        res = ViewpointLoop(CallbackViewSource(cam.observe, cam.rotate), gripper, strategy=strategy, max_views=30).run()
        switches = sum(1 for a, b in zip(cam.seen[:-1], cam.seen[1:]) if a != b)
        bowls = [v.bowl for v in res.views if v.grasp is not None]
        changes = sum(1 for a, b in zip(bowls[:-1], bowls[1:]) if a != b)
        assert res.reason != "max_views", (strategy, cam.seen)
        assert changes <= 2 and switches <= 3, (strategy, cam.seen, bowls)
        assert res.answer is not None and res.answer.feasible


class Flaky:
    """A mesh source whose observe() raises at chosen views (counted from 0)."""

    def __init__(self, mesh, fail_at, error=gr.ContourError):
        self.inner = MeshViewSource(mesh)
        self.fail_at = set(fail_at)
        self.calls = 0
        self.error = error

    @property
    def rotation(self):
        return self.inner.rotation

    def reset(self, rotation):
        self.inner.reset(rotation)

    def observe(self):
        k = self.calls
        self.calls += 1
        if k in self.fail_at:
            raise self.error(f"fit failed at call {k}")
        return self.inner.observe()

    def rotate(self, axis, angle):
        self.inner.rotate(axis, angle)


def test_failing_views_are_retried_then_skipped():
    mesh = real_like_meshes()[0][1]
    gripper = paper_gripper()
    r0 = random_rotations(1, seed=5)[0]
    clean = ViewpointLoop(MeshViewSource(mesh), gripper, strategy="adaptive").run(r0)
    # one failure at the first view: the retry succeeds, nothing else changes
    src = Flaky(mesh, {0})
    res = ViewpointLoop(src, gripper, strategy="adaptive").run(r0)
    assert res.failures == []
    np.testing.assert_array_equal(res.deltas, clean.deltas)
    # the first view fails twice (retries=1): it is skipped, recorded, and the search goes on
    for strategy in ("fixed", "adaptive"):
        src = Flaky(mesh, {0, 1})
        res = ViewpointLoop(src, gripper, strategy=strategy).run(r0)
        assert len(res.failures) == 1 and res.failures[0].position == 0 and res.failures[0].attempts == 2
        assert "ContourError" in res.failures[0].error
        assert res.views[0].role == "search" and res.answer is not None and res.answer.feasible
    # a failing view in the middle of the descent (any exception type) is skipped too
    src = Flaky(mesh, {3, 4}, error=RuntimeError)
    res = ViewpointLoop(src, gripper, strategy="adaptive").run(r0)
    assert len(res.failures) == 1 and "RuntimeError" in res.error
    assert res.answer is not None and res.answer.feasible


def test_a_failing_move_ends_the_run():
    mesh = real_like_meshes()[0][1]

    class Stuck(MeshViewSource):
        def rotate(self, axis, angle):
            raise OSError("robot stopped")

    res = ViewpointLoop(Stuck(mesh), paper_gripper(), strategy="adaptive").run(random_rotations(1, seed=5)[0])
    assert res.reason == "view_failed" and "robot stopped" in res.error
    assert res.answer is not None and res.answer is res.views[0] and res.moves == 0


def test_runs_do_not_share_state():
    """Per-run state lives outside the loop object: running twice gives the same result,
    and a run between them on another start changes nothing."""
    mesh = real_like_meshes()[7][1]
    loop = ViewpointLoop(MeshViewSource(mesh), paper_gripper(), strategy="adaptive")
    a, b = random_rotations(2, seed=9)
    first = loop.run(a)
    loop.run(b)
    again = loop.run(a)
    np.testing.assert_array_equal(again.deltas, first.deltas)
    assert again.reason == first.reason and again.moves == first.moves


def test_sources_follow_the_protocol():
    mesh = shapes.icosphere(1.0, 4)
    assert isinstance(MeshViewSource(mesh), ResettableViewSource)
    cb = CallbackViewSource(lambda: None, lambda a, t: None)
    assert isinstance(cb, ViewSource) and not isinstance(cb, ResettableViewSource)
