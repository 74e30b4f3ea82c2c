//! `pvh_matte`: one camera's matte of a frame, as the caller's C buffer, and its checked
//! conversion to the SDK's borrowed `MatteView`.

use std::ffi::c_void;

use sdk::MatteView;
use strum::{FromRepr, VariantArray};

use crate::status::{enum_arg, invalid, pvh_status, Fail};

/// Pixel formats of a matte.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, FromRepr, VariantArray)]
pub enum pvh_pixel_format {
    /// One byte per pixel, 0..=255 read as 0..=1.
    PVH_PIXEL_U8 = 0,
    /// One 32-bit float per pixel in [0, 1].
    PVH_PIXEL_F32 = 1,
}

/// One matte for `pvh_engine_process`.
///
/// A camera may be absent from a frame (a dropped stream, an unusable image): set its
/// `data` to NULL (the other fields are then not read). An absent camera abstains in the
/// PVH and the subject search, so the frame gives what a rig without that camera would.
/// With every camera absent the frame finds nobody.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct pvh_matte {
    /// First pixel of the first row; NULL: this camera is absent this frame.
    pub data: *const c_void,
    /// Width, pixels (the camera's).
    pub width: u32,
    /// Height, pixels (the camera's).
    pub height: u32,
    /// Bytes from one row to the next (at least width x pixel size; a multiple of 4 for
    /// F32). The buffer must hold `stride * (height - 1) + width * pixel size` bytes.
    pub stride_bytes: usize,
    /// Pixel format (a `pvh_pixel_format`).
    pub format: pvh_pixel_format,
}

/// A `MatteView` over matte `k` of a frame, checked for NULL, size, stride, format and
/// alignment. The view borrows the caller's buffer for `'a`, which the caller picks: the
/// engine uses it only within the call it was given in.
///
/// # Safety
/// `m.data` is NULL (absent) or points to at least `stride_bytes * (height - 1) + width * pixel
/// size` readable bytes that stay unchanged for `'a`.
pub(crate) unsafe fn matte_view<'a>(m: &pvh_matte, k: usize) -> Result<MatteView<'a>, Fail> {
    let here = |f: Fail| f.context(&format!("mattes[{k}]"));
    if m.data.is_null() {
        return Ok(MatteView::absent());
    }
    if m.width == 0 || m.height == 0 {
        return Err(here(Fail(
            pvh_status::PVH_STATUS_INVALID_MATTE,
            format!(
                "{}x{} pixels; expected the camera's size",
                m.width, m.height
            ),
        )));
    }
    // SAFETY: `format` is a u32-sized field of a valid struct; reading it as its integer
    // (not as the Rust enum, which C may have set to any value) is always defined.
    let raw_format = unsafe { std::ptr::addr_of!(m.format).cast::<u32>().read() };
    let format = enum_arg(
        pvh_pixel_format::from_repr(raw_format),
        raw_format,
        "format",
    )
    .map_err(here)?;
    let px = match format {
        pvh_pixel_format::PVH_PIXEL_U8 => 1,
        pvh_pixel_format::PVH_PIXEL_F32 => 4,
    };
    let row = m.width as usize * px;
    if m.stride_bytes < row || !m.stride_bytes.is_multiple_of(px) {
        return Err(here(Fail(
            pvh_status::PVH_STATUS_INVALID_MATTE,
            format!(
                "stride {} bytes; expected at least width x {px} = {row} and a multiple of {px}",
                m.stride_bytes
            ),
        )));
    }
    let bytes = m
        .stride_bytes
        .checked_mul(m.height as usize - 1)
        .and_then(|v| v.checked_add(row))
        .filter(|&b| b <= isize::MAX as usize)
        .ok_or_else(|| here(invalid("stride x height overflows".into())))?;
    let (stride, len) = (m.stride_bytes / px, bytes / px);
    Ok(match format {
        pvh_pixel_format::PVH_PIXEL_U8 => {
            // SAFETY: not NULL; the caller gives `bytes` (= len) readable bytes at `data`,
            // unchanged for 'a; `bytes` fits isize (checked above); u8 has no alignment.
            let d = unsafe { std::slice::from_raw_parts(m.data.cast::<u8>(), len) };
            MatteView::u8(d, m.width, m.height, stride)?
        }
        pvh_pixel_format::PVH_PIXEL_F32 => {
            if !(m.data as usize).is_multiple_of(std::mem::align_of::<f32>()) {
                return Err(here(invalid("F32 data is not 4-byte aligned".into())));
            }
            // SAFETY: as for U8, with 4-byte alignment checked; any bit pattern is an f32
            // (non-finite values are refused by MatteView).
            let d = unsafe { std::slice::from_raw_parts(m.data.cast::<f32>(), len) };
            MatteView::f32(d, m.width, m.height, stride)?
        }
    })
}
