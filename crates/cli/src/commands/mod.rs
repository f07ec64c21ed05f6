pub mod batch;
pub mod bench;
pub mod bodies;
pub mod filter;
pub mod regions;
pub mod run;
pub mod scan;
pub mod scenarios;
