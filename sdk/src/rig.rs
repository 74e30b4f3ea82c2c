//! A rig: the named, calibrated cameras of one capture set-up, in metres, with the
//! world's "up" direction. Voxel grids are built in a frame whose z is the rig's up, so
//! one model serves every rig whatever its world convention.

use nalgebra::{Point3, Rotation3, Unit, Vector3};
use serde::{Deserialize, Serialize};

use crate::camera::Camera;
use crate::error::{Error, Result};

/// A world axis, used to declare which way is up.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Axis {
    /// +x
    #[serde(rename = "+x")]
    PosX,
    /// -x
    #[serde(rename = "-x")]
    NegX,
    /// +y
    #[serde(rename = "+y")]
    PosY,
    /// -y
    #[serde(rename = "-y")]
    NegY,
    /// +z
    #[serde(rename = "+z")]
    PosZ,
    /// -z
    #[serde(rename = "-z")]
    NegZ,
}

impl Axis {
    /// The axis as a unit vector.
    pub fn vector(self) -> Vector3<f64> {
        match self {
            Axis::PosX => Vector3::x(),
            Axis::NegX => -Vector3::x(),
            Axis::PosY => Vector3::y(),
            Axis::NegY => -Vector3::y(),
            Axis::PosZ => Vector3::z(),
            Axis::NegZ => -Vector3::z(),
        }
    }

    /// The axis nearest to a direction.
    pub fn nearest(v: &Vector3<f64>) -> Axis {
        let (i, _) = v.iamax_full();
        let s = v[i] >= 0.0;
        match (i, s) {
            (0, true) => Axis::PosX,
            (0, false) => Axis::NegX,
            (1, true) => Axis::PosY,
            (1, false) => Axis::NegY,
            (_, true) => Axis::PosZ,
            (_, false) => Axis::NegZ,
        }
    }

    /// Its name, `+x` ... `-z`.
    pub fn as_str(self) -> &'static str {
        match self {
            Axis::PosX => "+x",
            Axis::NegX => "-x",
            Axis::PosY => "+y",
            Axis::NegY => "-y",
            Axis::PosZ => "+z",
            Axis::NegZ => "-z",
        }
    }
}

impl std::str::FromStr for Axis {
    type Err = Error;
    fn from_str(s: &str) -> Result<Axis> {
        Ok(match s.trim() {
            "+x" | "x" => Axis::PosX,
            "-x" => Axis::NegX,
            "+y" | "y" => Axis::PosY,
            "-y" => Axis::NegY,
            "+z" | "z" => Axis::PosZ,
            "-z" => Axis::NegZ,
            other => {
                return Err(Error::arg(
                    "up",
                    format!("`{other}`; expected one of +x -x +y -y +z -z"),
                ))
            }
        })
    }
}

impl std::fmt::Display for Axis {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// How a loader decides the world's up axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum UpAxis {
    /// Use this axis.
    Declared(Axis),
    /// Infer it from the cameras: the world axis nearest to the mean of the cameras'
    /// image-up directions (cameras are almost always mounted upright).
    #[default]
    Infer,
}

/// An axis-aligned box in world coordinates, metres.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Aabb {
    /// Lowest corner.
    pub min: [f64; 3],
    /// Highest corner.
    pub max: [f64; 3],
}

impl Aabb {
    /// The box's centre.
    pub fn center(&self) -> Point3<f64> {
        Point3::new(
            0.5 * (self.min[0] + self.max[0]),
            0.5 * (self.min[1] + self.max[1]),
            0.5 * (self.min[2] + self.max[2]),
        )
    }
    /// Edge lengths.
    pub fn size(&self) -> Vector3<f64> {
        Vector3::new(
            self.max[0] - self.min[0],
            self.max[1] - self.min[1],
            self.max[2] - self.min[2],
        )
    }
    /// True when `p` lies inside or on the box.
    pub fn contains(&self, p: &Point3<f64>) -> bool {
        (0..3).all(|i| p[i] >= self.min[i] && p[i] <= self.max[i])
    }
    /// The box grown by `margin` metres on every side.
    pub fn expanded(&self, margin: f64) -> Aabb {
        Aabb {
            min: self.min.map(|v| v - margin),
            max: self.max.map(|v| v + margin),
        }
    }
    fn validate(&self) -> Result<()> {
        let far = crate::camera::MAX_COORDINATE_M;
        for i in 0..3 {
            if self.min[i].abs() > far || self.max[i].abs() > far {
                return Err(Error::arg(
                    "capture_volume",
                    format!(
                        "min {:?} max {:?}; expected corners within {far} m of the world origin",
                        self.min, self.max
                    ),
                ));
            }
            if !self.min[i].is_finite() || !self.max[i].is_finite() || self.min[i] >= self.max[i] {
                return Err(Error::arg(
                    "capture_volume",
                    format!(
                        "min {:?} max {:?}; expected finite corners with min < max on every axis",
                        self.min, self.max
                    ),
                ));
            }
        }
        Ok(())
    }
}

impl std::fmt::Display for Aabb {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let [a, b, c] = self.min;
        let [d, e, g] = self.max;
        write!(
            f,
            "[{a:.2}, {d:.2}] x [{b:.2}, {e:.2}] x [{c:.2}, {g:.2}] m"
        )
    }
}

/// Most cameras in a rig: every loader, the C ABI and the engine hold to this one limit,
/// checked when a rig is made. CMU Panoptic's dome, the largest rig pvhpose reads, has 531
/// sensors.
pub const MAX_CAMERAS: usize = 1024;

/// A validated set of uniquely named cameras in one world frame, in metres.
#[derive(Clone, Debug, PartialEq)]
pub struct Rig {
    cameras: Vec<Camera>,
    up: Axis,
    capture_volume: Option<Aabb>,
}

impl Rig {
    /// Build a rig. Fails on an empty camera list or a duplicate name.
    pub fn new(cameras: Vec<Camera>, up: UpAxis) -> Result<Rig> {
        if cameras.is_empty() {
            return Err(Error::InvalidRig(
                "no cameras; expected at least one".into(),
            ));
        }
        if cameras.len() > MAX_CAMERAS {
            return Err(Error::InvalidRig(format!(
                "{} cameras; expected at most {MAX_CAMERAS}",
                cameras.len()
            )));
        }
        let mut names: Vec<&str> = cameras.iter().map(|c| c.name()).collect();
        names.sort_unstable();
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(Error::InvalidRig(format!(
                "duplicate camera name `{}`; expected every name to be unique",
                w[0]
            )));
        }
        let up = match up {
            UpAxis::Declared(a) => a,
            UpAxis::Infer => infer_up(&cameras),
        };
        Ok(Rig {
            cameras,
            up,
            capture_volume: None,
        })
    }

    /// Declare the region where people can be (used to find subjects). Without it,
    /// [`Rig::capture_volume`] estimates one from the cameras.
    pub fn with_capture_volume(mut self, volume: Aabb) -> Result<Rig> {
        volume.validate()?;
        if !self.cameras.iter().any(|c| c.sees(&volume.center())) {
            return Err(Error::InvalidRig(format!(
                "capture volume centred at {:?} is seen by no camera; expected a box in front \
                 of the cameras",
                volume.center().coords.as_slice()
            )));
        }
        self.capture_volume = Some(volume);
        Ok(self)
    }

    /// The cameras, in rig order (mattes are given in this order).
    pub fn cameras(&self) -> &[Camera] {
        &self.cameras
    }
    /// Number of cameras.
    pub fn len(&self) -> usize {
        self.cameras.len()
    }
    /// Always false: a rig has at least one camera.
    pub fn is_empty(&self) -> bool {
        self.cameras.is_empty()
    }
    /// The camera called `name`.
    pub fn camera(&self, name: &str) -> Option<&Camera> {
        self.cameras.iter().find(|c| c.name() == name)
    }
    /// Index of the camera called `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.cameras.iter().position(|c| c.name() == name)
    }
    /// The world's up axis.
    pub fn up(&self) -> Axis {
        self.up
    }
    /// The declared capture volume, if any.
    pub fn declared_capture_volume(&self) -> Option<Aabb> {
        self.capture_volume
    }

    /// Rotation from the grid frame (z = up) to the world frame. Grid x is the world
    /// axis that follows `up` cyclically (x -> y -> z -> x), so the mapping is a
    /// signed permutation and voxel grids stay aligned with the world's axes.
    pub fn grid_rotation(&self) -> Rotation3<f64> {
        grid_rotation_for(self.up)
    }

    /// The point nearest, in the least-squares sense, to every camera's optical axis:
    /// where a rig's cameras look. Falls back to the mean camera centre when the axes
    /// are (nearly) parallel.
    pub fn look_at_point(&self) -> Point3<f64> {
        let mut a = nalgebra::Matrix3::<f64>::zeros();
        let mut b = Vector3::<f64>::zeros();
        let mut mean = Vector3::zeros();
        for c in &self.cameras {
            let d = c.viewing_direction().into_inner();
            let m = nalgebra::Matrix3::identity() - d * d.transpose();
            let o = c.center().coords;
            a += m;
            b += m * o;
            mean += o;
        }
        mean /= self.cameras.len() as f64;
        match a.try_inverse() {
            Some(inv) if a.determinant().abs() > 1e-6 => Point3::from(inv * b),
            _ => Point3::from(mean),
        }
    }

    /// The region where subjects are searched for: the declared capture volume, or a box
    /// around [`Rig::look_at_point`] reaching 60 % of the way to the nearest camera
    /// horizontally, and 1.5 m below to 1.5 m above it along up (rings of cameras aim at
    /// about waist or chest height, so this spans floor to above a raised hand).
    pub fn capture_volume(&self) -> Aabb {
        if let Some(v) = self.capture_volume {
            return v;
        }
        let c = self.look_at_point();
        let up = self.up.vector();
        let horiz = |v: Vector3<f64>| v - up * v.dot(&up);
        let nearest = self
            .cameras
            .iter()
            .map(|cam| horiz(cam.center() - c).norm())
            .fold(f64::INFINITY, f64::min);
        let half = (0.6 * nearest).clamp(0.5, 20.0);
        let mut min = [0.0; 3];
        let mut max = [0.0; 3];
        for i in 0..3 {
            if up[i].abs() > 0.5 {
                let lo = c[i] - up[i] * 1.5;
                let hi = c[i] + up[i] * 1.5;
                min[i] = lo.min(hi);
                max[i] = lo.max(hi);
            } else {
                min[i] = c[i] - half;
                max[i] = c[i] + half;
            }
        }
        Aabb { min, max }
    }

    /// A rig of the named cameras only, in the order given.
    pub fn subset<S: AsRef<str>>(&self, names: &[S]) -> Result<Rig> {
        let mut cams = Vec::with_capacity(names.len());
        for n in names {
            let n = n.as_ref();
            let cam = self.camera(n).ok_or_else(|| {
                Error::InvalidRig(format!(
                    "no camera named `{n}`; the rig has {}",
                    self.names().join(", ")
                ))
            })?;
            cams.push(cam.clone());
        }
        let mut rig = Rig::new(cams, UpAxis::Declared(self.up))?;
        rig.capture_volume = self.capture_volume;
        Ok(rig)
    }

    /// Every camera resized by `scale` (images downscaled by the integrator, say).
    pub fn resized(&self, scale: f64) -> Result<Rig> {
        let cams = self
            .cameras
            .iter()
            .map(|c| c.resized(scale))
            .collect::<Result<Vec<_>>>()?;
        let mut rig = Rig::new(cams, UpAxis::Declared(self.up))?;
        rig.capture_volume = self.capture_volume;
        Ok(rig)
    }

    /// Camera names in rig order.
    pub fn names(&self) -> Vec<&str> {
        self.cameras.iter().map(|c| c.name()).collect()
    }
}

/// Rotation from a z-up grid frame to a world whose up is `up` (grid x is the world axis
/// after `up` in the cycle x -> y -> z -> x; see [`Rig::grid_rotation`]). Its inverse
/// takes such a world to z up. It is the project's one up-axis rotation: the data engine
/// brings motion capture files (y up) to z up with its inverse too, `(x, y, z) ->
/// (z, x, y)`.
pub fn grid_rotation_for(up: Axis) -> Rotation3<f64> {
    let z = up.vector();
    // The axis after `up` in the cycle x -> y -> z -> x, always positive.
    let (i, _) = z.iamax_full();
    let mut x = Vector3::zeros();
    x[(i + 1) % 3] = 1.0;
    let y = z.cross(&x);
    Rotation3::from_basis_unchecked(&[x, y, z])
}

fn infer_up(cameras: &[Camera]) -> Axis {
    let sum: Vector3<f64> = cameras.iter().map(|c| c.image_up().into_inner()).sum();
    Axis::nearest(&Unit::new_normalize(sum + Vector3::new(0.0, 0.0, 1e-12)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{Distortion, Intrinsics};

    fn ring(up: Vector3<f64>) -> Vec<Camera> {
        (0..6)
            .map(|i| {
                let a = i as f64 / 6.0 * std::f64::consts::TAU;
                let (h1, h2) = if up.z.abs() > 0.5 {
                    (Vector3::x(), Vector3::y())
                } else {
                    (Vector3::z(), Vector3::x())
                };
                let eye = Point3::from((h1 * a.cos() + h2 * a.sin()) * 4.0 + up * 2.0);
                Camera::look_at(
                    format!("c{i}"),
                    640,
                    480,
                    Intrinsics::new(500.0, 500.0, 320.0, 240.0),
                    Distortion::default(),
                    eye,
                    Point3::from(up * 1.0),
                    up,
                )
                .unwrap()
            })
            .collect()
    }

    #[test]
    fn up_is_inferred_from_upright_cameras() {
        let r = Rig::new(ring(Vector3::z()), UpAxis::Infer).unwrap();
        assert_eq!(r.up(), Axis::PosZ);
        let r = Rig::new(ring(-Vector3::y()), UpAxis::Infer).unwrap();
        assert_eq!(r.up(), Axis::NegY);
    }

    #[test]
    fn grid_rotation_maps_grid_z_to_up() {
        for up in [
            Axis::PosX,
            Axis::NegX,
            Axis::PosY,
            Axis::NegY,
            Axis::PosZ,
            Axis::NegZ,
        ] {
            let r = grid_rotation_for(up);
            assert!((r * Vector3::z() - up.vector()).norm() < 1e-15);
            assert!((r.matrix().determinant() - 1.0).abs() < 1e-15);
        }
        assert_eq!(grid_rotation_for(Axis::PosZ), Rotation3::identity());
        // A y-up world into the grid frame, exactly (the data engine's mocap convention).
        let to_grid = grid_rotation_for(Axis::PosY).inverse();
        assert_eq!(
            to_grid * Vector3::new(1.0, 2.0, 3.0),
            Vector3::new(3.0, 1.0, 2.0)
        );
    }

    #[test]
    fn look_at_point_of_a_ring() {
        let r = Rig::new(ring(Vector3::z()), UpAxis::Infer).unwrap();
        let p = r.look_at_point();
        assert!((p - Point3::new(0.0, 0.0, 1.0)).norm() < 1e-9, "{p}");
        let v = r.capture_volume();
        assert!(v.contains(&Point3::new(0.0, 0.0, 0.1)));
        assert!(v.contains(&Point3::new(2.0, 0.0, 2.4)));
        assert!(!v.contains(&Point3::new(3.0, 0.0, 1.0)));
    }

    #[test]
    fn duplicate_and_empty_rigs_are_refused() {
        let mut cams = ring(Vector3::z());
        cams[3] = cams[0].clone();
        let e = Rig::new(cams, UpAxis::Infer).unwrap_err();
        assert!(matches!(e, Error::InvalidRig(_)));
        assert!(e.to_string().contains("duplicate camera name `c0`"), "{e}");
        let e = Rig::new(vec![], UpAxis::Infer).unwrap_err();
        assert!(e.to_string().contains("no cameras"), "{e}");
    }

    #[test]
    fn subset_unknown_name() {
        let r = Rig::new(ring(Vector3::z()), UpAxis::Infer).unwrap();
        let e = r.subset(&["c1", "nope"]).unwrap_err();
        assert!(e.to_string().contains("no camera named `nope`"), "{e}");
        assert_eq!(r.subset(&["c2", "c1"]).unwrap().names(), vec!["c2", "c1"]);
    }
}
