//! Region size against a reference IRIS: Drake's `Iris` on the same random 3D box fields and
//! seeds (tests/data/iris_reference.json, made by tools/iris_reference.py). Ours keeps every
//! seed in its polytope and lets the ellipsoid grow (`IrisSettings::seed_in_ellipsoid` off, the
//! default of IRIS on its own, as FIRI does). Every seed is compared twice:
//!
//! - with Drake's default options, whose region need not hold the seed at all. Where Drake's
//!   *polytope* holds the seed (225 of 256), ours must reach 0.9 of its ellipsoid's volume. Where
//!   it does not (31), Drake's ellipsoid may sit in free space beyond an obstacle from the seed.
//!   Every seed of ours below 0.9 of Drake's default must be one of those where a segment from
//!   the seed into Drake's ellipsoid crosses a box (`drake_blocked_from_seed`, the crossing point
//!   found is the certificate): there no convex free set holds both the seed and that ellipsoid,
//!   so its volume is not one a region of this seed can have. They are reported, and counted
//!   in the 95 % of all seeds at 0.9 and the floor of 0.5.
//! - with `require_sample_point_is_contained` (Drake's own option that keeps the seed in the
//!   polytope): ours must reach 0.9 of that volume for every seed.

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
    drake_polytope_holds_seed: Vec<bool>,
    drake_contained_volume: Vec<f64>,
    drake_blocked_from_seed: Vec<bool>,
}

/// One seed's volumes: ours over Drake's default region's, and over its seed-holding one's.
struct Compared {
    field: usize,
    seed: usize,
    default: f64,
    contained: f64,
    drake_polytope_holds_seed: bool,
    drake_ellipsoid_holds_seed: bool,
    drake_blocked_from_seed: bool,
}

fn compare_all() -> (String, Vec<Compared>) {
    let text = include_str!("../data/iris_reference.json");
    let r: Reference = serde_json::from_str(text).unwrap();
    let mut inflator = Inflator::<3>::new();
    let settings = IrisSettings::default();
    let mut out = Vec::new();
    for (f, field) in r.fields.iter().enumerate() {
        let mut scene = Scene::<3>::new(Vector::<3>::zeros(), Vector::<3>::repeat(10.0)).unwrap();
        for (lo, hi) in &field.boxes {
            scene
                .add_box(Vector::<3>::from(*lo), Vector::<3>::from(*hi), "box")
                .unwrap();
        }
        for (s, seed) in field.seeds.iter().enumerate() {
            let p = Vector::<3>::from(*seed);
            let region = inflator.inflate(&scene, &[p], &settings).unwrap();
            assert!(
                region.polytope.contains(&p, 0.0),
                "field {f} seed {s}: seed outside the polytope"
            );
            let v = region.ellipsoid.volume();
            out.push(Compared {
                field: f,
                seed: s,
                default: v / field.drake_volume[s],
                contained: v / field.drake_contained_volume[s],
                drake_polytope_holds_seed: field.drake_polytope_holds_seed[s],
                drake_ellipsoid_holds_seed: field.drake_holds_seed[s],
                drake_blocked_from_seed: field.drake_blocked_from_seed[s],
            });
        }
    }
    (r.drake, out)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

#[test]
fn ellipsoids_are_as_large_as_drakes_iris() {
    let (drake, all) = compare_all();
    let n = all.len();
    assert!(n >= 100, "too few seeds: {n}");
    let report = |what: &str, sel: &[&Compared], ratio: fn(&Compared) -> f64| {
        let below: Vec<_> = sel.iter().filter(|c| ratio(c) < 0.9).collect();
        let worst = sel.iter().map(|c| ratio(c)).fold(f64::INFINITY, f64::min);
        eprintln!(
            "{what}: {} seeds, our volume / Drake {drake}'s: median {:.3}, {} below 0.9, worst {worst:.3}",
            sel.len(),
            median(sel.iter().map(|c| ratio(c)).collect()),
            below.len(),
        );
        for c in &below {
            eprintln!(
                "  field {} seed {}: {:.3} (Drake's ellipsoid holds the seed: {}, is beyond a box from it: {})",
                c.field,
                c.seed,
                ratio(c),
                c.drake_ellipsoid_holds_seed,
                c.drake_blocked_from_seed
            );
        }
        below.len()
    };
    let everyone: Vec<&Compared> = all.iter().collect();
    let (held, beyond): (Vec<&Compared>, Vec<&Compared>) =
        all.iter().partition(|c| c.drake_polytope_holds_seed);
    let below_contained = report(
        "every seed, against Drake with require_sample_point_is_contained",
        &everyone,
        |c| c.contained,
    );
    let below_held = report(
        "Drake's default, where its polytope holds the seed",
        &held,
        |c| c.default,
    );
    report(
        "Drake's default, where its polytope does not hold the seed",
        &beyond,
        |c| c.default,
    );
    let below_all = report("Drake's default, every seed", &everyone, |c| c.default);
    assert_eq!(
        below_contained, 0,
        "seeds below 0.9 of Drake's seed-holding region"
    );
    assert_eq!(
        below_held, 0,
        "seeds below 0.9 of Drake's region that holds them"
    );
    assert!(
        below_all as f64 <= 0.05 * n as f64,
        "{below_all} of {n} below 0.9 of Drake's default volume"
    );
    if let Some(c) = all
        .iter()
        .find(|c| c.default < 0.9 && !c.drake_blocked_from_seed)
    {
        panic!(
            "field {} seed {}: {:.3} of Drake's default volume, and nothing blocks its ellipsoid from the seed",
            c.field, c.seed, c.default
        );
    }
    let worst = all.iter().map(|c| c.default).fold(f64::INFINITY, f64::min);
    assert!(worst >= 0.5, "worst ratio to Drake's default {worst:.3}");
}
