//! Calibration text in every format pvhpose reads (pvhpose JSON, CMU Panoptic JSON,
//! TotalCapture), told apart by content as `calib::load` does, with each unit and sensor
//! type a caller may ask for; a rig that loads is also written and read back.
//! The body is `fuzz/bodies/calibration.rs`, shared with the short run in the test suite.
#![no_main]

#[path = "../bodies/calibration.rs"]
mod body;

libfuzzer_sys::fuzz_target!(|data: &[u8]| body::run(data));
