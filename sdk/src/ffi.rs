//! The C ABI of libpvhpose (`include/pvhpose.h`, generated from this file by cbindgen).
//!
//! Rules, after rustls-ffi:
//! - Objects are opaque handles made by `pvh_*_new` / `pvh_*_from_*` and released by the
//!   matching `pvh_*_free`; `_free(NULL)` does nothing. Freeing a handle twice is undefined
//!   behaviour, as with `free()`: set your pointer to NULL after freeing.
//! - Every call returns a [`pvh_status`]; outputs are written only when it is
//!   `PVH_STATUS_OK`. [`pvh_last_error`] gives the message of the calling thread's last
//!   failure; [`pvh_status_str`] names a status.
//! - Every pointer is checked for NULL and every size for range; no Rust panic crosses the
//!   boundary (a caught panic is `PVH_STATUS_PANIC`).
//!
//! Thread safety: `pvh_rig` is immutable and may be shared by threads. A `pvh_engine` may be
//! used from any thread but by one thread at a time (calls on one engine must not overlap);
//! different engines are independent. Functions without a handle are thread-safe.
#![allow(non_camel_case_types)]
#![allow(clippy::missing_safety_doc)]

use std::cell::RefCell;
use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use nalgebra::{Matrix3, Point3, Vector3};

use crate::backend::{BackendKind, BackendOptions};
use crate::calib::{self, LoadOptions, Unit};
use crate::camera::{Camera, Distortion, Intrinsics};
use crate::engine::{Engine, EngineOptions, Frame, Models};
use crate::error::Error;
use crate::matte::MatteView;
use crate::rig::{Axis, Rig, UpAxis};
use crate::skeleton::{JOINTS, NUM_JOINTS};

/// Major version (also `pvh_version()`).
pub const PVH_VERSION_MAJOR: u32 = 0;
/// Minor version.
pub const PVH_VERSION_MINOR: u32 = 1;
/// Patch version.
pub const PVH_VERSION_PATCH: u32 = 0;
/// Number of joints in a pose.
pub const PVH_NUM_JOINTS: u32 = NUM_JOINTS as u32;

/// What a call did. `PVH_STATUS_OK` is 0; every error kind has its own code.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum pvh_status {
    /// Success.
    PVH_STATUS_OK = 0,
    /// A required pointer was NULL.
    PVH_STATUS_NULL_ARGUMENT = 1,
    /// An argument is out of its documented range (a count, an index, an enum value).
    PVH_STATUS_INVALID_ARGUMENT = 2,
    /// A string argument is not valid UTF-8.
    PVH_STATUS_INVALID_UTF8 = 3,
    /// A camera's parameters are unusable.
    PVH_STATUS_INVALID_CAMERA = 4,
    /// The rig as a whole is unusable.
    PVH_STATUS_INVALID_RIG = 5,
    /// A calibration file could not be read as its format.
    PVH_STATUS_CALIBRATION = 6,
    /// A matte does not fit its camera or holds non-probabilities.
    PVH_STATUS_INVALID_MATTE = 7,
    /// The number of mattes differs from the number of cameras.
    PVH_STATUS_MATTE_COUNT = 8,
    /// An image for background subtraction is unusable.
    PVH_STATUS_INVALID_IMAGE = 9,
    /// A voxel grid is unusable.
    PVH_STATUS_INVALID_GRID = 10,
    /// A model file is not a usable pvhpose model.
    PVH_STATUS_INVALID_MODEL = 11,
    /// A valid model that does not fit the engine's configuration.
    PVH_STATUS_MODEL_MISMATCH = 12,
    /// The network backend failed, or is not built in.
    PVH_STATUS_BACKEND = 13,
    /// The onnxruntime library is missing, unloadable or too old.
    PVH_STATUS_ORT_LIBRARY = 14,
    /// A file could not be read or written.
    PVH_STATUS_IO = 15,
    /// A person index at or beyond the last frame's count.
    PVH_STATUS_OUT_OF_RANGE = 16,
    /// A bug: pvhpose panicked; the call did nothing. Please report it.
    PVH_STATUS_PANIC = 17,
}

/// Pixel formats of a matte.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum pvh_pixel_format {
    /// One byte per pixel, 0..=255 read as 0..=1.
    PVH_PIXEL_U8 = 0,
    /// One 32-bit float per pixel in [0, 1].
    PVH_PIXEL_F32 = 1,
}

/// Network backends.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum pvh_backend {
    /// tract, pure Rust, any ONNX graph it supports.
    PVH_BACKEND_TRACT = 0,
    /// onnxruntime, loaded at run time (library built with the `ort` feature).
    PVH_BACKEND_ORT = 1,
    /// pvhpose's own executor, pure Rust (the default in `pvh_engine_options_default`):
    /// the fastest on the shipped models and the only backend with no heap allocation per
    /// frame; it refuses a model with ops outside its set.
    PVH_BACKEND_NATIVE = 2,
}

/// World axes, for a rig's up direction.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum pvh_axis {
    /// Infer it from the cameras (their mean image-up direction).
    PVH_AXIS_INFER = 0,
    /// +x
    PVH_AXIS_POS_X = 1,
    /// -x
    PVH_AXIS_NEG_X = 2,
    /// +y
    PVH_AXIS_POS_Y = 3,
    /// -y
    PVH_AXIS_NEG_Y = 4,
    /// +z
    PVH_AXIS_POS_Z = 5,
    /// -z
    PVH_AXIS_NEG_Z = 6,
}

/// Length unit of a calibration file whose format does not fix one (TotalCapture).
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum pvh_unit {
    /// The format's own unit (Panoptic: cm; pvhpose JSON: m); TotalCapture needs one.
    PVH_UNIT_DEFAULT = 0,
    /// metres
    PVH_UNIT_M = 1,
    /// centimetres
    PVH_UNIT_CM = 2,
    /// millimetres
    PVH_UNIT_MM = 3,
}

/// One camera for [`pvh_rig_new`]: OpenCV pinhole, world-to-camera `x_c = R X_w + t`,
/// metres, distortion k1 k2 p1 p2 k3.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct pvh_camera_params {
    /// Unique, non-empty, NUL-terminated UTF-8 name.
    pub name: *const c_char,
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// Focal length x, pixels.
    pub fx: f64,
    /// Focal length y, pixels.
    pub fy: f64,
    /// Principal point x, pixels.
    pub cx: f64,
    /// Principal point y, pixels.
    pub cy: f64,
    /// Skew (usually 0).
    pub skew: f64,
    /// k1 k2 p1 p2 k3.
    pub distortion: [f64; 5],
    /// Rotation, row-major.
    pub rotation: [f64; 9],
    /// Translation, metres.
    pub translation: [f64; 3],
}

/// One matte for [`pvh_engine_process`].
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct pvh_matte {
    /// First pixel of the first row.
    pub data: *const c_void,
    /// Width, pixels (the camera's).
    pub width: u32,
    /// Height, pixels (the camera's).
    pub height: u32,
    /// Bytes from one row to the next (at least width x pixel size; a multiple of 4 for
    /// F32). The buffer must hold `stride * (height - 1) + width * pixel size` bytes.
    pub stride_bytes: usize,
    /// Pixel format.
    pub format: pvh_pixel_format,
}

/// Engine settings; fill with [`pvh_engine_options_default`] first, then change fields.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct pvh_engine_options {
    /// Up-scaling of the volume: 1, 2 (default) or 4.
    pub scale: u32,
    /// Network backend (default native).
    pub backend: pvh_backend,
    /// Threads for the networks (0: one per core; default 2).
    pub network_threads: u32,
    /// Threads for the PVH and the subject search (default 2).
    pub pvh_threads: u32,
    /// Folder with `pvhpose-x{1,2,4}.onnx` and `pvhpose-lstm.onnx`; NULL: the bundled models.
    pub model_dir: *const c_char,
    /// onnxruntime library for `PVH_BACKEND_ORT`; NULL: the `ORT_DYLIB_PATH` variable.
    pub ort_library: *const c_char,
    /// LSTM smoothing of the pose (default true).
    pub smoothing: bool,
    /// Most people per frame (default 4, at most 64).
    pub max_people: u32,
}

/// One person of the last processed frame. Pointers stay valid until the next
/// `pvh_engine_process` or `pvh_engine_free` on the same engine.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct pvh_person {
    /// Stable across frames while the person stays in view.
    pub track_id: u64,
    /// Frames this track has been seen in, this one included.
    pub frames_tracked: u64,
    /// The engine's estimate (smoothed when smoothing is on), world metres, joint-major
    /// x y z; joint names from [`pvh_joint_name`].
    pub joints: [f32; 78],
    /// The autoencoder's raw pose, world metres.
    pub joints_raw: [f32; 78],
    /// Whether `joints` is the LSTM's smoothed pose.
    pub smoothed: bool,
    /// Voxels a side of the volume (32 x scale).
    pub volume_res: u32,
    /// Occupancy in [0, 1], `volume_res`^3 floats, x fastest, then y, then z.
    pub volume: *const f32,
    /// Row-major 4x4 map from homogeneous voxel indices (i, j, k, 1) to world metres.
    pub volume_to_world: [f64; 16],
}

/// A camera rig (opaque). Immutable; may be shared by threads.
pub struct pvh_rig {
    rig: Rig,
}

/// An engine (opaque). One thread at a time.
pub struct pvh_engine {
    engine: Engine,
    views: Vec<MatteView<'static>>,
}

thread_local! {
    static LAST_ERROR: RefCell<String> = const { RefCell::new(String::new()) };
}

fn set_error(msg: String) {
    LAST_ERROR.with(|e| *e.borrow_mut() = msg);
}

fn status_of(e: &Error) -> pvh_status {
    use pvh_status::*;
    match e {
        Error::InvalidCamera { .. } => PVH_STATUS_INVALID_CAMERA,
        Error::InvalidRig(_) => PVH_STATUS_INVALID_RIG,
        Error::Calibration { .. } => PVH_STATUS_CALIBRATION,
        Error::InvalidMatte { .. } => PVH_STATUS_INVALID_MATTE,
        Error::MatteCount { .. } => PVH_STATUS_MATTE_COUNT,
        Error::InvalidImage { .. } => PVH_STATUS_INVALID_IMAGE,
        Error::InvalidGrid(_) => PVH_STATUS_INVALID_GRID,
        Error::InvalidModel { .. } => PVH_STATUS_INVALID_MODEL,
        Error::ModelMismatch { .. } => PVH_STATUS_MODEL_MISMATCH,
        Error::Backend { .. } | Error::TensorLength { .. } => PVH_STATUS_BACKEND,
        Error::OrtLibrary { .. } => PVH_STATUS_ORT_LIBRARY,
        Error::Io { .. } => PVH_STATUS_IO,
        _ => PVH_STATUS_INVALID_ARGUMENT,
    }
}

/// A failure with its status and message.
struct Fail(pvh_status, String);

impl From<Error> for Fail {
    fn from(e: Error) -> Fail {
        Fail(status_of(&e), e.to_string())
    }
}

fn null(name: &str) -> Fail {
    Fail(
        pvh_status::PVH_STATUS_NULL_ARGUMENT,
        format!("`{name}` is NULL; expected a valid pointer"),
    )
}

fn invalid(msg: String) -> Fail {
    Fail(pvh_status::PVH_STATUS_INVALID_ARGUMENT, msg)
}

/// Run `f`, catching panics, recording the message of a failure.
fn guard(f: impl FnOnce() -> Result<(), Fail>) -> pvh_status {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(())) => pvh_status::PVH_STATUS_OK,
        Ok(Err(Fail(status, msg))) => {
            set_error(msg);
            status
        }
        Err(p) => {
            let what = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            set_error(format!(
                "internal error (a bug in pvhpose, please report it): {what}"
            ));
            pvh_status::PVH_STATUS_PANIC
        }
    }
}

unsafe fn str_arg<'a>(p: *const c_char, name: &str) -> Result<&'a str, Fail> {
    if p.is_null() {
        return Err(null(name));
    }
    unsafe { CStr::from_ptr(p) }.to_str().map_err(|_| {
        Fail(
            pvh_status::PVH_STATUS_INVALID_UTF8,
            format!("`{name}` is not valid UTF-8"),
        )
    })
}

unsafe fn out_ptr<'a, T>(p: *mut T, name: &str) -> Result<&'a mut T, Fail> {
    unsafe { p.as_mut() }.ok_or_else(|| null(name))
}

fn axis_of(a: pvh_axis) -> UpAxis {
    use pvh_axis::*;
    match a {
        PVH_AXIS_INFER => UpAxis::Infer,
        PVH_AXIS_POS_X => UpAxis::Declared(Axis::PosX),
        PVH_AXIS_NEG_X => UpAxis::Declared(Axis::NegX),
        PVH_AXIS_POS_Y => UpAxis::Declared(Axis::PosY),
        PVH_AXIS_NEG_Y => UpAxis::Declared(Axis::NegY),
        PVH_AXIS_POS_Z => UpAxis::Declared(Axis::PosZ),
        PVH_AXIS_NEG_Z => UpAxis::Declared(Axis::NegZ),
    }
}

/// Enum values from C may be anything: read them as integers and check.
fn checked_enum<T: Copy>(raw: u32, values: &[T], name: &str) -> Result<T, Fail> {
    values.get(raw as usize).copied().ok_or_else(|| {
        invalid(format!(
            "`{name}` is {raw}; expected 0..={}",
            values.len() - 1
        ))
    })
}

/// The library version as "major.minor.patch" (static string; never NULL). Matches the
/// `PVH_VERSION_*` macros of the header it was built with.
#[no_mangle]
pub extern "C" fn pvh_version() -> *const c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()
}

/// A static, NUL-terminated name for `status` (e.g. "PVH_STATUS_INVALID_MATTE"); never NULL.
#[no_mangle]
pub extern "C" fn pvh_status_str(status: u32) -> *const c_char {
    let s: &'static str = match status {
        0 => "PVH_STATUS_OK\0",
        1 => "PVH_STATUS_NULL_ARGUMENT\0",
        2 => "PVH_STATUS_INVALID_ARGUMENT\0",
        3 => "PVH_STATUS_INVALID_UTF8\0",
        4 => "PVH_STATUS_INVALID_CAMERA\0",
        5 => "PVH_STATUS_INVALID_RIG\0",
        6 => "PVH_STATUS_CALIBRATION\0",
        7 => "PVH_STATUS_INVALID_MATTE\0",
        8 => "PVH_STATUS_MATTE_COUNT\0",
        9 => "PVH_STATUS_INVALID_IMAGE\0",
        10 => "PVH_STATUS_INVALID_GRID\0",
        11 => "PVH_STATUS_INVALID_MODEL\0",
        12 => "PVH_STATUS_MODEL_MISMATCH\0",
        13 => "PVH_STATUS_BACKEND\0",
        14 => "PVH_STATUS_ORT_LIBRARY\0",
        15 => "PVH_STATUS_IO\0",
        16 => "PVH_STATUS_OUT_OF_RANGE\0",
        17 => "PVH_STATUS_PANIC\0",
        _ => "PVH_STATUS_UNKNOWN\0",
    };
    s.as_ptr().cast()
}

/// Copy the calling thread's last error message into `buf` (`len` bytes, always
/// NUL-terminated, truncated if needed); `*written` (if not NULL) receives the message's
/// full length without the NUL. An empty message when no call on this thread failed.
#[no_mangle]
pub unsafe extern "C" fn pvh_last_error(
    buf: *mut c_char,
    len: usize,
    written: *mut usize,
) -> pvh_status {
    let status = guard(|| {
        if buf.is_null() {
            return Err(null("buf"));
        }
        if len == 0 {
            return Err(invalid(
                "`len` is 0; expected room for at least the NUL".into(),
            ));
        }
        LAST_ERROR.with(|e| {
            let e = e.borrow();
            let n = e.len().min(len - 1);
            // SAFETY: the caller gives `len` writable bytes at `buf`.
            unsafe {
                std::ptr::copy_nonoverlapping(e.as_ptr(), buf.cast::<u8>(), n);
                *buf.add(n) = 0;
            }
            if let Some(w) = unsafe { written.as_mut() } {
                *w = e.len();
            }
        });
        Ok(())
    });
    status
}

/// Joint `index`'s name (static, NUL-terminated) into `*name`; joints are in the order of
/// every pose's 26 x (x, y, z).
#[no_mangle]
pub unsafe extern "C" fn pvh_joint_name(index: u32, name: *mut *const c_char) -> pvh_status {
    guard(|| {
        let out = unsafe { out_ptr(name, "name") }?;
        let n = JOINT_NAMES_C.get(index as usize).ok_or_else(|| {
            Fail(
                pvh_status::PVH_STATUS_OUT_OF_RANGE,
                format!("joint {index}; expected 0..{NUM_JOINTS}"),
            )
        })?;
        *out = n.as_ptr().cast();
        Ok(())
    })
}

static JOINT_NAMES_C: std::sync::LazyLock<Vec<Vec<u8>>> = std::sync::LazyLock::new(|| {
    JOINTS
        .iter()
        .map(|j| {
            let mut v = j.as_bytes().to_vec();
            v.push(0);
            v
        })
        .collect()
});

/// Load a rig from a calibration file of any format pvhpose reads (CMU Panoptic JSON,
/// TotalCapture `calibration.cal`, pvhpose rig JSON), recognised from its content.
/// `unit` applies to formats without a fixed unit (TotalCapture); `up` overrides the
/// format's up axis (`PVH_AXIS_INFER`: the format's, or inferred). Free with
/// [`pvh_rig_free`].
#[no_mangle]
pub unsafe extern "C" fn pvh_rig_from_file(
    path: *const c_char,
    unit: u32,
    up: u32,
    out: *mut *mut pvh_rig,
) -> pvh_status {
    guard(|| {
        let out = unsafe { out_ptr(out, "out") }?;
        let path = unsafe { str_arg(path, "path") }?;
        let unit = checked_enum(
            unit,
            &[
                None,
                Some(Unit::Metre),
                Some(Unit::Centimetre),
                Some(Unit::Millimetre),
            ],
            "unit",
        )?;
        use pvh_axis::*;
        let up = checked_enum(
            up,
            &[
                PVH_AXIS_INFER,
                PVH_AXIS_POS_X,
                PVH_AXIS_NEG_X,
                PVH_AXIS_POS_Y,
                PVH_AXIS_NEG_Y,
                PVH_AXIS_POS_Z,
                PVH_AXIS_NEG_Z,
            ],
            "up",
        )?;
        let opts = LoadOptions {
            up: axis_of(up),
            unit,
            ..Default::default()
        };
        let rig = calib::load(PathBuf::from(path), &opts)?;
        *out = Box::into_raw(Box::new(pvh_rig { rig }));
        Ok(())
    })
}

/// Build a rig from `count` cameras. Free with [`pvh_rig_free`].
#[no_mangle]
pub unsafe extern "C" fn pvh_rig_new(
    cameras: *const pvh_camera_params,
    count: usize,
    up: u32,
    out: *mut *mut pvh_rig,
) -> pvh_status {
    guard(|| {
        let out = unsafe { out_ptr(out, "out") }?;
        if cameras.is_null() {
            return Err(null("cameras"));
        }
        if count == 0 || count > 1024 {
            return Err(invalid(format!(
                "`count` is {count}; expected 1..=1024 cameras"
            )));
        }
        use pvh_axis::*;
        let up = checked_enum(
            up,
            &[
                PVH_AXIS_INFER,
                PVH_AXIS_POS_X,
                PVH_AXIS_NEG_X,
                PVH_AXIS_POS_Y,
                PVH_AXIS_NEG_Y,
                PVH_AXIS_POS_Z,
                PVH_AXIS_NEG_Z,
            ],
            "up",
        )?;
        // SAFETY: the caller gives `count` cameras at `cameras`.
        let params = unsafe { std::slice::from_raw_parts(cameras, count) };
        let mut cams = Vec::with_capacity(count);
        for (i, p) in params.iter().enumerate() {
            let name = unsafe { str_arg(p.name, "cameras[i].name") }
                .map_err(|Fail(s, m)| Fail(s, format!("camera {i}: {m}")))?;
            let mut k = Intrinsics::new(p.fx, p.fy, p.cx, p.cy);
            k.skew = p.skew;
            let r = Matrix3::from_row_slice(&p.rotation);
            let t = Vector3::from_column_slice(&p.translation);
            cams.push(Camera::new(
                name,
                p.width,
                p.height,
                k,
                Distortion::from_opencv(p.distortion),
                r,
                t,
            )?);
        }
        let rig = Rig::new(cams, axis_of(up))?;
        *out = Box::into_raw(Box::new(pvh_rig { rig }));
        Ok(())
    })
}

/// Number of cameras of `rig` into `*count`.
#[no_mangle]
pub unsafe extern "C" fn pvh_rig_camera_count(
    rig: *const pvh_rig,
    count: *mut usize,
) -> pvh_status {
    guard(|| {
        let out = unsafe { out_ptr(count, "count") }?;
        let rig = unsafe { rig.as_ref() }.ok_or_else(|| null("rig"))?;
        *out = rig.rig.len();
        Ok(())
    })
}

/// Width and height of camera `index` of `rig` (the size its mattes must have).
#[no_mangle]
pub unsafe extern "C" fn pvh_rig_camera_size(
    rig: *const pvh_rig,
    index: usize,
    width: *mut u32,
    height: *mut u32,
) -> pvh_status {
    guard(|| {
        let rig = unsafe { rig.as_ref() }.ok_or_else(|| null("rig"))?;
        let w = unsafe { out_ptr(width, "width") }?;
        let h = unsafe { out_ptr(height, "height") }?;
        let c = rig.rig.cameras().get(index).ok_or_else(|| {
            Fail(
                pvh_status::PVH_STATUS_OUT_OF_RANGE,
                format!("camera {index}; the rig has {}", rig.rig.len()),
            )
        })?;
        *w = c.width();
        *h = c.height();
        Ok(())
    })
}

/// Release a rig (NULL: nothing). Engines made from it keep their own copy.
#[no_mangle]
pub unsafe extern "C" fn pvh_rig_free(rig: *mut pvh_rig) {
    if !rig.is_null() {
        // SAFETY: made by Box::into_raw in this module; the caller frees it once.
        let _ = catch_unwind(AssertUnwindSafe(|| drop(unsafe { Box::from_raw(rig) })));
    }
}

/// Fill `*options` with the defaults: x2, the native backend, 2 + 2 threads, bundled
/// models, smoothing on, up to 4 people.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_options_default(
    options: *mut pvh_engine_options,
) -> pvh_status {
    guard(|| {
        let out = unsafe { out_ptr(options, "options") }?;
        let d = EngineOptions::default();
        *out = pvh_engine_options {
            scale: d.scale as u32,
            backend: pvh_backend::PVH_BACKEND_NATIVE,
            network_threads: d.backend.threads.max(2) as u32,
            pvh_threads: d.threads as u32,
            model_dir: std::ptr::null(),
            ort_library: std::ptr::null(),
            smoothing: d.smoothing,
            max_people: d.max_people as u32,
        };
        Ok(())
    })
}

/// Create an engine for `rig` (copied) with `options` (NULL: the defaults). Loads and
/// checks the models. Free with [`pvh_engine_free`].
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_new(
    rig: *const pvh_rig,
    options: *const pvh_engine_options,
    out: *mut *mut pvh_engine,
) -> pvh_status {
    guard(|| {
        let out = unsafe { out_ptr(out, "out") }?;
        let rig = unsafe { rig.as_ref() }.ok_or_else(|| null("rig"))?;
        let mut opts = EngineOptions::default();
        if let Some(o) = unsafe { options.as_ref() } {
            // Read the enum field as its integer: C may have stored anything there.
            let raw_backend = unsafe { std::ptr::addr_of!(o.backend).cast::<u32>().read() };
            let kind = checked_enum(
                raw_backend,
                &[BackendKind::Tract, BackendKind::Ort, BackendKind::Native],
                "backend",
            )?;
            opts.scale = o.scale as usize;
            opts.backend = BackendOptions {
                kind,
                threads: o.network_threads as usize,
                ort_library: if o.ort_library.is_null() {
                    None
                } else {
                    Some(PathBuf::from(unsafe {
                        str_arg(o.ort_library, "ort_library")
                    }?))
                },
            };
            opts.threads = o.pvh_threads as usize;
            if !o.model_dir.is_null() {
                opts.models =
                    Models::Dir(PathBuf::from(unsafe { str_arg(o.model_dir, "model_dir") }?));
            }
            opts.smoothing = o.smoothing;
            opts.max_people = o.max_people as usize;
        }
        let n = rig.rig.len();
        let engine = Engine::new(&rig.rig, opts)?;
        *out = Box::into_raw(Box::new(pvh_engine {
            engine,
            views: Vec::with_capacity(n),
        }));
        Ok(())
    })
}

/// Release an engine (NULL: nothing).
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_free(engine: *mut pvh_engine) {
    if !engine.is_null() {
        // SAFETY: made by Box::into_raw in this module; the caller frees it once.
        let _ = catch_unwind(AssertUnwindSafe(|| drop(unsafe { Box::from_raw(engine) })));
    }
}

/// Process one frame: `count` mattes, one per rig camera in rig order; optionally
/// `box_count` box centres (`boxes`: x y z world metres each) from your own tracker
/// (NULL and 0: the engine finds the people). `*people` receives the number of people;
/// read each with [`pvh_engine_person`]. On failure the previous results are cleared and
/// the engine stays usable.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_process(
    engine: *mut pvh_engine,
    mattes: *const pvh_matte,
    count: usize,
    boxes: *const f64,
    box_count: usize,
    people: *mut usize,
) -> pvh_status {
    guard(|| {
        let e = unsafe { engine.as_mut() }.ok_or_else(|| null("engine"))?;
        let people = unsafe { out_ptr(people, "people") }?;
        if mattes.is_null() {
            return Err(null("mattes"));
        }
        if boxes.is_null() && box_count > 0 {
            return Err(null("boxes"));
        }
        if count > 4096 {
            return Err(invalid(format!(
                "`count` is {count}; expected one matte per camera"
            )));
        }
        // The engine checks the count against the rig (and clears its results on failure).
        // SAFETY: the caller gives `count` mattes.
        let ms = unsafe { std::slice::from_raw_parts(mattes, count) };
        let mut views = std::mem::take(&mut e.views);
        views.clear();
        let r = (|| {
            for (k, m) in ms.iter().enumerate() {
                views.push(unsafe { matte_view(m, k) }?);
            }
            let centres: Option<Vec<Point3<f64>>> = (box_count > 0).then(|| {
                // SAFETY: the caller gives 3 * box_count doubles.
                let b = unsafe { std::slice::from_raw_parts(boxes, 3 * box_count) };
                b.chunks_exact(3)
                    .map(|c| Point3::new(c[0], c[1], c[2]))
                    .collect()
            });
            let frame = Frame {
                mattes: &views,
                subjects: centres.as_deref(),
            };
            e.engine
                .process(&frame)
                .map(|p| p.len())
                .map_err(Fail::from)
        })();
        views.clear();
        // SAFETY of the 'static views: they are cleared above, before the borrow ends.
        e.views = views;
        *people = r?;
        Ok(())
    })
}

/// A MatteView over a C matte. The 'static lifetime is a lie kept inside
/// `pvh_engine_process`, which clears the views before returning.
unsafe fn matte_view(m: &pvh_matte, k: usize) -> Result<MatteView<'static>, Fail> {
    let fail = |msg: String| invalid(format!("mattes[{k}]: {msg}"));
    if m.data.is_null() {
        return Err(null(&format!("mattes[{k}].data")));
    }
    if m.width == 0 || m.height == 0 {
        return Err(Fail(
            pvh_status::PVH_STATUS_INVALID_MATTE,
            format!(
                "mattes[{k}]: {}x{} pixels; expected the camera's size",
                m.width, m.height
            ),
        ));
    }
    let raw_format = unsafe { std::ptr::addr_of!(m.format).cast::<u32>().read() };
    let format = checked_enum(
        raw_format,
        &[
            pvh_pixel_format::PVH_PIXEL_U8,
            pvh_pixel_format::PVH_PIXEL_F32,
        ],
        "format",
    )
    .map_err(|Fail(s, msg)| Fail(s, format!("mattes[{k}].{msg}")))?;
    let px = match format {
        pvh_pixel_format::PVH_PIXEL_U8 => 1,
        pvh_pixel_format::PVH_PIXEL_F32 => 4,
    };
    let row = m.width as usize * px;
    if m.stride_bytes < row || !m.stride_bytes.is_multiple_of(px) {
        return Err(Fail(
            pvh_status::PVH_STATUS_INVALID_MATTE,
            format!(
                "mattes[{k}]: stride {} bytes; expected at least width x {px} = {row} and a multiple of {px}",
                m.stride_bytes
            ),
        ));
    }
    let bytes = m
        .stride_bytes
        .checked_mul(m.height as usize - 1)
        .and_then(|v| v.checked_add(row))
        .ok_or_else(|| fail("stride x height overflows".into()))?;
    let stride = m.stride_bytes / px;
    let len = bytes / px;
    Ok(match format {
        pvh_pixel_format::PVH_PIXEL_U8 => {
            // SAFETY: the caller gives `bytes` readable bytes at `data`.
            let d = unsafe { std::slice::from_raw_parts(m.data.cast::<u8>(), len) };
            MatteView::u8(d, m.width, m.height, stride)?
        }
        pvh_pixel_format::PVH_PIXEL_F32 => {
            if !(m.data as usize).is_multiple_of(std::mem::align_of::<f32>()) {
                return Err(fail("F32 data is not 4-byte aligned".into()));
            }
            // SAFETY: as above, aligned.
            let d = unsafe { std::slice::from_raw_parts(m.data.cast::<f32>(), len) };
            MatteView::f32(d, m.width, m.height, stride)?
        }
    })
}

/// Person `index` (0-based, below the count the last `pvh_engine_process` gave) into
/// `*person`.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_person(
    engine: *const pvh_engine,
    index: usize,
    person: *mut pvh_person,
) -> pvh_status {
    guard(|| {
        let e = unsafe { engine.as_ref() }.ok_or_else(|| null("engine"))?;
        let out = unsafe { out_ptr(person, "person") }?;
        let people = e.engine.people();
        let p = people.get(index).ok_or_else(|| {
            Fail(
                pvh_status::PVH_STATUS_OUT_OF_RANGE,
                format!(
                    "person {index}; the last frame has {} (expected an index below that)",
                    people.len()
                ),
            )
        })?;
        let flat = |pose: &crate::skeleton::Pose| {
            let mut a = [0.0f32; 78];
            for (j, q) in pose.iter().enumerate() {
                a[3 * j..3 * j + 3].copy_from_slice(q);
            }
            a
        };
        let m = p.volume_grid.index_to_world_matrix();
        let mut t = [0.0f64; 16];
        for r in 0..4 {
            for c in 0..4 {
                t[4 * r + c] = m[(r, c)];
            }
        }
        *out = pvh_person {
            track_id: p.track_id,
            frames_tracked: p.frames_tracked,
            joints: flat(&p.joints),
            joints_raw: flat(&p.joints_raw),
            smoothed: p.joints_smoothed.is_some(),
            volume_res: p.volume_grid.res() as u32,
            volume: p.volume().as_ptr(),
            volume_to_world: t,
        };
        Ok(())
    })
}

/// Write the volume of person `index` of the last frame as a mesh file: marching cubes at
/// occupancy `iso` (0.5 is the usual level; strictly between 0 and 1), a closed surface in
/// world metres with outward normals, binary little-endian PLY, to `path` (UTF-8; the file
/// is replaced). Nothing is written on failure.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_write_mesh(
    engine: *const pvh_engine,
    index: usize,
    iso: f32,
    path: *const c_char,
) -> pvh_status {
    guard(|| {
        let e = unsafe { engine.as_ref() }.ok_or_else(|| null("engine"))?;
        let path = unsafe { str_arg(path, "path") }?;
        let people = e.engine.people();
        let p = people.get(index).ok_or_else(|| {
            Fail(
                pvh_status::PVH_STATUS_OUT_OF_RANGE,
                format!(
                    "person {index}; the last frame has {} (expected an index below that)",
                    people.len()
                ),
            )
        })?;
        let mesh = p.mesh(iso)?;
        mesh.save_ply(std::path::Path::new(path))?;
        Ok(())
    })
}

/// End every track of `engine` (after a cut): the next frame starts new tracks.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_reset(engine: *mut pvh_engine) -> pvh_status {
    guard(|| {
        let e = unsafe { engine.as_mut() }.ok_or_else(|| null("engine"))?;
        e.engine.reset();
        Ok(())
    })
}
