"""One run's state and the operations every strategy is built from: look (observe, plan,
track a bowl, contacts, programme and exact slope, with retries), move the camera, take
another bowl, give a bowl up.

A :class:`Session` lives for one :meth:`ViewpointLoop.run`; the loop object itself holds
only its settings (:class:`Settings`), so one loop can run many times, one after another.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import List, Optional, Set, Tuple

import numpy as np

from .._core import Gripper, Grasp2D, Plan2D, delta_gradient, plan_2d, rotation_step
from .records import FailedView, View
from .rotations import horizontal_turn, rotation_about
from .sources import Observation, ViewSource
from .tracking import contour_centroid, grasp_distance, nearest_bowl

__all__ = ["MoveFailed", "Session", "Settings"]


@dataclass(frozen=True)
class Settings:
    """What a run needs to know; built and checked by :class:`ViewpointLoop`.

    The fields are those of :class:`ViewpointLoop`'s arguments with angles in radians
    (``step``, ``certify_radius``, ``max_step``); each is described where it is declared.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop
    >>> settings = ViewpointLoop(MeshViewSource(gr.shapes.cuboid(1.0, 2.0, 3.0)), gr.Gripper(4.0, 0.5)).settings
    >>> round(settings.step, 4), settings.strategy, settings.direction
    (0.1571, 'fixed', 'programme')
    """

    gripper: Gripper
    strategy: str
    #: radians
    step: float
    max_views: int
    tolerance: float
    direction: str
    closing: str
    min_depth: float
    #: radians
    certify_radius: float
    #: radians: the adaptive rule's largest move
    max_step: float
    track_limit: float
    retries: int
    return_to_answer: bool


class MoveFailed(Exception):
    """The source raised in ``rotate``: the camera is somewhere unknown, the run ends.

    :class:`ViewpointLoop` records it as a failed ``"move"`` and ends with ``"view_failed"``.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import CallbackViewSource, ViewpointLoop
    >>> from graspar_rs.viewpoint.session import MoveFailed, Session
    >>> def stuck(axis, angle):
    ...     raise OSError("robot stopped")
    >>> source = CallbackViewSource(lambda: None, stuck)
    >>> session = Session(source, ViewpointLoop(source, gr.Gripper(4.0, 0.5)).settings)
    >>> try:
    ...     session.turn(np.array([1.0, 0.0, 0.0]), 0.1)
    ... except MoveFailed as e:
    ...     print(e)
    OSError: robot stopped
    """


#: views of a given-up bowl closer than this (radians) to a new view mark its bowls as given up
TABOO_REACH = math.radians(10.0)


class Session:
    """The state of one run: views, failures, moves, where the camera is, the bowls given up.

    ``pose`` is the loop's record of the orientation relative to the first view; strategies
    are built from :meth:`look`, :meth:`turn`, :meth:`go_to` and the bowl operations.

    Parameters
    ----------
    source : ViewSource
        The source the run looks through and moves.
    settings : Settings
        The loop's settings.

    Attributes
    ----------
    views : list of View
        Every view so far.
    failures : list of FailedView
        Every failed view or move so far.
    moves : int
        Camera moves made.
    looks : int
        Views looked at, failed ones included.
    pose : numpy.ndarray, shape (3, 3)
        The orientation record, relative to the first view.
    current : View or None
        The view at the camera's pose (None before the first look, after a move, or when the
        look there failed).
    given_up : set of int
        Bowls never to be tracked again.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
    >>> from graspar_rs.viewpoint.session import Session
    >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
    >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
    >>> session = Session(source, loop.settings)
    >>> view = session.look("start", None)
    >>> len(session.views), session.budget(), view.feasible
    (1, 29, True)
    """

    def __init__(self, source: ViewSource, settings: Settings) -> None:
        self.source = source
        self.settings = settings
        self.views: List[View] = []
        self.failures: List[FailedView] = []
        self.moves = 0
        self.looks = 0
        self.pose = np.eye(3)
        #: the view at the camera's pose (None before the first look, after a move, or when the
        #: look there failed)
        self.current: Optional[View] = None
        self._bowls = 0
        self.given_up: Set[int] = set()
        self._given_up_grasps: List[Tuple[View, Grasp2D]] = []

    # ------------------------------------------------------------------ budget and camera

    def budget(self) -> int:
        """Views (looks) left before ``max_views``.

        Returns
        -------
        int
            ``max_views - looks``.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> session.budget()
        30
        """
        return self.settings.max_views - self.looks

    @property
    def direction(self) -> np.ndarray:
        """The camera's view direction in the run's object frame (``poseᵀ e_z``), shape (3,)."""
        return self.pose[2, :].copy()

    def turn(self, axis: np.ndarray, angle: float) -> None:
        """Make one move, recorded on the view the camera leaves.

        Parameters
        ----------
        axis : numpy.ndarray, shape (3,)
            Horizontal unit axis, gripper frame.
        angle : float
            Turn of the object, radians.

        Raises
        ------
        MoveFailed
            The source's ``rotate`` raised.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> view = session.look("start", None)
        >>> session.turn(np.array([1.0, 0.0, 0.0]), 0.1)
        >>> session.moves, view.step, session.current is None
        (1, 0.1, True)
        """
        axis = np.asarray(axis, dtype=float)
        if self.current is not None:
            self.current.move_axis, self.current.step = axis.copy(), float(angle)
        try:
            self.source.rotate(axis.copy(), float(angle))
        except Exception as e:  # noqa: BLE001 - any failure of the user's robot ends the run
            raise MoveFailed(f"{type(e).__name__}: {e}") from e
        self.moves += 1
        self.pose = rotation_about(axis, angle) @ self.pose
        self.current = None

    def go_to(self, direction: np.ndarray, role: str, track: Optional[View]) -> Optional[View]:
        """Move the camera to view ``direction`` in one move and look.

        Parameters
        ----------
        direction : numpy.ndarray, shape (3,)
            View direction in the run's object frame.
        role : str
            The new view's role (see :attr:`View.role`).
        track : View or None
            The view whose bowl to track into the new one; None takes the best feasible bowl.

        Returns
        -------
        View or None
            The new view (the current one when the camera is already there), or None when it
            failed.

        Raises
        ------
        MoveFailed
            The source's ``rotate`` raised.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> view = session.look("start", None)
        >>> there = session.go_to(np.array([0.0, np.sin(0.1), np.cos(0.1)]), "step", view)
        >>> there.bowl == view.bowl, session.moves
        (True, 1)
        """
        axis, angle = horizontal_turn(self.pose, direction)
        if axis is not None and abs(angle) > 1e-12:
            self.turn(axis, angle)
        elif self.current is not None:
            return self.current
        return self.look(role, track)

    # ------------------------------------------------------------------ looking

    def look(self, role: str, track: Optional[View]) -> Optional[View]:
        """Observe and plan at the current pose, retrying a failing view, and track a bowl.

        The view gets the tracked bowl's grasp, its contacts, the rotation programme's answer and
        the exact slope of δ.

        Parameters
        ----------
        role : str
            The view's role: ``"start"``, ``"search"``, ``"step"``, ``"probe"`` or ``"return"``.
        track : View or None
            The view whose bowl to follow (the nearest bottom within the track limit that no
            given-up bowl continues, or for ``"return"`` the nearest one); None takes the best
            feasible bowl not given up.

        Returns
        -------
        View or None
            The new view, or None when the view failed (recorded in :attr:`failures`).

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> view = session.look("start", None)
        >>> view.role, view.status, view.gradient.shape
        ('start', 'optimal', (3,))
        """
        self.looks += 1
        attempts = 1 + self.settings.retries
        error = ""
        got: Optional[Tuple[Observation, Plan2D]] = None
        for _ in range(attempts):
            try:
                obs = self.source.observe()
                got = (obs, plan_2d(obs.contour, self.settings.gripper, min_depth=self.settings.min_depth))
                break
            except Exception as e:  # noqa: BLE001 - a failing view is recorded, never raised
                error = f"{type(e).__name__}: {e}"
        if got is None:
            self._fail(role, error, attempts)
            return None
        obs, plan = got
        rot = getattr(self.source, "rotation", None)
        view = View(
            index=len(self.views),
            rotation=None if rot is None else np.array(rot, dtype=float),
            pose=self.pose.copy(),
            contour=obs.contour,
            plan=plan,
            grasp=None,
            delta=float("nan"),
            role=role,
            centroid=contour_centroid(obs.contour),
            observation=obs,
        )
        if track is None or track.grasp is None:
            grasp = self.first_choice(view)
            bowl = self._new_bowl()
        else:
            g, cost = nearest_bowl(plan, view.pose, view.centroid, track.grasp, track.pose, track.centroid)
            # going back to the answer, its bowl is followed even when it was given up (the
            # answer of a run that ended on a trap is the best feasible view it saw)
            ignore_give_ups = role == "return"
            if g is not None and cost <= self.settings.track_limit and (ignore_give_ups or not self.is_given_up(g, view)):
                grasp, bowl = g, track.bowl
            else:
                grasp, bowl = None, -1
        try:
            self._set_grasp(view, grasp, bowl)
        except Exception as e:  # noqa: BLE001 - contacts or programme failed: the view failed
            self._fail(role, f"{type(e).__name__}: {e}", 1)
            return None
        self.views.append(view)
        self.current = view
        return view

    def _fail(self, role: str, error: str, attempts: int) -> None:
        self.failures.append(FailedView(position=self.looks - 1, pose=self.pose.copy(), role=role, error=error, attempts=attempts))
        self.current = None

    def _new_bowl(self) -> int:
        self._bowls += 1
        return self._bowls

    def _set_grasp(self, view: View, grasp: Optional[Grasp2D], bowl: int) -> None:
        view.grasp, view.bowl = grasp, bowl
        view.delta = grasp.delta if grasp is not None else float("nan")
        view.contacts, view.gradient, view.axis, view.rate = None, None, None, float("nan")
        if grasp is None:
            view.status = "no_grasp"
            return
        if view.observation is None:
            raise ValueError("a view without its observation cannot be given a grasp")
        contacts = view.observation.contacts(grasp)
        step = rotation_step(contacts, closing=self.settings.closing)
        view.contacts = contacts
        view.rate = step.rate
        view.axis = None if step.axis is None else np.asarray(step.axis, dtype=float)
        view.status = step.status
        view.gradient = np.asarray(delta_gradient(contacts), dtype=float)

    # ------------------------------------------------------------------ bowls

    def feasible_choices(self, view: View) -> List[Grasp2D]:
        """The view's feasible bowl bottoms within the gripper's limits that no given-up bowl continues.

        Parameters
        ----------
        view : View
            A view of this session.

        Returns
        -------
        list of Grasp2D
            In the planner's ranking.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> view = session.look("start", None)
        >>> session.feasible_choices(view)[0] is view.grasp
        True
        """
        return [g for g in view.plan.grasps if g.kind == "feasible" and g.within_limits and not self.is_given_up(g, view)]

    def first_choice(self, view: View) -> Optional[Grasp2D]:
        """The first of :meth:`feasible_choices`, or None.

        Parameters
        ----------
        view : View
            A view of this session.

        Returns
        -------
        Grasp2D or None
            The planner's best feasible bowl not given up.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> view = session.look("start", None)
        >>> session.first_choice(view) is view.grasp
        True
        """
        choices = self.feasible_choices(view)
        return choices[0] if choices else None

    def switch(self, view: View, lowest: bool = False) -> bool:
        """Take another feasible bowl at ``view``.

        Parameters
        ----------
        view : View
            A view of this session.
        lowest : bool, default False
            Take the lowest δ instead of the planner's best, among the bowls not given up and not
            the one tracked now.

        Returns
        -------
        bool
            False when there is no other bowl.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> view = session.look("start", None)
        >>> session.switch(view)
        True
        """
        choices = [g for g in self.feasible_choices(view) if view.grasp is None or not _same(g, view.grasp)]
        if not choices:
            return False
        g = min(choices, key=lambda c: c.delta) if lowest else choices[0]
        self._set_grasp(view, g, self._new_bowl())
        view.switched = True
        return True

    def take(self, view: View, grasp: Grasp2D) -> None:
        """Track ``grasp`` (one of ``view``'s bowls) from ``view`` on, as a new bowl.

        Parameters
        ----------
        view : View
            A view of this session.
        grasp : Grasp2D
            One of the view's bowl bottoms.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> view = session.look("start", None)
        >>> first = view.bowl
        >>> session.take(view, view.plan.grasps[-1])
        >>> view.bowl != first, view.switched
        (True, True)
        """
        self._set_grasp(view, grasp, self._new_bowl())
        view.switched = True

    def reference(self, view: View, grasp: Grasp2D) -> View:
        """A stand-in for ``view`` tracking ``grasp`` as a new bowl, to track it into the next view from.

        The recorded view is left as it was.

        Parameters
        ----------
        view : View
            A view of this session.
        grasp : Grasp2D
            One of the view's bowl bottoms.

        Returns
        -------
        View
            A copy of ``view`` with ``grasp``, a new bowl number and its δ.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> view = session.look("start", None)
        >>> ref = session.reference(view, view.plan.grasps[-1])
        >>> ref.bowl != view.bowl, ref.index == view.index
        (True, True)
        """
        return replace(view, grasp=grasp, bowl=self._new_bowl(), delta=grasp.delta)

    def give_up(self, bowl: int) -> None:
        """Never track ``bowl`` again, nor take a bowl that continues it near its views.

        Parameters
        ----------
        bowl : int
            A bowl number (:attr:`View.bowl`); 0 and negative numbers are ignored.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> view = session.look("start", None)
        >>> session.give_up(view.bowl)
        >>> session.is_given_up(view.grasp, view)
        True
        """
        if bowl > 0:
            self.given_up.add(bowl)

    def give_up_grasp(self, view: View, grasp: Grasp2D) -> None:
        """Never take ``grasp`` (a bowl bottom seen at ``view``) nor what continues it.

        Parameters
        ----------
        view : View
            A view of this session.
        grasp : Grasp2D
            One of the view's bowl bottoms.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> view = session.look("start", None)
        >>> session.give_up_grasp(view, view.grasp)
        >>> session.first_choice(view) is view.grasp
        False
        """
        self._given_up_grasps.append((view, grasp))

    def is_given_up(self, g: Grasp2D, view: View) -> bool:
        """Whether ``g`` (a bowl bottom at ``view``) continues a given-up bowl seen within 10°.

        Parameters
        ----------
        g : Grasp2D
            A bowl bottom of ``view``.
        view : View
            A view of this session.

        Returns
        -------
        bool
            True when a given-up bowl's grasp, seen within 10° of ``view``, is within the track
            limit of ``g``.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> view = session.look("start", None)
        >>> session.is_given_up(view.grasp, view)
        False
        """
        refs = [(v, v.grasp) for v in self.views if v.bowl in self.given_up and v.grasp is not None]
        refs += self._given_up_grasps
        d = view.pose[2, :]
        for v, rg in refs:
            if rg is None or math.acos(float(np.clip(v.pose[2, :] @ d, -1.0, 1.0))) > TABOO_REACH:
                continue
            if grasp_distance(rg, v.pose, v.centroid, g, view.pose, view.centroid) <= self.settings.track_limit:
                return True
        return False

    def chain(self, bowl: int) -> List[View]:
        """Every view that tracked ``bowl``.

        Parameters
        ----------
        bowl : int
            A bowl number.

        Returns
        -------
        list of View
            In order.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> view = session.look("start", None)
        >>> session.chain(view.bowl) == [view]
        True
        """
        return [v for v in self.views if v.bowl == bowl and v.grasp is not None]

    def lowest_feasible(self) -> Optional[View]:
        """The view with the lowest δ among those whose tracked grasp is feasible.

        Returns
        -------
        View or None
            None when no view is feasible.

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5))
        >>> session = Session(source, loop.settings)
        >>> view = session.look("start", None)
        >>> session.lowest_feasible() is view
        True
        """
        feasible = [v for v in self.views if v.feasible]
        return min(feasible, key=lambda v: v.delta) if feasible else None


def _same(a: Grasp2D, b: Grasp2D) -> bool:
    return bool(np.allclose(a.center, b.center) and a.theta == b.theta and a.delta == b.delta)
