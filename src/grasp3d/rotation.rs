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

use super::contacts::{Contacts3D, Vec3};
use super::matrices::{contact_rows, direction_rows, equality_from, Rows3};
use crate::error::{Error, Result};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};

/// The outcome of the rotation programme, a small set of names for clarabel's statuses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RotationStatus {
    /// Solved (`Solved`, or `AlmostSolved` at reduced accuracy) with a positive rate: the
    /// twist lets the fingers close.
    Optimal,
    /// Solved, but the rate is negligible (at most [`RotationOptions::stationary_rate`]): no
    /// motion lets the fingers close, the bottom of a 3D attractive region.
    Stationary,
    /// Clarabel reports (almost) primal or dual infeasibility (`PrimalInfeasible`,
    /// `DualInfeasible`, `AlmostPrimalInfeasible`, `AlmostDualInfeasible`). This cannot
    /// happen in exact arithmetic and signals badly conditioned contacts.
    Infeasible,
    /// The solver stopped without an answer: `MaxIterations`, `MaxTime`, `NumericalError`,
    /// `InsufficientProgress`, `CallbackTerminated` or `Unsolved`.
    Numerical,
}

impl RotationStatus {
    /// `"optimal"`, `"stationary"`, `"infeasible"` or `"numerical"`.
    pub fn as_str(&self) -> &'static str {
        match self {
            RotationStatus::Optimal => "optimal",
            RotationStatus::Stationary => "stationary",
            RotationStatus::Infeasible => "infeasible",
            RotationStatus::Numerical => "numerical",
        }
    }

    /// Maps a clarabel status (every variant) and the rate it gave to an outcome.
    pub fn from_solver(status: SolverStatus, rate: f64, stationary_rate: f64) -> Self {
        match status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {
                if rate > stationary_rate {
                    RotationStatus::Optimal
                } else {
                    RotationStatus::Stationary
                }
            }
            SolverStatus::PrimalInfeasible
            | SolverStatus::DualInfeasible
            | SolverStatus::AlmostPrimalInfeasible
            | SolverStatus::AlmostDualInfeasible => RotationStatus::Infeasible,
            SolverStatus::Unsolved
            | SolverStatus::MaxIterations
            | SolverStatus::MaxTime
            | SolverStatus::NumericalError
            | SolverStatus::InsufficientProgress
            | SolverStatus::CallbackTerminated => RotationStatus::Numerical,
        }
    }
}

/// clarabel's status as its variant name (kept out of the public types so that the API does
/// not depend on the solver's version).
fn solver_status_name(s: SolverStatus) -> &'static str {
    match s {
        SolverStatus::Unsolved => "Unsolved",
        SolverStatus::Solved => "Solved",
        SolverStatus::PrimalInfeasible => "PrimalInfeasible",
        SolverStatus::DualInfeasible => "DualInfeasible",
        SolverStatus::AlmostSolved => "AlmostSolved",
        SolverStatus::AlmostPrimalInfeasible => "AlmostPrimalInfeasible",
        SolverStatus::AlmostDualInfeasible => "AlmostDualInfeasible",
        SolverStatus::MaxIterations => "MaxIterations",
        SolverStatus::MaxTime => "MaxTime",
        SolverStatus::NumericalError => "NumericalError",
        SolverStatus::InsufficientProgress => "InsufficientProgress",
        SolverStatus::CallbackTerminated => "CallbackTerminated",
    }
}

/// The point about which the twist is expressed (the point whose velocity is `v`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum TwistOrigin {
    /// The grasp centre, at the mean depth of the three contacts: the gripper frame as
    /// positioned for the grasp. The answer then does not depend on where the caller's
    /// coordinates have their origin (translating the contacts changes nothing).
    #[default]
    GraspCentre,
    /// The origin of the frame in which the contacts are given (design note §2 read
    /// literally). With `A_ω` weighting `v` against `ℓ ω`, the optimum depends on this point.
    FrameOrigin,
}

/// How a finger's closing speed is measured in the programme's objective and equalities.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Closing {
    /// The paper's: the speed of the object's contact point along the finger's direction,
    /// `ẑ_i · u = dir_i · v̂_i` (design note §4). Unless a non-penetration row binds, its
    /// optimal rotation depends on the depths and finger directions only, not on the
    /// normals, so its axis can be tens of degrees from the steepest descent of δ when the
    /// normals lean away from the finger directions.
    #[default]
    Direction,
    /// The finger's own advance along its trail that keeps it in contact with the moving
    /// surface, `(n_i · v̂_i) / (n_i · dir_i)`: rows `z_i / (n_i · dir_i)`. With equal
    /// advances the opening radius falls at exactly this speed (`s* = −dδ/dt`, since
    /// `Σ w_i n_i · dir_i = −1` for the weights of [`crate::grasp3d::line_weights`]), so the
    /// programme maximises the true descent of δ per unit twist.
    Normal,
}

/// Clarabel settings exposed for the rotation programme (everything else stays at
/// clarabel's defaults, with `verbose` off and presolve off so that data can be updated in
/// place). The defaults are clarabel's except for equilibration and iterative refinement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    /// Iteration cap (clarabel's default 200).
    pub max_iter: u32,
    /// Time limit in seconds (`f64::INFINITY` for none).
    pub time_limit: f64,
    /// Primal and dual feasibility tolerance.
    pub tol_feas: f64,
    /// Absolute duality-gap tolerance.
    pub tol_gap_abs: f64,
    /// Relative duality-gap tolerance.
    pub tol_gap_rel: f64,
    /// Absolute infeasibility tolerance.
    pub tol_infeas_abs: f64,
    /// Relative infeasibility tolerance.
    pub tol_infeas_rel: f64,
    /// Ruiz equilibration of the problem data. Off by default (clarabel's default is on):
    /// the rows are already scaled to entries of order one, and equilibrating costs about a
    /// sixth of a solve.
    pub equilibrate: bool,
    /// Iterative refinement of the KKT solves. Off by default (clarabel's default is on): the
    /// KKT system has eleven rows and its factorisation is accurate without refinement, which
    /// costs about a quarter of a solve.
    pub iterative_refinement: bool,
}

impl Default for SolverSettings {
    fn default() -> Self {
        Self {
            max_iter: 200,
            time_limit: f64::INFINITY,
            tol_feas: 1e-8,
            tol_gap_abs: 1e-8,
            tol_gap_rel: 1e-8,
            tol_infeas_abs: 1e-8,
            tol_infeas_rel: 1e-8,
            equilibrate: false,
            iterative_refinement: false,
        }
    }
}

impl SolverSettings {
    fn validate(&self) -> Result<()> {
        if self.max_iter == 0 {
            return Err(Error::param("max_iter", "must be at least 1, got 0"));
        }
        if self.time_limit.is_nan() || self.time_limit <= 0.0 {
            return Err(Error::param(
                "time_limit",
                format!("must be > 0 (infinity for none), got {}", self.time_limit),
            ));
        }
        for (name, v) in [
            ("tol_feas", self.tol_feas),
            ("tol_gap_abs", self.tol_gap_abs),
            ("tol_gap_rel", self.tol_gap_rel),
            ("tol_infeas_abs", self.tol_infeas_abs),
            ("tol_infeas_rel", self.tol_infeas_rel),
        ] {
            if !(v > 0.0 && v < 1.0) {
                return Err(Error::param(name, format!("must be in (0, 1), got {v}")));
            }
        }
        Ok(())
    }

    fn clarabel(&self) -> Result<DefaultSettings<f64>> {
        DefaultSettingsBuilder::default()
            .verbose(false)
            .presolve_enable(false)
            .max_iter(self.max_iter)
            .time_limit(self.time_limit)
            .tol_feas(self.tol_feas)
            .tol_gap_abs(self.tol_gap_abs)
            .tol_gap_rel(self.tol_gap_rel)
            .tol_infeas_abs(self.tol_infeas_abs)
            .tol_infeas_rel(self.tol_infeas_rel)
            .equilibrate_enable(self.equilibrate)
            .iterative_refinement_enable(self.iterative_refinement)
            .build()
            .map_err(|e| Error::numerical("clarabel settings", e.to_string()))
    }
}

/// Options of [`rotation_step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotationOptions {
    /// ℓ in `A_ω = diag(1, 1, 1, ℓ, ℓ, ℓ)`, a length that makes translation and rotation
    /// commensurable; `None` is the grasp's δ.
    pub weight_length: Option<f64>,
    /// The point about which the twist is expressed.
    pub origin: TwistOrigin,
    /// How the closing speed is measured (the paper's by default).
    pub closing: Closing,
    /// Rates at or below this are negligible: status [`RotationStatus::Stationary`]. The
    /// rate is scale-free (a speed per unit of `‖A_ω u‖`).
    pub stationary_rate: f64,
    /// Solver settings.
    pub settings: SolverSettings,
}

impl RotationOptions {
    /// Checks every option (the solver also does, before solving).
    ///
    /// # Errors
    /// [`Error::Parameter`] for a non-positive or non-finite `weight_length`, a negative or
    /// non-finite `stationary_rate`, a zero `max_iter`, a non-positive `time_limit` or a
    /// tolerance outside (0, 1).
    pub fn validate(&self) -> Result<()> {
        self.settings.validate()?;
        if !(self.stationary_rate >= 0.0 && self.stationary_rate.is_finite()) {
            return Err(Error::param(
                "stationary_rate",
                format!("must be finite and >= 0, got {}", self.stationary_rate),
            ));
        }
        if let Some(l) = self.weight_length {
            if !(l > 0.0 && l.is_finite()) {
                return Err(Error::param(
                    "weight_length",
                    format!("must be finite and > 0, got {l}"),
                ));
            }
        }
        Ok(())
    }
}

impl Default for RotationOptions {
    fn default() -> Self {
        Self {
            weight_length: None,
            origin: TwistOrigin::GraspCentre,
            closing: Closing::Direction,
            stationary_rate: 1e-7,
            settings: SolverSettings::default(),
        }
    }
}

/// The answer of the rotation programme.
#[derive(Debug, Clone, PartialEq)]
pub struct RotationStep {
    /// `s*`: the predicted contraction speed of each finger along the unit twist
    /// (`‖A_ω u*‖ ≤ 1`), non-negative; NaN unless the status is optimal or stationary.
    pub rate: f64,
    /// `u* = (v, ω)` about [`RotationStep::origin`]; NaN unless optimal or stationary.
    pub twist: [f64; 6],
    /// The camera's rotation axis `(ω_x, ω_y, 0) / ‖·‖`: rotating the object about it lets
    /// the fingers close. `None` unless the status is optimal and `ℓ ‖(ω_x, ω_y)‖` exceeds
    /// the stationary rate.
    pub axis: Option<[f64; 3]>,
    /// The named outcome.
    pub status: RotationStatus,
    /// clarabel's own status, by its variant name (e.g. `"Solved"`).
    pub solver_status: &'static str,
    /// Interior-point iterations.
    pub iterations: u32,
    /// ℓ used.
    pub weight_length: f64,
    /// The point about which the twist is expressed, in the contacts' frame.
    pub origin: [f64; 3],
    /// The closing speed of each finger at `u*` (the rows `Ẑ`, or their normal form for
    /// [`Closing::Normal`]); equal to `rate` within the tolerances.
    pub speeds: [f64; 3],
    /// `Z u*`: the speed of each contact along its normal (non-negative: no penetration).
    pub normal_speeds: [f64; 3],
}

/// Smallest `n_i · dir_i` for [`Closing::Normal`]: below it a finger would have to travel
/// more than 10⁶ times the surface's normal motion.
const MIN_NORMAL_COSINE: f64 = 1e-6;

/// Columns of the scaled twist that enter the programme: `v_z` is left out because no row
/// involves it (normals and directions are horizontal, as [`Contacts3D`] guarantees), so its
/// optimum is zero.
const KEPT: [usize; 5] = [0, 1, 3, 4, 5];

/// Rows of `A` before the ball: the three non-penetration rows and `s ≥ 0`.
const NONNEG: usize = 4;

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
fn pattern(n: usize) -> (Vec<usize>, Vec<usize>) {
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
fn null_basis(q: &[[f64; 5]; 2], scale: f64) -> (usize, [[f64; 5]; 5]) {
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
        let origin = match options.origin {
            TwistOrigin::FrameOrigin => Vec3::zeros(),
            TwistOrigin::GraspCentre => {
                let c = contacts.center();
                let p = contacts.points();
                Vec3::new(c.x, c.y, (p[0].z + p[1].z + p[2].z) / 3.0)
            }
        };
        let z = scaled(contact_rows(contacts, &origin), ell);
        let zh = match options.closing {
            Closing::Direction => scaled(direction_rows(contacts, &origin), ell),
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
        let q_rows = equality_from(&zh);
        let mean = (zh.row(0) + zh.row(1) + zh.row(2)) / 3.0;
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
        let solver = self.prepared(n, &options.settings)?;
        solver.solve();
        let sol = &solver.solution;
        let status = sol.status;
        let solved = matches!(status, SolverStatus::Solved | SolverStatus::AlmostSolved);
        let mut x = [f64::NAN; 6];
        if solved && sol.x.len() == n {
            x = [0.0; 6];
            for (j, yj) in sol.x.iter().enumerate() {
                for (k, &col) in KEPT.iter().enumerate() {
                    x[col] += basis[j][k] * yj;
                }
            }
        }
        let xv = nalgebra::SVector::<f64, 6>::from_column_slice(&x);
        let speeds = zh * xv;
        let normal_speeds = z * xv;
        let rate = if solved {
            (mean * xv)[0].max(0.0)
        } else {
            f64::NAN
        };
        let mut named = RotationStatus::from_solver(status, rate, options.stationary_rate);
        // A positive optimum of a linear objective over the unit ball lies on the sphere; an
        // interior-point answer well inside it means the optimum is zero and `rate` is the
        // solver's tolerance showing through (seen at rates of ~1e-7 with |x| ~ 5e-7).
        let norm = x.iter().map(|v| v * v).sum::<f64>().sqrt();
        if named == RotationStatus::Optimal && norm < 0.5 {
            named = RotationStatus::Stationary;
        }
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
/// [`Closing::Normal`] when a normal does not face its finger (`n_i · dir_i ≤ 10⁻⁶`);
/// [`Error::Numerical`] when the rows overflow or clarabel refuses the problem.
pub fn rotation_step(contacts: &Contacts3D, options: &RotationOptions) -> Result<RotationStep> {
    RotationSolver::new().solve(contacts, options)
}

#[cfg(test)]
mod tests {
    use super::*;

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
