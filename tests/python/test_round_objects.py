"""Round and serrated outlines: a grasp for a circle with its free orientation, ellipses
against an independent brute-force minimum, and serrated discs held as a whole."""

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

import graspar_rs as gr

UNLIMITED = gr.Gripper(1e9, 0.0)
S60 = np.sqrt(3) / 2


def ellipse_min_delta(a, b, samples=240):
    """Smallest circumradius of an equilateral triangle inscribed in the ellipse, by brute
    force: for finger 1 at angle t1, finger 2 is finger 3 turned by 60° about finger 1, so
    the ellipse turned by 60° about P1 is intersected with the ellipse (design note §3) by
    bracketing sign changes along it; the smallest δ over t1 is refined by a bounded scalar
    minimisation."""

    def point(t):
        return np.array([a * np.cos(t), b * np.sin(t)])

    def deltas(t1):
        p1 = point(t1)

        def f(t3):
            q = point(t3) - p1
            p2 = p1 + np.array([0.5 * q[0] - S60 * q[1], S60 * q[0] + 0.5 * q[1]])
            return (p2[0] / a) ** 2 + (p2[1] / b) ** 2 - 1.0

        ts = t1 + np.linspace(1e-3, 2 * np.pi - 1e-3, 400)
        vals = np.array([f(t) for t in ts])
        out = []
        for i in np.nonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))[0]:
            t3 = brentq(f, ts[i], ts[i + 1], xtol=1e-15)
            out.append(np.linalg.norm(point(t3) - p1) / np.sqrt(3))
        return out

    grid = np.linspace(0, 2 * np.pi, samples, endpoint=False)
    values = [min(deltas(t), default=np.inf) for t in grid]
    k = int(np.argmin(values))
    h = 2 * np.pi / samples
    res = minimize_scalar(
        lambda t: min(deltas(t), default=np.inf), bounds=(grid[k] - h, grid[k] + h), method="bounded",
        options={"xatol": 1e-12},
    )
    return min(res.fun, values[k])


def ellipse(a, b, n=512):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.c_[a * np.cos(t), b * np.sin(t)]


def test_a_circle_has_a_grasp_at_every_orientation():
    for r in (10.0, 0.3):
        plan = gr.plan_2d(gr.Contour.from_points(ellipse(r, r)), UNLIMITED)
        g = plan.best
        assert g is not None and g.kind == "feasible"
        assert g.delta == pytest.approx(r, rel=1e-6)
        assert g.orientation_free
        assert g.theta_range[1] - g.theta_range[0] == pytest.approx(2 * np.pi / 3)
        # the contact normals meet at the centre (Proposition 1)
        assert g.concurrency < 1e-6
        assert np.linalg.norm(g.center) < 1e-6 * r


def test_near_round_ellipses_against_a_brute_force_minimum():
    widths = []
    for ab in (1.0, 1.005, 1.01, 1.02, 1.05):
        a, b = 10.0 * ab, 10.0
        plan = gr.plan_2d(gr.Contour.from_points(ellipse(a, b)), UNLIMITED)
        g = plan.best
        assert g is not None, ab
        want = ellipse_min_delta(a, b)
        assert g.delta == pytest.approx(want, rel=1e-6), ab
        widths.append(g.theta_range[1] - g.theta_range[0])
    # the range of equally good orientations is the whole period for the circle and
    # narrows as the ellipse gets longer
    assert widths[0] == pytest.approx(2 * np.pi / 3)
    assert all(w1 >= w2 - 1e-12 for w1, w2 in zip(widths, widths[1:])), widths
    assert widths[-1] < 0.5 * widths[0], widths


def serrated(r, teeth, depth, notch, n=3000):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    phase = (t * teeth / (2 * np.pi)) % 1.0
    if notch:  # narrow V-notches cut into the rim
        rr = r - depth * np.clip(1 - np.abs(phase - 0.5) / 0.15, 0, 1)
    else:  # pointed teeth standing out of the rim
        rr = r + depth * np.clip(1 - np.abs(phase - 0.5) / 0.25, 0, 1)
    return np.c_[rr * np.cos(t), rr * np.sin(t)]


@pytest.mark.parametrize("teeth,depth,notch", [(40, 0.4, True), (24, 0.8, True), (60, 0.3, False), (12, 1.0, False)])
def test_serrated_discs_are_held_whole(teeth, depth, notch):
    r = 10.0
    plan = gr.plan_2d(gr.Contour.from_points(serrated(r, teeth, depth, notch)), UNLIMITED)
    g = plan.best
    assert g is not None
    assert g.holds_centroid
    # the triangle holds the disc, not a tooth: δ within a few per cent of its radius
    assert abs(g.delta - r) < 0.05 * r + depth, g.delta
    # every feasible grasp that holds the centroid ranks before every one that does not
    usable = [h for h in plan.grasps if h.kind == "feasible" and h.within_limits]
    seen_notch = False
    for h in usable:
        if not h.holds_centroid:
            seen_notch = True
        else:
            assert not seen_notch


def test_a_grasp_of_a_tooth_ranks_after_a_grasp_of_the_whole_object():
    # a disc with five mushroom-shaped teeth (a stem and a round head): small triangles
    # round a head are feasible bowls, and by basin and depth alone they would rank first
    from shapely import affinity
    from shapely.geometry import Point, box

    shape = Point(0, 0).buffer(10, 256)
    for k in range(5):
        angle = 72 * k + 10
        stem = affinity.rotate(box(9.5, -0.15, 10.85, 0.15), angle, origin=(0, 0))
        head = affinity.rotate(Point(11.1, 0).buffer(0.5, 64), angle, origin=(0, 0))
        shape = shape.union(stem).union(head)
    plan = gr.plan_2d(gr.Contour.from_points(np.array(shape.exterior.coords)[:-1]), UNLIMITED)
    tooth = [g for g in plan.grasps if g.kind == "feasible" and not g.holds_centroid]
    whole = [g for g in plan.grasps if g.kind == "feasible" and g.holds_centroid]
    assert tooth and whole
    assert max(g.quality for g in tooth) > max(g.quality for g in whole)
    assert plan.best.holds_centroid
    assert plan.best.delta == pytest.approx(10.0, rel=0.01)
    assert max(plan.grasps.index(g) for g in whole) < min(plan.grasps.index(g) for g in tooth)
