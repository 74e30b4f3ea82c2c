//! Writes `pvhpose.pc` beside the built libraries (`target/<profile>/`), so that a C
//! program builds with `PKG_CONFIG_PATH=target/release pkg-config --cflags --libs pvhpose`.

use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let (Some(out), Some(manifest)) = (
        std::env::var_os("OUT_DIR").map(PathBuf::from),
        std::env::var_os("CARGO_MANIFEST_DIR").map(PathBuf::from),
    ) else {
        return;
    };
    // OUT_DIR is target/<profile>/build/pvhpose-<hash>/out.
    let Some(libdir) = out.ancestors().nth(3) else {
        return;
    };
    let include = manifest.join("..").join("include");
    let include = include.canonicalize().unwrap_or(include);
    let pc = format!(
        "libdir={}\nincludedir={}\n\nName: pvhpose\nDescription: {}\nVersion: {}\n\
         Cflags: -I${{includedir}}\nLibs: -L${{libdir}} -lpvhpose\n\
         Libs.private: -lpthread -ldl -lm -lrt\n",
        libdir.display(),
        include.display(),
        std::env::var("CARGO_PKG_DESCRIPTION").unwrap_or_default(),
        std::env::var("CARGO_PKG_VERSION").unwrap_or_default(),
    );
    if let Err(e) = std::fs::write(libdir.join("pvhpose.pc"), pc) {
        println!("cargo:warning=could not write pvhpose.pc: {e}");
    }
}
