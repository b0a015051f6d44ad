"""The paper's simulation (§VI, Fig. 5–7): the cone-like mineral fixed in an arbitrary
orientation, the camera at two starting positions, 9° steps, until the grasp sits at the
bottom of a 3D attractive region; run with the paper's fixed schedule and with the adaptive
rule from the same starts.

>>> from graspar_rs.simulation import paper_simulation
>>> sim = paper_simulation(region_map=False)
>>> [run.reason for run in sim.runs["fixed"]]
['delta_rose', 'delta_rose']
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, List, Optional

import numpy as np

from . import shapes
from ._core import Gripper, Mesh, silhouette
from .viewpoint import (
    AttractiveRegionMap,
    CallbackViewSource,
    LoopResult,
    MeshViewSource,
    ViewpointLoop,
    check_rotation,
    attractive_region_map,
    rotation_about,
    rotation_from_view,
    view_sphere_point,
)

__all__ = ["FakeCamera", "PaperSimulation", "START_CAMERAS", "camera_start", "paper_gripper", "paper_mineral", "paper_simulation"]

#: The mineral's orientation in the world (object → world), "an arbitrary orientation".
OBJECT_ORIENTATION = rotation_about([0.3, -0.5, 0.8], 0.9)

#: The two starting camera positions (polar, azimuth) in degrees, in the *object's* frame:
#: polar 0 looks down on the tip, 180 up at the base. The paper's runs took 6 and 7 steps.
START_CAMERAS = ((36.0, 20.0), (152.0, 200.0))


def paper_mineral(segments: int = 96) -> Mesh:
    """The cone-like mineral, in millimetres: base radius 20, height 40, tip rounded by a
    sphere of radius 4 (a lump about 40 mm across, as on a sorting conveyor)."""
    return shapes.mineral_cone(20.0, 40.0, 4.0, segments)


def paper_gripper() -> Gripper:
    """The three-finger gripper of the simulation: opens to 60 mm, closes to 2 mm, fingers of
    radius 1.5 mm."""
    return Gripper(60.0, 2.0, 1.5)


def camera_start(polar_deg: float, azimuth_deg: float) -> np.ndarray:
    """Object → gripper rotation for a camera at (polar, azimuth) degrees in the object's frame,
    with the object held at :data:`OBJECT_ORIENTATION` in the world."""
    cam_obj = view_sphere_point(math.radians(polar_deg), math.radians(azimuth_deg))
    cam_world = OBJECT_ORIENTATION @ cam_obj
    world_to_gripper = rotation_from_view(-cam_world)
    return world_to_gripper @ OBJECT_ORIENTATION


@dataclass
class PaperSimulation:
    mesh: Mesh
    gripper: Gripper
    #: strategy -> one LoopResult per start
    runs: Dict[str, List[LoopResult]]
    starts: List[np.ndarray]
    region: Optional[AttractiveRegionMap] = None

    def summary(self) -> Dict[str, Any]:
        out: Dict[str, Any] = {
            "object": "cone-like mineral: base radius 20 mm, height 40 mm, tip radius 4 mm",
            "gripper": {
                "open_radius": self.gripper.open_radius,
                "closed_radius": self.gripper.closed_radius,
                "finger_radius": self.gripper.finger_radius,
            },
            "start_cameras_deg": [list(s) for s in START_CAMERAS],
            "runs": {k: [r.to_dict() for r in v] for k, v in self.runs.items()},
        }
        if self.region is not None:
            out["region_map"] = self.region.to_dict()
        return out


def paper_simulation(
    *,
    step_deg: float = 9.0,
    max_views: int = 30,
    region_map: bool = True,
    progress: Any = True,
    segments: int = 96,
) -> PaperSimulation:
    """Run the paper's simulation: both strategies from both starting cameras, and (unless
    ``region_map=False``) δ over a grid of view directions for Fig. 5."""
    mesh = paper_mineral(segments)
    gripper = paper_gripper()
    starts = [camera_start(*c) for c in START_CAMERAS]
    runs: Dict[str, List[LoopResult]] = {}
    for strategy in ("fixed", "adaptive"):
        runs[strategy] = [
            ViewpointLoop(MeshViewSource(mesh), gripper, step_deg=step_deg, strategy=strategy, max_views=max_views).run(r0)
            for r0 in starts
        ]
    region = attractive_region_map(mesh, gripper, progress=progress) if region_map else None
    return PaperSimulation(mesh=mesh, gripper=gripper, runs=runs, starts=starts, region=region)


class FakeCamera:
    """A simulated overhead camera for :class:`~graspar_rs.viewpoint.CallbackViewSource`: it
    renders the mesh's orthographic silhouette into an anti-aliased grayscale image (bright
    object on a dark background, optional Gaussian noise) and gives the rim depth at plane
    points, as a depth sensor would. Pixel ``(row, col)`` sits at plane point
    ``origin + (col, row) · pixel_size``.

    >>> from graspar_rs.simulation import FakeCamera, paper_mineral
    >>> cam = FakeCamera(paper_mineral(), size=128)
    >>> image, depth = cam.observe()
    >>> image.shape, image.dtype
    ((128, 128), dtype('uint8'))
    """

    def __init__(
        self,
        mesh: Mesh,
        rotation: Optional[Any] = None,
        *,
        size: int = 256,
        pixel_size: Optional[float] = None,
        noise: float = 0.0,
        supersample: int = 4,
        seed: int = 0,
    ) -> None:
        self.mesh = mesh
        self.rotation = np.eye(3) if rotation is None else check_rotation(rotation)
        self.size = int(size)
        # by default the image holds the mesh's bounding sphere about the origin in every view
        reach = float(np.linalg.norm(np.asarray(mesh.vertices), axis=1).max())
        self.pixel_size = float(pixel_size) if pixel_size is not None else 2.2 * reach / self.size
        self.origin = (-0.5 * self.size * self.pixel_size, -0.5 * self.size * self.pixel_size)
        self.noise = float(noise)
        self.supersample = int(supersample)
        self.rng = np.random.default_rng(seed)
        self.moves: List[Any] = []

    def render(self) -> np.ndarray:
        """The current view as a (size, size) uint8 image."""
        return self.observe()[0]

    def _rasterise(self, outline: np.ndarray) -> np.ndarray:
        n, ss, px = self.size, self.supersample, self.pixel_size
        ox, oy = self.origin
        # sample points: ss × ss per pixel, at plane coordinates
        offs = (np.arange(ss) + 0.5) / ss - 0.5
        samples = (np.arange(n)[:, None] + offs[None, :]).reshape(-1) * px  # square image
        xs, ys = ox + samples, oy + samples
        p0 = outline
        p1 = np.roll(outline, -1, axis=0)
        cover = np.zeros((n * ss, n * ss), dtype=bool)
        lo_y, hi_y = np.minimum(p0[:, 1], p1[:, 1]), np.maximum(p0[:, 1], p1[:, 1])
        for r, y in enumerate(ys):
            sel = (lo_y <= y) & (y < hi_y)
            if not sel.any():
                continue
            a, b = p0[sel], p1[sel]
            x = np.sort(a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1]))
            cover[r] = (np.searchsorted(x, xs) % 2) == 1
        frac = cover.reshape(n, ss, n, ss).mean(axis=(1, 3))
        img = 30.0 + 170.0 * frac
        if self.noise > 0:
            img = img + self.rng.normal(0.0, self.noise, img.shape)
        return np.clip(np.rint(img), 0, 255).astype(np.uint8)

    def observe(self) -> Any:
        """``(image, depth)`` for :class:`~graspar_rs.viewpoint.CallbackViewSource`."""
        sil = silhouette(self.mesh, self.rotation)
        image = self._rasterise(sil.outline)
        return image, (lambda p: np.atleast_1d(sil.depth_at(p)))

    def rotate(self, axis: Any, angle: float) -> None:
        """Turn the object by ``angle`` about the gripper-frame ``axis`` (the camera orbits)."""
        self.rotation = rotation_about(axis, angle) @ self.rotation
        self.moves.append((np.asarray(axis, dtype=float), float(angle)))

    def source(self, **kwargs: Any) -> Any:
        """A :class:`~graspar_rs.viewpoint.CallbackViewSource` around this camera."""
        return CallbackViewSource(self.observe, self.rotate, pixel_size=self.pixel_size, origin=self.origin, **kwargs)
