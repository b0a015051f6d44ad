"""Physical truth of the loop's answer, checked in MuJoCo (an engine that shares no code
with this library): three frictionless vertical cylinders close with a constant force on the
recommended grasp of convex objects, smooth and faceted. The object must stay in the hand,
rest within 1 % of the loop's δ and turn by no more than a few degrees. The longer set is
``python benches/loop_strategies.py --physics``."""

import math

import numpy as np
import pytest

import graspar_rs as gr
from graspar_rs import shapes
from graspar_rs.simulation import paper_gripper, random_rotations, squeeze
from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop

mujoco = pytest.importorskip("mujoco")


def scaled(mesh, radius=20.0):
    v = np.asarray(mesh.vertices)
    v = v - v.mean(axis=0)
    return gr.Mesh(v * radius / np.linalg.norm(v, axis=1).max(), np.asarray(mesh.faces))


CONVEX = [
    ("smooth ellipsoid 1 : 0.8 : 0.6", lambda: scaled(shapes.ellipsoid(1.0, 0.8, 0.6, 24))),
    ("smooth ellipsoid 1 : 0.85 : 0.7", lambda: scaled(shapes.ellipsoid(1.0, 0.85, 0.7, 24))),
    ("faceted rock, 40 points", lambda: scaled(shapes.rock(1.0, 40, 3))),
    ("faceted rock, 64 points", lambda: scaled(shapes.rock(1.0, 64, 5))),
    ("faceted rock, 24 points", lambda: scaled(shapes.rock(1.0, 24, 8))),
]


def test_engine_agrees_on_a_sphere():
    """Calibration against a closed form: every inscribed triangle of a circle of radius r has
    δ = r + r_f, so the fingers rest at that radius wherever they close."""
    g = paper_gripper()
    sphere = shapes.icosphere(10.0, 16)
    sq = squeeze(sphere, np.eye(3), [0.3, -0.2], 0.4, g, open_delta=14.0)
    assert sq.held and sq.touching == 3
    # the icosphere's facets lie inside the sphere by up to 0.02 % of the radius
    assert sq.delta == pytest.approx(10.0 + g.finger_radius, rel=1e-3)


def test_a_grasp_outside_the_object_is_not_held():
    """The check can fail: fingers closing beside the object meet nothing."""
    g = paper_gripper()
    sq = squeeze(shapes.icosphere(10.0, 8), np.eye(3), [40.0, 0.0], 0.0, g, open_delta=12.0)
    assert not sq.held


def test_recommended_grasps_hold_in_the_physics_engine():
    g = paper_gripper()
    starts = random_rotations(4, seed=11)
    rows = []
    for name, make in CONVEX:
        mesh = make()
        for r0 in starts:
            res = ViewpointLoop(MeshViewSource(mesh), g, strategy="adaptive").run(r0)
            if not res.certified:
                continue
            a = res.answer
            sq = squeeze(mesh, a.rotation, a.grasp.center, a.grasp.theta, g, open_delta=1.1 * a.delta)
            rows.append((name, sq.held, sq.delta / a.delta - 1.0, sq.turned_deg))
    assert len(rows) >= 12  # certified runs (the rest end uncertified or at max_views)
    held = [r for r in rows if r[1]]
    assert len(held) >= 0.95 * len(rows), rows
    close = [r for r in held if abs(r[2]) <= 0.01]
    assert len(close) >= 0.95 * len(held), rows
    turned = [r for r in held if r[3] <= 8.0]
    assert len(turned) >= 0.9 * len(held), rows


def test_squeeze_from_the_start_ends_where_the_loop_does():
    """On the smooth convex shapes the object squeezed at the first view's best grasp turns
    into the same bottom as the loop's answer (the same δ to 1 %), however far it turns."""
    g = paper_gripper()
    for name, make in CONVEX[:2]:
        mesh = make()
        for r0 in random_rotations(2, seed=11):
            res = ViewpointLoop(MeshViewSource(mesh), g, strategy="adaptive").run(r0)
            assert res.certified, name
            first = res.views[0]
            sq = squeeze(mesh, first.rotation, first.plan.best.center, first.plan.best.theta, g, open_delta=1.1 * first.plan.best.delta)
            assert sq.held
            assert sq.delta == pytest.approx(res.answer.delta, rel=1e-2), name


def test_a_gentle_flank_is_not_certified():
    """Regression: from this start on an ellipsoid 1 : 0.85 : 0.7 the loop once certified a
    view on a long gentle flank (its exact slope 0.5 δ-units per radian: 0.3 % within the
    certificate's 6°, inside the tolerance); squeezed there, the object turned 76° and
    rested 4 % lower. A view whose tangent plane falls by more than a quarter of the
    tolerance within the radius is now a bottom only where a view downhill is higher."""
    g = paper_gripper()
    mesh = scaled(shapes.ellipsoid(1.0, 0.85, 0.7, 24))
    r0 = random_rotations(6, seed=101)[5]
    res = ViewpointLoop(MeshViewSource(mesh), g, strategy="adaptive").run(r0)
    assert res.certified
    a = res.answer
    sq = squeeze(mesh, a.rotation, a.grasp.center, a.grasp.theta, g, open_delta=1.1 * a.delta)
    assert sq.held and sq.turned_deg <= 5.0
    assert sq.delta == pytest.approx(a.delta, rel=5e-3)


def test_a_level_direction_is_not_certified():
    """Regression: on a nearly round ellipsoid (1 : 0.9 : 0.55) the loop once certified a bowl
    with one level direction (δ within 0.06 % over 15°) by the cutting planes of views
    around it that were no higher; squeezed there, the object drifted along that direction
    and left the hand after 3 s. The views that surround a certified view must now rise
    from it by the least curvature of a bowl."""
    g = paper_gripper()
    mesh = scaled(shapes.ellipsoid(1.0, 0.9, 0.55, 24))
    r0 = random_rotations(6, seed=102)[4]
    res = ViewpointLoop(MeshViewSource(mesh), g, strategy="adaptive").run(r0)
    a = res.answer
    assert a is not None and a.feasible
    if res.certified:
        sq = squeeze(mesh, a.rotation, a.grasp.center, a.grasp.theta, g, open_delta=1.1 * a.delta)
        assert sq.held
        assert sq.delta == pytest.approx(a.delta, rel=1e-2)
