"""Grasp and contact matrices, the rotation programme and the slope of delta from Python.

Oracles share no code with the library: matrices written out by hand and with numpy, the
programme's optimum by enumerating the faces of its feasible cone (numpy), the slope of delta
by finite differences through Contour.from_points and plan_2d on ellipsoids whose silhouette
is known in closed form.
"""

import itertools

import numpy as np
import pytest
from hypothesis import example, given, settings, strategies as st

import graspar_rs as gr

FINGERS = np.array([np.pi, np.pi / 3, -np.pi / 3])
S3 = np.sqrt(3) / 2


def cross_matrix(p):
    return np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])


def hand_contacts():
    p = np.array([[-1, 0, 0.5], [0.5, S3, 0], [0.5, -S3, -0.5]])
    n = np.array([[1, 0, 0], [-0.5, -S3, 0], [-0.5, S3, 0]])
    return gr.Contacts3D(p, n, n, center=[0, 0], delta=1.0)


def random_contacts(rng, spread=1.0, offset=3.0):
    c = rng.uniform(-offset, offset, 2)
    theta = rng.uniform(0, 2 * np.pi)
    delta = rng.uniform(0.3, 2.0)
    a = theta + FINGERS
    u = np.c_[np.cos(a), np.sin(a), np.zeros(3)]
    p = np.c_[c + delta * u[:, :2], rng.uniform(-1, 1, 3) * delta]
    b = a + np.pi + rng.uniform(-spread, spread, 3)
    n = np.c_[np.cos(b), np.sin(b), np.zeros(3)]
    return gr.Contacts3D(p, n, -u, center=c, delta=delta)


# -------------------------------------------------------------------------------------
# matrices by hand
# -------------------------------------------------------------------------------------


def test_grasp_matrix_by_hand():
    g = gr.grasp_matrix([[1, 2, 3], [-1, 0, 4]])
    want = np.array(
        [
            [1, 0, 0, 1, 0, 0],
            [0, 1, 0, 0, 1, 0],
            [0, 0, 1, 0, 0, 1],
            [0, -3, 2, 0, -4, 0],
            [3, 0, -1, 4, 0, 1],
            [-2, 1, 0, 0, -1, 0],
        ]
    )
    assert g.shape == (6, 6) and g.dtype == np.float64
    np.testing.assert_array_equal(g, want)


def test_contact_matrix_is_nt_gt():
    rng = np.random.default_rng(0)
    p = rng.normal(size=(4, 3))
    n = rng.normal(size=(4, 3))
    g = np.hstack([np.vstack([np.eye(3), cross_matrix(q)]) for q in p])
    big_n = np.zeros((12, 4))
    for i in range(4):
        big_n[3 * i : 3 * i + 3, i] = n[i]
    np.testing.assert_allclose(gr.grasp_matrix(p), g, atol=1e-15)
    np.testing.assert_allclose(gr.normal_matrix(n), big_n, atol=1e-15)
    z = gr.contact_matrix(p, n)
    np.testing.assert_allclose(z, big_n.T @ g.T, atol=1e-14)
    # row i is [n_i, p_i x n_i]
    np.testing.assert_allclose(z, np.c_[n, np.cross(p, n)], atol=1e-14)


def test_three_contact_rows_by_hand():
    c = hand_contacts()
    want = np.array(
        [
            [1, 0, 0, 0, 0.5, 0],
            [-0.5, -S3, 0, 0, 0, 0],
            [-0.5, S3, 0, 0.5 * S3, 0.25, 0],
        ]
    )
    np.testing.assert_allclose(gr.contact_rows(c), want, atol=1e-15)
    np.testing.assert_allclose(gr.direction_rows(c), want, atol=1e-15)
    np.testing.assert_allclose(gr.equality_rows(c), [want[0] - want[1], want[1] - want[2]], atol=1e-15)
    # about another origin the moment is (p - o) x e
    o = np.array([0.0, 0.0, 0.5])
    np.testing.assert_allclose(
        gr.contact_rows(c, origin=o), np.c_[c.normals, np.cross(c.points - o, c.normals)], atol=1e-15
    )


# -------------------------------------------------------------------------------------
# the programme against face enumeration
# -------------------------------------------------------------------------------------


def oracle_rate(c, origin, ell):
    """max over the cone {Q x = 0, Z x >= 0, zh_1 x >= 0} of zh_1 x / |x|, x = A_w u: the
    projection of zh_1 onto the span of the best feasible face."""
    o = np.asarray(origin)
    scale = np.r_[1, 1, 1, 1 / ell, 1 / ell, 1 / ell]
    z = np.c_[c.normals, np.cross(c.points - o, c.normals)] * scale
    zh = np.c_[c.directions, np.cross(c.points - o, c.directions)] * scale
    eq = np.vstack([zh[0] - zh[1], zh[0] - zh[2]])
    ineq = np.vstack([z, zh[0]])
    best = 0.0
    for k in range(5):
        for active in itertools.combinations(range(4), k):
            e = np.vstack([eq, ineq[list(active)]])
            _, s, vt = np.linalg.svd(e)
            rank = int((s > 1e-12 * max(s.max(), 1)).sum())
            basis = vt[rank:]
            y = basis.T @ (basis @ zh[0])
            ny = np.linalg.norm(y)
            if ny < 1e-12:
                continue
            y /= ny
            if np.all(ineq @ y >= -1e-8 * np.linalg.norm(ineq, axis=1)):
                best = max(best, zh[0] @ y)
    return best


def grasp_origin(c):
    return np.r_[c.center, c.points[:, 2].mean()]


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), spread=st.floats(0.0, 1.3))
# a zero optimum answered from inside the ball with a rate just above stationary_rate
@example(seed=76, spread=1.125)
def test_rate_matches_face_enumeration(seed, spread):
    c = random_contacts(np.random.default_rng(seed), spread)
    step = gr.rotation_step(c)
    assert step.status in ("optimal", "stationary")
    assert step.rate >= 0
    assert abs(step.rate - oracle_rate(c, grasp_origin(c), c.delta)) < 1e-6
    np.testing.assert_allclose(step.origin, grasp_origin(c))
    assert step.weight_length == c.delta
    # constraints at the answer: equal closing speeds, no penetration, unit twist
    np.testing.assert_allclose(step.speeds, step.rate, atol=1e-7)
    assert np.all(step.normal_speeds >= -1e-7)
    w = step.twist * np.r_[1, 1, 1, c.delta, c.delta, c.delta]
    if step.status == "optimal":
        assert abs(np.linalg.norm(w) - 1) < 1e-6
        assert step.axis is not None and abs(step.axis[2]) == 0 and abs(np.linalg.norm(step.axis) - 1) < 1e-12


def test_frame_origin_and_weight_length():
    rng = np.random.default_rng(4)
    for _ in range(10):
        c = random_contacts(rng, 0.9, offset=20.0)
        s = gr.rotation_step(c, origin="frame", weight_length=2.5)
        assert s.weight_length == 2.5
        np.testing.assert_array_equal(s.origin, [0, 0, 0])
        assert abs(s.rate - oracle_rate(c, [0, 0, 0], 2.5)) < 1e-6


def test_symmetric_contacts_are_stationary():
    for tilt in (0.0, 0.4, -0.9):
        a = FINGERS
        p = np.c_[1.2 * np.cos(a), 1.2 * np.sin(a), np.full(3, 0.3)]
        b = a + np.pi + tilt
        n = np.c_[np.cos(b), np.sin(b), np.zeros(3)]
        d = -np.c_[np.cos(a), np.sin(a), np.zeros(3)]
        c = gr.Contacts3D(p, n, d, center=[0, 0], delta=1.2)
        s = gr.rotation_step(c)
        assert s.status == "stationary" and abs(s.rate) < 1e-7 and s.axis is None
        p[1, 2] += 0.4  # break the symmetry
        s = gr.rotation_step(gr.Contacts3D(p, n, d, center=[0, 0], delta=1.2))
        assert s.status == "optimal" and s.rate > 1e-3


def test_normal_closing_rate_is_the_slope_of_delta():
    rng = np.random.default_rng(9)
    for _ in range(20):
        c = random_contacts(rng, 0.8)
        s = gr.rotation_step(c, closing="normal")
        if s.status == "optimal":
            g = gr.delta_gradient(c)
            assert abs(s.rate + g @ s.twist[3:]) < 1e-6


def test_statuses_and_settings():
    c = random_contacts(np.random.default_rng(1))
    s = gr.rotation_step(c, settings=gr.RotationSettings(max_iter=1))
    assert s.status == "numerical" and s.solver_status == "MaxIterations"
    assert np.isnan(s.rate) and s.axis is None
    s = gr.rotation_step(c, settings=gr.RotationSettings(stationary_rate=10.0))
    assert s.status == "stationary"
    rs = gr.RotationSettings(tol_feas=1e-9, equilibrate=True, iterative_refinement=True)
    assert rs.tol_feas == 1e-9 and rs.equilibrate and rs.iterative_refinement
    assert "tol_feas=1e-9" in repr(rs)
    s = gr.rotation_step(c, settings=rs)
    assert s.status == "optimal" and s.iterations > 0
    assert repr(s).startswith("RotationStep(status='optimal'")
    with pytest.raises(AttributeError):
        s.rate = 1.0  # type: ignore[misc]


# -------------------------------------------------------------------------------------
# bad input
# -------------------------------------------------------------------------------------


def test_bad_contacts_raise_contact_error():
    c = hand_contacts()
    p, n, d = c.points, c.normals, c.directions
    q = p.copy()
    q[1] = q[0]
    with pytest.raises(gr.ContactError, match="coincide"):
        gr.Contacts3D(q, n, d)
    with pytest.raises(gr.ContactError, match="collinear"):
        gr.Contacts3D([[-1, 0, 0], [0, 0, 0], [1, 0, 0]], n, d)
    m = n.copy()
    m[2] = 0
    with pytest.raises(gr.ContactError, match="normal 2"):
        gr.Contacts3D(p, m, d)
    with pytest.raises(gr.ContactError, match="centre"):
        gr.Contacts3D(p, n, d, center=p[0, :2], delta=1.0)
    q = p.copy()
    q[0, 0] = np.nan
    with pytest.raises(gr.InvalidInputError):
        gr.Contacts3D(q, n, d)
    # parallel normals: no tangent-line triangle, so no slope; the programme still answers
    par = gr.Contacts3D(p, np.tile([1.0, 0, 0], (3, 1)), d, center=[0, 0], delta=1.0)
    with pytest.raises(gr.ContactError):
        gr.delta_gradient(par)
    assert gr.rotation_step(par).status in ("optimal", "stationary")


@pytest.mark.parametrize(
    "kwargs",
    [
        {"weight_length": 0.0},
        {"weight_length": -1.0},
        {"weight_length": float("nan")},
        {"origin": "palm"},
        {"closing": "fast"},
    ],
)
def test_bad_options_raise_invalid_input(kwargs):
    with pytest.raises(gr.InvalidInputError):
        gr.rotation_step(hand_contacts(), **kwargs)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"max_iter": 0},
        {"max_iter": -3},
        {"tol_feas": 0.0},
        {"tol_gap_rel": float("nan")},
        {"time_limit": -1.0},
        {"stationary_rate": -1.0},
    ],
)
def test_bad_settings_raise_invalid_input(kwargs):
    with pytest.raises(gr.InvalidInputError):
        gr.RotationSettings(**kwargs)


def test_bad_arrays_raise_invalid_input():
    with pytest.raises(gr.InvalidInputError):
        gr.grasp_matrix(np.zeros((3, 2)))
    with pytest.raises(gr.InvalidInputError):
        gr.grasp_matrix(np.zeros((0, 3)))
    with pytest.raises(gr.InvalidInputError):
        gr.grasp_matrix([[0, 0, np.inf]])
    with pytest.raises(gr.ContactError):
        gr.normal_matrix([[0, 0, 0]])
    with pytest.raises(gr.InvalidInputError):
        gr.contact_matrix(np.zeros((2, 3)), np.ones((3, 3)))
    with pytest.raises(gr.InvalidInputError):
        gr.contact_rows(hand_contacts(), origin=[0, 0])
    with pytest.raises(gr.InvalidInputError):
        gr.Contacts3D(np.zeros((3, 3)), np.ones((3, 3)), np.ones((3, 3)), center=[0, 0])
    with pytest.raises(gr.InvalidInputError):
        gr.Contacts3D(np.eye(3), np.ones((3, 3)), np.ones((3, 3)), center=[0, 0, 0], delta=1.0)


# -------------------------------------------------------------------------------------
# the slope of delta through the whole pipeline
# -------------------------------------------------------------------------------------


def rot(v):
    """Rotation matrix of the rotation vector v (Rodrigues)."""
    t = np.linalg.norm(v)
    if t == 0:
        return np.eye(3)
    k = cross_matrix(v / t)
    return np.eye(3) + np.sin(t) * k + (1 - np.cos(t)) * k @ k


def ellipsoid_view(axes, r, n_points=720):
    """Support points x*(u) = M u / sqrt(u' M u), M = R D^2 R', for horizontal u: the
    silhouette seen along Z_g (xy) and its rim depth (z)."""
    m = r @ np.diag(np.square(axes)) @ r.T
    t = np.array([0.2, -0.1, 3.0])

    def support(u):
        return t + (m @ u.T).T / np.sqrt(np.einsum("ij,jk,ik->i", u, m, u))[:, None]

    phi = np.linspace(0, 2 * np.pi, n_points, endpoint=False)
    outline = support(np.c_[np.cos(phi), np.sin(phi), np.zeros_like(phi)])
    return outline, support


def observe(axes, r, prev=None):
    outline, support = ellipsoid_view(axes, r)
    contour = gr.Contour.from_points(outline[:, :2], control_points=120)
    plan = gr.plan_2d(contour, gr.Gripper(1e9, 0.0))
    if prev is None:
        g = plan.best or plan.grasps[0]
    else:
        period = 2 * np.pi / 3

        def dist(h):
            dth = (h.theta - prev.theta + period / 2) % period - period / 2
            return np.linalg.norm(h.center - prev.center) + abs(h.delta - prev.delta) + abs(dth)

        g = min(plan.grasps, key=dist)
    depth = support(np.c_[-g.normals, np.zeros(3)])[:, 2]
    d = (g.center - g.fingers) / g.delta
    contacts = gr.Contacts3D(
        np.c_[g.contacts, depth], np.c_[g.normals, np.zeros(3)], np.c_[d, np.zeros(3)], center=g.center, delta=g.delta
    )
    return g, contacts


def test_delta_gradient_matches_finite_differences_on_ellipsoids():
    rng = np.random.default_rng(12)
    errors = []
    for axes in ([1.0, 0.7, 0.5], [1.2, 0.9, 0.6]):
        for _ in range(2):
            q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
            g0, c0 = observe(axes, q)
            grad = gr.delta_gradient(c0)
            h = 2e-3
            fd = np.array(
                [
                    (observe(axes, rot(h * e) @ q, g0)[0].delta - observe(axes, rot(-h * e) @ q, g0)[0].delta) / (2 * h)
                    for e in np.eye(3)
                ]
            )
            errors.append(np.linalg.norm(grad - fd) / np.linalg.norm(fd))
            # rotating about the paper's axis, and along -grad, lowers delta
            axis = gr.rotation_step(c0).axis
            assert axis is not None
            assert observe(axes, rot(0.01 * axis) @ q, g0)[0].delta < g0.delta
            down = -np.r_[grad[:2], 0] / np.linalg.norm(grad[:2])
            assert observe(axes, rot(0.01 * down) @ q, g0)[0].delta < g0.delta
    assert np.median(errors) < 0.1, errors
