//! Region inflation (separating hyperplanes + MVIE) per region: the 2D maze and 3D scenes with
//! 10 and 50 boxes in a 10 m cube (IRIS on its own, `IrisSettings::default()`; and with the route
//! planner's settings), and the box fields Drake's IRIS was run on.

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::SVector;
use safe_mra::regions::{Inflator, IrisSettings};
use safe_mra::scenario::{Scenario, builtin};
use safe_mra::scene::Scene;
use safe_mra::testing::SplitMix;
use std::hint::black_box;
use std::time::Duration;

fn cube_scene(rng: &mut SplitMix, boxes: usize) -> Scene<3> {
    let mut s = Scene::new(SVector::<f64, 3>::zeros(), SVector::<f64, 3>::repeat(10.0)).unwrap();
    while s.obstacles.len() < boxes {
        let c = SVector::<f64, 3>::from_fn(|_, _| rng.range(0.5, 9.5));
        let h = SVector::<f64, 3>::from_fn(|_, _| rng.range(0.2, 0.7));
        s.add_box(
            (c - h).map(|x| x.max(0.0)),
            (c + h).map(|x| x.min(10.0)),
            "o",
        )
        .unwrap();
    }
    s
}

fn free_seeds<const D: usize>(rng: &mut SplitMix, s: &Scene<D>, n: usize) -> Vec<SVector<f64, D>> {
    let mut out = Vec::new();
    while out.len() < n {
        let p = SVector::<f64, D>::from_fn(|_, _| rng.range(0.3, 9.7));
        if s.point_clearance(&p, 0.05).is_ok() {
            out.push(p);
        }
    }
    out
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("region");
    g.measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(300))
        .sample_size(20);
    let mut rng = SplitMix::new(5);
    let Some(Ok(Scenario::D2(maze))) = builtin("maze2d") else {
        panic!("maze2d")
    };
    let seeds = free_seeds(&mut rng, &maze.scene, 32);
    let mut inf2 = Inflator::<2>::new();
    let mut k = 0;
    g.bench_function("maze2d", |b| {
        b.iter(|| {
            let s = seeds[k % seeds.len()];
            k += 1;
            black_box(
                inf2.inflate(&maze.scene, &[s], &IrisSettings::default())
                    .unwrap()
                    .iterations,
            )
        })
    });
    let mut inf3 = Inflator::<3>::new();
    for boxes in [10usize, 50] {
        let scene = cube_scene(&mut rng, boxes);
        let seeds = free_seeds(&mut rng, &scene, 32);
        let mut k = 0;
        g.bench_function(format!("cube_{boxes}_boxes"), |b| {
            b.iter(|| {
                let s = seeds[k % seeds.len()];
                k += 1;
                black_box(
                    inf3.inflate(&scene, &[s], &IrisSettings::default())
                        .unwrap()
                        .iterations,
                )
            })
        });
    }
    // the route planner's settings on the same 10-box scene
    let scene = cube_scene(&mut SplitMix::new(6), 10);
    let seeds = free_seeds(&mut rng, &scene, 32);
    let mut k = 0;
    g.bench_function("cube_10_boxes_route_settings", |b| {
        b.iter(|| {
            let s = seeds[k % seeds.len()];
            k += 1;
            black_box(
                inf3.inflate(&scene, &[s], &IrisSettings::for_route())
                    .unwrap()
                    .iterations,
            )
        })
    });
    // the fields and seeds Drake's IRIS was run on (tests/data/iris_reference.json; its
    // per-region times are in the file: `drake_ms`)
    let (scenes, seeds) = drake_fields();
    let mut k = 0;
    g.bench_function("drake_reference_fields", |b| {
        b.iter(|| {
            let (f, s) = seeds[k % seeds.len()];
            k += 1;
            black_box(
                inf3.inflate(&scenes[f], &[s], &IrisSettings::default())
                    .unwrap()
                    .iterations,
            )
        })
    });
    g.finish();
}

type Seeds = Vec<(usize, SVector<f64, 3>)>;

fn drake_fields() -> (Vec<Scene<3>>, Seeds) {
    let v: serde_json::Value =
        serde_json::from_str(include_str!("../tests/data/iris_reference.json")).unwrap();
    let vec3 = |x: &serde_json::Value| {
        SVector::<f64, 3>::from_iterator(x.as_array().unwrap().iter().map(|c| c.as_f64().unwrap()))
    };
    let mut scenes = Vec::new();
    let mut seeds = Vec::new();
    for (f, field) in v["fields"].as_array().unwrap().iter().enumerate() {
        let mut s =
            Scene::new(SVector::<f64, 3>::zeros(), SVector::<f64, 3>::repeat(10.0)).unwrap();
        for b in field["boxes"].as_array().unwrap() {
            s.add_box(vec3(&b[0]), vec3(&b[1]), "o").unwrap();
        }
        scenes.push(s);
        seeds.extend(
            field["seeds"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| (f, vec3(p))),
        );
    }
    (scenes, seeds)
}

criterion_group!(benches, bench);
criterion_main!(benches);
