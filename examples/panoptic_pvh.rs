//! The SDK's front end on a real capture, in about forty lines: load a CMU Panoptic
//! calibration, background-subtract each camera's image against its clean plate, fit the
//! calibration to the images given, find the person, and build the 32^3 PVH the network
//! reads.
//!
//! Run: `cargo run --release -p pvhpose --example panoptic_pvh`

use pvhpose::background::{BackgroundOptions, BackgroundSubtractor, CleanPlate, RgbImage};
use pvhpose::calib::{self, LoadOptions};
use pvhpose::front::{FrontEnd, FrontOptions};
use pvhpose::Combine;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/panoptic");
    let full = calib::load(
        dir.join("calibration_150821_dance1_hd.json"),
        &LoadOptions::default(),
    )?;

    // One matte per camera that has an image.
    let mut sub = BackgroundSubtractor::new(BackgroundOptions::default())?;
    let (mut sizes, mut mattes) = (Vec::new(), Vec::new());
    for cam in full.cameras() {
        let Ok(img) = image::open(dir.join(format!("{}_frame285.jpg", cam.name()))) else {
            continue;
        };
        let plate = image::open(dir.join(format!("{}_frame0.jpg", cam.name())))?.to_rgb8();
        let img = img.to_rgb8();
        let plate = CleanPlate::new(
            cam.name(),
            RgbImage::packed(plate.as_raw(), plate.width(), plate.height()),
        )?;
        let (matte, _) = sub.subtract_matte(
            &plate,
            RgbImage::packed(img.as_raw(), img.width(), img.height()),
        )?;
        sizes.push((cam.name().to_string(), img.width(), img.height()));
        mattes.push(matte);
    }
    // The cameras that have an image; the images are 1/4-size copies, so each camera is
    // resized to match (an image of another aspect ratio would be refused).
    let rig = full.fit_to_images(&sizes)?;
    let views: Vec<_> = mattes.iter().map(|m| m.view()).collect();

    // This rig has a few bad views: let the hull tolerate three of them.
    let options = FrontOptions {
        combine: Combine::Robust { tolerate: 3 },
        ..Default::default()
    };
    let mut front = FrontEnd::new(&rig, options)?;
    let found = front.find(&views)?.len();
    println!("{} cameras, {found} person(s) found", rig.len());
    let mut input = vec![0.0; 32 * 32 * 32];
    for (i, p) in front.found().iter().enumerate() {
        let grid = front.grid(p.center)?;
        front.build_input(&grid, &views, &mut input)?;
        let occupied = input.iter().filter(|v| **v >= 0.5).count();
        println!(
            "person {i}: centre ({:.2}, {:.2}, {:.2}) m, {:.2} m tall; 32^3 PVH has {occupied} voxels >= 0.5",
            p.center.x, p.center.y, p.center.z, p.height
        );
    }
    Ok(())
}
