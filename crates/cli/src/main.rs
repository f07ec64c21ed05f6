//! `safe-mra`: safe control of a structured mobile robotic arm with control barrier functions.
//!
//! Exit codes: 0 success; 1 the run finished but did not reach the goal safely; 2 bad input or a
//! planning stage that cannot succeed (the message names the problem).

#![allow(clippy::needless_range_loop)]
// `!(x > 0.0)` is deliberate: it is also true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod commands;
#[cfg(feature = "daqp")]
mod daqp;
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
        /// Output directory (default `out/<name>`).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Edge points for the built-in mra3d (2 to 8).
        #[arg(long)]
        n_ep: Option<usize>,
        /// Skip the figures.
        #[arg(long)]
        no_figures: bool,
        /// Skip the interactive viewer (view.html).
        #[arg(long)]
        no_viewer: bool,
        /// Plan through saved regions (a regions.json from `regions` or an earlier run), each
        /// checked against the scene; the start and goal regions are still grown from the poses.
        #[arg(long)]
        regions: Option<PathBuf>,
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
        /// Regions alone, one per seed: a file (one seed per line) or `x,y[,z];x,y[,z];...`.
        /// The scene file's robot, start and goal may then be missing.
        #[arg(long)]
        seeds: Option<String>,
        /// With --seeds: the margin every region keeps from the obstacles (default: the
        /// robot's radius, else 0).
        #[arg(long)]
        radius: Option<f64>,
    },
    /// A simulated lidar in a scenario's scene, written as a PLY point cloud.
    Scan {
        /// Scene or scenario file, or a built-in name.
        scenario: String,
        /// The PLY file to write.
        #[arg(long)]
        out: PathBuf,
        /// Sensor pose `x,y[,z][,yaw]` (repeat for several; default: the start's base, in 3D
        /// at mid-height).
        #[arg(long)]
        pose: Vec<String>,
        /// Range noise, standard deviation (m).
        #[arg(long, default_value_t = 0.0)]
        noise: f64,
        /// Azimuth step (degrees).
        #[arg(long, default_value_t = 1.0)]
        h_res: f64,
        /// Elevation step (degrees, 3D).
        #[arg(long, default_value_t = 2.0)]
        v_res: f64,
        /// Elevation field of view (degrees, 3D).
        #[arg(long, default_value_t = 120.0)]
        v_fov: f64,
        /// Seed of the noise.
        #[arg(long, default_value_t = 1)]
        seed: u64,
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
        /// Time the step of this scenario's robot (a file or built-in name, 3D; e.g. a URDF
        /// robot) at random configurations inside its joint limits, instead of random MRAs,
        /// with its self-collision pairs and floor.
        #[arg(long)]
        robot: Option<String>,
        /// With --robot: leave out the self-collision pairs and the floor (the safe set's and
        /// the joint limits' rows only).
        #[arg(long, requires = "robot")]
        without_providers: bool,
        /// Time regrowing the route ahead of this scenario's run when a box appears in its
        /// way (the repair beside planning anew), instead of the control step.
        #[arg(long, conflicts_with_all = ["robot", "scenario"])]
        regrow: Option<String>,
    },
    /// Run many scenario files in parallel; one row per scenario in DIR/batch.jsonl.
    Batch {
        /// Scenario files (or built-in names).
        #[arg(required = true)]
        files: Vec<String>,
        /// Worker threads (default: every core).
        #[arg(long)]
        jobs: Option<usize>,
        /// Output directory (default out/batch).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// The generated scene suite (random mazes and 3D box fields), run like `batch`.
    Suite {
        /// Number of scenes.
        #[arg(long, default_value_t = 50)]
        scenes: usize,
        /// Seed offset of the generated scenes (0 = the documented 50-scene suite).
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Boxes per 3D field.
        #[arg(long, default_value_t = 18)]
        boxes: usize,
        /// Which scenes.
        #[arg(long, value_enum, default_value_t = commands::batch::SuiteKind::Mixed)]
        kind: commands::batch::SuiteKind,
        /// Safe sets (default: each scene's own, `auto`).
        #[arg(long, value_parser = parse_safe_set)]
        safe_set: Option<safe_mra::route::SafeSetKind>,
        /// Worker threads (default: every core).
        #[arg(long)]
        jobs: Option<usize>,
        /// Output directory for batch.jsonl (default out/suite).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// List the built-in scenarios.
    Scenarios,
    /// Solve a MotionBenchMaker problem folder (per-body safe sets; per class: tried,
    /// reached, verified, median times), or with `--check` count the starts and goals the
    /// robot's bodies accept and say why each refused one is refused.
    Mbm {
        /// The folder of problem classes (`<class>/sceneNNNN.yaml` + `requestNNNN.yaml`).
        dir: PathBuf,
        /// A TOML file with the robot's `[robot]` table (as in scenario files).
        #[arg(long)]
        robot: PathBuf,
        /// Only these classes (folder names, or their prefix before `_`), comma separated.
        #[arg(long, value_delimiter = ',')]
        classes: Option<Vec<String>>,
        /// At most this many problems per class.
        #[arg(long)]
        count: Option<usize>,
        /// Only check the starts and goals against the body model (no planning).
        #[arg(long)]
        check: bool,
        /// Problems solved at once (default: the machine's cores).
        #[arg(long)]
        jobs: Option<usize>,
        /// Write one JSON line per problem to OUT/mbm_check.jsonl (`--check`) or
        /// OUT/mbm.jsonl.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// The robot's collision bodies, the regions' margin and the self-collision pairs.
    Bodies {
        /// Scenario file or built-in name.
        scenario: String,
    },
    /// The verifier's clearances (obstacles and floor, self) of each pose of a CSV in
    /// trajectory.csv's columns (a URDF robot's true geometry, its own kinematics).
    Poses {
        /// Scenario file.
        scenario: String,
        /// The poses: a CSV with trajectory.csv's configuration columns.
        poses: PathBuf,
    },
    /// The verifier on a recorded motion (a CSV with trajectory.csv's columns t, the
    /// configuration's and u_0 ..): every sample and the motion between them; exit 1 if unsafe.
    Verify {
        /// Scenario file or built-in name.
        scenario: String,
        /// The recorded motion.
        motion: PathBuf,
    },
}

fn parse_safe_set(s: &str) -> Result<safe_mra::route::SafeSetKind, String> {
    serde_json::from_value(serde_json::Value::String(s.to_string()))
        .map_err(|_| format!("unknown safe set `{s}` (expected auto, ellipsoid or polytope)"))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None => commands::run::run(None, None, None, false, false, None),
        Some(Command::Run {
            scenario,
            out,
            n_ep,
            no_figures,
            no_viewer,
            regions,
        }) => commands::run::run(
            scenario.as_deref(),
            out,
            n_ep,
            no_figures,
            no_viewer,
            regions.as_deref(),
        ),
        Some(Command::Filter { input, stream }) => commands::filter::run(&input, stream),
        Some(Command::Regions {
            scenario,
            json,
            n_ep,
            seeds,
            radius,
        }) => commands::regions::run(scenario.as_deref(), json, n_ep, seeds.as_deref(), radius),
        Some(Command::Scan {
            scenario,
            out,
            pose,
            noise,
            h_res,
            v_res,
            v_fov,
            seed,
        }) => commands::scan::run(
            &scenario,
            out,
            pose,
            safe_mra::scene::scan::ScanSettings {
                h_res_deg: h_res,
                v_res_deg: v_res,
                v_fov_deg: v_fov,
                noise,
                seed,
            },
        ),
        Some(Command::Bench {
            regrow: Some(name), ..
        }) => commands::regrow::run(&name),
        Some(Command::Bench {
            n_ep,
            json,
            steps,
            scenario,
            vs_daqp,
            robot,
            without_providers,
            regrow: None,
        }) => commands::bench::run(
            n_ep,
            json,
            steps,
            scenario,
            vs_daqp,
            robot,
            without_providers,
        ),
        Some(Command::Batch { files, jobs, out }) => commands::batch::batch(files, jobs, out),
        Some(Command::Suite {
            scenes,
            seed,
            boxes,
            kind,
            safe_set,
            jobs,
            out,
        }) => commands::batch::suite(scenes, seed, boxes, kind, safe_set, jobs, out),
        Some(Command::Scenarios) => commands::scenarios::run(),
        Some(Command::Bodies { scenario }) => commands::bodies::run(&scenario),
        Some(Command::Poses { scenario, poses }) => commands::poses::run(&scenario, &poses),
        Some(Command::Verify { scenario, motion }) => commands::verify::run(&scenario, &motion),
        Some(Command::Mbm {
            dir,
            robot,
            classes,
            count,
            check,
            jobs,
            out,
        }) => commands::mbm::run(commands::mbm::MbmArgs {
            dir,
            robot,
            classes,
            count,
            check,
            jobs: jobs
                .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())),
            out,
        }),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
