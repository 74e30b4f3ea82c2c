//! `pvhpose bench`: the engine end to end on 8 HD cameras, for every chosen scale, backend
//! and thread count in one run: frames per second, milliseconds per stage, peak memory and
//! the multiply-adds per second the autoencoder reaches; printed and written to
//! `--out` as `bench.md` and `bench.json`.
//!
//! The frames are a held-out clip (test-unseen) filmed by the data engine on `ring8` at the
//! rig's full resolution (1920x1080, `matte_scale` 1.0) with realistic matte faults, played
//! in a loop. Times are wall-clock, per `Engine::process` call ([`pvhpose::engine::Timings`]).
//!
//! Beside each up-scaling network it times the native PVH at the same resolution (64^3 for
//! x2, 128^3 for x4): the hull of the same mattes on the person's box, the volume a user
//! gets without the up-scaling decoder (with the x1 network for the pose).

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::{Args, ValueEnum};
use nalgebra::Point3;
use pvhpose::backend::{self, BackendKind, BackendOptions};
use pvhpose::engine::{Engine, EngineOptions, Frame, Timings};
use pvhpose::front::FrontEnd;
use pvhpose::{MatteView, Rig};
use pvhpose_synth::dataset;
use pvhpose_synth::library::Split;
use pvhpose_synth::rigs;
use pvhpose_synth::sample::{Generator, SampleConfig, SequenceConfig};
use rayon::prelude::*;
use serde::Serialize;

use crate::backend_arg::BackendArg;
use crate::{CliError, CliResult};

/// Where outputs go when `--out` is not given (made whole, with its parents).
const DEFAULT_OUT: &str = "out/bench";

#[derive(Args)]
pub struct BenchArgs {
    /// Timed frames per configuration.
    #[arg(long, default_value_t = 50)]
    frames: usize,
    /// Rounds over every configuration; each row reports its fastest round (the machine
    /// may be shared: other work only slows a round down).
    #[arg(long, default_value_t = 1)]
    rounds: usize,
    /// Untimed frames first, per configuration (the LSTM needs 5 for a full window).
    #[arg(long, default_value_t = 5)]
    warmup: usize,
    /// Backends, comma-separated: native, tract, ort.
    #[arg(long, value_delimiter = ',', default_value = "native,tract,ort")]
    backends: Vec<BackendArg>,
    /// Thread counts, comma-separated (the engine's PVH pool and the network's alike).
    #[arg(long, value_delimiter = ',', default_value = "1,2")]
    threads: Vec<usize>,
    /// Scales, comma-separated, among 1, 2, 4.
    #[arg(long, value_delimiter = ',', default_value = "1,2,4")]
    scales: Vec<usize>,
    /// The onnxruntime shared library (default: ORT_DYLIB_PATH).
    #[arg(long)]
    ort_library: Option<PathBuf>,
    /// Distinct frames rendered and played in a loop (each is 8 HD mattes in memory).
    #[arg(long, default_value_t = 8)]
    clip_frames: usize,
    /// Pixel format of the mattes handed to the engine.
    #[arg(long, value_enum, default_value_t = MatteFormat::U8)]
    matte_format: MatteFormat,
    /// Where each frame's person boxes come from, comma-separated for several: `search`
    /// (the engine's search of the whole capture volume, every frame), `tracks` (the
    /// engine's own: near the live tracks, the whole volume every 10 frames; the
    /// default), or `pose` (the caller gives them, as an integrator's tracker would: the
    /// centre of the previous frame's raw pose; the first warm-up frame searches).
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        default_value = "search,tracks"
    )]
    boxes: Vec<Boxes>,
    /// Motion-capture folder with the test-unseen clips.
    #[arg(long, default_value = "tests/data/mocap")]
    mocap: PathBuf,
    /// Output folder for bench.md and bench.json.
    #[arg(long, default_value = DEFAULT_OUT)]
    out: PathBuf,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Boxes {
    /// The engine's search of the whole capture volume, every frame.
    Search,
    /// The engine's search near its tracks, the whole volume every 10 frames.
    Tracks,
    /// The previous frame's pose.
    Pose,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum MatteFormat {
    /// 8-bit (16.6 MB a frame of 8 HD cameras).
    U8,
    /// 32-bit float (66 MB a frame).
    F32,
}

/// Multiply-adds of one run of the bundled autoencoder at `scale` (Conv and Gemm; two
/// encoder passes each), counted on its graph ([`backend::multiply_adds`]; the same as
/// `onnx/train/macs.py`'s). The LSTM (about 1.2 M) is not included.
fn autoencoder_macs(scale: usize) -> CliResult<u64> {
    let b = pvhpose::bundled::expect_autoencoder(scale as u32)?;
    Ok(backend::multiply_adds(b.source())?)
}

/// One configuration's result.
#[derive(Clone, Debug, Serialize)]
struct Row {
    scale: usize,
    boxes: String,
    backend: String,
    threads: usize,
    frames: usize,
    /// Rounds run; the row is the fastest.
    rounds: usize,
    /// People found per frame, mean.
    people: f64,
    /// Frames / wall-clock seconds over the timed frames.
    fps: f64,
    /// Mean milliseconds per frame and stage.
    ms_pvh: f64,
    ms_locate: f64,
    ms_network: f64,
    ms_lstm: f64,
    ms_total: f64,
    /// Median and slowest frame, ms.
    ms_total_median: f64,
    ms_total_max: f64,
    /// Process CPU time (all threads) over wall time: the cores kept busy.
    cores_busy: Option<f64>,
    /// Process CPU time (all threads) per frame, ms.
    cpu_ms: Option<f64>,
    /// Peak resident set, MiB (VmHWM; see `peak_note`).
    peak_rss_mib: Option<f64>,
    /// Resident set before the engine was made, MiB (the frames, the tool).
    base_rss_mib: Option<f64>,
    /// Autoencoder multiply-adds per second of its stage, G.
    gmacs_per_s: Option<f64>,
}

/// The native PVH at one resolution: the hull of a frame's mattes on the person's box.
#[derive(Clone, Debug, Serialize)]
struct NativeRow {
    /// The network scale it stands beside (the resolution is 32 x scale).
    scale: usize,
    res: usize,
    threads: usize,
    frames: usize,
    /// Mean and median milliseconds per frame (the fastest round's).
    ms: f64,
    ms_median: f64,
}

#[derive(Serialize)]
struct Report {
    machine: String,
    cores: usize,
    matte_format: String,
    boxes: String,
    clip_frames: usize,
    warmup: usize,
    ort_library: Option<String>,
    ort_note: Option<String>,
    peak_note: String,
    /// /proc/loadavg before and after the timed configurations (other work on the machine).
    load_before: String,
    load_after: String,
    rows: Vec<Row>,
    native: Vec<NativeRow>,
}

pub fn run(a: BenchArgs) -> CliResult {
    if a.frames == 0 || a.clip_frames == 0 || a.rounds == 0 {
        return Err(CliError::Msg(
            "--frames, --clip-frames and --rounds must be at least 1".into(),
        ));
    }
    if let Some(s) = a.scales.iter().find(|s| ![1, 2, 4].contains(*s)) {
        return Err(CliError::Msg(format!("scale {s}; expected 1, 2 or 4")));
    }
    if let Some(t) = a.threads.iter().find(|t| **t == 0 || **t > 256) {
        return Err(CliError::Msg(format!("{t} threads; expected 1..=256")));
    }
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let machine = cpu_model();
    println!("machine: {machine}, {cores} cores available");

    // The frames.
    let t = Instant::now();
    let (rig, frames) = render_clip(&a.mocap, a.clip_frames, a.matte_format)?;
    println!(
        "rendered {} frames of {} cameras at {}x{} ({:?} mattes) in {:.1} s (not timed below)",
        frames.len(),
        rig.len(),
        rig.cameras()[0].width(),
        rig.cameras()[0].height(),
        a.matte_format,
        t.elapsed().as_secs_f64()
    );
    let views: Vec<Vec<MatteView<'_>>> = frames
        .iter()
        .map(|f| f.views(&rig))
        .collect::<pvhpose::Result<_>>()?;

    // Which backends can run.
    let mut kinds: Vec<BackendKind> = Vec::new();
    let mut ort_note = None;
    for b in &a.backends {
        let k = b.kind();
        if kinds.contains(&k) {
            continue;
        }
        if k == BackendKind::Ort {
            if let Err(why) = probe_ort(a.ort_library.as_deref()) {
                println!("onnxruntime not available, running without it: {why}");
                ort_note = Some(why);
                continue;
            }
        }
        kinds.push(k);
    }
    if kinds.is_empty() {
        return Err(CliError::Msg("no backend to run".into()));
    }

    let clear_refs = reset_peak();
    let peak_note = if clear_refs {
        "peak resident set (VmHWM) of the whole process, reset before each configuration \
         (/proc/self/clear_refs) after freed memory went back to the system (malloc_trim); \
         it includes what the tool holds before the engine is made (base: the rendered \
         frames, the program)"
            .to_owned()
    } else {
        "peak resident set (VmHWM) of the whole process, cumulative over the run (resetting \
         it through /proc/self/clear_refs was refused); it includes the rendered frames"
            .to_owned()
    };

    // The autoencoders' multiply-adds, counted on their graphs once.
    let macs: Vec<(usize, u64)> = [1, 2, 4]
        .into_iter()
        .map(|s| Ok((s, autoencoder_macs(s)?)))
        .collect::<CliResult<_>>()?;

    let load_before = loadavg();
    let mut rows: Vec<Row> = Vec::new();
    let mut native: Vec<NativeRow> = Vec::new();
    for round in 1..=a.rounds {
        for &scale in &a.scales {
            for &kind in &kinds {
                for (&threads, &boxes) in a
                    .threads
                    .iter()
                    .flat_map(|t| a.boxes.iter().map(move |b| (t, b)))
                {
                    let mut row =
                        run_config(&a, &rig, &views, scale, kind, threads, boxes, clear_refs)?;
                    let m = macs.iter().find(|(s, _)| *s == scale).map(|(_, m)| *m);
                    // People per frame over network seconds per frame: runs per second.
                    row.gmacs_per_s = m
                        .filter(|_| row.ms_network > 0.0)
                        .map(|m| m as f64 * row.people / (row.ms_network / 1e3) / 1e9);
                    println!("round {round}: {}", line(&row));
                    keep_fastest(&mut rows, row, round);
                }
            }
        }
        for &scale in a.scales.iter().filter(|s| **s > 1) {
            for &threads in &a.threads {
                let row = time_native(&a, &rig, &views, scale, threads)?;
                println!(
                    "round {round}: native PVH {}^3 {}t: {:.2} ms (median {:.2})",
                    row.res, row.threads, row.ms, row.ms_median
                );
                match native
                    .iter_mut()
                    .find(|n: &&mut NativeRow| n.scale == scale && n.threads == threads)
                {
                    Some(n) if n.ms > row.ms => *n = row,
                    Some(_) => {}
                    None => native.push(row),
                }
            }
        }
    }

    let report = Report {
        machine,
        cores,
        matte_format: format!("{:?}", a.matte_format).to_lowercase(),
        boxes: a
            .boxes
            .iter()
            .map(|b| format!("{b:?}").to_lowercase())
            .collect::<Vec<_>>()
            .join(", "),
        clip_frames: a.clip_frames,
        warmup: a.warmup,
        ort_library: a
            .ort_library
            .clone()
            .or_else(|| std::env::var_os("ORT_DYLIB_PATH").map(PathBuf::from))
            .filter(|_| kinds.contains(&BackendKind::Ort))
            .map(|p| p.display().to_string()),
        ort_note,
        peak_note,
        load_before,
        load_after: loadavg(),
        rows,
        native,
    };
    let md = markdown(&report, &a, &macs);
    println!("\n{md}");
    crate::out_folder(&a.out, DEFAULT_OUT)?;
    let write = |name: &str, text: &str| -> CliResult {
        Ok(pvhpose::files::write(a.out.join(name), text.as_bytes())?)
    };
    write("bench.md", &md)?;
    let json = serde_json::to_string_pretty(&report).map_err(|e| e.to_string())?;
    write("bench.json", &json)?;
    println!(
        "wrote {} and {}",
        a.out.join("bench.md").display(),
        a.out.join("bench.json").display()
    );
    Ok(())
}

/// One frame's mattes, in rig order.
enum Mattes {
    U8(Vec<Vec<u8>>),
    F32(Vec<Vec<f32>>),
}

impl Mattes {
    fn views<'a>(&'a self, rig: &Rig) -> pvhpose::Result<Vec<MatteView<'a>>> {
        let cams = rig.cameras();
        match self {
            Mattes::U8(m) => m
                .iter()
                .zip(cams)
                .map(|(m, c)| MatteView::u8(m, c.width(), c.height(), c.width() as usize))
                .collect(),
            Mattes::F32(m) => m
                .iter()
                .zip(cams)
                .map(|(m, c)| MatteView::f32(m, c.width(), c.height(), c.width() as usize))
                .collect(),
        }
    }
}

/// `n` consecutive frames (30 fps) of a test-unseen clip on `ring8` at full resolution.
fn render_clip(mocap: &Path, n: usize, format: MatteFormat) -> CliResult<(Rig, Vec<Mattes>)> {
    if !mocap.is_dir() {
        return Err(CliError::Msg(format!(
            "no motion-capture folder at {}; give --mocap DIR (the repository has tests/data/mocap; \
             run from the repository root)",
            mocap.display()
        )));
    }
    let rig = rigs::preset("ring8")?;
    let clips = dataset::load_clips(mocap, Split::TestUnseen)?;
    let cfg = SampleConfig {
        matte_scale: 1.0,
        truth_res: vec![32],
        sequence: Some(SequenceConfig { len: n, fps: 30.0 }),
        ..Default::default()
    };
    let gen = Generator::new(&rig, clips, Split::TestUnseen, 11, cfg)?;
    // Each sample's f32 mattes are converted as soon as it is made, so that at most one
    // frame per worker is held as f32.
    let frames = (0..n as u64)
        .into_par_iter()
        .map_init(
            || gen.scratch(),
            |scratch, i| {
                gen.make(i, scratch, true)
                    .map(|s| s.mattes.unwrap_or_default())
            },
        )
        .map(|m| {
            let m = m?;
            Ok(match format {
                MatteFormat::F32 => Mattes::F32(m),
                MatteFormat::U8 => Mattes::U8(
                    m.iter()
                        .map(|c| {
                            c.iter()
                                .map(|&v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
                                .collect()
                        })
                        .collect(),
                ),
            })
        })
        .collect::<pvhpose_synth::Result<Vec<_>>>()?;
    Ok((gen.rig().clone(), frames))
}

/// Loads the LSTM on onnxruntime once: Ok when it runs here, else why not.
fn probe_ort(library: Option<&Path>) -> Result<(), String> {
    if !cfg!(feature = "ort") {
        return Err("this pvhpose was built without the `ort` feature \
                    (cargo run --release -p pvhpose-cli --features ort -- bench)"
            .into());
    }
    let opts = BackendOptions {
        kind: BackendKind::Ort,
        threads: 1,
        ort_library: library.map(Path::to_path_buf),
    };
    pvhpose::bundled::expect_lstm()
        .and_then(|b| backend::load(b.source(), &opts))
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[allow(clippy::too_many_arguments)]
fn run_config(
    a: &BenchArgs,
    rig: &Rig,
    views: &[Vec<MatteView<'_>>],
    scale: usize,
    kind: BackendKind,
    threads: usize,
    boxes: Boxes,
    clear_refs: bool,
) -> CliResult<Row> {
    // What the previous configuration freed goes back to the system first, so that this
    // one's peak is its own (plus the frames), not an artefact of the order.
    release_free_memory();
    if clear_refs {
        reset_peak();
    }
    let base = status_kib("VmRSS:");
    let opts = EngineOptions {
        scale,
        threads,
        backend: BackendOptions {
            kind,
            threads,
            ort_library: a.ort_library.clone(),
        },
        full_search_every: if boxes == Boxes::Search {
            1
        } else {
            EngineOptions::default().full_search_every
        },
        ..Default::default()
    };
    let mut engine = Engine::new(rig, opts)?;
    let mut i = 0usize;
    let mut centers: Vec<Point3<f64>> = Vec::new();
    let mut step = |engine: &mut Engine| -> CliResult<(usize, Timings)> {
        let mut frame = Frame::new(&views[i % views.len()]);
        if boxes == Boxes::Pose && i > 0 {
            frame = frame.with_subjects(&centers);
        }
        i += 1;
        let people = engine.process(&frame)?;
        let n = people.len();
        centers.clear();
        centers.extend(people.iter().map(|p| pose_center(&p.joints_raw)));
        Ok((n, engine.timings()))
    };
    for _ in 0..a.warmup {
        step(&mut engine)?;
    }
    let mut sum = Timings::default();
    let mut totals = Vec::with_capacity(a.frames);
    let mut people = 0usize;
    let cpu0 = cpu_seconds();
    let t0 = Instant::now();
    for _ in 0..a.frames {
        let (n, t) = step(&mut engine)?;
        people += n;
        sum.pvh += t.pvh;
        sum.locate += t.locate;
        sum.network += t.network;
        sum.lstm += t.lstm;
        sum.total += t.total;
        totals.push(t.total);
    }
    let wall = t0.elapsed().as_secs_f64();
    let cpu = cpu_seconds().zip(cpu0).map(|(b, a)| b - a);
    let peak = status_kib("VmHWM:");
    drop(engine);
    totals.sort_by(f64::total_cmp);
    let n = a.frames as f64;
    let ms = |s: f64| s / n * 1e3;
    Ok(Row {
        scale,
        boxes: format!("{boxes:?}").to_lowercase(),
        backend: kind.to_string(),
        threads,
        frames: a.frames,
        rounds: 1,
        people: people as f64 / n,
        fps: n / wall,
        ms_pvh: ms(sum.pvh),
        ms_locate: ms(sum.locate),
        ms_network: ms(sum.network),
        ms_lstm: ms(sum.lstm),
        ms_total: ms(sum.total),
        ms_total_median: totals[totals.len() / 2] * 1e3,
        ms_total_max: totals.last().copied().unwrap_or(0.0) * 1e3,
        cores_busy: cpu.map(|c| c / wall),
        cpu_ms: cpu.map(|c| c / n * 1e3),
        peak_rss_mib: peak.map(|k| k as f64 / 1024.0),
        base_rss_mib: base.map(|k| k as f64 / 1024.0),
        // Filled in by the caller, which knows the model's multiply-adds.
        gmacs_per_s: None,
    })
}

/// The native PVH at `32 * scale` on the box the engine's search puts around the first
/// frame's person, over `a.frames` frames (after `a.warmup`), on `threads` threads.
fn time_native(
    a: &BenchArgs,
    rig: &Rig,
    views: &[Vec<MatteView<'_>>],
    scale: usize,
    threads: usize,
) -> CliResult<NativeRow> {
    let opts = EngineOptions {
        threads,
        ..Default::default()
    };
    let mut front = FrontEnd::new(rig, opts.front())?;
    let center = front
        .find(&views[0])?
        .first()
        .map(|s| s.center)
        .ok_or_else(|| CliError::Msg("nobody found in the first frame".into()))?;
    let grid = front.grid(center)?.with_res(32 * scale)?;
    let mut out = vec![0.0f32; grid.len()];
    for v in views.iter().cycle().take(a.warmup) {
        front.build_input(&grid, v, &mut out)?;
    }
    let mut times = Vec::with_capacity(a.frames);
    for v in views.iter().cycle().take(a.frames) {
        let t = Instant::now();
        front.build_input(&grid, v, &mut out)?;
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    let ms = times.iter().sum::<f64>() / times.len() as f64;
    times.sort_by(f64::total_cmp);
    Ok(NativeRow {
        scale,
        res: grid.res(),
        threads,
        frames: a.frames,
        ms,
        ms_median: times[times.len() / 2],
    })
}

/// One row as a line of the progress output.
fn line(w: &Row) -> String {
    format!(
        "x{} {:5} {:6} {}t: {:6.1} fps  pvh {:6.2}  locate {:6.2}  network {:6.2}  lstm {:5.2}  \
         total {:6.2} ms  peak {}  {}",
        w.scale,
        w.boxes,
        w.backend,
        w.threads,
        w.fps,
        w.ms_pvh,
        w.ms_locate,
        w.ms_network,
        w.ms_lstm,
        w.ms_total,
        w.peak_rss_mib.map_or("-".into(), |m| format!("{m:.0} MiB")),
        w.gmacs_per_s
            .map_or("-".into(), |g| format!("{g:.1} GMAC/s")),
    )
}

/// Keeps each configuration's fastest round in `rows`: on a shared machine, other work only
/// ever slows a round down.
fn keep_fastest(rows: &mut Vec<Row>, row: Row, round: usize) {
    let same = |w: &Row| {
        w.scale == row.scale
            && w.backend == row.backend
            && w.threads == row.threads
            && w.boxes == row.boxes
    };
    match rows.iter().position(same) {
        Some(i) if rows[i].ms_total > row.ms_total => {
            rows[i] = Row {
                rounds: round,
                ..row
            }
        }
        Some(i) => rows[i].rounds = round,
        None => rows.push(row),
    }
}

/// A tracker's box centre from a pose: the joints' mean across, the middle of their vertical
/// extent (z is up on `ring8`), as the subject search centres its boxes.
fn pose_center(p: &pvhpose::skeleton::Pose) -> Point3<f64> {
    let n = p.len().max(1) as f64;
    let (mut x, mut y, mut lo, mut hi) = (0.0, 0.0, f64::INFINITY, f64::NEG_INFINITY);
    for q in p {
        x += q[0] as f64;
        y += q[1] as f64;
        lo = lo.min(q[2] as f64);
        hi = hi.max(q[2] as f64);
    }
    Point3::new(x / n, y / n, (lo + hi) / 2.0)
}

fn markdown(r: &Report, a: &BenchArgs, macs: &[(usize, u64)]) -> String {
    let mut s = String::new();
    let opt = |v: Option<f64>, p: usize| v.map_or("-".to_owned(), |v| format!("{v:.p$}"));
    s.push_str(&format!(
        "Machine: {}, {} cores. 8 HD cameras (ring8, 1920x1080, {} mattes), one person, \
         boxes by {}, {} timed frames after {} warm-up per row, the fastest of {} round(s), \
         {} distinct frames in a loop. \
         ms = mean wall time per frame; fps = frames / wall time; CPU ms = the process's CPU \
         time per frame (all threads).\n\n",
        r.machine, r.cores, r.matte_format, r.boxes, a.frames, r.warmup, a.rounds, r.clip_frames
    ));
    s.push_str("| scale | boxes | backend | threads | fps | PVH ms | locate ms | network ms | LSTM ms | total ms (median, max) | CPU ms | cores busy | peak RSS MiB (base) | GMAC/s |\n");
    s.push_str("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for w in &r.rows {
        s.push_str(&format!(
            "| x{} | {} | {} | {} | {:.1} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} ({:.2}, {:.2}) | {} | {} | {} ({}) | {} |\n",
            w.scale,
            w.boxes,
            w.backend,
            w.threads,
            w.fps,
            w.ms_pvh,
            w.ms_locate,
            w.ms_network,
            w.ms_lstm,
            w.ms_total,
            w.ms_total_median,
            w.ms_total_max,
            opt(w.cpu_ms, 1),
            opt(w.cores_busy, 2),
            opt(w.peak_rss_mib, 0),
            opt(w.base_rss_mib, 0),
            opt(w.gmacs_per_s, 1),
        ));
    }
    // The pure-Rust backends against onnxruntime, where both ran.
    let pairs: Vec<(&Row, &Row)> = r
        .rows
        .iter()
        .filter(|w| w.backend != "ort")
        .filter_map(|t| {
            r.rows
                .iter()
                .find(|o| {
                    o.backend == "ort"
                        && o.scale == t.scale
                        && o.threads == t.threads
                        && o.boxes == t.boxes
                })
                .map(|o| (t, o))
        })
        .collect();
    if !pairs.is_empty() {
        s.push_str("\n| backend | scale | boxes | threads | frame time / ort's | network time / ort's |\n|---|---|---|---|---|---|\n");
        for (t, o) in pairs {
            s.push_str(&format!(
                "| {} | x{} | {} | {} | {:.2}x | {:.2}x |\n",
                t.backend,
                t.scale,
                t.boxes,
                t.threads,
                t.ms_total / o.ms_total,
                t.ms_network / o.ms_network
            ));
        }
    }
    if !r.native.is_empty() {
        s.push_str(
            "\nThe native PVH at the network's output resolution (the hull of the same \
             mattes on the person's box) against the up-scaling network. A user who wants the \
             pose and a volume at 64^3 or 128^3 runs either the xN engine, or the x1 engine and \
             the native PVH (native backend, boxes by tracks):\n\n\
             | resolution | threads | native PVH ms | xN network ms | xN frame ms | x1 frame + native PVH ms |\n\
             |---|---|---|---|---|---|\n",
        );
        let find = |scale: usize, threads: usize| {
            r.rows.iter().find(|w| {
                w.scale == scale
                    && w.threads == threads
                    && w.backend == "native"
                    && w.boxes == "tracks"
            })
        };
        for n in &r.native {
            let (xn, x1) = (find(n.scale, n.threads), find(1, n.threads));
            s.push_str(&format!(
                "| {}^3 | {} | {:.2} | {} | {} | {} |\n",
                n.res,
                n.threads,
                n.ms,
                opt(xn.map(|w| w.ms_network), 2),
                opt(xn.map(|w| w.ms_total), 2),
                opt(x1.map(|w| w.ms_total + n.ms), 2),
            ));
        }
    }
    s.push_str(&format!(
        "\nLoad average (1, 5, 15 min) before: {}; after: {}.\n",
        r.load_before, r.load_after
    ));
    s.push_str(&format!("Peak memory: {}.\n", r.peak_note));
    let counts: Vec<String> = macs
        .iter()
        .map(|(scale, m)| format!("x{scale} {:.3} G", *m as f64 / 1e9))
        .collect();
    s.push_str(&format!(
        "GMAC/s: the autoencoder's multiply-adds (counted on its graph: {}) per second of \
         its stage.\n",
        counts.join(", ")
    ));
    if let Some(n) = &r.ort_note {
        s.push_str(&format!("\nonnxruntime not run: {n}\n"));
    }
    s
}

/// Hands the allocator's free memory back to the system (glibc's `malloc_trim`; elsewhere
/// nothing), so that the resident set is what is in use.
fn release_free_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        extern "C" {
            fn malloc_trim(pad: usize) -> std::ffi::c_int;
        }
        // SAFETY: glibc's malloc_trim takes no pointers and may be called at any time from
        // any thread; it only returns unused heap pages to the system.
        unsafe {
            malloc_trim(0);
        }
    }
}

/// Resets the process's peak resident set (Linux 4.0+); false where that is not allowed.
fn reset_peak() -> bool {
    std::fs::write("/proc/self/clear_refs", "5").is_ok()
}

/// A `kB` field of /proc/self/status.
fn status_kib(key: &str) -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with(key))?;
    line[key.len()..]
        .trim()
        .trim_end_matches("kB")
        .trim()
        .parse()
        .ok()
}

/// User + system CPU seconds of the whole process (all threads), from /proc/self/stat, in
/// clock ticks of 1/100 s (Linux's USER_HZ on every mainstream architecture).
fn cpu_seconds() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the command name (which may hold spaces) close with ')'.
    let rest = &s[s.rfind(')')? + 1..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    // utime and stime are fields 14 and 15 of the line, 12 and 13 after the name.
    let (u, st): (u64, u64) = (f.get(11)?.parse().ok()?, f.get(12)?.parse().ok()?);
    Some((u + st) as f64 / 100.0)
}

/// The first three fields of /proc/loadavg.
fn loadavg() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "-".into())
}

fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_owned())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_owned())
}
