//! Connected components of a binary mask, 8-connected, largest first.
//!
//! Written by hand rather than taken from `imageproc::region_labelling`: that labels every
//! pixel into a `u32` image (4 bytes per pixel written and read back) through the `image`
//! crate's generic pixel access, and panics on images of 2³² pixels or more. Here the mask
//! is read once as runs of foreground pixels (eight bytes at a time where a row is uniform),
//! runs of consecutive rows are joined with a union–find, and only the runs are stored: a
//! lump of a million pixels is a few thousand runs.

/// A horizontal run of foreground pixels: `row`, columns `start..end`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Run {
    pub row: u32,
    pub start: u32,
    pub end: u32,
}

/// One connected component of the foreground.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Component {
    /// Number of pixels.
    pub area: usize,
    /// Bounding box: first row, first column, last row + 1, last column + 1.
    pub bbox: [usize; 4],
    /// Whether a pixel lies on the first or last row or column.
    pub touches_border: bool,
    /// The component's runs, in raster order (the first is the topmost, leftmost).
    pub runs: Vec<Run>,
}

/// Whether some byte of `w` is zero.
#[inline]
fn has_zero_byte(w: u64) -> bool {
    const LO: u64 = 0x0101_0101_0101_0101;
    const HI: u64 = 0x8080_8080_8080_8080;
    (w.wrapping_sub(LO) & !w & HI) != 0
}

/// Appends the runs of nonzero bytes of one row.
fn row_runs(row: &[u8], r: u32, out: &mut Vec<Run>) {
    let n = row.len();
    let mut i = 0;
    let mut inside = false;
    let mut start = 0;
    while i < n {
        if i + 8 <= n {
            if let Ok(bytes) = <[u8; 8]>::try_from(&row[i..i + 8]) {
                let w = u64::from_ne_bytes(bytes);
                // skip eight pixels at a time inside uniform stretches
                if (!inside && w == 0) || (inside && !has_zero_byte(w)) {
                    i += 8;
                    continue;
                }
            }
        }
        let v = row[i] != 0;
        if v != inside {
            if v {
                start = i;
            } else {
                out.push(Run {
                    row: r,
                    start: start as u32,
                    end: i as u32,
                });
            }
            inside = v;
        }
        i += 1;
    }
    if inside {
        out.push(Run {
            row: r,
            start: start as u32,
            end: n as u32,
        });
    }
}

fn find(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        let p = parent[i as usize];
        parent[i as usize] = parent[p as usize];
        i = p;
    }
    i
}

fn union(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra != rb {
        // the smaller index stays the root, so a root is its component's first run
        let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
        parent[hi as usize] = lo;
    }
}

/// Foreground statistics of a mask, returned with its components.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct Coverage {
    /// Number of foreground pixels.
    pub foreground: usize,
    /// Number of pixels.
    pub total: usize,
}

/// The 8-connected components of the nonzero bytes of a row-major `height × width` mask,
/// largest first (ties: the one whose first pixel comes first in raster order).
/// `data.len()` must be `height * width` (checked by the caller).
pub(crate) fn components(data: &[u8], height: usize, width: usize) -> (Vec<Component>, Coverage) {
    let (runs, row_first) = mask_runs(data, height, width);
    label(runs, &row_first, height, width)
}

/// [`components`] of the mask and of its complement (the zero bytes), from one pass over
/// the pixels: the complement's runs are the gaps between the mask's.
pub(crate) fn components_and_complement(
    data: &[u8],
    height: usize,
    width: usize,
) -> ((Vec<Component>, Coverage), (Vec<Component>, Coverage)) {
    let (runs, row_first) = mask_runs(data, height, width);
    let mut gaps: Vec<Run> = Vec::with_capacity(runs.len() + height);
    let mut gap_first: Vec<usize> = Vec::with_capacity(height + 1);
    for r in 0..height {
        gap_first.push(gaps.len());
        let mut prev = 0u32;
        for run in &runs[row_first[r]..row_first[r + 1]] {
            if run.start > prev {
                gaps.push(Run {
                    row: r as u32,
                    start: prev,
                    end: run.start,
                });
            }
            prev = run.end;
        }
        if (prev as usize) < width {
            gaps.push(Run {
                row: r as u32,
                start: prev,
                end: width as u32,
            });
        }
    }
    gap_first.push(gaps.len());
    (
        label(runs, &row_first, height, width),
        label(gaps, &gap_first, height, width),
    )
}

/// The runs of nonzero bytes in raster order, and the index of each row's first run
/// (`height + 1` entries).
fn mask_runs(data: &[u8], height: usize, width: usize) -> (Vec<Run>, Vec<usize>) {
    let mut runs: Vec<Run> = Vec::new();
    let mut row_first: Vec<usize> = Vec::with_capacity(height + 1);
    for r in 0..height {
        row_first.push(runs.len());
        row_runs(&data[r * width..(r + 1) * width], r as u32, &mut runs);
    }
    row_first.push(runs.len());
    (runs, row_first)
}

/// The components of runs given in raster order, largest first.
fn label(
    runs: Vec<Run>,
    row_first: &[usize],
    height: usize,
    width: usize,
) -> (Vec<Component>, Coverage) {
    let mut parent: Vec<u32> = (0..runs.len() as u32).collect();
    for r in 1..height {
        let (prev_lo, prev_hi) = (row_first[r - 1], row_first[r]);
        let cur_hi = row_first[r + 1];
        let mut j = prev_lo;
        for i in prev_hi..cur_hi {
            let run = runs[i];
            // runs of the previous row that end left of this one touch no later run either
            while j < prev_hi && runs[j].end < run.start {
                j += 1;
            }
            // 8-connectivity: columns [start - 1, end] of the row above
            let mut k = j;
            while k < prev_hi && runs[k].start <= run.end {
                union(&mut parent, i as u32, k as u32);
                k += 1;
            }
        }
    }

    let mut index_of_root: Vec<u32> = vec![u32::MAX; runs.len()];
    let mut comps: Vec<Component> = Vec::new();
    let mut foreground = 0usize;
    for (i, &run) in runs.iter().enumerate() {
        let root = find(&mut parent, i as u32) as usize;
        let (r, s, e) = (run.row as usize, run.start as usize, run.end as usize);
        foreground += e - s;
        if index_of_root[root] == u32::MAX {
            index_of_root[root] = comps.len() as u32;
            comps.push(Component {
                area: 0,
                bbox: [r, s, r + 1, e],
                touches_border: false,
                runs: Vec::new(),
            });
        }
        let c = &mut comps[index_of_root[root] as usize];
        c.area += e - s;
        c.bbox[0] = c.bbox[0].min(r);
        c.bbox[1] = c.bbox[1].min(s);
        c.bbox[2] = c.bbox[2].max(r + 1);
        c.bbox[3] = c.bbox[3].max(e);
        c.touches_border |= r == 0 || r + 1 == height || s == 0 || e == width;
        c.runs.push(run);
    }
    // stable: equal areas keep raster order of their first pixel
    comps.sort_by_key(|c| std::cmp::Reverse(c.area));
    (
        comps,
        Coverage {
            foreground,
            total: height * width,
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mask(rows: &[&str]) -> (Vec<u8>, usize, usize) {
        let h = rows.len();
        let w = rows[0].len();
        let data = rows
            .iter()
            .flat_map(|r| r.bytes().map(|b| (b == b'#') as u8))
            .collect();
        (data, h, w)
    }

    #[test]
    fn the_complement_from_the_gaps_is_the_complement_labelled() {
        // random masks from sparse specks to dense blobs, against labelling the inverted mask
        let mut state = 99u64;
        let mut next = || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 33) as f64 / (1u64 << 31) as f64
        };
        for case in 0..200 {
            let (h, w) = (1 + case % 17, 1 + (case * 7) % 23);
            let p = next();
            let data: Vec<u8> = (0..h * w).map(|_| (next() < p) as u8).collect();
            let inverse: Vec<u8> = data.iter().map(|&v| 1 - v).collect();
            let (a, b) = components_and_complement(&data, h, w);
            assert_eq!(a, components(&data, h, w), "case {case}");
            assert_eq!(b, components(&inverse, h, w), "case {case}");
        }
    }

    #[test]
    fn eight_connected_largest_first() {
        let (d, h, w) = mask(&[
            "..........",
            ".##....#..",
            ".##...#...",
            "...#......",
            "......###.",
            "......#.#.",
            "......###.",
            "..........",
        ]);
        let (c, cov) = components(&d, h, w);
        assert_eq!(cov.foreground, 15);
        assert_eq!(c.len(), 3);
        // the ring of 8 (hole ignored), then the 2x2 block with its diagonal pixel, then the
        // diagonal pair
        assert_eq!(c[0].area, 8);
        assert_eq!(c[0].bbox, [4, 6, 7, 9]);
        assert_eq!(c[1].area, 5);
        assert_eq!(c[1].bbox, [1, 1, 4, 4]);
        assert_eq!(c[2].area, 2);
        assert!(c.iter().all(|c| !c.touches_border));
    }

    #[test]
    fn long_rows_use_the_word_path() {
        // 37 columns: uniform 8-byte words inside and outside, ragged ends
        let w = 37;
        let h = 5;
        let mut d = vec![0u8; w * h];
        for c in 3..30 {
            d[2 * w + c] = 255;
        }
        d[3 * w + 30] = 1; // diagonal neighbour of the run's end
        d[4 * w] = 7; // touches the border
        let (c, _) = components(&d, h, w);
        assert_eq!(c.len(), 2);
        assert_eq!(c[0].area, 28);
        assert_eq!(c[0].bbox, [2, 3, 4, 31]);
        assert!(c[1].touches_border);
    }

    #[test]
    fn brute_force_flood_fill_agrees() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for _ in 0..20 {
            let (h, w) = (rng.random_range(1..40), rng.random_range(1..40));
            let d: Vec<u8> = (0..h * w).map(|_| rng.random_bool(0.45) as u8).collect();
            let (c, _) = components(&d, h, w);
            // flood fill
            let mut seen = vec![false; h * w];
            let mut areas = Vec::new();
            for s in 0..h * w {
                if d[s] == 0 || seen[s] {
                    continue;
                }
                let mut stack = vec![s];
                seen[s] = true;
                let mut n = 0;
                while let Some(p) = stack.pop() {
                    n += 1;
                    let (r, col) = ((p / w) as i64, (p % w) as i64);
                    for dr in -1..=1 {
                        for dc in -1..=1 {
                            let (rr, cc) = (r + dr, col + dc);
                            if rr >= 0 && cc >= 0 && rr < h as i64 && cc < w as i64 {
                                let q = rr as usize * w + cc as usize;
                                if d[q] != 0 && !seen[q] {
                                    seen[q] = true;
                                    stack.push(q);
                                }
                            }
                        }
                    }
                }
                areas.push(n);
            }
            areas.sort_unstable_by(|a, b| b.cmp(a));
            let got: Vec<usize> = c.iter().map(|c| c.area).collect();
            assert_eq!(got, areas);
        }
    }
}
