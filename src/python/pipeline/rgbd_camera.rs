//! The simulated RGB-D camera for Python: grey and depth images of a mesh.

use crate::pipeline::{render_rgbd, RgbdOptions};
use crate::python::convert::detach;
use crate::python::mesh::{rotation_arg, PyMesh};
use crate::python::vision::PyCameraModel;
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;

/// The grey and the depth image.
type GreyAndDepth<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>);

/// Grey and depth images of a mesh seen by a perspective RGB-D camera.
///
/// One ray per pixel (``supersample`` × ``supersample`` on silhouette pixels) is cast
/// against parry's bounding-volume tree of the mesh. The camera sits at
/// ``(0, 0, -distance)`` on the gripper axis looking along Z_g; the object is turned by
/// ``rotation`` (object to gripper) about its origin.
///
/// Parameters
/// ----------
/// mesh : Mesh
///     The object.
/// rotation : array_like, shape (3, 3)
///     Object to gripper rotation.
/// camera : CameraModel
///     The pinhole intrinsics.
/// width, height : int
///     Image size in pixels.
/// distance : float, default 10.0
///     From the camera centre to the object's origin along the optical axis.
/// supersample : int, default 4
///     Rays per side of a silhouette pixel (1 to 16).
/// background, object : float
///     Grey levels of the background and of the object.
/// noise : float, default 0.0
///     Standard deviation of the Gaussian noise on the grey levels.
/// depth_noise : float, default 0.0
///     Standard deviation of the Gaussian noise on the depths.
/// missing : float, default 0.0
///     Fraction of the object's pixels without depth (NaN), in [0, 1).
/// seed : int, default 0
///     Seed of the noise.
///
/// Returns
/// -------
/// grey : ndarray, shape (height, width)
///     Grey levels.
/// depth : ndarray, shape (height, width)
///     Depth along the optical axis from the camera, NaN where there is none.
///
/// Raises
/// ------
/// InvalidInputError
///     A parameter out of range or a rotation that is not one.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> camera = gr.CameraModel(100.0, 100.0, 31.5, 31.5)
/// >>> grey, depth = gr.render_rgbd(gr.shapes.icosphere(1.0), np.eye(3), camera, width=64, height=64, distance=5.0)
/// >>> grey.shape, round(float(np.nanmin(depth)), 2)
/// ((64, 64), 4.0)
#[pyfunction]
#[pyo3(name = "render_rgbd", signature = (mesh, rotation, camera, *, width=256, height=256, distance=10.0, supersample=4, background=40.0, object=200.0, noise=0.0, depth_noise=0.0, missing=0.0, seed=0))]
#[allow(clippy::too_many_arguments)]
pub fn render_rgbd_py<'py>(
    py: Python<'py>,
    mesh: &PyMesh,
    rotation: &Bound<'py, PyAny>,
    camera: &PyCameraModel,
    width: usize,
    height: usize,
    distance: f64,
    supersample: usize,
    background: f64,
    object: f64,
    noise: f64,
    depth_noise: f64,
    missing: f64,
    seed: u64,
) -> PyResult<GreyAndDepth<'py>> {
    let r = rotation_arg(rotation)?;
    let opts = RgbdOptions {
        width,
        height,
        distance,
        supersample,
        background,
        object,
        noise,
        depth_noise,
        missing,
        seed,
    };
    let (m, cam) = (&mesh.inner, &camera.inner);
    let img = detach(py, || render_rgbd(m, &r, cam, &opts))?;
    let grey = PyArray1::from_vec(py, img.grey).reshape([height, width])?;
    let depth = PyArray1::from_vec(py, img.depth).reshape([height, width])?;
    Ok((grey, depth))
}
