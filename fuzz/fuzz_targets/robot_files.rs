//! Arbitrary bytes as a collision mesh (STL, OBJ, COLLADA), a URDF and the XML/YAML guards.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    for format in ["stl", "obj", "dae"] {
        let _ = safe_mra::import::mesh::parse(data, format);
    }
    if let Ok(text) = std::str::from_utf8(data) {
        let opt = safe_mra::import::UrdfOptions {
            file: "fuzz.urdf".into(),
            base_link: "base_link".into(),
            tip_link: "tool".into(),
            base: safe_mra::kinematics::BaseModel::Fixed,
            package_dirs: vec![],
            radius: None,
            max_excess: None,
        };
        let _ = safe_mra::import::urdf::load_text(text, &opt);
        let _ = safe_mra::input::check_yaml_expansion(text, safe_mra::input::MAX_YAML_NODES);
    }
});
