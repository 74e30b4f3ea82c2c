//! The `calibration` fuzz target's body (see fuzz_targets/calibration.rs).

use sdk::calib::{self, LoadOptions, Unit};
use std::path::Path;

/// One input.
pub fn run(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let (unit, kind) = match data.first().map(|b| b % 4) {
        Some(1) => (Some(Unit::Millimetre), None),
        Some(2) => (Some(Unit::Centimetre), Some("vga".to_string())),
        Some(3) => (Some(Unit::Metre), Some("kinect-color".to_string())),
        _ => (None, None),
    };
    let opts = LoadOptions {
        unit,
        panoptic_type: kind,
        ..Default::default()
    };
    if let Ok(rig) = calib::parse(text, Path::new("fuzz"), &opts) {
        let again = calib::json::to_string(&rig);
        let back = calib::parse(&again, Path::new("again"), &LoadOptions::default())
            .expect("a rig pvhpose wrote reads back");
        assert_eq!(back.len(), rig.len());
        let _ = rig.capture_volume();
    }
}
