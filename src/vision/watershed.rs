//! Touching objects separated: a watershed on the Euclidean distance transform of one
//! component, its markers chosen by persistence, then the pieces that are one object merged
//! again.
//!
//! Two touching lumps form one component with a *neck*: the distance from a pixel to the
//! nearest background pixel has one peak per lump (its inscribed radius) and a saddle at the
//! neck (half the neck's width). Pixels are flooded from the highest distance down; each new
//! local maximum starts a basin, and where two basins meet, the lower one survives as its own
//! object only if the neck is clearly narrower than the lump — the saddle at most `ratio`
//! times its peak and at least one pixel below it — and the lump is not much smaller than
//! its neighbour (its peak at least half the other's). Otherwise it joins the higher basin (the
//! discretisation ripples of one lump's distance ridge never pass that test). This is a
//! marker-controlled watershed of `−distance` whose markers are the persistent maxima, in
//! one pass.
//!
//! Holes of the component count as background: the gaps between the lumps of a pile are
//! holes, and the necks inside a pile run between them. Holes of one or two pixels do not
//! ([`NOISE_HOLE`]): those are noise of the threshold. The dark spots and cracks of a textured
//! object (a coin's engraving) are holes too, and raise peaks and saddles of their own: the
//! pieces that are one object are merged again by convexity ([`super::merge`]), and each
//! resulting group that has holes is cut once more with its holes filled — a spot near a
//! lump's centre moves its peak and the cut with it, and holes inside what was found to be
//! one object are not gaps between lumps.
//!
//! Written here rather than taken from a crate: `imageproc` has distance transforms but no
//! watershed, and no maintained Rust crate offers a watershed on a component's own pixels.

use super::components::{components, Component};

/// Exact squared Euclidean distance transform of one line (Felzenszwalb and Huttenlocher):
/// `f` holds 0 on background and a large value elsewhere; `out[i] = min_j f[j] + (i − j)²`.
fn edt_1d(f: &[f64], out: &mut [f64], v: &mut [usize], z: &mut [f64]) {
    let n = f.len();
    let mut k = 0usize;
    v[0] = 0;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    let s_of = |q: usize, p: usize| {
        ((f[q] + (q * q) as f64) - (f[p] + (p * p) as f64)) / (2.0 * (q - p) as f64)
    };
    for q in 1..n {
        let mut s = s_of(q, v[k]);
        // z[0] is −∞, so k never goes below 0
        while s <= z[k] {
            k -= 1;
            s = s_of(q, v[k]);
        }
        k += 1;
        v[k] = q;
        z[k] = s;
        z[k + 1] = f64::INFINITY;
    }
    k = 0;
    for (q, o) in out.iter_mut().enumerate() {
        while z[k + 1] < q as f64 {
            k += 1;
        }
        let p = v[k];
        let d = q as f64 - p as f64;
        *o = d * d + f[p];
    }
}

/// Squared distance from each pixel of the `h × w` grid to the nearest pixel where `inside`
/// is false (0 there). The grid must have a false pixel (the padding guarantees it).
pub(crate) fn squared_distance(inside: &[bool], h: usize, w: usize) -> Vec<f64> {
    let big = ((h * h + w * w) as f64) * 4.0 + 1.0;
    let mut g: Vec<f64> = inside.iter().map(|&b| if b { big } else { 0.0 }).collect();
    let n = h.max(w);
    let (mut f, mut out) = (vec![0.0; n], vec![0.0; n]);
    let (mut v, mut z) = (vec![0usize; n], vec![0.0; n + 1]);
    // columns
    for c in 0..w {
        for r in 0..h {
            f[r] = g[r * w + c];
        }
        edt_1d(&f[..h], &mut out[..h], &mut v, &mut z);
        for r in 0..h {
            g[r * w + c] = out[r];
        }
    }
    // rows
    for r in 0..h {
        f[..w].copy_from_slice(&g[r * w..(r + 1) * w]);
        edt_1d(&f[..w], &mut out[..w], &mut v, &mut z);
        g[r * w..(r + 1) * w].copy_from_slice(&out[..w]);
    }
    g
}

fn find(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        let p = parent[i as usize];
        parent[i as usize] = parent[p as usize];
        i = p;
    }
    i
}

/// Regions whose outline is at least this convex (area inside the outer boundary over its
/// convex hull's) are not split.
const CONVEX: f64 = 0.97;

/// Lumps whose inscribed radius is below this many pixels are never split off.
const MIN_PEAK: f64 = 2.0;
/// Nor are lumps whose inscribed radius is below this fraction of their neighbour's: the
/// ripples of the distance between a lump's rim and its holes (a coin's engraving, a dark
/// spot on a stone) stay with the lump.
const PEAK_RATIO: f64 = 0.5;
/// Holes of at most this many pixels are not background to the watershed: specks left by
/// the threshold inside an object. The gaps where touching lumps meet are larger unless the
/// lumps are only a few pixels across.
const NOISE_HOLE: usize = 2;

/// Splits `comp` at its necks (see the module docs). Returns `None` when it is one lump.
/// Each returned piece is 8-connected; a split can leave slivers, which come back as small
/// pieces for the caller's size test.
pub(crate) fn split(
    comp: &Component,
    ratio: f64,
    height: usize,
    width: usize,
) -> Option<Vec<Component>> {
    let [r0, c0, r1, c1] = comp.bbox;
    let (h, w) = (r1 - r0 + 2, c1 - c0 + 2);
    // a neck is a concavity of the outline: a region whose outline is nearly convex (two
    // touching discs have a solidity of about 0.9) is one lump, whatever its holes (a coin's
    // engraving, a dark spot on a stone), and costs no distance transform
    if h < 6 || w < 6 || super::polarity::outline_solidity(comp) >= CONVEX {
        return None;
    }
    let mut inside = vec![false; h * w];
    for run in &comp.runs {
        let r = run.row as usize - r0 + 1;
        let s = run.start as usize - c0 + 1;
        let e = run.end as usize - c0 + 1;
        inside[r * w + s..r * w + e].fill(true);
    }
    // a hole of a pixel or two is noise of the threshold, not a gap between lumps
    let domain = super::merge::fill_small_holes(&inside, h, w, NOISE_HOLE);
    let mut out = cut(&inside, &domain, h, w, ratio, true)?;
    for c in &mut out {
        unpad(c, r0, c0);
        c.touches_border = c.runs.iter().any(|run| {
            run.row == 0
                || run.row as usize + 1 == height
                || run.start == 0
                || run.end as usize == width
        });
    }
    out.sort_by_key(|c| std::cmp::Reverse(c.area));
    Some(out)
}

/// The pieces of the region `own` of an `h × w` grid whose rim is outside it (in grid
/// coordinates), or `None` when it is one lump: the watershed of the distance transform of
/// `domain` (`own` and some of its holes), its pieces that are one object merged
/// ([`super::merge`]); with `again`, each group that has holes and is not nearly convex is
/// cut once more with its holes filled (see the module docs).
fn cut(
    own: &[bool],
    domain: &[bool],
    h: usize,
    w: usize,
    ratio: f64,
    again: bool,
) -> Option<Vec<Component>> {
    // the first pass's pieces (one: the whole region, when it has one basin)
    let pieces = match watershed(domain, own, h, w, ratio) {
        Some(pieces) => pieces,
        None if again => {
            let mask: Vec<u8> = own.iter().map(|&b| b as u8).collect();
            components(&mask, h, w).0
        }
        None => return None,
    };
    let mut piece_of = vec![u32::MAX; h * w];
    for (id, c) in pieces.iter().enumerate() {
        for run in &c.runs {
            let r = run.row as usize * w;
            piece_of[r + run.start as usize..r + run.end as usize].fill(id as u32);
        }
    }
    let groups = super::merge::merge(pieces, &piece_of, own, h, w);
    if !again {
        return (groups.len() >= 2).then_some(groups);
    }
    let mut out = Vec::with_capacity(groups.len());
    for g in groups {
        if super::polarity::outline_solidity(&g) >= CONVEX {
            out.push(g);
            continue;
        }
        // the group alone, in a grid of its own box and a rim
        let [gr0, gc0, gr1, gc1] = g.bbox;
        let (gh, gw) = (gr1 - gr0 + 2, gc1 - gc0 + 2);
        let mut sub = vec![false; gh * gw];
        for run in &g.runs {
            let r = (run.row as usize - gr0 + 1) * gw;
            sub[r + run.start as usize - gc0 + 1..r + run.end as usize - gc0 + 1].fill(true);
        }
        let filled = super::merge::fill_holes(&sub, gh, gw);
        let parts = if filled.iter().filter(|&&f| f).count() > g.area {
            cut(&sub, &filled, gh, gw, ratio, false)
        } else {
            None
        };
        match parts {
            Some(parts) => out.extend(parts.into_iter().map(|mut c| {
                unpad(&mut c, gr0, gc0);
                c
            })),
            None => out.push(g),
        }
    }
    (out.len() >= 2).then_some(out)
}

/// The watershed's pieces: `domain` is flooded from the maxima of its distance transform
/// down, merging basins whose neck is not clearly narrower than their lumps (see the
/// module docs); the pieces are the 8-connected parts of each basin's pixels of `own` (a
/// subset of `domain`), in grid coordinates. `None` when there is one basin.
fn watershed(
    domain: &[bool],
    own: &[bool],
    h: usize,
    w: usize,
    ratio: f64,
) -> Option<Vec<Component>> {
    let d2 = squared_distance(domain, h, w);
    // squared distances are integers: a counting sort, highest first, raster order on ties
    let max = domain
        .iter()
        .zip(&d2)
        .filter(|(&i, _)| i)
        .map(|(_, &d)| d as usize)
        .max()
        .unwrap_or(0);
    let mut start = vec![0usize; max + 2];
    for (i, &d) in d2.iter().enumerate() {
        if domain[i] {
            start[max - d as usize + 1] += 1;
        }
    }
    for k in 1..start.len() {
        start[k] += start[k - 1];
    }
    let mut order = vec![0u32; start[max + 1]];
    for (i, &d) in d2.iter().enumerate() {
        if domain[i] {
            let slot = &mut start[max - d as usize];
            order[*slot] = i as u32;
            *slot += 1;
        }
    }
    if order.is_empty() || d2[order[0] as usize].sqrt() < 2.0 * MIN_PEAK {
        return None;
    }
    const NONE: u32 = u32::MAX;
    let mut label = vec![NONE; h * w];
    let mut parent: Vec<u32> = Vec::new();
    let mut peak: Vec<f64> = Vec::new();
    let mut roots: Vec<u32> = Vec::with_capacity(8);
    let wi = w as isize;
    let offsets = [-wi - 1, -wi, -wi + 1, -1, 1, wi - 1, wi, wi + 1];
    for &p in &order {
        let p = p as usize;
        let d = d2[p].sqrt();
        roots.clear();
        // the neighbour of highest distance: p drains to it (steepest ascent), so that
        // pixels of one level do not pass a label along the level set
        let mut up: Option<(f64, u32)> = None;
        for o in offsets {
            // domain pixels are never on the rim, so p + o is in the grid
            let q = (p as isize + o) as usize;
            let l = label[q];
            if l != NONE {
                let r = find(&mut parent, l);
                if !roots.contains(&r) {
                    roots.push(r);
                }
                if up.is_none_or(|(dq, _)| d2[q] > dq) {
                    up = Some((d2[q], l));
                }
            }
        }
        let Some((_, up_label)) = up else {
            let id = parent.len() as u32;
            parent.push(id);
            peak.push(d);
            label[p] = id;
            continue;
        };
        let top = *roots
            .iter()
            .max_by(|&&a, &&b| {
                peak[a as usize]
                    .total_cmp(&peak[b as usize])
                    .then(b.cmp(&a))
            })
            .unwrap_or(&roots[0]);
        for &r in &roots {
            if r == top {
                continue;
            }
            let pk = peak[r as usize];
            let persistent = pk >= MIN_PEAK
                && pk >= PEAK_RATIO * peak[top as usize]
                && d <= ratio * pk
                && pk - d >= 1.0;
            if !persistent {
                parent[r as usize] = top;
            }
        }
        label[p] = find(&mut parent, up_label);
    }
    // final basins
    let mut basin_of_root: Vec<u32> = vec![NONE; parent.len()];
    let mut basins = 0u32;
    for i in 0..parent.len() as u32 {
        let r = find(&mut parent, i) as usize;
        if basin_of_root[r] == NONE {
            basin_of_root[r] = basins;
            basins += 1;
        }
    }
    if basins < 2 {
        return None;
    }
    // the basins' 8-connected pieces, each basin rasterised over its own box only
    let mut basin = vec![NONE; h * w];
    let mut boxes = vec![[usize::MAX, usize::MAX, 0, 0]; basins as usize];
    for i in 0..h * w {
        let l = label[i];
        if l != NONE && own[i] {
            let b = basin_of_root[find(&mut parent, l) as usize];
            basin[i] = b;
            let (r, c) = (i / w, i % w);
            let bx = &mut boxes[b as usize];
            *bx = [
                bx[0].min(r),
                bx[1].min(c),
                bx[2].max(r + 1),
                bx[3].max(c + 1),
            ];
        }
    }
    let mut pieces: Vec<Component> = Vec::new();
    let mut sub: Vec<u8> = Vec::new();
    for (b, &[br0, bc0, br1, bc1]) in boxes.iter().enumerate() {
        if br1 <= br0 {
            continue;
        }
        let (bh, bw) = (br1 - br0, bc1 - bc0);
        sub.clear();
        sub.extend(
            (0..bh * bw).map(|k| (basin[(br0 + k / bw) * w + bc0 + k % bw] == b as u32) as u8),
        );
        let (comps, _) = components(&sub, bh, bw);
        for mut c in comps {
            shift(&mut c, br0, bc0);
            pieces.push(c);
        }
    }
    Some(pieces)
}

/// From a grid with a one-pixel rim whose first pixel inside the rim is `(r0, c0)` of the
/// enclosing grid, to the enclosing grid's coordinates (pieces never lie on the rim).
fn unpad(c: &mut Component, r0: usize, c0: usize) {
    shift(c, r0, c0);
    for run in &mut c.runs {
        run.row -= 1;
        run.start -= 1;
        run.end -= 1;
    }
    c.bbox = [c.bbox[0] - 1, c.bbox[1] - 1, c.bbox[2] - 1, c.bbox[3] - 1];
}

/// Moves `c` down `dr` rows and right `dc` columns.
fn shift(c: &mut Component, dr: usize, dc: usize) {
    for run in &mut c.runs {
        run.row += dr as u32;
        run.start += dc as u32;
        run.end += dc as u32;
    }
    c.bbox = [
        c.bbox[0] + dr,
        c.bbox[1] + dc,
        c.bbox[2] + dr,
        c.bbox[3] + dc,
    ];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::needless_range_loop)]
    fn distance_transform_matches_brute_force() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for _ in 0..10 {
            let (h, w) = (rng.random_range(3..30), rng.random_range(3..30));
            let inside: Vec<bool> = (0..h * w)
                .map(|i| {
                    let (r, c) = (i / w, i % w);
                    r > 0 && c > 0 && r + 1 < h && c + 1 < w && rng.random_bool(0.8)
                })
                .collect();
            let d = squared_distance(&inside, h, w);
            for i in 0..h * w {
                let (r, c) = ((i / w) as i64, (i % w) as i64);
                let mut best = i64::MAX;
                for j in 0..h * w {
                    if !inside[j] {
                        let (rr, cc) = ((j / w) as i64, (j % w) as i64);
                        best = best.min((r - rr).pow(2) + (c - cc).pow(2));
                    }
                }
                assert_eq!(d[i], best as f64, "pixel {i}");
            }
        }
    }
}
