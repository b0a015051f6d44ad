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
from .._core import check_rotation as _core_check_rotation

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
    """Rotation matrix of ``angle`` about ``axis`` (Rodrigues' formula, right-handed).

    Parameters
    ----------
    axis : array_like, shape (3,)
        Rotation axis, any finite non-zero 3-vector (normalised here).
    angle : float
        Rotation angle, radians (counter-clockwise looking down the axis).

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The proper rotation matrix.

    Raises
    ------
    InvalidInputError
        A zero or non-finite axis, or a non-finite angle.

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.viewpoint import rotation_about
    >>> np.round(rotation_about([0.0, 0.0, 1.0], np.pi / 2) @ [1.0, 0.0, 0.0], 6).tolist()
    [0.0, 1.0, 0.0]
    """
    a = np.asarray(axis, dtype=float).reshape(3)
    n = float(np.linalg.norm(a))
    if not np.isfinite(n) or n == 0.0 or not math.isfinite(angle):
        raise InvalidInputError(f"rotation_about: axis must be a finite non-zero 3-vector and angle finite, got {axis!r}, {angle!r}")
    k = a / n
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * (K @ K)


def rotation_from_view(direction: Vector, up: Vector = (0.0, 0.0, 1.0)) -> np.ndarray:
    """The object → gripper rotation whose view direction is ``direction`` in object coordinates.

    The view direction is ``Z_g``, from the camera into the scene: ``R @ direction = e_z``.
    The camera sits at ``-direction`` on the view sphere. The turn about ``Z_g`` is fixed by
    ``up``: ``X_g`` is along ``up × direction``.

    Parameters
    ----------
    direction : array_like, shape (3,)
        View direction in object coordinates, finite and non-zero (normalised here).
    up : array_like, shape (3,), default (0, 0, 1)
        Object-frame vector that fixes the spin about the view; another axis is used when it
        is parallel to ``direction``.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        Rotation that takes object to gripper coordinates.

    Raises
    ------
    InvalidInputError
        A zero or non-finite ``direction``.

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.viewpoint import rotation_from_view
    >>> R = rotation_from_view([1.0, 0.0, 0.0])
    >>> np.round(R @ [1.0, 0.0, 0.0], 6).tolist()
    [0.0, 0.0, 1.0]
    """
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
    """Unit position of the camera on the view sphere, in object coordinates: ``-Rᵀ e_z``.

    Parameters
    ----------
    rotation : array_like, shape (3, 3)
        Rotation R that takes object to gripper coordinates.

    Returns
    -------
    numpy.ndarray, shape (3,)
        The camera's position on the unit sphere about the object.

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.viewpoint import camera_position
    >>> camera_position(np.eye(3)).tolist() == [0.0, 0.0, -1.0]
    True
    """
    return -np.asarray(rotation)[2, :].copy()


def view_direction(rotation: np.ndarray) -> np.ndarray:
    """The view direction in object coordinates, ``Rᵀ e_z`` (minus the camera position).

    Parameters
    ----------
    rotation : array_like, shape (3, 3)
        Rotation R that takes object to gripper coordinates.

    Returns
    -------
    numpy.ndarray, shape (3,)
        Unit vector from the camera into the scene, object frame.

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.viewpoint import view_direction
    >>> view_direction(np.eye(3)).tolist()
    [0.0, 0.0, 1.0]
    """
    return np.asarray(rotation)[2, :].copy()


def view_sphere_point(polar: float, azimuth: float) -> np.ndarray:
    """The unit vector at ``polar`` (from +z) and ``azimuth`` (about z).

    Parameters
    ----------
    polar : float
        Angle from the +z axis, radians.
    azimuth : float
        Angle about the z axis from +x, radians.

    Returns
    -------
    numpy.ndarray, shape (3,)
        ``(sin p cos a, sin p sin a, cos p)``.

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.viewpoint import view_sphere_point
    >>> np.round(view_sphere_point(np.pi / 2, 0.0), 6).tolist()
    [1.0, 0.0, 0.0]
    """
    return np.array([math.sin(polar) * math.cos(azimuth), math.sin(polar) * math.sin(azimuth), math.cos(polar)])


def camera_rotation(polar: float, azimuth: float) -> np.ndarray:
    """Object → gripper rotation for a camera at polar/azimuth angles on the view sphere.

    The camera sits at :func:`view_sphere_point` ``(polar, azimuth)`` in object coordinates
    and looks at the object's origin.

    Parameters
    ----------
    polar : float
        Camera's angle from the object's +z axis, radians.
    azimuth : float
        Camera's angle about the object's z axis, radians.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        Rotation that takes object to gripper coordinates.

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.viewpoint import camera_position, camera_rotation
    >>> np.round(camera_position(camera_rotation(np.pi / 2, 0.0)), 6).tolist()
    [1.0, 0.0, 0.0]
    """
    cam = view_sphere_point(polar, azimuth)
    return rotation_from_view(-cam, up=(0.0, 0.0, 1.0) if abs(cam[2]) < 0.999 else (1.0, 0.0, 0.0))


def horizontal_turn(rotation: np.ndarray, direction: np.ndarray) -> Tuple[Optional[np.ndarray], float]:
    """The one move that takes the camera from ``rotation`` to the view direction ``direction``.

    ``Rot(axis, angle) @ rotation`` has view direction ``direction``, with ``axis``
    horizontal in the gripper frame (zero z component), as the loop's camera moves are.

    Parameters
    ----------
    rotation : array_like, shape (3, 3)
        Current rotation, object → gripper.
    direction : array_like, shape (3,)
        Wanted view direction, object coordinates (normalised here).

    Returns
    -------
    axis : numpy.ndarray, shape (3,), or None
        Horizontal unit axis in the gripper frame; None when the camera is already there.
    angle : float
        Turn about ``axis``, radians, in [0, π]; 0 with ``axis`` None.

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.viewpoint import horizontal_turn, rotation_about, view_direction
    >>> axis, angle = horizontal_turn(np.eye(3), [0.0, 1.0, 1.0])
    >>> round(angle, 6) == round(np.pi / 4, 6)
    True
    >>> np.round(view_direction(rotation_about(axis, angle)), 6).tolist()
    [0.0, 0.707107, 0.707107]
    """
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
    """The spin about ``Z_g`` of a rotation that (nearly) keeps ``e_z``.

    Parameters
    ----------
    m : array_like, shape (3, 3)
        A rotation matrix.

    Returns
    -------
    float
        The angle of its top-left 2 × 2 block, radians in (−π, π].

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.viewpoint.rotations import in_plane_angle, rotation_about
    >>> round(in_plane_angle(rotation_about([0.0, 0.0, 1.0], 0.3)), 6)
    0.3
    """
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
    """The tangent plane of the view sphere at view direction ``center`` (object coordinates).

    Logarithm :meth:`coords`, exponential :meth:`direction`, and the exact gradient of any
    view moved into it (:meth:`gradient`). Distances are angles in radians.

    Parameters
    ----------
    center : array_like, shape (3,)
        View direction at the chart's centre, object coordinates (normalised here).

    Attributes
    ----------
    center : numpy.ndarray, shape (3,)
        The unit centre.
    e1, e2 : numpy.ndarray, shape (3,)
        Orthonormal tangent basis at the centre; ``e1 × e2 = center``.

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.viewpoint import Chart
    >>> chart = Chart([0.0, 0.0, 1.0])
    >>> r = chart.coords([0.0, np.sin(0.2), np.cos(0.2)])
    >>> round(float(np.linalg.norm(r)), 6)
    0.2
    >>> np.round(chart.direction(r), 6).tolist() == np.round([0.0, np.sin(0.2), np.cos(0.2)], 6).tolist()
    True
    """

    def __init__(self, center: np.ndarray) -> None:
        c = np.asarray(center, dtype=float)
        self.center = c / np.linalg.norm(c)
        self.e1, self.e2 = _orthonormal_tangent(self.center)

    def coords(self, d: np.ndarray) -> np.ndarray:
        """The chart coordinates of a view direction (the sphere's logarithm at the centre).

        Parameters
        ----------
        d : array_like, shape (3,)
            Unit view direction, object coordinates.

        Returns
        -------
        numpy.ndarray, shape (2,)
            ``angle · unit tangent direction`` in the basis (e1, e2), radians.

        Examples
        --------
        >>> from graspar_rs.viewpoint import Chart
        >>> Chart([0.0, 0.0, 1.0]).coords([0.0, 0.0, 1.0]).tolist()
        [0.0, 0.0]
        """
        d = np.asarray(d, dtype=float)
        cos = float(np.clip(d @ self.center, -1.0, 1.0))
        t = d - cos * self.center
        s = float(np.linalg.norm(t))
        if s < 1e-15:
            return np.zeros(2)
        angle = math.atan2(s, cos)
        return angle * np.array([t @ self.e1, t @ self.e2]) / s

    def direction(self, r: np.ndarray) -> np.ndarray:
        """The view direction at chart coordinates ``r`` (the sphere's exponential at the centre).

        Parameters
        ----------
        r : array_like, shape (2,)
            Chart coordinates, radians.

        Returns
        -------
        numpy.ndarray, shape (3,)
            Unit view direction, object coordinates.

        Examples
        --------
        >>> from graspar_rs.viewpoint import Chart
        >>> Chart([0.0, 0.0, 1.0]).direction([0.0, 0.0]).tolist()
        [0.0, 0.0, 1.0]
        """
        r = np.asarray(r, dtype=float)
        a = float(np.linalg.norm(r))
        if a < 1e-15:
            return self.center.copy()
        u = (r[0] * self.e1 + r[1] * self.e2) / a
        return math.cos(a) * self.center + math.sin(a) * u

    def gradient(self, rotation: np.ndarray, gradient: np.ndarray) -> np.ndarray:
        """A view's exact gradient as a tangent vector in this chart.

        ∂δ/∂r at the view of ``rotation`` (the 3-vector of :func:`graspar_rs.delta_gradient`,
        gripper frame of that view) becomes ``d × (Rᵀ g)`` and is moved here along the great
        circle.

        Parameters
        ----------
        rotation : array_like, shape (3, 3)
            The view's rotation, object → gripper.
        gradient : array_like, shape (3,)
            ∂δ/∂r in that view's gripper frame, δ units per radian.

        Returns
        -------
        numpy.ndarray, shape (2,)
            The gradient in the basis (e1, e2), δ units per radian.

        Examples
        --------
        >>> import numpy as np
        >>> from graspar_rs.viewpoint import Chart
        >>> Chart([0.0, 0.0, 1.0]).gradient(np.eye(3), [0.0, 0.0, 1.0]).tolist()
        [0.0, 0.0]
        """
        rot = np.asarray(rotation, dtype=float)
        d = rot[2, :]
        t = np.cross(d, rot.T @ np.asarray(gradient, dtype=float).reshape(3))
        t = _rotation_between(d, self.center) @ t
        return np.array([t @ self.e1, t @ self.e2])


def check_rotation(r: Any) -> np.ndarray:
    """``r`` as a proper 3 × 3 rotation matrix.

    Parameters
    ----------
    r : array_like, shape (3, 3)
        Candidate rotation.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        A float copy of ``r``.

    Raises
    ------
    InvalidInputError
        Not a finite 3 × 3 matrix, or not orthonormal with determinant +1 (to 1e-6).

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.viewpoint import check_rotation
    >>> check_rotation(np.eye(3)).shape
    (3, 3)
    >>> check_rotation(2 * np.eye(3))
    Traceback (most recent call last):
    ...
    graspar_rs.InvalidInputError: invalid parameter rotation: must be orthonormal (|RᵀR − I| = 3.000e0 > 1e-6)
    """
    # the compiled check, the one every view function makes
    return _core_check_rotation(r)
