//! Virtual camera rigs that film the synthetic subjects. Every preset is z-up, in
//! metres, with the subject area centred on the world origin (floor at z = 0).
//!
//! | preset | cameras | geometry | images |
//! |---|---|---|---|
//! | `ring8` | 8 | a 360-degree ring, radius 4.5 m, heights 2.2-2.5 m, aimed at 1.0 m above the centre (TotalCapture-like: 8 HD cameras round an 8x4 m floor) | 1920x1080, 70 deg horizontal field of view, mild barrel distortion |
//! | `h36m4` | 4 | the corners of a 7 x 6 m room, 1.6-1.9 m high, aimed at 0.9 m above the centre (Human3.6M-like) | 1000x1000, 47 deg |
//! | `arc6` | 6 | a 120-degree arc, radius 16 m from the centre of a 10 x 10 m volume, 3 m high (the paper's outdoor set: subjects tens of pixels tall) | 1280x720, 60 deg |
//! | `panoptic` | 30 | the real CMU Panoptic Studio dome (sequence 150821_dance1, HD cameras 00_00-00_30 without 00_23, which has no images), turned z-up with its floor at z = 0 | 1920x1080 |

use nalgebra::{Matrix3, Point3, Rotation3, Vector3};
use pvhpose::calib::{self, LoadOptions};
use pvhpose::{Axis, Camera, Distortion, Intrinsics, Rig, UpAxis};

use crate::Error;

/// Names of the rig presets, for messages and `--help`.
pub const PRESETS: [&str; 4] = ["ring8", "h36m4", "arc6", "panoptic"];

/// The Panoptic calibration bundled with the repository's test data (HD cameras only).
const PANOPTIC_JSON: &str =
    include_str!("../../tests/data/panoptic/calibration_150821_dance1_hd.json");

/// The fraction of a preset's resolution its mattes are rendered at for training data:
/// enough pixels per input voxel (a 32^3 voxel of a 2.2 m box is 7 cm), no more.
/// `arc6`'s subjects are tens of pixels tall, so it keeps its full resolution.
pub fn default_matte_scale(name: &str) -> f64 {
    match name {
        "arc6" => 1.0,
        "h36m4" => 0.5,
        _ => 0.25,
    }
}

/// Focal length in pixels for a horizontal field of view.
fn focal(width: u32, hfov_deg: f64) -> f64 {
    width as f64 * 0.5 / (hfov_deg.to_radians() * 0.5).tan()
}

#[allow(clippy::too_many_arguments)]
fn camera(
    name: String,
    width: u32,
    height: u32,
    hfov_deg: f64,
    distortion: Distortion,
    eye: Point3<f64>,
    target: Point3<f64>,
) -> Result<Camera, Error> {
    let f = focal(width, hfov_deg);
    let k = Intrinsics::new(f, f, width as f64 * 0.5 - 0.5, height as f64 * 0.5 - 0.5);
    Ok(Camera::look_at(
        name,
        width,
        height,
        k,
        distortion,
        eye,
        target,
        Vector3::z(),
    )?)
}

/// A rig preset by name (see the module table).
pub fn preset(name: &str) -> Result<Rig, Error> {
    let up = UpAxis::Declared(Axis::PosZ);
    let cams = match name {
        "ring8" => (0..8)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / 8.0 + 0.2;
                let h = 2.2 + 0.1 * (i % 4) as f64;
                camera(
                    format!("ring8_{i}"),
                    1920,
                    1080,
                    70.0,
                    Distortion::from_opencv([-0.08, 0.02, 0.0, 0.0, 0.0]),
                    Point3::new(4.5 * a.cos(), 4.5 * a.sin(), h),
                    Point3::new(0.0, 0.0, 1.0),
                )
            })
            .collect::<Result<Vec<_>, _>>()?,
        "h36m4" => [
            (3.5, 3.0, 1.6),
            (-3.5, 3.0, 1.9),
            (-3.5, -3.0, 1.7),
            (3.5, -3.0, 1.8),
        ]
        .iter()
        .enumerate()
        .map(|(i, &(x, y, z))| {
            camera(
                format!("h36m4_{i}"),
                1000,
                1000,
                47.0,
                Distortion::from_opencv([-0.2, 0.2, 0.0, 0.0, 0.0]),
                Point3::new(x, y, z),
                Point3::new(0.0, 0.0, 0.9),
            )
        })
        .collect::<Result<Vec<_>, _>>()?,
        "arc6" => (0..6)
            .map(|i| {
                let a = (-60.0 + 24.0 * i as f64).to_radians();
                camera(
                    format!("arc6_{i}"),
                    1280,
                    720,
                    60.0,
                    Distortion::default(),
                    Point3::new(16.0 * a.cos(), 16.0 * a.sin(), 3.0),
                    Point3::new(0.0, 0.0, 1.0),
                )
            })
            .collect::<Result<Vec<_>, _>>()?,
        "panoptic" => return panoptic(),
        other => {
            return Err(Error::arg(
                "rig",
                format!(
                    "`{other}` is not a preset; expected one of {}",
                    PRESETS.join(", ")
                ),
            ))
        }
    };
    Ok(Rig::new(cams, up)?)
}

/// The Panoptic dome, z-up, floor at z = 0, centred where its cameras look. The
/// published frames have no images for 00_23 and camera 00_31 sits apart from the dome,
/// so both are left out.
fn panoptic() -> Result<Rig, Error> {
    let src = calib::parse(
        PANOPTIC_JSON,
        std::path::Path::new("calibration_150821_dance1_hd.json"),
        &LoadOptions::default(),
    )?;
    // Panoptic's world is -y up with the floor at y = 0: map (x, y, z) -> (x, z, -y),
    // a proper rotation, then centre the look-at point horizontally.
    let w2n = Rotation3::from_matrix_unchecked(Matrix3::new(
        1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0,
    ));
    let keep: Vec<&str> = src
        .names()
        .into_iter()
        .filter(|n| *n != "hd_00_23" && *n != "hd_00_31")
        .collect();
    let src = src.subset(&keep)?;
    let c = w2n * src.look_at_point();
    let shift = Vector3::new(-c.x, -c.y, 0.0);
    let cams = src
        .cameras()
        .iter()
        .map(|cam| {
            // x_c = R X + t with X = w2n^T (Y - shift)  =>  R' = R w2n^T, t' = t - R' shift.
            let r = cam.rotation() * w2n.inverse();
            let t = cam.translation() - r * shift;
            Camera::new(
                cam.name(),
                cam.width(),
                cam.height(),
                *cam.intrinsics(),
                *cam.distortion(),
                *r.matrix(),
                t,
            )
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Rig::new(cams, UpAxis::Declared(Axis::PosZ))?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_sees_a_standing_person() {
        for name in PRESETS {
            let rig = preset(name).unwrap();
            assert_eq!(rig.up(), Axis::PosZ);
            for z in [0.05, 1.0, 1.9] {
                let p = Point3::new(0.0, 0.0, z);
                let seeing = rig.cameras().iter().filter(|c| c.sees(&p)).count();
                // The real dome's cameras aim at chest height: 19 of its 30 see the
                // floor at the centre.
                let need = if name == "panoptic" && z < 0.5 {
                    rig.len() / 2
                } else {
                    rig.len()
                };
                assert!(
                    seeing >= need,
                    "{name}: {seeing} of {} cameras see {p}",
                    rig.len()
                );
            }
        }
    }

    #[test]
    fn arc6_subjects_are_tens_of_pixels_tall() {
        let rig = preset("arc6").unwrap();
        for cam in rig.cameras() {
            let a = cam.project(&Point3::new(0.0, 0.0, 0.0)).unwrap();
            let b = cam.project(&Point3::new(0.0, 0.0, 1.8)).unwrap();
            let h = (a - b).norm();
            assert!((30.0..150.0).contains(&h), "{}: {h} px", cam.name());
        }
    }

    #[test]
    fn panoptic_floor_is_at_zero() {
        let rig = preset("panoptic").unwrap();
        assert_eq!(rig.len(), 30);
        // The dome's lowest cameras hang about 1.05 m above the floor (y = 0 in
        // Panoptic's own frame), and the cameras aim about 1.24 m above it.
        let zmin = rig
            .cameras()
            .iter()
            .map(|c| c.center().z)
            .fold(f64::INFINITY, f64::min);
        assert!((0.9..1.3).contains(&zmin), "lowest camera at {zmin} m");
        let look = rig.look_at_point();
        assert!(look.x.abs() < 1e-6 && look.y.abs() < 1e-6, "{look}");
        assert!((1.0..1.5).contains(&look.z), "{look}");
    }

    #[test]
    fn unknown_rig() {
        let e = preset("ring9").unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid `rig`: `ring9` is not a preset; expected one of ring8, h36m4, arc6, panoptic"
        );
    }
}
