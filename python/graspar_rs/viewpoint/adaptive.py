"""The adaptive rule: a quasi-Newton trust-region descent of δ over view directions with the
exact gradient, ending only at a certified bottom (:mod:`graspar_rs.viewpoint.model`)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from .model import LocalCheck, check, propose, shallow, weakest_point
from .records import View
from .rotations import Chart
from .search import find_feasible, start
from .session import Session, Settings
from .strategy import Outcome, no_view_reason

__all__ = ["AdaptiveDescent"]

#: the first model's curvature, δ per radian² (isotropic; the secant updates replace it)
PRIOR_CURVATURE = 0.3
#: the curvature estimate's eigenvalues are kept between these, δ per radian²
MIN_SECANT_CURVATURE = 0.02
MAX_SECANT_CURVATURE = 30.0
#: the step model takes the pieces through the bowl's views within this many certificate radii
PIECES_REACH = 2.0
#: the first trust radius, in units of step_deg
FIRST_TRUST = 3.0
#: the smallest trust radius, radians: below it the next move is a probe
MIN_TRUST = math.radians(0.2)
#: probes go this far from the base, in certificate radii, and no nearer than KEEP_AWAY
#: radii to any view of the bowl
PROBE_RING = 0.4
KEEP_AWAY = 0.3
#: probes around one base before the descent ends uncertified
MAX_PROBES = 6
#: a step must be predicted to lower δ by this many tolerances, else the next move is a probe;
#: a step that leaves the certificate's radius, by LONG_STEP_DROP tolerances (on a long gentle
#: slope no step within the radius gains a tolerance, yet the bottom is far)
STEP_DROP = 1.0
LONG_STEP_DROP = 0.3


@dataclass
class _Descent:
    """The state of the descent: the base (the lowest feasible view of the tracked bowl),
    the trust radius and the curvature estimate, a 3 × 3 operator on tangent vectors of the
    view sphere in object coordinates (δ per radian²)."""

    base: View
    trust: float
    curvature: np.ndarray
    #: probes made since the base last changed
    probes: int = 0
    #: after a failed step: the minimum along its line (chart of the base), tried next
    retry: Optional[np.ndarray] = None


@dataclass(frozen=True)
class _Move:
    """The next camera position, in the base's chart, and why."""

    r: np.ndarray
    #: "step" (toward the model's lowest point) or "probe" (for the certificate)
    role: str
    #: the drop of δ the model predicts there (0 for probes)
    predicted: float

    @property
    def length(self) -> float:
        return float(np.linalg.norm(self.r))


def _tangent_basis(chart: Chart) -> np.ndarray:
    return np.c_[chart.e1, chart.e2]


def _in_chart(chart: Chart, op: np.ndarray) -> np.ndarray:
    E = _tangent_basis(chart)
    return E.T @ op @ E


def _lift(chart: Chart, H: np.ndarray) -> np.ndarray:
    E = _tangent_basis(chart)
    return E @ H @ E.T


def _clamped(H: np.ndarray, bound: float) -> np.ndarray:
    H = 0.5 * (H + H.T)
    w, V = np.linalg.eigh(H)
    w = np.clip(w, -bound, bound)
    return (V * w) @ V.T


class AdaptiveDescent:
    """Descend δ of the tracked feasible bowl over camera directions, with the camera moves
    the exact slope saves, and stop only where the bottom is certified.

    Steps. Each step goes to the lowest point, within a trust radius (first ``3 · step_deg``,
    at most ``max_step_deg``), of a local model of δ at the base
    (:func:`~graspar_rs.viewpoint.model.propose`): the quadratic with the base's δ and exact
    gradient and a curvature built by BFGS secant updates from the exact gradients of every
    view of the bowl (first ``0.3 δ`` per radian², isotropic), raised to the highest of the
    same quadratic pieces through the bowl's other views within two certificate radii (so
    a view beyond a kink bends the step back to it). A step is taken when the model predicts
    it lowers δ by a tolerance (by 0.3 of one when it leaves the certificate's radius: a
    long gentle slope); otherwise the next move is a probe. A view becomes the new base only
    if its grasp is feasible, within the gripper's limits and lower than the base (the
    tracked bowl, or when that one vanished or turned infeasible there, the lowest feasible
    bowl of the view); so the base's δ only falls and the descent cannot bounce between
    views or bowls. The trust radius doubles after a step that did what the model predicted
    at the radius and halves after one that did not; after a step that landed higher, the
    next move goes to the minimum along the failed step's line of the cubic through both
    ends' δ and slopes (the tangents' crossing at a kink).

    Certificate. Before every move the views of the base's bowl within the tolerance of the
    base's δ are checked (:func:`~graspar_rs.viewpoint.model.check`), the camera's view
    first; the run ends with ``"bottom"`` at the first that passes (the camera then goes
    back to it, one more move, unless it is the camera's view). A probe goes ``0.4 ·
    certify_deg`` from the base: in the base's own downhill direction when no view of the
    bowl lies there yet and the base's tangent plane falls by more than the tolerance within
    the radius (the certificate requires one), else where the cutting planes' lower bound is
    weakest; at least ``0.3 · certify_deg`` from every view of the bowl; a probe that finds a lower feasible
    view makes it the base. Six probes in a row that neither certify nor lower the base end
    the run ``"uncertified"``.

    Traps. A bowl is given up when a view of it within the certificate's radius of the base
    is lower and a trap (or outside the limits): no stable grasp lies there. The descent goes
    on from the lowest feasible bowl seen (in any view so far) that was not given up, or
    searches for one (:mod:`~graspar_rs.viewpoint.search`); with none, the run ends ``"trap"``.

    Parameters
    ----------
    settings : Settings
        The loop's validated settings (:class:`~graspar_rs.viewpoint.session.Settings`); a
        :class:`~graspar_rs.viewpoint.ViewpointLoop` makes one with
        :meth:`~graspar_rs.viewpoint.ViewpointLoop.make_strategy`.

    Examples
    --------
    >>> import graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop
    >>> loop = ViewpointLoop(MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5)), gr.Gripper(4.0, 0.5), strategy="adaptive")
    >>> strategy = loop.make_strategy()
    >>> type(strategy).__name__, strategy.name
    ('AdaptiveDescent', 'adaptive')
    """

    name = "adaptive"

    def __init__(self, settings: Settings) -> None:
        self.settings = settings

    def run(self, session: Session) -> Outcome:
        """Drive one run: observe, step and move the camera until the rule stops.

        Parameters
        ----------
        session : Session
            The run's state (:class:`~graspar_rs.viewpoint.session.Session`): the source, the
            views so far and the view budget.

        Returns
        -------
        Outcome
            The stop reason (a key of :data:`~graspar_rs.viewpoint.REASONS`), the answer and its
            certificate, if any.

        Raises
        ------
        MoveFailed
            The source could not move the camera (:class:`ViewpointLoop` turns this into the
            reason ``"view_failed"``).

        Examples
        --------
        >>> import numpy as np, graspar_rs as gr
        >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
        >>> from graspar_rs.viewpoint.session import Session
        >>> source = MeshViewSource(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
        >>> loop = ViewpointLoop(source, gr.Gripper(4.0, 0.5), strategy="adaptive")
        >>> outcome = loop.make_strategy().run(Session(source, loop.settings))
        >>> outcome.reason in {"delta_rose", "bottom", "uncertified", "stationary"}
        True
        """
        st = self.settings
        reserve = 1 if st.return_to_answer else 0
        base = start(session, reserve)
        if base is None:
            return Outcome(no_view_reason(session))
        d = self._descent(base)
        # every pass makes a move or gives a bowl up; this bounds the passes that do neither
        for _ in range(50 * st.max_views):
            if shallow(d.base, st.tolerance):
                # the bowl is about to merge with a lower one: go on in the lowest feasible one
                lower = [g for g in session.feasible_choices(d.base) if g.delta < d.base.delta * (1 - st.tolerance)]
                if lower:
                    session.take(d.base, min(lower, key=lambda g: g.delta))
                    continue
            found = self._certified(session, d)
            if found is not None:
                view, lc = found
                return Outcome("bottom", view, lc.certificate)
            lc = check(d.base, session.chain(d.base.bowl), st.certify_radius, st.tolerance)
            if lc.lower_trap:
                nb = self._another_bowl(session, d.base, reserve)
                if nb is None:
                    return Outcome("trap", None, lc.certificate)
                d = self._descent(nb, d)
                continue
            if session.budget() <= reserve:
                return Outcome("max_views", None, lc.certificate)
            move = self._next(session, d)
            if move is None:
                return Outcome("uncertified", d.base, lc.certificate)
            looks = session.looks
            v = session.go_to(Chart(d.base.direction).direction(move.r), move.role, d.base)
            if session.looks == looks:
                # the camera is already there: nothing new to learn; a step becomes a probe
                d.trust, d.retry = 0.0, None
                continue
            if v is not None and not v.feasible:
                # the tracked bowl is gone or infeasible here: a lower feasible bowl will do
                choices = [g for g in session.feasible_choices(v) if g.delta < d.base.delta]
                if choices:
                    session.take(v, min(choices, key=lambda g: g.delta))
            if v is not None and v.grasp is not None and v.bowl == d.base.bowl:
                self._secant(d, v)
            if v is not None and v.feasible and v.delta < d.base.delta:
                d = self._accept(d, v, move)
            elif move.role == "step":
                d.trust = 0.5 * move.length
                d.retry = self._line_minimum(d.base, v, move.r) if v is not None and v.grasp is not None else None
        return Outcome("max_views")

    # ------------------------------------------------------------------ pieces

    def _descent(self, base: View, previous: Optional[_Descent] = None) -> _Descent:
        """A descent from ``base``; the trust radius and curvature of ``previous`` carry over."""
        if previous is not None:
            return _Descent(base, previous.trust, previous.curvature)
        chart = Chart(base.direction)
        H = PRIOR_CURVATURE * base.delta * np.eye(2)
        return _Descent(base, FIRST_TRUST * self.settings.step, _lift(chart, H))

    def _secant(self, d: _Descent, v: View) -> None:
        """BFGS update (Powell-damped, so it stays positive definite) of the curvature from
        the base and ``v`` (a view of the same bowl, lower or not): the step between them and
        the change of the exact gradient, in the base's chart."""
        if d.base.gradient is None or v.gradient is None:
            return
        chart = Chart(d.base.direction)
        s = chart.coords(v.direction)
        if float(np.linalg.norm(s)) < 1e-9:
            return
        y = chart.gradient(v.pose, v.gradient) - chart.gradient(d.base.pose, d.base.gradient)
        H = _in_chart(chart, d.curvature)
        Hs = H @ s
        sHs = float(s @ Hs)
        sy = float(s @ y)
        if sy < 0.2 * sHs:
            theta = 0.8 * sHs / (sHs - sy)
            y = theta * y + (1.0 - theta) * Hs
            sy = float(s @ y)
        H = H - np.outer(Hs, Hs) / sHs + np.outer(y, y) / sy
        w, V = np.linalg.eigh(0.5 * (H + H.T))
        w = np.clip(w, MIN_SECANT_CURVATURE * d.base.delta, MAX_SECANT_CURVATURE * d.base.delta)
        d.curvature = _lift(chart, (V * w) @ V.T)

    def _accept(self, d: _Descent, v: View, move: _Move) -> _Descent:
        """``v`` is lower than the base: make it the base, and size the trust radius by how
        well the model predicted the drop."""
        st = self.settings
        if move.role == "step":
            ratio = (d.base.delta - v.delta) / max(move.predicted, 1e-300)
            if ratio > 0.75 and move.length >= 0.9 * d.trust:
                d.trust = min(st.max_step, 2.0 * d.trust)
            elif ratio < 0.25:
                d.trust = max(0.5 * move.length, MIN_TRUST)
        else:
            d.trust = max(d.trust, st.certify_radius)
        d.base, d.probes = v, 0
        return d

    def _certified(self, session: Session, d: _Descent) -> Optional[Tuple[View, LocalCheck]]:
        """The first view whose certificate passes, with its check, among the feasible views
        of the base's bowl within the tolerance of the base's δ: the camera's view first (no
        move back), then the others from the lowest up. The path's views, not only the
        base, are candidates: on a flat floor the base moves by less than the tolerance
        from view to view, and the evidence gathered around an earlier one still counts."""
        st = self.settings
        chain = session.chain(d.base.bowl)
        top = d.base.delta * (1 + st.tolerance)
        cands = sorted((v for v in chain if v.feasible and v.delta <= top), key=lambda v: v.delta)
        cur = session.current
        if cur is not None and cur in cands:
            cands.remove(cur)
            cands.insert(0, cur)
        for c in cands:
            lc = check(c, chain, st.certify_radius, st.tolerance)
            if lc.certificate.passed:
                return c, lc
        return None

    def _next(self, session: Session, d: _Descent) -> Optional[_Move]:
        """The next move, or None when the probes are used up."""
        st = self.settings
        rho = st.certify_radius
        chain = session.chain(d.base.bowl)
        if d.retry is not None:
            r, d.retry = d.retry, None
            if float(np.linalg.norm(r)) >= MIN_TRUST:
                return _Move(r, "step", 0.0)
        if d.trust >= MIN_TRUST:
            H = _in_chart(Chart(d.base.direction), d.curvature)
            prop = propose(d.base, chain, d.trust, H, PIECES_REACH * rho)
            L = float(np.linalg.norm(prop.r))
            need = STEP_DROP * st.tolerance * d.base.delta
            if L >= rho:
                need *= LONG_STEP_DROP / STEP_DROP
            if prop.drop > need and L > 1e-9:
                return _Move(prop.r, "step", prop.drop)
        if d.probes >= MAX_PROBES:
            return None
        d.probes += 1
        return _Move(weakest_point(d.base, chain, rho, PROBE_RING * rho, KEEP_AWAY * rho, st.tolerance), "probe", 0.0)

    @staticmethod
    def _line_minimum(base: View, v: View, r: np.ndarray) -> Optional[np.ndarray]:
        """After a step ``r`` from ``base`` that landed higher at ``v``: the minimum along the
        step's line of the cubic through both ends' δ and slopes, or, when the two slopes are
        steep and of opposite signs (a kink between), the crossing of the two tangents; kept
        between 10 % and 70 % of the step."""
        chart = Chart(base.direction)
        L = float(np.linalg.norm(r))
        if L <= 0 or base.gradient is None or v.gradient is None:
            return None
        u = r / L
        s0 = float(chart.gradient(base.pose, base.gradient) @ u)
        s1 = float(chart.gradient(v.pose, v.gradient) @ u)
        f0, f1 = base.delta, v.delta
        t = math.nan
        if s0 < 0 < s1:
            # the cubic through both ends' values and slopes; the crossing of the two tangents
            # (exact for a V) when the cubic has no minimum inside
            d1 = s0 + s1 - 3.0 * (f1 - f0) / L
            disc = d1 * d1 - s0 * s1
            den = s1 - s0 + 2.0 * math.sqrt(disc) if disc >= 0 else 0.0
            if den != 0:
                t = L - L * (s1 + math.sqrt(disc) - d1) / den
            if not (0 < t < L):
                t = (f1 - f0 - s1 * L) / (s0 - s1)
        elif s0 < 0:
            # both slopes falling yet δ rose: a quadratic through f0, s0 and f1
            a = (f1 - f0 - s0 * L) / (L * L)
            t = -s0 / (2 * a) if a > 0 else 0.5 * L
        if not math.isfinite(t):
            return None
        return min(max(t, 0.1 * L), 0.7 * L) * u

    def _another_bowl(self, session: Session, base: View, reserve: int) -> Optional[View]:
        """Give ``base``'s bowl up and move to the lowest feasible bowl seen that is not given
        up (or search for one): the new base, or None."""
        session.give_up(base.bowl)
        while session.budget() > reserve:
            best = None
            for v in session.views:
                for g in session.feasible_choices(v):
                    if best is None or g.delta < best[1].delta:
                        best = (v, g)
            if best is None:
                return find_feasible(session, reserve)
            v, g = best
            if session.current is v:
                session.take(v, g)
                return v
            ref = session.reference(v, g)
            nv = session.go_to(v.direction, "step", ref)
            if nv is not None and nv.feasible:
                return nv
            session.give_up_grasp(v, g)
        return None
