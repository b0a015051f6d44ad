"""The viewpoint loop through the simulated perspective RGB-D camera against the exact
orthographic mesh source: same objects, same starts, both with the adaptive rule.

    python benches/rgbd_agreement.py [--size 256] [--noise] [--starts 2] [--only 'pebble 1' ...]

For each of ``graspar_rs.simulation.real_like_meshes()`` (20 mm bounding radius) and each
start, the exact loop (``MeshViewSource``) and the camera loop (``RgbdViewSource``: a
``--size``² image, focal length 1600 px × size / 256, object at 400 mm, so the object's
radius spans about 80 px at 256) run from the same rotation. Printed per run: both stop
reasons and answers' δ, their relative difference, and the camera's δ against the exact
source's at the camera's own final view (the measurement's part of the difference, apart from
where the two loops went). ``--noise`` adds grey noise (σ 2), depth noise (σ 0.05) and 5 %
missing depths. Last, how many runs of each source ended certified (``"bottom"``): the
camera's gradients, from rim depths read off the depth image, are rougher than the exact
source's, and fewer of its runs certify (docs/limitations.md).
"""

import argparse
import math
import time

import graspar_rs as gr
from graspar_rs.simulation import paper_gripper, random_rotations, real_like_meshes
from graspar_rs.viewpoint import MeshViewSource, RgbdViewSource, ViewpointLoop


def nearest_feasible(mesh, rotation, gripper, delta):
    """δ of the exact source's feasible grasp within limits nearest to ``delta`` at a view."""
    plan = gr.plan_2d(MeshViewSource(mesh, rotation).observe().contour, gripper)
    ds = [g.delta for g in plan.grasps if str(g.kind) == "feasible" and g.within_limits]
    return min(ds, key=lambda d: abs(d - delta)) if ds else math.nan


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=256, help="image width and height in pixels")
    ap.add_argument("--noise", action="store_true", help="grey and depth noise, missing depths")
    ap.add_argument("--starts", type=int, default=2)
    ap.add_argument("--seed", type=int, default=40)
    ap.add_argument("--only", nargs="*", default=None, help="mesh names, e.g. 'faceted 3'")
    args = ap.parse_args()
    s = args.size
    camera = gr.CameraModel(1600.0 * s / 256, 1600.0 * s / 256, (s - 1) / 2, (s - 1) / 2)
    noise = dict(noise=2.0, depth_noise=0.05, missing=0.05, seed=1) if args.noise else {}
    g = paper_gripper()
    within, total, by_kind = 0, 0, {}
    certified = {"exact": 0, "camera": 0}
    t0 = time.process_time()
    for name, mesh in real_like_meshes():
        if args.only and name not in args.only:
            continue
        for k, r0 in enumerate(random_rotations(args.starts, seed=args.seed)):
            exact = ViewpointLoop(MeshViewSource(mesh), g, strategy="adaptive").run(r0)
            source = RgbdViewSource(mesh, camera, width=s, height=s, distance=400.0, **noise)
            cam = ViewpointLoop(source, g, strategy="adaptive").run(r0)
            de = exact.answer.delta if exact.answer is not None else math.nan
            dc = cam.answer.delta if cam.answer is not None else math.nan
            here = nearest_feasible(mesh, cam.answer.rotation, g, dc) if cam.answer is not None else math.nan
            rel = dc / de - 1.0
            certified["exact"] += exact.certified
            certified["camera"] += cam.certified
            ok = abs(rel) <= 0.01
            within += ok
            total += 1
            kind = name.split()[0]
            a, b = by_kind.get(kind, (0, 0))
            by_kind[kind] = (a + ok, b + 1)
            print(
                f"{name:10s} start {k}: exact {exact.reason:11s} δ {de:8.4f} | camera {cam.reason:11s} δ {dc:8.4f} "
                f"| {100 * rel:+6.2f} % | exact at the camera's view {100 * (dc / here - 1):+6.2f} %",
                flush=True,
            )
    kinds = ", ".join(f"{k} {a}/{b}" for k, (a, b) in by_kind.items())
    print(f"\nwithin 1 %: {within}/{total} ({kinds}); {time.process_time() - t0:.0f} s CPU")
    print(f"certified: exact {certified['exact']}/{total}, camera {certified['camera']}/{total}")


if __name__ == "__main__":
    main()
