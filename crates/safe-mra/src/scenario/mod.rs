//! Scenario files (TOML): what the user describes. Parsing text into validated library types;
//! reading files is the caller's business.

mod robot;

pub use robot::{JointSpec, RobotSpec};
