//! Background subtraction on real frames: CMU Panoptic Studio 150821_dance1, frame 0
//! (the empty dome) as the clean plate and frame 285 (one dancer), HD cameras
//! downscaled to 480x270 in tests/data/panoptic (see CREDITS.md there for the source,
//! the terms and the known bad views).
//!
//! Measured with the default options (480x270 fixtures): every view with a real plate
//! marks 3.0-7.5% of its pixels foreground (the dancer, and in some views a person
//! moving behind the open door at the back of the dome, which is a real change); the
//! background elsewhere is exactly 0. Views 00_08 and 00_29 have a uniform green
//! stand-in image for frame 0, not a plate: their matte is 1 everywhere.

use std::path::PathBuf;

use pvhpose::background::{
    BackgroundOptions, BackgroundStats, BackgroundSubtractor, CleanPlate, RgbImage,
};
use pvhpose::Matte;

/// Every HD view with images (00_23 has none).
const VIEWS: [&str; 29] = [
    "00_00", "00_01", "00_02", "00_03", "00_04", "00_05", "00_06", "00_07", "00_08", "00_09",
    "00_10", "00_11", "00_12", "00_13", "00_14", "00_15", "00_16", "00_17", "00_18", "00_19",
    "00_20", "00_21", "00_22", "00_24", "00_25", "00_26", "00_27", "00_28", "00_29",
];
/// Views whose frame-0 file is a uniform stand-in image instead of a clean plate.
const NO_PLATE: [&str; 2] = ["00_08", "00_29"];

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("data/panoptic")
        .join(name)
}

fn load(name: &str) -> image::RgbImage {
    let path = fixture(name);
    image::open(&path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgb8()
}

fn plate(view: &str) -> CleanPlate {
    let img = load(&format!("hd_{view}_frame0.jpg"));
    let (w, h) = img.dimensions();
    CleanPlate::new(view, RgbImage::packed(img.as_raw(), w, h)).unwrap()
}

fn frame(view: &str) -> image::RgbImage {
    load(&format!("hd_{view}_frame285.jpg"))
}

fn subtract(
    sub: &mut BackgroundSubtractor,
    plate: &CleanPlate,
    img: &image::RgbImage,
) -> (Matte, BackgroundStats) {
    let (w, h) = img.dimensions();
    sub.subtract_matte(plate, RgbImage::packed(img.as_raw(), w, h))
        .unwrap()
}

fn mean_rows(m: &Matte, rows: std::ops::Range<u32>) -> f32 {
    let w = m.width() as usize;
    let s = &m.data()[rows.start as usize * w..rows.end as usize * w];
    s.iter().sum::<f32>() / s.len() as f32
}

/// Intersection over union of the pixels above 0.5.
fn iou(a: &Matte, b: &Matte) -> f32 {
    let (mut i, mut u) = (0usize, 0usize);
    for (&x, &y) in a.data().iter().zip(b.data()) {
        let (x, y) = (x > 0.5, y > 0.5);
        i += (x && y) as usize;
        u += (x || y) as usize;
    }
    i as f32 / u.max(1) as f32
}

#[test]
fn good_views_give_a_clean_silhouette() {
    let mut sub = BackgroundSubtractor::new(BackgroundOptions::default()).unwrap();
    // Points on the dancer's torso and hips (480x270 pixels), checked by eye.
    let cases = [
        ("00_00", [(190, 175), (185, 200), (200, 150)]),
        ("00_03", [(290, 170), (285, 200), (275, 140)]),
        ("00_12", [(280, 160), (275, 200), (285, 120)]),
    ];
    for (view, points) in cases {
        let (m, stats) = subtract(&mut sub, &plate(view), &frame(view));
        assert_eq!((m.width(), m.height()), (480, 270));
        // The dome's exposure dropped by about 1% between the two frames.
        assert!(
            (0.97..=1.0).contains(&stats.exposure_gain),
            "{view}: {stats:?}"
        );
        for (x, y) in points {
            let v = m.data()[y * 480 + x];
            assert!(v > 0.95, "{view}: matte at the dancer ({x}, {y}) is {v}");
        }
        // The dancer is in the lower two thirds; the top rows are wall.
        let top = mean_rows(&m, 0..40);
        assert!(top < 1e-3, "{view}: top rows mean {top}");
        let above = m.data()[..480 * 40].iter().filter(|&&v| v > 0.5).count();
        assert_eq!(above, 0, "{view}: foreground pixels in the top rows");
    }
}

#[test]
fn foreground_fraction_is_plausible_in_every_view_with_a_plate() {
    let mut sub = BackgroundSubtractor::new(BackgroundOptions::default()).unwrap();
    for view in VIEWS.iter().filter(|v| !NO_PLATE.contains(v)) {
        let (m, stats) = subtract(&mut sub, &plate(view), &frame(view));
        // Measured 0.030-0.075 over these 27 views.
        assert!(
            (0.02..=0.12).contains(&stats.foreground_fraction),
            "{view}: {stats:?}"
        );
        let mean = m.data().iter().sum::<f32>() / m.data().len() as f32;
        assert!((mean - stats.foreground_fraction).abs() < 1e-4, "{view}");
        // A view has no more than a few uncertain pixels: the matte is nearly binary.
        let soft = m.data().iter().filter(|&&v| v > 0.1 && v < 0.9).count();
        assert!(
            soft < m.data().len() / 50,
            "{view}: {soft} pixels between 0.1 and 0.9"
        );
    }
}

#[test]
fn exposure_change_is_compensated() {
    // Scale frame 285 of a good view as if the camera's exposure had changed.
    let view = "00_03";
    let plate = plate(view);
    let img = frame(view);
    let mut sub = BackgroundSubtractor::new(BackgroundOptions::default()).unwrap();
    let (reference, _) = subtract(&mut sub, &plate, &img);
    for gain in [0.6f32, 0.8, 1.15] {
        let mut scaled = img.clone();
        for c in scaled.iter_mut() {
            *c = (*c as f32 * gain).round().min(255.0) as u8;
        }
        let (m, stats) = subtract(&mut sub, &plate, &scaled);
        // The estimate includes the dome's own 1% drop between the frames.
        assert!(
            (stats.exposure_gain / gain - 0.99).abs() < 0.02,
            "gain {gain}: {stats:?}"
        );
        let overlap = iou(&m, &reference);
        assert!(
            overlap > 0.95,
            "gain {gain}: IoU {overlap} with the original"
        );
        assert!(mean_rows(&m, 0..40) < 1e-3, "gain {gain}");

        let mut raw = BackgroundSubtractor::new(BackgroundOptions {
            exposure_compensation: false,
            ..Default::default()
        })
        .unwrap();
        let (_, stats) = subtract(&mut raw, &plate, &scaled);
        if gain == 0.6 {
            assert!(
                stats.foreground_fraction > 0.3,
                "without compensation the wall should flood: {stats:?}"
            );
        }
    }
}

#[test]
fn views_without_a_plate_flood_but_do_not_fail() {
    // 00_08 and 00_29: "exposure changed" is really a uniform RGB (0, 135, 0) frame 0
    // (the same file for both), so there is no plate to compensate against. Every
    // pixel differs in hue and saturation: the matte is 1 everywhere, which a
    // product-of-views hull treats as a view that carves nothing, and the foreground
    // fraction flags the view.
    let mut sub = BackgroundSubtractor::new(BackgroundOptions::default()).unwrap();
    for view in NO_PLATE {
        let p = load(&format!("hd_{view}_frame0.jpg"));
        let off = p
            .pixels()
            .filter(|px| {
                (px[0] as i32).abs() > 8
                    || (px[1] as i32 - 135).abs() > 8
                    || (px[2] as i32).abs() > 8
            })
            .count();
        assert_eq!(off, 0, "{view}: frame 0 is expected to be uniform green");
        let (m, stats) = subtract(&mut sub, &plate(view), &frame(view));
        assert!(stats.foreground_fraction > 0.95, "{view}: {stats:?}");
        assert!(m.data().iter().all(|v| (0.0..=1.0).contains(v)), "{view}");
    }
}

/// `cargo test --release -p pvhpose-tests --test background_real -- --ignored
/// --nocapture`: milliseconds per 1920x1080 frame, single-threaded, after warm-up.
#[test]
#[ignore]
fn timing_full_hd() {
    let up = |img: image::RgbImage| {
        image::imageops::resize(&img, 1920, 1080, image::imageops::FilterType::Triangle)
    };
    let plate_img = up(load("hd_00_00_frame0.jpg"));
    let img = up(frame("00_00"));
    let (w, h) = plate_img.dimensions();
    let plate = CleanPlate::new("00_00", RgbImage::packed(plate_img.as_raw(), w, h)).unwrap();
    let mut out = vec![0.0f32; (w * h) as usize];
    for (radius, exposure) in [(2, true), (0, true), (2, false), (1, true), (4, true)] {
        let o = BackgroundOptions {
            smoothing_radius: radius,
            exposure_compensation: exposure,
            ..Default::default()
        };
        let mut sub = BackgroundSubtractor::new(o).unwrap();
        let mut ms: Vec<f64> = (0..41)
            .map(|_| {
                let t = std::time::Instant::now();
                sub.subtract(&plate, RgbImage::packed(img.as_raw(), w, h), &mut out)
                    .unwrap();
                t.elapsed().as_secs_f64() * 1e3
            })
            .skip(1)
            .collect();
        ms.sort_by(f64::total_cmp);
        println!(
            "smoothing_radius {radius}, exposure_compensation {exposure}: \
             min {:.2} ms, median {:.2} ms per 1920x1080 frame",
            ms[0], ms[20]
        );
    }
}
