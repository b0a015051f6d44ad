//! The vision front end for Python: masks and grey images in, objects and their contours
//! out (`frame`: the frame of every region). Arrays are validated (2-D, real or bool dtype)
//! and read in place with the GIL released; planning on them is in `pipeline`.

pub(crate) mod frame;

use super::contour::PyContour;
use super::convert::image::{segmentation, PixelSize, Pixels, VisionArgs};
use super::convert::{detach, rows, vec2_array};
use super::state::{self, In, Out};
use crate::geometry::Vec2;
use crate::vision::{CameraModel, ImageObject};
use numpy::PyArray2;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// One object of an image: a connected component and its fitted contour.
///
/// Returned by :func:`objects_from_mask` and :func:`objects_from_image`.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> mask = np.zeros((40, 60), bool)
/// >>> mask[10:30, 15:45] = True
/// >>> obj = gr.objects_from_mask(mask)[0]
/// >>> obj.pixel_area, obj.area, obj.bbox, obj.touches_border, obj.error
/// (600, 600.0, (10, 15, 30, 45), False, None)
#[pyclass(frozen, name = "ImageObject", module = "graspar_rs")]
pub struct PyImageObject {
    pub(crate) inner: ImageObject,
    contour: Option<Py<PyContour>>,
}

impl PyImageObject {
    pub(crate) fn new(py: Python<'_>, inner: ImageObject) -> PyResult<Self> {
        let contour = match &inner.contour {
            Ok(c) => Some(Py::new(py, PyContour { inner: c.clone() })?),
            Err(_) => None,
        };
        Ok(Self { inner, contour })
    }
}

pub(crate) fn image_object_dict<'py>(
    py: Python<'py>,
    o: &ImageObject,
) -> PyResult<Bound<'py, PyDict>> {
    let (contour, error) = match &o.contour {
        Ok(c) => (Some(PyContour { inner: c.clone() }.to_dict(py)?), None),
        Err(e) => (
            None,
            Some(
                Out::new(py, "Error")?
                    .set("category", e.category().as_str())?
                    .set("message", e.to_string())?
                    .done(),
            ),
        ),
    };
    Ok(Out::new(py, "ImageObject")?
        .set("pixel_area", o.pixel_area)?
        .float("area", o.area)?
        .set("split", o.split)?
        .set("label", o.label)?
        .set("bbox", o.bbox.to_vec())?
        .set("touches_border", o.touches_border)?
        .points2("boundary", &o.boundary)?
        .set("contour", contour)?
        .set("error", error)?
        .done())
}

pub(crate) fn image_object_from(state: &Bound<'_, PyAny>) -> PyResult<ImageObject> {
    let d = In::new(state, "ImageObject")?;
    let contour = match (d.optional("contour")?, d.optional("error")?) {
        (Some(c), None) => Ok(PyContour::from_dict(&c)?.inner),
        (None, Some(e)) => {
            let e = In::new(&e, "Error")?;
            let name = e.string("category")?;
            let category = crate::error::ErrorCategory::ALL
                .into_iter()
                .find(|c| c.as_str() == name)
                .ok_or_else(|| e.err("category", &format!("is not an error category: {name:?}")))?;
            Err(crate::Error::Saved {
                category,
                message: e.string("message")?,
            })
        }
        _ => return Err(d.err("contour", "or \"error\" must be given, not both")),
    };
    let bbox = d.ints::<usize>("bbox")?;
    let label = match d.optional("label")? {
        None => None,
        Some(_) => Some(d.int::<i64>("label")?),
    };
    Ok(ImageObject {
        pixel_area: d.int("pixel_area")?,
        area: d.float("area")?,
        split: d.bool("split")?,
        label,
        bbox: <[usize; 4]>::try_from(bbox.as_slice())
            .map_err(|_| d.err("bbox", "must hold 4 integers"))?,
        touches_border: d.bool("touches_border")?,
        boundary: d
            .rows::<2>("boundary")?
            .iter()
            .map(|p| Vec2::new(p[0], p[1]))
            .collect(),
        contour,
    })
}

#[pymethods]
impl PyImageObject {
    /// The fitted contour in plane coordinates, or None when the boundary could not be fitted (see ``error``).
    #[getter]
    fn contour(&self, py: Python<'_>) -> Option<Py<PyContour>> {
        self.contour.as_ref().map(|c| c.clone_ref(py))
    }
    /// Why the boundary could not be fitted, or None.
    #[getter]
    fn error(&self) -> Option<String> {
        self.inner.contour.as_ref().err().map(|e| e.to_string())
    }
    /// Area in plane units: ``pixel_area`` times the area of one pixel (the units of ``Contour.area``).
    #[getter]
    fn area(&self) -> f64 {
        self.inner.area
    }
    /// Number of pixels.
    #[getter]
    fn pixel_area(&self) -> usize {
        self.inner.pixel_area
    }
    /// Whether the object was separated from touching neighbours.
    #[getter]
    fn split(&self) -> bool {
        self.inner.split
    }
    /// The label it came from (label images only), or None.
    #[getter]
    fn label(&self) -> Option<i64> {
        self.inner.label
    }
    /// Pixel bounding box (first row, first column, last row + 1, last column + 1).
    #[getter]
    fn bbox(&self) -> (usize, usize, usize, usize) {
        let [a, b, c, d] = self.inner.bbox;
        (a, b, c, d)
    }
    /// Whether the object touches the image border.
    #[getter]
    fn touches_border(&self) -> bool {
        self.inner.touches_border
    }
    /// The sub-pixel boundary before the fit, shape (N, 2), plane coordinates.
    #[getter]
    fn boundary<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        vec2_array(py, &self.inner.boundary)
    }
    /// This ImageObject as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds the pixel and plane areas, ``split``, ``label``, ``bbox``,
    /// ``touches_border``, the boundary, and the contour (:meth:`Contour.to_dict`) or the fit's
    /// error (its category and message).
    ///
    /// Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
    /// arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
    /// so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
    /// (also after a JSON round trip); pickling goes through it.
    ///
    /// Returns
    /// -------
    /// dict
    ///     JSON-ready values.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> mask = np.zeros((40, 60), bool)
    /// >>> mask[10:30, 15:45] = True
    /// >>> obj = gr.objects_from_mask(mask)[0]
    /// >>> sorted(obj.to_dict())
    /// ['area', 'bbox', 'boundary', 'contour', 'error', 'label', 'pixel_area', 'split', 'touches_border', 'type', 'version']
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        image_object_dict(py, &self.inner)
    }

    /// An ImageObject from what :meth:`to_dict` returned (or its JSON read back).
    ///
    /// Validated as its fields' kinds, with exactly one of a contour and an error; the result equals the saved object.
    ///
    /// Parameters
    /// ----------
    /// state : dict
    ///     A dict of :meth:`to_dict`'s layout.
    ///
    /// Returns
    /// -------
    /// ImageObject
    ///     The restored object.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     Not a dict of this type and a known version, a missing key or a value of the wrong
    ///     kind (the message names the key).
    ///
    /// Examples
    /// --------
    /// >>> import json
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> mask = np.zeros((40, 60), bool)
    /// >>> mask[10:30, 15:45] = True
    /// >>> obj = gr.objects_from_mask(mask)[0]
    /// >>> gr.ImageObject.from_dict(json.loads(json.dumps(obj.to_dict(), allow_nan=False))) == obj
    /// True
    #[staticmethod]
    fn from_dict(py: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        Self::new(py, image_object_from(state)?)
    }

    #[pyo3(name = "__reduce__")]
    fn reduce<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        state::reduce::<Self>(py, self.to_dict(py)?)
    }

    /// Consistent with ``==``.
    fn __hash__(&self) -> u64 {
        let o = &self.inner;
        state::hash_of(&[o.pixel_area as u64, o.bbox[0] as u64, o.bbox[1] as u64])
    }

    /// Equal when their dicts are.
    fn __eq__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<bool> {
        match other.cast::<Self>() {
            Ok(o) => self.to_dict(py)?.eq(o.get().to_dict(py)?),
            Err(_) => Ok(false),
        }
    }

    fn __repr__(&self) -> String {
        let [r0, c0, r1, c1] = self.inner.bbox;
        format!(
            "ImageObject(area={}, pixel_area={}, bbox=({r0}, {c0}, {r1}, {c1}), touches_border={}, split={}, contour={})",
            self.inner.area,
            self.inner.pixel_area,
            if self.inner.touches_border {
                "True"
            } else {
                "False"
            },
            if self.inner.split { "True" } else { "False" },
            match &self.inner.contour {
                Ok(_) => "fitted",
                Err(_) => "None",
            }
        )
    }
}

/// Every object of a binary mask (nonzero pixels), largest first.
///
/// Each object of at least ``min_area`` pixels comes with its fitted contour, or the reason
/// it could not be fitted; objects touching the border are skipped unless
/// ``allow_border``. An empty mask gives an empty list. Pixel (row, col) maps to the plane
/// point ``origin + (col, row) · pixel_size``.
///
/// Parameters
/// ----------
/// mask : array_like, shape (H, W)
///     Binary image, bool or any real dtype; nonzero pixels are objects.
/// pixel_size : float or (float, float), optional
///     Side of a square pixel, or ``(along columns, along rows)``, in plane units.
///     Default 1.
/// origin : (float, float), optional
///     Plane position ``(x, y)`` of the centre of pixel (0, 0). Default ``(0, 0)``.
/// smoothing : float, optional
///     Target RMS distance of each boundary to its spline, in plane units.
/// control_points : int, optional
///     Number of spline control points; ``None`` picks one per object.
/// min_area : int, default 20
///     Components of fewer pixels are speckle and ignored.
/// allow_border : bool, default False
///     Keep objects that touch the image border.
/// max_points : int, default 500
///     At most this many boundary points go to each fit; 0 keeps every point.
/// split_touching : bool, optional
///     Split touching objects at their necks (a watershed on the distance transform);
///     ``None`` (default) splits here, in the frame functions.
/// split_ratio : float, default 0.7
///     A neck separates two lumps when its half width is at most this fraction of the
///     smaller lump's inscribed radius.
///
/// Returns
/// -------
/// Frame
///     The objects, largest first, and every rejected region with its reason.
///
/// Raises
/// ------
/// ImageError
///     A full mask (no background).
/// InvalidInputError
///     ``mask`` is not a 2-D array of a supported dtype, holds NaN, or a parameter is out
///     of range.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> mask = np.zeros((40, 60), bool)
/// >>> mask[5:15, 5:15] = True
/// >>> mask[20:35, 30:55] = True
/// >>> [(obj.pixel_area, obj.area) for obj in gr.objects_from_mask(mask, pixel_size=0.5)]
/// [(375, 93.75), (100, 25.0)]
#[pyfunction]
#[pyo3(name = "objects_from_mask", signature = (mask, *, pixel_size=None, origin=None, smoothing=None, control_points=None, min_area=20, allow_border=false, max_points=500, split_touching=None, split_ratio=0.7))]
#[allow(clippy::too_many_arguments)]
pub fn objects_from_mask_py(
    py: Python<'_>,
    mask: &Bound<'_, PyAny>,
    pixel_size: Option<PixelSize>,
    origin: Option<(f64, f64)>,
    smoothing: Option<f64>,
    control_points: Option<i64>,
    min_area: i64,
    allow_border: bool,
    max_points: i64,
    split_touching: Option<bool>,
    split_ratio: f64,
) -> PyResult<frame::PyFrame> {
    let opts = VisionArgs::new(
        pixel_size,
        origin,
        smoothing,
        control_points,
        min_area,
        allow_border,
        max_points,
    )
    .split(split_touching, split_ratio)
    .options()?;
    let px = Pixels::mask(mask, "mask")?;
    let mask = px.view()?;
    let frame = detach(py, || mask.mask_objects(&opts))?;
    frame::PyFrame::new(py, frame)
}

/// Every region of a grey or colour image: the objects and the rejected regions.
///
/// The image is segmented as in :meth:`Contour.from_image`; then as
/// :func:`objects_from_mask`.
///
/// Parameters
/// ----------
/// image : array_like, shape (H, W), (H, W, 3) or (H, W, 4)
///     Grey image (uint8, uint16, int, float or bool), or an RGB(A) image turned grey by
///     the BT.601 luma ``0.299 R + 0.587 G + 0.114 B`` in its own units.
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
///     Target RMS distance of each boundary to its spline, in plane units.
/// control_points : int, optional
///     Number of spline control points; ``None`` picks one per object.
/// min_area : int, default 20
///     Components of fewer pixels are ignored.
/// allow_border : bool, default False
///     Keep objects that touch the image border.
/// max_points : int, default 500
///     At most this many boundary points go to each fit; 0 keeps every point.
/// split_touching : bool, optional
///     Split touching objects at their necks (a watershed on the distance transform);
///     ``None`` (default) splits here, in the frame functions.
/// split_ratio : float, default 0.7
///     A neck separates two lumps when its half width is at most this fraction of the
///     smaller lump's inscribed radius.
///
/// Returns
/// -------
/// Frame
///     The objects, largest first, and every rejected region with its reason.
///
/// Raises
/// ------
/// ImageError
///     An image of one grey level, or a threshold with every pixel on one side.
/// InvalidInputError
///     ``image`` is not a 2-D array of a supported dtype, holds NaN, or a parameter is out
///     of range.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> image = np.full((40, 60), 30, np.uint8)
/// >>> image[5:15, 5:15] = 200
/// >>> image[20:35, 30:55] = 200
/// >>> len(gr.objects_from_image(image))
/// 2
#[pyfunction]
#[pyo3(name = "objects_from_image", signature = (image, *, threshold=None, bright_object=None, adaptive_window=None, pixel_size=None, origin=None, smoothing=None, control_points=None, min_area=20, allow_border=false, max_points=500, split_touching=None, split_ratio=0.7))]
#[allow(clippy::too_many_arguments)]
pub fn objects_from_image_py(
    py: Python<'_>,
    image: &Bound<'_, PyAny>,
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
    split_touching: Option<bool>,
    split_ratio: f64,
) -> PyResult<frame::PyFrame> {
    let opts = VisionArgs::new(
        pixel_size,
        origin,
        smoothing,
        control_points,
        min_area,
        allow_border,
        max_points,
    )
    .split(split_touching, split_ratio)
    .options()?;
    let seg = segmentation(threshold, bright_object, adaptive_window)?;
    let px = Pixels::image(image, "image")?;
    let image = px.view()?;
    let frame = detach(py, || image.objects(&seg, &opts))?;
    frame::PyFrame::new(py, frame)
}

/// One object per positive label of a label image: your own segmentation kept.
///
/// Each label's largest 8-connected piece is the object; its other pieces are rejected as
/// ``'detached_piece'``. Label 0 and negative labels are background. Labels are never split.
///
/// Parameters
/// ----------
/// labels : array_like, shape (H, W)
///     Integer label image.
/// pixel_size : float or (float, float), optional
///     Side of a square pixel, or ``(along columns, along rows)``, in plane units.
///     Default 1.
/// origin : (float, float), optional
///     Plane position ``(x, y)`` of the centre of pixel (0, 0). Default ``(0, 0)``.
/// smoothing : float, optional
///     Target RMS distance of each boundary to its spline, in plane units.
/// control_points : int, optional
///     Number of spline control points; ``None`` picks one per object.
/// min_area : int, default 20
///     Labels of fewer pixels are rejected as too small.
/// allow_border : bool, default False
///     Keep objects that touch the image border.
/// max_points : int, default 500
///     At most this many boundary points go to each fit; 0 keeps every point.
///
/// Returns
/// -------
/// Frame
///     The objects (``label`` says which) and the rejected pieces.
///
/// Raises
/// ------
/// ImageError
///     No positive label.
/// InvalidInputError
///     A float or bool image (convert with ``labels.astype(np.int32)``; a mask goes to
///     :func:`objects_from_mask`), or a parameter out of range.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> labels = np.zeros((40, 60), np.int32)
/// >>> labels[5:20, 5:20] = 3
/// >>> labels[5:20, 20:40] = 7
/// >>> sorted(o.label for o in gr.objects_from_labels(labels))
/// [3, 7]
#[pyfunction]
#[pyo3(name = "objects_from_labels", signature = (labels, *, pixel_size=None, origin=None, smoothing=None, control_points=None, min_area=20, allow_border=false, max_points=500))]
#[allow(clippy::too_many_arguments)]
pub fn objects_from_labels_py(
    py: Python<'_>,
    labels: &Bound<'_, PyAny>,
    pixel_size: Option<PixelSize>,
    origin: Option<(f64, f64)>,
    smoothing: Option<f64>,
    control_points: Option<i64>,
    min_area: i64,
    allow_border: bool,
    max_points: i64,
) -> PyResult<frame::PyFrame> {
    let opts = VisionArgs::new(
        pixel_size,
        origin,
        smoothing,
        control_points,
        min_area,
        allow_border,
        max_points,
    )
    .options()?;
    let px = Pixels::mask(labels, "labels")?;
    let labels = px.view()?;
    let frame = detach(py, || labels.label_objects(&opts))?;
    frame::PyFrame::new(py, frame)
}

/// The threshold, polarity and class levels chosen for a grey image.
///
/// Parameters
/// ----------
/// image : array_like, shape (H, W), (H, W, 3) or (H, W, 4)
///     Grey image (uint8, uint16, int, float or bool), or an RGB(A) image turned grey by
///     the BT.601 luma ``0.299 R + 0.587 G + 0.114 B`` in its own units.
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
///
/// Returns
/// -------
/// threshold : float
///     The grey level between background and object.
/// bright_object : bool
///     Whether the object is the bright side.
/// background : float
///     Typical grey level of the background.
/// foreground : float
///     Typical grey level of the object.
///
/// Raises
/// ------
/// ImageError
///     A constant image, or a threshold with every pixel on one side.
/// InvalidInputError
///     A NaN or infinite pixel, a non-finite threshold, or an unsupported array.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> image = np.full((40, 60), 30, np.uint8)
/// >>> image[10:30, 15:45] = 200
/// >>> gr.grey_levels(image)
/// (115.0, True, 30.0, 200.0)
#[pyfunction]
#[pyo3(name = "grey_levels", signature = (image, *, threshold=None, bright_object=None, adaptive_window=None))]
pub fn grey_levels_py(
    py: Python<'_>,
    image: &Bound<'_, PyAny>,
    threshold: Option<f64>,
    bright_object: Option<bool>,
    adaptive_window: Option<i64>,
) -> PyResult<(f64, bool, f64, f64)> {
    let seg = segmentation(threshold, bright_object, adaptive_window)?;
    let px = Pixels::image(image, "image")?;
    let image = px.view()?;
    let l = detach(py, || image.grey_levels(&seg))?;
    Ok((l.threshold, l.bright_object, l.background, l.foreground))
}

/// A pinhole camera looking along the fingers (Z_g), focal lengths and principal point in pixels.
///
/// The image must be free of lens distortion, the optical axis parallel to Z_g, and the
/// object's contour at one depth Z. A pixel ``(u, v)`` = (column, row) back-projects at
/// depth Z to the plane point ``((u − cx) Z / fx, (v − cy) Z / fy)``, measured from the
/// optical axis; so the plane's x runs along the columns and y along the rows, and the
/// pixel frame at depth Z has pixel size ``(Z / fx, Z / fy)``.
///
/// Parameters
/// ----------
/// fx : float
///     Focal length along the columns, pixels.
/// fy : float
///     Focal length along the rows, pixels.
/// cx : float
///     Principal point column, pixels.
/// cy : float
///     Principal point row, pixels.
///
/// Raises
/// ------
/// InvalidInputError
///     A focal length that is not finite and positive, or a principal point that is not
///     finite.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> camera = gr.CameraModel(800.0, 800.0, 320.0, 240.0)
/// >>> camera.frame(400.0)
/// {'pixel_size': (0.5, 0.5), 'origin': (-160.0, -120.0)}
#[pyclass(frozen, name = "CameraModel", module = "graspar_rs")]
pub struct PyCameraModel {
    pub(crate) inner: CameraModel,
}

#[pymethods]
impl PyCameraModel {
    #[new]
    fn new(fx: f64, fy: f64, cx: f64, cy: f64) -> PyResult<Self> {
        let inner = CameraModel::new(fx, fy, cx, cy)?;
        Ok(Self { inner })
    }
    /// Focal length along the columns, pixels.
    #[getter]
    fn fx(&self) -> f64 {
        self.inner.focal().0
    }
    /// Focal length along the rows, pixels.
    #[getter]
    fn fy(&self) -> f64 {
        self.inner.focal().1
    }
    /// Principal point column, pixels.
    #[getter]
    fn cx(&self) -> f64 {
        self.inner.principal_point().0
    }
    /// Principal point row, pixels.
    #[getter]
    fn cy(&self) -> f64 {
        self.inner.principal_point().1
    }
    /// (x, y) size of a pixel on the plane at ``depth``.
    ///
    /// Parameters
    /// ----------
    /// depth : float
    ///     Distance Z of the plane along the optical axis, in plane units (e.g. mm).
    ///
    /// Returns
    /// -------
    /// (float, float)
    ///     ``(depth / fx, depth / fy)``, plane units per pixel.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     ``depth`` is not finite and positive.
    ///
    /// Examples
    /// --------
    /// >>> import graspar_rs as gr
    /// >>> gr.CameraModel(800.0, 800.0, 320.0, 240.0).pixel_size(400.0)
    /// (0.5, 0.5)
    fn pixel_size(&self, depth: f64) -> PyResult<(f64, f64)> {
        let f = self.inner.frame(depth)?;
        Ok((f.pixel_size[0], f.pixel_size[1]))
    }
    /// Plane position of pixel (0, 0)'s centre at ``depth``.
    ///
    /// Parameters
    /// ----------
    /// depth : float
    ///     Distance Z of the plane along the optical axis, in plane units.
    ///
    /// Returns
    /// -------
    /// (float, float)
    ///     ``(−cx · depth / fx, −cy · depth / fy)``, plane coordinates.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     ``depth`` is not finite and positive.
    ///
    /// Examples
    /// --------
    /// >>> import graspar_rs as gr
    /// >>> gr.CameraModel(800.0, 800.0, 320.0, 240.0).origin(400.0)
    /// (-160.0, -120.0)
    fn origin(&self, depth: f64) -> PyResult<(f64, f64)> {
        let f = self.inner.frame(depth)?;
        Ok((f.origin[0], f.origin[1]))
    }
    /// ``{'pixel_size': ..., 'origin': ...}`` at ``depth``, for the image functions' keywords.
    ///
    /// Parameters
    /// ----------
    /// depth : float
    ///     Distance Z of the plane along the optical axis, in plane units.
    ///
    /// Returns
    /// -------
    /// dict
    ///     ``pixel_size`` and ``origin`` as from :meth:`pixel_size` and :meth:`origin`; pass
    ///     it as ``**camera.frame(depth)`` to :meth:`Contour.from_image` or
    ///     :func:`plan_image`.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     ``depth`` is not finite and positive.
    ///
    /// Examples
    /// --------
    /// >>> import graspar_rs as gr
    /// >>> gr.CameraModel(800.0, 800.0, 320.0, 240.0).frame(400.0)["pixel_size"]
    /// (0.5, 0.5)
    fn frame<'py>(&self, py: Python<'py>, depth: f64) -> PyResult<Bound<'py, PyDict>> {
        let f = self.inner.frame(depth)?;
        let d = PyDict::new(py);
        d.set_item("pixel_size", (f.pixel_size[0], f.pixel_size[1]))?;
        d.set_item("origin", (f.origin[0], f.origin[1]))?;
        Ok(d)
    }
    /// Plane points at ``depth`` seen at the given pixels.
    ///
    /// Parameters
    /// ----------
    /// pixels : array_like, shape (N, 2)
    ///     Pixel coordinates as (column, row), fractional allowed.
    /// depth : float
    ///     Distance Z of the plane along the optical axis, in plane units.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (N, 2)
    ///     Plane points (x, y), measured from the optical axis.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     ``depth`` is not finite and positive, or a pixel coordinate is NaN or infinite
    ///     (the message names the row).
    ///
    /// Examples
    /// --------
    /// >>> import graspar_rs as gr
    /// >>> camera = gr.CameraModel(800.0, 800.0, 320.0, 240.0)
    /// >>> camera.back_project([[320.0, 240.0], [420.0, 240.0]], 400.0).tolist()
    /// [[0.0, 0.0], [50.0, 0.0]]
    fn back_project<'py>(
        &self,
        py: Python<'py>,
        pixels: &Bound<'py, PyAny>,
        depth: f64,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let uv = rows::<2>(pixels, "pixels")?;
        let pts = uv
            .iter()
            .enumerate()
            .map(|(i, p)| {
                self.inner
                    .back_project(p[0], p[1], depth)
                    .map_err(|e| row_error(e, "pixels", i))
            })
            .collect::<crate::error::Result<Vec<Vec2>>>()?;
        Ok(vec2_array(py, &pts))
    }
    /// Pixels at which plane points at ``depth`` are seen (the inverse of :meth:`back_project`).
    ///
    /// Parameters
    /// ----------
    /// points : array_like, shape (N, 2)
    ///     Plane points (x, y), measured from the optical axis.
    /// depth : float
    ///     Distance Z of the plane along the optical axis, in plane units.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (N, 2)
    ///     Pixel coordinates as (column, row).
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     ``depth`` is not finite and positive, or a point is NaN or infinite.
    ///
    /// Examples
    /// --------
    /// >>> import graspar_rs as gr
    /// >>> camera = gr.CameraModel(800.0, 800.0, 320.0, 240.0)
    /// >>> camera.project([[0.0, 0.0], [50.0, 0.0]], 400.0).tolist()
    /// [[320.0, 240.0], [420.0, 240.0]]
    fn project<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
        depth: f64,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let p = rows::<2>(points, "points")?;
        let uv = p
            .iter()
            .enumerate()
            .map(|(i, q)| {
                self.inner
                    .project(Vec2::new(q[0], q[1]), depth)
                    .map(|a| Vec2::new(a[0], a[1]))
                    .map_err(|e| row_error(e, "points", i))
            })
            .collect::<crate::error::Result<Vec<Vec2>>>()?;
        Ok(vec2_array(py, &uv))
    }
    /// This CameraModel as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds ``fx``, ``fy``, ``cx`` and ``cy``.
    ///
    /// Every ``to_dict`` holds ``"type"`` (the class name) and ``"version"`` (of the layout, 1);
    /// arrays are nested lists; a float that is not finite is None (NaN), ``"inf"`` or ``"-inf"``,
    /// so ``json.dumps(d, allow_nan=False)`` accepts it. :meth:`from_dict` reads it back equal
    /// (also after a JSON round trip); pickling goes through it.
    ///
    /// Returns
    /// -------
    /// dict
    ///     JSON-ready values.
    ///
    /// Examples
    /// --------
    /// >>> import graspar_rs as gr
    /// >>> camera = gr.CameraModel(600.0, 600.0, 320.0, 240.0)
    /// >>> sorted(camera.to_dict())
    /// ['cx', 'cy', 'fx', 'fy', 'type', 'version']
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let (fx, fy) = self.inner.focal();
        let (cx, cy) = self.inner.principal_point();
        Ok(Out::new(py, "CameraModel")?
            .float("fx", fx)?
            .float("fy", fy)?
            .float("cx", cx)?
            .float("cy", cy)?
            .done())
    }

    /// A CameraModel from what :meth:`to_dict` returned (or its JSON read back).
    ///
    /// Validated as the constructor; the result equals the saved object.
    ///
    /// Parameters
    /// ----------
    /// state : dict
    ///     A dict of :meth:`to_dict`'s layout.
    ///
    /// Returns
    /// -------
    /// CameraModel
    ///     The restored object.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     Not a dict of this type and a known version, a missing key or a value of the wrong
    ///     kind (the message names the key).
    ///
    /// Examples
    /// --------
    /// >>> import json
    /// >>> import graspar_rs as gr
    /// >>> camera = gr.CameraModel(600.0, 600.0, 320.0, 240.0)
    /// >>> gr.CameraModel.from_dict(json.loads(json.dumps(camera.to_dict(), allow_nan=False))) == camera
    /// True
    #[staticmethod]
    fn from_dict(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let d = In::new(state, "CameraModel")?;
        let inner = CameraModel::new(
            d.float("fx")?,
            d.float("fy")?,
            d.float("cx")?,
            d.float("cy")?,
        )
        .map_err(|e| d.core_err(e))?;
        Ok(Self { inner })
    }

    #[pyo3(name = "__reduce__")]
    fn reduce<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        state::reduce::<Self>(py, self.to_dict(py)?)
    }

    /// Consistent with ``==``.
    fn __hash__(&self) -> u64 {
        let (fx, fy) = self.inner.focal();
        let (cx, cy) = self.inner.principal_point();
        state::hash_of(&[
            state::bits(fx),
            state::bits(fy),
            state::bits(cx),
            state::bits(cy),
        ])
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Self>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }

    fn __repr__(&self) -> String {
        let (fx, fy) = self.inner.focal();
        let (cx, cy) = self.inner.principal_point();
        format!("CameraModel(fx={fx}, fy={fy}, cx={cx}, cy={cy})")
    }
}

/// A per-point error of a vectorised call, naming the offending row.
fn row_error(e: crate::error::Error, what: &str, row: usize) -> crate::error::Error {
    match e {
        crate::error::Error::NonFinite { .. } => crate::error::Error::NonFinite {
            what: what.to_string(),
            index: row,
        },
        other => other,
    }
}
