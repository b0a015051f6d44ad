//! # graspar_rs
//!
//! Stable grasps of unknown objects for a three-finger parallel gripper guided by a camera,
//! after "A Vision-based Grasping Strategy for the Mineral Sorting" (attractive regions).
//!
//! The modules are stages, listed in order; each uses only the stages before it:
//!
//! 1. [`error`]: the one error type of the crate.
//! 2. [`geometry`]: the base layer — vectors, angle wrapping, polygon predicates, a segment
//!    grid, the outer boundary of an arrangement of segments (floating-point and exact).
//! 3. [`spline`]: uniform periodic cubic B-splines, their evaluation and least-squares fit.
//! 4. [`contour`]: the object's contour as a counter-clockwise periodic cubic B-spline
//!    ([`Contour::from_points`]), its fit ladder and its outward offset by a finger radius.
//! 5. The two pure sources of contours: [`vision`] (a camera image or a binary mask to
//!    contours, [`Contour::from_image`]) and [`mesh`] (a triangle mesh, its exact orthographic
//!    [`silhouette()`] along Z_g and the rim depth).
//! 6. [`gripper`]: the three-finger gripper's limits and finger radius.
//! 7. [`grasp2d`]: equilateral triangles inscribed in the contour, the opening radius δ over
//!    the orientation θ, every bowl of that landscape, its class (feasible attractive region or
//!    trap) and its rank ([`plan_2d`]).
//! 8. [`grasp3d`]: three rim contacts, the grasp and contact matrices, the rotation
//!    programme for the viewpoint ([`rotation_step`]) and the exact slope of δ
//!    ([`delta_gradient`]).
//! 9. [`pipeline`]: an image or a mesh view to a plan ([`plan_image`], [`plan_mask`], every
//!    object of a frame [`plan_frame`], the lift of a 2D grasp to 3D contacts
//!    [`contacts_3d`], a simulated perspective RGB-D camera [`render_rgbd`]) and many inputs
//!    at once ([`batch`]).
//!
//! Frames and signs follow the design note: contours are counter-clockwise with inward
//! normals; finger `i` of a grasp centred at `c` sits at `c + δ (cos(θ + a_i), sin(θ + a_i))`
//! with `a = (π, π/3, −π/3)`.
//!
//! ```
//! use graspar_rs::{Contour, FitOptions, Gripper, plan_2d};
//!
//! // an egg-shaped contour
//! let pts: Vec<[f64; 2]> = (0..200)
//!     .map(|k| {
//!         let t = k as f64 / 200.0 * std::f64::consts::TAU;
//!         [2.0 * t.cos() + 0.3 * (2.0 * t).cos(), 1.4 * t.sin()]
//!     })
//!     .collect();
//! let contour = Contour::from_points(&pts, &FitOptions::default())?;
//! let gripper = Gripper::new(3.0, 0.5, 0.0)?;
//! let plan = plan_2d(&contour, &gripper)?;
//! let best = plan.best().expect("an egg has a stable grasp");
//! assert!(best.delta > 0.5 && best.delta < 3.0);
//! # Ok::<(), graspar_rs::Error>(())
//! ```
#![warn(missing_docs)]
// No panics on user input: core code returns errors instead of unwrapping (tests may unwrap).
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

// The stages, each importing only those above it (`tests/layering.rs` checks it).
pub mod error;

pub mod geometry;

pub mod spline;

pub mod contour;

// the two pure sources of contours, side by side
pub mod mesh;
pub mod vision;

pub mod gripper;

pub mod grasp2d;

pub mod grasp3d;

pub mod pipeline;

#[cfg(feature = "python")]
mod python;

/// The nalgebra this crate's API uses (vectors of contours, contacts and matrices): use it
/// through this path to stay on the same version.
pub use nalgebra;

pub use contour::Contour;
pub use error::{Error, ErrorCategory, Result};
pub use geometry::polygon;
pub use geometry::{Vec2, Vec3};
pub use grasp2d::{
    algorithm1, concurrency, finger_positions, largest_gap, min_triangle_on_lines, plan_2d,
    plan_2d_with, translational_escape, Grasp2D, GraspKind, Landscape, LineTriangle, Plan2D,
    PlanOptions, THETA_PERIOD,
};
pub use grasp3d::Contacts3D;
pub use grasp3d::{
    delta_gradient, rotation_step, Closing, RotationOptions, RotationSolver, RotationStatus,
    RotationStep, SolverSettings, TwistOrigin,
};
pub use gripper::Gripper;
pub use mesh::{silhouette, Mesh, MeshReport, RimPoint, Silhouette};
pub use pipeline::batch;
pub use pipeline::{
    contacts_3d, contacts_at_depths, plan_2d_batch, plan_2d_batch_with_threads, plan_frame,
    plan_image, plan_image_batch, plan_mask, plan_mask_batch, render_rgbd, RgbdImage, RgbdOptions,
};
pub use spline::{FitOptions, PeriodicSpline};
pub use vision::{
    grey_levels, objects_from_image, objects_from_labels, objects_from_mask, CameraModel, Frame,
    GreyLevels, ImageObject, ImageView, PixelFrame, Rejected, Rejection, Segmentation,
    VisionOptions,
};

/// The README's Rust example, compiled and run as a doc test.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
