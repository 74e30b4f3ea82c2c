//! `pvh_person`: one person of an engine's last frame, and the joints' names.

use std::ffi::{c_char, CString};
use std::sync::LazyLock;

use sdk::skeleton::{Pose, JOINTS, NUM_JOINTS};
use sdk::Person;

use crate::engine::pvh_engine;
use crate::status::{guard, handle, out_ptr, pvh_status, Fail};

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
    /// x y z; joint names from `pvh_joint_name`.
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
    /// How far the views back `joints`, in [0, 1]: the mean silhouette support of the
    /// limbs (the mattes read along every bone in every camera present), from the data
    /// alone; low values flag frames to distrust.
    pub quality: f32,
    /// The same per joint (the bones meeting there).
    pub joint_quality: [f32; 26],
}

// The C struct's pose arrays are the SDK's joint count (`PVH_NUM_JOINTS` in the header).
const _: () = assert!(NUM_JOINTS * 3 == 78 && NUM_JOINTS == 26);

/// Person `index` of the engine's last frame, or `PVH_STATUS_OUT_OF_RANGE`.
pub(crate) fn person_at(e: &pvh_engine, index: usize) -> Result<&Person, Fail> {
    let people = e.engine.people();
    people.get(index).ok_or_else(|| {
        Fail(
            pvh_status::PVH_STATUS_OUT_OF_RANGE,
            format!(
                "person {index}; the last frame has {} (expected an index below that)",
                people.len()
            ),
        )
    })
}

/// Person `index` (0-based, below the count the last `pvh_engine_process` gave) into
/// `*person`.
///
/// # Safety
/// `engine` is NULL or a live engine used by no other thread now; `person` is NULL or a
/// writable `pvh_person`.
#[no_mangle]
pub unsafe extern "C" fn pvh_engine_person(
    engine: *const pvh_engine,
    index: usize,
    person: *mut pvh_person,
) -> pvh_status {
    guard(|| {
        // SAFETY: the caller's contract above.
        let e = unsafe { handle(engine, "engine") }?;
        // SAFETY: the caller's contract above.
        let out = unsafe { out_ptr(person, "person") }?;
        let p = person_at(e, index)?;
        let flat = |pose: &Pose| {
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
            quality: p.quality,
            joint_quality: p.joint_quality,
        };
        Ok(())
    })
}

/// The joints' names, NUL-terminated (made once, never freed).
static JOINT_NAMES: LazyLock<Vec<CString>> = LazyLock::new(|| {
    JOINTS
        .iter()
        .map(|j| CString::new(*j).unwrap_or_default())
        .collect()
});

/// Joint `index`'s name (static, NUL-terminated) into `*name`; joints are in the order of
/// every pose's 26 x (x, y, z).
///
/// # Safety
/// `name` is NULL or a writable `const char *`.
#[no_mangle]
pub unsafe extern "C" fn pvh_joint_name(index: u32, name: *mut *const c_char) -> pvh_status {
    guard(|| {
        // SAFETY: the caller's contract above.
        let out = unsafe { out_ptr(name, "name") }?;
        let n = JOINT_NAMES.get(index as usize).ok_or_else(|| {
            Fail(
                pvh_status::PVH_STATUS_OUT_OF_RANGE,
                format!("joint {index}; expected 0..{NUM_JOINTS}"),
            )
        })?;
        *out = n.as_ptr();
        Ok(())
    })
}
