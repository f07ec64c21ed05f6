//! Seeded random instances for benchmarks, property tests and generated scene suites, every one
//! reproducible from its seed ([`SplitMix`]).

use crate::geometry::{Ellipsoid, Matrix, Vector};
use crate::kinematics::{Config, Kinematics, Mra, Robot};

pub use crate::rng::SplitMix;

/// One MRA CBF-QP instance: a robot, a configuration strictly inside an ellipsoid, and a nominal
/// input large enough that some constraints are usually active.
#[derive(Clone, Debug)]
pub struct FilterInstance<const D: usize> {
    /// The robot.
    pub robot: Robot<D>,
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
pub fn random_mra(rng: &mut SplitMix, n_ep: usize) -> Robot<3> {
    let links: Vec<f64> = (0..n_ep - 1).map(|_| rng.range(0.2, 0.8)).collect();
    Robot::<3>::mra(Mra::new(links).expect("positive links"))
}

/// A random instance for an `mra` robot: random angles, an ellipsoid around the arm, a nominal
/// input of about 3 per component.
pub fn mra_instance(rng: &mut SplitMix, robot: &Robot<3>) -> FilterInstance<3> {
    let n_ep = robot.edge_points();
    let config = Config::new(
        Vector::<3>::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), 0.2),
        (0..n_ep - 1).map(|_| rng.range(-1.5, 1.5)).collect(),
    );
    let mut pts = vec![Vector::<3>::zeros(); n_ep];
    robot.positions(&config, &mut pts);
    let ellipsoid = ellipsoid_around(rng, &pts);
    let m = robot.inputs();
    let nominal = (0..m).map(|_| 3.0 * rng.normal()).collect();
    FilterInstance {
        robot: robot.clone(),
        config,
        ellipsoid,
        nominal,
    }
}

/// A random instance for any 3D robot: the base in `[-1, 1]^2` at its start height, every
/// joint uniform inside its limits (within +-pi where a joint has none), an ellipsoid around
/// the edge points, a nominal input of about 3 per component.
pub fn robot_instance(rng: &mut SplitMix, robot: &Robot<3>, base_height: f64) -> FilterInstance<3> {
    let joints = (0..robot.joint_count())
        .map(|j| {
            let [lo, hi] = robot.joint_limits(j);
            let (lo, hi) = (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI));
            rng.range(lo, hi.max(lo))
        })
        .collect();
    let config = Config::new(
        Vector::<3>::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), base_height),
        joints,
    );
    let mut pts = vec![Vector::<3>::zeros(); robot.edge_points()];
    robot.positions(&config, &mut pts);
    let ellipsoid = ellipsoid_around(rng, &pts);
    let nominal = (0..robot.inputs()).map(|_| 3.0 * rng.normal()).collect();
    FilterInstance {
        robot: robot.clone(),
        config,
        ellipsoid,
        nominal,
    }
}

use crate::scenario::{
    ConfigSpec, ObstacleSpec, RegionsSpec, RobotSpec, ScenarioFile, WorkspaceSpec,
};

/// A random perfect maze (randomized depth-first search) of `cells x cells` cells of 2 m with
/// 0.2 m walls, and a rod of random length in `[0.5, 1.2)` from the lower-left cell to the
/// upper-right one.
pub fn random_maze_2d(seed: u64, cells: usize) -> ScenarioFile {
    let mut rng = SplitMix::new(seed);
    let size = 2.0;
    let w = 0.2;
    let n = cells;
    // passages: right[i][j] between (i,j)-(i+1,j), up[i][j] between (i,j)-(i,j+1)
    let mut right = vec![vec![false; n]; n];
    let mut up = vec![vec![false; n]; n];
    let mut seen = vec![vec![false; n]; n];
    let mut stack = vec![(0usize, 0usize)];
    seen[0][0] = true;
    while let Some(&(i, j)) = stack.last() {
        let mut nb = Vec::new();
        if i + 1 < n && !seen[i + 1][j] {
            nb.push((i + 1, j));
        }
        if i > 0 && !seen[i - 1][j] {
            nb.push((i - 1, j));
        }
        if j + 1 < n && !seen[i][j + 1] {
            nb.push((i, j + 1));
        }
        if j > 0 && !seen[i][j - 1] {
            nb.push((i, j - 1));
        }
        if nb.is_empty() {
            stack.pop();
            continue;
        }
        let (a, b) = nb[rng.int(0, nb.len())];
        if a > i {
            right[i][j] = true;
        }
        if a < i {
            right[a][j] = true;
        }
        if b > j {
            up[i][j] = true;
        }
        if b < j {
            up[i][b] = true;
        }
        seen[a][b] = true;
        stack.push((a, b));
    }
    let total = size * n as f64;
    let mut obstacles = Vec::new();
    let mut wall = |x0: f64, y0: f64, x1: f64, y1: f64| {
        obstacles.push(ObstacleSpec {
            min: Some(vec![x0.max(0.0), y0.max(0.0)]),
            max: Some(vec![x1.min(total), y1.min(total)]),
            vertices: None,
            ..Default::default()
        });
    };
    for i in 0..n {
        for j in 0..n {
            let (x, y) = (i as f64 * size, j as f64 * size);
            if i + 1 < n && !right[i][j] {
                wall(
                    x + size - w / 2.0,
                    y - w / 2.0,
                    x + size + w / 2.0,
                    y + size + w / 2.0,
                );
            }
            if j + 1 < n && !up[i][j] {
                wall(
                    x - w / 2.0,
                    y + size - w / 2.0,
                    x + size + w / 2.0,
                    y + size + w / 2.0,
                );
            }
        }
    }
    let l = rng.range(0.5, 1.2);
    let a0 = rng.range(0.0, std::f64::consts::TAU);
    let a1 = rng.range(0.0, std::f64::consts::TAU);
    let center = |i: usize| (i as f64 + 0.5) * size;
    let base = |c: f64, a: f64| vec![c - 0.5 * l * a.sin(), c - 0.5 * l * a.cos()];
    ScenarioFile {
        name: format!("maze_{seed}"),
        workspace: WorkspaceSpec {
            min: vec![0.0, 0.0],
            max: vec![total, total],
            floor: None,
        },
        obstacles,
        robot: RobotSpec {
            model: crate::scenario::ModelKind::Rod,
            links: vec![l],
            radius: None,
            base_axes: None,
            joints: vec![],
            file: None,
            base_link: None,
            tip_link: None,
            base: None,
            package_dirs: vec![],
            srdf: None,
            max_excess: None,
            embedded: None,
        },
        start: ConfigSpec {
            base: base(center(0), a0),
            angles: vec![a0],
            joints: Default::default(),
            moveit: None,
        },
        goal: ConfigSpec {
            base: base(center(n - 1), a1),
            angles: vec![a1],
            joints: Default::default(),
            moveit: None,
        },
        controller: crate::sim::SimSettings::default(),
        regions: RegionsSpec::default(),
    }
}

/// A random field of `boxes` boxes in a 10 x 6 x 4 m workspace and an `mra` with `n_ep` edge
/// points (mast 1 m, other links in `[0.3, 0.6)`), from `x = 1.5` to `x = 8.5` with random
/// angles; boxes overlapping the start or goal poses are left out.
pub fn random_field_3d(seed: u64, n_ep: usize, boxes: usize) -> ScenarioFile {
    let mut rng = SplitMix::new(seed);
    let links: Vec<f64> = std::iter::once(1.0)
        .chain((1..n_ep - 1).map(|_| rng.range(0.3, 0.6)))
        .collect();
    let angles = |rng: &mut SplitMix| -> Vec<f64> {
        let mut a = vec![rng.range(-3.1, 3.1)];
        a.extend((1..n_ep - 1).map(|_| rng.range(-0.8, 0.8)));
        a
    };
    // poses whose edge points all lie inside the workspace (10 cm from its faces)
    let robot = Robot::<3>::mra(Mra::new(links.clone()).expect("positive links"));
    let pose = |x: f64, rng: &mut SplitMix| -> ConfigSpec {
        loop {
            let c = ConfigSpec {
                base: vec![x, rng.range(1.5, 4.5), 0.2],
                angles: angles(rng),
                joints: Default::default(),
                moveit: None,
            };
            let q = Config::new(Vector::<3>::from_column_slice(&c.base), c.angles.clone());
            let mut pts = vec![Vector::<3>::zeros(); n_ep];
            robot.positions(&q, &mut pts);
            let hi = [10.0, 6.0, 4.0];
            if pts
                .iter()
                .all(|p| (0..3).all(|k| p[k] >= 0.1 && p[k] <= hi[k] - 0.1))
            {
                return c;
            }
        }
    };
    let start = pose(1.5, &mut rng);
    let goal = pose(8.5, &mut rng);
    let reach: f64 = links.iter().sum::<f64>() + 0.3;
    let mut obstacles = Vec::new();
    let mut tries = 0;
    while obstacles.len() < boxes && tries < 1000 {
        tries += 1;
        let c = [rng.range(0.5, 9.5), rng.range(0.5, 5.5)];
        let h = [rng.range(0.2, 0.6), rng.range(0.2, 0.6)];
        let top = rng.range(0.8, 4.0);
        let near = |b: &ConfigSpec| {
            (c[0] - b.base[0]).abs() < reach + h[0] && (c[1] - b.base[1]).abs() < reach + h[1]
        };
        if near(&start) || near(&goal) {
            continue;
        }
        obstacles.push(ObstacleSpec {
            min: Some(vec![(c[0] - h[0]).max(0.0), (c[1] - h[1]).max(0.0), 0.0]),
            max: Some(vec![(c[0] + h[0]).min(10.0), (c[1] + h[1]).min(6.0), top]),
            vertices: None,
            ..Default::default()
        });
    }
    ScenarioFile {
        name: format!("field_{seed}_nep{n_ep}"),
        workspace: WorkspaceSpec {
            min: vec![0.0, 0.0, 0.0],
            max: vec![10.0, 6.0, 4.0],
            floor: None,
        },
        obstacles,
        robot: RobotSpec {
            model: crate::scenario::ModelKind::Mra,
            links,
            radius: None,
            base_axes: None,
            joints: vec![],
            file: None,
            base_link: None,
            tip_link: None,
            base: None,
            package_dirs: vec![],
            srdf: None,
            max_excess: None,
            embedded: None,
        },
        start,
        goal,
        controller: crate::sim::SimSettings::default(),
        regions: RegionsSpec::default(),
    }
}
