//! Every way a model or an onnxruntime library can be wrong gives a typed error whose message
//! says what was found and what was expected, never a panic.
//!
//! Damaged and inconsistent models are made here from the shipped ones by same-length byte
//! patches of their metadata (protobuf strings are length-prefixed, so a same-length change
//! keeps the file decodable); `tests/data/models/no-metadata.onnx` is a valid ONNX model
//! without pvhpose's metadata (`make_no_metadata.py` beside it). The onnxruntime cases never
//! load a real onnxruntime, so they hold whatever `ORT_DYLIB_PATH` says; the too-old and
//! not-onnxruntime libraries are compiled here with `cc` (skipped, with a note, without one).

use std::path::Path;

use pvhpose::backend::{self, BackendKind, BackendOptions, ModelSource};
use pvhpose::bundled;
use pvhpose::model::ModelInfo;
use pvhpose::Error;
use pvhpose_tests::data;

fn x1() -> &'static [u8] {
    bundled::autoencoder(1).expect("x1 is shipped").bytes
}

fn lstm() -> &'static [u8] {
    bundled::lstm().expect("lstm is shipped").bytes
}

fn source<'a>(bytes: &'a [u8], name: &'a str) -> ModelSource<'a> {
    ModelSource::Bytes { bytes, name }
}

/// The default backend (for this CPU), one thread: the checks below are made before any
/// backend sees the model, so they hold for all three.
fn one_thread() -> BackendOptions {
    BackendOptions {
        threads: 1,
        ..BackendOptions::default()
    }
}

/// Loads with the default backend and returns the error; panics (the test fails) if it loads.
fn load_err(bytes: &[u8], name: &str) -> Error {
    match backend::load(source(bytes, name), &one_thread()) {
        Ok(_) => panic!("{name}: loaded; expected an error"),
        Err(e) => e,
    }
}

/// The InvalidModel's problem text, after checking the origin is named.
fn invalid_model(e: Error, name: &str) -> String {
    let msg = e.to_string();
    match e {
        Error::InvalidModel { origin, problem } => {
            assert_eq!(origin, name);
            assert!(msg.contains(name), "{msg}");
            problem
        }
        other => panic!("{name}: expected Error::InvalidModel, got {other:?}"),
    }
}

fn assert_contains(text: &str, parts: &[&str]) {
    for p in parts {
        assert!(text.contains(p), "message {text:?} lacks {p:?}");
    }
}

/// Replaces `from` by `to` (same length) inside the value of metadata property `key`.
fn patch_prop(bytes: &[u8], key: &str, from: &str, to: &str) -> Vec<u8> {
    assert_eq!(from.len(), to.len(), "a patch must keep the length");
    // StringStringEntryProto: 0x0a <len> key 0x12 <len> value (lengths < 128 here except
    // for long values, whose varint we read).
    let mut pat = vec![0x0a, key.len() as u8];
    pat.extend_from_slice(key.as_bytes());
    pat.push(0x12);
    let at = find(bytes, &pat).unwrap_or_else(|| panic!("metadata key {key} not found"));
    let mut i = at + pat.len();
    let (mut len, mut shift) = (0usize, 0);
    loop {
        let b = bytes[i];
        len |= ((b & 0x7f) as usize) << shift;
        i += 1;
        if b & 0x80 == 0 {
            break;
        }
        shift += 7;
    }
    let value = i..i + len;
    let off = find(&bytes[value.clone()], from.as_bytes())
        .unwrap_or_else(|| panic!("{from:?} not in the value of {key}"));
    let mut out = bytes.to_vec();
    out[value.start + off..value.start + off + from.len()].copy_from_slice(to.as_bytes());
    out
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

// ---------------------------------------------------------------------------------------
// Files that are not pvhpose models.

#[test]
fn empty_file() {
    let p = invalid_model(load_err(&[], "empty.onnx"), "empty.onnx");
    assert_contains(&p, &["empty", "expected an ONNX model"]);
}

#[test]
fn truncated_model() {
    for cut in [10, 1000, lstm().len() / 2, lstm().len() - 7] {
        let name = format!("lstm cut at {cut}");
        let p = invalid_model(load_err(&lstm()[..cut], &name), &name);
        assert_contains(&p, &["not an ONNX model", "protobuf decoding failed"]);
    }
}

#[test]
fn corrupted_model() {
    // The header (the graph's start) and the tail (the metadata) overwritten.
    let mut head = lstm().to_vec();
    head[..64].fill(0xff);
    let p = invalid_model(load_err(&head, "corrupt head"), "corrupt head");
    assert_contains(&p, &["not an ONNX model", "expected an ONNX file"]);

    let mut tail = x1().to_vec();
    let n = tail.len();
    tail[n - 300..].fill(0xff);
    let p = invalid_model(load_err(&tail, "corrupt tail"), "corrupt tail");
    assert_contains(&p, &["not an ONNX model"]);
}

#[test]
fn files_that_are_not_onnx() {
    let jpeg = std::fs::read(data("panoptic/hd_00_00_frame0.jpg")).unwrap();
    let p = invalid_model(load_err(&jpeg, "a.jpg"), "a.jpg");
    assert_contains(&p, &["not an ONNX model"]);

    let text = b"pvhpose.format_version = 1\njoints: pelvis, spine\n".repeat(20);
    let p = invalid_model(load_err(&text, "notes.txt"), "notes.txt");
    assert_contains(&p, &["not an ONNX model"]);

    // Seeded noise: whatever protobuf makes of it, it is refused without a panic.
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    for k in 0..20 {
        let noise: Vec<u8> = (0..4096)
            .map(|_| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 24) as u8
            })
            .collect();
        let name = format!("noise{k}");
        let p = invalid_model(load_err(&noise, &name), &name);
        assert_contains(&p, &["ONNX"]);
    }
}

#[test]
fn onnx_without_pvhpose_metadata() {
    let path = data("models/no-metadata.onnx");
    let shown = path.display().to_string();
    let e = backend::load(&path, &one_thread())
        .err()
        .expect("no-metadata.onnx loaded");
    let p = invalid_model(e, &shown);
    assert_contains(
        &p,
        &[
            "without pvhpose metadata",
            "pvhpose.*",
            "onnx/train/export.py",
        ],
    );
    // The same through ModelInfo alone.
    let e = ModelInfo::from_path(&path).unwrap_err();
    assert!(matches!(e, Error::InvalidModel { .. }), "{e:?}");
}

#[test]
fn missing_file_is_io() {
    let e = backend::load(Path::new("/nonexistent/pvhpose-x9.onnx"), &one_thread())
        .err()
        .expect("loaded a missing file");
    assert!(matches!(e, Error::Io { .. }), "{e:?}");
    assert_contains(&e.to_string(), &["/nonexistent/pvhpose-x9.onnx"]);
}

// ---------------------------------------------------------------------------------------
// pvhpose models whose metadata is wrong.

#[test]
fn wrong_joint_list() {
    let bad = patch_prop(lstm(), "pvhpose.joints", "neck", "nekk");
    let p = invalid_model(load_err(&bad, "lstm nekk"), "lstm nekk");
    assert_contains(
        &p,
        &[
            "pvhpose.joints",
            "at joint 3",
            "the model has `nekk`",
            "expected `neck`",
        ],
    );
    // Fewer joints: drop one name's letters into the previous one ("spine,chest" ->
    // "spine_chest"): 25 names.
    let bad = patch_prop(x1(), "pvhpose.joints", "spine,chest", "spine_chest");
    let p = invalid_model(load_err(&bad, "x1 25 joints"), "x1 25 joints");
    assert_contains(&p, &["lists 25 joints", "expected pvhpose's 26"]);
}

#[test]
fn wrong_format_version() {
    let bad = patch_prop(x1(), "pvhpose.format_version", "1", "2");
    let p = invalid_model(load_err(&bad, "x1 v2"), "x1 v2");
    assert_contains(&p, &["format_version is `2`", "reads format 1"]);
}

#[test]
fn unknown_profile() {
    let bad = patch_prop(x1(), "pvhpose.profile", "rt", "xx");
    let p = invalid_model(load_err(&bad, "x1 xx"), "x1 xx");
    assert_contains(
        &p,
        &["pvhpose.profile", "`xx`", "expected rt, paper or lstm"],
    );
}

#[test]
fn scale_inconsistent_with_grid_sizes() {
    let bad = patch_prop(x1(), "pvhpose.scale", "1", "2");
    let p = invalid_model(load_err(&bad, "x1 says x2"), "x1 says x2");
    assert_contains(&p, &["output_res", "32", "scale 2 gives 64"]);
    let bad = patch_prop(x1(), "pvhpose.scale", "1", "3");
    let p = invalid_model(load_err(&bad, "x1 says x3"), "x1 says x3");
    assert_contains(&p, &["pvhpose.scale", "3", "expected 1, 2 or 4"]);
}

#[test]
fn metadata_disagrees_with_graph() {
    let bad = patch_prop(x1(), "pvhpose.input_name", "pvh", "pvx");
    let p = invalid_model(load_err(&bad, "x1 pvx"), "x1 pvx");
    assert_contains(
        &p,
        &["graph's inputs are [\"pvh\"]", "declares one input `pvx`"],
    );
    // The LSTM's window length says 7 where the graph reads 5.
    let bad = patch_prop(lstm(), "pvhpose.lookback", "5", "7");
    let p = invalid_model(load_err(&bad, "lstm 7"), "lstm 7");
    assert_contains(
        &p,
        &[
            "graph input `poses`",
            "[1, 5, 78]",
            "metadata implies f32 [1, 7, 78]",
        ],
    );
}

#[test]
fn size_cue_metadata_must_fit_the_graph() {
    // tests/data/models/size-cue-toy.onnx declares the cue and reads (1, 2, 32, 32, 32).
    let toy = std::fs::read(data("models/size-cue-toy.onnx")).unwrap();
    let info = ModelInfo::from_bytes(&toy, "toy").unwrap();
    assert!(info.size_cue());
    assert_eq!(info.input().shape(), &[1, 2, 32, 32, 32]);
    // Every shipped autoencoder reads the cue (round 5); the tiny fuzz model, which does
    // not, keeps the one-channel path tested (tests/untrusted.rs, the capi fuzz body).
    for scale in [1, 2, 4] {
        let bytes = bundled::autoencoder(scale)
            .expect("every scale is shipped")
            .bytes;
        let info = ModelInfo::from_bytes(bytes, "shipped").unwrap();
        assert!(info.size_cue(), "x{scale}");
        assert_eq!(info.input().shape(), &[1, 2, 32, 32, 32], "x{scale}");
    }
    // A cue this library does not know.
    let bad = patch_prop(&toy, "pvhpose.size_cue", "ln_box_factor", "ln_box_height");
    let p = invalid_model(load_err(&bad, "toy cue"), "toy cue");
    assert_contains(&p, &["`ln_box_height`", "expected `ln_box_factor`"]);
    // Without the key the metadata implies one channel, where the graph reads two.
    let key = b"pvhpose.size_cue";
    let at = find(&toy, key).expect("the toy declares its cue");
    let mut bad = toy.clone();
    bad[at + key.len() - 1] = b'x';
    let p = invalid_model(load_err(&bad, "toy no cue"), "toy no cue");
    assert_contains(
        &p,
        &[
            "graph input `pvh`",
            "[1, 2, 32, 32, 32]",
            "metadata implies f32 [1, 1, 32, 32, 32]",
        ],
    );
}

#[test]
fn bad_numbers_in_metadata() {
    let bad = patch_prop(x1(), "pvhpose.pose_scale_m", "1.1", "-.1");
    let p = invalid_model(load_err(&bad, "x1 -.1"), "x1 -.1");
    assert_contains(
        &p,
        &["pvhpose.pose_scale_m", "`-.1`", "positive number of metres"],
    );
}

// ---------------------------------------------------------------------------------------
// Valid models that are not what the caller wants.

#[test]
fn wrong_model_expectations() {
    let x1 = ModelInfo::from_bytes(x1(), "bundled pvhpose-x1.onnx").unwrap();
    let lstm = ModelInfo::from_bytes(lstm(), "bundled pvhpose-lstm.onnx").unwrap();
    x1.expect_autoencoder(1, 32, 2.2).unwrap();
    lstm.expect_lstm(5).unwrap();

    let cases = [
        (
            x1.expect_autoencoder(2, 32, 2.2),
            &["volume scale is x1", "expected x2"][..],
        ),
        (
            x1.expect_autoencoder(1, 64, 2.2),
            &["reads a 32^3 grid", "expected 64^3"],
        ),
        (
            x1.expect_autoencoder(1, 32, 2.0),
            &["2.2 m box", "expected 2 m"],
        ),
        (
            x1.expect_lstm(5),
            &["is an autoencoder", "expected an lstm model"],
        ),
        (
            lstm.expect_autoencoder(1, 32, 2.2),
            &["is an lstm model", "expected an autoencoder"],
        ),
        (lstm.expect_lstm(8), &["windows of 5 poses", "expected 8"]),
    ];
    for (result, parts) in cases {
        let e = result.expect_err("a mismatch was accepted");
        let msg = e.to_string();
        assert!(matches!(e, Error::ModelMismatch { .. }), "{e:?}");
        assert_contains(&msg, &["does not fit"]);
        assert_contains(&msg, parts);
    }
}

#[test]
fn model_not_shipped() {
    let e = bundled::expect_autoencoder(3).unwrap_err();
    assert!(
        matches!(e, Error::InvalidArgument { name: "scale", .. }),
        "{e:?}"
    );
    assert_contains(
        &e.to_string(),
        &[
            "ships no x3 autoencoder",
            "pvhpose-x1.onnx",
            "pvhpose-lstm.onnx",
        ],
    );
    assert!(bundled::expect_autoencoder(1).is_ok() && bundled::expect_lstm().is_ok());
}

#[test]
fn wrong_buffer_lengths() {
    let mut net = backend::load(bundled::lstm().unwrap().source(), &one_thread()).unwrap();
    let input = vec![0.0f32; 5 * 78];
    let mut pose = vec![0.0f32; 78];

    let e = net.run(&input[..389], &mut [&mut pose]).unwrap_err();
    match &e {
        Error::TensorLength {
            tensor,
            expected,
            got,
            ..
        } => {
            assert_eq!((*expected, *got), (390, 389));
            assert_contains(tensor, &["input", "`poses`", "[1, 5, 78]"]);
        }
        other => panic!("expected TensorLength, got {other:?}"),
    }
    assert_contains(
        &e.to_string(),
        &[
            "bundled pvhpose-lstm.onnx",
            "expected 390 f32 values, got 389",
        ],
    );

    let e = net.run(&input, &mut [&mut pose[..77]]).unwrap_err();
    assert!(
        matches!(
            e,
            Error::TensorLength {
                expected: 78,
                got: 77,
                ..
            }
        ),
        "{e:?}"
    );
    assert_contains(&e.to_string(), &["output `pose` [1, 78]"]);

    let mut extra = vec![0.0f32; 78];
    let e = net.run(&input, &mut [&mut pose, &mut extra]).unwrap_err();
    assert!(
        matches!(
            e,
            Error::InvalidArgument {
                name: "outputs",
                ..
            }
        ),
        "{e:?}"
    );
    assert_contains(
        &e.to_string(),
        &["2 output buffers", "has 1 outputs", "`pose` [1, 78]"],
    );
    let e = net.run(&input, &mut []).unwrap_err();
    assert!(
        matches!(
            e,
            Error::InvalidArgument {
                name: "outputs",
                ..
            }
        ),
        "{e:?}"
    );

    // Nothing was written by the refused runs, and the network still runs.
    assert!(pose.iter().all(|&v| v == 0.0));
    net.run(&input, &mut [&mut pose]).unwrap();
    assert!(pose.iter().all(|v| v.is_finite()) && pose.iter().any(|&v| v != 0.0));
}

#[test]
fn absurd_thread_count() {
    let options = BackendOptions {
        threads: 1 << 20,
        ..BackendOptions::default()
    };
    let e = backend::load(bundled::lstm().unwrap().source(), &options)
        .err()
        .unwrap();
    assert!(
        matches!(
            e,
            Error::InvalidArgument {
                name: "threads",
                ..
            }
        ),
        "{e:?}"
    );
    assert_contains(
        &e.to_string(),
        &["1048576 threads", "expected 0 (one per core) to 1024"],
    );
}

// ---------------------------------------------------------------------------------------
// onnxruntime libraries.

fn ort(library: &Path) -> BackendOptions {
    BackendOptions {
        kind: BackendKind::Ort,
        threads: 1,
        ort_library: Some(library.to_owned()),
    }
}

/// Loads the LSTM with onnxruntime from `library`; returns the OrtLibrary error's problem.
#[cfg(feature = "ort")]
fn ort_library_problem(library: &Path) -> String {
    let e = backend::load(bundled::lstm().unwrap().source(), &ort(library))
        .err()
        .unwrap_or_else(|| panic!("{}: loaded", library.display()));
    let msg = e.to_string();
    match e {
        Error::OrtLibrary {
            library: l,
            problem,
        } => {
            assert_eq!(l, library.display().to_string());
            assert_contains(&msg, &["onnxruntime library"]);
            problem
        }
        other => panic!(
            "{}: expected Error::OrtLibrary, got {other:?}",
            library.display()
        ),
    }
}

#[cfg(not(feature = "ort"))]
#[test]
fn ort_not_built_in() {
    let e = backend::load(
        bundled::lstm().unwrap().source(),
        &ort(Path::new("/nonexistent.so")),
    )
    .err()
    .unwrap();
    assert!(matches!(e, Error::Backend { backend: "ort", .. }), "{e:?}");
    assert_contains(
        &e.to_string(),
        &["without the `ort` Cargo feature", "--features ort"],
    );
}

#[cfg(feature = "ort")]
#[test]
fn ort_missing_library() {
    let p = ort_library_problem(Path::new("/nonexistent/libonnxruntime.so.1.31.1"));
    assert_contains(
        &p,
        &[
            "cannot be read",
            "expected the path of the onnxruntime shared library",
        ],
    );
    let p = ort_library_problem(&data("models"));
    assert_contains(&p, &["is not a file"]);
}

#[cfg(feature = "ort")]
#[test]
fn ort_no_library_named() {
    if std::env::var_os("ORT_DYLIB_PATH").is_some() {
        println!("note: ORT_DYLIB_PATH is set: the no-library case is not checked");
        return;
    }
    let options = BackendOptions {
        kind: BackendKind::Ort,
        ..BackendOptions::default()
    };
    let e = backend::load(bundled::lstm().unwrap().source(), &options)
        .err()
        .unwrap();
    assert!(matches!(e, Error::OrtLibrary { .. }), "{e:?}");
    assert_contains(
        &e.to_string(),
        &["no library named", "ORT_DYLIB_PATH", "ort_library"],
    );
}

#[cfg(feature = "ort")]
#[test]
fn ort_path_that_is_not_a_library() {
    let p = ort_library_problem(&data("models/no-metadata.onnx"));
    assert_contains(
        &p,
        &[
            "cannot be loaded as a shared library",
            "expected the onnxruntime shared library",
        ],
    );
}

/// Compiles `src` into a shared library under the target dir; None without a C compiler.
#[cfg(feature = "ort")]
fn c_library(name: &str, src: &str) -> Option<std::path::PathBuf> {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fake-onnxruntime");
    std::fs::create_dir_all(&dir).unwrap();
    let c = dir.join(format!("{name}.c"));
    let so = dir.join(format!("lib{name}.so"));
    std::fs::write(&c, src).unwrap();
    match std::process::Command::new("cc")
        .args(["-shared", "-fPIC", "-o"])
        .arg(&so)
        .arg(&c)
        .status()
    {
        Ok(s) if s.success() => Some(so),
        _ => {
            println!("note: no working `cc`: the fake onnxruntime libraries are not checked");
            None
        }
    }
}

#[cfg(feature = "ort")]
#[test]
fn ort_library_too_old() {
    // Exports OrtGetApiBase like onnxruntime 1.20 does, and nothing else: ort reads the
    // version and must refuse it before asking for C API 31.
    let src = r#"
        typedef struct { const void* (*GetApi)(unsigned); const char* (*GetVersionString)(void); } Base;
        static const void* get_api(unsigned v) { (void)v; return 0; }
        static const char* version(void) { return "1.20.0"; }
        static const Base base = { get_api, version };
        const Base* OrtGetApiBase(void) { return &base; }
    "#;
    let Some(lib) = c_library("onnxruntime_old", src) else {
        return;
    };
    let p = ort_library_problem(&lib);
    assert_contains(
        &p,
        &[
            "is onnxruntime 1.20.0, too old",
            "needs onnxruntime 1.31 or newer",
        ],
    );
}

#[cfg(feature = "ort")]
#[test]
fn ort_library_that_is_not_onnxruntime() {
    let Some(lib) = c_library(
        "not_onnxruntime",
        "int pvhpose_test_symbol(void) { return 1; }\n",
    ) else {
        return;
    };
    let p = ort_library_problem(&lib);
    assert_contains(&p, &["not onnxruntime", "OrtGetApiBase"]);
}
