//! Decoding the image files the tool reads (frames, clean plates, mattes), from memory: the
//! one place their formats, size limits and completeness are checked (fuzzed by
//! `fuzz/fuzz_targets/image.rs`).

/// Decodes an encoded image held in memory (PNG, JPEG, PGM/PPM; told by content).
pub fn image(bytes: &[u8]) -> Result<image::DynamicImage, String> {
    let reader = image::ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| e.to_string())?;
    let format = reader
        .format()
        .ok_or("not an image this tool reads; expected PNG, JPEG, PGM or PPM".to_string())?;
    if format == image::ImageFormat::Jpeg && !jpeg_is_whole(bytes) {
        return Err(
            "a truncated JPEG (no end-of-image marker after its last scan); \
                    expected a whole file"
                .into(),
        );
    }
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(pvhpose::camera::MAX_IMAGE_SIDE);
    limits.max_image_height = Some(pvhpose::camera::MAX_IMAGE_SIDE);
    limits.max_alloc = Some(1 << 30);
    let mut reader = reader;
    reader.limits(limits);
    reader.decode().map_err(|e| e.to_string())
}

/// Whether a JPEG's last scan (`FF DA`) is followed by its end-of-image marker (`FF D9`).
/// A thumbnail's markers come before the main image's scan and do not count.
fn jpeg_is_whole(bytes: &[u8]) -> bool {
    let last = |m: [u8; 2]| bytes.windows(2).rposition(|w| w == m);
    match (last([0xFF, 0xDA]), last([0xFF, 0xD9])) {
        (Some(sos), Some(eoi)) => eoi > sos,
        _ => false,
    }
}
