//! `pvhpose synth`: make a training or evaluation data set, or a preview of one.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use nalgebra::Point3;
use ndarray::ArrayView3;
use pvhpose_synth::dataset::{self, DatasetOptions};
use pvhpose_synth::faults::FaultProfile;
use pvhpose_synth::library::Split;
use pvhpose_synth::rigs;
use pvhpose_synth::sample::{Generator, SampleConfig, SequenceConfig};

use crate::motion_args::MotionArgs;
use crate::{render, CliResult};

#[derive(Args)]
pub struct SynthArgs {
    /// Rig preset: ring8, h36m4, arc6 or panoptic.
    #[arg(long, default_value = "ring8")]
    rig: String,
    /// Split: train, validation, test-seen, test-unseen or test-hard.
    #[arg(long, default_value = "train")]
    split: Split,
    /// Number of samples.
    #[arg(long, default_value_t = 1000)]
    frames: usize,
    /// Seed: the same seed gives byte-identical shards.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    #[command(flatten)]
    motion: MotionArgs,
    /// Segmentation faults: none, realistic or harsh.
    #[arg(long, default_value = "realistic")]
    faults: String,
    /// Truth resolutions, comma-separated (64, 128).
    #[arg(long, default_value = "64", value_delimiter = ',')]
    truth: Vec<usize>,
    /// Also write the native PVH (the hull of the same views built at the output
    /// resolution, the paper's reference volume) at these resolutions, comma-separated
    /// (64, 128).
    #[arg(long, value_delimiter = ',')]
    native: Vec<usize>,
    /// Fraction of the rig's resolution the native PVH's mattes are filmed at, with the
    /// same faults (1: the cameras' full resolution, as the paper's reference; the
    /// --matte-scale value: the sample's own mattes, cheaper).
    #[arg(long, default_value_t = 1.0)]
    native_scale: f64,
    /// Samples per shard.
    #[arg(long, default_value_t = 256)]
    shard_size: usize,
    /// Fraction of the rig's resolution the mattes are rendered at (default: the
    /// preset's, e.g. 0.25 for ring8, 1 for arc6).
    #[arg(long)]
    matte_scale: Option<f64>,
    /// Make runs of this many consecutive frames (sample i is frame i % N of run i / N),
    /// for temporal models and evaluation with smoothing.
    #[arg(long)]
    sequence: Option<usize>,
    /// Frame rate of the runs made by --sequence.
    #[arg(long, default_value_t = 30.0)]
    fps: f64,
    /// Worker threads.
    #[arg(long, default_value_t = 2)]
    threads: usize,
    /// How the PVH combines views: `product`, or `robust:K`.
    #[arg(long, default_value = "robust:1", value_parser = crate::pvh_cmd::parse_combine)]
    combine: pvhpose::Combine,
    /// A small person's box shrinks to their size, as the engine's does (on), or every
    /// box has the full edge (off, as the data of rounds 1-4 was made).
    #[arg(long, default_value = "on", action = clap::ArgAction::Set, value_parser = crate::motion_args::parse_on_off)]
    zoom: bool,
    /// Write only a PNG contact sheet of the first few samples (preview.png in --out).
    #[arg(long)]
    preview: bool,
}

pub fn run(a: SynthArgs) -> CliResult {
    let faults = FaultProfile::by_name(&a.faults).ok_or_else(|| {
        format!(
            "unknown fault profile `{}`; expected none, realistic or harsh",
            a.faults
        )
    })?;
    // Checked before any work: the folders exist, the rules parse.
    a.motion.sources()?;
    let matte_scale = a
        .matte_scale
        .unwrap_or_else(|| rigs::default_matte_scale(&a.rig));
    let config = SampleConfig {
        matte_scale,
        truth_res: a.truth.clone(),
        native_res: a.native.clone(),
        native_matte_scale: (!a.native.is_empty() && a.native_scale != matte_scale)
            .then_some(a.native_scale),
        faults,
        combine: a.combine,
        sequence: a.sequence.map(|len| SequenceConfig { len, fps: a.fps }),
        bodies: a.motion.bodies,
        scene: a.motion.scene(a.split),
        zoom: pvhpose::zoom::ZoomOptions {
            enabled: a.zoom,
            ..Default::default()
        },
        ..Default::default()
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.threads.max(1))
        .build()
        .map_err(|e| e.to_string())?;
    pool.install(|| {
        if a.preview {
            preview(&a, config)
        } else {
            make(&a, config)
        }
    })
}

fn make(a: &SynthArgs, config: SampleConfig) -> CliResult {
    let opts = DatasetOptions {
        sources: a.motion.sources()?,
        rig: a.rig.clone(),
        split: a.split,
        frames: a.frames,
        seed: a.seed,
        out: a.out.clone(),
        shard_size: a.shard_size,
        config,
    };
    let bar = ProgressBar::new(a.frames as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} samples {per_sec} eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let t0 = Instant::now();
    let summary = dataset::generate(&opts, &|done, _| bar.set_position(done as u64))?;
    bar.finish_and_clear();
    for w in &summary.warnings {
        eprintln!("warning: {w}");
    }
    let secs = t0.elapsed().as_secs_f64();
    println!(
        "{} {} samples on {} in {} shards in {:.1} s ({:.1} samples/s on {} threads); {} not located; wrote {}",
        summary.samples,
        a.split.name(),
        a.rig,
        summary.shards.len(),
        secs,
        summary.samples as f64 / secs,
        a.threads,
        summary.not_located,
        a.out.join("manifest.json").display()
    );
    Ok(())
}

/// A row per sample: every camera's matte with the skeleton drawn on it, then the input
/// PVH and the truth volume rendered from the same viewpoint.
fn preview(a: &SynthArgs, config: SampleConfig) -> CliResult {
    let rig = rigs::preset(&a.rig)?;
    let loaded = dataset::load_sources(&a.motion.sources()?, a.split)?;
    for w in &loaded.warnings {
        eprintln!("warning: {w}");
    }
    let clips = loaded.clips;
    let gen = Generator::new(&rig, clips, a.split, a.seed, config)?;
    let samples = dataset::make_range(&gen, 0..4, true)?;
    let mut rows = Vec::new();
    for s in &samples {
        let mut tiles = Vec::new();
        let mattes = s.mattes.as_deref().unwrap_or(&[]);
        for (cam, m) in gen.rig().cameras().iter().zip(mattes) {
            let mut img = render::matte_image(m, cam.width(), cam.height());
            let px: Vec<[f32; 2]> = s
                .joints_world
                .iter()
                .map(|p| {
                    cam.project(&Point3::new(p[0] as f64, p[1] as f64, p[2] as f64))
                        .map(|q| [q.x as f32, q.y as f32])
                        .unwrap_or([f32::NAN; 2])
                })
                .collect();
            render::skeleton(&mut img, &px, 1.0);
            tiles.push(render::crop_around(&img, &px, 200));
        }
        let n = gen.config().input_res;
        if let Ok(v) = ArrayView3::from_shape((n, n, n), &s.input[..]) {
            tiles.push(render::surface(
                &v,
                0.5,
                render::View::default(),
                200,
                [0.6, 0.75, 0.9],
            ));
        }
        if let (Some(t), Some(&m)) = (s.truth.first(), gen.config().truth_res.first()) {
            if let Ok(v) = ArrayView3::from_shape((m, m, m), &t[..]) {
                tiles.push(render::surface(
                    &v,
                    0.5,
                    render::View::default(),
                    200,
                    [0.85, 0.75, 0.6],
                ));
            }
        }
        rows.push(render::row(&tiles));
    }
    pvhpose::files::create_dir(&a.out)?;
    let path = a.out.join("preview.png");
    crate::images::save_png(&render::column(&rows), &path)?;
    println!(
        "wrote {} ({} samples: mattes with skeletons, input PVH, truth)",
        path.display(),
        samples.len()
    );
    Ok(())
}
