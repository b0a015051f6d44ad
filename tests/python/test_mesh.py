"""Meshes from Python: the silhouette against shapely's union of the projected triangles and
scipy's convex hull, rim depth against closed forms and the mesh itself, bad input."""

import struct

import numpy as np
import pytest
import shapely
from hypothesis import given, reject, settings, strategies as st
from scipy.spatial import ConvexHull
from scipy.spatial.transform import Rotation

import graspar_rs as gr
from graspar_rs import shapes
from oracles import polygon_area


def rotations(n, seed):
    return Rotation.random(n, random_state=seed).as_matrix()


def projected_triangles(mesh, r):
    p = mesh.vertices @ r.T
    return p[mesh.faces][:, :, :2]


def triangle_areas(tri):
    u, w = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    return 0.5 * np.abs(u[:, 0] * w[:, 1] - u[:, 1] * w[:, 0])


def union_exterior(mesh, r):
    """Outer boundary of the union of the projected triangles (shapely), largest piece."""
    tri = projected_triangles(mesh, r)
    area = triangle_areas(tri)
    polys = shapely.polygons(tri[area > 0])
    u = shapely.union_all(polys)
    if u.geom_type == "MultiPolygon":
        u = max(u.geoms, key=lambda g: g.area)
    return shapely.Polygon(u.exterior)


def boundary_distance(points, ring):
    return shapely.distance(shapely.points(points), ring.exterior)


JAGGED = [shapes.noisy_sphere(1.0, 7, 0.3, seed=s) for s in range(3)] + [
    shapes.lumpy_sphere(2.0, 12, 10, 0.6, seed=s) for s in range(3)
]


@pytest.mark.parametrize("k", range(len(JAGGED)))
def test_jagged_rocks_match_the_shapely_union(k):
    mesh = JAGGED[k]
    size = mesh.size
    for r in rotations(4, seed=k):
        s = gr.silhouette(mesh, r)
        ref = union_exterior(mesh, r)
        o = s.outline
        assert polygon_area(o) > 0
        assert shapely.Polygon(o).is_valid
        assert abs(s.area - ref.area) <= 1e-6 * ref.area
        assert abs(polygon_area(o) - ref.area) <= 1e-6 * ref.area
        # each vertex of either lies on the other's boundary
        assert boundary_distance(o, ref).max() <= 1e-9 * size
        ours = shapely.Polygon(o)
        assert boundary_distance(np.asarray(ref.exterior.coords), ours).max() <= 1e-9 * size
        assert shapely.hausdorff_distance(ours.exterior, ref.exterior, densify=0.25) <= 1e-9 * size


def spiky_sphere(f, spikes=0.08, length=1.0, seed=0):
    """A geodesic sphere with a share of its vertices pushed out into needles (numpy's
    generator; graspar_rs.shapes has no spiky sphere)."""
    base = shapes.noisy_sphere(1.0, f, 0.0, seed=0)
    rng = np.random.default_rng(seed)
    v = np.array(base.vertices)
    push = rng.random(len(v)) < spikes
    v[push] *= (1.0 + length * (0.5 + 0.5 * rng.random(push.sum())))[:, None]
    return gr.Mesh(v, base.faces)


ROUGH = [
    (kind, f)
    for f in (7, 12, 16)
    for kind in ("jagged15", "jagged30", "spiky")
]


@pytest.mark.parametrize("kind,f", ROUGH, ids=[f"{k}-{20 * f * f}" for k, f in ROUGH])
def test_rough_rocks_area_is_the_union_area(kind, f):
    """Crushed rock at several sizes (1k to 5k triangles, walked on demand): the outline's area
    equals that of shapely's union of the projected triangles to 1e-9, and each outline lies
    on the other's boundary."""
    if kind == "spiky":
        mesh = spiky_sphere(f, seed=f)
    else:
        mesh = shapes.noisy_sphere(1.0, f, 0.15 if kind == "jagged15" else 0.3, seed=f)
    for r in rotations(2, seed=f):
        s = gr.silhouette(mesh, r)
        ref = union_exterior(mesh, r)
        assert abs(s.area - ref.area) <= 1e-9 * ref.area
        assert abs(polygon_area(s.outline) - ref.area) <= 1e-9 * ref.area
        assert boundary_distance(s.outline, ref).max() <= 1e-9 * mesh.size
        ours = shapely.Polygon(s.outline)
        assert ours.is_valid
        assert boundary_distance(np.asarray(ref.exterior.coords), ours).max() <= 1e-9 * mesh.size


@pytest.mark.parametrize(
    "mesh",
    [shapes.icosphere(1.0, 6), shapes.ellipsoid(3.0, 1.0, 0.4, 8), shapes.rock(2.0, 300, seed=4), shapes.rock(1e3, 40, seed=5)],
    ids=["sphere", "ellipsoid", "rock", "big-rock"],
)
def test_convex_meshes_give_the_convex_hull(mesh):
    for r in rotations(6, seed=1):
        s = gr.silhouette(mesh, r)
        p = (mesh.vertices @ r.T)[:, :2]
        h = ConvexHull(p)
        hull = p[h.vertices]
        assert abs(s.area - h.volume) <= 1e-12 * h.volume
        d = np.min(np.linalg.norm(hull[:, None, :] - s.outline[None, :, :], axis=2), axis=1)
        assert d.max() <= 1e-12 * mesh.size
        assert boundary_distance(s.outline, shapely.Polygon(hull)).max() <= 1e-12 * mesh.size


def test_sphere_rim_depth_is_the_centre_depth():
    f = 32
    c = np.array([0.5, -1.0, 3.0])
    base = shapes.icosphere(1.0, f)
    mesh = gr.Mesh(base.vertices + c, base.faces)
    for r in rotations(3, seed=2):
        s = gr.silhouette(mesh, r)
        z = s.depth_at(s.outline)
        assert np.all(np.abs(z - (r @ c)[2]) < 1.5 / f)


def test_ellipsoid_rim_depth_closed_form():
    a, b, c = 2.0, 1.0, 0.5
    mesh = shapes.ellipsoid(a, b, c, 40)
    for r in rotations(3, seed=3):
        m = r @ np.diag([a**-2, b**-2, c**-2]) @ r.T
        s = gr.silhouette(mesh, r)
        o = s.outline
        want = -(m[2, 0] * o[:, 0] + m[2, 1] * o[:, 1]) / m[2, 2]
        assert np.abs(s.depth_at(o) - want).max() < 2 * a * 1.2 / 40


def edges_distance(mesh, pts):
    """Distance from each point to the nearest mesh edge (brute force)."""
    f = mesh.faces
    e = np.unique(np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1), axis=0)
    a, b = mesh.vertices[e[:, 0]], mesh.vertices[e[:, 1]]
    ab = b - a
    out = []
    for p in pts:
        t = np.clip(((p - a) * ab).sum(1) / (ab * ab).sum(1), 0, 1)
        out.append(np.linalg.norm(a + t[:, None] * ab - p, axis=1).min())
    return np.array(out)


def test_rim_points_are_on_mesh_edges_and_project_to_the_outline():
    mesh = shapes.lumpy_sphere(1.0, 10, 8, 0.5, seed=7)
    for r in rotations(3, seed=4):
        s = gr.silhouette(mesh, r)
        rim = s.rim_points(s.outline)
        assert np.abs(rim[:, :2] - s.outline).max() <= 1e-12
        obj = rim @ r  # back to the object frame (r is orthonormal)
        assert edges_distance(mesh, obj).max() <= 1e-12
        assert mesh.distance(obj).max() <= 1e-12
        assert s.depth_at(s.outline[0]) == rim[0, 2]


def test_outline_is_continuous_in_the_rotation():
    mesh = shapes.lumpy_sphere(1.0, 12, 8, 0.5, seed=1)
    r0 = rotations(1, seed=5)[0]
    base = shapely.Polygon(gr.silhouette(mesh, r0).outline)
    for eps in [1e-2, 1e-4, 1e-7]:
        r = Rotation.from_rotvec(eps * np.array([0.6, 0.0, -0.8])).as_matrix() @ r0
        s = shapely.Polygon(gr.silhouette(mesh, r).outline)
        assert shapely.hausdorff_distance(base.exterior, s.exterior, densify=0.25) <= 1.6 * eps


@settings(max_examples=25, deadline=None)
@given(st.tuples(*[st.floats(-1, 1) for _ in range(4)]).filter(lambda q: np.linalg.norm(q) > 0.1))
def test_any_rotation_of_a_jagged_rock(q):
    mesh = JAGGED[0]
    r = Rotation.from_quat(np.array(q) / np.linalg.norm(q)).as_matrix()
    s = gr.silhouette(mesh, r)
    try:
        ref = union_exterior(mesh, r)
    except shapely.errors.GEOSException:
        # the oracle's floating-point union can fail on near-coincident edges (a topology
        # exception); such a view says nothing about the silhouette, which answered
        reject()
    assert abs(s.area - ref.area) <= 1e-6 * ref.area
    assert boundary_distance(s.outline, ref).max() <= 1e-9 * mesh.size


def test_boxes_along_axes_and_open_meshes():
    box = shapes.cuboid(1.0, 2.0, 3.0)
    s = gr.silhouette(box, np.eye(3))
    assert s.area == 2.0
    assert np.all(s.depth_at(s.outline) == -1.5)
    sphere = shapes.icosphere(1.0, 8)
    v, f = sphere.vertices, sphere.faces
    hemi = gr.Mesh(v, f[v[f].mean(axis=1)[:, 2] > 0])
    assert not hemi.is_closed and hemi.boundary_edges > 0
    for r in rotations(3, seed=6):
        s = gr.silhouette(hemi, r)
        ref = union_exterior(hemi, r)
        assert abs(s.area - ref.area) <= 1e-6 * ref.area
        assert boundary_distance(s.outline, ref).max() <= 1e-9


def test_contacts_3d_from_a_plan():
    mesh = shapes.ellipsoid(2.0, 1.2, 0.8, 32)
    r = Rotation.from_rotvec([0.3, 0.5, 0.1]).as_matrix()
    s = gr.silhouette(mesh, r)
    plan = gr.plan_2d(s.contour(), gr.Gripper(open_radius=4.0, closed_radius=0.2))
    g = plan.grasps[0]
    c = gr.contacts_3d(g, s)
    assert c.points.shape == (3, 3) and c.normals.shape == (3, 3) and c.directions.shape == (3, 3)
    np.testing.assert_array_equal(c.points[:, :2], g.contacts)
    np.testing.assert_allclose(c.points[:, 2], s.depth_at(g.contacts))
    assert np.all(c.normals[:, 2] == 0) and np.all(c.directions[:, 2] == 0)
    to_c = g.center - g.fingers
    np.testing.assert_allclose(c.directions[:, :2], to_c / np.linalg.norm(to_c, axis=1)[:, None], atol=1e-12)
    far = gr.silhouette(shapes.icosphere(0.2, 4), r)
    with pytest.raises(gr.ContactError):
        gr.contacts_3d(g, far)


def test_shapes_are_deterministic_and_closed():
    for make in [
        lambda s: shapes.rock(1.0, 80, seed=s),
        lambda s: shapes.noisy_sphere(1.0, 5, 0.2, seed=s),
        lambda s: shapes.lumpy_sphere(1.0, 6, 5, 0.4, seed=s),
    ]:
        a, b, c = make(3), make(3), make(4)
        np.testing.assert_array_equal(a.vertices, b.vertices)
        assert not np.array_equal(a.vertices, c.vertices)
        assert a.is_closed and a.volume > 0
    cone = shapes.mineral_cone(1.0, 2.0, 0.2, 32)
    assert cone.is_closed and cone.volume > 0
    # the apex of the rounded tip: H - r (sqrt(R^2 + H^2) / R - 1)
    assert abs(cone.vertices[:, 2].max() - (2.0 - 0.2 * (np.sqrt(5.0) - 1.0))) < 1e-12
    assert cone.vertices[:, 2].min() == 0.0
    assert shapes.icosphere(1.0, 4).faces.shape == (320, 3)


def test_mesh_report_and_bad_input(tmp_path):
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    f = np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2], [0, 0, 1], [1, 0, 2]])
    m = gr.Mesh(v, f)
    assert (m.degenerate_faces, m.duplicate_faces, len(m.faces), m.is_closed) == (1, 1, 4, True)
    assert "Mesh(" in repr(m)
    with pytest.raises(gr.MeshError):
        gr.Mesh(v, np.zeros((0, 3), int))
    with pytest.raises(gr.MeshError):
        gr.Mesh(np.zeros((0, 3)), np.zeros((0, 3), int))
    with pytest.raises(gr.InvalidInputError):
        gr.Mesh([], [])
    with pytest.raises(gr.MeshError, match="refers to vertex 7"):
        gr.Mesh(v, [[0, 1, 7]])
    with pytest.raises(gr.MeshError, match="-1"):
        gr.Mesh(v, [[0, -1, 2]])
    with pytest.raises(gr.InvalidInputError, match="integer"):
        gr.Mesh(v, [[0.0, 1.0, 2.0]])
    with pytest.raises(gr.InvalidInputError):
        gr.Mesh(v[:, :2], f)
    bad = v.copy()
    bad[1, 2] = np.nan
    with pytest.raises(gr.InvalidInputError, match="index 1"):
        gr.Mesh(bad, f)
    # rotations
    for r in [np.eye(3) * 2, np.diag([1.0, 1.0, -1.0]), np.full((3, 3), np.nan), np.eye(2)]:
        with pytest.raises(gr.InvalidInputError):
            gr.silhouette(m, r)
    # zero projected area: a flat square seen edge-on
    flat = gr.Mesh([[0, 0, 0], [1, 0, 0], [0, 0, 1], [1, 0, 1]], [[0, 1, 2], [1, 3, 2]])
    with pytest.raises(gr.MeshError, match="zero area"):
        gr.silhouette(flat, np.eye(3))
    s = gr.silhouette(m, np.eye(3))
    with pytest.raises(gr.InvalidInputError):
        s.depth_at([[np.nan, 0.0]])
    with pytest.raises(gr.InvalidInputError):
        s.depth_at(np.zeros((2, 3)))
    # files
    for p in [tmp_path / "missing.stl", tmp_path / "x.ply", tmp_path]:
        with pytest.raises(gr.FileReadError):
            gr.Mesh.load(p)
    junk = tmp_path / "junk.obj"
    junk.write_text("v 0 0 0\nf 1 2 3\n")
    with pytest.raises(gr.GraspError):
        gr.Mesh.load(junk)
    with pytest.raises(OSError):
        gr.Mesh.load(str(tmp_path / "none.obj"))


def test_binary_stl_round_trip(tmp_path):
    mesh = shapes.rock(1.0, 50, seed=1)
    tri = mesh.vertices[mesh.faces].astype(np.float32)
    data = b"\0" * 80 + struct.pack("<I", len(tri))
    for t in tri:
        data += struct.pack("<12f", 0, 0, 0, *t.ravel()) + b"\0\0"
    p = tmp_path / "rock.stl"
    p.write_bytes(data)
    m = gr.Mesh.load(p)
    assert len(m.faces) == len(mesh.faces) and m.is_closed
    r = rotations(1, seed=9)[0]
    assert abs(gr.silhouette(m, r).area - gr.silhouette(mesh, r).area) < 1e-5


def test_check_rotation_accepts_rotations_and_names_what_else_is_wrong():
    from graspar_rs.viewpoint import check_rotation as loop_check

    rng = np.random.default_rng(5)
    for _ in range(50):
        q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        r = q * np.sign(np.linalg.det(q))  # a proper rotation (oracle: numpy's QR and det)
        for check in (gr.check_rotation, loop_check):
            out = check(r)
            assert out.dtype == np.float64 and np.array_equal(out, r) and out is not r
        with pytest.raises(gr.InvalidInputError, match="determinant"):
            gr.check_rotation(-r)  # a reflection
        bent = r + 1e-4 * rng.normal(size=(3, 3))
        with pytest.raises(gr.InvalidInputError, match="orthonormal"):
            loop_check(bent)
        assert np.array_equal(gr.check_rotation(r + 1e-9), r + 1e-9)  # within 1e-6
    for bad in (np.eye(2), np.full((3, 3), np.nan), "x"):
        with pytest.raises(gr.InvalidInputError, match="rotation"):
            gr.check_rotation(bad)


def test_contacts_at_the_silhouettes_depths_are_the_silhouettes_contacts():
    mesh = shapes.rock(10.0, 300, seed=2)
    for k in range(6):
        r = Rotation.from_rotvec([0.3 * k, 0.5, -0.2 * k]).as_matrix()
        view = gr.silhouette(mesh, r)
        for grasp in gr.plan_2d(view.contour(), gr.Gripper(30.0, 0.5)).grasps[:3]:
            want = gr.contacts_3d(grasp, view)
            got = gr.contacts_at_depths(grasp, view.depth_at(grasp.contacts))
            for name in ("points", "normals", "directions", "center"):
                assert np.array_equal(getattr(got, name), getattr(want, name)), name
            assert got.delta == want.delta
            # the lift keeps the plane coordinates and puts the given depth under each
            lifted = gr.contacts_at_depths(grasp, [1.0, 2.0, 3.0])
            assert np.array_equal(lifted.points[:, :2], grasp.contacts) and lifted.points[:, 2].tolist() == [1.0, 2.0, 3.0]
    with pytest.raises(gr.InvalidInputError, match="3 rim depths"):
        gr.contacts_at_depths(grasp, [1.0, 2.0])
    with pytest.raises(gr.InvalidInputError, match="non-finite"):
        gr.contacts_at_depths(grasp, [1.0, np.nan, 2.0])
