//! Arbitrary bytes as a scenario file.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = safe_mra::scenario::parse(text);
    }
});
