//! PyO3 bindings: thin wrappers that validate, convert and call the core, with the GIL
//! released around every non-trivial call. One file or folder per stage of the core, of the
//! same name; `convert` (arguments in, arrays out), `errors` and `state` (`to_dict` and
//! `from_dict`) serve them all.

mod contour;
mod convert;
mod errors;
mod grasp2d;
mod grasp3d;
mod gripper;
mod mesh;
mod pipeline;
mod state;
mod vision;

use pyo3::prelude::*;

#[pymodule]
#[pyo3(name = "_core")]
fn core_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<contour::PyContour>()?;
    m.add_class::<gripper::PyGripper>()?;
    m.add_class::<grasp2d::PyGrasp2D>()?;
    m.add_class::<grasp2d::PyPlan2D>()?;
    m.add_class::<grasp3d::PyContacts3D>()?;
    m.add_function(wrap_pyfunction!(grasp2d::plan_2d_py, m)?)?;
    m.add_function(wrap_pyfunction!(pipeline::batch::plan_2d_batch_py, m)?)?;
    m.add_function(wrap_pyfunction!(grasp2d::algorithm1_py, m)?)?;
    m.add_function(wrap_pyfunction!(grasp2d::min_triangle_on_lines_py, m)?)?;
    m.add_function(wrap_pyfunction!(grasp2d::translational_escape_py, m)?)?;
    m.add_class::<vision::PyCameraModel>()?;
    m.add_class::<vision::PyImageObject>()?;
    m.add_function(wrap_pyfunction!(vision::objects_from_mask_py, m)?)?;
    m.add_function(wrap_pyfunction!(vision::objects_from_image_py, m)?)?;
    m.add_function(wrap_pyfunction!(vision::objects_from_labels_py, m)?)?;
    m.add_class::<vision::frame::PyFrame>()?;
    m.add_class::<pipeline::frame::PyFramePlan>()?;
    m.add_class::<vision::frame::PyRejected>()?;
    m.add_function(wrap_pyfunction!(pipeline::rgbd_camera::render_rgbd_py, m)?)?;
    m.add_function(wrap_pyfunction!(pipeline::image::plan_image_py, m)?)?;
    m.add_function(wrap_pyfunction!(pipeline::image::plan_image_batch_py, m)?)?;
    m.add_function(wrap_pyfunction!(vision::grey_levels_py, m)?)?;
    m.add_class::<grasp3d::rotation::PyRotationSettings>()?;
    m.add_class::<grasp3d::rotation::PyRotationStep>()?;
    m.add_function(wrap_pyfunction!(grasp3d::rotation::grasp_matrix_py, m)?)?;
    m.add_function(wrap_pyfunction!(grasp3d::rotation::normal_matrix_py, m)?)?;
    m.add_function(wrap_pyfunction!(grasp3d::rotation::contact_matrix_py, m)?)?;
    m.add_function(wrap_pyfunction!(grasp3d::rotation::contact_rows_py, m)?)?;
    m.add_function(wrap_pyfunction!(grasp3d::rotation::direction_rows_py, m)?)?;
    m.add_function(wrap_pyfunction!(grasp3d::rotation::equality_rows_py, m)?)?;
    m.add_function(wrap_pyfunction!(grasp3d::rotation::rotation_step_py, m)?)?;
    m.add_function(wrap_pyfunction!(grasp3d::rotation::delta_gradient_py, m)?)?;
    mesh::register(m)?;
    m.add_function(wrap_pyfunction!(pipeline::contacts::contacts_3d_py, m)?)?;
    m.add_function(wrap_pyfunction!(
        pipeline::contacts::contacts_at_depths_py,
        m
    )?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // the planner's defaults, for the Python functions that pass them on (the compiled
    // signatures spell them out; tests/python/test_docstrings.py checks they agree)
    m.add("DEFAULT_MIN_DEPTH", crate::grasp2d::DEFAULT_MIN_DEPTH)?;
    m.add(
        "DEFAULT_FLAT_TOLERANCE",
        crate::grasp2d::DEFAULT_FLAT_TOLERANCE,
    )?;
    Ok(())
}
