//! Fitting a calibration to the images (or mattes) actually given: integrators often
//! have images for only some of the calibrated cameras, and often downscaled copies of
//! them (Panoptic's HD calibration with quarter-size frames, say). The rig for such a
//! frame has the cameras that have an image, in the order given, each resized to its
//! image, so mattes and PVHs line up pixel for pixel; an image that is no scaled copy of
//! its camera's (another aspect ratio: cropped, rotated, another camera's) is refused
//! rather than silently mis-projected.

use crate::camera::Camera;
use crate::error::{Error, Result};
use crate::rig::{Rig, UpAxis};

/// Whether a `w x h` image is a `cw x ch` camera's image scaled by one factor and rounded
/// to whole pixels, as resizing tools do: one side follows from the other at the camera's
/// aspect ratio, to the nearest pixel (120x68 of 480x270: 67.5 rounded). A size within
/// 1 % of the camera's on both sides is no resize but a crop or another camera (479x269
/// or 479x270 of 480x270), and is refused.
fn is_scaled_copy(cw: u32, ch: u32, w: u32, h: u32) -> bool {
    let (cw, ch, w, h) = (cw as f64, ch as f64, w as f64, h as f64);
    let follows = (w * ch / cw).round() == h || (h * cw / ch).round() == w;
    let resized = (w / cw - 1.0).abs() >= 0.01 || (h / ch - 1.0).abs() >= 0.01;
    follows && resized
}

impl Camera {
    /// This camera for an image of `width x height`: itself at its calibrated size, the
    /// camera resized to the image ([`Camera::resized_to`]) when the image is a scaled
    /// copy (one factor for both sides, rounded to whole pixels: 480x270 of 1920x1080,
    /// 333x250 of 1000x750), else [`Error::InvalidImage`] naming the camera, the size found
    /// and the sizes expected (a 479x270 image of a 480x270 camera is cropped, not scaled).
    pub fn fit_to_image(&self, width: u32, height: u32) -> Result<Camera> {
        let (cw, ch) = (self.width(), self.height());
        if (width, height) == (cw, ch) {
            return Ok(self.clone());
        }
        if width == 0 || height == 0 || !is_scaled_copy(cw, ch, width, height) {
            let copies: Vec<String> = [2, 3, 4]
                .iter()
                .map(|&d| {
                    let at = |v: u32| (v as f64 / d as f64).round() as u32;
                    (at(cw), at(ch))
                })
                .filter(|&(w, h)| w > 0 && h > 0 && is_scaled_copy(cw, ch, w, h))
                .map(|(w, h)| format!("{w}x{h}"))
                .collect();
            return Err(Error::InvalidImage {
                camera: self.name().to_string(),
                problem: format!(
                    "{width}x{height} is neither the calibrated {cw}x{ch} nor a scaled copy of it \
                     (aspect ratio {:.4}, the camera's {:.4}); expected {cw}x{ch}, or a copy \
                     scaled by one factor with both sides rounded to the nearest pixel ({})",
                    width as f64 / height.max(1) as f64,
                    cw as f64 / ch as f64,
                    if copies.is_empty() {
                        "none at 1/2, 1/3, 1/4".to_string()
                    } else {
                        copies.join(", ")
                    }
                ),
            });
        }
        self.resized_to(width, height)
    }
}

impl Rig {
    /// The rig for the images (or mattes) given, as `(camera name, width, height)`: the
    /// named cameras only, in the order given (the order the mattes will come in), each
    /// fitted to its image's size ([`Camera::fit_to_image`]), with the same up axis. A
    /// declared capture volume is kept (and must still be seen by a camera); without one,
    /// [`Rig::capture_volume`] estimates it from the cameras present.
    pub fn fit_to_images<S: AsRef<str>>(&self, images: &[(S, u32, u32)]) -> Result<Rig> {
        if images.is_empty() {
            return Err(Error::InvalidRig(format!(
                "no images; expected the image size of at least one of {}",
                self.names().join(", ")
            )));
        }
        let mut cams = Vec::with_capacity(images.len());
        for (name, w, h) in images {
            let name = name.as_ref();
            let cam = self.camera(name).ok_or_else(|| {
                Error::InvalidRig(format!(
                    "no camera named `{name}`; the rig has {}",
                    self.names().join(", ")
                ))
            })?;
            cams.push(cam.fit_to_image(*w, *h)?);
        }
        let rig = Rig::new(cams, UpAxis::Declared(self.up()))?;
        match self.declared_capture_volume() {
            Some(v) => rig.with_capture_volume(v),
            None => Ok(rig),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{Distortion, Intrinsics};
    use crate::rig::{Aabb, Axis};
    use nalgebra::{Point2, Point3, Vector3};

    /// A 1920x1080 camera with distortion, 4 m from the origin.
    fn hd(name: &str, azimuth: f64) -> Camera {
        let eye = Point3::new(4.0 * azimuth.cos(), 4.0 * azimuth.sin(), 2.0);
        let base = Camera::look_at(
            name,
            1920,
            1080,
            Intrinsics::new(1400.0, 1395.0, 955.3, 541.7),
            Distortion::default(),
            eye,
            Point3::new(0.0, 0.0, 1.0),
            Vector3::z(),
        )
        .unwrap();
        Camera::new(
            name,
            1920,
            1080,
            *base.intrinsics(),
            Distortion {
                k1: -0.2,
                k2: 0.05,
                p1: 1e-3,
                p2: -5e-4,
                k3: 0.0,
            },
            *base.rotation().matrix(),
            *base.translation(),
        )
        .unwrap()
    }

    fn rig() -> Rig {
        let cams = (0..4)
            .map(|i| hd(&format!("c{i}"), i as f64 * 1.57))
            .collect();
        Rig::new(cams, UpAxis::Infer).unwrap()
    }

    #[test]
    fn a_scaled_copy_is_fitted_pixel_for_pixel() {
        let cam = hd("c0", 0.3);
        // Quarter size: a world point lands where the full image's pixel centres map
        // to, (u + 0.5) * s - 0.5.
        let q = cam.fit_to_image(480, 270).unwrap();
        assert_eq!((q.width(), q.height()), (480, 270));
        for p in [Point3::new(0.0, 0.0, 1.0), Point3::new(0.4, -0.3, 1.7)] {
            let full = cam.project(&p).unwrap();
            let small = q.project(&p).unwrap();
            let expect = full.map(|v| (v + 0.5) * 0.25 - 0.5);
            assert!((small - expect).norm() < 1e-9, "{small} vs {expect}");
        }
        // Its own size: the camera itself; a rounded factor (1/3: 640x360) and an
        // up-scaled copy are scaled copies too.
        assert_eq!(cam.fit_to_image(1920, 1080).unwrap(), cam);
        assert!(cam.fit_to_image(640, 360).is_ok());
        assert!(cam.fit_to_image(3840, 2160).is_ok());
        // 1000x750 at 1/3 rounds to 333x250.
        let odd = Camera::new(
            "odd",
            1000,
            750,
            Intrinsics::new(800.0, 800.0, 499.5, 374.5),
            Distortion::default(),
            nalgebra::Matrix3::identity(),
            Vector3::new(0.0, 0.0, 3.0),
        )
        .unwrap();
        let f = odd.fit_to_image(333, 250).unwrap();
        let c = f.project(&Point3::new(0.0, 0.0, 0.0)).unwrap();
        assert!((c - Point2::new(166.0, 124.5)).norm() < 1e-9, "{c}");
    }

    #[test]
    fn another_aspect_ratio_is_refused_naming_camera_and_sizes() {
        let cam = hd("hd_00_03", 0.3);
        let e = cam.fit_to_image(1080, 1920).unwrap_err();
        assert!(matches!(&e, Error::InvalidImage { camera, .. } if camera == "hd_00_03"));
        let msg = e.to_string();
        assert!(msg.contains("camera `hd_00_03`"), "{msg}");
        assert!(
            msg.contains("1080x1920") && msg.contains("1920x1080"),
            "{msg}"
        );
        // One pixel off is a crop, not a scaled copy.
        let q = cam.fit_to_image(480, 270).unwrap();
        let e = q.fit_to_image(479, 270).unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("479x270") && msg.contains("480x270"), "{msg}");
        assert!(msg.contains("240x135, 160x90, 120x68"), "{msg}");
        // The old rule took 479x269 (the height at that width, 269.4, rounded) for a copy.
        assert!(q.fit_to_image(479, 269).is_err());
        for (w, h) in [(240, 135), (160, 90), (120, 68)] {
            assert!(q.fit_to_image(w, h).is_ok(), "{w}x{h}");
        }
        assert!(q.fit_to_image(480, 271).is_err());
        assert!(q.fit_to_image(0, 0).is_err());
        assert!(q.fit_to_image(480, 0).is_err());
    }

    #[test]
    fn a_rig_is_fitted_to_the_cameras_present_in_the_order_given() {
        let full = rig();
        let fitted = full
            .fit_to_images(&[("c2", 480, 270), ("c0", 1920, 1080)])
            .unwrap();
        assert_eq!(fitted.names(), vec!["c2", "c0"]);
        assert_eq!(fitted.up(), full.up());
        assert_eq!(
            fitted.cameras()[0],
            full.cameras()[2].resized(0.25).unwrap()
        );
        assert_eq!(&fitted.cameras()[1], &full.cameras()[0]);
        // No declared volume: estimated from the cameras present, as for any rig.
        assert_eq!(fitted.declared_capture_volume(), None);
        // A declared one is kept.
        let vol = Aabb {
            min: [-1.0, -1.0, 0.0],
            max: [1.0, 1.0, 2.0],
        };
        let declared = full.clone().with_capture_volume(vol).unwrap();
        let fitted = declared.fit_to_images(&[("c1", 960, 540)]).unwrap();
        assert_eq!(fitted.declared_capture_volume(), Some(vol));
        assert_eq!(fitted.capture_volume(), vol);
        assert_eq!(fitted.up(), Axis::PosZ);
    }

    #[test]
    fn a_rig_refuses_unknown_cameras_bad_sizes_and_nothing() {
        let full = rig();
        let e = full.fit_to_images(&[("c0", 480, 270), ("nope", 480, 270)]);
        let msg = e.unwrap_err().to_string();
        assert!(
            msg.contains("no camera named `nope`") && msg.contains("c0, c1"),
            "{msg}"
        );
        let e = full.fit_to_images(&[("c0", 480, 270), ("c3", 479, 270)]);
        let msg = e.unwrap_err().to_string();
        assert!(
            msg.contains("camera `c3`") && msg.contains("479x270"),
            "{msg}"
        );
        let e = full.fit_to_images(&[("c0", 480, 270), ("c0", 480, 270)]);
        assert!(e.unwrap_err().to_string().contains("duplicate"));
        let none: &[(&str, u32, u32)] = &[];
        let msg = full.fit_to_images(none).unwrap_err().to_string();
        assert!(msg.contains("no images"), "{msg}");
    }
}
