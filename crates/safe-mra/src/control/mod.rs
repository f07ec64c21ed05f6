//! The control core: the nominal controller, the MRA CBF-QP safety filter (paper eq. 12) and the
//! sampled-data step guard. No I/O, no allocation per step.

pub(crate) mod active_set;
mod candidates;
mod dense;
mod filter;
pub mod floor;
pub mod moving;
mod nominal;
mod pair_groups;
pub mod per_body;
pub mod provider;
mod sampled;

pub use dense::DenseFilter;
pub use filter::{FilterConstraint, FilterOutput, FilterParams, FilterStatus, SafetyFilter};
pub use floor::Floor;
pub use moving::{Motion, MovingObstacle, MovingObstacles, MovingShape};
pub use nominal::proportional;
pub use per_body::PerBodySets;
pub use provider::{
    Capsule, ConstraintProvider, KeptRows, PairScratch, ProvidedRow, SelfCollision,
};
pub use sampled::{StepGuard, StepOutcome};
