//! Arbitrary bytes as a point cloud (every format) and as a map image.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    for format in ["ply", "pcd", "xyz"] {
        let _ = safe_mra::scene::cloud::parse(data, format);
    }
    let _ = safe_mra::scene::map::parse_image(data);
});
