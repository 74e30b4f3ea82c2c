//! Sequences of C ABI calls, as a C program makes them, decoded from the input: rigs from
//! camera parameters (any numbers, NaN included), options and their setters, frames of
//! mattes of any size, stride and format (absent, lit, dark, NaN, patterned), box centres,
//! people, meshes, errors, in any order, on one engine that lives across inputs (as an
//! integrator's does). Only what the header's contract allows is done: buffers are as
//! large as the mattes claim, pointers are valid or NULL.
//! The body is `fuzz/bodies/capi.rs`, shared with the short run in the test suite.
#![no_main]

mod abi {
    pub use pvhpose_capi::{
        engine::*, frame::*, mesh::*, options::*, person::*, rig::*, status::*,
    };
}
#[path = "../bodies/capi.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
