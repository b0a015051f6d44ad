//! 2D planning: attractive regions of inscribed equilateral triangles (paper §IV, design
//! note §3).
//!
//! [`plan_2d`] traces every branch of inscribed triangles, the δ(θ) landscape on each, and
//! every bowl; [`algorithm1`] is the paper's bisection, kept for reproduction.

mod algorithm1;
mod escape;
pub(crate) mod inscribed;
mod landscape;
mod tangent_lines;
pub mod triangle;

pub use algorithm1::algorithm1;
pub use escape::{largest_gap, translational_escape};
pub use landscape::{plan_2d, plan_2d_with};
pub use tangent_lines::{concurrency, min_triangle_on_lines, LineTriangle};
pub use triangle::{finger_positions, FINGER_ANGLES, THETA_PERIOD, THETA_WRAP_TOL};

use crate::error::{Error, Result};
use crate::geometry::Vec2;

/// Class of a bowl bottom.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum GraspKind {
    /// The bottom of a feasible attractive region: no translational escape.
    Feasible,
    /// A trap: the object escapes by translation from this bottom.
    Trap,
}

impl GraspKind {
    /// `"feasible"` or `"trap"`.
    pub fn as_str(&self) -> &'static str {
        match self {
            GraspKind::Feasible => "feasible",
            GraspKind::Trap => "trap",
        }
    }
}

/// A grasp at the bottom of one bowl of the δ(θ) landscape.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub struct Grasp2D {
    /// Centre of the grasp (the palm centre) in contour coordinates.
    pub center: Vec2,
    /// Orientation θ ∈ [0, 2π/3).
    pub theta: f64,
    /// Opening radius δ of the finger axes.
    pub delta: f64,
    /// Contact points on the contour, in finger order F1, F2, F3.
    pub contacts: [Vec2; 3],
    /// Finger axis positions `center + δ u_i(θ)` (equal to the contacts for point fingers).
    pub fingers: [Vec2; 3],
    /// Contour parameters of the contacts.
    pub params: [f64; 3],
    /// Inward unit normals of the contour at the contacts.
    pub normals: [Vec2; 3],
    /// Feasible bottom or trap.
    pub kind: GraspKind,
    /// Whether the object escapes by translation (the TE test); `kind` is `Trap` exactly
    /// when this is true.
    pub escape: bool,
    /// Scale-free `|det Z|` (Proposition 1: zero at a bottom).
    pub concurrency: f64,
    /// Range of θ, `(lo, hi)` with `lo ≤ theta ≤ hi`, that slides into this bottom: the
    /// θ span of the branch between the neighbouring maxima of δ (unwrapped around `theta`,
    /// so it may extend beyond `[0, 2π/3)`).
    pub basin: (f64, f64),
    /// The δ barrier to leave the bowl: the lower neighbouring maximum minus δ.
    pub depth: f64,
    /// Whether `R_c ≤ δ ≤ R_o`.
    pub within_limits: bool,
    /// Index of the branch of inscribed triangles this bowl lies on.
    pub branch: usize,
    /// Orientations at which this grasp is as good as at `theta`: the θ interval `(lo, hi)`
    /// around `theta`, followed along the branch, over which δ stays within
    /// [`Plan2D::delta_tolerance`] of this grasp's δ (unwrapped around `theta`). Its width
    /// is how well θ is determined: on a near-round object it is wide, and a robot may pick
    /// the orientation in it that needs the least wrist turn. It spans the whole period
    /// 2π/3 when the orientation is free (a circle; see [`Grasp2D::orientation_free`]).
    pub theta_range: (f64, f64),
    /// Whether the triangle of the three contacts contains the contour's area centroid: the
    /// grasp holds the whole object, not a feature of its outline (a notch or a tooth).
    pub holds_centroid: bool,
    /// Ranking score in `[0, 1]`: the share of all orientations that slide into this
    /// bottom (basin width over 2π/3, at most 1), discounted when the bowl is shallow:
    /// `quality = min(basin width / (2π/3), 1) · depth / (depth + 0.01 δ)`. A bowl whose
    /// barrier is 1 % of δ counts half: a disturbance that opens the fingers by that much
    /// leaves it. Flat landscapes (free orientation) score 0: nothing slides anywhere.
    pub quality: f64,
}

impl Grasp2D {
    /// Width of the basin in θ.
    pub fn basin_width(&self) -> f64 {
        self.basin.1 - self.basin.0
    }

    /// Whether this is a feasible bottom within the gripper's limits.
    pub fn is_usable(&self) -> bool {
        self.kind == GraspKind::Feasible && self.within_limits
    }

    /// Width of [`Grasp2D::theta_range`].
    pub fn theta_range_width(&self) -> f64 {
        self.theta_range.1 - self.theta_range.0
    }

    /// Whether every orientation is as good as this one (δ constant within the plan's
    /// tolerance over a whole period of θ, as on a circle).
    pub fn orientation_free(&self) -> bool {
        self.theta_range_width() >= THETA_PERIOD * (1.0 - 1e-9)
    }
}

/// The δ(θ) landscape of every branch, for plotting: three equal-length sequences, in the
/// order of travel along each branch, θ reduced to `[0, 2π/3)`.
#[derive(Debug, Clone, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub struct Landscape {
    /// θ of each traced triangle.
    pub theta: Vec<f64>,
    /// δ of each traced triangle.
    pub delta: Vec<f64>,
    /// Branch index of each traced triangle.
    pub branch: Vec<usize>,
}

/// The result of [`plan_2d`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub struct Plan2D {
    /// Every bowl bottom, ranked best first: feasible and within the gripper's limits first,
    /// then feasible outside the limits, then traps within, then traps outside; within a
    /// class, grasps that hold the area centroid ([`Grasp2D::holds_centroid`]) before those
    /// that do not (a grasp in a notch of the outline), then by [`Grasp2D::quality`], then
    /// by smaller δ.
    pub grasps: Vec<Grasp2D>,
    /// The δ(θ) landscape.
    pub landscape: Landscape,
    /// Number of branches of inscribed triangles.
    pub branches: usize,
    /// The δ tolerance of [`Grasp2D::theta_range`], in the contour's units: the larger of
    /// [`PlanOptions::flat_tolerance`] times the contour's size and twice the contour's fit
    /// RMS (the outline is not known better than that, so neither is δ).
    pub delta_tolerance: f64,
}

impl Plan2D {
    /// The first feasible grasp within the gripper's limits, if any. `None` means that no
    /// stable grasp exists for this contour and gripper (an answer, not an error).
    pub fn best(&self) -> Option<&Grasp2D> {
        self.grasps.first().filter(|g| g.is_usable())
    }
}

/// Default of [`PlanOptions::min_depth`] (and of every function that takes `min_depth`).
pub const DEFAULT_MIN_DEPTH: f64 = 1e-6;

/// Default of [`PlanOptions::flat_tolerance`].
pub const DEFAULT_FLAT_TOLERANCE: f64 = 1e-5;

/// Options of [`plan_2d_with`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PlanOptions {
    /// Bowls shallower than this (relative to the contour's size, the radius of the circle
    /// of equal area) are merged into their neighbours: they are below the precision of any
    /// real contour and of the spline fit.
    pub min_depth: f64,
    /// Number of evenly spaced seed planes `x1 = s_k` used to discover branches. A branch
    /// is found when any of its three contact parameters crosses a plane; a small branch
    /// (an island) whose three contacts each stay between two neighbouring planes is
    /// missed. More planes cost time linearly.
    pub seed_planes: usize,
    /// More seed planes where the contour turns fast: one wherever its tangent has turned
    /// by this angle (radians) since the last plane; 0 adds none. Islands of small
    /// triangles live where the outline bends sharply (corners, bumps, notches), so this
    /// finds them at a fraction of the cost of more even planes.
    pub turn_per_plane: f64,
    /// Cap on continuation steps over all branches.
    pub max_steps: usize,
    /// δ differences below this, relative to the contour's size, count as equal when
    /// [`Grasp2D::theta_range`] is measured (see [`Plan2D::delta_tolerance`]).
    pub flat_tolerance: f64,
}

impl Default for PlanOptions {
    fn default() -> Self {
        Self {
            min_depth: DEFAULT_MIN_DEPTH,
            seed_planes: 32,
            turn_per_plane: 0.3,
            max_steps: 2_000_000,
            flat_tolerance: DEFAULT_FLAT_TOLERANCE,
        }
    }
}

impl PlanOptions {
    /// Checks the options (the planners do it first).
    ///
    /// # Errors
    /// [`Error::Parameter`] for a negative or non-finite `min_depth`, `turn_per_plane` or
    /// `flat_tolerance`, or fewer than 4 `seed_planes`.
    pub fn validate(&self) -> Result<()> {
        if !(self.min_depth.is_finite() && self.min_depth >= 0.0) {
            return Err(Error::param(
                "min_depth",
                format!("must be finite and >= 0, got {}", self.min_depth),
            ));
        }
        if !(self.turn_per_plane.is_finite() && self.turn_per_plane >= 0.0) {
            return Err(Error::param(
                "turn_per_plane",
                format!("must be finite and >= 0, got {}", self.turn_per_plane),
            ));
        }
        if self.seed_planes < 4 {
            return Err(Error::param(
                "seed_planes",
                format!("must be at least 4, got {}", self.seed_planes),
            ));
        }
        if !(self.flat_tolerance.is_finite() && self.flat_tolerance >= 0.0) {
            return Err(Error::param(
                "flat_tolerance",
                format!("must be finite and >= 0, got {}", self.flat_tolerance),
            ));
        }
        Ok(())
    }
}
