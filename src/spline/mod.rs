//! Uniform periodic cubic B-splines: evaluation and least-squares fitting.
//!
//! A periodic spline with `M` control points `c_0 … c_{M-1}` and uniform knots `k / M` is
//! evaluated on `x ∈ [0, 1)` (taken modulo 1). On the span `[i/M, (i+1)/M)` with local
//! coordinate `u`, it blends `c_{i-1}, c_i, c_{i+1}, c_{i+2}` (indices modulo `M`), so the
//! curve passes near `c_i` at `x = i/M`.
//!
//! One file per piece: `basis` (the cubic basis on a span), `band` (the cyclic band `L D Lᵀ`
//! solver of the normal equations, `O(M)` in time and memory), `fit` (the least-squares fit,
//! [`fit_periodic`]) and `knots` (the knot density of the adaptive refit). This file holds the
//! spline itself and its evaluation.

mod band;
mod basis;
mod fit;
mod knots;

use crate::error::{Error, Result};
use crate::geometry::fast_floor;
pub use crate::geometry::Vec2;
use basis::{basis, basis_d1, basis_d2};
pub use fit::{
    chord_length_params, default_control_points, fit_periodic, Fit, FitOptions,
    MAX_PARAMETER_CORRECTIONS,
};

#[cold]
#[inline(never)]
fn unreachable_span() -> ! {
    // a span index is always below the number of control points (see `locate`)
    panic!("spline span out of range")
}

/// A uniform periodic cubic B-spline curve in the plane.
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodicSpline {
    /// The control points padded for wrap-around: `c_{M−1}, c_0, …, c_{M−1}, c_0, c_1`, so
    /// that the four points of span `i` are `ext[i..i + 4]` (no index arithmetic modulo M
    /// on the hot path).
    ext: Vec<Vec2>,
}

/// 5-point Gauss–Legendre rule on [−1, 1]: (nodes, weights); exact for degree 9.
const GAUSS5: ([f64; 5], [f64; 5]) = (
    [
        -0.906_179_845_938_664,
        -0.538_469_310_105_683,
        0.0,
        0.538_469_310_105_683,
        0.906_179_845_938_664,
    ],
    [
        0.236_926_885_056_189,
        0.478_628_670_499_366,
        0.568_888_888_888_889,
        0.478_628_670_499_366,
        0.236_926_885_056_189,
    ],
);

/// The span of control points `[p0, p1, p2, p3]` in power form: `[a₀, a₁, a₂, a₃]` with
/// `C(u) = a₀ + a₁u + a₂u² + a₃u³` on `u ∈ [0, 1]`.
#[inline]
fn power_form(&[p0, p1, p2, p3]: &[Vec2; 4]) -> [Vec2; 4] {
    [
        (p0 + p1 * 4.0 + p2) * (1.0 / 6.0),
        (p2 - p0) * 0.5,
        (p0 - p1 * 2.0 + p2) * 0.5,
        (p3 - p0 + (p1 - p2) * 3.0) * (1.0 / 6.0),
    ]
}

/// A spline's spans in power form, `C(i/M + u/M) = a₀ + a₁u + a₂u² + a₃u³`, for the fit's
/// evaluations at every data point (parameter correction, residuals): Horner's rule needs a
/// third of the arithmetic of blending four control points with three sets of weights.
pub(super) struct PowerSpans {
    /// `[a₀, a₁, a₂, a₃]` of each span.
    coef: Vec<[Vec2; 4]>,
}

impl PowerSpans {
    pub(super) fn new(spline: &PeriodicSpline) -> Self {
        let coef = (0..spline.len())
            .map(|i| power_form(spline.span(i)))
            .collect();
        Self { coef }
    }

    /// Number of spans (the spline's `M`).
    pub(super) fn len(&self) -> usize {
        self.coef.len()
    }

    #[inline(always)]
    fn span(&self, x: f64) -> (&[Vec2; 4], f64) {
        let m = self.coef.len();
        let xw = if (0.0..1.0).contains(&x) {
            x
        } else {
            x - fast_floor(x)
        };
        let s = xw * m as f64;
        let i = (s as usize).min(m - 1);
        (&self.coef[i], s - i as f64)
    }

    /// Point `C(x)`.
    #[inline]
    pub(super) fn point(&self, x: f64) -> Vec2 {
        let ([a0, a1, a2, a3], u) = self.span(x);
        *a0 + (*a1 + (*a2 + *a3 * u) * u) * u
    }

    /// Point, first and second derivative.
    #[inline]
    pub(super) fn eval2(&self, x: f64) -> (Vec2, Vec2, Vec2) {
        let m = self.coef.len() as f64;
        let ([a0, a1, a2, a3], u) = self.span(x);
        let c3 = *a3 * u;
        (
            *a0 + (*a1 + (*a2 + c3) * u) * u,
            (*a1 + (*a2 * 2.0 + c3 * 3.0) * u) * m,
            (*a2 + c3 * 3.0) * (2.0 * m * m),
        )
    }
}

impl PeriodicSpline {
    /// Builds a spline from its control points.
    ///
    /// # Errors
    /// [`Error::Parameter`] with fewer than 4 control points, [`Error::NonFinite`] if any
    /// coordinate is NaN or infinite.
    pub fn new(ctrl: Vec<Vec2>) -> Result<Self> {
        if ctrl.len() < 4 {
            return Err(Error::param(
                "control_points",
                format!(
                    "a periodic cubic spline needs at least 4, got {}",
                    ctrl.len()
                ),
            ));
        }
        if let Some(i) = ctrl
            .iter()
            .position(|c| !c.x.is_finite() || !c.y.is_finite())
        {
            return Err(Error::non_finite("control_points", i));
        }
        Ok(Self::padded(&ctrl))
    }

    /// The spline of at least 4 control points (checked by the caller).
    fn padded(ctrl: &[Vec2]) -> Self {
        let m = ctrl.len();
        let mut ext = Vec::with_capacity(m + 3);
        ext.push(ctrl[m - 1]);
        ext.extend_from_slice(ctrl);
        ext.push(ctrl[0]);
        ext.push(ctrl[1]);
        Self { ext }
    }

    /// Number of control points `M`.
    #[inline]
    pub fn len(&self) -> usize {
        self.ext.len() - 3
    }

    /// Always false: a spline has at least 4 control points.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The control points.
    #[inline]
    pub fn control_points(&self) -> &[Vec2] {
        &self.ext[1..self.ext.len() - 2]
    }

    /// Span index and local coordinate of parameter `x` (taken modulo 1).
    #[inline(always)]
    fn locate(&self, x: f64) -> (usize, f64) {
        let m = self.len();
        let xw = if (0.0..1.0).contains(&x) {
            x
        } else {
            x - fast_floor(x)
        };
        let s = xw * m as f64;
        let i = (s as usize).min(m - 1);
        (i, s - i as f64)
    }

    /// The four control points of span `i`: `c_{i−1}, c_i, c_{i+1}, c_{i+2}` (modulo M).
    #[inline(always)]
    fn span(&self, i: usize) -> &[Vec2; 4] {
        // `locate` keeps i < M, and `ext` holds M + 3 points
        match self.ext[i..].first_chunk::<4>() {
            Some(c) => c,
            None => unreachable_span(),
        }
    }

    #[inline(always)]
    fn blend(&self, i: usize, w: &[f64; 4]) -> Vec2 {
        let c = self.span(i);
        Vec2::new(
            c[0].x * w[0] + c[1].x * w[1] + c[2].x * w[2] + c[3].x * w[3],
            c[0].y * w[0] + c[1].y * w[1] + c[2].y * w[2] + c[3].y * w[3],
        )
    }

    /// Point `C(x)`.
    #[inline]
    pub fn point(&self, x: f64) -> Vec2 {
        let (i, u) = self.locate(x);
        self.blend(i, &basis(u))
    }

    /// First derivative `dC/dx`.
    #[inline]
    pub fn d1(&self, x: f64) -> Vec2 {
        let (i, u) = self.locate(x);
        self.blend(i, &basis_d1(u)) * self.len() as f64
    }

    /// Point and first derivative.
    #[inline]
    pub fn eval1(&self, x: f64) -> (Vec2, Vec2) {
        let (i, u) = self.locate(x);
        let m = self.len() as f64;
        (self.blend(i, &basis(u)), self.blend(i, &basis_d1(u)) * m)
    }

    /// Point, first and second derivative.
    #[inline]
    pub fn eval2(&self, x: f64) -> (Vec2, Vec2, Vec2) {
        let (i, u) = self.locate(x);
        let m = self.len() as f64;
        (
            self.blend(i, &basis(u)),
            self.blend(i, &basis_d1(u)) * m,
            self.blend(i, &basis_d2(u)) * (m * m),
        )
    }

    /// Calls `f(k, C(x_k), C'(x_k))` at the `per_span · M` parameters `x_k = k / (per_span M)`,
    /// in order: the basis weights of the `per_span` local coordinates are computed once and
    /// shared by every span (much cheaper than evaluating each point on its own).
    pub fn for_each_sample(&self, per_span: usize, mut f: impl FnMut(usize, Vec2, Vec2)) {
        let per = per_span.max(1);
        let m = self.len();
        let weights: Vec<([f64; 4], [f64; 4])> = (0..per)
            .map(|j| {
                let u = j as f64 / per as f64;
                (basis(u), basis_d1(u))
            })
            .collect();
        let scale = m as f64;
        for i in 0..m {
            for (j, (w, wd)) in weights.iter().enumerate() {
                f(i * per + j, self.blend(i, w), self.blend(i, wd) * scale);
            }
        }
    }

    /// [`PeriodicSpline::for_each_sample`] for the derivative alone: `f(k, C'(x_k))`.
    pub fn for_each_derivative(&self, per_span: usize, mut f: impl FnMut(usize, Vec2)) {
        let per = per_span.max(1);
        let m = self.len();
        let weights: Vec<[f64; 4]> = (0..per).map(|j| basis_d1(j as f64 / per as f64)).collect();
        let scale = m as f64;
        for i in 0..m {
            for (j, wd) in weights.iter().enumerate() {
                f(i * per + j, self.blend(i, wd) * scale);
            }
        }
    }

    /// First and second derivatives at the `per_span · M` parameters `(k + ½) / (per_span M)`
    /// (midpoints of an even grid), in order, with weights shared by every span.
    fn for_each_midpoint_d1_d2(&self, per_span: usize, mut f: impl FnMut(usize, Vec2, Vec2)) {
        let per = per_span.max(1);
        let m = self.len();
        let weights: Vec<([f64; 4], [f64; 4])> = (0..per)
            .map(|j| {
                let u = (j as f64 + 0.5) / per as f64;
                (basis_d1(u), basis_d2(u))
            })
            .collect();
        let (s1, s2) = (m as f64, (m * m) as f64);
        for i in 0..m {
            for (j, (w1, w2)) in weights.iter().enumerate() {
                f(i * per + j, self.blend(i, w1) * s1, self.blend(i, w2) * s2);
            }
        }
    }

    /// Whether the curve turns strictly counter-clockwise about `c`: `(C(x) − c) × C'(x) > 0`
    /// for every `x`, proved span by span (the product is a polynomial of degree 5 on a span;
    /// all its Bernstein coefficients above a rounding margin make it positive there).
    /// `false` when the proof fails, which does not mean the product has a zero.
    ///
    /// With its tangent turning once round, such a curve is a polar graph about `c` (every
    /// ray from `c` meets it once), hence simple.
    pub(crate) fn turns_about(&self, c: Vec2) -> bool {
        let cross = |a: Vec2, b: Vec2| a.x * b.y - a.y * b.x;
        (0..self.len()).all(|i| {
            // C − c = A0 + A1 u + A2 u² + A3 u³ and dC/du = A1 + 2 A2 u + 3 A3 u²
            let [a0, a1, a2, a3] = power_form(self.span(i));
            let a0 = a0 - c;
            // power coefficients of the cross product (those of u⁵ and A1 × A1 vanish)
            let q = [
                cross(a0, a1),
                2.0 * cross(a0, a2),
                3.0 * cross(a0, a3) + cross(a1, a2),
                2.0 * cross(a1, a3),
                cross(a2, a3),
            ];
            // to the Bernstein basis of degree 5: b_j = Σ_i C(j, i) / C(5, i) q_i
            let b = [
                q[0],
                q[0] + 0.2 * q[1],
                q[0] + 0.4 * q[1] + 0.1 * q[2],
                q[0] + 0.6 * q[1] + 0.3 * q[2] + 0.1 * q[3],
                q[0] + 0.8 * q[1] + 0.6 * q[2] + 0.4 * q[3] + 0.2 * q[4],
                q[0] + q[1] + q[2] + q[3] + q[4],
            ];
            // rounding margin: a bound on every product summed above
            let size = a0.norm() + a1.norm() + a2.norm() + a3.norm();
            let margin = 1e-12 * 6.0 * size * size;
            b.iter().all(|&v| v > margin)
        })
    }

    /// Arc length, by 5-point Gauss–Legendre quadrature on each span.
    pub fn length(&self) -> f64 {
        let m = self.len();
        let mut total = 0.0;
        for i in 0..m {
            for (n, w) in GAUSS5.0.iter().zip(GAUSS5.1.iter()) {
                let u = 0.5 * (n + 1.0);
                total += 0.5 * w * self.blend(i, &basis_d1(u)).norm();
            }
        }
        total
    }

    /// Signed enclosed area (positive for counter-clockwise curves), exact: the integrand
    /// `x y' − y x'` is a polynomial of degree 5 on each span, which 3-point Gauss–Legendre
    /// integrates exactly.
    pub fn signed_area(&self) -> f64 {
        const NODES: [f64; 3] = [-0.774_596_669_241_483_4, 0.0, 0.774_596_669_241_483_4];
        const WEIGHTS: [f64; 3] = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];
        let m = self.len();
        // Translate to the control-point centroid first: the area is translation-invariant and
        // this keeps the products well scaled for coordinates far from the origin.
        let centre = self
            .control_points()
            .iter()
            .fold(Vec2::zeros(), |a, c| a + c)
            / m as f64;
        let mut total = 0.0;
        for i in 0..m {
            for (n, w) in NODES.iter().zip(WEIGHTS.iter()) {
                let u = 0.5 * (n + 1.0);
                let p = self.blend(i, &basis(u)) - centre;
                let d = self.blend(i, &basis_d1(u));
                total += 0.5 * w * (p.x * d.y - p.y * d.x);
            }
        }
        0.5 * total
    }

    /// Centroid of the enclosed region (the area centroid, not the control points' mean),
    /// exact: `x² y'` and `y² x'` are polynomials of degree 8 on each span, which 5-point
    /// Gauss–Legendre integrates exactly (Green's theorem: `A c = ½ ∮ (x² dy, −y² dx)`).
    pub fn area_centroid(&self) -> Vec2 {
        let m = self.len();
        let centre = self
            .control_points()
            .iter()
            .fold(Vec2::zeros(), |a, c| a + c)
            / m as f64;
        let (mut area, mut mx, mut my) = (0.0, 0.0, 0.0);
        for i in 0..m {
            for (n, w) in GAUSS5.0.iter().zip(GAUSS5.1.iter()) {
                let u = 0.5 * (n + 1.0);
                let p = self.blend(i, &basis(u)) - centre;
                let d = self.blend(i, &basis_d1(u));
                area += 0.5 * w * (p.x * d.y - p.y * d.x);
                mx += 0.5 * w * p.x * p.x * d.y;
                my -= 0.5 * w * p.y * p.y * d.x;
            }
        }
        // `area` holds ∮ (x dy − y dx) = 2A, `mx` ∮ x² dy and `my` −∮ y² dx
        centre + Vec2::new(mx, my) / area
    }

    /// The spline with reversed direction: `C_rev(x) = C(-x)`.
    pub fn reversed(&self) -> Self {
        // With the index convention of `blend`, reversing the control sequence maps the point
        // near c_i at x = i/M to x = (M - i)/M, i.e. C_rev(x) = C(-x).
        let mut ctrl = self.control_points().to_vec();
        ctrl.reverse();
        ctrl.rotate_right(1);
        Self::padded(&ctrl)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (no test dependency on the library's own code).
    fn lcg(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (*state >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn turning_about_a_point_is_proved_only_where_it_holds() {
        // Random control polygons round the origin, from nearly round to wildly folded: when
        // `turns_about` says yes, dense sampling must find (C − c) × C' > 0 everywhere and a
        // polyline of the curve must not cross itself (brute force over all segment pairs).
        let cross = |a: Vec2, b: Vec2| a.x * b.y - a.y * b.x;
        let (mut yes, mut no) = (0, 0);
        let mut state = 7u64;
        for case in 0..400 {
            let m = 8 + (case % 5) * 6;
            let wild = 0.05 + 0.95 * lcg(&mut state);
            let ctrl: Vec<Vec2> = (0..m)
                .map(|k| {
                    let a = (k as f64 + 3.0 * wild * (lcg(&mut state) - 0.5)) / m as f64
                        * std::f64::consts::TAU;
                    let r = 1.0 + 1.8 * wild * (lcg(&mut state) - 0.5);
                    Vec2::new(r * a.cos(), r * a.sin())
                })
                .collect();
            let s = PeriodicSpline::new(ctrl).unwrap();
            let c = Vec2::new(0.6 * (lcg(&mut state) - 0.5), 0.6 * (lcg(&mut state) - 0.5));
            if !s.turns_about(c) {
                no += 1;
                continue;
            }
            yes += 1;
            let k = 64 * m;
            let pts: Vec<Vec2> = (0..k).map(|j| s.point(j as f64 / k as f64)).collect();
            for j in 0..k {
                let x = (j as f64 + 0.37) / k as f64;
                let (p, d) = s.eval1(x);
                assert!(cross(p - c, d) > 0.0, "case {case}: not turning at {x}");
            }
            for a in 0..k {
                for b in a + 2..k {
                    if a == 0 && b == k - 1 {
                        continue;
                    }
                    let (p, q) = (pts[a], pts[(a + 1) % k]);
                    let (r, t) = (pts[b], pts[(b + 1) % k]);
                    let side = |u: Vec2, v: Vec2, w: Vec2| cross(v - u, w - u);
                    let meet =
                        side(p, q, r) * side(p, q, t) < 0.0 && side(r, t, p) * side(r, t, q) < 0.0;
                    assert!(!meet, "case {case}: segments {a} and {b} cross");
                }
            }
        }
        // both answers occur, and most gently perturbed polygons are proved
        assert!(yes > 100 && no > 50, "proved {yes}, not proved {no}");
    }

    #[test]
    fn a_circle_turns_about_its_centre_and_not_about_a_point_outside() {
        let m = 24;
        let ctrl: Vec<Vec2> = (0..m)
            .map(|k| {
                let a = k as f64 / m as f64 * std::f64::consts::TAU;
                Vec2::new(3.0 + a.cos(), -2.0 + a.sin())
            })
            .collect();
        let s = PeriodicSpline::new(ctrl).unwrap();
        assert!(s.turns_about(Vec2::new(3.0, -2.0)));
        assert!(s.turns_about(Vec2::new(3.5, -2.3)));
        assert!(!s.turns_about(Vec2::new(5.0, -2.0)));
        assert!(!s.reversed().turns_about(Vec2::new(3.0, -2.0)));
    }

    #[test]
    fn parameter_correction_reduces_the_geometric_error() {
        // an ellipse with a bump; distance of the fitted curve to the true curve by dense
        // nearest-point search on the truth
        let truth = |t: f64| {
            let a = t * std::f64::consts::TAU;
            Vec2::new(
                2.0 * a.cos() + 0.3 * (3.0 * a).cos(),
                a.sin() + 0.1 * (2.0 * a).sin(),
            )
        };
        let pts: Vec<Vec2> = (0..300).map(|j| truth((j as f64 + 0.3) / 300.0)).collect();
        let dense: Vec<Vec2> = (0..20000).map(|j| truth(j as f64 / 20000.0)).collect();
        let err = |corr: usize| {
            let fit = fit_periodic(
                &pts,
                &FitOptions {
                    control_points: Some(30),
                    parameter_correction: corr,
                    adaptive_knots: false,
                    ..Default::default()
                },
            )
            .unwrap();
            (0..1000)
                .map(|k| {
                    let p = fit.spline.point(k as f64 / 1000.0);
                    dense
                        .iter()
                        .map(|q| (q - p).norm())
                        .fold(f64::INFINITY, f64::min)
                })
                .fold(0.0f64, f64::max)
        };
        let (e0, e3) = (err(0), err(3));
        assert!(e3 < 0.5 * e0, "{e0} -> {e3}");
        assert!(e3 < 5e-3, "{e3}");
    }

    #[test]
    fn area_centroid_matches_the_polygon_formula() {
        // an egg shifted away from the origin, against the shoelace centroid of a dense
        // sampling of the same spline
        let ctrl: Vec<Vec2> = (0..24)
            .map(|k| {
                let t = k as f64 / 24.0 * std::f64::consts::TAU;
                Vec2::new(
                    5.0 + 2.0 * t.cos() + 0.6 * (2.0 * t).cos(),
                    -3.0 + 1.2 * t.sin(),
                )
            })
            .collect();
        let s = PeriodicSpline::new(ctrl).unwrap();
        let n = 20_000;
        let p: Vec<Vec2> = (0..n).map(|k| s.point(k as f64 / n as f64)).collect();
        let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
        for i in 0..n {
            let (q, r) = (p[i], p[(i + 1) % n]);
            let c = q.x * r.y - r.x * q.y;
            a += c;
            cx += (q.x + r.x) * c;
            cy += (q.y + r.y) * c;
        }
        let want = Vec2::new(cx / (3.0 * a), cy / (3.0 * a));
        let got = s.area_centroid();
        assert!((got - want).norm() < 1e-7, "{got} vs {want}");
        // the control points' mean is elsewhere: the test can tell them apart
        let mean = s.control_points().iter().fold(Vec2::zeros(), |a, c| a + c) / 24.0;
        assert!((mean - want).norm() > 1e-3);
    }

    #[test]
    fn area_and_length_of_a_near_circle() {
        let n = 400;
        let pts: Vec<Vec2> = (0..n)
            .map(|j| {
                let a = j as f64 / n as f64 * std::f64::consts::TAU;
                Vec2::new(3.0 + a.cos(), -1.0 + a.sin())
            })
            .collect();
        let fit = fit_periodic(&pts, &FitOptions::default()).unwrap();
        let s = &fit.spline;
        assert!((s.signed_area() - std::f64::consts::PI).abs() < 1e-8);
        assert!((s.length() - std::f64::consts::TAU).abs() < 1e-8);
        let r = s.reversed();
        assert!((r.signed_area() + std::f64::consts::PI).abs() < 1e-8);
        for k in 0..10 {
            let x = k as f64 / 10.0 + 0.013;
            assert!((r.point(x) - s.point(-x)).norm() < 1e-12);
        }
    }
}
