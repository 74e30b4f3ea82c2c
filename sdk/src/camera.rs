//! One calibrated camera: OpenCV pinhole intrinsics, Brown-Conrady distortion
//! (k1 k2 p1 p2 k3) and a world-to-camera pose `x_c = R X_w + t`, in metres.
//!
//! Pixel coordinates follow OpenCV: the centre of the top-left pixel is (0, 0), x to the
//! right, y down; the image covers `[-0.5, width - 0.5] x [-0.5, height - 0.5]`.

use nalgebra::{Matrix3, Point2, Point3, Rotation3, Unit, Vector2, Vector3};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// Largest image side accepted, in pixels. Bigger values are almost always a unit or
/// field mix-up (a focal length read as a width, say).
pub const MAX_IMAGE_SIDE: u32 = 1 << 15;

/// Farthest a camera, a capture volume or a box may be from the world origin, metres
/// (10 km). A rig is a room, a stage or a pitch; more is a unit mix-up (millimetres read
/// as metres) or a damaged file, and projections that far off lose their precision.
pub const MAX_COORDINATE_M: f64 = 1.0e4;

/// Focal lengths accepted, as multiples of the image's longer side: 1/100 (a field of
/// view of 179.4 degrees, beyond any pinhole lens) to 1000 (0.06 degrees, beyond any
/// telephoto).
pub const FOCAL_RANGE_SIDES: (f64, f64) = (0.01, 1000.0);

/// Largest radial (k1, k2, k3) and tangential (p1, p2) distortion coefficients accepted.
/// Fisheye-like lenses calibrated with OpenCV's model reach tens; tangential terms are
/// thousandths.
pub const MAX_RADIAL: f64 = 1.0e4;
/// See [`MAX_RADIAL`].
pub const MAX_TANGENTIAL: f64 = 1.0;

/// Pinhole intrinsics in pixels. `skew` is the K[0][1] term (zero for nearly every
/// modern camera; CMU Panoptic calibrations carry a fraction of a pixel).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Intrinsics {
    /// Focal length along x, pixels.
    pub fx: f64,
    /// Focal length along y, pixels.
    pub fy: f64,
    /// Principal point x, pixels.
    pub cx: f64,
    /// Principal point y, pixels.
    pub cy: f64,
    /// Skew, K[0][1], pixels.
    #[serde(default)]
    pub skew: f64,
}

impl Intrinsics {
    /// Intrinsics with zero skew.
    pub fn new(fx: f64, fy: f64, cx: f64, cy: f64) -> Self {
        Intrinsics {
            fx,
            fy,
            cx,
            cy,
            skew: 0.0,
        }
    }

    /// The 3x3 camera matrix K.
    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::new(
            self.fx, self.skew, self.cx, 0.0, self.fy, self.cy, 0.0, 0.0, 1.0,
        )
    }
}

/// Brown-Conrady lens distortion in OpenCV's order and meaning: radial k1 k2 k3,
/// tangential p1 p2, applied to normalised image coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Distortion {
    /// Radial r^2 coefficient.
    pub k1: f64,
    /// Radial r^4 coefficient.
    pub k2: f64,
    /// Tangential coefficient p1.
    pub p1: f64,
    /// Tangential coefficient p2.
    pub p2: f64,
    /// Radial r^6 coefficient.
    pub k3: f64,
}

impl Distortion {
    /// From OpenCV's coefficient vector `[k1, k2, p1, p2, k3]`.
    pub fn from_opencv(c: [f64; 5]) -> Self {
        Distortion {
            k1: c[0],
            k2: c[1],
            p1: c[2],
            p2: c[3],
            k3: c[4],
        }
    }

    /// OpenCV's coefficient vector `[k1, k2, p1, p2, k3]`.
    pub fn to_opencv(&self) -> [f64; 5] {
        [self.k1, self.k2, self.p1, self.p2, self.k3]
    }

    /// True when every coefficient is zero.
    pub fn is_zero(&self) -> bool {
        self.to_opencv().iter().all(|c| *c == 0.0)
    }

    /// Distort normalised coordinates (x, y) = (X/Z, Y/Z).
    #[inline]
    pub fn apply(&self, p: Vector2<f64>) -> Vector2<f64> {
        let (x, y) = (p.x, p.y);
        let r2 = x * x + y * y;
        let radial = 1.0 + r2 * (self.k1 + r2 * (self.k2 + r2 * self.k3));
        Vector2::new(
            x * radial + 2.0 * self.p1 * x * y + self.p2 * (r2 + 2.0 * x * x),
            y * radial + self.p1 * (r2 + 2.0 * y * y) + 2.0 * self.p2 * x * y,
        )
    }

    /// Jacobian of [`Distortion::apply`] at `p`.
    fn jacobian(&self, p: Vector2<f64>) -> Matrix2x2 {
        let (x, y) = (p.x, p.y);
        let r2 = x * x + y * y;
        let radial = 1.0 + r2 * (self.k1 + r2 * (self.k2 + r2 * self.k3));
        // d(radial)/d(r2)
        let dr = self.k1 + r2 * (2.0 * self.k2 + 3.0 * r2 * self.k3);
        let dxdx = radial + x * dr * 2.0 * x + 2.0 * self.p1 * y + self.p2 * 6.0 * x;
        let dxdy = x * dr * 2.0 * y + 2.0 * self.p1 * x + self.p2 * 2.0 * y;
        let dydx = y * dr * 2.0 * x + self.p1 * 2.0 * x + 2.0 * self.p2 * y;
        let dydy = radial + y * dr * 2.0 * y + self.p1 * 6.0 * y + 2.0 * self.p2 * x;
        Matrix2x2 {
            a: dxdx,
            b: dxdy,
            c: dydx,
            d: dydy,
        }
    }

    /// Invert [`Distortion::apply`] by Newton's method, starting from the distorted
    /// point. Converges to machine precision within a few steps inside the lens's
    /// valid radius; returns `None` if it does not converge.
    pub fn remove(&self, distorted: Vector2<f64>) -> Option<Vector2<f64>> {
        if self.is_zero() {
            return Some(distorted);
        }
        let mut p = distorted;
        for _ in 0..50 {
            let f = self.apply(p) - distorted;
            if f.norm_squared() < 1e-30 {
                return Some(p);
            }
            let j = self.jacobian(p);
            let step = j.solve(f)?;
            p -= step;
            if !p.x.is_finite() || !p.y.is_finite() {
                return None;
            }
        }
        let f = self.apply(p) - distorted;
        (f.norm() < 1e-12).then_some(p)
    }

    /// The largest normalised radius up to which the radial polynomial keeps growing
    /// (`d r_d / d r > 0`). Beyond it the model folds back on itself and points far
    /// outside the field of view would land inside the image: projection treats them as
    /// not visible. `f64::INFINITY` when the polynomial never turns.
    pub fn monotonic_radius(&self) -> f64 {
        // r_d = r (1 + k1 r^2 + k2 r^4 + k3 r^6); derivative 1 + 3k1 r^2 + 5k2 r^4 + 7k3 r^6.
        let deriv = |r: f64| {
            let r2 = r * r;
            1.0 + r2 * (3.0 * self.k1 + r2 * (5.0 * self.k2 + r2 * 7.0 * self.k3))
        };
        let step = 1e-3;
        let mut r = 0.0;
        while r < 20.0 {
            if deriv(r + step) <= 0.0 {
                // Refine by bisection.
                let (mut lo, mut hi) = (r, r + step);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if deriv(mid) > 0.0 {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                return lo;
            }
            r += step;
        }
        f64::INFINITY
    }
}

/// A 2x2 matrix small enough to solve by hand (nalgebra's would do, this keeps the
/// Newton loop allocation- and branch-light).
struct Matrix2x2 {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
}

impl Matrix2x2 {
    fn solve(&self, r: Vector2<f64>) -> Option<Vector2<f64>> {
        let det = self.a * self.d - self.b * self.c;
        if det.abs() < 1e-15 || !det.is_finite() {
            return None;
        }
        Some(Vector2::new(
            (self.d * r.x - self.b * r.y) / det,
            (-self.c * r.x + self.a * r.y) / det,
        ))
    }
}

/// A ray in world coordinates: `origin + s * direction`, `s >= 0`, `direction` of unit
/// length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// The camera centre.
    pub origin: Point3<f64>,
    /// Unit direction in world coordinates.
    pub direction: Unit<Vector3<f64>>,
}

impl Ray {
    /// The point at distance `s` along the ray.
    pub fn at(&self, s: f64) -> Point3<f64> {
        self.origin + self.direction.into_inner() * s
    }
}

/// A validated camera. Construct with [`Camera::new`]; once built, every field is
/// finite and consistent, so projection never needs to re-check.
#[derive(Clone, Debug, PartialEq)]
pub struct Camera {
    name: String,
    width: u32,
    height: u32,
    intrinsics: Intrinsics,
    distortion: Distortion,
    rotation: Rotation3<f64>,
    translation: Vector3<f64>,
    /// Squared normalised radius beyond which projection reports "not visible".
    valid_r2: f64,
}

/// Tolerance on `R^T R = I` and `det R = 1` accepted from calibration files (they are
/// printed with 6 to 10 digits).
const ORTHONORMAL_TOL: f64 = 1e-5;

impl Camera {
    /// Validate and build a camera. `rotation` and `translation` are world-to-camera
    /// (`x_c = R X_w + t`), `translation` in metres. A rotation that is orthonormal to
    /// within 1e-5 (as printed calibrations are) is re-orthonormalised exactly.
    pub fn new(
        name: impl Into<String>,
        width: u32,
        height: u32,
        intrinsics: Intrinsics,
        distortion: Distortion,
        rotation: Matrix3<f64>,
        translation: Vector3<f64>,
    ) -> Result<Camera> {
        let name = name.into();
        if name.is_empty() {
            return Err(Error::camera(
                "",
                "name",
                "empty; every camera needs a unique, non-empty name",
            ));
        }
        for (field, v) in [("width", width), ("height", height)] {
            if v == 0 || v > MAX_IMAGE_SIDE {
                return Err(Error::camera(
                    &name,
                    field,
                    format!("{v} pixels; expected 1..={MAX_IMAGE_SIDE}"),
                ));
            }
        }
        let Intrinsics {
            fx,
            fy,
            cx,
            cy,
            skew,
        } = intrinsics;
        if let Some(bad) = name
            .chars()
            .find(|c| c.is_control() || *c == '/' || *c == '\\')
        {
            return Err(Error::camera(
                &name,
                "name",
                format!(
                    "holds {bad:?}; expected a name without path separators or control \
                     characters (names become file names)"
                ),
            ));
        }
        if name == "." || name == ".." {
            return Err(Error::camera(
                &name,
                "name",
                "expected a name, not a folder",
            ));
        }
        let side = f64::from(width.max(height));
        let (lo, hi) = (FOCAL_RANGE_SIDES.0 * side, FOCAL_RANGE_SIDES.1 * side);
        for (field, v) in [("fx", fx), ("fy", fy)] {
            if !(v.is_finite() && (lo..=hi).contains(&v)) {
                return Err(Error::camera(
                    &name,
                    field,
                    format!(
                        "{v}; expected a focal length of {lo} to {hi} pixels for a \
                         {width}x{height} image (a field of view of 0.06 to 179 degrees)"
                    ),
                ));
            }
        }
        // The principal point may lie off a cropped image, not ten images away.
        for (field, v, len) in [("cx", cx, width), ("cy", cy, height)] {
            let len = f64::from(len);
            if !(v.is_finite() && v.abs() <= 10.0 * len.max(side)) {
                return Err(Error::camera(
                    &name,
                    field,
                    format!(
                        "{v}; expected a finite principal point within ten image sides \
                         ({}) of the image",
                        10.0 * len.max(side)
                    ),
                ));
            }
        }
        if !(skew.is_finite() && skew.abs() <= fx) {
            return Err(Error::camera(
                &name,
                "skew",
                format!("{skew}; expected a finite skew no larger than fx ({fx}) in pixels"),
            ));
        }
        for (field, v, max) in [
            ("k1", distortion.k1, MAX_RADIAL),
            ("k2", distortion.k2, MAX_RADIAL),
            ("p1", distortion.p1, MAX_TANGENTIAL),
            ("p2", distortion.p2, MAX_TANGENTIAL),
            ("k3", distortion.k3, MAX_RADIAL),
        ] {
            if !(v.is_finite() && v.abs() <= max) {
                return Err(Error::camera(
                    &name,
                    field,
                    format!("{v}; expected a finite distortion coefficient within +-{max}"),
                ));
            }
        }
        if rotation.iter().any(|v| !v.is_finite()) {
            return Err(Error::camera(
                &name,
                "R",
                "contains NaN or infinity; expected a finite 3x3 rotation",
            ));
        }
        if translation.iter().any(|v| !v.is_finite()) {
            return Err(Error::camera(
                &name,
                "t",
                "contains NaN or infinity; expected a finite translation in metres",
            ));
        }
        // |t| is the camera centre's distance from the world origin (R is a rotation);
        // the largest component first, so that 1e308 is not squared into infinity.
        let far = translation.amax();
        if far > MAX_COORDINATE_M || translation.norm() > MAX_COORDINATE_M {
            return Err(Error::camera(
                &name,
                "t",
                format!(
                    "{:?} puts the camera {:.3e} m or more from the world origin; expected at \
                     most {MAX_COORDINATE_M} m (metres, not millimetres?)",
                    translation.as_slice(),
                    far
                ),
            ));
        }
        let rtr_err = (rotation.transpose() * rotation - Matrix3::identity())
            .abs()
            .max();
        let det = rotation.determinant();
        if rtr_err > ORTHONORMAL_TOL || (det - 1.0).abs() > ORTHONORMAL_TOL {
            return Err(Error::camera(
                &name,
                "R",
                format!(
                    "not a rotation: |R^T R - I| = {rtr_err:.2e}, det R = {det:.6}; expected an \
                     orthonormal matrix with det +1 (world-to-camera, row-major)"
                ),
            ));
        }
        // Printed calibrations are orthonormal to 1e-6 or so; snap them to the nearest
        // rotation so that inverse = transpose holds and pixel -> ray -> pixel is exact. A
        // matrix that is already a rotation to rounding is kept bit for bit, so rigs
        // round-trip through files exactly.
        let rotation = if rtr_err < 1e-14 && (det - 1.0).abs() < 1e-14 {
            Rotation3::from_matrix_unchecked(rotation)
        } else {
            // Polar decomposition: the orthonormal factor U V^T is the nearest rotation
            // (det is within 1e-5 of +1, so no reflection fix is needed).
            let svd = rotation.svd(true, true);
            match (svd.u, svd.v_t) {
                (Some(u), Some(v_t)) => Rotation3::from_matrix_unchecked(u * v_t),
                _ => {
                    return Err(Error::camera(
                        &name,
                        "R",
                        "could not be orthonormalised; expected a rotation matrix",
                    ))
                }
            }
        };
        let r_lim = distortion.monotonic_radius();
        Ok(Camera {
            name,
            width,
            height,
            intrinsics,
            distortion,
            rotation,
            translation,
            valid_r2: r_lim * r_lim,
        })
    }

    /// The camera's unique name within its rig.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Image width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }
    /// Image height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }
    /// Pinhole intrinsics.
    pub fn intrinsics(&self) -> &Intrinsics {
        &self.intrinsics
    }
    /// Lens distortion.
    pub fn distortion(&self) -> &Distortion {
        &self.distortion
    }
    /// World-to-camera rotation R.
    pub fn rotation(&self) -> &Rotation3<f64> {
        &self.rotation
    }
    /// World-to-camera translation t, metres.
    pub fn translation(&self) -> &Vector3<f64> {
        &self.translation
    }
    /// Squared normalised radius inside which the distortion model is one-to-one.
    pub fn valid_radius_squared(&self) -> f64 {
        self.valid_r2
    }

    /// Camera centre in world coordinates, `-R^T t`.
    pub fn center(&self) -> Point3<f64> {
        Point3::from(-(self.rotation.inverse() * self.translation))
    }

    /// Unit optical axis (camera +z) in world coordinates.
    pub fn viewing_direction(&self) -> Unit<Vector3<f64>> {
        Unit::new_normalize(self.rotation.inverse() * Vector3::z())
    }

    /// The image's "up" (camera -y) in world coordinates.
    pub fn image_up(&self) -> Unit<Vector3<f64>> {
        Unit::new_normalize(self.rotation.inverse() * -Vector3::y())
    }

    /// Horizontal and vertical field of view in radians, measured through the principal
    /// point to the image edges with distortion removed.
    pub fn field_of_view(&self) -> (f64, f64) {
        let w = self.width as f64 - 0.5;
        let h = self.height as f64 - 0.5;
        let cy = self.intrinsics.cy;
        let cx = self.intrinsics.cx;
        let angle = |a: Point2<f64>, b: Point2<f64>| -> f64 {
            match (self.pixel_to_ray(a), self.pixel_to_ray(b)) {
                (Some(ra), Some(rb)) => ra.direction.dot(&rb.direction).clamp(-1.0, 1.0).acos(),
                _ => f64::NAN,
            }
        };
        (
            angle(Point2::new(-0.5, cy), Point2::new(w, cy)),
            angle(Point2::new(cx, -0.5), Point2::new(cx, h)),
        )
    }

    /// World point to camera coordinates.
    #[inline]
    pub fn world_to_camera(&self, p: &Point3<f64>) -> Point3<f64> {
        Point3::from(self.rotation * p.coords + self.translation)
    }

    /// Project a world point to pixels, with distortion. `None` when the point is behind
    /// the camera or outside the radius where the lens model is valid. The pixel may lie
    /// outside the image: see [`Camera::contains_pixel`].
    pub fn project(&self, p: &Point3<f64>) -> Option<Point2<f64>> {
        let c = self.world_to_camera(p);
        self.project_camera(&c)
    }

    /// Project a point given in camera coordinates.
    pub fn project_camera(&self, c: &Point3<f64>) -> Option<Point2<f64>> {
        if c.z <= 0.0 {
            return None;
        }
        let n = Vector2::new(c.x / c.z, c.y / c.z);
        if n.norm_squared() >= self.valid_r2 {
            return None;
        }
        Some(self.normalized_to_pixel(self.distortion.apply(n)))
    }

    /// Distorted normalised coordinates to pixels.
    #[inline]
    pub fn normalized_to_pixel(&self, d: Vector2<f64>) -> Point2<f64> {
        let k = &self.intrinsics;
        Point2::new(k.fx * d.x + k.skew * d.y + k.cx, k.fy * d.y + k.cy)
    }

    /// Pixels to distorted normalised coordinates (inverse of K).
    #[inline]
    pub fn pixel_to_normalized(&self, px: Point2<f64>) -> Vector2<f64> {
        let k = &self.intrinsics;
        let y = (px.y - k.cy) / k.fy;
        let x = (px.x - k.cx - k.skew * y) / k.fx;
        Vector2::new(x, y)
    }

    /// The world ray through a pixel, with distortion removed. `None` when the pixel lies
    /// where the lens model cannot be inverted (far outside the image).
    pub fn pixel_to_ray(&self, px: Point2<f64>) -> Option<Ray> {
        let d = self.pixel_to_normalized(px);
        let n = self.distortion.remove(d)?;
        if n.norm_squared() >= self.valid_r2 {
            return None;
        }
        let dir_cam = Vector3::new(n.x, n.y, 1.0);
        Some(Ray {
            origin: self.center(),
            direction: Unit::new_normalize(self.rotation.inverse() * dir_cam),
        })
    }

    /// True when the pixel lies on the image.
    pub fn contains_pixel(&self, px: Point2<f64>) -> bool {
        px.x >= -0.5
            && px.y >= -0.5
            && px.x <= self.width as f64 - 0.5
            && px.y <= self.height as f64 - 0.5
    }

    /// True when the world point projects onto the image.
    pub fn sees(&self, p: &Point3<f64>) -> bool {
        self.project(p).is_some_and(|px| self.contains_pixel(px))
    }

    /// The same camera looking at the image scaled by `scale` (e.g. 0.5 for a half-size
    /// copy). The new size is rounded to whole pixels and the intrinsics follow the
    /// actual per-axis scale, with pixel centres mapped as `x' = (x + 0.5) s - 0.5`.
    pub fn resized(&self, scale: f64) -> Result<Camera> {
        if !scale.is_finite() || scale <= 0.0 {
            return Err(Error::camera(
                &self.name,
                "scale",
                format!("{scale}; expected a finite factor > 0"),
            ));
        }
        let w = (self.width as f64 * scale).round();
        let h = (self.height as f64 * scale).round();
        if w < 1.0 || h < 1.0 || w > MAX_IMAGE_SIDE as f64 || h > MAX_IMAGE_SIDE as f64 {
            return Err(Error::camera(
                &self.name,
                "scale",
                format!(
                    "{scale} gives a {w}x{h} image; expected 1..={MAX_IMAGE_SIDE} pixels per side"
                ),
            ));
        }
        self.resized_to(w as u32, h as u32)
    }

    /// The same camera looking at the image resampled to `width x height`.
    pub fn resized_to(&self, width: u32, height: u32) -> Result<Camera> {
        let sx = width as f64 / self.width as f64;
        let sy = height as f64 / self.height as f64;
        let k = &self.intrinsics;
        let intrinsics = Intrinsics {
            fx: k.fx * sx,
            fy: k.fy * sy,
            cx: (k.cx + 0.5) * sx - 0.5,
            cy: (k.cy + 0.5) * sy - 0.5,
            skew: k.skew * sx,
        };
        Camera::new(
            self.name.clone(),
            width,
            height,
            intrinsics,
            self.distortion,
            *self.rotation.matrix(),
            self.translation,
        )
    }

    /// A copy with another name (used when a rig renames cameras).
    pub fn renamed(&self, name: impl Into<String>) -> Result<Camera> {
        Camera::new(
            name,
            self.width,
            self.height,
            self.intrinsics,
            self.distortion,
            *self.rotation.matrix(),
            self.translation,
        )
    }

    /// Build a camera at `eye` looking at `target`, with the image's up as close to
    /// `up` as possible. Used for virtual rigs and tests.
    #[allow(clippy::too_many_arguments)]
    pub fn look_at(
        name: impl Into<String>,
        width: u32,
        height: u32,
        intrinsics: Intrinsics,
        distortion: Distortion,
        eye: Point3<f64>,
        target: Point3<f64>,
        up: Vector3<f64>,
    ) -> Result<Camera> {
        let name = name.into();
        let fwd = target - eye;
        if !fwd.iter().all(|v| v.is_finite()) || fwd.norm() == 0.0 {
            return Err(Error::camera(
                &name,
                "eye",
                "eye and target coincide or are not finite; expected distinct finite points",
            ));
        }
        let z = fwd.normalize();
        let x = z.cross(&up);
        if x.norm().is_nan() || x.norm() <= 1e-9 {
            return Err(Error::camera(
                &name,
                "up",
                "parallel to the viewing direction; expected a different up vector",
            ));
        }
        let x = x.normalize();
        let y = z.cross(&x);
        // Rows of R are the camera axes in world coordinates.
        let r = Matrix3::from_rows(&[x.transpose(), y.transpose(), z.transpose()]);
        let t = -(r * eye.coords);
        Camera::new(name, width, height, intrinsics, distortion, r, t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn panoptic_like() -> Camera {
        let k = Intrinsics {
            fx: 1403.085981,
            fy: 1398.303223,
            cx: 946.066973,
            cy: 552.109263,
            skew: 0.528166,
        };
        let d = Distortion::from_opencv([-0.285511, 0.184478, -0.00017, 0.00028, -0.049322]);
        Camera::look_at(
            "c",
            1920,
            1080,
            k,
            d,
            Point3::new(3.0, 1.0, 2.0),
            Point3::origin(),
            Vector3::z(),
        )
        .unwrap()
    }

    #[test]
    fn pixel_ray_pixel_round_trip_with_distortion() {
        let cam = panoptic_like();
        let mut worst: f64 = 0.0;
        for j in 0..=27 {
            for i in 0..=48 {
                let px = Point2::new(-0.5 + i as f64 * 40.0, -0.5 + j as f64 * 40.0);
                let ray = cam.pixel_to_ray(px).expect("invertible inside the image");
                let back = cam.project(&ray.at(2.5)).expect("in front");
                worst = worst.max((back - px).norm());
            }
        }
        assert!(worst < 1e-6, "worst round trip error {worst} px");
    }

    #[test]
    fn projection_matches_opencv_formula_by_hand() {
        // A point computed by hand from the OpenCV model for an axis-aligned camera.
        let k = Intrinsics::new(1000.0, 1000.0, 640.0, 360.0);
        let d = Distortion::from_opencv([0.1, 0.01, 0.001, 0.002, 0.0]);
        let cam = Camera::new(
            "a",
            1280,
            720,
            k,
            d,
            Matrix3::identity(),
            Vector3::new(0.0, 0.0, 0.0),
        )
        .unwrap();
        let p = cam.project(&Point3::new(0.2, 0.1, 1.0)).unwrap();
        // x=0.2,y=0.1,r2=0.05, radial=1+0.005+0.000025=1.005025
        let xd = 0.2 * 1.005025 + 2.0 * 0.001 * 0.02 + 0.002 * (0.05 + 0.08);
        let yd = 0.1 * 1.005025 + 0.001 * (0.05 + 0.02) + 2.0 * 0.002 * 0.02;
        assert!((p.x - (1000.0 * xd + 640.0)).abs() < 1e-9);
        assert!((p.y - (1000.0 * yd + 360.0)).abs() < 1e-9);
    }

    #[test]
    fn center_and_direction() {
        let cam = panoptic_like();
        assert!((cam.center() - Point3::new(3.0, 1.0, 2.0)).norm() < 1e-12);
        let dir = cam.viewing_direction();
        let expect = -Vector3::new(3.0, 1.0, 2.0).normalize();
        assert!((dir.into_inner() - expect).norm() < 1e-12);
        assert!(cam.image_up().dot(&Vector3::z()) > 0.0);
    }

    #[test]
    fn resize_keeps_projection_consistent() {
        let cam = panoptic_like();
        let half = cam.resized(0.5).unwrap();
        assert_eq!((half.width(), half.height()), (960, 540));
        let p = Point3::new(0.1, -0.2, 0.9);
        let a = cam.project(&p).unwrap();
        let b = half.project(&p).unwrap();
        assert!(((a.x + 0.5) * 0.5 - 0.5 - b.x).abs() < 1e-9);
        assert!(((a.y + 0.5) * 0.5 - 0.5 - b.y).abs() < 1e-9);
    }

    #[test]
    fn behind_and_folded_points_are_not_visible() {
        let cam = panoptic_like();
        let behind = cam.center() - cam.viewing_direction().into_inner();
        assert!(cam.project(&behind).is_none());
        // Far off axis (normalised radius 3) lies beyond this lens's monotonic radius.
        let c = Point3::new(3.0, 0.0, 1.0);
        assert!(cam.project_camera(&c).is_none());
        assert!(cam.valid_radius_squared().sqrt() > 1.2 && cam.valid_radius_squared() < 4.0);
    }
}
