//! Region inflation on random scenes: exact obstacle-freedom (checked by Clarabel as an
//! independent LP), ellipsoid inside its polytope, seed containment.

use nalgebra::SVector;
use safe_mra::regions::{Inflator, IrisSettings, Region};
use safe_mra::scene::Scene;
use safe_mra::testing::SplitMix;

/// Random boxes (and, in 2D, triangles) in a 10 m workspace.
pub fn random_scene<const D: usize>(rng: &mut SplitMix, n: usize) -> Scene<D> {
    let mut s = Scene::new(SVector::<f64, D>::zeros(), SVector::<f64, D>::repeat(10.0)).unwrap();
    while s.obstacles.len() < n {
        let c = SVector::<f64, D>::from_fn(|_, _| rng.range(0.5, 9.5));
        if D == 2 && rng.uniform() < 0.3 {
            let v: Vec<_> = (0..3)
                .map(|_| {
                    (c + SVector::<f64, D>::from_fn(|_, _| rng.range(-0.8, 0.8)))
                        .map(|x| x.clamp(0.0, 10.0))
                })
                .collect();
            let _ = s.add_polytope(v, "o");
        } else {
            let h = SVector::<f64, D>::from_fn(|_, _| rng.range(0.2, 0.8));
            let lo = (c - h).map(|x| x.max(0.0));
            let hi = (c + h).map(|x| x.min(10.0));
            s.add_box(lo, hi, "o").unwrap();
        }
    }
    s
}

/// A free point (not in any obstacle), by rejection.
pub fn free_point<const D: usize>(rng: &mut SplitMix, s: &Scene<D>) -> SVector<f64, D> {
    loop {
        let p = SVector::<f64, D>::from_fn(|_, _| rng.range(0.2, 9.8));
        if s.point_clearance(&p, 0.05).is_ok() {
            return p;
        }
    }
}

fn check_region<const D: usize>(s: &Scene<D>, r: &Region<D>) {
    crate::common::check_region(s, r, "region");
}

#[test]
fn regions_are_exact_in_2d() {
    let mut rng = SplitMix::new(7);
    let mut inf = Inflator::<2>::new();
    for _ in 0..40 {
        let s = random_scene::<2>(&mut rng, 12);
        for _ in 0..5 {
            let p = free_point(&mut rng, &s);
            let r = inf.inflate(&s, &[p], &IrisSettings::default()).unwrap();
            check_region(&s, &r);
        }
    }
}

#[test]
fn regions_are_exact_in_3d() {
    let mut rng = SplitMix::new(8);
    let mut inf = Inflator::<3>::new();
    for _ in 0..20 {
        let s = random_scene::<3>(&mut rng, 20);
        for _ in 0..5 {
            let p = free_point(&mut rng, &s);
            let r = inf.inflate(&s, &[p], &IrisSettings::default()).unwrap();
            check_region(&s, &r);
        }
    }
}

#[test]
fn segment_seeds_stay_in_their_polytope() {
    let mut rng = SplitMix::new(9);
    let mut inf = Inflator::<2>::new();
    let mut done = 0;
    while done < 60 {
        let s = random_scene::<2>(&mut rng, 10);
        let p = free_point(&mut rng, &s);
        let dir = SVector::<f64, 2>::from_fn(|_, _| rng.range(-1.0, 1.0));
        let q = p + dir.normalize() * 0.5;
        // keep only segments that are themselves free (sampled finely)
        let free = (0..=50).all(|k| {
            s.point_clearance(&(p + (q - p) * (k as f64 / 50.0)), 0.02)
                .is_ok()
        });
        if !free {
            continue;
        }
        let settings = IrisSettings {
            margin: 0.01,
            ..Default::default()
        };
        let r = inf.inflate(&s, &[p, q], &settings).unwrap();
        check_region(&s, &r);
        done += 1;
    }
}

/// The Clarabel oracle read "gave up" (no solution, not infeasible) as "no intersection", so
/// a region it could not decide passed the region tests.
#[test]
#[should_panic(expected = "undecided")]
fn the_clarabel_oracle_fails_the_test_when_it_gives_up() {
    crate::common::oracle_verdict(None, false, "MaxIterations", |_| true);
}

#[test]
fn the_clarabel_oracle_reads_witnesses_and_certified_infeasibility() {
    assert!(crate::common::oracle_verdict(
        Some(&[0.0]),
        false,
        "Solved",
        |_| true
    ));
    assert!(!crate::common::oracle_verdict(
        None,
        true,
        "PrimalInfeasible",
        |_| true
    ));
}
