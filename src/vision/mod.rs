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
//! 4. the periodic cubic B-spline fit of [`Contour::from_points`](crate::Contour::from_points), in gripper-plane
//!    coordinates given by a [`PixelFrame`] (or a [`CameraModel`] at a known depth).
//!
//! Around them: `image` (the pixel types, [`ImageView`]), `options` ([`VisionOptions`],
//! [`Segmentation`]), `segment` (a grey image's threshold, polarity and binarised
//! components), `extract` (one object traced, placed at sub-pixel precision and fitted) and
//! `objects` (the largest object, or every region of a mask, grey or label image).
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
mod extract;
mod frame;
mod image;
mod labels;
mod marching;
mod merge;
mod objects;
mod options;
mod polarity;
mod segment;
mod threshold;
mod watershed;

pub use any_image::{AnyImage, ImageFn};
pub use camera::{CameraModel, PixelFrame};
pub use colour::{grey_from_colour, ChannelOrder};
pub use extract::ImageObject;
pub use frame::{Frame, Rejected, Rejection};
pub use image::{ImageView, Pixel};
pub use objects::{objects_from_image, objects_from_labels, objects_from_mask};
pub use options::{Segmentation, VisionOptions};
pub use segment::{grey_levels, GreyLevels};
