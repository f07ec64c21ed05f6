//! The same problem solved by Clarabel (an interior-point conic solver), as an independent
//! oracle for tests and a peer for benchmarks. Enabled by the `reference` feature.

use crate::Problem;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};

/// Outcome of a reference solve.
#[derive(Clone, Debug)]
pub struct Reference {
    /// `Some(u)` when Clarabel reports the problem solved, `None` otherwise.
    pub solution: Option<Vec<f64>>,
    /// Clarabel proved the problem (primal) infeasible.
    pub infeasible: bool,
    /// Objective `1/2 (u-K)^T W (u-K)` at the solution.
    pub objective: f64,
    /// Clarabel's own status, for messages.
    pub status: String,
}

/// Solves `problem` with Clarabel at tight tolerances.
///
/// The objective is expanded as `1/2 u^T W u - (W K)^T u + const`, the constraints `A u >= b`
/// and bounds as `-A u + s = -b, s >= 0`.
pub fn solve(problem: &Problem<'_>) -> Reference {
    let n = problem.n();
    let m = problem.m();
    let w: Vec<f64> = match problem.weights {
        Some(w) => w.to_vec(),
        None => vec![1.0; n],
    };
    let p = CscMatrix::new_from_triplets(n, n, (0..n).collect(), (0..n).collect(), w.clone());
    let q: Vec<f64> = (0..n).map(|i| -w[i] * problem.target[i]).collect();
    let (mut ri, mut ci, mut vals, mut rhs) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut row = 0;
    for r in 0..m {
        for c in 0..n {
            let v = problem.a[r * n + c];
            if v != 0.0 {
                ri.push(row);
                ci.push(c);
                vals.push(-v);
            }
        }
        rhs.push(-problem.b[r]);
        row += 1;
    }
    for c in 0..n {
        if let Some(lo) = problem.lower
            && lo[c].is_finite()
        {
            ri.push(row);
            ci.push(c);
            vals.push(-1.0);
            rhs.push(-lo[c]);
            row += 1;
        }
        if let Some(hi) = problem.upper
            && hi[c].is_finite()
        {
            ri.push(row);
            ci.push(c);
            vals.push(1.0);
            rhs.push(hi[c]);
            row += 1;
        }
    }
    let a = CscMatrix::new_from_triplets(row, n, ri, ci, vals);
    let cones = [NonnegativeConeT(row)];
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .tol_gap_abs(1e-11)
        .tol_gap_rel(1e-11)
        .tol_feas(1e-11)
        .tol_ktratio(1e-9)
        .max_iter(200)
        .build()
        .expect("valid Clarabel settings");
    let mut solver = match DefaultSolver::new(&p, &q, &a, &rhs, &cones, settings) {
        Ok(s) => s,
        Err(e) => {
            return Reference {
                solution: None,
                infeasible: false,
                objective: f64::NAN,
                status: format!("{e:?}"),
            };
        }
    };
    solver.solve();
    let status = solver.solution.status;
    let x = solver.solution.x.clone();
    let objective = 0.5
        * (0..n)
            .map(|i| w[i] * (x[i] - problem.target[i]).powi(2))
            .sum::<f64>();
    let solved = matches!(status, SolverStatus::Solved | SolverStatus::AlmostSolved);
    Reference {
        solution: if solved { Some(x) } else { None },
        infeasible: matches!(
            status,
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible
        ),
        objective,
        status: format!("{status:?}"),
    }
}
