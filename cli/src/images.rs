//! Finding and decoding the per-camera image files the tool is pointed at.

use std::path::{Path, PathBuf};

use crate::CliResult;

pub const EXTENSIONS: [&str; 5] = ["png", "jpg", "jpeg", "pgm", "ppm"];

/// The file in `dir` for `camera`: its stem is `pattern` with `{camera}` replaced, and
/// its extension one of png, jpg, jpeg, pgm, ppm. `None` when there is none; an error
/// when there are several.
pub fn find(dir: &Path, pattern: &str, camera: &str) -> CliResult<Option<PathBuf>> {
    let stem = pattern.replace("{camera}", camera);
    let found: Vec<PathBuf> = EXTENSIONS
        .iter()
        .flat_map(|e| [e.to_string(), e.to_uppercase()])
        .map(|e| dir.join(format!("{stem}.{e}")))
        .filter(|p| p.is_file())
        .collect();
    match found.len() {
        0 => Ok(None),
        1 => Ok(found.into_iter().next()),
        _ => Err(format!(
            "several files for camera `{camera}` in {}: {}",
            dir.display(),
            found
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )
        .into()),
    }
}

fn open(path: &Path) -> CliResult<image::DynamicImage> {
    image::open(path).map_err(|e| format!("{}: {e}", path.display()).into())
}

/// Decode as 8-bit RGB.
pub fn rgb(path: &Path) -> CliResult<image::RgbImage> {
    Ok(open(path)?.to_rgb8())
}

/// Decode as 8-bit grey (a matte).
pub fn grey(path: &Path) -> CliResult<image::GrayImage> {
    Ok(open(path)?.to_luma8())
}
