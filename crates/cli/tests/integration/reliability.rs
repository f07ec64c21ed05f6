//! The command line under hostile input: every numeric flag range-checked, caps on robot size,
//! the documented safety-first fallback when a QP is infeasible, duplicate JSON keys rejected,
//! arrays answered while they are still being read, streams that survive bad lines, summaries
//! without `inf` or control characters, batch and suite exit codes.

use serde_json::Value;
use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_safe-mra"))
}

fn run(args: &[&str], stdin: &str) -> (i32, String, String) {
    let mut child = bin()
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(stdin.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn fails_with(args: &[&str], stdin: &str, needle: &str) {
    let t0 = Instant::now();
    let (code, _, err) = run(args, stdin);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: expected `{needle}` in {err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        t0.elapsed() < Duration::from_secs(10),
        "{args:?} took {:?}",
        t0.elapsed()
    );
}

const REQ: &str = r#"{"robot": {"model": "mra", "links": [1.0, 0.6, 0.6]}, "base": [0.0, 0.0, 0.2], "angles": [0.1, 0.2, 0.3],
 "ellipsoid": {"center": [0.3, 0.1, 1.0], "matrix": [[0.11, 0, 0], [0, 0.25, 0], [0, 0, 0.16]]}, "nominal": [0.5, -0.2, 0.1, 0.3, 0.0]}"#;

#[test]
fn numeric_flags_are_range_checked() {
    fails_with(&["bench", "--steps", "18446744073709551615"], "", "--steps");
    fails_with(&["bench", "--n-ep", "100000"], "", "--n-ep");
    fails_with(&["suite", "--scenes", "0"], "", "--scenes");
    fails_with(&["suite", "--jobs", "0"], "", "--jobs");
}

#[test]
fn robot_size_is_capped_up_front() {
    let links = vec!["0.001"; 20_000].join(", ");
    let req = REQ.replace("[1.0, 0.6, 0.6]", &format!("[{links}]"));
    fails_with(&["filter"], &req, "at most 256");
}

#[test]
fn an_infeasible_qp_returns_the_documented_stop() {
    // the box forces the base along +x by at least 3 m/s; the ellipsoid's boundary is close
    let req = REQ.replace(
        r#""nominal""#,
        r#""lower": [30.0, -1, -1, -1, -1], "upper": [40.0, 1, 1, 1, 1], "nominal""#,
    );
    let (code, out, err) = run(&["filter"], &req);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["status"], "infeasible");
    assert_eq!(v["fallback"], "stop");
    assert!(
        v["u"]
            .as_array()
            .unwrap()
            .iter()
            .all(|x| x.as_f64() == Some(0.0))
    );
    // a huge nominal input that u = 0 satisfies is scaled, not called infeasible
    let req = REQ.replace(
        "[0.5, -0.2, 0.1, 0.3, 0.0]",
        "[1e308, -1e308, 1e308, 0.0, 1e308]",
    );
    let (_, out, _) = run(&["filter"], &req);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["status"], "optimal", "{out}");
}

#[test]
fn duplicate_json_keys_are_errors() {
    let req = REQ.replace(
        r#""base": [0.0, 0.0, 0.2],"#,
        r#""base": [0.0, 0.0, 0.2], "base": [5.0, 0.0, 0.2],"#,
    );
    fails_with(&["filter"], &req, "duplicate field `base`");
}

#[test]
fn arrays_are_answered_while_they_are_read() {
    let mut child = bin()
        .args(["filter"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let mut stdout = child.stdout.take().unwrap();
    // the first elements of an array that is not finished yet, written from another thread
    let (tx, rx) = std::sync::mpsc::channel::<()>();
    let writer = std::thread::spawn(move || {
        stdin.write_all(b"[").unwrap();
        for i in 0..2000 {
            if i > 0 {
                stdin.write_all(b",").unwrap();
            }
            stdin.write_all(REQ.as_bytes()).unwrap();
        }
        stdin.flush().unwrap();
        // hold the closing bracket back until the reader has seen an answer
        rx.recv().unwrap();
        stdin.write_all(b"]").unwrap();
    });
    let mut buf = [0u8; 256];
    let n = std::io::Read::read(&mut stdout, &mut buf).unwrap();
    assert!(n > 0 && buf[0] == b'[', "no answer before the input ended");
    tx.send(()).unwrap();
    let mut rest = String::new();
    std::io::Read::read_to_string(&mut stdout, &mut rest).unwrap();
    writer.join().unwrap();
    let all = format!("{}{rest}", String::from_utf8_lossy(&buf[..n]));
    let v: Vec<Value> = serde_json::from_str(all.trim()).unwrap();
    assert_eq!(v.len(), 2000);
    assert!(child.wait().unwrap().success());
}

/// `safe-mra filter --stream` with piped stdin and stdout.
fn filter_stream() -> std::process::Child {
    bin()
        .args(["filter", "--stream"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap()
}

#[test]
fn a_stream_survives_bad_lines_and_answers_each_at_once() {
    let mut child = filter_stream();
    let mut stdin = child.stdin.take().unwrap();
    let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
    let one_line = REQ.replace('\n', " ");
    // each answer comes before the next request is sent (flushed per line)
    for line in [one_line.as_str(), "{not json", one_line.as_str()] {
        writeln!(stdin, "{line}").unwrap();
        stdin.flush().unwrap();
        let answer: Value = serde_json::from_str(&lines.next().unwrap().unwrap()).unwrap();
        if line.starts_with("{not") {
            assert!(answer["error"].as_str().unwrap().contains("line 2"));
        } else {
            assert_eq!(answer["status"], "optimal");
        }
    }
    drop(stdin);
    assert!(child.wait().unwrap().success());
}

#[test]
fn a_stream_answers_a_request_while_the_next_one_is_half_sent() {
    // answers may be batched only while whole requests are waiting: a request followed by
    // part of the next must still be answered at once
    let mut child = filter_stream();
    let mut stdin = child.stdin.take().unwrap();
    let stdout = child.stdout.take().unwrap();
    let one_line = REQ.replace('\n', " ");
    let (half, rest) = one_line.split_at(one_line.len() / 2);
    // four whole requests at once (batched), then half of a fifth
    write!(
        stdin,
        "{one_line}\n{one_line}\n{one_line}\n{one_line}\n{half}"
    )
    .unwrap();
    stdin.flush().unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    let reader = std::thread::spawn(move || {
        let mut lines = BufReader::new(stdout).lines();
        for _ in 0..5 {
            let l = lines.next().unwrap().unwrap();
            tx.send(l).unwrap();
        }
    });
    for k in 0..4 {
        let answer = rx
            .recv_timeout(std::time::Duration::from_secs(20))
            .unwrap_or_else(|_| panic!("answer {k} held back while the next request is half sent"));
        let v: Value = serde_json::from_str(&answer).unwrap();
        assert_eq!(v["status"], "optimal");
    }
    writeln!(stdin, "{rest}").unwrap();
    drop(stdin);
    let last: Value =
        serde_json::from_str(&rx.recv_timeout(std::time::Duration::from_secs(20)).unwrap())
            .unwrap();
    assert_eq!(last["status"], "optimal");
    reader.join().unwrap();
    assert!(child.wait().unwrap().success());
}

#[test]
fn summaries_have_no_inf_and_no_control_characters() {
    let dir = std::env::temp_dir().join(format!("safe-mra-rel-{}", std::process::id()));
    let scenario = dir.join("open.toml");
    std::fs::create_dir_all(&dir).unwrap();
    // no obstacle: no clearance; a name with control characters
    std::fs::write(
        &scenario,
        "name = \"open\\u0007\\u001b[31m\"\n[workspace]\nmin = [0.0, 0.0]\nmax = [5.0, 5.0]\n\
         [robot]\nmodel = \"rod\"\nlinks = [0.5]\n[start]\nbase = [1.0, 1.0]\nangles = [0.0]\n\
         [goal]\nbase = [3.0, 3.0]\nangles = [0.0]\n",
    )
    .unwrap();
    let out_dir = dir.join("out");
    let (code, stdout, err) = run(
        &[
            "run",
            scenario.to_str().unwrap(),
            "--no-figures",
            "--out",
            out_dir.to_str().unwrap(),
        ],
        "",
    );
    assert_eq!(code, 0, "{err}");
    assert!(!stdout.contains('\u{1b}') && !stdout.contains('\u{7}'));
    let summary = std::fs::read_to_string(out_dir.join("summary.json")).unwrap();
    assert!(
        !summary.contains(": inf") && !summary.contains("Infinity"),
        "{summary}"
    );
    let v: Value = serde_json::from_str(&summary).unwrap();
    assert!(v["min_clearance"].is_null());
    assert!(!v["scenario"].as_str().unwrap().contains('\u{1b}'));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn every_shipped_scenario_is_a_builtin() {
    let (code, out, _) = run(&["scenarios"], "");
    assert_eq!(code, 0);
    for name in ["maze2d", "mra3d", "chain3d", "maze2d_chain"] {
        assert!(out.contains(name), "{name} missing from: {out}");
    }
    fails_with(&["run", "no_such_scene"], "", "no such built-in");
}

#[test]
fn batch_and_suite_exit_non_zero_when_a_scenario_fails() {
    let dir = std::env::temp_dir().join(format!("safe-mra-batch-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "this is not a scenario").unwrap();
    let out = dir.join("out");
    let (code, stdout, _) = run(
        &[
            "batch",
            "maze2d",
            bad.to_str().unwrap(),
            "--jobs",
            "2",
            "--out",
            out.to_str().unwrap(),
        ],
        "",
    );
    assert_eq!(code, 1, "{stdout}");
    assert!(stdout.contains("1 passed, 1 failed"), "{stdout}");
    let rows = std::fs::read_to_string(out.join("batch.jsonl")).unwrap();
    let rows: Vec<Value> = rows
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[0]["reached_goal"], true);
    assert!(rows[1]["error"].as_str().unwrap().contains("malformed"));
    let (code, stdout, _) = run(
        &["suite", "--scenes", "4", "--out", out.to_str().unwrap()],
        "",
    );
    assert_eq!(code, 0, "{stdout}");
    assert!(
        stdout.trim_end().ends_with("4 passed, 0 failed"),
        "{stdout}"
    );
    std::fs::remove_dir_all(&dir).ok();
}
