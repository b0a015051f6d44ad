//! Floating-point segments in and out, the exact walk inside: the outer boundary of a soup of
//! floating-point segments, by putting their end points on the integer grid of
//! [`super::exact`], walking the outer face there with exact predicates, and taking the
//! outline's coordinates from the unrounded input (end points as given, crossings computed
//! from the unrounded segments).

use super::exact::{outer_cycles, Origin, COORD_LIMIT};
use super::walk::{walk_outer_cycles, Layout, Segments};
use crate::geometry::Vec2;

/// From this many segments on, the outer boundary is walked on demand
/// ([`walk_outer_cycles`]) rather than taken from the arrangement of all of them: the two
/// agree, and below this size the full arrangement is as fast (as for the silhouette).
const WALK_MIN_SEGMENTS: usize = 256;

/// The integer grid of a box: a point `q` goes to the integer nearest `(q - origin) · inv`,
/// `inv` the power of two that puts the box's half-size at or below `2^40` (the exact
/// predicates' [`COORD_LIMIT`]). The grid is monotonic in each coordinate.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Snap {
    origin: [f64; 2],
    inv: f64,
}

impl Snap {
    /// The grid of the box `lo`–`hi`; `None` when the box is empty, a point or not finite.
    pub(crate) fn of_box(lo: [f64; 2], hi: [f64; 2]) -> Option<Self> {
        let origin = [(lo[0] + hi[0]) * 0.5, (lo[1] + hi[1]) * 0.5];
        let half = (hi[0] - lo[0]).max(hi[1] - lo[1]) * 0.5;
        if !(half > 0.0 && half.is_finite()) {
            return None;
        }
        let inv = 2f64.powi(40 - half.log2().ceil() as i32);
        Some(Self { origin, inv })
    }

    /// The grid point of `(x, y)`; adding and removing `1.5 · 2^52` rounds to nearest.
    pub(crate) fn point(&self, x: f64, y: f64) -> [i64; 2] {
        const MAGIC: f64 = 6_755_399_441_055_744.0;
        let lim = COORD_LIMIT as f64;
        let g = |v: f64, o: f64| (((v - o) * self.inv).clamp(-lim, lim) + MAGIC - MAGIC) as i64;
        [g(x, self.origin[0]), g(y, self.origin[1])]
    }
}

/// The crossing of segments `p0`–`p1` and `q0`–`q1` in floating point, clamped to the first
/// segment (`p0` for parallel segments: the exact walk only asks for segments that cross).
pub(crate) fn crossing(p0: Vec2, p1: Vec2, q0: Vec2, q1: Vec2) -> Vec2 {
    let r = p1 - p0;
    let s = q1 - q0;
    let den = r.x * s.y - r.y * s.x;
    if den == 0.0 {
        return p0;
    }
    let w = q0 - p0;
    let t = ((w.x * s.y - w.y * s.x) / den).clamp(0.0, 1.0);
    p0 + r * t
}

/// Boundary of the unbounded face of the arrangement of `segments`, counter-clockwise,
/// starting at its lowest point; the component of the arrangement containing the lowest
/// end point. Returns `None` when fewer than three boundary vertices result.
///
/// Zero-length and non-finite segments are left out. The arrangement is that of the end
/// points on the integer grid of their box ([`Snap`], `2^40` steps across), decided with
/// exact predicates ([`super::exact::outer_cycles`]), so crossings, T-junctions, collinear
/// overlaps and several segments through one point cannot lead the walk off the outer face;
/// dangling edges are walked both ways and removed as spikes. The vertices returned are the
/// input's end points as given and the crossings of the unrounded segments.
pub fn outer_boundary(segments: &[(Vec2, Vec2)]) -> Option<Vec<Vec2>> {
    outer_boundary_walked_from(segments, WALK_MIN_SEGMENTS)
}

/// [`outer_boundary`], walked on demand from `walk_min` segments on (the full arrangement
/// below).
fn outer_boundary_walked_from(segments: &[(Vec2, Vec2)], walk_min: usize) -> Option<Vec<Vec2>> {
    let segs: Vec<(Vec2, Vec2)> = segments
        .iter()
        .copied()
        .filter(|(a, b)| {
            a != b && a.x.is_finite() && a.y.is_finite() && b.x.is_finite() && b.y.is_finite()
        })
        .collect();
    if segs.len() < 3 {
        return None;
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in segs.iter().flat_map(|(a, b)| [a, b]) {
        lo = [lo[0].min(p.x), lo[1].min(p.y)];
        hi = [hi[0].max(p.x), hi[1].max(p.y)];
    }
    let snap = Snap::of_box(lo, hi)?;
    // segment i runs from point 2i to point 2i + 1
    let points: Vec<[i64; 2]> = segs
        .iter()
        .flat_map(|(a, b)| [snap.point(a.x, a.y), snap.point(b.x, b.y)])
        .collect();
    let cycles = if segs.len() < walk_min {
        let grid: Vec<([i64; 2], [i64; 2])> = points.chunks(2).map(|p| (p[0], p[1])).collect();
        outer_cycles(&grid)?
    } else {
        let ends: Vec<[u32; 2]> = (0..segs.len() as u32).map(|i| [2 * i, 2 * i + 1]).collect();
        let on_grid = Segments {
            points: &points,
            ends: &ends,
        };
        // the walk from the lowest (then leftmost) end point of a segment that keeps its
        // length on the grid: its component's outer boundary
        let start = points
            .chunks(2)
            .filter(|p| p[0] != p[1])
            .flatten()
            .min_by_key(|p| (p[1], p[0]))
            .copied()?;
        walk_outer_cycles(on_grid, Layout::of(on_grid)?, &[start])?
    };
    // every cycle starts at its component's lowest vertex, the lowest end point among them
    let lowest = cycles
        .iter()
        .filter(|c| c.points.len() >= 3)
        .min_by(|a, b| {
            (a.points[0].y, a.points[0].x)
                .partial_cmp(&(b.points[0].y, b.points[0].x))
                .unwrap_or(std::cmp::Ordering::Equal)
        })?;
    let out: Vec<Vec2> = lowest
        .vertices
        .iter()
        .map(|o| match *o {
            Origin::End(i, second) => {
                let (a, b) = segs[i as usize];
                if second {
                    b
                } else {
                    a
                }
            }
            Origin::Cross(i, j) => {
                // in one order whichever of the two segments the walk arrived on
                let (i, j) = (i.min(j), i.max(j));
                let (a, b) = segs[i as usize];
                let (c, d) = segs[j as usize];
                crossing(a, b, c, d)
            }
        })
        .collect();
    (out.len() >= 3).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::polygon::{find_self_intersection, signed_area};

    fn v(x: f64, y: f64) -> Vec2 {
        Vec2::new(x, y)
    }

    fn closed(points: &[Vec2]) -> Vec<(Vec2, Vec2)> {
        (0..points.len())
            .map(|i| (points[i], points[(i + 1) % points.len()]))
            .collect()
    }

    #[test]
    fn the_walk_and_the_arrangement_agree_on_self_crossing_polygons() {
        // polygons that wind round several times with random radii: crossings by the
        // hundred, T-junctions and shared points where samples repeat
        let mut state = 7u64;
        let mut uniform = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for case in 0..20 {
            let n = 300 + 40 * case;
            let turns = 1 + case % 4;
            let pts: Vec<Vec2> = (0..n)
                .map(|k| {
                    let t = std::f64::consts::TAU * turns as f64 * k as f64 / n as f64;
                    let r = 1.0 + 0.5 * uniform();
                    v(r * t.cos(), r * t.sin())
                })
                .collect();
            let segs = closed(&pts);
            let walked = outer_boundary_walked_from(&segs, 0).unwrap();
            let arranged = outer_boundary_walked_from(&segs, usize::MAX).unwrap();
            assert_eq!(walked, arranged, "case {case}");
            assert!(find_self_intersection(&walked).is_none(), "case {case}");
            assert!(signed_area(&walked) > 0.0);
        }
    }

    #[test]
    fn outer_boundary_of_a_bowtie_and_overlapping_squares() {
        // two overlapping squares: outer boundary is the union outline (8 vertices)
        let mut segs = closed(&[v(0.0, 0.0), v(2.0, 0.0), v(2.0, 2.0), v(0.0, 2.0)]);
        segs.extend(closed(&[
            v(1.0, 1.0),
            v(3.0, 1.0),
            v(3.0, 3.0),
            v(1.0, 3.0),
        ]));
        let ob = outer_boundary(&segs).unwrap();
        assert_eq!(ob.len(), 8);
        assert!((signed_area(&ob) - 7.0).abs() < 1e-12);
        // a square with an inner square that touches nothing: inner ignored
        let mut segs = closed(&[v(0.0, 0.0), v(4.0, 0.0), v(4.0, 4.0), v(0.0, 4.0)]);
        segs.extend(closed(&[
            v(1.0, 1.0),
            v(2.0, 1.0),
            v(2.0, 2.0),
            v(1.0, 2.0),
        ]));
        let ob = outer_boundary(&segs).unwrap();
        assert!((signed_area(&ob) - 16.0).abs() < 1e-12);
        // a polygon with a loop: the loop's crossing becomes a boundary vertex
        let pts = [
            v(0.0, 0.0),
            v(4.0, 0.0),
            v(4.0, 4.0),
            v(1.0, 1.0),
            v(3.0, 1.0),
            v(0.0, 4.0),
        ];
        assert!(find_self_intersection(&pts).is_some());
        let ob = outer_boundary(&closed(&pts)).unwrap();
        assert!(find_self_intersection(&ob).is_none());
        assert!(ob.iter().any(|p| (p - v(2.0, 2.0)).norm() < 1e-12));
        assert!(
            (signed_area(&ob) - 12.0).abs() < 1e-12,
            "{}",
            signed_area(&ob)
        );
        // a collinear overlap (shared edge of two squares side by side)
        let mut segs = closed(&[v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)]);
        segs.extend(closed(&[
            v(1.0, 0.5),
            v(2.0, 0.5),
            v(2.0, 1.5),
            v(1.0, 1.5),
        ]));
        let ob = outer_boundary(&segs).unwrap();
        assert!(
            (signed_area(&ob) - 2.0).abs() < 1e-12,
            "{}",
            signed_area(&ob)
        );
    }
}
