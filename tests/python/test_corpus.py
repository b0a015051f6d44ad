"""Bad-input corpus: every public function of the module fed hostile input.

Each case states its outcome: either one exception class of the documented hierarchy
(GraspError > InvalidInputError > ContourError / MeshError / ImageError / ContactError,
FileReadError, ComputationError; TypeError only where a Python argument has the wrong type)
or a valid answer, with a property of that answer checked against an oracle computed here.
A panic (pyo3's PanicException, a BaseException) is a failure of every case.
"""

import math
import os
import tempfile

import numpy as np
import pytest

import graspar_rs as gr
from oracles import largest_gap, polygon_area

# The corpus may grow, never shrink: raise this when adding cases.
CORPUS_CASES = 391

CASES = []


class Valid:
    """Expected outcome: a result, checked by `check(result)` (asserts)."""

    def __init__(self, check):
        self.check = check


def case(name, expect):
    def register(fn):
        CASES.append((name, expect, fn))
        return fn

    return register


def cases(names_and_inputs, expect, make):
    """Registers one case per (name, input) pair, each calling make(input)."""
    for name, x in names_and_inputs:
        CASES.append((name, expect, (lambda x=x: make(x))))


# ---------------------------------------------------------------- fixtures and oracles


def circle(n=200, r=1.0, c=(0.0, 0.0)):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.c_[c[0] + r * np.cos(t), c[1] + r * np.sin(t)]


def egg(n=200, s=1.0, c=(0.0, 0.0)):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.c_[c[0] + s * (2 * np.cos(t) + 0.3 * np.cos(2 * t)), c[1] + s * 1.4 * np.sin(t)]


def star(teeth, n, amp):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = 1 + amp * np.cos(teeth * t)
    return np.c_[r * np.cos(t), r * np.sin(t)]


EGG = gr.Contour.from_points(egg())
CIRCLE = gr.Contour.from_points(circle())
UNLIMITED = gr.Gripper(1e9, 0.0)
S3 = math.sqrt(3) / 2


def contour_ok(c, area, rel=1e-3):
    assert isinstance(c, gr.Contour)
    assert c.area > 0
    assert c.area == pytest.approx(area, rel=rel)
    return True


def check_plan(c, plan, scale=1.0):
    """Every grasp: contacts on the contour, equilateral, class agrees with a numpy gap."""
    assert isinstance(plan, gr.Plan2D)
    for g in plan.grasps:
        assert np.all(np.isfinite(g.contacts)) and g.delta > 0
        assert np.allclose(c.evaluate(g.params), g.contacts, atol=1e-7 * scale)
        side = np.linalg.norm(g.fingers - np.roll(g.fingers, 1, axis=0), axis=1)
        assert np.allclose(side, math.sqrt(3) * g.delta, rtol=1e-7)
        assert (largest_gap(g.normals) >= np.pi) == (g.kind == "trap")


def tetra(scale=1.0, shift=0.0):
    v = scale * np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float) + shift
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    return v, f


def contacts(scale=1.0, z=(0.0, 0.0, 0.0)):
    a = np.array([np.pi, np.pi / 3, -np.pi / 3])
    u = np.c_[np.cos(a), np.sin(a), np.zeros(3)]
    p = scale * u.copy()
    p[:, 2] = np.asarray(z) * scale
    return p, -u, -u


# ---------------------------------------------------------------- Contour.from_points

BAD_POINT_ARRAYS = [
    ("points empty list", []),
    ("points empty (0,2)", np.zeros((0, 2))),
    ("points 1-D", np.arange(10.0)),
    ("points 3-D", np.zeros((4, 4, 2))),
    ("points (N,3)", np.zeros((10, 3))),
    ("points (N,1)", np.zeros((10, 1))),
    ("points strings", np.array([["a", "b"]] * 10)),
    ("points complex", circle().astype(complex)),
    ("points object dtype", np.array([[object(), 1.0]] * 10, dtype=object)),
    ("points ragged list", [[0.0, 1.0], [2.0]]),
    ("points scalar", 3.0),
]
cases(BAD_POINT_ARRAYS, gr.InvalidInputError, lambda x: gr.Contour.from_points(x))


def with_value(v, row=17):
    p = circle()
    p[row, 1] = v
    return p


cases(
    [
        ("points NaN", with_value(np.nan)),
        ("points +inf", with_value(np.inf)),
        ("points -inf", with_value(-np.inf)),
        ("points all NaN", np.full((50, 2), np.nan)),
        ("points NaN first row", with_value(np.nan, 0)),
    ],
    gr.InvalidInputError,
    lambda x: gr.Contour.from_points(x),
)

cases(
    [
        ("one point", [[1.0, 2.0]]),
        ("two points", [[0.0, 0.0], [1.0, 0.0]]),
        ("200 copies of one point", np.ones((200, 2))),
        ("three collinear points", [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]),
        ("100 collinear points", np.c_[np.linspace(0, 1, 100), np.linspace(0, 2, 100)]),
        ("collinear there and back", np.r_[np.c_[np.arange(50.0), np.zeros(50)], np.c_[np.arange(50.0)[::-1], np.zeros(50)]]),
        ("circle at 1e-310 (subnormal)", circle(r=1e-310)),
    ],
    gr.ContourError,
    lambda x: gr.Contour.from_points(x),
)


# a triangle is densified along its edges and fitted
case("three points", Valid(lambda c: abs(c.area - 0.5) < 0.03))(lambda: gr.Contour.from_points([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]))


def figure_eight(n=200):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.c_[np.sin(t), np.sin(t) * np.cos(t)]


def bowtie_dense(n=50):
    corners = np.array([[0, 0], [1, 1], [1, 0], [0, 1]], float)
    out = []
    for i in range(4):
        a, b = corners[i], corners[(i + 1) % 4]
        for s in np.linspace(0, 1, n, endpoint=False):
            out.append(a + s * (b - a))
    return np.array(out)


cases(
    [
        ("figure eight", figure_eight()),
        ("bowtie", bowtie_dense()),
        ("circle traced twice", np.r_[circle(), circle() * 0.999]),
    ],
    gr.ContourError,
    lambda x: gr.Contour.from_points(x),
)


for name, (pts, area) in [
    ("circle 1e-12", (circle(r=1e-12), math.pi * 1e-24)),
    ("circle 1e12", (circle(r=1e12), math.pi * 1e24)),
    ("circle 1e-6 far from origin", (circle(r=1e-6, c=(1e3, 1e3)), math.pi * 1e-12)),
    ("circle r=1 at 1e8", (circle(c=(1e8, -1e8)), math.pi)),
    ("clockwise circle", (circle()[::-1].copy(), math.pi)),
    ("every point twice", (np.repeat(circle(), 2, axis=0), math.pi)),
    ("closing point repeated", (np.r_[circle(), circle()[:1]], math.pi)),
    (
        "square with collinear sides",
        (
            np.r_[
                np.c_[np.linspace(-1, 1, 30, endpoint=False), -np.ones(30)],
                np.c_[np.ones(30), np.linspace(-1, 1, 30, endpoint=False)],
                np.c_[np.linspace(1, -1, 30, endpoint=False), np.ones(30)],
                np.c_[-np.ones(30), np.linspace(1, -1, 30, endpoint=False)],
            ],
            4.0,
        ),
    ),
    ("integer dtype", ((100 * circle()).astype(np.int64), polygon_area((100 * circle()).astype(np.int64).astype(float)))),
    ("float32 dtype", (circle().astype(np.float32), math.pi)),
    ("Fortran order", (np.asfortranarray(circle()), math.pi)),
    ("strided view", (circle(400)[::2], math.pi)),
    ("list of tuples", ([tuple(p) for p in circle()], math.pi)),
    ("20000 points", (circle(20000), math.pi)),
    ("noise 1e-12 on circle", (circle() + 1e-12 * np.random.default_rng(0).standard_normal((200, 2)), math.pi)),
]:
    CASES.append(
        (
            name,
            Valid(lambda c, area=area: contour_ok(c, area, rel=2e-3)),
            (lambda pts=pts: gr.Contour.from_points(pts)),
        )
    )

cases(
    [
        ("smoothing negative", {"smoothing": -1.0}),
        ("smoothing NaN", {"smoothing": float("nan")}),
        ("smoothing inf", {"smoothing": float("inf")}),
        ("control_points 0", {"control_points": 0}),
        ("control_points 2", {"control_points": 2}),
        ("control_points above points", {"control_points": 5000}),
    ],
    gr.InvalidInputError,
    lambda kw: gr.Contour.from_points(circle(), **kw),
)
cases(
    [
        ("control_points negative", {"control_points": -3}),
        ("parameter_correction negative", {"parameter_correction": -1}),
    ],
    gr.InvalidInputError,
    lambda kw: gr.Contour.from_points(circle(), **kw),
)
cases(
    [
        ("smoothing string", {"smoothing": "a"}),
        ("adaptive_knots string", {"adaptive_knots": "yes"}),
    ],
    TypeError,
    lambda kw: gr.Contour.from_points(circle(), **kw),
)

# ---------------------------------------------------------------- Contour.from_control_points

cases(
    [
        ("control points empty", np.zeros((0, 2))),
        ("control points NaN", np.array([[np.nan, 0.0]] * 8)),
        ("control points wrong shape", np.zeros((8, 3))),
    ],
    gr.InvalidInputError,
    gr.Contour.from_control_points,
)
cases(
    [
        ("control points two", np.array([[0.0, 0.0], [1.0, 0.0]])),
        ("control points collinear", np.c_[np.arange(8.0), np.zeros(8)]),
    ],
    gr.InvalidInputError,
    gr.Contour.from_control_points,
)
case("control points four", gr.InvalidInputError)(lambda: gr.Contour.from_control_points([[0, 0], [1, 0], [1, 1], [0, 1]]))
case("control points octagon", Valid(lambda c: 0 < c.area < polygon_area(circle(8))))(lambda: gr.Contour.from_control_points(circle(8)))
case("parameter_correction huge stops when converged", Valid(lambda c: c.area == pytest.approx(math.pi, rel=1e-3)))(
    lambda: gr.Contour.from_points(circle(), parameter_correction=10**9)
)

# ---------------------------------------------------------------- Contour methods


def periodic(f):
    def check(v):
        a, b = v
        assert np.allclose(a, b, atol=1e-9)

    return check


case("evaluate at 1e9 is periodic", Valid(periodic(None)))(lambda: (EGG.evaluate(1e9 + 0.25), EGG.evaluate(0.25)))
case("evaluate at -0.75 is periodic", Valid(periodic(None)))(lambda: (EGG.evaluate(-0.75), EGG.evaluate(0.25)))
case("evaluate empty array", Valid(lambda v: v.shape == (0, 2)))(lambda: EGG.evaluate(np.zeros(0)))
cases(
    [
        ("evaluate NaN", float("nan")),
        ("evaluate inf", float("inf")),
        ("evaluate array with NaN", np.array([0.1, np.nan])),
        ("evaluate 2-D array", np.zeros((2, 2))),
        ("evaluate strings", np.array(["a"])),
    ],
    gr.InvalidInputError,
    EGG.evaluate,
)
cases(
    [("tangent NaN", float("nan")), ("normal inf", float("inf"))],
    gr.InvalidInputError,
    lambda x: (EGG.tangent(x), EGG.normal(x)),
)
case("curvature NaN", gr.InvalidInputError)(lambda: EGG.curvature(float("nan")))
case("sample 0", gr.InvalidInputError)(lambda: EGG.sample(0))
case("sample negative", gr.InvalidInputError)(lambda: EGG.sample(-1))
case("sample 1", Valid(lambda s: s.shape == (1, 2)))(lambda: EGG.sample(1))
case(
    "normals are unit and inward on the egg",
    Valid(lambda nv: np.allclose(np.linalg.norm(nv[1], axis=1), 1) and np.all(np.sum(nv[1] * -nv[0], axis=1) > 0)),
)(lambda: (EGG.evaluate(np.linspace(0, 1, 50)) - [0.15, 0.0], EGG.normal(np.linspace(0, 1, 50))))

# ---------------------------------------------------------------- Gripper

cases(
    [
        ("gripper negative open", (-1.0, 0.0, 0.0)),
        ("gripper closed above open", (1.0, 2.0, 0.0)),
        ("gripper NaN open", (float("nan"), 0.0, 0.0)),
        ("gripper NaN closed", (1.0, float("nan"), 0.0)),
        ("gripper negative closed", (1.0, -0.5, 0.0)),
        ("gripper negative finger", (1.0, 0.0, -0.1)),
        ("gripper NaN finger", (1.0, 0.0, float("nan"))),
        ("gripper inf finger", (1.0, 0.0, float("inf"))),
        ("gripper zero open", (0.0, 0.0, 0.0)),
    ],
    gr.InvalidInputError,
    lambda a: gr.Gripper(*a),
)
case("gripper open inf", gr.InvalidInputError)(lambda: gr.Gripper(float("inf"), 0.0))
case("gripper open 1e300", Valid(lambda g: g.admits(1e299)))(lambda: gr.Gripper(1e300, 0.0))
case("gripper string", TypeError)(lambda: gr.Gripper("1", 0.0))
case("gripper admits NaN is False", Valid(lambda v: v is False))(lambda: gr.Gripper(2.0, 1.0).admits(float("nan")))

# ---------------------------------------------------------------- plan_2d


def planned(pts, gripper=UNLIMITED, scale=1.0, **kw):
    c = gr.Contour.from_points(pts)
    p = gr.plan_2d(c, gripper, **kw)
    check_plan(c, p, scale)
    return c, p


case(
    "plan circle: one grasp, orientation free",
    Valid(lambda cp: len(cp[1]) == 1 and cp[1].best is not None and cp[1].best.orientation_free),
)(lambda: planned(circle()))
case("plan egg 1e-12", Valid(lambda cp: len(cp[1]) > 0))(lambda: planned(egg(s=1e-12), scale=1e-12))
case("plan egg 1e12", Valid(lambda cp: len(cp[1]) > 0))(lambda: planned(egg(s=1e12), scale=1e12))
case("plan egg at 1e6", Valid(lambda cp: len(cp[1]) > 0))(lambda: planned(egg(c=(1e6, 1e6)), scale=1.0))
case("plan near-circle (1e-9 bump)", Valid(lambda cp: True))(lambda: planned(star(5, 400, 1e-9)))
case("plan star 60 teeth", Valid(lambda cp: len(cp[1]) > 0))(lambda: planned(star(60, 2400, 0.02)))
case("plan square", Valid(lambda cp: len(cp[1]) > 0))(
    lambda: planned(np.r_[
        np.c_[np.linspace(-1, 1, 30, endpoint=False), -np.ones(30)],
        np.c_[np.ones(30), np.linspace(-1, 1, 30, endpoint=False)],
        np.c_[np.linspace(1, -1, 30, endpoint=False), np.ones(30)],
        np.c_[-np.ones(30), np.linspace(1, -1, 30, endpoint=False)]])
)
case("plan gripper too small: no usable grasp", Valid(lambda cp: cp[1].best is None and len(cp[1]) > 0))(
    lambda: planned(egg(), gr.Gripper(0.2, 0.1))
)
case("plan gripper too large closed radius", Valid(lambda cp: cp[1].best is None))(
    lambda: planned(egg(), gr.Gripper(100.0, 50.0))
)
case("plan finger wider than the object", Valid(lambda cp: all(g.delta > 5 for g in cp[1].grasps)))(
    lambda: planned(egg(), gr.Gripper(1e9, 0.0, 5.0))
)
cases(
    [
        ("min_depth negative", -1.0),
        ("min_depth NaN", float("nan")),
        ("min_depth inf", float("inf")),
    ],
    gr.InvalidInputError,
    lambda d: gr.plan_2d(EGG, UNLIMITED, min_depth=d),
)
case("min_depth huge merges everything", Valid(lambda p: len(p) <= 1))(lambda: gr.plan_2d(EGG, UNLIMITED, min_depth=10.0))
case("plan_2d contour None", TypeError)(lambda: gr.plan_2d(None, UNLIMITED))
case("plan_2d gripper wrong type", TypeError)(lambda: gr.plan_2d(EGG, (1.0, 0.0)))

# ---------------------------------------------------------------- plan_2d_batch


def batch_equals_serial(res, contours):
    assert len(res) == len(contours)
    for r, c in zip(res, contours):
        s = gr.plan_2d(c, UNLIMITED)
        assert [g.delta for g in r.grasps] == [g.delta for g in s.grasps]
    return True


case("batch empty", Valid(lambda r: r == []))(lambda: gr.plan_2d_batch([], UNLIMITED))
case("batch one", Valid(lambda r: batch_equals_serial(r, [EGG])))(lambda: gr.plan_2d_batch([EGG], UNLIMITED))
case("batch threads=1", Valid(lambda r: batch_equals_serial(r, [EGG, CIRCLE])))(
    lambda: gr.plan_2d_batch([EGG, CIRCLE], UNLIMITED, threads=1)
)
case("batch errors bad value", gr.InvalidInputError)(lambda: gr.plan_2d_batch([EGG], UNLIMITED, errors="ignore-all"))
case("batch threads negative", gr.InvalidInputError)(lambda: gr.plan_2d_batch([EGG], UNLIMITED, threads=-1))
case("batch contains None", TypeError)(lambda: gr.plan_2d_batch([EGG, None], UNLIMITED))
case("batch not a sequence", TypeError)(lambda: gr.plan_2d_batch(5, UNLIMITED))
case("batch min_depth NaN", gr.InvalidInputError)(lambda: gr.plan_2d_batch([EGG], UNLIMITED, min_depth=float("nan")))

# ---------------------------------------------------------------- algorithm1

cases(
    [("eps 0", 0.0), ("eps negative", -1e-9), ("eps NaN", float("nan")), ("eps 1", 1.0)],
    gr.InvalidInputError,
    lambda e: gr.algorithm1(EGG, UNLIMITED, e),
)
# below the resolution of x the bisection cannot narrow: its cap is hit and reported
case("algorithm1 eps below ulp terminates", gr.ComputationError)(
    lambda: gr.algorithm1(EGG, UNLIMITED, 1e-300)
)
case("algorithm1 circle", Valid(lambda g: g is None or abs(g.delta - 1) < 1e-3))(lambda: gr.algorithm1(CIRCLE, UNLIMITED))

# ---------------------------------------------------------------- min_triangle_on_lines, translational_escape

P3 = np.array([[-1.0, 0.0], [0.5, S3], [0.5, -S3]])
N3 = -P3
cases(
    [
        ("lines wrong shape", (np.zeros((2, 2)), N3)),
        ("lines NaN point", (np.array([[np.nan, 0.0], [0.5, S3], [0.5, -S3]]), N3)),
        ("lines inf normal", (P3, np.array([[np.inf, 0.0], [0.5, S3], [0.5, -S3]]))),
        ("lines zero normal", (P3, np.array([[0.0, 0.0], [-0.5, -S3], [-0.5, S3]]))),
        ("lines (3,3)", (np.zeros((3, 3)), N3)),
    ],
    gr.InvalidInputError,
    lambda pn: gr.min_triangle_on_lines(*pn),
)
cases(
    [
        ("lines all parallel", (P3, np.array([[1.0, 0.0]] * 3))),
        ("lines coincident points same normal", (np.zeros((3, 2)), np.array([[1.0, 0.0]] * 3))),
    ],
    gr.ContactError,
    lambda pn: gr.min_triangle_on_lines(*pn),
)
case("lines unit triangle", Valid(lambda r: abs(r[1] - 1.0) < 1e-12 and np.allclose(r[2], 0, atol=1e-12)))(
    lambda: gr.min_triangle_on_lines(P3, N3)
)
case("lines at 1e12", Valid(lambda r: abs(r[1] / 1e12 - 1.0) < 1e-9))(lambda: gr.min_triangle_on_lines(1e12 * P3, N3))
case("lines unnormalised normals", Valid(lambda r: abs(r[1] - 1.0) < 1e-12))(lambda: gr.min_triangle_on_lines(P3, 7 * N3))

cases(
    [
        ("escape empty", np.zeros((0, 2))),
        ("escape NaN", np.array([[np.nan, 0.0], [0.0, 1.0], [1.0, 0.0]])),
        ("escape zero normal", np.array([[0.0, 0.0], [0.0, 1.0], [1.0, 0.0]])),
        ("escape wrong shape", np.zeros((3, 3))),
        ("escape strings", np.array([["x", "y"]])),
    ],
    gr.InvalidInputError,
    gr.translational_escape,
)
case("escape one normal escapes", Valid(lambda b: b is True))(lambda: gr.translational_escape([[1.0, 0.0]]))
case("escape opposite pair escapes", Valid(lambda b: b is True))(lambda: gr.translational_escape([[1.0, 0.0], [-1.0, 0.0]]))
case("escape 120 degrees holds", Valid(lambda b: b is False))(lambda: gr.translational_escape(N3))
case("escape 1e-300 normals", Valid(lambda b: b is False))(lambda: gr.translational_escape(1e-300 * N3))

# ---------------------------------------------------------------- vision: masks


def disk_mask(h=64, w=64, r=20, c=None):
    c = c if c is not None else (h / 2, w / 2)
    yy, xx = np.mgrid[:h, :w]
    return ((yy - c[0]) ** 2 + (xx - c[1]) ** 2 <= r * r).astype(np.uint8)


cases(
    [
        ("mask empty", np.zeros((32, 32), np.uint8)),
        ("mask full", np.ones((32, 32), np.uint8)),
        ("mask one pixel", np.pad(np.ones((1, 1), np.uint8), 10)),
        ("mask below min_area", disk_mask(r=2)),
        ("mask touching border", disk_mask(c=(5, 32))),
        ("mask cut by the corner", disk_mask(c=(0, 0))),
        ("mask 1x1 zero", np.zeros((1, 1), np.uint8)),
        ("mask 1x1 one", np.ones((1, 1), np.uint8)),
        ("mask 0x0", np.zeros((0, 0), np.uint8)),
        ("mask 0x10", np.zeros((0, 10), np.uint8)),
        ("mask single row", np.r_[np.zeros(5), np.ones(30), np.zeros(5)].reshape(1, -1).astype(np.uint8)),
    ],
    gr.ImageError,
    gr.Contour.from_mask,
)
cases(
    [
        ("mask 1-D", np.ones(100, np.uint8)),
        ("mask 3-D", np.ones((4, 4, 3), np.uint8)),
        ("mask strings", np.array([["a"] * 4] * 4)),
        ("mask float NaN", np.where(disk_mask() > 0, np.nan, 0.0)),
        ("mask float inf", np.where(disk_mask() > 0, np.inf, 0.0)),
    ],
    gr.InvalidInputError,
    gr.Contour.from_mask,
)
cases(
    [
        ("mask pixel_size 0", {"pixel_size": 0.0}),
        ("mask pixel_size negative", {"pixel_size": -1.0}),
        ("mask pixel_size NaN", {"pixel_size": float("nan")}),
        ("mask pixel_size pair NaN", {"pixel_size": (1.0, float("nan"))}),
        ("mask origin inf", {"origin": (float("inf"), 0.0)}),
        ("mask min_area 0", {"min_area": 0}),
        ("mask max_points 3", {"max_points": 3}),
        ("mask smoothing negative", {"smoothing": -1.0}),
    ],
    gr.InvalidInputError,
    lambda kw: gr.Contour.from_mask(disk_mask(), **kw),
)
case("mask min_area negative", gr.InvalidInputError)(
    lambda: gr.Contour.from_mask(disk_mask(), min_area=-5)
)

for name, m, kw, area in [
    ("mask disk", disk_mask(), {}, math.pi * 400),
    ("mask bool dtype", disk_mask().astype(bool), {}, math.pi * 400),
    ("mask float dtype", disk_mask().astype(float), {}, math.pi * 400),
    ("mask 255 values", 255 * disk_mask(), {}, math.pi * 400),
    ("mask int64", disk_mask().astype(np.int64), {}, math.pi * 400),
    ("mask Fortran order", np.asfortranarray(disk_mask()), {}, math.pi * 400),
    ("mask border allowed", disk_mask(c=(5, 32)), {"allow_border": True}, None),
    ("mask pixel 1e-12", disk_mask(), {"pixel_size": 1e-12}, math.pi * 400 * 1e-24),
    ("mask pixel 1e6", disk_mask(), {"pixel_size": 1e6}, math.pi * 400 * 1e12),
    ("mask anisotropic pixels", disk_mask(), {"pixel_size": (1.0, 2.0)}, math.pi * 800),
    ("mask max_points 0 keeps all", disk_mask(), {"max_points": 0}, math.pi * 400),
    ("mask disk with hole", disk_mask() - disk_mask(r=8), {}, math.pi * 400),
    ("mask disk plus speckle", np.maximum(disk_mask(), np.pad(np.ones((1, 1), np.uint8), ((2, 61), (2, 61)))), {}, math.pi * 400),
]:
    CASES.append(
        (
            name,
            Valid(lambda c, area=area: isinstance(c, gr.Contour) and (area is None or c.area == pytest.approx(area, rel=0.05))),
            (lambda m=m, kw=kw: gr.Contour.from_mask(m, **kw)),
        )
    )


def two_disks():
    return np.maximum(disk_mask(64, 128, 15, (32, 30)), disk_mask(64, 128, 20, (32, 90)))


case("two disks: largest", Valid(lambda c: c.area == pytest.approx(math.pi * 400, rel=0.05)))(lambda: gr.Contour.from_mask(two_disks()))
case("two disks touching: one object", Valid(lambda c: c.area > math.pi * 400 * 1.2))(
    lambda: gr.Contour.from_mask(np.maximum(disk_mask(64, 128, 20, (32, 44)), disk_mask(64, 128, 20, (32, 84))))
)
case("objects_from_mask empty", Valid(lambda o: len(o) == 0 and o.objects == [] and o.rejected == []))(lambda: gr.objects_from_mask(np.zeros((16, 16), np.uint8)))
case("objects_from_labels two labels", Valid(lambda o: sorted(x.label for x in o) == [1, 2]))(
    lambda: gr.objects_from_labels(disk_mask(64, 128, 14, (32, 40)).astype(np.int32) + 2 * disk_mask(64, 128, 14, (32, 90)))
)
case("objects_from_labels float", gr.InvalidInputError)(lambda: gr.objects_from_labels(np.ones((8, 8))))
case("objects_from_labels none", gr.ImageError)(lambda: gr.objects_from_labels(np.zeros((8, 8), np.int16)))
case("render_rgbd sphere", Valid(lambda gd: gd[0].shape == (64, 64) and np.isfinite(gd[1]).any()))(
    lambda: gr.render_rgbd(gr.shapes.icosphere(1.0, 8), np.eye(3), gr.CameraModel(80.0, 80.0, 31.5, 31.5), width=64, height=64, distance=5.0)
)
case("render_rgbd bad distance", gr.InvalidInputError)(
    lambda: gr.render_rgbd(gr.shapes.icosphere(1.0, 8), np.eye(3), gr.CameraModel(80.0, 80.0, 31.5, 31.5), distance=0.0)
)
case("render_rgbd not a rotation", gr.InvalidInputError)(
    lambda: gr.render_rgbd(gr.shapes.icosphere(1.0, 8), 2 * np.eye(3), gr.CameraModel(80.0, 80.0, 31.5, 31.5))
)
case("objects_from_mask full", gr.ImageError)(lambda: gr.objects_from_mask(np.ones((16, 16), np.uint8)))
case("objects_from_mask two disks", Valid(lambda o: len(o) == 2 and o[0].area >= o[1].area))(lambda: gr.objects_from_mask(two_disks()))
case("objects_from_mask border skipped", Valid(lambda o: o == [] or all(not x.touches_border for x in o)))(
    lambda: gr.objects_from_mask(disk_mask(c=(5, 32)))
)
case("objects_from_mask NaN", gr.InvalidInputError)(lambda: gr.objects_from_mask(np.full((8, 8), np.nan)))
case(
    "objects_from_mask checkerboard",
    Valid(lambda o: all(x.contour is None or x.contour.area > 0 for x in o)),
)(lambda: gr.objects_from_mask((np.indices((40, 40)).sum(0) % 2).astype(np.uint8), min_area=1, allow_border=True))
case(
    "objects_from_mask one-pixel lines",
    Valid(lambda o: all((x.contour is None) == (x.error is not None) for x in o)),
)(lambda: gr.objects_from_mask(np.pad(np.eye(30, dtype=np.uint8), 5), min_area=1))

# ---------------------------------------------------------------- vision: grey images


def grey_disk(bright=True, noise=0.0, seed=0):
    m = disk_mask().astype(float)
    img = 40 + 160 * m if bright else 200 - 160 * m
    return img + noise * np.random.default_rng(seed).standard_normal(img.shape)


cases(
    [
        ("image constant", np.full((32, 32), 7.0)),
        ("image zeros uint8", np.zeros((32, 32), np.uint8)),
        ("image 0x0", np.zeros((0, 0))),
    ],
    gr.ImageError,
    gr.Contour.from_image,
)
cases(
    [
        ("image NaN pixel", np.where(disk_mask() > 0, np.nan, 1.0)),
        ("image 1-D", np.zeros(64)),
        ("image RGB", np.zeros((8, 8, 3))),
        ("image complex", np.zeros((8, 8), complex)),
    ],
    gr.InvalidInputError,
    gr.Contour.from_image,
)
cases(
    [("threshold NaN", {"threshold": float("nan")}), ("threshold inf", {"threshold": float("inf")})],
    gr.InvalidInputError,
    lambda kw: gr.Contour.from_image(grey_disk(), **kw),
)
case("threshold outside the grey range", gr.ImageError)(lambda: gr.Contour.from_image(grey_disk(), threshold=1e6))
for name, img, kw in [
    ("image bright disk", grey_disk(), {}),
    ("image dark disk", grey_disk(bright=False), {}),
    ("image noisy disk", grey_disk(noise=10.0), {}),
    ("image uint16", (grey_disk() * 100).astype(np.uint16), {}),
    ("image explicit threshold", grey_disk(), {"threshold": 120.0, "bright_object": True}),
]:
    CASES.append(
        (
            name,
            Valid(lambda c: c.area == pytest.approx(math.pi * 400, rel=0.06)),
            (lambda img=img, kw=kw: gr.Contour.from_image(img, **kw)),
        )
    )
case("grey_levels constant", gr.ImageError)(lambda: gr.grey_levels(np.full((16, 16), 3.0)))
case("grey_levels NaN", gr.InvalidInputError)(lambda: gr.grey_levels(np.full((16, 16), np.nan)))
case("grey_levels disk", Valid(lambda r: 40 <= r[0] <= 200 and r[1] is True))(lambda: gr.grey_levels(grey_disk()))
case("objects_from_image constant", gr.ImageError)(lambda: gr.objects_from_image(np.full((16, 16), 3.0)))
case("objects_from_image disk", Valid(lambda o: len(o) == 1 and o[0].contour is not None))(lambda: gr.objects_from_image(grey_disk()))
case("plan_image disk", Valid(lambda cp: isinstance(cp[1], gr.Plan2D)))(lambda: gr.plan_image(grey_disk(), UNLIMITED))
case("plan_image empty", gr.ImageError)(lambda: gr.plan_image(np.full((16, 16), 3.0), UNLIMITED))
case("plan_image bad gripper type", TypeError)(lambda: gr.plan_image(grey_disk(), None))


def image_batch_equals_serial(res, images):
    assert len(res) == len(images)
    for r, im in zip(res, images):
        c, p = gr.plan_image(im, UNLIMITED)
        assert np.array_equal(r[0].control_points, c.control_points)
        assert [g.delta for g in r[1].grasps] == [g.delta for g in p.grasps]
    return True


case("image batch empty", Valid(lambda r: r == []))(lambda: gr.plan_image_batch([], UNLIMITED))
case("image batch grey and mask", Valid(lambda r: image_batch_equals_serial(r, [grey_disk(), disk_mask()])))(
    lambda: gr.plan_image_batch([grey_disk(), disk_mask()], UNLIMITED, threads=2)
)
case("image batch constant image", gr.ImageError)(lambda: gr.plan_image_batch([grey_disk(), np.full((16, 16), 3.0)], UNLIMITED))
case("image batch constant image returned", Valid(lambda r: isinstance(r[1], gr.ImageError) and isinstance(r[0], tuple)))(
    lambda: gr.plan_image_batch([grey_disk(), np.full((16, 16), 3.0)], UNLIMITED, errors="return")
)
case("image batch 3-D array", gr.InvalidInputError)(lambda: gr.plan_image_batch([np.zeros((4, 4, 4))], UNLIMITED))
case("image batch NaN pixel", gr.InvalidInputError)(
    lambda: gr.plan_image_batch([np.where(disk_mask(), 1.0, np.nan)], UNLIMITED)
)
case("image batch threads negative", gr.InvalidInputError)(lambda: gr.plan_image_batch([grey_disk()], UNLIMITED, threads=-2))
case("image batch errors bad value", gr.InvalidInputError)(lambda: gr.plan_image_batch([grey_disk()], UNLIMITED, errors="skip"))
case("image batch not a sequence", TypeError)(lambda: gr.plan_image_batch(5, UNLIMITED))

# ---------------------------------------------------------------- camera model

cases(
    [
        ("camera fx 0", (0.0, 1.0, 0.0, 0.0)),
        ("camera fy negative", (1.0, -1.0, 0.0, 0.0)),
        ("camera NaN centre", (1.0, 1.0, float("nan"), 0.0)),
        ("camera inf focal", (float("inf"), 1.0, 0.0, 0.0)),
    ],
    gr.InvalidInputError,
    lambda a: gr.CameraModel(*a),
)
CAM = gr.CameraModel(500.0, 500.0, 32.0, 32.0)
cases(
    [("camera depth 0", 0.0), ("camera depth negative", -1.0), ("camera depth NaN", float("nan"))],
    gr.InvalidInputError,
    lambda d: CAM.pixel_size(d),
)
case("project NaN point", gr.InvalidInputError)(lambda: CAM.project([[0.0, 0.0], [0.0, np.inf]], 1.0))
case("back_project NaN pixel", gr.InvalidInputError)(lambda: CAM.back_project([[np.nan, 0.0]], 1.0))
case("back_project wrong shape", gr.InvalidInputError)(lambda: CAM.back_project(np.zeros((2, 3)), 1.0))
case("project round trip", Valid(lambda r: np.allclose(r, [[3.0, 4.0], [10.0, -7.0]], atol=1e-9)))(
    lambda: CAM.project(CAM.back_project([[3.0, 4.0], [10.0, -7.0]], 2.0), 2.0)
)

# ---------------------------------------------------------------- meshes


def mesh_of(vf):
    return gr.Mesh(*vf)


V, F = tetra()
cases(
    [
        ("mesh index out of range", (V, np.array([[0, 1, 4]]))),
        ("mesh negative index", (V, np.array([[0, -1, 2]]))),
        ("mesh huge index", (V, np.array([[0, 1, 2**40]]))),
        ("mesh no vertices", (np.zeros((0, 3)), np.zeros((0, 3), np.int64))),
        ("mesh no faces", (V, np.zeros((0, 3), np.int64))),
        ("mesh only zero-area faces", (V, np.array([[0, 0, 1], [1, 2, 2]]))),
        ("mesh collinear triangle only", (np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0.0]]), np.array([[0, 1, 2]]))),
    ],
    gr.MeshError,
    mesh_of,
)
cases(
    [
        ("mesh NaN vertex", (np.array([[np.nan, 0, 0], [1, 0, 0], [0, 1, 0.0]]), np.array([[0, 1, 2]]))),
        ("mesh inf vertex", (np.array([[np.inf, 0, 0], [1, 0, 0], [0, 1, 0.0]]), np.array([[0, 1, 2]]))),
        ("mesh vertices (N,2)", (np.zeros((4, 2)), F)),
        ("mesh faces (M,4)", (V, np.zeros((1, 4), np.int64))),
        ("mesh float faces", (V, F.astype(float) + 0.5)),
        ("mesh string faces", (V, np.array([["a", "b", "c"]]))),
    ],
    gr.InvalidInputError,
    mesh_of,
)
case("mesh integral float faces", gr.InvalidInputError)(lambda: gr.Mesh(V, F.astype(float)))
case("mesh tetra", Valid(lambda m: m.is_closed and m.volume == pytest.approx(1 / 6)))(lambda: gr.Mesh(V, F))
case("mesh duplicate faces dropped", Valid(lambda m: m.duplicate_faces == 4 and m.is_closed))(lambda: gr.Mesh(V, np.r_[F, F]))
case("mesh zero-area face dropped", Valid(lambda m: m.degenerate_faces == 1))(lambda: gr.Mesh(V, np.r_[F, [[0, 0, 1]]]))
case("mesh open (one triangle)", Valid(lambda m: not m.is_closed and m.boundary_edges == 3))(lambda: gr.Mesh(V, F[:1]))
case(
    "mesh non-manifold (three faces on one edge)",
    Valid(lambda m: m.non_manifold_edges >= 1),
)(lambda: gr.Mesh(np.r_[V, [[1, 1, 0.0], [0.5, 0.5, -1.0]]], np.r_[F[:1], [[0, 1, 4], [0, 1, 5]]]))
case("mesh at 1e12", Valid(lambda m: m.volume == pytest.approx(1e36 / 6, rel=1e-9)))(lambda: gr.Mesh(*tetra(1e12)))
case("mesh at 1e-12", Valid(lambda m: m.volume == pytest.approx(1e-36 / 6, rel=1e-6)))(lambda: gr.Mesh(*tetra(1e-12)))
case("mesh distance NaN", gr.InvalidInputError)(lambda: gr.Mesh(V, F).distance([[np.nan, 0, 0]]))
case("mesh distance wrong shape", gr.InvalidInputError)(lambda: gr.Mesh(V, F).distance([[0.0, 0.0]]))

MISSING = os.path.join(tempfile.gettempdir(), "graspar_rs_no_such_file_8.stl")


def write_tmp(suffix, data):
    fd, path = tempfile.mkstemp(suffix=suffix)
    with os.fdopen(fd, "wb") as f:
        f.write(data)
    return path


case("load missing file", gr.FileReadError)(lambda: gr.Mesh.load(MISSING))
case("load garbage stl", gr.FileReadError)(lambda: gr.Mesh.load(write_tmp(".stl", b"\x00garbage" * 3)))
case("load empty obj", gr.FileReadError)(lambda: gr.Mesh.load(write_tmp(".obj", b"")))
case("load obj bad index", gr.FileReadError)(
    lambda: gr.Mesh.load(write_tmp(".obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"))
)
case("load unknown extension", gr.FileReadError)(lambda: gr.Mesh.load(write_tmp(".xyz", b"1 2 3")))
case("load directory", gr.FileReadError)(lambda: gr.Mesh.load(tempfile.gettempdir()))
case("load obj triangle", Valid(lambda m: m.faces.shape == (1, 3)))(
    lambda: gr.Mesh.load(write_tmp(".obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"))
)

# ---------------------------------------------------------------- silhouette

CUBE = gr.shapes.cuboid(1.0, 2.0, 3.0)
I3 = np.eye(3)


def rot_z(a):
    return np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])


cases(
    [
        ("rotation NaN", np.full((3, 3), np.nan)),
        ("rotation zeros", np.zeros((3, 3))),
        ("rotation scaled", 2 * I3),
        ("rotation reflection", np.diag([1.0, 1.0, -1.0])),
        ("rotation sheared", I3 + np.triu(np.ones((3, 3)), 1) * 0.1),
        ("rotation (2,2)", np.eye(2)),
        ("rotation (3,4)", np.zeros((3, 4))),
        ("rotation strings", np.array([["a"] * 3] * 3)),
        ("rotation inf", np.where(I3 > 0, np.inf, 0)),
    ],
    gr.InvalidInputError,
    lambda r: gr.silhouette(CUBE, r),
)
cases(
    [
        ("check_rotation NaN", np.full((3, 3), np.nan)),
        ("check_rotation scaled", 2 * I3),
        ("check_rotation reflection", np.diag([1.0, 1.0, -1.0])),
        ("check_rotation (3,4)", np.zeros((3, 4))),
        ("check_rotation strings", np.array([["a"] * 3] * 3)),
        ("check_rotation nested lists", [[1, 0], [0, 1, 0], [0, 0, 1]]),
    ],
    gr.InvalidInputError,
    lambda r: gr.check_rotation(r),
)
case("check_rotation of a turn", Valid(lambda m: np.array_equal(m, rot_z(0.3)) and m.dtype == np.float64))(
    lambda: gr.check_rotation(rot_z(0.3))
)
case("check_rotation of integer identity", Valid(lambda m: np.array_equal(m, I3)))(lambda: gr.check_rotation(np.eye(3, dtype=int)))
case("silhouette cuboid top", Valid(lambda s: s.area == pytest.approx(2.0) and s.pieces == 1))(lambda: gr.silhouette(CUBE, I3))
case("silhouette rotation with 1e-12 error", Valid(lambda s: s.area == pytest.approx(2.0)))(
    lambda: gr.silhouette(CUBE, I3 + 1e-12 * np.ones((3, 3)))
)
case("silhouette single triangle edge-on", gr.MeshError)(
    lambda: gr.silhouette(gr.Mesh(np.array([[0, 0, 0], [1, 0, 0], [0, 0, 1.0]]), np.array([[0, 1, 2]])), I3)
)
case("silhouette single triangle", Valid(lambda s: s.area == pytest.approx(0.5)))(lambda: gr.silhouette(gr.Mesh(V, F[:1]), I3))
case("as_mesh of a Mesh is that Mesh", Valid(lambda m: m is CUBE))(lambda: gr.as_mesh(CUBE))
case("as_mesh of vertices and faces", Valid(lambda m: m.faces.shape == CUBE.faces.shape))(
    lambda: gr.as_mesh(type("Like", (), {"vertices": np.asarray(CUBE.vertices), "faces": np.asarray(CUBE.faces)})())
)
case("as_mesh of an object without vertices", TypeError)(lambda: gr.as_mesh(object()))
case("as_mesh vertices None", gr.InvalidInputError)(lambda: gr.as_mesh(type("Like", (), {"vertices": None, "faces": None})()))
case("as_mesh vertices of 2 columns", gr.InvalidInputError)(
    lambda: gr.as_mesh(type("Like", (), {"vertices": np.zeros((4, 2)), "faces": np.zeros((1, 3), int)})())
)
case("as_mesh face index out of range", gr.MeshError)(
    lambda: gr.as_mesh(type("Like", (), {"vertices": np.asarray(V), "faces": np.array([[0, 1, 99]])})())
)
case("silhouette open mesh", Valid(lambda s: s.area == pytest.approx(0.5)))(lambda: gr.silhouette(gr.Mesh(V, F[1:]), I3))
case("silhouette duplicate faces", Valid(lambda s: s.area == pytest.approx(0.5)))(lambda: gr.silhouette(gr.Mesh(V, np.r_[F, F, F]), I3))
case("silhouette tetra 1e12", Valid(lambda s: s.area == pytest.approx(0.5e24, rel=1e-9)))(lambda: gr.silhouette(gr.Mesh(*tetra(1e12)), I3))
case("silhouette tetra 1e-12", Valid(lambda s: s.area == pytest.approx(0.5e-24, rel=1e-6)))(lambda: gr.silhouette(gr.Mesh(*tetra(1e-12)), I3))
case("silhouette tetra far away", Valid(lambda s: s.area == pytest.approx(0.5, rel=1e-6)))(lambda: gr.silhouette(gr.Mesh(*tetra(1.0, 1e6)), I3))
case("silhouette two disjoint tetras", Valid(lambda s: s.pieces == 2 and s.area == pytest.approx(0.5)))(
    lambda: gr.silhouette(gr.Mesh(np.r_[V, V + 5], np.r_[F, F + 4]), I3)
)
case("silhouette mesh wrong type", TypeError)(lambda: gr.silhouette("mesh", I3))
SIL = gr.silhouette(gr.shapes.icosphere(1.0, 8), I3)
case("depth_at NaN", gr.InvalidInputError)(lambda: SIL.depth_at([[np.nan, 0.0]]))
case("depth_at wrong shape", gr.InvalidInputError)(lambda: SIL.depth_at([[0.0, 0.0, 0.0]]))
case("depth_at empty", Valid(lambda d: np.shape(d) == (0,)))(lambda: SIL.depth_at(np.zeros((0, 2))))
case("depth_at outside the outline is finite or NaN", Valid(lambda d: np.size(d) == 1))(lambda: SIL.depth_at([[10.0, 10.0]]))
case("rim_points NaN", gr.InvalidInputError)(lambda: SIL.rim_points([[np.inf, 0.0]]))
case("silhouette contour negative smoothing", gr.InvalidInputError)(lambda: SIL.contour(-1.0))
case("silhouette contour", Valid(lambda c: c.area == pytest.approx(SIL.area, rel=1e-2)))(lambda: SIL.contour())

# ---------------------------------------------------------------- shapes

cases(
    [
        ("icosphere radius 0", lambda: gr.shapes.icosphere(0.0)),
        ("icosphere radius NaN", lambda: gr.shapes.icosphere(float("nan"))),
        ("icosphere frequency 0", lambda: gr.shapes.icosphere(1.0, 0)),
        ("icosphere frequency 10**6", lambda: gr.shapes.icosphere(1.0, 10**6)),
        ("ellipsoid negative axis", lambda: gr.shapes.ellipsoid(1.0, -1.0, 1.0)),
        ("ellipsoid inf axis", lambda: gr.shapes.ellipsoid(1.0, float("inf"), 1.0)),
        ("noisy sphere noise 2", lambda: gr.shapes.noisy_sphere(1.0, 4, 2.0)),
        ("noisy sphere noise NaN", lambda: gr.shapes.noisy_sphere(1.0, 4, float("nan"))),
        ("lumpy sphere amplitude NaN", lambda: gr.shapes.lumpy_sphere(1.0, 8, 4, float("nan"))),
        ("lumpy sphere frequency 10**6", lambda: gr.shapes.lumpy_sphere(1.0, 10**6)),
        ("rock 3 points", lambda: gr.shapes.rock(1.0, 3)),
        ("rock 10**8 points", lambda: gr.shapes.rock(1.0, 10**8)),
        ("rock radius negative", lambda: gr.shapes.rock(-1.0)),
        ("cone tip wider than base", lambda: gr.shapes.mineral_cone(1.0, 2.0, 5.0)),
        ("cone height 0", lambda: gr.shapes.mineral_cone(1.0, 0.0)),
        ("cone 2 segments", lambda: gr.shapes.mineral_cone(1.0, 2.0, 0.2, 2)),
        ("cuboid zero side", lambda: gr.shapes.cuboid(0.0, 1.0, 1.0)),
        ("cuboid NaN side", lambda: gr.shapes.cuboid(float("nan"), 1.0, 1.0)),
    ],
    gr.InvalidInputError,
    lambda f: f(),
)
case("icosphere frequency 1", Valid(lambda m: m.is_closed and len(m.faces) == 20))(lambda: gr.shapes.icosphere(1.0, 1))
case("rock 4 points", Valid(lambda m: m.is_closed and m.volume > 0))(lambda: gr.shapes.rock(1.0, 4))
case("cuboid 1e-12", Valid(lambda m: m.volume == pytest.approx(1e-36, rel=1e-6)))(lambda: gr.shapes.cuboid(1e-12, 1e-12, 1e-12))

# ---------------------------------------------------------------- contacts and the rotation programme

P, N, D = contacts()
cases(
    [
        ("contacts NaN point", (np.where(np.arange(9).reshape(3, 3) == 4, np.nan, P), N, D)),
        ("contacts inf normal", (P, np.where(np.arange(9).reshape(3, 3) == 0, np.inf, N), D)),
        ("contacts (2,3)", (P[:2], N[:2], D[:2])),
        ("contacts (3,2)", (P[:, :2], N[:, :2], D[:, :2])),
        ("contacts strings", (np.array([["a"] * 3] * 3), N, D)),
    ],
    gr.InvalidInputError,
    lambda pnd: gr.Contacts3D(*pnd),
)
cases(
    [
        ("contacts coincident", (np.zeros((3, 3)), N, D)),
        ("contacts collinear", (np.c_[np.arange(3.0), np.zeros(3), np.zeros(3)], N, D)),
        ("contacts zero normal", (P, np.r_[[[0.0, 0, 0]], N[1:]], D)),
        ("contacts vertical normal", (P, np.r_[[[0.0, 0, 1]], N[1:]], D)),
        ("contacts tilted direction", (P, N, np.r_[[[1.0, 0, 1]], D[1:]])),
        ("contacts parallel directions", (P, N, np.array([[1.0, 0, 0]] * 3))),
        ("contacts zero direction", (P, N, np.r_[[[0.0, 0, 0]], D[1:]])),
    ],
    gr.ContactError,
    lambda pnd: gr.Contacts3D(*pnd),
)
cases(
    [
        ("contacts delta 0", {"delta": 0.0, "center": [0, 0]}),
        ("contacts delta NaN", {"delta": float("nan"), "center": [0, 0]}),
        ("contacts delta negative", {"delta": -1.0, "center": [0, 0]}),
        ("contacts centre on a contact", {"delta": 1.0, "center": [-1.0, 0.0]}),
    ],
    gr.ContactError,
    lambda kw: gr.Contacts3D(P, N, D, **kw),
)
case("contacts centre wrong shape", gr.InvalidInputError)(lambda: gr.Contacts3D(P, N, D, center=[0, 0, 0]))
case("contacts centre NaN", gr.InvalidInputError)(lambda: gr.Contacts3D(P, N, D, center=[np.nan, 0], delta=1.0))
case("contacts unnormalised normals", Valid(lambda c: np.allclose(np.linalg.norm(c.normals, axis=1), 1)))(lambda: gr.Contacts3D(P, 5 * N, 0.1 * D))
case("contacts derived centre and delta", Valid(lambda c: np.allclose(c.center, 0, atol=1e-12) and c.delta == pytest.approx(1.0)))(
    lambda: gr.Contacts3D(P, N, D)
)


def symmetric_rate(step):
    # contacts symmetric under a 120-degree turn at equal depth: the speeds sum to zero, s* = 0
    assert abs(step.rate) < 1e-6
    return True


C0 = gr.Contacts3D(P, N, D)
case("rotation symmetric contacts", Valid(symmetric_rate))(lambda: gr.rotation_step(C0))
case("rotation symmetric contacts 1e12", Valid(lambda s: abs(s.rate) < 1e-6))(lambda: gr.rotation_step(gr.Contacts3D(*contacts(1e12))))
case("rotation symmetric contacts 1e-12", Valid(lambda s: abs(s.rate) < 1e-6))(lambda: gr.rotation_step(gr.Contacts3D(*contacts(1e-12))))


def tilted_check(step):
    assert step.rate >= -1e-9 and np.all(np.isfinite(step.twist))
    assert np.allclose(step.speeds, step.speeds[0], atol=1e-6)
    assert np.all(step.normal_speeds >= -1e-6)
    return True


CT = gr.Contacts3D(*contacts(1.0, (0.5, 0.0, -0.5)))
case("rotation tilted contacts", Valid(tilted_check))(lambda: gr.rotation_step(CT))
cases(
    [
        ("rotation weight_length 0", {"weight_length": 0.0}),
        ("rotation weight_length negative", {"weight_length": -1.0}),
        ("rotation weight_length NaN", {"weight_length": float("nan")}),
        ("rotation weight_length inf", {"weight_length": float("inf")}),
        ("rotation origin unknown", {"origin": "moon"}),
        ("rotation closing unknown", {"closing": "sideways"}),
    ],
    gr.InvalidInputError,
    lambda kw: gr.rotation_step(CT, **kw),
)
cases(
    [
        ("settings max_iter 0", {"max_iter": 0}),
        ("settings time_limit negative", {"time_limit": -1.0}),
        ("settings time_limit NaN", {"time_limit": float("nan")}),
        ("settings tol_feas NaN", {"tol_feas": float("nan")}),
        ("settings tol_feas negative", {"tol_feas": -1e-8}),
        ("settings tol_gap_abs 0", {"tol_gap_abs": 0.0}),
        ("settings stationary_rate negative", {"stationary_rate": -1.0}),
        ("settings stationary_rate NaN", {"stationary_rate": float("nan")}),
    ],
    gr.InvalidInputError,
    lambda kw: gr.rotation_step(CT, settings=gr.RotationSettings(**kw)),
)
case("settings max_iter negative", gr.InvalidInputError)(lambda: gr.RotationSettings(max_iter=-1))
case(
    "settings max_iter 1 reports the cap",
    Valid(lambda s: s.iterations <= 1 and s.solver_status in ("MaxIterations", "max_iterations", "AlmostSolved", "Solved") or s.status != "moving"),
)(lambda: gr.rotation_step(CT, settings=gr.RotationSettings(max_iter=1)))
case("rotation contacts wrong type", TypeError)(lambda: gr.rotation_step(np.zeros((3, 3))))
case("delta_gradient symmetric flat", Valid(lambda g: np.allclose(g, 0, atol=1e-9)))(lambda: gr.delta_gradient(C0))
case("delta_gradient tilted finite", Valid(lambda g: np.all(np.isfinite(g)) and g.shape == (3,)))(lambda: gr.delta_gradient(CT))

cases(
    [
        ("grasp_matrix NaN", lambda: gr.grasp_matrix(np.full((3, 3), np.nan))),
        ("normal_matrix (3,2)", lambda: gr.normal_matrix(np.zeros((3, 2)))),
        ("normal_matrix inf", lambda: gr.normal_matrix(np.full((3, 3), np.inf))),
        ("contact_matrix mismatched", lambda: gr.contact_matrix(P, N[:2])),
        ("contact_matrix NaN", lambda: gr.contact_matrix(P * np.nan, N)),
        ("contact_rows origin NaN", lambda: gr.contact_rows(C0, [np.nan, 0, 0])),
        ("direction_rows origin wrong shape", lambda: gr.direction_rows(C0, [0, 0])),
        ("equality_rows origin inf", lambda: gr.equality_rows(C0, [np.inf, 0, 0])),
    ],
    gr.InvalidInputError,
    lambda f: f(),
)


def grasp_matrix_oracle(g):
    # G = [I I I; C(p1) C(p2) C(p3)]
    for i in range(3):
        p = P[i]
        cm = np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
        assert np.allclose(g[:3, 3 * i:3 * i + 3], np.eye(3))
        assert np.allclose(g[3:, 3 * i:3 * i + 3], cm)
    return True


case("grasp_matrix", Valid(grasp_matrix_oracle))(lambda: gr.grasp_matrix(P))
case("grasp_matrix two contacts", Valid(lambda g: g.shape == (6, 6)))(lambda: gr.grasp_matrix(P[:2]))
case("grasp_matrix (3,2)", gr.InvalidInputError)(lambda: gr.grasp_matrix(np.zeros((3, 2))))
case("grasp_matrix empty", gr.InvalidInputError)(lambda: gr.grasp_matrix(np.zeros((0, 3))))
case("contact_rows rows are n and p x n", Valid(lambda z: np.allclose(z[:, :3], N) and np.allclose(z[:, 3:], np.cross(P, N))))(
    lambda: gr.contact_rows(C0, [0.0, 0.0, 0.0])
)

# ---------------------------------------------------------------- 3D contacts from a grasp


def egg_plan_on_sphere():
    sil = gr.silhouette(gr.shapes.ellipsoid(2.0, 1.4, 1.0, 12), I3)
    c = sil.contour()
    plan = gr.plan_2d(c, UNLIMITED)
    return sil, plan


SIL_E, PLAN_E = egg_plan_on_sphere()
case("contacts_3d from a plan", Valid(lambda c: np.all(np.isfinite(c.points)) and c.delta > 0))(
    lambda: gr.contacts_3d(PLAN_E.grasps[0], SIL_E)
)
case("contacts_3d grasp on another silhouette", gr.ContactError)(
    lambda: gr.contacts_3d(planned(egg(c=(50.0, 50.0)))[1].grasps[0], SIL_E)
)
case("contacts_3d wrong types", TypeError)(lambda: gr.contacts_3d(SIL_E, PLAN_E.grasps[0]))
case(
    "contacts_at_depths at the silhouette's depths",
    Valid(lambda c: np.array_equal(c.points, gr.contacts_3d(PLAN_E.grasps[0], SIL_E).points)),
)(lambda: gr.contacts_at_depths(PLAN_E.grasps[0], SIL_E.depth_at(PLAN_E.grasps[0].contacts)))
cases(
    [
        ("contacts_at_depths two depths", [0.0, 1.0]),
        ("contacts_at_depths NaN", [0.0, np.nan, 1.0]),
        ("contacts_at_depths inf", [0.0, np.inf, 1.0]),
        ("contacts_at_depths strings", ["a", "b", "c"]),
        ("contacts_at_depths (3, 1)", np.zeros((3, 1))),
    ],
    gr.InvalidInputError,
    lambda z: gr.contacts_at_depths(PLAN_E.grasps[0], z),
)
case("contacts_at_depths wrong types", TypeError)(lambda: gr.contacts_at_depths(SIL_E, [0.0, 0.0, 0.0]))


# ---------------------------------------------------------------- the runner


def outcome_matches(expect, exc):
    if isinstance(expect, tuple):
        return any(exc is not None and isinstance(exc, e) for e in expect if e is not type(None))
    return exc is not None and isinstance(exc, expect)


@pytest.mark.parametrize("name,expect,fn", CASES, ids=[c[0] for c in CASES])
def test_case(name, expect, fn):
    try:
        result = fn()
        exc = None
    except BaseException as e:  # noqa: B902 - a PanicException is a BaseException
        if type(e).__name__ == "PanicException":
            pytest.fail(f"{name}: panic reached Python: {e}")
        if not isinstance(e, Exception):
            raise
        exc = e
        result = None
    if isinstance(expect, Valid):
        assert exc is None, f"{name}: expected a valid answer, got {type(exc).__name__}: {exc}"
        assert expect.check(result) is not False, f"{name}: property failed"
    else:
        allowed_none = isinstance(expect, tuple) and type(None) in expect
        if exc is None and allowed_none:
            return
        assert exc is not None, f"{name}: expected {expect}, got a result {result!r}"
        assert outcome_matches(expect, exc), f"{name}: expected {expect}, got {type(exc).__name__}: {exc}"
        if isinstance(exc, gr.GraspError):
            assert str(exc), "errors carry a message"


def test_corpus_does_not_shrink():
    assert len(CASES) >= CORPUS_CASES, f"corpus shrank to {len(CASES)} cases (ratchet {CORPUS_CASES})"


def test_case_names_are_unique():
    names = [c[0] for c in CASES]
    assert len(names) == len(set(names))


def test_every_public_function_is_exercised():
    import inspect

    src = inspect.getsource(inspect.getmodule(test_case))
    public = [n for n in gr._core.__all__ if not n.startswith("_") and callable(getattr(gr._core, n))]
    # result types have no constructor; they are reached through the functions
    results = {"Grasp2D", "Plan2D", "ImageObject", "RotationStep", "Silhouette", "Frame", "FramePlan", "Rejected"}
    public = [n for n in public if n not in results]
    missing = [
        n for n in public
        if not issubclass_safe(getattr(gr._core, n), BaseException)
        and f"gr.{n}" not in src
        and not (n.startswith("shape_") and f"gr.shapes.{n[6:]}(" in src)
    ]
    assert missing == []


def issubclass_safe(x, cls):
    return isinstance(x, type) and issubclass(x, cls)
