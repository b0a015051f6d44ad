//! `Mesh`, `Silhouette`, `silhouette` and `check_rotation` for Python; `shapes`: the
//! procedural shapes.

pub(crate) mod shapes;

use super::contour::PyContour;
use super::convert::{
    as_array, count, detach, fixed_rows, floats, matrix, rows, shaped, vec2_array,
};
use super::errors::{input_error, to_pyerr};
use super::state::{self, In, Out};
use crate::geometry::Vec3;
use crate::mesh::{silhouette, Mesh, Silhouette};
use crate::spline::FitOptions;
use nalgebra::Matrix3;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// An `(N, 3)` integer array as signed rows (range checks are the core's).
fn int_rows3(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<[i64; 3]>> {
    let py = obj.py();
    let np = py.import("numpy")?;
    let arr = as_array(obj, what)?;
    let kind: String = arr.getattr("dtype")?.getattr("kind")?.extract()?;
    let shape: Vec<usize> = arr.getattr("shape")?.extract()?;
    if !matches!(kind.as_str(), "i" | "u") {
        // an empty list comes in as float64; say what is wanted
        let dt = arr.getattr("dtype")?.str()?.to_string();
        return Err(input_error(format!(
            "{what}: expected an integer array of shape (F, 3), got dtype {dt} and shape {shape:?}"
        )));
    }
    if shape.len() != 2 || shape[1] != 3 {
        return Err(input_error(format!(
            "{what}: expected an (F, 3) array, got shape {shape:?}"
        )));
    }
    // values beyond int64 would wrap; reject them by name (an empty array has no maximum)
    if kind == "u" && shape[0] > 0 && arr.call_method0("max")?.ge(i64::MAX as u64)? {
        return Err(input_error(format!("{what}: index beyond int64")));
    }
    let kw = PyDict::new(py);
    kw.set_item("dtype", np.getattr("int64")?)?;
    let arr = np.call_method("ascontiguousarray", (arr,), Some(&kw))?;
    let arr = arr.cast::<PyArray2<i64>>()?;
    let ro = arr.readonly();
    let flat = ro
        .as_slice()
        .map_err(|e| input_error(format!("{what}: {e}")))?;
    Ok(flat.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect())
}

pub(crate) fn rotation_arg(obj: &Bound<'_, PyAny>) -> PyResult<Matrix3<f64>> {
    let r = fixed_rows::<3, 3>(obj, "rotation")?;
    Ok(Matrix3::from_fn(|i, j| r[i][j]))
}

/// A triangle mesh: vertices (V, 3) and triangles (F, 3), in the object frame.
///
/// Degenerate and duplicate triangles are dropped and counted. Coordinates are the
/// caller's units; a closed mesh with outward (counter-clockwise seen from outside)
/// triangles has positive :attr:`volume`. Anything with ``vertices`` and ``faces``
/// (e.g. a ``trimesh.Trimesh``) converts with ``Mesh(m.vertices, m.faces)``.
///
/// Parameters
/// ----------
/// vertices : array_like, shape (V, 3)
///     Vertex positions, finite.
/// faces : array_like of int, shape (F, 3)
///     Triangles as vertex indices (any integer dtype).
///
/// Raises
/// ------
/// MeshError
///     No triangles left, or an index out of range.
/// InvalidInputError
///     Arrays of the wrong shape or dtype, or a NaN or infinite coordinate.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
/// >>> faces = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
/// >>> mesh = gr.Mesh(vertices, faces)
/// >>> mesh.is_closed, round(mesh.volume, 4)
/// (True, 0.1667)
#[pyclass(frozen, name = "Mesh", module = "graspar_rs")]
pub struct PyMesh {
    pub(crate) inner: Mesh,
}

#[pymethods]
impl PyMesh {
    #[new]
    fn new(
        py: Python<'_>,
        vertices: &Bound<'_, PyAny>,
        faces: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let v = rows::<3>(vertices, "vertices")?;
        let f = int_rows3(faces, "faces")?;
        let inner = detach(py, || Mesh::from_signed(v, &f))?;
        Ok(Self { inner })
    }

    /// Reads a mesh from an STL (binary or ASCII), OBJ, PLY (ASCII or binary) or OFF file.
    ///
    /// The format is chosen by the extension, in any case; polygons of OBJ, PLY and OFF
    /// files are triangulated as fans.
    ///
    /// Parameters
    /// ----------
    /// path : str or os.PathLike
    ///     The file.
    ///
    /// Returns
    /// -------
    /// Mesh
    ///     The mesh, in the file's units.
    ///
    /// Raises
    /// ------
    /// FileReadError
    ///     A missing or unreadable file, an unknown extension, or contents that do not
    ///     parse.
    /// MeshError
    ///     The file's triangles do not make a mesh.
    ///
    /// Examples
    /// --------
    /// >>> import os, tempfile, graspar_rs as gr
    /// >>> path = os.path.join(tempfile.mkdtemp(), "tetra.off")
    /// >>> with open(path, "w") as f:
    /// ...     _ = f.write("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
    /// ...                 "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
    /// >>> gr.Mesh.load(path).faces.shape
    /// (4, 3)
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let inner = detach(py, || Mesh::load(&path))?;
        Ok(Self { inner })
    }

    /// Vertex positions, shape (V, 3), object frame.
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let v = self.inner.vertices();
        matrix(py, v.len(), 3, v.iter().flatten().copied().collect())
    }

    /// Triangles kept, shape (F, 3), int64 vertex indices.
    #[getter]
    fn faces<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<i64>> {
        let f = self.inner.faces();
        let flat: Vec<i64> = f.iter().flatten().map(|&i| i as i64).collect();
        shaped(f.len(), 3, flat).into_pyarray(py)
    }

    /// Triangles given to the constructor.
    #[getter]
    fn input_faces(&self) -> usize {
        self.inner.report().input_faces
    }

    /// Triangles dropped as degenerate (repeated corner or collinear corners).
    #[getter]
    fn degenerate_faces(&self) -> usize {
        self.inner.report().degenerate_faces
    }

    /// Triangles dropped as duplicates of earlier ones.
    #[getter]
    fn duplicate_faces(&self) -> usize {
        self.inner.report().duplicate_faces
    }

    /// Vertices at the position of an earlier vertex (merged for adjacency).
    #[getter]
    fn merged_vertices(&self) -> usize {
        self.inner.report().merged_vertices
    }

    /// Edges with a single triangle.
    #[getter]
    fn boundary_edges(&self) -> usize {
        self.inner.report().boundary_edges
    }

    /// Edges with more than two triangles.
    #[getter]
    fn non_manifold_edges(&self) -> usize {
        self.inner.report().non_manifold_edges
    }

    /// Whether every edge has exactly two triangles.
    #[getter]
    fn is_closed(&self) -> bool {
        self.inner.report().is_closed_manifold()
    }

    /// Half the bounding-box diagonal, in the mesh's units.
    #[getter]
    fn size(&self) -> f64 {
        self.inner.size()
    }

    /// Signed enclosed volume (positive for outward triangles of a closed mesh), units cubed.
    #[getter]
    fn volume(&self) -> f64 {
        self.inner.signed_volume()
    }

    /// Distance from each point to the surface.
    ///
    /// Parameters
    /// ----------
    /// points : array_like, shape (N, 3)
    ///     Points in the object frame.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (N,)
    ///     Unsigned distances, in the mesh's units.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     A wrong shape, or a NaN or infinite coordinate.
    ///
    /// Examples
    /// --------
    /// >>> import graspar_rs as gr
    /// >>> sphere = gr.shapes.icosphere(1.0, frequency=8)
    /// >>> round(float(sphere.distance([[3.0, 0.0, 0.0]])[0]), 3)
    /// 2.0
    fn distance<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let p = rows::<3>(points, "points")?;
        if let Some(i) = p.iter().position(|q| !q.iter().all(|c| c.is_finite())) {
            return Err(to_pyerr(crate::Error::NonFinite {
                what: "points".into(),
                index: i,
            }));
        }
        let m = &self.inner;
        let d = detach(py, || Ok(p.iter().map(|q| m.distance(*q)).collect()))?;
        Ok(floats(py, d))
    }

    /// This Mesh as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds the vertices, the kept triangles and how many triangles construction was
    /// given and dropped (the rest of the report follows from them).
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
    /// >>> mesh = gr.shapes.ellipsoid(3.0, 2.0, 1.5)
    /// >>> sorted(mesh.to_dict())
    /// ['degenerate_faces', 'duplicate_faces', 'faces', 'input_faces', 'type', 'version', 'vertices']
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.inner;
        let r = m.report();
        let faces: Vec<[u32; 3]> = m.faces().to_vec();
        Ok(Out::new(py, "Mesh")?
            .rows("vertices", m.vertices())?
            .set("faces", faces)?
            .set("input_faces", r.input_faces)?
            .set("degenerate_faces", r.degenerate_faces)?
            .set("duplicate_faces", r.duplicate_faces)?
            .done())
    }

    /// A Mesh from what :meth:`to_dict` returned (or its JSON read back).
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
    /// Mesh
    ///     The restored object.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     Not a dict of this type and a known version, a missing key or a value of the wrong
    ///     kind (the message names the key).
    /// MeshError
    ///     An unusable mesh, triangles that are not all kept, or counts that do not add up.
    ///
    /// Examples
    /// --------
    /// >>> import json
    /// >>> import graspar_rs as gr
    /// >>> mesh = gr.shapes.ellipsoid(3.0, 2.0, 1.5)
    /// >>> gr.Mesh.from_dict(json.loads(json.dumps(mesh.to_dict(), allow_nan=False))) == mesh
    /// True
    #[staticmethod]
    fn from_dict(py: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let d = In::new(state, "Mesh")?;
        let vertices = d.rows::<3>("vertices")?;
        let faces: Vec<[u32; 3]> = int_rows3(&d.get("faces")?, "Mesh.from_dict: \"faces\"")?
            .into_iter()
            .map(|f| {
                let mut t = [0u32; 3];
                for (k, &i) in f.iter().enumerate() {
                    t[k] = u32::try_from(i).map_err(|_| {
                        d.err("faces", &format!("holds {i}, which is not a vertex index"))
                    })?;
                }
                Ok(t)
            })
            .collect::<PyResult<_>>()?;
        let (input, degenerate, duplicate) = (
            d.int("input_faces")?,
            d.int("degenerate_faces")?,
            d.int("duplicate_faces")?,
        );
        let inner = py
            .detach(|| Mesh::from_parts(vertices, faces, input, degenerate, duplicate))
            .map_err(|e| d.core_err(e))?;
        Ok(Self { inner })
    }

    #[pyo3(name = "__reduce__")]
    fn reduce<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        state::reduce::<Self>(py, self.to_dict(py)?)
    }

    /// Consistent with ``==``.
    fn __hash__(&self) -> u64 {
        let m = &self.inner;
        state::hash_of(&[
            m.vertices().len() as u64,
            m.faces().len() as u64,
            state::bits(m.size()),
        ])
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Self>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }

    fn __repr__(&self) -> String {
        let r = self.inner.report();
        format!(
            "Mesh(vertices={}, faces={}, closed={}, dropped={})",
            self.inner.vertices().len(),
            self.inner.faces().len(),
            if r.is_closed_manifold() {
                "True"
            } else {
                "False"
            },
            r.degenerate_faces + r.duplicate_faces
        )
    }
}

/// The silhouette of a mesh seen along Z_g, with the rim depth behind it.
///
/// The counter-clockwise outer boundary of the union of the projected triangles, in the
/// gripper plane (x, y), the caller's units. Made by :func:`silhouette`.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
/// >>> view.pieces, view.outline.shape[1], round(view.area, 1)
/// (1, 2, 18.8)
#[pyclass(frozen, name = "Silhouette", module = "graspar_rs")]
pub struct PySilhouette {
    pub(crate) inner: Silhouette,
}

#[pymethods]
impl PySilhouette {
    /// Outline, shape (K, 2), gripper plane, counter-clockwise, no repeated closing point.
    #[getter]
    fn outline<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        vec2_array(py, self.inner.outline())
    }

    /// Area enclosed by the outline, units squared.
    #[getter]
    fn area(&self) -> f64 {
        self.inner.area()
    }

    /// Number of separate pieces of the projection (the outline is the largest).
    #[getter]
    fn pieces(&self) -> usize {
        self.inner.pieces()
    }

    /// Rotation from the object frame to the gripper frame, shape (3, 3).
    #[getter]
    fn rotation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let r = self.inner.rotation();
        matrix(py, 3, 3, (0..9).map(|k| r[(k / 3, k % 3)]).collect())
    }

    /// Mesh edges that could lie on the outline in this view.
    #[getter]
    fn candidate_edges(&self) -> usize {
        self.inner.candidate_edges()
    }

    /// Rim depth z at the outline point nearest to each point.
    ///
    /// z is along Z_g (away from the camera, toward the object); where several object
    /// points share the viewing line, the one nearest the camera (smallest z).
    ///
    /// Parameters
    /// ----------
    /// points : array_like, shape (N, 2) or (2,)
    ///     Points in the gripper plane.
    ///
    /// Returns
    /// -------
    /// float or numpy.ndarray
    ///     A float for one point (2,), shape (N,) for (N, 2) points; the caller's units.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     A wrong shape, or a NaN or infinite coordinate.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
    /// >>> round(abs(view.depth_at([3.0, 0.0])), 6)
    /// 0.0
    fn depth_at<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (pts, single) = points_arg(points)?;
        let s = &self.inner;
        let z = detach(py, || s.depth_at(&pts))?;
        if single {
            Ok(z[0].into_pyobject(py)?.into_any())
        } else {
            Ok(floats(py, z).into_any())
        }
    }

    /// The 3D rim points at the outline points nearest to each point.
    ///
    /// Parameters
    /// ----------
    /// points : array_like, shape (N, 2)
    ///     Points in the gripper plane.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (N, 3)
    ///     Rim points (x, y, z) in the gripper frame.
    ///
    /// Raises
    /// ------
    /// InvalidInputError
    ///     A wrong shape, or a NaN or infinite coordinate.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
    /// >>> np.round(view.rim_points([[3.0, 0.0]]), 3).tolist()
    /// [[3.0, 0.0, 0.0]]
    fn rim_points<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (pts, _) = points_arg(points)?;
        let s = &self.inner;
        let r = detach(py, || s.rim_points(&pts))?;
        let flat: Vec<f64> = r
            .iter()
            .flat_map(|p| [p.point.x, p.point.y, p.point.z])
            .collect();
        Ok(matrix(py, r.len(), 3, flat))
    }

    /// The :class:`Contour` fitted to the outline.
    ///
    /// Parameters
    /// ----------
    /// smoothing : float, optional
    ///     Target RMS distance of the outline to the spline, in the caller's units;
    ///     ``None`` is a plain least-squares fit.
    /// control_points : int, optional
    ///     Number of control points; ``None`` picks one.
    ///
    /// Returns
    /// -------
    /// Contour
    ///     The contour, gripper-plane coordinates.
    ///
    /// Raises
    /// ------
    /// ContourError
    ///     The outline cannot be fitted.
    /// InvalidInputError
    ///     A bad parameter.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np, graspar_rs as gr
    /// >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
    /// >>> round(view.contour().area, 1)
    /// 18.8
    #[pyo3(signature = (smoothing=None, *, control_points=None))]
    fn contour(
        &self,
        py: Python<'_>,
        smoothing: Option<f64>,
        control_points: Option<i64>,
    ) -> PyResult<PyContour> {
        let control_points = control_points
            .map(|m| count(m, "control_points"))
            .transpose()?;
        let opts = FitOptions {
            smoothing,
            control_points,
            ..Default::default()
        };
        let s = &self.inner;
        let inner = detach(py, || s.contour(&opts))?;
        Ok(PyContour { inner })
    }

    /// This Silhouette as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds the outline, the mesh edges under each outline segment (``offsets``,
    /// ``sources``, ``rim``: what the rim depths and contacts are computed from), ``pieces``,
    /// ``area``, ``rotation`` and ``candidate_edges``.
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
    /// >>> sorted(view.to_dict())
    /// ['area', 'candidate_edges', 'offsets', 'outline', 'pieces', 'rim', 'rotation', 'sources', 'type', 'version']
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = &self.inner;
        let rim: Vec<[f64; 6]> = s
            .rim
            .iter()
            .map(|[a, b]| [a.x, a.y, a.z, b.x, b.y, b.z])
            .collect();
        let r = s.rotation();
        let rotation: Vec<[f64; 3]> = (0..3).map(|i| [r[(i, 0)], r[(i, 1)], r[(i, 2)]]).collect();
        Ok(Out::new(py, "Silhouette")?
            .points2("outline", s.outline())?
            .set("offsets", s.offsets.clone())?
            .set("sources", s.sources.clone())?
            .rows("rim", &rim)?
            .set("pieces", s.pieces())?
            .float("area", s.area())?
            .rows("rotation", &rotation)?
            .set("candidate_edges", s.candidate_edges())?
            .done())
    }

    /// A Silhouette from what :meth:`to_dict` returned (or its JSON read back).
    ///
    /// Validated as consistent offsets, sources and rim edges; the result equals the saved object.
    ///
    /// Parameters
    /// ----------
    /// state : dict
    ///     A dict of :meth:`to_dict`'s layout.
    ///
    /// Returns
    /// -------
    /// Silhouette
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
    /// >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
    /// >>> gr.Silhouette.from_dict(json.loads(json.dumps(view.to_dict(), allow_nan=False))) == view
    /// True
    #[staticmethod]
    fn from_dict(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let d = In::new(state, "Silhouette")?;
        let outline = d.rows::<2>("outline")?;
        let rim = d.rows::<6>("rim")?;
        let r = d.rows_n::<3, 3>("rotation")?;
        let inner = Silhouette {
            outline: outline
                .iter()
                .map(|p| crate::geometry::Vec2::new(p[0], p[1]))
                .collect(),
            offsets: d.ints("offsets")?,
            sources: d.ints("sources")?,
            rim: rim
                .iter()
                .map(|e| [Vec3::new(e[0], e[1], e[2]), Vec3::new(e[3], e[4], e[5])])
                .collect(),
            pieces: d.int("pieces")?,
            area: d.float("area")?,
            rotation: Matrix3::from_fn(|i, j| r[i][j]),
            candidates: d.int("candidate_edges")?,
        }
        .validated()
        .map_err(|e| d.core_err(e))?;
        Ok(Self { inner })
    }

    #[pyo3(name = "__reduce__")]
    fn reduce<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        state::reduce::<Self>(py, self.to_dict(py)?)
    }

    /// Consistent with ``==``.
    fn __hash__(&self) -> u64 {
        state::hash_of(&[
            self.inner.outline().len() as u64,
            state::bits(self.inner.area()),
        ])
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Self>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }

    fn __repr__(&self) -> String {
        format!(
            "Silhouette(vertices={}, area={:.6}, pieces={})",
            self.inner.outline().len(),
            self.inner.area(),
            self.inner.pieces()
        )
    }
}

/// (N, 2) points, or a single (2,) point.
fn points_arg(obj: &Bound<'_, PyAny>) -> PyResult<(Vec<[f64; 2]>, bool)> {
    let arr = as_array(obj, "points")?;
    let nd: usize = arr.getattr("ndim")?.extract()?;
    if nd == 1 {
        let r = rows::<2>(&arr.call_method1("reshape", (1, -1))?, "points")?;
        return Ok((r, true));
    }
    Ok((rows::<2>(&arr, "points")?, false))
}

/// A `Mesh`, or a mesh built from any object with `vertices` (V, 3) and `faces` (F, 3)
/// attributes (a `trimesh.Trimesh`, an Open3D mesh's arrays wrapped alike).
pub(crate) enum MeshArg<'py> {
    Ours(PyRef<'py, PyMesh>),
    Built(Box<Mesh>),
}

impl MeshArg<'_> {
    pub(crate) fn mesh(&self) -> &Mesh {
        match self {
            Self::Ours(m) => &m.inner,
            Self::Built(m) => m,
        }
    }
}

pub(crate) fn mesh_arg<'py>(py: Python<'py>, obj: &Bound<'py, PyAny>) -> PyResult<MeshArg<'py>> {
    if let Ok(m) = obj.cast::<PyMesh>() {
        return Ok(MeshArg::Ours(m.borrow()));
    }
    Ok(MeshArg::Built(Box::new(mesh_like(py, obj)?)))
}

/// A mesh built from the ``vertices`` and ``faces`` of an object that is not a [`PyMesh`].
fn mesh_like(py: Python<'_>, obj: &Bound<'_, PyAny>) -> PyResult<Mesh> {
    let (Ok(v), Ok(f)) = (obj.getattr("vertices"), obj.getattr("faces")) else {
        return Err(PyTypeError::new_err(format!(
            "mesh: expected a graspar_rs.Mesh or an object with vertices (V, 3) and faces (F, 3) \
             (e.g. a trimesh.Trimesh), got {}",
            obj.get_type().name()?
        )));
    };
    let v = rows::<3>(&v, "mesh.vertices")?;
    let f = int_rows3(&f, "mesh.faces")?;
    detach(py, || Mesh::from_signed(v, &f))
}

/// The mesh ``obj`` as a :class:`graspar_rs.Mesh`.
///
/// Parameters
/// ----------
/// obj : Mesh or mesh-like
///     A :class:`graspar_rs.Mesh` (returned as it is), or any object with ``vertices``
///     (V, 3) and ``faces`` (F, 3) attributes, such as a ``trimesh.Trimesh``; coordinates in
///     the caller's units.
///
/// Returns
/// -------
/// Mesh
///     The same triangles, validated (degenerate and duplicate triangles dropped and
///     counted as by ``Mesh(vertices, faces)``).
///
/// Raises
/// ------
/// TypeError
///     ``obj`` has no ``vertices`` or ``faces``.
/// InvalidInputError
///     They are not real arrays of shapes (V, 3) and (F, 3) (the message names
///     ``mesh.vertices`` or ``mesh.faces``).
/// MeshError
///     They are not a valid mesh.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> class Tetra:  # any object with vertices and faces, e.g. a trimesh.Trimesh
/// ...     vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
/// ...     faces = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
/// >>> m = gr.as_mesh(Tetra())
/// >>> m.is_closed, round(m.volume, 6)
/// (True, 0.166667)
#[pyfunction]
#[pyo3(name = "as_mesh")]
pub fn as_mesh_py<'py>(py: Python<'py>, obj: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyMesh>> {
    if let Ok(m) = obj.cast::<PyMesh>() {
        return Ok(m.clone());
    }
    Bound::new(
        py,
        PyMesh {
            inner: mesh_like(py, obj)?,
        },
    )
}

/// The exact orthographic silhouette of ``mesh`` seen along Z_g.
///
/// Parameters
/// ----------
/// mesh : Mesh or mesh-like
///     The object, in its own frame: a :class:`Mesh`, or any object with ``vertices``
///     (V, 3) and ``faces`` (F, 3), such as a ``trimesh.Trimesh`` (then converted on every
///     call: convert it once with :func:`as_mesh` for many views).
/// rotation : array_like, shape (3, 3)
///     Rotation R that takes object to gripper coordinates (a gripper-frame point is
///     R · p); the view looks along +Z_g.
///
/// Returns
/// -------
/// Silhouette
///     The outline in the gripper plane and the rim depth behind it.
///
/// Raises
/// ------
/// TypeError
///     ``mesh`` is neither a :class:`Mesh` nor has ``vertices`` and ``faces``.
/// InvalidInputError
///     ``rotation`` is not a rotation matrix (orthonormal, determinant +1) or not finite.
/// MeshError
///     No triangle covers any area in this view, or the mesh-like object's arrays are not
///     a valid mesh.
/// ComputationError
///     The outer-boundary walk failed.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), np.eye(3))
/// >>> round(view.area, 1)
/// 18.8
#[pyfunction]
#[pyo3(name = "silhouette")]
pub fn silhouette_py(
    py: Python<'_>,
    mesh: &Bound<'_, PyAny>,
    rotation: &Bound<'_, PyAny>,
) -> PyResult<PySilhouette> {
    let r = rotation_arg(rotation)?;
    let arg = mesh_arg(py, mesh)?;
    let m = arg.mesh();
    let inner = detach(py, || silhouette(m, &r))?;
    Ok(PySilhouette { inner })
}

/// Checks that a matrix is a rotation: finite, orthonormal and of determinant +1.
///
/// The check every function that takes a view's rotation makes (to 1e-6 on the entries of
/// RᵀR − I and on the determinant).
///
/// Parameters
/// ----------
/// rotation : array_like, shape (3, 3)
///     Candidate rotation.
///
/// Returns
/// -------
/// numpy.ndarray, shape (3, 3)
///     A float64 copy of ``rotation``.
///
/// Raises
/// ------
/// InvalidInputError
///     Not a finite (3, 3) array, not orthonormal, or a reflection (determinant −1).
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> gr.check_rotation(np.eye(3)).dtype
/// dtype('float64')
/// >>> gr.check_rotation(np.diag([1.0, 1.0, -1.0]))
/// Traceback (most recent call last):
/// ...
/// graspar_rs.InvalidInputError: invalid parameter rotation: must have determinant +1 (a rotation, not a reflection), got -1.000000
#[pyfunction]
#[pyo3(name = "check_rotation")]
pub fn check_rotation_py<'py>(
    py: Python<'py>,
    rotation: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let r = rotation_arg(rotation)?;
    crate::mesh::check_rotation(&r)?;
    Ok(matrix(
        py,
        3,
        3,
        (0..9).map(|k| r[(k / 3, k % 3)]).collect(),
    ))
}

/// Registers the mesh classes and functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyMesh>()?;
    m.add_class::<PySilhouette>()?;
    m.add_function(wrap_pyfunction!(silhouette_py, m)?)?;
    m.add_function(wrap_pyfunction!(as_mesh_py, m)?)?;
    m.add_function(wrap_pyfunction!(check_rotation_py, m)?)?;
    m.add_function(wrap_pyfunction!(shapes::shape_icosphere, m)?)?;
    m.add_function(wrap_pyfunction!(shapes::shape_ellipsoid, m)?)?;
    m.add_function(wrap_pyfunction!(shapes::shape_noisy_sphere, m)?)?;
    m.add_function(wrap_pyfunction!(shapes::shape_lumpy_sphere, m)?)?;
    m.add_function(wrap_pyfunction!(shapes::shape_rock, m)?)?;
    m.add_function(wrap_pyfunction!(shapes::shape_mineral_cone, m)?)?;
    m.add_function(wrap_pyfunction!(shapes::shape_cuboid, m)?)?;
    Ok(())
}
