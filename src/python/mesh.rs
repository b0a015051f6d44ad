//! `Mesh`, `Silhouette`, `silhouette`, `contacts_3d` and the procedural shapes for Python.

use super::contour::PyContour;
use super::convert::{as_array, detach, fixed_rows, floats, matrix, rows, shaped, vec2_array};
use super::errors::{input_error, to_pyerr};
use super::grasp2d::PyGrasp2D;
use super::grasp3d::PyContacts3D;
use super::state::{self, In, Out};
use crate::geometry::Vec3;
use crate::mesh::{shapes, silhouette, Mesh, Silhouette};
use crate::pipeline::contacts_3d;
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

fn count(v: i64, name: &str) -> PyResult<usize> {
    usize::try_from(v).map_err(|_| input_error(format!("{name}: must be >= 0, got {v}")))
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
    let (Ok(v), Ok(f)) = (obj.getattr("vertices"), obj.getattr("faces")) else {
        return Err(PyTypeError::new_err(format!(
            "mesh: expected a graspar_rs.Mesh or an object with vertices (V, 3) and faces (F, 3) \
             (e.g. a trimesh.Trimesh), got {}",
            obj.get_type().name()?
        )));
    };
    let v = rows::<3>(&v, "mesh.vertices")?;
    let f = int_rows3(&f, "mesh.faces")?;
    Ok(MeshArg::Built(Box::new(detach(py, || {
        Mesh::from_signed(v, &f)
    })?)))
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
    let (z, _) = super::convert::scalar_or_vector(depths, "depths")?;
    let z: [f64; 3] = z.as_slice().try_into().map_err(|_| {
        input_error(format!(
            "depths: expected the 3 rim depths of the contacts F1, F2, F3, got {}",
            z.len()
        ))
    })?;
    let inner = crate::pipeline::contacts_at_depths(&grasp.inner, z)?;
    Ok(PyContacts3D { inner })
}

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

/// Registers the mesh classes and functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyMesh>()?;
    m.add_class::<PySilhouette>()?;
    m.add_function(wrap_pyfunction!(silhouette_py, m)?)?;
    m.add_function(wrap_pyfunction!(check_rotation_py, m)?)?;
    m.add_function(wrap_pyfunction!(contacts_3d_py, m)?)?;
    m.add_function(wrap_pyfunction!(contacts_at_depths_py, m)?)?;
    m.add_function(wrap_pyfunction!(shape_icosphere, m)?)?;
    m.add_function(wrap_pyfunction!(shape_ellipsoid, m)?)?;
    m.add_function(wrap_pyfunction!(shape_noisy_sphere, m)?)?;
    m.add_function(wrap_pyfunction!(shape_lumpy_sphere, m)?)?;
    m.add_function(wrap_pyfunction!(shape_rock, m)?)?;
    m.add_function(wrap_pyfunction!(shape_mineral_cone, m)?)?;
    m.add_function(wrap_pyfunction!(shape_cuboid, m)?)?;
    Ok(())
}
