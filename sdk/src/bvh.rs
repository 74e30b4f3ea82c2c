//! A track's skeletons as a BVH file (Biovision hierarchy: Blender, Maya, MotionBuilder
//! import it): the 26-joint hierarchy of [`crate::skeleton`], in metres, y up (BVH's own
//! convention, and Blender's importer's default), every joint with rotations
//! (`Zrotation Xrotation Yrotation`, degrees, `R = Rz Rx Ry`); the root and the six
//! children of the pelvis and the chest with positions too (see [`translated`]).
//!
//! **Offsets** are the track's own: per bone the median over frames of its vector in
//! its parent's frame, so the rest pose has the track's median bone lengths.
//!
//! **Rotations** are solved from the joint positions alone. Each joint's frame is built
//! per frame: for the pelvis and the chest (three children each) from the bone to the
//! main child (spine, neck) and the line between the side children (hips, clavicles);
//! for a joint with one child, as its parent's frame turned by the smallest rotation that
//! points the bone the way it points now (so a limb's twist follows its parent, the one
//! thing positions cannot tell); the pelvis's and chest's frames are then refitted to
//! all three children at once (Kabsch). Forward kinematics then puts the pelvis's and
//! chest's children exactly where they were and every other bone exactly along its
//! measured direction, at the median length: a joint is off by how much the bones above
//! it, up to the pelvis or chest, differ from their medians in that frame.

use std::path::Path;

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

use crate::error::{Error, Result};
use crate::rig::{grid_rotation_for, Axis};
use crate::skeleton::{Joint, Pose, JOINTS, NUM_JOINTS, PARENTS};

/// The joints with several children, and (main child, left side child, right side
/// child) for their frames.
const BRANCHES: [(Joint, Joint, Joint, Joint); 2] = [
    (Joint::Pelvis, Joint::Spine, Joint::LHip, Joint::RHip),
    (
        Joint::Chest,
        Joint::Neck,
        Joint::LClavicle,
        Joint::RClavicle,
    ),
];

fn children(j: usize) -> impl Iterator<Item = usize> {
    (0..NUM_JOINTS).filter(move |&c| PARENTS[c] == Some(j))
}

fn v(p: [f32; 3]) -> Vector3<f64> {
    Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64)
}

/// The frame (columns: axes) with `a` as its first axis and `b` in the plane of the
/// first two; None when they are (nearly) parallel or zero.
fn frame_from(a: &Vector3<f64>, b: &Vector3<f64>) -> Option<Rotation3<f64>> {
    let e1 = a.try_normalize(1e-9)?;
    let e2 = (b - e1 * e1.dot(b)).try_normalize(1e-9)?;
    let e3 = e1.cross(&e2);
    Some(Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[
        e1, e2, e3,
    ])))
}

/// Per frame and joint: the joint's frame, and its position, in BVH space.
type Solved = (
    Vec<[Rotation3<f64>; NUM_JOINTS]>,
    Vec<[Vector3<f64>; NUM_JOINTS]>,
);

/// The joints' frames (see the module docs) and positions in BVH space.
fn solve(poses: &[Pose], to_bvh: &Rotation3<f64>) -> Solved {
    let pts: Vec<[Vector3<f64>; NUM_JOINTS]> = poses
        .iter()
        .map(|p| std::array::from_fn(|j| to_bvh * v(p[j])))
        .collect();
    // Rest directions of single children in their parent's frame: medians, filled in
    // as the parents' frames become known (parents precede children).
    let mut frames = vec![[Rotation3::identity(); NUM_JOINTS]; poses.len()];
    let mut last = [Rotation3::identity(); NUM_JOINTS];
    for j in 0..NUM_JOINTS {
        let kids: Vec<usize> = children(j).collect();
        if let Some(&(_, main, l, r)) = BRANCHES.iter().find(|b| b.0 as usize == j) {
            for (t, p) in pts.iter().enumerate() {
                let f = frame_from(&(p[main as usize] - p[j]), &(p[l as usize] - p[r as usize]))
                    .unwrap_or(last[j]);
                last[j] = f;
                frames[t][j] = f;
            }
            // Then the rotation that best fits all three children to their median
            // offsets (Kabsch), a few rounds: the triangle's change of shape is spread
            // over its three corners instead of landing on the side children.
            let kids = [main as usize, l as usize, r as usize];
            for _ in 0..4 {
                let rest: Vec<Vector3<f64>> = kids
                    .iter()
                    .map(|&c| {
                        median_vector(
                            &pts.iter()
                                .zip(&frames)
                                .map(|(p, f)| f[j].inverse() * (p[c] - p[j]))
                                .collect::<Vec<_>>(),
                        )
                    })
                    .collect();
                for (p, f) in pts.iter().zip(frames.iter_mut()) {
                    let now: Vec<Vector3<f64>> = kids.iter().map(|&c| p[c] - p[j]).collect();
                    if let Some(r) = kabsch(&rest, &now) {
                        f[j] = r;
                    }
                }
            }
            continue;
        }
        let parent_frame = |frames: &[[Rotation3<f64>; NUM_JOINTS]], t: usize| match PARENTS[j] {
            Some(q) => frames[t][q],
            None => Rotation3::identity(),
        };
        match kids.as_slice() {
            [c] => {
                // The rest direction: the median of the bone's direction in the parent's
                // frame.
                let dirs: Vec<Vector3<f64>> = pts
                    .iter()
                    .enumerate()
                    .filter_map(|(t, p)| {
                        (parent_frame(&frames, t).inverse() * (p[*c] - p[j])).try_normalize(1e-9)
                    })
                    .collect();
                let rest = median_vector(&dirs)
                    .try_normalize(1e-9)
                    .unwrap_or_else(Vector3::x);
                for (t, p) in pts.iter().enumerate() {
                    let pf = parent_frame(&frames, t);
                    let now = p[*c] - p[j];
                    let swing =
                        Rotation3::rotation_between(&(pf * rest), &now).unwrap_or_else(|| {
                            // Opposite: a half turn about any axis across the bone.
                            let across = (pf * rest).cross(&Vector3::x());
                            let axis = if across.norm() > 1e-6 {
                                across
                            } else {
                                (pf * rest).cross(&Vector3::y())
                            };
                            Rotation3::from_axis_angle(
                                &Unit::new_normalize(axis),
                                std::f64::consts::PI,
                            )
                        });
                    frames[t][j] = if now.norm() > 1e-9 { swing * pf } else { pf };
                }
            }
            _ => {
                for f in frames.iter_mut() {
                    f[j] = match PARENTS[j] {
                        Some(q) => f[q],
                        None => Rotation3::identity(),
                    };
                }
            }
        }
    }
    (frames, pts)
}

/// The rotation `R` minimising `sum |R a_i - b_i|^2` (Kabsch); None when degenerate.
fn kabsch(a: &[Vector3<f64>], b: &[Vector3<f64>]) -> Option<Rotation3<f64>> {
    let h: Matrix3<f64> = a.iter().zip(b).map(|(x, y)| y * x.transpose()).sum();
    let svd = h.svd(true, true);
    let (u, vt) = (svd.u?, svd.v_t?);
    let d = (u * vt).determinant().signum();
    let r = u * Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, d)) * vt;
    r.iter()
        .all(|x| x.is_finite())
        .then(|| Rotation3::from_matrix_unchecked(r))
}

/// Componentwise median.
fn median_vector(vs: &[Vector3<f64>]) -> Vector3<f64> {
    let mut out = Vector3::zeros();
    for a in 0..3 {
        let mut c: Vec<f64> = vs.iter().map(|v| v[a]).collect();
        if c.is_empty() {
            continue;
        }
        c.sort_by(f64::total_cmp);
        out[a] = c[c.len() / 2];
    }
    out
}

/// `R = Rz(z) Rx(x) Ry(y)`: the angles (z, x, y) in degrees.
fn euler_zxy(r: &Rotation3<f64>) -> [f64; 3] {
    let m = r.matrix();
    let sx = m[(2, 1)].clamp(-1.0, 1.0);
    let x = sx.asin();
    let (z, y) = if sx.abs() < 1.0 - 1e-9 {
        ((-m[(0, 1)]).atan2(m[(1, 1)]), (-m[(2, 0)]).atan2(m[(2, 2)]))
    } else {
        (m[(1, 0)].atan2(m[(0, 0)]), 0.0)
    };
    [z.to_degrees(), x.to_degrees(), y.to_degrees()]
}

/// The BVH text of `poses` (world metres, consecutive frames at `fps`) of a rig whose
/// up axis is `up`.
pub fn to_string(poses: &[Pose], fps: f64, up: Axis) -> Result<String> {
    if poses.is_empty() {
        return Err(Error::arg("poses", "no frames; expected at least one pose"));
    }
    if !(fps.is_finite() && fps > 0.0) {
        return Err(Error::arg(
            "fps",
            format!("{fps}; expected frames per second > 0"),
        ));
    }
    if let Some((t, j)) = poses.iter().enumerate().find_map(|(t, p)| {
        p.iter()
            .position(|q| !q.iter().all(|c| c.is_finite()))
            .map(|j| (t, j))
    }) {
        return Err(Error::arg(
            "poses",
            format!(
                "frame {t}, joint {}: not finite; expected world metres",
                JOINTS[j]
            ),
        ));
    }
    // World -> the rig's z-up frame -> BVH's y-up frame (the reader's inverse).
    let to_bvh = grid_rotation_for(Axis::PosY) * grid_rotation_for(up).inverse();
    let (frames, pts) = solve(poses, &to_bvh);
    // Offsets: per bone, its vector in the parent's frame at its median length. A bone
    // below a single-child joint points the same way in that frame in every frame (the
    // frame was turned to make it so); the others' vectors are medians, componentwise.
    let offsets: Vec<Vector3<f64>> = (0..NUM_JOINTS)
        .map(|j| {
            let Some(q) = PARENTS[j] else {
                return Vector3::zeros();
            };
            let local: Vec<Vector3<f64>> = pts
                .iter()
                .zip(&frames)
                .map(|(p, f)| f[q].inverse() * (p[j] - p[q]))
                .collect();
            if translated(j).is_some() {
                return median_vector(&local);
            }
            let mut lengths: Vec<f64> = local.iter().map(|l| l.norm()).collect();
            lengths.sort_by(f64::total_cmp);
            let dir: Vector3<f64> = local.iter().filter_map(|l| l.try_normalize(1e-9)).sum();
            dir.try_normalize(1e-9).unwrap_or_else(Vector3::zeros) * lengths[lengths.len() / 2]
        })
        .collect();
    let mut s = String::from("HIERARCHY\n");
    write_joint(&mut s, 0, 0, &offsets);
    s.push_str(&format!(
        "MOTION\nFrames: {}\nFrame Time: {:.8}\n",
        poses.len(),
        1.0 / fps
    ));
    for (p, f) in pts.iter().zip(&frames) {
        let mut line = String::new();
        for j in 0..NUM_JOINTS {
            let local = match PARENTS[j] {
                Some(q) => f[q].inverse() * f[j],
                None => f[j],
            };
            if let Some(t) = translated(j) {
                let o = match t {
                    Some(q) => f[q].inverse() * (p[j] - p[q]),
                    None => p[j],
                };
                line.push_str(&format!(" {:.6} {:.6} {:.6}", o.x, o.y, o.z));
            }
            let [z, x, y] = euler_zxy(&local);
            line.push_str(&format!(" {z:.6} {x:.6} {y:.6}"));
        }
        let line = line.trim_start().to_string();
        s.push_str(&line);
        s.push('\n');
    }
    Ok(s)
}

/// Whether joint `j` has position channels, and its parent: the root, and the children
/// of the pelvis and the chest, whose distance to them changes with the spine's bend
/// (the canonical skeleton's spine, neck and clavicles stand for several vertebrae and
/// a shoulder girdle: 4 to 10 mm over a held-out walk). Their `OFFSET` stays the median.
fn translated(j: usize) -> Option<Option<usize>> {
    match PARENTS[j] {
        None => Some(None),
        Some(q) if BRANCHES.iter().any(|b| b.0 as usize == q) => Some(Some(q)),
        Some(_) => None,
    }
}

fn write_joint(s: &mut String, j: usize, depth: usize, offsets: &[Vector3<f64>]) {
    let pad = "  ".repeat(depth);
    let o = offsets[j];
    if depth == 0 {
        s.push_str(&format!("ROOT {}\n{{\n", JOINTS[j]));
    } else {
        s.push_str(&format!("{pad}JOINT {}\n{pad}{{\n", JOINTS[j]));
    }
    s.push_str(&format!("{pad}  OFFSET {:.6} {:.6} {:.6}\n", o.x, o.y, o.z));
    if translated(j).is_some() {
        s.push_str(&format!(
            "{pad}  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        ));
    } else {
        s.push_str(&format!(
            "{pad}  CHANNELS 3 Zrotation Xrotation Yrotation\n"
        ));
    }
    let kids: Vec<usize> = children(j).collect();
    if kids.is_empty() {
        // A leaf's end site: a short stub along its bone, for importers that draw it.
        let stub = o.try_normalize(1e-9).unwrap_or_else(Vector3::y) * 0.02;
        s.push_str(&format!(
            "{pad}  End Site\n{pad}  {{\n{pad}    OFFSET {:.6} {:.6} {:.6}\n{pad}  }}\n",
            stub.x, stub.y, stub.z
        ));
    }
    for c in kids {
        write_joint(s, c, depth + 1, offsets);
    }
    s.push_str(&format!("{pad}}}\n"));
}

/// Write [`to_string`] to `path`, whole or not at all ([`crate::files::write`]).
pub fn write(path: &Path, poses: &[Pose], fps: f64, up: Axis) -> Result<()> {
    crate::files::write(path, to_string(poses, fps, up)?.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_zxy_round_trips() {
        for (z, x, y) in [
            (10.0f64, 20.0f64, 30.0f64),
            (-170.0, 45.0, 80.0),
            (5.0, -60.0, -120.0),
        ] {
            let r = Rotation3::from_axis_angle(&Vector3::z_axis(), z.to_radians())
                * Rotation3::from_axis_angle(&Vector3::x_axis(), x.to_radians())
                * Rotation3::from_axis_angle(&Vector3::y_axis(), y.to_radians());
            let [a, b, c] = euler_zxy(&r);
            assert!((a - z).abs() < 1e-9 && (b - x).abs() < 1e-9 && (c - y).abs() < 1e-9);
        }
    }

    #[test]
    fn bad_input_is_refused() {
        assert!(to_string(&[], 30.0, Axis::PosZ).is_err());
        let p = [[0.0f32; 3]; NUM_JOINTS];
        assert!(to_string(&[p], 0.0, Axis::PosZ).is_err());
        let mut q = p;
        q[3][1] = f32::NAN;
        let e = to_string(&[q], 30.0, Axis::PosZ).unwrap_err();
        assert!(e.to_string().contains("frame 0, joint neck"), "{e}");
    }
}
