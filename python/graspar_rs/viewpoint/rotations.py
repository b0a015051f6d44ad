"""Rotations, camera positions and the local chart of the view sphere.

Frames (design note §2, §4). ``rotation`` is the object's orientation in the gripper frame
(object → gripper); the camera looks along ``Z_g``. A step turns the *object* by ``angle``
about a horizontal gripper-frame ``axis``, ``R ← Rot(axis, angle) · R``. The view direction in
object coordinates is ``d = Rᵀ e_z``; the camera sits at ``-d`` on the view sphere.

δ depends on the view direction only (a turn about ``Z_g`` spins the image, δ unchanged), so
the loop works on the sphere of view directions. :class:`Chart` is its tangent plane at one
view: a view ``d`` has coordinates ``r = angle · unit direction`` (the logarithm at the chart's
centre), and the exact gradient :func:`graspar_rs.delta_gradient` of a view, a 3-vector ``g``
with respect to a small object rotation in that view's gripper frame, becomes the tangent
vector ``d × (Rᵀ g)`` moved to the centre along the great circle.
"""

from __future__ import annotations

import math
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np

from .._core import InvalidInputError

__all__ = [
    "Chart",
    "camera_position",
    "camera_rotation",
    "horizontal_turn",
    "in_plane_angle",
    "rotation_about",
    "rotation_from_view",
    "view_direction",
    "view_sphere_point",
]

Vector = Union[Sequence[float], np.ndarray]
E_Z = np.array([0.0, 0.0, 1.0])


def rotation_about(axis: Vector, angle: float) -> np.ndarray:
    """Rotation matrix of ``angle`` (radians) about ``axis`` (any non-zero 3-vector)."""
    a = np.asarray(axis, dtype=float).reshape(3)
    n = float(np.linalg.norm(a))
    if not np.isfinite(n) or n == 0.0 or not math.isfinite(angle):
        raise InvalidInputError(f"rotation_about: axis must be a finite non-zero 3-vector and angle finite, got {axis!r}, {angle!r}")
    k = a / n
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * (K @ K)


def rotation_from_view(direction: Vector, up: Vector = (0.0, 0.0, 1.0)) -> np.ndarray:
    """The object → gripper rotation whose view direction (``Z_g``, from the camera into the
    scene) is ``direction`` in object coordinates: ``R @ direction = e_z``. The camera sits
    at ``-direction`` on the view sphere."""
    d = np.asarray(direction, dtype=float).reshape(3)
    n = float(np.linalg.norm(d))
    if not np.isfinite(n) or n == 0.0:
        raise InvalidInputError(f"rotation_from_view: direction must be a finite non-zero 3-vector, got {direction!r}")
    d = d / n
    u = np.asarray(up, dtype=float).reshape(3)
    e1 = np.cross(u, d)
    if np.linalg.norm(e1) < 1e-9:
        e1 = np.cross([1.0, 0.0, 0.0], d)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(d, e1)
    return np.vstack([e1, e2, d])


def camera_position(rotation: np.ndarray) -> np.ndarray:
    """Unit position of the camera on the view sphere, in object coordinates: ``-Rᵀ e_z``."""
    return -np.asarray(rotation)[2, :].copy()


def view_direction(rotation: np.ndarray) -> np.ndarray:
    """The view direction in object coordinates, ``Rᵀ e_z`` (minus the camera position)."""
    return np.asarray(rotation)[2, :].copy()


def view_sphere_point(polar: float, azimuth: float) -> np.ndarray:
    """The unit vector at ``polar`` (from +z) and ``azimuth`` (about z), radians."""
    return np.array([math.sin(polar) * math.cos(azimuth), math.sin(polar) * math.sin(azimuth), math.cos(polar)])


def camera_rotation(polar: float, azimuth: float) -> np.ndarray:
    """Object → gripper rotation for a camera at polar/azimuth angles on the view sphere."""
    cam = view_sphere_point(polar, azimuth)
    return rotation_from_view(-cam, up=(0.0, 0.0, 1.0) if abs(cam[2]) < 0.999 else (1.0, 0.0, 0.0))


def horizontal_turn(rotation: np.ndarray, direction: np.ndarray) -> Tuple[Optional[np.ndarray], float]:
    """The one move ``(axis, angle)`` (horizontal gripper-frame axis, radians) that takes the
    camera from ``rotation`` to the view direction ``direction`` (object coordinates):
    ``Rot(axis, angle) @ rotation`` has view direction ``direction``. ``(None, 0)`` when the
    camera is already there."""
    q = np.asarray(rotation) @ (np.asarray(direction, dtype=float) / np.linalg.norm(direction))
    c = np.cross(q, E_Z)  # horizontal: its z component is zero
    s = float(np.linalg.norm(c))
    angle = math.atan2(s, float(q[2]))
    if s < 1e-15:
        if q[2] > 0:
            return None, 0.0
        return np.array([1.0, 0.0, 0.0]), math.pi  # the opposite view: any horizontal axis
    axis = c / s
    axis[2] = 0.0
    return axis / np.linalg.norm(axis), angle


def in_plane_angle(m: np.ndarray) -> float:
    """The spin about ``Z_g`` of a rotation that (nearly) keeps ``e_z``: the angle of its
    top-left 2 × 2 block."""
    return math.atan2(float(m[1, 0] - m[0, 1]), float(m[0, 0] + m[1, 1]))


def _orthonormal_tangent(d: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    a = np.array([1.0, 0.0, 0.0]) if abs(d[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = a - (a @ d) * d
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(d, e1)


def _rotation_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The rotation along the great circle taking unit ``a`` to unit ``b``."""
    c = np.cross(a, b)
    s = float(np.linalg.norm(c))
    if s < 1e-15:
        return np.eye(3) if a @ b > 0 else rotation_about(_orthonormal_tangent(a)[0], math.pi)
    return rotation_about(c, math.atan2(s, float(a @ b)))


class Chart:
    """The tangent plane of the view sphere at view direction ``center`` (object coordinates):
    logarithm :meth:`coords`, exponential :meth:`direction`, and the exact gradient of any
    view moved into it (:meth:`gradient`). Distances are angles in radians."""

    def __init__(self, center: np.ndarray) -> None:
        c = np.asarray(center, dtype=float)
        self.center = c / np.linalg.norm(c)
        self.e1, self.e2 = _orthonormal_tangent(self.center)

    def coords(self, d: np.ndarray) -> np.ndarray:
        d = np.asarray(d, dtype=float)
        cos = float(np.clip(d @ self.center, -1.0, 1.0))
        t = d - cos * self.center
        s = float(np.linalg.norm(t))
        if s < 1e-15:
            return np.zeros(2)
        angle = math.atan2(s, cos)
        return angle * np.array([t @ self.e1, t @ self.e2]) / s

    def direction(self, r: np.ndarray) -> np.ndarray:
        r = np.asarray(r, dtype=float)
        a = float(np.linalg.norm(r))
        if a < 1e-15:
            return self.center.copy()
        u = (r[0] * self.e1 + r[1] * self.e2) / a
        return math.cos(a) * self.center + math.sin(a) * u

    def gradient(self, rotation: np.ndarray, gradient: np.ndarray) -> np.ndarray:
        """The view's exact gradient ``gradient`` (gripper frame of ``rotation``) as a tangent
        vector in this chart: ∂δ/∂r at that view, moved here along the great circle."""
        rot = np.asarray(rotation, dtype=float)
        d = rot[2, :]
        t = np.cross(d, rot.T @ np.asarray(gradient, dtype=float).reshape(3))
        t = _rotation_between(d, self.center) @ t
        return np.array([t @ self.e1, t @ self.e2])


def check_rotation(r: Any) -> np.ndarray:
    """``r`` as a proper 3 × 3 rotation matrix, or :class:`InvalidInputError`."""
    m = np.asarray(r, dtype=float)
    if m.shape != (3, 3) or not np.all(np.isfinite(m)):
        raise InvalidInputError(f"rotation must be a finite 3 x 3 matrix, got shape {m.shape}")
    if np.abs(m.T @ m - np.eye(3)).max() > 1e-6 or abs(np.linalg.det(m) - 1.0) > 1e-6:
        raise InvalidInputError("rotation must be a proper rotation matrix (RᵀR = I, det R = +1)")
    return m.copy()
