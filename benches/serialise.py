"""What saving and sending results costs, against computing them, in one process.

    python benches/serialise.py

For each object: ``to_dict`` + ``json.dumps`` + ``json.loads`` + ``from_dict`` (the JSON
round trip), and ``pickle.dumps`` + ``pickle.loads`` (what a ``multiprocessing`` pool does
with a result), each as a ratio to the call that made the object (so "0.2×" means the round
trip costs a fifth of computing it again). Sizes are the JSON text and the pickle in bytes.
"""

from __future__ import annotations

import json
import pickle
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from benchutil import measure, one_core  # noqa: E402

one_core()

import numpy as np  # noqa: E402

import graspar_rs as gr  # noqa: E402
from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about  # noqa: E402


def cases():
    t = np.linspace(0, 2 * np.pi, 256, endpoint=False)
    r = 1 + 0.25 * np.cos(3 * t) + 0.1 * np.sin(5 * t + 1)
    pts = np.c_[r * np.cos(t), r * np.sin(t)]
    gripper = gr.Gripper(3.0, 0.2)
    contour = gr.Contour.from_points(pts)
    yield "contour (256 points)", lambda: gr.Contour.from_points(pts)
    yield "plan_2d (256-point lump)", lambda: gr.plan_2d(contour, gripper)
    rock = gr.shapes.rock(20.0, 2000, seed=3)
    r0 = rotation_about([1.0, 0.4, 0.0], 0.7)
    yield f"mesh ({len(rock.faces)} faces, from its arrays)", lambda: gr.Mesh(rock.vertices, rock.faces)
    yield "silhouette of that mesh", lambda: gr.silhouette(rock, r0)
    rng = np.random.default_rng(1)
    image = np.full((480, 640), 40, np.uint8)
    yy, xx = np.mgrid[0:480, 0:640]
    for _ in range(12):
        cy, cx, rad = rng.uniform(60, 420), rng.uniform(60, 580), rng.uniform(15, 40)
        image[np.hypot(yy - cy, xx - cx) < rad] = 200
    frame = gr.objects_from_image(image, pixel_size=0.5)
    yield f"frame plan (640x480, {len(frame)} objects)", lambda: frame.plan(gr.Gripper(30.0, 0.5, 0.5))
    source = MeshViewSource(gr.shapes.mineral_cone(1.0, 2.0, 0.2, 48))
    yield "viewpoint loop run (adaptive)", lambda: ViewpointLoop(source, gr.Gripper(3.0, 0.05), strategy="adaptive").run(
        rotation_about([1.0, 0.0, 0.0], np.radians(60)))


def main():
    print(f"{'object':42s} {'make ms':>9s} {'JSON trip':>10s} {'pickle trip':>12s} {'JSON B':>9s} {'pickle B':>9s}")
    for name, make in cases():
        made_t, obj = measure(make, repeats=5)
        cls = type(obj)
        json_t, _ = measure(lambda: cls.from_dict(json.loads(json.dumps(obj.to_dict()))), repeats=5)
        pickle_t, _ = measure(lambda: pickle.loads(pickle.dumps(obj)), repeats=5)
        text, blob = json.dumps(obj.to_dict()), pickle.dumps(obj)
        assert cls.from_dict(json.loads(text)) == obj and pickle.loads(blob) == obj
        m = made_t["cpu_s"]
        print(f"{name:42s} {m * 1e3:9.3f} {json_t['cpu_s'] / m:9.2f}x {pickle_t['cpu_s'] / m:11.2f}x {len(text):9d} {len(blob):9d}")


if __name__ == "__main__":
    main()
