//! Where a sample's time goes: run `cargo run --release -p pvhpose-synth --example profile_sample`.
use std::time::Instant;

use pvhpose_synth::body::{BodyModel, PosedBody};
use pvhpose_synth::dataset;
use pvhpose_synth::faults::{self, FaultContext, FaultProfile};
use pvhpose_synth::library::Split;
use pvhpose_synth::rigs;
use pvhpose_synth::sample::{Generator, SampleConfig};
use pvhpose_synth::silhouette::RayTable;
use pvhpose_synth::subject::Subject;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mocap = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/mocap");
    let rig = rigs::preset("ring8")?;
    let clips = dataset::load_clips(&mocap, Split::Train)?;
    let pose = clips[0].frames[10];
    let gen = Generator::new(&rig, clips, Split::Train, 1, SampleConfig::default())?;
    let small = gen.rig().clone();
    let rays: Vec<RayTable> = small.cameras().iter().map(RayTable::new).collect();
    let body = Subject::new(0)?.body.pose(&pose);
    let n = 50;
    let mut m = vec![0.0f32; 480 * 270];
    let t = Instant::now();
    for _ in 0..n {
        for (c, r) in small.cameras().iter().zip(&rays) {
            body.silhouette(c, r, &mut m);
        }
    }
    println!(
        "silhouettes x8: {:.2} ms",
        t.elapsed().as_secs_f64() * 1e3 / n as f64
    );
    let mut scratch = Vec::new();
    let mut rng = pvhpose_synth::rng::rng_for(1, &[1]);
    let ctx = FaultContext {
        width: 480,
        height: 270,
        extremities: &[],
        feet: &[],
        body_height_px: 100.0,
    };
    let t = Instant::now();
    for _ in 0..n {
        for _ in 0..8 {
            faults::apply(
                &FaultProfile::realistic(),
                &mut rng,
                &ctx,
                &mut m,
                &mut scratch,
            );
        }
    }
    println!(
        "faults x8: {:.2} ms",
        t.elapsed().as_secs_f64() * 1e3 / n as f64
    );
    let g = pvhpose::Grid::for_rig(&small, nalgebra::Point3::new(0.0, 0.0, 1.0), 2.2, 64)?;
    let mut v = vec![0.0; g.len()];
    let t = Instant::now();
    for _ in 0..n {
        body.occupancy(&g, &mut v);
    }
    println!(
        "occupancy 64^3: {:.2} ms",
        t.elapsed().as_secs_f64() * 1e3 / n as f64
    );
    let mut s = gen.scratch();
    let t = Instant::now();
    for i in 0..n {
        gen.make(i as u64, &mut s, false)?;
    }
    println!(
        "whole sample (1 thread): {:.2} ms",
        t.elapsed().as_secs_f64() * 1e3 / n as f64
    );
    Ok(())
}
