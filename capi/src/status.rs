//! Status codes, the calling thread's last error message, and the guard every C entry point
//! runs in (it turns Rust errors into a status plus message and stops panics at the
//! boundary).

use std::cell::RefCell;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::LazyLock;

use sdk::Error;
use strum::{EnumCount, FromRepr, IntoStaticStr, VariantArray};

/// What a call did. `PVH_STATUS_OK` is 0; every error kind has its own code.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, FromRepr, IntoStaticStr, VariantArray, EnumCount)]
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

/// The status for an SDK error.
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
        Error::Backend { .. } | Error::TensorLength { .. } | Error::NonFinite { .. } => {
            PVH_STATUS_BACKEND
        }
        Error::OrtLibrary { .. } => PVH_STATUS_ORT_LIBRARY,
        Error::Io { .. } => PVH_STATUS_IO,
        _ => PVH_STATUS_INVALID_ARGUMENT,
    }
}

/// A failure on its way to C: its status and message.
pub(crate) struct Fail(pub(crate) pvh_status, pub(crate) String);

impl From<Error> for Fail {
    fn from(e: Error) -> Fail {
        Fail(status_of(&e), e.to_string())
    }
}

impl Fail {
    /// The same failure with `what` before its message (e.g. which array element).
    pub(crate) fn context(self, what: &str) -> Fail {
        Fail(self.0, format!("{what}: {}", self.1))
    }
}

/// `name` was NULL.
pub(crate) fn null(name: &str) -> Fail {
    Fail(
        pvh_status::PVH_STATUS_NULL_ARGUMENT,
        format!("`{name}` is NULL; expected a valid pointer"),
    )
}

/// An argument out of its range.
pub(crate) fn invalid(msg: String) -> Fail {
    Fail(pvh_status::PVH_STATUS_INVALID_ARGUMENT, msg)
}

/// A C enum's value, read as the integer C may have stored there and converted by the enum's
/// own `from_repr` (`value`), or an error naming the argument and the valid range.
pub(crate) fn enum_arg<T: VariantArray>(value: Option<T>, raw: u32, name: &str) -> Result<T, Fail> {
    value.ok_or_else(|| {
        invalid(format!(
            "`{name}` is {raw}; expected 0..={}",
            T::VARIANTS.len() - 1
        ))
    })
}

thread_local! {
    static LAST_ERROR: RefCell<String> = const { RefCell::new(String::new()) };
}

/// Runs `f` for a C entry point: Ok is `PVH_STATUS_OK`; a failure records its message for
/// `pvh_last_error` and returns its status; a panic is caught (it must not unwind into C)
/// and reported as `PVH_STATUS_PANIC`.
pub(crate) fn guard(f: impl FnOnce() -> Result<(), Fail>) -> pvh_status {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(())) => pvh_status::PVH_STATUS_OK,
        Ok(Err(Fail(status, msg))) => {
            LAST_ERROR.with(|e| *e.borrow_mut() = msg);
            status
        }
        Err(p) => {
            let what = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            LAST_ERROR.with(|e| {
                *e.borrow_mut() =
                    format!("internal error (a bug in pvhpose, please report it): {what}")
            });
            pvh_status::PVH_STATUS_PANIC
        }
    }
}

/// Releases a handle made by `Box::into_raw`, catching a panic in its destructor.
///
/// # Safety
/// `p` is NULL or came from `Box::into_raw` of a `Box<T>` in this crate and is not used again.
pub(crate) unsafe fn free_handle<T>(p: *mut T) {
    if !p.is_null() {
        // SAFETY: the caller passes a pointer from Box::into_raw, once (documented at every
        // `_free`); catch_unwind keeps a panicking destructor out of C.
        let _ = catch_unwind(AssertUnwindSafe(|| drop(unsafe { Box::from_raw(p) })));
    }
}

/// A NUL-terminated UTF-8 string argument.
///
/// # Safety
/// `p` is NULL or points to a NUL-terminated string that outlives `'a`.
pub(crate) unsafe fn str_arg<'a>(p: *const c_char, name: &str) -> Result<&'a str, Fail> {
    if p.is_null() {
        return Err(null(name));
    }
    // SAFETY: not NULL, and the caller gives a NUL-terminated string (the documented contract).
    unsafe { CStr::from_ptr(p) }.to_str().map_err(|_| {
        Fail(
            pvh_status::PVH_STATUS_INVALID_UTF8,
            format!("`{name}` is not valid UTF-8"),
        )
    })
}

/// An output pointer, checked for NULL.
///
/// # Safety
/// `p` is NULL or points to a writable, properly aligned `T`.
pub(crate) unsafe fn out_ptr<'a, T>(p: *mut T, name: &str) -> Result<&'a mut T, Fail> {
    // SAFETY: the caller gives NULL or a valid, aligned, writable T (the documented contract).
    unsafe { p.as_mut() }.ok_or_else(|| null(name))
}

/// A handle argument, checked for NULL.
///
/// # Safety
/// `p` is NULL or a live handle made by this library.
pub(crate) unsafe fn handle<'a, T>(p: *const T, name: &str) -> Result<&'a T, Fail> {
    // SAFETY: the caller gives NULL or a live handle (the documented contract).
    unsafe { p.as_ref() }.ok_or_else(|| null(name))
}

/// A mutable handle argument, checked for NULL.
///
/// # Safety
/// `p` is NULL or a live handle made by this library, used by no other thread now.
pub(crate) unsafe fn handle_mut<'a, T>(p: *mut T, name: &str) -> Result<&'a mut T, Fail> {
    // SAFETY: the caller gives NULL or a live handle not in use elsewhere (documented per type).
    unsafe { p.as_mut() }.ok_or_else(|| null(name))
}

/// NUL-terminated copies of the status names, indexed by code (made once, never freed).
static STATUS_NAMES: LazyLock<Vec<CString>> = LazyLock::new(|| {
    pvh_status::VARIANTS
        .iter()
        .map(|s| CString::new(<&'static str>::from(*s)).unwrap_or_default())
        .collect()
});

/// A static, NUL-terminated name for `status` (e.g. "PVH_STATUS_INVALID_MATTE"); never NULL.
/// "PVH_STATUS_UNKNOWN" for a value that is no status.
#[no_mangle]
pub extern "C" fn pvh_status_str(status: u32) -> *const c_char {
    let name =
        catch_unwind(|| pvh_status::from_repr(status).map(|s| STATUS_NAMES[s as usize].as_ptr()));
    match name {
        Ok(Some(p)) => p,
        _ => c"PVH_STATUS_UNKNOWN".as_ptr(),
    }
}

/// Copy the calling thread's last error message into `buf` (`len` bytes, always
/// NUL-terminated, truncated if needed); `*written` (if not NULL) receives the message's
/// full length without the NUL. An empty message when no call on this thread failed.
///
/// # Safety
/// `buf` is NULL or points to `len` writable bytes; `written` is NULL or a writable size_t.
#[no_mangle]
pub unsafe extern "C" fn pvh_last_error(
    buf: *mut c_char,
    len: usize,
    written: *mut usize,
) -> pvh_status {
    // Read before `guard`, which would overwrite the message if this call failed.
    let msg = LAST_ERROR.with(|e| e.borrow().clone());
    guard(|| {
        if buf.is_null() {
            return Err(null("buf"));
        }
        if len == 0 {
            return Err(invalid(
                "`len` is 0; expected room for at least the NUL".into(),
            ));
        }
        let n = msg.len().min(len - 1);
        // SAFETY: `buf` is not NULL and the caller gives `len` > n writable bytes there; the
        // message is our own String, which cannot overlap the caller's buffer.
        unsafe {
            std::ptr::copy_nonoverlapping(msg.as_ptr(), buf.cast::<u8>(), n);
            *buf.add(n) = 0;
        }
        // SAFETY: NULL or a writable size_t (the documented contract).
        if let Some(w) = unsafe { written.as_mut() } {
            *w = msg.len();
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_status_is_named_by_its_own_variant() {
        assert_eq!(pvh_status::COUNT, pvh_status::VARIANTS.len());
        for (code, s) in pvh_status::VARIANTS.iter().enumerate() {
            assert_eq!(*s as usize, code, "codes are dense from 0");
            // SAFETY: pvh_status_str returns a static NUL-terminated string.
            let name = unsafe { CStr::from_ptr(pvh_status_str(code as u32)) };
            assert_eq!(name.to_str().unwrap(), format!("{s:?}"));
        }
        // SAFETY: as above.
        let unknown = unsafe { CStr::from_ptr(pvh_status_str(pvh_status::COUNT as u32)) };
        assert_eq!(unknown.to_str().unwrap(), "PVH_STATUS_UNKNOWN");
    }

    #[test]
    fn a_panic_is_a_status_and_a_message() {
        let s = guard(|| panic!("boom"));
        assert_eq!(s, pvh_status::PVH_STATUS_PANIC);
        let mut buf = [0 as c_char; 128];
        let mut n = 0usize;
        // SAFETY: a 128-byte buffer and a size_t.
        let r = unsafe { pvh_last_error(buf.as_mut_ptr(), buf.len(), &mut n) };
        assert_eq!(r, pvh_status::PVH_STATUS_OK);
        // SAFETY: pvh_last_error NUL-terminates.
        let msg = unsafe { CStr::from_ptr(buf.as_ptr()) }.to_str().unwrap();
        assert!(
            msg.contains("boom") && msg.contains("bug in pvhpose"),
            "{msg}"
        );
        assert_eq!(n, msg.len());
    }
}
