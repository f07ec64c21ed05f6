//! Deadlock detection and recovery.
//!
//! The CBF-QP can block the nominal motion for good (the filter's optimum is a standstill away
//! from the waypoint). [`Stall`] watches the distance to the current aim; when it has not
//! improved for a window of steps, the arm is stalled. Recovery then aims at an intermediate
//! configuration inside the current safe set: a few feasible sequential-QP steps from the
//! current configuration towards the waypoint (the transition-state solver of eq. 8 with the
//! current set alone). Each stall and recovery is counted.

use crate::geometry::SafeSet;
use crate::kinematics::{Config, Kinematics};
use crate::transition::{TransitionSettings, TransitionSolver};

/// Settings of the detour solver: few iterations, small margin.
const DETOUR: TransitionSettings = TransitionSettings {
    margin: 0.01,
    max_iterations: 6,
    trust: 0.3,
};

/// A detour must move some coordinate by more than this to count (m or rad).
const MIN_DETOUR: f64 = 1e-3;

/// Relative improvement of the distance to the aim that resets the stall window.
const PROGRESS: f64 = 1e-4;

/// The stall detector.
#[derive(Clone, Debug)]
pub(crate) struct Stall {
    best: f64,
    since_best: usize,
    window: usize,
}

impl Stall {
    /// A detector that fires after `window` steps without progress.
    pub(crate) fn new(window: usize) -> Self {
        Stall {
            best: f64::INFINITY,
            since_best: 0,
            window,
        }
    }

    /// Forgets the progress so far (a new aim).
    pub(crate) fn reset(&mut self) {
        self.best = f64::INFINITY;
        self.since_best = 0;
    }

    /// Feeds the current distance to the aim; true when the arm is stalled.
    pub(crate) fn update(&mut self, distance: f64) -> bool {
        if distance < self.best * (1.0 - PROGRESS) - 1e-9 {
            self.best = distance;
            self.since_best = 0;
        } else {
            self.since_best += 1;
        }
        if self.since_best >= self.window {
            self.reset();
            true
        } else {
            false
        }
    }
}

/// A detour configuration inside `set` towards `target`, or `None` if the solver cannot move
/// the arm.
pub(crate) fn detour<const D: usize, S: SafeSet<D>>(
    solver: &mut TransitionSolver<D>,
    robot: &impl Kinematics<D>,
    set: &S,
    target: &Config<D>,
    q: &Config<D>,
) -> Option<Config<D>> {
    let sets = [set];
    let d = solver.solve(robot, &sets, target, q, &DETOUR).ok()?;
    let moved = robot
        .base_axes()
        .iter()
        .any(|&ax| (d.base[ax] - q.base[ax]).abs() > MIN_DETOUR)
        || d.joints
            .iter()
            .zip(&q.joints)
            .any(|(a, b)| (a - b).abs() > MIN_DETOUR);
    moved.then_some(d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stall_fires_after_a_window_without_progress() {
        let mut s = Stall::new(5);
        assert!(!s.update(1.0));
        for _ in 0..4 {
            assert!(!s.update(1.0));
        }
        assert!(s.update(1.0));
        // progress resets it
        let mut s = Stall::new(3);
        for k in 0..10 {
            assert!(!s.update(1.0 - 0.01 * k as f64));
        }
    }
}
