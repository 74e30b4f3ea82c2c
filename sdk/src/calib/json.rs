//! pvhpose's own rig format: JSON that says its unit and up axis, so nothing about it
//! is guessed. Written by [`to_string`], read by [`parse`]; a rig written and read back
//! is identical bit for bit (numbers are printed shortest-round-trip).
//!
//! ```json
//! {
//!   "format": "pvhpose-rig",
//!   "version": 1,
//!   "unit": "m",
//!   "up": "+z",
//!   "capture_volume": { "min": [-2, -2, 0], "max": [2, 2, 2.5] },
//!   "cameras": [
//!     {
//!       "name": "c0", "width": 1920, "height": 1080,
//!       "K": [[1400, 0, 960], [0, 1400, 540], [0, 0, 1]],
//!       "dist": [0, 0, 0, 0, 0],
//!       "R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
//!       "t": [0, 0, 3]
//!     }
//!   ]
//! }
//! ```
//!
//! `unit` is `m`, `cm` or `mm` and applies to `t` and `capture_volume`; `dist` is OpenCV's
//! `k1 k2 p1 p2 k3`; `R`, `t` map world to camera (`x_c = R X_w + t`); `capture_volume`
//! is optional. `up` is one of `+x -x +y -y +z -z`.

use std::path::Path;

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::camera::{Camera, Distortion, Intrinsics};
use crate::error::{Error, Result};
use crate::rig::{Aabb, Axis, Rig, UpAxis};

use super::{json_error, LoadOptions, Unit};

/// The value of the `format` field.
pub const FORMAT: &str = "pvhpose-rig";
/// The only version this build reads and writes.
pub const VERSION: u32 = 1;

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    format: String,
    version: u32,
    unit: Unit,
    up: Axis,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    capture_volume: Option<Aabb>,
    cameras: Vec<Cam>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Cam {
    name: String,
    width: u32,
    height: u32,
    #[serde(rename = "K")]
    k: [[f64; 3]; 3],
    dist: [f64; 5],
    #[serde(rename = "R")]
    r: [[f64; 3]; 3],
    t: [f64; 3],
}

/// Parse pvhpose rig JSON. The file's `up` wins over `opts.up`.
pub fn parse(text: &str, path: &Path, _opts: &LoadOptions) -> Result<Rig> {
    let file: File = serde_json::from_str(text).map_err(|e| json_error(path, e))?;
    if file.format != FORMAT {
        return Err(Error::calib(
            path,
            format!("format `{}`; expected `{FORMAT}`", file.format),
        ));
    }
    if file.version != VERSION {
        return Err(Error::calib(
            path,
            format!(
                "version {}; this build reads version {VERSION}",
                file.version
            ),
        ));
    }
    let s = file.unit.to_metres();
    let mut cameras = Vec::with_capacity(file.cameras.len());
    for c in &file.cameras {
        if c.k[1][0] != 0.0 || c.k[2] != [0.0, 0.0, 1.0] {
            return Err(Error::camera(
                &c.name,
                "K",
                format!(
                    "{:?}; expected [[fx, skew, cx], [0, fy, cy], [0, 0, 1]]",
                    c.k
                ),
            ));
        }
        let k = Intrinsics {
            fx: c.k[0][0],
            fy: c.k[1][1],
            cx: c.k[0][2],
            cy: c.k[1][2],
            skew: c.k[0][1],
        };
        let r = Matrix3::from_fn(|i, j| c.r[i][j]);
        let t = Vector3::from(c.t);
        let t = if s == 1.0 { t } else { t * s };
        cameras.push(Camera::new(
            c.name.clone(),
            c.width,
            c.height,
            k,
            Distortion::from_opencv(c.dist),
            r,
            t,
        )?);
    }
    let rig = Rig::new(cameras, UpAxis::Declared(file.up))?;
    match file.capture_volume {
        Some(v) if s == 1.0 => rig.with_capture_volume(v),
        Some(v) => rig.with_capture_volume(Aabb {
            min: v.min.map(|x| x * s),
            max: v.max.map(|x| x * s),
        }),
        None => Ok(rig),
    }
}

/// Write a rig as pvhpose rig JSON, in metres.
pub fn to_string(rig: &Rig) -> String {
    let file = File {
        format: FORMAT.into(),
        version: VERSION,
        unit: Unit::Metre,
        up: rig.up(),
        capture_volume: rig.declared_capture_volume(),
        cameras: rig
            .cameras()
            .iter()
            .map(|c| {
                let k = c.intrinsics();
                let r = c.rotation().matrix();
                Cam {
                    name: c.name().into(),
                    width: c.width(),
                    height: c.height(),
                    k: [[k.fx, k.skew, k.cx], [0.0, k.fy, k.cy], [0.0, 0.0, 1.0]],
                    dist: c.distortion().to_opencv(),
                    r: [0, 1, 2].map(|i| [r[(i, 0)], r[(i, 1)], r[(i, 2)]]),
                    t: [c.translation().x, c.translation().y, c.translation().z],
                }
            })
            .collect(),
    };
    // Serialising plain numbers and strings into a String cannot fail.
    serde_json::to_string_pretty(&file).unwrap_or_default()
}

/// Write a rig to `path` as pvhpose rig JSON.
pub fn save(rig: &Rig, path: impl AsRef<Path>) -> Result<()> {
    let path = path.as_ref();
    crate::files::write(path, (to_string(rig) + "\n").as_bytes())
}
