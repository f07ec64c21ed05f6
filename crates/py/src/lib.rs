//! Python bindings of safe-mra: numpy in, numpy out, no logic of their own (the Rust tests cover
//! the behaviour; the Python tests cover conversion and errors). Every array is a float64 numpy
//! array of the documented shape: a wrong shape or dtype raises `ValueError` naming the
//! argument, nothing is broadcast. Long calls (`run`, `plan`) release the GIL.
//!
//! Configurations `q` are laid out as in `trajectory.csv`: the base coordinates (one per
//! workspace axis), then the joint coordinates. Inputs `u` are the base velocities (one per
//! driven base axis), then the joint rates.

// Index loops mirror the math (rows, columns, axes).
#![allow(clippy::needless_range_loop)]
// `!(x > 0.0)` is deliberate: it is also true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use numpy::{
    PyArray1, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyFileNotFoundError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use safe_mra::control::{FilterParams, FilterStatus, SafetyFilter, StepGuard, StepOutcome};
use safe_mra::geometry::{Ellipsoid, Matrix, Polytope, SafeSet, Vector};
use safe_mra::kinematics::{Config, Joint, KinState, Kinematics, Mra, Robot, Rod, Serial};
use safe_mra::pipeline::{Outcome, execute, plan_problem};
use safe_mra::regions::{Inflator, IrisSettings, Region};
use safe_mra::report::{regions_json, summary_of, trajectory_csv};
use safe_mra::route::Plan;
use safe_mra::scenario::{Problem, Scenario, builtin, mra3d_with};
use safe_mra::scene::Scene;
use std::path::PathBuf;
use std::time::Instant;

fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A 1-D float64 array of length `len` (if given), copied.
fn vec1(obj: &Bound<'_, PyAny>, name: &str, len: Option<usize>) -> PyResult<Vec<f64>> {
    let a: PyReadonlyArray1<f64> = obj.extract().map_err(|_| {
        PyValueError::new_err(format!("{name}: expected a 1-D float64 numpy array"))
    })?;
    if let Some(n) = len
        && a.len() != n
    {
        return Err(PyValueError::new_err(format!(
            "{name}: has shape ({},), expected ({n},)",
            a.len()
        )));
    }
    Ok(a.as_array().iter().copied().collect())
}

/// A 2-D float64 array of shape `(rows, cols)` (either may be free), row-major, copied.
fn mat2(
    obj: &Bound<'_, PyAny>,
    name: &str,
    rows: Option<usize>,
    cols: Option<usize>,
) -> PyResult<(usize, usize, Vec<f64>)> {
    let a: PyReadonlyArray2<f64> = obj.extract().map_err(|_| {
        PyValueError::new_err(format!("{name}: expected a 2-D float64 numpy array"))
    })?;
    let s = a.shape();
    let (r, c) = (s[0], s[1]);
    if rows.is_some_and(|n| n != r) || cols.is_some_and(|n| n != c) {
        let want = |v: Option<usize>| v.map_or("k".to_string(), |n| n.to_string());
        return Err(PyValueError::new_err(format!(
            "{name}: has shape ({r}, {c}), expected ({}, {})",
            want(rows),
            want(cols)
        )));
    }
    Ok((r, c, a.as_array().iter().copied().collect()))
}

/// A robot of either dimension.
#[derive(Clone, Debug)]
enum AnyRobot {
    D2(Robot<2>),
    D3(Robot<3>),
}

macro_rules! with_robot {
    ($r:expr, $x:ident => $e:expr) => {
        match $r {
            AnyRobot::D2($x) => $e,
            AnyRobot::D3($x) => $e,
        }
    };
}

fn config_of<const D: usize>(robot: &Robot<D>, q: &[f64], name: &str) -> PyResult<Config<D>> {
    let n = D + robot.joint_count();
    if q.len() != n {
        return Err(PyValueError::new_err(format!(
            "{name}: has shape ({},), expected ({n},) (the base's {D} coordinates, then {} joints)",
            q.len(),
            robot.joint_count()
        )));
    }
    if let Some(i) = q.iter().position(|v| !v.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{name}[{i}]: must be finite"
        )));
    }
    Ok(Config::new(
        Vector::<D>::from_column_slice(&q[..D]),
        q[D..].to_vec(),
    ))
}

/// A URDF robot's joint names as the file spells them (`base_yaw` for the base's yaw); empty
/// for the other models.
fn urdf_names<const D: usize>(p: &Problem<D>) -> Vec<String> {
    if p.base_names.first().is_some_and(|n| n == "base_x") {
        p.joint_names
            .iter()
            .map(|n| n.strip_prefix("q_").unwrap_or(n).to_string())
            .collect()
    } else {
        vec![]
    }
}

fn q_of<const D: usize>(c: &Config<D>) -> Vec<f64> {
    c.base
        .iter()
        .copied()
        .chain(c.joints.iter().copied())
        .collect()
}

/// A kinematic model: `Robot.rod`, `Robot.mra`, `Robot.chain`.
#[pyclass(name = "Robot", module = "safe_mra", frozen)]
struct PyRobot {
    inner: AnyRobot,
    radius: f64,
    joint_names: Vec<String>,
}

#[pymethods]
impl PyRobot {
    /// The planar rod of the paper (Sec. IV-A): base `(x, y)`, one angle.
    #[staticmethod]
    #[pyo3(signature = (length, radius = 0.0))]
    fn rod(length: f64, radius: f64) -> PyResult<Self> {
        Ok(PyRobot {
            inner: AnyRobot::D2(Robot::<2>::rod(Rod::new(length).map_err(value_error)?)),
            radius: check_radius(radius)?,
            joint_names: vec![],
        })
    }

    /// The paper's 3D MRA (Sec. IV-B) with links `l_1 .. l_{N_ep-1}`: base `(x, y, z)` (z
    /// fixed), one angle per link.
    #[staticmethod]
    #[pyo3(signature = (links, radius = 0.0))]
    fn mra(links: Vec<f64>, radius: f64) -> PyResult<Self> {
        check_count(links.len())?;
        Ok(PyRobot {
            inner: AnyRobot::D3(Robot::<3>::mra(Mra::new(links).map_err(value_error)?)),
            radius: check_radius(radius)?,
            joint_names: vec![],
        })
    }

    /// A serial chain of revolute joints: `joints` is a list of `(axis, link)` pairs of
    /// 3-vectors (axis in the previous link's frame, link vector at zero angle); the base
    /// translates along `base_axes`; `dim` 2 needs a planar chain.
    #[staticmethod]
    #[pyo3(signature = (joints, base_axes = vec![0, 1], dim = 3, radius = 0.0))]
    fn chain(
        joints: Vec<(Vec<f64>, Vec<f64>)>,
        base_axes: Vec<usize>,
        dim: usize,
        radius: f64,
    ) -> PyResult<Self> {
        check_count(joints.len())?;
        let js = joints
            .iter()
            .enumerate()
            .map(|(k, (a, l))| {
                if a.len() != 3 || l.len() != 3 {
                    return Err(PyValueError::new_err(format!(
                        "joints[{k}]: axis and link must be 3-vectors"
                    )));
                }
                Ok(Joint {
                    axis: nalgebra_vec3(a),
                    link: nalgebra_vec3(l),
                })
            })
            .collect::<PyResult<Vec<_>>>()?;
        let chain = Serial::chain(base_axes, js).map_err(value_error)?;
        let inner = match dim {
            2 => AnyRobot::D2(Robot::<2>::serial(chain).map_err(value_error)?),
            3 => AnyRobot::D3(Robot::<3>::serial(chain).map_err(value_error)?),
            d => return Err(PyValueError::new_err(format!("dim: {d}; only 2 and 3"))),
        };
        Ok(PyRobot {
            inner,
            radius: check_radius(radius)?,
            joint_names: vec![],
        })
    }

    /// A robot from a URDF file: the chain `base_link -> tip_link` actuated, the base
    /// `"fixed"`, `"holonomic"` (x, y) or `"holonomic_yaw"` (x, y, yaw); collision bodies fitted
    /// to the file's collision geometry unless `radius` is given (with `max_excess`, each
    /// piece at most that far beyond its element's convex hull, `[robot] max_excess`);
    /// `package://` mesh paths resolved against `package_dirs`, `ROS_PACKAGE_PATH` and the
    /// folders above the file. `radius` of the result is the largest body radius (what the
    /// safe sets keep clear).
    #[staticmethod]
    #[pyo3(signature = (file, base_link, tip_link, base = "holonomic_yaw", package_dirs = vec![], radius = None, max_excess = None))]
    fn from_urdf(
        file: PathBuf,
        base_link: String,
        tip_link: String,
        base: &str,
        package_dirs: Vec<PathBuf>,
        radius: Option<f64>,
        max_excess: Option<f64>,
    ) -> PyResult<Self> {
        use safe_mra::import::{UrdfOptions, urdf};
        use safe_mra::kinematics::{BaseModel, Model};
        let base = match base {
            "fixed" => BaseModel::Fixed,
            "holonomic" => BaseModel::Holonomic,
            "holonomic_yaw" => BaseModel::HolonomicYaw,
            "diff_drive" => BaseModel::DiffDrive,
            other => {
                return Err(PyValueError::new_err(format!(
                    "base: {other:?}; one of \"fixed\", \"holonomic\", \"holonomic_yaw\""
                )));
            }
        };
        if !file.is_file() {
            return Err(PyFileNotFoundError::new_err(format!(
                "{}: no such file",
                file.display()
            )));
        }
        let u = urdf::load(&UrdfOptions {
            file,
            base_link,
            tip_link,
            base,
            package_dirs,
            radius,
            max_excess,
        })
        .map_err(value_error)?;
        let r = u.bodies.iter().map(|b| b.radius).fold(0.0, f64::max);
        Ok(PyRobot {
            inner: AnyRobot::D3(Robot::new(Model::Serial(u.serial)).map_err(value_error)?),
            radius: r,
            joint_names: u.joint_names,
        })
    }

    /// The joints' names (URDF names and `base_yaw` for a URDF robot; empty otherwise).
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.joint_names.clone()
    }

    /// Each joint's position limits `[lower, upper]` (infinite where it has none).
    #[getter]
    fn joint_limits(&self) -> Vec<[f64; 2]> {
        with_robot!(&self.inner, r => (0..r.joint_count()).map(|j| r.joint_limits(j)).collect())
    }

    /// Entries of a configuration `q` (base coordinates, then joints).
    #[getter]
    fn n_q(&self) -> usize {
        with_robot!(&self.inner, r => r_dim(r) + r.joint_count())
    }

    /// Inputs `m` (driven base axes, then joints).
    #[getter]
    fn n_inputs(&self) -> usize {
        with_robot!(&self.inner, r => r.inputs())
    }

    /// Edge points `N_ep`.
    #[getter]
    fn n_ep(&self) -> usize {
        with_robot!(&self.inner, r => r.edge_points())
    }

    /// Workspace dimension (2 or 3).
    #[getter]
    fn dim(&self) -> usize {
        with_robot!(&self.inner, r => r_dim(r))
    }

    /// Link radius (m).
    #[getter]
    fn radius(&self) -> f64 {
        self.radius
    }

    /// The model name (`rod`, `mra`, `chain`).
    #[getter]
    fn model(&self) -> &'static str {
        with_robot!(&self.inner, r => r.model_name())
    }

    /// Edge points at `q`: shape `(n_ep, dim)`.
    fn edge_points<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = vec1(q, "q", None)?;
        with_robot!(&self.inner, r => {
            let c = config_of(r, &q, "q")?;
            let mut pts = vec![Vector::zeros(); r.edge_points()];
            r.positions(&c, &mut pts);
            let rows: Vec<Vec<f64>> = pts.iter().map(|p| p.iter().copied().collect()).collect();
            PyArray2::from_vec2(py, &rows).map_err(value_error)
        })
    }

    /// Jacobians `dx_i/du` at `q`: shape `(n_ep, dim, m)`.
    fn jacobians<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let q = vec1(q, "q", None)?;
        with_robot!(&self.inner, r => {
            let c = config_of(r, &q, "q")?;
            let mut st = KinState::for_robot(r);
            r.forward(&c, &mut st);
            let (n, m, d) = (r.edge_points(), r.inputs(), r_dim(r));
            let mut out = vec![vec![vec![0.0; m]; d]; n];
            for i in 0..n {
                for k in 0..d {
                    out[i][k].copy_from_slice(st.jac_row(i, k));
                }
            }
            PyArray3::from_vec3(py, &out).map_err(value_error)
        })
    }

    fn __repr__(&self) -> String {
        format!(
            "Robot({}, n_ep={}, n_inputs={}, dim={})",
            self.model(),
            self.n_ep(),
            self.n_inputs(),
            self.dim()
        )
    }
}

fn r_dim<const D: usize>(_: &Robot<D>) -> usize {
    D
}

fn nalgebra_vec3(v: &[f64]) -> nalgebra::Vector3<f64> {
    nalgebra::Vector3::new(v[0], v[1], v[2])
}

fn check_radius(r: f64) -> PyResult<f64> {
    if r.is_finite() && r >= 0.0 {
        Ok(r)
    } else {
        Err(PyValueError::new_err(format!(
            "radius: must be a finite number >= 0, got {r}"
        )))
    }
}

fn check_count(links: usize) -> PyResult<()> {
    let max = safe_mra::scenario::MAX_EDGE_POINTS;
    if links + 1 > max {
        return Err(PyValueError::new_err(format!(
            "{} edge points; at most {max} are supported",
            links + 1
        )));
    }
    Ok(())
}

/// The outcome of one filter call.
#[pyclass(name = "FilterResult", module = "safe_mra", frozen)]
struct PyFilterResult {
    u: Vec<f64>,
    status: &'static str,
    barrier: Vec<f64>,
    active: Vec<usize>,
    infeasible_constraint: Option<String>,
    guard: Option<&'static str>,
    halvings: u32,
}

#[pymethods]
impl PyFilterResult {
    /// The safe input `u*` (the stop `u = 0` unless `status == "optimal"`).
    #[getter]
    fn u<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.u)
    }
    /// `optimal`, `infeasible`, `iteration_limit` or `numerical_failure`.
    #[getter]
    fn status(&self) -> &'static str {
        self.status
    }
    /// `H` of every edge point (the smallest over the safe set's barriers).
    #[getter]
    fn barrier<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.barrier)
    }
    /// Edge points whose CBF constraint is active.
    #[getter]
    fn active(&self) -> Vec<usize> {
        self.active.clone()
    }
    /// With `status == "infeasible"`: the constraint that proved it.
    #[getter]
    fn infeasible_constraint(&self) -> Option<String> {
        self.infeasible_constraint.clone()
    }
    /// With `dt`: how the step guard certified holding `u` for `dt` (`"full"`, `"scaled"`:
    /// `u` halved `halvings` times, or `"stopped"`: `u = 0`); `None` without `dt`.
    #[getter]
    fn guard(&self) -> Option<&'static str> {
        self.guard
    }
    /// How many times the step guard halved `u` (0 without `dt`).
    #[getter]
    fn halvings(&self) -> u32 {
        self.halvings
    }
    fn __repr__(&self) -> String {
        format!(
            "FilterResult(status={:?}, u={:?}, active={:?})",
            self.status, self.u, self.active
        )
    }
}

enum AnyFilter {
    D2(
        Box<SafetyFilter<2>>,
        Option<(Vec<f64>, Ellipsoid<2>)>,
        Box<StepGuard<2>>,
    ),
    D3(
        Box<SafetyFilter<3>>,
        Option<(Vec<f64>, Ellipsoid<3>)>,
        Box<StepGuard<3>>,
    ),
}

/// One filter call, then (with `dt`) the sampled-data step guard on its output: `u` halved
/// until holding it for `dt` is certified to keep every edge point in `set`, or stopped.
#[allow(clippy::too_many_arguments)]
fn filter_and_guard<const D: usize>(
    f: &mut SafetyFilter<D>,
    g: &mut StepGuard<D>,
    r: &Robot<D>,
    q: &Config<D>,
    set: &impl SafeSet<D>,
    k: &[f64],
    params: &FilterParams<'_>,
    dt: Option<f64>,
) -> PyResult<PyFilterResult> {
    if let Some(dt) = dt
        && !(dt > 0.0 && dt.is_finite())
    {
        return Err(PyValueError::new_err(format!(
            "dt: must be a positive finite number of seconds, got {dt}"
        )));
    }
    let mut res = result(f.filter(r, q, set, k, params))?;
    if let Some(dt) = dt {
        let outcome = g.certify(r, q, &f.kinematics().points, &mut res.u, set, dt);
        (res.guard, res.halvings) = match outcome {
            StepOutcome::Full => (Some("full"), 0),
            StepOutcome::Scaled(h) => (Some("scaled"), h),
            StepOutcome::Stopped => (Some("stopped"), g.max_halvings + 1),
        };
    }
    Ok(res)
}

/// The MRA CBF-QP (eq. 12) for one robot, keeping its workspace between calls (warm start, no
/// allocation in the solver).
#[pyclass(name = "SafetyFilter", module = "safe_mra")]
struct PySafetyFilter {
    robot: AnyRobot,
    filter: AnyFilter,
    alpha: f64,
    margin: f64,
    weights: Option<Vec<f64>>,
    lower: Option<Vec<f64>>,
    upper: Option<Vec<f64>>,
}

fn status_parts(s: &FilterStatus) -> (&'static str, Option<String>) {
    (
        s.name(),
        match s {
            FilterStatus::Infeasible { constraint } => Some(constraint.to_string()),
            _ => None,
        },
    )
}

/// An ellipsoid from numpy arrays, re-used while they do not change.
fn ellipsoid_cached<const D: usize>(
    cache: &mut Option<(Vec<f64>, Ellipsoid<D>)>,
    center: &Bound<'_, PyAny>,
    matrix: &Bound<'_, PyAny>,
) -> PyResult<()> {
    let c = vec1(center, "center", Some(D))?;
    let (_, _, m) = mat2(matrix, "matrix", Some(D), Some(D))?;
    let key: Vec<f64> = c.iter().chain(&m).copied().collect();
    if cache.as_ref().is_some_and(|(k, _)| *k == key) {
        return Ok(());
    }
    let e = Ellipsoid::new(
        Vector::<D>::from_column_slice(&c),
        Matrix::<D>::from_row_slice(&m),
    )
    .map_err(value_error)?;
    *cache = Some((key, e));
    Ok(())
}

fn polytope_of<const D: usize>(
    a: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
) -> PyResult<Polytope<D>> {
    let (k, _, av) = mat2(a, "A", None, Some(D))?;
    let bv = vec1(b, "b", Some(k))?;
    if k == 0 {
        return Err(PyValueError::new_err("A: needs at least one face"));
    }
    let mut p = Polytope::new();
    for i in 0..k {
        let row = Vector::<D>::from_column_slice(&av[i * D..(i + 1) * D]);
        if !(row.norm() > 0.0) || !row.norm().is_finite() || !bv[i].is_finite() {
            return Err(PyValueError::new_err(format!(
                "A[{i}], b[{i}]: a face needs a finite non-zero normal and a finite offset"
            )));
        }
        p.push(row, bv[i]);
    }
    Ok(p)
}

impl PySafetyFilter {
    fn params(&self) -> FilterParams<'_> {
        FilterParams {
            alpha: self.alpha,
            weights: self.weights.as_deref(),
            lower: self.lower.as_deref(),
            upper: self.upper.as_deref(),
            margin: self.margin,
        }
    }
}

#[pymethods]
impl PySafetyFilter {
    #[new]
    #[pyo3(signature = (robot, alpha = 1.0, weights = None, lower = None, upper = None, margin = 0.0))]
    fn new(
        robot: &PyRobot,
        alpha: f64,
        weights: Option<&Bound<'_, PyAny>>,
        lower: Option<&Bound<'_, PyAny>>,
        upper: Option<&Bound<'_, PyAny>>,
        margin: f64,
    ) -> PyResult<Self> {
        let m = robot.n_inputs();
        if !(alpha > 0.0 && alpha.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "alpha: must be a positive finite number, got {alpha}"
            )));
        }
        if !(margin >= 0.0 && margin.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "margin: must be a finite number >= 0, got {margin}"
            )));
        }
        let opt = |o: Option<&Bound<'_, PyAny>>, name: &str| {
            o.map(|v| vec1(v, name, Some(m))).transpose()
        };
        let filter = match &robot.inner {
            AnyRobot::D2(r) => AnyFilter::D2(
                Box::new(SafetyFilter::new(r)),
                None,
                Box::new(StepGuard::new(r)),
            ),
            AnyRobot::D3(r) => AnyFilter::D3(
                Box::new(SafetyFilter::new(r)),
                None,
                Box::new(StepGuard::new(r)),
            ),
        };
        let f = PySafetyFilter {
            robot: robot.inner.clone(),
            filter,
            alpha,
            margin,
            weights: opt(weights, "weights")?,
            lower: opt(lower, "lower")?,
            upper: opt(upper, "upper")?,
        };
        // the filter's own checks of weights and bounds, once, with a neutral call
        f.check_params()?;
        Ok(f)
    }

    /// Filters `u_nominal` (shape `(m,)`) at configuration `q` (shape `(n_q,)`) against the
    /// ellipsoid `H(x) = 1 - (x-c)^T B (x-c)` with `center` `(dim,)` and `matrix` `B`
    /// `(dim, dim)`. With `dt` (s), the answer is also certified between samples: holding it
    /// for `dt` keeps every edge point inside (the step guard, as the CLI's simulator does).
    #[pyo3(signature = (q, u_nominal, center, matrix, dt = None))]
    fn filter(
        &mut self,
        q: &Bound<'_, PyAny>,
        u_nominal: &Bound<'_, PyAny>,
        center: &Bound<'_, PyAny>,
        matrix: &Bound<'_, PyAny>,
        dt: Option<f64>,
    ) -> PyResult<PyFilterResult> {
        let m = self.robot_inputs();
        let qv = vec1(q, "q", None)?;
        let k = vec1(u_nominal, "u_nominal", Some(m))?;
        let params = FilterParams {
            alpha: self.alpha,
            weights: self.weights.as_deref(),
            lower: self.lower.as_deref(),
            upper: self.upper.as_deref(),
            margin: self.margin,
        };
        match (&self.robot, &mut self.filter) {
            (AnyRobot::D2(r), AnyFilter::D2(f, cache, g)) => {
                ellipsoid_cached(cache, center, matrix)?;
                let c = config_of(r, &qv, "q")?;
                let e = &cache.as_ref().expect("just set").1;
                filter_and_guard(f, g, r, &c, e, &k, &params, dt)
            }
            (AnyRobot::D3(r), AnyFilter::D3(f, cache, g)) => {
                ellipsoid_cached(cache, center, matrix)?;
                let c = config_of(r, &qv, "q")?;
                let e = &cache.as_ref().expect("just set").1;
                filter_and_guard(f, g, r, &c, e, &k, &params, dt)
            }
            _ => unreachable!("the filter is built for its robot"),
        }
    }

    /// Filters against the polytope `{x : A x <= b}` (`A` shape `(k, dim)`, `b` `(k,)`): one
    /// linear barrier per face and edge point. `dt` as for [`filter`](Self::filter).
    #[pyo3(signature = (q, u_nominal, a, b, dt = None))]
    fn filter_polytope(
        &mut self,
        q: &Bound<'_, PyAny>,
        u_nominal: &Bound<'_, PyAny>,
        a: &Bound<'_, PyAny>,
        b: &Bound<'_, PyAny>,
        dt: Option<f64>,
    ) -> PyResult<PyFilterResult> {
        let m = self.robot_inputs();
        let qv = vec1(q, "q", None)?;
        let k = vec1(u_nominal, "u_nominal", Some(m))?;
        let params = FilterParams {
            alpha: self.alpha,
            weights: self.weights.as_deref(),
            lower: self.lower.as_deref(),
            upper: self.upper.as_deref(),
            margin: self.margin,
        };
        match (&self.robot, &mut self.filter) {
            (AnyRobot::D2(r), AnyFilter::D2(f, _, g)) => {
                let p = polytope_of::<2>(a, b)?;
                let c = config_of(r, &qv, "q")?;
                filter_and_guard(f, g, r, &c, &p, &k, &params, dt)
            }
            (AnyRobot::D3(r), AnyFilter::D3(f, _, g)) => {
                let p = polytope_of::<3>(a, b)?;
                let c = config_of(r, &qv, "q")?;
                filter_and_guard(f, g, r, &c, &p, &k, &params, dt)
            }
            _ => unreachable!("the filter is built for its robot"),
        }
    }
}

impl PySafetyFilter {
    fn robot_inputs(&self) -> usize {
        with_robot!(&self.robot, r => r.inputs())
    }

    fn check_params(&self) -> PyResult<()> {
        let p = self.params();
        let m = self.robot_inputs();
        if let Some(w) = p.weights
            && let Some(i) = w.iter().position(|v| !(*v > 0.0 && v.is_finite()))
        {
            return Err(PyValueError::new_err(format!(
                "weights[{i}]: must be a positive finite number"
            )));
        }
        for (name, b) in [("lower", p.lower), ("upper", p.upper)] {
            if let Some(i) = b.and_then(|b| b.iter().position(|v| v.is_nan())) {
                return Err(PyValueError::new_err(format!("{name}[{i}]: is NaN")));
            }
        }
        if let (Some(lo), Some(hi)) = (p.lower, p.upper)
            && let Some(i) = (0..m).find(|&i| lo[i] > hi[i])
        {
            return Err(PyValueError::new_err(format!(
                "lower[{i}]: exceeds upper[{i}]"
            )));
        }
        Ok(())
    }
}

fn result(out: safe_mra::Result<safe_mra::control::FilterOutput<'_>>) -> PyResult<PyFilterResult> {
    let o = out.map_err(value_error)?;
    let (status, infeasible_constraint) = status_parts(&o.status);
    Ok(PyFilterResult {
        u: o.u.to_vec(),
        status,
        barrier: o.barrier.to_vec(),
        active: o.active.to_vec(),
        infeasible_constraint,
        guard: None,
        halvings: 0,
    })
}

/// A validated scenario (`load_scenario`, `builtin`).
#[pyclass(name = "Scenario", module = "safe_mra", frozen)]
struct PyScenario {
    inner: Scenario,
}

#[pymethods]
impl PyScenario {
    /// Its name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }
    /// Workspace dimension.
    #[getter]
    fn dim(&self) -> usize {
        match &self.inner {
            Scenario::D2(_) => 2,
            Scenario::D3(_) => 3,
        }
    }
    /// The robot.
    #[getter]
    fn robot(&self) -> PyRobot {
        match &self.inner {
            Scenario::D2(p) => PyRobot {
                inner: AnyRobot::D2(p.robot.clone()),
                radius: p.radius,
                joint_names: urdf_names(p),
            },
            Scenario::D3(p) => PyRobot {
                inner: AnyRobot::D3(p.robot.clone()),
                radius: p.radius,
                joint_names: urdf_names(p),
            },
        }
    }
    /// The start configuration `q`.
    #[getter]
    fn start<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let q = match &self.inner {
            Scenario::D2(p) => q_of(&p.start),
            Scenario::D3(p) => q_of(&p.start),
        };
        PyArray1::from_vec(py, q)
    }
    /// The goal configuration `q`.
    #[getter]
    fn goal<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let q = match &self.inner {
            Scenario::D2(p) => q_of(&p.goal),
            Scenario::D3(p) => q_of(&p.goal),
        };
        PyArray1::from_vec(py, q)
    }
    fn __repr__(&self) -> String {
        format!("Scenario({:?}, dim={})", self.name(), self.dim())
    }
}

/// Loads and validates a scenario file (TOML).
#[pyfunction]
fn load_scenario(path: PathBuf) -> PyResult<PyScenario> {
    if !path.exists() {
        return Err(PyFileNotFoundError::new_err(format!(
            "{}: no such file",
            path.display()
        )));
    }
    let inner = safe_mra::scenario::parse_file(&path)
        .map_err(|e| PyValueError::new_err(format!("{}: {e}", path.display())))?;
    Ok(PyScenario { inner })
}

/// A built-in scenario (`maze2d`, `mra3d` with `n_ep` 2..8, `chain3d`, `maze2d_chain`,
/// `mobile_arm`).
#[pyfunction]
#[pyo3(name = "builtin", signature = (name, n_ep = None))]
fn builtin_scenario(name: &str, n_ep: Option<usize>) -> PyResult<PyScenario> {
    let inner = match n_ep {
        Some(n) if name == "mra3d" => mra3d_with(n).map_err(value_error)?,
        Some(_) => {
            return Err(PyValueError::new_err(format!(
                "n_ep: applies to mra3d only, not {name}"
            )));
        }
        None => builtin(name)
            .ok_or_else(|| PyValueError::new_err(format!("name: no built-in scenario {name:?}")))?
            .map_err(value_error)?,
    };
    Ok(PyScenario { inner })
}

/// One region: the polytope `{x : A x <= b}` and its MVIE `H(x) = 1 - (x-c)^T B (x-c)`.
#[pyclass(name = "Region", module = "safe_mra", frozen)]
struct PyRegion {
    a: Vec<Vec<f64>>,
    b: Vec<f64>,
    center: Vec<f64>,
    matrix: Vec<Vec<f64>>,
    seed: Vec<Vec<f64>>,
}

impl PyRegion {
    fn of<const D: usize>(r: &Region<D>) -> Self {
        let m = r.ellipsoid.matrix();
        PyRegion {
            a: r.polytope
                .normals
                .iter()
                .map(|n| n.iter().copied().collect())
                .collect(),
            b: r.polytope.offsets.clone(),
            center: r.ellipsoid.center().iter().copied().collect(),
            matrix: (0..D)
                .map(|i| (0..D).map(|j| m[(i, j)]).collect())
                .collect(),
            seed: r.seed.iter().map(|s| s.iter().copied().collect()).collect(),
        }
    }
}

#[pymethods]
impl PyRegion {
    /// Face normals, shape `(k, dim)`.
    #[getter(A)]
    fn a<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        PyArray2::from_vec2(py, &self.a).map_err(value_error)
    }
    /// Face offsets, shape `(k,)`.
    #[getter]
    fn b<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.b)
    }
    /// Ellipsoid centre `c`, shape `(dim,)`.
    #[getter]
    fn center<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.center)
    }
    /// Ellipsoid matrix `B`, shape `(dim, dim)`.
    #[getter]
    fn matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        PyArray2::from_vec2(py, &self.matrix).map_err(value_error)
    }
    /// The seed points, shape `(s, dim)`.
    #[getter]
    fn seed<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        PyArray2::from_vec2(py, &self.seed).map_err(value_error)
    }
    fn __repr__(&self) -> String {
        format!("Region(faces={}, center={:?})", self.b.len(), self.center)
    }
}

/// Inflates one obstacle-free region (IRIS with the exact MVIE) around `seed` (shape `(dim,)`,
/// or `(s, dim)` for several points whose hull must stay free) among `obstacles` (a list of
/// vertex arrays of shape `(k, dim)`, each its convex hull) in the box `[lower, upper]`,
/// keeping `radius` from every obstacle.
#[pyfunction]
#[pyo3(signature = (obstacles, seed, lower, upper, radius = 0.0))]
fn inflate_region(
    py: Python<'_>,
    obstacles: &Bound<'_, PyList>,
    seed: &Bound<'_, PyAny>,
    lower: &Bound<'_, PyAny>,
    upper: &Bound<'_, PyAny>,
    radius: f64,
) -> PyResult<PyRegion> {
    let lo = vec1(lower, "lower", None)?;
    match lo.len() {
        2 => inflate::<2>(py, obstacles, seed, &lo, upper, radius),
        3 => inflate::<3>(py, obstacles, seed, &lo, upper, radius),
        d => Err(PyValueError::new_err(format!(
            "lower: has shape ({d},); only 2D and 3D"
        ))),
    }
}

fn inflate<const D: usize>(
    py: Python<'_>,
    obstacles: &Bound<'_, PyList>,
    seed: &Bound<'_, PyAny>,
    lo: &[f64],
    upper: &Bound<'_, PyAny>,
    radius: f64,
) -> PyResult<PyRegion> {
    let hi = vec1(upper, "upper", Some(D))?;
    let radius = check_radius(radius)?;
    let mut scene = Scene::new(
        Vector::<D>::from_column_slice(lo),
        Vector::<D>::from_column_slice(&hi),
    )
    .map_err(value_error)?;
    for (i, o) in obstacles.iter().enumerate() {
        let (k, _, v) = mat2(&o, &format!("obstacles[{i}]"), None, Some(D))?;
        let pts = (0..k)
            .map(|r| Vector::<D>::from_column_slice(&v[r * D..(r + 1) * D]))
            .collect();
        scene
            .add_polytope(pts, &format!("obstacles[{i}]"))
            .map_err(value_error)?;
    }
    let seeds: Vec<Vector<D>> = if let Ok(p) = vec1(seed, "seed", Some(D)) {
        vec![Vector::<D>::from_column_slice(&p)]
    } else {
        let (k, _, v) = mat2(seed, "seed", None, Some(D)).map_err(|_| {
            PyValueError::new_err(format!("seed: expected shape ({D},) or (s, {D})"))
        })?;
        (0..k)
            .map(|r| Vector::<D>::from_column_slice(&v[r * D..(r + 1) * D]))
            .collect()
    };
    let settings = IrisSettings {
        margin: radius,
        ..Default::default()
    };
    let region = py
        .detach(|| Inflator::new().inflate(&scene, &seeds, &settings))
        .map_err(value_error)?;
    Ok(PyRegion::of(&region))
}

/// Regions from a point cloud, as FIRI and DecompUtil users build them: every point of `cloud`
/// (shape `(N, dim)`) is an occupied cube of side `voxel`; the cubes inside `[lower, upper]` are
/// merged into boxes once, and one region is inflated around each row of `seeds` (shape
/// `(s, dim)`), keeping `radius` from every box. Returns a list of `Region` (one per seed). The
/// GIL is released while the regions are built.
#[pyfunction]
#[pyo3(signature = (cloud, voxel, seeds, lower, upper, radius = 0.0))]
fn regions_from_cloud(
    py: Python<'_>,
    cloud: &Bound<'_, PyAny>,
    voxel: f64,
    seeds: &Bound<'_, PyAny>,
    lower: &Bound<'_, PyAny>,
    upper: &Bound<'_, PyAny>,
    radius: f64,
) -> PyResult<Vec<PyRegion>> {
    let lo = vec1(lower, "lower", None)?;
    match lo.len() {
        2 => cloud_regions::<2>(py, cloud, voxel, seeds, &lo, upper, radius),
        3 => cloud_regions::<3>(py, cloud, voxel, seeds, &lo, upper, radius),
        d => Err(PyValueError::new_err(format!(
            "lower: has shape ({d},); only 2D and 3D"
        ))),
    }
}

fn cloud_regions<const D: usize>(
    py: Python<'_>,
    cloud: &Bound<'_, PyAny>,
    voxel: f64,
    seeds: &Bound<'_, PyAny>,
    lo: &[f64],
    upper: &Bound<'_, PyAny>,
    radius: f64,
) -> PyResult<Vec<PyRegion>> {
    let hi = vec1(upper, "upper", Some(D))?;
    let radius = check_radius(radius)?;
    let (n, _, v) = mat2(cloud, "cloud", None, Some(D))?;
    if n > safe_mra::scene::cloud::MAX_CLOUD_POINTS {
        return Err(PyValueError::new_err(format!(
            "cloud: {n} points; at most {}",
            safe_mra::scene::cloud::MAX_CLOUD_POINTS
        )));
    }
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "cloud: point {} is not finite",
            i / D
        )));
    }
    let (k, _, sv) = mat2(seeds, "seeds", None, Some(D))?;
    let lo = Vector::<D>::from_column_slice(lo);
    let hi = Vector::<D>::from_column_slice(&hi);
    let mut scene = Scene::new(lo, hi).map_err(value_error)?;
    let settings = IrisSettings {
        margin: radius,
        ..Default::default()
    };
    let regions = py.detach(|| -> Result<Vec<Region<D>>, String> {
        let points: Vec<[f64; 3]> = (0..n)
            .map(|r| {
                let mut p = [0.0; 3];
                p[..D].copy_from_slice(&v[r * D..(r + 1) * D]);
                p
            })
            .collect();
        let boxes = safe_mra::scene::voxel::cloud_boxes(&points, voxel, &lo, &hi)?;
        if boxes.len() > safe_mra::scenario::MAX_OBSTACLES {
            return Err(format!(
                "voxel: the cloud makes {} boxes; at most {} (use a larger voxel)",
                boxes.len(),
                safe_mra::scenario::MAX_OBSTACLES
            ));
        }
        for (a, b) in boxes {
            scene.add_box(a, b, "cloud").map_err(|e| e.to_string())?;
        }
        let mut inflator = Inflator::<D>::new();
        (0..k)
            .map(|r| {
                let seed = Vector::<D>::from_column_slice(&sv[r * D..(r + 1) * D]);
                inflator
                    .inflate(&scene, &[seed], &settings)
                    .map_err(|e| format!("seeds[{r}]: {e}"))
            })
            .collect()
    });
    Ok(regions
        .map_err(PyValueError::new_err)?
        .iter()
        .map(PyRegion::of)
        .collect())
}

/// A planned route (`plan`).
#[pyclass(name = "Plan", module = "safe_mra", frozen)]
struct PyPlan {
    regions: Vec<Py<PyRegion>>,
    route: Vec<usize>,
    waypoints: Vec<Vec<f64>>,
    safe_set: &'static str,
    fallback_reason: Option<String>,
}

#[pymethods]
impl PyPlan {
    /// Every region built (index 0 holds the start, 1 the goal).
    #[getter]
    fn regions(&self, py: Python<'_>) -> Vec<Py<PyRegion>> {
        self.regions.iter().map(|r| r.clone_ref(py)).collect()
    }
    /// Region indices from start to goal.
    #[getter]
    fn route(&self) -> Vec<usize> {
        self.route.clone()
    }
    /// Transition states (eq. 8), then the goal: one configuration `q` per route region.
    #[getter]
    fn waypoints<'py>(&self, py: Python<'py>) -> Vec<Bound<'py, PyArray1<f64>>> {
        self.waypoints
            .iter()
            .map(|w| PyArray1::from_slice(py, w))
            .collect()
    }
    /// `ellipsoid` or `polytope`.
    #[getter]
    fn safe_set(&self) -> &'static str {
        self.safe_set
    }
    /// With `auto`: why ellipsoids gave no route, when polytopes were used.
    #[getter]
    fn fallback_reason(&self) -> Option<String> {
        self.fallback_reason.clone()
    }
}

fn plan_of<const D: usize>(py: Python<'_>, p: &Plan<D>) -> PyResult<PyPlan> {
    Ok(PyPlan {
        regions: p
            .regions
            .iter()
            .map(|r| Py::new(py, PyRegion::of(r)))
            .collect::<PyResult<_>>()?,
        route: p.route.clone(),
        waypoints: p.waypoints.iter().map(q_of).collect(),
        safe_set: p.safe_set.name(),
        fallback_reason: p.fallback.as_ref().map(|e| e.to_string()),
    })
}

/// Regions, route and transition states of a scenario (the GIL is released meanwhile).
#[pyfunction]
fn plan(py: Python<'_>, scenario: &PyScenario) -> PyResult<PyPlan> {
    match &scenario.inner {
        Scenario::D2(p) => {
            let plan = py.detach(|| plan_problem(p)).map_err(value_error)?;
            plan_of(py, &plan)
        }
        Scenario::D3(p) => {
            let plan = py.detach(|| plan_problem(p)).map_err(value_error)?;
            plan_of(py, &plan)
        }
    }
}

/// The recorded steps of a run.
#[pyclass(name = "Trajectory", module = "safe_mra", frozen)]
struct PyTrajectory {
    t: Vec<f64>,
    q: Vec<Vec<f64>>,
    points: Vec<Vec<Vec<f64>>>,
    u: Vec<Vec<f64>>,
}

#[pymethods]
impl PyTrajectory {
    /// Time of each step (s), shape `(steps,)`.
    #[getter]
    fn t<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.t)
    }
    /// Configurations, shape `(steps, n_q)`.
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        PyArray2::from_vec2(py, &self.q).map_err(value_error)
    }
    /// Edge points, shape `(steps, n_ep, dim)`.
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<f64>>> {
        PyArray3::from_vec3(py, &self.points).map_err(value_error)
    }
    /// Applied inputs, shape `(steps, m)` (zero at step 0).
    #[getter]
    fn u<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        PyArray2::from_vec2(py, &self.u).map_err(value_error)
    }
    fn __len__(&self) -> usize {
        self.t.len()
    }
}

/// What `run` returns.
#[pyclass(name = "RunOutput", module = "safe_mra", frozen)]
struct PyRunOutput {
    summary: Py<PyDict>,
    trajectory: Py<PyTrajectory>,
    plan: Py<PyPlan>,
}

#[pymethods]
impl PyRunOutput {
    /// The same keys and values as `summary.json`.
    #[getter]
    fn summary(&self, py: Python<'_>) -> Py<PyDict> {
        self.summary.clone_ref(py)
    }
    /// The recorded steps.
    #[getter]
    fn trajectory(&self, py: Python<'_>) -> Py<PyTrajectory> {
        self.trajectory.clone_ref(py)
    }
    /// The plan the run followed.
    #[getter]
    fn plan(&self, py: Python<'_>) -> Py<PyPlan> {
        self.plan.clone_ref(py)
    }
}

/// JSON text into Python objects (through the standard json module).
fn json_to_py<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}

fn run_problem<const D: usize>(
    py: Python<'_>,
    p: &Problem<D>,
    out_dir: Option<PathBuf>,
    figures: bool,
) -> PyResult<PyRunOutput> {
    let t0 = Instant::now();
    let o: Outcome<D> = py
        .detach(|| execute(p, &mut |_, _| {}))
        .map_err(value_error)?;
    let summary = summary_of(p, &o, t0.elapsed().as_secs_f64());
    if let Some(dir) = &out_dir {
        let write = |name: &str, text: String| {
            std::fs::create_dir_all(dir)
                .and_then(|_| std::fs::write(dir.join(name), text))
                .map_err(|e| {
                    PyValueError::new_err(format!(
                        "{}: cannot write: {e}",
                        dir.join(name).display()
                    ))
                })
        };
        write(
            "summary.json",
            serde_json::to_string_pretty(&summary).map_err(value_error)? + "\n",
        )?;
        write(
            "regions.json",
            serde_json::to_string_pretty(&regions_json(&o.plan)).map_err(value_error)? + "\n",
        )?;
        write("trajectory.csv", trajectory_csv(p, &o.trajectory))?;
        if figures {
            py.detach(|| safe_mra::figures::write_all(dir, p, &o.plan, &o.trajectory))
                .map_err(value_error)?;
        }
    } else if figures {
        return Err(PyValueError::new_err(
            "figures: need an out_dir to write them to",
        ));
    }
    let tr = &o.trajectory;
    let n = tr.n_ep;
    let m = tr.m;
    let traj = PyTrajectory {
        t: tr.t.clone(),
        q: (0..tr.len())
            .map(|s| {
                tr.base[s]
                    .iter()
                    .copied()
                    .chain(tr.joints_at(s).iter().copied())
                    .collect()
            })
            .collect(),
        points: (0..tr.len())
            .map(|s| {
                tr.points_at(s)
                    .iter()
                    .map(|p| p.iter().copied().collect())
                    .collect()
            })
            .collect(),
        u: (0..tr.len())
            .map(|s| tr.u[s * m..(s + 1) * m].to_vec())
            .collect(),
    };
    let _ = n;
    let summary_text = serde_json::to_string(&summary).map_err(value_error)?;
    let dict = json_to_py(py, &summary_text)?
        .cast_into::<PyDict>()?
        .unbind();
    Ok(PyRunOutput {
        summary: dict,
        trajectory: Py::new(py, traj)?,
        plan: Py::new(py, plan_of(py, &o.plan)?)?,
    })
}

/// Algorithm 1 with independent verification (the GIL is released meanwhile); with `out_dir`,
/// writes `summary.json`, `trajectory.csv`, `regions.json` (and the figures with `figures`).
#[pyfunction]
#[pyo3(signature = (scenario, out_dir = None, figures = false))]
fn run(
    py: Python<'_>,
    scenario: &PyScenario,
    out_dir: Option<PathBuf>,
    figures: bool,
) -> PyResult<PyRunOutput> {
    match &scenario.inner {
        Scenario::D2(p) => run_problem(py, p, out_dir, figures),
        Scenario::D3(p) => run_problem(py, p, out_dir, figures),
    }
}

/// Does nothing: the cost of a call into the extension (for benchmarks).
#[pyfunction]
fn _noop() {}

#[pymodule]
fn _safe_mra(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyRobot>()?;
    m.add_class::<PySafetyFilter>()?;
    m.add_class::<PyFilterResult>()?;
    m.add_class::<PyScenario>()?;
    m.add_class::<PyRegion>()?;
    m.add_class::<PyPlan>()?;
    m.add_class::<PyTrajectory>()?;
    m.add_class::<PyRunOutput>()?;
    m.add_function(wrap_pyfunction!(load_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(builtin_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(inflate_region, m)?)?;
    m.add_function(wrap_pyfunction!(regions_from_cloud, m)?)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(_noop, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
