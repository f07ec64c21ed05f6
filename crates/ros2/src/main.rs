//! `safe-mra-ros2 SCENARIO [--rate HZ] [--duration S] [--follow-route] [--ros-args -r from:=to ..]`:
//! the safety filter as a ROS 2 node between a robot's planner and its wheels and joints
//! (see the `node` module for the topics and what fails closed). Plans the scenario's route
//! (its safe sets) at start, then filters every joint state it receives.
//!
//! ```text
//! safe-mra-ros2 mobile_arm --rate 200 --ros-args -r /cmd_vel:=/base_controller/cmd_vel
//! ```

mod bridge;
mod cloud;
mod markers;
mod msg;
mod node;
mod realtime;
mod remap;

use clap::Parser;
use safe_mra::scenario::Scenario;
use std::process::ExitCode;

/// The safe-mra safety filter as a ROS 2 node (DDS, no ROS installation needed).
#[derive(Parser, Debug)]
#[command(name = "safe-mra-ros2", version)]
struct Args {
    /// Scenario file or built-in name (its scene, robot and route).
    scenario: String,
    /// Control rate (Hz): inputs older than two periods are stale.
    #[arg(long, default_value_t = 200.0)]
    rate: f64,
    /// Stop after this many seconds and print a JSON summary (default: run until killed).
    #[arg(long)]
    duration: Option<f64>,
    /// The world frame: the odometry's and the markers' frame.
    #[arg(long, default_value = "odom")]
    frame: String,
    /// A nominal older than this (s) counts as zero.
    #[arg(long, default_value_t = 0.25)]
    nominal_timeout: f64,
    /// Drive the scenario's own route instead of listening to the nominal topics.
    #[arg(long)]
    follow_route: bool,
    /// Run the control loop and the DDS threads under SCHED_FIFO at this priority (1-99;
    /// needs CAP_SYS_NICE), as a real-time control loop runs.
    #[arg(long)]
    realtime: Option<i32>,
    /// A cloud's voxel on /points (m): every point an occupied cube of this side.
    #[arg(long, default_value_t = 0.05)]
    voxel: f64,
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("safe-mra-ros2: error: {e}");
            ExitCode::from(2)
        }
    }
}

fn run() -> Result<(), String> {
    let all: Vec<String> = std::env::args().collect();
    let split = all.iter().position(|a| a == "--ros-args");
    let (mine, ros) = match split {
        Some(k) => (&all[..k], &all[k + 1..]),
        None => (&all[..], &[][..]),
    };
    // clap's own errors (exit 2) and --help (exit 0)
    let args = Args::try_parse_from(mine).unwrap_or_else(|e| e.exit());
    let ros = remap::RosArgs::parse(ros)?;
    let domain = match std::env::var("ROS_DOMAIN_ID") {
        Ok(v) if !v.is_empty() => v
            .parse::<u16>()
            .ok()
            .filter(|d| *d <= 232)
            .ok_or_else(|| format!("ROS_DOMAIN_ID={v} is not a domain (0 to 232)"))?,
        _ => 0,
    };
    let opt = node::Options {
        rate: args.rate,
        duration: args.duration,
        frame: args.frame,
        nominal_timeout: args.nominal_timeout,
        follow_route: args.follow_route,
        domain,
        voxel: args.voxel,
        realtime: args.realtime,
        ros,
    };
    opt.validate()?;
    let scenario = safe_mra::scenario::load(&args.scenario).map_err(|e| e.to_string())?;
    let summary = match scenario {
        Scenario::D2(p) => serve(&p, &opt),
        Scenario::D3(p) => serve(&p, &opt),
    }?;
    println!(
        "{}",
        serde_json::to_string(&summary).map_err(|e| e.to_string())?
    );
    Ok(())
}

fn serve<const D: usize>(
    p: &safe_mra::scenario::Problem<D>,
    opt: &node::Options,
) -> Result<node::RunSummary, String> {
    let plan = safe_mra::pipeline::plan_problem(p).map_err(|e| format!("{}: {e}", p.name))?;
    eprintln!(
        "safe-mra-ros2: {} planned: {} safe sets; listening on {} at {} Hz",
        p.name,
        plan.route.len(),
        opt.ros.resolve(node::topics::JOINT_STATES),
        opt.rate
    );
    node::run(p, &plan, opt).map_err(|e| e.to_string())
}
