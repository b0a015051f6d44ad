"""Procedural test objects as :class:`graspar_rs.Mesh`, deterministic by seed.

All are closed meshes with outward (counter-clockwise seen from outside) triangles, built in
Rust so that the Rust tests and benchmarks use the same objects.

>>> from graspar_rs import shapes
>>> shapes.icosphere(1.0, frequency=4).faces.shape
(320, 3)
"""

from __future__ import annotations

from . import _core
from ._core import Mesh

__all__ = ["cuboid", "ellipsoid", "icosphere", "lumpy_sphere", "mineral_cone", "noisy_sphere", "rock"]


def icosphere(radius: float = 1.0, frequency: int = 8) -> Mesh:
    """Geodesic sphere: an icosahedron with each face cut into ``frequency**2`` triangles
    (``20 * frequency**2`` in all), every vertex on the sphere."""
    return _core.shape_icosphere(radius, frequency)


def ellipsoid(a: float, b: float, c: float, frequency: int = 8) -> Mesh:
    """Ellipsoid ``(x/a)**2 + (y/b)**2 + (z/c)**2 = 1``, every vertex on the surface."""
    return _core.shape_ellipsoid(a, b, c, frequency)


def noisy_sphere(radius: float = 1.0, frequency: int = 8, noise: float = 0.2, seed: int = 0) -> Mesh:
    """Jagged, non-convex sphere: each vertex moved radially by a factor uniform in
    ``[1 - noise, 1 + noise]``."""
    return _core.shape_noisy_sphere(radius, frequency, noise, seed)


def lumpy_sphere(
    radius: float = 1.0, frequency: int = 16, lumps: int = 8, amplitude: float = 0.4, seed: int = 0
) -> Mesh:
    """Lumpy sphere: ``lumps`` Gaussian bumps and dents of height up to ``amplitude`` (relative
    to the radius) at random places; non-convex for large enough amplitudes."""
    return _core.shape_lumpy_sphere(radius, frequency, lumps, amplitude, seed)


def rock(radius: float = 1.0, points: int = 64, seed: int = 0) -> Mesh:
    """Crushed-rock-like convex polyhedron: the convex hull of random points in a flattened
    ellipsoidal shell of size ``radius``."""
    return _core.shape_rock(radius, points, seed)


def mineral_cone(radius: float = 1.0, height: float = 2.0, tip_radius: float = 0.2, segments: int = 48) -> Mesh:
    """The paper's cone-like mineral: a cone standing on z = 0 along +z with its tip rounded by
    a sphere of ``tip_radius`` tangent to the side."""
    return _core.shape_mineral_cone(radius, height, tip_radius, segments)


def cuboid(a: float, b: float, c: float) -> Mesh:
    """Box with edge lengths ``a x b x c`` centred at the origin (12 triangles)."""
    return _core.shape_cuboid(a, b, c)
