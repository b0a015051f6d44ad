//! The uniform cubic B-spline basis and its first two derivatives on one span.

/// Cubic B-spline basis weights at local coordinate `u ∈ [0, 1]`.
#[inline(always)]
pub(super) fn basis(u: f64) -> [f64; 4] {
    // multiplications by constants only (a division is several times slower)
    const SIXTH: f64 = 1.0 / 6.0;
    const TWO_THIRDS: f64 = 2.0 / 3.0;
    let u2 = u * u;
    let u3 = u2 * u;
    let v = 1.0 - u;
    [
        v * v * v * SIXTH,
        0.5 * u3 - u2 + TWO_THIRDS,
        0.5 * (u2 + u - u3) + SIXTH,
        u3 * SIXTH,
    ]
}

/// First derivatives of the basis with respect to `u`.
#[inline(always)]
pub(super) fn basis_d1(u: f64) -> [f64; 4] {
    let u2 = u * u;
    let v = 1.0 - u;
    [
        -0.5 * v * v,
        0.5 * (3.0 * u2 - 4.0 * u),
        0.5 * (-3.0 * u2 + 2.0 * u + 1.0),
        0.5 * u2,
    ]
}

/// Second derivatives of the basis with respect to `u`.
#[inline(always)]
pub(super) fn basis_d2(u: f64) -> [f64; 4] {
    [1.0 - u, 3.0 * u - 2.0, 1.0 - 3.0 * u, u]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn basis_is_a_partition_of_unity_with_matching_derivatives() {
        for k in 0..=10 {
            let u = k as f64 / 10.0;
            let b = basis(u);
            assert!((b.iter().sum::<f64>() - 1.0).abs() < 1e-15);
            assert!(basis_d1(u).iter().sum::<f64>().abs() < 1e-15);
            let h = 1e-6;
            let (bp, bm) = (basis(u + h), basis(u - h));
            for j in 0..4 {
                let fd = (bp[j] - bm[j]) / (2.0 * h);
                assert!((fd - basis_d1(u)[j]).abs() < 1e-8);
            }
        }
    }
}
