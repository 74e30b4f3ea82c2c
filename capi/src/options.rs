//! `pvh_engine_options`: engine settings as an opaque handle with one setter per field, so
//! that settings added later do not change any struct a compiled caller knows the size of.
//! A new handle holds the Rust defaults (`EngineOptions::default()`): one source for both.

use std::ffi::c_char;
use std::path::PathBuf;

use sdk::{BackendKind, EngineOptions, Models};
use strum::{FromRepr, VariantArray};

use crate::status::{enum_arg, free_handle, guard, handle_mut, out_ptr, pvh_status, str_arg, Fail};

/// Network backends.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, FromRepr, VariantArray)]
pub enum pvh_backend {
    /// tract, pure Rust, any ONNX graph it supports (the default on CPUs without a vector
    /// kernel of the native backend, e.g. ARM).
    PVH_BACKEND_TRACT = 0,
    /// onnxruntime, loaded at run time (library built with the `ort` feature).
    PVH_BACKEND_ORT = 1,
    /// pvhpose's own executor, pure Rust: the fastest on the shipped models and the only
    /// backend with no heap allocation per frame; it refuses a model with ops outside its
    /// set.
    PVH_BACKEND_NATIVE = 2,
}

impl pvh_backend {
    fn kind(self) -> BackendKind {
        match self {
            pvh_backend::PVH_BACKEND_TRACT => BackendKind::Tract,
            pvh_backend::PVH_BACKEND_ORT => BackendKind::Ort,
            pvh_backend::PVH_BACKEND_NATIVE => BackendKind::Native,
        }
    }
}

/// Engine settings (opaque). Made by `pvh_engine_options_new` with the defaults, changed
/// by the `pvh_engine_options_set_*` calls, read by `pvh_engine_new` (which
/// checks the whole set), released by `pvh_engine_options_free`. Not thread-safe: one
/// thread at a time may change it; an engine keeps its own copy.
pub struct pvh_engine_options {
    pub(crate) options: EngineOptions,
}

/// New settings holding the defaults: x2 volumes, the default backend for this CPU (native
/// where it has a vector kernel, else tract), the Rust SDK's thread counts, the bundled
/// models, smoothing on, up to 4 people. Free with `pvh_engine_options_free`.
///
/// # Safety
/// `out` is NULL or a writable `pvh_engine_options *`.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_new(out: *mut *mut pvh_engine_options) -> pvh_status {
    guard(|| {
        // SAFETY: the caller's contract above.
        let out = unsafe { out_ptr(out, "out") }?;
        *out = Box::into_raw(Box::new(pvh_engine_options {
            options: EngineOptions::default(),
        }));
        Ok(())
    })
}

/// Release settings (NULL: nothing).
///
/// # Safety
/// `options` is NULL or settings from this library not yet freed; not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_free(options: *mut pvh_engine_options) {
    // SAFETY: the caller's contract above; made by Box::into_raw in this module.
    unsafe { free_handle(options) }
}

/// Applies `set` to the options behind `options` (checked for NULL).
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
unsafe fn with(
    options: *mut pvh_engine_options,
    set: impl FnOnce(&mut EngineOptions) -> Result<(), Fail>,
) -> pvh_status {
    guard(|| {
        // SAFETY: the caller's contract above.
        let o = unsafe { handle_mut(options, "options") }?;
        set(&mut o.options)
    })
}

/// Up-scaling of the volume: 1, 2 or 4 (checked by `pvh_engine_new`).
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_scale(
    options: *mut pvh_engine_options,
    scale: u32,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.scale = scale as usize;
            Ok(())
        })
    }
}

/// The network backend (a `pvh_backend`).
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_backend(
    options: *mut pvh_engine_options,
    backend: u32,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.backend.kind = enum_arg(pvh_backend::from_repr(backend), backend, "backend")?.kind();
            Ok(())
        })
    }
}

/// Threads for one network run (0: one per core).
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_network_threads(
    options: *mut pvh_engine_options,
    threads: u32,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.backend.threads = threads as usize;
            Ok(())
        })
    }
}

/// Threads for the PVH and the subject search (1 to 256, the calling thread included).
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_pvh_threads(
    options: *mut pvh_engine_options,
    threads: u32,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.threads = threads as usize;
            Ok(())
        })
    }
}

/// A folder holding `pvhpose-x{1,2,4}.onnx` and `pvhpose-lstm.onnx` (copied), and a scale's
/// own `pvhpose-lstm-x{scale}.onnx` where it has one (used for that scale); NULL: the
/// models compiled into the library.
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now; `dir` is NULL or a
/// NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_model_dir(
    options: *mut pvh_engine_options,
    dir: *const c_char,
) -> pvh_status {
    let set = |o: &mut EngineOptions| {
        o.models = if dir.is_null() {
            Models::Bundled
        } else {
            // SAFETY: not NULL; NUL-terminated by the caller's contract.
            Models::Dir(PathBuf::from(unsafe { str_arg(dir, "dir") }?))
        };
        Ok(())
    };
    // SAFETY: the caller's contract above.
    unsafe { with(options, set) }
}

/// The onnxruntime library for `PVH_BACKEND_ORT` (copied); NULL: the `ORT_DYLIB_PATH`
/// environment variable.
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now; `path` is NULL or a
/// NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_ort_library(
    options: *mut pvh_engine_options,
    path: *const c_char,
) -> pvh_status {
    let set = |o: &mut EngineOptions| {
        o.backend.ort_library = if path.is_null() {
            None
        } else {
            // SAFETY: not NULL; NUL-terminated by the caller's contract.
            Some(PathBuf::from(unsafe { str_arg(path, "path") }?))
        };
        Ok(())
    };
    // SAFETY: the caller's contract above.
    unsafe { with(options, set) }
}

/// LSTM smoothing of the pose per track.
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_smoothing(
    options: *mut pvh_engine_options,
    smoothing: bool,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.smoothing = smoothing;
            Ok(())
        })
    }
}

/// Whether each track keeps its left and right (off by default): a pose the network reads
/// as the person's mirror image is given the track's labelling back.
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_keep_facing(
    options: *mut pvh_engine_options,
    keep_facing: bool,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.keep_facing = keep_facing;
            Ok(())
        })
    }
}

/// Whether a small person's box shrinks to their size (on by default): a person whose
/// hull is well below an adult's is boxed smaller, so that the network sees them at an
/// adult's size.
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_zoom(
    options: *mut pvh_engine_options,
    zoom: bool,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.zoom.enabled = zoom;
            Ok(())
        })
    }
}

/// Whether a person whose trunk tilts far from upright (bent over, lying) is read a second
/// time on a box turned upright along it, and their track smoothed on that turn (on by
/// default); off, every person is read once and smoothed on the rig-aligned box.
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_upright(
    options: *mut pvh_engine_options,
    upright: bool,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.upright.enabled = upright;
            Ok(())
        })
    }
}

/// How many times a tilted person's box is turned, each time along the trunk of the
/// reading before (default 2; checked by `pvh_engine_new`: 1 to 4). Each turn is one more
/// hull and network pass, for tilted people only.
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_upright_turns(
    options: *mut pvh_engine_options,
    turns: u32,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.upright.turns = turns as usize;
            Ok(())
        })
    }
}

/// Most people processed per frame, largest first (1 to 64).
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_max_people(
    options: *mut pvh_engine_options,
    max_people: u32,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.max_people = max_people as usize;
            Ok(())
        })
    }
}

/// Search the whole capture volume every `frames` frames (1: every frame; default 10);
/// in between the last frame's people are found again near where they were, which is
/// much cheaper, and a frame where one of them is not searches the whole volume at once.
/// Someone who walks in is found within `frames` frames. Checked by `pvh_engine_new`
/// (at least 1).
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_full_search_every(
    options: *mut pvh_engine_options,
    frames: u32,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.full_search_every = frames as usize;
            Ok(())
        })
    }
}

/// The subject search's volume floor, cubic metres: smaller components of the hull are
/// noise, not people (default 0.008; a 0.9 m child crouching makes about 0.02, a standing
/// adult 0.1 to 0.3). Checked by `pvh_engine_new` (finite, >= 0).
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_min_volume(
    options: *mut pvh_engine_options,
    cubic_metres: f64,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.locate.min_volume = cubic_metres;
            Ok(())
        })
    }
}

/// The subject search's volume ceiling, cubic metres: larger components are hulls the
/// views barely constrain, not people (default 1.0; a standing adult's hull is at most
/// about 0.3). Checked by `pvh_engine_new` (finite, above the floor).
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_max_volume(
    options: *mut pvh_engine_options,
    cubic_metres: f64,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.locate.max_volume = cubic_metres;
            Ok(())
        })
    }
}

/// The least share of the cameras seeing a hull component that must support it (most of
/// what they see of it on their foreground) for it to be a person, in [0, 1] (default
/// 0.75; 0 turns the check off, and with it the rejection of the "ghosts" a robust hull
/// leaves where views disagree). Checked by `pvh_engine_new`.
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_min_support(
    options: *mut pvh_engine_options,
    share: f64,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.locate.min_support = share;
            Ok(())
        })
    }
}

/// How the PVH combines views: 0 multiplies every view's probability; `tolerate` > 0
/// drops, per voxel, that many disagreeing views first (at most 8; the default is 1, as
/// the bundled models were trained). Checked by `pvh_engine_new`.
///
/// # Safety
/// `options` is NULL or live settings used by no other thread now.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_set_tolerate(
    options: *mut pvh_engine_options,
    tolerate: u32,
) -> pvh_status {
    // SAFETY: the caller's contract above.
    unsafe {
        with(options, |o| {
            o.combine = if tolerate == 0 {
                sdk::Combine::Product
            } else {
                sdk::Combine::Robust {
                    tolerate: tolerate as usize,
                }
            };
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn new_options_are_the_rust_defaults_and_setters_change_one_field() {
        let mut o = std::ptr::null_mut();
        // SAFETY: a writable pointer; the handle is freed below.
        unsafe {
            assert_eq!(pvh_engine_options_new(&mut o), pvh_status::PVH_STATUS_OK);
            assert_eq!((*o).options, EngineOptions::default());
            assert_eq!(
                pvh_engine_options_set_scale(o, 4),
                pvh_status::PVH_STATUS_OK
            );
            assert_eq!(
                pvh_engine_options_set_backend(o, 9),
                pvh_status::PVH_STATUS_INVALID_ARGUMENT
            );
            assert_eq!(
                pvh_engine_options_set_backend(o, 0),
                pvh_status::PVH_STATUS_OK
            );
            let want = EngineOptions {
                scale: 4,
                backend: sdk::BackendOptions {
                    kind: BackendKind::Tract,
                    ..EngineOptions::default().backend
                },
                ..EngineOptions::default()
            };
            assert_eq!((*o).options, want);
            for (set, field) in [
                (pvh_engine_options_set_min_volume(o, 0.02), "min_volume"),
                (pvh_engine_options_set_min_support(o, 0.5), "min_support"),
                (pvh_engine_options_set_max_volume(o, 2.0), "max_volume"),
                (
                    pvh_engine_options_set_full_search_every(o, 3),
                    "full_search_every",
                ),
                (pvh_engine_options_set_tolerate(o, 2), "tolerate"),
                (pvh_engine_options_set_keep_facing(o, true), "keep_facing"),
                (pvh_engine_options_set_zoom(o, false), "zoom"),
                (pvh_engine_options_set_upright(o, false), "upright"),
                (pvh_engine_options_set_upright_turns(o, 3), "upright_turns"),
            ] {
                assert_eq!(set, pvh_status::PVH_STATUS_OK, "{field}");
            }
            assert_eq!((*o).options.locate.min_volume, 0.02);
            assert_eq!((*o).options.locate.min_support, 0.5);
            assert_eq!((*o).options.locate.max_volume, 2.0);
            assert_eq!((*o).options.full_search_every, 3);
            assert!((*o).options.keep_facing);
            assert!(!(*o).options.zoom.enabled);
            assert!(!(*o).options.upright.enabled);
            assert_eq!((*o).options.upright.turns, 3);
            assert_eq!((*o).options.combine, sdk::Combine::Robust { tolerate: 2 });
            pvh_engine_options_set_tolerate(o, 0);
            assert_eq!((*o).options.combine, sdk::Combine::Product);
            assert_eq!(
                pvh_engine_options_set_scale(std::ptr::null_mut(), 1),
                pvh_status::PVH_STATUS_NULL_ARGUMENT
            );
            pvh_engine_options_free(o);
        }
    }
}
