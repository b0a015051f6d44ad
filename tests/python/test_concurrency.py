"""Many threads calling the API at once give bit-identical results to serial calls, and the
same input gives the same output run to run and serial versus batch (no global state)."""

import pickle
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import graspar_rs as gr

FINGERS = np.array([np.pi, np.pi / 3, -np.pi / 3])
UNLIMITED = gr.Gripper(1e9, 0.0)


def blob(seed, n=160):
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = np.ones_like(t)
    for k in range(2, 6):
        r += 0.25 * rng.uniform(0.2, 1.0) / (k - 1) * np.cos(k * t + rng.uniform(0, 2 * np.pi))
    return np.c_[r * np.cos(t), r * np.sin(t)]


def plan_key(plan):
    """Every float of a plan as raw bytes: equality is bit-for-bit."""
    parts = []
    for g in plan.grasps:
        parts += [g.center.tobytes(), np.float64(g.theta).tobytes(), np.float64(g.delta).tobytes()]
        parts += [g.contacts.tobytes(), g.params.tobytes(), g.normals.tobytes(), g.kind]
        parts += [np.float64(g.depth).tobytes(), np.array(g.basin).tobytes()]
    parts += [a.tobytes() for a in plan.landscape]
    return tuple(parts)


def contour_key(c):
    return (c.control_points.tobytes(), np.float64(c.fit_rms).tobytes())


def contacts_for(seed):
    rng = np.random.default_rng(seed)
    a = rng.uniform(0, 2 * np.pi) + FINGERS
    u = np.c_[np.cos(a), np.sin(a), np.zeros(3)]
    p = np.c_[u[:, :2], rng.uniform(-0.5, 0.5, 3)]
    b = a + np.pi + rng.uniform(-0.6, 0.6, 3)
    n = np.c_[np.cos(b), np.sin(b), np.zeros(3)]
    return gr.Contacts3D(p, n, -u, center=[0, 0], delta=1.0)


MESH = gr.shapes.noisy_sphere(1.0, 6, 0.25, seed=3)


def rotation(seed):
    rng = np.random.default_rng(seed)
    q, r = np.linalg.qr(rng.standard_normal((3, 3)))
    q = q * np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


def job(k):
    """One unit of mixed work; returns bit-level keys of every result."""
    kind = k % 5
    seed = k // 5
    if kind == 0:
        return ("from_points", contour_key(gr.Contour.from_points(blob(seed))))
    if kind == 1:
        return ("plan_2d", plan_key(gr.plan_2d(gr.Contour.from_points(blob(seed)), UNLIMITED)))
    if kind == 2:
        s = gr.silhouette(MESH, rotation(seed))
        return ("silhouette", s.outline.tobytes(), np.float64(s.area).tobytes())
    if kind == 3:
        st = gr.rotation_step(contacts_for(seed))
        return ("rotation_step", st.twist.tobytes(), np.float64(st.rate).tobytes(), st.status)
    contours = [gr.Contour.from_points(blob(seed + j)) for j in range(3)]
    return ("plan_2d_batch", tuple(plan_key(p) for p in gr.plan_2d_batch(contours, UNLIMITED, threads=2)))


JOBS = list(range(60))


def test_threads_give_the_serial_results_bit_for_bit():
    serial = [job(k) for k in JOBS]
    with ThreadPoolExecutor(max_workers=8) as ex:
        # every job submitted twice, interleaved, so the same inputs also race each other
        parallel = list(ex.map(job, JOBS + JOBS))
    assert parallel[: len(JOBS)] == serial
    assert parallel[len(JOBS):] == serial


def test_run_to_run_and_serial_versus_batch():
    contours = [gr.Contour.from_points(blob(s)) for s in range(10)]
    serial = [plan_key(gr.plan_2d(c, UNLIMITED)) for c in contours]
    again = [plan_key(gr.plan_2d(gr.Contour.from_points(blob(s)), UNLIMITED)) for s in range(10)]
    one = [plan_key(p) for p in gr.plan_2d_batch(contours, UNLIMITED, threads=1)]
    two = [plan_key(p) for p in gr.plan_2d_batch(contours, UNLIMITED, threads=2)]
    default = [plan_key(p) for p in gr.plan_2d_batch(contours, UNLIMITED)]
    assert serial == again == one == two == default


def test_batch_errors_in_place_are_deterministic():
    good = gr.Contour.from_points(blob(1))
    tiny = gr.Contour.from_points(blob(2) * 1e-3)
    res1 = gr.plan_2d_batch([good, tiny, good], gr.Gripper(0.5, 0.0, 0.1), errors="return", threads=1)
    res2 = gr.plan_2d_batch([good, tiny, good], gr.Gripper(0.5, 0.0, 0.1), errors="return", threads=2)
    assert [type(r).__name__ for r in res1] == [type(r).__name__ for r in res2]
    for a, b in zip(res1, res2):
        if isinstance(a, gr.Plan2D):
            assert plan_key(a) == plan_key(b)


def test_errors_under_threads_are_the_serial_errors():
    bad = [np.zeros((0, 2)), np.full((20, 2), np.nan), np.ones((50, 2)), blob(0)]

    def attempt(p):
        try:
            return contour_key(gr.Contour.from_points(p))
        except gr.GraspError as e:
            return (type(e).__name__, str(e))

    serial = [attempt(p) for p in bad]
    with ThreadPoolExecutor(max_workers=8) as ex:
        par = list(ex.map(attempt, bad * 10))
    assert par == serial * 10


def test_results_do_not_depend_on_earlier_calls():
    """A call after unrelated work (other contours, failures, other gripper) gives the
    result of a fresh process: nothing is cached between calls."""
    c = gr.Contour.from_points(blob(7))
    first = plan_key(gr.plan_2d(c, UNLIMITED))
    for s in range(5):
        gr.plan_2d(gr.Contour.from_points(blob(100 + s) * (s + 1)), gr.Gripper(3.0, 0.1, 0.05))
        try:
            gr.Contour.from_points(np.ones((30, 2)))
        except gr.ContourError:
            pass
    assert plan_key(gr.plan_2d(c, UNLIMITED)) == first
    assert pickle.dumps(first) == pickle.dumps(plan_key(gr.plan_2d(c, UNLIMITED)))


def test_rotation_step_does_not_depend_on_the_threads_solver_history():
    """rotation_step keeps one solver per thread (its factorisation pattern is reused): a
    fresh thread, with a new solver, must give the result of a thread whose solver has solved
    many other programmes, with other settings, bit for bit."""
    import threading

    target = contacts_for(11)
    for s in range(40):
        gr.rotation_step(contacts_for(100 + s))
        gr.rotation_step(contacts_for(200 + s), settings=gr.RotationSettings(equilibrate=True, max_iter=50))
    seasoned = gr.rotation_step(target)
    out = {}

    def fresh():
        st = gr.rotation_step(target)
        out["fresh"] = (st.twist.tobytes(), st.rate, st.status, st.iterations)

    t = threading.Thread(target=fresh)
    t.start()
    t.join()
    assert out["fresh"] == (seasoned.twist.tobytes(), seasoned.rate, seasoned.status, seasoned.iterations)
