"""Hypothesis over the design note's invariants (§3, §6) on random contours and meshes.

Oracles are computed here with numpy and shapely: the similarity of plans, Proposition 1
(det Z = 0), contacts on the contour, the class against the largest normal gap, the
tangent-line minimum, the silhouette against the shapely union of projected triangles.
"""

import math

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, given, reject, settings, strategies as st
from scipy.spatial.transform import Rotation

import graspar_rs as gr
from oracles import largest_gap, nearest_distance

FINGERS = np.array([np.pi, np.pi / 3, -np.pi / 3])
UNLIMITED = gr.Gripper(1e9, 0.0)
SETTINGS = dict(deadline=None, suppress_health_check=[HealthCheck.too_slow])

coef = st.lists(st.tuples(st.floats(-0.12, 0.12), st.floats(0, 2 * np.pi)), min_size=4, max_size=4)


def radial(c, n=200):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = 1 + sum(a * np.cos((k + 2) * t + p) for k, (a, p) in enumerate(c))
    return np.c_[r * np.cos(t), r * np.sin(t)]


@settings(max_examples=25, **SETTINGS)
@given(coef)
def test_every_grasp_satisfies_the_invariants(c):
    contour = gr.Contour.from_points(radial(c))
    plan = gr.plan_2d(contour, UNLIMITED)
    size = math.sqrt(contour.area / math.pi)
    for g in plan.grasps:
        u = np.c_[np.cos(g.theta + FINGERS), np.sin(g.theta + FINGERS)]
        assert np.allclose(g.center + g.delta * u, g.contacts, atol=1e-9 * size)
        # contacts on the contour, by distance to a dense polyline (not by the parameters)
        for p in g.contacts:
            assert nearest_distance(contour, p, n=8000) < 1e-6 * size
        # Proposition 1: det Z with rows (n_x, n_y, n_y p_x - n_x p_y), p relative to c
        q = (g.contacts - g.center) / g.delta
        z = np.c_[g.normals, g.normals[:, 1] * q[:, 0] - g.normals[:, 0] * q[:, 1]]
        assert abs(np.linalg.det(z)) < 1e-6
        # the class is the escape test, both by numpy and by the library's own test
        trap = largest_gap(g.normals) >= np.pi
        assert trap == (g.kind == "trap") == gr.translational_escape(g.normals)
        # at a bottom the tangent-line minimum is the grasp itself
        _, d, cen = gr.min_triangle_on_lines(g.contacts, g.normals)
        assert d == pytest.approx(g.delta, rel=1e-7)


def rotate(p, a):
    r = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    return p @ r.T


@settings(max_examples=20, **SETTINGS)
@given(coef, st.floats(0, 2 * np.pi), st.floats(0.01, 100), st.floats(-50, 50), st.floats(-50, 50), st.booleans())
def test_plan_is_equivariant_under_similarities(c, a, s, tx, ty, reverse):
    pts = radial(c)
    moved = s * rotate(pts, a) + [tx, ty]
    if reverse:
        moved = moved[::-1].copy()
    p0 = gr.plan_2d(gr.Contour.from_points(pts), UNLIMITED)
    p1 = gr.plan_2d(gr.Contour.from_points(moved), UNLIMITED)
    assert len(p0) == len(p1)
    for g in p0.grasps:
        if g.orientation_free:
            # a flat landscape: any of its equally good triangles is the answer, so only
            # its δ (within the plan's tolerance) and the freedom carry over
            h = min(p1.grasps, key=lambda h: abs(h.delta - s * g.delta))
            assert h.orientation_free
            assert abs(h.delta - s * g.delta) <= p1.delta_tolerance
            continue
        want = s * rotate(g.center, a) + [tx, ty]
        h = min(p1.grasps, key=lambda h: np.linalg.norm(h.center - want))
        assert np.linalg.norm(h.center - want) < 1e-6 * s
        assert h.delta == pytest.approx(s * g.delta, rel=1e-7)
        assert h.kind == g.kind
        assert not h.orientation_free
        # the orientation turns with the contour (modulo the fingers' 120° symmetry)
        dth = (h.theta - g.theta - a) % (2 * np.pi / 3)
        assert min(dth, 2 * np.pi / 3 - dth) < 1e-5


@settings(max_examples=10, **SETTINGS)
@given(coef)
def test_plans_are_deterministic(c):
    pts = radial(c)
    a = gr.plan_2d(gr.Contour.from_points(pts), UNLIMITED)
    b = gr.plan_2d(gr.Contour.from_points(pts.copy()), UNLIMITED)
    assert [(g.delta, g.theta, g.kind, tuple(g.params)) for g in a.grasps] == [
        (g.delta, g.theta, g.kind, tuple(g.params)) for g in b.grasps
    ]
    for x, y in zip(a.landscape, b.landscape):
        assert np.array_equal(x, y)


@settings(max_examples=40, **SETTINGS)
@given(st.lists(st.floats(-np.pi, np.pi), min_size=1, max_size=8))
def test_escape_test_matches_the_half_plane_definition(angles):
    n = np.c_[np.cos(angles), np.sin(angles)]
    # some v with n_i . v >= 0 for all i: check a dense set of directions and the normals'
    # own perpendiculars (the extreme candidates)
    cand = np.r_[angles, np.array(angles) + np.pi / 2, np.array(angles) - np.pi / 2]
    v = np.c_[np.cos(cand), np.sin(cand)]
    escapes = bool(np.any(np.all(n @ v.T >= -1e-12, axis=0)))
    gap = largest_gap(n)
    if abs(gap - np.pi) > 1e-9:  # away from the boundary case both must agree exactly
        assert gr.translational_escape(n) == escapes


def union_of_projection(v, f, r):
    """The union of the projected triangles, checked: every triangle must lie inside it.
    GEOS's one-shot union of many overlapping slivers can drop a piece (seen: a whole
    triangle's worth of area, with a RuntimeWarning); then the union is folded one triangle
    at a time, and an example whose union no method gets right is rejected, not judged."""
    p = (v @ r.T)[f][:, :, :2]
    u, w = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    area = 0.5 * np.abs(u[:, 0] * w[:, 1] - u[:, 1] * w[:, 0])
    tris = list(shapely.polygons(p[area > 1e-14]))

    def holds_all(union):
        return all(t.difference(union).area <= 1e-9 * max(t.area, 1e-300) + 1e-15 for t in tris)

    union = shapely.union_all(tris)
    if holds_all(union):
        return union
    folded = tris[0]
    for t in tris[1:]:
        folded = folded.union(t)
    if holds_all(folded):
        return folded
    reject()


def test_silhouette_where_the_one_shot_union_drops_a_triangle():
    # seed 33406: GEOS's union_all of these projected triangles loses the wedge of face
    # (1, 7, 5) at vertex 7 (area 1.00247 instead of 1.05547); the silhouette was right.
    # The oracle here is the union folded one triangle at a time, checked to hold every one.
    seed, nv, nf = 33406, 8, 14
    rng = np.random.default_rng(seed)
    v = rng.uniform(-1, 1, (nv, 3))
    f = rng.integers(0, nv, (nf, 3))
    f = f[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])]
    r = Rotation.random(random_state=seed).as_matrix()
    p = (v @ r.T)[f][:, :, :2]
    tris = [shapely.Polygon(t) for t in p]
    folded = tris[0]
    for t in tris[1:]:
        folded = folded.union(t)
    assert all(t.difference(folded).area < 1e-12 for t in tris)
    assert folded.geom_type == "Polygon"
    sil = gr.silhouette(gr.Mesh(v, f), r)
    assert sil.area == pytest.approx(shapely.Polygon(folded.exterior).area, rel=1e-9)


@settings(max_examples=25, **SETTINGS)
@given(st.integers(0, 10**6), st.integers(4, 40), st.integers(1, 60))
def test_silhouette_of_a_random_triangle_soup(seed, nv, nf):
    """Open, non-manifold, overlapping triangles: the outline is the outer boundary of the
    largest piece of the shapely union of the projected triangles."""
    rng = np.random.default_rng(seed)
    v = rng.uniform(-1, 1, (nv, 3))
    f = rng.integers(0, nv, (nf, 3))
    f = f[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])]
    if len(f) == 0:
        return
    r = Rotation.random(random_state=seed).as_matrix()
    try:
        mesh = gr.Mesh(v, f)
        sil = gr.silhouette(mesh, r)
    except gr.MeshError:
        return  # every triangle degenerate or edge-on: a stated error, not a result
    u = union_of_projection(v, f, r)
    pieces = list(u.geoms) if u.geom_type == "MultiPolygon" else [u]
    big = max(pieces, key=lambda g: g.area)
    outer = shapely.Polygon(big.exterior)
    if sil.area == pytest.approx(outer.area, rel=1e-6, abs=1e-9):
        ring = shapely.Polygon(sil.outline)
        assert ring.is_valid
        # outline inside the union's outer boundary and covering it
        assert outer.buffer(1e-7).contains(ring)
        assert ring.buffer(1e-7).contains(outer)
        return
    # Pieces that touch at a point are one connected set: the outline may run through the
    # pinch point and take them together (a ring that touches itself, which Contour then
    # rejects as self-touching). Accept the filled area of the largest such group.
    n = len(pieces)
    group = list(range(n))

    def root(i):
        while group[i] != i:
            i = group[i]
        return i

    for i in range(n):
        for j in range(i + 1, n):
            if shapely.distance(pieces[i], pieces[j]) == 0.0:
                group[root(i)] = root(j)
    members = {}
    for i, g in enumerate(pieces):
        members.setdefault(root(i), []).append(g)
    # a group's outer boundary, holes filled (also holes closed off only by pinch points):
    # grow by 1e-9 to make the pinches areas, take the exterior
    filled = {}
    for k, gs in members.items():
        grown = shapely.union_all(gs).buffer(1e-9)
        geoms = list(grown.geoms) if grown.geom_type == "MultiPolygon" else [grown]
        filled[k] = max(shapely.Polygon(g.exterior).area for g in geoms)
    assert any(sil.area == pytest.approx(a, rel=1e-6, abs=1e-7) for a in filled.values()), (sil.area, filled)


@settings(max_examples=10, **SETTINGS)
@given(st.integers(0, 10**6))
def test_silhouette_of_a_rock_is_its_projection(seed):
    mesh = gr.shapes.noisy_sphere(1.0, 5, 0.3, seed=seed % 1000)
    r = Rotation.random(random_state=seed).as_matrix()
    sil = gr.silhouette(mesh, r)
    u = union_of_projection(mesh.vertices, mesh.faces, r)
    if u.geom_type == "MultiPolygon":  # the folded union can leave rounding crumbs apart
        u = max(u.geoms, key=lambda g: g.area)
    assert sil.area == pytest.approx(shapely.Polygon(u.exterior).area, rel=1e-9)
    # determinism
    again = gr.silhouette(mesh, r.copy())
    assert np.array_equal(again.outline, sil.outline)


@settings(max_examples=30, **SETTINGS)
@given(st.integers(0, 10**6))
def test_rotation_step_meets_its_constraints(seed):
    rng = np.random.default_rng(seed)
    c = rng.uniform(-2, 2, 2)
    theta, delta = rng.uniform(0, 2 * np.pi), rng.uniform(0.3, 2.0)
    a = theta + FINGERS
    u = np.c_[np.cos(a), np.sin(a), np.zeros(3)]
    p = np.c_[c + delta * u[:, :2], rng.uniform(-1, 1, 3) * delta]
    b = a + np.pi + rng.uniform(-0.8, 0.8, 3)
    n = np.c_[np.cos(b), np.sin(b), np.zeros(3)]
    contacts = gr.Contacts3D(p, n, -u, center=c, delta=delta)
    step = gr.rotation_step(contacts)
    if step.status == "infeasible":
        return
    tw = step.twist
    o = step.origin
    v, w = tw[:3], tw[3:]
    # independent velocities of the contact points: v + w x (p - o)
    vel = v + np.cross(w, p - o)
    speeds = np.einsum("ij,ij->i", vel, -u)
    normal = np.einsum("ij,ij->i", vel, n)
    assert np.allclose(speeds, step.rate, atol=1e-6 * max(1.0, abs(step.rate)))
    assert np.all(normal >= -1e-6)
    assert step.rate >= -1e-9
    again = gr.rotation_step(contacts)
    assert np.array_equal(again.twist, step.twist) and again.rate == step.rate
