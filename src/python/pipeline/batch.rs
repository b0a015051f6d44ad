//! Many inputs at once, for Python: `plan_2d_batch` and the arguments every batch takes.

use crate::grasp2d::PlanOptions;
use crate::python::contour::PyContour;
use crate::python::convert::detach;
use crate::python::grasp2d::PyPlan2D;
use crate::python::gripper::PyGripper;
use pyo3::prelude::*;

/// Plans many contours on all cores with the GIL released.
///
/// Results are in input order and equal to serial :func:`plan_2d` calls.
///
/// Parameters
/// ----------
/// contours : sequence of Contour
///     The contours, each in plane coordinates.
/// gripper : Gripper
///     The gripper, in the contours' units.
/// min_depth : float, default 1e-6
///     As in :func:`plan_2d`.
/// flat_tolerance : float, default 1e-5
///     As in :func:`plan_2d`.
/// threads : int, default 0
///     Worker threads; 0 uses every core.
/// errors : {'raise', 'return'}, default 'raise'
///     ``'raise'`` raises the first failure (its message names the contour's index);
///     ``'return'`` puts the exception object in that slot instead.
///
/// Returns
/// -------
/// list of Plan2D or GraspError
///     One entry per contour, in input order.
///
/// Raises
/// ------
/// InvalidInputError
///     ``threads`` is negative or ``errors`` is neither ``'raise'`` nor ``'return'``.
/// GraspError
///     With ``errors='raise'``, the first failure of :func:`plan_2d`.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
/// >>> contours = [gr.Contour.from_points(np.c_[a * np.cos(t), np.sin(t)]) for a in (1.5, 2.0)]
/// >>> plans = gr.plan_2d_batch(contours, gr.Gripper(3.0, 0.5))
/// >>> [len(p) for p in plans]
/// [2, 2]
#[pyfunction]
#[pyo3(name = "plan_2d_batch", signature = (contours, gripper, *, min_depth=1e-6, flat_tolerance=1e-5, threads=0, errors="raise"))]
#[allow(clippy::too_many_arguments)]
pub fn plan_2d_batch_py(
    py: Python<'_>,
    contours: Vec<PyRef<'_, PyContour>>,
    gripper: &PyGripper,
    min_depth: f64,
    flat_tolerance: f64,
    threads: i64,
    errors: &str,
) -> PyResult<Vec<Py<PyAny>>> {
    let threads = BatchArgs::new(threads, errors)?;
    let opts = PlanOptions {
        min_depth,
        flat_tolerance,
        ..Default::default()
    };
    let refs: Vec<&crate::contour::Contour> = contours.iter().map(|c| &c.inner).collect();
    let g = &gripper.inner;
    let results = detach(py, || {
        crate::pipeline::batch::plan_2d_batch_with_threads(&refs, g, &opts, threads.threads)
    })?;
    threads.output(py, results, "contour", |plan| {
        Ok(Py::new(py, PyPlan2D::new(py, plan)?)?.into_any())
    })
}

/// The `threads` and `errors` arguments shared by the batch functions, validated.
pub(crate) struct BatchArgs {
    pub(crate) threads: usize,
    raise: bool,
}

impl BatchArgs {
    /// Checked here so that a negative count is an InvalidInputError, not an OverflowError.
    pub(crate) fn new(threads: i64, errors: &str) -> PyResult<Self> {
        let threads = usize::try_from(threads).map_err(|_| {
            crate::python::errors::input_error(format!("threads: must be >= 0, got {threads}"))
        })?;
        let raise = match errors {
            "raise" => true,
            "return" => false,
            _ => {
                return Err(crate::python::errors::input_error(format!(
                    "errors: must be 'raise' or 'return', got {errors:?}"
                )))
            }
        };
        Ok(BatchArgs { threads, raise })
    }

    /// The batch's results as Python objects in input order: `ok` converts a success; a
    /// failure is raised naming its `what` and index, or (`errors="return"`) put in its slot.
    pub(crate) fn output<T>(
        &self,
        py: Python<'_>,
        results: Vec<crate::error::Result<T>>,
        what: &str,
        mut ok: impl FnMut(T) -> PyResult<Py<PyAny>>,
    ) -> PyResult<Vec<Py<PyAny>>> {
        let mut out = Vec::with_capacity(results.len());
        for (i, r) in results.into_iter().enumerate() {
            match r {
                Ok(v) => out.push(ok(v)?),
                Err(e) => {
                    let err = crate::python::errors::to_pyerr(e);
                    if self.raise {
                        let msg = format!("{what} {i}: {}", err.value(py));
                        return Err(PyErr::from_type(err.get_type(py), msg));
                    }
                    out.push(err.into_value(py).into_any());
                }
            }
        }
        Ok(out)
    }
}
