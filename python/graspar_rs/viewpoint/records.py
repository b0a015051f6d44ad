"""What a run records: every view (:class:`View`), every view that failed
(:class:`FailedView`), the check of the answer (:class:`Certificate`) and the run's result
(:class:`LoopResult`) with its stop reason (:data:`REASONS`)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np

from .._core import Contacts3D, Contour, Grasp2D, Plan2D
from .rotations import camera_position
from .sources import Observation

__all__ = ["Certificate", "FailedView", "LoopResult", "REASONS", "View"]

#: Every stop reason, whether it counts as converged, and what it means. ``converged`` says
#: that the strategy's own stopping rule was met at a feasible grasp; only ``"bottom"`` is
#: *certified* (see :class:`Certificate`).
REASONS: Dict[str, Tuple[bool, str]] = {
    "bottom": (True, "certified: no camera rotation within the certificate's radius lowers the tracked feasible bowl's δ by more than the tolerance"),
    "stationary": (True, "the programme's rate s* is negligible at a feasible grasp (not certified: a saddle or a ridge is stationary too)"),
    "delta_rose": (True, "fixed schedule: δ did not fall at the next step; the answer is the view before (not certified)"),
    "trap": (False, "the descent ran into traps (the tracked bowl turned into a trap, left the gripper's limits or vanished) and no other feasible bowl was left; the answer is the best feasible view seen"),
    "uncertified": (False, "the descent stalled: no lower view near the lowest one, which its local model could not certify; the answer is the best feasible view seen"),
    "max_views": (False, "the view limit was reached before a stop rule was met; the answer is the best feasible view seen"),
    "no_grasp": (False, "no view visited, the search included, had a feasible grasp within the gripper's limits"),
    "solver": (False, "the rotation programme failed (status 'infeasible' or 'numerical') where its axis was needed"),
    "view_failed": (False, "no view could be observed, or the source could not move the camera (see LoopResult.failures)"),
}


#: the layout version of the loop records' ``to_dict`` (as the compiled classes')
VERSION = 1


def _num(x: float) -> Union[float, str, None]:
    """A float as a JSON-ready value: itself when finite, None for NaN, "inf" or "-inf"."""
    x = float(x)
    if math.isfinite(x):
        return x
    return None if math.isnan(x) else ("inf" if x > 0 else "-inf")


def _real(v: Any) -> float:
    """The float :func:`_num` wrote."""
    return float("nan") if v is None else float(v)


def _array(v: Any) -> Optional[np.ndarray]:
    return None if v is None else np.array(v, dtype=float)


def _list(a: Optional[np.ndarray]) -> Optional[list]:
    return None if a is None else np.asarray(a, dtype=float).tolist()


def _check(d: Any, kind: str) -> Dict[str, Any]:
    """``d`` as a dict of ``kind``'s layout, or a ValueError naming what is wrong."""
    if not isinstance(d, dict):
        raise ValueError(f"{kind}.from_dict: expected a dict (from {kind}.to_dict), got {type(d).__name__}")
    if d.get("type") != kind:
        raise ValueError(f"{kind}.from_dict: \"type\" is {d.get('type')!r}, not {kind!r}")
    if d.get("version") != VERSION:
        raise ValueError(f"{kind}.from_dict: \"version\" {d.get('version')!r} is not a layout this version reads ({VERSION})")
    return d


def _same(a: Any, b: Any) -> bool:
    """Records are equal when their dicts are (arrays compared exactly, NaN equal to NaN)."""
    return type(a) is type(b) and a.to_dict() == b.to_dict()


@dataclass(eq=False)
class View:
    """One view of a run: what was seen, the bowl tracked in it and the exact slope there.

    Made by :class:`ViewpointLoop`; each field is described where it is declared. Angles are
    radians, lengths the source's plane units; rotations take object to gripper frame.

    Views compare equal when their :meth:`to_dict` are. :meth:`to_dict`, :meth:`from_dict`
    and pickling keep every field but :attr:`observation` (the source's live output, whose
    depth function may be any callable); a restored view has ``observation=None``.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
    >>> loop = ViewpointLoop(MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5)), gr.Gripper(4.0, 0.5))
    >>> result = loop.run(rotation_about([1.0, 1.0, 0.0], 0.4))
    >>> view = result.views[0]
    >>> view.index, view.role, view.feasible, view.status
    (0, 'start', True, 'optimal')
    """

    index: int
    #: the source's object → gripper orientation when it reports one (mesh sources), else None
    rotation: Optional[np.ndarray]
    #: the loop's own record of the orientation, relative to the run's first view
    #: (``pose = Rot_k ⋯ Rot_1``, the moves made); exact for any source that moves as told
    pose: np.ndarray
    contour: Contour
    plan: Plan2D
    #: the tracked bowl's bottom in this view (None when no bowl could be tracked)
    grasp: Optional[Grasp2D]
    #: δ of the tracked grasp (NaN without one)
    delta: float
    #: what the view was for: "start", "search", "step" (a descent or schedule step),
    #: "probe" (a certificate's probe), "return" (back to the answer)
    role: str = "step"
    #: which bowl is tracked: views with the same number follow one bowl continuously
    bowl: int = 0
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
    #: True when the loop took another bowl at this view (the tracked one vanished, turned
    #: into a trap or left the gripper's limits)
    switched: bool = False
    contacts: Optional[Contacts3D] = None
    #: the contour's area centroid, the reference the tracking measures grasp centres from
    centroid: np.ndarray = field(default_factory=lambda: np.zeros(2), repr=False)
    observation: Optional[Observation] = field(default=None, repr=False)

    @property
    def feasible(self) -> bool:
        """Whether the tracked grasp is a feasible attractive region's bottom within the gripper's limits."""
        return self.grasp is not None and self.grasp.kind == "feasible" and self.grasp.within_limits

    @property
    def direction(self) -> np.ndarray:
        """The view direction in the run's object frame (``poseᵀ e_z``), shape (3,)."""
        return self.pose[2, :].copy()

    def to_dict(self) -> Dict[str, Any]:
        """The view as plain JSON-ready values.

        Returns
        -------
        dict
            Index, role, bowl, rotation and camera position, δ, feasibility, the programme's
            rate, status and axes, the move (``step_deg`` in degrees, ``step`` in radians),
            the exact gradient, a summary of the tracked grasp (``grasp``) and the number of
            bowls; and for :meth:`from_dict` the pose, the contour, the plan, the tracked
            grasp's position in it, the contacts and the centroid, with ``type`` and
            ``version`` (of the layout). Floats that are not finite are None (NaN),
            ``"inf"`` or ``"-inf"``.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> loop = ViewpointLoop(MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5)), gr.Gripper(4.0, 0.5))
        >>> result = loop.run(rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> sorted(result.views[0].to_dict())[:4]
        ['axis', 'bowl', 'bowls', 'camera']
        """
        g = self.grasp
        return {
            "index": self.index,
            "role": self.role,
            "bowl": self.bowl,
            "rotation": None if self.rotation is None else self.rotation.tolist(),
            "camera": None if self.rotation is None else camera_position(self.rotation).tolist(),
            "delta": _num(self.delta),
            "feasible": self.feasible,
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
            "type": "View",
            "version": VERSION,
            "pose": _list(self.pose),
            "step": self.step,
            "contour": self.contour.to_dict(),
            "plan": self.plan.to_dict(),
            "grasp_index": self._grasp_index(),
            "grasp_state": None if g is None or self._grasp_index() is not None else g.to_dict(),
            "contacts": None if self.contacts is None else self.contacts.to_dict(),
            "centroid": _list(self.centroid),
        }

    def _grasp_index(self) -> Optional[int]:
        """Where the tracked grasp is in ``plan.grasps`` (None when it is not there)."""
        if self.grasp is None:
            return None
        grasps = self.plan.grasps
        for k, other in enumerate(grasps):
            if other is self.grasp:
                return k
        for k, other in enumerate(grasps):
            if other == self.grasp:
                return k
        return None

    @classmethod
    def from_dict(cls, state: Dict[str, Any]) -> "View":
        """The view :meth:`to_dict` saved (also after a JSON round trip), without its observation.

        Parameters
        ----------
        state : dict
            What :meth:`to_dict` returned.

        Returns
        -------
        View
            Equal to the saved view; its grasp is one of its plan's grasps, as it was.

        Raises
        ------
        ValueError
            Not a view's dict of a known version, or a key missing
            (:class:`~graspar_rs.InvalidInputError` from the compiled parts it holds).

        Examples
        --------
        >>> import json, numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, View, ViewpointLoop, rotation_about
        >>> loop = ViewpointLoop(MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5)), gr.Gripper(4.0, 0.5))
        >>> view = loop.run(rotation_about([1.0, 1.0, 0.0], 0.4)).views[0]
        >>> View.from_dict(json.loads(json.dumps(view.to_dict()))) == view
        True
        """
        d = _check(state, "View")
        try:
            plan = Plan2D.from_dict(d["plan"])
            k = d["grasp_index"]
            if k is not None:
                grasp: Optional[Grasp2D] = plan.grasps[int(k)]
            elif d["grasp_state"] is not None:
                grasp = Grasp2D.from_dict(d["grasp_state"])
            else:
                grasp = None
            return cls(
                index=int(d["index"]),
                rotation=_array(d["rotation"]),
                pose=np.array(d["pose"], dtype=float),
                contour=Contour.from_dict(d["contour"]),
                plan=plan,
                grasp=grasp,
                delta=_real(d["delta"]),
                role=str(d["role"]),
                bowl=int(d["bowl"]),
                rate=_real(d["rate"]),
                axis=_array(d["axis"]),
                move_axis=_array(d["move_axis"]),
                step=float(d["step"]),
                status=str(d["status"]),
                gradient=_array(d["gradient"]),
                switched=bool(d["switched"]),
                contacts=None if d["contacts"] is None else Contacts3D.from_dict(d["contacts"]),
                centroid=np.array(d["centroid"], dtype=float),
            )
        except KeyError as e:
            raise ValueError(f"View.from_dict: {e.args[0]!r} is missing") from None
        except IndexError:
            raise ValueError(f"View.from_dict: \"grasp_index\" {d['grasp_index']!r} is not one of the plan's grasps") from None

    def __eq__(self, other: object) -> bool:
        # the index first: views of one run differ there, and the dicts are large
        return isinstance(other, View) and self.index == other.index and _same(self, other)

    def __getstate__(self) -> Dict[str, Any]:
        state = dict(self.__dict__)
        state["observation"] = None
        return state


@dataclass(frozen=True, eq=False)
class FailedView:
    """A camera position whose view could not be observed or planned, after retries.

    Kept in :attr:`LoopResult.failures`; each field is described where it is declared.

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.viewpoint import FailedView
    >>> FailedView(3, np.eye(3), "step", "ImageError: no object", 2).to_dict()["error"]
    'ImageError: no object'
    """

    #: how many views (failed ones included) came before it
    position: int
    #: the loop's orientation record there (relative to the first view)
    pose: np.ndarray
    role: str
    #: ``"ExceptionType: message"`` of the last attempt
    error: str
    attempts: int

    def to_dict(self) -> Dict[str, Any]:
        """The failure as plain JSON-ready values.

        Returns
        -------
        dict
            ``position``, ``role``, ``error``, ``attempts`` and the ``pose``, with ``type``
            and ``version`` (of the layout).

        Examples
        --------
        >>> import numpy as np
        >>> from graspar_rs.viewpoint import FailedView
        >>> FailedView(0, np.eye(3), "start", "OSError: camera", 1).to_dict()["error"]
        'OSError: camera'
        """
        return {
            "position": self.position,
            "role": self.role,
            "error": self.error,
            "attempts": self.attempts,
            "type": "FailedView",
            "version": VERSION,
            "pose": _list(self.pose),
        }

    @classmethod
    def from_dict(cls, state: Dict[str, Any]) -> "FailedView":
        """The failure :meth:`to_dict` saved.

        Parameters
        ----------
        state : dict
            What :meth:`to_dict` returned.

        Returns
        -------
        FailedView
            Equal to the saved one.

        Raises
        ------
        ValueError
            Not a failure's dict of a known version, or a key missing.

        Examples
        --------
        >>> import numpy as np
        >>> from graspar_rs.viewpoint import FailedView
        >>> f = FailedView(3, np.eye(3), "step", "ImageError: no object", 2)
        >>> FailedView.from_dict(f.to_dict()) == f
        True
        """
        d = _check(state, "FailedView")
        try:
            return cls(int(d["position"]), np.array(d["pose"], dtype=float), str(d["role"]), str(d["error"]), int(d["attempts"]))
        except KeyError as e:
            raise ValueError(f"FailedView.from_dict: {e.args[0]!r} is missing") from None

    def __eq__(self, other: object) -> bool:
        return _same(self, other)


@dataclass(frozen=True, eq=False)
class Certificate:
    """The check behind a ``"bottom"``.

    Within ``radius`` of the answer's view, no camera rotation lowers the tracked bowl's δ
    by more than ``tolerance · δ``.

    ``method`` says which local model of δ over view directions gave the bound:
    ``"quadratic"`` (a second-order model fitted to δ and the exact gradient at the answer
    and at nearby views of the same bowl, in at least two independent directions) or
    ``"cutting-planes"`` (the largest of the tangent planes of δ at nearby views surrounding
    the answer: a lower bound where δ is convex, as at a kinked bottom of a faceted object).
    Both models are checked against the views they were built from; ``margin`` is the worst
    misfit and is subtracted from the bound. A certificate that did not pass says why in
    ``detail``. Each field is described where it is declared.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
    >>> source = MeshViewSource(gr.shapes.mineral_cone(1.0, 2.0, 0.2, 48))
    >>> loop = ViewpointLoop(source, gr.Gripper(3.0, 0.05), strategy="adaptive")
    >>> certificate = loop.run(rotation_about([1.0, 0.0, 0.0], np.radians(60))).certificate
    >>> certificate.passed, certificate.relative_drop <= certificate.tolerance
    (True, True)
    """

    passed: bool
    method: str
    #: radians
    radius: float
    tolerance: float
    #: δ at the answer
    delta: float
    #: the lowest δ the model allows within the radius, less the margin
    bound: float
    margin: float
    #: angle (radians) from the answer to where the model is lowest within the radius
    minimiser_angle: float
    #: the views the model was built from (the answer first)
    views: Tuple[int, ...]
    detail: str = ""

    @property
    def relative_drop(self) -> float:
        """How much lower than the answer's δ the model allows, relative to δ (0 when it allows none)."""
        return max(0.0, (self.delta - self.bound) / self.delta)

    def to_dict(self) -> Dict[str, Any]:
        """The certificate as plain JSON-ready values.

        Returns
        -------
        dict
            The fields, with the radius and minimiser angle in degrees (``radius_deg``,
            ``minimiser_deg``; ``radius`` and ``minimiser_angle`` in radians too), floats
            that are not finite as None (NaN), ``"inf"`` or ``"-inf"``, and ``type`` and
            ``version`` (of the layout).

        Examples
        --------
        >>> from graspar_rs.viewpoint import Certificate
        >>> c = Certificate(True, "quadratic", 0.1, 5e-3, 1.0, 0.999, 0.0, 0.05, (4, 2, 3))
        >>> c.to_dict()["views"], round(c.to_dict()["radius_deg"], 3)
        ([4, 2, 3], 5.73)
        """
        return {
            "passed": self.passed,
            "method": self.method,
            "radius_deg": math.degrees(self.radius),
            "tolerance": _num(self.tolerance),
            "delta": _num(self.delta),
            "bound": _num(self.bound),
            "margin": _num(self.margin),
            "minimiser_deg": math.degrees(self.minimiser_angle),
            "views": list(self.views),
            "detail": self.detail,
            "type": "Certificate",
            "version": VERSION,
            "radius": self.radius,
            "minimiser_angle": self.minimiser_angle,
        }

    @classmethod
    def from_dict(cls, state: Dict[str, Any]) -> "Certificate":
        """The certificate :meth:`to_dict` saved.

        Parameters
        ----------
        state : dict
            What :meth:`to_dict` returned.

        Returns
        -------
        Certificate
            Equal to the saved one.

        Raises
        ------
        ValueError
            Not a certificate's dict of a known version, or a key missing.

        Examples
        --------
        >>> from graspar_rs.viewpoint import Certificate
        >>> c = Certificate(True, "quadratic", 0.1, 5e-3, 1.0, 0.999, 0.0, 0.05, (4, 2, 3))
        >>> Certificate.from_dict(c.to_dict()) == c
        True
        """
        d = _check(state, "Certificate")
        try:
            return cls(
                passed=bool(d["passed"]),
                method=str(d["method"]),
                radius=float(d["radius"]),
                tolerance=_real(d["tolerance"]),
                delta=_real(d["delta"]),
                bound=_real(d["bound"]),
                margin=_real(d["margin"]),
                minimiser_angle=float(d["minimiser_angle"]),
                views=tuple(int(v) for v in d["views"]),
                detail=str(d["detail"]),
            )
        except KeyError as e:
            raise ValueError(f"Certificate.from_dict: {e.args[0]!r} is missing") from None

    def __eq__(self, other: object) -> bool:
        return _same(self, other)

    def __hash__(self) -> int:
        return hash((self.passed, self.method, self.views))


@dataclass(eq=False)
class LoopResult:
    """What a :meth:`ViewpointLoop.run` did: every view, the stop reason and the answer.

    ``reason`` is a key of :data:`REASONS`; each field is described where it is declared.
    Results compare equal when their :meth:`to_dict` are; :meth:`to_dict`,
    :meth:`from_dict` and pickling keep everything but the views' observations (see
    :class:`View`), so results cross process boundaries (``multiprocessing``).

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
    >>> loop = ViewpointLoop(MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5)), gr.Gripper(4.0, 0.5))
    >>> result = loop.run(rotation_about([1.0, 1.0, 0.0], 0.4))
    >>> result.reason, result.converged, result.certified, result.answer is result.lowest
    ('delta_rose', True, False, True)
    """

    views: List[View]
    reason: str
    strategy: str
    #: number of camera moves made (one per ``rotate`` call)
    moves: int
    #: the view the loop recommends: the certified bottom for ``"bottom"``, else the view
    #: with the lowest δ among those whose tracked grasp is feasible and within the gripper's
    #: limits (None when there is none)
    answer: Optional[View] = None
    #: the check of the answer (None when none was made)
    certificate: Optional[Certificate] = None
    #: views that could not be observed or planned, in order
    failures: List[FailedView] = field(default_factory=list)
    #: True when the camera ended at the answer's view
    camera_at_answer: bool = False

    @property
    def converged(self) -> bool:
        """The strategy's stopping rule was met at a feasible grasp (see :data:`REASONS`)."""
        return REASONS.get(self.reason, (False, ""))[0] and self.answer is not None and self.answer.feasible

    @property
    def certified(self) -> bool:
        """The answer passed its :class:`Certificate` (reason ``"bottom"``)."""
        return self.certificate is not None and self.certificate.passed and self.reason == "bottom"

    @property
    def best(self) -> Optional[View]:
        """The answer (kept under its older name)."""
        return self.answer

    @property
    def lowest(self) -> Optional[View]:
        """The view with the lowest δ among views whose tracked grasp is feasible (None when there is none)."""
        feasible = [v for v in self.views if v.feasible]
        return min(feasible, key=lambda v: v.delta) if feasible else None

    @property
    def error(self) -> Optional[str]:
        """The last failed view's error (None when no view failed)."""
        return self.failures[-1].error if self.failures else None

    @property
    def deltas(self) -> np.ndarray:
        """δ of the tracked grasp at every view, shape (len(views),), plane units (NaN where none)."""
        return np.array([v.delta for v in self.views])

    def to_dict(self) -> Dict[str, Any]:
        """The run as plain JSON-ready values (for ``json.dump``).

        Returns
        -------
        dict
            Strategy, reason, ``converged``, ``certified``, moves, ``camera_at_answer``, the last
            error, the answer's view index and δ (``best_view``, ``best_delta``), the certificate,
            the failures and every view (:meth:`View.to_dict`), the answer's position among
            the views, and ``type`` and ``version`` (of the layout): all :meth:`from_dict`
            needs.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> loop = ViewpointLoop(MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5)), gr.Gripper(4.0, 0.5))
        >>> result = loop.run(rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> import json
        >>> json.loads(json.dumps(result.to_dict()))["reason"]
        'delta_rose'
        """
        a = self.answer
        return {
            "strategy": self.strategy,
            "reason": self.reason,
            "converged": self.converged,
            "certified": self.certified,
            "moves": self.moves,
            "camera_at_answer": self.camera_at_answer,
            "error": self.error,
            "best_view": None if a is None else a.index,
            "best_delta": None if a is None else _num(a.delta),
            "certificate": None if self.certificate is None else self.certificate.to_dict(),
            "failures": [f.to_dict() for f in self.failures],
            "views": [v.to_dict() for v in self.views],
            "type": "LoopResult",
            "version": VERSION,
            "answer_position": self._answer_position(),
        }

    def _answer_position(self) -> Optional[int]:
        if self.answer is None:
            return None
        for k, v in enumerate(self.views):
            if v is self.answer:
                return k
        for k, v in enumerate(self.views):
            if v == self.answer:
                return k
        return None

    @classmethod
    def from_dict(cls, state: Dict[str, Any]) -> "LoopResult":
        """The run :meth:`to_dict` saved (also after a JSON round trip).

        Parameters
        ----------
        state : dict
            What :meth:`to_dict` returned.

        Returns
        -------
        LoopResult
            Equal to the saved run; its answer is one of its views, as it was. The views
            have no observation.

        Raises
        ------
        ValueError
            Not a run's dict of a known version, a key missing, or an answer that is not one
            of the views (:class:`~graspar_rs.InvalidInputError` from the compiled parts).

        Examples
        --------
        >>> import json, numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import LoopResult, MeshViewSource, ViewpointLoop, rotation_about
        >>> loop = ViewpointLoop(MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5)), gr.Gripper(4.0, 0.5))
        >>> result = loop.run(rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> back = LoopResult.from_dict(json.loads(json.dumps(result.to_dict())))
        >>> back == result, back.answer is back.views[result.views.index(result.answer)]
        (True, True)
        """
        d = _check(state, "LoopResult")
        try:
            views = [View.from_dict(v) for v in d["views"]]
            k = d["answer_position"]
            if k is None and d["best_view"] is not None:
                raise ValueError("LoopResult.from_dict: the answer is not one of the saved views")
            if k is not None and not 0 <= int(k) < len(views):
                raise ValueError(f"LoopResult.from_dict: \"answer_position\" {k!r} is not one of the {len(views)} views")
            return cls(
                views=views,
                reason=str(d["reason"]),
                strategy=str(d["strategy"]),
                moves=int(d["moves"]),
                answer=None if k is None else views[int(k)],
                certificate=None if d["certificate"] is None else Certificate.from_dict(d["certificate"]),
                failures=[FailedView.from_dict(f) for f in d["failures"]],
                camera_at_answer=bool(d["camera_at_answer"]),
            )
        except KeyError as e:
            raise ValueError(f"LoopResult.from_dict: {e.args[0]!r} is missing") from None

    def __eq__(self, other: object) -> bool:
        return _same(self, other)
