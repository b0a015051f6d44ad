//! The object's contour: a counter-clockwise periodic cubic B-spline.
//!
//! Parameter `x ∈ [0, 1)` is periodic and close to normalised chord length. The normal is
//! the *inward* unit normal (the left normal of the tangent on a counter-clockwise curve),
//! as the design note fixes.
//!
//! This file holds the type, its construction from control points, its simplicity check and
//! its geometry; `fit_ladder` fits it to a polygon, `offset` offsets it by a finger radius.

mod densify;
mod fit_ladder;
mod offset;

use crate::error::{Error, Result};
use crate::geometry::polygon::close_segment_pairs;
use crate::geometry::Vec2;
use crate::spline::PeriodicSpline;

pub use fit_ladder::{DENSE_SAMPLES, MIN_POINTS, RELATIVE_RESOLUTION, SMOOTHING_LADDER};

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

    /// Rejects splines that cross themselves or have cusps, on a normalised copy.
    fn check_simple(&self, local: &PeriodicSpline) -> Result<()> {
        if local.signed_area() <= 0.0 {
            return Err(Error::SplineSelfIntersecting {
                detail: "the fitted curve is not counter-clockwise".into(),
            });
        }
        // a polyline of at least 4 points a span and 128 in all, for the crossing test
        let m = local.len();
        let per_span = 128usize.div_ceil(m).max(4);
        let n = per_span * m;
        // A curve that turns about its control points' mean is a polar graph about it once
        // its tangent turns once round (checked below): simple, without the crossing test.
        let m_f = m as f64;
        let mean = local
            .control_points()
            .iter()
            .fold(Vec2::zeros(), |a, c| a + c)
            / m_f;
        let polar = local.turns_about(mean);
        let mut pts = Vec::with_capacity(if polar { 0 } else { n });
        let mut speed_sum = 0.0;
        if polar {
            local.for_each_sample(per_span, |_, _, d| speed_sum += d.norm());
        } else {
            local.for_each_sample(per_span, |_, p, d| {
                pts.push(p);
                speed_sum += d.norm();
            });
        }
        let mean_speed = speed_sum / n as f64;
        // A cusp, or a loop too small for the polyline below to see: the speed nearly
        // vanishes, or the tangent turns by more than 90° within a sixteenth of a span
        // (a corner far sharper than the data can hold; seen where adaptive knots crowd a
        // polyhedron's corner). Checked on a finer grid than the crossing test.
        let fine = 16 * m;
        let mut first: Option<Vec2> = None;
        let mut prev: Option<Vec2> = None;
        let mut cusp: Option<usize> = None;
        // The tangent of a simple counter-clockwise curve turns once round: count its net
        // crossings of the +x direction (consecutive samples are less than 90° apart, or
        // it is a cusp). A small loop, too small for the crossing test below, turns it once
        // more.
        let mut winding = 0i64;
        let mut step = |a: Vec2, d: Vec2| {
            if (a.y < 0.0) != (d.y < 0.0) {
                let x = a.x + (d.x - a.x) * (-a.y) / (d.y - a.y);
                if x > 0.0 {
                    winding += if d.y >= 0.0 { 1 } else { -1 };
                }
            }
        };
        // squared speeds compared: no square root per sample
        let slow = (1e-3 * mean_speed).powi(2);
        local.for_each_derivative(16, |k, d| {
            if cusp.is_some() {
                return;
            }
            let turned = prev.is_some_and(|q| q.dot(&d) <= 0.0);
            if d.norm_squared() < slow || turned {
                cusp = Some(k);
            }
            if let Some(a) = prev {
                step(a, d);
            }
            first.get_or_insert(d);
            prev = Some(d);
        });
        // and across the closing sample
        if let (None, Some(a), Some(d)) = (cusp, prev, first) {
            if a.dot(&d) <= 0.0 {
                cusp = Some(0);
            } else {
                step(a, d);
            }
        }
        if cusp.is_none() && winding != 1 {
            return Err(Error::SplineSelfIntersecting {
                detail: format!("the tangent turns {winding} times round: a small loop"),
            });
        }
        if let Some(k) = cusp {
            let u = k as f64 / fine as f64;
            return Err(Error::SplineSelfIntersecting {
                detail: format!("cusp near parameter {u:.4}"),
            });
        }
        if polar {
            return Ok(());
        }
        // The polyline's segment k stands for the curve piece between its end samples, which
        // lies within |C''| h² / 8 of it (h = 1 / n): with C'' linear on a span, that is
        // the larger second difference of the span's control points over 8 per_span².
        let ctrl = local.control_points();
        let mut margin: Vec<f64> = Vec::with_capacity(n);
        for i in 0..m {
            // control points i − 1 .. i + 2 of span i (no division on this path)
            let c = |k: usize| {
                let j = i + m + k - 1;
                ctrl[if j >= 2 * m {
                    j - 2 * m
                } else if j >= m {
                    j - m
                } else {
                    j
                }]
            };
            let (a, b) = (c(0) - c(1) * 2.0 + c(2), c(1) - c(2) * 2.0 + c(3));
            let dd = a.norm().max(b.norm()) / (8 * per_span * per_span) as f64;
            margin.extend(std::iter::repeat_n(dd * 1.01, per_span));
        }
        let crossing = |i: usize, j: usize| {
            Err(Error::SplineSelfIntersecting {
                detail: format!(
                    "near parameters {:.4} and {:.4}",
                    i as f64 / n as f64,
                    j as f64 / n as f64
                ),
            })
        };
        let close = match close_segment_pairs(&pts, &margin) {
            Err((i, j)) => return crossing(i, j),
            Ok(close) => close,
        };
        // where two pieces come closer than the polyline can tell, look eight times finer
        const SUB: usize = 8;
        for (i, j) in close {
            let piece = |k: usize| -> Vec<Vec2> {
                (0..=SUB)
                    .map(|s| local.point((k as f64 + s as f64 / SUB as f64) / n as f64))
                    .collect()
            };
            let (p, q) = (piece(i), piece(j));
            let meet = p.windows(2).any(|u| {
                q.windows(2)
                    .any(|v| crate::geometry::polygon::segments_meet(u[0], u[1], v[0], v[1]))
            });
            if meet {
                return crossing(i, j);
            }
        }
        Ok(())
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
