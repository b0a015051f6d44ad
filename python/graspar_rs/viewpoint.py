"""The viewpoint loop (design note §5, paper §V–VI): observe, plan in 2D, keep the tracked
bowl, reconstruct three rim contacts, solve the rotation programme, move the camera, again,
until the grasp sits at the bottom of a 3D attractive region.

Frames. ``rotation`` is the object's orientation in the gripper frame (object → gripper), the
view is along ``Z_g``. A step turns the *object* by ``angle`` about a horizontal ``axis`` of the
gripper frame, ``R ← Rot(axis, angle) · R`` (design note §4); a camera that orbits a fixed
object makes the opposite move, ``Rot(axis, -angle)`` about the same axis in its own frame.

>>> import numpy as np, graspar_rs as gr
>>> from graspar_rs import shapes
>>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
>>> source = MeshViewSource(shapes.mineral_cone(1.0, 2.0, 0.2, 48))
>>> loop = ViewpointLoop(source, gr.Gripper(3.0, 0.05), strategy="adaptive")
>>> result = loop.run(rotation_about([1.0, 0.0, 0.0], np.radians(60)))
>>> result.converged, result.reason
(True, 'bottom')
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Optional, Protocol, Sequence, Tuple, Union

import numpy as np

from ._core import (
    Contacts3D,
    Contour,
    Grasp2D,
    GraspError,
    Gripper,
    InvalidInputError,
    Mesh,
    Plan2D,
    RotationStep,
    Silhouette,
    contacts_3d,
    delta_gradient,
    plan_2d,
    rotation_step,
    silhouette,
)

__all__ = [
    "AttractiveRegionMap",
    "CallbackViewSource",
    "LoopResult",
    "MeshViewSource",
    "Observation",
    "View",
    "ViewSource",
    "ViewpointLoop",
    "attractive_region_map",
    "camera_position",
    "camera_rotation",
    "rotation_about",
    "rotation_from_view",
    "view_sphere_point",
]

PERIOD = 2.0 * math.pi / 3.0

#: Stop reasons and whether each counts as converged.
REASONS = {
    "stationary": True,  # the programme's rate (or the exact slope) is negligible
    "bottom": True,  # adaptive: the bottom was bracketed to within the tolerance
    "delta_rose": True,  # fixed: δ stopped falling; the best view is within one step of the bottom
    "max_views": False,  # the view limit
    "no_grasp": False,  # no feasible grasp to start from, or the tracked bowl vanished with no feasible one left
    "solver": False,  # the programme failed (status 'infeasible' or 'numerical')
    "view_failed": False,  # a view after the first could not be observed or planned (see LoopResult.error)
}


# --------------------------------------------------------------------------- rotations


def rotation_about(axis: Union[Sequence[float], np.ndarray], angle: float) -> np.ndarray:
    """Rotation matrix of ``angle`` (radians) about ``axis`` (any non-zero 3-vector)."""
    a = np.asarray(axis, dtype=float).reshape(3)
    n = float(np.linalg.norm(a))
    if not np.isfinite(n) or n == 0.0 or not math.isfinite(angle):
        raise InvalidInputError(f"rotation_about: axis must be a finite non-zero 3-vector and angle finite, got {axis!r}, {angle!r}")
    k = a / n
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * (K @ K)


def rotation_from_view(direction: Union[Sequence[float], np.ndarray], up: Union[Sequence[float], np.ndarray] = (0.0, 0.0, 1.0)) -> np.ndarray:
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


def _descent_axis(gradient: np.ndarray) -> Optional[np.ndarray]:
    """The unit horizontal axis of steepest descent, ``-(g_x, g_y, 0) / |·|`` (None for 0)."""
    a = np.array([-gradient[0], -gradient[1], 0.0])
    n = float(np.linalg.norm(a))
    return a / n if n > 0 else None


def camera_position(rotation: np.ndarray) -> np.ndarray:
    """Unit position of the camera on the view sphere, in object coordinates: ``-Rᵀ e_z``."""
    return -np.asarray(rotation)[2, :].copy()


# --------------------------------------------------------------------------- observations


@dataclass
class Observation:
    """What a view source sees in one view: the contour in gripper-plane coordinates and the
    rim depth of the object above given plane points."""

    contour: Contour
    depth: Callable[[np.ndarray], np.ndarray]
    silhouette: Optional[Silhouette] = None
    image: Optional[np.ndarray] = None

    def contacts(self, grasp: Grasp2D) -> Contacts3D:
        """The three rim contacts behind ``grasp`` (design note §4, "Contacts")."""
        if self.silhouette is not None:
            return contacts_3d(grasp, self.silhouette)
        xy = np.asarray(grasp.contacts, dtype=float)
        z = np.asarray(self.depth(xy), dtype=float).reshape(-1)
        if z.shape != (3,) or not np.all(np.isfinite(z)):
            raise InvalidInputError(f"the depth function must give 3 finite depths for the 3 contacts, got {z!r}")
        points = np.c_[xy, z]
        normals = np.c_[np.asarray(grasp.normals), np.zeros(3)]
        d = np.asarray(grasp.center)[None, :] - np.asarray(grasp.fingers)
        directions = np.c_[d, np.zeros(3)]
        return Contacts3D(points, normals, directions, center=np.asarray(grasp.center), delta=grasp.delta)


class ViewSource(Protocol):
    """Anything the loop can look through and move."""

    def observe(self) -> Observation: ...

    def rotate(self, axis: np.ndarray, angle: float) -> None: ...


class MeshViewSource:
    """Simulation: the exact orthographic silhouette of a mesh and its rim depth.

    ``rotation`` (3 × 3, object → gripper) is the current orientation; :meth:`rotate` turns the
    object as design note §4 says. ``smoothing`` and ``control_points`` go to the contour fit.
    """

    def __init__(
        self,
        mesh: Mesh,
        rotation: Optional[Any] = None,
        *,
        smoothing: Optional[float] = None,
        control_points: Optional[int] = None,
    ) -> None:
        if not isinstance(mesh, Mesh):
            raise InvalidInputError(f"MeshViewSource needs a graspar_rs.Mesh, got {type(mesh).__name__}")
        self.mesh = mesh
        self.rotation = np.eye(3) if rotation is None else _check_rotation(rotation)
        self.smoothing = smoothing
        self.control_points = control_points

    def observe(self) -> Observation:
        sil = silhouette(self.mesh, self.rotation)
        contour = sil.contour(self.smoothing, control_points=self.control_points)
        return Observation(contour=contour, depth=lambda p: np.atleast_1d(sil.depth_at(p)), silhouette=sil)

    def rotate(self, axis: np.ndarray, angle: float) -> None:
        self.rotation = rotation_about(axis, angle) @ self.rotation

    def reset(self, rotation: Any) -> None:
        self.rotation = _check_rotation(rotation)


Depth = Union[Callable[[np.ndarray], np.ndarray], np.ndarray, float]


class CallbackViewSource:
    """A real camera on a robot, through two callables.

    ``observe()`` returns ``(view, depth)``:

    - ``view``: a :class:`Contour`, an (N, 2) array of outline points in gripper-plane units, a
      2D bool array (a mask) or a 2D numeric array (a grayscale image). Masks and images are
      turned into contours with ``pixel_size``, ``origin``, ``threshold`` and ``bright_object``
      (see :meth:`Contour.from_mask` for the pixel convention: pixel ``(row, col)`` sits at
      ``origin + (col, row) · pixel_size``);
    - ``depth``: the rim depth along ``Z_g`` of the object above plane points — a callable
      taking a (k, 2) array and returning k depths, a 2D depth image on the same pixel grid
      (sampled bilinearly), or a single number (one depth for every contact).

    ``rotate(axis, angle)`` must move the camera so that the object turns by ``angle`` radians
    about the horizontal gripper-frame ``axis`` relative to the camera (for a camera orbiting
    a fixed object: ``Rot(axis, -angle)`` about the object's centre, in the camera's frame).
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
        self._rotate(np.asarray(axis, dtype=float).copy(), float(angle))


def _check_rotation(r: Any) -> np.ndarray:
    m = np.asarray(r, dtype=float)
    if m.shape != (3, 3) or not np.all(np.isfinite(m)):
        raise InvalidInputError(f"rotation must be a finite 3 x 3 matrix, got shape {m.shape}")
    if np.abs(m.T @ m - np.eye(3)).max() > 1e-6 or abs(np.linalg.det(m) - 1.0) > 1e-6:
        raise InvalidInputError("rotation must be a proper rotation matrix (RᵀR = I, det R = +1)")
    return m.copy()


# --------------------------------------------------------------------------- the loop


@dataclass
class View:
    """One view of the loop."""

    index: int
    #: object → gripper orientation when known (mesh sources), else None
    rotation: Optional[np.ndarray]
    contour: Contour
    plan: Plan2D
    #: the tracked bowl's bottom in this view (None when no bowl could be tracked)
    grasp: Optional[Grasp2D]
    #: δ of the tracked grasp (NaN without one)
    delta: float
    #: the programme's predicted rate s* (NaN when it failed or no grasp)
    rate: float = float("nan")
    #: the programme's camera axis (None when stationary, failed or no grasp)
    axis: Optional[np.ndarray] = None
    #: the axis and angle (radians) of the move made after this view (None, 0 for the last view)
    move_axis: Optional[np.ndarray] = None
    step: float = 0.0
    status: str = ""
    #: exact gradient of δ with respect to a small object rotation (gripper frame)
    gradient: Optional[np.ndarray] = None
    #: True when the tracked bowl vanished and the loop took the best feasible grasp instead
    switched: bool = False
    contacts: Optional[Contacts3D] = None
    observation: Optional[Observation] = field(default=None, repr=False)

    @property
    def feasible(self) -> bool:
        return self.grasp is not None and self.grasp.kind == "feasible" and self.grasp.within_limits

    def to_dict(self) -> Dict[str, Any]:
        g = self.grasp
        return {
            "index": self.index,
            "rotation": None if self.rotation is None else self.rotation.tolist(),
            "camera": None if self.rotation is None else camera_position(self.rotation).tolist(),
            "delta": _num(self.delta),
            "rate": _num(self.rate),
            "status": self.status,
            "axis": None if self.axis is None else self.axis.tolist(),
            "move_axis": None if self.move_axis is None else self.move_axis.tolist(),
            "step_deg": math.degrees(self.step),
            "gradient": None if self.gradient is None else self.gradient.tolist(),
            "switched": self.switched,
            "grasp": None
            if g is None
            else {
                "kind": g.kind,
                "within_limits": g.within_limits,
                "theta_deg": math.degrees(g.theta),
                "center": np.asarray(g.center).tolist(),
                "contacts": np.asarray(g.contacts).tolist(),
            },
            "bowls": len(self.plan.grasps),
        }


def _num(x: float) -> Optional[float]:
    return float(x) if math.isfinite(x) else None


@dataclass
class LoopResult:
    """What a :meth:`ViewpointLoop.run` did: every view, the stop reason and the best view."""

    views: List[View]
    reason: str
    strategy: str
    #: number of camera moves made (one per ``rotate`` call)
    moves: int
    #: for reason ``"view_failed"``: the error the failing view raised
    error: Optional[str] = None

    @property
    def converged(self) -> bool:
        return REASONS.get(self.reason, False)

    @property
    def best(self) -> Optional[View]:
        """The view with the lowest δ among views whose tracked grasp is feasible."""
        feasible = [v for v in self.views if v.feasible]
        return min(feasible, key=lambda v: v.delta) if feasible else None

    @property
    def deltas(self) -> np.ndarray:
        return np.array([v.delta for v in self.views])

    def to_dict(self) -> Dict[str, Any]:
        best = self.best
        return {
            "strategy": self.strategy,
            "reason": self.reason,
            "converged": self.converged,
            "moves": self.moves,
            "error": self.error,
            "best_view": None if best is None else best.index,
            "best_delta": None if best is None else _num(best.delta),
            "views": [v.to_dict() for v in self.views],
        }


class ViewpointLoop:
    """Observe → plan → step → move until the grasp is at the bottom of a 3D attractive region.

    Parameters
    ----------
    source: a :class:`MeshViewSource`, a :class:`CallbackViewSource` or anything with
        ``observe()`` and ``rotate(axis, angle)``.
    gripper: the :class:`Gripper`.
    step_deg: the fixed strategy's step (the paper's 9°); the adaptive strategy's first step
        and, doubled, its largest.
    strategy: ``"fixed"`` (the paper: turn ``step_deg`` about the programme's axis each view,
        stop when δ stops falling) or ``"adaptive"`` (see below).
    max_views: view limit (each observation is a view).
    tolerance: relative tolerance on δ (default ``5e-3`` adaptive, ``0`` fixed): a fall of δ
        below ``tolerance · δ`` does not count, and the adaptive strategy stops once it has
        located the bottom so closely that the remaining fall it predicts is below it.
    direction: where to turn — ``"programme"`` (the axis of :func:`rotation_step`, the paper's)
        or ``"gradient"`` (steepest descent of the exact slope :func:`delta_gradient`). Default:
        the programme for the fixed strategy, the gradient for the adaptive one.
    closing: passed to :func:`rotation_step` (``"direction"``, the paper's rows, or ``"normal"``).
    min_depth: passed to :func:`plan_2d`.

    Tracking. The first view takes ``plan.best`` (the best feasible grasp within the gripper's
    limits). Every later view takes the bowl bottom nearest the previous grasp, measured by
    ``|Δc| / δ + |Δθ| (mod 120°, radians) + |Δδ| / δ``. When none is nearer than
    :attr:`track_limit` the tracked bowl has vanished (merged or flattened by the move): the loop
    takes the best feasible grasp of the new view, marks the view ``switched`` and starts its
    descent afresh from there; when the view has no feasible grasp it stops with ``"no_grasp"``.

    The adaptive rule. Each descent is a line search along one axis ``a`` (the direction
    above), using δ and its exact slope ``σ = ∇δ · a`` at every view:

    1. the first trial turns ``step_deg``; while δ keeps falling and the slope stays negative,
       the next trial extrapolates the slope to zero (secant), at most doubling the last turn
       and never more than ``2 · step_deg`` in one move;
    2. once the slope turns positive or δ rises, the bottom is bracketed; the next trial is the
       crossing of the two end tangents when two views on one side had nearly equal slopes
       (a kinked bottom, as where a face of the object turns edge-on), else the minimum of the
       cubic through both ends; a view that becomes the lowest is checked by one probe just
       past it, and an end that moves twice in a row is followed by a jump of twice its last
       move past it;
    3. the search ends when the end tangents leave less than ``tolerance · δ`` under the
       lowest view, or the bracket is so narrow that its end slopes could not hide a deeper
       bottom; if the camera is then more than ``tolerance · δ`` above the lowest view it goes
       back there;
    4. the next search starts there; after a bracket, its direction is the part of the
       gradient across the last axis averaged over both ends (so a kinked valley is followed
       along its floor, not across it). When that slope is negligible the loop stops with
       ``"bottom"``. A negligible slope at a view that was never bracketed (a ridge or a
       saddle) is tried once along the programme's axis first.

    Measured on the paper's cone from its two starts it ends within 0.8 % of the lowest δ a
    brute-force scan finds, in 6 and 4 moves where the fixed schedule takes 7 and 8
    (``benches/loop_strategies.py`` gives the figures on rocks too).
    """

    track_limit: float = 0.75
    #: the adaptive rule's largest move, in units of step_deg
    max_step_factor: float = 2.0

    def __init__(
        self,
        source: ViewSource,
        gripper: Gripper,
        *,
        step_deg: float = 9.0,
        strategy: str = "fixed",
        max_views: int = 30,
        tolerance: Optional[float] = None,
        direction: Optional[str] = None,
        closing: str = "direction",
        min_depth: float = 1e-6,
    ) -> None:
        if not hasattr(source, "observe") or not hasattr(source, "rotate"):
            raise InvalidInputError("source must have observe() and rotate(axis, angle)")
        if not isinstance(gripper, Gripper):
            raise InvalidInputError(f"gripper must be a graspar_rs.Gripper, got {type(gripper).__name__}")
        if strategy not in ("fixed", "adaptive"):
            raise InvalidInputError(f"strategy must be 'fixed' or 'adaptive', got {strategy!r}")
        if not (isinstance(step_deg, (int, float)) and math.isfinite(step_deg) and 0.0 < step_deg <= 90.0):
            raise InvalidInputError(f"step_deg must be in (0, 90], got {step_deg!r}")
        if not (isinstance(max_views, int) and max_views >= 1):
            raise InvalidInputError(f"max_views must be a positive integer, got {max_views!r}")
        if direction is None:
            direction = "programme" if strategy == "fixed" else "gradient"
        if direction not in ("programme", "gradient"):
            raise InvalidInputError(f"direction must be 'programme' or 'gradient', got {direction!r}")
        if tolerance is None:
            tolerance = 0.0 if strategy == "fixed" else 5e-3
        if not (isinstance(tolerance, (int, float)) and math.isfinite(tolerance) and 0.0 <= tolerance < 1.0):
            raise InvalidInputError(f"tolerance must be in [0, 1), got {tolerance!r}")
        if closing not in ("direction", "normal"):
            raise InvalidInputError(f"closing must be 'direction' or 'normal', got {closing!r}")
        self.source = source
        self.gripper = gripper
        self.step = math.radians(step_deg)
        self.strategy = strategy
        self.max_views = max_views
        self.tolerance = float(tolerance)
        self.direction = direction
        self.closing = closing
        self.min_depth = min_depth
        # per run: camera moves made, and the last line search's step (the next one's scale)
        self._moves = 0
        self._last_step: Optional[float] = None

    # ----------------------------------------------------------------- one view

    def _view(self, index: int, previous: Optional[Grasp2D]) -> View:
        obs = self.source.observe()
        plan = plan_2d(obs.contour, self.gripper, min_depth=self.min_depth)
        rot = getattr(self.source, "rotation", None)
        rot = None if rot is None else np.array(rot, dtype=float)
        grasp, switched = self._track(plan, previous)
        view = View(index=index, rotation=rot, contour=obs.contour, plan=plan, grasp=grasp,
                    delta=grasp.delta if grasp is not None else float("nan"), switched=switched, observation=obs)
        if grasp is None:
            view.status = "no_grasp"
            return view
        contacts = obs.contacts(grasp)
        step = rotation_step(contacts, closing=self.closing)
        grad = np.asarray(delta_gradient(contacts), dtype=float)
        view.contacts = contacts
        view.rate = step.rate
        view.axis = None if step.axis is None else np.asarray(step.axis, dtype=float)
        view.status = step.status
        view.gradient = grad
        return view

    def _track(self, plan: Plan2D, previous: Optional[Grasp2D]) -> Tuple[Optional[Grasp2D], bool]:
        if previous is None:
            return plan.best, False
        best, cost = None, math.inf
        for g in plan.grasps:
            c = self.track_cost(previous, g)
            if c < cost:
                best, cost = g, c
        if best is not None and cost <= self.track_limit:
            return best, False
        return plan.best, True

    @staticmethod
    def track_cost(a: Grasp2D, b: Grasp2D) -> float:
        """How far bowl bottom ``b`` is from ``a`` (the tracking measure)."""
        d = max(a.delta, 1e-300)
        dc = float(np.linalg.norm(np.asarray(b.center) - np.asarray(a.center))) / d
        dt = abs((b.theta - a.theta + PERIOD / 2) % PERIOD - PERIOD / 2)
        return dc + dt + abs(b.delta - a.delta) / d

    def _turn(self, views: List[View], axis: np.ndarray, angle: float, previous: Optional[Grasp2D]) -> View:
        """Record the move on the last view, make it, and observe the next view (appended)."""
        views[-1].move_axis, views[-1].step = axis, angle
        self.source.rotate(axis, angle)
        self._moves += 1
        view = self._view(len(views), previous)
        views.append(view)
        return view

    # ----------------------------------------------------------------- run

    def run(self, initial_rotation: Optional[Any] = None) -> LoopResult:
        """Run from ``initial_rotation`` (sources that can be reset, like
        :class:`MeshViewSource`) or from wherever the source is now (``None``)."""
        if initial_rotation is not None:
            reset = getattr(self.source, "reset", None)
            if reset is None:
                raise InvalidInputError("this source cannot be put at an initial rotation: pass None and position it yourself")
            reset(initial_rotation)
        self._moves = 0
        self._last_step = None
        views: List[View] = []
        first = self._view(0, None)
        views.append(first)
        if first.grasp is None:
            return LoopResult(views, "no_grasp", self.strategy, self._moves)
        try:
            if self.strategy == "fixed":
                reason = self._run_fixed(views)
            else:
                reason = self._run_adaptive(views)
        except GraspError as e:
            # a later view could not be observed or planned (a contour the fit rejects, a
            # depth the contacts reject): stop there and say why; the views so far stand
            return LoopResult(views, "view_failed", self.strategy, self._moves, error=f"{type(e).__name__}: {e}")
        return LoopResult(views, reason, self.strategy, self._moves)

    def _axis_for(self, view: View) -> Optional[np.ndarray]:
        if self.direction == "programme":
            return view.axis
        return None if view.gradient is None else _descent_axis(view.gradient)

    def _stop_status(self, view: View) -> Optional[str]:
        if view.grasp is None:
            return "no_grasp"
        if view.status == "stationary":
            return "stationary"
        if view.status in ("infeasible", "numerical") and self.direction == "programme":
            return "solver"
        return None

    def _run_fixed(self, views: List[View]) -> str:
        cur = views[-1]
        while True:
            stop = self._stop_status(cur)
            if stop is not None:
                return stop
            if len(views) >= self.max_views:
                return "max_views"
            axis = self._axis_for(cur)
            if axis is None:
                return "stationary"
            nxt = self._turn(views, axis, self.step, cur.grasp)
            if nxt.grasp is None:
                return "no_grasp"
            if not nxt.switched and nxt.delta >= cur.delta * (1.0 - self.tolerance):
                return "delta_rose"
            cur = nxt

    # The adaptive strategy: line searches along one axis with exact slopes.
    def _run_adaptive(self, views: List[View]) -> str:
        base = views[-1]
        cross: Optional[np.ndarray] = None  # slope across the last axis, averaged over its bracket
        probed_flat = False  # a flat start was tried along the programme's axis
        while True:
            stop = self._stop_status(base)
            if stop is not None:
                return stop
            assert base.gradient is not None
            grad = np.array([base.gradient[0], base.gradient[1], 0.0])
            if self.direction == "programme" and cross is None and base.axis is not None and float(grad @ base.axis) < 0.0:
                axis = base.axis
                slope0 = float(grad @ axis)
            else:
                d = grad if cross is None else cross
                descent = _descent_axis(d)
                if descent is None:
                    return "bottom"
                axis = descent
                slope0 = -float(np.linalg.norm(d[:2]))
            # negligible slope: even the largest first turn (2·step_deg, or step_deg / 2 along a
            # valley floor) could not lower δ by tolerance·δ
            reach = (0.5 if cross is not None else 2.0) * self.step
            if -slope0 * reach <= self.tolerance * base.delta:
                if cross is not None or probed_flat:
                    return "bottom"
                # flat but not bracketed: a ridge or saddle of δ over the views can be flat too.
                # The programme still sees a way to close the fingers: try its axis once.
                if base.axis is None:
                    return "stationary"
                axis = base.axis
                slope0 = min(float(grad @ axis), 0.0)
                probed_flat = True
            out = self._line_search(views, base, axis, slope0, valley=cross is not None)
            if isinstance(out, str):
                return out
            new_base, bracket = out
            if bracket is not None:
                mean = np.mean([v.gradient for v in bracket if v.gradient is not None], axis=0)
                cs = np.array([mean[0], mean[1], 0.0])
                cross = cs - (cs @ axis) * axis
            else:
                cross = None
            if new_base is base:
                # no lower view along this axis
                return "bottom" if bracket is not None else "delta_rose"
            if new_base.delta < base.delta:
                probed_flat = False
            base = new_base

    def _line_search(self, views: List[View], base: View, axis: np.ndarray, slope0: float, valley: bool = False) -> Any:
        """Search along ``axis`` from ``base`` (position 0). Returns ``(view, bracket)``: the
        lowest view found (the camera is left there) and, when the bottom was bracketed, the
        two bracket end views; or a stop reason."""
        tol = self.tolerance * base.delta
        pos = 0.0  # where the camera is along the axis, radians
        lo = (0.0, base.delta, slope0, base)
        hi: Optional[Tuple[float, float, float, View]] = None
        best = lo
        kinked = False  # two views on one side of the bottom with nearly equal slopes
        last_moved, same_side = "", 0
        probed = False  # the last trial was a probe just past the lowest view
        max_move = self.max_step_factor * self.step
        trial = self.step if self._last_step is None else min(max(self._last_step, 0.05 * self.step), max_move)
        if valley:
            # along the floor of a kinked valley the scale is unknown: start small
            trial = min(trial, 0.25 * self.step)
        while True:
            if len(views) >= self.max_views:
                return "max_views"
            v = self._turn(views, axis, trial - pos, best[3].grasp)
            pos = trial
            if v.grasp is None:
                return "no_grasp"
            if v.switched:
                # the tracked bowl vanished: start afresh from the new bowl
                self._last_step = None
                return v, None
            assert v.gradient is not None
            s = float(v.gradient @ axis)
            point = (pos, v.delta, s, v)
            if v.delta < best[1]:
                best = point
            if hi is None and v.delta < lo[1] and s < 0.0:
                # still falling: extrapolate the slope to zero (secant), at most doubling
                a0, s0 = lo[0], lo[2]
                kinked = kinked or abs(s - s0) <= 0.25 * abs(s0)
                lo = point
                ext = pos + (-s) * (pos - a0) / (s - s0) if s > s0 else math.inf
                ext = min(ext, pos + 2.0 * (pos - a0), pos + max_move)
                if -s * (ext - pos) <= tol:
                    self._last_step = pos
                    return v, None
                trial = ext
                continue
            # the bottom is bracketed: update the end on this view's side
            if hi is None:
                moved, prev = "hi", None
                hi = point
            elif s < 0.0 and v.delta <= lo[1]:
                kinked = kinked or abs(s - lo[2]) <= 0.25 * abs(lo[2])
                moved, prev = "lo", lo[0]
                lo = point
            else:
                kinked = kinked or (hi[2] > 0 and abs(s - hi[2]) <= 0.25 * abs(hi[2]))
                moved, prev = "hi", hi[0]
                hi = point
            same_side = same_side + 1 if moved == last_moved else 1
            last_moved = moved
            a, fa, sa = lo[0], lo[1], lo[2]
            b, fb, sb = hi[0], hi[1], hi[2]
            width = b - a
            # Done when (i) the end tangents, which bound a convex bottom from below, leave less
            # than tolerance·δ under the lowest view, or (ii) the bracket is so narrow that,
            # with slopes no steeper than at its ends, the bottom cannot lie deeper than that.
            tx = (fb - fa + sa * a - sb * b) / (sa - sb) if sb > sa else math.nan
            bound = fa + sa * (tx - a) if a <= tx <= b else -math.inf
            if best[1] - bound <= tol or width * max(abs(sa), abs(sb)) <= 2.0 * tol or width <= 1e-9:
                self._last_step = best[0] if best[0] > 0 else None
                if v.delta > best[1] + tol:
                    # the camera is not within the tolerance of the lowest view: go back there
                    self._park(views, axis, pos, best)
                    return best[3], (lo[3], hi[3])
                return v, (lo[3], hi[3])
            if best is point and prev is not None and not probed:
                # this view is the lowest so far and came from an interpolation, which is usually
                # right: check it with one probe just past it, as close as the tolerance allows
                need = 2.0 * tol / max(abs(sa), abs(sb), 1e-300)
                trial = pos - 0.3 * need if moved == "hi" else pos + 0.3 * need
                trial = min(max(trial, a + 0.02 * width), b - 0.02 * width)
                probed = True
                continue
            probed = False
            if same_side >= 2 and prev is not None:
                # the same end moved twice: the other end's tangent is misleading (the function
                # is curved between them), so probe past the bottom from the moving end
                jump = 2.0 * abs(pos - prev)
                trial = pos - jump if moved == "hi" else pos + jump
                trial = min(max(trial, a + 0.02 * width), b - 0.02 * width)
                continue
            trial = self._interpolate(lo, hi, tx if kinked else None)

    @staticmethod
    def _interpolate(lo: Tuple[float, float, float, Any], hi: Tuple[float, float, float, Any], tangent: Optional[float]) -> float:
        """Next trial inside the bracket: the crossing of the end tangents when the bottom looks
        kinked, else the minimum of the cubic Hermite interpolant; kept 2 % inside."""
        a, fa, sa = lo[0], lo[1], lo[2]
        b, fb, sb = hi[0], hi[1], hi[2]
        w = b - a
        t = math.nan
        if tangent is not None and math.isfinite(tangent):
            t = tangent
        else:
            d1 = sa + sb - 3.0 * (fa - fb) / (a - b)
            disc = d1 * d1 - sa * sb
            if disc >= 0.0:
                d2 = math.sqrt(disc)
                denom = sb - sa + 2.0 * d2
                if denom != 0.0:
                    t = b - w * (sb + d2 - d1) / denom
        if not (math.isfinite(t) and a < t < b):
            t = a + 0.5 * w
        return min(max(t, a + 0.02 * w), b - 0.02 * w)

    def _park(self, views: List[View], axis: np.ndarray, pos: float, best: Tuple[float, float, float, View]) -> None:
        """Move the camera back to the lowest view of the search if it is not there, and
        observe again so that the last view is where the camera is (within the view limit)."""
        if abs(best[0] - pos) <= 1e-15 or len(views) >= self.max_views:
            return
        self._turn(views, axis, best[0] - pos, best[3].grasp)


# --------------------------------------------------------------------------- the map


@dataclass
class AttractiveRegionMap:
    """δ of the best feasible grasp over a grid of camera positions (paper Fig. 5).

    ``polar`` (radians from the object's +z axis) and ``azimuth`` (radians about it) give the
    camera position ``(sin p cos a, sin p sin a, cos p)`` on the view sphere in object
    coordinates; ``delta[i, j]`` is for ``polar[i]``, ``azimuth[j]`` (NaN where no feasible grasp).
    """

    polar: np.ndarray
    azimuth: np.ndarray
    delta: np.ndarray

    def to_dict(self) -> Dict[str, Any]:
        return {
            "polar_deg": np.degrees(self.polar).tolist(),
            "azimuth_deg": np.degrees(self.azimuth).tolist(),
            "delta": [[_num(float(x)) for x in row] for row in self.delta],
        }


def view_sphere_point(polar: float, azimuth: float) -> np.ndarray:
    """The unit vector at ``polar`` (from +z) and ``azimuth`` (about z), radians."""
    return np.array([math.sin(polar) * math.cos(azimuth), math.sin(polar) * math.sin(azimuth), math.cos(polar)])


def camera_rotation(polar: float, azimuth: float) -> np.ndarray:
    """Object → gripper rotation for a camera at polar/azimuth angles on the view sphere."""
    cam = view_sphere_point(polar, azimuth)
    return rotation_from_view(-cam, up=(0.0, 0.0, 1.0) if abs(cam[2]) < 0.999 else (1.0, 0.0, 0.0))


def attractive_region_map(
    mesh: Mesh,
    gripper: Gripper,
    *,
    polar_steps: int = 19,
    azimuth_steps: int = 36,
    progress: Union[bool, Callable[[int, int], None]] = True,
    min_depth: float = 1e-6,
) -> AttractiveRegionMap:
    """δ of the best feasible grasp for every camera position of a polar × azimuth grid.

    ``progress``: True prints a progress line to stderr while it computes, a callable receives
    ``(done, total)`` after each view, False is silent."""
    if not isinstance(mesh, Mesh):
        raise InvalidInputError(f"attractive_region_map needs a graspar_rs.Mesh, got {type(mesh).__name__}")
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
