//! Region size against a reference IRIS: Drake's `Iris` (default options) on the same random 3D
//! box fields and seeds (tests/data/iris_reference.json, made by tools/iris_reference.py). Our
//! ellipsoid's volume must be at least 0.9 of Drake's for 95 % of the seeds and never below 0.5,
//! every seed counted, with every seed inside its polytope. Drake does not keep the seed in
//! its region (on these fields 79 of 256 of its ellipsoids grow away from the seed); ours keeps
//! it in the polytope and lets the ellipsoid grow (`IrisSettings::seed_in_ellipsoid` off, the
//! default of IRIS on its own), so those seeds are compared too (reported apart).

use safe_mra::geometry::Vector;
use safe_mra::regions::{Inflator, IrisSettings};
use safe_mra::scene::Scene;
use serde::Deserialize;

#[derive(Deserialize)]
struct Reference {
    drake: String,
    fields: Vec<Field>,
}

#[derive(Deserialize)]
struct Field {
    boxes: Vec<([f64; 3], [f64; 3])>,
    seeds: Vec<[f64; 3]>,
    drake_volume: Vec<f64>,
    drake_holds_seed: Vec<bool>,
}

#[test]
fn ellipsoids_are_as_large_as_drakes_iris() {
    let text = include_str!("../data/iris_reference.json");
    let r: Reference = serde_json::from_str(text).unwrap();
    let mut inflator = Inflator::<3>::new();
    let settings = IrisSettings::default();
    let mut ratios = Vec::new();
    let mut escaped = Vec::new();
    for (f, field) in r.fields.iter().enumerate() {
        let mut scene = Scene::<3>::new(Vector::<3>::zeros(), Vector::<3>::repeat(10.0)).unwrap();
        for (lo, hi) in &field.boxes {
            scene
                .add_box(Vector::<3>::from(*lo), Vector::<3>::from(*hi), "box")
                .unwrap();
        }
        for (s, (seed, drake)) in field.seeds.iter().zip(&field.drake_volume).enumerate() {
            let p = Vector::<3>::from(*seed);
            let region = inflator.inflate(&scene, &[p], &settings).unwrap();
            assert!(
                region.polytope.contains(&p, 0.0),
                "field {f} seed {s}: seed outside the polytope"
            );
            let ratio = region.ellipsoid.volume() / drake;
            ratios.push((ratio, f, s));
            if !field.drake_holds_seed[s] {
                escaped.push(ratio);
            }
        }
    }
    // where Drake's ellipsoid left the seed, reported apart (and counted above)
    escaped.sort_by(f64::total_cmp);
    eprintln!(
        "{} seeds where Drake's ellipsoid does not hold the seed: our volume / its, median {:.3}, {} below 0.9",
        escaped.len(),
        escaped.get(escaped.len() / 2).copied().unwrap_or(f64::NAN),
        escaped.iter().filter(|r| **r < 0.9).count()
    );
    assert!(
        ratios.len() >= 100,
        "too few comparable seeds: {}",
        ratios.len()
    );
    ratios.sort_by(|a, b| a.0.total_cmp(&b.0));
    let n = ratios.len();
    let below = ratios.iter().filter(|r| r.0 < 0.9).count();
    let worst = ratios[0];
    eprintln!(
        "{n} regions vs Drake {}: median ratio {:.3}, {below} below 0.9, worst {:.3} (field {} seed {})",
        r.drake,
        ratios[n / 2].0,
        worst.0,
        worst.1,
        worst.2
    );
    assert!(
        below as f64 <= 0.05 * n as f64,
        "{below} of {n} below 0.9 of Drake's volume"
    );
    assert!(worst.0 >= 0.5, "worst ratio {worst:?}");
}
