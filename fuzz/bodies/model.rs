//! The `model` fuzz target's body (see fuzz_targets/model.rs).

use sdk::backend::{self, BackendKind, BackendOptions, ModelSource};

/// One input.
pub fn run(data: &[u8]) {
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
}
