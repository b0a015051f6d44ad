//! The test shapes for Python (`graspar_rs.shapes`).

use super::PyMesh;
use crate::mesh::{shapes, Mesh};
use crate::python::convert::{count, detach};
use crate::python::errors::input_error;
use pyo3::prelude::*;

fn mesh_out(py: Python<'_>, f: impl FnOnce() -> crate::Result<Mesh> + Send) -> PyResult<PyMesh> {
    Ok(PyMesh {
        inner: detach(py, f)?,
    })
}

/// Geodesic sphere: an icosahedron with each face cut into ``frequency**2`` triangles.
///
/// Parameters
/// ----------
/// radius : float, default 1.0
///     Sphere radius; every vertex is on the sphere.
/// frequency : int, default 8
///     Subdivision; ``20 * frequency**2`` triangles.
///
/// Returns
/// -------
/// Mesh
///     A closed mesh centred at the origin.
///
/// Raises
/// ------
/// InvalidInputError
///     A radius that is not finite and positive, or a frequency out of range.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> gr.shapes.icosphere(1.0, frequency=4).faces.shape
/// (320, 3)
#[pyfunction]
#[pyo3(signature = (radius=1.0, frequency=8))]
pub fn shape_icosphere(py: Python<'_>, radius: f64, frequency: i64) -> PyResult<PyMesh> {
    let f = count(frequency, "frequency")?;
    mesh_out(py, || shapes::icosphere(radius, f))
}

/// Ellipsoid ``(x/a)**2 + (y/b)**2 + (z/c)**2 = 1``, every vertex on the surface.
///
/// Parameters
/// ----------
/// a, b, c : float
///     Semi-axes along x, y, z.
/// frequency : int, default 8
///     Subdivision of the underlying geodesic sphere.
///
/// Returns
/// -------
/// Mesh
///     A closed mesh centred at the origin.
///
/// Raises
/// ------
/// InvalidInputError
///     A semi-axis that is not finite and positive, or a frequency out of range.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> round(gr.shapes.ellipsoid(3.0, 2.0, 1.5).size, 2)
/// 3.91
#[pyfunction]
#[pyo3(signature = (a, b, c, frequency=8))]
pub fn shape_ellipsoid(py: Python<'_>, a: f64, b: f64, c: f64, frequency: i64) -> PyResult<PyMesh> {
    let f = count(frequency, "frequency")?;
    mesh_out(py, || shapes::ellipsoid(a, b, c, f))
}

/// Jagged, non-convex sphere: each vertex moved radially by a factor uniform in ``[1 - noise, 1 + noise]``.
///
/// Parameters
/// ----------
/// radius : float, default 1.0
///     Mean radius.
/// frequency : int, default 8
///     Subdivision of the geodesic sphere.
/// noise : float, default 0.2
///     Relative radial noise, in [0, 0.9].
/// seed : int, default 0
///     Seed of the noise; equal seeds give equal meshes.
///
/// Returns
/// -------
/// Mesh
///     A closed mesh.
///
/// Raises
/// ------
/// InvalidInputError
///     A parameter out of range.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> gr.shapes.noisy_sphere(10.0, 4, 0.2, seed=3).is_closed
/// True
#[pyfunction]
#[pyo3(signature = (radius=1.0, frequency=8, noise=0.2, seed=0))]
pub fn shape_noisy_sphere(
    py: Python<'_>,
    radius: f64,
    frequency: i64,
    noise: f64,
    seed: u64,
) -> PyResult<PyMesh> {
    let f = count(frequency, "frequency")?;
    mesh_out(py, || shapes::noisy_sphere(radius, f, noise, seed))
}

/// Lumpy sphere: Gaussian bumps and dents at random places.
///
/// Parameters
/// ----------
/// radius : float, default 1.0
///     Radius of the sphere before the lumps.
/// frequency : int, default 16
///     Subdivision of the geodesic sphere.
/// lumps : int, default 8
///     Number of bumps and dents.
/// amplitude : float, default 0.4
///     Largest height of a lump, relative to the radius; non-convex for large enough
///     amplitudes.
/// seed : int, default 0
///     Seed of the lumps.
///
/// Returns
/// -------
/// Mesh
///     A closed mesh.
///
/// Raises
/// ------
/// InvalidInputError
///     A parameter out of range.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> gr.shapes.lumpy_sphere(1.0, 8).faces.shape
/// (1280, 3)
#[pyfunction]
#[pyo3(signature = (radius=1.0, frequency=16, lumps=8, amplitude=0.4, seed=0))]
pub fn shape_lumpy_sphere(
    py: Python<'_>,
    radius: f64,
    frequency: i64,
    lumps: i64,
    amplitude: f64,
    seed: u64,
) -> PyResult<PyMesh> {
    let f = count(frequency, "frequency")?;
    let l = count(lumps, "lumps")?;
    // the core's cap, checked first to keep the bindings' message
    if l > shapes::MAX_LUMPS {
        return Err(input_error(format!(
            "lumps: at most {}, got {l}",
            shapes::MAX_LUMPS
        )));
    }
    mesh_out(py, || shapes::lumpy_sphere(radius, f, l, amplitude, seed))
}

/// Crushed-rock-like convex polyhedron: the convex hull of random points.
///
/// Parameters
/// ----------
/// radius : float, default 1.0
///     Size of the flattened ellipsoidal shell the points are drawn in.
/// points : int, default 64
///     Number of random points (the hull keeps some of them).
/// seed : int, default 0
///     Seed of the points.
///
/// Returns
/// -------
/// Mesh
///     A closed convex mesh.
///
/// Raises
/// ------
/// InvalidInputError
///     A parameter out of range.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> gr.shapes.rock(1.0, 64, seed=0).is_closed
/// True
#[pyfunction]
#[pyo3(signature = (radius=1.0, points=64, seed=0))]
pub fn shape_rock(py: Python<'_>, radius: f64, points: i64, seed: u64) -> PyResult<PyMesh> {
    let n = count(points, "points")?;
    mesh_out(py, || shapes::rock(radius, n, seed))
}

/// The paper's cone-like mineral: a cone with a rounded tip.
///
/// The cone stands on z = 0 along +z; its tip is rounded by a sphere of ``tip_radius``
/// tangent to the side.
///
/// Parameters
/// ----------
/// radius : float, default 1.0
///     Radius of the base.
/// height : float, default 2.0
///     Height of the cone before rounding.
/// tip_radius : float, default 0.2
///     Radius of the sphere rounding the tip.
/// segments : int, default 48
///     Segments around the axis.
///
/// Returns
/// -------
/// Mesh
///     A closed mesh.
///
/// Raises
/// ------
/// InvalidInputError
///     A parameter out of range.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> gr.shapes.mineral_cone(1.0, 2.0, 0.2, 48).is_closed
/// True
#[pyfunction]
#[pyo3(signature = (radius=1.0, height=2.0, tip_radius=0.2, segments=48))]
pub fn shape_mineral_cone(
    py: Python<'_>,
    radius: f64,
    height: f64,
    tip_radius: f64,
    segments: i64,
) -> PyResult<PyMesh> {
    let s = count(segments, "segments")?;
    mesh_out(py, || shapes::mineral_cone(radius, height, tip_radius, s))
}

/// Box with edge lengths ``a x b x c`` centred at the origin (12 triangles).
///
/// Parameters
/// ----------
/// a, b, c : float
///     Edge lengths along x, y, z.
///
/// Returns
/// -------
/// Mesh
///     A closed mesh of 8 vertices and 12 triangles.
///
/// Raises
/// ------
/// InvalidInputError
///     An edge length that is not finite and positive.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> gr.shapes.cuboid(1.0, 2.0, 3.0).volume
/// 6.0
#[pyfunction]
pub fn shape_cuboid(py: Python<'_>, a: f64, b: f64, c: f64) -> PyResult<PyMesh> {
    mesh_out(py, || shapes::cuboid(a, b, c))
}
