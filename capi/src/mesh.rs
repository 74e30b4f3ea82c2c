//! Meshes of a person's volume, written to a file.

use std::ffi::c_char;
use std::path::Path;

use crate::engine::pvh_engine;
use crate::person::person_at;
use crate::status::{guard, handle, pvh_status, str_arg};

/// Write the volume of person `index` of the last frame as a mesh file: marching cubes at
/// occupancy `iso` (0.5 is the usual level; strictly between 0 and 1), a closed surface in
/// world metres with outward normals, binary little-endian PLY, to `path` (UTF-8; the file
/// is replaced). Nothing is written on failure.
///
/// # Safety
/// `engine` is NULL or a live engine used by no other thread now; `path` is NULL or a
/// NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_write_mesh(
    engine: *const pvh_engine,
    index: usize,
    iso: f32,
    path: *const c_char,
) -> pvh_status {
    guard(|| {
        // SAFETY: the caller's contract above.
        let e = unsafe { handle(engine, "engine") }?;
        // SAFETY: the caller's contract above.
        let path = unsafe { str_arg(path, "path") }?;
        let person = person_at(e, index)?;
        // A target that cannot be written is refused before the (milliseconds of)
        // meshing, not after.
        sdk::files::check_output(path)?;
        let mesh = person.mesh(iso)?;
        mesh.save_ply(Path::new(path))?;
        Ok(())
    })
}
