"""A perspective RGB-D camera as a view source: the path a real camera takes.

:func:`rgbd_observation` turns one grey image and one depth image of a pinhole camera looking
along the fingers into an :class:`~graspar_rs.viewpoint.sources.Observation`:

1. the object's contour is traced on the grey image in pixels (:meth:`Contour.from_image`);
2. perspective: each contour point ``(u, v)`` is back-projected at the depth of the object
   there, ``X = (u − cx) z / fx``, ``Y = (v − cy) z / fy``, so the contour is in metric
   gripper-plane coordinates at the rim's own depth and not scaled by one nominal depth. The
   rim itself is seen edge-on, so no pixel holds its depth: the pixels just inside the
   silhouette see the surface in front of it, by ``√(2 ρ s)`` at a distance ``s`` inside a
   rim whose surface curves with radius ``ρ`` (1–2 mm for a 20 mm lump at 400 mm, half a
   pixel in). So ``z`` is extrapolated to the contour: the valid depths within
   ``3 rim_window`` pixels inside the point, across a band of ±1.5 pixels along it, are fitted
   by ``z = a + b √s + c s + d t`` (``s`` the distance inside, ``t`` along the outline;
   a smooth rim has ``b ≠ 0``, an edge ``b = 0``) and ``z = a``; where there are too few
   depths for the fit, the largest valid depth within ``rim_window`` pixels (the rim is the
   deepest surface seen near the silhouette) stands in. The depths are then averaged along
   the outline over ``2 rim_window + 1`` pixels on either side (sub-pixel wiggles of the
   back-projected outline would put shallow spurious bowls into δ(θ)). On a sphere of 20 mm
   at 400 mm the rim depth is off by 0.4 / 0.12 / 0.05 mm at a radius of 20 / 40 / 80 pixels,
   where the deepest pixel was 1.6 / 1.7 / 0.9 mm in front. The planner treats the fingers as parallel to the
   optical axis (orthographic); what remains of perspective is the difference between the
   rim seen from a point and the rim seen along parallel rays, of relative order
   ``(r / Z)² / 2`` for an object of radius ``r`` at depth ``Z``;
3. a contact's rim depth is the outline's, interpolated between the two back-projected
   outline points nearest to it.

:class:`RgbdViewSource` renders those images of a mesh with the simulated camera of
:func:`graspar_rs.render_rgbd` (ray casts on parry's bounding-volume tree, optional noise
and missing depths) and feeds them through :func:`rgbd_observation`; a real RGB-D camera on
a robot goes through the same function inside a :class:`CallbackViewSource`-like source.
"""

from __future__ import annotations

from typing import Any, Optional, Tuple

import numpy as np

from .._core import CameraModel, Contour, InvalidInputError, render_rgbd
from ..meshes import as_mesh  # any object with vertices and faces (a trimesh.Trimesh)
from .rotations import check_rotation, rotation_about
from .sources import Observation

__all__ = ["RgbdViewSource", "rgbd_observation"]


def _rim_depth(depth: np.ndarray, uv: np.ndarray, window: int) -> np.ndarray:
    """The largest finite depth within ``window`` pixels of each (u, v) point; NaN if none."""
    h, w = depth.shape
    col = np.clip(np.rint(uv[:, 0]).astype(int), 0, w - 1)
    row = np.clip(np.rint(uv[:, 1]).astype(int), 0, h - 1)
    best = np.full(len(uv), -np.inf)
    for dr in range(-window, window + 1):
        for dc in range(-window, window + 1):
            r, c = np.clip(row + dr, 0, h - 1), np.clip(col + dc, 0, w - 1)
            z = depth[r, c]
            ok = np.isfinite(z)
            best[ok] = np.maximum(best[ok], z[ok])
    best[~np.isfinite(best)] = np.nan
    return best


def _rim_depth_fit(depth: np.ndarray, uv: np.ndarray, inward: np.ndarray, reach: int, lateral: float = 1.5) -> np.ndarray:
    """The depth of the rim at each contour point ``uv`` (pixels, with unit ``inward``
    normals), extrapolated from the valid depths inside it: least squares of
    ``z = a + b √s + c s + d t`` over the pixels at a distance ``0.25 < s ≤ reach`` inside and
    ``|t| ≤ lateral`` along, once more without those off by more than three times the first
    fit's RMS (a stray pixel of the background); ``a``, or NaN where fewer than 8 pixels
    (or a singular fit) leave it undetermined. ``a`` is kept between the deepest of the
    depths the outlier test kept and that depth plus their spread."""
    h, w = depth.shape
    r = np.arange(-reach, reach + 1)
    dc, dr = (a.ravel() for a in np.meshgrid(r, r))
    base = np.rint(uv).astype(int)
    col, row = base[:, :1] + dc[None, :], base[:, 1:] + dr[None, :]
    on = (col >= 0) & (col < w) & (row >= 0) & (row < h)
    z = np.full(col.shape, np.nan)
    z[on] = depth[row[on], col[on]]
    ox, oy = col - uv[:, :1], row - uv[:, 1:]
    s = ox * inward[:, :1] + oy * inward[:, 1:]
    t = oy * inward[:, :1] - ox * inward[:, 1:]
    use = np.isfinite(z) & (s > 0.25) & (s <= reach) & (np.abs(t) <= lateral)
    X = np.stack([np.ones_like(s), np.sqrt(np.clip(s, 0.0, None)), s, t], axis=-1)
    zz = np.where(use, z, 0.0)
    out = np.full(len(uv), np.nan)
    for _ in range(2):
        W = use.astype(float)
        A = np.einsum("nk,nki,nkj->nij", W, X, X)
        b = np.einsum("nk,nki,nk->ni", W, X, zz)
        ok = W.sum(axis=1) >= 8
        if ok.any():
            ok[ok] = np.linalg.cond(A[ok]) < 1e10
        if not ok.any():
            return out
        coef = np.zeros((len(uv), 4))
        coef[ok] = np.linalg.solve(A[ok], b[ok][..., None])[..., 0]
        res = np.where(use, zz - np.einsum("nki,ni->nk", X, coef), 0.0)
        rms = np.sqrt((res**2).sum(axis=1) / np.maximum(W.sum(axis=1), 1.0))
        out = np.where(ok, coef[:, 0], np.nan)
        use = use & (np.abs(res) <= 3.0 * rms[:, None] + 1e-12)
    # the rim is the deepest surface near the silhouette, and no further beyond the deepest
    # kept depth than the kept depths spread (a fit that extrapolates more is not believed)
    hi = np.where(use, z, -np.inf).max(axis=1)
    lo = np.where(use, z, np.inf).min(axis=1)
    return np.clip(out, hi, hi + (hi - lo))


def rgbd_observation(
    grey: Any,
    depth: Any,
    camera: CameraModel,
    *,
    threshold: Optional[float] = None,
    bright_object: Optional[bool] = None,
    adaptive_window: Optional[int] = None,
    smoothing: Optional[float] = None,
    control_points: Optional[int] = None,
    rim_window: int = 2,
    samples: Optional[int] = None,
) -> Observation:
    """An observation from a grey image and a depth image of the same pinhole camera.

    See the module docs for how perspective is handled.

    Parameters
    ----------
    grey : array_like
        The grey (or colour) image.
    depth : array_like, shape (H, W)
        Depth along the optical axis per pixel, NaN (or 0) where the sensor has none.
    camera : CameraModel
        The camera's intrinsics.
    threshold, bright_object, adaptive_window : optional
        As in :meth:`Contour.from_image`.
    smoothing, control_points : optional
        As in :meth:`Contour.from_points`, for the back-projected outline.
    rim_window : int, default 2
        The rim's depth is fitted to the depths up to ``3 rim_window`` pixels inside a
        contour point (where too few: the largest within ``rim_window`` pixels), then
        averaged along the outline over ``2 rim_window + 1`` pixels on either side.
    samples : int, optional
        Contour points back-projected (default: about two per pixel of outline).

    Returns
    -------
    Observation
        The contour in gripper-plane coordinates and the rim depth of plane points.

    Raises
    ------
    InvalidInputError
        A depth image of another shape, or no depth near most of the outline.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import rgbd_observation
    >>> camera = gr.CameraModel(400.0, 400.0, 63.5, 63.5)
    >>> grey, depth = gr.render_rgbd(gr.shapes.icosphere(1.0, 16), np.eye(3), camera, width=128, height=128, distance=10.0)
    >>> obs = rgbd_observation(grey, depth, camera)
    >>> round(obs.contour.area, 1)
    3.1
    """
    grey = np.asarray(grey)
    depth = np.asarray(depth, dtype=float)
    if depth.ndim != 2 or depth.shape != grey.shape[:2]:
        raise InvalidInputError(
            f"depth: expected an (H, W) depth image of the grey image's shape {grey.shape[:2]}, got shape {depth.shape}"
        )
    depth = np.where(depth > 0, depth, np.nan)
    px = Contour.from_image(grey, threshold=threshold, bright_object=bright_object, adaptive_window=adaptive_window)
    n = samples if samples is not None else int(max(200, min(2000, 2 * px.length)))
    x = np.arange(n) / n
    uv = px.evaluate(x)
    # the rim is the deepest surface near the silhouette: a facet seen nearly edge-on shows
    # its rim in a pixel or two that no fit of the pixels inside follows
    z = np.fmax(_rim_depth_fit(depth, uv, px.normal(x), 3 * rim_window), _rim_depth(depth, uv, rim_window))
    ok = np.isfinite(z)
    if ok.sum() < max(8, n // 2):
        raise InvalidInputError(
            f"the depth image has no depth near {int((~ok).sum())} of {n} contour points: cannot place the contour in 3D"
        )
    if not ok.all():
        # missing depths along the outline: interpolate along it
        k = np.arange(n)
        z = np.interp(k, k[ok], z[ok], period=n)
    # The rim's depth is a smooth function along the outline, but the deepest pixel of each
    # window jumps from pixel to pixel; back-projected (X = u z / f), those jumps would put
    # wiggles of a fraction of a pixel into the outline, and each wiggle a shallow spurious
    # bowl into δ(θ). So the depths are averaged along the outline, over 2 rim_window + 1 pixels
    # of it on either side.
    half = int(round(n / max(px.length, 1.0) * (2 * rim_window + 1)))
    if half > 0 and n > 2 * half + 1:
        z = np.convolve(np.r_[z[-half:], z, z[:half]], np.full(2 * half + 1, 1.0 / (2 * half + 1)), mode="valid")
    (fx, fy), (cx, cy) = (camera.fx, camera.fy), (camera.cx, camera.cy)
    xy = np.c_[(uv[:, 0] - cx) * z / fx, (uv[:, 1] - cy) * z / fy]
    contour = Contour.from_points(xy, smoothing=smoothing, control_points=control_points)

    def rim(points: np.ndarray) -> np.ndarray:
        # the outline's depth between the two back-projected outline points nearest to each
        p = np.asarray(points, dtype=float).reshape(-1, 2)
        d2 = ((p[:, None, :] - xy[None, :, :]) ** 2).sum(axis=2)
        k = np.argmin(d2, axis=1)
        rows = np.arange(len(p))
        prev, nxt = (k - 1) % n, (k + 1) % n
        j = np.where(d2[rows, prev] < d2[rows, nxt], prev, nxt)
        a, b = xy[k], xy[j]
        ab = b - a
        t = np.clip(((p - a) * ab).sum(axis=1) / np.maximum((ab * ab).sum(axis=1), 1e-300), 0.0, 1.0)
        return (1.0 - t) * z[k] + t * z[j]

    return Observation(contour=contour, depth=rim, image=grey)


class RgbdViewSource:
    """Simulation through a perspective RGB-D camera.

    :func:`graspar_rs.render_rgbd` images of ``mesh`` turned by ``rotation``, seen by
    ``camera`` from ``distance`` along the gripper axis, turned into observations by
    :func:`rgbd_observation`; each view draws new noise.

    Parameters
    ----------
    mesh : Mesh or mesh-like
        The object.
    camera : CameraModel
        The camera's intrinsics.
    width, height : int
        Image size in pixels.
    distance : float
        From the camera centre to the object's origin.
    rotation : array_like, optional
        Initial object to gripper rotation (identity).
    supersample, noise, depth_noise, missing, seed : optional
        As in :func:`graspar_rs.render_rgbd`.
    smoothing, control_points : optional
        Passed to the contour fit.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import RgbdViewSource
    >>> camera = gr.CameraModel(400.0, 400.0, 63.5, 63.5)
    >>> source = RgbdViewSource(gr.shapes.ellipsoid(1.2, 1.0, 0.8), camera, width=128, height=128, distance=10.0)
    >>> source.observe().contour.area > 3.0
    True
    """

    def __init__(
        self,
        mesh: Any,
        camera: CameraModel,
        *,
        width: int,
        height: int,
        distance: float,
        rotation: Optional[Any] = None,
        supersample: int = 4,
        noise: float = 0.0,
        depth_noise: float = 0.0,
        missing: float = 0.0,
        seed: int = 0,
        smoothing: Optional[float] = None,
        control_points: Optional[int] = None,
    ) -> None:
        if not isinstance(camera, CameraModel):
            raise InvalidInputError(f"RgbdViewSource needs a graspar_rs.CameraModel, got {type(camera).__name__}")
        self.mesh, self.camera = as_mesh(mesh), camera
        self.width, self.height, self.distance = int(width), int(height), float(distance)
        self.rotation = np.eye(3) if rotation is None else check_rotation(rotation)
        self.supersample = supersample
        self.noise, self.depth_noise, self.missing = noise, depth_noise, missing
        self.seed = int(seed)
        self.smoothing, self.control_points = smoothing, control_points
        self._views = 0

    def render(self) -> Tuple[np.ndarray, np.ndarray]:
        """The grey and depth images of the current view.

        Returns
        -------
        grey, depth : ndarray
            As :func:`graspar_rs.render_rgbd` gives them.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> from graspar_rs.viewpoint import RgbdViewSource
        >>> camera = gr.CameraModel(400.0, 400.0, 31.5, 31.5)
        >>> grey, depth = RgbdViewSource(gr.shapes.icosphere(1.0), camera, width=64, height=64, distance=10.0).render()
        >>> grey.shape
        (64, 64)
        """
        self._views += 1
        return render_rgbd(
            self.mesh, self.rotation, self.camera,
            width=self.width, height=self.height, distance=self.distance, supersample=self.supersample,
            noise=self.noise, depth_noise=self.depth_noise, missing=self.missing,
            seed=self.seed * 1_000_003 + self._views,
        )

    def observe(self) -> Observation:
        """Looks at the object from the current view.

        Returns
        -------
        Observation
            Through :func:`rgbd_observation`.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> from graspar_rs.viewpoint import RgbdViewSource
        >>> camera = gr.CameraModel(400.0, 400.0, 63.5, 63.5)
        >>> RgbdViewSource(gr.shapes.icosphere(1.0), camera, width=128, height=128, distance=10.0).observe().contour.area > 3.0
        True
        """
        grey, depth = self.render()
        return rgbd_observation(grey, depth, self.camera, smoothing=self.smoothing, control_points=self.control_points)

    def rotate(self, axis: np.ndarray, angle: float) -> None:
        """Turns the object: ``R ← Rot(axis, angle)·R``.

        Parameters
        ----------
        axis : ndarray
            Horizontal unit axis in the gripper frame.
        angle : float
            Radians.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import RgbdViewSource
        >>> s = RgbdViewSource(gr.shapes.icosphere(1.0), gr.CameraModel(100.0, 100.0, 31.5, 31.5), width=64, height=64, distance=10.0)
        >>> s.rotate(np.array([1.0, 0.0, 0.0]), 0.1)
        >>> bool(np.allclose(s.rotation @ s.rotation.T, np.eye(3)))
        True
        """
        self.rotation = rotation_about(axis, angle) @ self.rotation

    def reset(self, rotation: Any) -> None:
        """Puts the object at ``rotation`` (object to gripper).

        Parameters
        ----------
        rotation : array_like, shape (3, 3)
            The orientation.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import RgbdViewSource
        >>> s = RgbdViewSource(gr.shapes.icosphere(1.0), gr.CameraModel(100.0, 100.0, 31.5, 31.5), width=64, height=64, distance=10.0)
        >>> s.reset(np.eye(3))
        >>> s.rotation.shape
        (3, 3)
        """
        self.rotation = check_rotation(rotation)
