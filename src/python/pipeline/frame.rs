//! The plans of every object of a frame, for Python: `FramePlan`.

use crate::grasp2d::PlanOptions;
use crate::python::convert::detach;
use crate::python::grasp2d::PyPlan2D;
use crate::python::gripper::PyGripper;
use crate::python::state::{self, In, Out};
use crate::python::vision::frame::{PyFrame, PyRejected, Regions};
use crate::python::vision::PyImageObject;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The plans of every object of a frame, in the frame's order.
///
/// Returned by :meth:`Frame.plan`. An object whose fit or plan failed has ``None`` in
/// ``plans`` and its error in ``errors``; the others are planned regardless.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> mask = np.zeros((60, 90), bool)
/// >>> rows, cols = np.mgrid[0:60, 0:90]
/// >>> mask |= (rows - 30) ** 2 + (cols - 25) ** 2 < 15 ** 2
/// >>> mask |= (rows - 30) ** 2 + (cols - 65) ** 2 < 12 ** 2
/// >>> result = gr.objects_from_mask(mask).plan(gr.Gripper(30.0, 2.0, 1.0))
/// >>> len(result), result.errors
/// (2, [None, None])
#[pyclass(frozen, name = "FramePlan", module = "graspar_rs")]
pub struct PyFramePlan {
    objects: Vec<Py<PyImageObject>>,
    rejected: Vec<Py<PyRejected>>,
    plans: Vec<Option<Py<PyPlan2D>>>,
    errors: Vec<Option<String>>,
}

#[pymethods]
impl PyFramePlan {
    /// The frame's objects.
    #[getter]
    fn objects<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.objects.iter().map(|o| o.clone_ref(py)))
    }
    /// The frame's rejected regions.
    #[getter]
    fn rejected<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.rejected.iter().map(|o| o.clone_ref(py)))
    }
    /// The plan of each object, or None where its fit or plan failed (see ``errors``).
    #[getter]
    fn plans<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(
            py,
            self.plans
                .iter()
                .map(|p| p.as_ref().map(|p| p.clone_ref(py))),
        )
    }
    /// Why each object could not be planned, or None.
    #[getter]
    fn errors(&self) -> Vec<Option<String>> {
        self.errors.clone()
    }
    fn __len__(&self) -> usize {
        self.objects.len()
    }
    /// This FramePlan as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds the objects, the rejected regions, the plan of each object
    /// (:meth:`Plan2D.to_dict`, None where it failed) and the errors.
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
    /// >>> mask = np.zeros((60, 60), bool)
    /// >>> mask[15:45, 10:50] = True
    /// >>> result = gr.objects_from_mask(mask).plan(gr.Gripper(40.0, 2.0, 1.0))
    /// >>> sorted(result.to_dict())
    /// ['errors', 'objects', 'plans', 'rejected', 'type', 'version']
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let (objects, rejected) = Regions::dicts(
            py,
            self.objects.iter().map(|o| &o.get().inner),
            self.rejected.iter().map(|r| &r.get().inner),
        )?;
        let plans = self
            .plans
            .iter()
            .map(|p| p.as_ref().map(|p| p.get().to_dict(py)).transpose())
            .collect::<PyResult<Vec<_>>>()?;
        Ok(Out::new(py, "FramePlan")?
            .set("objects", objects)?
            .set("rejected", rejected)?
            .set("plans", plans)?
            .set("errors", self.errors.clone())?
            .done())
    }

    /// A FramePlan from what :meth:`to_dict` returned (or its JSON read back).
    ///
    /// Validated as one plan or one error per object; the result equals the saved object.
    ///
    /// Parameters
    /// ----------
    /// state : dict
    ///     A dict of :meth:`to_dict`'s layout.
    ///
    /// Returns
    /// -------
    /// FramePlan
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
    /// >>> mask = np.zeros((60, 60), bool)
    /// >>> mask[15:45, 10:50] = True
    /// >>> result = gr.objects_from_mask(mask).plan(gr.Gripper(40.0, 2.0, 1.0))
    /// >>> gr.FramePlan.from_dict(json.loads(json.dumps(result.to_dict(), allow_nan=False))) == result
    /// True
    #[staticmethod]
    fn from_dict(py: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let d = In::new(state, "FramePlan")?;
        let (objects, rejected) = Regions::from(&d)?;
        let (objects, rejected) = Regions::wrap(py, objects.into_iter(), rejected.into_iter())?;
        let plans = d
            .list("plans")?
            .iter()
            .map(|p| {
                if p.is_none() {
                    Ok(None)
                } else {
                    Ok(Some(Py::new(py, PyPlan2D::from_dict(py, p)?)?))
                }
            })
            .collect::<PyResult<Vec<_>>>()?;
        let errors = d
            .list("errors")?
            .iter()
            .map(|e| {
                if e.is_none() {
                    Ok(None)
                } else {
                    e.extract::<String>()
                        .map(Some)
                        .map_err(|_| d.err("errors", "must hold strings or None"))
                }
            })
            .collect::<PyResult<Vec<_>>>()?;
        if plans.len() != objects.len() || errors.len() != objects.len() {
            return Err(d.err("plans", "and \"errors\" must hold one entry per object"));
        }
        if plans
            .iter()
            .zip(&errors)
            .any(|(p, e)| p.is_some() == e.is_some())
        {
            return Err(d.err("errors", "must be None exactly where a plan is given"));
        }
        Ok(Self {
            objects,
            rejected,
            plans,
            errors,
        })
    }

    #[pyo3(name = "__reduce__")]
    fn reduce<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        state::reduce::<Self>(py, self.to_dict(py)?)
    }

    /// Consistent with ``==``.
    fn __hash__(&self) -> u64 {
        state::hash_of(&[self.objects.len() as u64, self.rejected.len() as u64])
    }

    /// Equal when their dicts are.
    fn __eq__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<bool> {
        match other.cast::<Self>() {
            Ok(o) => self.to_dict(py)?.eq(o.get().to_dict(py)?),
            Err(_) => Ok(false),
        }
    }

    fn __repr__(&self) -> String {
        let planned = self.plans.iter().filter(|p| p.is_some()).count();
        format!(
            "FramePlan(objects={}, planned={}, failed={}, rejected={})",
            self.objects.len(),
            planned,
            self.objects.len() - planned,
            self.rejected.len()
        )
    }
}

/// `Frame.plan`: every object of `frame` planned with the GIL released.
pub(crate) fn plan_frame(
    py: Python<'_>,
    frame: &PyFrame,
    gripper: &PyGripper,
    min_depth: f64,
) -> PyResult<PyFramePlan> {
    let opts = PlanOptions {
        min_depth,
        ..PlanOptions::default()
    };
    let g = &gripper.inner;
    let results = detach(py, || crate::pipeline::plan_frame(&frame.inner, g, &opts))?;
    let mut plans = Vec::with_capacity(results.len());
    let mut errors = Vec::with_capacity(results.len());
    for r in results {
        match r {
            Ok(p) => {
                plans.push(Some(Py::new(py, PyPlan2D::new(py, p)?)?));
                errors.push(None);
            }
            Err(e) => {
                plans.push(None);
                errors.push(Some(e.to_string()));
            }
        }
    }
    Ok(PyFramePlan {
        objects: frame.objects.iter().map(|o| o.clone_ref(py)).collect(),
        rejected: frame.rejected.iter().map(|o| o.clone_ref(py)).collect(),
        plans,
        errors,
    })
}
