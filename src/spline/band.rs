//! The linear solver of the fit: an `L D Lᵀ` factorisation of a symmetric positive definite
//! matrix with a *cyclic* band (semi-bandwidth 3). No general sparse solver fits this shape
//! without overhead: band rows stay banded, only the last three rows fill in, so the cost is
//! `O(M)` in time and memory.

use crate::error::{Error, Result};

/// Semi-bandwidth of the cubic normal matrix.
pub(super) const BAND: usize = 3;

/// Symmetric positive definite matrix with cyclic band (semi-bandwidth [`BAND`]), stored as
/// `upper[i][k] = A[i][(i + k) mod M]` for `k = 0..=BAND`.
pub(super) struct CyclicBand {
    pub(super) m: usize,
    pub(super) upper: Vec<[f64; BAND + 1]>,
}

impl CyclicBand {
    pub(super) fn zeros(m: usize) -> Self {
        Self {
            m,
            upper: vec![[0.0; BAND + 1]; m],
        }
    }

    /// `A[i][j]` for `j <= i`.
    #[inline(always)]
    pub(super) fn get_lower(&self, i: usize, j: usize) -> f64 {
        let d = i - j;
        if d <= BAND {
            self.upper[j][d]
        } else if self.m - d <= BAND {
            self.upper[i][self.m - d]
        } else {
            0.0
        }
    }

    /// Solves `A X = B` for two right-hand sides by an `L D Lᵀ` factorisation (`L` unit
    /// lower triangular) that keeps the band rows banded and fills only the last `BAND` rows.
    ///
    /// `L D Lᵀ` rather than Cholesky: no square root, one division per row (the reciprocal
    /// of the pivot) and none in the substitutions, so the long dependency chains of the
    /// factorisation and the substitutions run on multiplications.
    pub(super) fn solve(&self, rhs: &mut [[f64; 2]]) -> Result<()> {
        const P: usize = BAND; // leading zero rows of the padded arrays below
        let m = self.m;
        let nb = m - BAND; // first border row
        let not_pd = || Error::numerical("spline fit", "normal matrix is not positive definite");
        let pivot = |d: f64| {
            if d > 0.0 && d.is_finite() {
                Ok(1.0 / d)
            } else {
                Err(not_pd())
            }
        };
        let up = &self.upper;
        // Padded by P leading zeros, so rows near the start need no special case:
        // lb[P + i][k] = L[i][i − BAND + k] (k = 0..BAND) for the band rows i < nb,
        // inv_d[P + i] = 1 / D[i].
        let mut lb = vec![[0.0f64; BAND]; nb + P];
        let mut inv_d = vec![0.0f64; m + P];
        for i in 0..nb {
            let q = P + i;
            // A[i][i − 3 .. i − 1], zero for negative columns
            let a0 = if i >= 3 { up[i - 3][3] } else { 0.0 };
            let a1 = if i >= 2 { up[i - 2][2] } else { 0.0 };
            let a2 = if i >= 1 { up[i - 1][1] } else { 0.0 };
            // s_k = L[i][j] D[j] for column j = i − 3 + k
            let s0 = a0;
            let s1 = a1 - s0 * lb[q - 2][2];
            let s2 = a2 - s0 * lb[q - 1][1] - s1 * lb[q - 1][2];
            let row = [s0 * inv_d[q - 3], s1 * inv_d[q - 2], s2 * inv_d[q - 1]];
            let d = up[i][0] - s0 * row[0] - s1 * row[1] - s2 * row[2];
            lb[q] = row;
            inv_d[q] = pivot(d)?;
        }
        // Border rows nb + r, dense: bl[j][r] = L[nb + r][j] and sc[P + j][r] = L[nb + r][j] D[j].
        // Against the band columns j < nb the three rows are independent: filled side by side.
        let mut bl = vec![[0.0f64; BAND]; m];
        let mut sc = vec![[0.0f64; BAND]; m + P];
        for j in 0..nb {
            let q = P + j;
            let l = &lb[q];
            // A[nb + r][j] is non-zero only for the first and the last few columns
            let edge = j < BAND || j + 2 * BAND >= m;
            let mut s = [0.0f64; BAND];
            for (r, v) in s.iter_mut().enumerate() {
                let a = if edge { self.get_lower(nb + r, j) } else { 0.0 };
                *v = a - sc[q - 3][r] * l[0] - sc[q - 2][r] * l[1] - sc[q - 1][r] * l[2];
            }
            sc[q] = s;
            bl[j] = [s[0] * inv_d[q], s[1] * inv_d[q], s[2] * inv_d[q]];
        }
        // the corner: columns nb .. nb + r of row nb + r
        for r in 0..BAND {
            let i = nb + r;
            for j in nb..=i {
                let rj = j - nb;
                let mut s = self.get_lower(i, j);
                for c in 0..j {
                    s -= sc[P + c][r] * bl[c][rj];
                }
                if j == i {
                    inv_d[P + i] = pivot(s)?;
                } else {
                    sc[P + j][r] = s;
                    bl[j][r] = s * inv_d[P + j];
                }
            }
        }
        // forward, L y = b, on a padded copy
        let mut y = vec![[0.0f64; 2]; m + P];
        y[P..].copy_from_slice(rhs);
        for i in 0..nb {
            let q = P + i;
            let l = &lb[q];
            let mut s = y[q];
            for c in 0..2 {
                s[c] -= l[0] * y[q - 3][c] + l[1] * y[q - 2][c] + l[2] * y[q - 1][c];
            }
            y[q] = s;
        }
        for r in 0..BAND {
            let i = nb + r;
            let mut s = y[P + i];
            for (l, v) in bl[..i].iter().zip(&y[P..P + i]) {
                s[0] -= l[r] * v[0];
                s[1] -= l[r] * v[1];
            }
            y[P + i] = s;
        }
        // diagonal, z = D⁻¹ y, and backward, Lᵀ x = z (x in y[P..])
        for (v, &w) in y.iter_mut().zip(&inv_d).skip(P) {
            v[0] *= w;
            v[1] *= w;
        }
        for i in (nb..m).rev() {
            let mut s = y[P + i];
            for k in (i + 1)..m {
                let l = bl[i][k - nb];
                s[0] -= l * y[P + k][0];
                s[1] -= l * y[P + k][1];
            }
            y[P + i] = s;
        }
        let tail = [y[P + nb], y[P + nb + 1], y[P + nb + 2]];
        for i in (0..nb).rev() {
            let mut s = y[P + i];
            // the band rows below (k = i + 1 ..= i + 3, those before the border)
            for (d, k) in (i + 1..=(i + BAND).min(nb - 1)).enumerate() {
                let l = lb[P + k][BAND - 1 - d];
                s[0] -= l * y[P + k][0];
                s[1] -= l * y[P + k][1];
            }
            let b = &bl[i];
            for c in 0..2 {
                s[c] -= b[0] * tail[0][c] + b[1] * tail[1][c] + b[2] * tail[2][c];
            }
            y[P + i] = s;
        }
        rhs.copy_from_slice(&y[P..]);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    #[test]
    fn cyclic_cholesky_matches_dense_solve() {
        for m in [8usize, 9, 13, 40] {
            let mut a = CyclicBand::zeros(m);
            let mut dense = DMatrix::<f64>::zeros(m, m);
            // a random-ish SPD cyclic band matrix: diagonally dominant
            for i in 0..m {
                for d in 0..=BAND {
                    let j = (i + d) % m;
                    let v = if d == 0 {
                        10.0 + (i as f64).sin()
                    } else {
                        ((i * 7 + d * 3) as f64).cos()
                    };
                    a.upper[i][d] += v;
                    dense[(i, j)] += v;
                    if d > 0 {
                        dense[(j, i)] += v;
                    }
                }
            }
            let b: Vec<[f64; 2]> = (0..m).map(|i| [i as f64, (i as f64).sqrt()]).collect();
            let mut x = b.clone();
            a.solve(&mut x).unwrap();
            for c in 0..2 {
                let bv = nalgebra::DVector::from_iterator(m, b.iter().map(|r| r[c]));
                let xd = dense.clone().lu().solve(&bv).unwrap();
                for i in 0..m {
                    assert!((xd[i] - x[i][c]).abs() < 1e-12, "m={m} i={i}");
                }
            }
        }
    }
}
