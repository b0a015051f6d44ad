//! The pieces of a watershed that are one object, merged again.
//!
//! The watershed of [`super::watershed`] cuts a region wherever its distance transform has a
//! saddle clearly below two peaks. Holes count as background there (the gaps between the
//! lumps of a pile are holes, and its necks run between them), so the dark spots and cracks
//! that a threshold leaves in a textured object (a coin's engraving, a mark on a stone) also
//! raise peaks and saddles, and cut the object into pieces.
//!
//! A neck between two lumps is a concavity of their union that neither lump has: the union
//! of the two pieces is clearly less convex than each of them. A cut through one object —
//! along a crack, between two spots, or several radiating from one spot — leaves pieces
//! that are no more convex than their union. So a set of adjacent pieces (a pair, or all
//! the pieces around one hole) is merged when its union is at least as convex as the least
//! convex of them; and when one of them is already as convex as one object
//! ([`ONE_OBJECT`]), only into a union at least that convex — a lump is not absorbed by the
//! ragged pieces next to it (the remains of a background region, or of a lump the spots of a
//! threshold have cut up). Convexity here is the solidity with holes filled: the pixels, and
//! those of the holes the set encloses, over the area of the convex hull of the pixel
//! squares. The set that gains most is merged first, until no set qualifies.
//!
//! The work is bounded by the region adjacency: each evaluation merges hull polygons and
//! adds hole areas (no pixel is visited), and only the sets that contain a merged group are
//! evaluated again.

use super::components::{Component, Run};
use super::polarity::{convex_hull, polygon_area};

/// As convex as one object: two touching discs are less (0.85 to 0.9), the pieces of a coin
/// cut along its engraving come back to about 0.93 and more.
const ONE_OBJECT: f64 = 0.9;

/// The indices of the rim of an `h × w` grid (`h`, `w` at least 2).
fn rim(h: usize, w: usize) -> impl Iterator<Item = usize> {
    (0..w)
        .chain((h - 1) * w..h * w)
        .chain((1..h - 1).flat_map(move |r| [r * w, r * w + w - 1]))
}

/// Floods the outside pixels 4-connected to those on `stack` (already marked `seen`),
/// calling `visit` on each.
fn flood_outside(
    own: &[bool],
    seen: &mut [bool],
    stack: &mut Vec<usize>,
    w: usize,
    mut visit: impl FnMut(usize),
) {
    let n = own.len();
    while let Some(i) = stack.pop() {
        visit(i);
        let c = i % w;
        let next = [
            i.checked_sub(w),
            (i + w < n).then_some(i + w),
            (c > 0).then(|| i - 1),
            (c + 1 < w).then_some(i + 1),
        ];
        for q in next.into_iter().flatten() {
            if !own[q] && !seen[q] {
                seen[q] = true;
                stack.push(q);
            }
        }
    }
}

/// Marks the outside pixels of an `h × w` grid that the rim reaches through 4-connected
/// outside pixels (the complement of an 8-connected region is 4-connected); the others
/// are `own` or its holes.
fn outer(own: &[bool], h: usize, w: usize) -> Vec<bool> {
    let mut seen = vec![false; h * w];
    let mut stack = Vec::new();
    for i in rim(h, w) {
        if !own[i] && !seen[i] {
            seen[i] = true;
            stack.push(i);
        }
    }
    flood_outside(own, &mut seen, &mut stack, w, |_| {});
    seen
}

/// `own` (on an `h × w` grid whose rim is outside it) with its holes filled.
pub(crate) fn fill_holes(own: &[bool], h: usize, w: usize) -> Vec<bool> {
    outer(own, h, w).iter().map(|&o| !o).collect()
}

/// `own` with its holes of at most `max_area` pixels filled.
pub(crate) fn fill_small_holes(own: &[bool], h: usize, w: usize, max_area: usize) -> Vec<bool> {
    let mut out = own.to_vec();
    let mut seen = outer(own, h, w);
    let mut stack = Vec::new();
    let mut pixels = Vec::new();
    for start in 0..h * w {
        if own[start] || seen[start] {
            continue;
        }
        seen[start] = true;
        stack.push(start);
        pixels.clear();
        flood_outside(own, &mut seen, &mut stack, w, |i| pixels.push(i));
        if pixels.len() <= max_area {
            for &i in &pixels {
                out[i] = true;
            }
        }
    }
    out
}

/// Adds to `around` the pieces among the 8-neighbours of the hole pixel `i` (holes never
/// touch the rim, so every neighbour is in the grid).
fn note_around(piece_of: &[u32], i: usize, w: usize, around: &mut Vec<u32>) {
    for q in [
        i - w - 1,
        i - w,
        i - w + 1,
        i - 1,
        i + 1,
        i + w - 1,
        i + w,
        i + w + 1,
    ] {
        let p = piece_of[q];
        if p != u32::MAX && !around.contains(&p) {
            around.push(p);
        }
    }
}

/// A hole of the region: its pixel count and the pieces around it (sorted).
struct Hole {
    area: usize,
    around: Vec<u32>,
}

/// The holes of `own` and the pieces among each hole's pixels' 8-neighbours.
fn holes(piece_of: &[u32], own: &[bool], h: usize, w: usize) -> Vec<Hole> {
    let mut seen = outer(own, h, w);
    let mut stack = Vec::new();
    let mut out = Vec::new();
    for start in 0..h * w {
        if own[start] || seen[start] {
            continue;
        }
        seen[start] = true;
        stack.push(start);
        let (mut area, mut around) = (0usize, Vec::new());
        flood_outside(own, &mut seen, &mut stack, w, |i| {
            area += 1;
            note_around(piece_of, i, w, &mut around);
        });
        around.sort_unstable();
        out.push(Hole { area, around });
    }
    out
}

/// The sets of pieces that may be one object: each pair of 8-adjacent pieces, and the
/// pieces around each hole. Each set sorted, each once.
fn candidate_sets(piece_of: &[u32], holes: &[Hole], h: usize, w: usize) -> Vec<Vec<u32>> {
    let mut sets = Vec::new();
    for r in 1..h.saturating_sub(1) {
        for c in 1..w.saturating_sub(1) {
            let i = r * w + c;
            let a = piece_of[i];
            if a == u32::MAX {
                continue;
            }
            // right, and the three below: every 8-neighbour pair once
            for q in [i + 1, i + w - 1, i + w, i + w + 1] {
                let b = piece_of[q];
                if b != u32::MAX && b != a {
                    sets.push(vec![a.min(b), a.max(b)]);
                }
            }
        }
    }
    sets.extend(
        holes
            .iter()
            .filter(|hole| hole.around.len() >= 2)
            .map(|hole| hole.around.clone()),
    );
    sets.sort_unstable();
    sets.dedup();
    sets
}

fn find(group: &mut [u32], mut i: u32) -> u32 {
    while group[i as usize] != i {
        let p = group[i as usize];
        group[i as usize] = group[p as usize];
        i = p;
    }
    i
}

/// The corners of a component's pixel squares that can be on its convex hull (the ends of
/// its runs), `(x, y)`.
fn corners(c: &Component) -> Vec<(f64, f64)> {
    let mut pts = Vec::with_capacity(4 * c.runs.len());
    for run in &c.runs {
        let (y0, y1) = (run.row as f64, run.row as f64 + 1.0);
        let (x0, x1) = (run.start as f64, run.end as f64);
        pts.extend([(x0, y0), (x1, y0), (x0, y1), (x1, y1)]);
    }
    pts
}

/// What is known of a group of pieces.
struct Group {
    /// Pixels, and those of the holes it encloses.
    filled: usize,
    /// Convex hull of its pixel squares.
    hull: Vec<(f64, f64)>,
    /// The holes next to it that it does not enclose (indices, sorted): they also touch
    /// other groups.
    open: Vec<u32>,
    /// `filled` over the area of `hull`.
    solidity: f64,
}

/// The sorted union of two sorted lists without repeats.
fn merge_sorted(a: Vec<u32>, b: Vec<u32>) -> Vec<u32> {
    if a.is_empty() {
        return b;
    }
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        let next = match (a.get(i), b.get(j)) {
            (Some(&x), Some(&y)) if x <= y => {
                i += 1;
                j += (x == y) as usize;
                x
            }
            (_, Some(&y)) => {
                j += 1;
                y
            }
            (Some(&x), None) => {
                i += 1;
                x
            }
            (None, None) => break,
        };
        out.push(next);
    }
    out
}

fn solidity(filled: usize, hull: &[(f64, f64)]) -> f64 {
    let a = polygon_area(hull);
    if a > 0.0 {
        (filled as f64 / a).min(1.0)
    } else {
        1.0
    }
}

/// The union of `set` (group representatives, sorted): its filled pixels, its hull, and
/// the open holes of its groups that it encloses (every piece around them is in the set).
fn union_of(
    set: &[u32],
    groups: &[Option<Group>],
    group: &mut [u32],
    holes: &[Hole],
) -> (usize, Vec<(f64, f64)>, Vec<u32>) {
    let mut filled = 0usize;
    let mut pts = Vec::new();
    let members: Vec<&Group> = set
        .iter()
        .filter_map(|&g| groups[g as usize].as_ref())
        .collect();
    for g in &members {
        filled += g.filled;
        pts.extend_from_slice(&g.hull);
    }
    // a hole the union encloses and no member does touches two members at least, so it is
    // in the open list of a member other than the one with the longest list
    let longest = (0..members.len())
        .max_by_key(|&i| members[i].open.len())
        .unwrap_or(0);
    let mut enclosed: Vec<u32> = Vec::new();
    for (i, g) in members.iter().enumerate() {
        if i != longest {
            enclosed.extend_from_slice(&g.open);
        }
    }
    enclosed.sort_unstable();
    enclosed.dedup();
    enclosed.retain(|&k| {
        holes[k as usize]
            .around
            .iter()
            .all(|&p| set.binary_search(&find(group, p)).is_ok())
    });
    filled += enclosed
        .iter()
        .map(|&k| holes[k as usize].area)
        .sum::<usize>();
    (filled, convex_hull(pts), enclosed)
}

/// Merges the pieces (`piece_of`: the piece of each pixel of an `h × w` grid whose rim is
/// outside `own`) that are one object (see the module docs). Returns the merged pieces.
pub(crate) fn merge(
    pieces: Vec<Component>,
    piece_of: &[u32],
    own: &[bool],
    h: usize,
    w: usize,
) -> Vec<Component> {
    let n = pieces.len();
    if n < 2 {
        return pieces;
    }
    let holes = holes(piece_of, own, h, w);
    let sets = candidate_sets(piece_of, &holes, h, w);
    let mut group: Vec<u32> = (0..n as u32).collect();
    let mut groups: Vec<Option<Group>> = pieces
        .iter()
        .map(|c| {
            let hull = convex_hull(corners(c));
            Some(Group {
                solidity: solidity(c.area, &hull),
                filled: c.area,
                hull,
                open: Vec::new(),
            })
        })
        .collect();
    // a hole inside one piece is filled in it; the others are open to each piece around
    for (k, hole) in holes.iter().enumerate() {
        for &p in &hole.around {
            if let Some(g) = groups[p as usize].as_mut() {
                if hole.around.len() == 1 {
                    g.filled += hole.area;
                } else {
                    g.open.push(k as u32);
                }
            }
        }
    }
    for g in groups.iter_mut().flatten() {
        g.solidity = solidity(g.filled, &g.hull);
    }
    // the sets that hold a piece of each group and another group's (sorted), each set's
    // groups and gain when last evaluated (`None`: fewer than two groups, or not one object)
    let mut live: Vec<Vec<u32>> = vec![Vec::new(); n];
    for (k, set) in sets.iter().enumerate() {
        for &p in set {
            live[p as usize].push(k as u32);
        }
    }
    let mut members: Vec<Vec<u32>> = vec![Vec::new(); sets.len()];
    let mut gain: Vec<Option<f64>> = vec![None; sets.len()];
    let mut dirty: Vec<u32> = (0..sets.len() as u32).collect();
    // each round merges two groups at least
    for _ in 1..n {
        for &k in &dirty {
            let k = k as usize;
            let m = &mut members[k];
            m.clear();
            m.extend(sets[k].iter().map(|&p| find(&mut group, p)));
            m.sort_unstable();
            m.dedup();
            gain[k] = None;
            if m.len() < 2 {
                continue;
            }
            let (filled, hull, _) = union_of(m, &groups, &mut group, &holes);
            let s = solidity(filled, &hull);
            let (mut least, mut most) = (f64::INFINITY, 0.0f64);
            for g in m.iter().filter_map(|&g| groups[g as usize].as_ref()) {
                least = least.min(g.solidity);
                most = most.max(g.solidity);
            }
            // at least as convex as its least convex piece; and a piece already as convex
            // as one object is only merged into one
            if s >= least && (most < ONE_OBJECT || s >= ONE_OBJECT) {
                gain[k] = Some(s - least);
            }
        }
        let best = gain
            .iter()
            .enumerate()
            .filter_map(|(k, g)| g.map(|g| (g, k)))
            .fold(None, |b: Option<(f64, usize)>, (g, k)| match b {
                Some((bg, _)) if bg >= g => b,
                _ => Some((g, k)),
            });
        let Some((_, k)) = best else {
            break;
        };
        let set = members[k].clone();
        let (filled, hull, enclosed) = union_of(&set, &groups, &mut group, &holes);
        let keep = set[0];
        let mut open: Vec<u32> = Vec::new();
        let mut sets_now: Vec<u32> = Vec::new();
        for &g in &set {
            if let Some(gr) = groups[g as usize].take() {
                open = merge_sorted(open, gr.open);
            }
            sets_now = merge_sorted(sets_now, std::mem::take(&mut live[g as usize]));
            group[g as usize] = keep;
        }
        open.retain(|k| enclosed.binary_search(k).is_err());
        groups[keep as usize] = Some(Group {
            solidity: solidity(filled, &hull),
            filled,
            hull,
            open,
        });
        // the new group's sets are evaluated again; those now inside it are dropped
        sets_now.retain(|&k| {
            let outside = sets[k as usize]
                .iter()
                .any(|&p| find(&mut group, p) != keep);
            if !outside {
                gain[k as usize] = None;
            }
            outside
        });
        dirty.clone_from(&sets_now);
        live[keep as usize] = sets_now;
    }
    // each group's pixels: its pieces' runs, in raster order, touching runs joined
    let mut runs_of: Vec<Vec<Run>> = vec![Vec::new(); n];
    let mut box_of: Vec<[usize; 4]> = vec![[usize::MAX, usize::MAX, 0, 0]; n];
    for (p, c) in pieces.into_iter().enumerate() {
        let g = find(&mut group, p as u32) as usize;
        runs_of[g].extend(c.runs);
        let b = &mut box_of[g];
        *b = [
            b[0].min(c.bbox[0]),
            b[1].min(c.bbox[1]),
            b[2].max(c.bbox[2]),
            b[3].max(c.bbox[3]),
        ];
    }
    let mut out = Vec::new();
    for (g, mut runs) in runs_of.into_iter().enumerate() {
        if runs.is_empty() {
            continue;
        }
        runs.sort_unstable_by_key(|r| (r.row, r.start));
        let mut joined: Vec<Run> = Vec::with_capacity(runs.len());
        for r in runs {
            match joined.last_mut() {
                Some(last) if last.row == r.row && last.end == r.start => last.end = r.end,
                _ => joined.push(r),
            }
        }
        out.push(Component {
            area: joined.iter().map(|r| (r.end - r.start) as usize).sum(),
            bbox: box_of[g],
            touches_border: false,
            runs: joined,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::components::components;
    use super::*;

    /// The pieces of a label grid (0 outside; every label one 8-connected piece) and the
    /// piece of each pixel.
    fn pieces_of(labels: &[u8], h: usize, w: usize) -> (Vec<Component>, Vec<u32>, Vec<bool>) {
        let mut pieces = Vec::new();
        let mut piece_of = vec![u32::MAX; h * w];
        for l in 1..=labels.iter().copied().max().unwrap_or(0) {
            let mask: Vec<u8> = labels.iter().map(|&v| (v == l) as u8).collect();
            for c in components(&mask, h, w).0 {
                for run in &c.runs {
                    let r = run.row as usize * w;
                    piece_of[r + run.start as usize..r + run.end as usize]
                        .fill(pieces.len() as u32);
                }
                pieces.push(c);
            }
        }
        let own = labels.iter().map(|&v| v > 0).collect();
        (pieces, piece_of, own)
    }

    /// A grid `n` pixels square: `label(x, y)` at each pixel centre, 0 on the rim.
    fn grid(n: usize, label: impl Fn(f64, f64) -> u8) -> Vec<u8> {
        (0..n * n)
            .map(|i| {
                let (r, c) = (i / n, i % n);
                if r == 0 || c == 0 || r + 1 == n || c + 1 == n {
                    0
                } else {
                    label(c as f64, r as f64)
                }
            })
            .collect()
    }

    fn merged(labels: &[u8], n: usize) -> usize {
        let (pieces, piece_of, own) = pieces_of(labels, n, n);
        merge(pieces, &piece_of, &own, n, n).len()
    }

    #[test]
    fn sectors_around_a_spot_are_one_object() {
        // a disc cut into three sectors by lines from a dark spot near its centre: no two
        // sectors make a convex union, the three do
        let n = 64;
        let labels = grid(n, |x, y| {
            let (dx, dy) = (x - 34.0, y - 30.0);
            if (x - 32.0).hypot(y - 32.0) > 25.0 || dx.hypot(dy) < 2.5 {
                return 0;
            }
            let a = dy.atan2(dx).rem_euclid(std::f64::consts::TAU);
            1 + (3.0 * a / std::f64::consts::TAU) as u8 % 3
        });
        let (pieces, _, _) = pieces_of(&labels, n, n);
        assert_eq!(pieces.len(), 3);
        assert_eq!(merged(&labels, n), 1);
    }

    #[test]
    fn a_disc_cut_by_a_crack_is_one_object() {
        // the two sides of a crack that stops short of the rim at both ends (a hole), and
        // a bridge across it: the union, crack filled, is the disc
        let n = 64;
        let labels = grid(n, |x, y| {
            if (x - 32.0).hypot(y - 32.0) > 25.0 || (x == 22.0 && (14.0..50.0).contains(&y)) {
                0
            } else if x < 22.0 || (x == 22.0 && y < 14.0) {
                1
            } else {
                2
            }
        });
        assert_eq!(merged(&labels, n), 1);
    }

    #[test]
    fn touching_discs_stay_apart() {
        for overlap in [0.8, 0.9, 1.0] {
            let n = 110;
            let (r, d) = (22.0, 2.0 * 22.0 * overlap);
            let labels = grid(n, |x, y| {
                let (a, b) = ((x - 30.0).hypot(y - 55.0), (x - 30.0 - d).hypot(y - 55.0));
                if a < r && (a <= b || b >= r) {
                    1
                } else if b < r {
                    2
                } else {
                    0
                }
            });
            assert_eq!(merged(&labels, n), 2, "overlap {overlap}");
        }
    }

    #[test]
    fn a_lump_is_not_absorbed_by_a_ragged_neighbour() {
        // a disc touching the inside of an arch: their union is more convex than the arch,
        // much less than the disc
        let n = 100;
        let labels = grid(n, |x, y| {
            let (a, b) = ((x - 50.0).hypot(y - 51.0), (x - 50.0).hypot(y - 62.0));
            if a < 15.0 {
                1
            } else if b < 40.0 && b > 26.0 && y < 62.0 {
                2
            } else {
                0
            }
        });
        let (pieces, piece_of, own) = pieces_of(&labels, n, n);
        assert_eq!(pieces.len(), 2);
        // they touch
        let mask: Vec<u8> = own.iter().map(|&b| b as u8).collect();
        assert_eq!(components(&mask, n, n).0.len(), 1);
        assert_eq!(merge(pieces, &piece_of, &own, n, n).len(), 2);
    }

    #[test]
    fn holes_are_filled_by_size() {
        // a square with holes of 1, 2 and 9 pixels and a notch open to the outside
        let n = 20;
        let mut own: Vec<bool> = (0..n * n)
            .map(|i| (2..18).contains(&(i / n)) && (2..18).contains(&(i % n)))
            .collect();
        let hole = |own: &mut Vec<bool>, r: usize, c: usize| own[r * n + c] = false;
        hole(&mut own, 5, 5);
        hole(&mut own, 5, 10);
        hole(&mut own, 5, 11);
        for r in 10..13 {
            for c in 10..13 {
                hole(&mut own, r, c);
            }
        }
        for r in 2..8 {
            hole(&mut own, r, 15);
        }
        let count = |m: &[bool]| m.iter().filter(|&&b| b).count();
        let base = count(&own);
        assert_eq!(count(&fill_small_holes(&own, n, n, 0)), base);
        assert_eq!(count(&fill_small_holes(&own, n, n, 1)), base + 1);
        assert_eq!(count(&fill_small_holes(&own, n, n, 2)), base + 3);
        assert_eq!(count(&fill_holes(&own, n, n)), base + 12);
    }
}
