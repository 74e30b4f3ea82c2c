//! CMU Panoptic Studio calibration (`calibration_<sequence>.json`): per camera `name`
//! (`PP_NN`, panel and node), `type` (`vga`, `hd`, `kinect-color`), `resolution`
//! `[w, h]`, `K` (3x3), `distCoef` (OpenCV k1 k2 p1 p2 k3), `R` (3x3) and `t` (3x1) in
//! centimetres, world-to-camera. Cameras are named `<type>_<name>` (`hd_00_03`) as the
//! dataset names its image files. The Panoptic world has -y up (gravity along +y).

use std::path::Path;

use nalgebra::{Matrix3, Vector3};
use serde::Deserialize;

use crate::camera::{Camera, Distortion, Intrinsics};
use crate::error::{Error, Result};
use crate::rig::{Rig, UpAxis};

use super::{json_error, LoadOptions};

#[derive(Deserialize)]
struct File {
    cameras: Vec<Cam>,
}

#[derive(Deserialize)]
struct Cam {
    name: String,
    #[serde(rename = "type")]
    kind: String,
    resolution: [u32; 2],
    #[serde(rename = "K")]
    k: [[f64; 3]; 3],
    #[serde(rename = "distCoef")]
    dist: Vec<f64>,
    #[serde(rename = "R")]
    r: [[f64; 3]; 3],
    t: [[f64; 1]; 3],
}

/// Parse Panoptic calibration JSON. Loads the cameras of `opts.panoptic_type` (default
/// `hd`).
pub fn parse(text: &str, path: &Path, opts: &LoadOptions) -> Result<Rig> {
    let file: File = serde_json::from_str(text).map_err(|e| json_error(path, e))?;
    let kind = opts.panoptic_type.as_deref().unwrap_or("hd");
    let mut cameras = Vec::new();
    for c in file.cameras.iter().filter(|c| c.kind == kind) {
        let name = format!("{}_{}", c.kind, c.name);
        let d = match c.dist.len() {
            5 => [c.dist[0], c.dist[1], c.dist[2], c.dist[3], c.dist[4]],
            4 => [c.dist[0], c.dist[1], c.dist[2], c.dist[3], 0.0],
            n => {
                return Err(Error::camera(
                    &name,
                    "distCoef",
                    format!("{n} coefficients; expected 4 or 5 (k1 k2 p1 p2 [k3])"),
                ))
            }
        };
        if c.k[1][0] != 0.0 || c.k[2] != [0.0, 0.0, 1.0] {
            return Err(Error::camera(
                &name,
                "K",
                format!(
                    "{:?}; expected an upper-triangular camera matrix with last row [0, 0, 1]",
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
        let r = Matrix3::from_row_slice(&[
            c.r[0][0], c.r[0][1], c.r[0][2], c.r[1][0], c.r[1][1], c.r[1][2], c.r[2][0], c.r[2][1],
            c.r[2][2],
        ]);
        let t = Vector3::new(c.t[0][0], c.t[1][0], c.t[2][0]) * 0.01;
        cameras.push(Camera::new(
            name,
            c.resolution[0],
            c.resolution[1],
            k,
            Distortion::from_opencv(d),
            r,
            t,
        )?);
    }
    if cameras.is_empty() {
        let mut kinds: Vec<&str> = file.cameras.iter().map(|c| c.kind.as_str()).collect();
        kinds.sort_unstable();
        kinds.dedup();
        return Err(Error::calib(
            path,
            format!(
                "no cameras of type `{kind}`; the file has types [{}]",
                kinds.join(", ")
            ),
        ));
    }
    let up = match opts.up {
        UpAxis::Infer => UpAxis::Declared(crate::rig::Axis::NegY),
        declared => declared,
    };
    Rig::new(cameras, up)
}
