//! The robot-file, mesh, map-YAML and saved-region readers never panic, abort or allocate
//! without bound: valid URDF, COLLADA, OBJ, STL, map YAML and regions.json files mutated byte
//! by byte (flips, truncation, insertion, header numbers replaced) end in a value or an error.
//! Counts how many mutations still parse, so the test reaches past the first syntax check.

use crate::common::mutate::{apply, mutation};
use proptest::prelude::*;
use safe_mra::geometry::Vector;
use safe_mra::import::{UrdfOptions, mesh, urdf};
use safe_mra::kinematics::BaseModel;
use safe_mra::regions::{Inflator, IrisSettings, saved::read_regions};
use safe_mra::report::region_json;
use safe_mra::scene::{Scene, map};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

static CASES: AtomicUsize = AtomicUsize::new(0);
static PARSED: AtomicUsize = AtomicUsize::new(0);

const URDF: &str = r#"<robot name="t">
  <link name="base_link"><collision><origin xyz="0 0 0.1"/><geometry><box size="0.4 0.4 0.2"/></geometry></collision></link>
  <link name="torso"><collision><origin xyz="0.1 0 0.4"/><geometry><cylinder radius="0.1" length="0.8"/></geometry></collision></link>
  <link name="upper"><collision><origin xyz="0.25 0 0" rpy="0 1.5708 0"/><geometry><capsule radius="0.05" length="0.5"/></geometry></collision></link>
  <link name="hand"><collision><geometry><sphere radius="0.06"/></geometry></collision></link>
  <joint name="lift" type="prismatic"><parent link="base_link"/><child link="torso"/><origin xyz="0 0 0.2"/><axis xyz="0 0 1"/><limit lower="0" upper="0.3" velocity="0.1" effort="1"/></joint>
  <joint name="shoulder" type="revolute"><parent link="torso"/><child link="upper"/><origin xyz="0.2 0 0.6"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="wrist" type="fixed"><parent link="upper"/><child link="hand"/><origin xyz="0.5 0 0"/></joint>
</robot>"#;

const DAE: &str = r##"<?xml version="1.0"?><COLLADA><asset><unit meter="0.01"/></asset>
<library_geometries><geometry id="g"><mesh><source id="pos"><float_array id="pa" count="9">1 0 0 0 2 0 0 0 3</float_array>
<technique_common><accessor source="#pa" count="3" stride="3"/></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#pos"/></vertices></mesh></geometry></library_geometries>
<library_nodes><node id="n"><translate>1 2 3</translate><instance_geometry url="#g"/></node></library_nodes>
<library_visual_scenes><visual_scene id="s"><node><rotate>0 0 1 90</rotate><instance_geometry url="#g"/><instance_node url="#n"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene></COLLADA>"##;

const OBJ: &str =
    "# a tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";

const YAML: &str = "image: m.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";

fn stl() -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend(2u32.to_le_bytes());
    for t in 0..2 {
        b.extend([0u8; 12]);
        for v in 0..3 {
            for c in 0..3 {
                b.extend(((t + v + c) as f32 * 0.1).to_le_bytes());
            }
        }
        b.extend([0u8; 2]);
    }
    b
}

fn scene() -> Scene<2> {
    let mut s = Scene::new(Vector::<2>::zeros(), Vector::<2>::repeat(10.0)).unwrap();
    s.add_box(Vector::<2>::new(4.0, 0.0), Vector::<2>::new(5.0, 6.0), "o")
        .unwrap();
    s
}

fn regions_json() -> Vec<u8> {
    let s = scene();
    let mut inf = Inflator::<2>::new();
    let r: Vec<_> = [[2.0, 3.0], [7.0, 8.0]]
        .iter()
        .map(|p| {
            inf.inflate(&s, &[Vector::<2>::from(*p)], &IrisSettings::default())
                .unwrap()
        })
        .collect();
    serde_json::json!({"dim": 2, "regions": r.iter().map(region_json).collect::<Vec<_>>()})
        .to_string()
        .into_bytes()
}

/// The folder of the map image, written once per process (tests run in parallel threads: a
/// rewrite while another thread reads it would be a race, not a reader bug).
fn dir() -> PathBuf {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("safe-mra-robotfiles-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let mut pgm = b"P5\n4 3\n255\n".to_vec();
        pgm.extend([0u8, 0, 0, 0, 254, 254, 205, 254, 254, 254, 254, 0]);
        std::fs::write(d.join("m.pgm"), pgm).unwrap();
        d
    })
    .clone()
}

fn samples() -> Vec<(&'static str, Vec<u8>)> {
    vec![
        ("urdf", URDF.as_bytes().to_vec()),
        ("dae", DAE.as_bytes().to_vec()),
        ("obj", OBJ.as_bytes().to_vec()),
        ("stl", stl()),
        ("yaml", YAML.as_bytes().to_vec()),
        ("regions", regions_json()),
    ]
}

/// Reads `bytes` as a file of kind `kind`; whether it parsed.
fn read(kind: &str, bytes: &[u8], case: usize) -> bool {
    match kind {
        "urdf" => {
            let Ok(text) = std::str::from_utf8(bytes) else {
                return false;
            };
            let opt = UrdfOptions {
                file: dir().join("t.urdf"),
                base_link: "base_link".into(),
                tip_link: "hand".into(),
                base: BaseModel::HolonomicYaw,
                package_dirs: vec![],
                radius: None,
                max_excess: None,
            };
            urdf::load_text(text, &opt).is_ok()
        }
        "dae" | "obj" | "stl" => mesh::parse(bytes, kind).is_ok(),
        "yaml" => {
            let p = dir().join(format!("m{case}.yaml"));
            std::fs::write(&p, bytes).unwrap();
            let ok = map::read(&p).is_ok();
            std::fs::remove_file(&p).ok();
            ok
        }
        "regions" => {
            let Ok(text) = std::str::from_utf8(bytes) else {
                return false;
            };
            read_regions::<2>(text, &scene(), 0.0).is_ok()
        }
        other => unreachable!("{other}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2400, ..ProptestConfig::default() })]
    #[test]
    fn mutated_robot_files_never_panic(
        which in 0usize..6,
        ms in proptest::collection::vec(mutation(), 1..4),
    ) {
        let (kind, mut bytes) = samples().swap_remove(which);
        for m in &ms {
            apply(&mut bytes, m);
        }
        let case = CASES.fetch_add(1, Ordering::Relaxed);
        if read(kind, &bytes, case) {
            PARSED.fetch_add(1, Ordering::Relaxed);
        }
    }
}

#[test]
fn the_unmutated_samples_parse() {
    for (i, (kind, bytes)) in samples().into_iter().enumerate() {
        assert!(read(kind, &bytes, 1_000_000 + i), "{kind}");
    }
}

#[test]
fn some_mutations_still_parse() {
    mutated_robot_files_never_panic();
    let (cases, parsed) = (
        CASES.load(Ordering::Relaxed),
        PARSED.load(Ordering::Relaxed),
    );
    eprintln!("{parsed} of {cases} mutated robot, mesh, map and region files parsed");
    assert!(parsed * 20 >= cases, "{parsed} of {cases}");
    assert!(
        parsed < cases,
        "every mutation parsed: the mutations do nothing"
    );
}
