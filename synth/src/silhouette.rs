//! Anti-aliased silhouettes of bodies made of capsules (a segment swept by a sphere),
//! as a camera with lens distortion sees them.
//!
//! Per pixel, the ray through the pixel centre (distortion removed, from a table made
//! once per camera) is tested against each capsule whose projected bounding box holds
//! the pixel: the signed distance from the ray to the capsule surface, converted to
//! pixels at that depth, gives the pixel's coverage `clamp(0.5 - d_px, 0, 1)` (exact for
//! an edge that is straight across the pixel, a good first-order approximation
//! elsewhere).

use nalgebra::{Point2, Point3, Vector3};
use pvhpose::Camera;

/// A capsule: the points within `radius` of the segment `a`-`b` (world metres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capsule {
    /// One end of the axis.
    pub a: Point3<f64>,
    /// The other end.
    pub b: Point3<f64>,
    /// Radius, metres.
    pub radius: f64,
}

impl Capsule {
    /// Distance from point `p` to the capsule's axis segment.
    pub fn axis_distance(&self, p: &Point3<f64>) -> f64 {
        let ab = self.b - self.a;
        let len2 = ab.norm_squared();
        let t = if len2 > 0.0 {
            ((p - self.a).dot(&ab) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p - (self.a + ab * t)).norm()
    }

    /// True when `p` is inside the capsule.
    pub fn contains(&self, p: &Point3<f64>) -> bool {
        self.axis_distance(p) <= self.radius
    }
}

/// An ellipsoid: centre, three orthonormal axes (columns of `axes`) and the semi-axis
/// lengths along them (world metres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipsoid {
    /// Centre.
    pub center: Point3<f64>,
    /// Unit axes as columns.
    pub axes: nalgebra::Matrix3<f64>,
    /// Semi-axis lengths.
    pub radii: [f64; 3],
}

impl Ellipsoid {
    /// Normalised radius of `p`: < 1 inside, 1 on the surface.
    pub fn level(&self, p: &Point3<f64>) -> f64 {
        let q = self.axes.transpose() * (p - self.center);
        (0..3)
            .map(|i| (q[i] / self.radii[i]).powi(2))
            .sum::<f64>()
            .sqrt()
    }

    /// Approximate signed distance to the surface: the first-order estimate
    /// `(L - 1) / |grad L|` of the normalised radius `L` (exact for a sphere, and within
    /// a few per cent near the surface of the moderately elongated ellipsoids used here).
    pub fn signed_distance(&self, p: &Point3<f64>) -> f64 {
        first_order_distance(&(self.axes.transpose() * (p - self.center)), &self.radii)
    }

    /// A bounding radius.
    pub fn reach(&self) -> f64 {
        self.radii.iter().cloned().fold(0.0, f64::max)
    }
}

/// `(L - 1) / |grad L|` for a point `q` in an ellipsoid's own axes.
fn first_order_distance(q: &Vector3<f64>, radii: &[f64; 3]) -> f64 {
    let l = (0..3)
        .map(|i| (q[i] / radii[i]).powi(2))
        .sum::<f64>()
        .sqrt();
    let g = (0..3)
        .map(|i| (q[i] / (radii[i] * radii[i])).powi(2))
        .sum::<f64>()
        .sqrt();
    if l <= 1e-12 || g <= 1e-300 {
        // At the centre: as deep as the smallest semi-axis.
        return -radii.iter().cloned().fold(f64::INFINITY, f64::min);
    }
    (l - 1.0) / (g / l)
}

/// Per-camera table of undistorted ray directions in camera coordinates, one per pixel
/// centre, `(x, y, 1)` scaled to unit length; NaN where the lens model cannot be
/// inverted (such pixels are never covered).
#[derive(Clone, Debug)]
pub struct RayTable {
    width: u32,
    height: u32,
    dirs: Vec<[f32; 3]>,
}

impl RayTable {
    /// Build the table for `cam` (done once per camera: it inverts the lens per pixel).
    pub fn new(cam: &Camera) -> RayTable {
        let (w, h) = (cam.width(), cam.height());
        let mut dirs = Vec::with_capacity(w as usize * h as usize);
        for y in 0..h {
            for x in 0..w {
                // Pixels where the lens cannot be inverted see nothing (NaN).
                let d = match cam.pixel_to_ray(Point2::new(x as f64, y as f64)) {
                    Some(ray) => cam.rotation() * ray.direction.into_inner(),
                    None => Vector3::repeat(f64::NAN),
                };
                dirs.push([d.x as f32, d.y as f32, d.z as f32]);
            }
        }
        RayTable {
            width: w,
            height: h,
            dirs,
        }
    }
}

/// Distance between the ray `o + s d` (`s >= 0`, `d` unit) and the segment `a`-`b`,
/// and the ray parameter `s` at the closest approach.
fn ray_segment(
    o: &Vector3<f64>,
    d: &Vector3<f64>,
    a: &Vector3<f64>,
    b: &Vector3<f64>,
) -> (f64, f64) {
    let u = b - a;
    let w0 = o - a;
    let (aa, bb, cc) = (1.0, d.dot(&u), u.norm_squared());
    let (dd, ee) = (d.dot(&w0), u.dot(&w0));
    let denom = aa * cc - bb * bb;
    // Closest points on the infinite lines, then clamp the segment parameter and
    // re-solve the ray parameter.
    let mut t = if denom > 1e-12 * cc.max(1e-30) {
        ((aa * ee - bb * dd) / denom).clamp(0.0, 1.0)
    } else {
        0.0
    };
    if cc == 0.0 {
        t = 0.0;
    }
    let p = a + u * t;
    let mut s = (p - o).dot(d).max(0.0);
    // With s fixed, re-clamp t for the true closest segment point.
    if cc > 0.0 {
        let q = o + d * s;
        t = ((q - a).dot(&u) / cc).clamp(0.0, 1.0);
        s = ((a + u * t) - o).dot(d).max(0.0);
    }
    let q = o + d * s;
    ((q - (a + u * t)).norm(), s)
}

/// The pixel box (first and last column, first and last row) covering the projections
/// of the cubes of half-side `r` around the camera-frame `centres`, with a 2-pixel margin
/// and clipped to the image; the whole image when a corner cannot be projected, `None`
/// when the box misses the image.
fn pixel_box(
    cam: &Camera,
    centres: &[Vector3<f64>],
    r: f64,
    w: usize,
    h: usize,
) -> Option<(usize, usize, usize, usize)> {
    let (mut x0, mut y0, mut x1, mut y1) = (
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    );
    for c in centres {
        for dx in [-1.0, 1.0] {
            for dy in [-1.0, 1.0] {
                for dz in [-1.0, 1.0] {
                    let p = Point3::from(c + Vector3::new(dx, dy, dz) * r);
                    // A corner outside the lens model: scan the whole image.
                    let Some(px) = cam.project_camera(&p) else {
                        return Some((0, w - 1, 0, h - 1));
                    };
                    x0 = x0.min(px.x);
                    y0 = y0.min(px.y);
                    x1 = x1.max(px.x);
                    y1 = y1.max(px.y);
                }
            }
        }
    }
    let m = 2.0;
    if x1 < -m || y1 < -m || x0 > w as f64 + m || y0 > h as f64 + m {
        return None;
    }
    Some((
        (x0 - m).floor().max(0.0) as usize,
        ((x1 + m).ceil().max(0.0) as usize).min(w - 1),
        (y0 - m).floor().max(0.0) as usize,
        ((y1 + m).ceil().max(0.0) as usize).min(h - 1),
    ))
}

/// Raise `out` to the coverage `clamp(0.5 - d_px, 0, 1)` over the pixel box, where
/// `d_px(ray)` is the signed distance in pixels from a pixel's ray (camera frame, unit)
/// to the surface, or `None` where the ray misses. Covered pixels and pixels the lens
/// cannot invert are skipped.
fn cover(
    rays: &RayTable,
    out: &mut [f32],
    (xs, xe, ys, ye): (usize, usize, usize, usize),
    d_px: impl Fn(Vector3<f64>) -> Option<f64>,
) {
    let w = rays.width as usize;
    for y in ys..=ye {
        for x in xs..=xe {
            let i = y * w + x;
            if out[i] >= 1.0 {
                continue;
            }
            let r = rays.dirs[i];
            if !r[0].is_finite() {
                continue;
            }
            let Some(d) = d_px(Vector3::new(r[0] as f64, r[1] as f64, r[2] as f64)) else {
                continue;
            };
            let cov = (0.5 - d).clamp(0.0, 1.0) as f32;
            if cov > out[i] {
                out[i] = cov;
            }
        }
    }
}

/// Render the silhouette of `capsules` seen by `cam` into `out` (`width * height`
/// coverages in [0, 1], row-major). `rays` must be `cam`'s table.
pub fn render(cam: &Camera, rays: &RayTable, capsules: &[Capsule], out: &mut [f32]) {
    let (w, h) = (rays.width as usize, rays.height as usize);
    out.fill(0.0);
    if out.len() != w * h {
        return;
    }
    let f = cam.intrinsics().fx.min(cam.intrinsics().fy);
    let o = Vector3::zeros();
    for cap in capsules {
        let a = cam.world_to_camera(&cap.a).coords;
        let b = cam.world_to_camera(&cap.b).coords;
        if a.z <= cap.radius && b.z <= cap.radius {
            continue; // behind the camera
        }
        let Some(bbox) = pixel_box(cam, &[a, b], cap.radius, w, h) else {
            continue;
        };
        cover(rays, out, bbox, |d| {
            let (dist, s) = ray_segment(&o, &d, &a, &b);
            // Distance to the surface in pixels at the closest approach's depth.
            (s > 0.0).then(|| (dist - cap.radius) * f / (d * s).z.max(1e-6))
        });
    }
}

/// Add the silhouette of `e` to `out` (max with what is there), as [`render`] does for
/// capsules: coverage from the ray's closest approach to the surface, in pixels.
pub fn render_ellipsoid(cam: &Camera, rays: &RayTable, e: &Ellipsoid, out: &mut [f32]) {
    let (w, h) = (rays.width as usize, rays.height as usize);
    if out.len() != w * h {
        return;
    }
    let f = cam.intrinsics().fx.min(cam.intrinsics().fy);
    let c = cam.world_to_camera(&e.center).coords;
    let reach = e.reach();
    if c.z <= reach {
        return;
    }
    let Some(bbox) = pixel_box(cam, &[c], reach, w, h) else {
        return;
    };
    // The ellipsoid in camera coordinates, scaled to the unit sphere: q = S A^T (x - c).
    let a = cam.rotation().matrix() * e.axes;
    let inv = nalgebra::Matrix3::from_diagonal(&Vector3::new(
        1.0 / e.radii[0],
        1.0 / e.radii[1],
        1.0 / e.radii[2],
    )) * a.transpose();
    let o = inv * (-c);
    cover(rays, out, bbox, |ray| {
        // Closest approach to the centre in the unit-sphere frame, then the first-order
        // distance to the surface there, in metres, then pixels.
        let d = inv * ray;
        let t = (-o.dot(&d) / d.norm_squared()).max(0.0);
        let q = a.transpose() * (ray * t - c);
        Some(first_order_distance(&q, &e.radii) * f / (ray * t).z.max(1e-6))
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use pvhpose::{Distortion, Intrinsics};

    #[test]
    fn ray_segment_distance_by_hand() {
        let o = Vector3::zeros();
        let d = Vector3::z();
        // Segment parallel to x at distance 2 in y, crossing the ray's line at z = 5.
        let (dist, s) = ray_segment(
            &o,
            &d,
            &Vector3::new(-1.0, 2.0, 5.0),
            &Vector3::new(1.0, 2.0, 5.0),
        );
        assert!((dist - 2.0).abs() < 1e-12 && (s - 5.0).abs() < 1e-12);
        // Segment ending before the ray's line: closest to its end point.
        let (dist, _) = ray_segment(
            &o,
            &d,
            &Vector3::new(1.0, 0.0, 3.0),
            &Vector3::new(4.0, 0.0, 3.0),
        );
        assert!((dist - 1.0).abs() < 1e-12);
        // Behind the camera.
        let (_, s) = ray_segment(
            &o,
            &d,
            &Vector3::new(-1.0, 0.0, -3.0),
            &Vector3::new(1.0, 0.0, -3.0),
        );
        assert_eq!(s, 0.0);
    }

    /// Independent reference: 4x4 supersampled rays marched in 2 mm steps, each sample
    /// point tested for being inside the capsule. Slow, simple, shares no code with the
    /// renderer except the camera model.
    fn brute(cam: &Camera, cap: &Capsule) -> Vec<bool> {
        let (w, h) = (cam.width(), cam.height());
        let mut out = vec![false; (w * h) as usize];
        let centre = Point3::from((cap.a.coords + cap.b.coords) * 0.5);
        let dist = (centre - cam.center()).norm();
        let reach = (cap.b - cap.a).norm() * 0.5 + cap.radius;
        for y in 0..h {
            for x in 0..w {
                let mut hits = 0;
                for sy in 0..4 {
                    for sx in 0..4 {
                        let px = Point2::new(
                            x as f64 - 0.375 + sx as f64 * 0.25,
                            y as f64 - 0.375 + sy as f64 * 0.25,
                        );
                        let Some(ray) = cam.pixel_to_ray(px) else {
                            continue;
                        };
                        let mut s = dist - reach;
                        while s < dist + reach {
                            if cap.contains(&ray.at(s)) {
                                hits += 1;
                                break;
                            }
                            s += 0.002;
                        }
                    }
                }
                out[(y * w + x) as usize] = hits >= 8;
            }
        }
        out
    }

    #[test]
    fn capsule_silhouette_matches_brute_force() {
        let cam = Camera::look_at(
            "c",
            160,
            120,
            Intrinsics::new(150.0, 150.0, 79.5, 59.5),
            Distortion::from_opencv([-0.2, 0.05, 0.001, -0.001, 0.0]),
            Point3::new(2.5, -1.0, 1.4),
            Point3::new(0.0, 0.0, 1.0),
            Vector3::z(),
        )
        .unwrap();
        let cap = Capsule {
            a: Point3::new(-0.3, 0.1, 0.6),
            b: Point3::new(0.25, -0.05, 1.5),
            radius: 0.12,
        };
        let rays = RayTable::new(&cam);
        let mut m = vec![0.0; 160 * 120];
        render(&cam, &rays, &[cap], &mut m);
        let want = brute(&cam, &cap);
        let (mut inter, mut uni) = (0, 0);
        for (v, w) in m.iter().zip(&want) {
            let got = *v >= 0.5;
            inter += (got && *w) as usize;
            uni += (got || *w) as usize;
        }
        let iou = inter as f64 / uni as f64;
        assert!(uni > 500, "silhouette of {uni} pixels is too small to test");
        assert!(iou > 0.98, "IoU {iou}");
    }

    /// A sphere (a capsule with both ends together) seen by an undistorted pinhole:
    /// its silhouette is exactly the set of pixels whose ray makes an angle of at most
    /// asin(r / D) with the direction to the centre, computed here from K^-1 alone.
    #[test]
    fn sphere_silhouette_matches_its_analytic_projection() {
        let (w, h, f) = (200u32, 150u32, 180.0);
        let cam = Camera::look_at(
            "c",
            w,
            h,
            Intrinsics::new(f, f, 99.5, 74.5),
            Distortion::default(),
            Point3::new(0.0, -3.0, 1.2),
            Point3::new(0.3, 0.0, 1.0),
            Vector3::z(),
        )
        .unwrap();
        let centre = Point3::new(0.35, 0.1, 1.1);
        let r = 0.3;
        let cap = Capsule {
            a: centre,
            b: centre,
            radius: r,
        };
        let rays = RayTable::new(&cam);
        let mut m = vec![0.0; (w * h) as usize];
        render(&cam, &rays, &[cap], &mut m);
        let c = cam.world_to_camera(&centre).coords;
        let half = (r / c.norm()).asin();
        let (mut inter, mut uni) = (0, 0);
        for y in 0..h {
            for x in 0..w {
                let d = Vector3::new((x as f64 - 99.5) / f, (y as f64 - 74.5) / f, 1.0);
                let inside = d.normalize().dot(&c.normalize()).acos() <= half;
                let got = m[(y * w + x) as usize] >= 0.5;
                inter += (got && inside) as usize;
                uni += (got || inside) as usize;
            }
        }
        let iou = inter as f64 / uni as f64;
        assert!(uni > 800 && iou > 0.98, "IoU {iou} over {uni} pixels");
    }

    #[test]
    fn ellipsoid_silhouette_matches_brute_force() {
        let cam = Camera::look_at(
            "c",
            160,
            120,
            Intrinsics::new(150.0, 150.0, 79.5, 59.5),
            Distortion::from_opencv([-0.15, 0.03, 0.0, 0.0, 0.0]),
            Point3::new(2.0, -1.5, 1.3),
            Point3::new(0.0, 0.0, 1.0),
            Vector3::z(),
        )
        .unwrap();
        let axes = nalgebra::Rotation3::from_euler_angles(0.3, -0.2, 0.7).into_inner();
        let e = Ellipsoid {
            center: Point3::new(0.05, 0.0, 1.0),
            axes,
            radii: [0.25, 0.12, 0.4],
        };
        let rays = RayTable::new(&cam);
        let mut m = vec![0.0; 160 * 120];
        render_ellipsoid(&cam, &rays, &e, &mut m);
        let (mut inter, mut uni) = (0, 0);
        for y in 0..120 {
            for x in 0..160 {
                let ray = cam.pixel_to_ray(Point2::new(x as f64, y as f64)).unwrap();
                let d0 = (e.center - ray.origin).norm();
                let mut s = d0 - 0.5;
                let mut inside = false;
                while s < d0 + 0.5 {
                    if e.level(&ray.at(s)) <= 1.0 {
                        inside = true;
                        break;
                    }
                    s += 0.002;
                }
                let got = m[y * 160 + x] >= 0.5;
                inter += (got && inside) as usize;
                uni += (got || inside) as usize;
            }
        }
        let iou = inter as f64 / uni as f64;
        assert!(uni > 500 && iou > 0.97, "IoU {iou} over {uni} pixels");
    }
}
