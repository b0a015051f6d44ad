//! The 2D planner for Python.

use super::contour::PyContour;
use super::convert::{detach, fixed_rows, floats, matrix, rows, to_vec2, vec2};
use super::gripper::PyGripper;
use super::state::{self, In, Out};
use crate::geometry::Vec2;
use crate::grasp2d::{
    algorithm1, min_triangle_on_lines, plan_2d_with, translational_escape, Grasp2D, GraspKind,
    Landscape, Plan2D, PlanOptions,
};
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

/// A grasp at the bottom of one bowl of the δ(θ) landscape.
///
/// Finger i sits at ``center + delta · (cos(theta + a_i), sin(theta + a_i))`` with
/// ``a = (π, π/3, −π/3)`` for F1, F2, F3: at θ = 0, F1 is at (−δ, 0) and the gripper's
/// X_g points away from F1. Positions are plane coordinates, lengths plane units, angles
/// radians. Grasps come from :func:`plan_2d` (:attr:`Plan2D.grasps`) or :func:`algorithm1`.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
/// >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t) + 0.3 * np.cos(2 * t), 1.4 * np.sin(t)])
/// >>> grasp = gr.plan_2d(contour, gr.Gripper(3.0, 0.5)).best
/// >>> grasp.kind, round(grasp.delta, 3), grasp.fingers.shape
/// ('feasible', 1.496, (3, 2))
#[pyclass(frozen, name = "Grasp2D", module = "graspar_rs")]
pub struct PyGrasp2D {
    pub(crate) inner: Grasp2D,
}

fn rows3(v: &[Vec2; 3]) -> Vec<f64> {
    v.iter().flat_map(|p| [p.x, p.y]).collect()
}

fn grasp_dict<'py>(py: Python<'py>, g: &Grasp2D) -> PyResult<Bound<'py, PyDict>> {
    Ok(Out::new(py, "Grasp2D")?
        .points2("center", &[g.center])?
        .float("theta", g.theta)?
        .float("delta", g.delta)?
        .points2("contacts", &g.contacts)?
        .points2("fingers", &g.fingers)?
        .floats("params", &g.params)?
        .points2("normals", &g.normals)?
        .set("kind", g.kind.as_str())?
        .set("escape", g.escape)?
        .float("concurrency", g.concurrency)?
        .floats("basin", &[g.basin.0, g.basin.1])?
        .float("depth", g.depth)?
        .set("within_limits", g.within_limits)?
        .set("branch", g.branch)?
        .floats("theta_range", &[g.theta_range.0, g.theta_range.1])?
        .set("holds_centroid", g.holds_centroid)?
        .float("quality", g.quality)?
        .done())
}

fn grasp_from(state: &Bound<'_, PyAny>) -> PyResult<Grasp2D> {
    let d = In::new(state, "Grasp2D")?;
    let [center] = d.vec2s::<1>("center")?;
    let kind = match d.string("kind")?.as_str() {
        "feasible" => GraspKind::Feasible,
        "trap" => GraspKind::Trap,
        other => {
            return Err(d.err(
                "kind",
                &format!("must be 'feasible' or 'trap', got {other:?}"),
            ))
        }
    };
    let [b0, b1] = d.floats_n::<2>("basin")?;
    let [t0, t1] = d.floats_n::<2>("theta_range")?;
    Ok(Grasp2D {
        center,
        theta: d.float("theta")?,
        delta: d.float("delta")?,
        contacts: d.vec2s::<3>("contacts")?,
        fingers: d.vec2s::<3>("fingers")?,
        params: d.floats_n::<3>("params")?,
        normals: d.vec2s::<3>("normals")?,
        kind,
        escape: d.bool("escape")?,
        concurrency: d.float("concurrency")?,
        basin: (b0, b1),
        depth: d.float("depth")?,
        within_limits: d.bool("within_limits")?,
        branch: d.int("branch")?,
        theta_range: (t0, t1),
        holds_centroid: d.bool("holds_centroid")?,
        quality: d.float("quality")?,
    })
}

#[pymethods]
impl PyGrasp2D {
    /// Centre c of the grasp (of the finger-axis circle), shape (2,), plane coordinates.
    #[getter]
    fn center<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec2(py, self.inner.center)
    }
    /// Orientation θ in [0, 2π/3), radians (the fingers are identical, so θ is taken modulo 2π/3).
    #[getter]
    fn theta(&self) -> f64 {
        self.inner.theta
    }
    /// Opening radius δ of the finger axes (distance of each axis from the centre), plane units.
    #[getter]
    fn delta(&self) -> f64 {
        self.inner.delta
    }
    /// Contact points on the contour, shape (3, 2), rows F1, F2, F3, plane coordinates.
    #[getter]
    fn contacts<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, 3, 2, rows3(&self.inner.contacts))
    }
    /// Finger axis positions, shape (3, 2), rows F1, F2, F3, plane coordinates.
    ///
    /// Equal to :attr:`contacts` for a gripper without finger radius; otherwise each axis is
    /// r_f from its contact, outward along the normal.
    #[getter]
    fn fingers<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, 3, 2, rows3(&self.inner.fingers))
    }
    /// Contour parameters x of the contacts, shape (3,), in [0, 1).
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        floats(py, self.inner.params.to_vec())
    }
    /// Inward unit normals of the contour at the contacts, shape (3, 2).
    #[getter]
    fn normals<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py, 3, 2, rows3(&self.inner.normals))
    }
    /// ``'feasible'`` (no translational escape: a stable grasp) or ``'trap'``.
    #[getter]
    fn kind(&self) -> &'static str {
        self.inner.kind.as_str()
    }
    /// Whether the object escapes by pure translation (the three normals fit in a closed half-plane).
    #[getter]
    fn escape(&self) -> bool {
        self.inner.escape
    }
    /// Scale-free |det Z| of Proposition 1: about 0 when the three normal lines meet in one point.
    #[getter]
    fn concurrency(&self) -> f64 {
        self.inner.concurrency
    }
    /// θ range (lo, hi), radians, of the orientations that slide into this bottom.
    #[getter]
    fn basin(&self) -> (f64, f64) {
        self.inner.basin
    }
    /// δ barrier to leave the bowl, plane units (NaN where unknown, as from :func:`algorithm1`).
    #[getter]
    fn depth(&self) -> f64 {
        self.inner.depth
    }
    /// Whether R_c ≤ δ ≤ R_o for the gripper planned with.
    #[getter]
    fn within_limits(&self) -> bool {
        self.inner.within_limits
    }
    /// Index of the branch of inscribed triangles the grasp lies on.
    #[getter]
    fn branch(&self) -> usize {
        self.inner.branch
    }
    /// θ interval (lo, hi), radians, around theta over which δ stays within the plan's delta_tolerance.
    ///
    /// The orientations that are as good as theta.
    #[getter]
    fn theta_range(&self) -> (f64, f64) {
        self.inner.theta_range
    }
    /// Whether every orientation is as good (theta_range spans the period 2π/3).
    #[getter]
    fn orientation_free(&self) -> bool {
        self.inner.orientation_free()
    }
    /// Whether the contact triangle contains the outline's area centroid.
    #[getter]
    fn holds_centroid(&self) -> bool {
        self.inner.holds_centroid
    }
    /// Ranking score in [0, 1]: basin share of the period times depth / (depth + 0.01 δ).
    #[getter]
    fn quality(&self) -> f64 {
        self.inner.quality
    }
    /// This Grasp2D as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds every attribute but the derived ``orientation_free``; ``kind`` as
    /// ``'feasible'`` or ``'trap'``.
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
    /// >>> t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    /// >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
    /// >>> grasp = gr.plan_2d(contour, gr.Gripper(3.0, 0.5)).best
    /// >>> sorted(grasp.to_dict())
    /// ['basin', 'branch', 'center', 'concurrency', 'contacts', 'delta', 'depth', 'escape', 'fingers', 'holds_centroid', 'kind', 'normals', 'params', 'quality', 'theta', 'theta_range', 'type', 'version', 'within_limits']
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        grasp_dict(py, &self.inner)
    }

    /// A Grasp2D from what :meth:`to_dict` returned (or its JSON read back).
    ///
    /// Validated as its fields' kinds; the result equals the saved object.
    ///
    /// Parameters
    /// ----------
    /// state : dict
    ///     A dict of :meth:`to_dict`'s layout.
    ///
    /// Returns
    /// -------
    /// Grasp2D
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
    /// >>> t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    /// >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
    /// >>> grasp = gr.plan_2d(contour, gr.Gripper(3.0, 0.5)).best
    /// >>> gr.Grasp2D.from_dict(json.loads(json.dumps(grasp.to_dict(), allow_nan=False))) == grasp
    /// True
    #[staticmethod]
    fn from_dict(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Self {
            inner: grasp_from(state)?,
        })
    }

    #[pyo3(name = "__reduce__")]
    fn reduce<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        state::reduce::<Self>(py, self.to_dict(py)?)
    }

    /// Equal when their dicts are (NaN equal to NaN, as both are None there).
    /// Consistent with ``==``.
    fn __hash__(&self) -> u64 {
        let g = &self.inner;
        state::hash_of(&[state::bits(g.delta), state::bits(g.theta), g.branch as u64])
    }

    fn __eq__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<bool> {
        match other.cast::<Self>() {
            Ok(o) => self.to_dict(py)?.eq(o.get().to_dict(py)?),
            Err(_) => Ok(false),
        }
    }

    fn __repr__(&self) -> String {
        let g = &self.inner;
        let b = |v: bool| if v { "True" } else { "False" };
        format!(
            "Grasp2D(kind='{}', delta={:.6}, theta={:.6}, center=({:.6}, {:.6}), depth={:.3e}, quality={:.3}, holds_centroid={}, orientation_free={}, within_limits={})",
            g.kind.as_str(),
            g.delta,
            g.theta,
            g.center.x,
            g.center.y,
            g.depth,
            g.quality,
            b(g.holds_centroid),
            b(g.orientation_free()),
            b(g.within_limits)
        )
    }
}

/// The result of :func:`plan_2d`: every bowl bottom, ranked, and the δ(θ) landscape.
///
/// ``len(plan)`` is the number of grasps.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
/// >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t) + 0.3 * np.cos(2 * t), 1.4 * np.sin(t)])
/// >>> plan = gr.plan_2d(contour, gr.Gripper(3.0, 0.5))
/// >>> len(plan), plan.branches, plan.best.kind
/// (2, 1, 'feasible')
#[pyclass(frozen, name = "Plan2D", module = "graspar_rs")]
pub struct PyPlan2D {
    grasps: Vec<Py<PyGrasp2D>>,
    usable: bool,
    landscape: crate::grasp2d::Landscape,
    branches: usize,
    delta_tolerance: f64,
}

impl PyPlan2D {
    pub(crate) fn new(py: Python<'_>, plan: Plan2D) -> PyResult<Self> {
        let usable = plan.best().is_some();
        let grasps = plan
            .grasps
            .into_iter()
            .map(|g| Py::new(py, PyGrasp2D { inner: g }))
            .collect::<PyResult<Vec<_>>>()?;
        Ok(Self {
            grasps,
            usable,
            landscape: plan.landscape,
            branches: plan.branches,
            delta_tolerance: plan.delta_tolerance,
        })
    }
}

#[pymethods]
impl PyPlan2D {
    /// Every bowl bottom (feasible grasps and traps), best first.
    #[getter]
    fn grasps<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, self.grasps.iter().map(|g| g.clone_ref(py)))
    }
    /// The first feasible grasp within the gripper's limits, or None.
    #[getter]
    fn best(&self, py: Python<'_>) -> Option<Py<PyGrasp2D>> {
        if self.usable {
            self.grasps.first().map(|g| g.clone_ref(py))
        } else {
            None
        }
    }
    /// ``(theta, delta, branch)`` arrays of the traced landscape: θ in radians, δ in plane units, branch indices.
    #[getter]
    #[allow(clippy::type_complexity)]
    fn landscape<'py>(
        &self,
        py: Python<'py>,
    ) -> (
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<i64>>,
    ) {
        let l = &self.landscape;
        (
            floats(py, l.theta.clone()),
            floats(py, l.delta.clone()),
            l.branch
                .iter()
                .map(|&b| b as i64)
                .collect::<Vec<_>>()
                .into_pyarray(py),
        )
    }
    /// Number of branches of inscribed triangles.
    #[getter]
    fn branches(&self) -> usize {
        self.branches
    }
    /// δ tolerance of the grasps' theta_range, in the contour's units.
    #[getter]
    fn delta_tolerance(&self) -> f64 {
        self.delta_tolerance
    }
    fn __len__(&self) -> usize {
        self.grasps.len()
    }
    /// This Plan2D as plain values, ready for ``json.dumps``.
    ///
    /// The dict holds every grasp (:meth:`Grasp2D.to_dict`), the landscape (``theta``, ``delta``,
    /// ``branch`` lists), ``branches`` and ``delta_tolerance``.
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
    /// >>> t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    /// >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
    /// >>> plan = gr.plan_2d(contour, gr.Gripper(3.0, 0.5))
    /// >>> sorted(plan.to_dict())
    /// ['branches', 'delta_tolerance', 'grasps', 'landscape', 'type', 'version']
    pub(crate) fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let grasps = self
            .grasps
            .iter()
            .map(|g| grasp_dict(py, &g.get().inner))
            .collect::<PyResult<Vec<_>>>()?;
        let l = &self.landscape;
        let landscape = Out::new(py, "Landscape")?
            .floats("theta", &l.theta)?
            .floats("delta", &l.delta)?
            .set("branch", l.branch.clone())?
            .done();
        Ok(Out::new(py, "Plan2D")?
            .set("grasps", grasps)?
            .set("landscape", landscape)?
            .set("branches", self.branches)?
            .float("delta_tolerance", self.delta_tolerance)?
            .done())
    }

    /// A Plan2D from what :meth:`to_dict` returned (or its JSON read back).
    ///
    /// Validated as its grasps and a landscape of equal-length lists; the result equals the saved object.
    ///
    /// Parameters
    /// ----------
    /// state : dict
    ///     A dict of :meth:`to_dict`'s layout.
    ///
    /// Returns
    /// -------
    /// Plan2D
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
    /// >>> t = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    /// >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t), 1.4 * np.sin(t)])
    /// >>> plan = gr.plan_2d(contour, gr.Gripper(3.0, 0.5))
    /// >>> gr.Plan2D.from_dict(json.loads(json.dumps(plan.to_dict(), allow_nan=False))) == plan
    /// True
    #[staticmethod]
    pub(crate) fn from_dict(py: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let d = In::new(state, "Plan2D")?;
        let grasps = d
            .list("grasps")?
            .iter()
            .map(grasp_from)
            .collect::<PyResult<Vec<_>>>()?;
        let l = In::new(&d.get("landscape")?, "Landscape")?;
        let landscape = Landscape {
            theta: l.floats("theta")?,
            delta: l.floats("delta")?,
            branch: l.ints("branch")?,
        };
        if landscape.delta.len() != landscape.theta.len()
            || landscape.branch.len() != landscape.theta.len()
        {
            return Err(l.err("theta", "delta and branch must be lists of one length"));
        }
        let plan = Plan2D {
            grasps,
            landscape,
            branches: d.int("branches")?,
            delta_tolerance: d.float("delta_tolerance")?,
        };
        Self::new(py, plan)
    }

    #[pyo3(name = "__reduce__")]
    fn reduce<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        state::reduce::<Self>(py, self.to_dict(py)?)
    }

    /// Equal when their dicts are (NaN equal to NaN, as both are None there).
    /// Consistent with ``==``.
    fn __hash__(&self) -> u64 {
        state::hash_of(&[
            self.grasps.len() as u64,
            self.branches as u64,
            state::bits(self.delta_tolerance),
        ])
    }

    fn __eq__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<bool> {
        match other.cast::<Self>() {
            Ok(o) => self.to_dict(py)?.eq(o.get().to_dict(py)?),
            Err(_) => Ok(false),
        }
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let best = match self.best(py) {
            Some(g) => format!("delta={:.6}", g.get().inner.delta),
            None => "None".to_string(),
        };
        format!(
            "Plan2D(grasps={}, best={}, branches={})",
            self.grasps.len(),
            best,
            self.branches
        )
    }
}

/// Plans every bowl of the contour for the gripper.
///
/// Traces every branch of the equilateral triangles inscribed in the contour (offset
/// outward by the finger radius), finds every bowl of δ(θ), refines each bottom, classifies
/// it (feasible or trap by the translational-escape test), applies the gripper's limits and
/// ranks the grasps.
///
/// Parameters
/// ----------
/// contour : Contour
///     The object's contour in plane coordinates (the caller's units).
/// gripper : Gripper
///     The gripper, in the same units.
/// min_depth : float, default 1e-6
///     Bowls shallower than this, relative to the contour's size (the radius of the circle
///     of equal area), are merged into their neighbours.
/// flat_tolerance : float, default 1e-5
///     δ differences below this, relative to the contour's size, count as equal when a
///     grasp's ``theta_range`` is measured.
///
/// Returns
/// -------
/// Plan2D
///     Every bowl bottom, best first, and the δ(θ) landscape.
///
/// Raises
/// ------
/// InvalidInputError
///     A tolerance is negative or not finite.
/// ComputationError
///     Tracing hit its step cap, or the continuation stalled.
/// ContourError
///     The contour offset by the finger radius cannot be fitted.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
/// >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t) + 0.3 * np.cos(2 * t), 1.4 * np.sin(t)])
/// >>> plan = gr.plan_2d(contour, gr.Gripper(open_radius=3.0, closed_radius=0.5))
/// >>> best = plan.best
/// >>> best.kind, round(best.delta, 3), round(best.theta, 3)
/// ('feasible', 1.496, 0.0)
#[pyfunction]
#[pyo3(name = "plan_2d", signature = (contour, gripper, *, min_depth=1e-6, flat_tolerance=1e-5))]
pub fn plan_2d_py(
    py: Python<'_>,
    contour: &PyContour,
    gripper: &PyGripper,
    min_depth: f64,
    flat_tolerance: f64,
) -> PyResult<PyPlan2D> {
    let opts = PlanOptions {
        min_depth,
        flat_tolerance,
        ..Default::default()
    };
    let (c, g) = (&contour.inner, &gripper.inner);
    let plan = detach(py, || plan_2d_with(c, g, &opts))?;
    PyPlan2D::new(py, plan)
}

/// The paper's Algorithm 1: a bisection over finger 1's contour parameter.
///
/// Kept for reproduction: it returns one bowl bottom (or none), while :func:`plan_2d` gives
/// every bowl. The grasp's ``depth`` is NaN and its ``quality`` 0 (not measured).
///
/// Parameters
/// ----------
/// contour : Contour
///     The object's contour in plane coordinates.
/// gripper : Gripper
///     The gripper, in the same units.
/// eps : float, default 1e-9
///     Bisection tolerance on the parameter x, in (0, 0.1).
///
/// Returns
/// -------
/// Grasp2D or None
///     The bottom the bisection reaches, or None when it finds none.
///
/// Raises
/// ------
/// InvalidInputError
///     ``eps`` is not in (0, 0.1).
/// ContourError
///     The contour offset by the finger radius cannot be fitted.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
/// >>> contour = gr.Contour.from_points(np.c_[2 * np.cos(t) + 0.3 * np.cos(2 * t), 1.4 * np.sin(t)])
/// >>> round(gr.algorithm1(contour, gr.Gripper(3.0, 0.5)).delta, 3)
/// 1.496
#[pyfunction]
#[pyo3(name = "algorithm1", signature = (contour, gripper, eps=1e-9))]
pub fn algorithm1_py(
    py: Python<'_>,
    contour: &PyContour,
    gripper: &PyGripper,
    eps: f64,
) -> PyResult<Option<PyGrasp2D>> {
    let (c, g) = (&contour.inner, &gripper.inner);
    let r = detach(py, || algorithm1(c, g, eps))?;
    Ok(r.map(|inner| PyGrasp2D { inner }))
}

/// Minimum equilateral triangle with finger i on line i, through row i of points with normal row i of normals.
///
/// The closed form of the design note (§3): line i is ``n_i · q = n_i · p_i``, and the
/// triangle's vertex for finger F1, F2, F3 (row 0, 1, 2) lies on it. At a bowl bottom it
/// gives back the grasp itself.
///
/// Parameters
/// ----------
/// points : array_like, shape (3, 2)
///     A point of each line (e.g. the contacts), rows F1, F2, F3, plane coordinates.
/// normals : array_like, shape (3, 2)
///     The lines' normals (e.g. the inward contact normals); need not be unit.
///
/// Returns
/// -------
/// theta : float
///     Orientation θ* of the minimum triangle, radians.
/// delta : float
///     Its finger-axis radius δ*, plane units.
/// center : numpy.ndarray, shape (2,)
///     Its centre, plane coordinates.
///
/// Raises
/// ------
/// ContactError
///     A zero normal, or no orientation is preferred (e.g. three parallel lines).
/// InvalidInputError
///     An array of the wrong shape or with NaN.
///
/// Examples
/// --------
/// >>> import numpy as np, graspar_rs as gr
/// >>> a = np.array([np.pi, np.pi / 3, -np.pi / 3])
/// >>> points = np.c_[np.cos(a), np.sin(a)]
/// >>> theta, delta, center = gr.min_triangle_on_lines(points, -points)
/// >>> round(theta, 6), round(delta, 6), np.round(center, 6).tolist()
/// (0.0, 1.0, [0.0, 0.0])
#[pyfunction]
#[pyo3(name = "min_triangle_on_lines")]
pub fn min_triangle_on_lines_py<'py>(
    py: Python<'py>,
    points: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
) -> PyResult<(f64, f64, Bound<'py, PyArray1<f64>>)> {
    let p = fixed_rows::<3, 2>(points, "points")?.map(|r| Vec2::new(r[0], r[1]));
    let n = fixed_rows::<3, 2>(normals, "normals")?.map(|r| Vec2::new(r[0], r[1]));
    let t = min_triangle_on_lines(&p, &n)?;
    Ok((t.theta, t.delta, vec2(py, t.center)))
}

/// Whether the object escapes by pure translation given its inward contact normals.
///
/// It escapes when some v ≠ 0 has n_i · v ≥ 0 for every normal, i.e. when the normals
/// fit in a closed half-plane.
///
/// Parameters
/// ----------
/// normals : array_like, shape (k, 2)
///     Inward contact normals; need not be unit.
///
/// Returns
/// -------
/// bool
///     True when a translation frees the object.
///
/// Raises
/// ------
/// ContactError
///     No normals, or a zero normal.
/// InvalidInputError
///     An array of the wrong shape or with NaN.
///
/// Examples
/// --------
/// >>> import graspar_rs as gr
/// >>> gr.translational_escape([[1.0, 0.0], [-0.5, 0.866], [-0.5, -0.866]])
/// False
/// >>> gr.translational_escape([[1.0, 0.0], [-1.0, 0.0]])
/// True
#[pyfunction]
#[pyo3(name = "translational_escape")]
pub fn translational_escape_py(normals: &Bound<'_, PyAny>) -> PyResult<bool> {
    let n = to_vec2(&rows::<2>(normals, "normals")?);
    translational_escape(&n).map_err(super::errors::to_pyerr)
}
