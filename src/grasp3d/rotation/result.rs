//! What the rotation programme answers: the step and its status.

use clarabel::solver::SolverStatus;

/// The outcome of the rotation programme, a small set of names for clarabel's statuses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum RotationStatus {
    /// Solved (`Solved`, or `AlmostSolved` at reduced accuracy) with a positive rate: the
    /// twist lets the fingers close.
    Optimal,
    /// Solved, but the rate is negligible (at most [`RotationOptions::stationary_rate`](super::RotationOptions::stationary_rate)): no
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
pub(super) fn solver_status_name(s: SolverStatus) -> &'static str {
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

/// The name [`solver_status_name`] gives, as the static string itself (None for a name that
/// is not one of clarabel's statuses): for restoring a saved step.
#[cfg_attr(not(feature = "python"), allow(dead_code))] // restores saved Python objects
pub(crate) fn solver_status_named(name: &str) -> Option<&'static str> {
    use SolverStatus::*;
    [
        Unsolved,
        Solved,
        PrimalInfeasible,
        DualInfeasible,
        AlmostSolved,
        AlmostPrimalInfeasible,
        AlmostDualInfeasible,
        MaxIterations,
        MaxTime,
        NumericalError,
        InsufficientProgress,
        CallbackTerminated,
    ]
    .into_iter()
    .map(solver_status_name)
    .find(|n| *n == name)
}

impl RotationStatus {
    /// The status named by [`RotationStatus::as_str`].
    #[cfg_attr(not(feature = "python"), allow(dead_code))] // restores saved Python objects
    pub(crate) fn named(name: &str) -> Option<Self> {
        [
            Self::Optimal,
            Self::Stationary,
            Self::Infeasible,
            Self::Numerical,
        ]
        .into_iter()
        .find(|s| s.as_str() == name)
    }
}

/// The answer of the rotation programme.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[non_exhaustive]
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
    /// [`Closing::Normal`](super::Closing::Normal)); equal to `rate` within the tolerances.
    pub speeds: [f64; 3],
    /// `Z u*`: the speed of each contact along its normal (non-negative: no penetration).
    pub normal_speeds: [f64; 3],
}
