//! Knot placement for the adaptive refit: a knot density from the fit's curvature and the
//! parameter remap that realises it.

use super::PeriodicSpline;
use crate::geometry::fast_floor;

/// L2-optimal knot density exponent for cubics: `|C''''|^(2/9)`.
pub(super) const DENSITY_EXPONENT: f64 = 2.0 / 9.0;
/// Smallest knot density relative to the largest (at most about 33:1 between spans).
pub(super) const DENSITY_FLOOR: f64 = 0.03;

/// Cumulative knot density `F(k / M)`, `k = 0..=M`, for a refit: the new parameter of old
/// parameter `x` is `F(x)`. A cubic's error on a span of arc length `h` is about
/// `h^4 |C''''(s)| / 384`; minimising the integrated squared error puts knots with density
/// `|C''''(s)|^(2/9)`, with `C''''(s) = (κ'' − κ³) N − 3 κ κ' T` estimated from the current
/// fit's curvature. The density is floored so that conditioning stays good.
pub(super) fn knot_density_map(spline: &PeriodicSpline) -> Vec<f64> {
    let m = spline.len();
    const Q: usize = 4;
    let n = m * Q;
    let inv_n = 1.0 / n as f64;
    let mut kappa = Vec::with_capacity(n);
    let mut speed = Vec::with_capacity(n);
    spline.for_each_midpoint_d1_d2(Q, |_, d1, d2| {
        let sq = d1.norm_squared();
        let sp = sq.sqrt();
        kappa.push((d1.x * d2.y - d1.y * d2.x) / (sq * sp));
        speed.push(sp * inv_n); // arc length per sample step
    });
    let mut c4 = vec![0.0; n];
    for j in 0..n {
        // neighbours round the closed curve, without a division per sample
        let (jm, jp) = (
            if j == 0 { n - 1 } else { j - 1 },
            if j + 1 == n { 0 } else { j + 1 },
        );
        let hm = 0.5 * (speed[jm] + speed[j]);
        let hp = 0.5 * (speed[j] + speed[jp]);
        let (km, k0, kp) = (kappa[jm], kappa[j], kappa[jp]);
        // one division: 1 / (hm + hp) = hm hp q
        let hh = hm * hp;
        let q = 1.0 / (hh * (hm + hp));
        let d1 = (kp - km) * (hh * q);
        let d2 = 2.0 * (hm * kp - (hm + hp) * k0 + hp * km) * q;
        c4[j] = ((d2 - k0 * k0 * k0).powi(2) + 9.0 * (k0 * d1).powi(2)).sqrt();
    }
    // knots per span: density (|C''''|^(2/9) per unit arc length) times the span's length
    let mut w: Vec<f64> = (0..m)
        .map(|k| {
            let len: f64 = speed[k * Q..(k + 1) * Q].iter().sum();
            let mean_c4 = c4[k * Q..(k + 1) * Q].iter().sum::<f64>() / Q as f64;
            (mean_c4 + f64::MIN_POSITIVE).powf(DENSITY_EXPONENT) * len
        })
        .collect();
    // light smoothing over neighbouring spans
    w = (0..m)
        .map(|k| {
            let (km, kp) = (
                if k == 0 { m - 1 } else { k - 1 },
                if k + 1 == m { 0 } else { k + 1 },
            );
            0.25 * w[km] + 0.5 * w[k] + 0.25 * w[kp]
        })
        .collect();
    let top = w.iter().cloned().fold(0.0, f64::max);
    for v in &mut w {
        *v = v.max(DENSITY_FLOOR * top);
    }
    let mut cum = Vec::with_capacity(m + 1);
    cum.push(0.0);
    for v in &w {
        let last = cum[cum.len() - 1];
        cum.push(last + v);
    }
    let total = cum[m];
    for v in &mut cum {
        *v /= total;
    }
    cum
}

/// Piecewise-linear map of a parameter through cumulative knot densities.
pub(super) fn remap(cum: &[f64], t: f64) -> f64 {
    let m = cum.len() - 1;
    let tw = if (0.0..1.0).contains(&t) {
        t
    } else {
        t - fast_floor(t)
    };
    let s = tw * m as f64;
    let k = (s as usize).min(m - 1);
    let u = s - k as f64;
    cum[k] + u * (cum[k + 1] - cum[k])
}
