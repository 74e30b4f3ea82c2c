//! The committed C header is what cbindgen makes from capi/src now, and it names nothing
//! but pvhpose's own prefixed C items. After changing the ABI:
//! `PVHPOSE_BLESS=1 cargo test -p pvhpose-tests --test header` rewrites it.

use std::path::PathBuf;

fn generated() -> String {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let capi = root.join("capi");
    let config = cbindgen::Config::from_file(capi.join("cbindgen.toml")).unwrap();
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_crate(&capi)
        .with_config(config)
        .generate()
        .expect("cbindgen reads capi/")
        .write(&mut out);
    String::from_utf8(out).unwrap()
}

#[test]
fn committed_header_matches_cbindgen() {
    let out = generated();
    let header = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../include/pvhpose.h");
    if std::env::var_os("PVHPOSE_BLESS").is_some() {
        std::fs::write(&header, &out).unwrap();
    }
    let committed = std::fs::read_to_string(&header).unwrap_or_default();
    assert!(
        committed == out,
        "include/pvhpose.h differs from cbindgen's output; run \
         `PVHPOSE_BLESS=1 cargo test -p pvhpose-tests --test header` and commit it"
    );
    let want = format!("#define PVH_NUM_JOINTS {}", pvhpose::skeleton::NUM_JOINTS);
    assert!(out.contains(&want), "missing `{want}`");
    // The version macros agree with the crate's version.
    let v: Vec<&str> = pvhpose::VERSION.split('.').collect();
    for (name, want) in ["MAJOR", "MINOR", "PATCH"].iter().zip(&v) {
        let line = format!("#define PVH_VERSION_{name} {want}");
        assert!(out.contains(&line), "missing `{line}`");
    }
}

/// Every name the header defines (macros, enums and their values, structs, typedefs,
/// functions) is prefixed `pvh_` / `PVH_` (or is the include guard); no Rust type, and no
/// rustdoc link syntax, leaks into it.
#[test]
fn header_exports_only_prefixed_c_names() {
    let out = generated();
    let (names, bad) = unprefixed(&out);
    assert!(names.iter().any(|n| n == "pvh_engine_new"), "{names:?}");
    assert!(names.iter().any(|n| n == "PVH_STATUS_PANIC"), "{names:?}");
    assert!(names.iter().any(|n| n == "pvh_engine_options"), "{names:?}");
    assert!(
        bad.is_empty(),
        "unprefixed names or rustdoc links in the header: {bad:?}"
    );
}

/// The check above finds what the header of the C ABI's first version leaked: a Rust enum
/// with unprefixed values, and a rustdoc link in a comment.
#[test]
fn the_prefix_check_finds_a_leaked_rust_enum() {
    let leaked = "// See [`JOINTS`].\nenum Joint {\n  Pelvis = 0,\n  Spine = 1,\n};\n\
                  pvh_status pvh_ok(void);\nvoid joint_helper(int j);\n";
    let (_, bad) = unprefixed(leaked);
    for want in [
        "Joint",
        "Pelvis",
        "Spine",
        "joint_helper",
        "// See [`JOINTS`].",
    ] {
        assert!(bad.iter().any(|b| b == want), "{want} not found in {bad:?}");
    }
    assert!(!bad.iter().any(|b| b == "pvh_ok"), "{bad:?}");
}

/// (every name the header defines, those of them without the prefix and any comment line
/// with rustdoc link syntax).
fn unprefixed(header: &str) -> (Vec<String>, Vec<String>) {
    let mut names = Vec::new();
    let mut bad = Vec::new();
    let mut in_enum = false;
    for line in header.lines().map(str::trim) {
        if line.starts_with("//") || line.starts_with('*') || line.starts_with("/*") {
            if line.contains("[`") || line.contains("`]") {
                bad.push(line.to_string());
            }
            continue;
        }
        let words: Vec<&str> = line
            .split(|c: char| !(c.is_alphanumeric() || c == '_'))
            .filter(|w| !w.is_empty())
            .collect();
        match words.as_slice() {
            ["define", name, ..] => names.push(name.to_string()),
            ["enum", name, ..] => {
                names.push(name.to_string());
                in_enum = !line.ends_with(';');
            }
            ["typedef", .., name] => names.push(name.to_string()),
            ["struct", name, ..] if !line.ends_with(';') => names.push(name.to_string()),
            [value, ..] if in_enum && line.contains('=') && !line.starts_with('#') => {
                names.push(value.to_string())
            }
            _ => {}
        }
        if line.starts_with('}') {
            in_enum = false;
        }
        // A function declaration: `pvh_status pvh_rig_new(` and the like.
        if let Some(open) = line.find('(') {
            if !line.starts_with('#') {
                if let Some(name) = line[..open].split_whitespace().last() {
                    let name = name.trim_start_matches('*');
                    if !name.is_empty() && name.chars().all(|c| c.is_alphanumeric() || c == '_') {
                        names.push(name.to_string());
                    }
                }
            }
        }
    }
    let allowed = |n: &str| {
        n.starts_with("pvh_") || n.starts_with("PVH_") || n == "PVHPOSE_H" || n == "defined"
    };
    bad.extend(names.iter().filter(|n| !allowed(n)).cloned());
    (names, bad)
}
