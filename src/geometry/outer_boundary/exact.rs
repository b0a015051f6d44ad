//! The outer boundary of an arrangement of segments with integer end points, computed with
//! exact arithmetic.
//!
//! Every combinatorial decision (do two segments cross, where along a segment do crossings
//! come, in which angular order do edges leave a vertex, which vertex is lowest) is an exact
//! sign of an integer expression, so degenerate input (collinear overlaps, T-junctions,
//! several segments through one point, the exact coincidences of a box seen along an axis)
//! gives a consistent planar graph and the walk around its outer face cannot lose its way.
//! Floating-point versions of these predicates can disagree with each other near
//! degeneracies, and the walk then leaves the outer face; that is why this is written by hand
//! and floating-point segments are put on its grid ([`super::points`]) rather than walked in
//! floating point.
//!
//! Coordinates must satisfy `|x|, |y| ≤ 2^40`. Then orientations fit in `i128`, crossing
//! points are fractions with `i128` numerators and denominators, and comparisons of such
//! fractions use a 256-bit product.

use crate::geometry::grid::Grid;
use crate::geometry::Vec2;
use std::cmp::Ordering;
use std::collections::HashMap;

/// Largest coordinate magnitude the exact predicates support.
pub(crate) const COORD_LIMIT: i64 = 1 << 40;

/// An integer point.
pub(crate) type IPoint = [i64; 2];

/// Where a vertex of the arrangement comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Origin {
    /// An end point of input segment `.0` (`.1`: the second end point).
    End(u32, bool),
    /// The crossing of input segments `.0` and `.1`.
    Cross(u32, u32),
}

/// One closed walk around the outer face of a connected component, counter-clockwise.
#[derive(Debug, Clone)]
pub(crate) struct Cycle {
    /// Vertex origins in walk order.
    pub(crate) vertices: Vec<Origin>,
    /// Approximate vertex positions (in the integer frame).
    pub(crate) points: Vec<Vec2>,
    /// For edge `k` (vertex `k` to `k + 1`): `sources[offsets[k]..offsets[k + 1]]` are the
    /// input segments that contain it.
    pub(crate) offsets: Vec<u32>,
    pub(crate) sources: Vec<u32>,
}

#[cfg(test)]
impl Cycle {
    /// Signed area from the approximate positions.
    pub(crate) fn area(&self) -> f64 {
        crate::geometry::polygon::signed_area(&self.points)
    }
}

#[inline]
pub(crate) fn orient(a: IPoint, b: IPoint, c: IPoint) -> i128 {
    (b[0] - a[0]) as i128 * (c[1] - a[1]) as i128 - (b[1] - a[1]) as i128 * (c[0] - a[0]) as i128
}

/// `(hi, lo)` of the 256-bit product of two `u128`.
#[inline]
fn mul_wide(a: u128, b: u128) -> (u128, u128) {
    const M: u128 = (1 << 64) - 1;
    let (a1, a0) = (a >> 64, a & M);
    let (b1, b0) = (b >> 64, b & M);
    let p00 = a0 * b0;
    let p01 = a0 * b1;
    let p10 = a1 * b0;
    let p11 = a1 * b1;
    let mid = (p00 >> 64) + (p01 & M) + (p10 & M);
    let lo = (p00 & M) | (mid << 64);
    let hi = p11 + (p01 >> 64) + (p10 >> 64) + (mid >> 64);
    (hi, lo)
}

/// Exact comparison of `a·b` with `c·d`.
pub(crate) fn cmp_products(a: i128, b: i128, c: i128, d: i128) -> Ordering {
    let s1 = a.signum() * b.signum();
    let s2 = c.signum() * d.signum();
    if s1 != s2 {
        return s1.cmp(&s2);
    }
    if s1 == 0 {
        return Ordering::Equal;
    }
    let m1 = mul_wide(a.unsigned_abs(), b.unsigned_abs());
    let m2 = mul_wide(c.unsigned_abs(), d.unsigned_abs());
    if s1 > 0 {
        m1.cmp(&m2)
    } else {
        m2.cmp(&m1)
    }
}

/// Exact comparison of fractions `n1/d1` and `n2/d2` with positive denominators.
#[inline]
pub(crate) fn cmp_frac(n1: i128, d1: i128, n2: i128, d2: i128) -> Ordering {
    cmp_products(n1, d2, n2, d1)
}

/// Binary GCD: shifts and subtractions only (128-bit division is slow).
fn gcd(mut a: u128, mut b: u128) -> u128 {
    if a == 0 {
        return b;
    }
    if b == 0 {
        return a;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

/// A rational point `(x/d, y/d)`, reduced, `d > 0`: equal points have equal keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
struct RPoint {
    x: i128,
    y: i128,
    d: i128,
}

impl RPoint {
    fn int(p: IPoint) -> Self {
        Self {
            x: p[0] as i128,
            y: p[1] as i128,
            d: 1,
        }
    }

    fn reduced(x: i128, y: i128, d: i128) -> Self {
        let (x, y, d) = if d < 0 { (-x, -y, -d) } else { (x, y, d) };
        let g = gcd(gcd(x.unsigned_abs(), y.unsigned_abs()), d.unsigned_abs()) as i128;
        if g > 1 {
            Self {
                x: x / g,
                y: y / g,
                d: d / g,
            }
        } else {
            Self { x, y, d }
        }
    }

    /// Lower first, then left first.
    fn cmp_low(&self, o: &Self) -> Ordering {
        cmp_frac(self.y, self.d, o.y, o.d).then_with(|| cmp_frac(self.x, self.d, o.x, o.d))
    }

    fn approx(&self) -> Vec2 {
        Vec2::new(self.x as f64 / self.d as f64, self.y as f64 / self.d as f64)
    }
}

/// Angular order of directions, counter-clockwise from the positive x axis, `[0, 2π)`.
fn cmp_angle(a: IPoint, b: IPoint) -> Ordering {
    let half = |d: IPoint| (d[1] < 0 || (d[1] == 0 && d[0] < 0)) as u8;
    half(a).cmp(&half(b)).then_with(|| {
        let c = a[0] as i128 * b[1] as i128 - a[1] as i128 * b[0] as i128;
        0.cmp(&c)
    })
}

struct Vertices {
    ids: HashMap<RPoint, u32>,
    points: Vec<RPoint>,
    origins: Vec<Origin>,
}

impl Vertices {
    fn get(&mut self, p: RPoint, origin: Origin) -> u32 {
        let n = self.points.len() as u32;
        let id = *self.ids.entry(p).or_insert(n);
        if id == n {
            self.points.push(p);
            self.origins.push(origin);
        }
        id
    }
}

/// A split point on a segment: parameter `n/d` (`d > 0`) and vertex.
#[derive(Clone, Copy)]
struct Split {
    seg: u32,
    n: i128,
    d: i128,
    v: u32,
}

/// Parameter of a point `p` known to lie on segment `a b`.
pub(crate) fn param_on(a: IPoint, b: IPoint, p: IPoint) -> (i128, i128) {
    let r = [(b[0] - a[0]) as i128, (b[1] - a[1]) as i128];
    let q = [(p[0] - a[0]) as i128, (p[1] - a[1]) as i128];
    (q[0] * r[0] + q[1] * r[1], r[0] * r[0] + r[1] * r[1])
}

fn within_box(a: IPoint, b: IPoint, p: IPoint) -> bool {
    p[0] >= a[0].min(b[0])
        && p[0] <= a[0].max(b[0])
        && p[1] >= a[1].min(b[1])
        && p[1] <= a[1].max(b[1])
}

/// The distinct segments of the input (zero-length ones dropped, end points ordered), each
/// with the input segments it stands for: those of unique segment `s` are
/// `src[src_off[s]..src_off[s + 1]]`.
struct UniqueSegments {
    segs: Vec<(IPoint, IPoint)>,
    src_off: Vec<u32>,
    src: Vec<u32>,
}

impl UniqueSegments {
    fn of(segments: &[(IPoint, IPoint)]) -> Self {
        let mut order: Vec<u32> = (0..segments.len() as u32)
            .filter(|&i| segments[i as usize].0 != segments[i as usize].1)
            .collect();
        let norm = |i: u32| -> (IPoint, IPoint) {
            let (a, b) = segments[i as usize];
            if a <= b {
                (a, b)
            } else {
                (b, a)
            }
        };
        order.sort_unstable_by_key(|&i| norm(i));
        let mut segs: Vec<(IPoint, IPoint)> = Vec::with_capacity(order.len());
        let mut src_off: Vec<u32> = Vec::with_capacity(order.len() + 1);
        let mut src: Vec<u32> = Vec::with_capacity(order.len());
        for &i in &order {
            let s = norm(i);
            if segs.last() != Some(&s) {
                segs.push(s);
                src_off.push(src.len() as u32);
            }
            src.push(i);
        }
        src_off.push(src.len() as u32);
        Self { segs, src_off, src }
    }

    /// Representative input segment of unique segment `s`, for origins.
    fn rep(&self, s: usize) -> u32 {
        self.src[self.src_off[s] as usize]
    }

    /// The input segments unique segment `s` stands for.
    fn sources(&self, s: usize) -> &[u32] {
        &self.src[self.src_off[s] as usize..self.src_off[s + 1] as usize]
    }
}

/// The vertices at the unique segments' end points: `[first, second]` of each.
fn end_vertices(
    segments: &[(IPoint, IPoint)],
    unique: &UniqueSegments,
    verts: &mut Vertices,
) -> Vec<[u32; 2]> {
    let end_origin = |s: usize, second: bool| -> Origin {
        let i = unique.rep(s);
        // the unique segment's end points may be the input's in reverse order
        let flipped = segments[i as usize].0 != unique.segs[s].0;
        Origin::End(i, second != flipped)
    };
    let mut ends: Vec<[u32; 2]> = Vec::with_capacity(unique.segs.len());
    for (s, (a, b)) in unique.segs.iter().enumerate() {
        let va = verts.get(RPoint::int(*a), end_origin(s, false));
        let vb = verts.get(RPoint::int(*b), end_origin(s, true));
        ends.push([va, vb]);
    }
    ends
}

/// The points where crossings, T-junctions and collinear overlaps split the unique segments,
/// sorted by segment and then along it (crossing vertices are added to `verts`).
fn split_points(unique: &UniqueSegments, ends: &[[u32; 2]], verts: &mut Vertices) -> Vec<Split> {
    let segs = &unique.segs;
    let ns = segs.len();
    let fsegs: Vec<(Vec2, Vec2)> = segs
        .iter()
        .map(|(a, b)| {
            (
                Vec2::new(a[0] as f64, a[1] as f64),
                Vec2::new(b[0] as f64, b[1] as f64),
            )
        })
        .collect();
    let grid = Grid::new(&fsegs);
    let mut stamp = vec![u32::MAX; ns];
    let mut splits: Vec<Split> = Vec::new();
    for i in 0..ns {
        let (a, b) = segs[i];
        let (flo, fhi) = (fsegs[i].0.inf(&fsegs[i].1), fsegs[i].0.sup(&fsegs[i].1));
        let mut pairs: Vec<usize> = Vec::new();
        grid.for_each_candidate(flo, fhi, &mut stamp, i as u32, |j| {
            if j > i {
                pairs.push(j)
            }
        });
        for j in pairs {
            let (c, d) = segs[j];
            if a[0].max(b[0]) < c[0].min(d[0])
                || c[0].max(d[0]) < a[0].min(b[0])
                || a[1].max(b[1]) < c[1].min(d[1])
                || c[1].max(d[1]) < a[1].min(b[1])
            {
                continue;
            }
            let o1 = orient(c, d, a);
            let o2 = orient(c, d, b);
            let o3 = orient(a, b, c);
            let o4 = orient(a, b, d);
            if o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0 {
                if (o1 > 0) != (o2 > 0) && (o3 > 0) != (o4 > 0) {
                    // proper crossing: p = a + t (b - a), t = o1 / (o1 - o2)
                    let (mut tn, mut td) = (o1, o1 - o2);
                    if td < 0 {
                        tn = -tn;
                        td = -td;
                    }
                    let (mut un, mut ud) = (o3, o3 - o4);
                    if ud < 0 {
                        un = -un;
                        ud = -ud;
                    }
                    let px = a[0] as i128 * td + tn * (b[0] - a[0]) as i128;
                    let py = a[1] as i128 * td + tn * (b[1] - a[1]) as i128;
                    let v = verts.get(
                        RPoint::reduced(px, py, td),
                        Origin::Cross(unique.rep(i), unique.rep(j)),
                    );
                    splits.push(Split {
                        seg: i as u32,
                        n: tn,
                        d: td,
                        v,
                    });
                    splits.push(Split {
                        seg: j as u32,
                        n: un,
                        d: ud,
                        v,
                    });
                }
                continue;
            }
            // an end point of one on the other (touching, T-junction, collinear overlap)
            for (p, pv, on, s) in [
                (a, ends[i][0], (c, d), j),
                (b, ends[i][1], (c, d), j),
                (c, ends[j][0], (a, b), i),
                (d, ends[j][1], (a, b), i),
            ] {
                if p == on.0 || p == on.1 {
                    continue;
                }
                if orient(on.0, on.1, p) == 0 && within_box(on.0, on.1, p) {
                    let (n, dd) = param_on(on.0, on.1, p);
                    splits.push(Split {
                        seg: s as u32,
                        n,
                        d: dd,
                        v: pv,
                    });
                }
            }
        }
    }
    splits.sort_unstable_by(|x, y| x.seg.cmp(&y.seg).then(cmp_frac(x.n, x.d, y.n, y.d)));
    splits
}

/// The edges of the arrangement, merged where several unique segments overlap: edge `e` runs
/// between vertices `ends[e]` (lower index first) in direction `dir[e]`, and lies on the
/// unique segments `seg[off[e]..off[e + 1]]`.
struct Edges {
    ends: Vec<[u32; 2]>,
    dir: Vec<IPoint>,
    off: Vec<u32>,
    seg: Vec<u32>,
}

impl Edges {
    /// The edges between consecutive vertices along each unique segment.
    fn between(
        segs: &[(IPoint, IPoint)],
        ends: &[[u32; 2]],
        splits: &[Split],
        verts: &Vertices,
    ) -> Self {
        // edges between consecutive vertices along each segment: (lo, hi, unique segment)
        let mut edges: Vec<(u32, u32, u32)> = Vec::with_capacity(segs.len() + splits.len());
        let mut k = 0;
        for (s, end) in ends.iter().enumerate() {
            let mut prev = end[0];
            while k < splits.len() && splits[k].seg as usize == s {
                let v = splits[k].v;
                if v != prev {
                    edges.push((prev.min(v), prev.max(v), s as u32));
                    prev = v;
                }
                k += 1;
            }
            let v = end[1];
            if v != prev {
                edges.push((prev.min(v), prev.max(v), s as u32));
            }
        }
        edges.sort_unstable();
        // merged edges: end points, direction lo -> hi, and the unique segments on it
        let mut e_ends: Vec<[u32; 2]> = Vec::with_capacity(edges.len());
        let mut e_dir: Vec<IPoint> = Vec::with_capacity(edges.len());
        let mut e_off: Vec<u32> = Vec::with_capacity(edges.len() + 1);
        let mut e_seg: Vec<u32> = Vec::with_capacity(edges.len());
        for &(u, v, s) in &edges {
            if e_ends.last() != Some(&[u, v]) {
                e_ends.push([u, v]);
                let (a, b) = segs[s as usize];
                let d = [b[0] - a[0], b[1] - a[1]];
                // the segment runs a -> b; does the edge run lo -> hi the same way?
                let forward = {
                    let (pu, pv) = (&verts.points[u as usize], &verts.points[v as usize]);
                    // compare along the dominant axis of the segment
                    if d[0].abs() >= d[1].abs() {
                        (cmp_frac(pu.x, pu.d, pv.x, pv.d) == Ordering::Less) == (d[0] > 0)
                    } else {
                        (cmp_frac(pu.y, pu.d, pv.y, pv.d) == Ordering::Less) == (d[1] > 0)
                    }
                };
                e_dir.push(if forward { d } else { [-d[0], -d[1]] });
                e_off.push(e_seg.len() as u32);
            }
            e_seg.push(s);
        }
        e_off.push(e_seg.len() as u32);
        Self {
            ends: e_ends,
            dir: e_dir,
            off: e_off,
            seg: e_seg,
        }
    }

    /// The unique segments edge `e` lies on.
    fn segments(&self, e: u32) -> &[u32] {
        &self.seg[self.off[e as usize] as usize..self.off[e as usize + 1] as usize]
    }
}

/// The edges at each vertex sorted by angle: vertex `v`'s are `adj[deg[v]..deg[v + 1]]`, each
/// as (direction out of the vertex, neighbour, edge).
struct Adjacency {
    deg: Vec<u32>,
    adj: Vec<(IPoint, u32, u32)>,
}

impl Adjacency {
    fn new(nv: usize, edges: &Edges) -> Self {
        let ne = edges.ends.len();
        let mut deg = vec![0u32; nv + 1];
        for e in &edges.ends {
            deg[e[0] as usize + 1] += 1;
            deg[e[1] as usize + 1] += 1;
        }
        for v in 0..nv {
            deg[v + 1] += deg[v];
        }
        let mut fill = deg.clone();
        let mut adj: Vec<(IPoint, u32, u32)> = vec![([0, 0], 0, 0); 2 * ne];
        for (e, &[u, v]) in edges.ends.iter().enumerate() {
            let d = edges.dir[e];
            adj[fill[u as usize] as usize] = (d, v, e as u32);
            fill[u as usize] += 1;
            adj[fill[v as usize] as usize] = ([-d[0], -d[1]], u, e as u32);
            fill[v as usize] += 1;
        }
        for v in 0..nv {
            adj[deg[v] as usize..deg[v + 1] as usize].sort_unstable_by(|x, y| cmp_angle(x.0, y.0));
        }
        Self { deg, adj }
    }

    /// Whether no edge meets vertex `v`.
    fn isolated(&self, v: u32) -> bool {
        self.deg[v as usize] == self.deg[v as usize + 1]
    }

    /// The first edge counter-clockwise after direction `from` (exclusive), wrapping.
    fn ccw_next(&self, v: u32, from: IPoint) -> (IPoint, u32, u32) {
        let l = &self.adj[self.deg[v as usize] as usize..self.deg[v as usize + 1] as usize];
        let k = l.partition_point(|e| cmp_angle(e.0, from) != Ordering::Greater);
        if k < l.len() {
            l[k]
        } else {
            l[0]
        }
    }
}

/// The lowest (then leftmost) vertex of each connected component (union-find over edges),
/// in increasing order.
fn component_starts(verts: &Vertices, edges: &Edges, adjacency: &Adjacency) -> Vec<u32> {
    let nv = verts.points.len();
    let mut parent: Vec<u32> = (0..nv as u32).collect();
    fn find(p: &mut [u32], mut x: u32) -> u32 {
        while p[x as usize] != x {
            p[x as usize] = p[p[x as usize] as usize];
            x = p[x as usize];
        }
        x
    }
    for e in &edges.ends {
        let (a, b) = (find(&mut parent, e[0]), find(&mut parent, e[1]));
        if a != b {
            parent[a.max(b) as usize] = a.min(b);
        }
    }
    let mut lowest: HashMap<u32, u32> = HashMap::new();
    for v in 0..nv as u32 {
        if adjacency.isolated(v) {
            continue;
        }
        let r = find(&mut parent, v);
        let entry = lowest.entry(r).or_insert(v);
        if verts.points[v as usize].cmp_low(&verts.points[*entry as usize]) == Ordering::Less {
            *entry = v;
        }
    }
    let mut starts: Vec<u32> = lowest.into_values().collect();
    starts.sort_unstable();
    starts
}

/// The walk around the outer face from `start` (a component's lowest vertex, arrived at from
/// below), as (vertex, edge leaving it), with its spikes (an edge walked there and straight
/// back) removed; `None` if it does not close within `limit` steps.
fn walk_outer_face(adjacency: &Adjacency, start: u32, limit: usize) -> Option<Vec<(u32, u32)>> {
    let first = adjacency.ccw_next(start, [0, -1]);
    let mut walk: Vec<(u32, u32)> = Vec::new(); // (vertex, edge leaving it)
    let (mut cur, mut step) = (start, first);
    loop {
        walk.push((cur, step.2));
        let (d, next, _) = step;
        cur = next;
        step = adjacency.ccw_next(cur, [-d[0], -d[1]]);
        if cur == start && step.2 == first.2 && step.1 == first.1 {
            break;
        }
        if walk.len() > limit {
            return None;
        }
    }
    // remove spikes (an edge walked there and straight back)
    let mut out: Vec<(u32, u32)> = Vec::with_capacity(walk.len());
    for h in walk {
        if let Some(last) = out.last() {
            if last.1 == h.1 {
                out.pop();
                continue;
            }
        }
        out.push(h);
    }
    while out.len() >= 2 && out[0].1 == out[out.len() - 1].1 {
        out.remove(0);
        out.pop();
    }
    Some(out)
}

/// The cycle of a walk: its vertices' origins and positions, and each edge's input segments.
fn cycle_of(
    out: Vec<(u32, u32)>,
    verts: &Vertices,
    edges: &Edges,
    unique: &UniqueSegments,
) -> Cycle {
    let mut cycle = Cycle {
        vertices: Vec::with_capacity(out.len()),
        points: Vec::with_capacity(out.len()),
        offsets: Vec::with_capacity(out.len() + 1),
        sources: Vec::new(),
    };
    for (v, e) in out {
        cycle.vertices.push(verts.origins[v as usize]);
        cycle.points.push(verts.points[v as usize].approx());
        cycle.offsets.push(cycle.sources.len() as u32);
        for &s in edges.segments(e) {
            cycle.sources.extend_from_slice(unique.sources(s as usize));
        }
    }
    cycle.offsets.push(cycle.sources.len() as u32);
    cycle
}

/// Outer boundary of every connected component of the arrangement of `segments`, each walked
/// counter-clockwise from its lowest vertex (components nested in another's holes included;
/// the caller decides what to keep). Zero-length segments are ignored. End point `k` of
/// segment `i` is [`Origin::End`]`(i, k == 1)`; crossings are [`Origin::Cross`].
///
/// Returns `None` if a coordinate is beyond [`COORD_LIMIT`] or a walk does not close (which
/// exact predicates rule out; it guards against a logic error, not against input).
pub(crate) fn outer_cycles(segments: &[(IPoint, IPoint)]) -> Option<Vec<Cycle>> {
    if segments
        .iter()
        .any(|(a, b)| a.iter().chain(b.iter()).any(|c| c.abs() > COORD_LIMIT))
    {
        return None;
    }
    let unique = UniqueSegments::of(segments);
    let ns = unique.segs.len();
    if ns == 0 {
        return Some(Vec::new());
    }
    let mut verts = Vertices {
        ids: HashMap::with_capacity(ns * 2),
        points: Vec::with_capacity(ns * 2),
        origins: Vec::with_capacity(ns * 2),
    };
    let ends = end_vertices(segments, &unique, &mut verts);
    let splits = split_points(&unique, &ends, &mut verts);
    let edges = Edges::between(&unique.segs, &ends, &splits, &verts);
    let adjacency = Adjacency::new(verts.points.len(), &edges);
    let starts = component_starts(&verts, &edges, &adjacency);

    let limit = 2 * edges.ends.len() + 4;
    let mut cycles = Vec::with_capacity(starts.len());
    for start in starts {
        let out = walk_outer_face(&adjacency, start, limit)?;
        if out.len() < 3 {
            continue;
        }
        cycles.push(cycle_of(out, &verts, &edges, &unique));
    }
    Some(cycles)
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// The segments of the closed polygon `p`.
    pub(in super::super) fn closed(p: &[IPoint]) -> Vec<(IPoint, IPoint)> {
        (0..p.len()).map(|i| (p[i], p[(i + 1) % p.len()])).collect()
    }

    /// A regular `2n`-gon (radius 1e6, vertices rounded to integers) and its `n` diameters,
    /// all crossing at the centre: the outer boundary is the polygon. Returns the polygon's
    /// vertices and all segments.
    pub(in super::super) fn diameters(n: usize) -> (Vec<IPoint>, Vec<(IPoint, IPoint)>) {
        let mut p: Vec<IPoint> = (0..n)
            .map(|k| {
                let a = k as f64 / (2 * n) as f64 * std::f64::consts::TAU;
                [
                    (1e6 * a.cos()).round() as i64,
                    (1e6 * a.sin()).round() as i64,
                ]
            })
            .collect();
        let neg: Vec<IPoint> = p.iter().map(|q| [-q[0], -q[1]]).collect();
        p.extend(neg);
        let mut segs = closed(&p);
        for k in 0..n {
            segs.push((p[k], p[k + n]));
        }
        (p, segs)
    }

    fn largest(segs: &[(IPoint, IPoint)]) -> Cycle {
        let mut c = outer_cycles(segs).unwrap();
        c.sort_by(|a, b| b.area().total_cmp(&a.area()));
        c.swap_remove(0)
    }

    #[test]
    fn wide_products() {
        let big = 1i128 << 100;
        assert_eq!(cmp_products(big, big + 1, big + 1, big), Ordering::Equal);
        assert_eq!(cmp_products(big, big + 1, big, big), Ordering::Greater);
        assert_eq!(cmp_products(-big, big, big, big), Ordering::Less);
        assert_eq!(cmp_products(-big, big + 1, -big, big), Ordering::Less);
        assert_eq!(cmp_frac(1, 3, 2, 6), Ordering::Equal);
        assert_eq!(gcd(12, 18), 6);
        assert_eq!(gcd(0, 7), 7);
        assert_eq!(gcd(1 << 100, 3 << 98), 1 << 98);
        assert_eq!(gcd(2 * 3 * 5 * 7 * 11 * 13, 7 * 13 * 17), 91);
        let (hi, lo) = mul_wide(u128::MAX, u128::MAX);
        assert_eq!((hi, lo), (u128::MAX - 1, 1));
    }

    #[test]
    fn overlapping_squares_and_nesting() {
        let mut segs = closed(&[[0, 0], [2, 0], [2, 2], [0, 2]]);
        segs.extend(closed(&[[1, 1], [3, 1], [3, 3], [1, 3]]));
        let c = largest(&segs);
        assert_eq!(c.points.len(), 8);
        assert_eq!(c.area(), 7.0);
        // a nested square is another component, and the outer one is unchanged
        let mut segs = closed(&[[0, 0], [4, 0], [4, 4], [0, 4]]);
        segs.extend(closed(&[[1, 1], [2, 1], [2, 2], [1, 2]]));
        let all = outer_cycles(&segs).unwrap();
        assert_eq!(all.len(), 2);
        assert_eq!(largest(&segs).area(), 16.0);
    }

    #[test]
    fn collinear_overlaps_and_t_junctions() {
        // two squares side by side sharing part of an edge, plus the same square twice
        let mut segs = closed(&[[0, 0], [2, 0], [2, 2], [0, 2]]);
        segs.extend(closed(&[[2, 1], [4, 1], [4, 3], [2, 3]]));
        segs.extend(closed(&[[0, 0], [2, 0], [2, 2], [0, 2]]));
        let c = largest(&segs);
        assert_eq!(c.area(), 8.0);
        // sources: the bottom edge of the left square is there twice
        let k = c
            .points
            .iter()
            .position(|p| *p == Vec2::new(0.0, 0.0))
            .unwrap();
        let n = c.offsets[k + 1] - c.offsets[k];
        assert_eq!(n, 2);
        // a segment ending on another (T) and three segments through one point
        let segs = vec![
            ([0, 0], [4, 0]),
            ([4, 0], [2, 4]),
            ([2, 4], [0, 0]),
            ([2, 0], [2, 4]),
            ([0, 2], [4, 2]),
            ([1, 1], [3, 3]),
        ];
        let c = largest(&segs);
        assert_eq!(c.area(), 8.0);
    }

    #[test]
    fn star_crossings_are_exact() {
        // a pentagram: the outer boundary has 10 vertices, 5 of them crossings
        let s = 1_000_000_000.0;
        let p: Vec<IPoint> = (0..5)
            .map(|k| {
                let a = std::f64::consts::FRAC_PI_2 + k as f64 * 4.0 * std::f64::consts::PI / 5.0;
                [(s * a.cos()).round() as i64, (s * a.sin()).round() as i64]
            })
            .collect();
        let c = largest(&closed(&p));
        assert_eq!(c.points.len(), 10);
        assert_eq!(
            c.vertices
                .iter()
                .filter(|o| matches!(o, Origin::Cross(..)))
                .count(),
            5
        );
        assert!(c.area() > 0.0);
    }

    #[test]
    fn many_segments_through_one_point() {
        // diameters of a polygon all cross at its centre; the outer boundary is the polygon
        let n = 37;
        let (p, segs) = diameters(n);
        let c = largest(&segs);
        assert_eq!(c.points.len(), 2 * n);
        let want = crate::geometry::polygon::signed_area(
            &p.iter()
                .map(|q| Vec2::new(q[0] as f64, q[1] as f64))
                .collect::<Vec<_>>(),
        );
        assert!((c.area() - want).abs() < 1e-6 * want);
    }
}
