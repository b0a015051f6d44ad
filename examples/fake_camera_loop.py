"""The viewpoint loop on the camera path, end to end: a fake camera renders the cone-like
mineral to grayscale images (with sensor noise), `CallbackViewSource` turns each image into
a contour (threshold, sub-pixel boundary, spline), plans, and moves the camera, until the
grasp is at the bottom of a 3D attractive region (certified, for the adaptive rule). Compare
with the exact mesh silhouette.

    python examples/fake_camera_loop.py [--out DIR]

Replace `FakeCamera.observe` / `FakeCamera.rotate` with your camera's capture and your
robot's move to run the same loop on real hardware.
"""

import argparse
from pathlib import Path

import numpy as np

from graspar_rs.simulation import FakeCamera, START_CAMERAS, camera_start, paper_gripper, paper_mineral
from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=None, help="write the first and last image with the grasp")
    ap.add_argument("--strategy", default="adaptive", choices=("fixed", "adaptive"))
    args = ap.parse_args()
    mesh, gripper = paper_mineral(), paper_gripper()
    r0 = camera_start(*START_CAMERAS[0])

    camera = FakeCamera(mesh, r0, size=256, noise=3.0, seed=1)
    from_images = ViewpointLoop(camera.source(), gripper, strategy=args.strategy).run()
    exact = ViewpointLoop(MeshViewSource(mesh), gripper, strategy=args.strategy).run(r0)

    print(f"{'view':>4s} {'δ from images':>14s} {'δ exact':>9s}")
    for k in range(max(len(from_images.views), len(exact.views))):
        a = f"{from_images.views[k].delta:14.4f}" if k < len(from_images.views) else " " * 14
        b = f"{exact.views[k].delta:9.4f}" if k < len(exact.views) else ""
        print(f"{k:4d} {a} {b}")
    for what, res in (("images", from_images), ("exact ", exact)):
        answer = "no answer" if res.answer is None else f"answer δ = {res.answer.delta:.4f} mm"
        print(f"{what}: {res.reason} (certified: {res.certified}) after {res.moves} camera moves, {answer}")
        for f in res.failures:
            print(f"        view {f.position} failed: {f.error}")
    if args.out is not None:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from graspar_rs.plot import plot_plan

        args.out.mkdir(parents=True, exist_ok=True)
        fig, axes = plt.subplots(1, 2, figsize=(12, 6))
        for ax, v, what in zip(axes, (from_images.views[0], from_images.views[-1]), ("first", "last")):
            img = v.observation.image
            n, ps, (ox, oy) = img.shape[0], camera.pixel_size, camera.origin
            ax.imshow(img, cmap="gray", extent=(ox - ps / 2, ox + (n - 0.5) * ps, oy + (n - 0.5) * ps, oy - ps / 2))
            plot_plan(v.contour, v.plan, ax, grasp=v.grasp, finger_radius=gripper.finger_radius,
                      title=f"{what} view: δ = {v.delta:.3f} mm")
            ax.set_ylim(oy + (n - 0.5) * ps, oy - ps / 2)
        fig.tight_layout()
        fig.savefig(args.out / "fake_camera_loop.png", dpi=100)
        print(f"wrote {args.out / 'fake_camera_loop.png'}")


if __name__ == "__main__":
    main()
