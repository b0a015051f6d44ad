//! From an image straight to a plan, for Python: `plan_image` and `plan_image_batch`.

use super::batch::BatchArgs;
use crate::contour::Contour;
use crate::error::Result as CoreResult;
use crate::grasp2d::{Plan2D, PlanOptions};
use crate::pipeline::plan_any_image;
use crate::python::contour::PyContour;
use crate::python::convert::detach;
use crate::python::convert::image::{segmentation, PixelSize, Pixels, VisionArgs};
use crate::python::grasp2d::PyPlan2D;
use crate::python::gripper::PyGripper;
use crate::vision::{AnyImage, Segmentation, VisionOptions};
use pyo3::prelude::*;

/// The contour of the largest object of a grey image (or bool mask), then :func:`plan_2d`.
///
/// The keywords are those of :meth:`Contour.from_image` and ``min_depth`` of
/// :func:`plan_2d`; the grasps are in plane coordinates (pixel (row, col) at
/// ``origin + (col, row) · pixel_size``), so the gripper must be in plane units.
///
/// Parameters
/// ----------
/// image : array_like, shape (H, W), (H, W, 3) or (H, W, 4)
///     Grey image (uint8, uint16, int, float or bool), or an RGB(A) image turned grey by
///     the BT.601 luma ``0.299 R + 0.587 G + 0.114 B`` in its own units.
/// gripper : Gripper
///     The gripper, in plane units.
/// threshold : float, optional
///     Grey level between background and object; ``None`` picks Otsu's threshold.
/// bright_object : bool, optional
///     Whether objects are brighter than the background. ``None`` decides by where the
///     lumps are: the side whose nearly convex regions (solidity at least 0.75) of at
///     least ``min_area`` pixels that do not touch the border hold more pixels is the
///     object side (lumps on a belt, the stones of a dense pile); if neither, the border
///     is taken to be mostly background.
/// adaptive_window : int, optional
///     A local threshold for uneven light: each pixel is compared with the mean of the
///     square window of this many pixels around it (at least 3; a few times the largest
///     object). ``threshold`` is then an offset from that mean.
/// pixel_size : float or (float, float), optional
///     Side of a square pixel, or ``(along columns, along rows)``, in plane units.
///     Default 1.
/// origin : (float, float), optional
///     Plane position ``(x, y)`` of the centre of pixel (0, 0). Default ``(0, 0)``.
/// smoothing : float, optional
///     Target RMS distance of the boundary to the spline, in plane units.
/// control_points : int, optional
///     Number of spline control points; ``None`` picks one.
/// min_area : int, default 20
///     Components of fewer pixels are ignored.
/// allow_border : bool, default False
///     Accept an object that touches the image border.
/// max_points : int, default 500
///     At most this many boundary points go to the fit; 0 keeps every point.
/// min_depth : float, default 1e-6
///     As in :func:`plan_2d`.
///
/// Returns
/// -------
/// contour : Contour
///     The object's contour, plane coordinates.
/// plan : Plan2D
///     Its plan.
///
/// Raises
/// ------
/// ImageError
///     No object, an object cut by the border, or an image of one grey level.
/// ContourError
///     The boundary cannot be fitted.
/// InvalidInputError
///     A bad array or parameter.
/// ComputationError
///     As :func:`plan_2d`.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> rows, cols = np.mgrid[:40, :60]
/// >>> image = np.where((rows - 20) ** 2 / 100 + (cols - 30) ** 2 / 225 <= 1, 200, 30).astype(np.uint8)
/// >>> contour, plan = gr.plan_image(image, gr.Gripper(20.0, 1.0), pixel_size=0.5)
/// >>> plan.best.kind, round(plan.best.delta, 1)
/// ('feasible', 5.6)
#[pyfunction]
#[pyo3(name = "plan_image", signature = (image, gripper, *, threshold=None, bright_object=None, adaptive_window=None, pixel_size=None, origin=None, smoothing=None, control_points=None, min_area=20, allow_border=false, max_points=500, min_depth=1e-6))]
#[allow(clippy::too_many_arguments)]
pub fn plan_image_py(
    py: Python<'_>,
    image: &Bound<'_, PyAny>,
    gripper: &PyGripper,
    threshold: Option<f64>,
    bright_object: Option<bool>,
    adaptive_window: Option<i64>,
    pixel_size: Option<PixelSize>,
    origin: Option<(f64, f64)>,
    smoothing: Option<f64>,
    control_points: Option<i64>,
    min_area: i64,
    allow_border: bool,
    max_points: i64,
    min_depth: f64,
) -> PyResult<(PyContour, PyPlan2D)> {
    let args = VisionArgs::new(
        pixel_size,
        origin,
        smoothing,
        control_points,
        min_area,
        allow_border,
        max_points,
    );
    let setup = ImagePlanSetup::new(&args, threshold, bright_object, adaptive_window, min_depth)?;
    let g = &gripper.inner;
    let px = Pixels::image(image, "image")?;
    let image = px.view()?;
    let (contour, plan) = detach(py, || setup.plan(&image, g))?;
    Ok((PyContour { inner: contour }, PyPlan2D::new(py, plan)?))
}

/// What `plan_image` and `plan_image_batch` plan an image with.
struct ImagePlanSetup {
    vision: VisionOptions,
    segmentation: Segmentation,
    plan: PlanOptions,
}

impl ImagePlanSetup {
    fn new(
        args: &VisionArgs,
        threshold: Option<f64>,
        bright_object: Option<bool>,
        adaptive_window: Option<i64>,
        min_depth: f64,
    ) -> PyResult<Self> {
        Ok(ImagePlanSetup {
            vision: args.options()?,
            segmentation: segmentation(threshold, bright_object, adaptive_window)?,
            plan: PlanOptions {
                min_depth,
                ..PlanOptions::default()
            },
        })
    }

    fn plan(
        &self,
        image: &AnyImage<'_>,
        g: &crate::gripper::Gripper,
    ) -> CoreResult<(Contour, Plan2D)> {
        plan_any_image(image, &self.segmentation, &self.vision, g, &self.plan)
    }
}

/// :func:`plan_image` on many images on all cores with the GIL released.
///
/// Grey images of any supported dtype and bool masks may be mixed; results are in input
/// order and equal to serial calls.
///
/// Parameters
/// ----------
/// images : sequence of array_like, each shape (H, W)
///     Grey images or bool masks.
/// gripper : Gripper
///     The gripper, in plane units.
/// threshold : float, optional
///     Grey level between background and object; ``None`` picks Otsu's threshold per image.
/// bright_object : bool, optional
///     Whether objects are brighter than the background; ``None`` decides per image.
/// pixel_size : float or (float, float), optional
///     Side of a square pixel, or ``(along columns, along rows)``, in plane units.
///     Default 1.
/// origin : (float, float), optional
///     Plane position ``(x, y)`` of the centre of pixel (0, 0). Default ``(0, 0)``.
/// smoothing : float, optional
///     Target RMS distance of the boundary to the spline, in plane units.
/// control_points : int, optional
///     Number of spline control points; ``None`` picks one.
/// min_area : int, default 20
///     Components of fewer pixels are ignored.
/// allow_border : bool, default False
///     Accept an object that touches the image border.
/// max_points : int, default 500
///     At most this many boundary points go to each fit; 0 keeps every point.
/// min_depth : float, default 1e-6
///     As in :func:`plan_2d`.
/// threads : int, default 0
///     Worker threads; 0 uses every core.
/// errors : {'raise', 'return'}, default 'raise'
///     ``'raise'`` raises the first failure (its message names the image's index);
///     ``'return'`` puts the exception object in that slot instead.
///
/// Returns
/// -------
/// list of (Contour, Plan2D) or GraspError
///     One entry per image, in input order.
///
/// Raises
/// ------
/// InvalidInputError
///     ``threads`` is negative, ``errors`` is unknown, or a bad array or parameter.
/// GraspError
///     With ``errors='raise'``, the first failure of :func:`plan_image`.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> image = np.zeros((40, 60), np.uint8)
/// >>> image[10:30, 15:45] = 200
/// >>> results = gr.plan_image_batch([image, np.zeros((40, 60))], gr.Gripper(20.0, 1.0), errors="return")
/// >>> [type(r).__name__ for r in results]
/// ['tuple', 'ImageError']
#[pyfunction]
#[pyo3(name = "plan_image_batch", signature = (images, gripper, *, threshold=None, bright_object=None, pixel_size=None, origin=None, smoothing=None, control_points=None, min_area=20, allow_border=false, max_points=500, min_depth=1e-6, threads=0, errors="raise"))]
#[allow(clippy::too_many_arguments)]
pub fn plan_image_batch_py(
    py: Python<'_>,
    images: Vec<Bound<'_, PyAny>>,
    gripper: &PyGripper,
    threshold: Option<f64>,
    bright_object: Option<bool>,
    pixel_size: Option<PixelSize>,
    origin: Option<(f64, f64)>,
    smoothing: Option<f64>,
    control_points: Option<i64>,
    min_area: i64,
    allow_border: bool,
    max_points: i64,
    min_depth: f64,
    threads: i64,
    errors: &str,
) -> PyResult<Vec<Py<PyAny>>> {
    let batch = BatchArgs::new(threads, errors)?;
    let args = VisionArgs::new(
        pixel_size,
        origin,
        smoothing,
        control_points,
        min_area,
        allow_border,
        max_points,
    );
    let setup = ImagePlanSetup::new(&args, threshold, bright_object, None, min_depth)?;
    let g = &gripper.inner;
    // read every array first (with the GIL), then plan them all without it
    let mut px = Vec::with_capacity(images.len());
    for (i, im) in images.iter().enumerate() {
        let what = format!("images[{i}]");
        px.push(Pixels::image(im, &what)?);
    }
    let views = px.iter().map(Pixels::view).collect::<PyResult<Vec<_>>>()?;
    let results = detach(py, || {
        crate::pipeline::batch::par_map(batch.threads, &views, |v| setup.plan(v, g))
    })?;
    batch.output(py, results, "image", |(contour, plan)| {
        let pair = (
            Py::new(py, PyContour { inner: contour })?,
            Py::new(py, PyPlan2D::new(py, plan)?)?,
        );
        Ok(pair.into_pyobject(py)?.into_any().unbind())
    })
}
