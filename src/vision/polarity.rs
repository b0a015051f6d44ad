//! Which side of the threshold is the object: the side that holds *lumps* inside the image.
//!
//! Objects are lumps: closed regions, nearly convex, surrounded by background. The
//! background is what runs out to the image border: a belt, or in a dense pile the network
//! of crevices between the stones, whose enclosed pockets are far from convex (curved
//! triangles and squares with cusps, solidity below 0.5). The rule:
//!
//! 1. for each side, add up the pixels of its regions of at least `min_area` pixels that do
//!    not touch the image border and are lump-like (solidity — area over convex-hull area —
//!    at least [`LUMP_SOLIDITY`]) — unless most of that side's inner pixels are in regions
//!    that are not lump-like: then the side is a crevice network and counts 0. The side
//!    with more is the object side. Lumps on a belt decide here.
//! 2. if neither side has more (a dense pile whose stones touch each other and the border
//!    form one network, and its pockets are not lumps), the regions that touch the border
//!    are first split at their necks (the watershed of [`super::watershed`]) and the
//!    lump-like pieces that do not touch the border are added up the same way;
//! 3. if that still does not decide (one object cut by the border and nothing else), the
//!    border is taken to be mostly background.

use super::components::Component;
use super::watershed::split;

/// Regions at least this convex count as lumps.
pub(crate) const LUMP_SOLIDITY: f64 = 0.75;

fn cross(o: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
}

/// The convex hull of `pts`, counter-clockwise in `(x, y)` without collinear vertices
/// (Andrew's monotone chain; the points are sorted here). Fewer than three distinct points
/// come back as they are.
pub(crate) fn convex_hull(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut hull: Vec<(f64, f64)> = Vec::with_capacity(pts.len() + 1);
    for pass in 0..2 {
        // the upper chain never pops the lower one
        let floor = if pass == 0 { 2 } else { hull.len() + 1 };
        let n = pts.len();
        for k in 0..n {
            let p = if pass == 0 { pts[k] } else { pts[n - 1 - k] };
            if pass == 1 && k == 0 {
                continue;
            }
            while hull.len() >= floor && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
    }
    hull.pop();
    hull
}

/// Area of a simple polygon (0 for fewer than three vertices).
pub(crate) fn polygon_area(p: &[(f64, f64)]) -> f64 {
    let n = p.len();
    if n < 3 {
        return 0.0;
    }
    0.5 * (0..n)
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % n]);
            a.0 * b.1 - a.1 * b.0
        })
        .sum::<f64>()
        .abs()
}

/// Area of the convex hull of `pts`.
pub(crate) fn hull_area(pts: Vec<(f64, f64)>) -> f64 {
    polygon_area(&convex_hull(pts))
}

/// Pixel count over the area of the convex hull of the component's pixel squares.
pub(crate) fn solidity(c: &Component) -> f64 {
    let mut pts: Vec<(f64, f64)> = Vec::with_capacity(4 * c.runs.len());
    for r in &c.runs {
        let (y0, y1) = (r.row as f64, r.row as f64 + 1.0);
        let (x0, x1) = (r.start as f64, r.end as f64);
        pts.extend([(x0, y0), (x1, y0), (x0, y1), (x1, y1)]);
    }
    let area = hull_area(pts);
    if area > 0.0 {
        c.area as f64 / area
    } else {
        1.0
    }
}

/// The area inside the outer boundary (holes filled) over its convex hull's: how convex the
/// outline is, whatever the holes.
pub(crate) fn outline_solidity(c: &Component) -> f64 {
    let Ok(crossings) = super::marching::trace_outer(c) else {
        return 0.0;
    };
    let poly = super::marching::midpoints(&crossings);
    let n = poly.len();
    let area = 0.5
        * (0..n)
            .map(|i| {
                let (a, b) = (poly[i], poly[(i + 1) % n]);
                a.x * b.y - a.y * b.x
            })
            .sum::<f64>()
            .abs();
    let hull = hull_area(poly.iter().map(|p| (p.x, p.y)).collect());
    if hull > 0.0 {
        area / hull
    } else {
        1.0
    }
}

/// The pixels of a side's lump-like inner regions, or 0 when most of its inner pixels are
/// in regions that are not lump-like (the pockets of a crevice network).
fn lump_area<'c>(comps: impl Iterator<Item = &'c Component>, min_area: usize) -> usize {
    let (mut lumps, mut inner) = (0, 0);
    for c in comps.filter(|c| c.area >= min_area && !c.touches_border) {
        inner += c.area;
        if solidity(c) >= LUMP_SOLIDITY {
            lumps += c.area;
        }
    }
    if 2 * lumps >= inner {
        lumps
    } else {
        0
    }
}

/// Step 2: the lump-like pieces of the border regions, split at their necks.
fn split_lump_area(comps: &[Component], min_area: usize, ratio: f64, h: usize, w: usize) -> usize {
    comps
        .iter()
        .filter(|c| c.area >= min_area && c.touches_border)
        .filter_map(|c| split(c, ratio, h, w))
        .map(|pieces| lump_area(pieces.iter(), min_area))
        .sum()
}

/// `Some(true)` if the bright side holds the lumps, `Some(false)` if the dark side does,
/// `None` when neither does (the caller falls back to the border).
pub(crate) fn bright_from_lumps(
    bright: &[Component],
    dark: &[Component],
    min_area: usize,
    ratio: f64,
    (h, w): (usize, usize),
) -> Option<bool> {
    let (b, d) = (
        lump_area(bright.iter(), min_area),
        lump_area(dark.iter(), min_area),
    );
    if b != d {
        return Some(b > d);
    }
    let (b, d) = (
        split_lump_area(bright, min_area, ratio, h, w),
        split_lump_area(dark, min_area, ratio, h, w),
    );
    (b != d).then_some(b > d)
}

#[cfg(test)]
mod tests {
    use super::super::components::components;
    use super::*;

    #[test]
    fn solidity_of_a_square_a_disc_and_a_pocket() {
        let (h, w) = (60, 60);
        let square: Vec<u8> = (0..h * w)
            .map(|i| ((10..30).contains(&(i / w)) && (10..30).contains(&(i % w))) as u8)
            .collect();
        let (c, _) = components(&square, h, w);
        assert!((solidity(&c[0]) - 1.0).abs() < 1e-12);
        // the pocket between four touching discs of radius 20 centred on a square's corners
        let pocket: Vec<u8> = (0..h * w)
            .map(|i| {
                let (y, x) = ((i / w) as f64, (i % w) as f64);
                let out = [(10.0, 10.0), (50.0, 10.0), (10.0, 50.0), (50.0, 50.0)]
                    .iter()
                    .all(|(cx, cy)| (x - cx).hypot(y - cy) > 20.0);
                (out && (10.0..=50.0).contains(&x) && (10.0..=50.0).contains(&y)) as u8
            })
            .collect();
        let (c, _) = components(&pocket, h, w);
        let s = solidity(&c[0]);
        assert!(s < 0.6, "{s}");
    }
}
