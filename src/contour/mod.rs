//! The object's contour: a counter-clockwise periodic cubic B-spline.
//!
//! Parameter `x ∈ [0, 1)` is periodic and close to normalised chord length. The normal is
//! the *inward* unit normal (the left normal of the tangent on a counter-clockwise curve),
//! as the design note fixes.
//!
//! This file holds the type, its construction from control points and its geometry;
//! `simplicity` checks that it is simple, `fit_ladder` fits it to a polygon, `offset` offsets
//! it by a finger radius.

mod densify;
mod fit_ladder;
mod offset;
mod simplicity;

use crate::error::{Error, Result};
use crate::geometry::Vec2;
use crate::spline::PeriodicSpline;

pub use fit_ladder::{DENSE_SAMPLES, MIN_POINTS, RELATIVE_RESOLUTION, SMOOTHING_LADDER};

/// Most points [`Contour::try_sample`] gives (a bound on the work and memory one call asks
/// for).
pub const MAX_SAMPLES: usize = 10_000_000;

/// A closed, counter-clockwise, simple contour represented by a periodic cubic B-spline.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "ContourParts", into = "ContourParts")
)]
pub struct Contour {
    spline: PeriodicSpline,
    length: f64,
    area: f64,
    rms: f64,
    smoothing: f64,
    centroid: Vec2,
}

/// What a saved contour holds (its `serde` layout): the control points, counter-clockwise,
/// and the fit's RMS distance and smoothing; read back through [`Contour::from_parts`].
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct ContourParts {
    control_points: Vec<[f64; 2]>,
    fit_rms: f64,
    smoothing: f64,
}

#[cfg(feature = "serde")]
impl From<Contour> for ContourParts {
    fn from(c: Contour) -> Self {
        Self {
            control_points: c.control_points().iter().map(|p| [p.x, p.y]).collect(),
            fit_rms: c.rms,
            smoothing: c.smoothing,
        }
    }
}

#[cfg(feature = "serde")]
impl TryFrom<ContourParts> for Contour {
    type Error = Error;
    fn try_from(p: ContourParts) -> Result<Self> {
        Contour::from_parts(&p.control_points, p.fit_rms, p.smoothing)
    }
}

/// Centre (bounding-box middle) and size (half the bounding-box diagonal) of points.
fn frame(points: &[Vec2]) -> (Vec2, f64) {
    let mut lo = points[0];
    let mut hi = points[0];
    for p in points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    ((lo + hi) * 0.5, 0.5 * (hi - lo).norm())
}

impl Contour {
    /// A contour from the control points of a uniform periodic cubic B-spline (see
    /// [`PeriodicSpline`] for the convention). A clockwise spline is reversed.
    ///
    /// # Errors
    /// [`Error::Parameter`] with fewer than 8 control points, [`Error::NonFinite`],
    /// [`Error::ZeroArea`], [`Error::SplineSelfIntersecting`].
    pub fn from_control_points(ctrl: &[[f64; 2]]) -> Result<Self> {
        if ctrl.len() < MIN_POINTS {
            return Err(Error::param(
                "control_points",
                format!(
                    "need at least {MIN_POINTS} control points, got {}",
                    ctrl.len()
                ),
            ));
        }
        let pts: Vec<Vec2> = ctrl.iter().map(|p| Vec2::new(p[0], p[1])).collect();
        if let Some(i) = pts
            .iter()
            .position(|p| !p.x.is_finite() || !p.y.is_finite())
        {
            return Err(Error::non_finite("control_points", i));
        }
        let (centre, size) = frame(&pts);
        if size <= 0.0 || !size.is_finite() {
            return Err(Error::ZeroArea);
        }
        let local = PeriodicSpline::new(pts.iter().map(|p| (p - centre) / size).collect())?;
        let a = local.signed_area();
        if a.abs() < 1e-12 || !a.is_finite() {
            return Err(Error::ZeroArea);
        }
        let (spline, local) = if a < 0.0 {
            (PeriodicSpline::new(pts)?.reversed(), local.reversed())
        } else {
            (PeriodicSpline::new(pts)?, local)
        };
        let c = Self::build(spline, 0.0, 0.0)?;
        c.check_simple(&local)?;
        Ok(c)
    }

    /// A contour from what a saved one holds: its control points ([`Contour::control_points`],
    /// counter-clockwise) and its fit's [`Contour::fit_rms`] and [`Contour::smoothing`].
    /// Validated as [`Contour::from_control_points`]; equal to the saved contour.
    ///
    /// # Errors
    /// As [`Contour::from_control_points`], and [`Error::Parameter`] for a negative or
    /// non-finite `fit_rms` or `smoothing`.
    #[cfg_attr(not(any(feature = "python", feature = "serde")), allow(dead_code))] // restores saved objects
    pub(crate) fn from_parts(ctrl: &[[f64; 2]], fit_rms: f64, smoothing: f64) -> Result<Self> {
        for (name, v) in [("fit_rms", fit_rms), ("smoothing", smoothing)] {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(Error::param(
                    name,
                    format!("must be finite and >= 0, got {v}"),
                ));
            }
        }
        let mut c = Self::from_control_points(ctrl)?;
        c.rms = fit_rms;
        c.smoothing = smoothing;
        Ok(c)
    }

    fn build(spline: PeriodicSpline, rms: f64, smoothing: f64) -> Result<Self> {
        let m = spline.len();
        let centroid = spline
            .control_points()
            .iter()
            .fold(Vec2::zeros(), |a, c| a + c)
            / m as f64;
        let length = spline.length();
        let area = spline.signed_area();
        if !(length.is_finite() && area.is_finite()) {
            return Err(Error::numerical("contour", "length or area is not finite"));
        }
        Ok(Self {
            spline,
            length,
            area,
            rms,
            smoothing,
            centroid,
        })
    }

    /// The contour mapped by `q = (p − centre) / scale` (planning works in this frame).
    pub(crate) fn similar(&self, centre: Vec2, scale: f64) -> Result<Contour> {
        if !(scale > 0.0 && scale.is_finite()) {
            return Err(Error::ZeroArea);
        }
        let ctrl = self
            .spline
            .control_points()
            .iter()
            .map(|c| (c - centre) / scale)
            .collect();
        Self::build(
            PeriodicSpline::new(ctrl)?,
            self.rms / scale,
            self.smoothing / scale,
        )
    }

    /// The underlying spline.
    pub fn spline(&self) -> &PeriodicSpline {
        &self.spline
    }

    /// Control points of the spline.
    pub fn control_points(&self) -> &[Vec2] {
        self.spline.control_points()
    }

    /// Number of control points.
    pub fn num_control_points(&self) -> usize {
        self.spline.len()
    }

    /// Perimeter.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Enclosed area (positive).
    pub fn area(&self) -> f64 {
        self.area
    }

    /// RMS distance of the fitted points to the curve (0 for a contour built from control
    /// points).
    pub fn fit_rms(&self) -> f64 {
        self.rms
    }

    /// The smoothing the fit was run with (its target RMS distance, in the points' units):
    /// what was asked for, or more where the fit had to be smoothed to stay simple (see
    /// [`Contour::from_points`]); 0 for a plain least-squares fit or control points.
    /// [`Contour::fit_rms`] is what the fit achieved: larger than the target where even the
    /// unsmoothed fit is that far from the points.
    pub fn smoothing(&self) -> f64 {
        self.smoothing
    }

    /// Characteristic size: the radius of the circle of equal area. Tolerances are relative
    /// to it.
    pub fn size(&self) -> f64 {
        (self.area / std::f64::consts::PI).sqrt()
    }

    /// Mean of the control points (a point inside or near the object).
    pub fn centroid(&self) -> Vec2 {
        self.centroid
    }

    /// Centroid of the enclosed area (the object's centre of mass for a uniform lamina).
    pub fn area_centroid(&self) -> Vec2 {
        self.spline.area_centroid()
    }

    /// Point at parameter `x` (taken modulo 1).
    #[inline]
    pub fn point(&self, x: f64) -> Vec2 {
        self.spline.point(x)
    }

    /// Derivative `dC/dx` at `x`.
    #[inline]
    pub fn derivative(&self, x: f64) -> Vec2 {
        self.spline.d1(x)
    }

    /// Unit tangent at `x` (direction of increasing `x`, counter-clockwise).
    #[inline]
    pub fn tangent(&self, x: f64) -> Vec2 {
        self.spline.d1(x).normalize()
    }

    /// Unit inward normal at `x` (the left normal of the tangent).
    #[inline]
    pub fn normal(&self, x: f64) -> Vec2 {
        let t = self.tangent(x);
        Vec2::new(-t.y, t.x)
    }

    /// Signed curvature at `x`: positive where the contour is convex.
    #[inline]
    pub fn curvature(&self, x: f64) -> f64 {
        let (_, d1, d2) = self.spline.eval2(x);
        (d1.x * d2.y - d1.y * d2.x) / d1.norm().powi(3)
    }

    /// `n` points at equally spaced parameters `k / n`.
    pub fn sample(&self, n: usize) -> Vec<Vec2> {
        (0..n).map(|k| self.point(k as f64 / n as f64)).collect()
    }

    /// [`Contour::sample`] for a count given from outside (any integer type): `n` must be
    /// in `1..=`[`MAX_SAMPLES`].
    ///
    /// # Errors
    /// [`Error::Parameter`] for `n` outside `1..=`[`MAX_SAMPLES`].
    pub fn try_sample<N>(&self, n: N) -> Result<Vec<Vec2>>
    where
        N: TryInto<usize> + Copy + std::fmt::Display,
    {
        match n.try_into() {
            Ok(k) if (1..=MAX_SAMPLES).contains(&k) => Ok(self.sample(k)),
            _ => Err(Error::param(
                "n",
                format!("must be between 1 and {MAX_SAMPLES}, got {n}"),
            )),
        }
    }

    /// Parameter of the point of the contour nearest to `p`, searched among `samples`
    /// equally spaced parameters and refined by Newton's method.
    pub fn closest_param(&self, p: Vec2, samples: usize) -> f64 {
        let n = samples.max(8);
        let mut best = (f64::INFINITY, 0.0);
        for k in 0..n {
            let x = k as f64 / n as f64;
            let d = (self.point(x) - p).norm_squared();
            if d < best.0 {
                best = (d, x);
            }
        }
        let mut x = best.1;
        let span = 1.0 / n as f64;
        let (lo, hi) = (x - span, x + span);
        for _ in 0..30 {
            let (c, d1, d2) = self.spline.eval2(x);
            let r = c - p;
            let f = r.dot(&d1);
            let fp = d1.norm_squared() + r.dot(&d2);
            let step = if fp > 0.0 { f / fp } else { 0.0 };
            let nx = (x - step).clamp(lo, hi);
            if (nx - x).abs() < 1e-15 {
                x = nx;
                break;
            }
            x = nx;
        }
        x - x.floor()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::polygon::{find_self_intersection, signed_area};
    use crate::spline::FitOptions;

    fn ellipse(n: usize, a: f64, b: f64) -> Vec<[f64; 2]> {
        (0..n)
            .map(|k| {
                let t = k as f64 / n as f64 * std::f64::consts::TAU;
                [a * t.cos(), b * t.sin()]
            })
            .collect()
    }

    #[test]
    fn orientation_and_normals() {
        let mut pts = ellipse(100, 2.0, 1.0);
        pts.reverse();
        let c = Contour::from_points(&pts, &FitOptions::default()).unwrap();
        assert!(c.area() > 0.0);
        // inward normal points toward the centre on an ellipse
        for k in 0..10 {
            let x = k as f64 / 10.0;
            assert!(c.normal(x).dot(&(-c.point(x))) > 0.0);
            assert!(c.curvature(x) > 0.0);
        }
    }

    #[test]
    fn try_sample_caps_the_count() {
        let c = Contour::from_points(&ellipse(100, 2.0, 1.0), &FitOptions::default()).unwrap();
        assert_eq!(c.try_sample(8usize).unwrap(), c.sample(8));
        for e in [
            c.try_sample(0usize).unwrap_err(),
            c.try_sample(-1i64).unwrap_err(),
            c.try_sample(MAX_SAMPLES + 1).unwrap_err(),
        ] {
            assert!(matches!(e, Error::Parameter { ref name, .. } if name == "n"));
        }
        let msg = c.try_sample(-1i64).unwrap_err().to_string();
        assert!(
            msg.ends_with("n: must be between 1 and 10000000, got -1"),
            "{msg}"
        );
    }

    #[test]
    fn rejects_bad_input() {
        assert!(matches!(
            Contour::from_points(&ellipse(2, 1.0, 1.0), &FitOptions::default()),
            Err(Error::TooFewPoints { found: 2, .. })
        ));
        let mut p = ellipse(20, 1.0, 1.0);
        p[3][1] = f64::NAN;
        assert!(matches!(
            Contour::from_points(&p, &FitOptions::default()),
            Err(Error::NonFinite { index: 3, .. })
        ));
        let line: Vec<[f64; 2]> = (0..20).map(|k| [k as f64, 2.0 * k as f64]).collect();
        assert_eq!(
            Contour::from_points(&line, &FitOptions::default()),
            Err(Error::ZeroArea)
        );
        // pentagram with edge midpoints (10 distinct points)
        let mut star: Vec<[f64; 2]> = Vec::new();
        for k in 0..5 {
            let a = (2 * k) as f64 * std::f64::consts::TAU / 5.0;
            let b = (2 * k + 2) as f64 * std::f64::consts::TAU / 5.0;
            star.push([a.cos(), a.sin()]);
            star.push([0.5 * (a.cos() + b.cos()), 0.5 * (a.sin() + b.sin())]);
        }
        assert!(matches!(
            Contour::from_points(&star, &FitOptions::default()),
            Err(Error::SelfIntersecting { .. })
        ));
    }

    /// A 12-gon with two spikes (rounded to 4 digits): a least-squares spline through its
    /// vertices loops at the spikes, whatever the knots or the number of control points.
    const SPIKY: [[f64; 2]; 12] = [
        [-0.1889, 0.7330],
        [-0.7864, 2.0101],
        [-0.3411, 0.8675],
        [-0.5324, 0.6527],
        [-1.7014, 1.1687],
        [-0.7063, 0.2523],
        [-0.7837, 0.1936],
        [-0.8466, -0.3917],
        [-0.3432, -0.9151],
        [0.3919, -0.6010],
        [0.5758, -0.6703],
        [0.8173, -0.0958],
    ];

    #[test]
    fn a_ragged_polygon_climbs_the_smoothing_ladder_to_a_simple_contour() {
        let c = Contour::from_points(&SPIKY, &FitOptions::default()).unwrap();
        // smoothing was needed, and is one of the ladder's steps
        let size = {
            let pts: Vec<Vec2> = SPIKY.iter().map(|p| Vec2::new(p[0], p[1])).collect();
            (signed_area(&pts).abs() / std::f64::consts::PI).sqrt()
        };
        assert!(c.smoothing() > 0.0);
        let step = c.smoothing() / (RELATIVE_RESOLUTION * size);
        assert!(
            SMOOTHING_LADDER.iter().any(|s| (s - step).abs() < 1e-9),
            "{step}"
        );
        // a simple curve: no two chords of a dense sampling cross, and it stays near the
        // polygon (RMS distance to its densified points within 0.5 % of its size)
        let n = 4000;
        let pts: Vec<Vec2> = (0..n).map(|k| c.point(k as f64 / n as f64)).collect();
        assert!(find_self_intersection(&pts).is_none());
        assert!(c.fit_rms() < 5e-3 * size, "{} vs {size}", c.fit_rms());
        // the plain fits of the polygon all loop: the ladder is what made it simple
        for opts in [
            FitOptions::default(),
            FitOptions {
                adaptive_knots: false,
                ..Default::default()
            },
        ] {
            let plain =
                crate::spline::fit_periodic(&SPIKY.map(|p| Vec2::new(p[0], p[1])), &opts).unwrap();
            let q: Vec<Vec2> = (0..n)
                .map(|k| plain.spline.point(k as f64 / n as f64))
                .collect();
            let cusp = (0..n).any(|k| {
                let (a, b) = (q[(k + 1) % n] - q[k], q[(k + 2) % n] - q[(k + 1) % n]);
                a.dot(&b) <= 0.0
            });
            assert!(find_self_intersection(&q).is_some() || cusp);
        }
    }

    #[test]
    fn a_needle_is_an_error_that_names_the_bound_and_the_way_out() {
        // a spike far thinner than any smoothing the ladder allows
        let mut pts: Vec<[f64; 2]> = (0..40)
            .map(|k| {
                let t = k as f64 / 40.0 * std::f64::consts::TAU;
                [t.cos(), t.sin()]
            })
            .collect();
        pts.splice(1..1, [[0.997, 0.0780], [3.0, 0.0785], [0.997, 0.0790]]);
        let e = Contour::from_points(&pts, &FitOptions::default()).unwrap_err();
        let msg = e.to_string();
        assert!(matches!(e, Error::SplineSelfIntersecting { .. }), "{msg}");
        assert!(msg.contains("still with smoothing up to"), "{msg}");
        assert!(msg.contains("pass a larger smoothing"), "{msg}");
    }

    #[test]
    fn offset_of_a_circle_is_a_circle() {
        let c = Contour::from_points(&ellipse(200, 1.0, 1.0), &FitOptions::default()).unwrap();
        let o = c.offset_outward(0.25).unwrap();
        for k in 0..50 {
            let p = o.point(k as f64 / 50.0);
            assert!((p.norm() - 1.25).abs() < 1e-6, "{}", p.norm());
        }
    }

    #[test]
    fn offset_bridges_a_narrow_notch() {
        // a square-ish blob with a narrow slot cut into it
        let mut pts = Vec::new();
        let w = 0.05;
        for k in 0..40 {
            pts.push([-1.0 + 2.0 * k as f64 / 40.0, -1.0]);
        }
        for k in 0..40 {
            pts.push([1.0, -1.0 + 2.0 * k as f64 / 40.0]);
        }
        // top edge from right to left with a slot at x in [-w, w] going down to y = 0
        for k in 0..20 {
            pts.push([1.0 - (1.0 - w) * k as f64 / 20.0, 1.0]);
        }
        for k in 0..20 {
            pts.push([w, 1.0 - k as f64 / 20.0]);
        }
        for k in 0..20 {
            pts.push([-w, k as f64 / 20.0]);
        }
        for k in 0..20 {
            pts.push([-w - (1.0 - w) * k as f64 / 20.0, 1.0]);
        }
        for k in 0..40 {
            pts.push([-1.0, 1.0 - 2.0 * k as f64 / 40.0]);
        }
        let c = Contour::from_points(
            &pts,
            &FitOptions {
                control_points: Some(100),
                ..Default::default()
            },
        )
        .unwrap();
        let o = c.offset_outward(0.2).unwrap();
        // the slot is bridged: the offset contour near x = 0 stays above y = 1
        let top = (0..400)
            .map(|k| o.point(k as f64 / 400.0))
            .filter(|p| p.x.abs() < 0.02 && p.y > 0.0)
            .map(|p| p.y)
            .fold(f64::INFINITY, f64::min);
        assert!(top > 1.1, "offset dips into the slot: {top}");
    }
}
