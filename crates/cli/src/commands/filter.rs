//! `safe-mra filter`: one MRA CBF-QP per JSON object.

use crate::io::{CliError, CliResult, read_input};
use safe_mra::control::{FilterParams, SafetyFilter};
use safe_mra::error::{Error, check_finite, check_len};
use safe_mra::geometry::{Ellipsoid, Matrix, Vector};
use safe_mra::kinematics::{Config, Kinematics, Robot};
use safe_mra::mra_qp::Status;
use safe_mra::scenario::RobotSpec;
use serde::{Deserialize, Serialize};
use std::process::ExitCode;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Request {
    robot: RobotSpec,
    base: Vec<f64>,
    angles: Vec<f64>,
    ellipsoid: EllipsoidSpec,
    nominal: Vec<f64>,
    #[serde(default = "one")]
    alpha: f64,
    #[serde(default)]
    weights: Option<Vec<f64>>,
    #[serde(default)]
    lower: Option<Vec<f64>>,
    #[serde(default)]
    upper: Option<Vec<f64>>,
}

fn one() -> f64 {
    1.0
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct EllipsoidSpec {
    center: Vec<f64>,
    matrix: Vec<Vec<f64>>,
}

/// One answer.
#[derive(Serialize)]
pub struct Response {
    u: Vec<f64>,
    status: &'static str,
    barrier: Vec<f64>,
    active: Vec<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    infeasible_constraint: Option<String>,
}

/// The status as JSON spells it.
pub fn status_name(s: &Status) -> &'static str {
    match s {
        Status::Optimal => "optimal",
        Status::Infeasible { .. } => "infeasible",
        Status::IterationLimit => "iteration_limit",
        Status::NumericalFailure => "numerical_failure",
    }
}

pub fn run(input: &str) -> CliResult<ExitCode> {
    let text = read_input(input)?;
    let name = if input == "-" { "<stdin>" } else { input };
    let value: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| CliError(format!("{name}: malformed JSON: {e}")))?;
    let out = match value {
        serde_json::Value::Array(items) => {
            let mut all = Vec::with_capacity(items.len());
            for (i, item) in items.into_iter().enumerate() {
                all.push(
                    solve_value(item).map_err(|e| CliError(format!("{name}: [{i}].{}", e.0)))?,
                );
            }
            serde_json::to_string(&all)
        }
        item => serde_json::to_string(
            &solve_value(item).map_err(|e| CliError(format!("{name}: {}", e.0)))?,
        ),
    };
    println!("{}", out.expect("serializable"));
    Ok(ExitCode::SUCCESS)
}

fn solve_value(v: serde_json::Value) -> CliResult<Response> {
    let req: Request =
        serde_json::from_value(v).map_err(|e| CliError(format!("invalid request: {e}")))?;
    let dim = req.robot.natural_dimension().unwrap_or(req.base.len());
    Ok(match dim {
        2 => solve::<2>(&req)?,
        3 => solve::<3>(&req)?,
        d => {
            return Err(Error::invalid(
                "base",
                format!("a {d}D base; only 2D and 3D are supported"),
            )
            .into());
        }
    })
}

/// Parses `center` and `matrix` into an ellipsoid of dimension `D`.
pub fn parse_ellipsoid<const D: usize>(
    center: &[f64],
    matrix: &[Vec<f64>],
    field: &str,
) -> Result<Ellipsoid<D>, Error> {
    check_len(&format!("{field}.center"), center.len(), D)?;
    check_finite(&format!("{field}.center"), center)?;
    check_len(&format!("{field}.matrix"), matrix.len(), D)?;
    let mut m = Matrix::<D>::zeros();
    for (i, row) in matrix.iter().enumerate() {
        check_len(&format!("{field}.matrix[{i}]"), row.len(), D)?;
        check_finite(&format!("{field}.matrix[{i}]"), row)?;
        for j in 0..D {
            m[(i, j)] = row[j];
        }
    }
    Ellipsoid::new(Vector::<D>::from_column_slice(center), m).map_err(|e| e.within(field))
}

fn solve<const D: usize>(req: &Request) -> Result<Response, Error> {
    let robot: Robot = req.robot.build(D)?;
    let n = Kinematics::<D>::edge_points(&robot);
    let m = Kinematics::<D>::inputs(&robot);
    check_len("base", req.base.len(), D)?;
    check_finite("base", &req.base)?;
    check_len("angles", req.angles.len(), n - 1)?;
    check_finite("angles", &req.angles)?;
    check_len("nominal", req.nominal.len(), m)?;
    check_finite("nominal", &req.nominal)?;
    if !(req.alpha > 0.0 && req.alpha.is_finite()) {
        return Err(Error::invalid("alpha", "must be a positive finite number"));
    }
    for (name, v) in [
        ("weights", &req.weights),
        ("lower", &req.lower),
        ("upper", &req.upper),
    ] {
        if let Some(v) = v {
            check_len(name, v.len(), m)?;
            if v.iter().any(|x| x.is_nan()) {
                return Err(Error::invalid(name, "contains NaN"));
            }
        }
    }
    let ell = parse_ellipsoid::<D>(&req.ellipsoid.center, &req.ellipsoid.matrix, "ellipsoid")?;
    let q = Config::new(
        Vector::<D>::from_column_slice(&req.base),
        req.angles.clone(),
    );
    let mut filter = SafetyFilter::new(&robot);
    let params = FilterParams {
        alpha: req.alpha,
        weights: req.weights.as_deref(),
        lower: req.lower.as_deref(),
        upper: req.upper.as_deref(),
    };
    let out = filter.filter(&robot, &q, &ell, &req.nominal, &params)?;
    Ok(Response {
        u: out.u.to_vec(),
        status: status_name(&out.status),
        barrier: out.barrier.to_vec(),
        active: out.active.to_vec(),
        infeasible_constraint: match out.status {
            Status::Infeasible { constraint } => Some(constraint.to_string()),
            _ => None,
        },
    })
}
