//! How far the views back an estimated skeleton, from the data alone: a figure per
//! person and per joint, in [0, 1], that an integrator can threshold without any truth.
//!
//! **The measure: silhouette support of the limbs.** Every bone is sampled at
//! [`SAMPLES`] points along it; each point is projected into every camera present that
//! sees it, and the soft matte read there (bilinear). A bone's support is the mean of
//! those values: 1 when the limb lies inside every silhouette, lower as it leaves them
//! (a limb placed where there is no body, a person half outside the views, a skeleton
//! turned inside the hull's blob still scores well, so left and right swaps are not
//! caught). A joint's figure is the mean of its bones' (the bone to its parent and to
//! each child); the person's the mean over the 25 bones. Cameras absent this frame, and
//! points behind a camera or outside its image, do not count; a bone no camera sees
//! scores 0.
//!
//! Measured by `pvhpose eval` (its `quality_*` columns): the rank correlation of the
//! per-frame figure with the per-frame error, and the share of the frames above 100 mm
//! that fall in the lowest-scored 10 %.

use nalgebra::Point3;

use crate::camera::Camera;
use crate::matte::MatteView;
use crate::skeleton::{Pose, NUM_JOINTS, PARENTS};

/// Points sampled along each bone (its ends excluded).
pub const SAMPLES: usize = 5;

/// The person's figure and each joint's (see the module docs) for `pose` (world
/// metres) seen by `cameras` through `mattes` (one per camera, absent allowed).
pub fn silhouette_support(
    cameras: &[Camera],
    mattes: &[MatteView<'_>],
    pose: &Pose,
) -> (f32, [f32; NUM_JOINTS]) {
    let mut bone = [0.0f32; NUM_JOINTS];
    for (c, b) in bone.iter_mut().enumerate().skip(1) {
        let Some(p) = PARENTS[c] else {
            continue;
        };
        let (a, z) = (pose[p], pose[c]);
        let (mut sum, mut n) = (0.0f64, 0usize);
        for s in 1..=SAMPLES {
            let t = s as f32 / (SAMPLES + 1) as f32;
            let q = Point3::new(
                (a[0] + (z[0] - a[0]) * t) as f64,
                (a[1] + (z[1] - a[1]) * t) as f64,
                (a[2] + (z[2] - a[2]) * t) as f64,
            );
            for (cam, m) in cameras.iter().zip(mattes) {
                if m.is_absent() {
                    continue;
                }
                let Some(px) = cam.project(&q).filter(|px| cam.contains_pixel(*px)) else {
                    continue;
                };
                if let Some(v) = m.sample(px.x as f32, px.y as f32) {
                    if v.is_finite() {
                        sum += v.clamp(0.0, 1.0) as f64;
                        n += 1;
                    }
                }
            }
        }
        *b = if n == 0 { 0.0 } else { (sum / n as f64) as f32 };
    }
    let mut joint = [0.0f32; NUM_JOINTS];
    for (j, out) in joint.iter_mut().enumerate() {
        let (mut sum, mut n) = (0.0f32, 0usize);
        if PARENTS[j].is_some() {
            sum += bone[j];
            n += 1;
        }
        for (c, b) in bone.iter().enumerate() {
            if PARENTS[c] == Some(j) {
                sum += b;
                n += 1;
            }
        }
        *out = if n == 0 { 0.0 } else { sum / n as f32 };
    }
    let person = bone[1..].iter().sum::<f32>() / (NUM_JOINTS - 1) as f32;
    (person, joint)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{Distortion, Intrinsics};
    use nalgebra::Vector3;

    /// A camera 4 m along -y looking at the origin, 100x100 pixels.
    fn camera() -> Camera {
        Camera::look_at(
            "c0",
            100,
            100,
            Intrinsics::new(50.0, 50.0, 49.5, 49.5),
            Distortion::default(),
            Point3::new(0.0, -4.0, 0.0),
            Point3::origin(),
            Vector3::z(),
        )
        .unwrap()
    }

    #[test]
    fn limbs_inside_the_silhouette_score_one_outside_zero() {
        let cam = camera();
        // The left half of the image is foreground.
        let mut m = vec![0.0f32; 100 * 100];
        for y in 0..100 {
            for x in 0..50 {
                m[y * 100 + x] = 1.0;
            }
        }
        let view = MatteView::f32(&m, 100, 100, 100).unwrap();
        // Every joint on the image's left (world -x seen from -y is image left).
        let left: Pose = std::array::from_fn(|j| [-0.8, 0.0, -0.6 + 0.05 * j as f32]);
        let (p, joints) = silhouette_support(std::slice::from_ref(&cam), &[view], &left);
        assert!((p - 1.0).abs() < 1e-6, "{p}");
        assert!(joints.iter().all(|q| (q - 1.0).abs() < 1e-6));
        let right: Pose = std::array::from_fn(|j| [0.8, 0.0, -0.6 + 0.05 * j as f32]);
        let (p, _) = silhouette_support(std::slice::from_ref(&cam), &[view], &right);
        assert!(p.abs() < 1e-6, "{p}");
        // An absent camera sees nothing: every bone scores 0.
        let (p, _) = silhouette_support(std::slice::from_ref(&cam), &[MatteView::absent()], &left);
        assert_eq!(p, 0.0);
        // One limb (the left forearm, elbow to wrist) moved out: its joints drop, the rest stay.
        let mut bent = left;
        bent[crate::skeleton::Joint::LWrist as usize] = [0.8, 0.0, 0.0];
        let (p, joints) = silhouette_support(std::slice::from_ref(&cam), &[view], &bent);
        assert!(p < 1.0 && p > 0.8, "{p}");
        let w = crate::skeleton::Joint::LWrist as usize;
        assert!(joints[w] < 0.7, "{}", joints[w]);
        assert!((joints[crate::skeleton::Joint::RKnee as usize] - 1.0).abs() < 1e-6);
    }
}
