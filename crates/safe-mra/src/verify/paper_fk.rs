//! The verifier's own forward kinematics of the paper's models and of `chain`, from the
//! scenario's robot description, so that the bodies it checks are placed from the recorded
//! configuration by code the controller does not run (the controller's models live in
//! `kinematics/`, with their fast and dense views; this is the plain formula, once per step).
//!
//! ```text
//! rod (IV-A):   x2 = x1 + l (sin t1, cos t1)
//! mra (IV-B):   x2 = x1 + l1 e_z,  x3 = x2 + l2 (s2 c1, s2 s1, c2),
//!               x_{j+1} = x_j + l_j (C_j c1, C_j s1, S_j),  C_j, S_j = cos, sin(t2 + .. + tj)
//! chain:        R_k = R_{k-1} Rot(a_k, q_k),  x_{k+1} = x_k + R_k l_k
//! ```

use crate::scenario::{ModelKind, RobotSpec};
use nalgebra::{Rotation3, SVector, Unit, Vector3};

/// A model the verifier places itself.
#[derive(Clone, Debug)]
pub enum PaperFk {
    /// The 2D rod.
    Rod(f64),
    /// The 3D MRA of the paper.
    Mra(Vec<f64>),
    /// A revolute chain: (unit axis, link vector) per joint.
    Chain(Vec<(Unit<Vector3<f64>>, Vector3<f64>)>),
}

impl PaperFk {
    /// From a scenario's robot (`None` for a URDF robot, which [`super::geometry`] checks).
    pub fn of(spec: &RobotSpec) -> Option<Self> {
        match spec.model {
            ModelKind::Rod => spec.links.first().map(|l| PaperFk::Rod(*l)),
            ModelKind::Mra => Some(PaperFk::Mra(spec.links.clone())),
            ModelKind::Chain => spec
                .joints
                .iter()
                .map(|j| {
                    Unit::try_new(Vector3::from(j.axis), 1e-12).map(|a| (a, Vector3::from(j.link)))
                })
                .collect::<Option<Vec<_>>>()
                .map(PaperFk::Chain),
            ModelKind::Urdf => None,
        }
    }

    /// The edge points at base position `base` and joint angles `q` into `out`.
    pub fn positions<const D: usize>(
        &self,
        base: &SVector<f64, D>,
        q: &[f64],
        out: &mut Vec<SVector<f64, D>>,
    ) {
        out.clear();
        out.push(*base);
        let three = Vector3::from_fn(|k, _| if k < D { base[k] } else { 0.0 });
        let mut push = |p: Vector3<f64>| out.push(SVector::<f64, D>::from_fn(|k, _| p[k]));
        match self {
            PaperFk::Rod(l) => {
                let t = q.first().copied().unwrap_or(f64::NAN);
                push(three + Vector3::new(l * t.sin(), l * t.cos(), 0.0));
            }
            PaperFk::Mra(links) => {
                let t1 = q.first().copied().unwrap_or(f64::NAN);
                let (s1, c1) = t1.sin_cos();
                let mut x = three;
                let mut phi = 0.0;
                for (k, l) in links.iter().enumerate() {
                    let d = match k {
                        0 => Vector3::z(),
                        1 => {
                            phi = q.get(1).copied().unwrap_or(f64::NAN);
                            Vector3::new(phi.sin() * c1, phi.sin() * s1, phi.cos())
                        }
                        _ => {
                            phi += q.get(k).copied().unwrap_or(f64::NAN);
                            Vector3::new(phi.cos() * c1, phi.cos() * s1, phi.sin())
                        }
                    };
                    x += d * *l;
                    push(x);
                }
            }
            PaperFk::Chain(joints) => {
                let mut r = Rotation3::identity();
                let mut x = three;
                for (k, (a, l)) in joints.iter().enumerate() {
                    r *= Rotation3::from_axis_angle(a, q.get(k).copied().unwrap_or(f64::NAN));
                    x += r * l;
                    push(x);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::{Config, Kinematics};
    use crate::rng::SplitMix;

    /// The verifier's formulas and the controller's models (written separately, with their
    /// own trig and recursions) place every edge point alike.
    #[test]
    fn the_verifiers_fk_agrees_with_the_controllers_models() {
        let mut rng = SplitMix::new(21);
        let spec = |text: &str| -> RobotSpec { toml::from_str(text).unwrap() };
        let rod = spec("model = \"rod\"\nlinks = [0.8]");
        let mra = spec("model = \"mra\"\nlinks = [1.0, 0.6, 0.5, 0.4]");
        let chain = spec(
            "model = \"chain\"\n[[joints]]\naxis = [0, 0, 1]\nlink = [0, 0, 1]\n[[joints]]\naxis = [0, 1, 0]\nlink = [0.5, 0, 0]\n[[joints]]\naxis = [1, 1, 0]\nlink = [0.3, 0.1, 0.2]",
        );
        let r2 = rod.build::<2>().unwrap();
        let fk = PaperFk::of(&rod).unwrap();
        let mut own = Vec::new();
        let mut pts = vec![nalgebra::Vector2::zeros(); 2];
        for _ in 0..200 {
            let q = Config::new(
                nalgebra::Vector2::new(rng.range(-5.0, 5.0), rng.range(-5.0, 5.0)),
                vec![rng.range(-7.0, 7.0)],
            );
            r2.positions(&q, &mut pts);
            fk.positions(&q.base, &q.joints, &mut own);
            for (a, b) in pts.iter().zip(&own) {
                assert!((a - b).norm() < 1e-12);
            }
        }
        for s in [mra, chain] {
            let r3 = s.build::<3>().unwrap();
            let fk = PaperFk::of(&s).unwrap();
            let mut pts = vec![Vector3::zeros(); r3.edge_points()];
            let mut own = Vec::new();
            for _ in 0..200 {
                let q = Config::new(
                    Vector3::new(rng.range(-5.0, 5.0), rng.range(-5.0, 5.0), 0.2),
                    (0..r3.joint_count())
                        .map(|_| rng.range(-7.0, 7.0))
                        .collect(),
                );
                r3.positions(&q, &mut pts);
                fk.positions(&q.base, &q.joints, &mut own);
                assert_eq!(own.len(), pts.len());
                for (a, b) in pts.iter().zip(&own) {
                    assert!((a - b).norm() < 1e-9, "{a:?} vs {b:?}");
                }
            }
        }
    }
}
