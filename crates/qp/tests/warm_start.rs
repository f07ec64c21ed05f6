//! The warm start: a solve tries the constraints active at the previous solve first, found by
//! their ids among the loaded ones (general rows, with a zero row skipped among them so that a
//! row's number is not its place, and bounds). Solving the same problem again then adds its
//! active constraints straight away, one iteration each, where a cold solve takes more.

use mra_qp::{Problem, QpWorkspace, Status};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[test]
fn a_second_solve_of_the_same_problem_adds_its_active_set_directly() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let (mut problems, mut direct, mut cold_longer) = (0, 0, 0);
    for _ in 0..300 {
        let n = rng.gen_range(3..=10);
        let m = rng.gen_range(2 * n..=5 * n);
        let k: Vec<f64> = (0..n).map(|_| rng.gen_range(-4.0..4.0)).collect();
        let mut a: Vec<f64> = (0..m * n).map(|_| rng.gen_range(-1.0..1.0)).collect();
        // a zero row (always satisfied) early on: the rows after it load one place earlier;
        // every row holds at u = 0 (b <= 0), inside the bounds: all feasible
        a[n..2 * n].fill(0.0);
        let mut b: Vec<f64> = (0..m).map(|_| rng.gen_range(-1.5..0.0)).collect();
        b[1] = -1.0;
        let lo = vec![-1.0; n];
        let hi: Vec<f64> = (0..n).map(|_| rng.gen_range(0.2..1.0)).collect();
        let problem = Problem::new(&k, &a, &b).with_bounds(&lo, &hi);
        let mut u = vec![0.0; n];
        let mut cold = QpWorkspace::new(n, m);
        cold.settings.warm_start = false;
        if cold.solve(&problem, &mut u).unwrap() != Status::Optimal {
            continue;
        }
        let cold_iterations = cold.iterations();
        let mut warm = QpWorkspace::new(n, m);
        assert_eq!(warm.solve(&problem, &mut u).unwrap(), Status::Optimal);
        let first = u.clone();
        assert_eq!(warm.solve(&problem, &mut u).unwrap(), Status::Optimal);
        let q = warm.active().len();
        problems += 1;
        direct += usize::from(warm.iterations() == q);
        cold_longer += usize::from(cold_iterations > q);
        // the same optimum either way
        for (x, y) in u.iter().zip(&first) {
            assert!((x - y).abs() < 1e-9, "{x} vs {y}");
        }
    }
    eprintln!("{problems} problems, {cold_longer} longer cold, {direct} direct");
    assert!(problems > 200, "{problems} optimal problems");
    // a cold solve needs more than one iteration per active constraint on many of them ...
    assert!(cold_longer * 4 > problems, "{cold_longer} of {problems}");
    // ... the warm one almost never
    assert!(
        direct * 100 >= problems * 97,
        "{direct} of {problems} direct"
    );
}
