//! The vision front end (paper §II): from a camera image or a binary mask to the object's
//! contour (planning on it is in [`crate::pipeline`]).
//!
//! Stages, one file each:
//! 1. `threshold`: a grey image's histogram, Otsu's threshold, the background and object
//!    grey levels, the polarity judged from the image border;
//! 2. `components`: the 8-connected components of the binary mask, largest first;
//! 3. `marching`: the outer boundary of a component (holes ignored) traced by marching
//!    squares, its vertices placed at sub-pixel precision — on the grey levels by the
//!    partial-area effect where an image is given;
//! 4. the periodic cubic B-spline fit of [`Contour::from_points`], in gripper-plane
//!    coordinates given by a [`PixelFrame`] (or a [`CameraModel`] at a known depth).
//!
//! Conventions. Images are row-major `height × width` arrays (numpy's `(H, W)`); rows grow
//! downward. Pixel `(row, column)` has its centre at plane point
//! `origin + (column · pixel_size, row · pixel_size)`: the plane's `y` axis points *down* the
//! image, as in the camera's own frame (see [`PixelFrame`]). The contour is counter-clockwise
//! in that `(x, y)` frame (positive signed area), as the planner requires.
//!
//! ```
//! use graspar_rs::vision::{ImageView, VisionOptions};
//! use graspar_rs::Contour;
//!
//! // a disc of radius 30 pixels in a 100 x 120 mask
//! let (h, w) = (100, 120);
//! let mask: Vec<bool> = (0..h * w)
//!     .map(|i| {
//!         let (r, c) = ((i / w) as f64, (i % w) as f64);
//!         (c - 60.0).powi(2) + (r - 50.0).powi(2) <= 900.0
//!     })
//!     .collect();
//! let contour = Contour::from_mask(&ImageView::new(&mask, h, w)?, &VisionOptions::default())?;
//! assert!((contour.area() - std::f64::consts::PI * 900.0).abs() < 30.0);
//! # Ok::<(), graspar_rs::Error>(())
//! ```

mod adaptive_threshold;
mod any_image;
pub mod camera;
pub mod colour;
mod components;
mod frame;
mod labels;
mod marching;
mod merge;
mod polarity;
mod threshold;
mod watershed;

use std::borrow::Cow;

use rayon::prelude::*;

use crate::contour::Contour;
use crate::error::{Error, Result};
use crate::geometry::Vec2;
use crate::spline::FitOptions;

pub use any_image::{AnyImage, ImageFn};
pub use camera::{CameraModel, PixelFrame};
pub use colour::{grey_from_colour, ChannelOrder};
pub use frame::{Frame, Rejected, Rejection};

use components::{components, components_and_complement, Component, Coverage};
use frame::{sort_out, Kept};
use marching::{interpolated, midpoints, partial_area, trace_outer, Levels};
use threshold::{bright_from_border, Histogram};

/// A pixel type of a mask or grey image.
pub trait Pixel: Copy + Send + Sync + 'static {
    /// Whether the type holds integers (its histogram gets one bin per level).
    const INTEGER: bool;
    /// The grey level.
    fn value(self) -> f64;
    /// Whether the pixel is foreground in a mask (nonzero).
    fn is_set(self) -> bool;
    /// The pixels as bytes when they already are (so a `u8` mask is read in place).
    fn as_bytes(_data: &[Self]) -> Option<&[u8]> {
        None
    }
}

impl Pixel for u8 {
    const INTEGER: bool = true;
    #[inline]
    fn value(self) -> f64 {
        self as f64
    }
    #[inline]
    fn is_set(self) -> bool {
        self != 0
    }
    fn as_bytes(data: &[Self]) -> Option<&[u8]> {
        Some(data)
    }
}

impl Pixel for bool {
    const INTEGER: bool = true;
    #[inline]
    fn value(self) -> f64 {
        self as u8 as f64
    }
    #[inline]
    fn is_set(self) -> bool {
        self
    }
}

macro_rules! pixel {
    ($int:expr; $($t:ty),*) => {$(
        impl Pixel for $t {
            const INTEGER: bool = $int;
            #[inline]
            fn value(self) -> f64 {
                self as f64
            }
            #[inline]
            fn is_set(self) -> bool {
                self != (0 as $t)
            }
        }
    )*};
}
pixel!(true; u16, u32, u64, i8, i16, i32, i64);
pixel!(false; f32, f64);

/// A borrowed row-major image: `height` rows of `width` pixels.
#[derive(Debug, Clone, Copy)]
pub struct ImageView<'a, T> {
    data: &'a [T],
    height: usize,
    width: usize,
}

impl<'a, T: Pixel> ImageView<'a, T> {
    /// Views `data` as `height` rows of `width` pixels (numpy's C order for shape
    /// `(height, width)`).
    ///
    /// # Errors
    /// [`Error::Shape`] if `data.len() != height · width`, [`Error::Image`] for an image
    /// without pixels.
    pub fn new(data: &'a [T], height: usize, width: usize) -> Result<Self> {
        if height.checked_mul(width) != Some(data.len()) {
            return Err(Error::Shape {
                what: "image".into(),
                expected: format!(
                    "{height} x {width} = {} pixels",
                    height.saturating_mul(width)
                ),
                found: format!("{} pixels", data.len()),
            });
        }
        if data.is_empty() {
            return Err(Error::Image {
                reason: format!("the image has no pixels (shape ({height}, {width}))"),
            });
        }
        Ok(Self {
            data,
            height,
            width,
        })
    }

    /// Number of rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Number of columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// The pixels, row-major.
    pub fn data(&self) -> &'a [T] {
        self.data
    }

    /// The pixel at `row`, `col` (both in range).
    #[inline]
    pub fn get(&self, row: usize, col: usize) -> T {
        self.data[row * self.width + col]
    }
}

/// How to turn pixels into contours.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VisionOptions {
    /// Pixel to gripper-plane coordinates.
    pub frame: PixelFrame,
    /// The spline fit (its `smoothing` is a distance in plane units).
    pub fit: FitOptions,
    /// Components of fewer pixels are speckle: ignored, and an error where the object is
    /// asked for and none is this large.
    pub min_area: usize,
    /// Accept an object that touches the image border (its visible contour is then cut by
    /// the border, so it is *not* the object's). Off by default: [`Contour::from_mask`]
    /// fails and the `objects_*` functions skip such objects.
    pub allow_border: bool,
    /// At most this many boundary points go to the fit: longer boundaries are reduced by
    /// averaging runs of consecutive points (a lump's contour needs far fewer control
    /// points than a large object has boundary pixels, and the fit's cost grows with the
    /// number of points). 0 keeps every point.
    pub max_points: usize,
    /// Separate touching objects: a watershed on the distance transform of each region
    /// splits it at every neck clearly narrower than the lumps it joins (see
    /// `split_ratio`). `None` (the default) splits in the frame functions
    /// ([`objects_from_image`], [`objects_from_mask`]), which are meant for
    /// conveyor scenes with touching lumps, and not in the single-object functions
    /// ([`Contour::from_mask`], [`Contour::from_image`], `plan_image`, `plan_mask`),
    /// which take the largest region as it is; `Some(_)` decides for both.
    pub split_touching: Option<bool>,
    /// A neck separates two lumps when its half width (the distance transform's saddle) is
    /// at most this fraction of the smaller lump's inscribed radius (its peak), and at least
    /// one pixel below it. In `(0, 1)`; the default 0.7 splits lumps that touch or overlap
    /// by up to about half their radius and leaves a lump's own bumps alone.
    pub split_ratio: f64,
}

impl Default for VisionOptions {
    fn default() -> Self {
        Self {
            frame: PixelFrame::default(),
            fit: FitOptions::default(),
            min_area: 20,
            allow_border: false,
            max_points: 500,
            split_touching: None,
            split_ratio: 0.7,
        }
    }
}

impl VisionOptions {
    fn validate(&self) -> Result<()> {
        self.frame.validate()?;
        if self.min_area == 0 {
            return Err(Error::param("min_area", "must be at least 1 pixel"));
        }
        if !(self.split_ratio > 0.0 && self.split_ratio < 1.0) {
            return Err(Error::param(
                "split_ratio",
                format!("must be in (0, 1), got {}", self.split_ratio),
            ));
        }
        if self.max_points != 0 && self.max_points < 16 {
            return Err(Error::param(
                "max_points",
                format!(
                    "must be 0 (keep all) or at least 16, got {}",
                    self.max_points
                ),
            ));
        }
        Ok(())
    }
}

/// How to separate a grey image into object and background.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Segmentation {
    /// The grey level between background and object, in the image's own units (0–255 for
    /// 8-bit images, 0–65535 for 16-bit); `None` picks Otsu's threshold. With
    /// `adaptive_window`, an offset from the local mean instead.
    pub threshold: Option<f64>,
    /// Whether the object is brighter than the background (pixels at or above the
    /// threshold) or darker (at or below). `None` decides by where the lumps are: the
    /// object side is the side whose nearly convex regions (solidity at least 0.75) of at
    /// least `min_area` pixels that do not touch the image border hold more pixels — lumps
    /// lie inside the frame, while the background (a belt, or the crevices of a dense pile,
    /// whose pockets are far from convex) runs out to the border. If neither side has more,
    /// the regions touching the border are split at their necks first and their inner
    /// pieces counted the same way (a pile whose stones touch each other and the border);
    /// if that does not decide either, the border is taken to be mostly background.
    pub bright_object: Option<bool>,
    /// A local (adaptive) threshold for uneven light: each pixel is compared with the mean
    /// of a square window of this many pixels around it (see `adaptive_threshold`), so that
    /// shading and bright corners are not taken for objects. The window should be a few
    /// times the largest object's size. `None`: one threshold for the whole image.
    pub adaptive_window: Option<usize>,
}

/// The grey levels a segmentation settled on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GreyLevels {
    /// Threshold between background and object.
    pub threshold: f64,
    /// Whether the object is the bright side.
    pub bright_object: bool,
    /// Typical grey level of the background.
    pub background: f64,
    /// Typical grey level of the object.
    pub foreground: f64,
}

/// The threshold, polarity and class levels of a grey image (of its residual from the local
/// mean with `seg.adaptive_window`), the polarity decided as [`Segmentation::bright_object`]
/// says with regions of at least 20 pixels.
///
/// # Errors
/// [`Error::NonFinite`] at a NaN or infinite pixel, [`Error::Parameter`] for a non-finite
/// threshold, [`Error::Image`] for a constant image or a threshold with every pixel on one
/// side.
pub fn grey_levels<T: Pixel>(image: &ImageView<'_, T>, seg: &Segmentation) -> Result<GreyLevels> {
    if let Some(window) = seg.adaptive_window {
        let res = adaptive_threshold::residual(image, window)?;
        let view = ImageView::new(&res, image.height, image.width)?;
        let seg = Segmentation {
            adaptive_window: None,
            ..*seg
        };
        return grey_levels(&view, &seg);
    }
    Ok(segment(image, seg, VisionOptions::default().min_area)?.1)
}

/// Threshold, polarity and levels, with the binarised image and its components.
fn segment<T: Pixel>(
    image: &ImageView<'_, T>,
    seg: &Segmentation,
    min_area: usize,
) -> Result<(Vec<Component>, GreyLevels, Vec<u8>)> {
    let hist = Histogram::of(image)?;
    let threshold = match seg.threshold {
        Some(t) if !t.is_finite() => {
            return Err(Error::param(
                "threshold",
                format!("must be finite, got {t}"),
            ))
        }
        Some(t) => t,
        None => hist.otsu(),
    };
    let (lower, upper) = (
        hist.class_level(threshold, false),
        hist.class_level(threshold, true),
    );
    let (Some(lower), Some(upper)) = (lower, upper) else {
        return Err(Error::Image {
            reason: format!(
                "every pixel is on one side of the threshold {threshold}: nothing separates an object from the background"
            ),
        });
    };
    let levels = |bright: bool| {
        let (background, foreground) = if bright {
            (lower, upper)
        } else {
            (upper, lower)
        };
        GreyLevels {
            threshold,
            bright_object: bright,
            background,
            foreground,
        }
    };
    let side = |bright: bool| {
        let l = levels(bright);
        let bin = binarise(image, &l);
        let (comps, cov) = components(&bin, image.height, image.width);
        (comps, l, bin, cov)
    };
    let (comps, l, bin, cov) = match seg.bright_object {
        Some(b) => side(b),
        None => {
            let dims = (image.height, image.width);
            let ratio = VisionOptions::default().split_ratio;
            let decide = |bright: &[Component], dark: &[Component]| {
                polarity::bright_from_lumps(bright, dark, min_area, ratio, dims)
                    .unwrap_or_else(|| bright_from_border(image, threshold))
            };
            // Bytes against a fractional threshold: no pixel is on it, so the dark side is
            // the bright side's complement, labelled from the same pass over the pixels.
            if T::as_bytes(image.data).is_some()
                && threshold > 0.0
                && threshold < 255.0
                && threshold.fract() != 0.0
            {
                let lb = levels(true);
                let bin = binarise(image, &lb);
                let (bright, dark) = components_and_complement(&bin, image.height, image.width);
                if decide(&bright.0, &dark.0) {
                    (bright.0, lb, bin, bright.1)
                } else {
                    let inverse = bin.iter().map(|&v| 1 - v).collect();
                    (dark.0, levels(false), inverse, dark.1)
                }
            } else {
                let (bright, dark) = (side(true), side(false));
                if decide(&bright.0, &dark.0) {
                    bright
                } else {
                    dark
                }
            }
        }
    };
    check_coverage(cov, "on the object's side of the threshold")?;
    Ok((comps, l, bin))
}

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
struct Grey<'a, 'b, T> {
    img: &'b ImageView<'a, T>,
    sign: f64,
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
enum Placement<'a, 'b, T> {
    /// Midpoints between the inside and outside pixels.
    Mask,
    /// Grey levels, with the binarised image.
    Grey(Grey<'a, 'b, T>, GreyLevels, &'b [u8]),
}

/// The nonzero pixels of a mask as bytes (borrowed for a `u8` mask).
fn mask_bytes<'a, T: Pixel>(mask: &ImageView<'a, T>) -> Result<Cow<'a, [u8]>> {
    if let Some(b) = T::as_bytes(mask.data) {
        return Ok(Cow::Borrowed(b));
    }
    let mut out = Vec::with_capacity(mask.data.len());
    for (i, &p) in mask.data.iter().enumerate() {
        if !p.value().is_finite() {
            return Err(Error::non_finite("mask", i));
        }
        out.push(p.is_set() as u8);
    }
    Ok(Cow::Owned(out))
}

fn check_coverage(cov: Coverage, what: &str) -> Result<()> {
    if cov.foreground == cov.total {
        return Err(Error::Image {
            reason: format!("every pixel is {what}: the image holds no object boundary (an all-white mask, or a threshold beyond the image's levels)"),
        });
    }
    Ok(())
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
fn extract<T: Pixel>(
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

/// The largest object, or why there is none.
fn largest(comps: Vec<Component>, opts: &VisionOptions, h: usize, w: usize) -> Result<Kept> {
    if comps.is_empty() {
        return Err(Error::Image {
            reason: "no foreground pixel: the image holds no object".into(),
        });
    }
    let opts = VisionOptions {
        split_touching: Some(opts.split_touching.unwrap_or(false)),
        ..*opts
    };
    let (kept, rejected) = sort_out(comps, &opts, h, w, None);
    if let Some(k) = kept.into_iter().next() {
        return Ok(k);
    }
    let big = rejected
        .iter()
        .find(|r| !matches!(r.reason, Rejection::TooSmall { .. }));
    Err(Error::Image {
        reason: match big {
            None => format!(
                "no object of at least {} pixels: the largest foreground component has {}",
                opts.min_area,
                rejected.first().map_or(0, |r| r.pixel_area)
            ),
            Some(r) => {
                let [r0, c0, r1, c1] = r.bbox;
                format!(
                    "no usable object: the largest ({} pixels, rows {r0}..{r1}, columns {c0}..{c1}) {}",
                    r.pixel_area, r.reason
                )
            }
        },
    })
}

fn frame_of<T: Pixel>(
    comps: Vec<Component>,
    placement: &Placement<'_, '_, T>,
    opts: &VisionOptions,
    (h, w): (usize, usize),
    levels: Option<GreyLevels>,
) -> Result<Frame> {
    let opts = VisionOptions {
        split_touching: Some(opts.split_touching.unwrap_or(true)),
        ..*opts
    };
    let (kept, rejected) = sort_out(comps, &opts, h, w, None);
    let objects = kept
        .par_iter()
        .map(|k| extract(k, placement, &opts))
        .collect::<Result<Vec<_>>>()?;
    Ok(Frame {
        objects,
        rejected,
        levels,
        height: h,
        width: w,
    })
}

/// Binarises a grey image: 1 on the object's side of the threshold.
fn binarise<T: Pixel>(image: &ImageView<'_, T>, levels: &GreyLevels) -> Vec<u8> {
    let t = levels.threshold;
    if let Some(bytes) = T::as_bytes(image.data) {
        // the same comparisons on integers, which vectorise
        return if levels.bright_object {
            let k = t.ceil().clamp(0.0, 256.0) as u16;
            bytes.iter().map(|&b| (b as u16 >= k) as u8).collect()
        } else {
            let k = t.floor().clamp(-1.0, 255.0) as i16;
            bytes.iter().map(|&b| (b as i16 <= k) as u8).collect()
        };
    }
    if levels.bright_object {
        image.data.iter().map(|p| (p.value() >= t) as u8).collect()
    } else {
        image.data.iter().map(|p| (p.value() <= t) as u8).collect()
    }
}

/// Runs `f` on the image, or on its residual from the local mean (adaptive threshold).
fn on_grey<T: Pixel, R>(
    image: &ImageView<'_, T>,
    seg: &Segmentation,
    f: impl FnOnce(&dyn GreyInput) -> Result<R>,
) -> Result<R> {
    match seg.adaptive_window {
        None => f(&(image, *seg)),
        Some(window) => {
            let res = adaptive_threshold::residual(image, window)?;
            let view = ImageView::new(&res, image.height, image.width)?;
            let seg = Segmentation {
                adaptive_window: None,
                ..*seg
            };
            f(&(&view, seg))
        }
    }
}

/// A grey image of some pixel type with its segmentation (for [`on_grey`]).
trait GreyInput {
    fn largest_contour(&self, opts: &VisionOptions) -> Result<Contour>;
    fn frame(&self, opts: &VisionOptions) -> Result<Frame>;
}

impl<T: Pixel> GreyInput for (&ImageView<'_, T>, Segmentation) {
    fn largest_contour(&self, opts: &VisionOptions) -> Result<Contour> {
        let (image, seg) = self;
        let (comps, levels, bin) = segment(image, seg, opts.min_area)?;
        let k = largest(comps, opts, image.height, image.width)?;
        let grey = Grey {
            img: image,
            sign: if levels.bright_object { 1.0 } else { -1.0 },
        };
        extract(&k, &Placement::Grey(grey, levels, &bin), opts)?.contour
    }
    fn frame(&self, opts: &VisionOptions) -> Result<Frame> {
        let (image, seg) = self;
        let (comps, levels, bin) = segment(image, seg, opts.min_area)?;
        let grey = Grey {
            img: image,
            sign: if levels.bright_object { 1.0 } else { -1.0 },
        };
        let dims = (image.height, image.width);
        frame_of(
            comps,
            &Placement::Grey(grey, levels, &bin),
            opts,
            dims,
            Some(levels),
        )
    }
}

impl Contour {
    /// The contour of the largest object in a binary mask (nonzero pixels are the object):
    /// the outer boundary of its largest 8-connected component that is not rejected (too
    /// small, touching the border, merged with the background; holes and other boundaries
    /// ignored), traced by marching squares through the midpoints between object and
    /// background pixels, mapped to the plane by `options.frame` and fitted by a periodic
    /// cubic B-spline. Counter-clockwise in the plane frame (see the [module
    /// docs](crate::vision) for the axes). Touching objects are not split unless
    /// `options.split_touching` is `Some(true)`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN in a float mask; [`Error::Image`] for a mask without
    /// foreground, a full mask, or no usable object (the message says why the largest region
    /// was rejected); [`Error::Parameter`] for bad options; the errors of
    /// [`Contour::from_points`] if the boundary cannot be fitted.
    pub fn from_mask<T: Pixel>(mask: &ImageView<'_, T>, options: &VisionOptions) -> Result<Self> {
        options.validate()?;
        let bytes = mask_bytes(mask)?;
        let (comps, cov) = components(&bytes, mask.height, mask.width);
        check_coverage(cov, "foreground")?;
        let c = largest(comps, options, mask.height, mask.width)?;
        extract::<u8>(&c, &Placement::Mask, options)?.contour
    }

    /// The contour of the largest object in a grey image. The image is thresholded
    /// (`seg.threshold`, or Otsu's; on the residual from the local mean with
    /// `seg.adaptive_window`), the object's side taken from `seg.bright_object` (or by the
    /// rule stated there); the largest object's outer boundary is traced as in
    /// [`Contour::from_mask`], and each boundary point is placed on the grey levels by the
    /// partial-area effect: across the edge, the summed coverage of a short line of pixels,
    /// `(I − background) / (object − background)`, is the edge's exact position for a
    /// straight edge sampled by area (as a camera pixel does), so the contour is accurate to
    /// a few hundredths of a pixel where the image is not blurred over more than a pixel.
    ///
    /// # Errors
    /// As [`Contour::from_mask`], plus [`Error::NonFinite`] for NaN or infinity in the image
    /// and [`Error::Image`] for a constant image or a threshold that leaves every pixel on
    /// one side.
    pub fn from_image<T: Pixel>(
        image: &ImageView<'_, T>,
        seg: &Segmentation,
        options: &VisionOptions,
    ) -> Result<Self> {
        options.validate()?;
        on_grey(image, seg, |g| g.largest_contour(options))
    }
}

/// Every region of a binary mask, accounted for: the objects (largest first, each with its
/// fitted contour or the reason it could not be fitted) and every rejected region with its
/// [`Rejection`] (too small, touching the border unless `allow_border`, merged with the
/// background). Touching objects are split (unless `options.split_touching` is
/// `Some(false)`). An empty mask gives an empty frame. Components are fitted in parallel.
///
/// # Errors
/// [`Error::NonFinite`] for NaN in a float mask, [`Error::Image`] for a full mask,
/// [`Error::Parameter`] for bad options, [`Error::Numerical`] if a trace fails.
pub fn objects_from_mask<T: Pixel>(
    mask: &ImageView<'_, T>,
    options: &VisionOptions,
) -> Result<Frame> {
    options.validate()?;
    let bytes = mask_bytes(mask)?;
    let (comps, cov) = components(&bytes, mask.height, mask.width);
    check_coverage(cov, "foreground")?;
    frame_of::<u8>(
        comps,
        &Placement::Mask,
        options,
        (mask.height, mask.width),
        None,
    )
}

/// Every region of a grey image (segmented as in [`Contour::from_image`]), accounted for as
/// in [`objects_from_mask`]; [`Frame::levels`] holds the segmentation's grey levels.
///
/// # Errors
/// As [`objects_from_mask`], plus those of [`grey_levels`].
pub fn objects_from_image<T: Pixel>(
    image: &ImageView<'_, T>,
    seg: &Segmentation,
    options: &VisionOptions,
) -> Result<Frame> {
    options.validate()?;
    on_grey(image, seg, |g| g.frame(options))
}

/// One object per positive label of a label image (the caller's own segmentation: a
/// watershed, a learned model; label 0 and negative labels are background). Each label's
/// largest 8-connected piece is the object, traced through the midpoints between its pixels
/// and the others' (so neighbouring labels share their boundary); its other pieces are
/// rejected as [`Rejection::DetachedPiece`]. Labels are never split further; the size,
/// border and background tests apply as in [`objects_from_mask`].
///
/// # Errors
/// [`Error::Parameter`] for a floating-point label image or bad options, [`Error::Image`]
/// for an image without a positive label.
pub fn objects_from_labels<T: Pixel>(
    labels: &ImageView<'_, T>,
    options: &VisionOptions,
) -> Result<Frame> {
    options.validate()?;
    let (h, w) = (labels.height, labels.width);
    let opts = VisionOptions {
        split_touching: Some(false),
        ..*options
    };
    let pixel = opts.frame.pixel_size[0] * opts.frame.pixel_size[1];
    let per_label = labels::label_pieces(labels)?;
    let sorted: Vec<(Vec<Kept>, Vec<Rejected>)> = per_label
        .into_par_iter()
        .map(|(l, mut pieces)| {
            let rest = pieces.split_off(1);
            let (kept, mut rejected) = sort_out(pieces, &opts, h, w, Some(l));
            rejected.extend(rest.into_iter().map(|p| Rejected {
                pixel_area: p.area,
                area: p.area as f64 * pixel,
                bbox: p.bbox,
                label: Some(l),
                reason: Rejection::DetachedPiece { label: l },
            }));
            (kept, rejected)
        })
        .collect();
    let mut kept = Vec::new();
    let mut rejected = Vec::new();
    for (k, r) in sorted {
        kept.extend(k);
        rejected.extend(r);
    }
    kept.sort_by_key(|k| std::cmp::Reverse(k.comp.area));
    rejected.sort_by_key(|r| std::cmp::Reverse(r.pixel_area));
    let objects = kept
        .par_iter()
        .map(|k| extract::<u8>(k, &Placement::Mask, &opts))
        .collect::<Result<Vec<_>>>()?;
    Ok(Frame {
        objects,
        rejected,
        levels: None,
        height: h,
        width: w,
    })
}
