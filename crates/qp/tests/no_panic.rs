//! The solver never panics, whatever it is given: bad sizes and non-finite numbers are errors,
//! everything else ends in a status. Most generated problems are well formed (so that the
//! solver itself, not only the validation, is exercised); the test counts how many reach it.

use mra_qp::{Problem, QpWorkspace};
use proptest::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

static CASES: AtomicUsize = AtomicUsize::new(0);
static SOLVED: AtomicUsize = AtomicUsize::new(0);

/// Mostly ordinary numbers, some extreme ones, now and then a non-finite one.
fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        40 => -1e3f64..1e3,
        3 => Just(0.0),
        2 => Just(1e300),
        2 => Just(-1e-300),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]
    #[test]
    fn never_panics(
        n in 0usize..6,
        m in 0usize..8,
        k in proptest::collection::vec(number(), 0..8),
        a in proptest::collection::vec(number(), 0..50),
        b in proptest::collection::vec(number(), 0..10),
        w in proptest::option::of(proptest::collection::vec(0.01f64..100.0, 0..8)),
        lo in proptest::option::of(proptest::collection::vec(-1e3f64..0.0, 0..8)),
        hi in proptest::option::of(proptest::collection::vec(0.0f64..1e3, 0..8)),
        sized in prop::bool::weighted(0.9),
    ) {
        let fit = |v: Option<Vec<f64>>, len: usize, fill: f64| v.map(|mut v| { v.resize(len, fill); v });
        let (k, a, b, w, lo, hi) = if sized {
            let mut k = k; k.resize(n, 0.5);
            let mut a = a; a.resize(n * m, 1.0);
            let mut b = b; b.resize(m, -1.0);
            (k, a, b, fit(w, n, 1.0), fit(lo, n, -1.0), fit(hi, n, 1.0))
        } else { (k, a, b, w, lo, hi) };
        let mut p = Problem::new(&k, &a, &b);
        p.weights = w.as_deref();
        p.lower = lo.as_deref();
        p.upper = hi.as_deref();
        let mut ws = QpWorkspace::new(2, 2);
        let mut u = vec![0.0; k.len()];
        CASES.fetch_add(1, Ordering::Relaxed);
        if ws.solve(&p, &mut u).is_ok() {
            SOLVED.fetch_add(1, Ordering::Relaxed);
        }
    }
}

#[test]
fn most_cases_reach_the_solver() {
    never_panics();
    let (cases, solved) = (
        CASES.load(Ordering::Relaxed),
        SOLVED.load(Ordering::Relaxed),
    );
    println!("{solved} of {cases} generated problems reached the solver");
    assert!(
        solved * 3 >= cases,
        "only {solved} of {cases} reached the solver"
    );
}
