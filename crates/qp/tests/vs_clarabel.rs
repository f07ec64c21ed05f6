//! The active-set solver against Clarabel on seeded random instances of every kind the safety
//! filter can produce: generic, redundant, parallel, nearly degenerate, bounded, weighted and
//! infeasible constraint sets. Status must agree; objectives within 1e-8 relative.

use mra_qp::{Problem, QpWorkspace, Status, reference};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

struct Instance {
    k: Vec<f64>,
    w: Option<Vec<f64>>,
    a: Vec<f64>,
    b: Vec<f64>,
    lo: Option<Vec<f64>>,
    hi: Option<Vec<f64>>,
}

fn normal(rng: &mut ChaCha8Rng) -> f64 {
    // Box-Muller
    let u1: f64 = rng.gen_range(1e-12..1.0);
    let u2: f64 = rng.r#gen();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

fn instance(rng: &mut ChaCha8Rng, kind: usize) -> Instance {
    let n = rng.gen_range(2..=14);
    let m = rng.gen_range(1..=3 * n);
    let x0: Vec<f64> = (0..n).map(|_| 2.0 * normal(rng)).collect();
    let k: Vec<f64> = (0..n).map(|_| 3.0 * normal(rng)).collect();
    let mut a = Vec::with_capacity(m * n);
    let mut b = Vec::with_capacity(m);
    let push = |a: &mut Vec<f64>, b: &mut Vec<f64>, row: &[f64], slack: f64| {
        let ax: f64 = row.iter().zip(&x0).map(|(r, x)| r * x).sum();
        a.extend_from_slice(row);
        b.push(ax - slack);
    };
    for i in 0..m {
        let row: Vec<f64> = (0..n).map(|_| normal(rng)).collect();
        let slack = if rng.gen_bool(0.3) {
            0.0
        } else {
            rng.gen_range(0.0..2.0)
        };
        match kind {
            // redundant: exact and scaled copies of earlier rows
            1 if i > 0 && rng.gen_bool(0.5) => {
                let j = rng.gen_range(0..i);
                let s = rng.gen_range(0.1..10.0);
                let prev: Vec<f64> = a[j * n..(j + 1) * n].iter().map(|v| v * s).collect();
                let pb = b[j] * s;
                a.extend_from_slice(&prev);
                b.push(
                    pb - if rng.gen_bool(0.5) {
                        0.0
                    } else {
                        rng.gen_range(0.0..1.0)
                    },
                );
            }
            // parallel opposite rows: slabs
            2 if i > 0 && rng.gen_bool(0.5) => {
                let j = rng.gen_range(0..i);
                let neg: Vec<f64> = a[j * n..(j + 1) * n].iter().map(|v| -v).collect();
                push(&mut a, &mut b, &neg, slack);
            }
            // nearly degenerate: tiny perturbations of earlier rows
            3 if i > 0 && rng.gen_bool(0.6) => {
                let j = rng.gen_range(0..i);
                let eps = 10f64.powf(rng.gen_range(-9.0..-4.0));
                let near: Vec<f64> = a[j * n..(j + 1) * n]
                    .iter()
                    .map(|v| v + eps * normal(rng))
                    .collect();
                push(&mut a, &mut b, &near, slack);
            }
            _ => push(&mut a, &mut b, &row, slack),
        }
    }
    let mut inst = Instance {
        k,
        w: None,
        a,
        b,
        lo: None,
        hi: None,
    };
    if kind == 4 || rng.gen_bool(0.2) {
        inst.w = Some(
            (0..n)
                .map(|_| 10f64.powf(rng.gen_range(-2.0..2.0)))
                .collect(),
        );
    }
    if kind == 5 || rng.gen_bool(0.2) {
        let lo: Vec<f64> = x0
            .iter()
            .map(|x| {
                if rng.gen_bool(0.2) {
                    f64::NEG_INFINITY
                } else {
                    x - rng.gen_range(0.0..2.0)
                }
            })
            .collect();
        let hi: Vec<f64> = x0
            .iter()
            .map(|x| {
                if rng.gen_bool(0.2) {
                    f64::INFINITY
                } else {
                    x + rng.gen_range(0.0..2.0)
                }
            })
            .collect();
        inst.lo = Some(lo);
        inst.hi = Some(hi);
    }
    if kind == 6 {
        // infeasible: a row and its negation with an empty gap between them
        let j = rng.gen_range(0..m);
        let row: Vec<f64> = inst.a[j * n..(j + 1) * n].to_vec();
        let gap = rng.gen_range(0.01..1.0);
        inst.a.extend(row.iter().map(|v| -v));
        inst.b.push(-inst.b[j] + gap);
    }
    if kind == 7 {
        // infeasible: bounds contradicting a row
        let lo = vec![-1.0; n];
        let hi = vec![1.0; n];
        let row: Vec<f64> = vec![1.0; n];
        inst.a.extend_from_slice(&row);
        inst.b.push(n as f64 + rng.gen_range(0.01..1.0));
        inst.lo = Some(lo);
        inst.hi = Some(hi);
    }
    inst
}

fn problem(inst: &Instance) -> Problem<'_> {
    let mut p = Problem::new(&inst.k, &inst.a, &inst.b);
    if let Some(w) = &inst.w {
        p = p.with_weights(w);
    }
    if let (Some(lo), Some(hi)) = (&inst.lo, &inst.hi) {
        p = p.with_bounds(lo, hi);
    }
    p
}

fn max_violation(p: &Problem<'_>, u: &[f64]) -> f64 {
    let n = p.n();
    let mut v: f64 = 0.0;
    for r in 0..p.m() {
        let ax: f64 = (0..n).map(|c| p.a[r * n + c] * u[c]).sum();
        let scale = 1.0 + p.a[r * n..(r + 1) * n].iter().map(|x| x.abs()).sum::<f64>();
        v = v.max((p.b[r] - ax) / scale);
    }
    if let (Some(lo), Some(hi)) = (p.lower, p.upper) {
        for c in 0..n {
            v = v.max(lo[c] - u[c]).max(u[c] - hi[c]);
        }
    }
    v
}

/// Stationarity `W (u - K) = sum lambda_i a_i` with `lambda >= 0` over the active set, and
/// complementarity (active constraints hold with equality), relative to the problem's scale.
fn kkt_residual(p: &Problem<'_>, u: &[f64], ws: &QpWorkspace) -> f64 {
    use mra_qp::Constraint;
    let n = p.n();
    let mut g: Vec<f64> = (0..n)
        .map(|i| p.weights.map_or(1.0, |w| w[i]) * (u[i] - p.target[i]))
        .collect();
    let scale = 1.0 + g.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let mut res: f64 = 0.0;
    for (c, &lam) in ws.active().iter().zip(ws.multipliers()) {
        res = res.max(-lam / scale);
        match *c {
            Constraint::Row(r) => {
                let row = &p.a[r * n..(r + 1) * n];
                let ax: f64 = row.iter().zip(u).map(|(a, x)| a * x).sum();
                let rs = 1.0 + row.iter().map(|v| v.abs()).sum::<f64>();
                res = res.max((ax - p.b[r]).abs() / rs / (1.0 + p.b[r].abs()));
                for i in 0..n {
                    g[i] -= lam * row[i];
                }
            }
            Constraint::Lower(j) => g[j] -= lam,
            Constraint::Upper(j) => g[j] += lam,
        }
    }
    res.max(g.iter().map(|v| v.abs()).fold(0.0, f64::max) / scale)
}

#[test]
fn agrees_with_clarabel_on_10000_instances() {
    let mut rng = ChaCha8Rng::seed_from_u64(20261213);
    let mut ws = QpWorkspace::new(4, 4);
    let mut counts = [0usize; 3]; // optimal, infeasible, with active constraints
    let mut inconclusive = 0;
    for case in 0..10_000 {
        let kind = case % 8;
        let inst = instance(&mut rng, kind);
        let p = problem(&inst);
        let mut u = vec![0.0; p.n()];
        let status = ws.solve(&p, &mut u).unwrap();
        let r = reference::solve(&p);
        match (&r.solution, status) {
            (Some(_), Status::Optimal) => {
                counts[0] += 1;
                if !ws.active().is_empty() {
                    counts[2] += 1;
                }
                let ours = ws.objective();
                assert!(
                    kkt_residual(&p, &u, &ws) <= 1e-8,
                    "case {case}: KKT residual"
                );
                // Clarabel's "AlmostSolved" is a reduced-accuracy answer: ours, certified by KKT
                // above, must then be at least as good; otherwise the two must agree.
                let agree = if r.status == "AlmostSolved" {
                    ours <= r.objective + 1e-8 * (1.0 + r.objective.abs())
                } else {
                    (ours - r.objective).abs() <= 1e-8 * (1.0 + r.objective.abs())
                };
                assert!(
                    agree,
                    "case {case} kind {kind}: objective {ours} vs Clarabel {} ({}), our violation {}, ref violation {}",
                    r.objective,
                    r.status,
                    max_violation(&p, &u),
                    max_violation(&p, r.solution.as_ref().unwrap())
                );
                assert!(
                    max_violation(&p, &u) <= 1e-9,
                    "case {case}: infeasible output"
                );
            }
            (None, Status::Infeasible { .. }) if r.infeasible => counts[1] += 1,
            // Clarabel gave up (InsufficientProgress, MaxIterations): ours must carry a KKT
            // certificate instead; such cases must stay rare.
            (None, Status::Optimal) if !r.infeasible => {
                assert!(
                    kkt_residual(&p, &u, &ws) <= 1e-8,
                    "case {case}: KKT residual"
                );
                assert!(
                    max_violation(&p, &u) <= 1e-9,
                    "case {case}: infeasible output"
                );
                inconclusive += 1;
            }
            (ref_sol, s) => panic!(
                "case {case} kind {kind}: ours {s:?}, Clarabel {} (solved: {})",
                r.status,
                ref_sol.is_some()
            ),
        }
    }
    eprintln!(
        "optimal {}, infeasible {}, with active constraints {}, Clarabel inconclusive {inconclusive}",
        counts[0], counts[1], counts[2]
    );
    assert!(
        inconclusive <= 50,
        "Clarabel failed on {inconclusive} instances"
    );
    assert!(counts[1] >= 1000, "too few infeasible cases: {counts:?}");
    assert!(
        counts[2] >= 5000,
        "too few cases with active constraints: {counts:?}"
    );
}
