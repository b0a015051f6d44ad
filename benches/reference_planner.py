"""A plain NumPy/SciPy implementation of the 2D planner, written for the benchmark comparison.

It computes what `graspar_rs.plan_2d` computes (design note §3) by the most direct route a
NumPy user would take, without any graspar_rs code:

1. The contour: a periodic cubic interpolating spline (`scipy.interpolate.make_interp_spline`,
   chord-length parameter) through the given points, e.g. dense samples of a fitted contour.
2. Inscribed triangles: on a grid over (x1, s), with x3 = x1 + s, the third vertex
   Q = C(x1) + R(60°)(C(x3) − C(x1)) is tested against the contour: F = signed distance of Q
   to the contour (positive inside; nearest sample by a k-d tree, refined on the two adjacent
   segments; inside/outside by shapely). F = 0 is the manifold of inscribed triangles; its
   level curves (`skimage.measure.find_contours`), stitched across x1 = 0 ≡ 1, are the
   branches. The degenerate triangles (s = 0 ≡ 1) lie on the grid's border, so a branch that
   shrinks to a point ends there as an open branch.
3. Every vertex of a level curve is projected onto the exact manifold G(x1, x2, x3) = 0
   (minimum-norm Gauss–Newton, vectorised over all vertices); δ and θ follow.
4. Extrema of δ along each branch: discrete sign changes, pairs shallower than `min_depth`
   cancelled (persistence), each survivor refined by bisection on the sign of dδ/ds along the
   manifold (vectorised over all extrema), the branch parametrised locally by the coordinate
   that changes most.
5. Bowls: each minimum between two maxima; depth = lower maximum − δ; basin = θ range
   between the maxima; class by the translational-escape test (the inward normals fit in a
   half-plane); duplicates under relabelling of the fingers merged (shallowest copy kept);
   ranked like graspar_rs (feasible within limits, feasible outside, traps; then wider basin,
   deeper bowl, smaller δ).

Finger radius 0 only (the finger axes move on the contour itself). The grid must resolve the
smallest loop of the manifold: at 256² the small loops of the 7-pointed star (about 4 × 6
cells) split in two and give extra bowls; 512² resolves every benchmark outline.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import shapely
from scipy.interpolate import make_interp_spline
from scipy.spatial import cKDTree
from skimage.measure import find_contours

S60 = np.sqrt(3.0) / 2.0
PERIOD = 2.0 * np.pi / 3.0


def rot60(v):
    """Rotation by +60° of (..., 2) vectors."""
    return np.stack([0.5 * v[..., 0] - S60 * v[..., 1], S60 * v[..., 0] + 0.5 * v[..., 1]], axis=-1)


def wrap_half(d):
    return d - np.floor(d + 0.5)


@dataclass
class RefGrasp:
    delta: float
    theta: float
    center: np.ndarray
    contacts: np.ndarray  # (3, 2), fingers F1, F2, F3
    normals: np.ndarray  # inward
    kind: str
    basin: tuple
    depth: float
    within_limits: bool
    branch: int

    @property
    def basin_width(self):
        return self.basin[1] - self.basin[0]


@dataclass
class RefPlan:
    grasps: list
    branches: int  # level curves (branches of the labelled manifold, copies under relabelling counted apart)
    landscape: list = field(default_factory=list)  # per branch: (theta, delta) arrays

    @property
    def best(self):
        g = self.grasps[0] if self.grasps else None
        return g if g is not None and g.kind == "feasible" and g.within_limits else None


class Curve:
    """Periodic cubic interpolating spline through closed-curve points, parameter in [0, 1)."""

    def __init__(self, points, dense=4096):
        p = np.asarray(points, dtype=float)
        area = 0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])
        if area < 0:
            p = p[::-1]
        closed = np.vstack([p, p[:1]])
        seg = np.linalg.norm(np.diff(closed, axis=0), axis=1)
        u = np.r_[0.0, np.cumsum(seg)] / seg.sum()
        self.spline = make_interp_spline(u, closed, k=3, bc_type="periodic")
        self.d1 = self.spline.derivative(1)
        self.u_dense = np.arange(dense) / dense
        self.dense = self.spline(self.u_dense)
        d = self.dense
        self.area = 0.5 * abs(np.sum(d[:, 0] * np.roll(d[:, 1], -1) - np.roll(d[:, 0], -1) * d[:, 1]))
        self.size = np.sqrt(self.area / np.pi)
        self.tree = cKDTree(d)
        self.polygon = shapely.Polygon(d)
        shapely.prepare(self.polygon)

    def point(self, x):
        return self.spline(np.mod(x, 1.0))

    def deriv(self, x):
        return self.d1(np.mod(x, 1.0))

    def project(self, q):
        """Distance from points q (..., 2) to the dense polyline and the parameter of the foot."""
        shape = q.shape[:-1]
        q = q.reshape(-1, 2)
        _, k = self.tree.query(q)
        n = len(self.dense)
        best_d = np.full(len(q), np.inf)
        best_u = np.zeros(len(q))
        for a in (k - 1, k):
            a = a % n
            b = (a + 1) % n
            pa, pb = self.dense[a], self.dense[b]
            e = pb - pa
            t = np.clip(np.einsum("ij,ij->i", q - pa, e) / np.einsum("ij,ij->i", e, e), 0.0, 1.0)
            foot = pa + t[:, None] * e
            dist = np.linalg.norm(q - foot, axis=1)
            better = dist < best_d
            best_d = np.where(better, dist, best_d)
            best_u = np.where(better, (a + t) / n, best_u)
        return best_d.reshape(shape), best_u.reshape(shape)

    def signed_distance_band(self, q, cap):
        """Signed distance (positive inside) on a periodic-in-rows grid q (n, m, 2), exact only
        in the band of grid points next to a change of side; ±cap elsewhere."""
        inside = shapely.contains_xy(self.polygon, q[..., 0], q[..., 1])
        band = np.zeros_like(inside)
        dr = inside != np.roll(inside, -1, axis=0)  # rows are periodic
        band |= dr | np.roll(dr, 1, axis=0)
        dc = inside[:, 1:] != inside[:, :-1]
        band[:, 1:] |= dc
        band[:, :-1] |= dc
        f = np.where(inside, cap, -cap)
        d, _ = self.project(q[band])
        f[band] = np.where(inside[band], np.minimum(d, cap), -np.minimum(d, cap))
        return f


# --- the manifold G(x) = C(x2) − C(x1) − R60 (C(x3) − C(x1)) = 0 -------------------------


def evaluate(curve, x):
    """x: (m, 3). Returns G (m, 2), Jacobian columns (m, 3, 2), points (m, 3, 2), derivatives."""
    flat = x.reshape(-1)
    p = curve.point(flat).reshape(-1, 3, 2)
    d = curve.deriv(flat).reshape(-1, 3, 2)
    g = p[:, 1] - p[:, 0] - rot60(p[:, 2] - p[:, 0])
    cols = np.stack([rot60(d[:, 0]) - d[:, 0], d[:, 1], -rot60(d[:, 2])], axis=1)
    return g, cols, p, d


def project_to_manifold(curve, x, iterations=8):
    """Minimum-norm Gauss–Newton: x ← x − Jᵀ (J Jᵀ)⁻¹ G, vectorised."""
    x = x.copy()
    for _ in range(iterations):
        g, cols, _, _ = evaluate(curve, x)
        j = np.transpose(cols, (0, 2, 1))  # (m, 2, 3)
        jjt = j @ np.transpose(j, (0, 2, 1))
        y = np.linalg.solve(jjt, g[..., None])
        x -= (np.transpose(j, (0, 2, 1)) @ y)[..., 0]
    return x


def tangent(cols):
    rx, ry = cols[..., 0], cols[..., 1]
    t = np.cross(rx, ry)
    return t / np.linalg.norm(t, axis=-1, keepdims=True)


def delta_theta(p):
    """δ and raw θ of labelled triangles p (m, 3, 2)."""
    c = p.mean(axis=1)
    delta = np.linalg.norm(p - c[:, None], axis=2).mean(axis=1)
    w = c - p[:, 0]
    return delta, np.arctan2(w[:, 1], w[:, 0]), c


# --- branches ---------------------------------------------------------------------------------


def trace_branches(curve, grid=512):
    """Level curves of the signed-distance field on the (x1, s) grid, stitched across x1 = 0 ≡ 1.
    Returns a list of (x, closed): x (m, 3) labelled parameters unwrapped along the branch;
    for a closed branch the last row repeats the first, shifted by whole laps."""
    n, m = grid, grid
    x1 = np.arange(n) / n
    s = (np.arange(m) + 0.5) / m
    p1 = curve.point(x1)
    p3 = curve.point((x1[:, None] + s[None, :]).reshape(-1)).reshape(n, m, 2)
    q = p1[:, None, :] + rot60(p3 - p1[:, None, :])
    f = curve.signed_distance_band(q, cap=curve.size)
    f = np.vstack([f, f[:1]])  # row n repeats row 0: x1 is periodic
    pieces = find_contours(f, 0.0)
    # a piece that leaves through row n (row 0) continues as the piece entering through row 0
    # (row n) at the same column
    starts = {}
    for i, pc in enumerate(pieces):
        r = pc[0, 0]
        if r == 0.0 or r == n:
            starts[(int(r), round(pc[0, 1], 6))] = i
    nxt = [None] * len(pieces)
    has_prev = [False] * len(pieces)
    for i, pc in enumerate(pieces):
        r = pc[-1, 0]
        if (r == 0.0 or r == n) and not np.array_equal(pc[0], pc[-1]):
            k = starts.get((n - int(r), round(pc[-1, 1], 6)))
            if k is not None:
                nxt[i] = (k, n if r == n else -n)
                has_prev[k] = True
    used = [False] * len(pieces)
    chains = []

    def follow(i):
        parts, shift, first = [], 0.0, i
        while True:
            used[i] = True
            pc = pieces[i] + [shift, 0.0]
            parts.append(pc if not parts else pc[1:])
            if nxt[i] is None:
                return np.vstack(parts), bool(np.array_equal(pieces[i][0], pieces[i][-1]))
            k, dk = nxt[i]
            shift += dk
            if k == first:  # back at the start: the last row is the first one plus whole laps
                return np.vstack(parts), True
            if used[k]:
                return np.vstack(parts), False
            i = k

    for i in range(len(pieces)):
        if not used[i] and not has_prev[i]:
            chains.append(follow(i))
    for i in range(len(pieces)):
        if not used[i]:
            chains.append(follow(i))
    out = []
    for rc, closed in chains:
        if len(rc) < 4:
            continue
        xa = rc[:, 0] / n
        x3 = xa + (rc[:, 1] + 0.5) / m
        pa = curve.point(xa)
        _, x2 = curve.project(pa + rot60(curve.point(x3) - pa))
        x2 = x2[0] + np.r_[0.0, np.cumsum(wrap_half(np.diff(x2)))]
        x = project_to_manifold(curve, np.c_[xa, x2, x3])
        out.append((x, closed))
    return out


# --- extrema, bowls -----------------------------------------------------------------------------


def _prune(ext, tol, cyclic):
    """Cancel adjacent min–max pairs whose δ differ by less than tol, smallest first."""
    ext = list(ext)
    while len(ext) >= 2:
        k = len(ext)
        pairs = k if cyclic else k - 1
        diffs = [abs(ext[i]["value"] - ext[(i + 1) % k]["value"]) for i in range(pairs)]
        i = int(np.argmin(diffs))
        if diffs[i] >= tol:
            break
        if k == 2:
            return []
        j = (i + 1) % k
        for idx in sorted((i, j), reverse=True):
            ext.pop(idx)
    return ext


def solve_chord(curve, x, origin, u, tau, iterations=4):
    """Newton on G(x) = 0 with (x − origin)·u = tau (a plane across the branch), vectorised."""
    x = x.copy()
    for _ in range(iterations):
        g, cols, _, _ = evaluate(curve, x)
        a = np.concatenate([np.transpose(cols, (0, 2, 1)), u[:, None, :]], axis=1)  # (m, 3, 3)
        r = np.concatenate([g, (np.einsum("ij,ij->i", x - origin, u) - tau)[:, None]], axis=1)
        x -= np.linalg.solve(a, r[..., None])[..., 0]
    return x, evaluate(curve, x)


def slope_along(ev, u):
    """dδ/ds (times √3) along the manifold, the tangent oriented along u."""
    _, cols, p, d = ev
    t = tangent(cols)
    t *= np.sign(np.einsum("ij,ij->i", t, u))[:, None]
    w = p[:, 1] - p[:, 0]
    dw = d[:, 1] * t[:, 1:2] - d[:, 0] * t[:, 0:1]
    return np.einsum("ij,ij->i", w, dw) / np.linalg.norm(w, axis=1)


def _refine(curve, items, iterations=40):
    """Root of dδ/ds between two vertices of a branch, for all extrema at once. The branch is
    parametrised by the distance τ along the chord between the two vertices (planes normal to
    the chord cut a sharply turning branch once, where a coordinate would fold), and the root
    of the slope in τ is found by regula falsi (Illinois variant). items: list of (xa, xb)."""
    if not items:
        return np.zeros((0, 3)), np.zeros(0)
    xa = np.array([it[0] for it in items])
    xb = np.array([it[1] for it in items])
    chord = xb - xa
    length = np.linalg.norm(chord, axis=1)
    u = chord / length[:, None]
    fa = slope_along(evaluate(curve, xa), u)
    fb = slope_along(evaluate(curve, xb), u)
    ta, tb = np.zeros(len(items)), length.copy()
    side = np.zeros(len(items))
    x = xb
    for _ in range(iterations):
        denom = fb - fa
        ok = (denom != 0) & (np.sign(fa) != np.sign(fb))
        tc = np.where(ok, tb - fb * (tb - ta) / np.where(denom == 0, 1.0, denom), 0.5 * (ta + tb))
        guess = xa + (tc / length)[:, None] * chord
        xc, ev = solve_chord(curve, guess, xa, u, tc)
        fc = slope_along(ev, u)
        same = np.sign(fc) == np.sign(fb)
        # Illinois: halve the value kept at the retained end when it is retained again
        fa = np.where(same, np.where(side == 1, fa / 2, fa), fb)
        ta = np.where(same, ta, tb)
        side = np.where(same, 1, 0)
        moved = np.abs(tc - tb)
        tb, fb, x = tc, fc, xc
        if np.all((moved < 1e-15 * length + 1e-17) | (fc == 0)):
            break
    _, _, p, _ = evaluate(curve, x)
    return x, delta_theta(p)[0]


def largest_gap(normals):
    a = np.sort(np.arctan2(normals[:, 1], normals[:, 0]))
    return max(a[0] + 2 * np.pi - a[-1], float(np.max(np.diff(a))))


def _branch_data(curve, x, closed):
    """δ and θ (unwrapped) along a branch; for a closed one the repeated last row is dropped
    and the lap vector L (x_last = x_0 + L) and θ turn T are returned."""
    _, _, p, _ = evaluate(curve, x)
    delta, theta_raw, _ = delta_theta(p)
    theta = theta_raw[0] + np.r_[0.0, np.cumsum(np.angle(np.exp(1j * np.diff(theta_raw))))]
    if closed:
        laps = np.round(x[-1] - x[0])
        turn = theta[-1] - theta[0]
        return x[:-1], delta[:-1], theta[:-1], laps, turn
    return x, delta, theta, np.zeros(3), 0.0


def _coarse_extrema(delta, closed):
    k = len(delta)
    if closed:
        idx = np.arange(k)
        prev, nxt = np.roll(delta, 1), np.roll(delta, -1)
    else:
        idx = np.arange(1, k - 1)
        prev, nxt = delta[:-2], delta[2:]
    mid = delta[idx]
    is_min = (mid < prev) & (mid <= nxt)
    is_max = (mid > prev) & (mid >= nxt)
    return [
        {"i": int(i), "is_min": bool(a), "value": float(delta[i]), "x": None}
        for i, a, b in zip(idx, is_min, is_max)
        if a or b
    ]


def _unwrap_near(a, ref):
    return ref + np.angle(np.exp(1j * (a - ref)))


def plan_reference(points, open_radius=np.inf, closed_radius=0.0, min_depth=1e-6, grid=512, dense=4096):
    """Every bowl of the closed curve through `points` (finger radius 0), ranked like graspar_rs.

    `open_radius`, `closed_radius`: the gripper's limits R_o, R_c on δ. `min_depth`: bowls
    shallower than this (relative to the radius of the circle of equal area) are merged into
    their neighbours. `grid`: resolution of the (x1, s) grid that discovers the branches."""
    curve = Curve(points, dense=dense)
    tol = min_depth * curve.size
    raw = trace_branches(curve, grid=grid)
    branches = []
    items, where = [], []
    for b, (x_full, closed) in enumerate(raw):
        x, delta, theta, laps, turn = _branch_data(curve, x_full, closed)
        ext = _prune(_coarse_extrema(delta, closed), 0.5 * tol, closed)
        k = len(x)
        for e_i, e in enumerate(ext):
            i = e["i"]
            xa = x[i - 1] if i > 0 else x[-1] - laps
            xb = x[i + 1] if i + 1 < k else x[0] + laps
            items.append((xa, xb))
            where.append((b, e_i))
        branches.append((x, closed, delta, theta, laps, turn, ext))
    xr, vr = _refine(curve, items)
    for (b, e_i), xx, v in zip(where, xr, vr):
        e = branches[b][6][e_i]
        e["x"] = xx
        # a refined extremum is never shallower than its coarse value
        e["value"] = min(float(v), e["value"]) if e["is_min"] else max(float(v), e["value"])
    grasps = []
    for b, (x, closed, delta, theta, laps, turn, ext) in enumerate(branches):
        ext = _prune(ext, tol, closed)
        ne = len(ext)
        if ne < 2:
            continue
        k = len(x)

        def theta_at(j):  # θ at unwrapped vertex index j
            return theta[j % k] + (j // k) * turn

        for i, e in enumerate(ext):
            if not e["is_min"]:
                continue
            if not closed and (i == 0 or i + 1 == ne):
                continue
            left, right = ext[(i - 1) % ne], ext[(i + 1) % ne]
            ie, il, ir = e["i"], left["i"], right["i"]
            if ie < il:
                ie += k
            if ir <= il:  # a loop with one maximum: the basin goes all the way round
                ir += k
            base = theta_at(ie) - theta[e["i"]]
            arc = [theta_at(j) - base for j in range(il, ir + 1)]
            _, _, p, _ = evaluate(curve, e["x"][None])
            d_b, th_raw, c = delta_theta(p)
            th_b = _unwrap_near(th_raw[0], theta[e["i"]])
            for mx, j in ((left, il), (right, ir)):
                _, _, pm, _ = evaluate(curve, mx["x"][None])
                ref = theta_at(j) - base
                arc.append(_unwrap_near(delta_theta(pm)[1][0], ref))
            lo, hi = min(min(arc), th_b), max(max(arc), th_b)
            depth = max(min(left["value"], right["value"]) - e["value"], 0.0)
            contacts = p[0]
            tang = curve.deriv(e["x"])
            normals = np.c_[-tang[:, 1], tang[:, 0]]
            normals /= np.linalg.norm(normals, axis=1, keepdims=True)
            shift = int(np.floor(np.mod(th_b, 2 * np.pi) / PERIOD + 1e-15)) % 3
            theta_c = np.mod(th_b, 2 * np.pi) - shift * PERIOD
            if theta_c >= PERIOD or theta_c < 0:
                theta_c = np.mod(theta_c, PERIOD)
            # relabel so that θ ∈ [0, 2π/3): one step σ (F1 ← F3, F2 ← F1, F3 ← F2) adds 2π/3
            steps = (3 - shift) % 3
            order = [np.array([0, 1, 2]), np.array([2, 0, 1]), np.array([1, 2, 0])][steps]
            dv = float(d_b[0])
            g = RefGrasp(
                delta=dv,
                theta=float(theta_c),
                center=c[0],
                contacts=contacts[order],
                normals=normals[order],
                kind="trap" if largest_gap(normals) >= np.pi else "feasible",
                basin=(theta_c + lo - th_b, theta_c + hi - th_b),
                depth=float(depth),
                within_limits=bool(closed_radius <= dv <= open_radius),
                branch=b,
            )
            dup = None
            for h_i, h in enumerate(grasps):
                for sft in range(3):
                    if np.all(np.linalg.norm(h.contacts - np.roll(g.contacts, sft, axis=0), axis=1) < 1e-6 * curve.size):
                        dup = h_i
            if dup is None:
                grasps.append(g)
            elif g.depth < grasps[dup].depth:
                # copies of one bowl agree unless one stepped over a narrow bump: keep the shallowest
                w = g.basin_width
                c0 = grasps[dup].theta - g.theta
                grasps[dup].depth = g.depth
                grasps[dup].basin = (g.basin[0] + c0, g.basin[0] + c0 + w)

    def rank(g):
        cls = (0 if g.kind == "feasible" else 2) + (0 if g.within_limits else 1)
        return (cls, -g.basin_width, -g.depth, g.delta)

    grasps.sort(key=rank)
    landscape = [(np.mod(t, PERIOD), d) for (_, _, d, t, _, _, _) in branches]
    return RefPlan(grasps=grasps, branches=len(raw), landscape=landscape)
