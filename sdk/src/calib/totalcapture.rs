//! TotalCapture `calibration.cal` text. Whitespace-separated numbers:
//!
//! ```text
//! num_cameras distortion_order
//! # then, per camera:
//! min_row max_row min_col max_col      image bounds, inclusive pixel indices
//! fx fy cx cy                          pixels
//! d1 .. d_order                        radial distortion k1 (k2, k3), OpenCV meaning
//! r11 r12 r13                          world-to-camera rotation, row-major
//! r21 r22 r23
//! r31 r32 r33
//! tx ty tz                             world-to-camera translation
//! ```
//!
//! Bounds that do not start at 0 describe a crop of the sensor: the principal point is
//! moved by `(min_col, min_row)` so that pixel (0, 0) is the crop's first pixel.
//!
//! The format does not state a length unit: [`LoadOptions::unit`] gives it (metres by
//! default). Cameras are named `cam1`, `cam2`, ... in file order. Lines starting with
//! `#` are comments.

use std::path::Path;

use nalgebra::{Matrix3, Vector3};

use crate::camera::{Camera, Distortion, Intrinsics};
use crate::error::{Error, Result};
use crate::rig::Rig;

use super::{LoadOptions, Unit};

struct Lines<'a> {
    path: &'a Path,
    iter: std::iter::Enumerate<std::str::Lines<'a>>,
}

impl<'a> Lines<'a> {
    /// The next non-comment line as numbers, exactly `n` of them.
    fn numbers(&mut self, n: usize, what: &str) -> Result<(usize, Vec<f64>)> {
        loop {
            let Some((i, line)) = self.iter.next() else {
                return Err(Error::calib(
                    self.path,
                    format!("ended early: expected {what} ({n} numbers)"),
                ));
            };
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let vals: std::result::Result<Vec<f64>, _> =
                line.split_whitespace().map(str::parse::<f64>).collect();
            let vals = vals.map_err(|e| {
                Error::calib(
                    self.path,
                    format!(
                        "line {}: `{line}`: {e}; expected {what} ({n} numbers)",
                        i + 1
                    ),
                )
            })?;
            if vals.len() != n {
                return Err(Error::calib(
                    self.path,
                    format!(
                        "line {}: {} numbers; expected {what} ({n} numbers)",
                        i + 1,
                        vals.len()
                    ),
                ));
            }
            return Ok((i + 1, vals));
        }
    }
}

/// Parse TotalCapture calibration text.
pub fn parse(text: &str, path: &Path, opts: &LoadOptions) -> Result<Rig> {
    let mut lines = Lines {
        path,
        iter: text.lines().enumerate(),
    };
    let (_, head) = lines.numbers(2, "the header `num_cameras distortion_order`")?;
    let (n, order) = (head[0], head[1]);
    let most = crate::rig::MAX_CAMERAS;
    if n.fract() != 0.0 || !(1.0..=most as f64).contains(&n) {
        return Err(Error::calib(
            path,
            format!("line 1: {n} cameras; expected a whole number from 1 to {most}"),
        ));
    }
    if order.fract() != 0.0 || !(0.0..=3.0).contains(&order) {
        return Err(Error::calib(
            path,
            format!("line 1: distortion order {order}; expected 0, 1, 2 or 3 radial terms"),
        ));
    }
    let (n, order) = (n as usize, order as usize);
    let scale = opts.unit.unwrap_or(Unit::Metre).to_metres();
    let mut cameras = Vec::with_capacity(n);
    for c in 0..n {
        let name = format!("cam{}", c + 1);
        let (line, b) = lines.numbers(
            4,
            &format!("{name} image bounds `min_row max_row min_col max_col`"),
        )?;
        let height = b[1] - b[0] + 1.0;
        let width = b[3] - b[2] + 1.0;
        if b.iter().any(|v| v.fract() != 0.0) || width < 1.0 || height < 1.0 {
            return Err(Error::calib(
                path,
                format!(
                    "line {line}: {name} image bounds {b:?}; expected whole pixel indices with \
                     max >= min"
                ),
            ));
        }
        if width > u32::MAX as f64 || height > u32::MAX as f64 {
            return Err(Error::camera(
                &name,
                "width",
                format!("{width}x{height} pixels is too large"),
            ));
        }
        let (_, k) = lines.numbers(4, &format!("{name} intrinsics `fx fy cx cy`"))?;
        let d = if order > 0 {
            lines
                .numbers(order, &format!("{name} distortion ({order} radial terms)"))?
                .1
        } else {
            Vec::new()
        };
        let mut r = [0.0; 9];
        for row in 0..3 {
            let (_, v) = lines.numbers(3, &format!("{name} rotation row {}", row + 1))?;
            r[row * 3..row * 3 + 3].copy_from_slice(&v);
        }
        let (_, t) = lines.numbers(3, &format!("{name} translation `tx ty tz`"))?;
        let dist = Distortion {
            k1: d.first().copied().unwrap_or(0.0),
            k2: d.get(1).copied().unwrap_or(0.0),
            k3: d.get(2).copied().unwrap_or(0.0),
            p1: 0.0,
            p2: 0.0,
        };
        cameras.push(Camera::new(
            name,
            width as u32,
            height as u32,
            Intrinsics::new(k[0], k[1], k[2] - b[2], k[3] - b[0]),
            dist,
            Matrix3::from_row_slice(&r),
            Vector3::new(t[0], t[1], t[2]) * scale,
        )?);
    }
    if let Some((i, extra)) = lines
        .iter
        .find(|(_, l)| !l.trim().is_empty() && !l.trim().starts_with('#'))
    {
        return Err(Error::calib(
            path,
            format!(
                "line {}: `{}` after the last of {n} cameras; expected the end of the file",
                i + 1,
                extra.trim()
            ),
        ));
    }
    Rig::new(cameras, opts.up)
}
