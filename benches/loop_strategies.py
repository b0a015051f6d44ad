"""The viewpoint loop's two strategies side by side on real-like meshes from random starts:
camera moves, stop reasons and the answer's δ of the fixed 9° schedule (the paper's) and of
the adaptive rule; every certified bottom checked by an independent tracking of its bowl.

    python benches/loop_strategies.py [--starts 3] [--seed 1] [--out benches/out/loop_strategies.json]
    python benches/loop_strategies.py --paper        # the paper's runs against a brute-force bottom
    python benches/loop_strategies.py --physics 8    # MuJoCo squeezes on convex shapes, 8 starts each
    python benches/loop_strategies.py --physics 3 --camera 128   # the same through a 128² RGB-D camera

Objects: ``graspar_rs.simulation.real_like_meshes()`` (7 smooth pebbles, 7 faceted rocks, 7
non-convex lumps, each scaled to a 20 mm bounding radius), the paper's gripper (60 mm open,
2 mm closed, 1.5 mm fingers), starts drawn uniformly from SO(3).
"""

import argparse
import collections
import json
import math
import os
import statistics
import sys

import numpy as np

import graspar_rs as gr
from graspar_rs.simulation import paper_gripper, random_rotations, real_like_meshes
from graspar_rs.viewpoint import MeshViewSource, RgbdViewSource, ViewpointLoop

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "python"))
from oracles import neighbour_drop  # noqa: E402  (the tests' independent bowl tracking)


def quartiles(xs):
    xs = sorted(xs)
    if not xs:
        return "-"
    q = np.percentile(xs, [0, 25, 50, 75, 100])
    return "min {:.0f}, quartiles {:.1f} / {:.1f} / {:.1f}, max {:.0f}, mean {:.1f}".format(*q, float(np.mean(xs)))


def histogram(xs, width=30):
    c = collections.Counter(xs)
    return " ".join(f"{k}:{c[k]}" for k in range(min(xs), max(xs) + 1) if c[k])


def compare(starts, seed, out):
    gripper = paper_gripper()
    rows = []
    print(f"{'object':11s} {'start':>5s}  {'fixed':>22s}  {'adaptive':>26s}  neighbours")
    for k, (name, mesh) in enumerate(real_like_meshes()):
        for j, r0 in enumerate(random_rotations(starts, seed=seed * 1000 + k)):
            row = {"object": name, "start": j}
            for strategy in ("fixed", "adaptive"):
                res = ViewpointLoop(MeshViewSource(mesh), gripper, strategy=strategy).run(r0)
                a = res.answer
                back = bool(res.views) and res.views[-1].role == "return"
                row[strategy] = {
                    "moves": res.moves,
                    # the moves made when the strategy stopped, before any move back to the answer
                    "moves_to_stop": res.moves - (1 if back else 0),
                    "reason": res.reason,
                    "certified": res.certified,
                    "delta": None if a is None else a.delta,
                    "failures": len(res.failures),
                }
                if res.certified:
                    ratio, _ = neighbour_drop(mesh, gripper, a.rotation, a.grasp)
                    row[strategy]["neighbour_ratio"] = ratio
            rows.append(row)
            f, a = row["fixed"], row["adaptive"]
            fd = "-" if f["delta"] is None else f"{f['delta']:.3f}"
            ad = "-" if a["delta"] is None else f"{a['delta']:.3f}"
            nb = f"{(a['neighbour_ratio'] - 1) * 100:+.2f} %" if "neighbour_ratio" in a else ""
            print(f"{name:11s} {j:5d}  {f['reason']:>10s} {f['moves']:2d} {fd:>8s}  {a['reason']:>12s} {a['moves']:2d} {ad:>9s}  {nb}")
    fm = [r["fixed"]["moves"] for r in rows]
    am = [r["adaptive"]["moves"] for r in rows]
    cert = [r for r in rows if r["adaptive"]["certified"]]
    acm = [r["adaptive"]["moves"] for r in cert]
    acs = [r["adaptive"]["moves_to_stop"] for r in cert]
    both = [r for r in rows if r["fixed"]["delta"] and r["adaptive"]["delta"]]
    lower = sum(r["adaptive"]["delta"] <= r["fixed"]["delta"] * (1 + 1e-9) for r in both)
    near = sum(r["adaptive"]["delta"] <= r["fixed"]["delta"] * (1 + 5e-3) for r in both)
    fewer = sum(r["adaptive"]["moves"] <= r["fixed"]["moves"] for r in rows)
    ratios = [r["adaptive"]["neighbour_ratio"] for r in cert]
    bad = sum(x < 1 - 5e-3 for x in ratios)
    reasons = {s: dict(collections.Counter(r[s]["reason"] for r in rows)) for s in ("fixed", "adaptive")}
    print(f"\n{len(rows)} paired runs ({len(real_like_meshes())} meshes x {starts} starts)")
    print(f"stop reasons: fixed {reasons['fixed']}; adaptive {reasons['adaptive']}")
    print(f"fixed moves to its stop:                       {quartiles(fm)}")
    print(f"adaptive moves (all runs):                     {quartiles(am)}")
    print(f"adaptive moves to a certified bottom, back at it: {quartiles(acm)}")
    print(f"  the same without the move back to the answer: {quartiles(acs)}")
    print(f"  fixed histogram    {histogram(fm)}")
    print(f"  adaptive histogram {histogram(am)}")
    for cls in ("pebble", "faceted", "lump"):
        sel = [r for r in rows if r["object"].startswith(cls)]
        sc = [r["adaptive"]["moves"] for r in sel if r["adaptive"]["certified"]]
        print(f"  {cls:8s} median moves fixed {statistics.median(r['fixed']['moves'] for r in sel):.1f}, "
              f"adaptive {statistics.median(r['adaptive']['moves'] for r in sel):.1f} "
              f"(certified {len(sc)}/{len(sel)}, median {statistics.median(sc) if sc else float('nan'):.1f})")
    print(f"adaptive moves <= fixed in {fewer}/{len(rows)} runs; adaptive δ <= fixed δ in {lower}/{len(both)}, "
          f"within 0.5 % above it in {near}/{len(both)}")
    if both:
        gain = [1 - r["adaptive"]["delta"] / r["fixed"]["delta"] for r in both]
        print(f"adaptive δ below fixed δ by: {quartiles([100 * g for g in gain])} (per cent)")
    print(f"certified {len(cert)}/{len(rows)}; neighbours within 6° lower by more than 0.5 %: {bad}; "
          f"worst neighbour {100 * (min(ratios) - 1) if ratios else 0:+.2f} %")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as fh:
        json.dump({"rows": rows, "reasons": reasons}, fh, indent=2)


def paper():
    """The paper's two runs with both strategies, and the lowest δ of a scan of 401 camera
    polar angles through the side views (the cone's bottom band)."""
    from graspar_rs.simulation import camera_start, paper_simulation

    sim = paper_simulation(region_map=False)
    bottom = math.inf
    for polar in np.linspace(80.0, 100.0, 401):
        plan = gr.plan_2d(gr.silhouette(sim.mesh, camera_start(polar, 20.0)).contour(), sim.gripper)
        if plan.best is not None:
            bottom = min(bottom, plan.best.delta)
    print(f"brute-force bottom (401 side views): δ = {bottom:.4f} mm")
    for strategy, runs in sim.runs.items():
        for k, res in enumerate(runs):
            b = res.answer
            print(f"{strategy:9s} start {k + 1}: {res.moves} moves, reason {res.reason}, certified {res.certified}, "
                  f"δ = {b.delta:.4f} ({(b.delta / bottom - 1) * 100:+.2f} % of the bottom)")


def physics(starts, seed, camera=0):
    """MuJoCo squeezes on the recommended grasps of convex shapes (smooth ellipsoids,
    faceted rocks), and from the first view's best grasp. ``camera`` > 0: the loop sees the
    object through a simulated RGB-D camera of that many pixels a side (object at 400 mm,
    focal length 1600 px × camera / 256: a radius of about 80 px at 256)."""
    from graspar_rs import shapes
    from graspar_rs.simulation import squeeze

    def scaled(mesh):
        v = np.asarray(mesh.vertices)
        v = v - v.mean(axis=0)
        return gr.Mesh(v * 20.0 / np.linalg.norm(v, axis=1).max(), np.asarray(mesh.faces))

    objs = [(f"ellipsoid 1:{b}:{c}", scaled(shapes.ellipsoid(1.0, b, c, 24))) for b, c in ((0.8, 0.6), (0.85, 0.7), (0.9, 0.55))]
    objs += [(f"rock {n} pts #{s}", scaled(shapes.rock(1.0, n, s))) for n, s in ((24, 8), (40, 3), (64, 5), (96, 2))]
    g = paper_gripper()
    f = 1600.0 * camera / 256
    model = gr.CameraModel(f, f, (camera - 1) / 2, (camera - 1) / 2) if camera else None
    rows = []
    for k, (name, mesh) in enumerate(objs):
        for r0 in random_rotations(starts, seed=seed * 100 + k):
            if model is not None:
                source = RgbdViewSource(mesh, model, width=camera, height=camera, distance=400.0)
            else:
                source = MeshViewSource(mesh)
            res = ViewpointLoop(source, g, strategy="adaptive").run(r0)
            a = res.answer
            if a is None:
                rows.append((name, res.reason, False, None, None, None))
                continue
            sq = squeeze(mesh, a.rotation, a.grasp.center, a.grasp.theta, g, open_delta=1.1 * a.delta)
            v0, b0 = res.views[0], res.views[0].plan.best
            s0 = squeeze(mesh, v0.rotation, b0.center, b0.theta, g, open_delta=1.1 * b0.delta) if b0 is not None else None
            rows.append((name, res.reason, sq.held, sq.delta / a.delta - 1, sq.turned_deg, None if s0 is None or not s0.held else s0.delta / a.delta - 1))
            print(f"{name:18s} {res.reason:11s} held {sq.held!s:5s} rest {100 * (sq.delta / a.delta - 1):+6.2f} % turned {sq.turned_deg:5.1f}°"
                  + ("" if s0 is None else f" | from the start: held {s0.held!s:5s} rest {100 * (s0.delta / a.delta - 1):+6.2f} %"))
    cert = [r for r in rows if r[1] == "bottom"]
    held = [r for r in cert if r[2]]
    close = [r for r in held if abs(r[3]) <= 0.01]
    few = [r for r in held if r[4] <= 5.0]
    start = [r for r in cert if r[5] is not None]
    print(f"\n{len(rows)} runs, {len(cert)} certified; of these held {len(held)} ({100 * len(held) / max(len(cert), 1):.1f} %), "
          f"resting δ within 1 % {len(close)}/{len(held)}, turned ≤ 5° {len(few)}/{len(held)}")
    if held:
        print(f"resting δ − loop δ (per cent): {quartiles([100 * r[3] for r in held])}; turned (°): {quartiles([r[4] for r in held])}")
    if start:
        agree = sum(abs(r[5]) <= 0.01 for r in start)
        print(f"squeezed from the first view: held in {len(start)}/{len(cert)}, resting δ within 1 % of the loop's end in {agree}/{len(start)}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--starts", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--paper", action="store_true", help="only the paper's runs against a brute-force bottom")
    ap.add_argument("--physics", type=int, default=0, metavar="N", help="only the MuJoCo squeezes, N starts per shape")
    ap.add_argument("--camera", type=int, default=0, metavar="SIZE", help="with --physics: through a SIZE² RGB-D camera")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "out", "loop_strategies.json"))
    args = ap.parse_args()
    if args.paper:
        return paper()
    if args.physics:
        return physics(args.physics, args.seed, args.camera)
    compare(args.starts, args.seed, args.out)


if __name__ == "__main__":
    main()
