//! Calibration files -> [`Rig`]. One module per format; each converts to metres and
//! to pvhpose's camera convention (OpenCV, world-to-camera), and every camera passes
//! [`Camera::new`]'s validation.
//!
//! | format | module | units in the file |
//! |---|---|---|
//! | CMU Panoptic `calibration_*.json` | [`panoptic`] | centimetres |
//! | TotalCapture `calibration.cal` | [`totalcapture`] | declared by the caller (default metres) |
//! | pvhpose rig JSON | [`json`] | declared in the file |

use std::path::Path;

use crate::error::{Error, Result};
use crate::rig::{Rig, UpAxis};

pub mod json;
pub mod panoptic;
pub mod totalcapture;

#[cfg(doc)]
use crate::camera::Camera;

/// A length unit used by a calibration file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Unit {
    /// metres
    #[serde(rename = "m")]
    Metre,
    /// centimetres
    #[serde(rename = "cm")]
    Centimetre,
    /// millimetres
    #[serde(rename = "mm")]
    Millimetre,
}

impl Unit {
    /// Metres per unit.
    pub fn to_metres(self) -> f64 {
        match self {
            Unit::Metre => 1.0,
            Unit::Centimetre => 0.01,
            Unit::Millimetre => 0.001,
        }
    }
}

impl std::str::FromStr for Unit {
    type Err = Error;
    fn from_str(s: &str) -> Result<Unit> {
        match s.trim() {
            "m" => Ok(Unit::Metre),
            "cm" => Ok(Unit::Centimetre),
            "mm" => Ok(Unit::Millimetre),
            other => Err(Error::arg(
                "unit",
                format!("`{other}`; expected m, cm or mm"),
            )),
        }
    }
}

/// The calibration formats pvhpose reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// CMU Panoptic Studio JSON.
    Panoptic,
    /// TotalCapture `calibration.cal` text.
    TotalCapture,
    /// pvhpose's own rig JSON.
    Pvhpose,
}

/// Options shared by the loaders. Formats that fix a value ignore it (Panoptic is
/// always centimetres).
#[derive(Clone, Debug, Default)]
pub struct LoadOptions {
    /// How to decide the world's up axis when the file does not say.
    pub up: UpAxis,
    /// Length unit of the file when the format does not fix one (TotalCapture).
    pub unit: Option<Unit>,
    /// Panoptic: which sensor type to load (`hd` by default; also `vga`, `kinect-color`).
    pub panoptic_type: Option<String>,
}

/// Read `path`, recognising its format from its content.
pub fn load(path: impl AsRef<Path>, opts: &LoadOptions) -> Result<Rig> {
    let path = path.as_ref();
    let text = crate::files::read_to_string(path, crate::files::Limit::Calibration)?;
    parse(&text, path, opts)
}

/// Parse calibration text; `path` is used in messages only.
pub fn parse(text: &str, path: &Path, opts: &LoadOptions) -> Result<Rig> {
    match detect(text) {
        Some(Format::Panoptic) => panoptic::parse(text, path, opts),
        Some(Format::Pvhpose) => json::parse(text, path, opts),
        Some(Format::TotalCapture) => totalcapture::parse(text, path, opts),
        None => Err(Error::calib(
            path,
            "not a calibration format pvhpose knows; expected CMU Panoptic JSON (a `cameras` \
             list with K, distCoef, R, t), pvhpose rig JSON (`\"format\": \"pvhpose-rig\"`) or \
             TotalCapture text (first line `num_cameras distortion_order`)",
        )),
    }
}

/// Guess a calibration text's format from its first characters.
pub fn detect(text: &str) -> Option<Format> {
    let t = text.trim_start();
    if t.starts_with('{') {
        if t.contains("\"pvhpose-rig\"") {
            Some(Format::Pvhpose)
        } else if t.contains("\"distCoef\"") || t.contains("\"calibDataSource\"") {
            Some(Format::Panoptic)
        } else {
            None
        }
    } else {
        let first = t
            .lines()
            .map(str::trim)
            .find(|l| !l.is_empty() && !l.starts_with('#'))?;
        let n: Vec<&str> = first.split_whitespace().collect();
        (n.len() == 2 && n.iter().all(|w| w.parse::<u32>().is_ok())).then_some(Format::TotalCapture)
    }
}

/// Turn a serde_json error into a located calibration error.
pub(crate) fn json_error(path: &Path, e: serde_json::Error) -> Error {
    Error::calib(
        path,
        format!("line {}, column {}: {e}", e.line(), e.column()),
    )
}
