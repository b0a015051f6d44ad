"""The adaptive rule: a trust-region descent of δ over view directions with the exact slope,
ending only at a certified bottom (:mod:`graspar_rs.viewpoint.model`)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

from .model import MIN_CURVATURE, LocalCheck, check, propose, weakest_point
from .records import View
from .rotations import Chart
from .search import find_feasible, start
from .session import Session, Settings
from .strategy import Outcome, no_view_reason

__all__ = ["AdaptiveDescent"]

#: curvature prior of δ over view directions, in δ per radian² (fills the directions no two
#: views of the bowl have told yet)
PRIOR_CURVATURE = 0.3
#: the first trust radius, in units of step_deg
FIRST_TRUST = 3.0
#: the smallest trust radius, radians: below it the next move is a probe
MIN_TRUST = math.radians(0.2)
#: probes go this far from the base, in certificate radii, and no nearer than KEEP_AWAY
#: radii to any view of the bowl
PROBE_RING = 0.6
KEEP_AWAY = 0.3
#: probes around one base before the descent ends uncertified
MAX_PROBES = 6
#: a step must be predicted to lower δ by this many tolerances, else the next move is a probe
STEP_DROP = 1.0


@dataclass
class _Descent:
    """The state of the descent in one bowl."""

    base: View
    trust: float
    prior: np.ndarray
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
    #: the drop of δ the model predicts there (0 for probes and line retries)
    predicted: float

    @property
    def length(self) -> float:
        return float(np.linalg.norm(self.r))


@dataclass(frozen=True)
class _Found:
    """A view whose certificate passed."""

    certificate_view: View
    check: LocalCheck


class AdaptiveDescent:
    """Descend δ of the tracked feasible bowl over camera directions, with the camera moves
    the exact slope saves, and stop only where the bottom is certified.

    Steps. Each step goes to the lowest point, within a trust radius (first ``3 · step_deg``,
    at most ``max_step_deg``), of a local model of δ built from every view of the bowl so far
    (:func:`~graspar_rs.viewpoint.model.propose`: the quadratic fitted to δ and the exact
    gradients, or the cutting planes where the views show a kink). A view becomes the new
    base only if its grasp is feasible, within the gripper's limits and lower than the base
    (the tracked bowl, or when that one vanished or turned infeasible there, the lowest
    feasible bowl of the view); so the base's δ only falls and the descent cannot bounce
    between views or bowls. A step that lands higher halves the trust radius, and the next
    move goes to the minimum along the failed step's line of the cubic through both ends'
    δ and slopes (the tangents' crossing at a kink), straight from where the camera is.

    Certificate. Before every move the camera's view and the base are checked
    (:func:`~graspar_rs.viewpoint.model.check`: the exact gradient and a second-order model,
    or the cutting planes less the curvature the data show); the run ends with ``"bottom"``
    at the first that passes. When the model predicts less than ``tolerance · δ`` to gain,
    the next move is a *probe*, ``0.6 · certify_deg`` from the base where the cutting planes'
    lower bound is weakest; a probe that finds a lower feasible view makes it the base. Six
    probes in a row that neither certify nor lower the base end the run ``"uncertified"``.

    Traps. A bowl is given up when a view of it within the certificate's radius of the base
    is lower and a trap (or outside the limits): no stable grasp lies there. The descent goes
    on from the lowest feasible bowl seen (in any view so far) that was not given up, or
    searches for one (:mod:`~graspar_rs.viewpoint.search`); with none, the run ends ``"trap"``.
    """

    name = "adaptive"

    def __init__(self, settings: Settings) -> None:
        self.settings = settings

    def run(self, session: Session) -> Outcome:
        st = self.settings
        reserve = 1 if st.return_to_answer else 0
        base = start(session, reserve)
        if base is None:
            return Outcome(no_view_reason(session))
        d = self._descent(base)
        # every pass makes a move or gives a bowl up; this bounds the passes that do neither
        for _ in range(50 * st.max_views):
            found = self._certified(session, d)
            if found is not None:
                return Outcome("bottom", found.certificate_view, found.check.certificate)
            lc = check(d.base, session.chain(d.base.bowl), st.certify_radius, st.tolerance)
            if lc.lower_trap:
                nb = self._another_bowl(session, d.base, reserve)
                if nb is None:
                    return Outcome("trap", None, lc.certificate)
                d = self._descent(nb)
                continue
            if session.budget() <= reserve:
                return Outcome("max_views", None, lc.certificate)
            move = self._next(session, d)
            if move is None:
                return Outcome("uncertified", d.base, lc.certificate)
            v = session.go_to(Chart(d.base.direction).direction(move.r), move.role, d.base)
            if v is not None and not v.feasible:
                # the tracked bowl is gone or infeasible here: a lower feasible bowl will do
                choices = [g for g in session.feasible_choices(v) if g.delta < d.base.delta]
                if choices:
                    session.take(v, min(choices, key=lambda g: g.delta))
            if v is not None and v.feasible and v.delta < d.base.delta:
                d = self._accept(d, v, move)
            elif move.role == "step":
                d.trust = 0.5 * move.length
                d.retry = self._line_minimum(d.base, v, move.r) if v is not None and v.grasp is not None else None
        return Outcome("max_views")

    # ------------------------------------------------------------------ pieces

    def _descent(self, base: View) -> _Descent:
        return _Descent(base, FIRST_TRUST * self.settings.step, PRIOR_CURVATURE * base.delta * np.eye(2))

    def _accept(self, d: _Descent, v: View, move: _Move) -> _Descent:
        """``v`` is lower than the base: make it the base, and size the trust radius by how
        well the model predicted the drop."""
        st = self.settings
        if v.bowl != d.base.bowl:
            return self._descent(v)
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

    def _certified(self, session: Session, d: _Descent) -> Optional["_Found"]:
        """The first of (the camera's view, the base) whose certificate passes."""
        st = self.settings
        cands = []
        cur = session.current
        if cur is not None and cur is not d.base and cur.feasible and cur.bowl == d.base.bowl and cur.delta <= d.base.delta * (1 + st.tolerance):
            cands.append(cur)
        cands.append(d.base)
        chain = session.chain(d.base.bowl)
        for c in cands:
            lc = check(c, chain, st.certify_radius, st.tolerance)
            if lc.certificate.passed:
                return _Found(c, lc)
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
            prop = propose(d.base, chain, d.trust, max(rho, d.trust), d.prior)
            d.prior = prop.H
            wanted = prop.drop > STEP_DROP * st.tolerance * d.base.delta or (prop.curvature < -MIN_CURVATURE and prop.drop > 0)
            if wanted and float(np.linalg.norm(prop.r)) > 1e-9:
                return _Move(prop.r, "step", prop.drop)
        if d.probes >= MAX_PROBES:
            return None
        d.probes += 1
        return _Move(weakest_point(d.base, chain, rho, PROBE_RING * rho, KEEP_AWAY * rho), "probe", 0.0)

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
