"""The loop itself: settings, checks of its arguments, and one run (design note §5)."""

from __future__ import annotations

import logging
import math
from typing import Any, Optional

import numpy as np

from .._core import DEFAULT_MIN_DEPTH, Gripper, InvalidInputError
from .adaptive import AdaptiveDescent
from .fixed import FixedSchedule
from .records import FailedView, LoopResult
from .session import MoveFailed, Session, Settings
from .sources import ViewSource
from .strategy import Outcome, Strategy
from .tracking import track_cost

log = logging.getLogger("graspar_rs.viewpoint")

__all__ = ["ViewpointLoop"]


class ViewpointLoop:
    """Observe → plan → step → move until the grasp is at the bottom of a 3D attractive region.

    Each view: observe the object, plan in 2D, keep the bowl tracked from the previous view,
    lift its grasp to three rim contacts, take the exact slope of δ (and the paper's rotation
    programme), move the camera; the strategy decides the move and when to stop.

    Parameters
    ----------
    source : ViewSource
        A :class:`MeshViewSource`, a :class:`CallbackViewSource` or anything with what
        :class:`ViewSource` lists.
    gripper : Gripper
        The gripper, in the source's plane units.
    step_deg : float, default 9.0
        The fixed strategy's step (the paper's 9°); the adaptive strategy's first trust
        radius. Degrees, in (0, 90].
    strategy : {'fixed', 'adaptive'}, default 'fixed'
        ``'fixed'`` (the paper: turn ``step_deg`` about the programme's axis each view, stop
        when δ stops falling; :class:`~graspar_rs.viewpoint.fixed.FixedSchedule`) or
        ``'adaptive'`` (a trust-region descent with the exact slope that ends only at a
        certified bottom; :class:`~graspar_rs.viewpoint.adaptive.AdaptiveDescent`).
    max_views : int, default 30
        View limit (every camera position looked at counts, failed ones too).
    tolerance : float, optional
        Relative tolerance on δ, in [0, 1) (default ``5e-3`` adaptive, ``0`` fixed). Fixed: a
        fall of δ below ``tolerance · δ`` does not count. Adaptive: the certificate's
        tolerance (must be positive).
    direction : {'programme', 'gradient'}, optional
        The fixed strategy's axis: ``'programme'`` (the axis of :func:`rotation_step`, the
        paper's; the default) or ``'gradient'`` (steepest descent of the exact slope
        :func:`delta_gradient`). The adaptive strategy always uses ``'gradient'``.
    closing : {'direction', 'normal'}, default 'direction'
        Passed to :func:`rotation_step`.
    min_depth : float, default 1e-6
        Passed to :func:`plan_2d`.
    certify_deg : float, default 6.0
        The certificate's radius (adaptive), degrees in (0, 45]: no camera rotation up to this
        angle may lower the tracked bowl's δ by more than ``tolerance · δ``.
    max_step_deg : float, optional
        The adaptive rule's largest move, degrees in (0, 180] (default ``4 · step_deg``, at
        most 90).
    retries : int, default 1
        How often a failing view is observed again before it is skipped (its error recorded
        in :attr:`LoopResult.failures`), 0 to 10.
    return_to_answer : bool, optional
        Move the camera back to the answer's view at the end (default: True for the adaptive
        strategy, False for the fixed one, which stops one step past its answer as in the
        paper). The move and its view count in ``moves`` and ``max_views``.

    Attributes
    ----------
    source : ViewSource
        The source.
    gripper : Gripper
        The gripper.
    track_limit : float
        The tracking measure's limit (see :func:`~graspar_rs.viewpoint.tracking.track_cost`).

    Raises
    ------
    InvalidInputError
        A source without ``observe`` and ``rotate``, a gripper that is not a :class:`Gripper`,
        or an argument out of range or inconsistent with the strategy.

    Notes
    -----
    Tracking. The first feasible view takes ``plan.best`` (the planner's best feasible grasp
    within the gripper's limits). Every later view takes the bowl bottom nearest the grasp it
    continues (:func:`~graspar_rs.viewpoint.tracking.grasp_distance`); when none is nearer than
    :attr:`track_limit` the bowl has vanished. A bowl that a strategy gives up (it vanished,
    turned into a trap or left the gripper's limits along the descent) is never taken again,
    nor any bowl that continues it near the views where it was seen.

    Search. When the first view has no feasible grasp (or fails), the loop looks at camera
    directions spread over the whole view sphere, coarse then finer
    (:mod:`~graspar_rs.viewpoint.search`), and answers ``"no_grasp"`` only when none within
    ``max_views`` has one.

    Failing views. An exception raised while observing or planning a view is caught; the view
    is observed again ``retries`` times and then skipped, the error kept in
    :attr:`LoopResult.failures`. ``run`` raises only for bad arguments; a source whose
    ``rotate`` raises ends the run with ``"view_failed"``.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
    >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5))
    >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5), step_deg=9.0)
    >>> result = loop.run(rotation_about([1.0, 1.0, 0.0], 0.4))
    >>> result.reason, result.answer.feasible, result.answer.delta < result.views[0].delta
    ('delta_rose', True, True)
    """

    #: the tracking measure's limit (see :func:`~graspar_rs.viewpoint.tracking.track_cost`)
    track_limit: float = 0.75
    track_cost = staticmethod(track_cost)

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
        min_depth: float = DEFAULT_MIN_DEPTH,
        certify_deg: float = 6.0,
        max_step_deg: Optional[float] = None,
        retries: int = 1,
        return_to_answer: Optional[bool] = None,
    ) -> None:
        if not callable(getattr(source, "observe", None)) or not callable(getattr(source, "rotate", None)):
            raise InvalidInputError("source must have observe() and rotate(axis, angle)")
        if not isinstance(gripper, Gripper):
            raise InvalidInputError(f"gripper must be a graspar_rs.Gripper, got {type(gripper).__name__}")
        if strategy not in ("fixed", "adaptive"):
            raise InvalidInputError(f"strategy must be 'fixed' or 'adaptive', got {strategy!r}")
        if not (_real(step_deg) and 0.0 < step_deg <= 90.0):
            raise InvalidInputError(f"step_deg must be in (0, 90], got {step_deg!r}")
        if not (isinstance(max_views, int) and not isinstance(max_views, bool) and max_views >= 1):
            raise InvalidInputError(f"max_views must be a positive integer, got {max_views!r}")
        if direction is None:
            direction = "programme" if strategy == "fixed" else "gradient"
        if direction not in ("programme", "gradient"):
            raise InvalidInputError(f"direction must be 'programme' or 'gradient', got {direction!r}")
        if strategy == "adaptive" and direction != "gradient":
            raise InvalidInputError("the adaptive strategy follows the exact slope: direction must be 'gradient'")
        if tolerance is None:
            tolerance = 0.0 if strategy == "fixed" else 5e-3
        if not (_real(tolerance) and 0.0 <= tolerance < 1.0):
            raise InvalidInputError(f"tolerance must be in [0, 1), got {tolerance!r}")
        if strategy == "adaptive" and tolerance <= 0.0:
            raise InvalidInputError("the adaptive strategy's certificate needs a positive tolerance")
        if closing not in ("direction", "normal"):
            raise InvalidInputError(f"closing must be 'direction' or 'normal', got {closing!r}")
        if not (_real(certify_deg) and 0.0 < certify_deg <= 45.0):
            raise InvalidInputError(f"certify_deg must be in (0, 45], got {certify_deg!r}")
        if max_step_deg is None:
            max_step_deg = min(4.0 * step_deg, 90.0)
        if not (_real(max_step_deg) and 0.0 < max_step_deg <= 180.0):
            raise InvalidInputError(f"max_step_deg must be in (0, 180], got {max_step_deg!r}")
        if not (isinstance(retries, int) and not isinstance(retries, bool) and 0 <= retries <= 10):
            raise InvalidInputError(f"retries must be an integer in [0, 10], got {retries!r}")
        if not (_real(min_depth) and min_depth >= 0.0):
            raise InvalidInputError(f"min_depth must be a non-negative number, got {min_depth!r}")
        if return_to_answer is None:
            return_to_answer = strategy == "adaptive"
        self.source = source
        self.gripper = gripper
        self.settings = Settings(
            gripper=gripper,
            strategy=strategy,
            step=math.radians(step_deg),
            max_views=max_views,
            tolerance=float(tolerance),
            direction=direction,
            closing=closing,
            min_depth=float(min_depth),
            certify_radius=math.radians(certify_deg),
            max_step=math.radians(max_step_deg),
            track_limit=self.track_limit,
            retries=retries,
            return_to_answer=bool(return_to_answer),
        )

    @property
    def strategy(self) -> str:
        """The strategy's name, ``'fixed'`` or ``'adaptive'``."""
        return self.settings.strategy

    def make_strategy(self) -> Strategy:
        """A fresh strategy object for one run.

        Returns
        -------
        Strategy
            :class:`~graspar_rs.viewpoint.fixed.FixedSchedule` or
            :class:`~graspar_rs.viewpoint.adaptive.AdaptiveDescent`, with the loop's settings.

        Examples
        --------
        >>> import graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop
        >>> loop = ViewpointLoop(MeshViewSource(gr.shapes.cuboid(1.0, 2.0, 3.0)), gr.Gripper(4.0, 0.5))
        >>> type(loop.make_strategy()).__name__
        'FixedSchedule'
        """
        if self.settings.strategy == "fixed":
            return FixedSchedule(self.settings)
        return AdaptiveDescent(self.settings)

    def run(self, initial_rotation: Optional[Any] = None) -> LoopResult:
        """Run the loop once.

        Every run starts afresh: nothing of an earlier run is kept.

        Parameters
        ----------
        initial_rotation : array_like, shape (3, 3), optional
            The object's starting orientation (object → gripper), for sources that can be reset,
            like :class:`MeshViewSource`; ``None`` starts from wherever the source is now.

        Returns
        -------
        LoopResult
            Every view, the stop reason, the answer and its certificate.

        Raises
        ------
        InvalidInputError
            ``initial_rotation`` is given but the source has no ``reset``, or is not a rotation.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> loop = ViewpointLoop(MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5)), gr.Gripper(4.0, 0.5))
        >>> result = loop.run(rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> result.strategy, result.moves == len(result.views) - 1
        ('fixed', True)
        """
        if initial_rotation is not None:
            reset = getattr(self.source, "reset", None)
            if reset is None:
                raise InvalidInputError("this source cannot be put at an initial rotation: pass None and position it yourself")
            reset(initial_rotation)
        session = Session(self.source, self.settings)
        try:
            outcome = self.make_strategy().run(session)
        except MoveFailed as e:
            session.failures.append(FailedView(session.looks, session.pose.copy(), "move", str(e), 1))
            outcome = Outcome("view_failed")
        answer = outcome.answer if outcome.answer is not None and outcome.answer.feasible else session.lowest_feasible()
        at_answer = answer is not None and session.current is not None and _same_view(session.current, answer)
        if answer is not None and not at_answer and self.settings.return_to_answer and session.budget() > 0:
            try:
                back = session.go_to(answer.direction, "return", answer)
            except MoveFailed as e:
                session.failures.append(FailedView(session.looks, session.pose.copy(), "move", str(e), 1))
                back = None
            tol = max(self.settings.tolerance, 1e-6) * answer.delta
            if back is not None and back.feasible and abs(back.delta - answer.delta) <= tol:
                answer, at_answer = back, True
        log.debug(
            "%s loop: %s after %d views and %d moves, answer δ %s, %d failed views",
            self.settings.strategy, outcome.reason, len(session.views), session.moves,
            "none" if answer is None else f"{answer.delta:.6g}", len(session.failures),
        )
        return LoopResult(
            views=session.views,
            reason=outcome.reason,
            strategy=self.settings.strategy,
            moves=session.moves,
            answer=answer,
            certificate=outcome.certificate,
            failures=session.failures,
            camera_at_answer=at_answer,
        )


def _real(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _same_view(a: Any, b: Any) -> bool:
    return a is b or float(np.abs(a.pose - b.pose).max()) < 1e-9
