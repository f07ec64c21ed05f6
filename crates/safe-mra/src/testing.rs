//! Seeded random instances for benchmarks, property tests and generated scene suites. A tiny
//! SplitMix64 generator keeps the library free of a random-number dependency and makes every
//! instance reproducible from its seed.

use crate::geometry::{Ellipsoid, Matrix, Vector};
use crate::kinematics::{Config, Kinematics, Mra, Robot};

/// SplitMix64 (Steele, Lea, Flood 2014): fast, seedable, statistically fine for test data.
#[derive(Clone, Debug)]
pub struct SplitMix(u64);

impl SplitMix {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        SplitMix(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }

    /// Uniform integer in `[lo, hi)`.
    pub fn int(&mut self, lo: usize, hi: usize) -> usize {
        lo + (self.next_u64() % (hi - lo) as u64) as usize
    }

    /// Standard normal (Box-Muller).
    pub fn normal(&mut self) -> f64 {
        let u1 = self.uniform().max(1e-300);
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// One MRA CBF-QP instance: a robot, a configuration strictly inside an ellipsoid, and a nominal
/// input large enough that some constraints are usually active.
#[derive(Clone, Debug)]
pub struct FilterInstance<const D: usize> {
    /// The robot.
    pub robot: Robot,
    /// Its configuration.
    pub config: Config<D>,
    /// The safe set.
    pub ellipsoid: Ellipsoid<D>,
    /// The nominal input `K`.
    pub nominal: Vec<f64>,
}

/// A random ellipsoid that holds `points` with barrier values spread over `(0, 1)`: an
/// axis-aligned ellipsoid around their bounding box, randomly enlarged.
pub fn ellipsoid_around<const D: usize>(rng: &mut SplitMix, points: &[Vector<D>]) -> Ellipsoid<D> {
    let mut lo = points[0];
    let mut hi = points[0];
    for p in points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    let center = (lo + hi) * 0.5;
    let mut b = Matrix::<D>::zeros();
    let grow = rng.range(1.05, 1.6);
    for k in 0..D {
        // semi-axis covers the box diagonal so every point is inside
        let half = ((hi - lo).norm() * 0.5 * grow).max(0.05) * rng.range(1.0, 1.3);
        b[(k, k)] = 1.0 / (half * half);
    }
    Ellipsoid::new(center, b).expect("diagonal positive matrix")
}

/// A random `mra` robot with `n_ep` edge points and links in `[0.2, 0.8)`.
pub fn random_mra(rng: &mut SplitMix, n_ep: usize) -> Robot {
    let links: Vec<f64> = (0..n_ep - 1).map(|_| rng.range(0.2, 0.8)).collect();
    Robot::Mra(Mra::new(links).expect("positive links"))
}

/// A random instance for an `mra` robot: random angles, an ellipsoid around the arm, a nominal
/// input of about 3 per component.
pub fn mra_instance(rng: &mut SplitMix, robot: &Robot) -> FilterInstance<3> {
    let n_ep = Kinematics::<3>::edge_points(robot);
    let config = Config::new(
        Vector::<3>::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), 0.2),
        (0..n_ep - 1).map(|_| rng.range(-1.5, 1.5)).collect(),
    );
    let mut pts = vec![Vector::<3>::zeros(); n_ep];
    robot.positions(&config, &mut pts);
    let ellipsoid = ellipsoid_around(rng, &pts);
    let m = Kinematics::<3>::inputs(robot);
    let nominal = (0..m).map(|_| 3.0 * rng.normal()).collect();
    FilterInstance { robot: robot.clone(), config, ellipsoid, nominal }
}
