//! The constraints a full pass found violated, kept with their rows written down, so that the
//! next active-set iterates are checked against them first.
//!
//! A dual active-set method (Goldfarb and Idnani) stays exact whichever violated constraint
//! it adds: each addition raises the dual objective, and the solve ends only when *no*
//! constraint is violated. The most violated one is a heuristic for few iterations. Finding it
//! costs a pass over every row (for the MRA CBF-QP one velocity recursion and a dot per edge
//! point and barrier), and a cold control step adds 5-8 constraints, one pass each. The rows
//! violated at one iterate are mostly the rows violated at the next, so the filter keeps the
//! [`CAPACITY`] most violated rows of a full pass with their rows `a` (length m) and checks
//! them first (a dot of length m each). Only when none of them is violated does the next full
//! pass run, and that pass alone may say "optimal".
//!
//! The filter keeps only the safe set's rows and the limits here, not a provider's (self
//! pairs, moving obstacles), and none at all when a provider's row is the pass's most
//! violated. A provider's row is a sum over several points (costly to write down), and where
//! such rows lead (ten obstacles closing in from every side) many nearly parallel rows are
//! violated together: handing out one that is no longer the most violated cost active-set
//! iterations (9.4 to 12.3 per cold step on that scene) and more than the passes saved.

/// How many violated rows a full pass keeps.
pub(crate) const CAPACITY: usize = 6;

/// Up to [`CAPACITY`] constraints with their rows `a`, right-hand sides `b` and the slacks they
/// had in the pass that found them. Sized once for `m` inputs.
#[derive(Clone, Debug)]
pub(crate) struct Candidates<I> {
    m: usize,
    ids: Vec<I>,
    slack: Vec<f64>,
    /// whether `rows` and `b` hold entry `k` (filled after the pass)
    written: bool,
    /// (index, slack) of the least violated kept candidate, once [`CAPACITY`] are kept
    least: (usize, f64),
    /// candidates already handed to the solver: they are in its active set (or were, and a
    /// full pass finds them again), so they are not checked again
    taken: [bool; CAPACITY],
    rows: Vec<f64>,
    b: Vec<f64>,
}

/// Empty, holding nothing (what [`std::mem::take`] leaves behind; no allocation).
impl<I> Default for Candidates<I> {
    fn default() -> Self {
        Candidates {
            m: 0,
            ids: Vec::new(),
            slack: Vec::new(),
            written: false,
            least: (0, 0.0),
            taken: [false; CAPACITY],
            rows: Vec::new(),
            b: Vec::new(),
        }
    }
}

impl<I: Copy + PartialEq> Candidates<I> {
    /// Buffers for rows of length `m`.
    pub(crate) fn new(m: usize) -> Self {
        Candidates {
            m,
            ids: Vec::with_capacity(CAPACITY),
            slack: Vec::with_capacity(CAPACITY),
            written: false,
            least: (0, 0.0),
            taken: [false; CAPACITY],
            rows: vec![0.0; CAPACITY * m],
            b: vec![0.0; CAPACITY],
        }
    }

    /// Forgets every candidate (a new pass, or a new problem).
    pub(crate) fn clear(&mut self) {
        self.ids.clear();
        self.slack.clear();
        self.written = false;
        self.taken = [false; CAPACITY];
    }

    /// Offers constraint `id`, violated with slack `s < 0` in the current pass: it is kept if
    /// it is among the [`CAPACITY`] most violated so far (in no order; a full set replaces its
    /// least violated).
    /// Whether a constraint with slack `s` would be kept by [`offer`](Self::offer) (the test
    /// before the costlier ones).
    #[inline]
    pub(crate) fn would_keep(&self, s: f64) -> bool {
        self.ids.len() < CAPACITY || s < self.least.1
    }

    #[inline]
    pub(crate) fn offer(&mut self, id: I, s: f64) {
        if self.ids.len() < CAPACITY {
            self.ids.push(id);
            self.slack.push(s);
            if self.ids.len() == CAPACITY {
                self.find_least();
            }
        } else if s < self.least.1 {
            let at = self.least.0;
            self.ids[at] = id;
            self.slack[at] = s;
            self.find_least();
        }
    }

    /// `least`: the kept candidate with the largest slack.
    fn find_least(&mut self) {
        let mut least = (0, self.slack[0]);
        for (k, &t) in self.slack.iter().enumerate().skip(1) {
            if t > least.1 {
                least = (k, t);
            }
        }
        self.least = least;
    }

    /// Writes every kept candidate's row and right-hand side with `row(id, a)`; a candidate
    /// `row` does not know is dropped.
    pub(crate) fn write_rows(&mut self, mut row: impl FnMut(I, &mut [f64]) -> Option<f64>) {
        let m = self.m;
        let mut kept = 0;
        for k in 0..self.ids.len() {
            let id = self.ids[k];
            let (a, _) = self.rows[kept * m..].split_at_mut(m);
            if let Some(b) = row(id, a) {
                self.ids[kept] = id;
                self.b[kept] = b;
                kept += 1;
            }
        }
        self.ids.truncate(kept);
        self.slack.truncate(kept);
        self.written = true;
    }

    /// Marks candidate `id` as handed to the solver (the full pass's answer).
    pub(crate) fn take(&mut self, id: I) {
        if let Some(k) = self.ids.iter().position(|c| *c == id) {
            self.taken[k] = true;
        }
    }

    /// The most violated candidate at `u` not yet handed to the solver, by the same test as
    /// the full pass (`violated(a.u, b)`), with its slack `a.u - b`; it is marked taken. The
    /// candidates a full pass keeps are outside the active set, and each one handed out joins
    /// it, so no candidate checked here is active.
    pub(crate) fn most_violated(
        &mut self,
        u: &[f64],
        violated: impl Fn(f64, f64) -> bool,
    ) -> Option<(I, f64)> {
        if !self.written {
            return None;
        }
        let m = self.m;
        let mut worst: Option<(usize, f64)> = None;
        for k in 0..self.ids.len() {
            if self.taken[k] {
                continue;
            }
            let a = &self.rows[k * m..(k + 1) * m];
            let au: f64 = a.iter().zip(u).map(|(x, y)| x * y).sum();
            let b = self.b[k];
            let s = au - b;
            if violated(au, b) && worst.is_none_or(|w| s < w.1) {
                worst = Some((k, s));
            }
        }
        let (k, s) = worst?;
        self.taken[k] = true;
        Some((self.ids[k], s))
    }

    /// Copies candidate `id`'s row into `a` and returns its `b`, if it is kept.
    pub(crate) fn row(&self, id: I, a: &mut [f64]) -> Option<f64> {
        if !self.written {
            return None;
        }
        let k = self.ids.iter().position(|c| *c == id)?;
        let m = self.m;
        a[..m].copy_from_slice(&self.rows[k * m..(k + 1) * m]);
        Some(self.b[k])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_the_most_violated() {
        let mut c = Candidates::<usize>::new(2);
        for (id, s) in [(0, -1.0), (1, -5.0), (2, -0.5), (3, -3.0), (4, -2.0)] {
            c.offer(id, s);
        }
        for id in 5..20 {
            c.offer(id, -10.0 - id as f64);
        }
        assert_eq!(c.ids.len(), CAPACITY);
        // the most violated: ids 19 down
        let mut kept = c.ids.clone();
        kept.sort();
        assert_eq!(kept, (20 - CAPACITY..20).collect::<Vec<_>>());
    }

    #[test]
    fn checks_the_kept_rows_at_a_new_point() {
        let mut c = Candidates::<usize>::new(2);
        c.offer(7, -2.0);
        c.offer(9, -1.0);
        c.offer(4, -0.5);
        // rows: 7 is u0 >= 1, 9 is u1 >= 1, 4 is unknown (dropped)
        c.write_rows(|id, a| match id {
            7 => {
                a.copy_from_slice(&[1.0, 0.0]);
                Some(1.0)
            }
            9 => {
                a.copy_from_slice(&[0.0, 1.0]);
                Some(1.0)
            }
            _ => None,
        });
        let violated = |au: f64, b: f64| au - b < -1e-12;
        // at (0, -1) both are violated (9 the most); 9 is then taken and 7 is left
        assert_eq!(c.most_violated(&[0.0, -1.0], violated), Some((9, -2.0)));
        assert_eq!(c.most_violated(&[0.0, -1.0], violated), Some((7, -1.0)));
        assert_eq!(c.most_violated(&[0.0, -1.0], violated), None);
        let mut a = [0.0; 2];
        assert_eq!(c.row(9, &mut a), Some(1.0));
        assert_eq!(a, [0.0, 1.0]);
        assert_eq!(c.row(4, &mut a), None);
        c.clear();
        assert_eq!(c.row(9, &mut a), None);
        assert_eq!(c.most_violated(&[0.0, 0.0], violated), None);
        // a satisfied candidate is not handed out; the full pass's answer is taken already
        c.offer(7, -2.0);
        c.offer(9, -1.0);
        c.write_rows(|id, a| {
            a.copy_from_slice(if id == 7 { &[1.0, 0.0] } else { &[0.0, 1.0] });
            Some(1.0)
        });
        c.take(7);
        assert_eq!(c.most_violated(&[0.0, 2.0], violated), None);
        assert_eq!(c.most_violated(&[0.0, 0.0], violated), Some((9, -1.0)));
    }
}
