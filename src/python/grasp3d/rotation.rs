//! Grasp and contact matrices, the rotation programme and the slope of δ for Python.

use super::PyContacts3D;
use crate::geometry::Vec3;
use crate::grasp3d::matrices::{
    contact_matrix, contact_rows, direction_rows, equality_rows, grasp_matrix, normal_matrix,
};
use crate::grasp3d::rotation::solver_status_named;
use crate::grasp3d::{
    delta_gradient, Closing, RotationOptions, RotationSolver, RotationStatus, RotationStep,
    SolverSettings, TwistOrigin,
};
use crate::python::convert::{check_finite, detach, floats, matrix, rows, scalar_or_vector};
use crate::python::errors::input_error;
use crate::python::state::{self, In, Out};
use nalgebra::{Dim, Matrix, RawStorage};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::cell::RefCell;

/// Row-major numpy copy of a nalgebra matrix.
fn to_numpy<'py, R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
    py: Python<'py>,
    m: &Matrix<f64, R, C, S>,
) -> Bound<'py, PyArray2<f64>> {
    let (r, c) = m.shape();
    let mut flat = Vec::with_capacity(r * c);
    for i in 0..r {
        for j in 0..c {
            flat.push(m[(i, j)]);
        }
    }
    matrix(py, r, c, flat)
}

fn vec3s(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<Vec3>> {
    Ok(rows::<3>(obj, what)?
        .into_iter()
        .map(|r| Vec3::new(r[0], r[1], r[2]))
        .collect())
}

fn origin_point(origin: Option<&Bound<'_, PyAny>>) -> PyResult<Vec3> {
    match origin {
        None => Ok(Vec3::zeros()),
        Some(o) => {
            let (r, scalar) = scalar_or_vector(o, "origin")?;
            if scalar || r.len() != 3 {
                return Err(input_error(format!(
                    "origin: expected a (3,) array, got {} values",
                    r.len()
                )));
            }
            check_finite(&r, "origin")?;
            Ok(Vec3::new(r[0], r[1], r[2]))
        }
    }
}

/// The grasp matrix G = [I … I; C(p_1) … C(p_k)], C(p) the cross-product matrix of p.
///
/// Parameters
/// ----------
/// points : array_like, shape (k, 3)
///     Contact points p_i, gripper frame.
///
/// Returns
/// -------
/// numpy.ndarray, shape (6, 3k)
///     G, so that Gᵀ u stacks the contact velocities v + ω × p_i of the twist u = (v, ω).
///
/// Raises
/// ------
/// InvalidInputError
///     No points, a wrong shape, or NaN or infinity.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> gr.grasp_matrix(np.eye(3)).shape
/// (6, 9)
#[pyfunction]
#[pyo3(name = "grasp_matrix")]
pub fn grasp_matrix_py<'py>(
    py: Python<'py>,
    points: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let p = vec3s(points, "points")?;
    let g = grasp_matrix(&p)?;
    Ok(to_numpy(py, &g))
}

/// The block-diagonal normal matrix N = diag(n_1, …, n_k).
///
/// Parameters
/// ----------
/// normals : array_like, shape (k, 3)
///     Contact normals n_i, gripper frame.
///
/// Returns
/// -------
/// numpy.ndarray, shape (3k, k)
///     N, column i holding n_i in rows 3i … 3i + 2.
///
/// Raises
/// ------
/// InvalidInputError
///     No normals, a wrong shape, or NaN or infinity.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> gr.normal_matrix(np.eye(3))[:, 1].tolist()
/// [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]
#[pyfunction]
#[pyo3(name = "normal_matrix")]
pub fn normal_matrix_py<'py>(
    py: Python<'py>,
    normals: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let n = vec3s(normals, "normals")?;
    let m = normal_matrix(&n)?;
    Ok(to_numpy(py, &m))
}

/// The contact matrix Z = Nᵀ Gᵀ: row i is [n_i, p_i × n_i].
///
/// Parameters
/// ----------
/// points : array_like, shape (k, 3)
///     Contact points p_i, gripper frame.
/// normals : array_like, shape (k, 3)
///     Inward contact normals n_i, gripper frame.
///
/// Returns
/// -------
/// numpy.ndarray, shape (k, 6)
///     Z, so that Z u is the speed of each contact along its normal for the twist u
///     (about the frame origin).
///
/// Raises
/// ------
/// InvalidInputError
///     Lengths that differ or are zero, a wrong shape, or NaN or infinity.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> gr.contact_matrix([[0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0]]).tolist()
/// [[1.0, 0.0, 0.0, 0.0, 0.0, -1.0]]
#[pyfunction]
#[pyo3(name = "contact_matrix")]
pub fn contact_matrix_py<'py>(
    py: Python<'py>,
    points: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let p = vec3s(points, "points")?;
    let n = vec3s(normals, "normals")?;
    let z = contact_matrix(&p, &n)?;
    Ok(to_numpy(py, &z))
}

/// The contact matrix Z of three contacts for a twist about ``origin``.
///
/// Parameters
/// ----------
/// contacts : Contacts3D
///     The three contacts.
/// origin : array_like, shape (3,), optional
///     Point about which the twist is expressed, gripper frame; default the frame origin.
///
/// Returns
/// -------
/// numpy.ndarray, shape (3, 6)
///     Row i is [n_i, (p_i − origin) × n_i].
///
/// Raises
/// ------
/// InvalidInputError
///     ``origin`` of the wrong shape or not finite.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> points = [[1.0, 0.0, 0.0], [-0.5, 0.866, 0.0], [-0.5, -0.866, 0.0]]
/// >>> normals = [[-1.0, 0.0, 0.0], [0.5, -0.866, 0.0], [0.5, 0.866, 0.0]]
/// >>> gr.contact_rows(gr.Contacts3D(points, normals, normals)).shape
/// (3, 6)
#[pyfunction]
#[pyo3(name = "contact_rows", signature = (contacts, origin=None))]
pub fn contact_rows_py<'py>(
    py: Python<'py>,
    contacts: &PyContacts3D,
    origin: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let o = origin_point(origin)?;
    Ok(to_numpy(py, &contact_rows(&contacts.inner, &o)))
}

/// The direction rows Ẑ of three contacts for a twist about ``origin``.
///
/// Parameters
/// ----------
/// contacts : Contacts3D
///     The three contacts.
/// origin : array_like, shape (3,), optional
///     Point about which the twist is expressed, gripper frame; default the frame origin.
///
/// Returns
/// -------
/// numpy.ndarray, shape (3, 6)
///     Row i is [dir_i, (p_i − origin) × dir_i]: Ẑ u is each finger's closing speed.
///
/// Raises
/// ------
/// InvalidInputError
///     ``origin`` of the wrong shape or not finite.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> from graspar_rs.viewpoint import rotation_about
/// >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
/// >>> contacts = gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view)
/// >>> step = gr.rotation_step(contacts)
/// >>> np.round(gr.direction_rows(contacts, step.origin) @ step.twist, 3).tolist()
/// [0.126, 0.126, 0.126]
#[pyfunction]
#[pyo3(name = "direction_rows", signature = (contacts, origin=None))]
pub fn direction_rows_py<'py>(
    py: Python<'py>,
    contacts: &PyContacts3D,
    origin: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let o = origin_point(origin)?;
    Ok(to_numpy(py, &direction_rows(&contacts.inner, &o)))
}

/// The equality rows Q = [ẑ_1 − ẑ_2; ẑ_2 − ẑ_3] of three contacts for a twist about ``origin``.
///
/// Parameters
/// ----------
/// contacts : Contacts3D
///     The three contacts.
/// origin : array_like, shape (3,), optional
///     Point about which the twist is expressed, gripper frame; default the frame origin.
///
/// Returns
/// -------
/// numpy.ndarray, shape (2, 6)
///     Q; Q u = 0 when the three fingers close at equal speed.
///
/// Raises
/// ------
/// InvalidInputError
///     ``origin`` of the wrong shape or not finite.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> points = [[1.0, 0.0, 0.0], [-0.5, 0.866, 0.0], [-0.5, -0.866, 0.0]]
/// >>> normals = [[-1.0, 0.0, 0.0], [0.5, -0.866, 0.0], [0.5, 0.866, 0.0]]
/// >>> gr.equality_rows(gr.Contacts3D(points, normals, normals)).shape
/// (2, 6)
#[pyfunction]
#[pyo3(name = "equality_rows", signature = (contacts, origin=None))]
pub fn equality_rows_py<'py>(
    py: Python<'py>,
    contacts: &PyContacts3D,
    origin: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let o = origin_point(origin)?;
    Ok(to_numpy(py, &equality_rows(&contacts.inner, &o)))
}

/// Settings of the rotation programme.
///
/// clarabel's iteration cap, time limit, tolerances, equilibration and iterative
/// refinement, and the rate below which a step is stationary. Pass to
/// :func:`rotation_step`.
///
/// Parameters
/// ----------
/// max_iter : int, default 200
///     Interior-point iteration cap.
/// time_limit : float, default inf
///     Time limit in seconds (``inf`` for none).
/// tol_feas : float, default 1e-8
///     Feasibility tolerance.
/// tol_gap_abs : float, default 1e-8
///     Absolute duality-gap tolerance.
/// tol_gap_rel : float, default 1e-8
///     Relative duality-gap tolerance.
/// tol_infeas_abs : float, default 1e-8
///     Absolute infeasibility tolerance.
/// tol_infeas_rel : float, default 1e-8
///     Relative infeasibility tolerance.
/// equilibrate : bool, default False
///     Ruiz equilibration of the problem data.
/// iterative_refinement : bool, default False
///     Iterative refinement of the KKT solves.
/// stationary_rate : float, default 1e-7
///     Rates s* at or below this are ``'stationary'``, in the contacts' units per unit twist.
///
/// Raises
/// ------
/// InvalidInputError
///     A tolerance outside (0, 1), ``max_iter`` below 1, or a time limit or stationary rate
///     that is not positive.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> settings = gr.RotationSettings(max_iter=50, stationary_rate=1e-6)
/// >>> settings.max_iter, settings.time_limit
/// (50, inf)
#[pyclass(frozen, name = "RotationSettings", module = "graspar_rs")]
pub struct PyRotationSettings {
    solver: SolverSettings,
    stationary_rate: f64,
}

#[pymethods]
impl PyRotationSettings {
    #[new]
    #[pyo3(signature = (*, max_iter=200, time_limit=f64::INFINITY, tol_feas=1e-8, tol_gap_abs=1e-8, tol_gap_rel=1e-8, tol_infeas_abs=1e-8, tol_infeas_rel=1e-8, equilibrate=false, iterative_refinement=false, stationary_rate=1e-7))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        max_iter: i64,
        time_limit: f64,
        tol_feas: f64,
        tol_gap_abs: f64,
        tol_gap_rel: f64,
        tol_infeas_abs: f64,
        tol_infeas_rel: f64,
        equilibrate: bool,
        iterative_refinement: bool,
        stationary_rate: f64,
    ) -> PyResult<Self> {
        let max_iter = u32::try_from(max_iter)
            .ok()
            .filter(|&m| m >= 1)
            .ok_or_else(|| {
                input_error(format!(
                    "invalid parameter max_iter: must be between 1 and {}, got {max_iter}",
                    u32::MAX
                ))
            })?;
        let solver = SolverSettings {
            max_iter,
            time_limit,
            tol_feas,
            tol_gap_abs,
            tol_gap_rel,
            tol_infeas_abs,
            tol_infeas_rel,
            equilibrate,
            iterative_refinement,
        };
        let options = RotationOptions {
            stationary_rate,
            settings: solver,
            ..Default::default()
        };
        options.validate()?;
        Ok(Self {
            solver,
            stationary_rate,
        })
    }

    /// Iteration cap.
    #[getter]
    fn max_iter(&self) -> u32 {
        self.solver.max_iter
    }
    /// Time limit in seconds (inf for none).
    #[getter]
    fn time_limit(&self) -> f64 {
        self.solver.time_limit
    }
    /// Feasibility tolerance.
    #[getter]
    fn tol_feas(&self) -> f64 {
        self.solver.tol_feas
    }
    /// Absolute duality-gap tolerance.
    #[getter]
    fn tol_gap_abs(&self) -> f64 {
        self.solver.tol_gap_abs
    }
    /// Relative duality-gap tolerance.
    #[getter]
    fn tol_gap_rel(&self) -> f64 {
        self.solver.tol_gap_rel
    }
    /// Absolute infeasibility tolerance.
    #[getter]
    fn tol_infeas_abs(&self) -> f64 {
        self.solver.tol_infeas_abs
    }
    /// Relative infeasibility tolerance.
    #[getter]
    fn tol_infeas_rel(&self) -> f64 {
        self.solver.tol_infeas_rel
    }
    /// Ruiz equilibration.
    #[getter]
    fn equilibrate(&self) -> bool {
        self.solver.equilibrate
    }
    /// Iterative refinement of the KKT solves.
    #[getter]
    fn iterative_refinement(&self) -> bool {
        self.solver.iterative_refinement
    }
    /// Rates at or below this are 'stationary'.
    #[getter]
    fn stationary_rate(&self) -> f64 {
        self.stationary_rate
    }

    /// This RotationSettings as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds every setting (an infinite ``time_limit`` as ``'inf'``).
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
    /// >>> settings = gr.RotationSettings(max_iter=50)
    /// >>> sorted(settings.to_dict())
    /// ['equilibrate', 'iterative_refinement', 'max_iter', 'stationary_rate', 'time_limit', 'tol_feas', 'tol_gap_abs', 'tol_gap_rel', 'tol_infeas_abs', 'tol_infeas_rel', 'type', 'version']
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = &self.solver;
        Ok(Out::new(py, "RotationSettings")?
            .set("max_iter", s.max_iter)?
            .float("time_limit", s.time_limit)?
            .float("tol_feas", s.tol_feas)?
            .float("tol_gap_abs", s.tol_gap_abs)?
            .float("tol_gap_rel", s.tol_gap_rel)?
            .float("tol_infeas_abs", s.tol_infeas_abs)?
            .float("tol_infeas_rel", s.tol_infeas_rel)?
            .set("equilibrate", s.equilibrate)?
            .set("iterative_refinement", s.iterative_refinement)?
            .float("stationary_rate", self.stationary_rate)?
            .done())
    }

    /// A RotationSettings from what :meth:`to_dict` returned (or its JSON read back).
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
    /// RotationSettings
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
    /// >>> settings = gr.RotationSettings(max_iter=50)
    /// >>> gr.RotationSettings.from_dict(json.loads(json.dumps(settings.to_dict(), allow_nan=False))) == settings
    /// True
    #[staticmethod]
    fn from_dict(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let d = In::new(state, "RotationSettings")?;
        Self::new(
            d.int("max_iter")?,
            d.float("time_limit")?,
            d.float("tol_feas")?,
            d.float("tol_gap_abs")?,
            d.float("tol_gap_rel")?,
            d.float("tol_infeas_abs")?,
            d.float("tol_infeas_rel")?,
            d.bool("equilibrate")?,
            d.bool("iterative_refinement")?,
            d.float("stationary_rate")?,
        )
    }

    #[pyo3(name = "__reduce__")]
    fn reduce<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        state::reduce::<Self>(py, self.to_dict(py)?)
    }

    /// Consistent with ``==``.
    fn __hash__(&self) -> u64 {
        state::hash_of(&[
            self.solver.max_iter as u64,
            state::bits(self.solver.tol_feas),
            state::bits(self.stationary_rate),
        ])
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Self>().is_ok_and(|o| {
            o.get().solver == self.solver && o.get().stationary_rate == self.stationary_rate
        })
    }

    fn __repr__(&self) -> String {
        let s = &self.solver;
        format!(
            "RotationSettings(max_iter={}, time_limit={}, tol_feas={:e}, tol_gap_abs={:e}, tol_gap_rel={:e}, tol_infeas_abs={:e}, tol_infeas_rel={:e}, equilibrate={}, iterative_refinement={}, stationary_rate={:e})",
            s.max_iter,
            s.time_limit,
            s.tol_feas,
            s.tol_gap_abs,
            s.tol_gap_rel,
            s.tol_infeas_abs,
            s.tol_infeas_rel,
            py_bool(s.equilibrate),
            py_bool(s.iterative_refinement),
            self.stationary_rate
        )
    }
}

fn py_bool(b: bool) -> &'static str {
    if b {
        "True"
    } else {
        "False"
    }
}

/// The answer of the rotation programme (:func:`rotation_step`).
///
/// The twist u* = (v, ω) is in the gripper frame, expressed about :attr:`origin`; the
/// object's new orientation after a step of angle α is ``Rot(axis, α) · R``, with ``R``
/// the rotation that takes object to gripper frame.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> from graspar_rs.viewpoint import rotation_about
/// >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
/// >>> contacts = gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view)
/// >>> step = gr.rotation_step(contacts)
/// >>> step.status, np.round(step.speeds, 3).tolist()
/// ('optimal', [0.126, 0.126, 0.126])
#[pyclass(frozen, name = "RotationStep", module = "graspar_rs")]
pub struct PyRotationStep {
    inner: RotationStep,
}

#[pymethods]
impl PyRotationStep {
    /// s*: the predicted closing speed along the unit twist (NaN unless optimal or stationary).
    ///
    /// In the contacts' units per unit of the A_ω-weighted twist; about 0 at the bottom of
    /// a 3D attractive region.
    #[getter]
    fn rate(&self) -> f64 {
        self.inner.rate
    }
    /// u* = (v, ω) about ``origin``, shape (6,), gripper frame (unit in the A_ω norm).
    #[getter]
    fn twist<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        floats(py, self.inner.twist.to_vec())
    }
    /// The camera's rotation axis (ω_x, ω_y, 0)/‖·‖, shape (3,), gripper frame, or None.
    ///
    /// None when there is no usable step (not optimal, or no horizontal rotation).
    #[getter]
    fn axis<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner.axis.map(|a| floats(py, a.to_vec()))
    }
    /// ``'optimal'``, ``'stationary'``, ``'infeasible'`` or ``'numerical'``.
    ///
    /// ``'stationary'``: solved with a negligible rate (no motion lets the fingers close);
    /// ``'infeasible'`` and ``'numerical'`` signal badly conditioned contacts or a solver
    /// that stopped without an answer.
    #[getter]
    fn status(&self) -> &'static str {
        self.inner.status.as_str()
    }
    /// clarabel's status by name, e.g. 'Solved'.
    #[getter]
    fn solver_status(&self) -> &'static str {
        self.inner.solver_status
    }
    /// Interior-point iterations.
    #[getter]
    fn iterations(&self) -> u32 {
        self.inner.iterations
    }
    /// ℓ used in A_ω = diag(1, 1, 1, ℓ, ℓ, ℓ), in the contacts' units.
    #[getter]
    fn weight_length(&self) -> f64 {
        self.inner.weight_length
    }
    /// The point about which the twist is expressed, shape (3,), gripper frame.
    #[getter]
    fn origin<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        floats(py, self.inner.origin.to_vec())
    }
    /// Closing speed of each finger at u*, shape (3,) (equal, and equal to ``rate``, when optimal).
    #[getter]
    fn speeds<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        floats(py, self.inner.speeds.to_vec())
    }
    /// Z u*: speed of each contact along its inward normal, shape (3,) (non-negative: no penetration).
    #[getter]
    fn normal_speeds<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        floats(py, self.inner.normal_speeds.to_vec())
    }

    /// This RotationStep as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds every attribute (NaN entries of a failed step as None).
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
    /// >>> step = gr.rotation_step(gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view))
    /// >>> sorted(step.to_dict())
    /// ['axis', 'iterations', 'normal_speeds', 'origin', 'rate', 'solver_status', 'speeds', 'status', 'twist', 'type', 'version', 'weight_length']
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = &self.inner;
        let out = Out::new(py, "RotationStep")?
            .float("rate", s.rate)?
            .floats("twist", &s.twist)?;
        let out = match &s.axis {
            Some(a) => out.floats("axis", a)?,
            None => out.set("axis", py.None())?,
        };
        Ok(out
            .set("status", s.status.as_str())?
            .set("solver_status", s.solver_status)?
            .set("iterations", s.iterations)?
            .float("weight_length", s.weight_length)?
            .floats("origin", &s.origin)?
            .floats("speeds", &s.speeds)?
            .floats("normal_speeds", &s.normal_speeds)?
            .done())
    }

    /// A RotationStep from what :meth:`to_dict` returned (or its JSON read back).
    ///
    /// Validated as its fields' kinds, ``status`` and ``solver_status`` among the named ones; the result equals the saved object.
    ///
    /// Parameters
    /// ----------
    /// state : dict
    ///     A dict of :meth:`to_dict`'s layout.
    ///
    /// Returns
    /// -------
    /// RotationStep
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
    /// >>> step = gr.rotation_step(gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view))
    /// >>> gr.RotationStep.from_dict(json.loads(json.dumps(step.to_dict(), allow_nan=False))) == step
    /// True
    #[staticmethod]
    fn from_dict(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let d = In::new(state, "RotationStep")?;
        let status = d.string("status")?;
        let status = RotationStatus::named(&status).ok_or_else(|| {
            d.err(
                "status",
                &format!(
                    "must be 'optimal', 'stationary', 'infeasible' or 'numerical', got {status:?}"
                ),
            )
        })?;
        let solver = d.string("solver_status")?;
        let solver_status = solver_status_named(&solver).ok_or_else(|| {
            d.err(
                "solver_status",
                &format!("is not a clarabel status: {solver:?}"),
            )
        })?;
        let axis = match d.optional("axis")? {
            Some(_) => Some(d.floats_n::<3>("axis")?),
            None => None,
        };
        Ok(Self {
            inner: RotationStep {
                rate: d.float("rate")?,
                twist: d.floats_n::<6>("twist")?,
                axis,
                status,
                solver_status,
                iterations: d.int("iterations")?,
                weight_length: d.float("weight_length")?,
                origin: d.floats_n::<3>("origin")?,
                speeds: d.floats_n::<3>("speeds")?,
                normal_speeds: d.floats_n::<3>("normal_speeds")?,
            },
        })
    }

    #[pyo3(name = "__reduce__")]
    fn reduce<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        state::reduce::<Self>(py, self.to_dict(py)?)
    }

    /// Equal when their dicts are (NaN equal to NaN, as both are None there).
    /// Consistent with ``==``.
    fn __hash__(&self) -> u64 {
        state::hash_of(&[state::bits(self.inner.rate), self.inner.iterations as u64])
    }

    fn __eq__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<bool> {
        match other.cast::<Self>() {
            Ok(o) => self.to_dict(py)?.eq(o.get().to_dict(py)?),
            Err(_) => Ok(false),
        }
    }

    fn __repr__(&self) -> String {
        let s = &self.inner;
        let axis = match s.axis {
            Some(a) => format!("({:.6}, {:.6}, {:.6})", a[0], a[1], a[2]),
            None => "None".into(),
        };
        format!(
            "RotationStep(status='{}', rate={:.6e}, axis={}, iterations={})",
            s.status.as_str(),
            s.rate,
            axis,
            s.iterations
        )
    }
}

thread_local! {
    /// One programme per thread, reused across calls (the GIL is released around the solve,
    /// which runs on the calling thread).
    static SOLVER: RefCell<RotationSolver> = RefCell::new(RotationSolver::new());
}

/// Solves the rotation programme for three contacts.
///
/// Finds the unit twist u* (in the A_ω norm, A_ω = diag(1, 1, 1, ℓ, ℓ, ℓ)) that lets the
/// three fingers close fastest at equal speed without penetrating the object, its rate s*
/// and the camera's rotation axis (design note §4). An infeasible or failed programme is a
/// status of the result, not an error.
///
/// Parameters
/// ----------
/// contacts : Contacts3D
///     The three contacts, gripper frame.
/// weight_length : float, optional
///     ℓ, a length in the contacts' units that makes translation and rotation
///     commensurable; default the grasp's δ.
/// origin : {'center', 'frame'}, default 'center'
///     The point about which the twist is expressed: the grasp centre at the contacts'
///     mean depth (the answer then does not depend on the caller's origin), or the
///     origin of the contacts' frame.
/// closing : {'direction', 'normal'}, default 'direction'
///     How a finger's closing speed is measured: the paper's, along the finger's direction
///     (dir_i · v̂_i), or the finger's own advance along its trail that keeps it in contact,
///     (n_i · v̂_i) / (n_i · dir_i), with which s* is the true descent rate of δ.
/// settings : RotationSettings, optional
///     Solver settings and the stationary rate; default :class:`RotationSettings()`.
///
/// Returns
/// -------
/// RotationStep
///     The twist, rate, axis and status.
///
/// Raises
/// ------
/// InvalidInputError
///     ``weight_length`` not finite and positive, or an unknown ``origin`` or ``closing``.
/// ContactError
///     With ``closing='normal'``, a normal that does not face its finger.
/// ComputationError
///     The rows overflow or clarabel refuses the problem.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> from graspar_rs.viewpoint import rotation_about
/// >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
/// >>> contacts = gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view)
/// >>> step = gr.rotation_step(contacts)
/// >>> step.status, round(step.rate, 3), np.round(step.axis, 2).tolist()
/// ('optimal', 0.126, [0.55, 0.84, 0.0])
#[pyfunction]
#[pyo3(name = "rotation_step", signature = (contacts, *, weight_length=None, origin="center", closing="direction", settings=None))]
pub fn rotation_step_py(
    py: Python<'_>,
    contacts: &PyContacts3D,
    weight_length: Option<f64>,
    origin: &str,
    closing: &str,
    settings: Option<&PyRotationSettings>,
) -> PyResult<PyRotationStep> {
    let origin = match origin {
        "center" => TwistOrigin::GraspCentre,
        "frame" => TwistOrigin::FrameOrigin,
        other => {
            return Err(input_error(format!(
                "invalid parameter origin: expected 'center' or 'frame', got {other:?}"
            )))
        }
    };
    let closing = match closing {
        "direction" => Closing::Direction,
        "normal" => Closing::Normal,
        other => {
            return Err(input_error(format!(
                "invalid parameter closing: expected 'direction' or 'normal', got {other:?}"
            )))
        }
    };
    let defaults = RotationOptions::default();
    let options = RotationOptions {
        weight_length,
        origin,
        closing,
        stationary_rate: settings.map_or(defaults.stationary_rate, |s| s.stationary_rate),
        settings: settings.map_or(defaults.settings, |s| s.solver),
    };
    let c = &contacts.inner;
    let inner = detach(py, || {
        SOLVER.with(|cell| match cell.try_borrow_mut() {
            Ok(mut solver) => solver.solve(c, &options),
            Err(_) => RotationSolver::new().solve(c, &options),
        })
    })?;
    Ok(PyRotationStep { inner })
}

/// The exact first-order derivative of δ with respect to a small rotation of the object.
///
/// The rotation is a rotation vector r in the gripper frame (radians), applied about the
/// frame origin; ∇_r δ = Σ w_i (p_i × n_i) with the tangent-line weights w_i (design note
/// §4). Rotating about −∇δ lowers δ fastest.
///
/// Parameters
/// ----------
/// contacts : Contacts3D
///     Three contacts of an equilateral grasp, gripper frame.
///
/// Returns
/// -------
/// numpy.ndarray, shape (3,)
///     ∂δ/∂r, in the contacts' units per radian.
///
/// Raises
/// ------
/// ContactError
///     The finger directions are not 120° apart, or the tangent lines admit no unique
///     triangle (e.g. parallel normals).
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> from graspar_rs.viewpoint import rotation_about
/// >>> view = gr.silhouette(gr.shapes.ellipsoid(3.0, 2.0, 1.5), rotation_about([1.0, 1.0, 0.0], 0.4))
/// >>> contacts = gr.contacts_3d(gr.plan_2d(view.contour(), gr.Gripper(4.0, 0.5)).best, view)
/// >>> np.round(gr.delta_gradient(contacts)[:2], 2).tolist()
/// [-0.29, -0.1]
#[pyfunction]
#[pyo3(name = "delta_gradient")]
pub fn delta_gradient_py<'py>(
    py: Python<'py>,
    contacts: &PyContacts3D,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let g = delta_gradient(&contacts.inner)?;
    Ok(floats(py, g.to_vec()))
}
