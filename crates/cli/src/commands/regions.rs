//! `safe-mra regions`: free-space regions, the route and transition states as JSON.

use super::run::load;
use crate::io::{CliResult, to_json, write_file};
use safe_mra::pipeline::plan_problem;
use safe_mra::report::regions_json;
use safe_mra::scenario::{Problem, Scenario};
use std::path::PathBuf;
use std::process::ExitCode;

fn go<const D: usize>(p: &Problem<D>, json: Option<PathBuf>) -> CliResult<ExitCode> {
    let plan = plan_problem(p)?;
    let text = to_json(&regions_json(&plan));
    match json {
        Some(path) => write_file(&path, text.as_bytes())?,
        None => print!("{text}"),
    }
    Ok(ExitCode::SUCCESS)
}

pub fn run(
    scenario: Option<&str>,
    json: Option<PathBuf>,
    n_ep: Option<usize>,
) -> CliResult<ExitCode> {
    match load(scenario, n_ep)? {
        Scenario::D2(p) => go(&p, json),
        Scenario::D3(p) => go(&p, json),
    }
}
