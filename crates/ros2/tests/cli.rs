//! The node's command line: bad input is refused with a message naming it and exit 2, before
//! any DDS traffic (the closed loop against a DDS robot is `test_node.py`, run under
//! `unshare -n`).

use std::process::Command;

fn node(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_safe-mra-ros2"))
        .args(args)
        .output()
        .expect("the node runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn an_unknown_scenario_is_refused_naming_the_built_ins() {
    let (code, err) = node(&["no_such_scenario"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("no_such_scenario") && err.contains("mobile_arm"),
        "{err}"
    );
}

#[test]
fn unsupported_ros_arguments_are_refused() {
    let (code, err) = node(&["mobile_arm", "--ros-args", "-p", "rate:=100"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("\"-p\" is not supported"), "{err}");
    let (code, err) = node(&["mobile_arm", "--ros-args", "-r", "cmd_vel"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("not from:=to"), "{err}");
}

#[test]
fn a_rate_that_is_no_rate_is_refused() {
    for rate in ["0", "-5", "NaN", "1e9"] {
        let arg = format!("--rate={rate}");
        let (code, err) = node(&["maze2d", &arg]);
        assert_eq!(code, 2, "{rate}: {err}");
        assert!(err.contains("--rate"), "{rate}: {err}");
    }
}

#[test]
fn a_domain_id_out_of_range_is_refused() {
    let out = Command::new(env!("CARGO_BIN_EXE_safe-mra-ros2"))
        .arg("maze2d")
        .env("ROS_DOMAIN_ID", "300")
        .output()
        .expect("the node runs");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("ROS_DOMAIN_ID=300"));
}
