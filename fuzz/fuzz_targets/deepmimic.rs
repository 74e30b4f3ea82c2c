//! DeepMimic JSON: the input as a motion (retargeted with the humanoid3d character from
//! tests/data, every frame through forward kinematics) and as a character.
//! The body is `fuzz/bodies/deepmimic.rs`, shared with the short run in the test suite.
#![no_main]

#[path = "../bodies/deepmimic.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
