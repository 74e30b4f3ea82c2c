//! Pose augmentation: poses the clips do not hold, made from the ones they do, and the
//! checks that keep them human.
//!
//! Three changes, drawn per sample ([`augment`]):
//! - **mix**: the upper body (spine up, arms, head) of another clip's frame on this
//!   frame's pelvis and legs, turned about the vertical so that the two hip lines agree;
//! - **bend**: the subtree below a shoulder, elbow, hip, knee or the chest turned by up
//!   to 35 degrees about a random axis through the joint (joint-angle changes);
//! - **tilt**: the whole body pitched or rolled about the pelvis, by up to 90 degrees
//!   (bending, crouching, kneeling, lying), then put back on the floor.
//!
//! A changed pose is kept only if [`check`] finds it plausible: nothing through the
//! floor (every joint at least its flesh radius above it), no limb through another or
//! through the trunk, knees and elbows within their range (no more than 165 degrees of
//! flexion, no knee bent forwards). Otherwise another draw is tried, and after
//! [`TRIES`] the frame is used as it is.

use nalgebra::{Rotation3, Unit, Vector3};
use pvhpose::skeleton::{Joint, Pose, NUM_JOINTS, PARENTS};
use rand::RngExt;

/// Draws per sample before the source pose is used unchanged.
pub const TRIES: usize = 8;

/// Flesh around each joint, metres (an adult's; the floor test keeps this much between
/// the joint and z = 0).
pub fn flesh(j: usize) -> f32 {
    use Joint::*;
    match j {
        j if j == Pelvis as usize || j == Spine as usize || j == Chest as usize => 0.09,
        j if j == Head as usize || j == HeadTop as usize => 0.02,
        j if j == Neck as usize => 0.05,
        j if j == LToe as usize || j == RToe as usize => 0.02,
        j if j == LAnkle as usize || j == RAnkle as usize => 0.04,
        j if j == LHandTip as usize || j == RHandTip as usize => 0.01,
        _ => 0.03,
    }
}

/// Why a pose is not plausible.
#[derive(Clone, Debug, PartialEq)]
pub enum Implausible {
    /// A joint's flesh goes through the floor.
    ThroughFloor {
        /// The joint.
        joint: &'static str,
        /// How far below the floor, metres.
        depth: f32,
    },
    /// Two limb segments pass through each other.
    Crossing {
        /// One segment (`parent-child`).
        a: String,
        /// The other.
        b: String,
        /// Closest approach of their axes, metres.
        distance: f32,
    },
    /// A knee or elbow outside its range.
    JointRange {
        /// The joint.
        joint: &'static str,
        /// What was wrong.
        problem: String,
    },
    /// A joint is not a finite number.
    NotFinite,
}

fn v(p: &Pose, j: usize) -> Vector3<f32> {
    Vector3::from(p[j])
}

/// Closest distance between segments `p0-p1` and `q0-q1`.
fn segment_distance(p0: Vector3<f32>, p1: Vector3<f32>, q0: Vector3<f32>, q1: Vector3<f32>) -> f32 {
    let (d1, d2, r) = (p1 - p0, q1 - q0, p0 - q0);
    let (a, e, f) = (d1.dot(&d1), d2.dot(&d2), d2.dot(&r));
    let (s, t) = if a <= 1e-12 && e <= 1e-12 {
        (0.0, 0.0)
    } else if a <= 1e-12 {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = d1.dot(&r);
        if e <= 1e-12 {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = d1.dot(&d2);
            let den = a * e - b * b;
            let mut s = if den > 1e-12 {
                ((b * f - c * e) / den).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t = (b * s + f) / e;
            if t < 0.0 {
                t = 0.0;
                s = (-c / a).clamp(0.0, 1.0);
            } else if t > 1.0 {
                t = 1.0;
                s = ((b - c) / a).clamp(0.0, 1.0);
            }
            (s, t)
        }
    };
    ((p0 + d1 * s) - (q0 + d2 * t)).norm()
}

/// Checks a pose (world metres, z up, floor at z = 0). See the module docs.
pub fn check(p: &Pose) -> Result<(), Implausible> {
    use Joint::*;
    if !p.iter().flatten().all(|x| x.is_finite()) {
        return Err(Implausible::NotFinite);
    }
    for (j, q) in p.iter().enumerate() {
        let depth = flesh(j) - q[2];
        if depth > 0.02 {
            return Err(Implausible::ThroughFloor {
                joint: pvhpose::skeleton::JOINTS[j],
                depth,
            });
        }
    }
    // Limb segments, with the radius of the flesh around their axis.
    let limbs = [
        (LShoulder, LElbow, 0.045),
        (LElbow, LWrist, 0.035),
        (RShoulder, RElbow, 0.045),
        (RElbow, RWrist, 0.035),
        (LHip, LKnee, 0.065),
        (LKnee, LAnkle, 0.045),
        (RHip, RKnee, 0.065),
        (RKnee, RAnkle, 0.045),
    ];
    let name = |a: Joint, b: Joint| {
        format!(
            "{}-{}",
            pvhpose::skeleton::JOINTS[a as usize],
            pvhpose::skeleton::JOINTS[b as usize]
        )
    };
    for (i, &(a0, a1, ra)) in limbs.iter().enumerate() {
        for &(b0, b1, rb) in &limbs[i + 1..] {
            if a1 == b0 || a0 == b1 || a0 == b0 {
                continue; // adjacent: they meet at a joint
            }
            let d = segment_distance(
                v(p, a0 as usize),
                v(p, a1 as usize),
                v(p, b0 as usize),
                v(p, b1 as usize),
            );
            // Flesh may press together (and motion capture puts knees and hands a
            // little into each other); axes closer than a third of their radii have
            // passed through each other.
            if d < 0.35 * (ra + rb) {
                return Err(Implausible::Crossing {
                    a: name(a0, a1),
                    b: name(b0, b1),
                    distance: d,
                });
            }
        }
        // Through the trunk (pelvis to neck, 0.1 m of flesh), except the upper arm and
        // the thigh, which are attached to it.
        if !matches!(a0, LShoulder | RShoulder | LHip | RHip) {
            let d = segment_distance(
                v(p, a0 as usize),
                v(p, a1 as usize),
                v(p, Pelvis as usize),
                v(p, Neck as usize),
            );
            if d < 0.35 * (ra + 0.1) {
                return Err(Implausible::Crossing {
                    a: name(a0, a1),
                    b: name(Pelvis, Neck),
                    distance: d,
                });
            }
        }
    }
    // Knees and elbows: the angle between the two bones.
    let forward = {
        let across = v(p, LHip as usize) - v(p, RHip as usize);
        let up = v(p, Neck as usize) - v(p, Pelvis as usize);
        // The body faces -y in the rest pose with its left at +x and up +z: forward =
        // left x up.
        across.cross(&up)
    };
    for (a, b, c) in [
        (LHip, LKnee, LAnkle),
        (RHip, RKnee, RAnkle),
        (LShoulder, LElbow, LWrist),
        (RShoulder, RElbow, RWrist),
    ] {
        let u = v(p, b as usize) - v(p, a as usize);
        let w = v(p, c as usize) - v(p, b as usize);
        let (nu, nw) = (u.norm(), w.norm());
        if nu < 1e-6 || nw < 1e-6 {
            continue;
        }
        let flex = (u.dot(&w) / (nu * nw)).clamp(-1.0, 1.0).acos().to_degrees();
        if flex > 165.0 {
            return Err(Implausible::JointRange {
                joint: pvhpose::skeleton::JOINTS[b as usize],
                problem: format!("{flex:.0} degrees of flexion; at most 165"),
            });
        }
        // A knee bends backwards: the shin leaves the thigh's line towards the back.
        if matches!(b, LKnee | RKnee) && flex > 25.0 {
            let fwd = forward.norm();
            if fwd > 1e-6 {
                let bend = (w / nw - u / nu).dot(&(forward / fwd));
                if bend > 0.3 {
                    return Err(Implausible::JointRange {
                        joint: pvhpose::skeleton::JOINTS[b as usize],
                        problem: format!("bent forwards by {flex:.0} degrees"),
                    });
                }
            }
        }
    }
    Ok(())
}

/// The joints of the subtree rooted at `root` (itself included).
fn subtree(root: usize) -> Vec<usize> {
    let mut out = vec![root];
    for j in root + 1..NUM_JOINTS {
        let mut k = j;
        while let Some(p) = PARENTS[k] {
            if p == root {
                out.push(j);
                break;
            }
            k = p;
        }
    }
    out
}

fn rotate_about(p: &mut Pose, joints: &[usize], pivot: Vector3<f32>, r: &Rotation3<f32>) {
    for &j in joints {
        p[j] = (r * (v(p, j) - pivot) + pivot).into();
    }
}

/// The joints above the pelvis and hips: spine, chest, neck, head, arms.
fn upper() -> Vec<usize> {
    subtree(Joint::Spine as usize)
}

/// The upper body of `top` on the legs of `base`: `top`'s upper body is turned about the
/// vertical so that its hip line points as `base`'s does, and moved onto `base`'s pelvis.
pub fn mix(base: &Pose, top: &Pose) -> Pose {
    use Joint::*;
    let heading = |p: &Pose| {
        let d = v(p, LHip as usize) - v(p, RHip as usize);
        d.y.atan2(d.x)
    };
    let r = Rotation3::from_axis_angle(&Vector3::z_axis(), heading(base) - heading(top));
    let (pb, pt) = (v(base, Pelvis as usize), v(top, Pelvis as usize));
    let mut out = *base;
    for j in upper() {
        out[j] = (r * (v(top, j) - pt) + pb).into();
    }
    out
}

/// Put a pose on the floor: moved vertically so that the lowest joint's flesh touches
/// z = 0.
pub fn floor(p: &mut Pose) {
    let low = p
        .iter()
        .enumerate()
        .map(|(j, q)| q[2] - flesh(j))
        .fold(f32::INFINITY, f32::min);
    for q in p.iter_mut() {
        q[2] -= low;
    }
}

/// One augmented pose of `base` (a frame on the floor, feet down), with `other` (another
/// clip's frame) for the mix; `None` when no plausible pose came of [`TRIES`] draws.
pub fn augment<R: rand::Rng>(rng: &mut R, base: &Pose, other: &Pose) -> Option<Pose> {
    use Joint::*;
    let bend_at = [
        LShoulder, LElbow, RShoulder, RElbow, LHip, LKnee, RHip, RKnee, Chest,
    ];
    for _ in 0..TRIES {
        let mut p = if rng.random::<f32>() < 0.3 {
            mix(base, other)
        } else {
            *base
        };
        let bends = rng.random_range(0..=3);
        for _ in 0..bends {
            let j = bend_at[rng.random_range(0..bend_at.len())] as usize;
            let axis = Vector3::new(
                rng.random::<f32>() - 0.5,
                rng.random::<f32>() - 0.5,
                rng.random::<f32>() - 0.5,
            );
            let Some(axis) = Unit::try_new(axis, 1e-3) else {
                continue;
            };
            let angle = rng.random_range(-35f32..35.0).to_radians();
            let r = Rotation3::from_axis_angle(&axis, angle);
            let pivot = v(&p, j);
            let below: Vec<usize> = subtree(j).into_iter().skip(1).collect();
            rotate_about(&mut p, &below, pivot, &r);
        }
        if rng.random::<f32>() < 0.5 {
            // Pitch or roll about a horizontal axis through the pelvis; lying (70-90
            // degrees) a quarter of the time.
            let a = rng.random_range(0.0..std::f32::consts::TAU);
            let axis = Unit::new_normalize(Vector3::new(a.cos(), a.sin(), 0.0));
            let angle = if rng.random::<f32>() < 0.25 {
                rng.random_range(70f32..90.0)
            } else {
                rng.random_range(10f32..60.0)
            };
            let r = Rotation3::from_axis_angle(&axis, angle.to_radians());
            let all: Vec<usize> = (0..NUM_JOINTS).collect();
            let pivot = v(&p, Pelvis as usize);
            rotate_about(&mut p, &all, pivot, &r);
        }
        floor(&mut p);
        if check(&p).is_ok() {
            return Some(p);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_distance_matches_known_cases() {
        let z = Vector3::zeros();
        let x = Vector3::x();
        // Crossing at right angles 0.1 apart.
        let d = segment_distance(
            -x,
            x,
            Vector3::new(0.0, -1.0, 0.1),
            Vector3::new(0.0, 1.0, 0.1),
        );
        assert!((d - 0.1).abs() < 1e-6, "{d}");
        // Parallel, offset.
        let d = segment_distance(
            z,
            x,
            Vector3::new(0.0, 0.2, 0.0),
            Vector3::new(1.0, 0.2, 0.0),
        );
        assert!((d - 0.2).abs() < 1e-6, "{d}");
        // End to end along a line.
        let d = segment_distance(z, x, 2.0 * x, 3.0 * x);
        assert!((d - 1.0).abs() < 1e-6, "{d}");
    }

    #[test]
    fn subtrees() {
        use Joint::*;
        let s = subtree(LElbow as usize);
        assert_eq!(
            s,
            vec![
                LElbow as usize,
                LWrist as usize,
                LHand as usize,
                LHandTip as usize
            ]
        );
        assert_eq!(subtree(Pelvis as usize).len(), NUM_JOINTS);
    }
}
