//! Gives `libpvhpose.so` its soname (`libpvhpose.so.MAJOR.MINOR`, as cargo-c names 0.x
//! libraries) and, beside the built libraries (`target/<profile>/`), the link
//! `libpvhpose.so.MAJOR.MINOR -> libpvhpose.so` that the soname needs at run time, and a
//! `pvhpose.pc` for building against the build folder:
//! `PKG_CONFIG_PATH=target/release pkg-config --cflags --libs pvhpose`.
//! `capi/install.sh` installs the same into a prefix, with a `pvhpose.pc` of its own.

use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let major = std::env::var("CARGO_PKG_VERSION_MAJOR").unwrap_or_default();
    let minor = std::env::var("CARGO_PKG_VERSION_MINOR").unwrap_or_default();
    let soname = format!("libpvhpose.so.{major}.{minor}");
    let target_os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let elf = target_os == "linux" || target_os.ends_with("bsd");
    if elf {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,{soname}");
    }
    let (Some(out), Some(manifest)) = (
        std::env::var_os("OUT_DIR").map(PathBuf::from),
        std::env::var_os("CARGO_MANIFEST_DIR").map(PathBuf::from),
    ) else {
        return;
    };
    // OUT_DIR is target/<profile>/build/pvhpose-capi-<hash>/out.
    let Some(libdir) = out.ancestors().nth(3) else {
        return;
    };
    #[cfg(unix)]
    if elf {
        let link = libdir.join(&soname);
        if std::fs::symlink_metadata(&link).is_err() {
            if let Err(e) = std::os::unix::fs::symlink("libpvhpose.so", &link) {
                println!("cargo:warning=could not link {}: {e}", link.display());
            }
        }
    }
    let include = manifest.join("..").join("include");
    let include = include.canonicalize().unwrap_or(include);
    let pc = format!(
        "libdir={}\nincludedir={}\n\nName: pvhpose\nDescription: {}\nVersion: {}\n\
         Cflags: -I${{includedir}}\nLibs: -L${{libdir}} -lpvhpose\n\
         Libs.private: -lpthread -ldl -lm -lrt -Wl,-z,noexecstack\n",
        libdir.display(),
        include.display(),
        std::env::var("CARGO_PKG_DESCRIPTION").unwrap_or_default(),
        std::env::var("CARGO_PKG_VERSION").unwrap_or_default(),
    );
    if let Err(e) = std::fs::write(libdir.join("pvhpose.pc"), pc) {
        println!("cargo:warning=could not write pvhpose.pc: {e}");
    }
}
