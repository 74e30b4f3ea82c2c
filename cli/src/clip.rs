//! A clip on disk in the plain layout C programs read without an image library (the
//! C ABI tests in tests/ffi.rs, examples/c/pvhpose_example.c, examples/c/pvhpose_soak.c):
//!
//! - `rig.json`: the rig (pvhpose rig JSON);
//! - `frames.txt`: `FRAMES CAMERAS [TWO_FROM]`: the number of frames and of cameras, and
//!   where the frames with two people begin, if any;
//! - `frame{f}_cam{k}.u8`: camera `k`'s matte of frame `f`, one byte a pixel (0..255 for
//!   0..1), row-major, the camera's size;
//! - `frame{f}_joints.txt`: the first person's true joints, world metres, 78 numbers.

use std::path::Path;

use pvhpose::skeleton::Pose;
use pvhpose::Rig;

/// One frame: each camera's matte (`width * height` values in [0, 1], rig order), and
/// the first person's true joints.
pub struct ClipFrame {
    /// The mattes, in rig order.
    pub mattes: Vec<Vec<f32>>,
    /// The true joints of the first person.
    pub joints: Pose,
}

/// Writes `frames` into `dir` (which must exist) in the layout above.
pub fn write_for_c(
    dir: &Path,
    rig: &Rig,
    frames: &[ClipFrame],
    two_from: Option<usize>,
) -> pvhpose::Result<()> {
    pvhpose::calib::json::save(rig, dir.join("rig.json"))?;
    let head = match two_from {
        Some(t) => format!("{} {} {t}\n", frames.len(), rig.len()),
        None => format!("{} {}\n", frames.len(), rig.len()),
    };
    pvhpose::files::write(dir.join("frames.txt"), head.as_bytes())?;
    for (f, frame) in frames.iter().enumerate() {
        for (k, m) in frame.mattes.iter().enumerate() {
            let bytes: Vec<u8> = m.iter().map(|v| (v * 255.0).round() as u8).collect();
            pvhpose::files::write(dir.join(format!("frame{f}_cam{k}.u8")), &bytes)?;
        }
        let joints: Vec<String> = frame
            .joints
            .iter()
            .flatten()
            .map(|v| format!("{v}"))
            .collect();
        pvhpose::files::write(
            dir.join(format!("frame{f}_joints.txt")),
            (joints.join(" ") + "\n").as_bytes(),
        )?;
    }
    Ok(())
}
