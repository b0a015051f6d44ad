//! The lift of a 2D grasp to 3D contacts, for Python: `contacts_3d` and `contacts_at_depths`.

use crate::pipeline::{contacts_3d, contacts_at_depths};
use crate::python::convert::{detach, scalar_or_vector};
use crate::python::errors::input_error;
use crate::python::grasp2d::PyGrasp2D;
use crate::python::grasp3d::PyContacts3D;
use crate::python::mesh::PySilhouette;
use pyo3::prelude::*;

/// Three 3D contacts of a grasp planned on the silhouette's contour.
///
/// Each contact is the rim point above the 2D contact (its depth along Z_g from the
/// silhouette), with the horizontal 2D normal and the direction from the finger toward the
/// grasp centre; the grasp's centre and δ are kept.
///
/// Parameters
/// ----------
/// grasp : Grasp2D
///     A grasp planned on ``silhouette.contour()`` (gripper-plane coordinates).
/// silhouette : Silhouette
///     The view the grasp was planned on.
///
/// Returns
/// -------
/// Contacts3D
///     The contacts F1, F2, F3 in the gripper frame.
///
/// Raises
/// ------
/// ContactError
///     A contact far from the outline (a grasp of another view), or degenerate contacts.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
/// >>> grasp = gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best
/// >>> contacts = gr.contacts_3d(grasp, view)
/// >>> contacts.points.shape, round(contacts.delta, 3) == round(grasp.delta, 3)
/// ((3, 3), True)
#[pyfunction]
#[pyo3(name = "contacts_3d")]
pub fn contacts_3d_py(
    py: Python<'_>,
    grasp: &PyGrasp2D,
    silhouette: &PySilhouette,
) -> PyResult<PyContacts3D> {
    let (g, s) = (&grasp.inner, &silhouette.inner);
    let inner = detach(py, || contacts_3d(g, s))?;
    Ok(PyContacts3D { inner })
}

/// Three 3D contacts of a grasp at given rim depths (from a depth camera, say).
///
/// The lift of :func:`contacts_3d` with the depths given instead of read from a
/// silhouette: points ``(x_i, y_i, z_i)`` with ``(x_i, y_i)`` the grasp's contacts,
/// horizontal inward normals, horizontal directions from each finger toward the grasp
/// centre; the grasp's centre and δ are kept.
///
/// Parameters
/// ----------
/// grasp : Grasp2D
///     The grasp.
/// depths : array_like, shape (3,)
///     Rim depth z of the contacts F1, F2, F3 along Z_g, in the grasp's units.
///
/// Returns
/// -------
/// Contacts3D
///     The contacts in the gripper frame.
///
/// Raises
/// ------
/// InvalidInputError
///     Not three depths, or a NaN or infinite one.
/// ContactError
///     Degenerate contacts.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
/// >>> grasp = gr.plan_2d(gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)]), gr.Gripper(3.0, 0.5)).best
/// >>> gr.contacts_at_depths(grasp, [0.1, 0.2, 0.3]).points[:, 2].tolist()
/// [0.1, 0.2, 0.3]
#[pyfunction]
#[pyo3(name = "contacts_at_depths")]
pub fn contacts_at_depths_py(
    grasp: &PyGrasp2D,
    depths: &Bound<'_, PyAny>,
) -> PyResult<PyContacts3D> {
    let (z, _) = scalar_or_vector(depths, "depths")?;
    let z: [f64; 3] = z.as_slice().try_into().map_err(|_| {
        input_error(format!(
            "depths: expected the 3 rim depths of the contacts F1, F2, F3, got {}",
            z.len()
        ))
    })?;
    let inner = contacts_at_depths(&grasp.inner, z)?;
    Ok(PyContacts3D { inner })
}
