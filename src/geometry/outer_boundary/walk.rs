//! The outer boundary of an arrangement of segments, walked on demand: only the vertices and
//! edges met along the walk are ever computed.
//!
//! On a rough mesh most candidate edges of the silhouette are folds deep inside the
//! projection, crossing each other by the thousand; the full arrangement
//! ([`super::exact::outer_cycles`]) computes every one of those crossings, and its cost
//! grew with their square. The outer boundary needs only the crossings on it. The walk keeps
//! the unbounded face on its right: at a vertex it takes the first edge counter-clockwise
//! from the one it came along (the sharpest right turn), and along that edge it looks for the
//! nearest point where another segment meets it, visiting the leaves of a spatial index in
//! order along the segment and stopping at the first leaf beyond the nearest meeting found.
//! The index ([`SegmentGrid`]) is a cheap coarse grid over all segments with a quadtree below
//! each coarse cell that is listed only where a walk goes, so a walk costs the segments near
//! its path, whatever the number of crossings elsewhere.
//!
//! On a rough mesh those segments are many (a third of a jagged rock's edges are candidates,
//! long and dense along the outline), and which of them a box or line test keeps is as good
//! as random: the listings and scans are written without data-dependent branches (a test's
//! outcome advances a write position), and the segments are read as pairs of vertices of a
//! shared list, where copies of their coordinates would take four times the memory.
//!
//! Every decision is exact, as in the full arrangement: vertices are rational points
//! `(X/D, Y/D)` with `i128` parts, parameters along a segment are fractions, and each sign is
//! that of an integer expression (products compared in 256 bits); floating point only
//! filters cases far from a tie. So the walk gives the same cycle as the full arrangement,
//! vertex for vertex (a test checks it on random and degenerate inputs).
//!
//! A walk starts at a point known to be the lowest (then leftmost) point of a connected part
//! of the union and arrives there from below, so the face below it is the one walked around:
//! the unbounded face if nothing lies below; otherwise the walk closes clockwise (negative
//! area) or nests inside another, and the caller drops it.

use super::exact::{cmp_frac, cmp_products, orient, param_on, Cycle, IPoint, Origin};
use crate::geometry::Vec2;
use std::cmp::Ordering;

/// Padding (grid units) of every segment in the cell grids: above the error of a vertex's
/// floating-point position (|x| ≤ 2^40, so below 2^-10) plus truncation to an integer, so the
/// cell found from it lists every segment through the exact vertex.
const PAD: i64 = 2;

/// Segments per coarse cell the grid aims at (on average over the bounding box), unless
/// segments are longer than such cells.
const SEGMENTS_PER_CELL: f64 = 64.0;

/// The share of segments that fit in a coarse cell (listed once, by the cell of their lower
/// left corner); the longer ones are listed in every coarse cell they meet.
const SHORT_SHARE: f64 = 0.7;

/// A node of the lazy quadtree below a coarse cell with at most this many segments is a
/// leaf.
const LEAF: u32 = 32;

/// Margin (grid units) around a coarse cell within which a short segment from a
/// neighbouring cell is considered for its quadtree root: above the padding and the
/// rounding of [`Lattice::cover`], so that every long segment listed in a cell is within it.
const ROOT_MARGIN: i64 = 3 * PAD;

/// Depth limit of the quadtree below a coarse cell.
const MAX_DEPTH: u32 = 4;

/// Square cells of `2^shift` grid units from `(x0, y0)`, `nx × ny` of them. A power of two,
/// so that cells are found from the integer coordinates with a shift.
#[derive(Debug, Clone, Copy)]
struct Lattice {
    x0: i64,
    y0: i64,
    shift: u32,
    nx: usize,
    ny: usize,
}

impl Lattice {
    #[inline(always)]
    fn col(&self, x: i64) -> usize {
        (((x - self.x0).max(0) >> self.shift) as usize).min(self.nx - 1)
    }

    #[inline(always)]
    fn row(&self, y: i64) -> usize {
        (((y - self.y0).max(0) >> self.shift) as usize).min(self.ny - 1)
    }

    /// Calls `f(row, col)` for every cell within [`PAD`] of segment `a b` with
    /// `c_lo ≤ col ≤ c_hi`, `r_lo ≤ row ≤ r_hi`. (Plain comparisons and `while` loops: this
    /// runs for every listing of every segment.)
    #[inline(always)]
    fn cover(&self, a: IPoint, b: IPoint, clip: [usize; 4], mut f: impl FnMut(usize, usize)) {
        let [c_lo, c_hi, r_lo, r_hi] = clip;
        let (a, b) = if a[1] <= b[1] { (a, b) } else { (b, a) };
        let (xl, xh) = if a[0] < b[0] {
            (a[0], b[0])
        } else {
            (b[0], a[0])
        };
        let (c0, c1) = (self.col(xl - PAD).max(c_lo), self.col(xh + PAD).min(c_hi));
        let (r0, r1) = (
            self.row(a[1] - PAD).max(r_lo),
            self.row(b[1] + PAD).min(r_hi),
        );
        if c0 > c1 || r0 > r1 {
            return;
        }
        if r0 == r1 || c0 == c1 || (r1 - r0 == 1 && c1 - c0 == 1) || a[1] == b[1] {
            // one row or column, at most two of both, or a horizontal segment: every cell
            // of the box
            let mut r = r0;
            while r <= r1 {
                let mut c = c0;
                while c <= c1 {
                    f(r, c);
                    c += 1;
                }
                r += 1;
            }
            return;
        }
        // per row, the x range of the segment in the row's band widened by the padding
        let slope = (b[0] - a[0]) as f64 / (b[1] - a[1]) as f64;
        let (ax, ay, by) = (a[0] as f64, a[1] as f64, b[1] as f64);
        let pad = PAD as f64;
        let x_at = |y: f64| ax + (y - ay) * slope;
        let mut r = r0;
        while r <= r1 {
            let y = (self.y0 + ((r as i64) << self.shift)) as f64;
            let y_next = (self.y0 + ((r as i64 + 1) << self.shift)) as f64;
            let lo = if y - pad > ay { y - pad } else { ay };
            let hi = if y_next + pad < by { y_next + pad } else { by };
            let (x1, x2) = (x_at(lo), x_at(hi));
            let (xl, xh) = if x1 < x2 { (x1, x2) } else { (x2, x1) };
            let c0 = self.col(xl as i64 - PAD).max(c_lo);
            let c1 = self.col(xh as i64 + 1 + PAD).min(c_hi);
            let mut c = c0;
            while c <= c1 {
                f(r, c);
                c += 1;
            }
            r += 1;
        }
    }
}

/// Segments listed per cell, in levels. Coarse cells hold each segment no longer than a
/// cell once, in the cell of its lower left corner (so it lies in that cell and the next
/// ones up and right), and each longer segment in every cell it meets: cheap to build for
/// all segments, each placed as it is made ([`Layout`]). Below each coarse cell, a quadtree
/// lists the segments within [`PAD`] of each node; a node is listed, from its parent's list,
/// only when a walk first comes into it, and split until it holds at most [`LEAF`]
/// segments. On a rough mesh the segments are long and many, dense along the outer
/// boundary, and a walk materialises only the thin strip of nodes it passes through.
struct SegmentGrid {
    coarse: Lattice,
    /// short segments by the coarse cell of their lower left corner (compressed rows), and
    /// whether each reaches into the next cell right (bit 0) and up (bit 1)
    start: Vec<u32>,
    items: Vec<u32>,
    reach: Vec<u8>,
    /// long segments in every coarse cell they meet (compressed rows)
    long_start: Vec<u32>,
    long_items: Vec<u32>,
    /// per coarse cell, its quadtree root in `nodes`, or `u32::MAX`
    root: Vec<u32>,
    nodes: Vec<Node>,
    /// the leaf found last (`u32::MAX`: none yet)
    last: u32,
    /// the nodes' lists: segment numbers, and their padded boxes widened to `f32`
    /// ([`box32`]; scans reject by box from contiguous memory)
    ids: Vec<u32>,
    boxes: Vec<[f32; 4]>,
    /// per list entry of a node that has been split, the quadrants its segment may meet
    /// (bit q)
    quad: Vec<u8>,
    /// positions in a list, reused: the segments a root or a split tests further
    crossing: Vec<u32>,
}

/// A quadtree node: the square `[x0, x0 + 2^shift) × [y0, y0 + 2^shift)`, its list
/// `ids[lo..hi]`, and, if it is split, its children (`u32::MAX`: not listed yet).
#[derive(Debug, Clone, Copy)]
struct Node {
    x0: i64,
    y0: i64,
    shift: u32,
    depth: u32,
    lo: u32,
    hi: u32,
    split: bool,
    /// whether `quad` holds the quadrants of this node's segments
    classified: bool,
    child: [u32; 4],
}

/// Whether the line of a segment with direction `(dx, dy)` may come within [`PAD`] of a
/// square of half width `r` (its padding included) whose centre is `(ux, uy)` from the
/// segment's first end point: whether the square's corners are not all on one side of the
/// line by more than the padding. The signed area `d × u` of the centre is compared with
/// that of the farthest corner, `r (|dx| + |dy|)`, plus the padding (a distance of PAD is an
/// area of PAD · length) counted twice and a bound on the rounding. Without branches.
#[inline(always)]
fn line_near_square(dx: f64, dy: f64, ux: f64, uy: f64, r: f64) -> bool {
    let len = dx.abs() + dy.abs();
    let reach = ux.abs() + uy.abs() + 2.0 * r;
    let tol = len * (r + 2.0 * PAD as f64) + 1e-12 * len * reach;
    (dx * uy - dy * ux).abs() <= tol
}

/// Whether segment `a b` (its padded box `bx`) may come within [`PAD`] of the square
/// `[x0, x0 + w) × [y0, y0 + w)`: the padded boxes overlap and, for a segment longer than
/// the square, its line passes near the square ([`line_near_square`]). Without branches:
/// along a list the answer is as good as random.
#[inline]
fn meets_square(a: IPoint, b: IPoint, bx: &[f32; 4], x0: i64, y0: i64, w: i64) -> bool {
    let (qx0, qx1) = ((x0 - PAD) as f32, (x0 + w + PAD) as f32);
    let (qy0, qy1) = ((y0 - PAD) as f32, (y0 + w + PAD) as f32);
    let boxed = !((-bx[2] < qx0) | (bx[0] > qx1) | (-bx[3] < qy0) | (bx[1] > qy1));
    let (dx, dy) = ((b[0] - a[0]) as f64, (b[1] - a[1]) as f64);
    let short = dx.abs().max(dy.abs()) <= w as f64;
    let half = w as f64 * 0.5;
    let (ux, uy) = (
        (x0 as f64 + half) - a[0] as f64,
        (y0 as f64 + half) - a[1] as f64,
    );
    boxed & (short | line_near_square(dx, dy, ux, uy, half + PAD as f64))
}

/// The padded box of segment `a b`, rounded outward to `f32`, as `[x_lo, y_lo, -x_hi,
/// -y_hi]` (so that one comparison of four lanes tells whether it misses a query box, see
/// [`box_misses`]).
#[inline]
fn box32(a: IPoint, b: IPoint) -> [f32; 4] {
    // |x| <= 2^41: the f32 rounding error is below 2^18 <= |x| 2^-23; widen by twice that
    let lo = |v: i64| {
        let x = (v - 2 * PAD) as f64;
        (x - x.abs() * 2.5e-7 - 1.0) as f32
    };
    let hi = |v: i64| {
        let x = (v + 2 * PAD) as f64;
        (x + x.abs() * 2.5e-7 + 1.0) as f32
    };
    [
        lo(a[0].min(b[0])),
        lo(a[1].min(b[1])),
        -hi(a[0].max(b[0])),
        -hi(a[1].max(b[1])),
    ]
}

/// Whether a box from [`box32`] misses a query box from [`query32`]: some lane of the one
/// is above that of the other (no branches: the scans run it on every listed segment).
#[inline(always)]
fn box_misses(b: &[f32; 4], q: &[f32; 4]) -> bool {
    (b[0] > q[0]) | (b[1] > q[1]) | (b[2] > q[2]) | (b[3] > q[3])
}

/// The query box `[lo, hi]` rounded outward to `f32`, as `[x_hi, y_hi, -x_lo, -y_lo]`.
#[inline]
fn query32(lo: Vec2, hi: Vec2) -> [f32; 4] {
    let down = |x: f64| (x - x.abs() * 2.5e-7 - 1.0) as f32;
    let up = |x: f64| (x + x.abs() * 2.5e-7 + 1.0) as f32;
    [up(hi.x), up(hi.y), -down(lo.x), -down(lo.y)]
}

/// Compressed rows from `(row, item)` pairs given by `each`, twice (count, then fill).
fn compressed(
    rows: usize,
    mut each: impl FnMut(&mut dyn FnMut(usize, u32)),
) -> (Vec<u32>, Vec<u32>) {
    let mut start = vec![0u32; rows + 1];
    each(&mut |k, _| start[k + 1] += 1);
    for k in 0..rows {
        start[k + 1] += start[k];
    }
    let mut fill = start.clone();
    let mut items = vec![0u32; start[rows] as usize];
    each(&mut |k, i| {
        items[fill[k] as usize] = i;
        fill[k] += 1;
    });
    (start, items)
}

/// Segments as pairs of points of a shared list (a mesh's vertices on the grid): 8 bytes a
/// segment where their coordinates would take 32, and the walk reads them at random.
#[derive(Clone, Copy)]
pub(crate) struct Segments<'a> {
    pub(crate) points: &'a [IPoint],
    pub(crate) ends: &'a [[u32; 2]],
}

impl Segments<'_> {
    #[inline(always)]
    fn get(&self, u: u32) -> (IPoint, IPoint) {
        let [a, b] = self.ends[u as usize];
        (self.points[a as usize], self.points[b as usize])
    }

    fn len(&self) -> usize {
        self.ends.len()
    }

    fn is_empty(&self) -> bool {
        self.ends.is_empty()
    }
}

/// The walk's coarse grid laid out, and each segment's place in it ([`Layout::add`]),
/// gathered segment after segment where the segments are made: no pass over them of its own.
pub(crate) struct Layout {
    coarse: Lattice,
    /// per row, four interleaved counts: segments of one cell tend to come together, and a
    /// single count would wait on its last increment
    counts: Vec<[u32; 4]>,
    /// per segment, the coarse cell of a short segment's lower left corner, or row `n` (not
    /// listed there) for the long ones, which go apart, and zero-length ones, which no walk
    /// meets; and whether the segment reaches into the next cells right (bit 30) and up
    /// (bit 31) within the margin of the roots' test
    key: Vec<u32>,
    long: Vec<u32>,
    block: [u32; 64],
    in_block: usize,
}

impl Layout {
    /// Coarse cells for `count` segments inside `[lo, hi]`, of which `sample` is a sample
    /// (or all): cells of about [`SEGMENTS_PER_CELL`] segments on average over the box, and
    /// no smaller than the padded extent of [`SHORT_SHARE`] of the sample's segments. `None`
    /// if a coordinate is beyond [`super::exact::COORD_LIMIT`].
    pub(crate) fn new(
        lo: IPoint,
        hi: IPoint,
        count: usize,
        sample: impl Iterator<Item = (IPoint, IPoint)>,
    ) -> Option<Self> {
        let lim = super::exact::COORD_LIMIT;
        if lo[0] < -lim || lo[1] < -lim || hi[0] > lim || hi[1] > lim || lo[0] > hi[0] {
            return None;
        }
        // segments by the bit length of their padded extent
        let mut by_length = [0usize; 64];
        let mut sampled = 0;
        for (a, b) in sample {
            let e = (b[0] - a[0]).abs().max((b[1] - a[1]).abs()) + 2 * PAD;
            by_length[(64 - e.leading_zeros()) as usize & 63] += 1;
            sampled += 1;
        }
        let ext = [
            (hi[0] - lo[0] + 4 * PAD) as f64,
            (hi[1] - lo[1] + 4 * PAD) as f64,
        ];
        let cells = (count as f64 / SEGMENTS_PER_CELL).max(1.0);
        let h = (ext[0] * ext[1] / cells)
            .sqrt()
            .max(ext[0].max(ext[1]) / 1024.0)
            .max(1.0);
        // cells of 2^s hold every extent of bit length <= s
        let mut fit = 0;
        let mut s_len = 0;
        while s_len < 63 && (fit as f64) < SHORT_SHARE * sampled as f64 {
            fit += by_length[s_len];
            s_len += 1;
        }
        let shift = (h.log2().round() as u32)
            .max(s_len.saturating_sub(1) as u32)
            .min(62);
        let (x0, y0) = (lo[0] - 2 * PAD, lo[1] - 2 * PAD);
        let coarse = Lattice {
            x0,
            y0,
            shift,
            nx: ((hi[0] + 2 * PAD - x0) >> shift) as usize + 1,
            ny: ((hi[1] + 2 * PAD - y0) >> shift) as usize + 1,
        };
        Some(Self {
            counts: vec![[0u32; 4]; coarse.nx * coarse.ny + 1],
            coarse,
            key: Vec::with_capacity(count),
            long: Vec::new(),
            block: [0; 64],
            in_block: 0,
        })
    }

    /// The layout of `segs`, from their bounding box and lengths.
    pub(crate) fn of(segs: Segments) -> Option<Self> {
        let all = (0..segs.len() as u32).map(|u| segs.get(u));
        let (mut lo, mut hi) = if segs.is_empty() {
            ([0; 2], [0; 2])
        } else {
            ([i64::MAX; 2], [i64::MIN; 2])
        };
        for (a, b) in all.clone() {
            for k in 0..2 {
                lo[k] = lo[k].min(a[k]).min(b[k]);
                hi[k] = hi[k].max(a[k]).max(b[k]);
            }
        }
        let mut layout = Self::new(lo, hi, segs.len(), all.clone())?;
        for (a, b) in all {
            layout.add(a, b);
        }
        Some(layout)
    }

    /// The next segment's place (inside the box given to [`Layout::new`]); without
    /// branches: long and short ones are mixed at random.
    #[inline(always)]
    pub(crate) fn add(&mut self, a: IPoint, b: IPoint) {
        let c = &self.coarse;
        let (shift, n, nx) = (c.shift, c.nx * c.ny, c.nx);
        let cell = 1i64 << shift;
        let i = self.key.len();
        let (xl, yl) = (a[0].min(b[0]), a[1].min(b[1]));
        let (xh, yh) = (a[0].max(b[0]), a[1].max(b[1]));
        let fits = (xh - xl + 2 * PAD < cell) & (yh - yl + 2 * PAD < cell);
        let length = (a[0] != b[0]) | (a[1] != b[1]);
        // inside the lattice: no clamping
        let (cx, cy) = ((xl - PAD - c.x0) >> shift, (yl - PAD - c.y0) >> shift);
        // a select, not a branch
        let k =
            n ^ ((cy as usize * nx + cx as usize) ^ n) & ((fits & length) as usize).wrapping_neg();
        self.counts[k][i & 3] += 1;
        let right = xh >= c.x0 + ((cx + 1) << shift) - ROOT_MARGIN;
        let up = yh >= c.y0 + ((cy + 1) << shift) - ROOT_MARGIN;
        self.key
            .push(k as u32 | (right as u32) << 30 | (up as u32) << 31);
        self.block[self.in_block] = i as u32;
        self.in_block += (!fits & length) as usize;
        if self.in_block == 64 {
            self.long.extend_from_slice(&self.block);
            self.in_block = 0;
        }
    }
}

impl SegmentGrid {
    /// The grid of `segs` from their `layout`; `None` if there is no segment or the layout
    /// is not theirs.
    fn new(segs: Segments, layout: Layout) -> Option<Self> {
        let Layout {
            coarse,
            counts,
            key,
            mut long,
            block,
            in_block,
        } = layout;
        if segs.is_empty() || key.len() != segs.len() {
            return None;
        }
        long.extend_from_slice(&block[..in_block]);
        let n = coarse.nx * coarse.ny;
        let nx = coarse.nx;
        let mut start = vec![0u32; n + 2];
        for k in 0..=n {
            start[k + 1] = start[k] + counts[k].iter().sum::<u32>();
        }
        let mut fill = start.clone();
        let mut items = vec![0u32; start[n + 1] as usize];
        let mut item_reach = vec![0u8; start[n + 1] as usize];
        for (i, &k) in key.iter().enumerate() {
            let row = (k & ((1 << 30) - 1)) as usize;
            let t = fill[row] as usize;
            items[t] = i as u32;
            item_reach[t] = (k >> 30) as u8;
            fill[row] += 1;
        }
        // row `n` is last: drop it
        items.truncate(start[n] as usize);
        item_reach.truncate(start[n] as usize);
        start.truncate(n + 1);
        let all = [0, coarse.nx - 1, 0, coarse.ny - 1];
        let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(4 * long.len());
        for &i in &long {
            let (a, b) = segs.get(i);
            coarse.cover(a, b, all, |r, c| pairs.push(((r * nx + c) as u32, i)));
        }
        let (long_start, long_items) = compressed(n, |push| {
            for &(k, i) in &pairs {
                push(k as usize, i);
            }
        });
        Some(Self {
            coarse,
            start,
            items,
            reach: item_reach,
            long_start,
            long_items,
            root: vec![u32::MAX; n],
            last: u32::MAX,
            nodes: Vec::with_capacity(1024),
            // the lists along a walk hold up to a few times as many entries as there are
            // segments (memory reserved and not used is not touched)
            ids: Vec::with_capacity(2 * segs.len() + 1024),
            boxes: Vec::with_capacity(2 * segs.len() + 1024),
            quad: Vec::with_capacity(2 * segs.len() + 1024),
            crossing: Vec::new(),
        })
    }

    fn push_node(&mut self, (x0, y0, shift, depth): (i64, i64, u32, u32), lo: usize) -> u32 {
        let hi = self.ids.len();
        self.nodes.push(Node {
            x0,
            y0,
            shift,
            depth,
            lo: lo as u32,
            hi: hi as u32,
            split: (hi - lo) as u32 > LEAF && depth < MAX_DEPTH && shift > 3,
            classified: false,
            child: [u32::MAX; 4],
        });
        (self.nodes.len() - 1) as u32
    }

    /// The quadtree root of coarse cell `k`, listed from the short segments cornered in it
    /// or in the cells below and to the left, and the long ones listed in it.
    fn root_of(&mut self, segs: Segments, k: usize) -> u32 {
        if self.root[k] != u32::MAX {
            return self.root[k];
        }
        let nx = self.coarse.nx;
        let (r, c) = (k / nx, k % nx);
        let shift = self.coarse.shift;
        let x0 = self.coarse.x0 + ((c as i64) << shift);
        let y0 = self.coarse.y0 + ((r as i64) << shift);
        let w = 1i64 << shift;
        // most short segments from the neighbouring cells stop short of this one: the bits
        // of `reach` tell without reading them; the long ones listed in this cell all come
        // within the margin (`Lattice::cover`). Then the box and line test of the others
        // (without branches)
        let mut near = std::mem::take(&mut self.crossing);
        let mut n = 0;
        let total = (self.long_start[k + 1] - self.long_start[k]) as usize
            + (r.saturating_sub(1)..=r)
                .map(|rr| {
                    let j = rr * nx;
                    (self.start[j + c + 1] - self.start[j + c.saturating_sub(1)]) as usize
                })
                .sum::<usize>();
        if near.len() < total {
            near.resize(total, 0);
        }
        // the cell's own short segments come last of the short ones, `near[own..n]`
        let mut own = 0;
        for rr in r.saturating_sub(1)..=r {
            for cc in c.saturating_sub(1)..=c {
                let j = rr * nx + cc;
                let need = (cc < c) as u8 | ((rr < r) as u8) << 1;
                let (t0, t1) = (self.start[j] as usize, self.start[j + 1] as usize);
                own = n;
                for (&u, &bits) in self.items[t0..t1].iter().zip(&self.reach[t0..t1]) {
                    near[n] = u;
                    n += (bits & need == need) as usize;
                }
            }
        }
        let own = own..n;
        for &u in &self.long_items[self.long_start[k] as usize..self.long_start[k + 1] as usize] {
            near[n] = u;
            n += 1;
        }
        let lo = self.ids.len();
        self.ids.resize(lo + n, 0);
        self.boxes.resize(lo + n, [0.0; 4]);
        let mut end = lo;
        for (i, &u) in near[..n].iter().enumerate() {
            let (a, b) = segs.get(u);
            let bx = box32(a, b);
            self.ids[end] = u;
            self.boxes[end] = bx;
            // a short segment cornered in this cell lies in its padded square: kept
            end += (own.contains(&i) || meets_square(a, b, &bx, x0, y0, w)) as usize;
        }
        self.ids.truncate(end);
        self.boxes.truncate(end);
        self.quad.resize(end, 0);
        self.crossing = near;
        let id = self.push_node((x0, y0, shift, 0), lo);
        self.root[k] = id;
        id
    }

    /// The leaf containing the point `(x, y)` (to within the padding): its list and square
    /// `[x0, y0, width]`. Nodes on the way are listed when first needed.
    fn leaf(&mut self, segs: Segments, x: i64, y: i64) -> ((usize, usize), [i64; 3]) {
        // the walk asks for the same leaf several times in a row
        let n = self.nodes.get(self.last as usize).copied();
        if let Some(n) = n.filter(|n| {
            let w = 1i64 << n.shift;
            (x >= n.x0) & (x < n.x0 + w) & (y >= n.y0) & (y < n.y0 + w)
        }) {
            return (
                (n.lo as usize, n.hi as usize),
                [n.x0, n.y0, 1i64 << n.shift],
            );
        }
        let k = self.coarse.row(y) * self.coarse.nx + self.coarse.col(x);
        let mut id = self.root_of(segs, k) as usize;
        loop {
            let n = self.nodes[id];
            if !n.split {
                self.last = id as u32;
                return (
                    (n.lo as usize, n.hi as usize),
                    [n.x0, n.y0, 1i64 << n.shift],
                );
            }
            let h = n.shift - 1;
            let qx = ((x - n.x0) >> h).clamp(0, 1);
            let qy = ((y - n.y0) >> h).clamp(0, 1);
            let q = (qy * 2 + qx) as usize;
            if n.child[q] == u32::MAX {
                self.child(segs, id, q);
            }
            id = self.nodes[id].child[q] as usize;
        }
    }
}

impl SegmentGrid {
    /// The positions in `i0..i1` of the listed segments whose boxes meet the query box `q`
    /// ([`query32`]), into `out[..n]`; returns `n`. Without branches: whether a box is met
    /// is as good as random along a list.
    #[inline]
    fn met(&self, (i0, i1): (usize, usize), q: &[f32; 4], out: &mut Vec<u32>) -> usize {
        if out.len() < i1 - i0 {
            out.resize(i1 - i0, 0);
        }
        let mut n = 0;
        for (i, b) in (i0..i1).zip(&self.boxes[i0..i1]) {
            out[n] = i as u32;
            n += !box_misses(b, q) as usize;
        }
        n
    }

    /// Lists child `q` of node `id` from its list. When a first child is asked for, each
    /// segment of the list is given the quadrants it may meet (`quad`): those its padded box
    /// meets and, when that is more than one and it is longer than a quadrant, whose squares
    /// its line passes near ([`line_near_square`]); box tests over the whole list, then line
    /// tests over the segments that need one. A child's list is then taken in the parent's
    /// order, all without data-dependent branches; children the walk never enters are never
    /// listed.
    fn child(&mut self, segs: Segments, id: usize, q: usize) {
        let n = self.nodes[id];
        let h = n.shift - 1;
        let w = 1i64 << h;
        let (xm, ym) = (n.x0 + w, n.y0 + w);
        let (lo, hi) = (n.lo as usize, n.hi as usize);
        if !n.classified {
            let (left, right) = ((xm + PAD) as f32, (xm - PAD) as f32);
            let (below, above) = ((ym + PAD) as f32, (ym - PAD) as f32);
            let mut crossing = std::mem::take(&mut self.crossing);
            if crossing.len() < hi - lo {
                crossing.resize(hi - lo, 0);
            }
            let mut many = 0;
            for (k, (bx, m)) in self.boxes[lo..hi]
                .iter()
                .zip(&mut self.quad[lo..hi])
                .enumerate()
            {
                let (l, rt) = (bx[0] <= left, -bx[2] >= right);
                let (b, t) = (bx[1] <= below, -bx[3] >= above);
                *m = (b & l) as u8
                    | ((b & rt) as u8) << 1
                    | ((t & l) as u8) << 2
                    | ((t & rt) as u8) << 3;
                crossing[many] = k as u32;
                many += ((l & rt) | (b & t)) as usize;
            }
            // the quadrants' centres and the padded half width
            let r = (w / 2 + PAD) as f64;
            let cx = [(n.x0 + w / 2) as f64, (xm + w / 2) as f64];
            let cy = [(n.y0 + w / 2) as f64, (ym + w / 2) as f64];
            for &k in &crossing[..many] {
                let j = lo + k as usize;
                let (a, e) = segs.get(self.ids[j]);
                let (dx, dy) = ((e[0] - a[0]) as f64, (e[1] - a[1]) as f64);
                let long = dx.abs().max(dy.abs()) > w as f64;
                let (ax, ay) = (a[0] as f64, a[1] as f64);
                let mut keep = 0u8;
                for q in 0..4 {
                    let (ux, uy) = (cx[q & 1] - ax, cy[q >> 1] - ay);
                    keep |= ((!long | line_near_square(dx, dy, ux, uy, r)) as u8) << q;
                }
                self.quad[j] &= keep;
            }
            self.crossing = crossing;
            self.nodes[id].classified = true;
        }
        // the positions of the child's segments in the parent's list, then the list
        let mut at = std::mem::take(&mut self.crossing);
        if at.len() < hi - lo {
            at.resize(hi - lo, 0);
        }
        let mut len = 0;
        for (k, &m) in self.quad[lo..hi].iter().enumerate() {
            at[len] = k as u32;
            len += ((m >> q) & 1) as usize;
        }
        let first = self.ids.len();
        for &k in &at[..len] {
            let j = lo + k as usize;
            self.ids.push(self.ids[j]);
            self.boxes.push(self.boxes[j]);
        }
        self.quad.resize(self.ids.len(), 0);
        self.crossing = at;
        let (qx, qy) = ((q & 1) as i64, (q >> 1) as i64);
        let c = self.push_node((n.x0 + (qx << h), n.y0 + (qy << h), h, n.depth + 1), first);
        self.nodes[id].child[q] = c;
    }
}

#[inline]
fn fp(p: IPoint) -> Vec2 {
    Vec2::new(p[0] as f64, p[1] as f64)
}

/// A rational point `(x/d, y/d)`, `d > 0` (not reduced).
#[derive(Debug, Clone, Copy)]
struct QPoint {
    x: i128,
    y: i128,
    d: i128,
}

impl QPoint {
    fn int(p: IPoint) -> Self {
        Self {
            x: p[0] as i128,
            y: p[1] as i128,
            d: 1,
        }
    }

    /// `a + (n/d) (b − a)`.
    fn on(a: IPoint, b: IPoint, n: i128, d: i128) -> Self {
        Self {
            x: a[0] as i128 * d + n * (b[0] - a[0]) as i128,
            y: a[1] as i128 * d + n * (b[1] - a[1]) as i128,
            d,
        }
    }

    fn same(&self, o: &Self) -> bool {
        cmp_products(self.x, o.d, o.x, self.d) == Ordering::Equal
            && cmp_products(self.y, o.d, o.y, self.d) == Ordering::Equal
    }

    fn is(&self, p: IPoint) -> bool {
        self.x == p[0] as i128 * self.d && self.y == p[1] as i128 * self.d
    }

    fn approx(&self) -> Vec2 {
        Vec2::new(self.x as f64 / self.d as f64, self.y as f64 / self.d as f64)
    }

    /// Whether the point lies on the closed segment `c e`.
    fn on_segment(&self, c: IPoint, e: IPoint, approx: Vec2) -> bool {
        let (ux, uy) = (e[0] - c[0], e[1] - c[1]);
        // filter: the floating-point cross product, with a bound on its error (the position
        // is within 2^-10 of the exact one; the products are rounded once each)
        let (wx, wy) = (approx.x - c[0] as f64, approx.y - c[1] as f64);
        let (p, q) = (ux as f64 * wy, uy as f64 * wx);
        let bound = 2e-3 * (ux.abs() + uy.abs()) as f64 + 1e-15 * (p.abs() + q.abs());
        if (p - q).abs() > bound {
            return false;
        }
        let d = self.d;
        let (cx, cy) = (c[0] as i128 * d, c[1] as i128 * d);
        let (ex, ey) = (e[0] as i128 * d, e[1] as i128 * d);
        if self.x < cx.min(ex) || self.x > cx.max(ex) || self.y < cy.min(ey) || self.y > cy.max(ey)
        {
            return false;
        }
        cmp_products(ux as i128, self.y - cy, uy as i128, self.x - cx) == Ordering::Equal
    }
}

/// Order of directions by the counter-clockwise angle from `back`, in `(0, 2π]` (`back`
/// itself last).
fn cmp_turn(back: IPoint, a: IPoint, b: IPoint) -> Ordering {
    let cross = |u: IPoint, v: IPoint| u[0] as i128 * v[1] as i128 - u[1] as i128 * v[0] as i128;
    let dot = |u: IPoint, v: IPoint| u[0] as i128 * v[0] as i128 + u[1] as i128 * v[1] as i128;
    let half = |d: IPoint| -> u8 {
        let c = cross(back, d);
        if c > 0 {
            0
        } else if c < 0 || dot(back, d) < 0 {
            1
        } else {
            2
        }
    };
    half(a).cmp(&half(b)).then_with(|| 0.cmp(&cross(a, b)))
}

/// `v` as `f64` to within two roundings (relative error below 2^-51), from its two 64-bit
/// halves: a filter's value, where `v as f64` calls a slow software conversion.
#[inline(always)]
fn approx_f64(v: i128) -> f64 {
    let m = v.unsigned_abs();
    let f = (m >> 64) as u64 as f64 * 18_446_744_073_709_551_616.0 + m as u64 as f64;
    if v < 0 {
        -f
    } else {
        f
    }
}

/// An exact parameter `n/d` along an oriented segment, `d > 0`.
#[derive(Debug, Clone, Copy)]
struct Param {
    n: i128,
    d: i128,
    f: f64,
}

impl Param {
    fn new(n: i128, d: i128) -> Self {
        let (n, d) = if d < 0 { (-n, -d) } else { (n, d) };
        Self {
            n,
            d,
            f: approx_f64(n) / approx_f64(d),
        }
    }

    /// Exact comparison, after a floating-point filter (the quotients are within 1e-15 of
    /// the fractions, which lie in [0, 1]).
    #[inline]
    fn cmp(&self, o: &Self) -> Ordering {
        if self.f < o.f - 1e-12 {
            Ordering::Less
        } else if self.f > o.f + 1e-12 {
            Ordering::Greater
        } else {
            cmp_frac(self.n, self.d, o.n, o.d)
        }
    }
}

/// The segment being walked, oriented from `a` to `b` (segment `seg`, reversed when
/// `!forward`), and the current point on it.
#[derive(Clone, Copy)]
struct Carrier {
    seg: u32,
    forward: bool,
    a: IPoint,
    b: IPoint,
    t: Param,
}

/// One way out of a vertex: along segment `seg`, toward its second end point when `forward`.
#[derive(Clone, Copy)]
struct Exit {
    seg: u32,
    forward: bool,
    dir: IPoint,
}

struct Walker<'a> {
    segs: Segments<'a>,
    grid: SegmentGrid,
    /// per segment, the last carrier scan that tested it
    stamp: Vec<u32>,
    tag: u32,
    /// collinear segments met along the current carrier, with their parameter ranges
    collinear: Vec<(u32, Param, Param)>,
    /// positions in a leaf's list whose boxes meet a query (see [`SegmentGrid::met`])
    met: Vec<u32>,
}

/// A vertex of the walk: its origin, exact and approximate positions, the input segments
/// under the edge leaving it (`sources[lo..hi]` of the walk).
#[derive(Clone, Copy)]
struct Step {
    origin: Origin,
    at: QPoint,
    approx: Vec2,
    lo: u32,
    hi: u32,
}

impl<'a> Walker<'a> {
    fn oriented(&self, seg: u32, forward: bool) -> (IPoint, IPoint) {
        let (c, e) = self.segs.get(seg);
        if forward {
            (c, e)
        } else {
            (e, c)
        }
    }

    /// The segments through `v` and the ways out of it along them; the origin of `v` (an
    /// end point of a segment if one ends there).
    fn exits(
        &mut self,
        v: &QPoint,
        approx: Vec2,
        out: &mut Vec<Exit>,
    ) -> Option<(Origin, Option<IPoint>)> {
        out.clear();
        let mut end: Option<(Origin, IPoint)> = None;
        let mut through: Option<u32> = None;
        let (range, _) = self.grid.leaf(self.segs, approx.x as i64, approx.y as i64);
        let q = query32(approx, approx);
        let mut met = std::mem::take(&mut self.met);
        let n = self.grid.met(range, &q, &mut met);
        for &i in &met[..n] {
            let u = self.grid.ids[i as usize];
            let (c, e) = self.segs.get(u);
            if !v.on_segment(c, e, approx) {
                continue;
            }
            let (at_c, at_e) = (v.is(c), v.is(e));
            if at_c && end.is_none() {
                end = Some((Origin::End(u, false), c));
            } else if at_e && end.is_none() {
                end = Some((Origin::End(u, true), e));
            }
            if !at_c && !at_e {
                through = Some(u);
            }
            if !at_e {
                out.push(Exit {
                    seg: u,
                    forward: true,
                    dir: [e[0] - c[0], e[1] - c[1]],
                });
            }
            if !at_c {
                out.push(Exit {
                    seg: u,
                    forward: false,
                    dir: [c[0] - e[0], c[1] - e[1]],
                });
            }
        }
        self.met = met;
        match (end, through) {
            (Some((o, p)), _) => Some((o, Some(p))),
            (None, Some(u)) => Some((Origin::Cross(u, u), None)),
            (None, None) => None,
        }
    }

    /// The nearest point beyond the carrier's current one where another segment meets it
    /// (or its end), and the collinear segments containing the piece up to there.
    #[inline(never)]
    fn next_event(&mut self, car: &Carrier, sources: &mut Vec<u32>) -> Param {
        let (a, b) = (car.a, car.b);
        let one = Param::new(1, 1);
        let mut best = one;
        self.collinear.clear();
        self.tag = self.tag.wrapping_add(1);
        if self.tag == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.tag = 1;
        }
        let (fa, fb) = (fp(a), fp(b));
        let d = fb - fa;
        // the quadtree's leaves in order along the segment, from the current point
        let len = d.norm();
        // a parameter margin of a few grid units, far above the rounding of these values
        let eps = 4.0 * PAD as f64 / len;
        let pad = Vec2::new(2.0 * PAD as f64, 2.0 * PAD as f64);
        let mut t = car.t.f;
        loop {
            let p = fa + d * t;
            let (range, [x0, y0, w]) = self.grid.leaf(self.segs, p.x as i64, p.y as i64);
            // where the segment leaves the leaf's square
            let exit_x = if d.x > 0.0 {
                ((x0 + w) as f64 - fa.x) / d.x
            } else if d.x < 0.0 {
                (x0 as f64 - fa.x) / d.x
            } else {
                f64::INFINITY
            };
            let exit_y = if d.y > 0.0 {
                ((y0 + w) as f64 - fa.y) / d.y
            } else if d.y < 0.0 {
                (y0 as f64 - fa.y) / d.y
            } else {
                f64::INFINITY
            };
            let exit = exit_x.min(exit_y).max(t);
            // the piece of the carrier in this leaf, up to the best event so far
            let end = fa + d * exit.min(best.f).min(1.0);
            let q = query32(p.inf(&end) - pad, p.sup(&end) + pad);
            let mut met = std::mem::take(&mut self.met);
            let n = self.grid.met(range, &q, &mut met);
            // the segments not tested yet on this carrier, then those of them whose end
            // points are not both strictly on one side of its line (both in place, in order
            // and without branches), are tested in full
            let mut k = 0;
            for j in 0..n {
                let u = self.grid.ids[met[j] as usize];
                let fresh = (u != car.seg) & (self.stamp[u as usize] != self.tag);
                self.stamp[u as usize] = self.tag;
                met[k] = u;
                k += fresh as usize;
            }
            let mut m = 0;
            for j in 0..k {
                let u = met[j];
                let (c, e) = self.segs.get(u);
                let (oc, oe) = (orient(a, b, c), orient(a, b, e));
                met[m] = u;
                m += !(((oc > 0) & (oe > 0)) | ((oc < 0) & (oe < 0))) as usize;
            }
            for &u in &met[..m] {
                let (c, e) = self.segs.get(u);
                let oc = orient(a, b, c);
                let oe = orient(a, b, e);
                if oc == 0 && oe == 0 {
                    let (pc, pe) = (param_on(a, b, c), param_on(a, b, e));
                    let (pc, pe) = (Param::new(pc.0, pc.1), Param::new(pe.0, pe.1));
                    for p in [pc, pe] {
                        if p.cmp(&car.t) == Ordering::Greater && p.cmp(&best) == Ordering::Less {
                            best = p;
                        }
                    }
                    let (lo, hi) = if pc.cmp(&pe) == Ordering::Less {
                        (pc, pe)
                    } else {
                        (pe, pc)
                    };
                    self.collinear.push((u, lo, hi));
                    continue;
                }
                let ea = orient(c, e, a);
                let eb = orient(c, e, b);
                if (ea > 0 && eb > 0) || (ea < 0 && eb < 0) {
                    continue;
                }
                let p = Param::new(ea, ea - eb);
                if p.cmp(&car.t) == Ordering::Greater && p.cmp(&best) == Ordering::Less {
                    best = p;
                }
            }
            self.met = met;
            if exit >= 1.0 || best.f + eps < exit {
                break;
            }
            // into the next leaf: a quarter grid unit on (the padding covers the gap)
            t = exit + 0.25 / len;
        }
        // the input segments under the piece from the current point to the event
        sources.push(car.seg);
        for &(u, lo, hi) in &self.collinear {
            if lo.cmp(&car.t) != Ordering::Greater && hi.cmp(&best) != Ordering::Less {
                sources.push(u);
            }
        }
        best
    }

    /// The outer boundary walked from `start`, arriving from below (see the module note);
    /// `None` if it does not close within `limit` steps.
    #[inline(never)]
    fn walk(&mut self, start: IPoint, limit: usize, visited: &mut Vec<IPoint>) -> Option<Cycle> {
        visited.clear();
        let mut exits: Vec<Exit> = Vec::new();
        let mut sources: Vec<u32> = Vec::new();
        let mut steps: Vec<Step> = Vec::new();
        let mut at = QPoint::int(start);
        let mut approx = fp(start);
        let (mut origin, mut int_at) = self.exits(&at, approx, &mut exits)?;
        let mut back: IPoint = [0, -1];
        let mut car: Option<Carrier> = None;
        let mut first_dir: Option<IPoint> = None;
        loop {
            let x = sharpest_right(&exits, back, car)?;
            match first_dir {
                None => first_dir = Some(x.dir),
                Some(f) => {
                    if at.is(start) && cmp_turn(back, x.dir, f) == Ordering::Equal {
                        break;
                    }
                }
            }
            if steps.len() > limit {
                return None;
            }
            let (a, b) = self.oriented(x.seg, x.forward);
            let t = vertex_param(int_at, car, x, a, b)?;
            let next = Carrier {
                seg: x.seg,
                forward: x.forward,
                a,
                b,
                t,
            };
            if let Origin::Cross(_, _) = origin {
                origin = self.crossing_origin(car, &exits)?;
            }
            let lo = sources.len() as u32;
            let e = self.next_event(&next, &mut sources);
            steps.push(Step {
                origin,
                at,
                approx,
                lo,
                hi: sources.len() as u32,
            });
            at = QPoint::on(a, b, e.n, e.d);
            approx = at.approx();
            back = [a[0] - b[0], a[1] - b[1]];
            car = Some(Carrier { t: e, ..next });
            (origin, int_at) = self.exits(&at, approx, &mut exits)?;
            if let Some(p) = int_at {
                visited.push(p);
            }
        }
        let (out, first) = without_spikes(steps);
        Some(cycle_of_steps(&out[first..], &sources))
    }

    /// The origin of a vertex that is a crossing: the carrier and the first exit whose
    /// segment is not collinear with it (`None` without a carrier or such an exit).
    fn crossing_origin(&self, car: Option<Carrier>, exits: &[Exit]) -> Option<Origin> {
        let c = car?;
        let other = exits
            .iter()
            .find(|e| {
                let (p, q) = self.segs.get(e.seg);
                orient(c.a, c.b, p) != 0 || orient(c.a, c.b, q) != 0
            })
            .map(|e| e.seg)?;
        Some(Origin::Cross(c.seg, other))
    }
}

/// The exit making the sharpest right turn after arriving along `back`; ties (collinear
/// segments) keep the current carrier.
fn sharpest_right(exits: &[Exit], back: IPoint, car: Option<Carrier>) -> Option<Exit> {
    let mut pick: Option<Exit> = None;
    for &x in exits {
        pick = match pick {
            None => Some(x),
            Some(p) => match cmp_turn(back, x.dir, p.dir) {
                Ordering::Less => Some(x),
                Ordering::Equal if car.is_some_and(|c| c.seg == x.seg) => Some(x),
                _ => Some(p),
            },
        };
    }
    pick
}

/// The parameter of the current vertex on exit `x` (oriented `a` → `b`): from the integer
/// point `int_at` when the vertex is one, else from the carrier (the same segment, either
/// way, or where `x` meets the carrier's line).
fn vertex_param(
    int_at: Option<IPoint>,
    car: Option<Carrier>,
    x: Exit,
    a: IPoint,
    b: IPoint,
) -> Option<Param> {
    if let Some(p) = int_at {
        let (n, d) = param_on(a, b, p);
        return Some(Param::new(n, d));
    }
    let c = car?;
    Some(if c.seg == x.seg {
        if c.forward == x.forward {
            c.t
        } else {
            Param::new(c.t.d - c.t.n, c.t.d)
        }
    } else {
        // the vertex is where the new segment meets the carrier's line
        let oa = orient(c.a, c.b, a);
        let ob = orient(c.a, c.b, b);
        Param::new(oa, oa - ob)
    })
}

/// The walk's steps with spikes removed (an edge walked there and straight back, by a stack
/// over the walk), and the index of the first step of the closed cycle (spikes across the
/// walk's start are trimmed from both ends).
fn without_spikes(steps: Vec<Step>) -> (Vec<Step>, usize) {
    let mut out: Vec<Step> = Vec::with_capacity(steps.len());
    for s in steps {
        if out.len() >= 2 && out[out.len() - 2].at.same(&s.at) {
            out.pop();
            if let Some(top) = out.last_mut() {
                top.lo = s.lo;
                top.hi = s.hi;
            }
            continue;
        }
        out.push(s);
    }
    let mut first = 0;
    while out.len() - first >= 3 && out[out.len() - 1].at.same(&out[first + 1].at) {
        first += 1;
        out.pop();
    }
    (out, first)
}

/// The cycle of the steps `out` (empty when fewer than three remain), each edge with its
/// input segments from `sources`.
fn cycle_of_steps(out: &[Step], sources: &[u32]) -> Cycle {
    if out.len() < 3 {
        return Cycle {
            vertices: Vec::new(),
            points: Vec::new(),
            offsets: vec![0],
            sources: Vec::new(),
        };
    }
    let mut cycle = Cycle {
        vertices: Vec::with_capacity(out.len()),
        points: Vec::with_capacity(out.len()),
        offsets: Vec::with_capacity(out.len() + 1),
        sources: Vec::new(),
    };
    for s in out {
        cycle.vertices.push(s.origin);
        cycle.points.push(s.approx);
        cycle.offsets.push(cycle.sources.len() as u32);
        cycle
            .sources
            .extend_from_slice(&sources[s.lo as usize..s.hi as usize]);
    }
    cycle.offsets.push(cycle.sources.len() as u32);
    cycle
}

/// The outer boundaries walked from each of `starts` (lowest-then-leftmost points of parts
/// of the union, see the module note); a start that is a vertex of a cycle already walked
/// counter-clockwise is skipped. Degenerate walks (fewer than three vertices once spikes are
/// removed) are left out. End point `k` of segment `i` is [`Origin::End`]`(i, k == 1)`,
/// crossings are [`Origin::Cross`], as in [`super::exact::outer_cycles`].
///
/// `layout` holds the place of each of `segments` ([`Layout::add`]; its box, inside
/// [`super::exact::COORD_LIMIT`], holds them all).
///
/// Returns `None` if `layout` is not that of `segments`, a start is not an end point of a
/// segment, or a walk does not close (which exact predicates rule out; it guards against a
/// logic error, not against input).
pub(crate) fn walk_outer_cycles(
    segments: Segments,
    layout: Layout,
    starts: &[IPoint],
) -> Option<Vec<Cycle>> {
    let segs = segments;
    if segs.is_empty() {
        return Some(Vec::new());
    }
    let grid = SegmentGrid::new(segs, layout)?;
    let mut w = Walker {
        grid,
        segs,
        // zero: no scan yet (zeroed pages, touched only where the walks go)
        stamp: vec![0; segs.len()],
        tag: 0,
        collinear: Vec::new(),
        met: Vec::new(),
    };
    let limit = 16 * segs.len() + 64;
    let mut cycles: Vec<Cycle> = Vec::new();
    // the vertices of the counter-clockwise cycles so far, sorted when a start is looked up
    // (most views have one start)
    let mut on_ccw: Vec<IPoint> = Vec::new();
    let mut sorted = 0;
    let mut visited: Vec<IPoint> = Vec::new();
    for &p in starts {
        if on_ccw.len() > sorted {
            on_ccw.sort_unstable();
            on_ccw.dedup();
            sorted = on_ccw.len();
        }
        if on_ccw.binary_search(&p).is_ok() {
            continue;
        }
        let c = w.walk(p, limit, &mut visited)?;
        if c.vertices.len() >= 3 && crate::geometry::polygon::signed_area(&c.points) > 0.0 {
            on_ccw.extend_from_slice(&visited);
        }
        if c.vertices.len() < 3 {
            continue;
        }
        cycles.push(c);
    }
    Some(cycles)
}

#[cfg(test)]
mod tests {
    use super::super::exact::outer_cycles;
    use super::super::exact::tests::{closed, diameters};
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The lowest-then-leftmost end point of every set of segments joined by shared end
    /// points.
    fn component_starts(segs: &[(IPoint, IPoint)]) -> Vec<IPoint> {
        let mut ids: std::collections::HashMap<IPoint, usize> = Default::default();
        for (a, b) in segs {
            for p in [a, b] {
                let n = ids.len();
                ids.entry(*p).or_insert(n);
            }
        }
        let mut parent: Vec<usize> = (0..ids.len()).collect();
        fn find(p: &mut [usize], mut x: usize) -> usize {
            while p[x] != x {
                p[x] = p[p[x]];
                x = p[x];
            }
            x
        }
        for (a, b) in segs {
            if a == b {
                continue;
            }
            let (x, y) = (find(&mut parent, ids[a]), find(&mut parent, ids[b]));
            parent[x] = y;
        }
        let mut low: std::collections::HashMap<usize, IPoint> = Default::default();
        for (a, b) in segs {
            if a == b {
                continue;
            }
            let r = find(&mut parent, ids[a]);
            for p in [*a, *b] {
                let e = low.entry(r).or_insert(p);
                if (p[1], p[0]) < (e[1], e[0]) {
                    *e = p;
                }
            }
        }
        let mut s: Vec<IPoint> = low.into_values().collect();
        s.sort_unstable();
        s
    }

    /// The cycles not nested in another, as the silhouette keeps them, each rotated to start
    /// at its lowest-then-leftmost vertex: points and, per edge, the sorted sources.
    fn top_level(cycles: &[Cycle]) -> Vec<(Vec<Vec2>, Vec<Vec<u32>>)> {
        let area = |c: &Cycle| crate::geometry::polygon::signed_area(&c.points);
        let mut order: Vec<&Cycle> = cycles.iter().filter(|c| area(c) > 0.0).collect();
        order.sort_by(|a, b| area(b).total_cmp(&area(a)));
        let inside = |poly: &[Vec2], p: Vec2| {
            let mut c = false;
            for i in 0..poly.len() {
                let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
                if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)
                {
                    c = !c;
                }
            }
            c
        };
        let mut kept: Vec<&Cycle> = Vec::new();
        for c in order {
            if !kept.iter().any(|k| inside(&k.points, c.points[0])) {
                kept.push(c);
            }
        }
        let mut out: Vec<(Vec<Vec2>, Vec<Vec<u32>>)> = kept
            .iter()
            .map(|c| {
                let n = c.points.len();
                let s = (0..n)
                    .min_by(|&i, &j| {
                        let (p, q) = (c.points[i], c.points[j]);
                        p.y.total_cmp(&q.y).then(p.x.total_cmp(&q.x))
                    })
                    .unwrap();
                let pts = (0..n).map(|k| c.points[(s + k) % n]).collect();
                let src = (0..n)
                    .map(|k| {
                        let e = (s + k) % n;
                        let mut v =
                            c.sources[c.offsets[e] as usize..c.offsets[e + 1] as usize].to_vec();
                        v.sort_unstable();
                        v.dedup();
                        v
                    })
                    .collect();
                (pts, src)
            })
            .collect();
        out.sort_by(|a, b| {
            let (p, q) = (a.0[0], b.0[0]);
            p.y.total_cmp(&q.y).then(p.x.total_cmp(&q.x))
        });
        out
    }

    fn same_outer_boundary(segs: &[(IPoint, IPoint)], what: &str) {
        let full = top_level(&outer_cycles(segs).unwrap());
        // each segment's end points apart in the list of points
        let points: Vec<IPoint> = segs.iter().flat_map(|&(a, b)| [a, b]).collect();
        let ends: Vec<[u32; 2]> = (0..segs.len() as u32).map(|i| [2 * i, 2 * i + 1]).collect();
        let indexed = Segments {
            points: &points,
            ends: &ends,
        };
        let walked = top_level(
            &Layout::of(indexed)
                .and_then(|l| walk_outer_cycles(indexed, l, &component_starts(segs)))
                .unwrap_or_else(|| panic!("{what}: the walk failed")),
        );
        assert_eq!(full.len(), walked.len(), "{what}: number of outer cycles");
        for (f, w) in full.iter().zip(&walked) {
            assert_eq!(
                f.0.len(),
                w.0.len(),
                "{what}: vertices {:?}\nvs {:?}",
                f.0,
                w.0
            );
            for (p, q) in f.0.iter().zip(&w.0) {
                assert!(
                    (p - q).norm() <= 1e-9 * (1.0 + p.norm()),
                    "{what}: {p} vs {q}"
                );
            }
            assert_eq!(f.1, w.1, "{what}: sources");
        }
    }

    #[test]
    fn degenerate_polygons_match_the_full_arrangement() {
        let mut segs = closed(&[[0, 0], [2, 0], [2, 2], [0, 2]]);
        segs.extend(closed(&[[1, 1], [3, 1], [3, 3], [1, 3]]));
        same_outer_boundary(&segs, "overlapping squares");
        let mut segs = closed(&[[0, 0], [2, 0], [2, 2], [0, 2]]);
        segs.extend(closed(&[[2, 1], [4, 1], [4, 3], [2, 3]]));
        segs.extend(closed(&[[0, 0], [2, 0], [2, 2], [0, 2]]));
        same_outer_boundary(&segs, "shared edges and a repeated square");
        let segs = vec![
            ([0, 0], [4, 0]),
            ([4, 0], [2, 4]),
            ([2, 4], [0, 0]),
            ([2, 0], [2, 4]),
            ([0, 2], [4, 2]),
            ([1, 1], [3, 3]),
        ];
        same_outer_boundary(&segs, "T-junctions");
        let s = 1_000_000_000.0;
        let p: Vec<IPoint> = (0..5)
            .map(|k| {
                let a = std::f64::consts::FRAC_PI_2 + k as f64 * 4.0 * std::f64::consts::PI / 5.0;
                [(s * a.cos()).round() as i64, (s * a.sin()).round() as i64]
            })
            .collect();
        same_outer_boundary(&closed(&p), "pentagram");
        // a dangling segment sticking out (a spike) and one inside
        let mut segs = closed(&[[0, 0], [4, 0], [4, 4], [0, 4]]);
        segs.push(([4, 2], [7, 2]));
        segs.push(([1, 1], [2, 3]));
        segs.push(([0, 0], [-3, -3]));
        same_outer_boundary(&segs, "spikes");
        // separate and nested pieces
        let mut segs = closed(&[[0, 0], [4, 0], [4, 4], [0, 4]]);
        segs.extend(closed(&[[1, 1], [2, 1], [2, 2], [1, 2]]));
        segs.extend(closed(&[[10, 0], [12, 0], [11, 5]]));
        same_outer_boundary(&segs, "pieces");
    }

    #[test]
    fn random_soups_match_the_full_arrangement() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for round in 0..400 {
            // small coordinates: collinear overlaps, T-junctions and shared points abound;
            // large ones: generic crossings with 2^40-sized numbers
            let (range, n) = match round % 4 {
                0 => (6, 12),
                1 => (30, 60),
                2 => (1i64 << 40, 40),
                _ => (1_000, 300),
            };
            let mut segs: Vec<(IPoint, IPoint)> = Vec::new();
            let mut pt = || {
                [
                    rng.random_range(-range..=range),
                    rng.random_range(-range..=range),
                ]
            };
            for _ in 0..n {
                segs.push((pt(), pt()));
            }
            // and closed polygons among them, so that there are faces
            let poly: Vec<IPoint> = (0..5).map(|_| pt()).collect();
            segs.extend(closed(&poly));
            same_outer_boundary(&segs, &format!("round {round}"));
        }
    }

    #[test]
    fn many_segments_through_one_point() {
        let (_, segs) = diameters(37);
        same_outer_boundary(&segs, "diameters");
    }
}
