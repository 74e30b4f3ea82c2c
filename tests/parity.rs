//! The shipped networks give PyTorch's outputs, through tract, through pvhpose's native
//! executor and through onnxruntime.
//!
//! Golden pairs live in `tests/data/models/golden-<model>/` (`x1`, `x2`, `x4`, `lstm`,
//! `lstm-x1`, `lstm-x2`, `lstm-x4`: [`Bundled::tag`]), written
//! by `onnx/train/export.py` and `onnx/train/lstm.py` from PyTorch: `sampleK_input.npy`,
//! `sampleK_pose.npy`, `sampleK_volume.npy` for an autoencoder, `sampleK_poses.npy` and
//! `sampleK_pose.npy` for the LSTM. Every golden folder is checked, and every shipped model
//! must have one. Tolerances: 1e-4 on the volume (occupancy), 1e-4 m on the pose (the
//! network's pose times `pose_scale_m`).
//!
//! onnxruntime (`cargo test -p pvhpose-tests --features ort`) needs `ORT_DYLIB_PATH` (the
//! pip wheel's `onnxruntime/capi/libonnxruntime.so.1.31.1`); without it those checks print a
//! note and pass, unless `PVHPOSE_REQUIRE_ORT=1`, when they fail.
//!
//! `allocations_per_run` counts, with a counting global allocator, what a warm network
//! allocates per run on the calling thread, and prints it.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::path::{Path, PathBuf};

use ndarray::ArrayD;
use ndarray_npy::read_npy;
use pvhpose::backend::{self, BackendKind, BackendOptions, Network};
use pvhpose::bundled::{self, Bundled};
use pvhpose::model::{ModelKind, POSE_OUTPUT, VOLUME_OUTPUT};
use pvhpose_tests::data;

const VOLUME_TOL: f32 = 1e-4;
const POSE_TOL_M: f32 = 1e-4;

// ---------------------------------------------------------------------------------------
// Counting allocator: per thread, so that tests running in parallel do not mix their counts.

struct Counting;

thread_local! {
    static ALLOCS: Cell<u64> = const { Cell::new(0) };
    static BYTES: Cell<i64> = const { Cell::new(0) };
    static GROSS: Cell<u64> = const { Cell::new(0) };
}

fn note(n: u64, bytes: i64) {
    // `try_with`: the allocator is also called while thread-locals are torn down.
    let _ = ALLOCS.try_with(|c| c.set(c.get() + n));
    let _ = BYTES.try_with(|c| c.set(c.get() + bytes));
    if bytes > 0 {
        let _ = GROSS.try_with(|c| c.set(c.get() + bytes as u64));
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note(1, layout.size() as i64);
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note(1, layout.size() as i64);
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        note(0, -(layout.size() as i64));
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note(1, new_size as i64 - layout.size() as i64);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// (allocations, net bytes, bytes allocated) on this thread since the last call.
fn take_counts() -> (u64, i64, u64) {
    (
        ALLOCS.with(|c| c.replace(0)),
        BYTES.with(|c| c.replace(0)),
        GROSS.with(|c| c.replace(0)),
    )
}

// ---------------------------------------------------------------------------------------
// Golden folders and shipped models.

fn golden_root() -> PathBuf {
    data("models")
}

/// `golden-<tag>` folders that exist, by tag (`x1`, `lstm`...).
fn golden_tags() -> Vec<String> {
    let mut tags: Vec<String> = std::fs::read_dir(golden_root())
        .expect("tests/data/models")
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_dir())
        .filter_map(|e| {
            e.file_name()
                .to_str()
                .and_then(|n| n.strip_prefix("golden-"))
                .map(str::to_owned)
        })
        .collect();
    tags.sort();
    tags
}

fn tag_of(b: &Bundled) -> String {
    b.tag()
}

fn bundled_for(tag: &str) -> Option<&'static Bundled> {
    bundled::ALL.iter().find(|b| tag_of(b) == tag)
}

/// One golden sample: the input, then the expected outputs in the network's output order.
struct Sample {
    name: String,
    input: ArrayD<f32>,
    outputs: Vec<ArrayD<f32>>,
}

fn samples(tag: &str, lstm: bool) -> Vec<Sample> {
    let dir = golden_root().join(format!("golden-{tag}"));
    let (input, outs): (&str, &[&str]) = if lstm {
        ("poses", &["pose"])
    } else {
        ("input", &["pose", "volume"])
    };
    let mut v = Vec::new();
    for k in 0.. {
        let path = |what: &str| dir.join(format!("sample{k}_{what}.npy"));
        if !path(input).exists() {
            break;
        }
        let read = |p: PathBuf| -> ArrayD<f32> {
            read_npy(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
        };
        v.push(Sample {
            name: format!("golden-{tag}/sample{k}"),
            input: read(path(input)),
            outputs: outs.iter().map(|o| read(path(o))).collect(),
        });
    }
    assert!(!v.is_empty(), "{}: no sample0_{input}.npy", dir.display());
    v
}

fn load(b: &Bundled, kind: BackendKind, threads: usize) -> Box<dyn Network> {
    let options = BackendOptions {
        kind,
        threads,
        ..BackendOptions::default()
    };
    backend::load(b.source(), &options).unwrap_or_else(|e| panic!("{kind} {}: {e}", b.file))
}

/// Runs every sample of `tag` through `net`; returns the outputs, after checking them
/// against PyTorch's.
fn check_against_golden(net: &mut dyn Network, tag: &str) -> Vec<Vec<Vec<f32>>> {
    let info = net.info().clone();
    let lstm = matches!(info.kind(), ModelKind::Lstm { .. });
    let mut all = Vec::new();
    for s in samples(tag, lstm) {
        assert_eq!(
            s.input.shape(),
            info.input().shape(),
            "{}: input shape",
            s.name
        );
        let input: Vec<f32> = s.input.iter().copied().collect();
        let mut outs: Vec<Vec<f32>> = info
            .outputs()
            .iter()
            .map(|o| vec![f32::NAN; o.len()])
            .collect();
        {
            let mut bufs: Vec<&mut [f32]> = outs.iter_mut().map(|o| o.as_mut_slice()).collect();
            net.run(&input, &mut bufs)
                .unwrap_or_else(|e| panic!("{} {}: {e}", net.backend(), s.name));
        }
        for (i, (got, want)) in outs.iter().zip(&s.outputs).enumerate() {
            let spec = &info.outputs()[i];
            assert_eq!(
                want.shape(),
                spec.shape(),
                "{}: golden {} shape",
                s.name,
                spec.name()
            );
            let d = max_abs_diff(got, want.iter().copied());
            let (d, tol, unit) = if i == POSE_OUTPUT {
                (d * info.pose_scale_m(), POSE_TOL_M, " m")
            } else {
                assert_eq!(i, VOLUME_OUTPUT);
                (d, VOLUME_TOL, "")
            };
            println!(
                "{} {}: {} max |diff| vs PyTorch {d:.2e}{unit}",
                net.backend(),
                s.name,
                spec.name()
            );
            assert!(
                d <= tol,
                "{} {}: {} differs from PyTorch by {d:e}{unit}; expected <= {tol:e}{unit}",
                net.backend(),
                s.name,
                spec.name()
            );
        }
        all.push(outs);
    }
    all
}

fn max_abs_diff(a: &[f32], b: impl Iterator<Item = f32>) -> f32 {
    let mut n = 0;
    let d = a.iter().zip(b).fold(0f32, |m, (x, y)| {
        n += 1;
        // NaN anywhere is a failure, not a silent max() skip.
        let d = (x - y).abs();
        if d.is_nan() {
            f32::INFINITY
        } else {
            m.max(d)
        }
    });
    assert_eq!(n, a.len(), "length mismatch");
    d
}

// ---------------------------------------------------------------------------------------

#[test]
fn every_shipped_model_has_golden_pairs_and_every_model_file_is_shipped() {
    let tags = golden_tags();
    for b in bundled::ALL {
        assert!(
            tags.contains(&tag_of(b)),
            "{} is shipped but tests/data/models/golden-{} does not exist: export golden pairs with it",
            b.file,
            tag_of(b)
        );
    }
    for t in &tags {
        assert!(
            bundled_for(t).is_some(),
            "tests/data/models/golden-{t} has no shipped model (expected pvhpose-{t}.onnx in sdk/src/bundled.rs)"
        );
    }
    // A model file in onnx/ that the bundle list forgot (the TODO lines in bundled.rs).
    let onnx = Path::new(env!("CARGO_MANIFEST_DIR")).join("../onnx");
    for e in std::fs::read_dir(&onnx)
        .expect("onnx/")
        .filter_map(|e| e.ok())
    {
        let name = e.file_name().to_string_lossy().into_owned();
        if name.starts_with("pvhpose-") && name.ends_with(".onnx") {
            assert!(
                bundled::ALL.iter().any(|b| b.file == name),
                "onnx/{name} exists but is not bundled: add its line in sdk/src/bundled.rs"
            );
        }
    }
    assert!(bundled::autoencoder(1).is_some() && bundled::lstm().is_some());
}

#[test]
fn bundled_bytes_are_the_files() {
    for b in bundled::ALL {
        let on_disk = std::fs::read(
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../onnx")
                .join(b.file),
        )
        .unwrap_or_else(|e| panic!("onnx/{}: {e}", b.file));
        assert!(
            on_disk == b.bytes,
            "{}: the bundled bytes differ from onnx/{}: rebuild",
            b.name,
            b.file
        );
    }
}

#[test]
fn tract_matches_pytorch() {
    for tag in golden_tags() {
        let b = bundled_for(&tag).unwrap_or_else(|| panic!("no shipped model for golden-{tag}"));
        let mut net = load(b, BackendKind::Tract, 1);
        check_against_golden(net.as_mut(), &tag);
    }
}

#[test]
fn tract_two_threads_matches_one() {
    // The lstm is cheap; threads must not change the results beyond float noise.
    let b = bundled::lstm().expect("lstm is shipped");
    let mut one = load(b, BackendKind::Tract, 1);
    let mut two = load(b, BackendKind::Tract, 2);
    let a = check_against_golden(one.as_mut(), "lstm");
    let c = check_against_golden(two.as_mut(), "lstm");
    for (x, y) in a.iter().flatten().zip(c.iter().flatten()) {
        assert!(max_abs_diff(x, y.iter().copied()) <= 1e-6);
    }
}

/// Every output of every golden sample from one backend (`a`, run by `who`) within 1e-4
/// of tract's (`t`): volume values as they are, the pose in metres (`pose_scale` m a unit).
fn assert_agree_with_tract(
    tag: &str,
    who: &str,
    pose_scale: f32,
    a: &[Vec<Vec<f32>>],
    t: &[Vec<Vec<f32>>],
) {
    for (k, (xs, ts)) in a.iter().zip(t).enumerate() {
        for (i, (x, y)) in xs.iter().zip(ts).enumerate() {
            let scale = if i == POSE_OUTPUT { pose_scale } else { 1.0 };
            let d = max_abs_diff(x, y.iter().copied()) * scale;
            println!("golden-{tag}/sample{k} output {i}: {who} vs tract {d:.2e}");
            assert!(
                d <= 1e-4,
                "golden-{tag}/sample{k} output {i}: {who} and tract differ by {d:e}"
            );
        }
    }
}

#[test]
fn native_matches_pytorch_and_tract() {
    for tag in golden_tags() {
        let b = bundled_for(&tag).unwrap_or_else(|| panic!("no shipped model for golden-{tag}"));
        let mut tract = load(b, BackendKind::Tract, 1);
        let t = check_against_golden(tract.as_mut(), &tag);
        for threads in [1, 2] {
            let mut native = load(b, BackendKind::Native, threads);
            assert_eq!(native.backend(), BackendKind::Native);
            let n = check_against_golden(native.as_mut(), &tag);
            // The kernels are the process's (`PVHPOSE_KERNEL` runs another set).
            let isa = pvhpose::backend::Isa::selected().expect("the native network loaded");
            let who = format!("native ({threads} threads, {isa} kernels)");
            assert_agree_with_tract(&tag, &who, native.info().pose_scale_m(), &n, &t);
        }
    }
}

#[test]
fn native_runs_are_independent() {
    for b in bundled::ALL {
        let mut net = load(b, BackendKind::Native, 2);
        check_runs_are_independent(net.as_mut(), &tag_of(b));
    }
}

#[test]
fn native_refuses_an_op_it_does_not_run() {
    // The x1 model with its Sigmoid turned into a Softmax (same length, so the protobuf
    // stays valid): tract would run it; the native executor must refuse it by name.
    let b = bundled::autoencoder(1).expect("x1 is shipped");
    let mut bytes = b.bytes.to_vec();
    let (from, to) = (b"Sigmoid", b"Softmax");
    let mut n = 0;
    let mut i = 0;
    while let Some(at) = bytes[i..].windows(from.len()).position(|w| w == from) {
        bytes[i + at..i + at + to.len()].copy_from_slice(to);
        i += at + to.len();
        n += 1;
    }
    assert!(n >= 1, "no Sigmoid in the x1 model");
    let options = BackendOptions {
        kind: BackendKind::Native,
        ..BackendOptions::default()
    };
    let Err(e) = backend::load(bytes.as_slice(), &options) else {
        panic!("native ran a Softmax");
    };
    let msg = e.to_string();
    assert!(
        msg.contains("native") && msg.contains("Softmax") && msg.contains("not supported"),
        "{msg}"
    );
    let tract = BackendOptions {
        kind: BackendKind::Tract,
        ..BackendOptions::default()
    };
    if let Err(e) = backend::load(bytes.as_slice(), &tract) {
        panic!("tract refused the patched model: {e}");
    }
}

/// Runs golden input A, then another B, then A again: the two A outputs must be bit-identical, so a
/// run cannot depend on the one before (tract's recurrent ops carry their state between
/// runs unless told not to; see `independent_runs` in sdk/src/backend/tract.rs).
fn check_runs_are_independent(net: &mut dyn Network, tag: &str) {
    let info = net.info().clone();
    let lstm = matches!(info.kind(), ModelKind::Lstm { .. });
    let s = samples(tag, lstm);
    // A second input: the second sample, or the first one halved.
    let other = s
        .get(1)
        .map_or_else(|| s[0].input.mapv(|v| 0.5 * v), |t| t.input.clone());
    let mut run = |x: &ArrayD<f32>| -> Vec<Vec<f32>> {
        let input: Vec<f32> = x.iter().copied().collect();
        let mut outs: Vec<Vec<f32>> = info.outputs().iter().map(|o| vec![0.0; o.len()]).collect();
        let mut bufs: Vec<&mut [f32]> = outs.iter_mut().map(|o| o.as_mut_slice()).collect();
        net.run(&input, &mut bufs).expect("run");
        outs
    };
    let a1 = run(&s[0].input);
    let b = run(&other);
    let a2 = run(&s[0].input);
    assert!(
        a1 == a2,
        "{tag}: the same input gave different outputs after another input ran"
    );
    assert!(
        a1 != b,
        "{tag}: two different golden inputs gave the same outputs"
    );
}

#[test]
fn tract_runs_are_independent() {
    for b in bundled::ALL {
        let mut net = load(b, BackendKind::Tract, 1);
        check_runs_are_independent(net.as_mut(), &tag_of(b));
    }
}

/// Whether the onnxruntime checks can run (`ORT_DYLIB_PATH` set); prints a note when they
/// cannot, and panics instead when `PVHPOSE_REQUIRE_ORT=1`.
#[allow(dead_code)]
fn ort_wanted() -> bool {
    let required = std::env::var("PVHPOSE_REQUIRE_ORT").is_ok_and(|v| v == "1");
    let have = std::env::var_os("ORT_DYLIB_PATH").is_some_and(|v| !v.is_empty());
    if !have {
        assert!(
            !required,
            "PVHPOSE_REQUIRE_ORT=1 but ORT_DYLIB_PATH is not set: point it at libonnxruntime.so.1.31.1 (or newer)"
        );
        println!("note: ORT_DYLIB_PATH is not set: onnxruntime checks skipped");
    }
    have
}

#[cfg(not(feature = "ort"))]
#[test]
fn ort_required_but_not_built() {
    assert!(
        std::env::var("PVHPOSE_REQUIRE_ORT").map_or(true, |v| v != "1"),
        "PVHPOSE_REQUIRE_ORT=1 but the tests were built without `--features ort`"
    );
    println!("note: built without the `ort` feature: onnxruntime checks skipped");
}

#[cfg(feature = "ort")]
#[test]
fn ort_matches_pytorch_and_tract() {
    if !ort_wanted() {
        return;
    }
    for tag in golden_tags() {
        let b = bundled_for(&tag).unwrap_or_else(|| panic!("no shipped model for golden-{tag}"));
        let mut ort = load(b, BackendKind::Ort, 2);
        assert_eq!(ort.backend(), BackendKind::Ort);
        let mut tract = load(b, BackendKind::Tract, 1);
        check_runs_are_independent(ort.as_mut(), &tag);
        let o = check_against_golden(ort.as_mut(), &tag);
        let t = check_against_golden(tract.as_mut(), &tag);
        assert_agree_with_tract(&tag, "ort", ort.info().pose_scale_m(), &o, &t);
    }
}

/// Runs `net` 3 times to warm it, then 3 times counting this thread's allocations; returns
/// allocations per run, and checks that the count is steady and nothing is kept per run.
fn allocations(net: &mut dyn Network) -> u64 {
    let info = net.info().clone();
    let input = vec![0.5f32; info.input().len()];
    let mut outs: Vec<Vec<f32>> = info.outputs().iter().map(|o| vec![0.0; o.len()]).collect();
    let mut bufs: Vec<&mut [f32]> = outs.iter_mut().map(|o| o.as_mut_slice()).collect();
    for _ in 0..3 {
        net.run(&input, &mut bufs).expect("warm-up run");
    }
    let mut counts = Vec::new();
    let mut kept = 0i64;
    let mut gross = 0u64;
    for _ in 0..3 {
        take_counts();
        net.run(&input, &mut bufs).expect("run");
        let (n, bytes, g) = take_counts();
        counts.push(n);
        kept += bytes;
        gross = g;
    }
    println!(
        "{} {}: {:?} allocations per warm run (calling thread), {:.1} kB allocated per run, {kept} bytes kept over 3 runs",
        net.backend(),
        info.origin(),
        counts,
        gross as f64 / 1e3
    );
    assert!(
        counts.iter().all(|&c| c == counts[0]),
        "{}: allocations per run vary ({counts:?}): not a steady state",
        info.origin()
    );
    assert_eq!(
        kept,
        0,
        "{}: runs keep memory ({kept} bytes over 3 runs)",
        info.origin()
    );
    counts[0]
}

#[test]
fn allocations_per_run() {
    // One thread: tract then runs everything on this thread, where the counter counts.
    for b in bundled::ALL {
        let mut net = load(b, BackendKind::Tract, 1);
        let n = allocations(net.as_mut());
        // Per-op outputs are fresh tensors in tract 0.23; the count is bounded by the graph,
        // so a jump means a per-run cost crept into pvhpose's side or tract's.
        assert!(n < 1000, "{}: {n} allocations per run", b.file);
    }
    // The native executor allocates nothing, on one thread or with its worker (whose
    // allocations this per-thread counter would miss: tests/engine_alloc.rs counts all).
    for threads in [1, 2] {
        for b in bundled::ALL {
            let mut net = load(b, BackendKind::Native, threads);
            let n = allocations(net.as_mut());
            assert_eq!(n, 0, "native {}: {n} allocations per run", b.file);
        }
    }
    #[cfg(feature = "ort")]
    if ort_wanted() {
        for b in bundled::ALL {
            let mut net = load(b, BackendKind::Ort, 1);
            let n = allocations(net.as_mut());
            assert!(n <= 32, "ort {}: {n} Rust-side allocations per run", b.file);
        }
    }
}
