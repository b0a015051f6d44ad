//! The last stage: whole pipelines from a source to a plan, and many inputs at once.
//!
//! - `image`: a grey image or a binary mask to its contour and the contour's [`Plan2D`]
//!   ([`plan_image`], [`plan_mask`], and [`plan_any_image`] for a pixel type chosen at run time);
//! - `contacts`: the lift of a 2D grasp planned on a mesh's silhouette to three 3D contacts
//!   ([`contacts_3d`]), the input of the rotation programme;
//! - `frame`: every object of a [`Frame`](crate::vision::Frame) planned ([`plan_frame`]);
//! - [`rgbd_camera`]: a simulated perspective RGB-D camera, the grey and depth images of a
//!   mesh by ray casts ([`render_rgbd`]);
//! - [`batch`]: many contours or images planned in parallel, results in input order.
//!
//! [`Plan2D`]: crate::Plan2D

pub mod batch;
pub mod contacts;
mod frame;
mod image;
pub mod rgbd_camera;

pub use batch::{plan_2d_batch, plan_2d_batch_with_threads, plan_image_batch, plan_mask_batch};
pub use contacts::{contacts_3d, contacts_at_depths, MAX_CONTACT_OFFSET};
pub use frame::plan_frame;
pub use image::{plan_any_image, plan_image, plan_mask};
pub use rgbd_camera::{render_rgbd, RgbdImage, RgbdOptions};
