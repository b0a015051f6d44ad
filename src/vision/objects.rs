//! The objects of a mask, a grey image or a label image: the largest one
//! ([`Contour::from_mask`], [`Contour::from_image`]) or every region accounted for (the
//! `objects_*` functions).

use std::borrow::Cow;

use rayon::prelude::*;

use super::components::{components, Component};
use super::extract::{extract, Grey, Placement};
use super::frame::{sort_out, Kept};
use super::segment::{check_coverage, segment};
use super::{
    adaptive_threshold, labels, Frame, GreyLevels, ImageView, Pixel, Rejected, Rejection,
    Segmentation, VisionOptions,
};
use crate::contour::Contour;
use crate::error::{Error, Result};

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
/// As [`objects_from_mask`], plus those of [`grey_levels`](super::grey_levels).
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
