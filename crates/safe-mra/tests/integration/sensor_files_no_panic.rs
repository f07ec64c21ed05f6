//! The sensor readers never panic and never allocate without bound: valid PLY (ascii and
//! binary), PCD (ascii, binary and binary_compressed), xyz, PGM and PNG files mutated byte by byte (flips,
//! truncation, insertion, header numbers replaced) end in points or an error. Counts how many
//! mutations still parse, so the test is known to reach the data paths, not only the headers.

use crate::common::mutate::{apply, mutation};
use proptest::prelude::*;
use safe_mra::scene::{cloud, map};
use std::sync::atomic::{AtomicUsize, Ordering};

static CASES: AtomicUsize = AtomicUsize::new(0);
static PARSED: AtomicUsize = AtomicUsize::new(0);

fn points() -> Vec<[f64; 3]> {
    (0..20)
        .map(|i| [i as f64 * 0.1, 1.0 - i as f64 * 0.05, 0.5])
        .collect()
}

fn samples() -> Vec<(&'static str, Vec<u8>)> {
    let pts = points();
    let ascii_ply = {
        let mut s = String::from(
            "ply\nformat ascii 1.0\nelement vertex 20\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nend_header\n",
        );
        for p in &pts {
            s += &format!("{} {} {} 7\n", p[0], p[1], p[2]);
        }
        s.into_bytes()
    };
    let pcd_ascii = {
        let mut s = String::from(
            "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 20\nHEIGHT 1\nPOINTS 20\nDATA ascii\n",
        );
        for p in &pts {
            s += &format!("{} {} {}\n", p[0], p[1], p[2]);
        }
        s.into_bytes()
    };
    let pcd_binary = {
        let mut b = b"VERSION .7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 20\nHEIGHT 1\nPOINTS 20\nDATA binary\n".to_vec();
        for p in &pts {
            for c in p {
                b.extend(c.to_le_bytes());
            }
        }
        b
    };
    let pcd_compressed = {
        let mut raw = Vec::new();
        for k in 0..3 {
            for p in &pts {
                raw.extend((p[k] as f32).to_le_bytes());
            }
        }
        let mut packed = vec![0u8; raw.len() * 2 + 16];
        let c = lzf_rust::compress(&raw, &mut packed).unwrap();
        let mut b = b"VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 20\nHEIGHT 1\nPOINTS 20\nDATA binary_compressed\n".to_vec();
        b.extend((c as u32).to_le_bytes());
        b.extend((raw.len() as u32).to_le_bytes());
        b.extend(&packed[..c]);
        b
    };
    let xyz = pts
        .iter()
        .map(|p| format!("{}, {}, {}\n", p[0], p[1], p[2]))
        .collect::<String>()
        .into_bytes();
    let pgm = {
        let mut b = b"P5\n# map\n8 6\n255\n".to_vec();
        b.extend((0..48).map(|i| if i % 7 == 0 { 0 } else { 254 }));
        b
    };
    let png = {
        let mut out = Vec::new();
        {
            let mut e = png::Encoder::new(&mut out, 8, 6);
            e.set_color(png::ColorType::Grayscale);
            e.set_depth(png::BitDepth::Eight);
            let mut w = e.write_header().unwrap();
            let data: Vec<u8> = (0..48).map(|i| if i % 5 == 0 { 0 } else { 254 }).collect();
            w.write_image_data(&data).unwrap();
        }
        out
    };
    vec![
        ("ply", cloud::write_ply(&pts)),
        ("ply", ascii_ply),
        ("pcd", pcd_ascii),
        ("pcd", pcd_binary),
        ("pcd", pcd_compressed),
        ("xyz", xyz),
        ("pgm", pgm),
        ("png", png),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]
    #[test]
    fn mutated_sensor_files_never_panic(
        which in 0usize..8,
        ms in proptest::collection::vec(mutation(), 1..4),
    ) {
        let (format, mut bytes) = samples().swap_remove(which);
        for m in &ms {
            apply(&mut bytes, m);
        }
        CASES.fetch_add(1, Ordering::Relaxed);
        let ok = match format {
            "pgm" | "png" => map::parse_image(&bytes).is_ok(),
            f => cloud::parse(&bytes, f).is_ok(),
        };
        if ok {
            PARSED.fetch_add(1, Ordering::Relaxed);
        }
    }
}

#[test]
fn the_unmutated_samples_parse() {
    for (format, bytes) in samples() {
        match format {
            "pgm" | "png" => {
                let img = map::parse_image(&bytes).unwrap();
                let (w, h, v) = (img.width, img.height, img.grey);
                assert_eq!((w, h, v.len()), (8, 6, 48), "{format}");
            }
            f => assert_eq!(cloud::parse(&bytes, f).unwrap().len(), 20, "{f}"),
        }
    }
}

#[test]
fn some_mutations_still_parse() {
    // run after (or alongside) the proptest in the same binary: a few hundred of the 3,000
    // mutated files must still parse (mostly flips inside the data), or the test only ever
    // exercised header errors
    mutated_sensor_files_never_panic();
    let (cases, parsed) = (
        CASES.load(Ordering::Relaxed),
        PARSED.load(Ordering::Relaxed),
    );
    eprintln!("{parsed} of {cases} mutated files parsed");
    assert!(parsed * 20 >= cases, "{parsed} of {cases}");
    assert!(
        parsed < cases,
        "every mutation parsed: the mutations do nothing"
    );
}
