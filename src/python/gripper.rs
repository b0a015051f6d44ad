//! `Gripper` for Python.

use super::state::{self, In, Out};
use crate::gripper::Gripper;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A three-finger parallel gripper.
///
/// The three finger axes sit at 120° on a circle of radius δ about the grasp centre; the
/// gripper reaches every δ between the closing radius R_c and the opening radius R_o.
///
/// Parameters
/// ----------
/// open_radius : float
///     Opening radius R_o: the largest finger-axis radius δ, in plane units.
/// closed_radius : float
///     Closing radius R_c: the smallest finger-axis radius δ, in plane units;
///     0 ≤ R_c < R_o.
/// finger_radius : float, default 0.0
///     Radius r_f of the cylindrical fingers, in plane units. The planner puts the finger
///     axes on the contour offset outward by r_f, so δ stays the finger-axis radius.
///
/// Raises
/// ------
/// InvalidInputError
///     A radius is negative, not finite, or ``closed_radius >= open_radius``.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> gripper = gr.Gripper(open_radius=30.0, closed_radius=5.0, finger_radius=2.0)
/// >>> gripper.admits(12.0), gripper.admits(40.0)
/// (True, False)
#[pyclass(frozen, name = "Gripper", module = "graspar_rs")]
pub struct PyGripper {
    pub(crate) inner: Gripper,
}

#[pymethods]
impl PyGripper {
    #[new]
    #[pyo3(signature = (open_radius, closed_radius, finger_radius=0.0))]
    fn new(open_radius: f64, closed_radius: f64, finger_radius: f64) -> PyResult<Self> {
        let inner = Gripper::new(open_radius, closed_radius, finger_radius)?;
        Ok(Self { inner })
    }

    /// Opening radius R_o, in plane units.
    #[getter]
    fn open_radius(&self) -> f64 {
        self.inner.open_radius()
    }

    /// Closing radius R_c, in plane units.
    #[getter]
    fn closed_radius(&self) -> f64 {
        self.inner.closed_radius()
    }

    /// Finger radius r_f, in plane units.
    #[getter]
    fn finger_radius(&self) -> f64 {
        self.inner.finger_radius()
    }

    /// Whether the gripper reaches a finger-axis radius: R_c ≤ δ ≤ R_o.
    ///
    /// Parameters
    /// ----------
    /// delta : float
    ///     Finger-axis radius δ, in plane units.
    ///
    /// Returns
    /// -------
    /// bool
    ///     True when ``closed_radius <= delta <= open_radius``.
    ///
    /// Examples
    /// --------
    /// >>> import graspar_rs as gr
    /// >>> gr.Gripper(3.0, 0.5).admits(1.0)
    /// True
    fn admits(&self, delta: f64) -> bool {
        self.inner.admits(delta)
    }

    /// This Gripper as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds its three radii.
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
    /// >>> gripper = gr.Gripper(30.0, 5.0, 2.0)
    /// >>> sorted(gripper.to_dict())
    /// ['closed_radius', 'finger_radius', 'open_radius', 'type', 'version']
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let g = &self.inner;
        Ok(Out::new(py, "Gripper")?
            .float("open_radius", g.open_radius())?
            .float("closed_radius", g.closed_radius())?
            .float("finger_radius", g.finger_radius())?
            .done())
    }

    /// A Gripper from what :meth:`to_dict` returned (or its JSON read back).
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
    /// Gripper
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
    /// >>> gripper = gr.Gripper(30.0, 5.0, 2.0)
    /// >>> gr.Gripper.from_dict(json.loads(json.dumps(gripper.to_dict(), allow_nan=False))) == gripper
    /// True
    #[staticmethod]
    fn from_dict(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let d = In::new(state, "Gripper")?;
        let inner = Gripper::new(
            d.float("open_radius")?,
            d.float("closed_radius")?,
            d.float("finger_radius")?,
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
        let g = &self.inner;
        state::hash_of(&[
            state::bits(g.open_radius()),
            state::bits(g.closed_radius()),
            state::bits(g.finger_radius()),
        ])
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Self>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }

    fn __repr__(&self) -> String {
        format!(
            "Gripper(open_radius={}, closed_radius={}, finger_radius={})",
            self.inner.open_radius(),
            self.inner.closed_radius(),
            self.inner.finger_radius()
        )
    }
}
