"""The rotation programme from Python: graspar_rs.rotation_step against the same programme
built in cvxpy with the clarabel backend (and, when installed, clarabel's own Python API),
on the same random contacts. Prints the time per solve and the ratios, checks that the
optima agree, and writes the figures as JSON.

    python benches/compare_rotation.py [--cases 200] [--rounds 5] [--out rotation.json]

Needs the `bench` extra (cvxpy, clarabel). All timings are medians over rounds measured in
this process (CPU time per solve, wall time beside it), so the ratios hold on a loaded
machine even when the absolute times do not. `rows(quick)` gives the same figures as rows
of the table of benches/compare.py.
"""

import argparse
import json
import platform
import statistics
import sys
import time

import numpy as np

import graspar_rs as gr

try:
    from benchutil import row as table_row
except ImportError:  # run from another directory
    sys.path.insert(0, __import__("os").path.dirname(__file__))
    from benchutil import row as table_row

FINGERS = np.array([np.pi, np.pi / 3, -np.pi / 3])


def random_contacts(rng, count):
    out = []
    for _ in range(count):
        c = rng.uniform(-3, 3, 2)
        theta = rng.uniform(0, 2 * np.pi)
        delta = rng.uniform(0.3, 2.0)
        a = theta + FINGERS
        u = np.c_[np.cos(a), np.sin(a), np.zeros(3)]
        p = np.c_[c + delta * u[:, :2], rng.uniform(-1, 1, 3) * delta]
        b = a + np.pi + rng.uniform(-1.0, 1.0, 3)
        n = np.c_[np.cos(b), np.sin(b), np.zeros(3)]
        out.append(gr.Contacts3D(p, n, -u, center=c, delta=delta))
    return out


def contact_rows(c):
    """Z and Ẑ about the grasp centre at the contacts' mean depth (graspar_rs's default)."""
    o = np.r_[c.center, c.points[:, 2].mean()]
    z = np.c_[c.normals, np.cross(c.points - o, c.normals)]
    zh = np.c_[c.directions, np.cross(c.points - o, c.directions)]
    return z, zh, np.r_[1.0, 1.0, 1.0, c.delta, c.delta, c.delta]


def time_per_call(fn, items, rounds):
    """Median over rounds of the CPU and wall time per call, each round one call per item."""
    cpu, wall = [], []
    for _ in range(rounds):
        c, t = time.process_time(), time.perf_counter()
        for it in items:
            fn(it)
        cpu.append((time.process_time() - c) / len(items))
        wall.append((time.perf_counter() - t) / len(items))
    return {"cpu_s": statistics.median(cpu), "wall_s": statistics.median(wall)}


def run(cases=200, rounds=5):
    """Every figure of the comparison: a dict of results and the largest disagreement of the
    optimal rates."""
    import cvxpy as cp

    rng = np.random.default_rng(0)
    contacts = random_contacts(rng, cases)
    data = [contact_rows(c) for c in contacts]

    ours = {id(c): gr.rotation_step(c).rate for c in contacts}

    # cvxpy, the programme as written: maximise ẑ₁u, Qu = 0, Zu ≥ 0, ẑ₁u ≥ 0, ‖A_ω u‖ ≤ 1
    def cvxpy_build_and_solve(d):
        z, zh, a = d
        u = cp.Variable(6)
        s = zh[0] @ u
        cons = [(zh[0] - zh[1]) @ u == 0, (zh[1] - zh[2]) @ u == 0, z @ u >= 0, s >= 0, cp.norm(cp.multiply(a, u)) <= 1]
        prob = cp.Problem(cp.Maximize(s), cons)
        prob.solve(solver=cp.CLARABEL)
        return prob.value

    # cvxpy with parameters: compiled once (DPP), then values swapped in
    zp, zhp, ap_ = cp.Parameter((3, 6)), cp.Parameter((3, 6)), cp.Parameter(6, nonneg=True)
    u = cp.Variable(6)
    s = zhp[0] @ u
    prob = cp.Problem(
        cp.Maximize(s),
        [(zhp[0] - zhp[1]) @ u == 0, (zhp[1] - zhp[2]) @ u == 0, zp @ u >= 0, s >= 0, cp.norm(cp.multiply(ap_, u)) <= 1],
    )

    def cvxpy_parametric(d):
        zp.value, zhp.value, ap_.value = d
        prob.solve(solver=cp.CLARABEL)
        return prob.value

    # agreement
    worst = 0.0
    for c, d in zip(contacts, data):
        v = cvxpy_build_and_solve(d)
        worst = max(worst, abs(max(v, 0.0) - ours[id(c)]))
        w = cvxpy_parametric(d)
        worst = max(worst, abs(max(w, 0.0) - ours[id(c)]))

    results = {
        "cases": cases,
        "rounds": rounds,
        "python": sys.version.split()[0],
        "machine": platform.machine(),
        "cvxpy": cp.__version__,
        "max_rate_difference": worst,
    }
    t_ours = time_per_call(gr.rotation_step, contacts, rounds)
    t_grad = time_per_call(gr.delta_gradient, contacts, rounds)
    t_build = time_per_call(cvxpy_build_and_solve, data, max(1, rounds // 2))
    t_param = time_per_call(cvxpy_parametric, data, rounds)
    results.update(
        {
            "graspar_rs.rotation_step_us": t_ours["cpu_s"] * 1e6,
            "graspar_rs.delta_gradient_us": t_grad["cpu_s"] * 1e6,
            "cvxpy_build_and_solve_us": t_build["cpu_s"] * 1e6,
            "cvxpy_parametric_us": t_param["cpu_s"] * 1e6,
            "ratio_cvxpy_build_over_ours": t_build["cpu_s"] / t_ours["cpu_s"],
            "ratio_cvxpy_parametric_over_ours": t_param["cpu_s"] / t_ours["cpu_s"],
        }
    )
    timings = {"ours": t_ours, "gradient": t_grad, "cvxpy_build": t_build, "cvxpy_parametric": t_param}

    try:
        import clarabel
        from scipy import sparse
    except ImportError:
        clarabel = None
    if clarabel is not None:
        # clarabel's Python API on the six-variable programme in the scaled twist x = A_ω u:
        # the same solver without cvxpy's modelling layer
        def clarabel_direct(d):
            z, zh, a = d
            zs, zhs = z / a, zh / a
            mean = zhs.mean(axis=0)
            amat = np.vstack([zhs[0] - zhs[1], zhs[1] - zhs[2], -zs, -mean, np.zeros(6), -np.eye(6)])
            b = np.r_[np.zeros(6), 1.0, np.zeros(6)]
            cones = [clarabel.ZeroConeT(2), clarabel.NonnegativeConeT(4), clarabel.SecondOrderConeT(7)]
            st = clarabel.DefaultSettings()
            st.verbose = False
            solver = clarabel.DefaultSolver(sparse.csc_matrix((6, 6)), -mean, sparse.csc_matrix(amat), b, cones, st)
            sol = solver.solve()
            return -sol.obj_val

        for c, d in zip(contacts, data):
            worst = max(worst, abs(max(clarabel_direct(d), 0.0) - ours[id(c)]))
        t_cl = time_per_call(clarabel_direct, data, rounds)
        timings["clarabel_python"] = t_cl
        results.update(
            {
                "clarabel_python_us": t_cl["cpu_s"] * 1e6,
                "ratio_clarabel_python_over_ours": t_cl["cpu_s"] / t_ours["cpu_s"],
                "max_rate_difference": worst,
            }
        )
    return results, worst, timings


def rows(quick=False):
    """The comparison as rows of the table of benches/compare.py."""
    cases, rounds = (40, 3) if quick else (200, 5)
    results, worst, t = run(cases, rounds)
    case = f"{cases} random grasps"
    metric = "max |s* - s* of graspar_rs| over the cases and peers"
    out = [
        table_row("rotation_step", case, "cvxpy + clarabel, built per call", t["ours"], t["cvxpy_build"], metric, "reference", worst),
        table_row("rotation_step", case, "cvxpy + clarabel, compiled once (DPP)", t["ours"], t["cvxpy_parametric"], metric, "reference", worst),
    ]
    if "clarabel_python" in t:
        out.append(table_row("rotation_step", case, "clarabel Python API, same 6-var SOCP", t["ours"], t["clarabel_python"], metric, "reference", worst))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=200)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--out", default="compare_rotation.json")
    args = ap.parse_args()
    results, worst, _ = run(args.cases, args.rounds)

    for k, v in results.items():
        print(f"{k:40s} {v:.4g}" if isinstance(v, float) else f"{k:40s} {v}")
    with open(args.out, "w") as f:
        json.dump(results, f, indent=2)
    print(f"written to {args.out}")
    if worst > 1e-5:
        print(f"optima disagree by {worst:.3e}", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
