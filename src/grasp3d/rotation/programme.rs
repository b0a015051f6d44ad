//! The programme itself: its rows, the null-space reduction of the equalities, and the
//! clarabel problem kept between solves ([`RotationSolver`]).

use crate::error::{Error, Result};
use crate::grasp3d::contacts::{Contacts3D, Vec3};
use crate::grasp3d::matrices::{contact_rows, direction_rows, equality_from, Rows3};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use nalgebra::RowSVector;

use super::options::*;
use super::result::*;

/// Smallest `n_i · dir_i` for [`Closing::Normal`](super::Closing::Normal): below it a finger would have to travel
/// more than 10⁶ times the surface's normal motion.
const MIN_NORMAL_COSINE: f64 = 1e-6;

/// Columns of the scaled twist that enter the programme: `v_z` is left out because no row
/// involves it (normals and directions are horizontal, as [`Contacts3D`] guarantees), so its
/// optimum is zero.
const KEPT: [usize; 5] = [0, 1, 3, 4, 5];

/// Rows of `A` before the ball: the three non-penetration rows and `s ≥ 0`.
pub(super) const NONNEG: usize = 4;

/// The rotation programme with its clarabel problem kept between calls: the sparsity
/// pattern is fixed, so repeated solves overwrite the values of `A` and `q` in place and
/// reuse the solver's symbolic factorisation instead of rebuilding it.
pub struct RotationSolver {
    /// The solver, with the number of variables and the settings it was built for.
    solver: Option<(DefaultSolver<f64>, usize, SolverSettings)>,
    // kept between calls: clarabel's in-place updates take `Vec`s
    a_values: Vec<f64>,
    q: Vec<f64>,
}

impl Default for RotationSolver {
    fn default() -> Self {
        Self::new()
    }
}

impl std::fmt::Debug for RotationSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RotationSolver")
            .field("built", &self.solver.is_some())
            .finish()
    }
}

/// CSC pattern of `A` for `n` variables: column `j` holds the four non-negative rows and
/// row `NONNEG + 1 + j` of the ball (structural zeros kept so that the pattern never changes).
pub(super) fn pattern(n: usize) -> (Vec<usize>, Vec<usize>) {
    let mut colptr = Vec::with_capacity(n + 1);
    let mut rowval = Vec::with_capacity((NONNEG + 1) * n);
    colptr.push(0);
    for j in 0..n {
        rowval.extend(0..NONNEG);
        rowval.push(NONNEG + 1 + j);
        colptr.push(rowval.len());
    }
    (colptr, rowval)
}

/// An orthonormal basis (columns, `5 − rank(q)` of them) of the null space of the equality
/// rows restricted to the kept columns, by Gram–Schmidt: first the rows (rank-revealing), then
/// the unit vectors, the one with the largest remainder first, each orthogonalised twice.
pub(super) fn null_basis(q: &[[f64; 5]; 2], scale: f64) -> (usize, [[f64; 5]; 5]) {
    fn orth(v: &mut [f64; 5], basis: &[[f64; 5]]) {
        for _ in 0..2 {
            for b in basis {
                let d: f64 = (0..5).map(|k| v[k] * b[k]).sum();
                for k in 0..5 {
                    v[k] -= d * b[k];
                }
            }
        }
    }
    fn norm(v: &[f64; 5]) -> f64 {
        v.iter().map(|x| x * x).sum::<f64>().sqrt()
    }
    let mut all = [[0.0; 5]; 5];
    let mut count = 0;
    for row in q {
        let mut w = *row;
        orth(&mut w, &all[..count]);
        let nw = norm(&w);
        if nw > 1e-10 * scale {
            all[count] = w.map(|x| x / nw);
            count += 1;
        }
    }
    let rank = count;
    let mut used = [false; 5];
    while count < 5 {
        let mut best = (0, -1.0, [0.0; 5]);
        for (j, done) in used.iter().enumerate() {
            if *done {
                continue;
            }
            let mut w = [0.0; 5];
            w[j] = 1.0;
            orth(&mut w, &all[..count]);
            let nw = norm(&w);
            if nw > best.1 {
                best = (j, nw, w);
            }
        }
        used[best.0] = true;
        all[count] = best.2.map(|x| x / best.1);
        count += 1;
    }
    // the null-space vectors, first in the array
    let mut basis = [[0.0; 5]; 5];
    basis[..5 - rank].copy_from_slice(&all[rank..]);
    (5 - rank, basis)
}

impl RotationSolver {
    /// An empty solver; the clarabel problem is built on the first call.
    pub fn new() -> Self {
        Self {
            solver: None,
            a_values: Vec::with_capacity((NONNEG + 1) * 5),
            q: Vec::with_capacity(5),
        }
    }

    /// Solves the programme for these contacts (see [`rotation_step`]).
    ///
    /// # Errors
    /// As [`rotation_step`].
    pub fn solve(
        &mut self,
        contacts: &Contacts3D,
        options: &RotationOptions,
    ) -> Result<RotationStep> {
        options.validate()?;
        let ell = options.weight_length.unwrap_or(contacts.delta());
        let origin = twist_origin(contacts, options.origin);
        let (z, zh) = programme_rows(contacts, &origin, ell, options.closing)?;
        let mean = (zh.row(0) + zh.row(1) + zh.row(2)) / 3.0;
        let (n, basis) = self.load_reduced(&z, &zh, &mean);
        let solver = self.prepared(n, &options.settings)?;
        solver.solve();
        let sol = &solver.solution;
        let status = sol.status;
        let solved = matches!(status, SolverStatus::Solved | SolverStatus::AlmostSolved);
        let mut x = [f64::NAN; 6];
        if solved && sol.x.len() == n {
            x = lifted(&sol.x, &basis);
        }
        let xv = nalgebra::SVector::<f64, 6>::from_column_slice(&x);
        let speeds = zh * xv;
        let normal_speeds = z * xv;
        let rate = if solved {
            (mean * xv)[0].max(0.0)
        } else {
            f64::NAN
        };
        let named = step_status(status, rate, &x, options.stationary_rate);
        let twist = [x[0], x[1], x[2], x[3] / ell, x[4] / ell, x[5] / ell];
        let wxy = x[3].hypot(x[4]);
        let axis = if named == RotationStatus::Optimal && wxy > options.stationary_rate {
            Some([x[3] / wxy, x[4] / wxy, 0.0])
        } else {
            None
        };
        Ok(RotationStep {
            rate,
            twist,
            axis,
            status: named,
            solver_status: solver_status_name(status),
            iterations: sol.iterations,
            weight_length: ell,
            origin: [origin.x, origin.y, origin.z],
            speeds: [speeds[0], speeds[1], speeds[2]],
            normal_speeds: [normal_speeds[0], normal_speeds[1], normal_speeds[2]],
        })
    }

    /// Eliminates the equalities of `zh` and writes the reduced programme's `A` values and
    /// `q` for clarabel; returns the number of variables and the null-space basis.
    fn load_reduced(
        &mut self,
        z: &Rows3,
        zh: &Rows3,
        mean: &RowSVector<f64, 6>,
    ) -> (usize, [[f64; 5]; 5]) {
        let q_rows = equality_from(zh);
        // The equalities are eliminated exactly: x = B y with B an orthonormal basis of their
        // null space, so ‖x‖ = ‖y‖ and the ball stays a ball. clarabel then sees n = 3
        // variables (4 or 5 if the equality rows are dependent), four non-negative rows and a
        // second-order cone of size n + 1, instead of six variables, two equalities and a
        // cone of size 7: the same programme at a third of the cost.
        let q5 = [0, 1].map(|i| KEPT.map(|k| q_rows[(i, k)]));
        let row_scale = (0..3).map(|i| zh.row(i).norm()).fold(1.0f64, f64::max);
        let (n, basis) = null_basis(&q5, row_scale);
        let reduce = |row: &dyn Fn(usize) -> f64, j: usize| -> f64 {
            KEPT.iter()
                .enumerate()
                .map(|(k, &col)| row(col) * basis[j][k])
                .sum()
        };
        self.a_values.clear();
        self.q.clear();
        for j in 0..n {
            for i in 0..3 {
                self.a_values.push(-reduce(&|c| z[(i, c)], j));
            }
            let cj = reduce(&|c| mean[c], j);
            self.a_values.push(-cj);
            self.a_values.push(-1.0);
            self.q.push(-cj);
        }
        (n, basis)
    }

    /// The clarabel solver holding the current values: built on first use or when the
    /// dimension or the settings change, updated in place otherwise.
    fn prepared(&mut self, n: usize, settings: &SolverSettings) -> Result<&mut DefaultSolver<f64>> {
        let mut updated = false;
        if let Some((solver, built_n, built_with)) = self.solver.as_mut() {
            if *built_n == n && built_with == settings {
                updated =
                    solver.update_A(&self.a_values).is_ok() && solver.update_q(&self.q).is_ok();
            }
        }
        if !updated {
            self.build(n, settings)?;
        }
        self.solver
            .as_mut()
            .map(|(s, _, _)| s)
            .ok_or_else(|| Error::numerical("rotation_step", "solver missing after construction"))
    }

    fn build(&mut self, n: usize, settings: &SolverSettings) -> Result<()> {
        let (colptr, rowval) = pattern(n);
        let rows = NONNEG + 1 + n;
        let a = CscMatrix::new(rows, n, colptr, rowval, self.a_values.clone());
        let p = CscMatrix::zeros((n, n));
        let mut b = vec![0.0; rows];
        b[NONNEG] = 1.0;
        let cones = [
            SupportedConeT::NonnegativeConeT(NONNEG),
            SupportedConeT::SecondOrderConeT(1 + n),
        ];
        let solver = DefaultSolver::new(&p, &self.q, &a, &b, &cones, settings.clarabel()?)
            .map_err(|e| Error::numerical("clarabel", e.to_string()))?;
        self.solver = Some((solver, n, *settings));
        Ok(())
    }
}

/// The point the twist is taken about.
fn twist_origin(contacts: &Contacts3D, origin: TwistOrigin) -> Vec3 {
    match origin {
        TwistOrigin::FrameOrigin => Vec3::zeros(),
        TwistOrigin::GraspCentre => {
            let c = contacts.center();
            let p = contacts.points();
            Vec3::new(c.x, c.y, (p[0].z + p[1].z + p[2].z) / 3.0)
        }
    }
}

/// The scaled non-penetration rows `Z` and closing rows `Ẑ` of the programme.
///
/// # Errors
/// [`Error::Contacts`] for [`Closing::Normal`](super::Closing::Normal) when a normal does not
/// face its finger, [`Error::Numerical`] when the rows overflow.
fn programme_rows(
    contacts: &Contacts3D,
    origin: &Vec3,
    ell: f64,
    closing: Closing,
) -> Result<(Rows3, Rows3)> {
    let z = scaled(contact_rows(contacts, origin), ell);
    let zh = match closing {
        Closing::Direction => scaled(direction_rows(contacts, origin), ell),
        Closing::Normal => {
            let mut r = z;
            let (n, d) = (contacts.normals(), contacts.directions());
            for i in 0..3 {
                let c = n[i].dot(&d[i]);
                if c.is_nan() || c <= MIN_NORMAL_COSINE {
                    return Err(Error::Contacts {
                        reason: format!(
                            "normal {i} does not face finger {i} (n · dir = {c:.3e}): the \
                             finger cannot follow the surface along its trail"
                        ),
                    });
                }
                for j in 0..6 {
                    r[(i, j)] /= c;
                }
            }
            r
        }
    };
    if !(z.iter().all(|v| v.is_finite()) && zh.iter().all(|v| v.is_finite())) {
        return Err(Error::numerical(
            "rotation_step",
            "rows overflow: contacts too far from the origin for the weight length",
        ));
    }
    Ok((z, zh))
}

/// The scaled twist `x = B y` from the reduced solution `y` (`v_z` stays 0).
fn lifted(y: &[f64], basis: &[[f64; 5]; 5]) -> [f64; 6] {
    let mut x = [0.0; 6];
    for (j, yj) in y.iter().enumerate() {
        for (k, &col) in KEPT.iter().enumerate() {
            x[col] += basis[j][k] * yj;
        }
    }
    x
}

/// The step's status from the solver's, the rate and the scaled twist `x`.
fn step_status(
    status: SolverStatus,
    rate: f64,
    x: &[f64; 6],
    stationary_rate: f64,
) -> RotationStatus {
    let named = RotationStatus::from_solver(status, rate, stationary_rate);
    // A positive optimum of a linear objective over the unit ball lies on the sphere; an
    // interior-point answer well inside it means the optimum is zero and `rate` is the
    // solver's tolerance showing through (seen at rates of ~1e-7 with |x| ~ 5e-7).
    let norm = x.iter().map(|v| v * v).sum::<f64>().sqrt();
    if named == RotationStatus::Optimal && norm < 0.5 {
        RotationStatus::Stationary
    } else {
        named
    }
}

/// Divides the rotational half of each row by ℓ (rows acting on `x = A_ω u`).
fn scaled(mut rows: Rows3, ell: f64) -> Rows3 {
    for i in 0..3 {
        for j in 3..6 {
            rows[(i, j)] /= ell;
        }
    }
    rows
}

/// Solves the rotation programme for three contacts: the unit twist `u*` (in the `A_ω` norm)
/// that lets the fingers close fastest at equal speed without penetration, its rate `s*`,
/// and the camera's rotation axis. An infeasible or failed programme is a status, not an
/// error. Builds a fresh clarabel problem; use a [`RotationSolver`] for repeated calls.
///
/// # Errors
/// [`Error::Parameter`] for a non-positive or non-finite `weight_length` or
/// `stationary_rate`, or solver settings out of range; [`Error::Contacts`] for
/// [`Closing::Normal`](super::Closing::Normal) when a normal does not face its finger (`n_i · dir_i ≤ 10⁻⁶`);
/// [`Error::Numerical`] when the rows overflow or clarabel refuses the problem.
pub fn rotation_step(contacts: &Contacts3D, options: &RotationOptions) -> Result<RotationStep> {
    RotationSolver::new().solve(contacts, options)
}
