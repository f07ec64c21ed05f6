//! One full control step of the MRA CBF-QP (forward kinematics, constraints, QP) for the paper's
//! `mra` model: the O(N_ep) step (cold, as for unrelated random states), the dense reference
//! step, and the same QP solved alone by Clarabel, in the same run.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use mra_qp::{Problem, reference};
use safe_mra::control::{DenseFilter, FilterParams, SafetyFilter};
use safe_mra::testing::{SplitMix, mra_instance, random_mra};
use std::hint::black_box;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("control_step");
    g.measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(300))
        .sample_size(30);
    for n_ep in [2usize, 3, 4, 5, 6, 10, 20, 50, 100] {
        let mut rng = SplitMix::new(1000 + n_ep as u64);
        let robot = random_mra(&mut rng, n_ep);
        let inst: Vec<_> = (0..64).map(|_| mra_instance(&mut rng, &robot)).collect();
        let mut filter = SafetyFilter::new(&robot);
        let params = FilterParams::default();
        let mut k = 0;
        g.bench_with_input(BenchmarkId::new("safe-mra", n_ep), &n_ep, |b, _| {
            b.iter(|| {
                let i = &inst[k % inst.len()];
                k += 1;
                filter.reset_warm_start();
                let out = filter
                    .filter(&robot, &i.config, &i.ellipsoid, &i.nominal, &params)
                    .unwrap();
                black_box(out.u[0]);
            })
        });
        let mut dense = DenseFilter::new(&robot);
        let mut k = 0;
        g.bench_with_input(BenchmarkId::new("dense-reference", n_ep), &n_ep, |b, _| {
            b.iter(|| {
                let i = &inst[k % inst.len()];
                k += 1;
                let out = dense
                    .filter(&robot, &i.config, &i.ellipsoid, &i.nominal, &params)
                    .unwrap();
                black_box(out.u[0]);
            })
        });
        // the same QPs, assembled once, solved by Clarabel
        let qps: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> = inst
            .iter()
            .map(|i| {
                dense
                    .filter(&robot, &i.config, &i.ellipsoid, &i.nominal, &params)
                    .unwrap();
                let (a, b) = dense.constraints();
                (i.nominal.clone(), a.to_vec(), b.to_vec())
            })
            .collect();
        let mut k = 0;
        g.bench_with_input(BenchmarkId::new("clarabel-qp", n_ep), &n_ep, |b, _| {
            b.iter(|| {
                let (kk, a, bb) = &qps[k % qps.len()];
                k += 1;
                black_box(reference::solve(&Problem::new(kk, a, bb)).objective);
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
