//! Transition states (paper eq. 8): a whole-arm configuration inside the intersection of
//! consecutive ellipsoids.
//!
//! The paper prints `argmax 1/2 |X_{k+1} - X_k|^2`; maximizing the distance would throw the arm
//! to the far side of the intersection (and is unbounded without the constraint), which is at
//! odds with the aim of a short motion. We read it as the closest such configuration:
//!
//! ```text
//! X_{k+1} = argmin 1/2 |q - X_k|^2   s.t.  H_k(x_i(q)) >= margin, H_{k+1}(x_i(q)) >= margin  for all i
//! ```
//!
//! in input coordinates (driven base axes and joint coordinates, differences of unbounded angles
//! wrapped), with every joint inside its position limits. The constraints are nonlinear in `q`; the problem is solved by sequential QP with the project's QP
//! solver and a trust region. Phase 1 maximizes the smallest barrier value until every edge point
//! has `margin`; phase 2 then moves towards the reference while every accepted iterate stays
//! feasible, so the result is always a certified transition state. Failure is reported with the
//! best barrier value reached, never hidden.

use crate::control::SelfCollision;
use crate::geometry::SafeSet;
use crate::kinematics::{BaseDrive, Config, KinState, Kinematics, wrap_angle};
use mra_qp::{Problem, QpWorkspace, Status};

/// Settings of the transition-state solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransitionSettings {
    /// Required barrier value `H >= margin` at every edge point in both ellipsoids.
    pub margin: f64,
    /// Sequential-QP iterations at most (per phase).
    pub max_iterations: usize,
    /// Initial trust-region half-width in input coordinates (metres / radians).
    pub trust: f64,
}

impl Default for TransitionSettings {
    fn default() -> Self {
        TransitionSettings {
            margin: 0.02,
            max_iterations: 300,
            trust: 0.3,
        }
    }
}

/// Why no transition state was found.
#[derive(Clone, Debug, PartialEq)]
pub struct NoTransition {
    /// The best smallest barrier value reached (negative: some edge point stays outside).
    pub best_barrier: f64,
}

/// Reusable buffers of the solver.
#[derive(Clone, Debug)]
pub struct TransitionSolver<const D: usize> {
    kin: KinState<D>,
    qp: QpWorkspace,
    a: Vec<f64>,
    b: Vec<f64>,
    target: Vec<f64>,
    weights: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    step: Vec<f64>,
    pts: Vec<crate::geometry::Vector<D>>,
    /// Self-collision pairs every transition state keeps apart by the margin too (URDF robots:
    /// the pairs the controller keeps apart, so that it can reach the state).
    pub self_pairs: Option<SelfCollision<D>>,
    /// Added to the pairs' barriers so that `margin` asks [`SELF_MARGIN`] of them.
    self_offset: f64,
    /// The floor every transition state keeps the robot's points above (by 5 mm, as the
    /// self pairs), when the base stands on it.
    pub floor: Option<crate::control::Floor<D>>,
}

/// Self-collision pairs closer than this (m) are linearized in each SQP step.
const SELF_ACTIVATION: f64 = 0.1;
/// What transition states keep between self-collision pairs (m), instead of the safe sets'
/// margin: pairs start close (an arm folded at its side), and the filter only needs room.
const SELF_MARGIN: f64 = 0.001;
/// The first phase stops when its linearized step promises less than this rise of the
/// smallest barrier (m): a stationary point, from which shrinking the trust box finds nothing.
const STATIONARY: f64 = 1e-9;

impl<const D: usize> TransitionSolver<D> {
    /// Buffers for `robot`.
    pub fn new(robot: &impl Kinematics<D>) -> Self {
        let n = robot.edge_points();
        let m = robot.inputs();
        TransitionSolver {
            kin: KinState::new(n, m),
            qp: QpWorkspace::new(m + 1, 4 * n),
            a: Vec::new(),
            b: Vec::new(),
            target: vec![0.0; m + 1],
            weights: vec![1.0; m + 1],
            lo: vec![0.0; m + 1],
            hi: vec![0.0; m + 1],
            step: vec![0.0; m + 1],
            pts: vec![crate::geometry::Vector::<D>::zeros(); n],
            self_pairs: None,
            self_offset: 0.0,
            floor: None,
        }
    }

    /// The smallest barrier value over every edge point and ellipsoid at `q`, each point less
    /// the level that holds its own body ([`SafeSet::slack`] of [`Kinematics::point_radius`]).
    pub fn min_barrier<S: SafeSet<D>>(
        &mut self,
        robot: &impl Kinematics<D>,
        q: &Config<D>,
        ells: &[&S],
    ) -> f64 {
        use crate::geometry::min_or_nan;
        robot.positions(q, &mut self.pts);
        let mut h = f64::INFINITY;
        // NaN anywhere is NaN here: a search never takes such a state
        for e in ells {
            for (i, p) in self.pts.iter().enumerate() {
                h = min_or_nan(h, e.slack(p, robot.point_radius(i)));
            }
        }
        if let Some(sc) = &self.self_pairs {
            h = min_or_nan(h, sc.min_barrier(&self.pts) + self.self_offset);
        }
        if let Some(f) = &self.floor {
            h = min_or_nan(h, f.min_barrier(&self.pts) + self.self_offset);
        }
        h
    }

    /// Linearized constraints `H + grad H^T J delta >= rhs_shift (+ tau)` into `a`, `b`
    /// (with an extra column for tau when `with_tau`).
    fn linearize<S: SafeSet<D>>(
        &mut self,
        robot: &impl Kinematics<D>,
        q: &Config<D>,
        ells: &[&S],
        shift: f64,
        with_tau: bool,
    ) {
        robot.forward(q, &mut self.kin);
        let m = self.kin.inputs();
        let cols = if with_tau { m + 1 } else { m };
        self.a.clear();
        self.b.clear();
        for e in ells {
            for i in 0..self.kin.points.len() {
                let x = self.kin.points[i];
                let depth = e.barrier_margin(robot.point_radius(i));
                for k in 0..e.barriers() {
                    let g = e.gradient_at(k, &x);
                    for j in 0..m {
                        let mut v = 0.0;
                        for r in 0..D {
                            v += g[r] * self.kin.jac(i, r, j);
                        }
                        self.a.push(v);
                    }
                    if with_tau {
                        self.a.push(-1.0);
                    }
                    self.b.push(shift + depth - e.barrier_at(k, &x));
                }
            }
        }
        // self-collision pairs and floor rows near enough to matter within a step, linearized
        // the same way
        if let Some(mut sc) = self.self_pairs.take() {
            sc.activation = SELF_ACTIVATION;
            self.push_rows(&mut sc, shift, with_tau);
            self.self_pairs = Some(sc);
        }
        if let Some(mut f) = self.floor.take() {
            f.activation = SELF_ACTIVATION;
            self.push_rows(&mut f, shift, with_tau);
            self.floor = Some(f);
        }
        debug_assert_eq!(self.a.len(), cols * self.b.len());
    }

    /// The rows of `provider` at the linearized points: `h + offset + g^T J delta >= shift`.
    fn push_rows(
        &mut self,
        provider: &mut dyn crate::control::ConstraintProvider<D>,
        shift: f64,
        with_tau: bool,
    ) {
        let m = self.kin.inputs();
        if !provider.update(&self.kin.points) {
            return;
        }
        for k in 0..provider.rows() {
            let (_, h, terms) = provider.row(k);
            for j in 0..m {
                let mut v = 0.0;
                for t in terms {
                    for r in 0..D {
                        v += t.g[r] * self.kin.jac(t.point, r, j);
                    }
                }
                self.a.push(v);
            }
            if with_tau {
                self.a.push(-1.0);
            }
            self.b.push(shift - (h + self.self_offset));
        }
    }

    /// The step box: the trust region, intersected with the joints' position limits (so every
    /// iterate stays within them).
    fn trust_box(&mut self, robot: &impl Kinematics<D>, q: &Config<D>, n1: usize, trust: f64) {
        for j in 0..robot.inputs() {
            self.lo[j] = -trust;
            self.hi[j] = trust;
        }
        for j in 0..robot.joint_count() {
            let [lo, hi] = robot.joint_limits(j);
            self.lo[n1 + j] = self.lo[n1 + j].max(lo - q.joints[j]).min(0.0);
            self.hi[n1 + j] = self.hi[n1 + j].min(hi - q.joints[j]).max(0.0);
        }
    }

    /// Finds a configuration with every edge point inside all `ells` by `margin`, as close as the
    /// SQP can get to `reference`, starting from `init`.
    pub fn solve<S: SafeSet<D>>(
        &mut self,
        robot: &impl Kinematics<D>,
        ells: &[&S],
        reference: &Config<D>,
        init: &Config<D>,
        settings: &TransitionSettings,
    ) -> std::result::Result<Config<D>, NoTransition> {
        self.solve_path(robot, ells, reference, init, settings, None)
    }

    /// [`solve`](Self::solve), also recording every accepted iterate of the second phase into
    /// `path`: consecutive iterates are feasible and a trust region apart, so the list is a
    /// feasible path from the first feasible configuration towards `reference` (what deadlock
    /// recovery follows).
    pub fn solve_path<S: SafeSet<D>>(
        &mut self,
        robot: &impl Kinematics<D>,
        ells: &[&S],
        reference: &Config<D>,
        init: &Config<D>,
        settings: &TransitionSettings,
        mut path: Option<&mut Vec<Config<D>>>,
    ) -> std::result::Result<Config<D>, NoTransition> {
        // self-collision pairs cost many rows: solve without them first and keep that answer
        // when it already keeps every pair apart; otherwise go on from it with the pairs
        let Some(pairs) = self.self_pairs.take() else {
            return self.solve_sets(robot, ells, reference, init, settings, path);
        };
        let first = self.solve_sets(robot, ells, reference, init, settings, path.as_deref_mut());
        let from = match first {
            Ok(q) => {
                robot.positions(&q, &mut self.pts);
                if pairs.min_barrier(&self.pts) >= SELF_MARGIN {
                    self.self_pairs = Some(pairs);
                    return Ok(q);
                }
                q
            }
            Err(_) => init.clone(),
        };
        self.self_pairs = Some(pairs);
        if let Some(p) = path.as_deref_mut() {
            p.clear();
        }
        self.solve_sets(robot, ells, reference, &from, settings, path)
    }

    /// [`solve_path`](Self::solve_path) against the sets and, when `self_pairs` is set, the
    /// self-collision pairs in the same SQP.
    fn solve_sets<S: SafeSet<D>>(
        &mut self,
        robot: &impl Kinematics<D>,
        ells: &[&S],
        reference: &Config<D>,
        init: &Config<D>,
        settings: &TransitionSettings,
        mut path: Option<&mut Vec<Config<D>>>,
    ) -> std::result::Result<Config<D>, NoTransition> {
        let m = robot.inputs();
        let n1 = m - robot.joint_count();
        let mut q = init.clone();
        // the start must respect the joint limits for the limits to hold on every iterate
        for j in 0..robot.joint_count() {
            let [lo, hi] = robot.joint_limits(j);
            q.joints[j] = q.joints[j].clamp(lo, hi);
        }
        let mut trial = init.clone();
        let margin = settings.margin;
        self.self_offset = margin - SELF_MARGIN;
        // Phase 1: maximize tau = min barrier. Each QP of a phase is warm-started from the
        // last one's active set (hints of which rows to add first: the dual active-set method
        // is exact whichever violated row it adds, and consecutive linearizations mostly keep
        // their active rows); a phase starts afresh.
        self.qp.reset_warm_start();
        let mut h = self.min_barrier(robot, &q, ells);
        let mut trust = settings.trust;
        let mut it = 0;
        // `!(h >= margin)`: a NaN barrier is never feasible
        while !(h >= margin) {
            it += 1;
            if it > settings.max_iterations || trust < 1e-9 {
                return Err(NoTransition { best_barrier: h });
            }
            self.linearize(robot, &q, ells, 0.0, true);
            // variables (delta, tau): min eps/2 |delta|^2 + 1/2 (tau - (h + 1))^2
            for j in 0..m {
                self.target[j] = 0.0;
                self.weights[j] = 1e-4;
            }
            self.trust_box(robot, &q, n1, trust);
            self.target[m] = h + 1.0;
            self.weights[m] = 1.0;
            self.lo[m] = f64::NEG_INFINITY;
            self.hi[m] = f64::INFINITY;
            let p = Problem::new(&self.target[..m + 1], &self.a, &self.b)
                .with_weights(&self.weights[..m + 1])
                .with_bounds(&self.lo[..m + 1], &self.hi[..m + 1]);
            match self.qp.solve(&p, &mut self.step[..m + 1]) {
                Ok(Status::Optimal) => {}
                _ => return Err(NoTransition { best_barrier: h }),
            }
            // the linearized model offers no ascent inside the trust box: a stationary point
            // of the smallest barrier, below the margin (the iterations that shrank the trust
            // box to nothing after it were two thirds of a failed search, `bench --regrow
            // mobile_arm`)
            let predicted = self.step[m] - h;
            if !(predicted > STATIONARY) {
                return Err(NoTransition { best_barrier: h });
            }
            trial.copy_from(&q);
            robot.integrate(&mut trial, &self.step[..m], 1.0);
            let h_new = self.min_barrier(robot, &trial, ells);
            if h_new > h + 1e-12 {
                q.copy_from(&trial);
                if h_new - h > 0.5 * predicted {
                    trust = (trust * 2.0).min(10.0 * settings.trust);
                }
                h = h_new;
            } else {
                trust *= 0.3;
            }
        }
        // Phase 2: move towards the reference, staying feasible.
        self.qp.reset_warm_start();
        let mut trust = settings.trust;
        for _ in 0..settings.max_iterations {
            if trust < 1e-7 {
                break;
            }
            self.linearize(robot, &q, ells, margin, false);
            // target delta = reference - q (unbounded angles wrapped)
            match robot.base_drive() {
                BaseDrive::Axes => {
                    for (k, &ax) in robot.base_axes().iter().enumerate() {
                        self.target[k] = reference.base[ax] - q.base[ax];
                    }
                }
                // a unicycle moves its base along its heading (joint 0) only
                BaseDrive::Unicycle => {
                    let (s, c) = q.joints[0].sin_cos();
                    self.target[0] =
                        (reference.base[0] - q.base[0]) * c + (reference.base[1] - q.base[1]) * s;
                }
            }
            for j in 0..q.joints.len() {
                let d = reference.joints[j] - q.joints[j];
                self.target[n1 + j] = if robot.joint_wraps(j) {
                    wrap_angle(d)
                } else {
                    d
                };
            }
            let dist: f64 = self.target[..m].iter().map(|v| v * v).sum::<f64>().sqrt();
            if dist < 1e-9 {
                break;
            }
            self.trust_box(robot, &q, n1, trust);
            let p = Problem::new(&self.target[..m], &self.a, &self.b)
                .with_bounds(&self.lo[..m], &self.hi[..m]);
            match self.qp.solve(&p, &mut self.step[..m]) {
                Ok(Status::Optimal) => {}
                _ => {
                    trust *= 0.3;
                    continue;
                }
            }
            let len: f64 = self.step[..m].iter().map(|v| v * v).sum::<f64>().sqrt();
            if len < 1e-10 {
                break;
            }
            trial.copy_from(&q);
            robot.integrate(&mut trial, &self.step[..m], 1.0);
            if self.min_barrier(robot, &trial, ells) >= margin {
                q.copy_from(&trial);
                if let Some(p) = path.as_deref_mut() {
                    p.push(q.clone());
                }
                trust = (trust * 1.5).min(10.0 * settings.trust);
            } else {
                trust *= 0.3;
            }
        }
        Ok(q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Ellipsoid;
    use crate::kinematics::{Config, Rod};
    use nalgebra::{Matrix2, Vector2};

    /// A state with a NaN joint has no barrier: the search refuses it (before, the NaN point's
    /// slack was dropped by `f64::min`, the base's own slack passed the margin and the start
    /// came back as a transition state).
    #[test]
    fn a_nan_start_is_no_transition() {
        let rod = Rod::new(0.5).unwrap();
        let big = Ellipsoid::new(Vector2::new(0.0, 0.0), Matrix2::identity() * 0.25).unwrap();
        let sets = [&big, &big];
        let mut solver = TransitionSolver::new(&rod);
        let settings = TransitionSettings::default();
        let inside = Config::new(Vector2::new(0.1, 0.0), vec![0.3]);
        assert!(
            solver
                .solve(&rod, &sets, &inside, &inside, &settings)
                .is_ok()
        );
        let nan = Config::new(Vector2::new(0.1, 0.0), vec![f64::NAN]);
        assert!(solver.solve(&rod, &sets, &inside, &nan, &settings).is_err());
        assert!(solver.min_barrier(&rod, &nan, &sets).is_nan());
    }
}
