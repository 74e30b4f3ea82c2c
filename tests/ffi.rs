//! The C ABI from C and C++: ffi-tests/test_api.c (C11) and test_api.cpp (C++17), built
//! with `-Wall -Wextra -Werror -pedantic` against include/pvhpose.h, linked once against
//! the shared and once against the static library, run on a held-out clip rendered here
//! from the bundled motion capture; the C program once more under valgrind (memcheck:
//! no leak, no invalid access) when valgrind is installed (required with
//! `PVHPOSE_REQUIRE_VALGRIND=1`, as `.ci/run` sets). The memcheck run uses the native
//! backend's portable kernels (`PVHPOSE_KERNEL=portable`): valgrind runs the AVX2 ones
//! about 10x slower than the rest of the program (measured: 102 s against 9 s for one
//! frame under `--tool=none`, against 0.4 s without valgrind), and every vector kernel
//! is tested against the portable one in pvhpose-native's own tests.

use pvhpose_cli::clip::{write_for_c, ClipFrame};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The model card's bound for one short test-unseen clip (onnx/README.md).
const BOUND_MM: f64 = 100.0;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// target/<profile>, where cargo puts libpvhpose.so and libpvhpose.a.
fn lib_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    // target/<profile>/deps/ffi-<hash>
    exe.parent().unwrap().parent().unwrap().to_path_buf()
}

/// The clip, the rig and the bad inputs the programs read.
fn write_inputs(dir: &Path, frames: usize) {
    let (gen, samples) = pvhpose_tests::held_out_run(21, frames, true);
    let clip: Vec<ClipFrame> = samples
        .into_iter()
        .map(|s| ClipFrame {
            mattes: s.mattes.unwrap(),
            joints: s.joints_world,
        })
        .collect();
    write_for_c(dir, gen.rig(), &clip, None).unwrap();
    let bad = dir.join("bad-model");
    std::fs::create_dir_all(&bad).unwrap();
    let mut model = std::fs::read(root().join("onnx/pvhpose-x2.onnx")).unwrap();
    model.truncate(model.len() / 3);
    std::fs::write(bad.join("pvhpose-x2.onnx"), model).unwrap();
    // A TotalCapture calibration whose first focal length is NaN.
    std::fs::write(
        dir.join("nan-calibration.cal"),
        "1 3\n0 639 0 479\nnan 500 320 240\n0 0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 3\n",
    )
    .unwrap();
}

fn compile(compiler: &str, std: &str, src: &str, out: &Path, link: &[String]) {
    let mut cmd = Command::new(compiler);
    cmd.arg(format!("-std={std}"))
        .args(["-Wall", "-Wextra", "-Werror", "-pedantic", "-O1", "-g"])
        .arg("-I")
        .arg(root().join("include"))
        .arg(root().join("ffi-tests").join(src))
        .arg("-o")
        .arg(out)
        .args(link);
    let o = cmd.output().unwrap_or_else(|e| panic!("{compiler}: {e}"));
    assert!(
        o.status.success(),
        "{compiler} {src} failed:\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let warnings = String::from_utf8_lossy(&o.stderr);
    assert!(
        !warnings.contains("executable stack"),
        "{compiler} {src}:\n{warnings}"
    );
    assert_stack_not_executable(out);
}

/// examples/c/pvhpose_soak.c (the README's soak) builds and runs: a short clip with one
/// person then two, 200 frames of its schedule (normal, then a camera absent), a table of
/// RSS, statuses and segments, no error. The 100,000-frame runs are the README's.
fn soak_program_runs(dir: &Path, link: &[String]) {
    let clip = dir.join("soak-clip");
    std::fs::create_dir_all(&clip).unwrap();
    let (gen, one) = pvhpose_tests::held_out_run(21, 3, true);
    let (_, two) = pvhpose_tests::held_out_run(1021, 3, true);
    let mut frames: Vec<ClipFrame> = Vec::new();
    for s in &one {
        frames.push(ClipFrame {
            mattes: s.mattes.clone().unwrap(),
            joints: s.joints_world,
        });
    }
    for (a, b) in one.iter().zip(&two) {
        let mattes = a
            .mattes
            .as_ref()
            .unwrap()
            .iter()
            .zip(b.mattes.as_ref().unwrap())
            .map(|(m, n)| m.iter().zip(n).map(|(x, y)| x.max(*y)).collect())
            .collect();
        frames.push(ClipFrame {
            mattes,
            joints: a.joints_world,
        });
    }
    write_for_c(&clip, gen.rig(), &frames, Some(one.len())).unwrap();
    let exe = dir.join("pvhpose_soak");
    let mut cmd = Command::new("cc");
    cmd.args([
        "-std=c11",
        "-Wall",
        "-Wextra",
        "-Werror",
        "-pedantic",
        "-O1",
    ])
    .arg("-I")
    .arg(root().join("include"))
    .arg(root().join("examples/c/pvhpose_soak.c"))
    .arg("-o")
    .arg(&exe)
    .args(link);
    let o = cmd.output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = Command::new(&exe)
        .arg(&clip)
        .arg("200")
        .arg("1")
        .env("LD_LIBRARY_PATH", lib_dir())
        .output()
        .unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{out}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(out.contains("| PVH_STATUS_OK | 200 |"), "{out}");
    assert!(out.contains("| 0: normal | 150 | 1 | 0 | 0 |"), "{out}");
    assert!(
        out.contains("| 1: a camera absent | 50 | 1 | 0 | 0 |"),
        "{out}"
    );
}

/// A program linked against libpvhpose (shared or static) has a stack that is not
/// executable: its `GNU_STACK` program header is `RW`, not `RWE`. One object without
/// `.note.GNU-stack` in the archive (tract's assembly kernels had none before
/// .cargo/config.toml's `--noexecstack`) would make it `RWE`.
fn assert_stack_not_executable(exe: &Path) {
    let o = Command::new("readelf")
        .args(["-lW"])
        .arg(exe)
        .output()
        .expect("readelf (binutils, installed with cc)");
    let text = String::from_utf8_lossy(&o.stdout);
    let line = text
        .lines()
        .find(|l| l.trim_start().starts_with("GNU_STACK"))
        .unwrap_or_else(|| panic!("{}: no GNU_STACK header:\n{text}", exe.display()));
    // GNU_STACK offset vaddr paddr filesz memsz FLAGS align
    assert_eq!(
        line.split_whitespace().nth(6),
        Some("RW"),
        "{}: {line}",
        exe.display()
    );
}

fn run(program: &Path, dir: &Path, wrapper: &[&str], envs: &[(&str, &str)]) -> String {
    let mut cmd = match wrapper.split_first() {
        Some((w, rest)) => {
            let mut c = Command::new(w);
            c.args(rest).arg(program);
            c
        }
        None => Command::new(program),
    };
    let o = cmd
        .arg(dir)
        .arg(format!("{BOUND_MM}"))
        .env("LD_LIBRARY_PATH", lib_dir())
        .envs(envs.iter().copied())
        .output()
        .unwrap();
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(
        o.status.success(),
        "{} failed ({}):\n{text}",
        program.display(),
        o.status
    );
    text
}

#[test]
fn c_and_cpp_programs_against_the_shared_and_static_library() {
    let libs = lib_dir();
    for lib in ["libpvhpose.so", "libpvhpose.a"] {
        assert!(
            libs.join(lib).exists(),
            "{} missing: run `cargo build --workspace` before the tests (the README's test command does)",
            libs.join(lib).display()
        );
    }
    let dir = std::env::temp_dir().join(format!("pvhpose-ffi-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    write_inputs(&dir, 4);

    let shared = vec![
        format!("-L{}", libs.display()),
        "-lpvhpose".to_string(),
        "-lm".to_string(),
    ];
    let fixed = vec![
        libs.join("libpvhpose.a").display().to_string(),
        "-lpthread".into(),
        "-ldl".into(),
        "-lm".into(),
        "-lrt".into(),
    ];
    for (link, kind) in [(&shared, "shared"), (&fixed, "static")] {
        let c = dir.join(format!("test_api_c_{kind}"));
        compile("cc", "c11", "test_api.c", &c, link);
        let out = run(&c, &dir, &[], &[]);
        println!("{kind}: {out}");
        assert!(out.contains("C: all checks passed"), "{out}");
        let cpp = dir.join(format!("test_api_cpp_{kind}"));
        compile("c++", "c++17", "test_api.cpp", &cpp, link);
        let out = run(&cpp, &dir, &[], &[]);
        println!("{kind}: {out}");
        assert!(out.contains("C++: all checks passed"), "{out}");
    }

    example_builds_against_the_installed_library(&dir);
    soak_program_runs(&dir, &shared);

    let valgrind = Command::new("valgrind").arg("--version").output().is_ok();
    if !valgrind {
        assert!(
            std::env::var("PVHPOSE_REQUIRE_VALGRIND").as_deref() != Ok("1"),
            "valgrind is required (PVHPOSE_REQUIRE_VALGRIND=1) but not installed"
        );
        println!("valgrind not installed: memcheck run skipped");
        return;
    }
    // Under memcheck: one frame (and the bad frames after it) keeps it to a minute.
    let vdir = dir.join("valgrind");
    std::fs::create_dir_all(&vdir).unwrap();
    write_inputs(&vdir, 1);
    let out = run(
        &dir.join("test_api_c_shared"),
        &vdir,
        &[
            "valgrind",
            "--error-exitcode=3",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect",
            "--show-leak-kinds=definite,indirect",
        ],
        &[("PVHPOSE_KERNEL", "portable")],
    );
    assert!(
        out.contains("ERROR SUMMARY: 0 errors"),
        "valgrind found errors:\n{out}"
    );
    println!("valgrind: clean");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `capi/install.sh` installs the built library into a temporary prefix (from the build
/// folder, without building again): a stripped `libpvhpose.so` with its soname and version
/// links, `libpvhpose.a`, `pvhpose.h` and a `pvhpose.pc` with the prefix's paths. Then
/// examples/c builds with the two lines its comment gives against that prefix, once shared
/// and once static (`pkg-config --static`), runs, and writes its mesh.
fn example_builds_against_the_installed_library(dir: &Path) {
    let prefix = dir.join("prefix");
    let o = Command::new("bash")
        .arg(root().join("capi/install.sh"))
        .arg("--prefix")
        .arg(&prefix)
        .arg("--from")
        .arg(lib_dir())
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "install.sh: {}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    let lib = prefix.join("lib");
    let v: Vec<&str> = pvhpose::VERSION.split('.').collect();
    let soname = format!("libpvhpose.so.{}.{}", v[0], v[1]);
    for f in [
        format!("libpvhpose.so.{}", pvhpose::VERSION),
        soname.clone(),
        "libpvhpose.so".into(),
        "libpvhpose.a".into(),
    ] {
        assert!(lib.join(&f).exists(), "{f} not installed");
    }
    assert!(prefix.join("include/pvhpose.h").exists());
    let pc = std::fs::read_to_string(lib.join("pkgconfig/pvhpose.pc")).unwrap();
    assert!(
        pc.contains(&format!("libdir={}", lib.display())),
        "pvhpose.pc points elsewhere:\n{pc}"
    );
    assert!(
        !pc.contains("target/"),
        "pvhpose.pc names the build folder:\n{pc}"
    );
    // The shared library: its soname, and no symbol table or debug sections (stripped).
    let so = lib.join(format!("libpvhpose.so.{}", pvhpose::VERSION));
    if let Ok(o) = Command::new("readelf").arg("-d").arg(&so).output() {
        let text = String::from_utf8_lossy(&o.stdout);
        assert!(
            text.contains(&format!("Library soname: [{soname}]")),
            "soname: {text}"
        );
        let o = Command::new("readelf").arg("-S").arg(&so).output().unwrap();
        let sections = String::from_utf8_lossy(&o.stdout);
        assert!(
            !sections.contains(".debug_") && !sections.contains(" .symtab"),
            "not stripped:\n{sections}"
        );
    }
    let pkg = |args: &[&str]| {
        let o = Command::new("pkg-config")
            .args(args)
            .arg("pvhpose")
            .env("PKG_CONFIG_PATH", lib.join("pkgconfig"))
            .output();
        match o {
            Ok(o) if o.status.success() => Some(String::from_utf8_lossy(&o.stdout).into_owned()),
            Ok(o) => panic!("pkg-config pvhpose: {}", String::from_utf8_lossy(&o.stderr)),
            Err(e) => {
                println!("pkg-config not installed ({e}): example build skipped");
                None
            }
        }
    };
    let Some(shared) = pkg(&["--cflags", "--libs"]) else {
        return;
    };
    let static_flags = pkg(&["--static", "--cflags", "--libs"]).unwrap_or_default();
    for (kind, flags, extra) in [
        ("shared", shared, vec![]),
        ("static", static_flags, vec!["-static-libgcc".to_string()]),
    ] {
        let exe = dir.join(format!("pvhpose_example_{kind}"));
        let mut cmd = Command::new("cc");
        cmd.args([
            "-std=c11",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-O2",
        ])
        .arg(root().join("examples/c/pvhpose_example.c"));
        if kind == "static" {
            // The archive by path, so the linker cannot pick the shared library beside it.
            let flags = flags.replace("-lpvhpose", &lib.join("libpvhpose.a").display().to_string());
            cmd.args(flags.split_whitespace());
        } else {
            cmd.args(flags.split_whitespace());
        }
        let o = cmd
            .args(&extra)
            .arg("-lm")
            .arg("-o")
            .arg(&exe)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "example ({kind}): {}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert_stack_not_executable(&exe);
        let _ = std::fs::remove_file(dir.join("person0.ply"));
        // Its arguments: RIG_FILE MATTE_DIR FRAMES. The installed library only: the
        // build folder is not on the path.
        let o = Command::new(&exe)
            .arg(dir.join("rig.json"))
            .arg(dir)
            .arg("3")
            .env("LD_LIBRARY_PATH", &lib)
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&o.stdout);
        assert!(
            o.status.success(),
            "example ({kind}) failed: {text}{}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(text.matches(" person ").count() >= 3, "{text}");
        assert!(text.contains("pelvis ("), "{text}");
        let ply = std::fs::read(dir.join("person0.ply")).unwrap();
        assert!(ply.starts_with(b"ply\nformat binary_little_endian 1.0\n"));
        println!("example ({kind}): {text}");
    }
}
