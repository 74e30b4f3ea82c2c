//! The C ABI of pvhpose: this crate builds `libpvhpose.so` / `libpvhpose.a`, and cbindgen
//! writes `include/pvhpose.h` from it (`capi/cbindgen.toml`; `tests/header.rs` checks the
//! committed header). It converts pointers, calls the SDK (`sdk`, the `pvhpose` crate) and
//! converts errors; it holds no pipeline logic of its own.
//!
//! Rules, after rustls-ffi:
//! - Objects are opaque handles made by `pvh_*_new` / `pvh_*_from_*` and released by the
//!   matching `pvh_*_free`; `_free(NULL)` does nothing. Freeing a handle twice is undefined
//!   behaviour, as with `free()`: set your pointer to NULL after freeing.
//! - Every call returns a `pvh_status`; outputs are written only when it is
//!   `PVH_STATUS_OK`. `pvh_last_error` gives the message of the calling thread's last
//!   failure; `pvh_status_str` names a status.
//! - Every pointer is checked for NULL and every size for range; no Rust panic crosses the
//!   boundary (a caught panic is `PVH_STATUS_PANIC`).
//! - Settings are a handle with setters (`pvh_engine_options`), so that new settings do not
//!   change the size of any struct a compiled caller holds.
//!
//! Thread safety, per type: `pvh_rig` is immutable and may be shared by threads. A
//! `pvh_engine` may be used from any thread but by one thread at a time (calls on one engine
//! must not overlap); different engines are independent. `pvh_engine_options` is changed by
//! one thread at a time; engines copy it. Functions without a handle are thread-safe.
//!
//! One file per handle or concern: `status` (codes, messages, the panic guard), `rig`,
//! `options`, `engine`, `frame` (mattes), `person`, `mesh`.
#![allow(non_camel_case_types)]
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]

pub mod engine;
pub mod frame;
pub mod mesh;
pub mod options;
pub mod person;
pub mod rig;
pub mod status;

pub use engine::{
    pvh_engine, pvh_engine_free, pvh_engine_new, pvh_engine_process, pvh_engine_reset,
};
pub use frame::{pvh_matte, pvh_pixel_format};
pub use mesh::pvh_engine_write_mesh;
pub use options::{pvh_backend, pvh_engine_options};
pub use person::{pvh_engine_person, pvh_joint_name, pvh_person};
pub use rig::{pvh_axis, pvh_camera_params, pvh_rig, pvh_unit};
pub use status::{pvh_last_error, pvh_status, pvh_status_str};

/// The C ABI as the capi fuzz target's body (`fuzz/bodies/capi.rs`) names it.
#[cfg(test)]
mod abi {
    pub use crate::{engine::*, frame::*, mesh::*, options::*, person::*, rig::*, status::*};
}

/// The capi fuzz target's body, run by the test suite on its corpus and on mutations of
/// it for a few seconds (the long runs are `cargo fuzz`'s: the README's "Fuzzing").
#[cfg(test)]
#[path = "../../fuzz/bodies/capi.rs"]
mod fuzz_body;

#[cfg(test)]
#[path = "../../fuzz/mutate.rs"]
mod mutate;

#[cfg(test)]
mod fuzz_short {
    #[test]
    fn c_abi_call_sequences_from_the_fuzz_corpus_and_mutations() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../fuzz/corpus/capi");
        let n = super::mutate::run(dir, 0xC0FFEE, 200, super::fuzz_body::run);
        assert!(n >= 200, "{n}");
    }
}

/// The library version as "major.minor.patch" (static string; never NULL). Matches the
/// `PVH_VERSION_*` macros of the header it was built with.
#[no_mangle]
pub extern "C" fn pvh_version() -> *const std::ffi::c_char {
    const V: &std::ffi::CStr = match std::ffi::CStr::from_bytes_with_nul(
        concat!(env!("CARGO_PKG_VERSION"), "\0").as_bytes(),
    ) {
        Ok(v) => v,
        Err(_) => c"unknown",
    };
    V.as_ptr()
}
