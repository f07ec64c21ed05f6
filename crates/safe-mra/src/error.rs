//! The library's errors. Bad input is [`Error::Invalid`] (naming the field), a bad call of the
//! control step is [`Error::Filter`], and a planning stage that cannot succeed is
//! [`Error::Plan`] with a [`PlanError`] that says where, why and what to change. Every
//! `Display` is a complete sentence for a user.

use std::fmt;

/// A point, for messages.
fn pt(p: &[f64]) -> String {
    let parts: Vec<String> = p.iter().map(|v| format!("{v:.3}")).collect();
    format!("({})", parts.join(", "))
}

/// Why a filter call was rejected (its inputs, not its QP: an infeasible QP is a status).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FilterError {
    /// The filter's buffers were sized for another robot.
    #[error("robot: the filter was built for a different robot")]
    WrongRobot,
    /// A slice has the wrong length.
    #[error("{what}: has {got} entries, expected {expected}")]
    Length {
        /// Which argument.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The length needed.
        expected: usize,
    },
    /// A number is NaN or infinite.
    #[error("{what}[{index}]: must be a finite number")]
    NotFinite {
        /// Which argument.
        what: &'static str,
        /// The entry.
        index: usize,
    },
    /// `alpha` is not a positive finite number.
    #[error("alpha: must be a positive finite number, got {0}")]
    Alpha(f64),
    /// The barrier margin is negative or not finite.
    #[error("margin: must be a finite number >= 0, got {0}")]
    Margin(f64),
    /// A weight is not a positive finite number.
    #[error("weights[{0}]: must be a positive finite number")]
    Weight(usize),
    /// A bound is NaN, or a lower bound is `+inf` or an upper one `-inf`.
    #[error("{what}[{index}]: {problem}")]
    Bound {
        /// `lower` or `upper`.
        what: &'static str,
        /// The entry.
        index: usize,
        /// What is wrong.
        problem: &'static str,
    },
    /// `lower[i] > upper[i]`.
    #[error("lower[{index}]: exceeds upper[{index}] ({lower} > {upper})")]
    Inverted {
        /// The entry.
        index: usize,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
}

/// Why planning failed.
#[derive(Clone, Debug, PartialEq)]
pub enum PlanError {
    /// A seed point is inside an obstacle (or within the link radius of one), or outside the
    /// workspace.
    SeedNotFree {
        /// `regions.seeds[i]`, or `None` for an automatic seed.
        index: Option<usize>,
        /// The seed.
        point: Vec<f64>,
        /// What it hits.
        why: String,
    },
    /// Region inflation failed numerically (a closest-point QP or the MVIE).
    Inflation(String),
    /// The start or goal configuration does not fit inside an obstacle-free ellipsoid.
    ArmDoesNotFit {
        /// `start` or `goal`.
        what: &'static str,
        /// The edge point (1-based) with no room, and where it is.
        point: Option<(usize, Vec<f64>)>,
        /// The clearance every region keeps from the obstacles (the regions' margin, the smallest body radius).
        radius: f64,
    },
    /// With explicit seeds, the start's region does not connect to the goal's.
    NoRoute {
        /// Regions the start reaches.
        reached: usize,
        /// Regions built.
        regions: usize,
    },
    /// No collision-free path of the base exists on the finest grid tried.
    Unreachable {
        /// Start of the base path.
        from: Vec<f64>,
        /// Its end.
        to: Vec<f64>,
        /// Grid cells along the longest axis (finest grid tried).
        cells: usize,
        /// The widest corridor's narrowest clearance (m) and where it is, if any corridor
        /// connects start and goal at all.
        narrowest: Option<(f64, Vec<f64>)>,
        /// The clearance the arm needs (its radius).
        needed: f64,
    },
    /// Consecutive regions along the base path never came to share a pose of the whole arm.
    Gap {
        /// The last place reached.
        from: Vec<f64>,
        /// The next one, not reached.
        to: Vec<f64>,
        /// The transition margin asked of every edge point.
        margin: f64,
        /// Regions built.
        regions: usize,
        /// The region budget.
        max_regions: usize,
        /// The narrowest clearance of the base path there (m).
        clearance: Option<f64>,
    },
    /// A transition state of the route could not be re-solved (should not happen: the
    /// graph's edge had a witness).
    NoTransition {
        /// Region indices.
        from: usize,
        /// Region indices.
        to: usize,
    },
    /// The configuration-space route failed: a start or goal that is not free, no path
    /// within the planner's budget, or a body whose sweep no region could hold.
    Cspace(String),
    /// `auto` tried both kinds of safe sets.
    BothSafeSets {
        /// With ellipsoids.
        ellipsoid: Box<PlanError>,
        /// With polytopes.
        polytope: Box<PlanError>,
    },
}

impl PlanError {
    /// The planning stage that failed (`regions`, `route`, `transition`).
    pub fn stage(&self) -> &'static str {
        match self {
            PlanError::SeedNotFree { .. } | PlanError::Inflation(_) => "regions",
            PlanError::NoTransition { .. } => "transition",
            PlanError::BothSafeSets { polytope, .. } => polytope.stage(),
            _ => "route",
        }
    }
}

impl fmt::Display for PlanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlanError::SeedNotFree { index, point, why } => match index {
                Some(i) => write!(f, "regions.seeds[{i}] at {} is not free: {why}", pt(point)),
                None => write!(f, "seed {} is not free: {why}", pt(point)),
            },
            PlanError::Inflation(m) => write!(f, "{m}"),
            PlanError::Cspace(m) => write!(f, "configuration-space route: {m}"),
            PlanError::ArmDoesNotFit {
                what,
                point,
                radius,
            } => match point {
                Some((i, p)) => write!(
                    f,
                    "the {what} configuration does not fit inside an obstacle-free ellipsoid \
                     kept {radius} m (the regions' margin, the smallest body radius) from every obstacle (edge point \
                     {i} at {} has no room); move it away from the obstacles or set [regions] \
                     safe_set = \"polytope\"",
                    pt(p)
                ),
                None => write!(
                    f,
                    "the {what} configuration does not fit inside an obstacle-free ellipsoid \
                     kept {radius} m (the regions' margin, the smallest body radius) from every obstacle; move it \
                     away from the obstacles or set [regions] safe_set = \"polytope\""
                ),
            },
            PlanError::NoRoute { reached, regions } => write!(
                f,
                "no route from the start region to the goal region: the start reaches {reached} \
                 of {regions} regions; add seeds where consecutive regions cannot both hold the \
                 arm, or omit `seeds` for automatic seeding"
            ),
            PlanError::Unreachable {
                from,
                to,
                cells,
                narrowest,
                needed,
            } => {
                write!(
                    f,
                    "the goal is unreachable: no collision-free path of the base from {} to {} \
                     on a grid of {cells} cells per axis",
                    pt(from),
                    pt(to)
                )?;
                match narrowest {
                    Some((c, at)) => write!(
                        f,
                        "; the widest corridor narrows to a clearance of {c:.3} m at {} but the \
                         arm needs more than {needed:.3} m (its radius) plus half a grid cell; \
                         set [regions] grid_cells higher or give [regions] seeds through it",
                        pt(at)
                    ),
                    None => write!(f, "; the start and goal are in separate free components"),
                }
            }
            PlanError::Gap {
                from,
                to,
                margin,
                regions,
                max_regions,
                clearance,
            } => {
                if from == to {
                    // the gap is at the very start: name it as such, not "between p and p"
                    write!(
                        f,
                        "no route: the arm cannot leave its start configuration at {} (no region \
                         grown along the base path there shares a pose with the start's region \
                         that holds the whole arm with margin {margin}",
                        pt(from)
                    )?;
                } else {
                    write!(
                        f,
                        "no route: the arm cannot pass between {} and {} (consecutive regions \
                         there cannot both hold the whole arm with margin {margin}",
                        pt(from),
                        pt(to)
                    )?;
                }
                if let Some(c) = clearance {
                    write!(f, "; the base path's clearance there is {c:.3} m")?;
                }
                write!(f, "; {regions} regions built")?;
                if *regions >= *max_regions {
                    write!(
                        f,
                        ", the budget: raise [regions] max_regions above {max_regions}"
                    )?;
                } else {
                    write!(
                        f,
                        "; try [regions] seeds through the passage or safe_set = \"polytope\""
                    )?;
                }
                write!(f, ")")
            }
            PlanError::NoTransition { from, to } => {
                write!(f, "no transition state between regions {from} and {to}")
            }
            PlanError::BothSafeSets {
                ellipsoid,
                polytope,
            } => write!(
                f,
                "with ellipsoid safe sets: {ellipsoid}; with polytope safe sets: {polytope}"
            ),
        }
    }
}

/// An error a user can cause (bad input) or a planning stage that provably cannot succeed.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A value is malformed: `field` names it (a JSON/TOML path such as `robot.links[2]`).
    Invalid {
        /// Where the bad value is.
        field: String,
        /// What is wrong with it.
        problem: String,
    },
    /// A call of the safety filter was malformed.
    Filter(FilterError),
    /// A planning stage found no solution.
    Plan(PlanError),
}

impl Error {
    /// Shorthand for [`Error::Invalid`].
    pub fn invalid(field: impl Into<String>, problem: impl Into<String>) -> Self {
        Error::Invalid {
            field: field.into(),
            problem: problem.into(),
        }
    }

    /// The same error with `prefix.` put before its field (for nested input).
    pub fn within(self, prefix: &str) -> Self {
        match self {
            Error::Invalid { field, problem } => {
                let field = if field.is_empty() {
                    prefix.to_string()
                } else if field.starts_with('[') {
                    format!("{prefix}{field}")
                } else {
                    format!("{prefix}.{field}")
                };
                Error::Invalid { field, problem }
            }
            other => other,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            // a problem of the whole input (no field) reads as the problem alone
            Error::Invalid { field, problem } if field.is_empty() => write!(f, "{problem}"),
            Error::Invalid { field, problem } => write!(f, "{field}: {problem}"),
            Error::Filter(e) => write!(f, "{e}"),
            Error::Plan(e) => write!(f, "{}: {e}", e.stage()),
        }
    }
}

impl std::error::Error for Error {}

impl From<FilterError> for Error {
    fn from(e: FilterError) -> Self {
        Error::Filter(e)
    }
}

impl From<PlanError> for Error {
    fn from(e: PlanError) -> Self {
        Error::Plan(e)
    }
}

/// Result with the library's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that every entry of `v` is finite.
pub fn check_finite(field: &str, v: &[f64]) -> Result<()> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(Error::invalid(
            format!("{field}[{i}]"),
            "must be a finite number",
        )),
        None => Ok(()),
    }
}

/// Checks `v.len() == n`.
pub fn check_len(field: &str, got: usize, n: usize) -> Result<()> {
    if got != n {
        Err(Error::invalid(
            field,
            format!("has {got} entries, expected {n}"),
        ))
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod message_tests {
    use super::*;

    /// The gap at the very start was named "between (1.0, 2.5, 0.85) and (1.0, 2.5, 0.85)";
    /// the margin refusing a pose (the regions' margin, the smallest body radius) was never named.
    #[test]
    fn a_gap_at_the_start_and_the_refusing_radius_are_named() {
        let gap = |to: Vec<f64>| {
            PlanError::Gap {
                from: vec![1.0, 2.5, 0.85],
                to,
                margin: 0.01,
                regions: 3,
                max_regions: 400,
                clearance: None,
            }
            .to_string()
        };
        let at_start = gap(vec![1.0, 2.5, 0.85]);
        assert!(!at_start.contains("between"), "{at_start}");
        assert!(
            at_start.contains("cannot leave its start configuration"),
            "{at_start}"
        );
        assert!(gap(vec![2.0, 2.5, 0.85]).contains("between"));
        let fit = PlanError::ArmDoesNotFit {
            what: "start",
            point: None,
            radius: 0.35,
        }
        .to_string();
        assert!(
            fit.contains("0.35 m (the regions' margin, the smallest body radius)"),
            "{fit}"
        );
    }
}
