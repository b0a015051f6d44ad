//! From a grey image or a binary mask straight to a plan: the vision front end, then the
//! 2D planner.

use crate::contour::Contour;
use crate::error::Result;
use crate::grasp2d::{plan_2d_with, Plan2D, PlanOptions};
use crate::gripper::Gripper;
use crate::vision::{AnyImage, ImageView, Pixel, Segmentation, VisionOptions};

/// From a grey image straight to a plan: [`Contour::from_image`], then [`plan_2d_with`].
/// Returns the contour with the plan (grasps are in plane coordinates).
///
/// # Errors
/// Those of [`Contour::from_image`] and [`plan_2d_with`].
pub fn plan_image<T: Pixel>(
    image: &ImageView<'_, T>,
    seg: &Segmentation,
    options: &VisionOptions,
    gripper: &Gripper,
    plan_options: &PlanOptions,
) -> Result<(Contour, Plan2D)> {
    let contour = Contour::from_image(image, seg, options)?;
    let plan = plan_2d_with(&contour, gripper, plan_options)?;
    Ok((contour, plan))
}

/// [`plan_image`] for a binary mask.
///
/// # Errors
/// Those of [`Contour::from_mask`] and [`plan_2d_with`].
pub fn plan_mask<T: Pixel>(
    mask: &ImageView<'_, T>,
    options: &VisionOptions,
    gripper: &Gripper,
    plan_options: &PlanOptions,
) -> Result<(Contour, Plan2D)> {
    let contour = Contour::from_mask(mask, options)?;
    let plan = plan_2d_with(&contour, gripper, plan_options)?;
    Ok((contour, plan))
}

/// [`plan_image`] for an image of any pixel type, [`plan_mask`] for a mask (the rule of
/// [`AnyImage::contour`]).
///
/// # Errors
/// Those of [`AnyImage::contour`] and [`plan_2d_with`].
pub fn plan_any_image(
    image: &AnyImage<'_>,
    seg: &Segmentation,
    options: &VisionOptions,
    gripper: &Gripper,
    plan_options: &PlanOptions,
) -> Result<(Contour, Plan2D)> {
    let contour = image.contour(seg, options)?;
    let plan = plan_2d_with(&contour, gripper, plan_options)?;
    Ok((contour, plan))
}
