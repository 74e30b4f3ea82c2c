//! `pvhpose`: the command-line face of the SDK. It parses arguments, calls the SDK and
//! prints; it holds no logic of its own beyond file handling and pictures.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod backend_arg;
mod bench_cmd;
mod calib_cmd;
mod clip_cmd;
mod demo_cmd;
mod eval_cmd;
mod images;
mod motion_args;
mod plot;
mod pvh_cmd;
mod recording;
mod render;
mod run_cmd;
mod synth_cmd;
mod video;
mod view_cmd;

#[derive(Parser)]
#[command(
    name = "pvhpose",
    version,
    about = "3D pose and up-scaled body volume from calibrated cameras"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Calibration files: check what a rig looks like.
    Calib {
        #[command(subcommand)]
        command: calib_cmd::CalibCommand,
    },
    /// Build a probabilistic visual hull from mattes, or from images and clean plates.
    Pvh(pvh_cmd::PvhArgs),
    /// Run a whole recording through the engine: people.jsonl, a BVH per track, meshes
    /// and overlays.
    Run(run_cmd::RunArgs),
    /// Make synthetic training and evaluation samples from real motion capture.
    Synth(synth_cmd::SynthArgs),
    /// The first run: film a bundled held-out clip, run the whole pipeline, write
    /// pictures, a mesh and the skeletons; then the same on a real Panoptic frame.
    Demo(demo_cmd::DemoArgs),
    /// Score the SDK pipeline on a data-engine split: MPJPE (26 and H36M-17 joints, raw
    /// and LSTM, per action), PA-MPJPE, PCK, volume MSE and IoU against tricubic.
    Eval(eval_cmd::EvalArgs),
    /// Time the engine end to end on 8 HD cameras: fps and ms per stage for each scale,
    /// backend and thread count, peak memory, multiply-adds per second.
    Bench(bench_cmd::BenchArgs),
    /// Render a held-out clip (one person, then two) as raw mattes for C programs:
    /// what examples/c/pvhpose_soak.c replays for 100,000 frames with faults.
    Clip(clip_cmd::ClipArgs),
    /// See what `run`, `demo` or `eval` wrote in 3D: writes DIR/view/index.html (a page
    /// that opens from the file system, offline), and with --serve serves it locally.
    View(view_cmd::ViewArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Calib { command } => calib_cmd::run(command),
        Command::Pvh(args) => pvh_cmd::run(args),
        Command::Run(args) => run_cmd::run(args),
        Command::Synth(args) => synth_cmd::run(args),
        Command::Demo(args) => demo_cmd::run(args),
        Command::Eval(args) => eval_cmd::run(args),
        Command::Bench(args) => bench_cmd::run(args),
        Command::Clip(args) => clip_cmd::run(args),
        Command::View(args) => view_cmd::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Errors of the tool: the SDK's, or a message of the tool's own.
#[derive(Debug)]
pub enum CliError {
    /// From the SDK.
    Sdk(pvhpose::Error),
    /// Anything else, already worded for the user.
    Msg(String),
}

impl std::fmt::Display for CliError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CliError::Sdk(e) => write!(f, "{e}"),
            CliError::Msg(m) => f.write_str(m),
        }
    }
}

impl From<pvhpose::Error> for CliError {
    fn from(e: pvhpose::Error) -> Self {
        CliError::Sdk(e)
    }
}

impl From<pvhpose_synth::Error> for CliError {
    fn from(e: pvhpose_synth::Error) -> Self {
        CliError::Msg(e.to_string())
    }
}

impl From<&str> for CliError {
    fn from(e: &str) -> Self {
        CliError::Msg(e.to_string())
    }
}

impl From<String> for CliError {
    fn from(e: String) -> Self {
        CliError::Msg(e)
    }
}

/// Result of a command.
pub type CliResult<T = ()> = Result<T, CliError>;

/// Makes a command's output folder: only its last part for a folder the user named (a
/// mistyped path is refused, not made, [`pvhpose::files::create_dir`]); the whole of the
/// command's own relative default (`out/demo`, say).
pub fn out_folder(out: &std::path::Path, default: &str) -> CliResult {
    if out == std::path::Path::new(default) {
        let mut parts: Vec<&std::path::Path> = out
            .ancestors()
            .filter(|p| !p.as_os_str().is_empty())
            .collect();
        parts.reverse();
        for p in parts {
            pvhpose::files::create_dir(p)?;
        }
        return Ok(());
    }
    Ok(pvhpose::files::create_dir(out)?)
}
