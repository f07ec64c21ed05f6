//! Every integration test of the CLI in one binary (one link instead of one per file).

mod bad_scenarios;
mod fail_closed;
mod filter;
mod mbm;
mod reliability;
mod sensors;
mod urdf;
mod viewer;
