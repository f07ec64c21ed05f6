//! The scenario loader never panics: valid files mutated line by line (values spliced in,
//! lines dropped, duplicated or swapped, keys renamed) end in a scenario or an error. The
//! mutations keep most files parseable TOML, so validation itself is exercised; the test counts
//! how many get past the TOML parser.

use proptest::prelude::*;
use safe_mra::error::Error;
use safe_mra::scenario::{BUILTINS, parse};
use std::sync::atomic::{AtomicUsize, Ordering};

static CASES: AtomicUsize = AtomicUsize::new(0);
static VALIDATED: AtomicUsize = AtomicUsize::new(0);

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("[]".to_string()),
        Just("[[]]".to_string()),
        Just("\"x\"".to_string()),
        Just("1e308".to_string()),
        Just("0".to_string()),
        Just("-1".to_string()),
        Just("18446744073709551615".to_string()),
        (-1e6f64..1e6).prop_map(|v| format!("{v:?}")),
        proptest::collection::vec(-20.0f64..20.0, 0..5).prop_map(|v| format!("{v:?}")),
        proptest::collection::vec(proptest::collection::vec(-20.0f64..20.0, 0..4), 0..5)
            .prop_map(|v| format!("{v:?}")),
    ]
}

#[derive(Debug, Clone)]
enum Mutation {
    Splice(usize, String),
    Drop(usize),
    Duplicate(usize),
    Swap(usize, usize),
    Rename(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        6 => (0usize..200, value()).prop_map(|(l, v)| Mutation::Splice(l, v)),
        1 => (0usize..200).prop_map(Mutation::Drop),
        1 => (0usize..200).prop_map(Mutation::Duplicate),
        1 => (0usize..200, 0usize..200).prop_map(|(a, b)| Mutation::Swap(a, b)),
        1 => (0usize..200).prop_map(Mutation::Rename),
    ]
}

fn apply(text: &str, muts: &[Mutation]) -> String {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    for m in muts {
        let n = lines.len().max(1);
        match m {
            Mutation::Splice(l, v) => {
                // prefer a value of the same TOML type, so that validation sees it
                let idx = (0..n)
                    .map(|k| (l + k) % n)
                    .find(|&k| {
                        lines.get(k).and_then(|line| {
                            line.find(" = ").map(|eq| {
                                let old = line[eq + 3..].trim_start();
                                old.starts_with('[') == v.starts_with('[')
                                    && old.starts_with('"') == v.starts_with('"')
                            })
                        }) == Some(true)
                    })
                    .unwrap_or(l % n);
                if let Some(line) = lines.get_mut(idx)
                    && let Some(eq) = line.find(" = ")
                {
                    *line = format!("{} = {v}", &line[..eq]);
                }
            }
            Mutation::Drop(l) => {
                if !lines.is_empty() {
                    lines.remove(l % n);
                }
            }
            Mutation::Duplicate(l) => {
                if let Some(line) = lines.get(l % n).cloned() {
                    lines.insert(l % n, line);
                }
            }
            Mutation::Swap(a, b) => {
                if !lines.is_empty() {
                    lines.swap(a % n, b % n);
                }
            }
            Mutation::Rename(l) => {
                if let Some(line) = lines.get_mut(l % n)
                    && let Some(eq) = line.find(" = ")
                {
                    *line = format!("{}x{}", &line[..eq], &line[eq..]);
                }
            }
        }
    }
    lines.join("\n")
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]

    #[test]
    fn mutated_scenarios(which in 0usize..4, muts in proptest::collection::vec(mutation(), 1..4)) {
        let text = apply(BUILTINS[which % BUILTINS.len()].2, &muts);
        CASES.fetch_add(1, Ordering::Relaxed);
        match parse(&text) {
            Ok(_) => { VALIDATED.fetch_add(1, Ordering::Relaxed); }
            // TOML errors name a line; validation errors name a field
            Err(Error::Invalid { field, .. }) if !field.starts_with("line ") => {
                VALIDATED.fetch_add(1, Ordering::Relaxed);
            }
            Err(_) => {}
        }
    }
}

#[test]
fn most_mutations_reach_validation() {
    mutated_scenarios();
    let (cases, validated) = (
        CASES.load(Ordering::Relaxed),
        VALIDATED.load(Ordering::Relaxed),
    );
    println!("{validated} of {cases} mutated scenarios got past the TOML parser");
    assert!(
        validated * 5 >= cases * 2,
        "only {validated} of {cases} reached validation"
    );
}
