//! The manifold of equilateral triangles inscribed in a contour, and its branches.
//!
//! A labelled inscribed triangle is a point `X = (x1, x2, x3)` of the torus of contour
//! parameters with `G(X) = C(x2) − C(x1) − R(60°)(C(x3) − C(x1)) = 0`: finger 2 is finger 3
//! rotated by 60° about finger 1, so going counter-clockwise the fingers are F1 → F3 → F2
//! (design note §2). `G` maps the 3-torus to the plane, so its zero set is a union of closed
//! curves, the *branches*, which we trace by pseudo-arclength continuation.
//!
//! Branches are found from seeds: on a few planes `x1 = s_k`, the contour rotated by 60°
//! about `C(s_k)` is intersected with the contour (the construction of design note §3) and
//! each crossing refined by Newton's method. While a branch is traced, every crossing of any
//! coordinate with a seed plane is matched to that plane's seeds (relabelling the fingers so
//! the crossing coordinate becomes `x1`), which marks them as traced, detects the closing of
//! the loop exactly, and detects branches that map to themselves under relabelling.
//!
//! The cyclic relabelling σ(x1, x2, x3) = (x3, x1, x2) (new finger 1 = old finger 3) maps the
//! manifold to itself and adds 2π/3 to θ.
//!
//! One file per piece: `manifold` (the equation and its Jacobian), `seeds` (seed planes and
//! their triangles), `continuation` (tracing one branch) and `branches` (all of them,
//! [`trace_branches`]).

mod branches;
mod continuation;
mod manifold;
mod seeds;

pub use branches::{trace_branches, Branch, TraceOptions};
pub use continuation::Node;
pub use manifold::{relabel_x, wrap_half, Manifold, X3};
pub use seeds::SeedFinder;
