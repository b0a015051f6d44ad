//! The base layer: plane and space vectors, angle wrapping, a fast floor, polygon predicates,
//! a uniform grid over segments, and the outer boundary of an arrangement of segments. Every
//! stage builds on these; this module imports no stage.

mod angle;
mod floor;
pub(crate) mod grid;
pub(crate) mod outer_boundary;
pub mod polygon;
mod vector;

pub use angle::wrap_half;
pub(crate) use floor::fast_floor;
pub use vector::{Vec2, Vec3};
