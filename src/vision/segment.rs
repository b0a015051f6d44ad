//! Segmentation of a grey image: the threshold (given or Otsu's), the object's side, the
//! background and object grey levels, the binarised image and its components.

use super::adaptive_threshold;
use super::components::{components, components_and_complement, Component, Coverage};
use super::polarity;
use super::threshold::{bright_from_border, Histogram};
use super::{ImageView, Pixel, Segmentation, VisionOptions};
use crate::error::{Error, Result};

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
pub(super) fn segment<T: Pixel>(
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

pub(super) fn check_coverage(cov: Coverage, what: &str) -> Result<()> {
    if cov.foreground == cov.total {
        return Err(Error::Image {
            reason: format!("every pixel is {what}: the image holds no object boundary (an all-white mask, or a threshold beyond the image's levels)"),
        });
    }
    Ok(())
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
