//! Every integration test of the library in one binary: the generic pipeline is compiled once
//! instead of once per test file (the largest cost of building the tests).

mod common;
mod deadlock;
mod end_to_end;
mod fast_vs_dense;
mod fitted_bodies;
mod input_limits;
mod iris_volume;
mod loader_no_panic;
mod moving;
mod mvie;
mod online;
mod per_body;
mod regions;
mod regrowth;
mod reliability;
mod robot_files_no_panic;
mod sampled_safety;
mod self_collision;
mod sensor_files_no_panic;
mod sensors;
mod suite_regions;
mod urdf_robots;
