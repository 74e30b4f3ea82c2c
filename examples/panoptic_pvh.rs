//! The SDK's front end on a real capture, in about forty lines: load a CMU Panoptic
//! calibration, background-subtract each camera's image against its clean plate, find
//! the person, and build the 32^3 PVH the network reads.
//!
//! Run: `cargo run --release -p pvhpose --example panoptic_pvh`

use pvhpose::background::{BackgroundOptions, BackgroundSubtractor, CleanPlate, RgbImage};
use pvhpose::calib::{self, LoadOptions};
use pvhpose::locate::{LocateOptions, Locator};
use pvhpose::pvh::{Combine, PvhBuilder, PvhOptions};
use pvhpose::{Grid, Rig, UpAxis};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/panoptic");
    let full = calib::load(
        dir.join("calibration_150821_dance1_hd.json"),
        &LoadOptions::default(),
    )?;

    // One matte per camera that has an image; the images are 1/4-size copies, so each
    // camera is resized to match.
    let mut sub = BackgroundSubtractor::new(BackgroundOptions::default())?;
    let (mut cameras, mut mattes) = (Vec::new(), Vec::new());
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
        cameras.push(cam.resized_to(img.width(), img.height())?);
        mattes.push(matte);
    }
    let rig = Rig::new(cameras, UpAxis::Declared(full.up()))?;
    let views: Vec<_> = mattes.iter().map(|m| m.view()).collect();

    // This rig has a few bad views: let the hull tolerate three of them.
    let opts = PvhOptions {
        combine: Combine::Robust { tolerate: 3 },
        ..Default::default()
    };
    let pvh = PvhBuilder::new(&rig, opts)?;
    let mut people = Vec::new();
    Locator::new(&rig, pvh.clone(), LocateOptions::default())?.find(&views, &mut people)?;
    println!("{} cameras, {} person(s) found", rig.len(), people.len());
    for (i, p) in people.iter().enumerate() {
        let grid = Grid::for_rig(&rig, p.center, 2.2, 32)?;
        let volume = pvh.build(&grid, &views)?;
        let occupied = volume.data.iter().filter(|v| **v >= 0.5).count();
        println!(
            "person {i}: centre ({:.2}, {:.2}, {:.2}) m, {:.2} m tall; 32^3 PVH has {occupied} voxels >= 0.5",
            p.center.x, p.center.y, p.center.z, p.height
        );
    }
    Ok(())
}
