"""The 2D planner from Python, against oracles computed here with numpy."""

from pathlib import Path

import numpy as np
import pytest

import graspar_rs as gr
from oracles import largest_gap, nearest_distance

FINGERS = np.array([np.pi, np.pi / 3, -np.pi / 3])


def blob(seed, amp=0.3, n=300):
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = np.ones_like(t)
    for k in range(2, 7):
        r += amp * rng.uniform(0.2, 1.0) / (k - 1) * np.cos(k * t + rng.uniform(0, 2 * np.pi))
    return np.c_[r * np.cos(t), r * np.sin(t)]


def unlimited():
    return gr.Gripper(1e9, 0.0)


@pytest.mark.parametrize("seed", [0, 1, 2, 5])
def test_grasps_satisfy_the_design_invariants(seed):
    c = gr.Contour.from_points(blob(seed))
    plan = gr.plan_2d(c, unlimited())
    assert len(plan) == len(plan.grasps) > 0
    for g in plan.grasps:
        assert 0 <= g.theta < 2 * np.pi / 3
        u = np.c_[np.cos(g.theta + FINGERS), np.sin(g.theta + FINGERS)]
        assert np.allclose(g.center + g.delta * u, g.contacts, atol=1e-9)
        for p in g.contacts:
            assert nearest_distance(c, p) < 1e-7
        assert np.allclose(c.evaluate(g.params), g.contacts, atol=1e-9)
        # Proposition 1 by numpy
        q = (g.contacts - g.center) / g.delta
        z = np.c_[g.normals, g.normals[:, 1] * q[:, 0] - g.normals[:, 0] * q[:, 1]]
        assert abs(np.linalg.det(z)) < 1e-7
        # the tangent-line minimum is the grasp itself
        th, d, cen = gr.min_triangle_on_lines(g.contacts, g.normals)
        assert d == pytest.approx(g.delta, rel=1e-9)
        assert np.allclose(cen, g.center, atol=1e-7)
        assert (largest_gap(g.normals) >= np.pi) == g.escape == (g.kind == "trap")
        assert g.basin[0] <= g.theta <= g.basin[1]
        assert g.depth >= 0


def test_circle_has_one_free_grasp_and_the_landscape_is_flat():
    t = np.linspace(0, 2 * np.pi, 256, endpoint=False)
    plan = gr.plan_2d(gr.Contour.from_points(2.0 * np.c_[np.cos(t), np.sin(t)]), unlimited())
    assert len(plan.grasps) == 1
    g = plan.best
    assert g.orientation_free and g.depth == 0 and g.quality == 0 and g.holds_centroid
    assert g.theta_range[1] - g.theta_range[0] == pytest.approx(2 * np.pi / 3)
    assert g.delta == pytest.approx(2.0, rel=1e-6)
    theta, delta, branch = plan.landscape
    assert theta.shape == delta.shape == branch.shape
    assert np.allclose(delta, 2.0, rtol=1e-6)
    assert branch.dtype == np.int64


def test_equivariance_under_rotation_scaling_translation():
    pts = blob(3)
    base = gr.plan_2d(gr.Contour.from_points(pts), unlimited())
    a, s, tr = 0.9, 3.0, np.array([5.0, -2.0])
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    moved = gr.plan_2d(gr.Contour.from_points(s * pts @ rot.T + tr), unlimited())
    assert len(base.grasps) == len(moved.grasps)
    for g in base.grasps:
        c = s * rot @ g.center + tr
        h = min(moved.grasps, key=lambda h: np.linalg.norm(h.center - c))
        assert np.linalg.norm(h.center - c) < 1e-7 * s
        assert h.delta == pytest.approx(s * g.delta, rel=1e-9)
        dth = (h.theta - g.theta - a) % (2 * np.pi / 3)
        assert min(dth, 2 * np.pi / 3 - dth) < 1e-6
        assert h.kind == g.kind


def test_limits_and_best():
    c = gr.Contour.from_points(blob(11, amp=0.45))
    plan = gr.plan_2d(c, unlimited())
    feasible = [g.delta for g in plan.grasps if g.kind == "feasible"]
    assert feasible
    tight = gr.plan_2d(c, gr.Gripper(min(feasible) * 0.9, min(feasible) * 0.5))
    assert tight.best is None  # an answer, not an error
    assert all(not g.within_limits for g in tight.grasps)
    if plan.best is not None:
        assert plan.best.kind == "feasible" and plan.best.within_limits
        assert plan.best is not None and plan.grasps[0].delta == plan.best.delta


def test_finger_radius_moves_the_axes_outward():
    t = np.linspace(0, 2 * np.pi, 300, endpoint=False)
    c = gr.Contour.from_points(np.c_[2 * np.cos(t), np.sin(t)])
    g0 = gr.plan_2d(c, gr.Gripper(10, 0, 0.0)).grasps
    g1 = gr.plan_2d(c, gr.Gripper(10, 0, 0.2)).grasps
    assert len(g0) == len(g1)
    for g in g1:
        assert np.allclose(np.linalg.norm(g.fingers - g.contacts, axis=1), 0.2, atol=1e-5)
        for p in g.contacts:
            assert nearest_distance(c, p) < 1e-7


def test_algorithm1_finds_a_planner_bottom():
    t = np.linspace(0, 2 * np.pi, 256, endpoint=False)
    c = gr.Contour.from_points(np.c_[2 * np.cos(t) + 0.3 * np.cos(2 * t), 1.4 * np.sin(t)])
    g = gr.algorithm1(c, unlimited())
    assert g is not None
    assert any(abs(h.delta - g.delta) < 1e-6 for h in gr.plan_2d(c, unlimited()).grasps)
    assert np.isnan(g.depth)


def test_min_triangle_on_lines_against_a_scan():
    p = np.array([[-1.0, 0.2], [0.6, 1.1], [0.7, -0.9]])
    n = np.array([[1.0, 0.1], [-0.4, -1.0], [-0.7, 0.8]])
    n = n / np.linalg.norm(n, axis=1)[:, None]
    th, d, c = gr.min_triangle_on_lines(p, n)
    def radius(tt):
        u = np.c_[np.cos(tt + FINGERS), np.sin(tt + FINGERS)]
        m = np.c_[n, (n * u).sum(1)]
        try:
            sol = np.linalg.solve(m, (n * p).sum(1))
        except np.linalg.LinAlgError:
            return np.inf
        return sol[2] if sol[2] > 0 else np.inf

    grid = np.linspace(0, 2 * np.pi, 3600, endpoint=False)
    k = int(np.argmin([radius(tt) for tt in grid]))
    lo, hi = grid[k] - 2 * np.pi / 3600, grid[k] + 2 * np.pi / 3600
    g = (5**0.5 - 1) / 2
    for _ in range(80):  # golden section
        a, b = hi - g * (hi - lo), lo + g * (hi - lo)
        if radius(a) < radius(b):
            hi = b
        else:
            lo = a
    best = radius(0.5 * (lo + hi))
    assert d == pytest.approx(best, rel=1e-6)
    u = np.c_[np.cos(th + FINGERS), np.sin(th + FINGERS)]
    assert np.allclose(((c + d * u - p) * n).sum(1), 0, atol=1e-12)


def test_translational_escape_cases():
    def dirs(*deg):
        a = np.radians(deg)
        return np.c_[np.cos(a), np.sin(a)]

    assert not gr.translational_escape(dirs(0, 120, 240))
    assert gr.translational_escape(dirs(0, 80, 170))
    assert gr.translational_escape(dirs(0, 90, 180))  # gap exactly π: escapes
    with pytest.raises(gr.ContactError):
        gr.translational_escape(np.zeros((3, 2)))
    with pytest.raises(gr.InvalidInputError):
        gr.translational_escape(np.zeros((3, 3)))


@pytest.mark.parametrize(
    "args",
    [(1.0, 1.0), (1.0, -0.1), (float("nan"), 0.0), (1.0, 0.0, -1.0), (0.0, 0.0), (float("inf"), 0.0)],
)
def test_gripper_validation(args):
    with pytest.raises(gr.InvalidInputError):
        gr.Gripper(*args)


def test_plan_options_validation():
    c = gr.Contour.from_points(blob(0))
    with pytest.raises(gr.InvalidInputError):
        gr.plan_2d(c, unlimited(), min_depth=-1.0)
    with pytest.raises(gr.InvalidInputError):
        gr.algorithm1(c, unlimited(), eps=0.0)


def test_batch_equals_serial_and_threads_release_the_gil():
    import threading

    cs = [gr.Contour.from_points(blob(s, amp=0.4)) for s in range(16)]
    g = unlimited()
    serial = [gr.plan_2d(c, g) for c in cs]
    for threads in (1, 2, 0):
        batch = gr.plan_2d_batch(cs, g, threads=threads)
        for a, b in zip(serial, batch):
            assert [x.delta for x in a.grasps] == [y.delta for y in b.grasps]  # bit-identical
            assert [x.theta for x in a.grasps] == [y.theta for y in b.grasps]
    # many Python threads at once give the serial results
    out = [None] * len(cs)

    def work(i):
        out[i] = gr.plan_2d(cs[i], g)

    ts = [threading.Thread(target=work, args=(i,)) for i in range(len(cs))]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    for a, b in zip(serial, out):
        assert [x.delta for x in a.grasps] == [y.delta for y in b.grasps]


def test_batch_error_modes():
    c = gr.Contour.from_points(blob(0))
    with pytest.raises(gr.InvalidInputError):
        gr.plan_2d_batch([c], unlimited(), errors="ignore")
    with pytest.raises(gr.InvalidInputError, match="contour 0"):
        gr.plan_2d_batch([c], unlimited(), min_depth=-1.0)
    r = gr.plan_2d_batch([c], unlimited(), min_depth=-1.0, errors="return")
    assert isinstance(r[0], gr.InvalidInputError)


# Outlines on which the planner once went wrong, with values from an independent NumPy
# reference planner (benches/reference_planner.py) that agree with it to 1e-10 elsewhere.
def test_regression_a_run_away_trace_plans():
    plan = gr.plan_2d(gr.Contour.from_points(blob(61, 0.5)), unlimited())
    assert len(plan.grasps) == 4


# Contours on which the planner once failed, kept as their splines: a fit of the same points
# today starts elsewhere (at the point fixed by the shape) and is a slightly different curve.
REGRESSIONS = np.load(Path(__file__).resolve().parents[1] / "fixtures" / "planner_regressions.npz")


def regression(seed, amp):
    return gr.Contour.from_control_points(REGRESSIONS[f"blob_{seed}_{amp}"])


def test_regression_an_island_branch_is_found():
    plan = gr.plan_2d(regression(1, 0.5), unlimited())
    assert plan.branches == 2
    assert any(abs(g.delta - 0.93665) < 1e-4 and g.kind == "trap" for g in plan.grasps)


def test_regression_depth_and_basin_across_a_narrow_bowl():
    plan = gr.plan_2d(regression(31, 0.7), unlimited())
    g = min(plan.grasps, key=lambda g: abs(g.delta - 0.373423653))
    assert g.depth == pytest.approx(0.40906, abs=2e-4)
    assert np.degrees(g.basin[0]) == pytest.approx(82.1, abs=0.5)
    assert np.degrees(g.basin[1]) == pytest.approx(96.0, abs=0.5)
    plan = gr.plan_2d(regression(62, 0.6), unlimited())
    assert any(abs(g.delta - 0.651598606) < 1e-6 for g in plan.grasps)
    near = min(plan.grasps, key=lambda g: abs(g.delta - 0.651530346))
    assert near.depth == pytest.approx(7.13e-5, rel=0.02)


def test_regression_branches_are_not_counted_twice():
    assert gr.plan_2d(gr.Contour.from_points(blob(3, 0.7)), unlimited()).branches == 4
    assert gr.plan_2d(gr.Contour.from_points(blob(34, 0.6)), unlimited()).branches == 2


def test_basins_of_neighbouring_bowls_meet():
    plan = gr.plan_2d(regression(62, 0.6), unlimited())
    a = min(plan.grasps, key=lambda g: abs(g.delta - 0.651598606))
    b = min(plan.grasps, key=lambda g: abs(g.delta - 0.651530346))
    assert abs(a.basin[1] - b.basin[0]) < 1e-6 or abs(b.basin[1] - a.basin[0]) < 1e-6


def test_theta_at_the_wrap_is_zero_with_finger_1_on_the_left():
    # the README's first snippet: a grasp symmetric about the x axis, θ = 0 up to rounding
    t = np.linspace(0, 2 * np.pi, 256, endpoint=False)
    outline = np.c_[30 * np.cos(t) + 5 * np.cos(2 * t), 22 * np.sin(t)]
    for flip in (False, True):
        pts = outline[::-1] if flip else outline
        g = gr.plan_2d(gr.Contour.from_points(pts), gr.Gripper(45.0, 8.0, 2.0)).best
        assert g.theta == 0.0
        # F1 at angle π from the centre, F2 above, F3 below
        assert g.contacts[0, 0] < g.center[0]
        assert g.contacts[1, 1] > 0 > g.contacts[2, 1]
