//! Robot files into a robot model: URDF ([`urdf`]), its collision meshes ([`mesh`]: STL,
//! COLLADA, OBJ) and the SRDF's disabled collision pairs ([`srdf`]). This is where robot file I/O lives; [`kinematics`](crate::kinematics) is pure
//! math and never reads a file.

pub mod bounded_fit;
pub mod fit;
pub mod mesh;
pub mod srdf;
pub mod urdf;

pub use urdf::{CollisionBody, UrdfOptions, UrdfRobot};
