//! The committed C header is what cbindgen makes from sdk/src/ffi.rs now. After changing
//! the ABI: `PVHPOSE_BLESS=1 cargo test -p pvhpose-tests --test header` rewrites it.

use std::path::PathBuf;

#[test]
fn committed_header_matches_cbindgen() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let sdk = root.join("sdk");
    let config = cbindgen::Config::from_file(sdk.join("cbindgen.toml")).unwrap();
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_crate(&sdk)
        .with_config(config)
        .generate()
        .expect("cbindgen reads sdk/")
        .write(&mut out);
    let header = root.join("include/pvhpose.h");
    if std::env::var_os("PVHPOSE_BLESS").is_some() {
        std::fs::write(&header, &out).unwrap();
    }
    let committed = std::fs::read(&header).unwrap_or_default();
    assert!(
        committed == out,
        "include/pvhpose.h differs from cbindgen's output; run \
         `PVHPOSE_BLESS=1 cargo test -p pvhpose-tests --test header` and commit it"
    );
    assert!(text_has_joints(&out));
    // The version macros agree with the crate's version.
    let text = String::from_utf8(out).unwrap();
    let v: Vec<&str> = pvhpose::VERSION.split('.').collect();
    for (name, want) in ["MAJOR", "MINOR", "PATCH"].iter().zip(&v) {
        let line = format!("#define PVH_VERSION_{name} {want}");
        assert!(text.contains(&line), "missing `{line}`");
    }
}

fn text_has_joints(h: &[u8]) -> bool {
    let want = format!("#define PVH_NUM_JOINTS {}", pvhpose::skeleton::NUM_JOINTS);
    String::from_utf8_lossy(h).contains(&want)
}
