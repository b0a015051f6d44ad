//! One object's contour: its outer boundary traced, each boundary point placed at sub-pixel
//! precision (midpoints in a mask; on the grey levels by the partial-area effect in an
//! image), mapped to the plane and fitted.

use std::borrow::Cow;

use super::components::Component;
use super::frame::Kept;
use super::marching::{self, interpolated, midpoints, partial_area, trace_outer, Levels};
use super::{GreyLevels, ImageView, Pixel, VisionOptions};
use crate::contour::Contour;
use crate::error::{Error, Result};
use crate::geometry::Vec2;

/// One object found in an image: a connected component of the foreground (or a piece of
/// one, split off at a neck; or one label of a label image) and its contour.
#[derive(Debug, Clone, PartialEq)]
pub struct ImageObject {
    /// Number of pixels.
    pub pixel_area: usize,
    /// Area in plane units: `pixel_area` times the area of one pixel of
    /// [`VisionOptions::frame`] (the same units as [`Contour::area`]).
    pub area: f64,
    /// Whether the object was separated from touching neighbours (see
    /// [`VisionOptions::split_touching`]).
    pub split: bool,
    /// The label it came from (label images only).
    pub label: Option<i64>,
    /// Bounding box in pixels: first row, first column, last row + 1, last column + 1.
    pub bbox: [usize; 4],
    /// Whether the object touches the image border (its visible contour is then not the
    /// object's).
    pub touches_border: bool,
    /// The sub-pixel outer boundary in plane coordinates, counter-clockwise, before the
    /// fit.
    pub boundary: Vec<Vec2>,
    /// The fitted contour, or why the boundary could not be fitted.
    pub contour: Result<Contour>,
}

/// The grey image seen through its polarity (large on the object).
pub(super) struct Grey<'a, 'b, T> {
    pub(super) img: &'b ImageView<'a, T>,
    pub(super) sign: f64,
}

impl<T: Pixel> Levels for Grey<'_, '_, T> {
    fn dims(&self) -> (usize, usize) {
        (self.img.height, self.img.width)
    }
    #[inline]
    fn value(&self, r: usize, c: usize) -> f64 {
        self.sign * self.img.get(r, c).value()
    }
}

/// The grey image around one object split off a larger region: pixels of its neighbours
/// (foreground, not its own) read as background, so that the cut between two touching
/// objects is placed midway between their pixels.
struct Cut<'g, 'a, 'b, T> {
    grey: &'g Grey<'a, 'b, T>,
    bin: &'g [u8],
    own: Vec<bool>,
    /// First row and column of `own`, its width.
    r0: usize,
    c0: usize,
    w: usize,
    h: usize,
    background: f64,
}

impl<'g, 'a, 'b, T: Pixel> Cut<'g, 'a, 'b, T> {
    fn new(grey: &'g Grey<'a, 'b, T>, bin: &'g [u8], comp: &Component, background: f64) -> Self {
        let pad = 4;
        let [r0, c0, r1, c1] = comp.bbox;
        let (r0, c0) = (r0.saturating_sub(pad), c0.saturating_sub(pad));
        let (h, w) = (r1 + pad - r0, c1 + pad - c0);
        let mut own = vec![false; h * w];
        for run in &comp.runs {
            let r = run.row as usize - r0;
            own[r * w + run.start as usize - c0..r * w + run.end as usize - c0].fill(true);
        }
        Self {
            grey,
            bin,
            own,
            r0,
            c0,
            w,
            h,
            background,
        }
    }
}

impl<T: Pixel> Levels for Cut<'_, '_, '_, T> {
    fn dims(&self) -> (usize, usize) {
        self.grey.dims()
    }
    #[inline]
    fn value(&self, r: usize, c: usize) -> f64 {
        let width = self.grey.img.width;
        if self.bin[r * width + c] != 0 {
            let (lr, lc) = (r.wrapping_sub(self.r0), c.wrapping_sub(self.c0));
            let own = lr < self.h && lc < self.w && self.own[lr * self.w + lc];
            if !own {
                return self.background;
            }
        }
        self.grey.value(r, c)
    }
}

/// Where the sub-pixel positions of a boundary come from.
pub(super) enum Placement<'a, 'b, T> {
    /// Midpoints between the inside and outside pixels.
    Mask,
    /// Grey levels, with the binarised image.
    Grey(Grey<'a, 'b, T>, GreyLevels, &'b [u8]),
}

/// Averages runs of `k` consecutive points so that at most `max` remain (0: all).
fn reduce(points: &[Vec2], max: usize) -> Cow<'_, [Vec2]> {
    let n = points.len();
    if max == 0 || n <= max {
        return Cow::Borrowed(points);
    }
    let k = n.div_ceil(max);
    Cow::Owned(
        points
            .chunks(k)
            .map(|c| c.iter().fold(Vec2::zeros(), |a, p| a + p) / c.len() as f64)
            .collect(),
    )
}

fn fit_points(points: &[Vec2], opts: &VisionOptions) -> Result<Contour> {
    let raw: Vec<[f64; 2]> = points
        .iter()
        .map(|p| {
            let q = opts.frame.to_plane(p.x, p.y);
            [q.x, q.y]
        })
        .collect();
    // the outline's resolution is the pixel: a ragged boundary is smoothed in pixels
    let pixel = 0.5 * (opts.frame.pixel_size[0] + opts.frame.pixel_size[1]);
    Contour::fit_outline(&raw, &opts.fit, Some(pixel))
}

fn grey_candidates<L: Levels>(
    crossings: &[marching::Crossing],
    img: &L,
    l: &GreyLevels,
    sign: f64,
) -> Vec<Vec<Vec2>> {
    let lin = interpolated(crossings, img, sign * l.threshold);
    let pa = partial_area(
        crossings,
        &lin,
        img,
        sign * l.background,
        sign * l.foreground,
    );
    vec![pa, lin]
}

/// Traces, places and fits one component. The partial-area positions are tried first, then
/// the marching-squares positions, then those without reduction: a polygon that folds on
/// itself at a one-pixel neck can only come from the refinements.
pub(super) fn extract<T: Pixel>(
    kept: &Kept,
    placement: &Placement<'_, '_, T>,
    opts: &VisionOptions,
) -> Result<ImageObject> {
    let comp = &kept.comp;
    let crossings = trace_outer(comp)?;
    let candidates: Vec<Vec<Vec2>> = match placement {
        Placement::Mask => vec![midpoints(&crossings)],
        Placement::Grey(grey, levels, bin) => {
            let sign = grey.sign;
            if kept.split {
                let cut = Cut::new(grey, bin, comp, sign * levels.background);
                grey_candidates(&crossings, &cut, levels, sign)
            } else {
                grey_candidates(&crossings, grey, levels, sign)
            }
        }
    };
    let mut attempts: Vec<(usize, usize)> = (0..candidates.len())
        .map(|i| (i, opts.max_points))
        .collect();
    if opts.max_points != 0 && candidates.iter().any(|c| c.len() > opts.max_points) {
        attempts.push((candidates.len() - 1, 0));
    }
    let mut result = Err(Error::numerical("extract", "no boundary candidate"));
    for (i, max) in attempts {
        result = fit_points(&reduce(&candidates[i], max), opts);
        match result {
            Err(Error::SelfIntersecting { .. }) | Err(Error::SplineSelfIntersecting { .. }) => {
                continue
            }
            _ => break,
        }
    }
    let boundary = candidates[0]
        .iter()
        .map(|p| opts.frame.to_plane(p.x, p.y))
        .collect();
    let pixel = opts.frame.pixel_size[0] * opts.frame.pixel_size[1];
    Ok(ImageObject {
        pixel_area: comp.area,
        area: comp.area as f64 * pixel,
        split: kept.split,
        label: kept.label,
        bbox: comp.bbox,
        touches_border: comp.touches_border,
        boundary,
        contour: result,
    })
}
