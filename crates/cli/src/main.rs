//! `safe-mra`: safe control of a structured mobile robotic arm with control barrier functions.
//!
//! Exit codes: 0 success; 1 the run finished but did not reach the goal safely; 2 bad input or a
//! planning stage that cannot succeed (the message names the problem).

#![allow(clippy::needless_range_loop)]

mod commands;
#[cfg(feature = "daqp")]
mod daqp;
mod figures;
mod io;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "safe-mra",
    version,
    about = "Safe control of a structured mobile robotic arm with CBFs on obstacle-free ellipsoids"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Run Algorithm 1 on a scenario (a file or a built-in name; default maze2d).
    Run {
        /// Scenario file or built-in name.
        scenario: Option<String>,
        /// Output directory (default out/<name>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Edge points for the built-in mra3d (2 to 8).
        #[arg(long)]
        n_ep: Option<usize>,
        /// Skip the figures.
        #[arg(long)]
        no_figures: bool,
    },
    /// Solve the MRA CBF-QP for JSON input (one object or an array; `-` reads stdin).
    Filter {
        /// Input file or `-`.
        #[arg(long, default_value = "-")]
        input: String,
        /// One JSON request per line, one JSON answer per line (flushed), warm started.
        #[arg(long)]
        stream: bool,
    },
    /// Compute free-space regions, the route and transition states of a scenario.
    Regions {
        /// Scenario file or built-in name.
        scenario: Option<String>,
        /// Write the result as JSON here (default: stdout).
        #[arg(long)]
        json: Option<PathBuf>,
        /// Edge points for the built-in mra3d (2 to 8).
        #[arg(long)]
        n_ep: Option<usize>,
    },
    /// Time the control step (the paper's timing table) beside Clarabel.
    Bench {
        /// Edge point counts, comma separated (default 2,3,4,5,6).
        #[arg(long, value_delimiter = ',')]
        n_ep: Option<Vec<usize>>,
        /// Write the table as JSON.
        #[arg(long)]
        json: Option<PathBuf>,
        /// Steps timed per row (32 to 10,000,000).
        #[arg(long, default_value_t = 20000)]
        steps: usize,
        /// Time the QP inside real mra3d runs instead of random states.
        #[arg(long)]
        scenario: bool,
        /// Also solve the same QPs with DAQP (needs a build with the `daqp` feature).
        #[arg(long)]
        vs_daqp: bool,
    },
    /// List the built-in scenarios.
    Scenarios,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None => commands::run::run(None, None, None, false),
        Some(Command::Run {
            scenario,
            out,
            n_ep,
            no_figures,
        }) => commands::run::run(scenario.as_deref(), out, n_ep, no_figures),
        Some(Command::Filter { input, stream }) => commands::filter::run(&input, stream),
        Some(Command::Regions {
            scenario,
            json,
            n_ep,
        }) => commands::regions::run(scenario.as_deref(), json, n_ep),
        Some(Command::Bench {
            n_ep,
            json,
            steps,
            scenario,
            vs_daqp,
        }) => commands::bench::run(n_ep, json, steps, scenario, vs_daqp),
        Some(Command::Scenarios) => commands::scenarios::run(),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
