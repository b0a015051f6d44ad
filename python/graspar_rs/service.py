"""A line-protocol service: one JSON request per line in, one JSON answer per line out.

``python -m graspar_rs serve`` (or ``graspar serve``) reads requests from standard input
until it closes and answers each on standard output, in order, flushed at once; a request
that fails gets an error answer and the service carries on. See docs/service.md for the
protocol and for driving it from a ROS 2 node.

Request (every key but one source optional)::

    {"id": 7,                                  # echoed back (any JSON value)
     "points": [[x, y], ...],                  # an ordered closed polygon, or
     "image": "path.npy|png", "mask": "path",  # a grey image (Otsu) or a binary mask
     "pixel_size": 0.5, "origin": [x0, y0],    # pixel frame of an image or mask
     "camera": {"fx": .., "fy": .., "cx": .., "cy": .., "depth": .., "pose": 4x4},
     "gripper": {"open_radius": .., "closed_radius": .., "finger_radius": ..},
     "options": {"min_depth": .., "flat_tolerance": .., "smoothing": .., "threshold": ..,
                 "bright_object": .., "allow_border": .., "finger_length": ..},
     "max_grasps": 5}

Answer: ``{"id": 7, "ok": true, "best": 0 | null, "grasps": [...], "pose": {...}}`` (``pose``
only with a ``camera`` that has a ``pose``), or ``{"id": 7, "ok": false, "error": {"type":
"ContourError", "message": "..."}}``.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from typing import Any, Dict, IO, Optional

import numpy as np

from . import __version__
from ._core import DEFAULT_MIN_DEPTH, CameraModel, Contour, Gripper, InvalidInputError, plan_2d
from .poses import grasp_pose

__all__ = ["PROTOCOL", "grasp_to_json", "handle", "handle_line", "serve"]

#: version of the request/answer format
PROTOCOL = 1

_REQUEST_KEYS = {"id", "op", "points", "image", "mask", "pixel_size", "origin", "camera", "gripper", "options", "max_grasps"}
_OPTION_KEYS = {"min_depth", "flat_tolerance", "smoothing", "threshold", "bright_object", "allow_border", "finger_length"}


def grasp_to_json(g: Any) -> Dict[str, Any]:
    """A grasp as JSON-ready values (floats exact through ``json``)."""
    return {
        "kind": g.kind,
        "delta": float(g.delta),
        "theta": float(g.theta),
        "center": [float(v) for v in g.center],
        "contacts": np.asarray(g.contacts, dtype=float).tolist(),
        "fingers": np.asarray(g.fingers, dtype=float).tolist(),
        "normals": np.asarray(g.normals, dtype=float).tolist(),
        "quality": float(g.quality),
        "depth": float(g.depth),
        "within_limits": bool(g.within_limits),
        "holds_centroid": bool(g.holds_centroid),
        "basin": [float(v) for v in g.basin],
        "theta_range": [float(v) for v in g.theta_range],
    }


def _optional(d: Dict[str, Any], key: str) -> Optional[float]:
    v = d.get(key)
    if v is None:
        return None
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise InvalidInputError(f"{key}: expected a finite number, got {v!r}")
    return float(v)


def _number(d: Dict[str, Any], key: str, default: Optional[float] = None) -> float:
    v = _optional(d, key)
    if v is None:
        if default is None:
            raise InvalidInputError(f"{key}: required")
        return default
    return v


def _load_array(path: str) -> np.ndarray:
    p = Path(path)
    if p.suffix.lower() == ".npy":
        return np.load(p, allow_pickle=False)
    try:
        import matplotlib.image as mpimg
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise InvalidInputError(f"{path}: reading {p.suffix} images needs matplotlib; send a .npy file") from e
    img = np.asarray(mpimg.imread(str(p)), dtype=float)
    return img[..., :3].mean(axis=2) if img.ndim == 3 else img


def handle(request: Any) -> Dict[str, Any]:
    """The answer to one decoded request (never raises for a bad request)."""
    rid = request.get("id") if isinstance(request, dict) else None
    try:
        return {"id": rid, "ok": True, **_answer(request)}
    except Exception as e:  # one bad request must not stop the service
        return {"id": rid, "ok": False, "error": {"type": type(e).__name__, "message": str(e)}}


def _answer(req: Any) -> Dict[str, Any]:
    if not isinstance(req, dict):
        raise InvalidInputError(f"a request is a JSON object, got {type(req).__name__}")
    unknown = set(req) - _REQUEST_KEYS
    if unknown:
        raise InvalidInputError(f"unknown request keys: {sorted(unknown)}")
    if req.get("op", "plan") == "version":
        return {"version": __version__, "protocol": PROTOCOL}
    if req.get("op", "plan") != "plan":
        raise InvalidInputError(f"op: expected 'plan' or 'version', got {req.get('op')!r}")
    opts = req.get("options") or {}
    if not isinstance(opts, dict) or set(opts) - _OPTION_KEYS:
        raise InvalidInputError(f"options: expected an object with keys among {sorted(_OPTION_KEYS)}")
    g = req.get("gripper")
    if not isinstance(g, dict):
        raise InvalidInputError("gripper: required, an object with open_radius, closed_radius and finger_radius")
    gripper = Gripper(_number(g, "open_radius"), _number(g, "closed_radius"), _number(g, "finger_radius", 0.0))

    sources = [k for k in ("points", "image", "mask") if k in req]
    if len(sources) != 1:
        raise InvalidInputError(f"give exactly one of points, image, mask; got {sources or 'none'}")
    cam = req.get("camera")
    camera = depth = None
    if cam is not None:
        if not isinstance(cam, dict):
            raise InvalidInputError("camera: expected an object with fx, fy, cx, cy, depth and optionally pose")
        camera = CameraModel(_number(cam, "fx"), _number(cam, "fy"), _number(cam, "cx"), _number(cam, "cy"))
        depth = _optional(cam, "depth")
    smoothing = _optional(opts, "smoothing")
    if sources == ["points"]:
        pts = np.asarray(req["points"], dtype=float)
        contour = Contour.from_points(pts, smoothing=smoothing)
    else:
        if camera is not None:
            if depth is None:
                raise InvalidInputError("camera: depth is required to plan an image in metric units")
            frame = camera.frame(depth)
            pixel_size: Any = frame["pixel_size"]
            origin: Any = frame["origin"]
        else:
            pixel_size = req.get("pixel_size")
            origin = tuple(req["origin"]) if req.get("origin") is not None else None
        data = _load_array(str(req[sources[0]]))
        border = bool(opts.get("allow_border", False))
        if sources == ["mask"]:
            contour = Contour.from_mask(data, pixel_size=pixel_size, origin=origin, smoothing=smoothing, allow_border=border)
        else:
            contour = Contour.from_image(
                data, threshold=_optional(opts, "threshold"), bright_object=opts.get("bright_object"),
                pixel_size=pixel_size, origin=origin, smoothing=smoothing, allow_border=border,
            )
    plan = plan_2d(
        contour,
        gripper,
        min_depth=_number(opts, "min_depth", DEFAULT_MIN_DEPTH),
        flat_tolerance=_number(opts, "flat_tolerance", 1e-5),
    )
    max_grasps = req.get("max_grasps")
    grasps = plan.grasps if max_grasps is None else plan.grasps[: int(max_grasps)]
    out: Dict[str, Any] = {"best": 0 if plan.best is not None else None, "grasps": [grasp_to_json(x) for x in grasps]}
    if cam is not None and cam.get("pose") is not None and plan.best is not None:
        if depth is None:
            raise InvalidInputError("camera: depth is required for a pose")
        pose = grasp_pose(
            plan.best,
            np.asarray(cam["pose"], dtype=float),
            depth,
            finger_length=_number(opts, "finger_length", 0.0),
        )
        out["pose"] = {"matrix": pose.matrix.tolist(), "opening": pose.opening, "fingers": pose.fingers.tolist()}
    return out


def handle_line(line: str) -> Optional[str]:
    """The answer line to one request line (None for a blank line)."""
    if not line.strip():
        return None
    try:
        request = json.loads(line)
    except ValueError as e:
        answer: Dict[str, Any] = {"id": None, "ok": False, "error": {"type": "JSONDecodeError", "message": str(e)}}
    else:
        answer = handle(request)
    try:
        return json.dumps(answer, allow_nan=False)
    except ValueError as e:  # a NaN in an answer: report it rather than print invalid JSON
        return json.dumps({"id": answer.get("id"), "ok": False, "error": {"type": "ValueError", "message": str(e)}})


def serve(stdin: IO[str] = sys.stdin, stdout: IO[str] = sys.stdout) -> int:
    """Answers every line of ``stdin`` on ``stdout`` until end of input; returns 0."""
    for line in stdin:
        out = handle_line(line)
        if out is not None:
            stdout.write(out + "\n")
            stdout.flush()
    return 0
