//! The last stage for Python: images to plans, the contacts lift, a frame's plans, batches
//! and the simulated RGB-D camera (as [`crate::pipeline`]).

pub(crate) mod batch;
pub(crate) mod contacts;
pub(crate) mod frame;
pub(crate) mod image;
pub(crate) mod rgbd_camera;
