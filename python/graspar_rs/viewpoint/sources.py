"""View sources: what the loop looks through and moves (design note §5).

:class:`ViewSource` states everything the loop calls on a source. Two are provided: a mesh
(:class:`MeshViewSource`, the exact orthographic silhouette and rim depth: simulation) and a
pair of callables around a real camera and robot (:class:`CallbackViewSource`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Optional, Protocol, Tuple, Union, runtime_checkable

import numpy as np

from .._core import (
    Contacts3D,
    Contour,
    Grasp2D,
    InvalidInputError,
    Mesh,
    Silhouette,
    contacts_3d,
    contacts_at_depths,
    silhouette,
)
from ..meshes import as_mesh  # any object with vertices and faces (a trimesh.Trimesh)
from .rotations import check_rotation, rotation_about

__all__ = ["CallbackViewSource", "MeshViewSource", "Observation", "ResettableViewSource", "ViewSource"]


@dataclass
class Observation:
    """What a view source sees in one view.

    Parameters
    ----------
    contour : Contour
        The object's contour in gripper-plane coordinates (the caller's units).
    depth : callable
        ``depth(points)`` takes a (k, 2) array of plane points and returns their k rim depths
        along ``Z_g`` (toward the object), same units.
    silhouette : Silhouette, optional
        The exact silhouette, for mesh sources; :meth:`contacts` then uses it.
    image : numpy.ndarray, optional
        The mask or grey image the contour was taken from, for sources that have one.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource
    >>> seen = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5)).observe()
    >>> round(seen.contour.area, 1), seen.depth(np.array([[3.0, 0.0]])).shape
    (18.8, (1,))
    """

    contour: Contour
    depth: Callable[[np.ndarray], np.ndarray]
    silhouette: Optional[Silhouette] = None
    image: Optional[np.ndarray] = None

    def contacts(self, grasp: Grasp2D) -> Contacts3D:
        """The three rim contacts behind ``grasp`` (design note §4, "Contacts").

        Each contact is the 2D contact lifted to its rim depth, with the horizontal 2D normal and
        the horizontal direction from the finger toward the grasp centre; the grasp's centre and
        δ are kept.

        Parameters
        ----------
        grasp : Grasp2D
            A grasp planned on :attr:`contour`.

        Returns
        -------
        Contacts3D
            The contacts F1, F2, F3 in the gripper frame.

        Raises
        ------
        InvalidInputError
            The depth function does not give 3 finite depths.
        ContactError
            Degenerate contacts.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource
        >>> seen = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5)).observe()
        >>> grasp = gr.plan_2d(seen.contour, gr.Gripper(4.0, 0.5)).best
        >>> seen.contacts(grasp).points.shape
        (3, 3)
        """
        if self.silhouette is not None:
            return contacts_3d(grasp, self.silhouette)
        xy = np.asarray(grasp.contacts, dtype=float)
        z = np.asarray(self.depth(xy), dtype=float).reshape(-1)
        if z.shape != (3,) or not np.all(np.isfinite(z)):
            raise InvalidInputError(f"the depth function must give 3 finite depths for the 3 contacts, got {z!r}")
        return contacts_at_depths(grasp, z)


@runtime_checkable
class ViewSource(Protocol):
    """Everything the loop calls on a source.

    - ``observe() -> Observation``: look at the object from the current view. It may raise
      (any :class:`Exception`: a contour that cannot be fitted, a camera that returned
      nothing); the loop then observes again up to ``retries`` times and, if the view still
      fails, records the error and carries on from another view. It never stops the loop.
    - ``rotate(axis, angle) -> None``: turn the object by ``angle`` radians about the
      horizontal gripper-frame unit ``axis`` relative to the camera, ``R ← Rot(axis, angle)·R``
      (a camera orbiting a fixed object makes the opposite move). An exception here ends the
      run with reason ``"view_failed"`` (the camera is somewhere unknown).

    Optional, looked up with ``getattr`` (see :class:`ResettableViewSource`): ``reset(rotation)``,
    called by ``run(initial_rotation)``, and ``rotation``, the current object → gripper
    orientation, recorded in each :class:`View` when present. The loop keeps its own record
    of the moves it made, so a source without ``rotation`` loses nothing but that record.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewSource
    >>> isinstance(MeshViewSource(gr.shapes.cuboid(1.0, 2.0, 3.0)), ViewSource)
    True
    """

    def observe(self) -> Observation:
        """Look at the object from the current view.

        Returns
        -------
        Observation
            The contour in gripper-plane coordinates and the rim depth.
        """
        ...

    def rotate(self, axis: np.ndarray, angle: float) -> None:
        """Turn the object by ``angle`` about the horizontal gripper-frame unit ``axis``.

        Relative to the camera: ``R ← Rot(axis, angle) · R``.

        Parameters
        ----------
        axis : numpy.ndarray, shape (3,)
            Horizontal unit axis, gripper frame.
        angle : float
            Turn, radians.
        """
        ...


@runtime_checkable
class ResettableViewSource(ViewSource, Protocol):
    """A source that can be put at a given orientation and reports its orientation.

    ``rotation`` is the current orientation (object → gripper, (3, 3)); ``reset(rotation)``
    puts the object there. :meth:`ViewpointLoop.run` with an initial rotation needs it.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> from graspar_rs.viewpoint import CallbackViewSource, MeshViewSource, ResettableViewSource
    >>> isinstance(MeshViewSource(gr.shapes.cuboid(1.0, 2.0, 3.0)), ResettableViewSource)
    True
    >>> isinstance(CallbackViewSource(lambda: None, lambda a, b: None), ResettableViewSource)
    False
    """

    rotation: np.ndarray

    def reset(self, rotation: Any) -> None:
        """Put the object at ``rotation`` (object → gripper).

        Parameters
        ----------
        rotation : array_like, shape (3, 3)
            The orientation to start from.
        """
        ...


class MeshViewSource:
    """Simulation: the exact orthographic silhouette of a mesh and its rim depth.

    Parameters
    ----------
    mesh : Mesh or mesh-like
        The object, in its own frame and units: a :class:`graspar_rs.Mesh` or anything with
        ``vertices`` and ``faces`` (a ``trimesh.Trimesh``), converted once by
        :func:`graspar_rs.as_mesh`.
    rotation : array_like, shape (3, 3), optional
        Current orientation R, object → gripper; default the identity (the camera looks
        along the object's +z).
    smoothing : float, optional
        Passed to :meth:`Silhouette.contour` (target RMS distance, mesh units).
    control_points : int, optional
        Passed to :meth:`Silhouette.contour`.

    Attributes
    ----------
    rotation : numpy.ndarray, shape (3, 3)
        The current orientation, object → gripper.

    Raises
    ------
    InvalidInputError
        ``mesh`` is neither a :class:`graspar_rs.Mesh` nor has ``vertices`` and ``faces``,
        or ``rotation`` is not a rotation.
    MeshError
        The mesh-like object's arrays are not a valid mesh.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource
    >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5))
    >>> source.rotate(np.array([1.0, 0.0, 0.0]), np.pi / 2)
    >>> round(source.observe().contour.area, 1)
    14.1
    """

    def __init__(
        self,
        mesh: Mesh,
        rotation: Optional[Any] = None,
        *,
        smoothing: Optional[float] = None,
        control_points: Optional[int] = None,
    ) -> None:
        self.mesh = as_mesh(mesh)
        self.rotation = np.eye(3) if rotation is None else check_rotation(rotation)
        self.smoothing = smoothing
        self.control_points = control_points

    def observe(self) -> Observation:
        """Look at the mesh from the current view.

        Returns
        -------
        Observation
            The silhouette's contour (gripper plane), its rim depth and the silhouette itself.

        Raises
        ------
        MeshError
            The mesh covers no area in this view.
        ContourError
            The outline cannot be fitted.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource
        >>> MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5)).observe().silhouette.pieces
        1
        """
        sil = silhouette(self.mesh, self.rotation)
        contour = sil.contour(self.smoothing, control_points=self.control_points)
        return Observation(contour=contour, depth=lambda p: np.atleast_1d(sil.depth_at(p)), silhouette=sil)

    def rotate(self, axis: np.ndarray, angle: float) -> None:
        """Turn the object by ``angle`` about the gripper-frame ``axis``: ``R ← Rot(axis, angle) · R``.

        Parameters
        ----------
        axis : array_like, shape (3,)
            Rotation axis in the gripper frame (the loop passes horizontal unit axes).
        angle : float
            Turn, radians.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, view_direction
        >>> source = MeshViewSource(gr.shapes.cuboid(1.0, 2.0, 3.0))
        >>> source.rotate(np.array([1.0, 0.0, 0.0]), np.pi / 2)
        >>> np.round(view_direction(source.rotation), 6).tolist()
        [0.0, 1.0, 0.0]
        """
        self.rotation = rotation_about(axis, angle) @ self.rotation

    def reset(self, rotation: Any) -> None:
        """Put the object at orientation ``rotation`` (object → gripper).

        Parameters
        ----------
        rotation : array_like, shape (3, 3)
            The new orientation.

        Raises
        ------
        InvalidInputError
            ``rotation`` is not a rotation.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource
        >>> source = MeshViewSource(gr.shapes.cuboid(1.0, 2.0, 3.0))
        >>> source.reset(np.eye(3))
        >>> source.rotation.tolist() == np.eye(3).tolist()
        True
        """
        self.rotation = check_rotation(rotation)


Depth = Union[Callable[[np.ndarray], np.ndarray], np.ndarray, float]


class CallbackViewSource:
    """A real camera on a robot, through two callables.

    Parameters
    ----------
    observe : callable
        ``observe()`` returns ``(view, depth)``.

        - ``view``: a :class:`Contour`, an (N, 2) float array of outline points in
          gripper-plane units, a 2D bool array (a mask) or a 2D numeric array (a grey image).
          Masks and images are turned into contours with ``pixel_size``, ``origin``,
          ``threshold`` and ``bright_object``: pixel (row, col) sits at
          ``origin + (col, row) · pixel_size`` (see :meth:`Contour.from_mask`).
        - ``depth``: the rim depth along ``Z_g`` of the object above plane points: a callable
          taking a (k, 2) array and returning k depths, a 2D depth image on the same pixel
          grid (sampled bilinearly), or a single number (one depth for every contact).
    rotate : callable
        ``rotate(axis, angle)`` must move the camera so that the object turns by ``angle``
        radians about the horizontal gripper-frame unit ``axis`` relative to the camera (for a
        camera orbiting a fixed object: ``Rot(axis, -angle)`` about the object's centre, in
        the camera's frame).
    pixel_size : float or (float, float), default 1.0
        Side of a square pixel, or ``(along columns, along rows)``, in plane units.
    origin : (float, float), default (0.0, 0.0)
        Plane position of the centre of pixel (0, 0).
    threshold : float, optional
        Grey level between background and object; ``None`` picks Otsu's threshold.
    bright_object : bool, optional
        Whether the object is brighter than the background; ``None`` decides from the border.
    smoothing : float, optional
        Target RMS distance of the outline to the spline, in plane units.
    control_points : int, optional
        Number of spline control points; ``None`` picks one.

    Raises
    ------
    InvalidInputError
        ``observe`` or ``rotate`` is not callable, or ``pixel_size`` is not positive and
        finite.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import CallbackViewSource
    >>> rows, cols = np.mgrid[:80, :80]
    >>> image = np.where((rows - 40) ** 2 + (cols - 40) ** 2 / 2.25 <= 400, 200, 20).astype(np.uint8)
    >>> source = CallbackViewSource(lambda: (image, 50.0), lambda axis, angle: None, pixel_size=0.5)
    >>> seen = source.observe()
    >>> round(seen.contour.area / (np.pi * 10 * 15), 2), seen.depth(np.zeros((3, 2))).tolist()
    (1.0, [50.0, 50.0, 50.0])
    """

    def __init__(
        self,
        observe: Callable[[], Tuple[Any, Depth]],
        rotate: Callable[[np.ndarray, float], None],
        *,
        pixel_size: Union[float, Tuple[float, float]] = 1.0,
        origin: Tuple[float, float] = (0.0, 0.0),
        threshold: Optional[float] = None,
        bright_object: Optional[bool] = None,
        smoothing: Optional[float] = None,
        control_points: Optional[int] = None,
    ) -> None:
        if not callable(observe) or not callable(rotate):
            raise InvalidInputError("CallbackViewSource needs two callables: observe() and rotate(axis, angle)")
        self._observe = observe
        self._rotate = rotate
        px = (float(pixel_size), float(pixel_size)) if np.isscalar(pixel_size) else tuple(map(float, pixel_size))  # type: ignore[arg-type]
        if len(px) != 2 or not all(math.isfinite(v) and v > 0 for v in px):
            raise InvalidInputError(f"pixel_size must be positive and finite, got {pixel_size!r}")
        self.pixel_size: Tuple[float, float] = (px[0], px[1])
        self.origin = (float(origin[0]), float(origin[1]))
        self.threshold = threshold
        self.bright_object = bright_object
        self.smoothing = smoothing
        self.control_points = control_points

    def observe(self) -> Observation:
        """Call ``observe()`` and turn its ``(view, depth)`` into an :class:`Observation`.

        Returns
        -------
        Observation
            The view's contour (gripper plane), its depth function and the image, if any.

        Raises
        ------
        InvalidInputError
            ``observe()`` did not return a pair, or returned a view or depth of an unusable kind.
        GraspError
            The view could not be made into a contour (e.g. :class:`ImageError`).

        Examples
        --------
        >>> import numpy as np
        >>> from graspar_rs.viewpoint import CallbackViewSource
        >>> t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
        >>> outline = np.c_[20 * np.cos(t), 15 * np.sin(t)]
        >>> source = CallbackViewSource(lambda: (outline, lambda p: np.zeros(len(p))), lambda a, b: None)
        >>> round(source.observe().contour.size, 1)
        17.3
        """
        got = self._observe()
        if not isinstance(got, tuple) or len(got) != 2:
            raise InvalidInputError("observe() must return a pair (view, depth)")
        view, depth = got
        image = None
        if isinstance(view, Contour):
            contour = view
        else:
            arr = np.asarray(view)
            if arr.ndim == 2 and arr.shape[1] == 2 and arr.dtype.kind == "f" and arr.shape[0] != 2:
                contour = Contour.from_points(arr, smoothing=self.smoothing, control_points=self.control_points)
            elif arr.ndim == 2 and arr.dtype == bool:
                image = arr
                contour = Contour.from_mask(
                    arr, pixel_size=self.pixel_size, origin=self.origin, smoothing=self.smoothing, control_points=self.control_points
                )
            elif arr.ndim == 2:
                image = arr
                contour = Contour.from_image(
                    arr,
                    threshold=self.threshold,
                    bright_object=self.bright_object,
                    pixel_size=self.pixel_size,
                    origin=self.origin,
                    smoothing=self.smoothing,
                    control_points=self.control_points,
                )
            else:
                raise InvalidInputError(
                    f"observe() returned a view of shape {arr.shape}: expected a Contour, (N, 2) points, a mask or an image"
                )
        return Observation(contour=contour, depth=self._depth_function(depth), image=image)

    def _depth_function(self, depth: Depth) -> Callable[[np.ndarray], np.ndarray]:
        if callable(depth):
            return lambda p: np.asarray(depth(np.asarray(p, dtype=float)), dtype=float).reshape(-1)
        arr = np.asarray(depth, dtype=float)
        if arr.ndim == 0:
            z0 = float(arr)
            if not math.isfinite(z0):
                raise InvalidInputError(f"depth must be finite, got {z0}")
            return lambda p: np.full(np.asarray(p).reshape(-1, 2).shape[0], z0)
        if arr.ndim != 2:
            raise InvalidInputError(f"a depth image must be 2D, got shape {arr.shape}")
        (px, py), (ox, oy) = self.pixel_size, self.origin
        h, w = arr.shape

        def sample(p: np.ndarray) -> np.ndarray:
            p = np.asarray(p, dtype=float).reshape(-1, 2)
            col = np.clip((p[:, 0] - ox) / px, 0.0, w - 1.0)
            row = np.clip((p[:, 1] - oy) / py, 0.0, h - 1.0)
            c0 = np.minimum(np.floor(col).astype(int), w - 2 if w > 1 else 0)
            r0 = np.minimum(np.floor(row).astype(int), h - 2 if h > 1 else 0)
            c1, r1 = np.minimum(c0 + 1, w - 1), np.minimum(r0 + 1, h - 1)
            fc, fr = col - c0, row - r0
            top = arr[r0, c0] * (1 - fc) + arr[r0, c1] * fc
            bot = arr[r1, c0] * (1 - fc) + arr[r1, c1] * fc
            return top * (1 - fr) + bot * fr

        return sample

    def rotate(self, axis: np.ndarray, angle: float) -> None:
        """Pass the move to ``rotate(axis, angle)``.

        Parameters
        ----------
        axis : array_like, shape (3,)
            Horizontal unit axis in the gripper frame (a copy is passed).
        angle : float
            Turn of the object relative to the camera, radians.

        Examples
        --------
        >>> import numpy as np
        >>> from graspar_rs.viewpoint import CallbackViewSource
        >>> moves = []
        >>> source = CallbackViewSource(lambda: None, lambda axis, angle: moves.append(angle))
        >>> source.rotate(np.array([1.0, 0.0, 0.0]), 0.1)
        >>> moves
        [0.1]
        """
        self._rotate(np.asarray(axis, dtype=float).copy(), float(angle))


