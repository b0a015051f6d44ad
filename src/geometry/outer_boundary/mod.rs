//! The outer boundary of an arrangement of segments: the boundary of its unbounded face,
//! walked counter-clockwise. It serves two stages: the outward offset of a contour by the
//! finger radius (whose swallowtails and pockets must go) and the silhouette of a mesh (the
//! boundary of the union of its projected triangles). No crate computes this for arbitrary
//! segment soups without building full polygon booleans, so it is written here.
//!
//! One walk around the outer face, on segments on an integer grid (`|x|, |y| ≤ 2^40`), every
//! decision the exact sign of an integer expression, so degenerate input (collinear
//! overlaps, T-junctions, several segments through one point, the swallowtails of an offset)
//! cannot lead the walk off the outer face:
//! - `exact::outer_cycles` arranges every segment; `walk::walk_outer_cycles` computes only
//!   what the walk meets and gives the same cycles (the silhouette of a large mesh).
//! - [`outer_boundary`] (`points`): floating-point segments in and out (the finger offset's
//!   sampled curve): the end points go on the grid of their box, the outline's coordinates
//!   come from the unrounded input (end points as given, crossings of the unrounded
//!   segments), so no vertex moves by a rounding. The silhouette does the same with the
//!   mesh's projected vertices.

pub(crate) mod exact;
mod points;
pub(crate) mod walk;

pub use points::outer_boundary;
pub(crate) use points::{crossing, Snap};
