//! BVH text: parsed, its units guessed, retargeted onto pvhpose's 26 joints (forward
//! kinematics over every frame), and written back out by the SDK's BVH writer.
//! The body is `fuzz/bodies/bvh.rs`, shared with the short run in the test suite.
#![no_main]

#[path = "../bodies/bvh.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
