"""Local models of δ over view directions around one view, and the certificate built on them.

Data. Every view of one tracked bowl gives, in the tangent chart of the view sphere at a
centre view (:class:`~graspar_rs.viewpoint.rotations.Chart`), a point ``r`` (radians), the
bowl's δ there and the exact gradient ``∂δ/∂r`` (:func:`graspar_rs.delta_gradient`, design
note §4), moved into the chart. The centre's own δ and gradient are exact. No view is
invented: every datum is a view the camera was moved to.

The certificate of a view uses one of two models, each checked against the data it is
built from (views of the bowl within twice the radius):

- **quadratic** ``q(r) = δ₀ + g₀·r + ½ rᵀHr`` (the exact gradient and a local second-order
  model): ``H`` is fitted by least squares to the other views' gradients (``H r_i ≈ g_i − g₀``,
  two equations each) and values. Two views in independent directions determine ``H``; the
  worst misfit, in δ units, is the model's *margin* and must stay below half the tolerance;
  ``H`` must be a bowl (least curvature ≥ :data:`MIN_CURVATURE` δ/rad²: a flat saddle passes
  a 0.5 % tolerance within a few degrees yet turns a squeezed object away), and its lowest
  point must lie inside the radius (or be less than a quarter of the tolerance deep).
- **cutting planes** ``m(r) = max_i δ_i + g_i·(r − r_i) − ½ μ |r − r_i|²``: the tangent planes
  of the views, each less the downward curvature ``μ`` the data show (1.5 × the largest seen
  between two views, at least :data:`MIN_CONCAVITY` δ/rad²). A lower bound of δ wherever δ
  curves down by no more than ``μ``, kinks upward included (a face of a faceted object
  turning edge-on makes δ a maximum of smooth pieces). It needs views all around the centre
  (no angular gap of 150° or more) that rise from it by at least the least curvature of a
  bowl (``δ_i ≥ δ₀ (1 + ½ · MIN_CURVATURE · |r_i|²)``): in a direction where δ stays level
  the squeezed object drifts, and beyond the radius it may leave the hand (seen in MuJoCo
  on an ellipsoid 1 : 0.9 : 0.55, δ level to 0.06 % over 15°: squeezed out after 3 s). A
  view whose δ is level all around (a sphere) is therefore not certified.

A view is certified when its grasp is feasible within the gripper's limits, no view of the
bowl within the radius is lower by more than the tolerance, the better model's lowest
value within the radius (less its margin) is no more than ``tolerance · δ`` below δ there,
the model's lowest point is *settled* — inside ``0.75 ·`` the radius or less than a quarter
of the tolerance deep (for the cutting planes: those of the views themselves, without the
curvature allowance); otherwise the view sits on a slope gentle enough to pass the
tolerance within the radius while δ goes on falling beyond it, and a squeezed object rolls
on down (seen in MuJoCo on an ellipsoid: 55°, 3 % lower) — and the tracked bowl is not *shallow*: when its barrier in the view (``Grasp2D.depth``) is
below :data:`SHALLOW` tolerances and the view holds a lower bowl, a small turn can merge the
two, and the tracked δ then jumps down to the other's — a jump no model of δ built from
views on the near side can foresee (seen on faceted rocks: 2 % lower within 4°),
and the view is not on a slope: when its own tangent plane falls by more than a quarter of
the tolerance within the radius, a view of the bowl within 30° of its downhill direction
must be no lower (:func:`downhill`), i.e. δ kinks upwards there. The squeezed object feels
the slope: seen in MuJoCo on an ellipsoid certified on a long gentle flank (turned 76°,
4 % lower) and on a faceted rock whose downhill direction was hidden by the planes of
views on other sides (0.73 % lower 5° away).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np

from .records import Certificate, View
from .rotations import Chart

__all__ = ["LocalCheck", "Proposal", "Sample", "check", "propose", "samples", "shallow", "weakest_point"]

#: fraction of the radius a view must be from the centre to tell the model something
MIN_SPREAD = 0.25
#: a model may misfit its own data by this fraction of the tolerance
FIT_FRACTION = 0.5
#: the models use the bowl's views within this many radii of the centre
REACH = 2.0
#: the least downward curvature the cutting planes allow for (δ per radian²)
MIN_CONCAVITY = 0.3
#: the cutting planes allow for this multiple of the downward curvature the data show
#: between views within CONCAVITY_REACH radii of the centre
CONCAVITY_SAFETY = 1.5
CONCAVITY_REACH = 1.5
#: the quadratic's lowest point must lie this far inside the radius
SETTLED = 0.75
#: the quadratic certifies only a bowl: its least curvature at least this (δ per radian²);
#: a saddle or a ridge flat enough to pass the tolerance within the radius still turns a
#: squeezed object away
MIN_CURVATURE = 0.05
#: a bowl whose barrier in its view is below this many tolerances, beside a lower bowl, is
#: not certified (the two may merge within the radius and the tracked δ jump down)
SHALLOW = 2.0
#: a view whose own tangent plane falls by more than this fraction of the tolerance within
#: the radius is on a slope unless a view of the bowl within DOWNHILL_COVER (radians) of its
#: downhill direction is no lower
SLOPE_FRACTION = 0.25
DOWNHILL_COVER = math.radians(30.0)


@dataclass(frozen=True)
class Sample:
    """A view of a bowl as a point of a chart of the view sphere.

    Parameters
    ----------
    view : View
        The view.
    r : numpy.ndarray, shape (2,)
        Its chart coordinates, radians.
    delta : float
        δ of its tracked grasp, plane units.
    grad : numpy.ndarray, shape (2,)
        The exact gradient of δ there, moved into the chart, δ units per radian.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
    >>> from graspar_rs.viewpoint import model
    >>> source = MeshViewSource(gr.shapes.mineral_cone(1.0, 2.0, 0.2, 48))
    >>> result = ViewpointLoop(source, gr.Gripper(3.0, 0.05), strategy="adaptive").run(rotation_about([1.0, 0.0, 0.0], np.radians(60)))
    >>> center = result.answer
    >>> chain = [v for v in result.views if v.bowl == center.bowl and v.grasp is not None]
    >>> s = model.samples(gr.viewpoint.Chart(center.direction), [center])[0]
    >>> s.distance, s.feasible
    (0.0, True)
    """
    view: View
    r: np.ndarray
    delta: float
    grad: np.ndarray

    @property
    def feasible(self) -> bool:
        """Whether the view's tracked grasp is feasible (:attr:`View.feasible`)."""
        return self.view.feasible

    @property
    def distance(self) -> float:
        """Angle from the chart's centre, radians."""
        return float(np.linalg.norm(self.r))


def samples(chart: Chart, views: Sequence[View]) -> List[Sample]:
    """The views (with a tracked grasp and a gradient) as chart points.

    Parameters
    ----------
    chart : Chart
        The chart to place them in.
    views : sequence of View
        The views; those without a grasp, a gradient or a finite δ are left out.

    Returns
    -------
    list of Sample
        In the order of ``views``.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
    >>> from graspar_rs.viewpoint import model
    >>> source = MeshViewSource(gr.shapes.mineral_cone(1.0, 2.0, 0.2, 48))
    >>> result = ViewpointLoop(source, gr.Gripper(3.0, 0.05), strategy="adaptive").run(rotation_about([1.0, 0.0, 0.0], np.radians(60)))
    >>> center = result.answer
    >>> chain = [v for v in result.views if v.bowl == center.bowl and v.grasp is not None]
    >>> len(model.samples(gr.viewpoint.Chart(center.direction), chain)) == len(chain)
    True
    """
    out = []
    for v in views:
        if v.grasp is None or v.gradient is None or not math.isfinite(v.delta):
            continue
        out.append(Sample(v, chart.coords(v.direction), float(v.delta), chart.gradient(v.pose, v.gradient)))
    return out


# ---------------------------------------------------------------------- the two models


@dataclass(frozen=True)
class Quadratic:
    delta: float
    g: np.ndarray
    H: np.ndarray
    #: worst misfit at the data, δ units
    margin: float
    #: the data alone determine H (views in two independent directions)
    determined: bool

    def value(self, r: np.ndarray) -> float:
        return float(self.delta + self.g @ r + 0.5 * r @ self.H @ r)


def fit_quadratic(
    center: Sample,
    others: Sequence[Sample],
    prior: Optional[np.ndarray] = None,
    prior_weight: float = 0.0,
    scale: float = 1.0,
    weights: Optional[Sequence[float]] = None,
) -> Quadratic:
    """``H`` (symmetric) from the others' gradients and values; ``prior`` (2 × 2) pulls the
    directions the data leave open, with weight ``prior_weight`` (δ units at distance
    ``scale``)."""
    rows: List[List[float]] = []
    rhs: List[float] = []
    g0 = center.grad
    for k, s in enumerate(others):
        x, y = s.r
        u = 1.0 if weights is None else weights[k]
        w = u * s.distance  # gradient misfit times distance: δ units
        dg = s.grad - g0
        rows += [[w * x, w * y, 0.0], [0.0, w * x, w * y]]
        rhs += [w * dg[0], w * dg[1]]
        rows.append([0.5 * u * x * x, u * x * y, 0.5 * u * y * y])
        rhs.append(u * (s.delta - center.delta - float(g0 @ s.r)))
    determined = _two_directions([s.r for s in others if s.distance > 0])
    if prior is not None and prior_weight > 0:
        w = prior_weight * scale * scale
        rows += [[w, 0, 0], [0, w, 0], [0, 0, w]]
        rhs += [w * prior[0, 0], w * prior[0, 1], w * prior[1, 1]]
    if not rows:
        H = np.zeros((2, 2)) if prior is None else np.array(prior, dtype=float)
        return Quadratic(center.delta, g0, H, 0.0, False)
    h, *_ = np.linalg.lstsq(np.array(rows), np.array(rhs), rcond=None)
    H = np.array([[h[0], h[1]], [h[1], h[2]]])
    q = Quadratic(center.delta, g0, H, 0.0, determined)
    margin = 0.0
    for s in others:
        margin = max(margin, abs(q.value(s.r) - s.delta), 0.5 * s.distance * float(np.linalg.norm(g0 + H @ s.r - s.grad)))
    return Quadratic(center.delta, g0, H, margin, determined)


def _two_directions(rs: Sequence[np.ndarray], min_sin: float = 0.5) -> bool:
    units = [r / np.linalg.norm(r) for r in rs]
    for i in range(len(units)):
        for j in range(i + 1, len(units)):
            if abs(units[i][0] * units[j][1] - units[i][1] * units[j][0]) >= min_sin:
                return True
    return False


def largest_gap(rs: Sequence[np.ndarray]) -> Tuple[float, float]:
    """The largest angular gap between the directions of ``rs`` and its bisector's angle
    (2π and 0 for no direction)."""
    if not rs:
        return 2 * math.pi, 0.0
    a = np.sort(np.array([math.atan2(r[1], r[0]) for r in rs]))
    gaps = np.diff(np.r_[a, a[0] + 2 * math.pi])
    k = int(np.argmax(gaps))
    return float(gaps[k]), float(a[k] + 0.5 * gaps[k])


@dataclass(frozen=True)
class Downhill:
    """What the views say about the centre's own downhill direction (:func:`downhill`)."""

    #: unit vector of the centre's chart: minus its gradient's direction
    direction: np.ndarray
    #: a view of the bowl lies within :data:`DOWNHILL_COVER` of it
    looked: bool
    #: one of those views is no lower than the centre: δ turns upwards there
    rises: bool


def downhill(center: Sample, others: Sequence[Sample], radius: float, allowed: float) -> Optional[Downhill]:
    """The centre's downhill direction and what the views within :data:`DOWNHILL_COVER` of it
    (between :data:`MIN_SPREAD` and :data:`REACH` radii away) show, when its own tangent plane
    falls by more than :data:`SLOPE_FRACTION` of ``allowed`` within ``radius``; else None
    (the view is nearly stationary).

    A view whose gradient does not vanish is a bottom only at a kink where δ turns upwards in
    that direction: the squeezed object feels the slope and turns down it. The cutting
    planes of views on other sides may hide the fall, δ may kink downwards as well (another
    contact taking over) or fall on gently beyond the radius (a saddle, or the long flank of
    an ellipsoid); only a view in the fall's direction that is no lower shows the kink."""
    gn = float(np.linalg.norm(center.grad))
    if gn * radius <= SLOPE_FRACTION * allowed:
        return None
    u = -center.grad / gn
    looked = rises = False
    for s in others:
        if MIN_SPREAD * radius <= s.distance <= REACH * radius and float(s.r @ u) >= s.distance * math.cos(DOWNHILL_COVER):
            looked = True
            rises = rises or s.delta >= center.delta
    return Downhill(u, looked, rises)


def quadratic_min_on_disk(g: np.ndarray, H: np.ndarray, radius: float) -> Tuple[float, np.ndarray]:
    """``min g·r + ½ rᵀHr`` over ``|r| ≤ radius`` and where (the 2D trust-region problem,
    solved on the boundary by a dense scan refined by golden sections)."""
    best_v, best_r = 0.0, np.zeros(2)
    w = np.linalg.eigvalsh(H)
    if w[0] > 0:
        r = -np.linalg.solve(H, g)
        if np.linalg.norm(r) <= radius:
            v = float(g @ r + 0.5 * r @ H @ r)
            if v < best_v:
                best_v, best_r = v, r

    def f(phi: float) -> float:
        r = radius * np.array([math.cos(phi), math.sin(phi)])
        return float(g @ r + 0.5 * r @ H @ r)

    phis = np.linspace(0.0, 2 * math.pi, 361)[:-1]
    R = radius * np.c_[np.cos(phis), np.sin(phis)]
    vals = R @ g + 0.5 * np.einsum("ij,jk,ik->i", R, H, R)
    k = int(np.argmin(vals))
    lo, hi = phis[k] - math.pi / 180, phis[k] + math.pi / 180
    gr = (math.sqrt(5) - 1) / 2
    for _ in range(40):
        m1, m2 = hi - gr * (hi - lo), lo + gr * (hi - lo)
        if f(m1) < f(m2):
            hi = m2
        else:
            lo = m1
    phi = 0.5 * (lo + hi)
    v = min(f(phi), float(vals[k]))
    if v < best_v:
        best_v = v
        best_r = radius * np.array([math.cos(phi), math.sin(phi)]) if f(phi) <= vals[k] else R[k]
    return best_v, best_r


def shallow(center: View, tolerance: float) -> bool:
    """Whether the tracked bowl is too shallow to certify.

    Its barrier in its view is below :data:`SHALLOW` tolerances and the view holds a lower
    bowl (of any kind) beside it: the two may merge within the radius.

    Parameters
    ----------
    center : View
        The view.
    tolerance : float
        The certificate's relative tolerance on δ.

    Returns
    -------
    bool
        True when the bowl is too shallow.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
    >>> from graspar_rs.viewpoint import model
    >>> source = MeshViewSource(gr.shapes.mineral_cone(1.0, 2.0, 0.2, 48))
    >>> result = ViewpointLoop(source, gr.Gripper(3.0, 0.05), strategy="adaptive").run(rotation_about([1.0, 0.0, 0.0], np.radians(60)))
    >>> center = result.answer
    >>> chain = [v for v in result.views if v.bowl == center.bowl and v.grasp is not None]
    >>> model.shallow(center, 5e-3)
    False
    """
    g = center.grasp
    if g is None or g.depth >= SHALLOW * tolerance * g.delta:
        return False
    return any(q.delta < g.delta * (1.0 - tolerance) for q in center.plan.grasps)


def concavity(ss: Sequence[Sample]) -> float:
    """The largest curvature of δ downwards that the data show: ``2 (l_i(r_j) − δ_j) / |r_j − r_i|²``
    over pairs, ``l_i`` the tangent plane at view ``i`` (δ per radian²; 0 for convex data)."""
    worst = 0.0
    for s in ss:
        for t in ss:
            if s is t:
                continue
            d = t.r - s.r
            dd = float(d @ d)
            if dd < 1e-12:
                continue
            worst = max(worst, 2.0 * (s.delta + float(s.grad @ d) - t.delta) / dd)
    return worst


def planes_bound(ss: Sequence[Sample], mu: float, pts: np.ndarray) -> np.ndarray:
    """``max_i δ_i + g_i·(r − r_i) − ½ μ |r − r_i|²`` at each row of ``pts``: a lower bound of
    δ wherever δ curves downwards by no more than ``μ`` (kinks upwards allowed)."""
    r = np.array([s.r for s in ss])
    g = np.array([s.grad for s in ss])
    d = np.array([s.delta for s in ss])
    diff = pts[:, None, :] - r[None, :, :]
    vals = d[None, :] + np.einsum("mkj,kj->mk", diff, g) - 0.5 * mu * np.einsum("mkj,mkj->mk", diff, diff)
    return vals.max(axis=1)


def bound_min_on_disk(ss: Sequence[Sample], mu: float, radius: float) -> Tuple[float, np.ndarray]:
    """The lowest :func:`planes_bound` within ``radius`` and where: a polar grid (radius/24
    by 3.75°), the best grid points refined by a shrinking pattern search."""
    rad = np.linspace(0.0, radius, 25)
    ang = np.linspace(0.0, 2 * math.pi, 97)[:-1]
    pts = np.vstack([np.zeros((1, 2))] + [rr * np.c_[np.cos(ang), np.sin(ang)] for rr in rad[1:]])
    vals = planes_bound(ss, mu, pts)
    order = np.argsort(vals)[:6]
    best_v, best_r = float(vals[order[0]]), pts[order[0]]
    moves = np.array([[1, 0], [-1, 0], [0, 1], [0, -1], [1, 1], [1, -1], [-1, 1], [-1, -1]], dtype=float) / math.sqrt(2)
    for k in order:
        r, v, h = pts[k].copy(), float(vals[k]), radius / 24
        while h > radius * 1e-4:
            cand = r[None, :] + h * moves
            norms = np.linalg.norm(cand, axis=1)
            cand = np.where((norms > radius)[:, None], cand * (radius / np.maximum(norms, 1e-300))[:, None], cand)
            cv = planes_bound(ss, mu, cand)
            j = int(np.argmin(cv))
            if cv[j] < v:
                r, v = cand[j], float(cv[j])
            else:
                h *= 0.5
        if v < best_v:
            best_v, best_r = v, r
    return best_v, best_r


# ---------------------------------------------------------------------- the check


@dataclass(frozen=True)
class LocalCheck:
    """Everything the certificate of one view found, for the certificate and for choosing where to look next.

    Made by :func:`check`; each field is described where it is declared.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
    >>> from graspar_rs.viewpoint import model
    >>> source = MeshViewSource(gr.shapes.mineral_cone(1.0, 2.0, 0.2, 48))
    >>> result = ViewpointLoop(source, gr.Gripper(3.0, 0.05), strategy="adaptive").run(rotation_about([1.0, 0.0, 0.0], np.radians(60)))
    >>> center = result.answer
    >>> chain = [v for v in result.views if v.bowl == center.bowl and v.grasp is not None]
    >>> found = model.check(center, chain, np.radians(6), 5e-3)
    >>> found.certificate.passed, found.where.shape
    (True, (2,))
    """

    certificate: Certificate
    #: the quadratic model has data in two directions and fits them
    quadratic_fits: bool
    #: the views around the centre leave no angular gap of 150° or more
    surrounded: bool
    #: a view of the bowl within the radius lies lower than the tolerance allows; ``lower_trap``
    #: when that view's bowl is a trap or outside the gripper's limits
    lower: bool
    lower_trap: bool
    #: where the lowest δ within the radius may be: the quadratic's minimiser when it fits,
    #: else the weakest point of the cutting planes' bound (chart of the centre)
    where: np.ndarray
    #: the model's drop (δ units) from the centre to ``where``
    drop: float


def check(center: View, chain: Sequence[View], radius: float, tolerance: float) -> LocalCheck:
    """The certificate of ``center`` from the views ``chain`` of its bowl (see the module notes).

    Parameters
    ----------
    center : View
        The view the model is centred on (its chart is the tangent plane there).
    chain : sequence of View
        The views of its bowl (``center`` may be among them).
    radius : float
        The certificate's radius, radians.
    tolerance : float
        Its relative tolerance on δ.

    Returns
    -------
    LocalCheck
        The certificate and what the strategy needs to choose the next view.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
    >>> from graspar_rs.viewpoint import model
    >>> source = MeshViewSource(gr.shapes.mineral_cone(1.0, 2.0, 0.2, 48))
    >>> result = ViewpointLoop(source, gr.Gripper(3.0, 0.05), strategy="adaptive").run(rotation_about([1.0, 0.0, 0.0], np.radians(60)))
    >>> center = result.answer
    >>> chain = [v for v in result.views if v.bowl == center.bowl and v.grasp is not None]
    >>> found = model.check(center, chain, np.radians(6), 5e-3)
    >>> found.certificate.method in ("quadratic", "cutting-planes"), found.lower
    (True, False)
    """
    chart = Chart(center.direction)
    pts = samples(chart, [center] + [v for v in chain if v is not center])
    c, others = pts[0], [s for s in pts[1:] if 1e-6 < s.distance <= REACH * radius]
    d0 = c.delta
    allowed = tolerance * d0
    # the views that surround the centre must rise from it by at least the least curvature
    # of a bowl: a direction in which δ stays level is one the squeezed object drifts along
    spread = [s for s in others if s.distance >= MIN_SPREAD * radius]
    rising = [s for s in spread if s.delta >= d0 * (1.0 + 0.5 * MIN_CURVATURE * s.distance**2)]
    gap, _ = largest_gap([s.r for s in rising])
    surrounded = gap < math.radians(150.0)
    level = not surrounded and largest_gap([s.r for s in spread])[0] < math.radians(150.0)
    near = [s for s in others if s.distance <= radius]
    lower_views = [s for s in near if s.delta < d0 - allowed]
    lower = bool(lower_views)
    lower_trap = any(not s.feasible for s in lower_views)

    quad = fit_quadratic(c, others)
    qv, qr = quadratic_min_on_disk(c.grad, quad.H, radius)
    q_fits = quad.determined and quad.margin <= FIT_FRACTION * allowed
    q_bound = d0 + qv - quad.margin
    q_bowl = float(np.linalg.eigvalsh(quad.H)[0]) >= MIN_CURVATURE * d0

    planes = [c] + others
    mu = max(MIN_CONCAVITY * d0, CONCAVITY_SAFETY * concavity([c] + [s for s in others if s.distance <= CONCAVITY_REACH * radius]))
    pv, pr = bound_min_on_disk(planes, mu, radius)
    p_ok = surrounded

    method, bound, margin, where = "none", -math.inf, math.inf, pr
    if q_fits and q_bowl and (not p_ok or q_bound >= pv):
        method, bound, margin, where = "quadratic", q_bound, quad.margin, qr
    elif p_ok:
        method, bound, margin, where = "cutting-planes", pv, 0.0, pr
    minimiser = float(np.linalg.norm(where))
    # the model's lowest point on the rim of the disk: the bottom lies further on (for the
    # cutting planes, those of the views themselves, without the curvature allowance)
    if method == "quadratic":
        settled = minimiser <= SETTLED * radius or -qv <= 0.25 * allowed
    elif method == "cutting-planes":
        cv, cr = bound_min_on_disk(planes, 0.0, radius)
        settled = float(np.linalg.norm(cr)) <= SETTLED * radius or d0 - cv <= 0.25 * allowed
    else:
        settled = False
    too_shallow = center.grasp is not None and shallow(center, tolerance)
    fall = downhill(c, others, radius, allowed)
    on_slope = fall is not None and not fall.rises
    passed = method != "none" and bound >= d0 - allowed and not lower and settled and center.feasible and not too_shallow and not on_slope
    if passed:
        detail = ""
    elif not center.feasible:
        detail = "the view's tracked grasp is not feasible within the gripper's limits"
    elif too_shallow:
        assert center.grasp is not None  # too_shallow needs a grasp
        detail = (
            f"the tracked bowl's barrier in the view ({100 * center.grasp.depth / d0:.2f} % of δ) is below "
            f"{SHALLOW:g} tolerances and a lower bowl lies beside it: the two may merge within the radius"
        )
    elif lower:
        detail = "a view of the bowl within the radius is lower" + (" and a trap or outside the limits" if lower_trap else "")
    elif method == "none":
        if not quad.determined:
            why = "views in two directions"
        elif not q_fits:
            why = f"a quadratic misfit of {quad.margin / d0:.2%}"
        else:
            why = f"a quadratic that is no bowl (least curvature {float(np.linalg.eigvalsh(quad.H)[0]) / d0:+.3f} δ/rad²)"
        detail = f"no model: {why}, and views all around that rise from it for the cutting planes" + (
            " (δ is level in some direction: the squeezed object may drift along it)" if level else ""
        )
    elif bound < d0 - allowed:
        detail = f"the {method} model allows δ {100 * (d0 - bound) / d0:.2f} % lower within the radius"
    elif on_slope:
        assert fall is not None  # on_slope needs the fall
        detail = (
            f"the view lies on a slope: its tangent plane falls {100 * float(np.linalg.norm(c.grad)) * radius / d0:.2f} % within "
            "the radius and " + ("every view in its downhill direction is lower" if fall.looked else "no view lies in its downhill direction")
        )
    else:
        detail = f"the {method} model's lowest point is at the radius: the bottom lies further on"
    cert = Certificate(
        passed=passed,
        method=method,
        radius=radius,
        tolerance=tolerance,
        delta=d0,
        bound=bound,
        margin=margin,
        minimiser_angle=minimiser,
        views=tuple([center.index] + [s.view.index for s in others]),
        detail=detail,
    )
    drop = d0 - (d0 + qv if method == "quadratic" else pv)
    return LocalCheck(cert, q_fits, surrounded, lower, lower_trap, where, drop)


# ---------------------------------------------------------------------- the next step


@dataclass(frozen=True)
class Proposal:
    """Where the step model puts the lowest δ within the trust radius, in the centre's chart.

    Parameters
    ----------
    r : numpy.ndarray, shape (2,)
        The point, chart coordinates (radians).
    drop : float
        δ at the centre less the model's value at ``r``, plane units.

    Examples
    --------
    >>> import numpy as np
    >>> from graspar_rs.viewpoint.model import Proposal
    >>> Proposal(np.zeros(2), 0.0).drop
    0.0
    """

    r: np.ndarray
    #: δ at the centre less the model's value at ``r``
    drop: float


def pieces_value(pts: np.ndarray, centers: np.ndarray, deltas: np.ndarray, grads: np.ndarray, H: np.ndarray) -> np.ndarray:
    """``max_i δ_i + g_i·(r − r_i) + ½ (r − r_i)ᵀ H (r − r_i)`` at each row ``r`` of ``pts``."""
    diff = pts[:, None, :] - centers[None, :, :]
    vals = deltas[None, :] + np.einsum("mkj,kj->mk", diff, grads) + 0.5 * np.einsum("mkj,jl,mkl->mk", diff, H, diff)
    return vals.max(axis=1)


def minimise_on_disk(f, radius: float) -> Tuple[float, np.ndarray]:
    """The lowest value of ``f`` (rows of points → values) within ``radius`` and where: a
    polar grid (radius/24 by 3.75°), the best grid points refined by a shrinking pattern
    search."""
    rad = np.linspace(0.0, radius, 25)
    ang = np.linspace(0.0, 2 * math.pi, 97)[:-1]
    pts = np.vstack([np.zeros((1, 2))] + [rr * np.c_[np.cos(ang), np.sin(ang)] for rr in rad[1:]])
    vals = f(pts)
    order = np.argsort(vals)[:6]
    best_v, best_r = float(vals[order[0]]), pts[order[0]]
    moves = np.array([[1, 0], [-1, 0], [0, 1], [0, -1], [1, 1], [1, -1], [-1, 1], [-1, -1]], dtype=float) / math.sqrt(2)
    for k in order:
        r, v, h = pts[k].copy(), float(vals[k]), radius / 24
        while h > radius * 1e-4:
            cand = r[None, :] + h * moves
            norms = np.linalg.norm(cand, axis=1)
            cand = np.where((norms > radius)[:, None], cand * (radius / np.maximum(norms, 1e-300))[:, None], cand)
            cv = f(cand)
            j = int(np.argmin(cv))
            if cv[j] < v:
                r, v = cand[j], float(cv[j])
            else:
                h *= 0.5
        if v < best_v:
            best_v, best_r = v, r
    return best_v, best_r


def propose(center: View, chain: Sequence[View], trust: float, H: np.ndarray, reach: float) -> Proposal:
    """The lowest point within ``trust`` of ``center`` of the step model.

    The model is the quadratic ``δ₀ + g₀·r + ½ rᵀHr`` (``H`` the descent's curvature
    estimate in the centre's chart), raised to the highest of the same quadratic pieces
    through the bowl's other views within ``reach`` (each piece's value and exact gradient at
    its view, curvature ``H``). A view beyond a kink thus bends the step back to the kink; a
    piece that would lie above the centre's own δ there contradicts the centre's data and is
    left out.

    Parameters
    ----------
    center : View
        The view the model is centred on (its chart is the tangent plane there).
    chain : sequence of View
        The views of its bowl (``center`` may be among them).
    trust : float
        The trust radius, radians.
    H : numpy.ndarray, shape (2, 2)
        Curvature estimate, δ units per radian².
    reach : float
        Views farther than this from the centre (radians) are left out.

    Returns
    -------
    Proposal
        The point and the drop the model predicts.

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
    >>> from graspar_rs.viewpoint import model
    >>> source = MeshViewSource(gr.shapes.mineral_cone(1.0, 2.0, 0.2, 48))
    >>> result = ViewpointLoop(source, gr.Gripper(3.0, 0.05), strategy="adaptive").run(rotation_about([1.0, 0.0, 0.0], np.radians(60)))
    >>> center = result.answer
    >>> chain = [v for v in result.views if v.bowl == center.bowl and v.grasp is not None]
    >>> step = model.propose(center, chain, np.radians(10), 0.3 * np.eye(2), np.radians(20))
    >>> bool(np.linalg.norm(step.r) <= np.radians(10) + 1e-12)
    True
    """
    chart = Chart(center.direction)
    pts = samples(chart, [center] + [v for v in chain if v is not center])
    c = pts[0]
    keep = [c]
    for s in pts[1:]:
        if not 1e-6 < s.distance <= reach:
            continue
        at_center = s.delta - float(s.grad @ s.r) + 0.5 * float(s.r @ H @ s.r)
        if at_center <= c.delta:
            keep.append(s)
    centers = np.array([s.r for s in keep])
    deltas = np.array([s.delta for s in keep])
    grads = np.array([s.grad for s in keep])
    v, r = minimise_on_disk(lambda p: pieces_value(p, centers, deltas, grads, H), trust)
    return Proposal(r, c.delta - v)


def weakest_point(
    center: View, chain: Sequence[View], radius: float, ring: float, keep_away: float, tolerance: Optional[float] = None
) -> np.ndarray:
    """Where the cutting planes' bound is lowest on a circle around ``center``: the probe that tells the certificate most.

    The circle has radius ``ring`` in the centre's chart; points nearer than ``keep_away``
    to any view of the bowl are left out.

    Parameters
    ----------
    center : View
        The view the model is centred on (its chart is the tangent plane there).
    chain : sequence of View
        The views of its bowl (``center`` may be among them).
    radius : float
        The certificate's radius, radians.
    ring : float
        Radius of the circle searched, radians.
    keep_away : float
        Least distance from the bowl's views, radians.
    tolerance : float, optional
        The certificate's relative tolerance on δ. Given, and the centre's own downhill
        direction lacks a view (:func:`downhill`), the point of the circle in that
        direction comes first.

    Returns
    -------
    numpy.ndarray, shape (2,)
        The point, chart coordinates (when every point is too near a view, the one
        farthest from them).

    Examples
    --------
    >>> import numpy as np, graspar_rs as gr
    >>> from graspar_rs.viewpoint import MeshViewSource, ViewpointLoop, rotation_about
    >>> from graspar_rs.viewpoint import model
    >>> source = MeshViewSource(gr.shapes.mineral_cone(1.0, 2.0, 0.2, 48))
    >>> result = ViewpointLoop(source, gr.Gripper(3.0, 0.05), strategy="adaptive").run(rotation_about([1.0, 0.0, 0.0], np.radians(60)))
    >>> center = result.answer
    >>> chain = [v for v in result.views if v.bowl == center.bowl and v.grasp is not None]
    >>> p = model.weakest_point(center, chain, np.radians(6), np.radians(6), np.radians(2))
    >>> round(float(np.degrees(np.linalg.norm(p))), 6)
    6.0
    """
    chart = Chart(center.direction)
    pts = samples(chart, [center] + [v for v in chain if v is not center])
    planes = [pts[0]] + [s for s in pts[1:] if 1e-6 < s.distance <= REACH * radius]
    mu = max(MIN_CONCAVITY * pts[0].delta, CONCAVITY_SAFETY * concavity([s for s in planes if s.distance <= CONCAVITY_REACH * radius]))
    ang = np.linspace(0.0, 2 * math.pi, 73)[:-1]
    cand = ring * np.c_[np.cos(ang), np.sin(ang)]
    seen = np.array([chart.coords(v.direction) for v in chain] + [np.zeros(2)])
    dist = np.linalg.norm(cand[:, None, :] - seen[None, :, :], axis=2).min(axis=1)
    vals = planes_bound(planes, mu, cand)
    vals = np.where(dist >= keep_away, vals, np.inf)
    if not np.isfinite(vals).any():
        return cand[int(np.argmax(dist))]
    if tolerance is not None:
        fall = downhill(pts[0], planes[1:], radius, tolerance * pts[0].delta)
        if fall is not None and not fall.looked:
            # the certificate needs a view in the centre's own downhill direction first
            k = int(np.argmax(cand @ fall.direction))
            if dist[k] >= keep_away:
                return cand[k]
    return cand[int(np.argmin(vals))]
