"""Saving and restoring: every result type through ``to_dict`` / JSON / ``from_dict`` and
through pickle equals the original, bit for bit; restored objects answer as the originals
do; results cross a ``multiprocessing`` pool; bad dicts raise a GraspError or ValueError
that names the key, never anything else.

The oracle for "equal" is not ``==`` (which compares the dicts): it is every public
attribute read back as raw bytes (``attrs``), and the answers of the library's own
functions on the restored objects."""

import copy
import json
import multiprocessing
import pickle

import numpy as np
import pytest

import graspar_rs as gr
from graspar_rs.viewpoint import (
    Certificate,
    FailedView,
    LoopResult,
    MeshViewSource,
    View,
    ViewpointLoop,
    rotation_about,
)

PROPERTIES = {
    "Contour": ["control_points", "length", "area", "fit_rms", "smoothing", "area_centroid", "size"],
    "Gripper": ["open_radius", "closed_radius", "finger_radius"],
    "Grasp2D": ["center", "theta", "delta", "contacts", "fingers", "params", "normals", "kind", "escape",
                "concurrency", "basin", "depth", "within_limits", "branch", "theta_range", "orientation_free",
                "holds_centroid", "quality"],
    "Contacts3D": ["points", "normals", "directions", "center", "delta"],
    "CameraModel": ["fx", "fy", "cx", "cy"],
    "RotationSettings": ["max_iter", "time_limit", "tol_feas", "tol_gap_abs", "tol_gap_rel", "tol_infeas_abs",
                         "tol_infeas_rel", "equilibrate", "iterative_refinement", "stationary_rate"],
    "RotationStep": ["rate", "twist", "axis", "status", "solver_status", "iterations", "weight_length", "origin",
                     "speeds", "normal_speeds"],
    "Mesh": ["vertices", "faces", "input_faces", "degenerate_faces", "duplicate_faces", "merged_vertices",
             "boundary_edges", "non_manifold_edges", "is_closed", "size", "volume"],
    "Silhouette": ["outline", "area", "pieces", "rotation", "candidate_edges"],
}


def raw(v):
    """A value as bytes and kinds: NaN equals NaN, 0.0 differs from -0.0."""
    if isinstance(v, (bool, str, int, type(None))):
        return (type(v).__name__, v)
    if isinstance(v, float):
        return ("float", np.float64(v).tobytes())
    if isinstance(v, np.ndarray):
        return ("array", v.dtype.str, v.shape, v.tobytes())
    if isinstance(v, (tuple, list)):
        return ("seq", tuple(raw(x) for x in v))
    raise TypeError(type(v))


def attrs(obj):
    name = type(obj).__name__
    if name != "Plan2D":
        return {p: raw(getattr(obj, p)) for p in PROPERTIES[name]}
    return {"grasps": [attrs(g) for g in obj.grasps], "landscape": raw(obj.landscape),
               "branches": obj.branches, "delta_tolerance": raw(obj.delta_tolerance), "best": obj.best is not None}


def radius(seed):
    """A random lump's radius over the polar angle: 1 plus five decaying harmonics."""
    rng = np.random.default_rng(seed)
    terms = [(k, 0.3 * rng.uniform(0.2, 1.0) / (k - 1), rng.uniform(0, 2 * np.pi)) for k in range(2, 7)]
    return lambda t: 1.0 + sum(a * np.cos(k * t + ph) for k, a, ph in terms)


def blob(seed, n=160):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = radius(seed)(t)
    return np.c_[r * np.cos(t), r * np.sin(t)]


def camera_mask(seed):
    """A lump rasterised at camera size (10-60 px across)."""
    size = int(np.random.default_rng(1000 + seed).integers(10, 61))
    half = size // 2 + 8
    yy, xx = np.mgrid[-half : half + 1, -half : half + 1] + 0.37
    r = radius(seed)(np.arctan2(yy, xx))
    return np.hypot(yy, xx) <= 0.5 * size / 1.6 * r


def round_trips(obj):
    """The object through JSON (strict: no NaN literals) and through pickle at every protocol."""
    cls = type(obj)
    text = json.dumps(obj.to_dict(), allow_nan=False)
    yield cls.from_dict(json.loads(text))
    for protocol in range(pickle.HIGHEST_PROTOCOL + 1):
        yield pickle.loads(pickle.dumps(obj, protocol=protocol))
    yield copy.deepcopy(obj)


def check_same(obj):
    want = attrs(obj)
    for back in round_trips(obj):
        assert type(back) is type(obj)
        assert attrs(back) == want
        assert back == obj and not (back != obj)
        assert hash(back) == hash(obj)
        assert back.to_dict() == obj.to_dict()


@pytest.fixture(scope="module")
def ellipsoid_view():
    mesh = gr.shapes.ellipsoid(3.0, 2.0, 1.5)
    view = gr.silhouette(mesh, rotation_about([1.0, 1.0, 0.0], 0.4))
    plan = gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5))
    return mesh, view, plan, gr.contacts_3d(plan.best, view)


def test_every_type_round_trips_exactly(ellipsoid_view):
    mesh, view, plan, contacts = ellipsoid_view
    objects = [mesh, view, plan, plan.best, contacts, view.contour(), gr.Gripper(4.0, 0.5, 0.25),
               gr.CameraModel(600.0, 610.0, 320.5, 240.25), gr.RotationSettings(max_iter=50, equilibrate=True),
               gr.rotation_step(contacts)]
    for obj in objects:
        check_same(obj)


def test_non_finite_values_survive_strict_json():
    # algorithm1's grasps have no basin (NaN); a failed rotation step has a NaN twist; the
    # default time limit is infinite
    c = gr.Contour.from_points(blob(3))
    g = gr.algorithm1(c, gr.Gripper(3.0, 0.2))
    assert np.isnan(g.depth)
    check_same(g)
    settings = gr.RotationSettings()
    assert settings.time_limit == float("inf")
    check_same(settings)
    assert settings.to_dict()["time_limit"] == "inf"


def test_a_failed_rotation_step_round_trips():
    pts = np.array([[1.0, 0.0, 0.0], [-0.5, 0.8660254, 0.0], [-0.5, -0.8660254, 0.0]])
    normals = -pts
    contacts = gr.Contacts3D(pts, normals, normals)
    step = gr.rotation_step(contacts, settings=gr.RotationSettings(max_iter=1))
    check_same(step)


def test_plans_of_camera_outlines_and_fixtures_round_trip_and_replan_identically():
    gripper = gr.Gripper(45.0, 2.0)
    checked = 0
    for seed in range(40):
        mask = camera_mask(seed)
        contour = gr.Contour.from_mask(mask, pixel_size=0.5)
        back = gr.Contour.from_dict(json.loads(json.dumps(contour.to_dict())))
        assert attrs(back) == attrs(contour)
        plan = gr.plan_2d(contour, gripper)
        check_same(plan)
        # the restored contour plans bit for bit as the original
        assert attrs(gr.plan_2d(back, gripper)) == attrs(plan)
        checked += 1
    assert checked == 40


def test_fixture_masks_round_trip():
    from pathlib import Path

    data = np.load(Path(__file__).resolve().parents[1] / "fixtures" / "stone_masks_no_bowl.npz")
    for key in data.files:
        contour = gr.Contour.from_mask(data[key], pixel_size=0.5)
        check_same(contour)
        check_same(gr.plan_2d(contour, gr.Gripper(45.0, 2.0)))


def test_restored_mesh_and_silhouette_answer_as_the_originals(ellipsoid_view):
    mesh, view, plan, contacts = ellipsoid_view
    rock = gr.shapes.rock(1.0, 200, seed=4)
    for m in (mesh, rock):
        back = gr.Mesh.from_dict(json.loads(json.dumps(m.to_dict())))
        r = rotation_about([0.3, 1.0, 0.2], 0.7)
        a, b = gr.silhouette(m, r), gr.silhouette(back, r)
        assert attrs(a) == attrs(b)
        assert np.array_equal(m.distance(np.eye(3)), back.distance(np.eye(3)))
    back_view = gr.Silhouette.from_dict(json.loads(json.dumps(view.to_dict())))
    probe = view.outline[::7] * 0.999
    assert np.array_equal(view.depth_at(probe), back_view.depth_at(probe))
    assert np.array_equal(view.rim_points(probe), back_view.rim_points(probe))
    assert attrs(gr.contacts_3d(plan.best, back_view)) == attrs(contacts)


def test_a_mesh_that_dropped_triangles_keeps_its_report():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [2, 0, 0]], float)
    f = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 1], [1, 3, 2], [0, 1, 2], [0, 1, 4]])
    mesh = gr.Mesh(v, f)
    assert (mesh.input_faces, mesh.duplicate_faces, mesh.degenerate_faces) == (6, 1, 1)
    check_same(mesh)


def test_loop_results_round_trip_and_cross_a_process_pool():
    source = MeshViewSource(gr.shapes.mineral_cone(1.0, 2.0, 0.2, 48))
    result = ViewpointLoop(source, gr.Gripper(3.0, 0.05), strategy="adaptive").run(
        rotation_about([1.0, 0.0, 0.0], np.radians(60)))
    assert result.certified
    back = LoopResult.from_dict(json.loads(json.dumps(result.to_dict(), allow_nan=False)))
    assert back == result and back.certified and back.reason == result.reason
    k = result.views.index(result.answer)
    assert back.answer is back.views[k]
    for v, w in zip(result.views, back.views):
        assert attrs(v.plan) == attrs(w.plan) and attrs(v.contour) == attrs(w.contour)
        assert (v.grasp is None) == (w.grasp is None)
        if w.grasp is not None:
            assert any(w.grasp is g for g in w.plan.grasps)
        assert np.array_equal(v.pose, w.pose) and w.observation is None
    pickled = pickle.loads(pickle.dumps(result))
    assert pickled == result and pickled.views[0].observation is None
    assert result.views[0].observation is not None  # pickling did not touch the original
    f = FailedView(2, np.eye(3), "step", "ImageError: no object", 3)
    assert FailedView.from_dict(json.loads(json.dumps(f.to_dict()))) == f
    c = Certificate(False, "cutting-planes", 0.1, 5e-3, 1.0, float("-inf"), float("nan"), 0.0, (1, 2), "too few")
    assert Certificate.from_dict(json.loads(json.dumps(c.to_dict(), allow_nan=False))) == c


def plan_in_worker(seed):
    contour = gr.Contour.from_points(blob(seed))
    return contour, gr.plan_2d(contour, gr.Gripper(3.0, 0.2))


def loop_in_worker(args):
    mesh, gripper, angle = args
    return ViewpointLoop(MeshViewSource(mesh), gripper).run(rotation_about([1.0, 0.5, 0.0], angle))


def test_results_cross_a_multiprocessing_pool():
    ctx = multiprocessing.get_context("spawn")  # a fresh interpreter: nothing shared but the pickles
    mesh, gripper = gr.shapes.ellipsoid(3.0, 2.0, 1.5), gr.Gripper(4.0, 0.5)
    with ctx.Pool(2) as pool:
        planned = pool.map(plan_in_worker, range(6))
        runs = pool.map(loop_in_worker, [(mesh, gripper, a) for a in (0.3, 0.5)])
    for seed, (contour, plan) in enumerate(planned):
        here_contour, here_plan = plan_in_worker(seed)
        assert attrs(contour) == attrs(here_contour)
        assert attrs(plan) == attrs(here_plan)
    for angle, run in zip((0.3, 0.5), runs):
        here = loop_in_worker((mesh, gripper, angle))
        assert run == here and run.reason == here.reason and run.moves == here.moves


# -- bad dicts ---------------------------------------------------------------------------------


def test_bad_dicts_name_what_is_wrong(ellipsoid_view):
    mesh, view, plan, contacts = ellipsoid_view
    d = view.contour().to_dict()
    with pytest.raises(gr.InvalidInputError, match="Contour.from_dict: expected a dict"):
        gr.Contour.from_dict([1, 2])
    with pytest.raises(gr.InvalidInputError, match='"type" is "Gripper", not "Contour"'):
        gr.Contour.from_dict({**d, "type": "Gripper"})
    with pytest.raises(gr.InvalidInputError, match='"version" 2 is not a layout'):
        gr.Contour.from_dict({**d, "version": 2})
    with pytest.raises(gr.InvalidInputError, match='"fit_rms" is missing'):
        gr.Contour.from_dict({k: v for k, v in d.items() if k != "fit_rms"})
    with pytest.raises(gr.InvalidInputError, match='"smoothing" must be a number, got the string'):
        gr.Contour.from_dict({**d, "smoothing": "x"})
    with pytest.raises(gr.InvalidInputError, match="fit_rms"):
        gr.Contour.from_dict({**d, "fit_rms": -1.0})
    with pytest.raises(gr.ContourError, match="Contour.from_dict"):
        bow = [[0, 0], [2, 2], [2, 0], [0, 2], [1, 3], [3, 1], [3, 3], [1, 1]]
        gr.Contour.from_dict({**d, "control_points": bow})
    g = plan.best.to_dict()
    with pytest.raises(gr.InvalidInputError, match="'feasible' or 'trap'"):
        gr.Grasp2D.from_dict({**g, "kind": "maybe"})
    with pytest.raises(gr.InvalidInputError, match='"contacts" must hold 3 rows'):
        gr.Grasp2D.from_dict({**g, "contacts": g["contacts"][:2]})
    with pytest.raises(gr.InvalidInputError, match='"escape" must be True or False'):
        gr.Grasp2D.from_dict({**g, "escape": 1})
    p = plan.to_dict()
    p["landscape"] = {**p["landscape"], "delta": p["landscape"]["delta"][:-1]}
    with pytest.raises(gr.InvalidInputError, match="one length"):
        gr.Plan2D.from_dict(p)
    m = mesh.to_dict()
    with pytest.raises(gr.MeshError, match="input_faces"):
        gr.Mesh.from_dict({**m, "input_faces": 3})
    with pytest.raises(gr.InvalidInputError, match="not a vertex index"):
        gr.Mesh.from_dict({**m, "faces": [[-1, 0, 1]] + m["faces"][1:]})
    s = view.to_dict()
    with pytest.raises(gr.InvalidInputError, match='parameter sources: .* is not one of the .* rim edges'):
        gr.Silhouette.from_dict({**s, "sources": [len(s["rim"])] + s["sources"][1:]})
    with pytest.raises(gr.InvalidInputError, match='parameter offsets'):
        gr.Silhouette.from_dict({**s, "offsets": s["offsets"][:-1]})
    c = contacts.to_dict()
    with pytest.raises(gr.ContactError, match="unit vector"):
        gr.Contacts3D.from_dict({**c, "normals": [[2 * x for x in n] for n in c["normals"]]})
    st = gr.rotation_step(contacts).to_dict()
    with pytest.raises(gr.InvalidInputError, match="clarabel status"):
        gr.RotationStep.from_dict({**st, "solver_status": "Great"})
    with pytest.raises(ValueError, match="View.from_dict"):
        View.from_dict({"type": "View", "version": 1})
    with pytest.raises(ValueError, match="LoopResult.from_dict"):
        LoopResult.from_dict({"type": "View", "version": 1})


JUNK = [None, True, -1, 2**70, 1e308, float("nan"), "inf", "x", [], [1.0], [[1.0, 2.0]], {}, {"type": "Contour"}]


@pytest.mark.parametrize("name", sorted(PROPERTIES) + ["Plan2D", "ImageObject", "Rejected", "Frame", "FramePlan"])
def test_mutated_dicts_raise_only_library_errors(name, ellipsoid_view):
    mesh, view, plan, contacts = ellipsoid_view
    samples = {"Contour": view.contour(), "Gripper": gr.Gripper(4.0, 0.5), "Grasp2D": plan.best, "Plan2D": plan,
               "Contacts3D": contacts, "CameraModel": gr.CameraModel(600.0, 600.0, 320.0, 240.0),
               "RotationSettings": gr.RotationSettings(), "RotationStep": gr.rotation_step(contacts),
               "Mesh": gr.shapes.icosphere(1.0, 1), "Silhouette": gr.silhouette(gr.shapes.icosphere(1.0, 1), np.eye(3))}
    mask = np.zeros((40, 60), bool)
    mask[0:8, 20:30] = True
    mask[12:32, 15:45] = True
    frame = gr.objects_from_mask(mask)
    samples.update(ImageObject=frame[0], Rejected=frame.rejected[0], Frame=frame,
                   FramePlan=frame.plan(gr.Gripper(40.0, 2.0, 1.0)))
    obj = samples[name]
    cls = type(obj)
    d = obj.to_dict()
    rng = np.random.default_rng(len(name))
    for key in list(d):
        for junk in JUNK:
            bad = {**d, key: junk}
            try:
                cls.from_dict(bad)
            except (gr.GraspError, ValueError):
                pass
        try:
            cls.from_dict({k: v for k, v in d.items() if k != key})
        except gr.GraspError as e:
            assert key in str(e)
    # random nested edits of list entries
    for _ in range(30):
        bad = json.loads(json.dumps(d))
        key = rng.choice([k for k, v in bad.items() if isinstance(v, list) and v] or list(bad))
        if isinstance(bad[key], list) and bad[key]:
            i = int(rng.integers(len(bad[key])))
            bad[key][i] = JUNK[int(rng.integers(len(JUNK)))]
        try:
            cls.from_dict(bad)
        except (gr.GraspError, ValueError):
            pass


def test_errors_derive_from_exception():
    with pytest.raises(Exception) as info:
        gr.Mesh.from_dict("mesh")
    assert isinstance(info.value, gr.GraspError) and isinstance(info.value, ValueError)


def test_equal_objects_hash_alike_and_work_as_keys():
    a, b = gr.Gripper(3.0, 0.5), gr.Gripper.from_dict(gr.Gripper(3.0, 0.5).to_dict())
    assert a == b and hash(a) == hash(b) and len({a, b}) == 1
    assert gr.Gripper(3.0, 0.5) != gr.Gripper(3.0, 0.6)
    assert gr.Gripper(3.0, 0.5) != "Gripper"
    assert gr.CameraModel(1.0, 1.0, 0.0, 0.0) == gr.CameraModel(1.0, 1.0, -0.0, 0.0)
    assert hash(gr.CameraModel(1.0, 1.0, 0.0, 0.0)) == hash(gr.CameraModel(1.0, 1.0, -0.0, 0.0))


def test_saved_plans_follow_the_versioned_schema():
    jsonschema = pytest.importorskip("jsonschema")
    from pathlib import Path

    schema = json.loads((Path(__file__).resolve().parents[2] / "docs" / "schema" / "saved-v1.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    gripper = gr.Gripper(45.0, 2.0, 0.5)
    validator.validate(json.loads(json.dumps(gripper.to_dict())))
    for seed in range(12):
        contour = gr.Contour.from_mask(camera_mask(seed), pixel_size=0.5)
        plan = gr.plan_2d(contour, gripper)
        for obj in (contour, plan, *plan.grasps):
            validator.validate(json.loads(json.dumps(obj.to_dict(), allow_nan=False)))
    validator.validate(json.loads(json.dumps(gr.algorithm1(contour, gripper).to_dict(), allow_nan=False)))
    # and rejects what it should: a missing field, a θ past 2π/3, an unknown kind, an extra key
    good = json.loads(json.dumps(plan.to_dict()))
    bad = [json.loads(json.dumps(good)) for _ in range(4)]
    del bad[0]["grasps"][0]["delta"]
    bad[1]["grasps"][0]["theta"] = 2.1
    bad[2]["grasps"][0]["kind"] = "maybe"
    bad[3]["extra"] = 1
    for b in bad:
        assert not validator.is_valid(b)


def frame_attrs(frame):
    objs = [(o.pixel_area, raw(o.area), o.split, o.label, o.bbox, o.touches_border, raw(o.boundary), o.error,
             None if o.contour is None else attrs(o.contour)) for o in frame.objects]
    rej = [(r.reason, r.message, r.pixel_area, raw(r.area), r.bbox, r.label) for r in frame.rejected]
    return objs, rej


def test_frames_of_a_real_photograph_round_trip_and_plan_alike():
    data = pytest.importorskip("skimage.data")
    frame = gr.objects_from_image(data.coins(), pixel_size=0.25)
    assert len(frame) >= 20 and len(frame.rejected) > 0
    gripper = gr.Gripper(15.0, 0.5, 0.25)
    for back in round_trips(frame):
        assert frame_attrs(back) == frame_attrs(frame)
        assert (back.threshold, back.bright_object, back.shape) == (frame.threshold, frame.bright_object, frame.shape)
        assert back == frame and hash(back) == hash(frame)
    result = frame.plan(gripper)
    back = gr.Frame.from_dict(json.loads(json.dumps(frame.to_dict(), allow_nan=False)))
    again = back.plan(gripper)
    assert again.errors == result.errors
    assert [None if p is None else attrs(p) for p in again.plans] == [None if p is None else attrs(p) for p in result.plans]
    for restored in round_trips(result):
        assert restored.errors == result.errors
        assert [None if p is None else attrs(p) for p in restored.plans] == [None if p is None else attrs(p) for p in result.plans]
        assert frame_attrs(restored) == frame_attrs(result)
    for obj in frame.rejected[:3] + frame.objects[:3]:
        for b in round_trips(obj):
            assert b == obj and b.to_dict() == obj.to_dict()


def test_an_object_whose_fit_failed_keeps_its_error_and_category():
    # a lone pixel: too few outline points for a contour; and a disc beside it
    mask = np.zeros((40, 40), bool)
    mask[5, 5] = True
    yy, xx = np.mgrid[0:40, 0:40]
    mask |= np.hypot(yy - 22, xx - 22) < 10
    frame = gr.objects_from_mask(mask, min_area=1)
    assert [o.error is None for o in frame.objects] == [True, False]
    assert "at least 8 distinct points" in frame.objects[1].error
    for back in round_trips(frame):
        assert [o.error for o in back.objects] == [o.error for o in frame.objects]
        assert back.objects[1].contour is None
    bad = frame.objects[1].to_dict()
    bad["error"] = {**bad["error"], "category": "mood"}
    with pytest.raises(gr.InvalidInputError, match="not an error category"):
        gr.ImageObject.from_dict(bad)
    both = {**frame.objects[0].to_dict(), "error": frame.objects[1].to_dict()["error"]}
    with pytest.raises(gr.InvalidInputError, match="not both"):
        gr.ImageObject.from_dict(both)
    result = frame.plan(gr.Gripper(30.0, 0.5))
    again = gr.Frame.from_dict(frame.to_dict()).plan(gr.Gripper(30.0, 0.5))
    assert again.errors == result.errors


def frame_in_worker(seed):
    rng = np.random.default_rng(seed)
    image = np.full((120, 160), 40, np.uint8)
    yy, xx = np.mgrid[0:120, 0:160]
    for cy, cx in ((35, 40), (80, 110), (40, 120)):
        image[np.hypot(yy - cy - rng.uniform(-3, 3), (xx - cx) / rng.uniform(0.7, 1.3)) < rng.uniform(10, 18)] = 200
    frame = gr.objects_from_image(image, pixel_size=0.5)
    return frame, frame.plan(gr.Gripper(20.0, 0.5, 0.5))


def test_frames_and_their_plans_cross_a_multiprocessing_pool():
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        got = pool.map(frame_in_worker, range(4))
    for seed, (frame, result) in enumerate(got):
        here_frame, here_result = frame_in_worker(seed)
        assert frame_attrs(frame) == frame_attrs(here_frame)
        assert [attrs(p) for p in result.plans] == [attrs(p) for p in here_result.plans]
