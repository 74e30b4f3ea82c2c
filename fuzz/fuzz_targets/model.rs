//! ONNX models with pvhpose's metadata: decoded and validated (metadata against itself and
//! the graph, versions, weights), planned by the native executor and, when that succeeds,
//! run once. The corpus holds small models (fuzz/make_corpus.py): a tiny autoencoder with
//! the shipped x1's metadata, and the shipped models' graphs without their weights.
//! The body is `fuzz/bodies/model.rs`, shared with the short run in the test suite.
#![no_main]

#[path = "../bodies/model.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
