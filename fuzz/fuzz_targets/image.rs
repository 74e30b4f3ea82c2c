//! Image files into mattes, as `pvhpose run` and `pvhpose pvh` read them: decoded by the
//! CLI's one decoder (cli/src/decode.rs: PNG, JPEG, PGM/PPM, size limits, truncation), as
//! grey into a matte, screened as the engine screens each view.
//! The body is `fuzz/bodies/image.rs`, shared with the short run in the test suite.
#![no_main]

extern crate sdk as pvhpose;

#[path = "../bodies/image.rs"]
mod body;
#[path = "../../cli/src/decode.rs"]
mod decode;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
