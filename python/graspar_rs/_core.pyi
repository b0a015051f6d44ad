"""Type stubs for the native module graspar_rs._core (kept in step with src/python/)."""

import os
from typing import Dict, List, Optional, Protocol, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt
from typing_extensions import TypeAlias, final

__version__: str
#: default ``min_depth`` of the planner (relative to the contour's size)
DEFAULT_MIN_DEPTH: float
#: default ``flat_tolerance`` of the planner (relative to the contour's size)
DEFAULT_FLAT_TOLERANCE: float
# keep in step with the names the module adds (pyo3 builds __all__ from them)
__all__ = [
    "as_mesh",
    "ComputationError",
    "ContactError",
    "Contacts3D",
    "Contour",
    "CameraModel",
    "ContourError",
    "FileReadError",
    "Grasp2D",
    "GraspError",
    "Gripper",
    "ImageError",
    "Frame",
    "FramePlan",
    "ImageObject",
    "InvalidInputError",
    "Mesh",
    "MeshError",
    "Plan2D",
    "Rejected",
    "Silhouette",
    "__version__",
    "DEFAULT_FLAT_TOLERANCE",
    "DEFAULT_MIN_DEPTH",
    "algorithm1",
    "check_rotation",
    "grey_levels",
    "contacts_3d",
    "contacts_at_depths",
    "min_triangle_on_lines",
    "objects_from_image",
    "objects_from_labels",
    "objects_from_mask",
    "plan_2d",
    "plan_2d_batch",
    "plan_image",
    "plan_image_batch",
    "render_rgbd",
    "shape_cuboid",
    "shape_ellipsoid",
    "shape_icosphere",
    "shape_lumpy_sphere",
    "shape_mineral_cone",
    "shape_noisy_sphere",
    "shape_rock",
    "silhouette",
    "translational_escape",
    "RotationSettings",
    "RotationStep",
    "contact_matrix",
    "contact_rows",
    "delta_gradient",
    "direction_rows",
    "equality_rows",
    "grasp_matrix",
    "normal_matrix",
    "rotation_step",
]

_FloatArray: TypeAlias = npt.NDArray[np.float64]
_IntArray: TypeAlias = npt.NDArray[np.int64]
_ArrayLike: TypeAlias = npt.ArrayLike

class _MeshLike(Protocol):
    """Any mesh with vertex and face arrays, e.g. a ``trimesh.Trimesh``."""

    @property
    def vertices(self) -> _ArrayLike: ...
    @property
    def faces(self) -> _ArrayLike: ...
_PixelSize: TypeAlias = Union[float, Tuple[float, float]]

class GraspError(Exception):
    """Base of every error raised by graspar_rs."""

class InvalidInputError(GraspError, ValueError):
    """The input is unusable: wrong shape or dtype, NaN or infinity, a parameter out of range."""

class ContourError(InvalidInputError):
    """The points cannot make a contour: too few, collinear, self-intersecting, or the fitted spline crosses itself."""

class MeshError(InvalidInputError):
    """The mesh is unusable: no triangles, indices out of range, zero projected area."""

class ImageError(InvalidInputError):
    """The image or mask is unusable: empty, full, object cut by the border, too small."""

class ContactError(InvalidInputError):
    """The contacts are degenerate: coincident, collinear, zero normals, at the grasp centre."""

class FileReadError(GraspError, OSError):
    """A file could not be read or parsed."""

class ComputationError(GraspError, RuntimeError):
    """An iterative routine hit its cap or a computation failed numerically."""

@final
class Contour:
    """A closed counter-clockwise contour: a periodic cubic B-spline on ``x ∈ [0, 1)``.

    The parameter ``x`` is periodic (chord length, possibly remapped by adaptive knots) and
    increases counter-clockwise; the normal points into the object (the left normal of the
    tangent). Coordinates are the caller's plane units (e.g. mm, or pixels); nothing assumes
    a scale. Build one with :meth:`from_points`, :meth:`from_mask`, :meth:`from_image` or
    :meth:`from_control_points`; contours are immutable.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
    >>> round(contour.area, 3)
    8.796
    """

    @staticmethod
    def from_points(
        points: _ArrayLike,
        *,
        smoothing: Optional[float] = None,
        control_points: Optional[int] = None,
        adaptive_knots: bool = True,
        parameter_correction: int = 1,
        order: str = "xy",
    ) -> Contour:
        """Least-squares periodic cubic B-spline through an ordered closed polygon.

        Parameters
        ----------
        points : array_like, shape (N, 2) or (N, 1, 2)
            Ordered points of a closed outline in plane coordinates (the caller's units);
            a repeated closing point is dropped. Either orientation: the contour runs
            counter-clockwise. OpenCV's ``(N, 1, 2)`` contours are accepted as they are; a
            polygon of 3 to 7 vertices (a box's corners) is densified along its edges.
        smoothing : float, optional
            Target RMS distance between the points and the curve, in the points' units (the
            noise level). ``None`` (default) is a plain least-squares fit.
        control_points : int, optional
            Number of control points (at least 8); ``None`` picks one from the number of
            points.
        adaptive_knots : bool, default True
            Place knots more densely where the curve bends faster (the parameter stays a
            smooth monotone function of chord length; exactly chord length when False).
        parameter_correction : int, default 1
            Rounds of re-projecting the points onto the curve and refitting (capped).
        order : {"xy", "rc"}, default "xy"
            Column order of ``points``: ``"xy"`` (x then y: OpenCV, shapely) or ``"rc"``
            (row then column: scikit-image's ``find_contours``, numpy indices).

        Returns
        -------
        Contour
            The fitted contour.

        Raises
        ------
        ContourError
            Too few distinct points (fewer than 3), collinear or self-intersecting points,
            or a fit that crosses itself.
        InvalidInputError
            ``points`` is not an (N, 2) array of finite numbers, or a parameter is out of
            range.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
        >>> circle = gr.Contour.from_points(np.c_[5 * np.cos(t), 5 * np.sin(t)])
        >>> round(circle.size, 3), round(circle.length, 2)
        (5.0, 31.42)
        """

    @staticmethod
    def from_mask(
        mask: _ArrayLike,
        *,
        pixel_size: Optional[_PixelSize] = None,
        origin: Optional[Tuple[float, float]] = None,
        smoothing: Optional[float] = None,
        control_points: Optional[int] = None,
        min_area: int = 20,
        allow_border: bool = False,
        max_points: int = 500,
    ) -> Contour:
        """The contour of the largest object of a binary mask (nonzero pixels).

        Pixel (row, col) maps to the plane point ``origin + (col, row) · pixel_size``: the
        plane's x runs along the columns, y along the rows (downward in the image).

        Parameters
        ----------
        mask : array_like, shape (H, W)
            Binary image, bool or any real dtype; nonzero pixels are the object.
        pixel_size : float or (float, float), optional
            Side of a square pixel, or ``(along columns, along rows)``, in plane units
            (e.g. mm per pixel). Default 1: plane units are pixels.
        origin : (float, float), optional
            Plane position ``(x, y)`` of the centre of pixel (0, 0). Default ``(0, 0)``.
        smoothing : float, optional
            Target RMS distance of the boundary to the spline, in plane units; ``None`` is a
            plain least-squares fit.
        control_points : int, optional
            Number of spline control points; ``None`` picks one from the boundary.
        min_area : int, default 20
            Components of fewer pixels are speckle and ignored.
        allow_border : bool, default False
            Accept an object that touches the image border (its visible contour is then cut
            by the border, so it is not the object's).
        max_points : int, default 500
            At most this many boundary points go to the fit (longer boundaries are averaged
            down); 0 keeps every point.

        Returns
        -------
        Contour
            The contour of the largest object, in plane coordinates.

        Raises
        ------
        ImageError
            No object of at least ``min_area`` pixels, or the object touches the border and
            ``allow_border`` is False.
        ContourError
            The boundary cannot be fitted.
        InvalidInputError
            ``mask`` is not a 2-D array of a supported dtype, or a parameter is out of range.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> rows, cols = np.mgrid[:40, :60]
        >>> mask = (rows - 20) ** 2 / 100 + (cols - 30) ** 2 / 225 <= 1
        >>> contour = gr.Contour.from_mask(mask, pixel_size=0.5)
        >>> np.round(contour.area_centroid, 2).tolist()
        [15.0, 10.0]
        """

    @staticmethod
    def from_image(
        image: _ArrayLike,
        *,
        threshold: Optional[float] = None,
        bright_object: Optional[bool] = None,
        adaptive_window: Optional[int] = None,
        pixel_size: Optional[_PixelSize] = None,
        origin: Optional[Tuple[float, float]] = None,
        smoothing: Optional[float] = None,
        control_points: Optional[int] = None,
        min_area: int = 20,
        allow_border: bool = False,
        max_points: int = 500,
    ) -> Contour:
        """The contour of the largest object of a grey image, placed on the grey levels.

        The image is thresholded (Otsu's threshold by default; the object's polarity from the
        image border by default) and the boundary is placed at sub-pixel precision where the
        grey level crosses the threshold. Pixel (row, col) maps to the plane point
        ``origin + (col, row) · pixel_size``. A bool image is taken as a mask.

        Parameters
        ----------
        image : array_like, shape (H, W), (H, W, 3) or (H, W, 4)
            Grey image (uint8, uint16, int, float or bool), or an RGB(A) image turned grey by
            the BT.601 luma ``0.299 R + 0.587 G + 0.114 B`` in its own units.
        threshold : float, optional
            Grey level between background and object; ``None`` picks Otsu's threshold.
        bright_object : bool, optional
            Whether objects are brighter than the background. ``None`` decides by where the
            lumps are: the side whose nearly convex regions (solidity at least 0.75) of at
            least ``min_area`` pixels that do not touch the border hold more pixels is the
            object side (lumps on a belt, the stones of a dense pile); if neither, the border
            is taken to be mostly background.
        adaptive_window : int, optional
            A local threshold for uneven light: each pixel is compared with the mean of the
            square window of this many pixels around it (at least 3; a few times the largest
            object). ``threshold`` is then an offset from that mean.
        pixel_size : float or (float, float), optional
            Side of a square pixel, or ``(along columns, along rows)``, in plane units.
            Default 1.
        origin : (float, float), optional
            Plane position ``(x, y)`` of the centre of pixel (0, 0). Default ``(0, 0)``.
        smoothing : float, optional
            Target RMS distance of the boundary to the spline, in plane units.
        control_points : int, optional
            Number of spline control points; ``None`` picks one.
        min_area : int, default 20
            Components of fewer pixels are ignored.
        allow_border : bool, default False
            Accept an object that touches the image border.
        max_points : int, default 500
            At most this many boundary points go to the fit; 0 keeps every point.

        Returns
        -------
        Contour
            The contour of the largest object, in plane coordinates.

        Raises
        ------
        ImageError
            No object, an object cut by the border, or an image of one grey level.
        ContourError
            The boundary cannot be fitted.
        InvalidInputError
            ``image`` is not a 2-D array of a supported dtype, or a parameter is out of range.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> rows, cols = np.mgrid[:40, :60]
        >>> image = np.where((rows - 20) ** 2 / 100 + (cols - 30) ** 2 / 225 <= 1, 200, 30)
        >>> contour = gr.Contour.from_image(image.astype(np.uint8), pixel_size=0.5, origin=(-15.0, -10.0))
        >>> (np.round(contour.area_centroid, 2) + 0.0).tolist()  # + 0.0 turns -0.0 into 0.0
        [0.0, 0.0]
        """

    @staticmethod
    def from_control_points(control_points: _ArrayLike) -> Contour:
        """A contour from the control points of a uniform periodic cubic B-spline.

        Parameters
        ----------
        control_points : array_like, shape (M, 2)
            Control polygon in plane coordinates, at least 8 points, without a repeated
            closing point; a clockwise spline is reversed.

        Returns
        -------
        Contour
            The spline with these control points (no fit).

        Raises
        ------
        ContourError
            Collinear control points, or a curve that crosses itself.
        InvalidInputError
            ``control_points`` is not an (M, 2) array of finite numbers, or has fewer than 8
            rows.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> t = np.linspace(0, 2 * np.pi, 12, endpoint=False)
        >>> contour = gr.Contour.from_control_points(np.c_[np.cos(t), np.sin(t)])
        >>> contour.control_points.shape
        (12, 2)
        """

    def evaluate(self, x: Union[float, _ArrayLike]) -> _FloatArray:
        """Points C(x) of the contour.

        Parameters
        ----------
        x : float or array_like, shape (n,)
            Curve parameters, periodic with period 1.

        Returns
        -------
        numpy.ndarray
            Shape (2,) for a scalar ``x``, (n, 2) for an array; plane coordinates.

        Raises
        ------
        InvalidInputError
            ``x`` holds NaN or infinity.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
        >>> contour = gr.Contour.from_points(np.c_[5 * np.cos(t), 5 * np.sin(t)])
        >>> contour.evaluate([0.0, 0.25, 0.5]).shape
        (3, 2)
        """

    def tangent(self, x: Union[float, _ArrayLike]) -> _FloatArray:
        """Unit tangents, in the direction of increasing x (counter-clockwise).

        Parameters
        ----------
        x : float or array_like, shape (n,)
            Curve parameters, periodic with period 1.

        Returns
        -------
        numpy.ndarray
            Shape (2,) for a scalar ``x``, (n, 2) for an array.

        Raises
        ------
        InvalidInputError
            ``x`` holds NaN or infinity.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
        >>> contour = gr.Contour.from_points(np.c_[5 * np.cos(t), 5 * np.sin(t)])
        >>> np.round(contour.tangent(0.0), 3).tolist()
        [0.0, 1.0]
        """

    def normal(self, x: Union[float, _ArrayLike]) -> _FloatArray:
        """Unit inward normals (the left normal of the tangent, pointing into the object).

        Parameters
        ----------
        x : float or array_like, shape (n,)
            Curve parameters, periodic with period 1.

        Returns
        -------
        numpy.ndarray
            Shape (2,) for a scalar ``x``, (n, 2) for an array.

        Raises
        ------
        InvalidInputError
            ``x`` holds NaN or infinity.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
        >>> contour = gr.Contour.from_points(np.c_[5 * np.cos(t), 5 * np.sin(t)])
        >>> np.round(contour.normal(0.0), 3).tolist()
        [-1.0, 0.0]
        """

    def curvature(self, x: Union[float, _ArrayLike]) -> Union[float, _FloatArray]:
        """Signed curvature, in inverse plane units (positive where the contour is convex).

        Parameters
        ----------
        x : float or array_like, shape (n,)
            Curve parameters, periodic with period 1.

        Returns
        -------
        float or numpy.ndarray
            A float for a scalar ``x``, shape (n,) for an array.

        Raises
        ------
        InvalidInputError
            ``x`` holds NaN or infinity.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
        >>> contour = gr.Contour.from_points(np.c_[5 * np.cos(t), 5 * np.sin(t)])
        >>> round(contour.curvature(0.3), 3)
        0.2
        """

    def sample(self, n: int) -> _FloatArray:
        """``n`` points of the contour at the parameters ``k / n``, k = 0 … n − 1.

        Parameters
        ----------
        n : int
            Number of points, 1 to 10 000 000.

        Returns
        -------
        numpy.ndarray, shape (n, 2)
            Points in plane coordinates, counter-clockwise.

        Raises
        ------
        InvalidInputError
            ``n`` is out of range.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
        >>> contour = gr.Contour.from_points(np.c_[5 * np.cos(t), 5 * np.sin(t)])
        >>> contour.sample(8).shape
        (8, 2)
        """

    @property
    def length(self) -> float:
        """Perimeter, in plane units."""
    @property
    def area(self) -> float:
        """Enclosed area, in plane units squared (positive: counter-clockwise)."""
    @property
    def control_points(self) -> _FloatArray:
        """Control points of the spline, shape (M, 2), plane coordinates."""
    @property
    def fit_rms(self) -> float:
        """RMS distance of the fitted points to the curve, in plane units (0 for a contour made from control points)."""
    @property
    def smoothing(self) -> float:
        """Smoothing the fit used (target RMS distance, in the points' units).

        As asked, or more where a ragged outline had to be smoothed to give a simple curve;
        0 for a plain fit.
        """
    @property
    def area_centroid(self) -> _FloatArray:
        """Centroid of the enclosed area, shape (2,), plane coordinates."""
    @property
    def size(self) -> float:
        """Radius of the circle of equal area, in plane units (the scale of relative tolerances)."""
    def to_dict(self) -> Dict[str, object]:
        """This Contour as plain values, ready for ``json.dumps``.

        The dict holds its control points, the fit's RMS distance and smoothing (length, area and
        the rest follow from them).

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
        >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
        >>> sorted(contour.to_dict())
        ['control_points', 'fit_rms', 'smoothing', 'type', 'version']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> Contour:
        """A Contour from what :meth:`to_dict` returned (or its JSON read back).

        Validated as :meth:`from_control_points`; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        Contour
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).
        ContourError
            The control points do not make a simple closed curve.

        Examples
        --------
        >>> import json
        >>> import numpy as np, graspar_rs as gr
        >>> t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
        >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
        >>> gr.Contour.from_dict(json.loads(json.dumps(contour.to_dict(), allow_nan=False))) == contour
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

@final
class Gripper:
    """A three-finger parallel gripper.

    The three finger axes sit at 120° on a circle of radius δ about the grasp centre; the
    gripper reaches every δ between the closing radius R_c and the opening radius R_o.

    Parameters
    ----------
    open_radius : float
        Opening radius R_o: the largest finger-axis radius δ, in plane units.
    closed_radius : float
        Closing radius R_c: the smallest finger-axis radius δ, in plane units;
        0 ≤ R_c < R_o.
    finger_radius : float, default 0.0
        Radius r_f of the cylindrical fingers, in plane units. The planner puts the finger
        axes on the contour offset outward by r_f, so δ stays the finger-axis radius.

    Raises
    ------
    InvalidInputError
        A radius is negative, not finite, or ``closed_radius >= open_radius``.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> gripper = gr.Gripper(open_radius=30.0, closed_radius=5.0, finger_radius=2.0)
    >>> gripper.admits(12.0), gripper.admits(40.0)
    (True, False)
    """

    def __new__(cls, open_radius: float, closed_radius: float, finger_radius: float = 0.0) -> Gripper: ...
    @property
    def open_radius(self) -> float:
        """Opening radius R_o, in plane units."""
    @property
    def closed_radius(self) -> float:
        """Closing radius R_c, in plane units."""
    @property
    def finger_radius(self) -> float:
        """Finger radius r_f, in plane units."""
    def admits(self, delta: float) -> bool:
        """Whether the gripper reaches a finger-axis radius: R_c ≤ δ ≤ R_o.

        Parameters
        ----------
        delta : float
            Finger-axis radius δ, in plane units.

        Returns
        -------
        bool
            True when ``closed_radius <= delta <= open_radius``.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> gr.Gripper(3.0, 0.5).admits(1.0)
        True
        """
    def to_dict(self) -> Dict[str, object]:
        """This Gripper as plain values, ready for ``json.dumps``.

        The dict holds its three radii.

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> gripper = gr.Gripper(30.0, 5.0, 2.0)
        >>> sorted(gripper.to_dict())
        ['closed_radius', 'finger_radius', 'open_radius', 'type', 'version']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> Gripper:
        """A Gripper from what :meth:`to_dict` returned (or its JSON read back).

        Validated as the constructor; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        Gripper
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).

        Examples
        --------
        >>> import json
        >>> import graspar_rs as gr
        >>> gripper = gr.Gripper(30.0, 5.0, 2.0)
        >>> gr.Gripper.from_dict(json.loads(json.dumps(gripper.to_dict(), allow_nan=False))) == gripper
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

@final
class Grasp2D:
    """A grasp at the bottom of one bowl of the δ(θ) landscape.

    Finger i sits at ``center + delta · (cos(theta + a_i), sin(theta + a_i))`` with
    ``a = (π, π/3, −π/3)`` for F1, F2, F3: at θ = 0, F1 is at (−δ, 0) and the gripper's
    X_g points away from F1. Positions are plane coordinates, lengths plane units, angles
    radians. Grasps come from :func:`plan_2d` (:attr:`Plan2D.grasps`) or :func:`algorithm1`.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t) + 0.3 * np.cos(2 * t), 1.4 * np.sin(t)])
    >>> grasp = gr.plan_2d(contour, gr.Gripper(3.0, 0.5)).best
    >>> grasp.kind, round(grasp.delta, 3), grasp.fingers.shape
    ('feasible', 1.496, (3, 2))
    """

    @property
    def center(self) -> _FloatArray:
        """Centre c of the grasp (of the finger-axis circle), shape (2,), plane coordinates."""
    @property
    def theta(self) -> float:
        """Orientation θ in [0, 2π/3), radians (the fingers are identical, so θ is taken modulo 2π/3)."""
    @property
    def delta(self) -> float:
        """Opening radius δ of the finger axes (distance of each axis from the centre), plane units."""
    @property
    def contacts(self) -> _FloatArray:
        """Contact points on the contour, shape (3, 2), rows F1, F2, F3, plane coordinates."""
    @property
    def fingers(self) -> _FloatArray:
        """Finger axis positions, shape (3, 2), rows F1, F2, F3, plane coordinates.

        Equal to :attr:`contacts` for a gripper without finger radius; otherwise each axis is
        r_f from its contact, outward along the normal.
        """
    @property
    def params(self) -> _FloatArray:
        """Contour parameters x of the contacts, shape (3,), in [0, 1)."""
    @property
    def normals(self) -> _FloatArray:
        """Inward unit normals of the contour at the contacts, shape (3, 2)."""
    @property
    def kind(self) -> str:
        """``'feasible'`` (no translational escape: a stable grasp) or ``'trap'``."""
    @property
    def escape(self) -> bool:
        """Whether the object escapes by pure translation (the three normals fit in a closed half-plane)."""
    @property
    def concurrency(self) -> float:
        """Scale-free |det Z| of Proposition 1: about 0 when the three normal lines meet in one point."""
    @property
    def basin(self) -> Tuple[float, float]:
        """θ range (lo, hi), radians, of the orientations that slide into this bottom."""
    @property
    def depth(self) -> float:
        """δ barrier to leave the bowl, plane units (NaN where unknown, as from :func:`algorithm1`)."""
    @property
    def within_limits(self) -> bool:
        """Whether R_c ≤ δ ≤ R_o for the gripper planned with."""
    @property
    def branch(self) -> int:
        """Index of the branch of inscribed triangles the grasp lies on."""
    @property
    def theta_range(self) -> Tuple[float, float]:
        """θ interval (lo, hi), radians, around theta over which δ stays within the plan's delta_tolerance.

        The orientations that are as good as theta.
        """
    @property
    def orientation_free(self) -> bool:
        """Whether every orientation is as good (theta_range spans the period 2π/3)."""
    @property
    def holds_centroid(self) -> bool:
        """Whether the contact triangle contains the outline's area centroid."""
    @property
    def quality(self) -> float:
        """Ranking score in [0, 1]: basin share of the period times depth / (depth + 0.01 δ)."""
    def to_dict(self) -> Dict[str, object]:
        """This Grasp2D as plain values, ready for ``json.dumps``.

        The dict holds every attribute but the derived ``orientation_free``; ``kind`` as
        ``'feasible'`` or ``'trap'``.

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
        >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
        >>> grasp = gr.plan_2d(contour, gr.Gripper(3.0, 0.5)).best
        >>> sorted(grasp.to_dict())
        ['basin', 'branch', 'center', 'concurrency', 'contacts', 'delta', 'depth', 'escape', 'fingers', 'holds_centroid', 'kind', 'normals', 'params', 'quality', 'theta', 'theta_range', 'type', 'version', 'within_limits']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> Grasp2D:
        """A Grasp2D from what :meth:`to_dict` returned (or its JSON read back).

        Validated as its fields' kinds; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        Grasp2D
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).

        Examples
        --------
        >>> import json
        >>> import numpy as np, graspar_rs as gr
        >>> t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
        >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
        >>> grasp = gr.plan_2d(contour, gr.Gripper(3.0, 0.5)).best
        >>> gr.Grasp2D.from_dict(json.loads(json.dumps(grasp.to_dict(), allow_nan=False))) == grasp
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

@final
class Plan2D:
    """The result of :func:`plan_2d`: every bowl bottom, ranked, and the δ(θ) landscape.

    ``len(plan)`` is the number of grasps.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t) + 0.3 * np.cos(2 * t), 1.4 * np.sin(t)])
    >>> plan = gr.plan_2d(contour, gr.Gripper(3.0, 0.5))
    >>> len(plan), plan.branches, plan.best.kind
    (2, 1, 'feasible')
    """

    @property
    def grasps(self) -> Tuple[Grasp2D, ...]:
        """Every bowl bottom (feasible grasps and traps), best first."""
    @property
    def best(self) -> Optional[Grasp2D]:
        """The first feasible grasp within the gripper's limits, or None."""
    @property
    def landscape(self) -> Tuple[_FloatArray, _FloatArray, _IntArray]:
        """``(theta, delta, branch)`` arrays of the traced landscape: θ in radians, δ in plane units, branch indices."""
    @property
    def branches(self) -> int:
        """Number of branches of inscribed triangles."""
    @property
    def delta_tolerance(self) -> float:
        """δ tolerance of the grasps' theta_range, in the contour's units."""
    def __len__(self) -> int: ...
    def to_dict(self) -> Dict[str, object]:
        """This Plan2D as plain values, ready for ``json.dumps``.

        The dict holds every grasp (:meth:`Grasp2D.to_dict`), the landscape (``theta``, ``delta``,
        ``branch`` lists), ``branches`` and ``delta_tolerance``.

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
        >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
        >>> plan = gr.plan_2d(contour, gr.Gripper(3.0, 0.5))
        >>> sorted(plan.to_dict())
        ['branches', 'delta_tolerance', 'grasps', 'landscape', 'type', 'version']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> Plan2D:
        """A Plan2D from what :meth:`to_dict` returned (or its JSON read back).

        Validated as its grasps and a landscape of equal-length lists; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        Plan2D
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).

        Examples
        --------
        >>> import json
        >>> import numpy as np, graspar_rs as gr
        >>> t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
        >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
        >>> plan = gr.plan_2d(contour, gr.Gripper(3.0, 0.5))
        >>> gr.Plan2D.from_dict(json.loads(json.dumps(plan.to_dict(), allow_nan=False))) == plan
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

@final
class Contacts3D:
    """Three rim contacts (finger order F1, F2, F3) in the gripper frame.

    Coordinates are the gripper frame: Z_g along the fingers, pointing down toward the
    object (z is the rim depth), X_g away from F1, in the caller's units. Usually made by
    :func:`contacts_3d` from a 2D grasp and a silhouette.

    Parameters
    ----------
    points : array_like, shape (3, 3)
        Contact points p_i.
    normals : array_like, shape (3, 3)
        Horizontal (z = 0) inward unit normals n_i of the object at the contacts.
    directions : array_like, shape (3, 3)
        Horizontal unit directions dir_i from each finger toward the grasp centre.
    center : array_like, shape (2,), optional
        Grasp centre in the gripper plane; given together with ``delta``, it replaces the
        centre derived from the contacts (e.g. the 2D plan's).
    delta : float, optional
        Finger-axis radius δ, in the caller's units; given together with ``center``.

    Raises
    ------
    ContactError
        Coincident or collinear contacts, zero normals, a contact at the grasp centre.
    InvalidInputError
        An array of the wrong shape or with NaN or infinity, or only one of ``center`` and
        ``delta``.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> points = [[1.0, 0.0, 0.0], [-0.5, 0.866, 0.0], [-0.5, -0.866, 0.0]]
    >>> normals = [[-1.0, 0.0, 0.0], [0.5, -0.866, 0.0], [0.5, 0.866, 0.0]]
    >>> contacts = gr.Contacts3D(points, normals, normals)
    >>> round(contacts.delta, 3)
    1.0
    """

    def __new__(
        cls,
        points: _ArrayLike,
        normals: _ArrayLike,
        directions: _ArrayLike,
        *,
        center: Optional[_ArrayLike] = None,
        delta: Optional[float] = None,
    ) -> Contacts3D: ...
    @property
    def points(self) -> _FloatArray:
        """Contact points, shape (3, 3), gripper frame."""
    @property
    def normals(self) -> _FloatArray:
        """Horizontal inward unit normals, shape (3, 3)."""
    @property
    def directions(self) -> _FloatArray:
        """Horizontal unit directions toward the grasp centre, shape (3, 3)."""
    @property
    def center(self) -> _FloatArray:
        """Grasp centre in the gripper plane, shape (2,)."""
    @property
    def delta(self) -> float:
        """Finger-axis radius δ, in the caller's units."""
    def to_dict(self) -> Dict[str, object]:
        """This Contacts3D as plain values, ready for ``json.dumps``.

        The dict holds the points, unit normals and directions, the grasp centre and δ.

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
        >>> contacts = gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view)
        >>> sorted(contacts.to_dict())
        ['center', 'delta', 'directions', 'normals', 'points', 'type', 'version']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> Contacts3D:
        """A Contacts3D from what :meth:`to_dict` returned (or its JSON read back).

        Validated as the constructor; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        Contacts3D
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).
        ContactError
            Degenerate contacts, or normals and directions that are not horizontal unit vectors.

        Examples
        --------
        >>> import json
        >>> import numpy as np, graspar_rs as gr
        >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
        >>> contacts = gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view)
        >>> gr.Contacts3D.from_dict(json.loads(json.dumps(contacts.to_dict(), allow_nan=False))) == contacts
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

def plan_2d(
    contour: Contour, gripper: Gripper, *, min_depth: float = 1e-6, flat_tolerance: float = 1e-5
) -> Plan2D:
    """Plans every bowl of the contour for the gripper.

    Traces every branch of the equilateral triangles inscribed in the contour (offset
    outward by the finger radius), finds every bowl of δ(θ), refines each bottom, classifies
    it (feasible or trap by the translational-escape test), applies the gripper's limits and
    ranks the grasps.

    Parameters
    ----------
    contour : Contour
        The object's contour in plane coordinates (the caller's units).
    gripper : Gripper
        The gripper, in the same units.
    min_depth : float, default 1e-6
        Bowls shallower than this, relative to the contour's size (the radius of the circle
        of equal area), are merged into their neighbours.
    flat_tolerance : float, default 1e-5
        δ differences below this, relative to the contour's size, count as equal when a
        grasp's ``theta_range`` is measured.

    Returns
    -------
    Plan2D
        Every bowl bottom, best first, and the δ(θ) landscape.

    Raises
    ------
    InvalidInputError
        A tolerance is negative or not finite.
    ComputationError
        Tracing hit its step cap, or the continuation stalled.
    ContourError
        The contour offset by the finger radius cannot be fitted.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t) + 0.3 * np.cos(2 * t), 1.4 * np.sin(t)])
    >>> plan = gr.plan_2d(contour, gr.Gripper(open_radius=3.0, closed_radius=0.5))
    >>> best = plan.best
    >>> best.kind, round(best.delta, 3), round(best.theta, 3)
    ('feasible', 1.496, 0.0)
    """

def plan_2d_batch(
    contours: Sequence[Contour],
    gripper: Gripper,
    *,
    min_depth: float = 1e-6,
    flat_tolerance: float = 1e-5,
    threads: int = 0,
    errors: str = "raise",
) -> List[Union[Plan2D, GraspError]]:
    """Plans many contours on all cores with the GIL released.

    Results are in input order and equal to serial :func:`plan_2d` calls.

    Parameters
    ----------
    contours : sequence of Contour
        The contours, each in plane coordinates.
    gripper : Gripper
        The gripper, in the contours' units.
    min_depth : float, default 1e-6
        As in :func:`plan_2d`.
    flat_tolerance : float, default 1e-5
        As in :func:`plan_2d`.
    threads : int, default 0
        Worker threads; 0 uses every core.
    errors : {'raise', 'return'}, default 'raise'
        ``'raise'`` raises the first failure (its message names the contour's index);
        ``'return'`` puts the exception object in that slot instead.

    Returns
    -------
    list of Plan2D or GraspError
        One entry per contour, in input order.

    Raises
    ------
    InvalidInputError
        ``threads`` is negative or ``errors`` is neither ``'raise'`` nor ``'return'``.
    GraspError
        With ``errors='raise'``, the first failure of :func:`plan_2d`.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    >>> contours = [gr.Contour.from_points(np.c_[a * np.cos(t), np.sin(t)]) for a in (1.5, 2.0)]
    >>> plans = gr.plan_2d_batch(contours, gr.Gripper(3.0, 0.5))
    >>> [len(p) for p in plans]
    [2, 2]
    """

def algorithm1(contour: Contour, gripper: Gripper, eps: float = 1e-9) -> Optional[Grasp2D]:
    """The paper's Algorithm 1: a bisection over finger 1's contour parameter.

    Kept for reproduction: it returns one bowl bottom (or none), while :func:`plan_2d` gives
    every bowl. The grasp's ``depth`` is NaN and its ``quality`` 0 (not measured).

    Parameters
    ----------
    contour : Contour
        The object's contour in plane coordinates.
    gripper : Gripper
        The gripper, in the same units.
    eps : float, default 1e-9
        Bisection tolerance on the parameter x, in (0, 0.1).

    Returns
    -------
    Grasp2D or None
        The bottom the bisection reaches, or None when it finds none.

    Raises
    ------
    InvalidInputError
        ``eps`` is not in (0, 0.1).
    ContourError
        The contour offset by the finger radius cannot be fitted.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t) + 0.3 * np.cos(2 * t), 1.4 * np.sin(t)])
    >>> round(gr.algorithm1(contour, gr.Gripper(3.0, 0.5)).delta, 3)
    1.496
    """

def min_triangle_on_lines(points: _ArrayLike, normals: _ArrayLike) -> Tuple[float, float, _FloatArray]:
    """Minimum equilateral triangle with finger i on line i, through row i of points with normal row i of normals.

    The closed form of the design note (§3): line i is ``n_i · q = n_i · p_i``, and the
    triangle's vertex for finger F1, F2, F3 (row 0, 1, 2) lies on it. At a bowl bottom it
    gives back the grasp itself.

    Parameters
    ----------
    points : array_like, shape (3, 2)
        A point of each line (e.g. the contacts), rows F1, F2, F3, plane coordinates.
    normals : array_like, shape (3, 2)
        The lines' normals (e.g. the inward contact normals); need not be unit.

    Returns
    -------
    theta : float
        Orientation θ* of the minimum triangle, radians.
    delta : float
        Its finger-axis radius δ*, plane units.
    center : numpy.ndarray, shape (2,)
        Its centre, plane coordinates.

    Raises
    ------
    ContactError
        A zero normal, or no orientation is preferred (e.g. three parallel lines).
    InvalidInputError
        An array of the wrong shape or with NaN.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> a = np.array([np.pi, np.pi / 3, -np.pi / 3])
    >>> points = np.c_[np.cos(a), np.sin(a)]
    >>> theta, delta, center = gr.min_triangle_on_lines(points, -points)
    >>> round(theta, 6), round(delta, 6), np.round(center, 6).tolist()
    (0.0, 1.0, [0.0, 0.0])
    """

def translational_escape(normals: _ArrayLike) -> bool:
    """Whether the object escapes by pure translation given its inward contact normals.

    It escapes when some v ≠ 0 has n_i · v ≥ 0 for every normal, i.e. when the normals
    fit in a closed half-plane.

    Parameters
    ----------
    normals : array_like, shape (k, 2)
        Inward contact normals; need not be unit.

    Returns
    -------
    bool
        True when a translation frees the object.

    Raises
    ------
    ContactError
        No normals, or a zero normal.
    InvalidInputError
        An array of the wrong shape or with NaN.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> gr.translational_escape([[1.0, 0.0], [-0.5, 0.866], [-0.5, -0.866]])
    False
    >>> gr.translational_escape([[1.0, 0.0], [-1.0, 0.0]])
    True
    """

@final
class CameraModel:
    """A pinhole camera looking along the fingers (Z_g), focal lengths and principal point in pixels.

    The image must be free of lens distortion, the optical axis parallel to Z_g, and the
    object's contour at one depth Z. A pixel ``(u, v)`` = (column, row) back-projects at
    depth Z to the plane point ``((u − cx) Z / fx, (v − cy) Z / fy)``, measured from the
    optical axis; so the plane's x runs along the columns and y along the rows, and the
    pixel frame at depth Z has pixel size ``(Z / fx, Z / fy)``.

    Parameters
    ----------
    fx : float
        Focal length along the columns, pixels.
    fy : float
        Focal length along the rows, pixels.
    cx : float
        Principal point column, pixels.
    cy : float
        Principal point row, pixels.

    Raises
    ------
    InvalidInputError
        A focal length that is not finite and positive, or a principal point that is not
        finite.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> camera = gr.CameraModel(800.0, 800.0, 320.0, 240.0)
    >>> camera.frame(400.0)
    {'pixel_size': (0.5, 0.5), 'origin': (-160.0, -120.0)}
    """

    def __new__(cls, fx: float, fy: float, cx: float, cy: float) -> CameraModel: ...
    @property
    def fx(self) -> float:
        """Focal length along the columns, pixels."""
    @property
    def fy(self) -> float:
        """Focal length along the rows, pixels."""
    @property
    def cx(self) -> float:
        """Principal point column, pixels."""
    @property
    def cy(self) -> float:
        """Principal point row, pixels."""
    def pixel_size(self, depth: float) -> Tuple[float, float]:
        """(x, y) size of a pixel on the plane at ``depth``.

        Parameters
        ----------
        depth : float
            Distance Z of the plane along the optical axis, in plane units (e.g. mm).

        Returns
        -------
        (float, float)
            ``(depth / fx, depth / fy)``, plane units per pixel.

        Raises
        ------
        InvalidInputError
            ``depth`` is not finite and positive.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> gr.CameraModel(800.0, 800.0, 320.0, 240.0).pixel_size(400.0)
        (0.5, 0.5)
        """
    def origin(self, depth: float) -> Tuple[float, float]:
        """Plane position of pixel (0, 0)'s centre at ``depth``.

        Parameters
        ----------
        depth : float
            Distance Z of the plane along the optical axis, in plane units.

        Returns
        -------
        (float, float)
            ``(−cx · depth / fx, −cy · depth / fy)``, plane coordinates.

        Raises
        ------
        InvalidInputError
            ``depth`` is not finite and positive.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> gr.CameraModel(800.0, 800.0, 320.0, 240.0).origin(400.0)
        (-160.0, -120.0)
        """
    def frame(self, depth: float) -> Dict[str, Tuple[float, float]]:
        """``{'pixel_size': ..., 'origin': ...}`` at ``depth``, for the image functions' keywords.

        Parameters
        ----------
        depth : float
            Distance Z of the plane along the optical axis, in plane units.

        Returns
        -------
        dict
            ``pixel_size`` and ``origin`` as from :meth:`pixel_size` and :meth:`origin`; pass
            it as ``**camera.frame(depth)`` to :meth:`Contour.from_image` or
            :func:`plan_image`.

        Raises
        ------
        InvalidInputError
            ``depth`` is not finite and positive.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> gr.CameraModel(800.0, 800.0, 320.0, 240.0).frame(400.0)["pixel_size"]
        (0.5, 0.5)
        """
    def back_project(self, pixels: _ArrayLike, depth: float) -> _FloatArray:
        """Plane points at ``depth`` seen at the given pixels.

        Parameters
        ----------
        pixels : array_like, shape (N, 2)
            Pixel coordinates as (column, row), fractional allowed.
        depth : float
            Distance Z of the plane along the optical axis, in plane units.

        Returns
        -------
        numpy.ndarray, shape (N, 2)
            Plane points (x, y), measured from the optical axis.

        Raises
        ------
        InvalidInputError
            ``depth`` is not finite and positive, or a pixel coordinate is NaN or infinite
            (the message names the row).

        Examples
        --------
        >>> import graspar_rs as gr
        >>> camera = gr.CameraModel(800.0, 800.0, 320.0, 240.0)
        >>> camera.back_project([[320.0, 240.0], [420.0, 240.0]], 400.0).tolist()
        [[0.0, 0.0], [50.0, 0.0]]
        """
    def project(self, points: _ArrayLike, depth: float) -> _FloatArray:
        """Pixels at which plane points at ``depth`` are seen (the inverse of :meth:`back_project`).

        Parameters
        ----------
        points : array_like, shape (N, 2)
            Plane points (x, y), measured from the optical axis.
        depth : float
            Distance Z of the plane along the optical axis, in plane units.

        Returns
        -------
        numpy.ndarray, shape (N, 2)
            Pixel coordinates as (column, row).

        Raises
        ------
        InvalidInputError
            ``depth`` is not finite and positive, or a point is NaN or infinite.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> camera = gr.CameraModel(800.0, 800.0, 320.0, 240.0)
        >>> camera.project([[0.0, 0.0], [50.0, 0.0]], 400.0).tolist()
        [[320.0, 240.0], [420.0, 240.0]]
        """
    def to_dict(self) -> Dict[str, object]:
        """This CameraModel as plain values, ready for ``json.dumps``.

        The dict holds ``fx``, ``fy``, ``cx`` and ``cy``.

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> camera = gr.CameraModel(600.0, 600.0, 320.0, 240.0)
        >>> sorted(camera.to_dict())
        ['cx', 'cy', 'fx', 'fy', 'type', 'version']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> CameraModel:
        """A CameraModel from what :meth:`to_dict` returned (or its JSON read back).

        Validated as the constructor; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        CameraModel
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).

        Examples
        --------
        >>> import json
        >>> import graspar_rs as gr
        >>> camera = gr.CameraModel(600.0, 600.0, 320.0, 240.0)
        >>> gr.CameraModel.from_dict(json.loads(json.dumps(camera.to_dict(), allow_nan=False))) == camera
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

@final
class ImageObject:
    """One object of an image: a connected component and its fitted contour.

    Returned by :func:`objects_from_mask` and :func:`objects_from_image`.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> mask = np.zeros((40, 60), bool)
    >>> mask[10:30, 15:45] = True
    >>> obj = gr.objects_from_mask(mask)[0]
    >>> obj.pixel_area, obj.area, obj.bbox, obj.touches_border, obj.error
    (600, 600.0, (10, 15, 30, 45), False, None)
    """

    @property
    def contour(self) -> Optional[Contour]:
        """The fitted contour in plane coordinates, or None when the boundary could not be fitted (see ``error``)."""
    @property
    def error(self) -> Optional[str]:
        """Why the boundary could not be fitted, or None."""
    @property
    def area(self) -> float:
        """Area in plane units: ``pixel_area`` times the area of one pixel (the units of ``Contour.area``)."""
    @property
    def pixel_area(self) -> int:
        """Number of pixels."""
    @property
    def split(self) -> bool:
        """Whether the object was separated from touching neighbours."""
    @property
    def label(self) -> Optional[int]:
        """The label it came from (label images only), or None."""
    @property
    def bbox(self) -> Tuple[int, int, int, int]:
        """Pixel bounding box (first row, first column, last row + 1, last column + 1)."""
    @property
    def touches_border(self) -> bool:
        """Whether the object touches the image border."""
    @property
    def boundary(self) -> _FloatArray:
        """The sub-pixel boundary before the fit, shape (N, 2), plane coordinates."""
    def to_dict(self) -> Dict[str, object]:
        """This ImageObject as plain values, ready for ``json.dumps``.

        The dict holds the pixel and plane areas, ``split``, ``label``, ``bbox``,
        ``touches_border``, the boundary, and the contour (:meth:`Contour.to_dict`) or the fit's
        error (its category and message).

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> mask = np.zeros((40, 60), bool)
        >>> mask[10:30, 15:45] = True
        >>> obj = gr.objects_from_mask(mask)[0]
        >>> sorted(obj.to_dict())
        ['area', 'bbox', 'boundary', 'contour', 'error', 'label', 'pixel_area', 'split', 'touches_border', 'type', 'version']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> ImageObject:
        """An ImageObject from what :meth:`to_dict` returned (or its JSON read back).

        Validated as its fields' kinds, with exactly one of a contour and an error; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        ImageObject
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).

        Examples
        --------
        >>> import json
        >>> import numpy as np, graspar_rs as gr
        >>> mask = np.zeros((40, 60), bool)
        >>> mask[10:30, 15:45] = True
        >>> obj = gr.objects_from_mask(mask)[0]
        >>> gr.ImageObject.from_dict(json.loads(json.dumps(obj.to_dict(), allow_nan=False))) == obj
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

@final
class Rejected:
    """A region of an image that is not an object, and why.

    Listed in :attr:`Frame.rejected`. ``reason`` is one of ``'too_small'`` (fewer than
    ``min_area`` pixels), ``'touches_border'`` (its visible outline is not the object's),
    ``'merged_with_background'`` (along more than a fifth of the image border or over a
    third of the image: a lit corner, the belt) or ``'detached_piece'`` (a piece of a label
    apart from its largest piece).

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> mask = np.zeros((40, 60), bool)
    >>> mask[0:10, 20:30] = True
    >>> frame = gr.objects_from_mask(mask)
    >>> [r.reason for r in frame.rejected]
    ['touches_border']
    """

    @property
    def reason(self) -> str:
        """'too_small', 'touches_border', 'merged_with_background' or 'detached_piece'."""
    @property
    def message(self) -> str:
        """The reason in words."""
    @property
    def pixel_area(self) -> int:
        """Number of pixels."""
    @property
    def area(self) -> float:
        """Area in plane units."""
    @property
    def bbox(self) -> Tuple[int, int, int, int]:
        """Pixel bounding box (first row, first column, last row + 1, last column + 1)."""
    @property
    def label(self) -> Optional[int]:
        """The label it came from (label images only), or None."""
    def to_dict(self) -> Dict[str, object]:
        """This Rejected as plain values, ready for ``json.dumps``.

        The dict holds the reason, the pixel and plane areas, ``bbox``, ``label`` and the reason's
        own numbers (``min_area``; ``border_fraction`` and ``image_fraction``; ``piece_of``).

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> mask = np.zeros((40, 60), bool)
        >>> mask[0:10, 20:30] = True
        >>> rejected = gr.objects_from_mask(mask).rejected[0]
        >>> sorted(rejected.to_dict())
        ['area', 'bbox', 'label', 'pixel_area', 'reason', 'type', 'version']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> Rejected:
        """A Rejected from what :meth:`to_dict` returned (or its JSON read back).

        Validated as a known reason with its numbers; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        Rejected
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).

        Examples
        --------
        >>> import json
        >>> import numpy as np, graspar_rs as gr
        >>> mask = np.zeros((40, 60), bool)
        >>> mask[0:10, 20:30] = True
        >>> rejected = gr.objects_from_mask(mask).rejected[0]
        >>> gr.Rejected.from_dict(json.loads(json.dumps(rejected.to_dict(), allow_nan=False))) == rejected
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

@final
class FramePlan:
    """The plans of every object of a frame, in the frame's order.

    Returned by :meth:`Frame.plan`. An object whose fit or plan failed has ``None`` in
    ``plans`` and its error in ``errors``; the others are planned regardless.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> mask = np.zeros((60, 90), bool)
    >>> rows, cols = np.mgrid[0:60, 0:90]
    >>> mask |= (rows - 30) ** 2 + (cols - 25) ** 2 < 15 ** 2
    >>> mask |= (rows - 30) ** 2 + (cols - 65) ** 2 < 12 ** 2
    >>> result = gr.objects_from_mask(mask).plan(gr.Gripper(30.0, 2.0, 1.0))
    >>> len(result), result.errors
    (2, [None, None])
    """

    @property
    def objects(self) -> List[ImageObject]:
        """The frame's objects."""
    @property
    def rejected(self) -> List[Rejected]:
        """The frame's rejected regions."""
    @property
    def plans(self) -> List[Optional[Plan2D]]:
        """The plan of each object, or None where its fit or plan failed (see ``errors``)."""
    @property
    def errors(self) -> List[Optional[str]]:
        """Why each object could not be planned, or None."""
    def __len__(self) -> int: ...
    def to_dict(self) -> Dict[str, object]:
        """This FramePlan as plain values, ready for ``json.dumps``.

        The dict holds the objects, the rejected regions, the plan of each object
        (:meth:`Plan2D.to_dict`, None where it failed) and the errors.

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> mask = np.zeros((60, 60), bool)
        >>> mask[15:45, 10:50] = True
        >>> result = gr.objects_from_mask(mask).plan(gr.Gripper(40.0, 2.0, 1.0))
        >>> sorted(result.to_dict())
        ['errors', 'objects', 'plans', 'rejected', 'type', 'version']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> FramePlan:
        """A FramePlan from what :meth:`to_dict` returned (or its JSON read back).

        Validated as one plan or one error per object; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        FramePlan
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).

        Examples
        --------
        >>> import json
        >>> import numpy as np, graspar_rs as gr
        >>> mask = np.zeros((60, 60), bool)
        >>> mask[15:45, 10:50] = True
        >>> result = gr.objects_from_mask(mask).plan(gr.Gripper(40.0, 2.0, 1.0))
        >>> gr.FramePlan.from_dict(json.loads(json.dumps(result.to_dict(), allow_nan=False))) == result
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

@final
class Frame:
    """Everything found in one image: the objects, largest first, and every rejected region.

    Returned by :func:`objects_from_image`, :func:`objects_from_mask` and
    :func:`objects_from_labels`; it reads as the list of its objects.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> image = np.full((40, 60), 30, np.uint8)
    >>> image[5:15, 5:15] = 200
    >>> image[20:35, 30:55] = 200
    >>> frame = gr.objects_from_image(image)
    >>> len(frame), frame.bright_object, frame[0].pixel_area
    (2, True, 375)
    """

    @property
    def objects(self) -> List[ImageObject]:
        """The objects, largest first (each with its contour, or the error of its fit)."""
    @property
    def rejected(self) -> List[Rejected]:
        """Every other region, largest first, with its reason."""
    @property
    def threshold(self) -> Optional[float]:
        """The segmentation's threshold (None for masks and label images)."""
    @property
    def bright_object(self) -> Optional[bool]:
        """Whether the objects were taken to be the bright side (None for masks and labels)."""
    @property
    def shape(self) -> Tuple[int, int]:
        """(height, width) of the image."""
    def plan(self, gripper: Gripper, *, min_depth: float = 1e-6) -> FramePlan:
        """Plans every object of the frame.

        Parameters
        ----------
        gripper : Gripper
            The gripper.
        min_depth : float, default 1e-6
            Passed to :func:`plan_2d`.

        Returns
        -------
        FramePlan
            The plan or the error of each object.

        Raises
        ------
        InvalidInputError
            ``min_depth`` is negative or not finite.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> mask = np.zeros((60, 60), bool)
        >>> mask[15:45, 10:50] = True
        >>> gr.objects_from_mask(mask).plan(gr.Gripper(40.0, 2.0, 1.0)).plans[0].best.kind
        'feasible'
        """
    def __len__(self) -> int: ...
    def __getitem__(self, key: int, /) -> ImageObject: ...
    def to_dict(self) -> Dict[str, object]:
        """This Frame as plain values, ready for ``json.dumps``.

        The dict holds every object (:meth:`ImageObject.to_dict`), every rejected region
        (:meth:`Rejected.to_dict`), the grey levels of the segmentation (None for masks and labels)
        and the image's height and width.

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> image = np.full((40, 60), 30, np.uint8)
        >>> image[5:15, 5:15] = 200
        >>> frame = gr.objects_from_image(image)
        >>> sorted(frame.to_dict())
        ['height', 'levels', 'objects', 'rejected', 'type', 'version', 'width']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> Frame:
        """A Frame from what :meth:`to_dict` returned (or its JSON read back).

        Validated as its objects and regions; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        Frame
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).

        Examples
        --------
        >>> import json
        >>> import numpy as np, graspar_rs as gr
        >>> image = np.full((40, 60), 30, np.uint8)
        >>> image[5:15, 5:15] = 200
        >>> frame = gr.objects_from_image(image)
        >>> gr.Frame.from_dict(json.loads(json.dumps(frame.to_dict(), allow_nan=False))) == frame
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

def objects_from_labels(
    labels: _ArrayLike,
    *,
    pixel_size: Optional[_PixelSize] = None,
    origin: Optional[Tuple[float, float]] = None,
    smoothing: Optional[float] = None,
    control_points: Optional[int] = None,
    min_area: int = 20,
    allow_border: bool = False,
    max_points: int = 500,
) -> Frame:
    """One object per positive label of a label image: your own segmentation kept.

    Each label's largest 8-connected piece is the object; its other pieces are rejected as
    ``'detached_piece'``. Label 0 and negative labels are background. Labels are never split.

    Parameters
    ----------
    labels : array_like, shape (H, W)
        Integer label image.
    pixel_size : float or (float, float), optional
        Side of a square pixel, or ``(along columns, along rows)``, in plane units.
        Default 1.
    origin : (float, float), optional
        Plane position ``(x, y)`` of the centre of pixel (0, 0). Default ``(0, 0)``.
    smoothing : float, optional
        Target RMS distance of each boundary to its spline, in plane units.
    control_points : int, optional
        Number of spline control points; ``None`` picks one per object.
    min_area : int, default 20
        Labels of fewer pixels are rejected as too small.
    allow_border : bool, default False
        Keep objects that touch the image border.
    max_points : int, default 500
        At most this many boundary points go to each fit; 0 keeps every point.

    Returns
    -------
    Frame
        The objects (``label`` says which) and the rejected pieces.

    Raises
    ------
    ImageError
        No positive label.
    InvalidInputError
        A float or bool image (convert with ``labels.astype(np.int32)``; a mask goes to
        :func:`objects_from_mask`), or a parameter out of range.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> labels = np.zeros((40, 60), np.int32)
    >>> labels[5:20, 5:20] = 3
    >>> labels[5:20, 20:40] = 7
    >>> sorted(o.label for o in gr.objects_from_labels(labels))
    [3, 7]
    """

def render_rgbd(
    mesh: Mesh,
    rotation: _ArrayLike,
    camera: CameraModel,
    *,
    width: int = 256,
    height: int = 256,
    distance: float = 10.0,
    supersample: int = 4,
    background: float = 40.0,
    object: float = 200.0,
    noise: float = 0.0,
    depth_noise: float = 0.0,
    missing: float = 0.0,
    seed: int = 0,
) -> Tuple[_FloatArray, _FloatArray]:
    """Grey and depth images of a mesh seen by a perspective RGB-D camera.

    One ray per pixel (``supersample`` × ``supersample`` on silhouette pixels) is cast
    against parry's bounding-volume tree of the mesh. The camera sits at
    ``(0, 0, -distance)`` on the gripper axis looking along Z_g; the object is turned by
    ``rotation`` (object to gripper) about its origin.

    Parameters
    ----------
    mesh : Mesh
        The object.
    rotation : array_like, shape (3, 3)
        Object to gripper rotation.
    camera : CameraModel
        The pinhole intrinsics.
    width, height : int
        Image size in pixels.
    distance : float, default 10.0
        From the camera centre to the object's origin along the optical axis.
    supersample : int, default 4
        Rays per side of a silhouette pixel (1 to 16).
    background, object : float
        Grey levels of the background and of the object.
    noise : float, default 0.0
        Standard deviation of the Gaussian noise on the grey levels.
    depth_noise : float, default 0.0
        Standard deviation of the Gaussian noise on the depths.
    missing : float, default 0.0
        Fraction of the object's pixels without depth (NaN), in [0, 1).
    seed : int, default 0
        Seed of the noise.

    Returns
    -------
    grey : ndarray, shape (height, width)
        Grey levels.
    depth : ndarray, shape (height, width)
        Depth along the optical axis from the camera, NaN where there is none.

    Raises
    ------
    InvalidInputError
        A parameter out of range or a rotation that is not one.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> camera = gr.CameraModel(100.0, 100.0, 31.5, 31.5)
    >>> grey, depth = gr.render_rgbd(gr.shapes.icosphere(1.0), np.eye(3), camera, width=64, height=64, distance=5.0)
    >>> grey.shape, round(float(np.nanmin(depth)), 2)
    ((64, 64), 4.0)
    """

def objects_from_mask(
    mask: _ArrayLike,
    *,
    pixel_size: Optional[_PixelSize] = None,
    origin: Optional[Tuple[float, float]] = None,
    smoothing: Optional[float] = None,
    control_points: Optional[int] = None,
    min_area: int = 20,
    allow_border: bool = False,
    max_points: int = 500,
    split_touching: Optional[bool] = None,
    split_ratio: float = 0.7,
) -> Frame:
    """Every object of a binary mask (nonzero pixels), largest first.

    Each object of at least ``min_area`` pixels comes with its fitted contour, or the reason
    it could not be fitted; objects touching the border are skipped unless
    ``allow_border``. An empty mask gives an empty list. Pixel (row, col) maps to the plane
    point ``origin + (col, row) · pixel_size``.

    Parameters
    ----------
    mask : array_like, shape (H, W)
        Binary image, bool or any real dtype; nonzero pixels are objects.
    pixel_size : float or (float, float), optional
        Side of a square pixel, or ``(along columns, along rows)``, in plane units.
        Default 1.
    origin : (float, float), optional
        Plane position ``(x, y)`` of the centre of pixel (0, 0). Default ``(0, 0)``.
    smoothing : float, optional
        Target RMS distance of each boundary to its spline, in plane units.
    control_points : int, optional
        Number of spline control points; ``None`` picks one per object.
    min_area : int, default 20
        Components of fewer pixels are speckle and ignored.
    allow_border : bool, default False
        Keep objects that touch the image border.
    max_points : int, default 500
        At most this many boundary points go to each fit; 0 keeps every point.
    split_touching : bool, optional
        Split touching objects at their necks (a watershed on the distance transform);
        ``None`` (default) splits here, in the frame functions.
    split_ratio : float, default 0.7
        A neck separates two lumps when its half width is at most this fraction of the
        smaller lump's inscribed radius.

    Returns
    -------
    Frame
        The objects, largest first, and every rejected region with its reason.

    Raises
    ------
    ImageError
        A full mask (no background).
    InvalidInputError
        ``mask`` is not a 2-D array of a supported dtype, holds NaN, or a parameter is out
        of range.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> mask = np.zeros((40, 60), bool)
    >>> mask[5:15, 5:15] = True
    >>> mask[20:35, 30:55] = True
    >>> [(obj.pixel_area, obj.area) for obj in gr.objects_from_mask(mask, pixel_size=0.5)]
    [(375, 93.75), (100, 25.0)]
    """

def objects_from_image(
    image: _ArrayLike,
    *,
    threshold: Optional[float] = None,
    bright_object: Optional[bool] = None,
    adaptive_window: Optional[int] = None,
    pixel_size: Optional[_PixelSize] = None,
    origin: Optional[Tuple[float, float]] = None,
    smoothing: Optional[float] = None,
    control_points: Optional[int] = None,
    min_area: int = 20,
    allow_border: bool = False,
    max_points: int = 500,
    split_touching: Optional[bool] = None,
    split_ratio: float = 0.7,
) -> Frame:
    """Every region of a grey or colour image: the objects and the rejected regions.

    The image is segmented as in :meth:`Contour.from_image`; then as
    :func:`objects_from_mask`.

    Parameters
    ----------
    image : array_like, shape (H, W), (H, W, 3) or (H, W, 4)
        Grey image (uint8, uint16, int, float or bool), or an RGB(A) image turned grey by
        the BT.601 luma ``0.299 R + 0.587 G + 0.114 B`` in its own units.
    threshold : float, optional
        Grey level between background and object; ``None`` picks Otsu's threshold.
    bright_object : bool, optional
        Whether objects are brighter than the background. ``None`` decides by where the
        lumps are: the side whose nearly convex regions (solidity at least 0.75) of at
        least ``min_area`` pixels that do not touch the border hold more pixels is the
        object side (lumps on a belt, the stones of a dense pile); if neither, the border
        is taken to be mostly background.
    adaptive_window : int, optional
        A local threshold for uneven light: each pixel is compared with the mean of the
        square window of this many pixels around it (at least 3; a few times the largest
        object). ``threshold`` is then an offset from that mean.
    pixel_size : float or (float, float), optional
        Side of a square pixel, or ``(along columns, along rows)``, in plane units.
        Default 1.
    origin : (float, float), optional
        Plane position ``(x, y)`` of the centre of pixel (0, 0). Default ``(0, 0)``.
    smoothing : float, optional
        Target RMS distance of each boundary to its spline, in plane units.
    control_points : int, optional
        Number of spline control points; ``None`` picks one per object.
    min_area : int, default 20
        Components of fewer pixels are ignored.
    allow_border : bool, default False
        Keep objects that touch the image border.
    max_points : int, default 500
        At most this many boundary points go to each fit; 0 keeps every point.
    split_touching : bool, optional
        Split touching objects at their necks (a watershed on the distance transform);
        ``None`` (default) splits here, in the frame functions.
    split_ratio : float, default 0.7
        A neck separates two lumps when its half width is at most this fraction of the
        smaller lump's inscribed radius.

    Returns
    -------
    Frame
        The objects, largest first, and every rejected region with its reason.

    Raises
    ------
    ImageError
        An image of one grey level, or a threshold with every pixel on one side.
    InvalidInputError
        ``image`` is not a 2-D array of a supported dtype, holds NaN, or a parameter is out
        of range.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> image = np.full((40, 60), 30, np.uint8)
    >>> image[5:15, 5:15] = 200
    >>> image[20:35, 30:55] = 200
    >>> len(gr.objects_from_image(image))
    2
    """

def plan_image(
    image: _ArrayLike,
    gripper: Gripper,
    *,
    threshold: Optional[float] = None,
    bright_object: Optional[bool] = None,
    adaptive_window: Optional[int] = None,
    pixel_size: Optional[_PixelSize] = None,
    origin: Optional[Tuple[float, float]] = None,
    smoothing: Optional[float] = None,
    control_points: Optional[int] = None,
    min_area: int = 20,
    allow_border: bool = False,
    max_points: int = 500,
    min_depth: float = 1e-6,
) -> Tuple[Contour, Plan2D]:
    """The contour of the largest object of a grey image (or bool mask), then :func:`plan_2d`.

    The keywords are those of :meth:`Contour.from_image` and ``min_depth`` of
    :func:`plan_2d`; the grasps are in plane coordinates (pixel (row, col) at
    ``origin + (col, row) · pixel_size``), so the gripper must be in plane units.

    Parameters
    ----------
    image : array_like, shape (H, W), (H, W, 3) or (H, W, 4)
        Grey image (uint8, uint16, int, float or bool), or an RGB(A) image turned grey by
        the BT.601 luma ``0.299 R + 0.587 G + 0.114 B`` in its own units.
    gripper : Gripper
        The gripper, in plane units.
    threshold : float, optional
        Grey level between background and object; ``None`` picks Otsu's threshold.
    bright_object : bool, optional
        Whether objects are brighter than the background. ``None`` decides by where the
        lumps are: the side whose nearly convex regions (solidity at least 0.75) of at
        least ``min_area`` pixels that do not touch the border hold more pixels is the
        object side (lumps on a belt, the stones of a dense pile); if neither, the border
        is taken to be mostly background.
    adaptive_window : int, optional
        A local threshold for uneven light: each pixel is compared with the mean of the
        square window of this many pixels around it (at least 3; a few times the largest
        object). ``threshold`` is then an offset from that mean.
    pixel_size : float or (float, float), optional
        Side of a square pixel, or ``(along columns, along rows)``, in plane units.
        Default 1.
    origin : (float, float), optional
        Plane position ``(x, y)`` of the centre of pixel (0, 0). Default ``(0, 0)``.
    smoothing : float, optional
        Target RMS distance of the boundary to the spline, in plane units.
    control_points : int, optional
        Number of spline control points; ``None`` picks one.
    min_area : int, default 20
        Components of fewer pixels are ignored.
    allow_border : bool, default False
        Accept an object that touches the image border.
    max_points : int, default 500
        At most this many boundary points go to the fit; 0 keeps every point.
    min_depth : float, default 1e-6
        As in :func:`plan_2d`.

    Returns
    -------
    contour : Contour
        The object's contour, plane coordinates.
    plan : Plan2D
        Its plan.

    Raises
    ------
    ImageError
        No object, an object cut by the border, or an image of one grey level.
    ContourError
        The boundary cannot be fitted.
    InvalidInputError
        A bad array or parameter.
    ComputationError
        As :func:`plan_2d`.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> rows, cols = np.mgrid[:40, :60]
    >>> image = np.where((rows - 20) ** 2 / 100 + (cols - 30) ** 2 / 225 <= 1, 200, 30).astype(np.uint8)
    >>> contour, plan = gr.plan_image(image, gr.Gripper(20.0, 1.0), pixel_size=0.5)
    >>> plan.best.kind, round(plan.best.delta, 1)
    ('feasible', 5.6)
    """

def plan_image_batch(
    images: Sequence[_ArrayLike],
    gripper: Gripper,
    *,
    threshold: Optional[float] = None,
    bright_object: Optional[bool] = None,
    pixel_size: Optional[_PixelSize] = None,
    origin: Optional[Tuple[float, float]] = None,
    smoothing: Optional[float] = None,
    control_points: Optional[int] = None,
    min_area: int = 20,
    allow_border: bool = False,
    max_points: int = 500,
    min_depth: float = 1e-6,
    threads: int = 0,
    errors: str = "raise",
) -> List[Union[Tuple[Contour, Plan2D], GraspError]]:
    """:func:`plan_image` on many images on all cores with the GIL released.

    Grey images of any supported dtype and bool masks may be mixed; results are in input
    order and equal to serial calls.

    Parameters
    ----------
    images : sequence of array_like, each shape (H, W)
        Grey images or bool masks.
    gripper : Gripper
        The gripper, in plane units.
    threshold : float, optional
        Grey level between background and object; ``None`` picks Otsu's threshold per image.
    bright_object : bool, optional
        Whether objects are brighter than the background; ``None`` decides per image.
    pixel_size : float or (float, float), optional
        Side of a square pixel, or ``(along columns, along rows)``, in plane units.
        Default 1.
    origin : (float, float), optional
        Plane position ``(x, y)`` of the centre of pixel (0, 0). Default ``(0, 0)``.
    smoothing : float, optional
        Target RMS distance of the boundary to the spline, in plane units.
    control_points : int, optional
        Number of spline control points; ``None`` picks one.
    min_area : int, default 20
        Components of fewer pixels are ignored.
    allow_border : bool, default False
        Accept an object that touches the image border.
    max_points : int, default 500
        At most this many boundary points go to each fit; 0 keeps every point.
    min_depth : float, default 1e-6
        As in :func:`plan_2d`.
    threads : int, default 0
        Worker threads; 0 uses every core.
    errors : {'raise', 'return'}, default 'raise'
        ``'raise'`` raises the first failure (its message names the image's index);
        ``'return'`` puts the exception object in that slot instead.

    Returns
    -------
    list of (Contour, Plan2D) or GraspError
        One entry per image, in input order.

    Raises
    ------
    InvalidInputError
        ``threads`` is negative, ``errors`` is unknown, or a bad array or parameter.
    GraspError
        With ``errors='raise'``, the first failure of :func:`plan_image`.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> image = np.zeros((40, 60), np.uint8)
    >>> image[10:30, 15:45] = 200
    >>> results = gr.plan_image_batch([image, np.zeros((40, 60))], gr.Gripper(20.0, 1.0), errors="return")
    >>> [type(r).__name__ for r in results]
    ['tuple', 'ImageError']
    """

def grey_levels(
    image: _ArrayLike,
    *,
    threshold: Optional[float] = None,
    bright_object: Optional[bool] = None,
    adaptive_window: Optional[int] = None,
) -> Tuple[float, bool, float, float]:
    """The threshold, polarity and class levels chosen for a grey image.

    Parameters
    ----------
    image : array_like, shape (H, W), (H, W, 3) or (H, W, 4)
        Grey image (uint8, uint16, int, float or bool), or an RGB(A) image turned grey by
        the BT.601 luma ``0.299 R + 0.587 G + 0.114 B`` in its own units.
    threshold : float, optional
        Grey level between background and object; ``None`` picks Otsu's threshold.
    bright_object : bool, optional
        Whether objects are brighter than the background. ``None`` decides by where the
        lumps are: the side whose nearly convex regions (solidity at least 0.75) of at
        least ``min_area`` pixels that do not touch the border hold more pixels is the
        object side (lumps on a belt, the stones of a dense pile); if neither, the border
        is taken to be mostly background.
    adaptive_window : int, optional
        A local threshold for uneven light: each pixel is compared with the mean of the
        square window of this many pixels around it (at least 3; a few times the largest
        object). ``threshold`` is then an offset from that mean.

    Returns
    -------
    threshold : float
        The grey level between background and object.
    bright_object : bool
        Whether the object is the bright side.
    background : float
        Typical grey level of the background.
    foreground : float
        Typical grey level of the object.

    Raises
    ------
    ImageError
        A constant image, or a threshold with every pixel on one side.
    InvalidInputError
        A NaN or infinite pixel, a non-finite threshold, or an unsupported array.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> image = np.full((40, 60), 30, np.uint8)
    >>> image[10:30, 15:45] = 200
    >>> gr.grey_levels(image)
    (115.0, True, 30.0, 200.0)
    """
@final
class RotationSettings:
    """Settings of the rotation programme.

    clarabel's iteration cap, time limit, tolerances, equilibration and iterative
    refinement, and the rate below which a step is stationary. Pass to
    :func:`rotation_step`.

    Parameters
    ----------
    max_iter : int, default 200
        Interior-point iteration cap.
    time_limit : float, default inf
        Time limit in seconds (``inf`` for none).
    tol_feas : float, default 1e-8
        Feasibility tolerance.
    tol_gap_abs : float, default 1e-8
        Absolute duality-gap tolerance.
    tol_gap_rel : float, default 1e-8
        Relative duality-gap tolerance.
    tol_infeas_abs : float, default 1e-8
        Absolute infeasibility tolerance.
    tol_infeas_rel : float, default 1e-8
        Relative infeasibility tolerance.
    equilibrate : bool, default False
        Ruiz equilibration of the problem data.
    iterative_refinement : bool, default False
        Iterative refinement of the KKT solves.
    stationary_rate : float, default 1e-7
        Rates s* at or below this are ``'stationary'``, in the contacts' units per unit twist.

    Raises
    ------
    InvalidInputError
        A tolerance outside (0, 1), ``max_iter`` below 1, or a time limit or stationary rate
        that is not positive.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> settings = gr.RotationSettings(max_iter=50, stationary_rate=1e-6)
    >>> settings.max_iter, settings.time_limit
    (50, inf)
    """

    def __new__(
        cls,
        *,
        max_iter: int = 200,
        time_limit: float = ...,
        tol_feas: float = 1e-8,
        tol_gap_abs: float = 1e-8,
        tol_gap_rel: float = 1e-8,
        tol_infeas_abs: float = 1e-8,
        tol_infeas_rel: float = 1e-8,
        equilibrate: bool = False,
        iterative_refinement: bool = False,
        stationary_rate: float = 1e-7,
    ) -> RotationSettings: ...
    @property
    def max_iter(self) -> int:
        """Iteration cap."""
    @property
    def time_limit(self) -> float:
        """Time limit in seconds (inf for none)."""
    @property
    def tol_feas(self) -> float:
        """Feasibility tolerance."""
    @property
    def tol_gap_abs(self) -> float:
        """Absolute duality-gap tolerance."""
    @property
    def tol_gap_rel(self) -> float:
        """Relative duality-gap tolerance."""
    @property
    def tol_infeas_abs(self) -> float:
        """Absolute infeasibility tolerance."""
    @property
    def tol_infeas_rel(self) -> float:
        """Relative infeasibility tolerance."""
    @property
    def equilibrate(self) -> bool:
        """Ruiz equilibration."""
    @property
    def iterative_refinement(self) -> bool:
        """Iterative refinement of the KKT solves."""
    @property
    def stationary_rate(self) -> float:
        """Rates at or below this are 'stationary'."""
    def to_dict(self) -> Dict[str, object]:
        """This RotationSettings as plain values, ready for ``json.dumps``.

        The dict holds every setting (an infinite ``time_limit`` as ``'inf'``).

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> settings = gr.RotationSettings(max_iter=50)
        >>> sorted(settings.to_dict())
        ['equilibrate', 'iterative_refinement', 'max_iter', 'stationary_rate', 'time_limit', 'tol_feas', 'tol_gap_abs', 'tol_gap_rel', 'tol_infeas_abs', 'tol_infeas_rel', 'type', 'version']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> RotationSettings:
        """A RotationSettings from what :meth:`to_dict` returned (or its JSON read back).

        Validated as the constructor; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        RotationSettings
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).

        Examples
        --------
        >>> import json
        >>> import graspar_rs as gr
        >>> settings = gr.RotationSettings(max_iter=50)
        >>> gr.RotationSettings.from_dict(json.loads(json.dumps(settings.to_dict(), allow_nan=False))) == settings
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

@final
class RotationStep:
    """The answer of the rotation programme (:func:`rotation_step`).

    The twist u* = (v, ω) is in the gripper frame, expressed about :attr:`origin`; the
    object's new orientation after a step of angle α is ``Rot(axis, α) · R``, with ``R``
    the rotation that takes object to gripper frame.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import rotation_about
    >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
    >>> contacts = gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view)
    >>> step = gr.rotation_step(contacts)
    >>> step.status, np.round(step.speeds, 3).tolist()
    ('optimal', [0.126, 0.126, 0.126])
    """

    @property
    def rate(self) -> float:
        """s*: the predicted closing speed along the unit twist (NaN unless optimal or stationary).

        In the contacts' units per unit of the A_ω-weighted twist; about 0 at the bottom of
        a 3D attractive region.
        """
    @property
    def twist(self) -> _FloatArray:
        """u* = (v, ω) about ``origin``, shape (6,), gripper frame (unit in the A_ω norm)."""
    @property
    def axis(self) -> Optional[_FloatArray]:
        """The camera's rotation axis (ω_x, ω_y, 0)/‖·‖, shape (3,), gripper frame, or None.

        None when there is no usable step (not optimal, or no horizontal rotation).
        """
    @property
    def status(self) -> str:
        """``'optimal'``, ``'stationary'``, ``'infeasible'`` or ``'numerical'``.

        ``'stationary'``: solved with a negligible rate (no motion lets the fingers close);
        ``'infeasible'`` and ``'numerical'`` signal badly conditioned contacts or a solver
        that stopped without an answer.
        """
    @property
    def solver_status(self) -> str:
        """clarabel's status by name, e.g. 'Solved'."""
    @property
    def iterations(self) -> int:
        """Interior-point iterations."""
    @property
    def weight_length(self) -> float:
        """ℓ used in A_ω = diag(1, 1, 1, ℓ, ℓ, ℓ), in the contacts' units."""
    @property
    def origin(self) -> _FloatArray:
        """The point about which the twist is expressed, shape (3,), gripper frame."""
    @property
    def speeds(self) -> _FloatArray:
        """Closing speed of each finger at u*, shape (3,) (equal, and equal to ``rate``, when optimal)."""
    @property
    def normal_speeds(self) -> _FloatArray:
        """Z u*: speed of each contact along its inward normal, shape (3,) (non-negative: no penetration)."""
    def to_dict(self) -> Dict[str, object]:
        """This RotationStep as plain values, ready for ``json.dumps``.

        The dict holds every attribute (NaN entries of a failed step as None).

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
        >>> step = gr.rotation_step(gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view))
        >>> sorted(step.to_dict())
        ['axis', 'iterations', 'normal_speeds', 'origin', 'rate', 'solver_status', 'speeds', 'status', 'twist', 'type', 'version', 'weight_length']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> RotationStep:
        """A RotationStep from what :meth:`to_dict` returned (or its JSON read back).

        Validated as its fields' kinds, ``status`` and ``solver_status`` among the named ones; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        RotationStep
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).

        Examples
        --------
        >>> import json
        >>> import numpy as np, graspar_rs as gr
        >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
        >>> step = gr.rotation_step(gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view))
        >>> gr.RotationStep.from_dict(json.loads(json.dumps(step.to_dict(), allow_nan=False))) == step
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

def grasp_matrix(points: _ArrayLike) -> _FloatArray:
    """The grasp matrix G = [I … I; C(p_1) … C(p_k)], C(p) the cross-product matrix of p.

    Parameters
    ----------
    points : array_like, shape (k, 3)
        Contact points p_i, gripper frame.

    Returns
    -------
    numpy.ndarray, shape (6, 3k)
        G, so that Gᵀ u stacks the contact velocities v + ω × p_i of the twist u = (v, ω).

    Raises
    ------
    InvalidInputError
        No points, a wrong shape, or NaN or infinity.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> gr.grasp_matrix(np.eye(3)).shape
    (6, 9)
    """

def normal_matrix(normals: _ArrayLike) -> _FloatArray:
    """The block-diagonal normal matrix N = diag(n_1, …, n_k).

    Parameters
    ----------
    normals : array_like, shape (k, 3)
        Contact normals n_i, gripper frame.

    Returns
    -------
    numpy.ndarray, shape (3k, k)
        N, column i holding n_i in rows 3i … 3i + 2.

    Raises
    ------
    InvalidInputError
        No normals, a wrong shape, or NaN or infinity.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> gr.normal_matrix(np.eye(3))[:, 1].tolist()
    [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]
    """

def contact_matrix(points: _ArrayLike, normals: _ArrayLike) -> _FloatArray:
    """The contact matrix Z = Nᵀ Gᵀ: row i is [n_i, p_i × n_i].

    Parameters
    ----------
    points : array_like, shape (k, 3)
        Contact points p_i, gripper frame.
    normals : array_like, shape (k, 3)
        Inward contact normals n_i, gripper frame.

    Returns
    -------
    numpy.ndarray, shape (k, 6)
        Z, so that Z u is the speed of each contact along its normal for the twist u
        (about the frame origin).

    Raises
    ------
    InvalidInputError
        Lengths that differ or are zero, a wrong shape, or NaN or infinity.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> gr.contact_matrix([[0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0]]).tolist()
    [[1.0, 0.0, 0.0, 0.0, 0.0, -1.0]]
    """

def contact_rows(contacts: Contacts3D, origin: Optional[_ArrayLike] = None) -> _FloatArray:
    """The contact matrix Z of three contacts for a twist about ``origin``.

    Parameters
    ----------
    contacts : Contacts3D
        The three contacts.
    origin : array_like, shape (3,), optional
        Point about which the twist is expressed, gripper frame; default the frame origin.

    Returns
    -------
    numpy.ndarray, shape (3, 6)
        Row i is [n_i, (p_i − origin) × n_i].

    Raises
    ------
    InvalidInputError
        ``origin`` of the wrong shape or not finite.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> points = [[1.0, 0.0, 0.0], [-0.5, 0.866, 0.0], [-0.5, -0.866, 0.0]]
    >>> normals = [[-1.0, 0.0, 0.0], [0.5, -0.866, 0.0], [0.5, 0.866, 0.0]]
    >>> gr.contact_rows(gr.Contacts3D(points, normals, normals)).shape
    (3, 6)
    """

def direction_rows(contacts: Contacts3D, origin: Optional[_ArrayLike] = None) -> _FloatArray:
    """The direction rows Ẑ of three contacts for a twist about ``origin``.

    Parameters
    ----------
    contacts : Contacts3D
        The three contacts.
    origin : array_like, shape (3,), optional
        Point about which the twist is expressed, gripper frame; default the frame origin.

    Returns
    -------
    numpy.ndarray, shape (3, 6)
        Row i is [dir_i, (p_i − origin) × dir_i]: Ẑ u is each finger's closing speed.

    Raises
    ------
    InvalidInputError
        ``origin`` of the wrong shape or not finite.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import rotation_about
    >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
    >>> contacts = gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view)
    >>> step = gr.rotation_step(contacts)
    >>> np.round(gr.direction_rows(contacts, step.origin) @ step.twist, 3).tolist()
    [0.126, 0.126, 0.126]
    """

def equality_rows(contacts: Contacts3D, origin: Optional[_ArrayLike] = None) -> _FloatArray:
    """The equality rows Q = [ẑ_1 − ẑ_2; ẑ_2 − ẑ_3] of three contacts for a twist about ``origin``.

    Parameters
    ----------
    contacts : Contacts3D
        The three contacts.
    origin : array_like, shape (3,), optional
        Point about which the twist is expressed, gripper frame; default the frame origin.

    Returns
    -------
    numpy.ndarray, shape (2, 6)
        Q; Q u = 0 when the three fingers close at equal speed.

    Raises
    ------
    InvalidInputError
        ``origin`` of the wrong shape or not finite.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> points = [[1.0, 0.0, 0.0], [-0.5, 0.866, 0.0], [-0.5, -0.866, 0.0]]
    >>> normals = [[-1.0, 0.0, 0.0], [0.5, -0.866, 0.0], [0.5, 0.866, 0.0]]
    >>> gr.equality_rows(gr.Contacts3D(points, normals, normals)).shape
    (2, 6)
    """

def rotation_step(
    contacts: Contacts3D,
    *,
    weight_length: Optional[float] = None,
    origin: str = "center",
    closing: str = "direction",
    settings: Optional[RotationSettings] = None,
) -> RotationStep:
    """Solves the rotation programme for three contacts.

    Finds the unit twist u* (in the A_ω norm, A_ω = diag(1, 1, 1, ℓ, ℓ, ℓ)) that lets the
    three fingers close fastest at equal speed without penetrating the object, its rate s*
    and the camera's rotation axis (design note §4). An infeasible or failed programme is a
    status of the result, not an error.

    Parameters
    ----------
    contacts : Contacts3D
        The three contacts, gripper frame.
    weight_length : float, optional
        ℓ, a length in the contacts' units that makes translation and rotation
        commensurable; default the grasp's δ.
    origin : {'center', 'frame'}, default 'center'
        The point about which the twist is expressed: the grasp centre at the contacts'
        mean depth (the answer then does not depend on the caller's origin), or the
        origin of the contacts' frame.
    closing : {'direction', 'normal'}, default 'direction'
        How a finger's closing speed is measured: the paper's, along the finger's direction
        (dir_i · v̂_i), or the finger's own advance along its trail that keeps it in contact,
        (n_i · v̂_i) / (n_i · dir_i), with which s* is the true descent rate of δ.
    settings : RotationSettings, optional
        Solver settings and the stationary rate; default :class:`RotationSettings()`.

    Returns
    -------
    RotationStep
        The twist, rate, axis and status.

    Raises
    ------
    InvalidInputError
        ``weight_length`` not finite and positive, or an unknown ``origin`` or ``closing``.
    ContactError
        With ``closing='normal'``, a normal that does not face its finger.
    ComputationError
        The rows overflow or clarabel refuses the problem.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import rotation_about
    >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
    >>> contacts = gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view)
    >>> step = gr.rotation_step(contacts)
    >>> step.status, round(step.rate, 3), np.round(step.axis, 2).tolist()
    ('optimal', 0.126, [0.55, 0.84, 0.0])
    """

def delta_gradient(contacts: Contacts3D) -> _FloatArray:
    """The exact first-order derivative of δ with respect to a small rotation of the object.

    The rotation is a rotation vector r in the gripper frame (radians), applied about the
    frame origin; ∇_r δ = Σ w_i (p_i × n_i) with the tangent-line weights w_i (design note
    §4). Rotating about −∇δ lowers δ fastest.

    Parameters
    ----------
    contacts : Contacts3D
        Three contacts of an equilateral grasp, gripper frame.

    Returns
    -------
    numpy.ndarray, shape (3,)
        ∂δ/∂r, in the contacts' units per radian.

    Raises
    ------
    ContactError
        The finger directions are not 120° apart, or the tangent lines admit no unique
        triangle (e.g. parallel normals).

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import rotation_about
    >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
    >>> contacts = gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view)
    >>> np.round(gr.delta_gradient(contacts)[:2], 2).tolist()
    [-0.29, -0.1]
    """

_IndexArray: TypeAlias = npt.NDArray[np.int64]

@final
class Mesh:
    """A triangle mesh: vertices (V, 3) and triangles (F, 3), in the object frame.

    Degenerate and duplicate triangles are dropped and counted. Coordinates are the
    caller's units; a closed mesh with outward (counter-clockwise seen from outside)
    triangles has positive :attr:`volume`. Anything with ``vertices`` and ``faces``
    (e.g. a ``trimesh.Trimesh``) converts with ``Mesh(m.vertices, m.faces)``.

    Parameters
    ----------
    vertices : array_like, shape (V, 3)
        Vertex positions, finite.
    faces : array_like of int, shape (F, 3)
        Triangles as vertex indices (any integer dtype).

    Raises
    ------
    MeshError
        No triangles left, or an index out of range.
    InvalidInputError
        Arrays of the wrong shape or dtype, or a NaN or infinite coordinate.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
    >>> faces = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
    >>> mesh = gr.Mesh(vertices, faces)
    >>> mesh.is_closed, round(mesh.volume, 4)
    (True, 0.1667)
    """

    def __new__(cls, vertices: _ArrayLike, faces: _ArrayLike) -> Mesh: ...
    @staticmethod
    def load(path: Union[str, "os.PathLike[str]"]) -> Mesh:
        """Reads a mesh from an STL (binary or ASCII), OBJ, PLY (ASCII or binary) or OFF file.

        The format is chosen by the extension, in any case; polygons of OBJ, PLY and OFF
        files are triangulated as fans.

        Parameters
        ----------
        path : str or os.PathLike
            The file.

        Returns
        -------
        Mesh
            The mesh, in the file's units.

        Raises
        ------
        FileReadError
            A missing or unreadable file, an unknown extension, or contents that do not
            parse.
        MeshError
            The file's triangles do not make a mesh.

        Examples
        --------
        >>> import os, tempfile, graspar_rs as gr
        >>> path = os.path.join(tempfile.mkdtemp(), "tetra.off")
        >>> with open(path, "w") as f:
        ...     _ = f.write("OFF\\n4 4 0\\n0 0 0\\n1 0 0\\n0 1 0\\n0 0 1\\n"
        ...                 "3 0 2 1\\n3 0 1 3\\n3 0 3 2\\n3 1 2 3\\n")
        >>> gr.Mesh.load(path).faces.shape
        (4, 3)
        """
    @property
    def vertices(self) -> _FloatArray:
        """Vertex positions, shape (V, 3), object frame."""
    @property
    def faces(self) -> _IndexArray:
        """Triangles kept, shape (F, 3), int64 vertex indices."""
    @property
    def input_faces(self) -> int:
        """Triangles given to the constructor."""
    @property
    def degenerate_faces(self) -> int:
        """Triangles dropped as degenerate (repeated corner or collinear corners)."""
    @property
    def duplicate_faces(self) -> int:
        """Triangles dropped as duplicates of earlier ones."""
    @property
    def merged_vertices(self) -> int:
        """Vertices at the position of an earlier vertex (merged for adjacency)."""
    @property
    def boundary_edges(self) -> int:
        """Edges with a single triangle."""
    @property
    def non_manifold_edges(self) -> int:
        """Edges with more than two triangles."""
    @property
    def is_closed(self) -> bool:
        """Whether every edge has exactly two triangles."""
    @property
    def size(self) -> float:
        """Half the bounding-box diagonal, in the mesh's units."""
    @property
    def volume(self) -> float:
        """Signed enclosed volume (positive for outward triangles of a closed mesh), units cubed."""
    def distance(self, points: _ArrayLike) -> _FloatArray:
        """Distance from each point to the surface.

        Parameters
        ----------
        points : array_like, shape (N, 3)
            Points in the object frame.

        Returns
        -------
        numpy.ndarray, shape (N,)
            Unsigned distances, in the mesh's units.

        Raises
        ------
        InvalidInputError
            A wrong shape, or a NaN or infinite coordinate.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> sphere = gr.shapes.icosphere(1.0, frequency=8)
        >>> round(float(sphere.distance([[3.0, 0.0, 0.0]])[0]), 3)
        2.0
        """
    def to_dict(self) -> Dict[str, object]:
        """This Mesh as plain values, ready for ``json.dumps``.

        The dict holds the vertices, the kept triangles and how many triangles construction was
        given and dropped (the rest of the report follows from them).

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> mesh = gr.shapes.ellipsoid(3.0, 2.0, 1.5)
        >>> sorted(mesh.to_dict())
        ['degenerate_faces', 'duplicate_faces', 'faces', 'input_faces', 'type', 'version', 'vertices']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> Mesh:
        """A Mesh from what :meth:`to_dict` returned (or its JSON read back).

        Validated as the constructor; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        Mesh
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).
        MeshError
            An unusable mesh, triangles that are not all kept, or counts that do not add up.

        Examples
        --------
        >>> import json
        >>> import graspar_rs as gr
        >>> mesh = gr.shapes.ellipsoid(3.0, 2.0, 1.5)
        >>> gr.Mesh.from_dict(json.loads(json.dumps(mesh.to_dict(), allow_nan=False))) == mesh
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

@final
class Silhouette:
    """The silhouette of a mesh seen along Z_g, with the rim depth behind it.

    The counter-clockwise outer boundary of the union of the projected triangles, in the
    gripper plane (x, y), the caller's units. Made by :func:`silhouette`.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
    >>> view.pieces, view.outline.shape[1], round(view.area, 1)
    (1, 2, 18.8)
    """

    @property
    def outline(self) -> _FloatArray:
        """Outline, shape (K, 2), gripper plane, counter-clockwise, no repeated closing point."""
    @property
    def area(self) -> float:
        """Area enclosed by the outline, units squared."""
    @property
    def pieces(self) -> int:
        """Number of separate pieces of the projection (the outline is the largest)."""
    @property
    def rotation(self) -> _FloatArray:
        """Rotation from the object frame to the gripper frame, shape (3, 3)."""
    @property
    def candidate_edges(self) -> int:
        """Mesh edges that could lie on the outline in this view."""
    def depth_at(self, points: _ArrayLike) -> Union[float, _FloatArray]:
        """Rim depth z at the outline point nearest to each point.

        z is along Z_g (away from the camera, toward the object); where several object
        points share the viewing line, the one nearest the camera (smallest z).

        Parameters
        ----------
        points : array_like, shape (N, 2) or (2,)
            Points in the gripper plane.

        Returns
        -------
        float or numpy.ndarray
            A float for one point (2,), shape (N,) for (N, 2) points; the caller's units.

        Raises
        ------
        InvalidInputError
            A wrong shape, or a NaN or infinite coordinate.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
        >>> round(abs(view.depth_at([3.0, 0.0])), 6)
        0.0
        """
    def rim_points(self, points: _ArrayLike) -> _FloatArray:
        """The 3D rim points at the outline points nearest to each point.

        Parameters
        ----------
        points : array_like, shape (N, 2)
            Points in the gripper plane.

        Returns
        -------
        numpy.ndarray, shape (N, 3)
            Rim points (x, y, z) in the gripper frame.

        Raises
        ------
        InvalidInputError
            A wrong shape, or a NaN or infinite coordinate.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
        >>> np.round(view.rim_points([[3.0, 0.0]]), 3).tolist()
        [[3.0, 0.0, 0.0]]
        """
    def contour(self, smoothing: Optional[float] = None, *, control_points: Optional[int] = None) -> Contour:
        """The :class:`Contour` fitted to the outline.

        Parameters
        ----------
        smoothing : float, optional
            Target RMS distance of the outline to the spline, in the caller's units;
            ``None`` is a plain least-squares fit.
        control_points : int, optional
            Number of control points; ``None`` picks one.

        Returns
        -------
        Contour
            The contour, gripper-plane coordinates.

        Raises
        ------
        ContourError
            The outline cannot be fitted.
        InvalidInputError
            A bad parameter.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
        >>> round(view.contour().area, 1)
        18.8
        """
    def to_dict(self) -> Dict[str, object]:
        """This Silhouette as plain values, ready for ``json.dumps``.

        The dict holds the outline, the mesh edges under each outline segment (``offsets``,
        ``sources``, ``rim``: what the rim depths and contacts are computed from), ``pieces``,
        ``area``, ``rotation`` and ``candidate_edges``.

        Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
        arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
        so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
        (also after a JSON round trip); pickling goes through it.

        Returns
        -------
        dict
            JSON-ready values.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
        >>> sorted(view.to_dict())
        ['area', 'candidate_edges', 'offsets', 'outline', 'pieces', 'rim', 'rotation', 'sources', 'type', 'version']
        """
    @staticmethod
    def from_dict(state: Dict[str, object]) -> Silhouette:
        """A Silhouette from what :meth:`to_dict` returned (or its JSON read back).

        Validated as consistent offsets, sources and rim edges; the result equals the saved object.

        Parameters
        ----------
        state : dict
            A dict of :meth:`to_dict`'s layout.

        Returns
        -------
        Silhouette
            The restored object.

        Raises
        ------
        InvalidInputError
            Not a dict of this type and a known version, a missing key or a value of the wrong
            kind (the message names the key).

        Examples
        --------
        >>> import json
        >>> import numpy as np, graspar_rs as gr
        >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
        >>> gr.Silhouette.from_dict(json.loads(json.dumps(view.to_dict(), allow_nan=False))) == view
        True
        """
    def __reduce__(self) -> Tuple[object, Tuple[Dict[str, object]]]: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

def as_mesh(obj: Union[Mesh, _MeshLike]) -> Mesh:
    """The mesh ``obj`` as a :class:`graspar_rs.Mesh`.

    Parameters
    ----------
    obj : Mesh or mesh-like
        A :class:`graspar_rs.Mesh` (returned as it is), or any object with ``vertices``
        (V, 3) and ``faces`` (F, 3) attributes, such as a ``trimesh.Trimesh``; coordinates in
        the caller's units.

    Returns
    -------
    Mesh
        The same triangles, validated (degenerate and duplicate triangles dropped and
        counted as by ``Mesh(vertices, faces)``).

    Raises
    ------
    TypeError
        ``obj`` has no ``vertices`` or ``faces``.
    InvalidInputError
        They are not real arrays of shapes (V, 3) and (F, 3) (the message names
        ``mesh.vertices`` or ``mesh.faces``).
    MeshError
        They are not a valid mesh.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> class Tetra:  # any object with vertices and faces, e.g. a trimesh.Trimesh
    ...     vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    ...     faces = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> m = gr.as_mesh(Tetra())
    >>> m.is_closed, round(m.volume, 6)
    (True, 0.166667)
    """
    ...

def silhouette(mesh: Union[Mesh, _MeshLike], rotation: _ArrayLike) -> Silhouette:
    """The exact orthographic silhouette of ``mesh`` seen along Z_g.

    Parameters
    ----------
    mesh : Mesh or mesh-like
        The object, in its own frame: a :class:`Mesh`, or any object with ``vertices``
        (V, 3) and ``faces`` (F, 3), such as a ``trimesh.Trimesh`` (then converted on every
        call: convert it once with :func:`as_mesh` for many views).
    rotation : array_like, shape (3, 3)
        Rotation R that takes object to gripper coordinates (a gripper-frame point is
        R · p); the view looks along +Z_g.

    Returns
    -------
    Silhouette
        The outline in the gripper plane and the rim depth behind it.

    Raises
    ------
    TypeError
        ``mesh`` is neither a :class:`Mesh` nor has ``vertices`` and ``faces``.
    InvalidInputError
        ``rotation`` is not a rotation matrix (orthonormal, determinant +1) or not finite.
    MeshError
        No triangle covers any area in this view, or the mesh-like object's arrays are not
        a valid mesh.
    ComputationError
        The outer-boundary walk failed.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
    >>> round(view.area, 1)
    18.8
    """

def check_rotation(rotation: _ArrayLike) -> _FloatArray:
    """Checks that a matrix is a rotation: finite, orthonormal and of determinant +1.

    The check every function that takes a view's rotation makes (to 1e-6 on the entries of
    RᵀR − I and on the determinant).

    Parameters
    ----------
    rotation : array_like, shape (3, 3)
        Candidate rotation.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        A float64 copy of ``rotation``.

    Raises
    ------
    InvalidInputError
        Not a finite (3, 3) array, not orthonormal, or a reflection (determinant −1).

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> gr.check_rotation(np.eye(3)).dtype
    dtype('float64')
    >>> gr.check_rotation(np.diag([1.0, 1.0, -1.0]))
    Traceback (most recent call last):
    ...
    graspar_rs.InvalidInputError: invalid parameter rotation: must have determinant +1 (a rotation, not a reflection), got -1.000000
    """

def contacts_3d(grasp: Grasp2D, silhouette: Silhouette) -> Contacts3D:
    """Three 3D contacts of a grasp planned on the silhouette's contour.

    Each contact is the rim point above the 2D contact (its depth along Z_g from the
    silhouette), with the horizontal 2D normal and the direction from the finger toward the
    grasp centre; the grasp's centre and δ are kept.

    Parameters
    ----------
    grasp : Grasp2D
        A grasp planned on ``silhouette.contour()`` (gripper-plane coordinates).
    silhouette : Silhouette
        The view the grasp was planned on.

    Returns
    -------
    Contacts3D
        The contacts F1, F2, F3 in the gripper frame.

    Raises
    ------
    ContactError
        A contact far from the outline (a grasp of another view), or degenerate contacts.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
    >>> grasp = gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best
    >>> contacts = gr.contacts_3d(grasp, view)
    >>> contacts.points.shape, round(contacts.delta, 3) == round(grasp.delta, 3)
    ((3, 3), True)
    """

def contacts_at_depths(grasp: Grasp2D, depths: _ArrayLike) -> Contacts3D:
    """Three 3D contacts of a grasp at given rim depths (from a depth camera, say).

    The lift of :func:`contacts_3d` with the depths given instead of read from a
    silhouette: points ``(x_i, y_i, z_i)`` with ``(x_i, y_i)`` the grasp's contacts,
    horizontal inward normals, horizontal directions from each finger toward the grasp
    centre; the grasp's centre and δ are kept.

    Parameters
    ----------
    grasp : Grasp2D
        The grasp.
    depths : array_like, shape (3,)
        Rim depth z of the contacts F1, F2, F3 along Z_g, in the grasp's units.

    Returns
    -------
    Contacts3D
        The contacts in the gripper frame.

    Raises
    ------
    InvalidInputError
        Not three depths, or a NaN or infinite one.
    ContactError
        Degenerate contacts.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    >>> grasp = gr.plan_2d(gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)]), gr.Gripper(3.0, 0.5)).best
    >>> gr.contacts_at_depths(grasp, [0.1, 0.2, 0.3]).points[:, 2].tolist()
    [0.1, 0.2, 0.3]
    """

def shape_icosphere(radius: float = 1.0, frequency: int = 8) -> Mesh:
    """Geodesic sphere: an icosahedron with each face cut into ``frequency**2`` triangles.

    Parameters
    ----------
    radius : float, default 1.0
        Sphere radius; every vertex is on the sphere.
    frequency : int, default 8
        Subdivision; ``20 * frequency**2`` triangles.

    Returns
    -------
    Mesh
        A closed mesh centred at the origin.

    Raises
    ------
    InvalidInputError
        A radius that is not finite and positive, or a frequency out of range.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> gr.shapes.icosphere(1.0, frequency=4).faces.shape
    (320, 3)
    """

def shape_ellipsoid(a: float, b: float, c: float, frequency: int = 8) -> Mesh:
    """Ellipsoid ``(x/a)**2 + (y/b)**2 + (z/c)**2 = 1``, every vertex on the surface.

    Parameters
    ----------
    a, b, c : float
        Semi-axes along x, y, z.
    frequency : int, default 8
        Subdivision of the underlying geodesic sphere.

    Returns
    -------
    Mesh
        A closed mesh centred at the origin.

    Raises
    ------
    InvalidInputError
        A semi-axis that is not finite and positive, or a frequency out of range.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> round(gr.shapes.ellipsoid(3.0, 2.0, 1.5).size, 2)
    3.91
    """

def shape_noisy_sphere(radius: float = 1.0, frequency: int = 8, noise: float = 0.2, seed: int = 0) -> Mesh:
    """Jagged, non-convex sphere: each vertex moved radially by a factor uniform in ``[1 - noise, 1 + noise]``.

    Parameters
    ----------
    radius : float, default 1.0
        Mean radius.
    frequency : int, default 8
        Subdivision of the geodesic sphere.
    noise : float, default 0.2
        Relative radial noise, in [0, 0.9].
    seed : int, default 0
        Seed of the noise; equal seeds give equal meshes.

    Returns
    -------
    Mesh
        A closed mesh.

    Raises
    ------
    InvalidInputError
        A parameter out of range.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> gr.shapes.noisy_sphere(10.0, 4, 0.2, seed=3).is_closed
    True
    """

def shape_lumpy_sphere(
    radius: float = 1.0, frequency: int = 16, lumps: int = 8, amplitude: float = 0.4, seed: int = 0
) -> Mesh:
    """Lumpy sphere: Gaussian bumps and dents at random places.

    Parameters
    ----------
    radius : float, default 1.0
        Radius of the sphere before the lumps.
    frequency : int, default 16
        Subdivision of the geodesic sphere.
    lumps : int, default 8
        Number of bumps and dents.
    amplitude : float, default 0.4
        Largest height of a lump, relative to the radius; non-convex for large enough
        amplitudes.
    seed : int, default 0
        Seed of the lumps.

    Returns
    -------
    Mesh
        A closed mesh.

    Raises
    ------
    InvalidInputError
        A parameter out of range.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> gr.shapes.lumpy_sphere(1.0, 8).faces.shape
    (1280, 3)
    """

def shape_rock(radius: float = 1.0, points: int = 64, seed: int = 0) -> Mesh:
    """Crushed-rock-like convex polyhedron: the convex hull of random points.

    Parameters
    ----------
    radius : float, default 1.0
        Size of the flattened ellipsoidal shell the points are drawn in.
    points : int, default 64
        Number of random points (the hull keeps some of them).
    seed : int, default 0
        Seed of the points.

    Returns
    -------
    Mesh
        A closed convex mesh.

    Raises
    ------
    InvalidInputError
        A parameter out of range.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> gr.shapes.rock(1.0, 64, seed=0).is_closed
    True
    """

def shape_mineral_cone(radius: float = 1.0, height: float = 2.0, tip_radius: float = 0.2, segments: int = 48) -> Mesh:
    """The paper's cone-like mineral: a cone with a rounded tip.

    The cone stands on z = 0 along +z; its tip is rounded by a sphere of ``tip_radius``
    tangent to the side.

    Parameters
    ----------
    radius : float, default 1.0
        Radius of the base.
    height : float, default 2.0
        Height of the cone before rounding.
    tip_radius : float, default 0.2
        Radius of the sphere rounding the tip.
    segments : int, default 48
        Segments around the axis.

    Returns
    -------
    Mesh
        A closed mesh.

    Raises
    ------
    InvalidInputError
        A parameter out of range.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> gr.shapes.mineral_cone(1.0, 2.0, 0.2, 48).is_closed
    True
    """

def shape_cuboid(a: float, b: float, c: float) -> Mesh:
    """Box with edge lengths ``a x b x c`` centred at the origin (12 triangles).

    Parameters
    ----------
    a, b, c : float
        Edge lengths along x, y, z.

    Returns
    -------
    Mesh
        A closed mesh of 8 vertices and 12 triangles.

    Raises
    ------
    InvalidInputError
        An edge length that is not finite and positive.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> gr.shapes.cuboid(1.0, 2.0, 3.0).volume
    6.0
    """
