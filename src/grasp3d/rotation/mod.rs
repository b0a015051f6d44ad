//! The rotation programme (paper §V, design note §4, "Programme"): the unit twist of the
//! object that lets the three fingers contract fastest, at equal speed, without penetration.
//!
//! ```text
//! maximise   s = ẑ · u                     ẑ = (ẑ₁ + ẑ₂ + ẑ₃) / 3
//! subject to Q u = 0                       (ẑ₁ · u = ẑ₂ · u = ẑ₃ · u, so s = ẑ₁ · u)
//!            Z u ≥ 0,  s ≥ 0               (no penetration, non-negative contraction)
//!            ‖A_ω u‖₂ ≤ 1                  A_ω = diag(1, 1, 1, ℓ, ℓ, ℓ)
//! ```
//!
//! Under `Q u = 0` the objective equals the paper's `ẑ₁ · u`; the mean is used because it
//! treats the fingers alike. The programme is solved with clarabel in the scaled variable
//! `x = A_ω u`, in which the cone is the unit ball and every row is `[eᵀ, ((p − o) × e)ᵀ / ℓ]`,
//! entries of order one whatever the units. Two exact reductions shrink what clarabel sees:
//! `v_z` enters no row (normals and directions are horizontal), so its optimum is 0 and it is
//! left out; and the equalities are eliminated with an orthonormal basis `B` of their null
//! space, `x = B y`, which keeps the ball a ball. Clarabel's form is `min qᵀy` subject to
//! `A y + s = b`, `s ∈ K`; the rows of `A` and the cones, in order (`n = 3` variables unless
//! the equality rows are dependent):
//!
//! | rows       | `A`      | `b` | cone                                  |
//! |------------|----------|-----|---------------------------------------|
//! | 0–2        | `−Z B`   | 0   | non-negative cone (`Z x ≥ 0`)         |
//! | 3          | `−ẑ B`   | 0   | non-negative cone (`s ≥ 0`)           |
//! | 4          | 0        | 1   | second-order cone, scalar first: 1    |
//! | 5 – 4 + n  | `−I`     | 0   | … then `y`: `‖y‖ ≤ 1`                 |
//!
//! with `q = −ẑ B`. `y = 0` is always feasible and the ball bounds it, so the programme is
//! never infeasible or unbounded in exact arithmetic; the statuses are mapped all the same.

mod options;
mod programme;
mod result;

pub use options::{Closing, RotationOptions, SolverSettings, TwistOrigin};
pub use programme::{rotation_step, RotationSolver};
#[cfg(feature = "python")]
pub(crate) use result::solver_status_named;
pub use result::{RotationStatus, RotationStep};

#[cfg(test)]
mod tests {
    use super::programme::{null_basis, pattern, NONNEG};
    use super::result::solver_status_name;
    use super::*;
    use clarabel::algebra::CscMatrix;
    use clarabel::solver::SolverStatus;

    #[test]
    fn every_solver_status_has_a_name_and_an_outcome() {
        use RotationStatus::*;
        let cases = [
            (SolverStatus::Unsolved, Numerical),
            (SolverStatus::Solved, Optimal),
            (SolverStatus::PrimalInfeasible, Infeasible),
            (SolverStatus::DualInfeasible, Infeasible),
            (SolverStatus::AlmostSolved, Optimal),
            (SolverStatus::AlmostPrimalInfeasible, Infeasible),
            (SolverStatus::AlmostDualInfeasible, Infeasible),
            (SolverStatus::MaxIterations, Numerical),
            (SolverStatus::MaxTime, Numerical),
            (SolverStatus::NumericalError, Numerical),
            (SolverStatus::InsufficientProgress, Numerical),
            (SolverStatus::CallbackTerminated, Numerical),
        ];
        for (s, want) in cases {
            assert_eq!(RotationStatus::from_solver(s, 0.5, 1e-7), want, "{s:?}");
            assert_eq!(solver_status_name(s), format!("{s:?}"));
        }
        assert_eq!(
            RotationStatus::from_solver(SolverStatus::Solved, 1e-9, 1e-7),
            Stationary
        );
        assert_eq!(
            RotationStatus::from_solver(SolverStatus::AlmostSolved, 0.0, 1e-7),
            Stationary
        );
    }

    #[test]
    fn pattern_is_consistent() {
        for n in 3..=5 {
            let (colptr, rowval) = pattern(n);
            assert_eq!(colptr.len(), n + 1);
            let nnz = (NONNEG + 1) * n;
            assert_eq!(*colptr.last().unwrap(), nnz);
            let a = CscMatrix::new(NONNEG + 1 + n, n, colptr, rowval, vec![1.0; nnz]);
            assert!(a.check_format().is_ok());
        }
    }

    #[test]
    fn null_basis_is_orthonormal_and_annihilated() {
        let q = [[1.0, 2.0, 0.5, -1.0, 0.3], [0.0, 1.0, -2.0, 0.4, 1.0]];
        for (rows, want) in [(q, 3), ([q[0], q[0]], 4), ([[0.0; 5]; 2], 5)] {
            let (n, b) = null_basis(&rows, 1.0);
            assert_eq!(n, want);
            for i in 0..n {
                for j in 0..n {
                    let d: f64 = (0..5).map(|k| b[i][k] * b[j][k]).sum();
                    assert!((d - if i == j { 1.0 } else { 0.0 }).abs() < 1e-14);
                }
                for r in &rows {
                    let d: f64 = (0..5).map(|k| b[i][k] * r[k]).sum();
                    assert!(d.abs() < 1e-14);
                }
            }
        }
    }
}
