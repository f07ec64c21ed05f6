//! The solver never panics, whatever it is given: bad sizes and non-finite numbers are errors,
//! everything else ends in a status.

use mra_qp::{Problem, QpWorkspace};
use proptest::prelude::*;

fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -1e3f64..1e3,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(0.0),
        1 => Just(1e300),
        1 => Just(-1e-300),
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
        w in proptest::option::of(proptest::collection::vec(number(), 0..8)),
        lo in proptest::option::of(proptest::collection::vec(number(), 0..8)),
        hi in proptest::option::of(proptest::collection::vec(number(), 0..8)),
        sized in any::<bool>(),
    ) {
        let (k, a, b) = if sized {
            let mut k = k; k.resize(n, 0.5);
            let mut a = a; a.resize(n * m, 1.0);
            let mut b = b; b.resize(m, -1.0);
            (k, a, b)
        } else { (k, a, b) };
        let mut p = Problem::new(&k, &a, &b);
        p.weights = w.as_deref();
        p.lower = lo.as_deref();
        p.upper = hi.as_deref();
        let mut ws = QpWorkspace::new(2, 2);
        let mut u = vec![0.0; k.len()];
        let _ = ws.solve(&p, &mut u);
    }
}
