"""Throughput of the batch APIs and of Python threads calling the API at once, for 1 and 2
threads (or more with --threads), in one process on the same inputs; ratios to 1 thread.

    python benches/throughput.py [--contours 256] [--images 32] [--threads 1 2] [--out benches/out/throughput.json]

Wall-clock rates (items per second), best of --rounds. On a machine shared with other work
the multi-thread ratios are a lower bound.
"""

import argparse
import json
import os
import platform
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import graspar_rs as gr
from graspar_rs.simulation import FakeCamera, camera_start, paper_mineral


def contours(n, seed=0):
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 2 * np.pi, 256, endpoint=False)
    out = []
    for _ in range(n):
        r = np.ones_like(t)
        for k in range(2, 7):
            r += rng.uniform(0.02, 0.12) / (k - 1) * np.cos(k * t + rng.uniform(0, 2 * np.pi))
        out.append(gr.Contour.from_points(30 * np.c_[r * np.cos(t), r * np.sin(t)]))
    return out


def best_rate(fn, items, rounds):
    best = 0.0
    for _ in range(rounds):
        t0 = time.perf_counter()
        fn()
        dt = time.perf_counter() - t0
        best = max(best, items / dt)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--contours", type=int, default=256)
    ap.add_argument("--images", type=int, default=32)
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "out", "throughput.json"))
    args = ap.parse_args()

    cs = contours(args.contours)
    g = gr.Gripper(45.0, 8.0, 0.0)
    mesh = paper_mineral()
    cams = [FakeCamera(mesh, camera_start(20 + 140 * k / args.images, 37 * k), size=256, noise=2.0, seed=k) for k in range(args.images)]
    images = [c.render() for c in cams]
    ps = cams[0].pixel_size
    gi = gr.Gripper(60.0, 2.0, 1.5)
    rotations = [camera_start(20 + 140 * k / args.images, 37 * k) for k in range(args.images)]

    rows = []

    def sil_plan(r):
        return gr.plan_2d(gr.silhouette(mesh, r).contour(), gi)

    for threads in args.threads:
        with ThreadPoolExecutor(threads) as pool:
            r = {
                "threads": threads,
                "plan_2d_batch contours/s": best_rate(lambda: gr.plan_2d_batch(cs, g, threads=threads), len(cs), args.rounds),
                "plan_image_batch images/s": best_rate(lambda: gr.plan_image_batch(images, gi, pixel_size=ps, threads=threads), len(images), args.rounds),
                "Python threads plan_2d contours/s": best_rate(lambda: list(pool.map(lambda c: gr.plan_2d(c, g), cs)), len(cs), args.rounds),
                "Python threads silhouette+fit+plan views/s": best_rate(lambda: list(pool.map(sil_plan, rotations)), len(rotations), args.rounds),
            }
        rows.append(r)
    base = rows[0]
    keys = [k for k in base if k != "threads"]
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    print(f"{'threads':>7s} " + " ".join(f"{k:>44s}" for k in keys))
    for r in rows:
        print(f"{r['threads']:7d} " + " ".join(f"{r[k]:>33.1f} ({r[k] / base[k]:4.2f}x)" for k in keys))
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as f:
        json.dump({"rows": rows, "load": os.getloadavg()[0], "cores": os.cpu_count()}, f, indent=2)


if __name__ == "__main__":
    main()
