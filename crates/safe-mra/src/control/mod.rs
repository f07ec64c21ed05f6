//! The control core: the nominal controller, the MRA CBF-QP safety filter (paper eq. 12) and the
//! sampled-data step guard. No I/O, no allocation per step.

mod filter;
mod nominal;
mod sampled;

pub use filter::{FilterOutput, FilterParams, SafetyFilter};
pub use nominal::proportional;
pub use sampled::{StepGuard, StepOutcome};
