//! Every integration test of the CLI in one binary (one link instead of one per file).

mod bad_scenarios;
mod fail_closed;
mod filter;
mod mbm;
mod reliability;
mod sensors;
mod urdf;
mod viewer;

/// Runs `cmd` to its end: its output, or the test fails with its standard error.
pub(crate) fn run_ok(cmd: &mut std::process::Command) -> std::process::Output {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}
