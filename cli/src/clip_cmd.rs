//! `pvhpose clip`: a held-out clip rendered by the data engine, written as raw mattes for
//! C programs ([`pvhpose_cli::clip`]): what examples/c/pvhpose_soak.c replays.

use std::path::PathBuf;

use clap::Args;
use pvhpose_cli::clip::{write_for_c, ClipFrame};

use crate::CliResult;

#[derive(Args)]
pub struct ClipArgs {
    /// Output folder (made; its parent must exist).
    #[arg(long)]
    out: PathBuf,
    /// Frames with one person; as many again with two follow (`--two`).
    #[arg(long, default_value_t = 60)]
    frames: usize,
    /// Also the frames with two people: the clip with a second held-out run's person
    /// added (its mattes the larger of the two runs').
    #[arg(long, default_value_t = true)]
    two: bool,
    /// Rig preset.
    #[arg(long, default_value = "ring8")]
    rig: String,
    /// Motion-capture folder (test-unseen clips are used).
    #[arg(long, default_value = "tests/data/mocap")]
    mocap: PathBuf,
    /// Seed.
    #[arg(long, default_value_t = 21)]
    seed: u64,
}

fn run_of(a: &ClipArgs, seed: u64) -> CliResult<(pvhpose::Rig, Vec<ClipFrame>)> {
    if !(1..=10_000).contains(&a.frames) {
        return Err(format!("--frames {}: expected 1 to 10000", a.frames).into());
    }
    let rig = pvhpose_synth::rigs::preset(&a.rig)?;
    let (gen, samples) =
        pvhpose_synth::dataset::held_out_run(&rig, &a.mocap, seed, a.frames, true)?;
    let frames = samples
        .into_iter()
        .map(|s| ClipFrame {
            mattes: s.mattes.unwrap_or_default(),
            joints: s.joints_world,
        })
        .collect();
    Ok((gen.rig().clone(), frames))
}

pub fn run(a: ClipArgs) -> CliResult {
    pvhpose::files::create_dir(&a.out)?;
    let (rig, mut frames) = run_of(&a, a.seed)?;
    let two_from = if a.two {
        let (_, second) = run_of(&a, a.seed + 1000)?;
        let two: Vec<ClipFrame> = frames
            .iter()
            .zip(&second)
            .map(|(f, g)| ClipFrame {
                mattes: f
                    .mattes
                    .iter()
                    .zip(&g.mattes)
                    .map(|(m, n)| m.iter().zip(n).map(|(a, b)| a.max(*b)).collect())
                    .collect(),
                joints: f.joints,
            })
            .collect();
        let at = frames.len();
        frames.extend(two);
        Some(at)
    } else {
        None
    };
    write_for_c(&a.out, &rig, &frames, two_from)?;
    println!(
        "wrote {} frames of {} cameras ({}x{}) to {}{}",
        frames.len(),
        rig.len(),
        rig.cameras()[0].width(),
        rig.cameras()[0].height(),
        a.out.display(),
        two_from
            .map(|t| format!(" (two people from frame {t})"))
            .unwrap_or_default()
    );
    Ok(())
}
