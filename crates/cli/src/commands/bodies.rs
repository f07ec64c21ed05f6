//! `safe-mra bodies SCENARIO`: the robot's collision bodies as the controller sees them (each
//! body's links, edge points and radius), the regions' margin, each edge point's depth, and the
//! self-collision pairs the controller keeps apart.

use super::run::load;
use crate::io::CliResult;
use safe_mra::kinematics::Kinematics;
use safe_mra::scenario::{Problem, Scenario};
use std::io::Write;
use std::process::ExitCode;

pub fn run(scenario: &str) -> CliResult<ExitCode> {
    match load(Some(scenario), None)? {
        Scenario::D2(p) => print(&p),
        Scenario::D3(p) => print(&p),
    }
    Ok(ExitCode::SUCCESS)
}

fn print<const D: usize>(p: &Problem<D>) {
    // a closed pipe (`| head`) ends the listing quietly
    let _ = write_listing(p, &mut std::io::stdout().lock());
}

fn write_listing<const D: usize>(p: &Problem<D>, out: &mut impl Write) -> std::io::Result<()> {
    let pi = std::f64::consts::PI;
    let mut volume = 0.0;
    writeln!(
        out,
        "{}: {} bodies on {} edge points",
        p.name,
        p.bodies.len(),
        p.robot.edge_points()
    )?;
    writeln!(out, "body  frame  points    radius (m)  links")?;
    let mut pts = vec![safe_mra::geometry::Vector::<D>::zeros(); p.robot.edge_points()];
    p.robot.positions(&p.start, &mut pts);
    for (k, b) in p.bodies.iter().enumerate() {
        let (frame, links) = p
            .body_links
            .get(k)
            .map(|(f, l)| (f.to_string(), l.join(" ")))
            .unwrap_or_else(|| ("-".into(), format!("link {}", k + 1)));
        let len = (pts[b.a] - pts[b.b]).norm();
        volume += pi * b.radius * b.radius * len + 4.0 / 3.0 * pi * b.radius.powi(3);
        writeln!(
            out,
            "{:4}  {:>5}  {:>3}-{:<3}  {:10.4}  {}",
            k + 1,
            frame,
            b.a + 1,
            b.b + 1,
            b.radius,
            links
        )?;
    }
    writeln!(
        out,
        "regions keep {:.4} m from obstacles; deepest edge point {:.4} m more; bodies' volume {:.5} m^3 (sum)",
        p.radius,
        (0..p.robot.edge_points())
            .map(|i| p.robot.point_radius(i))
            .fold(0.0, f64::max),
        volume
    )?;
    match &p.self_collision {
        Some(sc) => writeln!(
            out,
            "self-collision: {} body pairs kept apart",
            sc.pairs().len()
        )?,
        None => writeln!(
            out,
            "self-collision: none (the paper's models have no self-collision model)"
        )?,
    }
    for w in &p.warnings {
        writeln!(out, "warning: {w}")?;
    }
    Ok(())
}
