//! The simplicity check of a contour: no crossing, no cusp, no small loop, on a normalised
//! copy of its spline.

use super::Contour;
use crate::error::{Error, Result};
use crate::geometry::polygon::close_segment_pairs;
use crate::geometry::Vec2;
use crate::spline::PeriodicSpline;

impl Contour {
    /// Rejects splines that cross themselves or have cusps, on a normalised copy.
    pub(super) fn check_simple(&self, local: &PeriodicSpline) -> Result<()> {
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
}
