//! Arbitrary bytes as a QP: sizes from the first bytes, numbers from the rest.
#![no_main]
use libfuzzer_sys::fuzz_target;
use mra_qp::{Problem, QpWorkspace};

fuzz_target!(|data: &[u8]| {
    if data.len() < 3 {
        return;
    }
    let n = (data[0] % 8) as usize;
    let m = (data[1] % 10) as usize;
    let nums: Vec<f64> = data[3..]
        .chunks(8)
        .map(|c| {
            let mut b = [0u8; 8];
            b[..c.len()].copy_from_slice(c);
            f64::from_le_bytes(b)
        })
        .collect();
    let take = |k: usize, off: usize| -> Vec<f64> {
        (0..k)
            .map(|i| nums.get(off + i).copied().unwrap_or(0.5))
            .collect()
    };
    let k = take(n, 0);
    let a = take(n * m, n);
    let b = take(m, n + n * m);
    let mut p = Problem::new(&k, &a, &b);
    let (lo, hi) = (take(n, 2 * n + n * m), take(n, 3 * n + n * m));
    if data[2] & 1 == 1 {
        p = p.with_bounds(&lo, &hi);
    }
    let mut ws = QpWorkspace::new(n, m);
    let mut u = vec![0.0; n];
    let _ = ws.solve(&p, &mut u);
});
