"""The viewpoint loop's two strategies side by side: camera moves, views and the final δ of
the fixed 9° schedule (the paper's) and of the adaptive rule, from the same starts, on the
paper's cone-like mineral and on lumpy and crushed rocks.

    python benches/loop_strategies.py [--starts 6] [--out benches/out/loop_strategies.json]
    python benches/loop_strategies.py --paper      # the paper's runs against a brute-force bottom
    python benches/loop_strategies.py --stress 6   # random starts on many shapes: stop reasons
"""

import argparse
import collections
import json
import math
import os
import statistics

import numpy as np

import graspar_rs as gr
from graspar_rs import shapes
from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about


def objects():
    yield "mineral cone", shapes.mineral_cone(1.0, 2.0, 0.2, 96), gr.Gripper(3.0, 0.05)
    for seed in range(3):
        yield f"lumpy rock {seed}", shapes.lumpy_sphere(1.0, 16, 8, 0.35, seed), gr.Gripper(3.0, 0.05)
    for seed in range(2):
        yield f"crushed rock {seed}", shapes.rock(1.0, 48, seed), gr.Gripper(3.0, 0.05)


def starts(count, seed=11):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        axis = rng.normal(size=3)
        yield rotation_about(axis, rng.uniform(0.3, 2.5))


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
            b = res.best
            print(f"{strategy:9s} start {k + 1}: {res.moves} moves, reason {res.reason}, best δ = {b.delta:.4f} "
                  f"({(b.delta / bottom - 1) * 100:+.2f} % of the bottom)")


def stress(count, seed=123):
    """Both strategies from random starts on cones, lumpy, crushed and noisy spheres and an
    ellipsoid, random finger radii: how each run stopped, and the errors of failed views."""
    rng = np.random.default_rng(seed)
    objs = [("cone", shapes.mineral_cone(1, 2, 0.2, 96))]
    objs += [(f"lumpy {s}", shapes.lumpy_sphere(1, 16, 8, 0.4, s)) for s in range(4)]
    objs += [(f"rock {s}", shapes.rock(1, 48, s)) for s in range(4)]
    objs += [(f"noisy {s}", shapes.noisy_sphere(1, 8, 0.15, s)) for s in range(2)]
    objs += [("ellipsoid", shapes.ellipsoid(1, 0.7, 0.5, 12))]
    reasons, errors, runs = collections.Counter(), [], 0
    for name, mesh in objs:
        for k in range(count):
            r0 = rotation_about(rng.normal(size=3), rng.uniform(0, 3))
            for strategy in ("fixed", "adaptive"):
                g = gr.Gripper(3.0, 0.05, float(rng.choice([0.0, 0.05])))
                runs += 1
                try:
                    res = ViewpointLoop(MeshViewSource(mesh), g, strategy=strategy).run(r0)
                except gr.GraspError as e:  # the first view itself failed
                    errors.append((name, k, strategy, f"first view: {e}"))
                    continue
                reasons[(strategy, res.reason)] += 1
                if res.error:
                    errors.append((name, k, strategy, res.error))
    print(f"{runs} runs: " + ", ".join(f"{s} {r}: {n}" for (s, r), n in sorted(reasons.items())))
    for e in errors:
        print("failed:", *e)
    print(f"{len(errors)} failed views")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--starts", type=int, default=6)
    ap.add_argument("--paper", action="store_true", help="only the paper's runs against a brute-force bottom")
    ap.add_argument("--stress", type=int, default=0, metavar="N", help="only the stress runs, N starts per shape")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "out", "loop_strategies.json"))
    args = ap.parse_args()
    if args.paper:
        return paper()
    if args.stress:
        return stress(args.stress)
    rows = []
    print(f"{'object':16s} {'start':>5s} {'fixed moves':>11s} {'adaptive moves':>14s} {'to match':>8s} {'fixed δ':>9s} {'adaptive δ':>10s} {'fixed':>10s} {'adaptive':>10s}")
    for name, mesh, gripper in objects():
        for k, r0 in enumerate(starts(args.starts)):
            out = {}
            for strategy in ("fixed", "adaptive"):
                res = ViewpointLoop(MeshViewSource(mesh), gripper, strategy=strategy).run(r0)
                best = res.best
                out[strategy] = {
                    "moves": res.moves,
                    "views": len(res.views),
                    "reason": res.reason,
                    "best_delta": None if best is None else best.delta,
                    "final_delta": float(res.views[-1].delta),
                    "monotone": bool(np.all(np.diff(res.deltas[: (best.index + 1) if best else 1]) < 0)) if best else None,
                }
            # moves the adaptive rule needed to get as low as the fixed schedule ended
            fb = out["fixed"]["best_delta"]
            res_a = ViewpointLoop(MeshViewSource(mesh), gripper, strategy="adaptive").run(r0)
            match = next((v.index for v in res_a.views if v.feasible and fb is not None and v.delta <= fb * (1 + 1e-9)), None)
            out["adaptive"]["moves_to_match_fixed"] = match
            rows.append({"object": name, "start": k, **out})
            f, a = out["fixed"], out["adaptive"]
            fd = f"{f['best_delta']:.5f}" if f["best_delta"] else "-"
            ad = f"{a['best_delta']:.5f}" if a["best_delta"] else "-"
            mm = "-" if a["moves_to_match_fixed"] is None else str(a["moves_to_match_fixed"])
            print(f"{name:16s} {k:5d} {f['moves']:11d} {a['moves']:14d} {mm:>8s} {fd:>9s} {ad:>10s} {f['reason']:>10s} {a['reason']:>10s}")
    both = [r for r in rows if r["fixed"]["best_delta"] and r["adaptive"]["best_delta"]]
    fewer = sum(r["adaptive"]["moves"] < r["fixed"]["moves"] for r in both)
    lower = sum(r["adaptive"]["best_delta"] <= r["fixed"]["best_delta"] * (1 + 1e-9) for r in both)
    ratio = statistics.median(r["adaptive"]["moves"] / max(r["fixed"]["moves"], 1) for r in both)
    matched = [r for r in both if r["adaptive"]["moves_to_match_fixed"] is not None]
    faster = sum(r["adaptive"]["moves_to_match_fixed"] <= r["fixed"]["moves"] for r in matched)
    print(f"\nadaptive used fewer moves in {fewer}/{len(both)} runs (median ratio {ratio:.2f}), "
          f"ended at a δ no higher than fixed in {lower}/{len(both)}; it got as low as the fixed end "
          f"in {len(matched)}/{len(both)} runs, within the fixed schedule's number of moves in {faster}")
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as fh:
        json.dump({"rows": rows, "fewer_moves": fewer, "lower_or_equal_delta": lower, "runs": len(both), "median_move_ratio": ratio, "matched": len(matched), "matched_within_fixed_moves": faster}, fh, indent=2)


if __name__ == "__main__":
    main()
