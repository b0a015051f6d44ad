//! The last stage for Python: images to plans, a frame's plans, batches and the simulated
//! RGB-D camera (as [`crate::pipeline`]).

pub(crate) mod batch;
pub(crate) mod frame;
pub(crate) mod image;
pub(crate) mod rgbd_camera;
