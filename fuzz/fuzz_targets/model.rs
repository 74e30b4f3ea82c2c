//! ONNX models with pvhpose's metadata: decoded and validated (metadata against itself and
//! the graph, versions, weights), planned by the native executor and, when that succeeds,
//! run once. The corpus holds small models (fuzz/make_corpus.py): a tiny autoencoder with
//! the shipped x1's metadata, and the shipped models' graphs without their weights.
#![no_main]

use libfuzzer_sys::fuzz_target;
use sdk::backend::{self, BackendKind, BackendOptions, ModelSource};

fuzz_target!(|data: &[u8]| {
    let Ok(info) = sdk::model::ModelInfo::from_bytes(data, "fuzz") else {
        return;
    };
    // Keep each run cheap: the tiny models, not a 10 MB one the fuzzer grew.
    if info.input().len() > 1 << 16 && data.len() > 1 << 20 {
        return;
    }
    let opts = BackendOptions {
        kind: BackendKind::Native,
        threads: 1,
        ..Default::default()
    };
    let Ok(mut net) = backend::load(
        ModelSource::Bytes {
            bytes: data,
            name: "fuzz",
        },
        &opts,
    ) else {
        return;
    };
    let input = vec![0.25f32; info.input().len()];
    let mut outs: Vec<Vec<f32>> = info.outputs().iter().map(|o| vec![0.0; o.len()]).collect();
    let mut bufs: Vec<&mut [f32]> = outs.iter_mut().map(|v| &mut v[..]).collect();
    if net.run(&input, &mut bufs).is_ok() {
        assert!(outs.iter().flatten().all(|v| v.is_finite()));
    }
});
