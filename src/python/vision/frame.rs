//! Frames for Python: every object of an image and every rejected region (their plans are
//! `pipeline::frame`'s).

use super::{image_object_dict, image_object_from, PyImageObject};
use crate::python::gripper::PyGripper;
use crate::python::pipeline::frame::{plan_frame, PyFramePlan};
use crate::python::state::{self, In, Out};
use crate::vision::ImageObject;
use crate::vision::{Frame, GreyLevels, Rejected, Rejection};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// A region of an image that is not an object, and why.
///
/// Listed in :attr:`Frame.rejected`. ``reason`` is one of ``'too_small'`` (fewer than
/// ``min_area`` pixels), ``'touches_border'`` (its visible outline is not the object's),
/// ``'merged_with_background'`` (along more than a fifth of the image border or over a
/// third of the image: a lit corner, the belt) or ``'detached_piece'`` (a piece of a label
/// apart from its largest piece).
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> mask = np.zeros((40, 60), bool)
/// >>> mask[0:10, 20:30] = True
/// >>> frame = gr.objects_from_mask(mask)
/// >>> [r.reason for r in frame.rejected]
/// ['touches_border']
#[pyclass(frozen, name = "Rejected", module = "graspar_rs")]
pub struct PyRejected {
    pub(crate) inner: Rejected,
}

fn rejected_dict<'py>(py: Python<'py>, r: &Rejected) -> PyResult<Bound<'py, PyDict>> {
    let out = Out::new(py, "Rejected")?
        .set("reason", r.reason.kind())?
        .set("pixel_area", r.pixel_area)?
        .float("area", r.area)?
        .set("bbox", r.bbox.to_vec())?
        .set("label", r.label)?;
    Ok(match &r.reason {
        Rejection::TooSmall { min_area } => out.set("min_area", *min_area)?,
        Rejection::TouchesBorder => out,
        Rejection::MergedWithBackground {
            border_fraction,
            image_fraction,
        } => out
            .float("border_fraction", *border_fraction)?
            .float("image_fraction", *image_fraction)?,
        Rejection::DetachedPiece { label } => out.set("piece_of", *label)?,
    }
    .done())
}

fn rejected_from(state: &Bound<'_, PyAny>) -> PyResult<Rejected> {
    let d = In::new(state, "Rejected")?;
    let reason = match d.string("reason")?.as_str() {
        "too_small" => Rejection::TooSmall {
            min_area: d.int("min_area")?,
        },
        "touches_border" => Rejection::TouchesBorder,
        "merged_with_background" => Rejection::MergedWithBackground {
            border_fraction: d.float("border_fraction")?,
            image_fraction: d.float("image_fraction")?,
        },
        "detached_piece" => Rejection::DetachedPiece {
            label: d.int("piece_of")?,
        },
        other => {
            return Err(d.err(
                "reason",
                &format!("must be 'too_small', 'touches_border', 'merged_with_background' or 'detached_piece', got {other:?}"),
            ))
        }
    };
    let bbox = d.ints::<usize>("bbox")?;
    let label = match d.optional("label")? {
        None => None,
        Some(_) => Some(d.int::<i64>("label")?),
    };
    Ok(Rejected {
        pixel_area: d.int("pixel_area")?,
        area: d.float("area")?,
        bbox: <[usize; 4]>::try_from(bbox.as_slice())
            .map_err(|_| d.err("bbox", "must hold 4 integers"))?,
        label,
        reason,
    })
}

#[pymethods]
impl PyRejected {
    /// 'too_small', 'touches_border', 'merged_with_background' or 'detached_piece'.
    #[getter]
    fn reason(&self) -> &'static str {
        self.inner.reason.kind()
    }
    /// The reason in words.
    #[getter]
    fn message(&self) -> String {
        self.inner.reason.to_string()
    }
    /// Number of pixels.
    #[getter]
    fn pixel_area(&self) -> usize {
        self.inner.pixel_area
    }
    /// Area in plane units.
    #[getter]
    fn area(&self) -> f64 {
        self.inner.area
    }
    /// Pixel bounding box (first row, first column, last row + 1, last column + 1).
    #[getter]
    fn bbox(&self) -> (usize, usize, usize, usize) {
        let [a, b, c, d] = self.inner.bbox;
        (a, b, c, d)
    }
    /// The label it came from (label images only), or None.
    #[getter]
    fn label(&self) -> Option<i64> {
        self.inner.label
    }
    /// This Rejected as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds the reason, the pixel and plane areas, ``bbox``, ``label`` and the reason's
    /// own numbers (``min_area``; ``border_fraction`` and ``image_fraction``; ``piece_of``).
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
    /// >>> mask[0:10, 20:30] = True
    /// >>> rejected = gr.objects_from_mask(mask).rejected[0]
    /// >>> sorted(rejected.to_dict())
    /// ['area', 'bbox', 'label', 'pixel_area', 'reason', 'type', 'version']
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        rejected_dict(py, &self.inner)
    }

    /// A Rejected from what :meth:`to_dict` returned (or its JSON read back).
    ///
    /// Validated as a known reason with its numbers; the result equals the saved object.
    ///
    /// Parameters
    /// ----------
    /// state : dict
    ///     A dict of :meth:`to_dict`'s layout.
    ///
    /// Returns
    /// -------
    /// Rejected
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
    /// >>> mask[0:10, 20:30] = True
    /// >>> rejected = gr.objects_from_mask(mask).rejected[0]
    /// >>> gr.Rejected.from_dict(json.loads(json.dumps(rejected.to_dict(), allow_nan=False))) == rejected
    /// True
    #[staticmethod]
    fn from_dict(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Self {
            inner: rejected_from(state)?,
        })
    }

    #[pyo3(name = "__reduce__")]
    fn reduce<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        state::reduce::<Self>(py, self.to_dict(py)?)
    }

    /// Consistent with ``==``.
    fn __hash__(&self) -> u64 {
        let r = &self.inner;
        state::hash_of(&[r.pixel_area as u64, r.bbox[0] as u64, r.bbox[1] as u64])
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
            "Rejected(reason='{}', pixel_area={}, bbox=({r0}, {c0}, {r1}, {c1}))",
            self.inner.reason.kind(),
            self.inner.pixel_area
        )
    }
}

/// Everything found in one image: the objects, largest first, and every rejected region.
///
/// Returned by :func:`objects_from_image`, :func:`objects_from_mask` and
/// :func:`objects_from_labels`; it reads as the list of its objects.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> image = np.full((40, 60), 30, np.uint8)
/// >>> image[5:15, 5:15] = 200
/// >>> image[20:35, 30:55] = 200
/// >>> frame = gr.objects_from_image(image)
/// >>> len(frame), frame.bright_object, frame[0].pixel_area
/// (2, True, 375)
#[pyclass(frozen, sequence, name = "Frame", module = "graspar_rs")]
pub struct PyFrame {
    pub(crate) inner: Frame,
    pub(crate) objects: Vec<Py<PyImageObject>>,
    pub(crate) rejected: Vec<Py<PyRejected>>,
}

impl PyFrame {
    pub(crate) fn new(py: Python<'_>, inner: Frame) -> PyResult<Self> {
        let (objects, rejected) = Regions::wrap(
            py,
            inner.objects.iter().cloned(),
            inner.rejected.iter().cloned(),
        )?;
        Ok(Self {
            inner,
            objects,
            rejected,
        })
    }
}

/// The objects and rejected regions that a `Frame` and a `FramePlan` hold and save alike.
pub(crate) struct Regions;

impl Regions {
    /// As Python objects.
    #[allow(clippy::type_complexity)]
    pub(crate) fn wrap(
        py: Python<'_>,
        objects: impl Iterator<Item = ImageObject>,
        rejected: impl Iterator<Item = Rejected>,
    ) -> PyResult<(Vec<Py<PyImageObject>>, Vec<Py<PyRejected>>)> {
        let objects = objects
            .map(|o| Py::new(py, PyImageObject::new(py, o)?))
            .collect::<PyResult<Vec<_>>>()?;
        let rejected = rejected
            .map(|r| Py::new(py, PyRejected { inner: r }))
            .collect::<PyResult<Vec<_>>>()?;
        Ok((objects, rejected))
    }

    /// Their `to_dict` entries: the lists under "objects" and "rejected".
    #[allow(clippy::type_complexity)]
    pub(crate) fn dicts<'a, 'py>(
        py: Python<'py>,
        objects: impl Iterator<Item = &'a ImageObject>,
        rejected: impl Iterator<Item = &'a Rejected>,
    ) -> PyResult<(Vec<Bound<'py, PyDict>>, Vec<Bound<'py, PyDict>>)> {
        let objects = objects
            .map(|o| image_object_dict(py, o))
            .collect::<PyResult<Vec<_>>>()?;
        let rejected = rejected
            .map(|r| rejected_dict(py, r))
            .collect::<PyResult<Vec<_>>>()?;
        Ok((objects, rejected))
    }

    /// Read back from a saved dict's "objects" and "rejected".
    pub(crate) fn from(d: &In<'_>) -> PyResult<(Vec<ImageObject>, Vec<Rejected>)> {
        let objects = d
            .list("objects")?
            .iter()
            .map(image_object_from)
            .collect::<PyResult<Vec<_>>>()?;
        let rejected = d
            .list("rejected")?
            .iter()
            .map(rejected_from)
            .collect::<PyResult<Vec<_>>>()?;
        Ok((objects, rejected))
    }
}

#[pymethods]
impl PyFrame {
    /// The objects, largest first (each with its contour, or the error of its fit).
    #[getter]
    fn objects<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.objects.iter().map(|o| o.clone_ref(py)))
    }
    /// Every other region, largest first, with its reason.
    #[getter]
    fn rejected<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.rejected.iter().map(|o| o.clone_ref(py)))
    }
    /// The segmentation's threshold (None for masks and label images).
    #[getter]
    fn threshold(&self) -> Option<f64> {
        self.inner.levels.map(|l| l.threshold)
    }
    /// Whether the objects were taken to be the bright side (None for masks and labels).
    #[getter]
    fn bright_object(&self) -> Option<bool> {
        self.inner.levels.map(|l| l.bright_object)
    }
    /// (height, width) of the image.
    #[getter]
    fn shape(&self) -> (usize, usize) {
        (self.inner.height, self.inner.width)
    }
    /// Plans every object of the frame.
    ///
    /// Parameters
    /// ----------
    /// gripper : Gripper
    ///     The gripper.
    /// min_depth : float, default 1e-6
    ///     Passed to :func:`plan_2d`.
    ///
    /// Returns
    /// -------
    /// FramePlan
    ///     The plan or the error of each object.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     ``min_depth`` is negative or not finite.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> mask = np.zeros((60, 60), bool)
    /// >>> mask[15:45, 10:50] = True
    /// >>> gr.objects_from_mask(mask).plan(gr.Gripper(40.0, 2.0, 1.0)).plans[0].best.kind
    /// 'feasible'
    #[pyo3(signature = (gripper, *, min_depth=1e-6))]
    fn plan(&self, py: Python<'_>, gripper: &PyGripper, min_depth: f64) -> PyResult<PyFramePlan> {
        plan_frame(py, self, gripper, min_depth)
    }
    fn __len__(&self) -> usize {
        self.objects.len()
    }
    fn __getitem__(&self, py: Python<'_>, index: isize) -> PyResult<Py<PyImageObject>> {
        let n = self.objects.len() as isize;
        let i = if index < 0 { index + n } else { index };
        if i < 0 || i >= n {
            return Err(pyo3::exceptions::PyIndexError::new_err(format!(
                "frame index {index} out of range ({n} objects)"
            )));
        }
        Ok(self.objects[i as usize].clone_ref(py))
    }
    /// This Frame as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds every object (:meth:`ImageObject.to_dict`), every rejected region
    /// (:meth:`Rejected.to_dict`), the grey levels of the segmentation (None for masks and labels)
    /// and the image's height and width.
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
    /// >>> image = np.full((40, 60), 30, np.uint8)
    /// >>> image[5:15, 5:15] = 200
    /// >>> frame = gr.objects_from_image(image)
    /// >>> sorted(frame.to_dict())
    /// ['height', 'levels', 'objects', 'rejected', 'type', 'version', 'width']
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let f = &self.inner;
        let (objects, rejected) = Regions::dicts(py, f.objects.iter(), f.rejected.iter())?;
        let levels = match f.levels {
            None => None,
            Some(l) => Some(
                Out::new(py, "GreyLevels")?
                    .float("threshold", l.threshold)?
                    .set("bright_object", l.bright_object)?
                    .float("background", l.background)?
                    .float("foreground", l.foreground)?
                    .done(),
            ),
        };
        Ok(Out::new(py, "Frame")?
            .set("objects", objects)?
            .set("rejected", rejected)?
            .set("levels", levels)?
            .set("height", f.height)?
            .set("width", f.width)?
            .done())
    }

    /// A Frame from what :meth:`to_dict` returned (or its JSON read back).
    ///
    /// Validated as its objects and regions; the result equals the saved object.
    ///
    /// Parameters
    /// ----------
    /// state : dict
    ///     A dict of :meth:`to_dict`'s layout.
    ///
    /// Returns
    /// -------
    /// Frame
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
    /// >>> image = np.full((40, 60), 30, np.uint8)
    /// >>> image[5:15, 5:15] = 200
    /// >>> frame = gr.objects_from_image(image)
    /// >>> gr.Frame.from_dict(json.loads(json.dumps(frame.to_dict(), allow_nan=False))) == frame
    /// True
    #[staticmethod]
    fn from_dict(py: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let d = In::new(state, "Frame")?;
        let (objects, rejected) = Regions::from(&d)?;
        let levels = match d.optional("levels")? {
            None => None,
            Some(l) => {
                let l = In::new(&l, "GreyLevels")?;
                Some(GreyLevels {
                    threshold: l.float("threshold")?,
                    bright_object: l.bool("bright_object")?,
                    background: l.float("background")?,
                    foreground: l.float("foreground")?,
                })
            }
        };
        let frame = Frame {
            objects,
            rejected,
            levels,
            height: d.int("height")?,
            width: d.int("width")?,
        };
        Self::new(py, frame)
    }

    #[pyo3(name = "__reduce__")]
    fn reduce<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        state::reduce::<Self>(py, self.to_dict(py)?)
    }

    /// Consistent with ``==``.
    fn __hash__(&self) -> u64 {
        state::hash_of(&[
            self.objects.len() as u64,
            self.inner.height as u64,
            self.inner.width as u64,
        ])
    }

    /// Equal when their dicts are.
    fn __eq__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<bool> {
        match other.cast::<Self>() {
            Ok(o) => self.to_dict(py)?.eq(o.get().to_dict(py)?),
            Err(_) => Ok(false),
        }
    }

    fn __repr__(&self) -> String {
        format!(
            "Frame(objects={}, rejected={}, shape=({}, {}))",
            self.objects.len(),
            self.rejected.len(),
            self.inner.height,
            self.inner.width
        )
    }
}
