//! The active-set solver against Clarabel on random dense QPs of CBF-filter size.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use mra_qp::{Problem, QpWorkspace, reference};
use std::hint::black_box;
use std::time::Duration;

/// Deterministic pseudo-random numbers (no dependency needed for a bench).
fn lcg(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    ((*state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("qp");
    g.measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(300))
        .sample_size(30);
    for n in [3usize, 7, 12, 52] {
        let m = n - 1;
        let mut s = 42u64;
        let probs: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> = (0..32)
            .map(|_| {
                let k: Vec<f64> = (0..n).map(|_| 3.0 * lcg(&mut s)).collect();
                let a: Vec<f64> = (0..n * m).map(|_| lcg(&mut s)).collect();
                let b: Vec<f64> = (0..m).map(|_| -0.5 * lcg(&mut s).abs()).collect();
                (k, a, b)
            })
            .collect();
        let mut ws = QpWorkspace::new(n, m);
        let mut u = vec![0.0; n];
        let mut i = 0;
        g.bench_with_input(BenchmarkId::new("active-set", n), &n, |bch, _| {
            bch.iter(|| {
                let (k, a, b) = &probs[i % probs.len()];
                i += 1;
                black_box(ws.solve(&Problem::new(k, a, b), &mut u).unwrap());
            })
        });
        let mut i = 0;
        g.bench_with_input(BenchmarkId::new("clarabel", n), &n, |bch, _| {
            bch.iter(|| {
                let (k, a, b) = &probs[i % probs.len()];
                i += 1;
                black_box(reference::solve(&Problem::new(k, a, b)).objective);
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
