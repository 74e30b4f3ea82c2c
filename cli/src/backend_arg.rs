//! The `--backend` value of the commands that run networks (demo, eval, bench): one parser,
//! one list of names.

use clap::ValueEnum;
use pvhpose::BackendKind;

use crate::CliResult;

/// A network backend named on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum BackendArg {
    /// pvhpose's own executor (pure Rust; the ops of the shipped networks).
    Native,
    /// tract (pure Rust; general ONNX).
    Tract,
    /// onnxruntime (needs `--features ort` and ORT_DYLIB_PATH).
    Ort,
}

impl BackendArg {
    /// The SDK's backend kind.
    pub fn kind(self) -> BackendKind {
        match self {
            BackendArg::Native => BackendKind::Native,
            BackendArg::Tract => BackendKind::Tract,
            BackendArg::Ort => BackendKind::Ort,
        }
    }

    /// The kind, refused up front where this build cannot run it (onnxruntime without the
    /// `ort` feature), rather than at the first model load.
    pub fn runnable(self) -> CliResult<BackendKind> {
        if self == BackendArg::Ort && !cfg!(feature = "ort") {
            return Err(
                "--backend ort: this build has no onnxruntime backend; build with \
                        `--features ort`"
                    .to_string()
                    .into(),
            );
        }
        Ok(self.kind())
    }
}
