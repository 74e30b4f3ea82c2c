//! The `image` fuzz target's body (see fuzz_targets/image.rs).

use crate::decode;

/// One input.
pub fn run(data: &[u8]) {
    // Large images are the decoders' own loops at length, and seconds a run: the fuzzer
    // explores headers and small images (the size limits are tests/untrusted.rs's).
    let dims = image::ImageReader::new(std::io::Cursor::new(data))
        .with_guessed_format()
        .ok()
        .and_then(|r| r.into_dimensions().ok());
    if dims.is_some_and(|(w, h)| u64::from(w) * u64::from(h) > 1 << 16) {
        return;
    }
    let Ok(img) = decode::image(data) else {
        return;
    };
    let grey = img.to_luma8();
    let (w, h) = grey.dimensions();
    if let Ok(m) = sdk::MatteView::u8(grey.as_raw(), w, h, w as usize) {
        let share = m.lit_share();
        assert!((0.0..=1.0).contains(&share), "{share}");
        let _ = m.sample(w as f32 / 2.0, h as f32 / 2.0);
    }
}
