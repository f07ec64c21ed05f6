//! The scenario loader never panics: arbitrary text, and valid files with arbitrary values
//! spliced in, end in a scenario or an error.

use proptest::prelude::*;
use safe_mra::scenario::parse;

const BASE: &str = r#"
[workspace]
min = [0.0, 0.0]
max = [10.0, 10.0]
[[obstacles]]
min = [4.0, 0.0]
max = [5.0, 6.0]
[robot]
model = "rod"
links = [1.0]
[start]
base = [1.0, 1.0]
angles = [1.5708]
[goal]
base = [8.0, 8.0]
angles = [1.5708]
"#;

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("[]".to_string()),
        Just("[[]]".to_string()),
        Just("\"x\"".to_string()),
        (-1e6f64..1e6).prop_map(|v| format!("{v:?}")),
        proptest::collection::vec(-20.0f64..20.0, 0..5).prop_map(|v| format!("{v:?}")),
        proptest::collection::vec(proptest::collection::vec(-20.0f64..20.0, 0..4), 0..5)
            .prop_map(|v| format!("{v:?}")),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_text(s in "\\PC{0,300}") {
        let _ = parse(&s);
    }

    #[test]
    fn spliced_values(line in 0usize..18, v in value()) {
        let mut lines: Vec<String> = BASE.lines().map(String::from).collect();
        if let Some(l) = lines.get_mut(line) {
            if let Some(eq) = l.find(" = ") {
                *l = format!("{} = {v}", &l[..eq]);
            }
        }
        let _ = parse(&lines.join("\n"));
    }
}
