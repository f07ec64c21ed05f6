//! What a run records, with a bound on memory.
//!
//! Every step is recorded until the recording holds [`Trajectory::capacity`] steps; then every
//! other recorded step is dropped and from then on only every second step is kept (and so on,
//! doubling the stride), so a run of any length keeps at most `capacity` steps while the first
//! step, the last one and an even spread in between survive. The capacity comes from a byte
//! budget ([`RECORD_BUDGET_BYTES`]) and the size of one step, so a long run of a big robot
//! cannot exhaust memory. Safety does not depend on the recording: the simulator hands every
//! step to an observer (the independent verifier) before deciding whether to keep it.

use crate::geometry::Vector;

/// Bytes at most that a run's [`Trajectory`] holds (256 MiB).
pub const RECORD_BUDGET_BYTES: usize = 256 << 20;

/// Recorded steps (step 0 is the start), stored flat; possibly decimated (see [`stride`]).
///
/// [`stride`]: Trajectory::stride
#[derive(Clone, Debug, Default)]
pub struct Trajectory<const D: usize> {
    /// Edge points per step.
    pub n_ep: usize,
    /// Joint coordinates per step.
    pub n_joints: usize,
    /// Inputs per step.
    pub m: usize,
    /// Simulation step index of each record.
    pub step: Vec<usize>,
    /// Time of each record (s).
    pub t: Vec<f64>,
    /// Index into the route of the region in force.
    pub region: Vec<usize>,
    /// Base positions.
    pub base: Vec<Vector<D>>,
    /// Joint coordinates (`n_joints` per record).
    pub joints: Vec<f64>,
    /// Edge points (`n_ep` per record).
    pub points: Vec<Vector<D>>,
    /// Applied input (`m` per record; the input that led to this step, zero at step 0).
    pub u: Vec<f64>,
    /// Nominal input (`m` per record).
    pub nominal: Vec<f64>,
    /// `H_k` of every edge point against the region in force (`n_ep` per record).
    pub barrier: Vec<f64>,
    /// Signed Euclidean distance of every edge point to that region's boundary (`n_ep` per
    /// record).
    pub distance: Vec<f64>,
    /// Filter time of the step (microseconds).
    pub qp_us: Vec<f64>,
    /// Whether each edge point's CBF constraint was active (`n_ep` per record).
    pub active: Vec<bool>,
    capacity: usize,
    stride: usize,
}

/// One step as handed to the recorder.
pub(crate) struct StepRecord<'a, const D: usize> {
    pub step: usize,
    pub t: f64,
    pub region: usize,
    pub base: &'a Vector<D>,
    pub joints: &'a [f64],
    pub points: &'a [Vector<D>],
    pub u: &'a [f64],
    pub nominal: &'a [f64],
    pub barrier: &'a [f64],
    pub distance: &'a [f64],
    pub qp_us: f64,
    pub active: &'a [usize],
}

/// Keeps entries `0, 2, 4, ..` of a flat array of `w`-wide records.
fn halve<T: Copy>(v: &mut Vec<T>, w: usize) {
    let n = v.len() / w.max(1);
    for r in 0..n.div_ceil(2) {
        v.copy_within(2 * r * w..(2 * r + 1) * w, r * w);
    }
    v.truncate(n.div_ceil(2) * w);
}

impl<const D: usize> Trajectory<D> {
    /// An empty recording for a robot with `n_ep` edge points, `n_joints` joints and `m`
    /// inputs, holding at most `budget_bytes` (at least 64 records).
    pub fn new(n_ep: usize, n_joints: usize, m: usize, budget_bytes: usize) -> Self {
        let per = Self::bytes_per_step(n_ep, n_joints, m);
        Trajectory {
            n_ep,
            n_joints,
            m,
            capacity: (budget_bytes / per).max(64),
            stride: 1,
            ..Default::default()
        }
    }

    /// Bytes one recorded step takes.
    pub fn bytes_per_step(n_ep: usize, n_joints: usize, m: usize) -> usize {
        let f = std::mem::size_of::<f64>();
        3 * f + D * f + n_joints * f + n_ep * D * f + 2 * m * f + 2 * n_ep * f + n_ep
    }

    /// Records at most.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Every how many simulation steps a record is kept (1 = every step).
    pub fn stride(&self) -> usize {
        self.stride
    }

    /// Number of records.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// No records.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Edge points of record `s`.
    pub fn points_at(&self, s: usize) -> &[Vector<D>] {
        &self.points[s * self.n_ep..(s + 1) * self.n_ep]
    }

    /// Joint coordinates of record `s`.
    pub fn joints_at(&self, s: usize) -> &[f64] {
        &self.joints[s * self.n_joints..(s + 1) * self.n_joints]
    }

    /// Keeps the step if the stride says so (`force`: always, for the last step).
    pub(crate) fn offer(&mut self, r: &StepRecord<'_, D>, force: bool) {
        if !force && !r.step.is_multiple_of(self.stride) {
            return;
        }
        if self.step.last() == Some(&r.step) {
            return;
        }
        if self.len() >= self.capacity {
            self.decimate();
            if !force && !r.step.is_multiple_of(self.stride) {
                return;
            }
        }
        self.step.push(r.step);
        self.t.push(r.t);
        self.region.push(r.region);
        self.base.push(*r.base);
        self.joints.extend_from_slice(r.joints);
        self.points.extend_from_slice(r.points);
        self.u.extend_from_slice(r.u);
        self.nominal.extend_from_slice(r.nominal);
        self.barrier.extend_from_slice(r.barrier);
        self.distance.extend_from_slice(r.distance);
        self.qp_us.push(r.qp_us);
        let at = self.active.len();
        self.active.resize(at + self.n_ep, false);
        for &i in r.active {
            self.active[at + i] = true;
        }
    }

    /// Appends `next`, a run continued from this one's last state (its records up to this
    /// one's last step are dropped: the state both hold). The finer of the two is thinned to
    /// the other's stride first, and the whole to the capacity after.
    pub fn append(&mut self, mut next: Trajectory<D>) {
        while self.stride < next.stride {
            self.decimate();
        }
        while next.stride < self.stride {
            next.decimate();
        }
        let skip = match self.step.last() {
            Some(&last) => next.step.partition_point(|&s| s <= last),
            None => 0,
        };
        let (n, nj, m) = (self.n_ep, self.n_joints, self.m);
        self.step.extend_from_slice(&next.step[skip..]);
        self.t.extend_from_slice(&next.t[skip..]);
        self.region.extend_from_slice(&next.region[skip..]);
        self.base.extend_from_slice(&next.base[skip..]);
        self.joints.extend_from_slice(&next.joints[skip * nj..]);
        self.points.extend_from_slice(&next.points[skip * n..]);
        self.u.extend_from_slice(&next.u[skip * m..]);
        self.nominal.extend_from_slice(&next.nominal[skip * m..]);
        self.barrier.extend_from_slice(&next.barrier[skip * n..]);
        self.distance.extend_from_slice(&next.distance[skip * n..]);
        self.qp_us.extend_from_slice(&next.qp_us[skip..]);
        self.active.extend_from_slice(&next.active[skip * n..]);
        while self.len() > self.capacity {
            self.decimate();
        }
    }

    /// Drops every other record and doubles the stride.
    fn decimate(&mut self) {
        let (n, nj, m) = (self.n_ep, self.n_joints, self.m);
        halve(&mut self.step, 1);
        halve(&mut self.t, 1);
        halve(&mut self.region, 1);
        halve(&mut self.base, 1);
        halve(&mut self.joints, nj);
        halve(&mut self.points, n);
        halve(&mut self.u, m);
        halve(&mut self.nominal, m);
        halve(&mut self.barrier, n);
        halve(&mut self.distance, n);
        halve(&mut self.qp_us, 1);
        halve(&mut self.active, n);
        self.stride *= 2;
    }
}

/// The median of many positive durations in constant memory: a histogram with bins 1 % wide
/// on a log scale from 1 ns to 100 s (the median is exact to 1 %).
#[derive(Clone, Debug)]
pub(crate) struct TimeHistogram {
    bins: Vec<u64>,
    count: u64,
    max: f64,
}

const BIN_LO_US: f64 = 1e-3;
const BIN_RATIO_LN: f64 = 0.01; // ln(1.01) ~ 0.00995

impl TimeHistogram {
    pub(crate) fn new() -> Self {
        TimeHistogram {
            bins: vec![0; 1900],
            count: 0,
            max: 0.0,
        }
    }

    pub(crate) fn add(&mut self, us: f64) {
        let b = if us > BIN_LO_US {
            ((us / BIN_LO_US).ln() / BIN_RATIO_LN) as usize
        } else {
            0
        };
        let last = self.bins.len() - 1;
        self.bins[b.min(last)] += 1;
        self.count += 1;
        self.max = self.max.max(us);
    }

    pub(crate) fn median(&self) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        let half = self.count.div_ceil(2);
        let mut acc = 0;
        for (b, &c) in self.bins.iter().enumerate() {
            acc += c;
            if acc >= half {
                return BIN_LO_US * ((b as f64 + 0.5) * BIN_RATIO_LN).exp();
            }
        }
        self.max
    }

    pub(crate) fn max(&self) -> f64 {
        self.max
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    #[test]
    fn recording_stays_within_its_capacity_and_keeps_an_even_spread() {
        let mut tr = Trajectory::<2>::new(2, 1, 3, 0);
        assert_eq!(tr.capacity(), 64);
        let p = [Vector2::zeros(); 2];
        for s in 0..10_000 {
            let rec = StepRecord {
                step: s,
                t: s as f64,
                region: 0,
                base: &p[0],
                joints: &[0.0],
                points: &p,
                u: &[0.0; 3],
                nominal: &[0.0; 3],
                barrier: &[1.0; 2],
                distance: &[1.0; 2],
                qp_us: 0.1,
                active: &[1],
            };
            tr.offer(&rec, s == 9_999);
            assert!(tr.len() <= tr.capacity());
        }
        assert_eq!(tr.step[0], 0);
        assert_eq!(*tr.step.last().unwrap(), 9_999);
        // evenly spaced but for the forced last one
        let gaps: Vec<usize> = tr.step.windows(2).map(|w| w[1] - w[0]).collect();
        assert!(gaps[..gaps.len() - 1].iter().all(|&g| g == tr.stride()));
        assert!(tr.active.iter().skip(1).step_by(2).all(|a| *a));
    }

    #[test]
    fn histogram_median_is_within_one_percent() {
        let mut h = TimeHistogram::new();
        for k in 1..=1001 {
            h.add(k as f64 * 0.01);
        }
        let m = h.median();
        assert!((m - 5.01).abs() / 5.01 < 0.01, "{m}");
        assert_eq!(h.max(), 10.01);
    }
}
