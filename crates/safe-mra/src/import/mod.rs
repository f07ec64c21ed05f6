//! Robot files into a robot model: URDF ([`urdf`]) and its collision meshes ([`mesh`]: STL,
//! COLLADA, OBJ). This is where robot file I/O lives; [`kinematics`](crate::kinematics) is pure
//! math and never reads a file.

pub mod mesh;
pub mod urdf;

pub use urdf::{CollisionBody, UrdfOptions, UrdfRobot};
