//! Deadlock detection and recovery.
//!
//! The CBF-QP can block the nominal motion for good (the filter's optimum is a standstill away
//! from the waypoint). [`Stall`] watches the distance to the current aim; when it has not
//! improved for a window of steps, the arm is stalled. Recovery then aims at an intermediate
//! configurations inside the current safe set: the feasible iterates of the transition-state
//! solver (eq. 8 with the current set alone) from the current configuration towards the
//! waypoint, a path on which every configuration keeps the whole arm inside (the straight
//! nominal motion may not: the set of arm configurations inside a convex set is not convex).
//! The arm follows them one after the other. Each stall and recovery is counted.

use crate::geometry::SafeSet;
use crate::kinematics::{Config, Kinematics};
use crate::transition::{TransitionSettings, TransitionSolver};

/// Settings of the detour solver: a small margin, enough iterations to get round.
const DETOUR: TransitionSettings = TransitionSettings {
    margin: 0.01,
    max_iterations: 60,
    trust: 0.3,
};

/// Detour configurations closer than this (largest coordinate change, m or rad) are merged.
const DETOUR_SPACING: f64 = 0.05;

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

/// Detour configurations inside `set` towards `target`, in the order to follow them (the
/// last one closest to the target), or `None` if the solver cannot move the arm.
pub(crate) fn detour<const D: usize, S: SafeSet<D>>(
    solver: &mut TransitionSolver<D>,
    robot: &impl Kinematics<D>,
    set: &S,
    target: &Config<D>,
    q: &Config<D>,
) -> Option<Vec<Config<D>>> {
    let sets = [set];
    let mut path = Vec::new();
    let end = solver
        .solve_path(robot, &sets, target, q, &DETOUR, Some(&mut path))
        .ok()?;
    let apart = |a: &Config<D>, b: &Config<D>| {
        robot
            .base_axes()
            .iter()
            .map(|&ax| (a.base[ax] - b.base[ax]).abs())
            .chain(a.joints.iter().zip(&b.joints).map(|(x, y)| (x - y).abs()))
            .fold(0.0, f64::max)
    };
    if apart(&end, q) <= MIN_DETOUR {
        return None;
    }
    let mut out: Vec<Config<D>> = Vec::new();
    for c in path {
        let last = out.last().unwrap_or(q);
        if apart(&c, last) >= DETOUR_SPACING {
            out.push(c);
        }
    }
    if out.last().is_none_or(|l| apart(l, &end) > 1e-12) {
        out.push(end);
    }
    Some(out)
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
