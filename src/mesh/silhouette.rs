//! The silhouette of a mesh seen along Z_g: the outer boundary of the union of all its
//! projected triangles (orthographic view, as in the paper).
//!
//! Only some edges can lie on that boundary: an edge whose adjacent triangles (those with
//! non-zero projected area) do not cover both of its sides in the projection — boundary
//! edges of open meshes, fold (contour-generator) edges, and edges of non-manifold fans.
//! Across any other edge the union is locally a full disc, and a vertex none of whose edges
//! qualify is surrounded by its own triangles. These candidate edges contain the union's
//! boundary and lie inside the union, so the unbounded face of their arrangement is the
//! unbounded face of the complement of the union: walking it gives the outline without
//! ever computing the union itself. The candidates come from the mesh's edge topology (built
//! once per mesh) with one orientation sign per triangle, linear in the triangles.
//!
//! A smooth mesh has a few hundred candidates, and their full arrangement is cheap. A rough
//! one (crushed rock, needles) has fold edges everywhere — a third of all edges on a jagged
//! rock — crossing each other by the thousand, and the full arrangement grew with the square
//! of their number. From 256 candidates on, the outer boundary is walked on
//! demand instead (`geometry::outer_boundary::walk`), computing only the crossings on it, from the
//! lowest candidate point of each set of triangles joined by shared corners. Both give the
//! same outline, vertex for vertex.
//!
//! Projected coordinates are put on an integer grid of 2⁻⁴⁰ of the projection's extent,
//! and every decision (triangle orientation, candidate test, arrangement) is exact on that
//! grid; the outline's coordinates are then taken from the unrounded projection (mesh
//! vertices, and crossings of unrounded mesh edges), so they are exact to rounding.

use super::trimesh::Mesh;
use crate::contour::Contour;
use crate::error::{Error, Result};
use crate::geometry::outer_boundary::exact::{outer_cycles, Origin};
use crate::geometry::outer_boundary::walk::{walk_outer_cycles, Layout, Segments};
use crate::geometry::outer_boundary::{crossing, Snap};
use crate::geometry::polygon::signed_area;
use crate::geometry::Vec2;
use crate::geometry::Vec3;
use crate::spline::FitOptions;
use nalgebra::Matrix3;

/// The silhouette of a mesh in a view: the counter-clockwise outline, with, for every
/// outline segment, the mesh edges it lies on (for the rim depth, see
/// [`Silhouette::depth_at`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Silhouette {
    pub(crate) outline: Vec<Vec2>,
    /// `rim[sources[offsets[k]..offsets[k + 1]]]` are the mesh edges under outline segment `k`
    pub(crate) offsets: Vec<u32>,
    pub(crate) sources: Vec<u32>,
    /// end points of mesh edges in the gripper frame
    pub(crate) rim: Vec<[Vec3; 2]>,
    pub(crate) pieces: usize,
    pub(crate) area: f64,
    pub(crate) rotation: Matrix3<f64>,
    pub(crate) candidates: usize,
}

impl Silhouette {
    /// The outline: counter-clockwise outer boundary of the union of the projected
    /// triangles, without a repeated closing point. Consecutive vertices may be collinear
    /// (where mesh edges meet or cross along the outline).
    pub fn outline(&self) -> &[Vec2] {
        &self.outline
    }

    /// Area enclosed by the outline.
    pub fn area(&self) -> f64 {
        self.area
    }

    /// Number of separate pieces of the projection (outer boundaries not nested inside
    /// another). The outline is the boundary of the largest by area; when this is more than
    /// one, the others are left out.
    pub fn pieces(&self) -> usize {
        self.pieces
    }

    /// The rotation from the object frame to the gripper frame this view was taken with.
    pub fn rotation(&self) -> &Matrix3<f64> {
        &self.rotation
    }

    /// Number of candidate edges (mesh edges that can lie on the outline) in this view.
    pub fn candidate_edges(&self) -> usize {
        self.candidates
    }

    /// Checks a silhouette put together from saved parts: finite coordinates, at least three
    /// outline vertices, `offsets` running from 0 to `sources.len()` without falling, every
    /// source a rim edge, a finite rotation, a positive area and at least one piece.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::Parameter`] naming the part that is wrong.
    #[cfg_attr(not(feature = "python"), allow(dead_code))] // restores saved Python objects
    pub(crate) fn validated(self) -> Result<Self> {
        let bad = |name: &str, what: String| Err(Error::param(name, what));
        if self.outline.len() < 3 {
            return bad(
                "outline",
                format!("needs at least 3 points, got {}", self.outline.len()),
            );
        }
        if let Some(i) = self
            .outline
            .iter()
            .position(|p| !(p.x.is_finite() && p.y.is_finite()))
        {
            return Err(Error::non_finite("outline", i));
        }
        if let Some(i) = self
            .rim
            .iter()
            .position(|e| !e.iter().all(|p| p.iter().all(|c| c.is_finite())))
        {
            return Err(Error::non_finite("rim", i));
        }
        if self.offsets.len() != self.outline.len() + 1 {
            return bad(
                "offsets",
                format!(
                    "needs one more entry than the outline's {} points, got {}",
                    self.outline.len(),
                    self.offsets.len()
                ),
            );
        }
        if self.offsets[0] != 0
            || self.offsets.windows(2).any(|w| w[1] < w[0])
            || self.offsets.last().map(|&o| o as usize) != Some(self.sources.len())
        {
            return bad(
                "offsets",
                format!("must rise from 0 to the {} sources", self.sources.len()),
            );
        }
        if let Some(&s) = self.sources.iter().find(|&&s| s as usize >= self.rim.len()) {
            return bad(
                "sources",
                format!("{s} is not one of the {} rim edges", self.rim.len()),
            );
        }
        if !self.rotation.iter().all(|c| c.is_finite()) {
            return Err(Error::non_finite("rotation", 0));
        }
        if !(self.area > 0.0 && self.area.is_finite()) {
            return bad("area", format!("must be finite and > 0, got {}", self.area));
        }
        if self.pieces == 0 {
            return bad("pieces", "must be at least 1".into());
        }
        Ok(self)
    }

    /// Radius of the circle with the outline's area.
    pub fn size(&self) -> f64 {
        (self.area / std::f64::consts::PI).sqrt()
    }

    /// The [`Contour`] fitted to the outline.
    ///
    /// An outline with few vertices (a polyhedron's) is a poor sample of its own curve for
    /// the least-squares fit: the spline would cut its corners by a large fraction of the
    /// size. So every edge longer than `perimeter / OUTLINE_SAMPLES` is subdivided evenly
    /// first; the outline's own vertices are kept. Dense outlines are fitted as they are.
    /// A spline can ring into a tiny loop at a sharp corner: the fit then climbs
    /// [`Contour::from_points`]' smoothing ladder until it is simple.
    ///
    /// # Errors
    /// As [`Contour::from_points`]; an outline that touches itself at a vertex (two pieces
    /// meeting at one point) is [`Error::SelfIntersecting`].
    pub fn contour(&self, options: &FitOptions) -> Result<Contour> {
        Contour::fit_outline(&self.fit_points(), options, None)
    }

    /// The points [`Silhouette::contour`] fits: the outline with long edges subdivided.
    pub fn fit_points(&self) -> Vec<[f64; 2]> {
        let k = self.outline.len();
        let edge = |i: usize| self.outline[(i + 1) % k] - self.outline[i];
        let perimeter: f64 = (0..k).map(|i| edge(i).norm()).sum();
        let h = perimeter / OUTLINE_SAMPLES as f64;
        let mut pts: Vec<[f64; 2]> = Vec::with_capacity(k + OUTLINE_SAMPLES);
        for i in 0..k {
            let (p, e) = (self.outline[i], edge(i));
            let pieces = if h > 0.0 && h.is_finite() {
                // bounded: the pieces of all edges add up to at most k + OUTLINE_SAMPLES
                ((e.norm() / h).ceil() as usize).clamp(1, OUTLINE_SAMPLES)
            } else {
                1
            };
            for j in 0..pieces {
                let q = p + e * (j as f64 / pieces as f64);
                pts.push([q.x, q.y]);
            }
        }
        pts
    }
}

/// Subdivision of long outline edges before the fit (see [`Silhouette::contour`]).
pub const OUTLINE_SAMPLES: usize = 256;

/// Checks that `r` is a rotation: finite, orthonormal and with determinant +1, within 1e-6.
///
/// # Errors
/// [`Error::NonFinite`] or [`Error::Parameter`] naming `rotation`.
pub fn check_rotation(r: &Matrix3<f64>) -> Result<()> {
    if let Some(i) = r.iter().position(|c| !c.is_finite()) {
        return Err(Error::non_finite("rotation", i));
    }
    let err = (r.transpose() * r - Matrix3::identity()).abs().max();
    if err > 1e-6 {
        return Err(Error::param(
            "rotation",
            format!("must be orthonormal (|RᵀR − I| = {err:.3e} > 1e-6)"),
        ));
    }
    let det = r.determinant();
    if (det - 1.0).abs() > 1e-6 {
        return Err(Error::param(
            "rotation",
            format!("must have determinant +1 (a rotation, not a reflection), got {det:.6}"),
        ));
    }
    Ok(())
}

/// Sign of the orientation of three grid points: a floating-point filter, then `i128`.
#[inline]
fn orient_sign(a: [i64; 2], b: [i64; 2], c: [i64; 2]) -> i8 {
    let (ux, uy) = ((b[0] - a[0]) as f64, (b[1] - a[1]) as f64);
    let (vx, vy) = ((c[0] - a[0]) as f64, (c[1] - a[1]) as f64);
    let (p, q) = (ux * vy, uy * vx);
    let det = p - q;
    // the differences are exact (|·| < 2^53); the products are rounded once each
    if det.abs() > 1e-15 * (p.abs() + q.abs()) {
        return if det > 0.0 { 1 } else { -1 };
    }
    let d = (b[0] - a[0]) as i128 * (c[1] - a[1]) as i128
        - (b[1] - a[1]) as i128 * (c[0] - a[0]) as i128;
    d.signum() as i8
}

fn inside(poly: &[Vec2], p: Vec2) -> bool {
    let mut c = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
            c = !c;
        }
    }
    c
}

/// The silhouette of `mesh` seen along Z_g, `rotation` taking object coordinates to gripper
/// coordinates (`p_g = R p`).
///
/// Triangles seen edge-on (zero projected area on the grid) cover nothing and are ignored.
/// Open and non-manifold meshes are fine: the outline is that of whatever triangles there
/// are. If the projection falls apart into several pieces, the outline is the largest and
/// [`Silhouette::pieces`] says how many there were.
///
/// # Errors
/// [`Error::NonFinite`] or [`Error::Parameter`] for a rotation that is not one (see
/// [`check_rotation`]); [`Error::ZeroProjectedArea`] if no triangle covers any area;
/// [`Error::Numerical`] if the outer-boundary walk fails (a bug, not a property of the
/// input).
pub fn silhouette(mesh: &Mesh, rotation: &Matrix3<f64>) -> Result<Silhouette> {
    silhouette_walked_from(mesh, rotation, WALK_MIN_SEGMENTS)
}

/// [`silhouette`], the outer boundary walked on demand from `walk_min` candidate edges on
/// (the full arrangement below).
fn silhouette_walked_from(
    mesh: &Mesh,
    rotation: &Matrix3<f64>,
    walk_min: usize,
) -> Result<Silhouette> {
    check_rotation(rotation)?;
    let r = rotation;
    let verts = mesh.vertices();
    // projection onto the gripper plane (computed again where needed rather than stored:
    // the same expression gives the same bits), and its bounding box
    let (rx, ry) = (
        [r[(0, 0)], r[(0, 1)], r[(0, 2)]],
        [r[(1, 0)], r[(1, 1)], r[(1, 2)]],
    );
    let project = |p: &[f64; 3]| -> [f64; 2] {
        [
            rx[0] * p[0] + rx[1] * p[1] + rx[2] * p[2],
            ry[0] * p[0] + ry[1] * p[1] + ry[2] * p[2],
        ]
    };
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in verts {
        let q = project(p);
        for k in 0..2 {
            lo[k] = lo[k].min(q[k]);
            hi[k] = hi[k].max(q[k]);
        }
    }
    // the integer grid of the exact walk (|q| <= 2^40)
    let snap = Snap::of_box(lo, hi).ok_or(Error::ZeroProjectedArea)?;
    let grid: Vec<[i64; 2]> = verts
        .iter()
        .map(|p| {
            let q = project(p);
            snap.point(q[0], q[1])
        })
        .collect();
    // orientation of every triangle in the projection
    let faces = mesh.faces();
    let sign: Vec<i8> = faces
        .iter()
        .map(|t| {
            orient_sign(
                grid[t[0] as usize],
                grid[t[1] as usize],
                grid[t[2] as usize],
            )
        })
        .collect();
    if sign.iter().all(|&s| s == 0) {
        return Err(Error::ZeroProjectedArea);
    }
    // candidate edges: covered on one side only (by triangles of non-zero projected area);
    // an entry `face << 1 | forward` covers the left of the edge when the triangle is
    // counter-clockwise and runs along it, or clockwise and runs against it
    let topo = mesh.topology();
    let side = |fe: u32| -> i8 {
        let s = sign[(fe >> 1) as usize];
        if fe & 1 == 1 {
            s
        } else {
            -s
        }
    };
    let mut edge_of: Vec<u32> = Vec::with_capacity(topo.pairs.len() / 2 + topo.others.len());
    // both sides covered (a = -b != 0), or neither triangle counts: a + b = 0. A third of
    // the edges of a rough mesh are candidates, at random: without branches, in blocks
    let mut block = [0u32; 64];
    for pairs in topo.pairs.chunks(64) {
        let mut n = 0;
        for &[e, f1, f2] in pairs {
            block[n] = e;
            n += (side(f1) + side(f2) != 0) as usize;
        }
        edge_of.extend_from_slice(&block[..n]);
    }
    for (k, &e) in topo.others.iter().enumerate() {
        let faces =
            &topo.other_faces[topo.other_offsets[k] as usize..topo.other_offsets[k + 1] as usize];
        let (mut left, mut right) = (false, false);
        for &fe in faces {
            match side(fe) {
                1 => left = true,
                -1 => right = true,
                _ => {}
            }
        }
        if left != right {
            edge_of.push(e);
        }
    }
    let cycles = if edge_of.len() < walk_min {
        let segs: Vec<([i64; 2], [i64; 2])> = edge_of
            .iter()
            .map(|&e| {
                let [a, b] = topo.ends[e as usize];
                (grid[a as usize], grid[b as usize])
            })
            .collect();
        outer_cycles(&segs)
    } else {
        // the grid is monotonic: the box of all vertices on it
        let bounds = (snap.point(lo[0], lo[1]), snap.point(hi[0], hi[1]));
        let (ends, starts, layout) = walk_segments(mesh, &sign, &edge_of, &grid, bounds);
        let segs = Segments {
            points: &grid,
            ends: &ends,
        };
        layout.and_then(|l| walk_outer_cycles(segs, l, &starts))
    };
    let cycles = cycles.ok_or_else(|| {
        Error::numerical(
            "silhouette",
            "the walk around the outer boundary did not close",
        )
    })?;
    // unrounded coordinates
    let at = |v: u32| {
        let q = project(&verts[v as usize]);
        Vec2::new(q[0], q[1])
    };
    let seg_xy = |i: u32| -> (Vec2, Vec2) {
        let [a, b] = topo.ends[edge_of[i as usize] as usize];
        (at(a), at(b))
    };
    let polys: Vec<Vec<Vec2>> = cycles
        .iter()
        .map(|c| {
            c.vertices
                .iter()
                .map(|o| match *o {
                    Origin::End(i, second) => {
                        let (a, b) = seg_xy(i);
                        if second {
                            b
                        } else {
                            a
                        }
                    }
                    Origin::Cross(i, j) => {
                        let (a, b) = seg_xy(i);
                        let (c, d) = seg_xy(j);
                        crossing(a, b, c, d)
                    }
                })
                .collect()
        })
        .collect();
    let areas: Vec<f64> = polys.iter().map(|p| signed_area(p)).collect();
    let mut order: Vec<usize> = (0..polys.len()).filter(|&k| areas[k] > 0.0).collect();
    order.sort_by(|&a, &b| areas[b].total_cmp(&areas[a]));
    let Some(&best) = order.first() else {
        return Err(Error::ZeroProjectedArea);
    };
    let mut kept: Vec<usize> = Vec::new();
    for &k in &order {
        if !kept.iter().any(|&j| inside(&polys[j], polys[k][0])) {
            kept.push(k);
        }
    }
    // mesh edges under the chosen outline
    let cycle = &cycles[best];
    let (outline, offsets, edge_sources) =
        remove_spikes(&polys[best], &cycle.offsets, &cycle.sources);
    let mut rim: Vec<[Vec3; 2]> = Vec::new();
    // per candidate, its number among the rim edges (in the order first met), or u32::MAX
    let mut rim_id: Vec<u32> = vec![u32::MAX; edge_of.len()];
    let mut sources: Vec<u32> = Vec::with_capacity(edge_sources.len());
    for &s in &edge_sources {
        let id = &mut rim_id[s as usize];
        if *id == u32::MAX {
            let [a, b] = topo.ends[edge_of[s as usize] as usize];
            let p3 = |v: u32| {
                let p = verts[v as usize];
                r * Vec3::new(p[0], p[1], p[2])
            };
            rim.push([p3(a), p3(b)]);
            *id = (rim.len() - 1) as u32;
        }
        sources.push(*id);
    }
    Ok(Silhouette {
        outline,
        offsets,
        sources,
        rim,
        pieces: kept.len(),
        area: areas[best],
        rotation: *rotation,
        candidates: edge_of.len(),
    })
}

/// From this many candidate edges on, the outer boundary is walked on demand
/// ([`walk_outer_cycles`]) rather than taken from the arrangement of all candidates: the
/// two agree, and below this size the full arrangement is as fast.
pub(crate) const WALK_MIN_SEGMENTS: usize = 256;

/// The candidate segments as pairs of vertices (of `grid`), with, gathered in the same pass,
/// where the walks start and the segments' [`Layout`] for the walk's grid (laid out from
/// `bounds`, a box holding every vertex on the grid, and the lengths of a sample of the
/// candidates; `None` if it cannot be). The starts are the lowest-then-leftmost candidate end
/// point of each set of triangles (of non-zero projected area) joined by shared corners. Each
/// such set projects to a connected part of the union, so the lowest point of every piece of
/// the projection is one of these points.
#[allow(clippy::type_complexity)]
fn walk_segments(
    mesh: &Mesh,
    sign: &[i8],
    edge_of: &[u32],
    grid: &[[i64; 2]],
    bounds: ([i64; 2], [i64; 2]),
) -> (Vec<[u32; 2]>, Vec<[i64; 2]>, Option<Layout>) {
    let per_view;
    let (comp, n) = if sign.contains(&0) {
        // triangles seen edge-on cover nothing and may be all that joins two parts
        per_view = mesh.vertex_components_of(|f| sign[f] != 0);
        (per_view.0.as_slice(), per_view.1)
    } else {
        mesh.vertex_components()
    };
    let topo = mesh.topology();
    let seg = |e: u32| {
        let [v, w] = topo.ends[e as usize];
        (grid[v as usize], grid[w as usize])
    };
    // a few thousand candidates tell the lengths well enough
    let every = (edge_of.len() / LENGTH_SAMPLE).max(1);
    let sample = edge_of.iter().step_by(every).map(|&e| seg(e));
    let mut layout = Layout::new(bounds.0, bounds.1, edge_of.len(), sample);
    let mut low: Vec<Option<[i64; 2]>> = vec![None; n as usize];
    // one part (the usual case): every candidate's end points count, and the lowest then
    // leftmost is the least of one key per point, kept without branches
    let single = n == 1;
    let key = |p: [i64; 2]| ((p[1] as i128) << 64) | ((p[0] as u64) ^ (1 << 63)) as i128;
    let mut least = i128::MAX;
    let ends = edge_of
        .iter()
        .map(|&e| {
            let [v, w] = topo.ends[e as usize];
            let (a, b) = (grid[v as usize], grid[w as usize]);
            if let Some(l) = layout.as_mut() {
                l.add(a, b);
            }
            if single {
                let k = if a != b {
                    key(a).min(key(b))
                } else {
                    i128::MAX
                };
                least = least.min(k);
            } else if a != b {
                if let Some(slot) = comp.get(v as usize).and_then(|&c| low.get_mut(c as usize)) {
                    for p in [a, b] {
                        match slot {
                            Some(q) if (q[1], q[0]) <= (p[1], p[0]) => {}
                            _ => *slot = Some(p),
                        }
                    }
                }
            }
            [v, w]
        })
        .collect();
    if single && least != i128::MAX {
        low[0] = Some([((least as u64) ^ (1 << 63)) as i64, (least >> 64) as i64]);
    }
    (ends, low.into_iter().flatten().collect(), layout)
}

/// About how many candidates [`walk_segments`] measures to lay out the walk's grid.
const LENGTH_SAMPLE: usize = 4096;

/// Sine of the turn below which a reversal of direction at a vertex is a spike of zero width.
const SPIKE_SINE: f64 = 1e-9;

/// Removes repeated vertices and zero-width spikes (the walk going out and back along one
/// line) from a cycle, merging the mesh edges of the segments it joins.
///
/// Why: a face seen exactly edge-on (a cone's base seen from the side) puts many mesh edges on
/// one line. On the integer grid their end points are off that line by a grid unit, so the
/// exact outer boundary there is a zigzag one unit wide, which in the unrounded coordinates is
/// a run of out-and-back spikes along the line. They enclose no area, but a polygon that
/// doubles back on itself is not a simple curve for the fit. One pass with a stack, then the
/// wrap-around: O(n).
fn remove_spikes(
    poly: &[Vec2],
    offsets: &[u32],
    sources: &[u32],
) -> (Vec<Vec2>, Vec<u32>, Vec<u32>) {
    let n = poly.len();
    // the mesh edges of the segment leaving vertex `k`: a range of `sources`
    let seg = |k: usize| -> (u32, u32) {
        match (offsets.get(k), offsets.get(k + 1)) {
            (Some(&a), Some(&b)) if a <= b && b as usize <= sources.len() => (a, b),
            _ => (0, 0),
        }
    };
    let spike = |a: Vec2, b: Vec2, c: Vec2| -> bool {
        let (e1, e2) = (b - a, c - b);
        let cross = e1.x * e2.y - e1.y * e2.x;
        let dot = e1.dot(&e2);
        dot < 0.0 && cross.abs() <= SPIKE_SINE * e1.norm() * e2.norm()
    };
    // stack entries: a vertex and the mesh edges of the segment leaving it, a range of
    // `sources` and those of the segments merged into it (rare: no allocation otherwise)
    struct Entry {
        v: Vec2,
        range: (u32, u32),
        merged: Vec<u32>,
    }
    let merge = |into: &mut Entry, from: Entry| {
        into.merged
            .extend_from_slice(&sources[from.range.0 as usize..from.range.1 as usize]);
        into.merged.extend(from.merged);
    };
    let mut st: Vec<Entry> = Vec::with_capacity(n);
    for (k, &v) in poly.iter().enumerate() {
        let e = Entry {
            v,
            range: seg(k),
            merged: Vec::new(),
        };
        if let Some(last) = st.last_mut() {
            if last.v == v {
                merge(last, e);
                continue;
            }
        }
        while st.len() >= 2 && spike(st[st.len() - 2].v, st[st.len() - 1].v, v) {
            if let Some(t) = st.pop() {
                if let Some(last) = st.last_mut() {
                    merge(last, t);
                }
            }
        }
        st.push(e);
    }
    // the wrap-around: last → first
    loop {
        let m = st.len();
        if m < 4 {
            break;
        }
        if st[m - 1].v == st[0].v || spike(st[m - 2].v, st[m - 1].v, st[0].v) {
            if let Some(t) = st.pop() {
                if let Some(last) = st.last_mut() {
                    merge(last, t);
                }
            }
        } else if spike(st[m - 1].v, st[0].v, st[1].v) {
            let t = st.remove(0);
            if let Some(last) = st.last_mut() {
                merge(last, t);
            }
        } else {
            break;
        }
    }
    if st.len() < 3 {
        // nothing sensible is left: keep the cycle as it was
        return (poly.to_vec(), offsets.to_vec(), sources.to_vec());
    }
    let mut out_offsets = Vec::with_capacity(st.len() + 1);
    let mut out_sources = Vec::with_capacity(sources.len());
    let mut outline = Vec::with_capacity(st.len());
    out_offsets.push(0u32);
    for e in st {
        let first = out_sources.len();
        out_sources.extend_from_slice(&sources[e.range.0 as usize..e.range.1 as usize]);
        out_sources.extend_from_slice(&e.merged);
        let s = &mut out_sources[first..];
        s.sort_unstable();
        // in place, as `Vec::dedup` on the tail
        let mut kept = 0;
        for i in 0..s.len() {
            if kept == 0 || s[i] != s[kept - 1] {
                s[kept] = s[i];
                kept += 1;
            }
        }
        out_sources.truncate(first + kept);
        out_offsets.push(out_sources.len() as u32);
        outline.push(e.v);
    }
    (outline, out_offsets, out_sources)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes;
    use nalgebra::{Rotation3, Unit, Vector3};

    /// The walk and the full arrangement give the same outline, vertex for vertex, and the
    /// same mesh edges under it, on rough and smooth meshes, boxes seen along their axes
    /// (collinear overlaps) and pieces.
    #[test]
    fn walked_and_arranged_outlines_agree() {
        let mut meshes = vec![
            shapes::noisy_sphere(1.0, 8, 0.15, 1).unwrap(),
            shapes::noisy_sphere(1.0, 12, 0.3, 2).unwrap(),
            shapes::spiky_sphere(1.0, 10, 0.08, 1.0, 3).unwrap(),
            shapes::lumpy_sphere(1.0, 10, 8, 0.5, 4).unwrap(),
            shapes::mineral_cone(1.0, 2.0, 0.2, 48).unwrap(),
            shapes::cuboid(1.0, 2.0, 3.0).unwrap(),
        ];
        // two rocks apart: two pieces
        let a = shapes::noisy_sphere(1.0, 6, 0.3, 5).unwrap();
        let mut v = a.vertices().to_vec();
        let mut f = a.faces().to_vec();
        let n = v.len() as u32;
        v.extend(a.vertices().iter().map(|p| [p[0] + 3.0, p[1] * 0.5, p[2]]));
        f.extend(a.faces().iter().map(|t| t.map(|i| i + n)));
        meshes.push(Mesh::new(v, f).unwrap());
        let mut views: Vec<Matrix3<f64>> = (0..4)
            .map(|k| {
                let axis = Unit::new_normalize(Vector3::new(0.3 + k as f64, -0.7, 0.5 * k as f64));
                Rotation3::from_axis_angle(&axis, 0.4 + 0.7 * k as f64).into_inner()
            })
            .collect();
        views.push(Matrix3::identity());
        views.push(
            *Rotation3::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2).matrix(),
        );
        for (m, mesh) in meshes.iter().enumerate() {
            for (k, r) in views.iter().enumerate() {
                let full = silhouette_walked_from(mesh, r, usize::MAX).unwrap();
                let walked = silhouette_walked_from(mesh, r, 0).unwrap();
                let what = format!("mesh {m} view {k}");
                assert_eq!(full.pieces(), walked.pieces(), "{what}");
                assert_eq!(full.outline().len(), walked.outline().len(), "{what}");
                let tol = 1e-12 * mesh.size();
                // the same cycle, possibly from another first vertex
                let o = walked.outline();
                let s = o
                    .iter()
                    .position(|p| (p - full.outline()[0]).norm() <= tol)
                    .unwrap_or_else(|| panic!("{what}: first vertex missing"));
                for (i, p) in full.outline().iter().enumerate() {
                    let q = o[(s + i) % o.len()];
                    assert!((p - q).norm() <= tol, "{what}: vertex {i}: {p} vs {q}");
                }
                assert!(
                    (full.area() - walked.area()).abs() <= 1e-12 * full.area(),
                    "{what}"
                );
                let under = |sil: &Silhouette, i: usize| -> Vec<[u64; 6]> {
                    let mut e: Vec<[u64; 6]> = sil.sources
                        [sil.offsets[i] as usize..sil.offsets[i + 1] as usize]
                        .iter()
                        .map(|&j| {
                            let [a, b] = sil.rim[j as usize];
                            [a.x, a.y, a.z, b.x, b.y, b.z].map(f64::to_bits)
                        })
                        .collect();
                    e.sort_unstable();
                    e
                };
                for i in 0..o.len() {
                    assert_eq!(
                        under(&full, i),
                        under(&walked, (s + i) % o.len()),
                        "{what}: edge {i}"
                    );
                }
            }
        }
    }
}
