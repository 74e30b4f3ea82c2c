//! Helpers shared by the integration tests: analytic scenes and fixture paths.

use std::path::PathBuf;

use nalgebra::{Point3, Vector3};
use pvhpose::{Camera, Distortion, Intrinsics, Matte, Rig, UpAxis};

/// `tests/data/<rel>`.
pub fn data(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("data")
        .join(rel)
}

/// `n` cameras on a ring of `radius` metres at `height` metres, looking at
/// (0, 0, 1), z up, HD-like intrinsics scaled to `width x height_px`, with mild
/// distortion when `distorted`.
pub fn ring(
    n: usize,
    radius: f64,
    height: f64,
    width: u32,
    height_px: u32,
    distorted: bool,
) -> Rig {
    let f = 0.75 * width as f64;
    let cams = (0..n)
        .map(|i| {
            let a = i as f64 / n as f64 * std::f64::consts::TAU;
            let eye = Point3::new(radius * a.cos(), radius * a.sin(), height);
            let d = if distorted {
                Distortion::from_opencv([-0.2, 0.08, 0.0005, -0.0004, -0.01])
            } else {
                Distortion::default()
            };
            Camera::look_at(
                format!("cam{i}"),
                width,
                height_px,
                Intrinsics::new(
                    f,
                    f * 1.001,
                    width as f64 * 0.5 - 3.2,
                    height_px as f64 * 0.5 + 2.1,
                ),
                d,
                eye,
                Point3::new(0.0, 0.0, 1.0),
                Vector3::z(),
            )
            .expect("valid ring camera")
        })
        .collect();
    Rig::new(cams, UpAxis::Infer).expect("valid ring")
}

/// Half-angle of the cone from `eye` tangent to a sphere, radians.
pub fn cone_half_angle(eye: &Point3<f64>, center: &Point3<f64>, r: f64) -> f64 {
    (r / (center - eye).norm()).asin()
}

/// Angle between the rays from `eye` to `a` and to `b`.
pub fn angle_between(eye: &Point3<f64>, a: &Point3<f64>, b: &Point3<f64>) -> f64 {
    let u = (a - eye).normalize();
    let v = (b - eye).normalize();
    u.dot(&v).clamp(-1.0, 1.0).acos()
}

/// An anti-aliased matte of a sphere: for each pixel centre the ray (distortion
/// removed) is compared with the sphere's tangent cone; the value ramps from 0 to 1
/// over one pixel's angular width across the silhouette edge.
pub fn sphere_matte(cam: &Camera, center: &Point3<f64>, r: f64) -> Matte {
    let mut m = Matte::zeros(cam.width(), cam.height());
    let eye = cam.center();
    let half = cone_half_angle(&eye, center, r);
    let pixel_angle = 1.0 / cam.intrinsics().fx;
    for y in 0..cam.height() {
        for x in 0..cam.width() {
            let Some(ray) = cam.pixel_to_ray(nalgebra::Point2::new(x as f64, y as f64)) else {
                continue;
            };
            let to_c = (center - eye).normalize();
            let ang = ray.direction.dot(&to_c).clamp(-1.0, 1.0).acos();
            let v = (0.5 + (half - ang) / pixel_angle).clamp(0.0, 1.0);
            m.data_mut()[(y * cam.width() + x) as usize] = v as f32;
        }
    }
    m
}

/// A held-out run: `frames` consecutive frames at 30 fps of one test-unseen sequence
/// (the clips in `tests/data/mocap`), filmed by the data engine on `ring8` with realistic
/// faults, seed `seed`, 32^3 truth; the mattes kept when `mattes`.
pub fn held_out_run(
    seed: u64,
    frames: usize,
    mattes: bool,
) -> (
    pvhpose_synth::sample::Generator,
    Vec<pvhpose_synth::sample::Sample>,
) {
    let rig = pvhpose_synth::rigs::preset("ring8").unwrap();
    pvhpose_synth::dataset::held_out_run(&rig, &data("mocap"), seed, frames, mattes).unwrap()
}
