//! `pvhpose eval`: the SDK pipeline over data-engine splits, scored against the truth
//! (the model card's figures). The work is [`pvhpose_cli::eval`]; this file parses,
//! shows progress and writes `eval.json`, `eval.md` and `per-frame.png`.

use std::path::PathBuf;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use pvhpose_cli::eval::{self, Boxes, EvalConfig, SplitRun};
use pvhpose_synth::library::Split;

use crate::backend_arg::BackendArg;
use crate::motion_args::MotionArgs;
use crate::{plot, CliResult};

#[derive(Args)]
pub struct EvalArgs {
    /// Splits, comma-separated: train, validation, test-seen, test-unseen, test-hard.
    #[arg(long, default_value = "test-unseen", value_delimiter = ',')]
    split: Vec<Split>,
    /// Rig preset: ring8, h36m4, arc6 or panoptic.
    #[arg(long, default_value = "ring8")]
    rig: String,
    /// Up-scaling factors, comma-separated (1, 2, 4): one engine each on the same frames.
    #[arg(long, default_value = "2", value_delimiter = ',')]
    scale: Vec<usize>,
    /// Boxes: `locate` (the engine finds the person: the real pipeline) or `truth` (the
    /// data engine's box centres, as in the written split: agrees with evaluate.py);
    /// comma-separated for both.
    #[arg(long, default_value = "locate", value_delimiter = ',')]
    boxes: Vec<Boxes>,
    /// Frames per split (the model card's sets: 2000). A last, shorter sequence is
    /// smoothed too; evaluate.py leaves it out of its LSTM numbers.
    #[arg(long, default_value_t = 2000)]
    frames: usize,
    /// Seed of the data engine, for every split given (default: the model card's set of
    /// each split: test-unseen 4, test-seen 3, validation 2, test-hard 5, train 21).
    #[arg(long)]
    seed: Option<u64>,
    /// Runs of this many consecutive frames, each a new track (default: 20 for the test
    /// splits, as the model card's sets; 0 = independent frames, no LSTM).
    #[arg(long)]
    sequence: Option<usize>,
    /// Frame rate of the runs.
    #[arg(long, default_value_t = 30.0)]
    fps: f64,
    #[command(flatten)]
    motion: MotionArgs,
    /// Folder of pvhpose-x{1,2,4}.onnx and pvhpose-lstm.onnx (a scale's own
    /// pvhpose-lstm-x{scale}.onnx first, when present).
    #[arg(long, default_value = "onnx")]
    models: PathBuf,
    /// Segmentation faults: none, realistic or harsh.
    #[arg(long, default_value = "realistic")]
    faults: String,
    /// Fraction of the rig's resolution the mattes are rendered at (default: the
    /// preset's, as `pvhpose synth`).
    #[arg(long)]
    matte_scale: Option<f64>,
    /// Fraction of the rig's resolution the native PVH's mattes are filmed at, with the
    /// same faults (1: the cameras' full resolution, the paper's reference; the
    /// --matte-scale value: the engine's own mattes, cheaper).
    #[arg(long, default_value_t = 1.0)]
    native_scale: f64,
    /// Each track keeps its left and right (on), or the network's labelling is taken
    /// frame by frame (off, the engine's default).
    #[arg(long, default_value = "off", action = clap::ArgAction::Set, value_parser = crate::motion_args::parse_on_off)]
    keep_facing: bool,
    /// A small person's box shrinks to their size (on, the engine's default), or every
    /// box has the model's edge (off).
    #[arg(long, default_value = "on", action = clap::ArgAction::Set, value_parser = crate::motion_args::parse_on_off)]
    zoom: bool,
    /// A person whose trunk tilts far from upright is read again, and smoothed, on a box
    /// turned upright along it (on, the engine's default), or every person is read once
    /// on the rig-aligned box (off).
    #[arg(long, default_value = "on", action = clap::ArgAction::Set, value_parser = crate::motion_args::parse_on_off)]
    upright: bool,
    /// How many times a tilted person's box is turned, each time along the last reading's
    /// trunk (1 to 4; default: the engine's, 2).
    #[arg(long, default_value_t = pvhpose::upright::UprightOptions::default().turns)]
    upright_turns: usize,
    /// The trunk's tilt from the box's z, degrees, above which a person is turned upright
    /// (at least 0, below 180; default: the engine's, 25).
    #[arg(long, default_value_t = pvhpose::upright::UprightOptions::default().min_tilt_deg)]
    upright_min_tilt: f64,
    /// Network backend: native, tract or ort (for a trial model with ops the native
    /// executor does not run); default: the engine's for this CPU.
    #[arg(long, value_enum)]
    backend: Option<BackendArg>,
    /// Threads.
    #[arg(long, default_value_t = 2)]
    threads: usize,
    /// Output folder (default out/eval/<split>-<rig>-x<scale>; lists joined by `+`).
    #[arg(long)]
    out: Option<PathBuf>,
}

fn git_commit() -> Option<String> {
    let o = std::process::Command::new("git")
        .args(["rev-parse", "--short", "HEAD"])
        .output()
        .ok()?;
    o.status
        .success()
        .then(|| String::from_utf8_lossy(&o.stdout).trim().to_string())
}

pub fn run(a: EvalArgs) -> CliResult {
    let mut splits = a.split.clone();
    splits.dedup();
    let mut scales = a.scale.clone();
    scales.dedup();
    let mut boxes = a.boxes.clone();
    boxes.dedup();
    let cfg = EvalConfig {
        sources: a.motion.sources()?,
        bodies: a.motion.bodies,
        staging: a.motion.staging(),
        rig: a.rig.clone(),
        splits: splits
            .iter()
            .map(|&s| {
                let mut r = SplitRun::model_card(s);
                if let Some(seed) = a.seed {
                    r.seed = seed;
                }
                if let Some(q) = a.sequence {
                    r.sequence = (q > 0).then_some(q);
                }
                r
            })
            .collect(),
        frames: a.frames,
        scales: scales.clone(),
        boxes,
        models: a.models.clone(),
        faults: a.faults.clone(),
        matte_scale: a.matte_scale,
        native_scale: Some(a.native_scale),
        fps: a.fps,
        keep_facing: a.keep_facing,
        zoom: a.zoom,
        upright: a.upright,
        upright_turns: a.upright_turns,
        upright_min_tilt_deg: a.upright_min_tilt,
        backend: match a.backend {
            Some(b) => b.runnable()?,
            None => pvhpose::BackendKind::default(),
        },
        threads: a.threads,
        scene: None,
    };
    let join = |v: Vec<String>| v.join("+");
    let out = match &a.out {
        Some(out) => out.clone(),
        // The default, out/eval/NAME under the working folder, is made whole.
        None => {
            for d in ["out", "out/eval"] {
                pvhpose::files::create_dir(d)?;
            }
            PathBuf::from("out/eval").join(format!(
                "{}-{}-x{}",
                join(splits.iter().map(|s| s.name().to_string()).collect()),
                a.rig,
                join(scales.iter().map(|s| s.to_string()).collect())
            ))
        }
    };
    pvhpose::files::create_dir(&out)?;
    // The scenes for `pvhpose view`, one folder per split.
    let cfg = EvalConfig {
        scene: Some(out.clone()),
        ..cfg
    };

    let total = (cfg.frames * cfg.splits.len()) as u64;
    let bar = ProgressBar::new(total);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} frames {per_sec} eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let report = eval::run(&cfg, &mut |done, _| bar.set_position(done as u64))?;
    bar.finish_and_clear();

    let mut json = serde_json::to_value(&report).map_err(|e| e.to_string())?;
    if let Some(m) = json.as_object_mut() {
        m.insert("git_commit".into(), git_commit().into());
        m.insert(
            "command".into(),
            std::env::args().collect::<Vec<_>>().join(" ").into(),
        );
    }
    let text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())? + "\n";
    let write = |name: &str, bytes: &[u8]| -> CliResult {
        Ok(pvhpose::files::write(out.join(name), bytes)?)
    };
    write("eval.json", text.as_bytes())?;
    let md = eval::markdown(&report);
    write("eval.md", md.as_bytes())?;

    let panels: Vec<plot::Panel> = report
        .rows
        .iter()
        .map(|r| {
            let mut lines = vec![("raw".to_string(), [70, 110, 220], r.per_frame_mm.clone())];
            if let Some(l) = &r.per_frame_lstm_mm {
                lines.push(("LSTM".to_string(), [230, 120, 30], l.clone()));
            }
            let seq = report
                .splits
                .iter()
                .find(|s| s.split == r.data)
                .and_then(|s| s.sequence);
            plot::Panel {
                title: format!(
                    "x{} {} boxes {}: MPJPE {:.1} mm{}",
                    r.scale,
                    r.data,
                    r.boxes.name(),
                    r.mpjpe_mm,
                    r.mpjpe_lstm_mm
                        .map(|v| format!(", LSTM {v:.1} mm"))
                        .unwrap_or_default()
                ),
                lines,
                marks: seq
                    .map(|l| (0..r.frames).step_by(l.max(1)).collect())
                    .unwrap_or_default(),
            }
        })
        .collect();
    let png = out.join("per-frame.png");
    crate::images::save_png(&plot::panels(&panels, "frame", "mm"), &png)?;

    println!("{md}");
    println!(
        "wrote {}, {} and {}",
        out.join("eval.json").display(),
        out.join("eval.md").display(),
        png.display()
    );
    Ok(())
}
