//! Obstacle-free space regeneration (paper Sec. III-A): convex obstacle-free polytopes and their
//! maximum-volume inscribed ellipsoids, the safe sets `C_k` of the CBF.

mod iris;
pub mod mvie;
pub mod saved;

pub use iris::{Inflator, IrisSettings, Region};
