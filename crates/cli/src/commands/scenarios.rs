//! `safe-mra scenarios`: the built-in scenarios.

use crate::io::CliResult;
use safe_mra::scenario::BUILTINS;
use std::process::ExitCode;

pub fn run() -> CliResult<ExitCode> {
    for (name, about, _) in BUILTINS {
        println!("{name:13} {about}");
    }
    println!("(mra3d takes --n-ep N for N = 2..8 edge points)");
    Ok(ExitCode::SUCCESS)
}
