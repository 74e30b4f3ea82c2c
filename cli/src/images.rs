//! Finding and decoding the per-camera image files the tool is pointed at.

use std::path::{Path, PathBuf};

use crate::CliResult;

pub const EXTENSIONS: [&str; 5] = ["png", "jpg", "jpeg", "pgm", "ppm"];

/// Refuses a file-name pattern that leaves the folder it is applied in (a leading `/` or
/// a `..` component): `flag` names the option in the message.
pub fn check_inside(flag: &str, pattern: &str) -> CliResult {
    Ok(pvhpose_cli::paths::check_inside(flag, pattern)?)
}

/// The file in `dir` for `camera`: its stem is `pattern` with `{camera}` replaced, and
/// its extension one of png, jpg, jpeg, pgm, ppm. `None` when there is none; an error
/// when there are several.
pub fn find(dir: &Path, pattern: &str, camera: &str) -> CliResult<Option<PathBuf>> {
    check_inside("the file pattern", pattern)?;
    let stem = pattern.replace("{camera}", camera);
    let found: Vec<PathBuf> = EXTENSIONS
        .iter()
        .flat_map(|e| [e.to_string(), e.to_uppercase()])
        .map(|e| dir.join(format!("{stem}.{e}")))
        // Whatever is there counts: a folder or FIFO by the name is refused when read,
        // not skipped as if the camera had no file.
        .filter(|p| std::fs::symlink_metadata(p).is_ok())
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

/// Reads and decodes an image file: a regular file under the SDK's cap on images
/// ([`pvhpose::files`]), no side over [`pvhpose::camera::MAX_IMAGE_SIDE`], whole (a
/// truncated JPEG, which decoders fill in with grey, is refused).
pub fn open(path: &Path) -> CliResult<image::DynamicImage> {
    let bytes = pvhpose::files::read(path, pvhpose::files::Limit::Image)?;
    pvhpose_cli::decode::image(&bytes).map_err(|e| format!("{}: {e}", path.display()).into())
}

/// Decode as 8-bit RGB.
pub fn rgb(path: &Path) -> CliResult<image::RgbImage> {
    Ok(open(path)?.to_rgb8())
}

/// Decode as 8-bit grey (a matte).
pub fn grey(path: &Path) -> CliResult<image::GrayImage> {
    Ok(open(path)?.to_luma8())
}

/// Encodes `img` as PNG and writes it through [`pvhpose::files::write`] (whole or not at
/// all, never through a link).
pub fn save_png<P>(img: &image::ImageBuffer<P, Vec<P::Subpixel>>, path: &Path) -> CliResult
where
    P: image::PixelWithColorType,
    [P::Subpixel]: image::EncodableLayout,
{
    let mut bytes = Vec::new();
    img.write_to(
        &mut std::io::Cursor::new(&mut bytes),
        image::ImageFormat::Png,
    )
    .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(pvhpose::files::write(path, &bytes)?)
}
