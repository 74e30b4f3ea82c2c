//! One run of each bundled network at batch 1: the autoencoders x1, x2 and x4 (input a
//! 32^3 PVH) and the LSTM (5 poses), on tract with 1 and 2 threads and, with the Cargo
//! feature `ort` and onnxruntime found (`ORT_DYLIB_PATH`), on onnxruntime with 1 and 2
//! intra-op threads. Throughput is in multiply-adds, so criterion's "elem/s" is the
//! multiply-adds per second the backend reaches.
//!
//! ```text
//! ORT_DYLIB_PATH=/path/to/libonnxruntime.so.1.31.1 cargo bench -p pvhpose --features ort --bench networks
//! ```
//!
//! With `PVHPOSE_PROFILE=1` (runs, default 20; `PVHPOSE_PROFILE_THREADS`, default 1) it first
//! prints where tract spends an autoencoder's run: every node of the optimised plan the
//! SDK's tract backend builds (batch-1 input fact, `into_optimized`), timed around its
//! evaluation (`SimpleState::run_plan_with_eval`), with the multiply-adds tract counts for
//! it (`TypedOp::cost`), then the same summed by op.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, Criterion, Throughput};
use pvhpose::backend::{self, BackendKind, BackendOptions, Network};
use pvhpose::bundled::{self, Bundled};

/// Multiply-adds of one run (Conv, Gemm and LSTM), counted on the graph
/// ([`backend::multiply_adds`]): x1 0.460 G, x2 0.498 G, x4 0.489 G (two encoder passes
/// each), as `onnx/train/macs.py` counts them; the LSTM about 1.2 M.
fn macs(b: &Bundled) -> u64 {
    backend::multiply_adds(b.source()).unwrap_or_else(|e| panic!("{}: {e}", b.file))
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
    let mut kinds = vec![BackendKind::Tract, BackendKind::Native];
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
        let tag = b.tag();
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

/// Per-node time of tract's optimised plan for one bundled autoencoder: (node, op, mean ms,
/// multiply-adds), in plan order.
fn tract_profile(b: &Bundled, runs: usize, threads: usize) -> Vec<(String, String, f64, f64)> {
    use tract_onnx::prelude::*;
    use tract_onnx::tract_core::ops::Cost;
    let fail = |e: TractError| -> ! { panic!("profiling {}: {e:#}", b.name) };
    let mut model = tract_onnx::onnx()
        .with_ignore_value_info(true)
        .model_for_read(&mut &*b.bytes)
        .unwrap_or_else(|e| fail(e));
    let fact = InferenceFact::dt_shape(f32::datum_type(), [1usize, 1, 32, 32, 32]);
    model.set_input_fact(0, fact).unwrap_or_else(|e| fail(e));
    let typed = model
        .into_typed()
        .and_then(|m| m.into_optimized())
        .unwrap_or_else(|e| fail(e));
    let executor = if threads > 1 {
        match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
            Ok(p) => multithread::Executor::MultiThread(Arc::new(p)),
            Err(e) => panic!("pool: {e}"),
        }
    } else {
        multithread::Executor::SingleThread
    };
    let macs: Vec<f64> = typed
        .nodes()
        .iter()
        .map(|n| {
            let facts = typed.node_input_facts(n.id).unwrap_or_default();
            n.op.cost(&facts)
                .unwrap_or_default()
                .iter()
                .filter(|(c, _)| matches!(c, Cost::FMA(_)))
                .filter_map(|(_, d)| d.to_i64().ok())
                .sum::<i64>() as f64
        })
        .collect();
    let names: Vec<(String, String)> = typed
        .nodes()
        .iter()
        .map(|n| (n.name.clone(), n.op.name().to_string()))
        .collect();
    let options = RunOptions {
        executor: Some(executor),
        ..RunOptions::default()
    };
    let plan = typed
        .into_runnable_with_options(&options)
        .unwrap_or_else(|e| fail(e));
    let mut state = plan.spawn().unwrap_or_else(|e| fail(e));
    let input: Tensor = tract_ndarray::Array5::<f32>::from_elem((1, 1, 32, 32, 32), 0.5).into();
    let input = TValue::from_const(Arc::new(input));
    let mut secs = vec![0.0f64; names.len()];
    for run in 0..runs + 2 {
        let mut timed = vec![0.0f64; names.len()];
        state
            .run_plan_with_eval(tvec!(input.clone()), |ctx, st, node, inputs| {
                let t = std::time::Instant::now();
                let r = tract_onnx::tract_core::plan::eval(ctx, st, node, inputs);
                timed[node.id] += t.elapsed().as_secs_f64();
                r
            })
            .unwrap_or_else(|e| fail(e));
        if run >= 2 {
            // the first two runs warm the scratch spaces
            secs.iter_mut().zip(&timed).for_each(|(s, t)| *s += t);
        }
    }
    names
        .into_iter()
        .zip(secs)
        .zip(macs)
        .map(|(((node, op), s), m)| (node, op, s / runs as f64 * 1e3, m))
        .collect()
}

fn print_profiles() {
    let env_usize = |k: &str, d: usize| {
        std::env::var(k)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(d)
    };
    let runs = env_usize("PVHPOSE_PROFILE", 20).max(1);
    let threads = env_usize("PVHPOSE_PROFILE_THREADS", 1).max(1);
    for b in bundled::ALL.iter().filter(|b| b.scale.is_some()) {
        let rows = tract_profile(b, runs, threads);
        let total: f64 = rows.iter().map(|r| r.2).sum();
        let gmacs = |ms: f64, m: f64| {
            if m > 0.0 && ms > 0.0 {
                format!("{:.1}", m / (ms * 1e-3) / 1e9)
            } else {
                "-".into()
            }
        };
        println!(
            "\n### tract profile: {} ({threads} thread(s), mean of {runs} runs, {total:.2} ms)\n",
            b.file
        );
        println!("| node | op | ms | % | M multiply-adds | GMAC/s |\n|---|---|---|---|---|---|");
        for (node, op, ms, m) in rows.iter().filter(|r| r.2 >= 0.01 * total) {
            println!(
                "| {node} | {op} | {ms:.2} | {:.1} | {:.1} | {} |",
                ms / total * 100.0,
                m / 1e6,
                gmacs(*ms, *m)
            );
        }
        let mut by_op: Vec<(String, f64, f64, usize)> = Vec::new();
        for (_, op, ms, m) in &rows {
            match by_op.iter_mut().find(|o| &o.0 == op) {
                Some(o) => {
                    o.1 += ms;
                    o.2 += m;
                    o.3 += 1;
                }
                None => by_op.push((op.clone(), *ms, *m, 1)),
            }
        }
        by_op.sort_by(|a, b| b.1.total_cmp(&a.1));
        println!("\n| op | nodes | ms | % | M multiply-adds | GMAC/s |\n|---|---|---|---|---|---|");
        for (op, ms, m, n) in by_op {
            println!(
                "| {op} | {n} | {ms:.2} | {:.1} | {:.1} | {} |",
                ms / total * 100.0,
                m / 1e6,
                gmacs(ms, m)
            );
        }
    }
}

criterion_group!(benches, bench);

fn main() {
    if std::env::var_os("PVHPOSE_PROFILE").is_some() {
        print_profiles();
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
