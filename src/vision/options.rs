//! How pixels become contours ([`VisionOptions`]) and how a grey image is separated into
//! object and background ([`Segmentation`]).

use super::camera::PixelFrame;
use crate::error::{Error, Result};
use crate::spline::FitOptions;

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
    /// the border, so it is *not* the object's). Off by default:
    /// [`Contour::from_mask`](crate::Contour::from_mask) fails and the `objects_*` functions
    /// skip such objects.
    pub allow_border: bool,
    /// At most this many boundary points go to the fit: longer boundaries are reduced by
    /// averaging runs of consecutive points (a lump's contour needs far fewer control
    /// points than a large object has boundary pixels, and the fit's cost grows with the
    /// number of points). 0 keeps every point.
    pub max_points: usize,
    /// Separate touching objects: a watershed on the distance transform of each region
    /// splits it at every neck clearly narrower than the lumps it joins (see
    /// `split_ratio`). `None` (the default) splits in the frame functions
    /// ([`objects_from_image`](super::objects_from_image),
    /// [`objects_from_mask`](super::objects_from_mask)), which are meant for
    /// conveyor scenes with touching lumps, and not in the single-object functions
    /// ([`Contour::from_mask`](crate::Contour::from_mask),
    /// [`Contour::from_image`](crate::Contour::from_image), `plan_image`, `plan_mask`),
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
    pub(super) fn validate(&self) -> Result<()> {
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
