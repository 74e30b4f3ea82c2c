//! What a hostile or broken input file can do, after the defects an outside probe found
//! (issue 17): each case here failed before its fix.
//!
//! - Output paths: a link planted at the temporary name, a link, a device or a FIFO as
//!   the target (mesh, BVH, calibration writes).
//! - Input paths: a FIFO, `/dev/zero`, a folder, as a calibration, a model, a BVH.
//! - Models: NaN weights, duplicated metadata keys, IR and opset versions no backend
//!   reads, a `kernel_shape` that contradicts the weights, NaN reaching an output.
//! - Rigs: more cameras than the one limit, translations, focal lengths, distortion and
//!   capture volumes no real rig has.

use std::path::Path;
use std::time::{Duration, Instant};

use prost::Message as _;
use pvhpose::backend::{self, BackendKind, BackendOptions, ModelSource};
use pvhpose::calib::{self, LoadOptions};
use pvhpose::skeleton::NUM_JOINTS;
use pvhpose::{bundled, Error, Rig};
use pvhpose_native::pb;
use pvhpose_tests::data;

/// A fresh folder, removed when the test ends (passed or not).
fn scratch(name: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("pvhpose-untrusted-{name}-"))
        .tempdir()
        .unwrap()
}

#[cfg(unix)]
fn mkfifo(p: &Path) {
    let ok = std::process::Command::new("mkfifo")
        .arg(p)
        .status()
        .unwrap();
    assert!(ok.success());
}

/// Every way the SDK writes a file (mesh, BVH, rig JSON), against a planted link at
/// every predictable temporary name, a link as the target, `/dev/null` and a FIFO.
#[cfg(unix)]
#[test]
fn writes_never_follow_links_nor_replace_special_files() {
    use std::os::unix::fs::symlink;
    let dir = scratch("writes");
    let d = dir.path();
    let victim = d.join("victim");
    let rig = pvhpose_synth::rigs::preset("ring8").unwrap();
    let poses = vec![[[0.0f32, 0.0, 1.0]; NUM_JOINTS]; 2];
    let mut vol = vec![0.0f32; 16 * 16 * 16];
    vol[8 * 256 + 8 * 16 + 8] = 1.0;
    let mesh =
        pvhpose::mesh::marching_cubes(&vol, 16, &nalgebra::Matrix4::identity(), 0.5).unwrap();
    type Writer<'a> = Box<dyn Fn(&Path) -> pvhpose::Result<()> + 'a>;
    let writers: Vec<(&str, Writer)> = vec![
        ("out.ply", Box::new(|p: &Path| mesh.save_ply(p))),
        (
            "out.bvh",
            Box::new(|p: &Path| pvhpose::bvh::write(p, &poses, 30.0, rig.up())),
        ),
        ("out.json", Box::new(|p: &Path| calib::json::save(&rig, p))),
    ];
    for (name, write) in &writers {
        std::fs::write(&victim, b"precious").unwrap();
        // The names the old writers used (`.partial`, `.part`) and others a guess might try.
        for suffix in [".partial", ".part", ".tmp", ".bvh.part"] {
            let planted = d.join(format!("{name}{suffix}"));
            let _ = std::fs::remove_file(&planted);
            symlink(&victim, &planted).unwrap();
        }
        let _ = std::fs::remove_file(d.join(name));
        write(&d.join(name)).unwrap();
        assert_eq!(std::fs::read(&victim).unwrap(), b"precious", "{name}");
        assert!(std::fs::metadata(d.join(name)).unwrap().len() > 0, "{name}");

        // A link as the target: refused, the link and what it points at untouched.
        let link = d.join(format!("link-{name}"));
        let _ = std::fs::remove_file(&link);
        symlink(&victim, &link).unwrap();
        let e = write(&link).unwrap_err().to_string();
        assert!(e.contains("a symbolic link"), "{name}: {e}");
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read(&victim).unwrap(), b"precious");

        // A device and a FIFO: refused, left as they were.
        let e = write(Path::new("/dev/null")).unwrap_err().to_string();
        assert!(e.contains("a character device"), "{name}: {e}");
        let fifo = d.join(format!("fifo-{name}"));
        mkfifo(&fifo);
        let e = write(&fifo).unwrap_err().to_string();
        assert!(e.contains("a FIFO"), "{name}: {e}");
        use std::os::unix::fs::FileTypeExt;
        assert!(std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo());
    }
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::metadata("/dev/null")
        .unwrap()
        .file_type()
        .is_char_device());
}

/// A FIFO, `/dev/zero` or a folder as an input file: an error at once, not a hang or a
/// gigabyte read.
#[cfg(unix)]
#[test]
fn special_files_as_inputs_are_refused_at_once() {
    let dir = scratch("reads");
    let d = dir.path();
    let fifo = d.join("fifo.json");
    mkfifo(&fifo);
    let t0 = Instant::now();
    for p in [fifo.as_path(), Path::new("/dev/zero"), d] {
        let e = calib::load(p, &LoadOptions::default())
            .unwrap_err()
            .to_string();
        assert!(e.contains("expected a regular file"), "{e}");
        let e = pvhpose::model::ModelInfo::from_path(p)
            .unwrap_err()
            .to_string();
        assert!(e.contains("expected a regular file"), "{e}");
        let e = backend::load(p, &BackendOptions::default())
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("expected a regular file"), "{e}");
        let e = pvhpose_synth::bvh::Bvh::from_path(p)
            .unwrap_err()
            .to_string();
        assert!(e.contains("expected a regular file"), "{e}");
    }
    assert!(t0.elapsed() < Duration::from_secs(5), "{:?}", t0.elapsed());
    // A regular file past its cap is refused before it is read.
    let big = d.join("big.json");
    let f = std::fs::File::create(&big).unwrap();
    f.set_len(pvhpose::files::Limit::Calibration.bytes() + 1)
        .unwrap();
    let e = calib::load(&big, &LoadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("pvhpose reads calibration files of at most"),
        "{e}"
    );
}

fn x1() -> pb::ModelProto {
    pb::ModelProto::decode(bundled::autoencoder(1).unwrap().bytes).unwrap()
}

fn kinds() -> Vec<BackendKind> {
    let mut k = vec![BackendKind::Native, BackendKind::Tract];
    if cfg!(feature = "ort") && std::env::var_os("ORT_DYLIB_PATH").is_some() {
        k.push(BackendKind::Ort);
    }
    k
}

fn load(kind: BackendKind, m: &pb::ModelProto) -> pvhpose::Result<Box<dyn backend::Network>> {
    let bytes = m.encode_to_vec();
    let opts = BackendOptions {
        kind,
        threads: 1,
        ..Default::default()
    };
    backend::load(
        ModelSource::Bytes {
            bytes: &bytes,
            name: "patched",
        },
        &opts,
    )
}

fn refused(m: &pb::ModelProto, want: &str) {
    for kind in kinds() {
        match load(kind, m) {
            Ok(_) => panic!("{kind}: loaded; expected `{want}`"),
            Err(e @ Error::InvalidModel { .. }) => {
                assert!(e.to_string().contains(want), "{kind}: {e}")
            }
            Err(e) => panic!("{kind}: {e}; expected InvalidModel `{want}`"),
        }
    }
}

#[test]
fn models_with_nan_weights_duplicated_keys_or_unknown_versions_are_refused() {
    // One NaN weight, then one infinity, in the first float initialiser.
    for bad in [f32::NAN, f32::INFINITY] {
        let mut m = x1();
        let g = m.graph.as_mut().unwrap();
        let t = g
            .initializer
            .iter_mut()
            .find(|t| t.data_type == 1 && t.raw_data.len() >= 4)
            .unwrap();
        let name = t.name.clone();
        t.raw_data[4..8].copy_from_slice(&bad.to_le_bytes());
        refused(
            &m,
            &format!("weight tensor `{name}` holds {bad} at index 1"),
        );
    }
    // A metadata key twice (with another value): which one is meant is unknowable.
    let mut m = x1();
    let dup = m
        .metadata_props
        .iter()
        .find(|p| p.key == "pvhpose.edge_m")
        .unwrap()
        .clone();
    m.metadata_props.push(pb::StringStringEntryProto {
        key: dup.key,
        value: "9.9".into(),
    });
    refused(&m, "metadata key `pvhpose.edge_m` appears more than once");
    for ir in [1, 1000] {
        let mut m = x1();
        m.ir_version = ir;
        refused(&m, &format!("ONNX IR version {ir}; expected 3 to 12"));
    }
    for v in [1, 10000] {
        let mut m = x1();
        m.opset_import[0].version = v;
        refused(&m, &format!("(ai.onnx) version {v}; expected 7 to 23"));
    }
    let mut m = x1();
    m.opset_import.clear();
    refused(&m, "0 imports of the default operator set");
}

#[test]
fn native_refuses_a_kernel_shape_that_contradicts_the_weights() {
    let mut m = x1();
    let g = m.graph.as_mut().unwrap();
    let conv = g.node.iter_mut().find(|n| n.op_type == "Conv").unwrap();
    let ks = conv
        .attribute
        .iter_mut()
        .find(|a| a.name == "kernel_shape")
        .unwrap();
    let old = ks.ints.clone();
    ks.ints = vec![old[0] + 2; old.len()];
    let e = load(BackendKind::Native, &m).err().unwrap().to_string();
    assert!(e.contains("contradicts the weights"), "{e}");
    // tract refuses it too (the native executor is no laxer).
    assert!(load(BackendKind::Tract, &m).is_err());
}

/// A value past f32's range reaching an output is a typed error on every backend, never
/// a pose of infinities returned as success. The weights that make it are finite (the
/// load check passes them): the largest f32 in every weight of the layer that gives the
/// pose, so any positive feature overflows it.
#[test]
fn non_finite_outputs_are_an_error_on_every_backend() {
    let mut m = x1();
    let info = pvhpose::model::ModelInfo::from_bytes(bundled::autoencoder(1).unwrap().bytes, "x1")
        .unwrap();
    let g = m.graph.as_mut().unwrap();
    // Walk back from the pose output through reshapes to the Gemm that makes it.
    let mut want = info.outputs()[0].name().to_string();
    let weight = loop {
        let node = g.node.iter().find(|n| n.output.contains(&want)).unwrap();
        if node.op_type == "Gemm" {
            break node.input[1].clone();
        }
        want = node.input[0].clone();
    };
    let t = g.initializer.iter_mut().find(|t| t.name == weight).unwrap();
    for c in t.raw_data.chunks_exact_mut(4) {
        c.copy_from_slice(&f32::MAX.to_le_bytes());
    }
    for v in &mut t.float_data {
        *v = f32::MAX;
    }
    for kind in kinds() {
        let mut net = load(kind, &m).unwrap();
        let input = vec![0.5f32; info.input().len()];
        let mut outs: Vec<Vec<f32>> = info.outputs().iter().map(|o| vec![0.0; o.len()]).collect();
        let mut bufs: Vec<&mut [f32]> = outs.iter_mut().map(|v| &mut v[..]).collect();
        match net.run(&input, &mut bufs) {
            Err(Error::NonFinite { tensor, value, .. }) => {
                assert!(!value.is_finite(), "{kind}: {value}");
                assert!(tensor.contains("output"), "{kind}: {tensor}");
            }
            other => panic!("{kind}: {other:?}; expected Error::NonFinite"),
        }
    }
}

fn rig_json() -> serde_json::Value {
    let rig = pvhpose_synth::rigs::preset("ring8").unwrap();
    serde_json::from_str(&calib::json::to_string(&rig)).unwrap()
}

fn parse(v: &serde_json::Value) -> pvhpose::Result<Rig> {
    calib::parse(
        &v.to_string(),
        Path::new("probe.json"),
        &LoadOptions::default(),
    )
}

#[test]
fn one_camera_limit_enforced_at_load() {
    let mut v = rig_json();
    let cam = v["cameras"][0].clone();
    let n = pvhpose::rig::MAX_CAMERAS + 1;
    v["cameras"] = (0..n)
        .map(|i| {
            let mut c = cam.clone();
            c["name"] = format!("c{i}").into();
            c
        })
        .collect();
    let e = parse(&v).unwrap_err().to_string();
    assert!(
        e.contains(&format!("{n} cameras; expected at most 1024")),
        "{e}"
    );
    v["cameras"].as_array_mut().unwrap().pop();
    assert_eq!(parse(&v).unwrap().len(), pvhpose::rig::MAX_CAMERAS);
}

#[test]
fn values_no_real_rig_has_are_refused_naming_the_field() {
    // (path into the JSON, value, what the message must name)
    let cases: &[(&[&str], f64, &str)] = &[
        (&["t", "0"], 1e308, "t: "),
        (&["t", "2"], -2e4, "t: "),
        (&["K", "0", "0"], 5e-324, "fx: "),
        (&["K", "1", "1"], 1e9, "fy: "),
        (&["K", "0", "2"], 1e308, "cx: "),
        (&["dist", "0"], 1e308, "k1: "),
        (&["dist", "3"], 2.0, "p2: "),
    ];
    for (path, value, field) in cases {
        let mut v = rig_json();
        let mut at = &mut v["cameras"][0];
        for p in *path {
            at = match p.parse::<usize>() {
                Ok(i) => &mut at[i],
                Err(_) => &mut at[*p],
            };
        }
        *at = serde_json::json!(value);
        let e = parse(&v).unwrap_err().to_string();
        assert!(e.contains(field), "{path:?} = {value}: {e}");
        assert!(e.contains("expected"), "{e}");
    }
    let mut v = rig_json();
    v["capture_volume"] = serde_json::json!({"min": [-1e308, -2.0, 0.0], "max": [2.0, 2.0, 2.5]});
    let e = parse(&v).unwrap_err().to_string();
    assert!(
        e.contains("capture_volume") && e.contains("within 10000 m"),
        "{e}"
    );
    // The real calibrations still load: Panoptic's 531 sensors, TotalCapture's.
    let p = calib::load(
        data("panoptic/calibration_150821_dance1_hd.json"),
        &LoadOptions::default(),
    )
    .unwrap();
    assert!(p.len() >= 31, "{}", p.len());
    // A grid edge no body part is that small (`--edge 1e-300`).
    let e = pvhpose::Grid::new(
        nalgebra::Point3::origin(),
        1e-300,
        32,
        nalgebra::Rotation3::identity(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("expected 0.001 to 1000 metres"), "{e}");
}

/// The model fuzz target's seed (fuzz/corpus/model/tiny-x1.onnx, made by
/// fuzz/make_corpus.py) is a valid pvhpose model that the native executor plans and runs,
/// so the fuzzer starts from the paths past validation, and native and tract agree on it.
#[test]
fn the_fuzzers_tiny_model_loads_and_runs_on_native_and_tract() {
    let path = data("../../fuzz/corpus/model/tiny-x1.onnx");
    let mut outs = Vec::new();
    for kind in [BackendKind::Native, BackendKind::Tract] {
        let opts = BackendOptions {
            kind,
            threads: 1,
            ..Default::default()
        };
        let mut net = backend::load(&path, &opts).unwrap();
        let info = net.info().clone();
        let input: Vec<f32> = (0..info.input().len())
            .map(|i| (i % 7) as f32 / 6.0)
            .collect();
        let mut o: Vec<Vec<f32>> = info.outputs().iter().map(|o| vec![0.0; o.len()]).collect();
        let mut bufs: Vec<&mut [f32]> = o.iter_mut().map(|v| &mut v[..]).collect();
        net.run(&input, &mut bufs).unwrap();
        outs.push(o);
    }
    for (a, b) in outs[0].iter().flatten().zip(outs[1].iter().flatten()) {
        assert!((a - b).abs() < 1e-4, "{a} vs {b}");
    }
}

/// Found by the `model` fuzz target: a graph whose `Expand` (folded at load) asks for
/// 10^17 values. The native executor's plan caps every tensor (2^26 values) and refuses
/// it; before, the allocation aborted the process.
#[test]
fn a_graph_that_folds_to_an_enormous_tensor_is_refused_not_allocated() {
    let path = data("../../fuzz/corpus/model/regression-expand-huge.onnx");
    let opts = BackendOptions {
        kind: BackendKind::Native,
        threads: 1,
        ..Default::default()
    };
    let e = backend::load(&path, &opts).err().unwrap().to_string();
    assert!(e.contains("expected at most 67108864 values"), "{e}");
}
