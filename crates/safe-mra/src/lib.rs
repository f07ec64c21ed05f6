//! # safe-mra
//!
//! Safe control of a structured mobile robotic arm (MRA) with control barrier functions on
//! obstacle-free ellipsoids, after "Safe Control for Structured Mobile Robotic Arm with Control
//! Barrier Functions". The modules follow the pipeline:
//!
//! scene -> [`regions`] (free-space ellipsoids) -> [`route`] (ellipsoid graph) ->
//! [`transition`] (eq. 8) -> [`control`] (MRA CBF-QP, eq. 12) -> [`sim`] (Algorithm 1) ->
//! [`verify`] (independent collision check) -> [`report`].
//!
//! The control core ([`geometry`], [`kinematics`], [`control`]) does no I/O and does not allocate
//! per control step; robot files (URDF, meshes) are read by [`import`], every input file through
//! the bounded readers of [`input`].
#![warn(missing_docs)]
// Index loops mirror the math (rows, columns, axes) in the numeric kernels.
#![allow(clippy::needless_range_loop)]
// `!(x > 0.0)` is deliberate: it is also true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod control;
pub mod error;
#[cfg(feature = "figures")]
pub mod figures;
pub mod geometry;
pub mod import;
pub mod input;
pub mod kinematics;
pub mod online;
pub mod pipeline;
pub mod regions;
pub mod report;
pub mod rng;
pub mod route;
pub mod scenario;
pub mod scene;
pub mod sim;
pub mod testing;
pub mod transition;
pub mod verify;
pub mod viewer;
pub use mra_qp;

pub use error::{Error, Result};
