//! Static props beside the subject: boxes, balls and chairs as simple closed meshes,
//! standing on the floor. They are filmed like the body (the same anti-aliased mesh
//! coverage, [`crate::mesh_raster`]), so they appear in every matte as a real object
//! does, but they are not part of the truth: the truth volume and joints are the body's.

use std::sync::Arc;

use nalgebra::{Point3, Rotation3, Vector3};
use rand::RngExt;

use crate::body::PosedBody;
use crate::makehuman::PosedMesh;
use crate::Result;

/// What a prop is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PropKind {
    /// A box, 0.25 to 0.6 m a side.
    Box,
    /// A ball, 0.11 to 0.2 m in radius, on the floor.
    Ball,
    /// A chair: a seat 0.45 m high on four legs, and a back.
    Chair,
}

/// A prop placed in the world.
#[derive(Clone, Debug)]
pub struct Prop {
    /// What it is.
    pub kind: PropKind,
    /// Its surface.
    pub mesh: PosedMesh,
}

/// Faces of an axis-aligned box from `lo` to `hi`, each split into `n x n` quads, as
/// outward triangles appended to `v` / `t`.
fn cuboid(
    lo: Vector3<f64>,
    hi: Vector3<f64>,
    n: usize,
    v: &mut Vec<Point3<f64>>,
    t: &mut Vec<[u32; 3]>,
) {
    // Each face: an origin corner and two edge vectors whose cross product points out.
    let d = hi - lo;
    let (x, y, z) = (
        Vector3::new(d.x, 0.0, 0.0),
        Vector3::new(0.0, d.y, 0.0),
        Vector3::new(0.0, 0.0, d.z),
    );
    let faces = [
        (lo, y, x),     // bottom (-z)
        (lo + z, x, y), // top (+z)
        (lo, x, z),     // -y
        (lo + y, z, x), // +y
        (lo, z, y),     // -x
        (lo + x, y, z), // +x
    ];
    for (o, a, b) in faces {
        let base = v.len() as u32;
        for i in 0..=n {
            for j in 0..=n {
                let (s, r) = (i as f64 / n as f64, j as f64 / n as f64);
                v.push(Point3::from(o + a * s + b * r));
            }
        }
        let at = |i: usize, j: usize| base + (i * (n + 1) + j) as u32;
        for i in 0..n {
            for j in 0..n {
                t.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
                t.push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
            }
        }
    }
}

/// A UV sphere, outward.
fn sphere(c: Vector3<f64>, r: f64, v: &mut Vec<Point3<f64>>, t: &mut Vec<[u32; 3]>) {
    let (rings, segs) = (12usize, 24usize);
    let base = v.len() as u32;
    for i in 0..=rings {
        let th = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segs {
            let ph = std::f64::consts::TAU * j as f64 / segs as f64;
            v.push(Point3::from(
                c + Vector3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()) * r,
            ));
        }
    }
    let at = |i: usize, j: usize| base + (i * segs + j % segs) as u32;
    for i in 0..rings {
        for j in 0..segs {
            // From the north pole (theta 0) down: (i, j) (i+1, j) (i+1, j+1) is outward.
            t.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
            t.push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
}

impl Prop {
    /// A prop of `kind` drawn from `rng`, standing on the floor at `at` (x, y), turned by
    /// `yaw` about the vertical.
    pub fn new<R: rand::Rng>(kind: PropKind, rng: &mut R, at: [f64; 2], yaw: f64) -> Result<Prop> {
        let (mut v, mut t) = (Vec::new(), Vec::new());
        match kind {
            PropKind::Box => {
                let s = Vector3::new(
                    rng.random_range(0.25..0.6),
                    rng.random_range(0.25..0.6),
                    rng.random_range(0.2..0.6),
                );
                cuboid(
                    Vector3::new(-s.x / 2.0, -s.y / 2.0, 0.0),
                    Vector3::new(s.x / 2.0, s.y / 2.0, s.z),
                    4,
                    &mut v,
                    &mut t,
                );
            }
            PropKind::Ball => {
                let r = rng.random_range(0.11..0.2);
                sphere(Vector3::new(0.0, 0.0, r), r, &mut v, &mut t);
            }
            PropKind::Chair => {
                let (w, h, leg) = (0.45, 0.45, 0.035);
                let seat = 0.04;
                cuboid(
                    Vector3::new(-w / 2.0, -w / 2.0, h - seat),
                    Vector3::new(w / 2.0, w / 2.0, h),
                    3,
                    &mut v,
                    &mut t,
                );
                for (sx, sy) in [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)] {
                    let c = Vector3::new(sx * (w / 2.0 - leg), sy * (w / 2.0 - leg), 0.0);
                    cuboid(
                        c - Vector3::new(leg / 2.0, leg / 2.0, 0.0),
                        c + Vector3::new(leg / 2.0, leg / 2.0, h - seat),
                        1,
                        &mut v,
                        &mut t,
                    );
                }
                cuboid(
                    Vector3::new(-w / 2.0, w / 2.0 - 0.03, h),
                    Vector3::new(w / 2.0, w / 2.0, h + 0.45),
                    3,
                    &mut v,
                    &mut t,
                );
            }
        }
        let r = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw);
        let o = Vector3::new(at[0], at[1], 0.0);
        let v = v
            .into_iter()
            .map(|p| Point3::from(r * p.coords + o))
            .collect();
        Ok(Prop {
            kind,
            mesh: PosedMesh::new(v, Arc::from(t))?,
        })
    }

    /// Its footprint's radius about its centre, metres (for keeping props apart from
    /// the subject and each other).
    pub fn reach(&self) -> f64 {
        let b = self.mesh.bounds();
        0.5 * ((b.max[0] - b.min[0]).powi(2) + (b.max[1] - b.min[1]).powi(2)).sqrt()
    }
}

/// Up to `max` props (uniformly 0..=max of them) around `center` (x, y, the subject's
/// place), each with its near edge 1 to 1.5 m away (clear of the body: every frame is
/// centred on the pelvis there, and a lying adult reaches about 1 m from it), none
/// overlapping another; the kind drawn uniformly.
pub fn scatter<R: rand::Rng>(rng: &mut R, max: u32, center: [f64; 2]) -> Result<Vec<Prop>> {
    let n = rng.random_range(0..=max);
    let mut out: Vec<(Prop, [f64; 2])> = Vec::new();
    for _ in 0..n {
        let kind = [PropKind::Box, PropKind::Ball, PropKind::Chair][rng.random_range(0..3)];
        for _ in 0..8 {
            let a = rng.random_range(0.0..std::f64::consts::TAU);
            let gap = rng.random_range(1.0..1.5);
            let yaw = rng.random_range(0.0..std::f64::consts::TAU);
            let p = Prop::new(kind, rng, [0.0, 0.0], yaw)?;
            let d = gap + p.reach();
            let at = [center[0] + d * a.cos(), center[1] + d * a.sin()];
            let p = Prop {
                kind,
                mesh: crate::makehuman::PosedMesh::new(
                    p.mesh
                        .vertices()
                        .iter()
                        .map(|v| Point3::new(v.x + at[0], v.y + at[1], v.z))
                        .collect(),
                    p.mesh.triangles().to_vec().into(),
                )?,
            };
            let apart = out.iter().all(|(q, c)| {
                ((c[0] - at[0]).powi(2) + (c[1] - at[1]).powi(2)).sqrt() > p.reach() + q.reach()
            });
            if apart {
                out.push((p, at));
                break;
            }
        }
    }
    Ok(out.into_iter().map(|(p, _)| p).collect())
}

/// Add the props' silhouettes to a matte (`out`, the camera's size): the maximum of what
/// is there and each prop's coverage. `scratch` is reused.
pub fn film(
    props: &[Prop],
    cam: &pvhpose::Camera,
    rays: &crate::silhouette::RayTable,
    out: &mut [f32],
    scratch: &mut Vec<f32>,
) {
    scratch.resize(out.len(), 0.0);
    for p in props {
        p.mesh.silhouette(cam, rays, scratch);
        for (o, s) in out.iter_mut().zip(scratch.iter()) {
            *o = o.max(*s);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::rng_for;

    /// A closed, outward mesh has volume > 0 by the divergence theorem (the signed sum
    /// of tetrahedra), equal to the solid's: the box's and the ball's are checked.
    #[test]
    fn meshes_are_closed_and_outward() {
        let mut r = rng_for(1, &[2]);
        let b = Prop::new(PropKind::Box, &mut r, [0.0, 0.0], 0.3).unwrap();
        let bb = b.mesh.bounds();
        let vol = (bb.max[2] - bb.min[2]) * {
            // The box is turned: its footprint's area is its sides' product.
            let mut r = rng_for(1, &[2]);
            let (x, y): (f64, f64) = (r.random_range(0.25..0.6), r.random_range(0.25..0.6));
            x * y
        };
        assert!(
            (b.mesh.volume() - vol).abs() < 1e-9 * vol.max(1.0),
            "{} {vol}",
            b.mesh.volume()
        );
        assert!(bb.min[2].abs() < 1e-12, "on the floor");
        let ball = Prop::new(PropKind::Ball, &mut r, [1.0, 2.0], 0.0).unwrap();
        let bb = ball.mesh.bounds();
        let rad = (bb.max[2] - bb.min[2]) / 2.0;
        let sphere = 4.0 / 3.0 * std::f64::consts::PI * rad.powi(3);
        // A UV sphere of 12 x 24 is a little smaller than the sphere.
        let v = ball.mesh.volume();
        assert!(v > 0.9 * sphere && v < sphere, "{v} {sphere}");
        let chair = Prop::new(PropKind::Chair, &mut r, [0.0, 0.0], 0.0).unwrap();
        assert!(chair.mesh.volume() > 0.0);
        assert!((chair.mesh.bounds().max[2] - 0.9).abs() < 1e-9);
    }
}
