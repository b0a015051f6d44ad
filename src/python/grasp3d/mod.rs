//! 3D contacts for Python; `rotation`: the grasp matrices, the rotation programme and the
//! slope of δ.

pub(crate) mod rotation;

use super::convert::{fixed_rows, matrix, vec2};
use super::state::{self, In, Out};
use crate::grasp3d::contacts::{Contacts3D, Vec3};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Three rim contacts (finger order F1, F2, F3) in the gripper frame.
///
/// Coordinates are the gripper frame: Z_g along the fingers, pointing down toward the
/// object (z is the rim depth), X_g away from F1, in the caller's units. Usually made by
/// :func:`contacts_3d` from a 2D grasp and a silhouette.
///
/// Parameters
/// ----------
/// points : array_like, shape (3, 3)
///     Contact points p_i.
/// normals : array_like, shape (3, 3)
///     Horizontal (z = 0) inward unit normals n_i of the object at the contacts.
/// directions : array_like, shape (3, 3)
///     Horizontal unit directions dir_i from each finger toward the grasp centre.
/// center : array_like, shape (2,), optional
///     Grasp centre in the gripper plane; given together with ``delta``, it replaces the
///     centre derived from the contacts (e.g. the 2D plan's).
/// delta : float, optional
///     Finger-axis radius δ, in the caller's units; given together with ``center``.
///
/// Raises
/// ------
/// ContactError
///     Coincident or collinear contacts, zero normals, a contact at the grasp centre.
/// InvalidInputError
///     An array of the wrong shape or with NaN or infinity, or only one of ``center`` and
///     ``delta``.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> points = [[1.0, 0.0, 0.0], [-0.5, 0.866, 0.0], [-0.5, -0.866, 0.0]]
/// >>> normals = [[-1.0, 0.0, 0.0], [0.5, -0.866, 0.0], [0.5, 0.866, 0.0]]
/// >>> contacts = gr.Contacts3D(points, normals, normals)
/// >>> round(contacts.delta, 3)
/// 1.0
#[pyclass(frozen, name = "Contacts3D", module = "graspar_rs")]
pub struct PyContacts3D {
    pub(crate) inner: Contacts3D,
}

fn rows3(v: &[Vec3; 3]) -> Vec<f64> {
    v.iter().flat_map(|p| [p.x, p.y, p.z]).collect()
}

fn vecs(a: [[f64; 3]; 3]) -> [Vec3; 3] {
    a.map(|r| Vec3::new(r[0], r[1], r[2]))
}

#[pymethods]
impl PyContacts3D {
    /// Validated contacts from (3, 3) arrays of points, horizontal inward normals and
    /// horizontal directions toward the grasp centre; `center` (2,) and `delta`, given
    /// together, replace the derived grasp centre and radius (e.g. from a 2D plan).
    #[new]
    #[pyo3(signature = (points, normals, directions, *, center=None, delta=None))]
    fn new(
        points: &Bound<'_, PyAny>,
        normals: &Bound<'_, PyAny>,
        directions: &Bound<'_, PyAny>,
        center: Option<&Bound<'_, PyAny>>,
        delta: Option<f64>,
    ) -> PyResult<Self> {
        let p = vecs(fixed_rows::<3, 3>(points, "points")?);
        let n = vecs(fixed_rows::<3, 3>(normals, "normals")?);
        let d = vecs(fixed_rows::<3, 3>(directions, "directions")?);
        let inner = match (center, delta) {
            (None, None) => Contacts3D::new(p, n, d),
            (Some(c), Some(delta)) => {
                let (c, scalar) = super::convert::scalar_or_vector(c, "center")?;
                if scalar || c.len() != 2 {
                    return Err(super::errors::input_error(format!(
                        "center: expected a (2,) array, got {} values",
                        c.len()
                    )));
                }
                Contacts3D::with_grasp(p, n, d, nalgebra::Vector2::new(c[0], c[1]), delta)
            }
            _ => {
                return Err(super::errors::input_error(
                    "center and delta must be given together",
                ))
            }
        };
        Ok(Self { inner: inner? })
    }

    /// Contact points, shape (3, 3), gripper frame.
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, 3, 3, rows3(self.inner.points()))
    }

    /// Horizontal inward unit normals, shape (3, 3).
    #[getter]
    fn normals<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, 3, 3, rows3(self.inner.normals()))
    }

    /// Horizontal unit directions toward the grasp centre, shape (3, 3).
    #[getter]
    fn directions<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, 3, 3, rows3(self.inner.directions()))
    }

    /// Grasp centre in the gripper plane, shape (2,).
    #[getter]
    fn center<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec2(py, self.inner.center())
    }

    /// Finger-axis radius δ, in the caller's units.
    #[getter]
    fn delta(&self) -> f64 {
        self.inner.delta()
    }

    /// This Contacts3D as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds the points, unit normals and directions, the grasp centre and δ.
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
    /// >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
    /// >>> contacts = gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view)
    /// >>> sorted(contacts.to_dict())
    /// ['center', 'delta', 'directions', 'normals', 'points', 'type', 'version']
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let c = &self.inner;
        Ok(Out::new(py, "Contacts3D")?
            .points3("points", c.points())?
            .points3("normals", c.normals())?
            .points3("directions", c.directions())?
            .floats("center", &[c.center().x, c.center().y])?
            .float("delta", c.delta())?
            .done())
    }

    /// A Contacts3D from what :meth:`to_dict` returned (or its JSON read back).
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
    /// Contacts3D
    ///     The restored object.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     Not a dict of this type and a known version, a missing key or a value of the wrong
    ///     kind (the message names the key).
    /// ContactError
    ///     Degenerate contacts, or normals and directions that are not horizontal unit vectors.
    ///
    /// Examples
    /// --------
    /// >>> import json
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
    /// >>> contacts = gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view)
    /// >>> gr.Contacts3D.from_dict(json.loads(json.dumps(contacts.to_dict(), allow_nan=False))) == contacts
    /// True
    #[staticmethod]
    fn from_dict(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let d = In::new(state, "Contacts3D")?;
        let [x, y] = d.floats_n::<2>("center")?;
        let inner = Contacts3D::from_parts(
            d.vec3s::<3>("points")?,
            d.vec3s::<3>("normals")?,
            d.vec3s::<3>("directions")?,
            nalgebra::Vector2::new(x, y),
            d.float("delta")?,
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
        state::hash_of(&[state::bits(self.inner.delta())])
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Self>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }

    fn __repr__(&self) -> String {
        let c = self.inner.center();
        format!(
            "Contacts3D(center=({:.6}, {:.6}), delta={:.6})",
            c.x,
            c.y,
            self.inner.delta()
        )
    }
}
