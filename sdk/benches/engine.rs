//! The engine end to end: 8 HD cameras (`ring8`, 1920x1080), one person, the subject search,
//! PVH, autoencoder and LSTM, per scale (x1, x2, x4), on tract with 1 and 2 threads and, with
//! the Cargo feature `ort` and onnxruntime found (`ORT_DYLIB_PATH`), on onnxruntime.
//!
//! The mattes are a held-out clip (test-unseen: an actor and body shape no model saw)
//! rendered by the data engine at the rig's full resolution (`matte_scale` 1.0, not the
//! training data's 0.25) with its realistic faults, 8 consecutive frames at 30 fps, played
//! in a loop, quantised to u8 (what a camera pipeline hands over; 16.6 MB a frame).
//!
//! The engine's first two stages (its [`FrontEnd`]) are also timed alone on the same
//! frames (`stages_ring8_8xHD`): the subject search with the engine's settings (robust, one
//! view tolerated, 32^3 refinement), without the refinement, and with the plain product; and
//! the 32^3 PVH of the found box.
//!
//! ```text
//! ORT_DYLIB_PATH=/path/to/libonnxruntime.so.1.31.1 cargo bench -p pvhpose --features ort --bench engine
//! ```

use std::path::PathBuf;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use pvhpose::backend::{BackendKind, BackendOptions};
use pvhpose::engine::{Engine, EngineOptions, Frame};
use pvhpose::front::{FrontEnd, FrontOptions};
use pvhpose::locate::LocateOptions;
use pvhpose::pvh::Combine;
use pvhpose::{Grid, MatteView, Rig};
use pvhpose_synth::dataset;
use pvhpose_synth::library::Split;
use pvhpose_synth::rigs;
use pvhpose_synth::sample::{Generator, SampleConfig, SequenceConfig};

const FRAMES: usize = 8;

/// The rig at full resolution and `FRAMES` frames of u8 mattes, one per camera.
fn clip() -> (Rig, Vec<Vec<Vec<u8>>>) {
    let rig = match rigs::preset("ring8") {
        Ok(r) => r,
        Err(e) => panic!("ring8: {e}"),
    };
    let mocap = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/data/mocap");
    let clips = match dataset::load_clips(&mocap, Split::TestUnseen) {
        Ok(c) => c,
        Err(e) => panic!("motion capture in {}: {e}", mocap.display()),
    };
    let cfg = SampleConfig {
        matte_scale: 1.0,
        truth_res: vec![32],
        sequence: Some(SequenceConfig {
            len: FRAMES,
            fps: 30.0,
        }),
        ..Default::default()
    };
    let gen = match Generator::new(&rig, clips, Split::TestUnseen, 11, cfg) {
        Ok(g) => g,
        Err(e) => panic!("generator: {e}"),
    };
    let mut scratch = gen.scratch();
    let frames = (0..FRAMES as u64)
        .map(|i| match gen.make(i, &mut scratch, true) {
            Ok(s) => s
                .mattes
                .unwrap_or_default()
                .iter()
                .map(|m| {
                    m.iter()
                        .map(|&v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
                        .collect()
                })
                .collect(),
            Err(e) => panic!("rendering frame {i}: {e}"),
        })
        .collect();
    (gen.rig().clone(), frames)
}

fn backends() -> Vec<BackendKind> {
    if !cfg!(feature = "ort") {
        eprintln!("engine bench: skipping onnxruntime (built without the `ort` feature)");
        return vec![BackendKind::Native, BackendKind::Tract];
    }
    match std::env::var_os("ORT_DYLIB_PATH") {
        Some(p) if std::path::Path::new(&p).is_file() => {
            vec![BackendKind::Native, BackendKind::Tract, BackendKind::Ort]
        }
        _ => {
            eprintln!("engine bench: skipping onnxruntime (ORT_DYLIB_PATH names no file)");
            vec![BackendKind::Native, BackendKind::Tract]
        }
    }
}

fn bench(c: &mut Criterion) {
    let (rig, frames) = clip();
    let views: Vec<Vec<MatteView<'_>>> = frames
        .iter()
        .map(|f| {
            f.iter()
                .zip(rig.cameras())
                .map(|(m, cam)| {
                    match MatteView::u8(m, cam.width(), cam.height(), cam.width() as usize) {
                        Ok(v) => v,
                        Err(e) => panic!("matte view: {e}"),
                    }
                })
                .collect()
        })
        .collect();
    stages(c, &rig, &views);
    let kinds = backends();
    for scale in [1usize, 2, 4] {
        let mut group = c.benchmark_group(format!("engine_x{scale}_8xHD"));
        group
            .sample_size(10)
            .warm_up_time(Duration::from_secs(1))
            .measurement_time(Duration::from_secs(4))
            .throughput(Throughput::Elements(1));
        for &kind in &kinds {
            for threads in [1, 2] {
                let opts = EngineOptions {
                    scale,
                    threads,
                    backend: BackendOptions {
                        kind,
                        threads,
                        ort_library: None,
                    },
                    ..Default::default()
                };
                let mut engine = match Engine::new(&rig, opts) {
                    Ok(e) => e,
                    Err(e) => panic!("engine x{scale} {kind} {threads}t: {e}"),
                };
                let mut i = 0;
                group.bench_function(format!("{kind}_{threads}t"), |b| {
                    b.iter(|| {
                        let frame = Frame::new(&views[i % FRAMES]);
                        i += 1;
                        match engine.process(&frame) {
                            Ok(people) => people.len(),
                            Err(e) => panic!("frame {i}: {e}"),
                        }
                    })
                });
            }
        }
        group.finish();
    }
}

/// The subject search and the 32^3 PVH alone (the engine's front half,
/// [`FrontEnd`]), with the engine's options and variations.
fn stages(c: &mut Criterion, rig: &Rig, views: &[Vec<MatteView<'_>>]) {
    let mut group = c.benchmark_group("stages_ring8_8xHD");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    let engine = EngineOptions::default();
    for threads in [1, 2] {
        let pool = match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
            Ok(p) => p,
            Err(e) => panic!("pool: {e}"),
        };
        let front = |combine, locate| {
            let opts = FrontOptions {
                combine,
                locate,
                threads,
                ..engine.front()
            };
            match FrontEnd::new(rig, opts) {
                Ok(f) => f,
                Err(e) => panic!("front end: {e}"),
            }
        };
        let variants = [
            ("locate_robust1_refine32", engine.combine, engine.locate),
            (
                "locate_robust1_norefine",
                engine.combine,
                LocateOptions {
                    refine_res: 0,
                    ..engine.locate
                },
            ),
            ("locate_product_refine32", Combine::Product, engine.locate),
        ];
        for (tag, combine, locate) in variants {
            let mut f = front(combine, locate);
            let mut i = 0;
            group.bench_function(format!("{tag}_{threads}t"), |b| {
                b.iter(|| {
                    let v = &views[i % FRAMES];
                    i += 1;
                    match pool.install(|| f.find(v).map(|p| p.len())) {
                        Ok(n) => n,
                        Err(e) => panic!("locate: {e}"),
                    }
                })
            });
        }
        // The engine's PVH stage: the 32^3 robust hull of the found box.
        let mut f = front(engine.combine, engine.locate);
        let grids: Vec<Grid> = views
            .iter()
            .map(|v| {
                let center = match f.find(v) {
                    Ok(found) => found.first().map_or(rig.look_at_point(), |s| s.center),
                    Err(e) => panic!("locate: {e}"),
                };
                match f.grid(center) {
                    Ok(g) => g,
                    Err(e) => panic!("grid: {e}"),
                }
            })
            .collect();
        let mut out = vec![0.0f32; 32 * 32 * 32];
        let mut i = 0;
        group.bench_function(format!("pvh_robust1_32^3_{threads}t"), |b| {
            b.iter(|| {
                let k = i % FRAMES;
                i += 1;
                match pool.install(|| f.build_input(&grids[k], &views[k], &mut out)) {
                    Ok(()) => out[0],
                    Err(e) => panic!("pvh: {e}"),
                }
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
