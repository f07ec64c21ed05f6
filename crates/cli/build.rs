//! Builds DAQP's C sources and the bench shim when the bench-only `daqp` feature is on
//! (`tools/fetch_daqp.sh` fetches the sources; `DAQP_SRC` may point elsewhere).

fn main() {
    println!("cargo::rerun-if-env-changed=DAQP_SRC");
    println!("cargo::rerun-if-changed=daqp/shim.c");
    #[cfg(feature = "daqp")]
    build_daqp();
}

#[cfg(feature = "daqp")]
fn build_daqp() {
    use std::path::PathBuf;
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    let src = std::env::var("DAQP_SRC")
        .map(PathBuf::from)
        .unwrap_or_else(|_| root.join("../../target/daqp-src/daqp-0.11.0/csrc"));
    let include = src.join("include");
    if !include.join("api.h").exists() {
        panic!(
            "the `daqp` feature needs DAQP's C sources: run tools/fetch_daqp.sh (or set DAQP_SRC to \
             a folder with include/ and src/); looked in {}",
            src.display()
        );
    }
    let mut b = cc::Build::new();
    b.include(&include)
        .opt_level(3)
        .flag_if_supported("-fassociative-math")
        .flag_if_supported("-fno-signed-zeros")
        .flag_if_supported("-fno-trapping-math")
        .warnings(false);
    for entry in std::fs::read_dir(src.join("src")).expect("DAQP src folder") {
        let p = entry.expect("entry").path();
        if p.extension().is_some_and(|e| e == "c") {
            b.file(&p);
        }
    }
    b.file(root.join("daqp/shim.c"));
    b.compile("mra_daqp");
}
