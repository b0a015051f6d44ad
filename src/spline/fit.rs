//! The least-squares fit of a periodic spline to a closed polyline: chord-length parameters,
//! the normal equations (with a second-difference penalty), parameter correction and the
//! adaptive knot refit.

use super::band::CyclicBand;
use super::basis::basis;
use super::knots::{knot_density_map, remap};
use super::{PeriodicSpline, PowerSpans};
use crate::error::{Error, Result};
use crate::geometry::{fast_floor, Vec2};

/// How to fit a periodic spline to points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitOptions {
    /// Number of control points `M`; `None` picks one from the number of points.
    pub control_points: Option<usize>,
    /// Target RMS distance between the points and the curve, in the points' units
    /// (the noise level). `None` is a plain least-squares fit. When set, a roughness penalty
    /// on the control polygon's second differences is increased until the RMS residual
    /// reaches this value.
    pub smoothing: Option<f64>,
    /// Rounds of parameter correction (points re-projected onto the curve, then refit);
    /// default 1: after the knot adaptation (which already fits to projected parameters) a
    /// second round changes the fit far less than the first.
    /// At most [`MAX_PARAMETER_CORRECTIONS`] rounds are run: a larger value is capped (the
    /// correction has converged long before; the cap bounds the work).
    pub parameter_correction: usize,
    /// Place knots more densely where the curve bends faster: after a first fit, the
    /// parameter is remapped so that each knot span carries a similar share of the
    /// approximation error (density ∝ |C''''|^{2/9}, the L2-optimal exponent for cubics,
    /// with C'''' estimated from the fit's curvature), then the fit is repeated. The parameter stays a smooth monotone function
    /// of chord length (exactly chord length when this is off).
    pub adaptive_knots: bool,
    /// Weight of a second-difference penalty on the control polygon, relative to the data
    /// term: it keeps knot spans that hold few or no points from oscillating, at the price
    /// of a bias of about this relative size where the curve bends. The default, 1e-8, is
    /// below any fit's precision, yet bounds how much a span that holds no point (adaptive
    /// knots crowd a sharp corner) amplifies rounding: a turned or mirrored outline gets the
    /// same fit to about 1e-9. `Contour::from_points` retries with 1e-6 when a fit of
    /// sparsely sampled points loops on itself.
    pub regularization: f64,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self {
            control_points: None,
            smoothing: None,
            parameter_correction: 1,
            adaptive_knots: true,
            regularization: 1e-8,
        }
    }
}

/// Cap on [`FitOptions::parameter_correction`].
pub const MAX_PARAMETER_CORRECTIONS: usize = 20;

/// Default number of control points for `n` distinct points: about one per three points
/// (each knot span then holds several points, which keeps the least-squares problem well
/// posed and averages noise), at least 8 and at most 1024.
pub fn default_control_points(n: usize) -> usize {
    (n / 3).clamp(8, 1024)
}

/// Result of a fit: the spline, the parameters of the points on it, and the RMS residual.
#[derive(Debug, Clone)]
pub struct Fit {
    /// The fitted spline.
    pub spline: PeriodicSpline,
    /// Parameter of each input point on the spline (after correction), in `[0, 1)`.
    pub params: Vec<f64>,
    /// Root mean square distance between the points and their parameter images.
    pub rms: f64,
}

/// Chord-length parameters of a closed polygon (the closing segment included), in `[0, 1)`.
pub fn chord_length_params(points: &[Vec2]) -> Vec<f64> {
    let n = points.len();
    let mut t = Vec::with_capacity(n);
    let mut acc = 0.0;
    for j in 0..n {
        t.push(acc);
        acc += (points[if j + 1 == n { 0 } else { j + 1 }] - points[j]).norm();
    }
    if acc > 0.0 {
        for v in &mut t {
            *v /= acc;
        }
    }
    t
}

fn assemble(
    points: &[Vec2],
    params: &[f64],
    m: usize,
    penalty: f64,
) -> (CyclicBand, Vec<[f64; 2]>) {
    let mut a = CyclicBand::zeros(m);
    let mut rhs = vec![[0.0; 2]; m];
    let mf = m as f64;
    // Consecutive points mostly fall in the same knot span: their products are summed in a
    // local 4×4 block (upper triangle) and added to the band once per run of points.
    let mut span = usize::MAX;
    let mut block = [[0.0f64; 4]; 4];
    let mut b = [[0.0f64; 2]; 4];
    let flush = |span: usize,
                 block: &[[f64; 4]; 4],
                 b: &[[f64; 2]; 4],
                 a: &mut CyclicBand,
                 rhs: &mut [[f64; 2]]| {
        if span == usize::MAX {
            return;
        }
        // rows span-1 .. span+2 modulo m
        let mut row = if span == 0 { m - 1 } else { span - 1 };
        for r in 0..4 {
            if r > 0 {
                row = if row + 1 == m { 0 } else { row + 1 };
            }
            rhs[row][0] += b[r][0];
            rhs[row][1] += b[r][1];
            // A[row][row + d] is stored at upper[row][d]: consecutive indices modulo m
            let up = &mut a.upper[row];
            for d in 0..(4 - r) {
                up[d] += block[r][r + d];
            }
        }
    };
    for (p, &t) in points.iter().zip(params) {
        let tw = if (0.0..1.0).contains(&t) {
            t
        } else {
            t - fast_floor(t)
        };
        let s = tw * mf;
        let i = ((s as i64).max(0) as usize).min(m - 1);
        if i != span {
            flush(span, &block, &b, &mut a, &mut rhs);
            span = i;
            block = [[0.0; 4]; 4];
            b = [[0.0; 2]; 4];
        }
        let w = basis(s - i as f64);
        for r in 0..4 {
            b[r][0] += w[r] * p.x;
            b[r][1] += w[r] * p.y;
            for c in r..4 {
                block[r][c] += w[r] * w[c];
            }
        }
    }
    flush(span, &block, &b, &mut a, &mut rhs);
    if penalty > 0.0 {
        // D^T D for periodic second differences: 6 on the diagonal, -4 and 1 off it.
        for row in a.upper.iter_mut() {
            row[0] += 6.0 * penalty;
            row[1] += -4.0 * penalty;
            row[2] += penalty;
        }
    }
    (a, rhs)
}

fn solve_ctrl(points: &[Vec2], params: &[f64], m: usize, penalty: f64) -> Result<Vec<Vec2>> {
    let (a, mut rhs) = assemble(points, params, m, penalty);
    a.solve(&mut rhs)?;
    Ok(rhs.into_iter().map(|r| Vec2::new(r[0], r[1])).collect())
}

fn residual_rms(spline: &PowerSpans, points: &[Vec2], params: &[f64]) -> f64 {
    let s: f64 = points
        .iter()
        .zip(params)
        .map(|(p, &t)| (spline.point(t) - p).norm_squared())
        .sum();
    (s / points.len() as f64).sqrt()
}

/// Moves each parameter to the foot point of its data point on the spline (Newton steps,
/// each clamped to half a knot span so points cannot jump to another part of the curve).
fn correct_params(spline: &PowerSpans, points: &[Vec2], params: &mut [f64]) {
    let max_step = 0.5 / spline.len() as f64;
    for (p, t) in points.iter().zip(params.iter_mut()) {
        let (c, d1, d2) = spline.eval2(*t);
        let r = c - p;
        let f = r.dot(&d1);
        let fp = d1.norm_squared() + r.dot(&d2);
        if fp > 0.0 && fp.is_finite() {
            *t -= (f / fp).clamp(-max_step, max_step);
        }
    }
}

/// Rounds of knot adaptation (the second still pays on curves whose curvature varies much).
const ADAPTIVE_ROUNDS: usize = 2;

/// Least-squares periodic cubic spline through a closed polygon given in order.
///
/// `points` are distinct consecutive points, without a repeated closing point. The caller
/// (see [`crate::contour::Contour::from_points`]) validates them.
///
/// # Errors
/// [`Error::Parameter`] for an unusable number of control points or smoothing value,
/// [`Error::Numerical`] if the normal equations are singular.
pub fn fit_periodic(points: &[Vec2], options: &FitOptions) -> Result<Fit> {
    let n = points.len();
    let m = control_point_count(n, options)?;
    if let Some(s) = options.smoothing {
        if !(s.is_finite() && s >= 0.0) {
            return Err(Error::param(
                "smoothing",
                format!("must be a finite non-negative RMS distance, got {s}"),
            ));
        }
    }
    let chord = chord_length_params(points);
    // With fewer than two points per span (only below 16 points) the fit nearly interpolates:
    // moving the parameters (by correction or knot adaptation) would let spans empty, and a
    // stronger ridge damps the alternating mode that points near span midpoints leave free.
    let sparse = 2 * m > n;
    // A tiny ridge keeps the system definite when some knot span holds no point.
    if !(options.regularization.is_finite() && options.regularization >= 0.0) {
        return Err(Error::param(
            "regularization",
            format!("must be finite and >= 0, got {}", options.regularization),
        ));
    }
    let ridge = if sparse {
        options.regularization.max(1e-6)
    } else {
        options.regularization
    } * n as f64
        / m as f64;
    let corrections = if sparse {
        0
    } else {
        options.parameter_correction.min(MAX_PARAMETER_CORRECTIONS)
    };
    let (spline, mut params, rms) = match options.smoothing.filter(|&s| s > 0.0) {
        Some(target) => smoothed_fit(points, chord, m, ridge, corrections, target)?,
        None if options.adaptive_knots && !sparse => {
            adaptive_fit(points, chord, m, ridge, corrections)?
        }
        None => corrected_fit(points, chord, m, ridge, corrections)?,
    };
    for t in &mut params {
        *t -= t.floor();
    }
    Ok(Fit {
        spline,
        params,
        rms,
    })
}

/// The number of control points: `options.control_points` checked against the number of
/// points `n`, or the default for `n`.
fn control_point_count(n: usize, options: &FitOptions) -> Result<usize> {
    Ok(match options.control_points {
        Some(m) => {
            if m < 8 {
                return Err(Error::param(
                    "control_points",
                    format!("must be at least 8, got {m}"),
                ));
            }
            let most = (n / 2).max(8);
            if m > most && options.smoothing.is_none() {
                // with fewer than two points per knot span the least-squares system can be
                // (nearly) singular: points near span midpoints leave an alternating mode free
                return Err(Error::param(
                    "control_points",
                    format!("{m} control points for {n} distinct points: at most {most} (two points per knot span) without smoothing"),
                ));
            }
            m
        }
        None => default_control_points(n),
    })
}

/// The fit with the smallest roughness penalty that leaves the `target` RMS residual.
fn smoothed_fit(
    points: &[Vec2],
    chord: Vec<f64>,
    m: usize,
    ridge: f64,
    corrections: usize,
    target: f64,
) -> Result<(PeriodicSpline, Vec<f64>, f64)> {
    let n = points.len();
    // Smallest roughness penalty whose fit (with its parameter correction) leaves the
    // target RMS residual: bisection on a log scale (the residual grows with the
    // penalty). Knots stay uniform: smoothing is for noisy points.
    let plain = corrected_fit(points, chord.clone(), m, ridge, corrections)?;
    Ok(if plain.2 >= target {
        plain
    } else {
        let scale = n as f64 / m as f64 * (m as f64).powi(4) / 1e4;
        // the penalty stays below 1e8 times the data term so the system stays definite
        let top = (1e8 * n as f64 / m as f64 / scale).log10();
        let (mut lo, mut hi) = (top - 24.0, top);
        let at_top = corrected_fit(
            points,
            chord.clone(),
            m,
            scale * 10f64.powf(hi),
            corrections,
        )?;
        if at_top.2 <= target {
            at_top
        } else {
            for _ in 0..30 {
                let mid = 0.5 * (lo + hi);
                let f = corrected_fit(
                    points,
                    chord.clone(),
                    m,
                    scale * 10f64.powf(mid),
                    corrections,
                )?;
                if f.2 < target {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            corrected_fit(
                points,
                chord.clone(),
                m,
                scale * 10f64.powf(lo) + ridge,
                corrections,
            )?
        }
    })
}

/// Knots adapted to the curvature ([`ADAPTIVE_ROUNDS`] rounds, then the parameter
/// corrections), or uniform knots where adaptation does not pay.
fn adaptive_fit(
    points: &[Vec2],
    chord: Vec<f64>,
    m: usize,
    ridge: f64,
    corrections: usize,
) -> Result<(PeriodicSpline, Vec<f64>, f64)> {
    // one solve on chord-length parameters, the points projected onto it
    let uniform = PeriodicSpline::new(solve_ctrl(points, &chord, m, ridge)?)?;
    let uniform_power = PowerSpans::new(&uniform);
    let mut uniform_params = chord;
    correct_params(&uniform_power, points, &mut uniform_params);
    let uniform_rms = residual_rms(&uniform_power, points, &uniform_params);
    let (mut spline, mut params) = (uniform.clone(), uniform_params.clone());
    let mut power = uniform_power;
    for _ in 0..ADAPTIVE_ROUNDS {
        let map = knot_density_map(&spline);
        for t in params.iter_mut() {
            *t = remap(&map, *t);
        }
        spline = PeriodicSpline::new(solve_ctrl(points, &params, m, ridge)?)?;
        power = PowerSpans::new(&spline);
        correct_params(&power, points, &mut params);
    }
    for _ in 0..corrections {
        spline = PeriodicSpline::new(solve_ctrl(points, &params, m, ridge)?)?;
        power = PowerSpans::new(&spline);
        correct_params(&power, points, &mut params);
    }
    // keep uniform knots where adaptation does not pay (flat residuals, e.g. noise)
    let rms = residual_rms(&power, points, &params);
    Ok(if rms > uniform_rms {
        (uniform, uniform_params, uniform_rms)
    } else {
        (spline, params, rms)
    })
}

/// Solve, then `rounds` of parameter correction (each: re-project, re-solve), then a final
/// re-projection; returns the spline, the parameters and the RMS residual.
fn corrected_fit(
    points: &[Vec2],
    mut params: Vec<f64>,
    m: usize,
    penalty: f64,
    rounds: usize,
) -> Result<(PeriodicSpline, Vec<f64>, f64)> {
    let mut spline = PeriodicSpline::new(solve_ctrl(points, &params, m, penalty)?)?;
    let mut power = PowerSpans::new(&spline);
    for _ in 0..rounds {
        correct_params(&power, points, &mut params);
        spline = PeriodicSpline::new(solve_ctrl(points, &params, m, penalty)?)?;
        power = PowerSpans::new(&spline);
    }
    if rounds > 0 {
        correct_params(&power, points, &mut params);
    }
    let rms = residual_rms(&power, points, &params);
    Ok((spline, params, rms))
}
