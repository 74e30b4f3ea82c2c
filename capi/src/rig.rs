//! `pvh_rig`: the cameras, from a calibration file or from the caller's parameters.

use std::ffi::c_char;
use std::path::PathBuf;

use nalgebra::{Matrix3, Vector3};
use sdk::calib::{self, LoadOptions, Unit};
use sdk::{Axis, Camera, Distortion, Intrinsics, Rig, UpAxis};
use strum::{FromRepr, VariantArray};

use crate::status::{
    enum_arg, free_handle, guard, handle, invalid, null, out_ptr, pvh_status, str_arg, Fail,
};

/// World axes, for a rig's up direction.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, FromRepr, VariantArray)]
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

impl pvh_axis {
    /// The SDK's up axis.
    fn up(self) -> UpAxis {
        use pvh_axis::*;
        match self {
            PVH_AXIS_INFER => UpAxis::Infer,
            PVH_AXIS_POS_X => UpAxis::Declared(Axis::PosX),
            PVH_AXIS_NEG_X => UpAxis::Declared(Axis::NegX),
            PVH_AXIS_POS_Y => UpAxis::Declared(Axis::PosY),
            PVH_AXIS_NEG_Y => UpAxis::Declared(Axis::NegY),
            PVH_AXIS_POS_Z => UpAxis::Declared(Axis::PosZ),
            PVH_AXIS_NEG_Z => UpAxis::Declared(Axis::NegZ),
        }
    }
}

/// Length unit of a calibration file whose format does not fix one (TotalCapture).
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, FromRepr, VariantArray)]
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

impl pvh_unit {
    /// The SDK's unit (None: the format's own).
    fn unit(self) -> Option<Unit> {
        match self {
            pvh_unit::PVH_UNIT_DEFAULT => None,
            pvh_unit::PVH_UNIT_M => Some(Unit::Metre),
            pvh_unit::PVH_UNIT_CM => Some(Unit::Centimetre),
            pvh_unit::PVH_UNIT_MM => Some(Unit::Millimetre),
        }
    }
}

/// One camera for `pvh_rig_new`: OpenCV pinhole, world-to-camera `x_c = R X_w + t`,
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

/// A camera rig (opaque). Immutable once made: may be shared by threads.
pub struct pvh_rig {
    pub(crate) rig: Rig,
}

/// Most cameras `pvh_rig_new` takes (a bound on what the caller's pointer must hold).
use sdk::rig::MAX_CAMERAS;

/// Load a rig from a calibration file of any format pvhpose reads (CMU Panoptic JSON,
/// TotalCapture `calibration.cal`, pvhpose rig JSON), recognised from its content.
/// `unit` (a `pvh_unit`) applies to formats without a fixed unit (TotalCapture); `up` (a
/// `pvh_axis`) overrides the format's up axis (`PVH_AXIS_INFER`: the format's, or
/// inferred). Free with `pvh_rig_free`.
///
/// # Safety
/// `path` is NULL or a NUL-terminated string; `out` is NULL or a writable `pvh_rig *`.
#[no_mangle]
pub unsafe extern "C" fn pvh_rig_from_file(
    path: *const c_char,
    unit: u32,
    up: u32,
    out: *mut *mut pvh_rig,
) -> pvh_status {
    guard(|| {
        // SAFETY: the caller's contract above.
        let out = unsafe { out_ptr(out, "out") }?;
        // SAFETY: the caller's contract above.
        let path = unsafe { str_arg(path, "path") }?;
        let unit = enum_arg(pvh_unit::from_repr(unit), unit, "unit")?;
        let up = enum_arg(pvh_axis::from_repr(up), up, "up")?;
        let opts = LoadOptions {
            up: up.up(),
            unit: unit.unit(),
            ..Default::default()
        };
        let rig = calib::load(PathBuf::from(path), &opts)?;
        *out = Box::into_raw(Box::new(pvh_rig { rig }));
        Ok(())
    })
}

/// Build a rig from `count` cameras (1 to 1024). Free with `pvh_rig_free`.
///
/// # Safety
/// `cameras` is NULL or points to `count` camera parameters whose names are NULL or
/// NUL-terminated strings; `out` is NULL or a writable `pvh_rig *`.
#[no_mangle]
pub unsafe extern "C" fn pvh_rig_new(
    cameras: *const pvh_camera_params,
    count: usize,
    up: u32,
    out: *mut *mut pvh_rig,
) -> pvh_status {
    guard(|| {
        // SAFETY: the caller's contract above.
        let out = unsafe { out_ptr(out, "out") }?;
        if cameras.is_null() {
            return Err(null("cameras"));
        }
        if count == 0 || count > MAX_CAMERAS {
            return Err(invalid(format!(
                "`count` is {count}; expected 1..={MAX_CAMERAS} cameras"
            )));
        }
        let up = enum_arg(pvh_axis::from_repr(up), up, "up")?;
        // SAFETY: not NULL, and the caller gives `count` cameras at `cameras`.
        let params = unsafe { std::slice::from_raw_parts(cameras, count) };
        let mut cams = Vec::with_capacity(count);
        for (i, p) in params.iter().enumerate() {
            // SAFETY: the caller's contract above (each name NULL or NUL-terminated).
            let name = unsafe { str_arg(p.name, "name") }
                .map_err(|f| f.context(&format!("cameras[{i}]")))?;
            let mut k = Intrinsics::new(p.fx, p.fy, p.cx, p.cy);
            k.skew = p.skew;
            cams.push(Camera::new(
                name,
                p.width,
                p.height,
                k,
                Distortion::from_opencv(p.distortion),
                Matrix3::from_row_slice(&p.rotation),
                Vector3::from_column_slice(&p.translation),
            )?);
        }
        let rig = Rig::new(cams, up.up())?;
        *out = Box::into_raw(Box::new(pvh_rig { rig }));
        Ok(())
    })
}

/// Number of cameras of `rig` into `*count`.
///
/// # Safety
/// `rig` is NULL or a live rig; `count` is NULL or a writable size_t.
#[no_mangle]
pub unsafe extern "C" fn pvh_rig_camera_count(
    rig: *const pvh_rig,
    count: *mut usize,
) -> pvh_status {
    guard(|| {
        // SAFETY: the caller's contract above.
        let out = unsafe { out_ptr(count, "count") }?;
        // SAFETY: the caller's contract above.
        let rig = unsafe { handle(rig, "rig") }?;
        *out = rig.rig.len();
        Ok(())
    })
}

/// Width and height of camera `index` of `rig` (the size its mattes must have).
///
/// # Safety
/// `rig` is NULL or a live rig; `width` and `height` are NULL or writable uint32_t.
#[no_mangle]
pub unsafe extern "C" fn pvh_rig_camera_size(
    rig: *const pvh_rig,
    index: usize,
    width: *mut u32,
    height: *mut u32,
) -> pvh_status {
    guard(|| {
        // SAFETY: the caller's contract above.
        let rig = unsafe { handle(rig, "rig") }?;
        // SAFETY: the caller's contract above.
        let w = unsafe { out_ptr(width, "width") }?;
        // SAFETY: the caller's contract above.
        let h = unsafe { out_ptr(height, "height") }?;
        let c = rig.rig.cameras().get(index).ok_or_else(|| {
            Fail(
                pvh_status::PVH_STATUS_OUT_OF_RANGE,
                format!(
                    "camera {index}; the rig has {} (expected an index below that)",
                    rig.rig.len()
                ),
            )
        })?;
        *w = c.width();
        *h = c.height();
        Ok(())
    })
}

/// Release a rig (NULL: nothing). Engines made from it keep their own copy.
///
/// # Safety
/// `rig` is NULL or a rig from this library not yet freed; it is not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn pvh_rig_free(rig: *mut pvh_rig) {
    // SAFETY: the caller's contract above; rigs are made by Box::into_raw in this module.
    unsafe { free_handle(rig) }
}
