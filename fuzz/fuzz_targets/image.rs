//! Image files into mattes, as `pvhpose run` and `pvhpose pvh` read them: decoded by the
//! CLI's one decoder (cli/src/decode.rs: PNG, JPEG, PGM/PPM, size limits, truncation), as
//! grey into a matte, screened as the engine screens each view.
#![no_main]

extern crate sdk as pvhpose;

use libfuzzer_sys::fuzz_target;

#[path = "../../cli/src/decode.rs"]
mod decode;

fuzz_target!(|data: &[u8]| {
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
});
