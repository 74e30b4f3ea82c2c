//! A whole data set for one split: clips loaded, samples made in parallel, shards
//! written, and the manifest that records how (seed, rig, sources, licences).

use std::path::{Path, PathBuf};

use rayon::prelude::*;

use crate::library::{self, Split};
use crate::rigs;
use crate::sample::{Generator, PreparedClip, Sample, SampleConfig};
use crate::{Error, Result};

/// What to make.
#[derive(Clone, Debug)]
pub struct DatasetOptions {
    /// Where the motion comes from (e.g. `shared/data/mocap` and `shared/data/mocap-extra`)
    /// and the user's split rules.
    pub sources: library::Sources,
    /// Rig preset name ([`rigs::PRESETS`]).
    pub rig: String,
    /// Split.
    pub split: Split,
    /// Number of samples.
    pub frames: usize,
    /// Seed.
    pub seed: u64,
    /// Output folder (created; existing shards of the same names are replaced).
    pub out: PathBuf,
    /// Samples per shard.
    pub shard_size: usize,
    /// Sample settings.
    pub config: SampleConfig,
}

/// What was made.
#[derive(Clone, Debug)]
pub struct Summary {
    /// Shard folders written.
    pub shards: Vec<PathBuf>,
    /// Samples written.
    pub samples: usize,
    /// Samples whose person the SDK's finder did not find.
    pub not_located: usize,
    /// What the loading warned of ([`Loaded::warnings`]).
    pub warnings: Vec<String>,
}

/// A split's clips, loaded.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// The clips, prepared.
    pub clips: Vec<PreparedClip>,
    /// What the user should know: files passed over, and what the retargeting assumed
    /// for a degenerate skeleton; one line each.
    pub warnings: Vec<String>,
}

/// Load the split's clips from every folder of `sources`.
pub fn load_sources(sources: &library::Sources, split: Split) -> Result<Loaded> {
    let cat = sources.catalogue()?;
    let clips: Vec<_> = cat.clips.into_iter().filter(|c| c.split == split).collect();
    let clips: Vec<PreparedClip> = clips
        .into_par_iter()
        .map(|c| {
            let m = library::load(&c)?;
            PreparedClip::new(c, &m)
        })
        .collect::<Result<_>>()?;
    let mut warnings = cat.skipped;
    for c in &clips {
        warnings.extend(c.warnings.iter().cloned());
    }
    Ok(Loaded { clips, warnings })
}

/// Load the split's clips from one folder, with the library's own splits.
pub fn load_clips(mocap: &Path, split: Split) -> Result<Vec<PreparedClip>> {
    Ok(load_sources(&library::Sources::one(mocap), split)?.clips)
}

/// Check that `dir` can be written, before any work is done.
fn check_writable(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let probe = dir.join(".pvhpose-write-test");
    pvhpose::files::write(&probe, b"ok")?;
    std::fs::remove_file(&probe).map_err(|e| Error::io(&probe, e))
}

/// Make samples `range` with `gen` on rayon's pool, in order.
pub fn make_range(
    gen: &Generator,
    range: std::ops::Range<u64>,
    keep_mattes: bool,
) -> Result<Vec<Sample>> {
    range
        .into_par_iter()
        .map_init(|| gen.scratch(), |s, i| gen.make(i, s, keep_mattes))
        .collect()
}

/// Make the data set. `progress(done, total)` is called after each shard.
pub fn generate(
    opts: &DatasetOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Summary> {
    if opts.frames == 0 {
        return Err(Error::arg("frames", "0 samples; expected at least 1"));
    }
    if opts.shard_size == 0 {
        return Err(Error::arg(
            "shard_size",
            "0 samples per shard; expected at least 1",
        ));
    }
    let rig = rigs::preset(&opts.rig)?;
    // A bad configuration fails before the output folder is made.
    opts.config.validate()?;
    check_writable(&opts.out)?;
    let Loaded { clips, warnings } = load_sources(&opts.sources, opts.split)?;
    let gen = Generator::new(&rig, clips, opts.split, opts.seed, opts.config.clone())?;
    let mut shards = Vec::new();
    let mut not_located = 0;
    let total = opts.frames;
    let mut done = 0;
    for (si, start) in (0..total).step_by(opts.shard_size).enumerate() {
        let end = (start + opts.shard_size).min(total);
        let samples = make_range(&gen, start as u64..end as u64, false)?;
        not_located += samples.iter().filter(|s| !s.located).count();
        shards.push(crate::shard::write_shard(
            &opts.out,
            si,
            &samples,
            &opts.config.truth_res,
            &opts.config.native_res,
        )?);
        done = end;
        progress(done, total);
    }
    write_manifest(opts, &rig, &gen, &shards, done, not_located)?;
    Ok(Summary {
        shards,
        samples: done,
        not_located,
        warnings,
    })
}

fn write_manifest(
    opts: &DatasetOptions,
    rig: &pvhpose::Rig,
    gen: &Generator,
    shards: &[PathBuf],
    samples: usize,
    not_located: usize,
) -> Result<()> {
    let mut licences: Vec<&str> = gen
        .clips()
        .iter()
        .map(|c| c.clip.licence.as_str())
        .collect();
    licences.sort_unstable();
    licences.dedup();
    let rig_json: serde_json::Value =
        serde_json::from_str(&pvhpose::calib::json::to_string(rig)).unwrap_or_default();
    let cfg = &opts.config;
    let manifest = serde_json::json!({
        "format": "pvhpose-synth",
        "version": 1,
        "generator": format!("pvhpose-synth {}", env!("CARGO_PKG_VERSION")),
        "split": opts.split.name(),
        "seed": opts.seed,
        "samples": samples,
        "not_located": not_located,
        "shard_size": opts.shard_size,
        "shards": shards.iter().filter_map(|p| p.file_name().map(|f| f.to_string_lossy().to_string())).collect::<Vec<_>>(),
        "rig": { "preset": opts.rig, "calibration": rig_json, "rendered_at_scale": cfg.matte_scale },
        "input_res": cfg.input_res,
        "truth_res": cfg.truth_res,
        "native_res": cfg.native_res,
        "native_matte_scale": cfg.native_matte_scale.unwrap_or(cfg.matte_scale),
        "edge_m": cfg.edge,
        "box": "centred where the SDK's subject finder (pvhpose::locate, refined) puts the person: occupancy centroid across the up axis, middle of the hull's extent along it; on the body's bounds when not located; plus uniform jitter; a small person's box shrunk to their size as the engine's is (zoom; box_edge.npy)",
        "zoom": { "enabled": cfg.zoom.enabled, "adult_volume_m3": cfg.zoom.adult_volume, "below": cfg.zoom.below, "min_scale": cfg.zoom.min_scale },
        "jitter_m": cfg.jitter,
        "sequence": cfg.sequence.map(|q| serde_json::json!({ "len": q.len, "fps": q.fps, "layout": "sample i is frame i % len of sequence i / len" })),
        "placement_radius_m": cfg.placement_radius,
        "combine": format!("{:?}", cfg.combine),
        "faults": serde_json::to_value(cfg.faults).unwrap_or_default(),
        "fault_bits": crate::faults::AppliedFaults::ALL.iter().map(|(b, n)| (n.to_string(), *b)).collect::<std::collections::BTreeMap<_, _>>(),
        "joints": pvhpose::skeleton::JOINTS,
        "joints_frame": "box frame: metres, origin at the box centre, axes = grid axes (z up)",
        "clips": gen.clips().iter().map(|c| &c.clip).collect::<Vec<_>>(),
        "subjects": gen.subjects(),
        "bodies": cfg.bodies.unwrap_or(crate::subject::Bodies::of(opts.split)),
        "scene": cfg.scene,
        "licences": licences,
        "licence_note": "Samples made from Bandai-Namco motion inherit CC BY-NC 4.0 (non-commercial), and so do models trained on them.",
    });
    let text = serde_json::to_string_pretty(&manifest).unwrap_or_default() + "\n";
    Ok(pvhpose::files::write(
        opts.out.join("manifest.json"),
        text.as_bytes(),
    )?)
}

/// A held-out run: `frames` consecutive frames at 30 fps of one test-unseen sequence of
/// the clips in `mocap`, filmed on `rig` with the default (realistic) faults, seed
/// `seed`, 32^3 truth; the mattes kept when `mattes`. What the engine's tests, the C ABI
/// tests and `pvhpose clip` (the soak's clip) run on.
pub fn held_out_run(
    rig: &pvhpose::Rig,
    mocap: &Path,
    seed: u64,
    frames: usize,
    mattes: bool,
) -> Result<(Generator, Vec<Sample>)> {
    let clips = load_clips(mocap, Split::TestUnseen)?;
    let cfg = SampleConfig {
        truth_res: vec![32],
        sequence: Some(crate::sample::SequenceConfig {
            len: frames,
            fps: 30.0,
        }),
        ..Default::default()
    };
    let gen = Generator::new(rig, clips, Split::TestUnseen, seed, cfg)?;
    let samples = make_range(&gen, 0..frames as u64, mattes)?;
    Ok((gen, samples))
}
