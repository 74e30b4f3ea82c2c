//! One run of each bundled network at batch 1: the autoencoders x1, x2 and x4 (input a
//! 32^3 PVH) and the LSTM (5 poses), on tract with 1 and 2 threads and, with the Cargo
//! feature `ort` and onnxruntime found (`ORT_DYLIB_PATH`), on onnxruntime with 1 and 2
//! intra-op threads. Throughput is in multiply-adds, so criterion's "elem/s" is the
//! multiply-adds per second the backend reaches.
//!
//! ```text
//! ORT_DYLIB_PATH=/path/to/libonnxruntime.so.1.31.1 cargo bench -p pvhpose --features ort --bench networks
//! ```

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use pvhpose::backend::{self, BackendKind, BackendOptions, Network};
use pvhpose::bundled::{self, Bundled};

/// Multiply-adds of one run, counted by `onnx/train/macs.py` over the shipped graphs (Conv
/// and Gemm; onnx/README.md): x1 0.374 G, x2 0.413 G, x4 0.438 G. The model files do not
/// carry the count. The LSTM's is 5 steps x (layer 1: 512 x (78 + 128), layer 2:
/// 512 x (128 + 128)) + its 128 -> 78 output Gemm, by hand from the graph's weight shapes.
fn macs(b: &Bundled) -> u64 {
    match b.scale {
        Some(1) => 373_885_952,
        Some(2) => 412_814_336,
        Some(4) => 437_586_944,
        Some(_) => 0,
        None => 5 * (512 * (78 + 128) + 512 * (128 + 128)) + 128 * 78,
    }
}

/// A PVH-like input: a soft upright body-sized blob in the box, so that the activations
/// look like a real frame's (not that dense convolutions care).
fn input_for(net: &dyn Network) -> Vec<f32> {
    let spec = net.info().input();
    if spec.shape().len() == 5 {
        let n = spec.shape()[4];
        let c = (n as f32 - 1.0) / 2.0;
        let mut v = Vec::with_capacity(spec.len());
        for k in 0..n {
            for j in 0..n {
                for i in 0..n {
                    let (x, y) = ((i as f32 - c) / c, (j as f32 - c) / c);
                    let z = (k as f32 - c) / c;
                    let r2 = (x * x + y * y) / 0.06 + z.powi(8);
                    v.push((1.0 - r2).clamp(0.0, 1.0));
                }
            }
        }
        v
    } else {
        (0..spec.len())
            .map(|i| ((i as f32) * 0.37).sin() * 0.3)
            .collect()
    }
}

fn outputs_for(net: &dyn Network) -> Vec<Vec<f32>> {
    net.info()
        .outputs()
        .iter()
        .map(|o| vec![0.0; o.len()])
        .collect()
}

fn backends() -> Vec<BackendKind> {
    let mut kinds = vec![BackendKind::Tract];
    if cfg!(feature = "ort") {
        // Probe once: a missing library is a note, not a failure.
        let probe = BackendOptions {
            kind: BackendKind::Ort,
            threads: 1,
            ort_library: None,
        };
        match bundled::expect_lstm().and_then(|b| backend::load(b.source(), &probe)) {
            Ok(_) => kinds.push(BackendKind::Ort),
            Err(e) => eprintln!("networks bench: skipping onnxruntime: {e}"),
        }
    } else {
        eprintln!(
            "networks bench: skipping onnxruntime (built without the `ort` feature; \
             `cargo bench -p pvhpose --features ort --bench networks`)"
        );
    }
    kinds
}

fn bench(c: &mut Criterion) {
    let kinds = backends();
    for b in bundled::ALL {
        let tag = match b.scale {
            Some(s) => format!("x{s}"),
            None => "lstm".to_owned(),
        };
        let mut group = c.benchmark_group(format!("network_{tag}"));
        group
            .sample_size(10)
            .warm_up_time(Duration::from_secs(1))
            .measurement_time(Duration::from_secs(3))
            .throughput(Throughput::Elements(macs(b)));
        for &kind in &kinds {
            for threads in [1, 2] {
                let opts = BackendOptions {
                    kind,
                    threads,
                    ort_library: None,
                };
                let mut net = match backend::load(b.source(), &opts) {
                    Ok(n) => n,
                    Err(e) => panic!("loading {} on {kind}: {e}", b.name),
                };
                let input = input_for(&*net);
                let mut outs = outputs_for(&*net);
                group.bench_function(format!("{kind}_{threads}t"), |bch| {
                    bch.iter(|| {
                        let mut views: Vec<&mut [f32]> =
                            outs.iter_mut().map(|o| o.as_mut_slice()).collect();
                        let r = net.run(black_box(&input), &mut views);
                        black_box(r.is_ok())
                    })
                });
            }
        }
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
