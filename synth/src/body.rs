//! Bodies: what the virtual cameras film and what the truth volumes voxelise.
//!
//! A [`BodyModel`] is one synthetic subject's fixed shape; posed by a canonical
//! 26-joint [`Pose`] it gives a [`PosedBody`], which renders anti-aliased silhouettes
//! and its true occupancy on any voxel grid. Two models exist: the fast parametric
//! [`CapsuleBody`] here (capsules along the limbs, ellipsoids for chest, abdomen and head), and the MakeHuman mesh (`makehuman`).

use nalgebra::Point3;
use pvhpose::skeleton::{Joint, Pose};
use pvhpose::{Aabb, Camera, Grid};

use nalgebra::{Matrix3, Vector3};

use crate::silhouette::{self, Capsule, Ellipsoid, RayTable};

/// A body in one pose.
pub trait PosedBody {
    /// Anti-aliased silhouette coverage seen by `cam` into `out` (`width * height`,
    /// row-major, values in [0, 1]); `rays` is `cam`'s ray table.
    fn silhouette(&self, cam: &Camera, rays: &RayTable, out: &mut [f32]);
    /// True occupancy on `grid` into `out` (`res^3`, `[k][j][i]`): the fraction of each
    /// voxel inside the body, anti-aliased over about one voxel at the surface.
    fn occupancy(&self, grid: &Grid, out: &mut [f32]);
    /// World bounds of the body.
    fn bounds(&self) -> Aabb;
}

/// A subject's body shape, posed by joint positions.
pub trait BodyModel: Send + Sync {
    /// The posed body.
    type Posed: PosedBody;
    /// Pose the body. `pose` is in metres, z up, and already carries the subject's
    /// proportions.
    fn pose(&self, pose: &Pose) -> Self::Posed;
}

/// Capsule radii of the parametric body, metres, before the subject's girth factor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CapsuleBody {
    /// Multiplies every radius (0.8 slim to 1.3 heavy).
    pub girth: f64,
    /// Extra factor for the trunk (belly and hips).
    pub trunk: f64,
    /// Extra factor for the limbs (muscle).
    pub limbs: f64,
}

impl Default for CapsuleBody {
    fn default() -> Self {
        CapsuleBody {
            girth: 1.0,
            trunk: 1.0,
            limbs: 1.0,
        }
    }
}

/// (from, to, base radius, is trunk) for the parametric body.
const SEGMENTS: [(Joint, Joint, f64, bool); 24] = {
    use Joint::*;
    [
        (Pelvis, Spine, 0.1, true),
        (Spine, Chest, 0.1, true),
        (Chest, Neck, 0.09, true),
        (LHip, RHip, 0.085, true),
        (LHip, LShoulder, 0.065, true),
        (RHip, RShoulder, 0.065, true),
        (LClavicle, LShoulder, 0.055, true),
        (RClavicle, RShoulder, 0.055, true),
        (Neck, Head, 0.055, false),
        (LShoulder, LElbow, 0.05, false),
        (LElbow, LWrist, 0.04, false),
        (LWrist, LHand, 0.035, false),
        (LHand, LHandTip, 0.025, false),
        (RShoulder, RElbow, 0.05, false),
        (RElbow, RWrist, 0.04, false),
        (RWrist, RHand, 0.035, false),
        (RHand, RHandTip, 0.025, false),
        (LHip, LKnee, 0.075, false),
        (LKnee, LAnkle, 0.05, false),
        (LAnkle, LToe, 0.04, false),
        (RHip, RKnee, 0.075, false),
        (RKnee, RAnkle, 0.05, false),
        (RAnkle, RToe, 0.04, false),
        (Pelvis, Chest, 0.11, true),
    ]
};

/// A posed parametric body.
#[derive(Clone, Debug)]
pub struct PosedCapsules {
    /// The capsules (limbs, neck, trunk frame).
    pub capsules: Vec<Capsule>,
    /// The ellipsoids (chest, abdomen, head).
    pub ellipsoids: Vec<Ellipsoid>,
}

/// The voxel index box covering the grid-frame box `lo..hi`, clipped to the grid;
/// `None` when they do not overlap.
fn voxel_range(
    grid: &Grid,
    lo: &Point3<f64>,
    hi: &Point3<f64>,
) -> Option<([usize; 3], [usize; 3])> {
    let n = grid.res() as f64;
    let a = grid.local_to_index(lo);
    let b = grid.local_to_index(hi);
    let mut out = ([0usize; 3], [0usize; 3]);
    for ax in 0..3 {
        let (l, h) = (a[ax].floor(), b[ax].ceil());
        if h < 0.0 || l > n - 1.0 {
            return None;
        }
        out.0[ax] = l.max(0.0) as usize;
        out.1[ax] = h.min(n - 1.0) as usize;
    }
    Some(out)
}

/// An orthonormal frame whose third axis is `up` and first axis is as close as possible
/// to `side`; `None` when they are (nearly) parallel or degenerate.
fn frame(up: Vector3<f64>, side: Vector3<f64>) -> Option<Matrix3<f64>> {
    let z = up.try_normalize(1e-9)?;
    let x = (side - z * side.dot(&z)).try_normalize(1e-9)?;
    let y = z.cross(&x);
    Some(Matrix3::from_columns(&[x, y, z]))
}

impl BodyModel for CapsuleBody {
    type Posed = PosedCapsules;
    fn pose(&self, pose: &Pose) -> PosedCapsules {
        let p = |j: Joint| {
            let v = pose[j as usize];
            Point3::new(v[0] as f64, v[1] as f64, v[2] as f64)
        };
        let mut capsules: Vec<Capsule> = SEGMENTS
            .iter()
            .map(|&(a, b, r, trunk)| Capsule {
                a: p(a),
                b: p(b),
                radius: r * self.girth * if trunk { self.trunk } else { self.limbs },
            })
            .collect();
        // The toe joint is the ball of the foot: the foot goes on about 5 cm beyond it.
        for (ankle, toe) in [(Joint::LAnkle, Joint::LToe), (Joint::RAnkle, Joint::RToe)] {
            let d = p(toe) - p(ankle);
            let n = d.norm();
            if n > 1e-6 {
                capsules.push(Capsule {
                    a: p(toe),
                    b: p(toe) + d / n * 0.05,
                    radius: 0.03 * self.girth * self.limbs,
                });
            }
        }
        // Chest, abdomen and head as ellipsoids (side, front, up semi-axes).
        let g = self.girth;
        let mut ellipsoids = Vec::new();
        let shoulders = p(Joint::LShoulder) - p(Joint::RShoulder);
        let hips = p(Joint::LHip) - p(Joint::RHip);
        let mut add =
            |centre: Point3<f64>, up: Vector3<f64>, side: Vector3<f64>, radii: [f64; 3]| {
                if let Some(axes) = frame(up, side) {
                    ellipsoids.push(Ellipsoid {
                        center: centre,
                        axes,
                        radii,
                    });
                }
            };
        let chest_up = p(Joint::Neck) - p(Joint::Spine);
        add(
            Point3::from((p(Joint::Chest).coords * 2.0 + p(Joint::Neck).coords) / 3.0),
            chest_up,
            shoulders,
            [
                (0.4 * shoulders.norm()).max(0.12) * g * self.trunk,
                0.11 * g * self.trunk,
                0.55 * chest_up.norm(),
            ],
        );
        let belly_up = p(Joint::Spine) - p(Joint::Pelvis);
        add(
            Point3::from((p(Joint::Pelvis).coords + p(Joint::Spine).coords) / 2.0),
            belly_up,
            hips,
            [
                (0.75 * hips.norm()).max(0.12) * g * self.trunk,
                0.11 * g * self.trunk * self.trunk,
                0.5 * belly_up.norm() + 0.06,
            ],
        );
        let head_up = p(Joint::HeadTop) - p(Joint::Head);
        add(
            Point3::from((p(Joint::Head).coords + p(Joint::HeadTop).coords) / 2.0),
            head_up,
            shoulders,
            [0.075 * g, 0.095 * g, 0.5 * head_up.norm() + 0.015],
        );
        PosedCapsules {
            capsules,
            ellipsoids,
        }
    }
}

impl PosedBody for PosedCapsules {
    fn silhouette(&self, cam: &Camera, rays: &RayTable, out: &mut [f32]) {
        silhouette::render(cam, rays, &self.capsules, out);
        for e in &self.ellipsoids {
            silhouette::render_ellipsoid(cam, rays, e, out);
        }
    }

    fn occupancy(&self, grid: &Grid, out: &mut [f32]) {
        out.fill(0.0);
        let n = grid.res();
        if out.len() != grid.len() {
            return;
        }
        let v = grid.voxel_size();
        for cap in &self.capsules {
            // Voxel index range of the capsule's bounding box (in the grid frame).
            let a = grid.world_to_grid(&cap.a);
            let b = grid.world_to_grid(&cap.b);
            let lo_p = Point3::from(a.coords.inf(&b.coords).add_scalar(-cap.radius - v));
            let hi_p = Point3::from(a.coords.sup(&b.coords).add_scalar(cap.radius + v));
            let Some((lo, hi)) = voxel_range(grid, &lo_p, &hi_p) else {
                continue;
            };
            let local = Capsule {
                a,
                b,
                radius: cap.radius,
            };
            for k in lo[2]..=hi[2] {
                for j in lo[1]..=hi[1] {
                    for i in lo[0]..=hi[0] {
                        let c = grid.index_to_local(i as f64, j as f64, k as f64);
                        let d = local.axis_distance(&c) - cap.radius;
                        let occ = (0.5 - d / v).clamp(0.0, 1.0) as f32;
                        let o = &mut out[(k * n + j) * n + i];
                        if occ > *o {
                            *o = occ;
                        }
                    }
                }
            }
        }
        for e in &self.ellipsoids {
            let c = grid.world_to_grid(&e.center);
            let reach = e.reach() + v;
            let Some((lo, hi)) = voxel_range(
                grid,
                &Point3::from(c.coords.add_scalar(-reach)),
                &Point3::from(c.coords.add_scalar(reach)),
            ) else {
                continue;
            };
            let local = Ellipsoid {
                center: c,
                axes: grid.rotation().inverse().matrix() * e.axes,
                radii: e.radii,
            };
            for k in lo[2]..=hi[2] {
                for j in lo[1]..=hi[1] {
                    for i in lo[0]..=hi[0] {
                        let q = grid.index_to_local(i as f64, j as f64, k as f64);
                        let occ = (0.5 - local.signed_distance(&q) / v).clamp(0.0, 1.0) as f32;
                        let o = &mut out[(k * n + j) * n + i];
                        if occ > *o {
                            *o = occ;
                        }
                    }
                }
            }
        }
    }

    fn bounds(&self) -> Aabb {
        let mut min = [f64::INFINITY; 3];
        let mut max = [f64::NEG_INFINITY; 3];
        for c in &self.capsules {
            for p in [c.a, c.b] {
                for ax in 0..3 {
                    min[ax] = min[ax].min(p[ax] - c.radius);
                    max[ax] = max[ax].max(p[ax] + c.radius);
                }
            }
        }
        for e in &self.ellipsoids {
            for ax in 0..3 {
                min[ax] = min[ax].min(e.center[ax] - e.reach());
                max[ax] = max[ax].max(e.center[ax] + e.reach());
            }
        }
        Aabb { min, max }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pvhpose::rig::grid_rotation_for;
    use pvhpose::Axis;

    #[test]
    fn capsule_occupancy_has_the_capsule_volume() {
        let cap = Capsule {
            a: Point3::new(-0.2, 0.1, 0.9),
            b: Point3::new(0.3, -0.1, 1.3),
            radius: 0.15,
        };
        let body = PosedCapsules {
            capsules: vec![cap],
            ellipsoids: vec![],
        };
        let grid = Grid::new(
            Point3::new(0.0, 0.0, 1.0),
            1.2,
            64,
            grid_rotation_for(Axis::PosZ),
        )
        .unwrap();
        let mut occ = vec![0.0; grid.len()];
        body.occupancy(&grid, &mut occ);
        let v = grid.voxel_size().powi(3);
        let got: f64 = occ.iter().map(|o| *o as f64).sum::<f64>() * v;
        let len = (cap.b - cap.a).norm();
        let want = std::f64::consts::PI * 0.15f64.powi(2) * len
            + 4.0 / 3.0 * std::f64::consts::PI * 0.15f64.powi(3);
        assert!((got / want - 1.0).abs() < 0.02, "{got} vs {want}");
    }

    #[test]
    fn ellipsoid_occupancy_has_the_ellipsoid_volume() {
        let axes = nalgebra::Rotation3::from_euler_angles(0.4, 0.1, -0.6).into_inner();
        let e = Ellipsoid {
            center: Point3::new(0.1, 0.0, 1.0),
            axes,
            radii: [0.3, 0.2, 0.15],
        };
        let body = PosedCapsules {
            capsules: vec![],
            ellipsoids: vec![e],
        };
        let grid = Grid::new(
            Point3::new(0.0, 0.0, 1.0),
            1.2,
            64,
            grid_rotation_for(Axis::PosZ),
        )
        .unwrap();
        let mut occ = vec![0.0; grid.len()];
        body.occupancy(&grid, &mut occ);
        let got: f64 = occ.iter().map(|o| *o as f64).sum::<f64>() * grid.voxel_size().powi(3);
        let want = 4.0 / 3.0 * std::f64::consts::PI * 0.3 * 0.2 * 0.15;
        // The surface distance is approximate for an ellipsoid: a few per cent.
        assert!((got / want - 1.0).abs() < 0.05, "{got} vs {want}");
    }
}
