"""δ of the best feasible grasp over a grid of camera positions (paper Fig. 5)."""

from __future__ import annotations

import logging
import math
import sys
from dataclasses import dataclass
from typing import Any, Callable, Dict, Optional, Union

import numpy as np

from .._core import DEFAULT_MIN_DEPTH, GraspError, Gripper, InvalidInputError, Mesh, plan_2d, silhouette
from ..meshes import as_mesh  # any object with vertices and faces (a trimesh.Trimesh)
from .rotations import camera_rotation

log = logging.getLogger("graspar_rs.viewpoint")

__all__ = ["AttractiveRegionMap", "attractive_region_map"]


def _num(x: float) -> Optional[float]:
    return float(x) if math.isfinite(x) else None


@dataclass
class AttractiveRegionMap:
    """δ of the best feasible grasp over a grid of camera positions (paper Fig. 5).

    Made by :func:`attractive_region_map`; drawn by :func:`graspar_rs.plot.plot_region_map`.

    Parameters
    ----------
    polar : numpy.ndarray, shape (P,)
        Camera polar angles, radians from the object's +z axis.
    azimuth : numpy.ndarray, shape (A,)
        Camera azimuths, radians about the object's z axis; with ``polar`` they give the
        camera position ``(sin p cos a, sin p sin a, cos p)`` on the view sphere in object
        coordinates.
    delta : numpy.ndarray, shape (P, A)
        ``delta[i, j]`` is δ of the best feasible grasp for ``polar[i]``, ``azimuth[j]``, in
        the mesh's units (NaN where no feasible grasp).

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import attractive_region_map
    >>> region = attractive_region_map(gr.shapes.ellipsoid(3.0, 2.0, 1.5), gr.Gripper(4.0, 0.5), polar_steps=3, azimuth_steps=2)
    >>> region.delta.shape, round(float(np.nanmin(region.delta)), 2)
    ((3, 2), 1.67)
    """

    polar: np.ndarray
    azimuth: np.ndarray
    delta: np.ndarray

    def to_dict(self) -> Dict[str, Any]:
        """The map as plain JSON-ready values.

        Returns
        -------
        dict
            ``polar_deg`` and ``azimuth_deg`` (degrees) and ``delta`` as nested lists (NaN as
            None).

        Examples
        --------
        >>> import numpy as np
        >>> from graspar_rs.viewpoint import AttractiveRegionMap
        >>> AttractiveRegionMap(np.array([0.0]), np.array([np.pi]), np.array([[np.nan]])).to_dict()
        {'polar_deg': [0.0], 'azimuth_deg': [180.0], 'delta': [[None]]}
        """
        return {
            "polar_deg": np.degrees(self.polar).tolist(),
            "azimuth_deg": np.degrees(self.azimuth).tolist(),
            "delta": [[_num(float(x)) for x in row] for row in self.delta],
        }


def attractive_region_map(
    mesh: Mesh,
    gripper: Gripper,
    *,
    polar_steps: int = 19,
    azimuth_steps: int = 36,
    progress: Union[bool, Callable[[int, int], None]] = False,
    min_depth: float = DEFAULT_MIN_DEPTH,
) -> AttractiveRegionMap:
    """δ of the best feasible grasp for every camera position of a polar × azimuth grid.

    Each camera position gets the mesh's exact silhouette (:func:`camera_rotation`), its plan
    and the δ of ``plan.best``; a view that cannot be planned counts as having no feasible
    grasp.

    Parameters
    ----------
    mesh : Mesh or mesh-like
        The object, in its own frame: a :class:`graspar_rs.Mesh` or anything with
        ``vertices`` and ``faces`` (a ``trimesh.Trimesh``; see :func:`graspar_rs.as_mesh`).
    gripper : Gripper
        The gripper, in the mesh's units.
    polar_steps : int, default 19
        Polar angles evenly from 0 to π, both included (at least 2).
    azimuth_steps : int, default 36
        Azimuths evenly over [0, 2π) (at least 1).
    progress : bool or callable, default False
        True prints a progress line to stderr while it computes, a callable receives
        ``(done, total)`` after each view, False is silent; the ``graspar_rs.viewpoint``
        logger reports the progress at DEBUG level either way.
    min_depth : float, default 1e-6
        Passed to :func:`plan_2d`.

    Returns
    -------
    AttractiveRegionMap
        The grid and δ over it.

    Raises
    ------
    InvalidInputError
        ``mesh`` is neither a :class:`graspar_rs.Mesh` nor has ``vertices`` and ``faces``,
        or too few steps.
    MeshError
        The mesh-like object's arrays are not a valid mesh.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> from graspar_rs.viewpoint import attractive_region_map
    >>> calls = []
    >>> region = attractive_region_map(gr.shapes.cuboid(2.0, 3.0, 4.0), gr.Gripper(4.0, 0.5),
    ...                                polar_steps=2, azimuth_steps=2, progress=lambda done, total: calls.append(done))
    >>> calls, region.polar.tolist()
    ([1, 2, 3, 4], [0.0, 3.141592653589793])
    """
    mesh = as_mesh(mesh)
    if polar_steps < 2 or azimuth_steps < 1:
        raise InvalidInputError("polar_steps must be at least 2 and azimuth_steps at least 1")
    polar = np.linspace(0.0, math.pi, polar_steps)
    azimuth = np.linspace(0.0, 2.0 * math.pi, azimuth_steps, endpoint=False)
    delta = np.full((polar_steps, azimuth_steps), np.nan)
    total = polar_steps * azimuth_steps
    done = 0
    tty = progress is True and hasattr(sys.stderr, "isatty") and sys.stderr.isatty()
    for i, p in enumerate(polar):
        for j, a in enumerate(azimuth):
            try:
                sil = silhouette(mesh, camera_rotation(p, a))
                plan = plan_2d(sil.contour(), gripper, min_depth=min_depth)
                if plan.best is not None:
                    delta[i, j] = plan.best.delta
            except GraspError:
                pass  # a view that cannot be planned has no feasible grasp
            done += 1
            if done == total or done % max(1, total // 4) == 0:
                log.debug("attractive region map: %d/%d views", done, total)
            if callable(progress):
                progress(done, total)
            elif progress:
                if tty and (done == total or done % max(1, total // 50) == 0):
                    bar = "#" * (30 * done // total)
                    print(f"\rattractive region map [{bar:<30s}] {done}/{total}", end="", file=sys.stderr, flush=True)
                elif not tty and (done == total or done % max(1, total // 4) == 0):
                    # a log file: a few plain lines instead of a redrawn bar
                    print(f"attractive region map: {done}/{total} views", file=sys.stderr, flush=True)
    if progress is True and tty:
        print(file=sys.stderr)
    return AttractiveRegionMap(polar, azimuth, delta)
