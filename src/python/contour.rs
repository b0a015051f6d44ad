//! `Contour` for Python.

use super::convert::image::{segmentation, PixelSize, Pixels, VisionArgs};
use super::convert::{check_finite, detach, floats, rows, scalar_or_vector, vec2_array};
use super::errors::input_error;
use super::state::{self, In, Out};
use crate::contour::Contour;
use crate::geometry::Vec2;
use crate::spline::FitOptions;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A closed counter-clockwise contour: a periodic cubic B-spline on ``x ∈ [0, 1)``.
///
/// The parameter ``x`` is periodic (chord length, possibly remapped by adaptive knots) and
/// increases counter-clockwise; the normal points into the object (the left normal of the
/// tangent). Coordinates are the caller's plane units (e.g. mm, or pixels); nothing assumes
/// a scale. Build one with :meth:`from_points`, :meth:`from_mask`, :meth:`from_image` or
/// :meth:`from_control_points`; contours are immutable.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
/// >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
/// >>> round(contour.area, 3)
/// 8.796
#[pyclass(frozen, name = "Contour", module = "graspar_rs")]
pub struct PyContour {
    pub(crate) inner: Contour,
}

impl PyContour {
    fn map_points<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        f: impl Fn(&Contour, f64) -> Vec2,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (xs, scalar) = scalar_or_vector(x, "x")?;
        check_finite(&xs, "x")?;
        let pts: Vec<Vec2> = xs.iter().map(|&v| f(&self.inner, v)).collect();
        if scalar {
            Ok(super::convert::vec2(py, pts[0]).into_any())
        } else {
            Ok(vec2_array(py, &pts).into_any())
        }
    }
}

#[pymethods]
impl PyContour {
    /// Least-squares periodic cubic B-spline through an ordered closed polygon.
    ///
    /// Parameters
    /// ----------
    /// points : array_like, shape (N, 2) or (N, 1, 2)
    ///     Ordered points of a closed outline in plane coordinates (the caller's units);
    ///     a repeated closing point is dropped. Either orientation: the contour runs
    ///     counter-clockwise. OpenCV's ``(N, 1, 2)`` contours are accepted as they are; a
    ///     polygon of 3 to 7 vertices (a box's corners) is densified along its edges.
    /// smoothing : float, optional
    ///     Target RMS distance between the points and the curve, in the points' units (the
    ///     noise level). ``None`` (default) is a plain least-squares fit.
    /// control_points : int, optional
    ///     Number of control points (at least 8); ``None`` picks one from the number of
    ///     points.
    /// adaptive_knots : bool, default True
    ///     Place knots more densely where the curve bends faster (the parameter stays a
    ///     smooth monotone function of chord length; exactly chord length when False).
    /// parameter_correction : int, default 1
    ///     Rounds of re-projecting the points onto the curve and refitting (capped).
    /// order : {"xy", "rc"}, default "xy"
    ///     Column order of ``points``: ``"xy"`` (x then y: OpenCV, shapely) or ``"rc"``
    ///     (row then column: scikit-image's ``find_contours``, numpy indices).
    ///
    /// Returns
    /// -------
    /// Contour
    ///     The fitted contour.
    ///
    /// Raises
    /// ------
    /// ContourError
    ///     Too few distinct points (fewer than 3), collinear or self-intersecting points,
    ///     or a fit that crosses itself.
    /// InvalidInputError
    ///     ``points`` is not an (N, 2) array of finite numbers, or a parameter is out of
    ///     range.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
    /// >>> circle = gr.Contour.from_points(np.c_[5 * np.cos(t), 5 * np.sin(t)])
    /// >>> round(circle.size, 3), round(circle.length, 2)
    /// (5.0, 31.42)
    #[staticmethod]
    #[pyo3(signature = (points, *, smoothing=None, control_points=None, adaptive_knots=true, parameter_correction=1, order="xy"))]
    #[allow(clippy::too_many_arguments)]
    fn from_points(
        py: Python<'_>,
        points: &Bound<'_, PyAny>,
        smoothing: Option<f64>,
        control_points: Option<i64>,
        adaptive_knots: bool,
        parameter_correction: i64,
        order: &str,
    ) -> PyResult<Self> {
        let pts = super::convert::outline_rows(points, "points", order)?;
        // an int of any size, checked here so that a negative one is an InvalidInputError
        let parameter_correction = usize::try_from(parameter_correction).map_err(|_| {
            input_error(format!(
                "parameter_correction: must be >= 0, got {parameter_correction}"
            ))
        })?;
        let control_points = match control_points {
            None => None,
            Some(m) if m >= 0 => Some(m as usize),
            Some(m) => {
                return Err(input_error(format!(
                    "control_points: must be at least 8, got {m}"
                )))
            }
        };
        let opts = FitOptions {
            control_points,
            smoothing,
            adaptive_knots,
            parameter_correction,
            ..FitOptions::default()
        };
        let inner = detach(py, || Contour::from_points(&pts, &opts))?;
        Ok(Self { inner })
    }

    /// The contour of the largest object of a binary mask (nonzero pixels).
    ///
    /// Pixel (row, col) maps to the plane point ``origin + (col, row) · pixel_size``: the
    /// plane's x runs along the columns, y along the rows (downward in the image).
    ///
    /// Parameters
    /// ----------
    /// mask : array_like, shape (H, W)
    ///     Binary image, bool or any real dtype; nonzero pixels are the object.
    /// pixel_size : float or (float, float), optional
    ///     Side of a square pixel, or ``(along columns, along rows)``, in plane units
    ///     (e.g. mm per pixel). Default 1: plane units are pixels.
    /// origin : (float, float), optional
    ///     Plane position ``(x, y)`` of the centre of pixel (0, 0). Default ``(0, 0)``.
    /// smoothing : float, optional
    ///     Target RMS distance of the boundary to the spline, in plane units; ``None`` is a
    ///     plain least-squares fit.
    /// control_points : int, optional
    ///     Number of spline control points; ``None`` picks one from the boundary.
    /// min_area : int, default 20
    ///     Components of fewer pixels are speckle and ignored.
    /// allow_border : bool, default False
    ///     Accept an object that touches the image border (its visible contour is then cut
    ///     by the border, so it is not the object's).
    /// max_points : int, default 500
    ///     At most this many boundary points go to the fit (longer boundaries are averaged
    ///     down); 0 keeps every point.
    ///
    /// Returns
    /// -------
    /// Contour
    ///     The contour of the largest object, in plane coordinates.
    ///
    /// Raises
    /// ------
    /// ImageError
    ///     No object of at least ``min_area`` pixels, or the object touches the border and
    ///     ``allow_border`` is False.
    /// ContourError
    ///     The boundary cannot be fitted.
    /// InvalidInputError
    ///     ``mask`` is not a 2-D array of a supported dtype, or a parameter is out of range.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> rows, cols = np.mgrid[:40, :60]
    /// >>> mask = (rows - 20) ** 2 / 100 + (cols - 30) ** 2 / 225 <= 1
    /// >>> contour = gr.Contour.from_mask(mask, pixel_size=0.5)
    /// >>> np.round(contour.area_centroid, 2).tolist()
    /// [15.0, 10.0]
    #[staticmethod]
    #[pyo3(signature = (mask, *, pixel_size=None, origin=None, smoothing=None, control_points=None, min_area=20, allow_border=false, max_points=500))]
    #[allow(clippy::too_many_arguments)]
    fn from_mask(
        py: Python<'_>,
        mask: &Bound<'_, PyAny>,
        pixel_size: Option<PixelSize>,
        origin: Option<(f64, f64)>,
        smoothing: Option<f64>,
        control_points: Option<i64>,
        min_area: i64,
        allow_border: bool,
        max_points: i64,
    ) -> PyResult<Self> {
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
        let px = Pixels::mask(mask, "mask")?;
        let mask = px.view()?;
        let inner = detach(py, || mask.mask_contour(&opts))?;
        Ok(Self { inner })
    }

    /// The contour of the largest object of a grey image, placed on the grey levels.
    ///
    /// The image is thresholded (Otsu's threshold by default; the object's polarity from the
    /// image border by default) and the boundary is placed at sub-pixel precision where the
    /// grey level crosses the threshold. Pixel (row, col) maps to the plane point
    /// ``origin + (col, row) · pixel_size``. A bool image is taken as a mask.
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
    ///     Target RMS distance of the boundary to the spline, in plane units.
    /// control_points : int, optional
    ///     Number of spline control points; ``None`` picks one.
    /// min_area : int, default 20
    ///     Components of fewer pixels are ignored.
    /// allow_border : bool, default False
    ///     Accept an object that touches the image border.
    /// max_points : int, default 500
    ///     At most this many boundary points go to the fit; 0 keeps every point.
    ///
    /// Returns
    /// -------
    /// Contour
    ///     The contour of the largest object, in plane coordinates.
    ///
    /// Raises
    /// ------
    /// ImageError
    ///     No object, an object cut by the border, or an image of one grey level.
    /// ContourError
    ///     The boundary cannot be fitted.
    /// InvalidInputError
    ///     ``image`` is not a 2-D array of a supported dtype, or a parameter is out of range.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> rows, cols = np.mgrid[:40, :60]
    /// >>> image = np.where((rows - 20) ** 2 / 100 + (cols - 30) ** 2 / 225 <= 1, 200, 30)
    /// >>> contour = gr.Contour.from_image(image.astype(np.uint8), pixel_size=0.5, origin=(-15.0, -10.0))
    /// >>> (np.round(contour.area_centroid, 2) + 0.0).tolist()  # + 0.0 turns -0.0 into 0.0
    /// [0.0, 0.0]
    #[staticmethod]
    #[pyo3(signature = (image, *, threshold=None, bright_object=None, adaptive_window=None, pixel_size=None, origin=None, smoothing=None, control_points=None, min_area=20, allow_border=false, max_points=500))]
    #[allow(clippy::too_many_arguments)]
    fn from_image(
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
    ) -> PyResult<Self> {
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
        let seg = segmentation(threshold, bright_object, adaptive_window)?;
        let px = Pixels::image(image, "image")?;
        let image = px.view()?;
        let inner = detach(py, || image.contour(&seg, &opts))?;
        Ok(Self { inner })
    }

    /// A contour from the control points of a uniform periodic cubic B-spline.
    ///
    /// Parameters
    /// ----------
    /// control_points : array_like, shape (M, 2)
    ///     Control polygon in plane coordinates, at least 8 points, without a repeated
    ///     closing point; a clockwise spline is reversed.
    ///
    /// Returns
    /// -------
    /// Contour
    ///     The spline with these control points (no fit).
    ///
    /// Raises
    /// ------
    /// ContourError
    ///     Collinear control points, or a curve that crosses itself.
    /// InvalidInputError
    ///     ``control_points`` is not an (M, 2) array of finite numbers, or has fewer than 8
    ///     rows.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> t = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    /// >>> contour = gr.Contour.from_control_points(np.c_[np.cos(t), np.sin(t)])
    /// >>> contour.control_points.shape
    /// (12, 2)
    #[staticmethod]
    fn from_control_points(py: Python<'_>, control_points: &Bound<'_, PyAny>) -> PyResult<Self> {
        let pts = rows::<2>(control_points, "control_points")?;
        let inner = detach(py, || Contour::from_control_points(&pts))?;
        Ok(Self { inner })
    }

    /// Points C(x) of the contour.
    ///
    /// Parameters
    /// ----------
    /// x : float or array_like, shape (n,)
    ///     Curve parameters, periodic with period 1.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray
    ///     Shape (2,) for a scalar ``x``, (n, 2) for an array; plane coordinates.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     ``x`` holds NaN or infinity.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
    /// >>> contour = gr.Contour.from_points(np.c_[5 * np.cos(t), 5 * np.sin(t)])
    /// >>> contour.evaluate([0.0, 0.25, 0.5]).shape
    /// (3, 2)
    fn evaluate<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.map_points(py, x, |c, v| c.point(v))
    }

    /// Unit tangents, in the direction of increasing x (counter-clockwise).
    ///
    /// Parameters
    /// ----------
    /// x : float or array_like, shape (n,)
    ///     Curve parameters, periodic with period 1.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray
    ///     Shape (2,) for a scalar ``x``, (n, 2) for an array.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     ``x`` holds NaN or infinity.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
    /// >>> contour = gr.Contour.from_points(np.c_[5 * np.cos(t), 5 * np.sin(t)])
    /// >>> np.round(contour.tangent(0.0), 3).tolist()
    /// [0.0, 1.0]
    fn tangent<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.map_points(py, x, |c, v| c.tangent(v))
    }

    /// Unit inward normals (the left normal of the tangent, pointing into the object).
    ///
    /// Parameters
    /// ----------
    /// x : float or array_like, shape (n,)
    ///     Curve parameters, periodic with period 1.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray
    ///     Shape (2,) for a scalar ``x``, (n, 2) for an array.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     ``x`` holds NaN or infinity.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
    /// >>> contour = gr.Contour.from_points(np.c_[5 * np.cos(t), 5 * np.sin(t)])
    /// >>> np.round(contour.normal(0.0), 3).tolist()
    /// [-1.0, 0.0]
    fn normal<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.map_points(py, x, |c, v| c.normal(v))
    }

    /// Signed curvature, in inverse plane units (positive where the contour is convex).
    ///
    /// Parameters
    /// ----------
    /// x : float or array_like, shape (n,)
    ///     Curve parameters, periodic with period 1.
    ///
    /// Returns
    /// -------
    /// float or numpy.ndarray
    ///     A float for a scalar ``x``, shape (n,) for an array.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     ``x`` holds NaN or infinity.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
    /// >>> contour = gr.Contour.from_points(np.c_[5 * np.cos(t), 5 * np.sin(t)])
    /// >>> round(contour.curvature(0.3), 3)
    /// 0.2
    fn curvature<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (xs, scalar) = scalar_or_vector(x, "x")?;
        check_finite(&xs, "x")?;
        let k: Vec<f64> = xs.iter().map(|&v| self.inner.curvature(v)).collect();
        if scalar {
            Ok(k[0].into_pyobject(py)?.into_any())
        } else {
            Ok(floats(py, k).into_any())
        }
    }

    /// ``n`` points of the contour at the parameters ``k / n``, k = 0 … n − 1.
    ///
    /// Parameters
    /// ----------
    /// n : int
    ///     Number of points, 1 to 10 000 000.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (n, 2)
    ///     Points in plane coordinates, counter-clockwise.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     ``n`` is out of range.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
    /// >>> contour = gr.Contour.from_points(np.c_[5 * np.cos(t), 5 * np.sin(t)])
    /// >>> contour.sample(8).shape
    /// (8, 2)
    fn sample<'py>(&self, py: Python<'py>, n: i64) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        Ok(vec2_array(py, &self.inner.try_sample(n)?))
    }

    /// Perimeter, in plane units.
    #[getter]
    fn length(&self) -> f64 {
        self.inner.length()
    }

    /// Enclosed area, in plane units squared (positive: counter-clockwise).
    #[getter]
    fn area(&self) -> f64 {
        self.inner.area()
    }

    /// Control points of the spline, shape (M, 2), plane coordinates.
    #[getter]
    fn control_points<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        vec2_array(py, self.inner.control_points())
    }

    /// RMS distance of the fitted points to the curve, in plane units (0 for a contour made from control points).
    #[getter]
    fn fit_rms(&self) -> f64 {
        self.inner.fit_rms()
    }

    /// Smoothing the fit used (target RMS distance, in the points' units).
    ///
    /// As asked, or more where a ragged outline had to be smoothed to give a simple curve;
    /// 0 for a plain fit.
    #[getter]
    fn smoothing(&self) -> f64 {
        self.inner.smoothing()
    }

    /// Centroid of the enclosed area, shape (2,), plane coordinates.
    #[getter]
    fn area_centroid<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray1<f64>> {
        super::convert::vec2(py, self.inner.area_centroid())
    }

    /// Radius of the circle of equal area, in plane units (the scale of relative tolerances).
    #[getter]
    fn size(&self) -> f64 {
        self.inner.size()
    }

    /// This Contour as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds its control points, the fit's RMS distance and smoothing (length, area and
    /// the rest follow from them).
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
    /// >>> t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    /// >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
    /// >>> sorted(contour.to_dict())
    /// ['control_points', 'fit_rms', 'smoothing', 'type', 'version']
    pub(crate) fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let c = &self.inner;
        Ok(Out::new(py, "Contour")?
            .points2("control_points", c.control_points())?
            .float("fit_rms", c.fit_rms())?
            .float("smoothing", c.smoothing())?
            .done())
    }

    /// A Contour from what :meth:`to_dict` returned (or its JSON read back).
    ///
    /// Validated as :meth:`from_control_points`; the result equals the saved object.
    ///
    /// Parameters
    /// ----------
    /// state : dict
    ///     A dict of :meth:`to_dict`'s layout.
    ///
    /// Returns
    /// -------
    /// Contour
    ///     The restored object.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     Not a dict of this type and a known version, a missing key or a value of the wrong
    ///     kind (the message names the key).
    /// ContourError
    ///     The control points do not make a simple closed curve.
    ///
    /// Examples
    /// --------
    /// >>> import json
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    /// >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
    /// >>> gr.Contour.from_dict(json.loads(json.dumps(contour.to_dict(), allow_nan=False))) == contour
    /// True
    #[staticmethod]
    pub(crate) fn from_dict(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let d = In::new(state, "Contour")?;
        let ctrl = d.rows::<2>("control_points")?;
        let inner = Contour::from_parts(&ctrl, d.float("fit_rms")?, d.float("smoothing")?)
            .map_err(|e| d.core_err(e))?;
        Ok(Self { inner })
    }

    #[pyo3(name = "__reduce__")]
    fn reduce<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        state::reduce::<Self>(py, self.to_dict(py)?)
    }

    /// Consistent with ``==``.
    fn __hash__(&self) -> u64 {
        let c = &self.inner;
        state::hash_of(&[
            c.num_control_points() as u64,
            state::bits(c.area()),
            state::bits(c.length()),
        ])
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Self>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }

    fn __repr__(&self) -> String {
        format!(
            "Contour(control_points={}, length={:.6}, area={:.6})",
            self.inner.num_control_points(),
            self.inner.length(),
            self.inner.area()
        )
    }
}
