//! `pvhpose calib check FILE`: print each camera's position, viewing direction, field
//! of view and whether it sees the rig's centre, so that an integrator sees at once
//! whether units and axes came out right.

use std::path::PathBuf;

use clap::{Args, Subcommand};
use pvhpose::calib::{self, LoadOptions, Unit};
use pvhpose::{Axis, Rig, UpAxis};

use crate::CliResult;

#[derive(Subcommand)]
pub enum CalibCommand {
    /// Load a calibration file and print what it says about each camera.
    Check(CheckArgs),
    /// Convert a calibration file to pvhpose's rig JSON.
    Convert {
        #[command(flatten)]
        load: LoadArgs,
        /// Where to write the rig JSON.
        #[arg(long)]
        out: PathBuf,
    },
}

/// How to read a calibration file.
#[derive(Args, Clone)]
pub struct LoadArgs {
    /// Calibration file: CMU Panoptic JSON, TotalCapture .cal, or pvhpose rig JSON.
    pub file: PathBuf,
    /// The world's up axis (+x -x +y -y +z -z); inferred from the cameras if omitted.
    #[arg(long)]
    pub up: Option<Axis>,
    /// Length unit of a file whose format does not say (TotalCapture): m, cm or mm.
    #[arg(long)]
    pub unit: Option<Unit>,
    /// Panoptic sensor type to load (hd, vga, kinect-color).
    #[arg(long)]
    pub panoptic_type: Option<String>,
}

impl LoadArgs {
    /// Load the rig.
    pub fn load(&self) -> CliResult<Rig> {
        let opts = LoadOptions {
            up: self.up.map(UpAxis::Declared).unwrap_or(UpAxis::Infer),
            unit: self.unit,
            panoptic_type: self.panoptic_type.clone(),
        };
        Ok(calib::load(&self.file, &opts)?)
    }
}

#[derive(Args)]
pub struct CheckArgs {
    #[command(flatten)]
    load: LoadArgs,
}

pub fn run(cmd: CalibCommand) -> CliResult {
    match cmd {
        CalibCommand::Check(a) => check(&a.load),
        CalibCommand::Convert { load, out } => {
            let rig = load.load()?;
            calib::json::save(&rig, &out)?;
            println!("wrote {} cameras to {}", rig.len(), out.display());
            Ok(())
        }
    }
}

fn check(load: &LoadArgs) -> CliResult {
    let rig = load.load()?;
    let centre = rig.look_at_point();
    let up = rig.up().vector();
    println!(
        "{}: {} cameras, up {}",
        load.file.display(),
        rig.len(),
        rig.up()
    );
    println!(
        "rig centre (where the optical axes meet): ({:.3}, {:.3}, {:.3}) m",
        centre.x, centre.y, centre.z
    );
    let vol = rig.capture_volume();
    println!(
        "capture volume{}: min ({:.2}, {:.2}, {:.2}) max ({:.2}, {:.2}, {:.2}) m",
        if rig.declared_capture_volume().is_some() {
            ""
        } else {
            " (estimated)"
        },
        vol.min[0],
        vol.min[1],
        vol.min[2],
        vol.max[0],
        vol.max[1],
        vol.max[2]
    );
    println!(
        "{:<12} {:>9} {:>27} {:>24} {:>13} {:>8} {:>7} {:>6}",
        "camera",
        "size",
        "position (m)",
        "viewing direction",
        "fov h x v",
        "dist m",
        "height",
        "sees"
    );
    let mut blind = Vec::new();
    for c in rig.cameras() {
        let p = c.center();
        let d = c.viewing_direction();
        let (h, v) = c.field_of_view();
        let sees = c.sees(&centre);
        if !sees {
            blind.push(c.name());
        }
        println!(
            "{:<12} {:>9} ({:>7.3}, {:>7.3}, {:>7.3}) ({:>6.3}, {:>6.3}, {:>6.3}) {:>5.1} x {:>5.1} {:>8.2} {:>7.2} {:>6}",
            c.name(),
            format!("{}x{}", c.width(), c.height()),
            p.x,
            p.y,
            p.z,
            d.x,
            d.y,
            d.z,
            h.to_degrees(),
            v.to_degrees(),
            (p - centre).norm(),
            (p - centre).dot(&up),
            if sees { "yes" } else { "NO" }
        );
    }
    let dists: Vec<f64> = rig
        .cameras()
        .iter()
        .map(|c| (c.center() - centre).norm())
        .collect();
    let mean = dists.iter().sum::<f64>() / dists.len() as f64;
    println!("mean distance to the rig centre: {mean:.2} m");
    if !(0.5..50.0).contains(&mean) {
        println!(
            "warning: cameras are {mean:.1} m from the centre on average; is the unit right? \
             (use --unit for files that do not state one)"
        );
    }
    if !blind.is_empty() {
        println!("warning: {} do not see the rig centre", blind.join(", "));
    }
    Ok(())
}
