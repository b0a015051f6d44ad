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
    """What a run needs to know; built and checked by :class:`ViewpointLoop`."""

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
    """The source raised in ``rotate``: the camera is somewhere unknown, the run ends."""


#: views of a given-up bowl closer than this (radians) to a new view mark its bowls as given up
TABOO_REACH = math.radians(10.0)


class Session:
    """The state of one run: the views and failures so far, the moves made, where the camera
    is (``pose``, relative to the first view), which bowls were given up."""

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
        """Views (looks) left before ``max_views``."""
        return self.settings.max_views - self.looks

    @property
    def direction(self) -> np.ndarray:
        return self.pose[2, :].copy()

    def turn(self, axis: np.ndarray, angle: float) -> None:
        """Make one move (records it on the view the camera leaves)."""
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
        """Move the camera to view ``direction`` (object frame of the run) in one move and look."""
        axis, angle = horizontal_turn(self.pose, direction)
        if axis is not None and abs(angle) > 1e-12:
            self.turn(axis, angle)
        elif self.current is not None:
            return self.current
        return self.look(role, track)

    # ------------------------------------------------------------------ looking

    def look(self, role: str, track: Optional[View]) -> Optional[View]:
        """Observe and plan at the current pose, retrying a failing view; track the bowl of
        ``track`` (None: take the best feasible bowl not given up). Returns the new view, or
        None when the view failed (recorded in :attr:`failures`)."""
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
            if g is not None and cost <= self.settings.track_limit and not self.is_given_up(g, view):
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
        """The view's feasible bowl bottoms within the gripper's limits that no given-up bowl
        continues, in the planner's ranking."""
        return [g for g in view.plan.grasps if g.kind == "feasible" and g.within_limits and not self.is_given_up(g, view)]

    def first_choice(self, view: View) -> Optional[Grasp2D]:
        choices = self.feasible_choices(view)
        return choices[0] if choices else None

    def switch(self, view: View, lowest: bool = False) -> bool:
        """Take another feasible bowl at ``view`` (the planner's best, or with ``lowest`` the
        lowest δ, among those not given up and not the one tracked now); False if none."""
        choices = [g for g in self.feasible_choices(view) if view.grasp is None or not _same(g, view.grasp)]
        if not choices:
            return False
        g = min(choices, key=lambda c: c.delta) if lowest else choices[0]
        self._set_grasp(view, g, self._new_bowl())
        view.switched = True
        return True

    def take(self, view: View, grasp: Grasp2D) -> None:
        """Track ``grasp`` (one of ``view``'s bowls) from ``view`` on, as a new bowl."""
        self._set_grasp(view, grasp, self._new_bowl())
        view.switched = True

    def reference(self, view: View, grasp: Grasp2D) -> View:
        """A stand-in for ``view`` tracking ``grasp`` as a new bowl, to track it into the next
        view from (the recorded view is left as it was)."""
        return replace(view, grasp=grasp, bowl=self._new_bowl(), delta=grasp.delta)

    def give_up(self, bowl: int) -> None:
        """Never track ``bowl`` again, nor take a bowl that continues it near its views."""
        if bowl > 0:
            self.given_up.add(bowl)

    def give_up_grasp(self, view: View, grasp: Grasp2D) -> None:
        """Never take ``grasp`` (a bowl bottom seen at ``view``) nor what continues it."""
        self._given_up_grasps.append((view, grasp))

    def is_given_up(self, g: Grasp2D, view: View) -> bool:
        """``g`` (a bowl bottom at ``view``) continues a given-up bowl seen within 10°."""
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
        """Every view that tracked ``bowl``."""
        return [v for v in self.views if v.bowl == bowl and v.grasp is not None]

    def lowest_feasible(self) -> Optional[View]:
        feasible = [v for v in self.views if v.feasible]
        return min(feasible, key=lambda v: v.delta) if feasible else None


def _same(a: Grasp2D, b: Grasp2D) -> bool:
    return bool(np.allclose(a.center, b.center) and a.theta == b.theta and a.delta == b.delta)
