//! The shipped networks, compiled into the library (Cargo feature `bundled-models`, on by
//! default), so that an integrator needs no model files:
//! `backend::load(bundled::autoencoder(1).unwrap().source(), &options)`.
//!
//! The list is written out here rather than discovered by a `build.rs`: a build script that
//! watches a file that does not exist yet makes Cargo rebuild the crate on every command
//! (checked with Cargo 1.95: "stale: missing"), and watching `onnx/` as a folder would
//! rebuild it on every training checkpoint written under `onnx/train/runs/`. A model is
//! shipped by adding its line below; `include_bytes!` then fails the build if the file is
//! missing, so the list cannot silently drift from the files.

use crate::backend::ModelSource;
use crate::error::{Error, Result};

/// One shipped network.
#[derive(Clone, Copy, Debug)]
pub struct Bundled {
    /// The file name under `onnx/`, e.g. `pvhpose-x1.onnx`.
    pub file: &'static str,
    /// What error messages call it: `bundled pvhpose-x1.onnx`.
    pub name: &'static str,
    /// `Some(scale)` for an autoencoder, None for an LSTM.
    pub scale: Option<u32>,
    /// For an LSTM trained on one autoencoder's poses, that autoencoder's scale: the
    /// engine smooths that scale with it. None for the LSTM of every other scale.
    pub lstm_for: Option<u32>,
    /// The ONNX file's bytes.
    pub bytes: &'static [u8],
}

impl Bundled {
    /// A short name for tables and test folders: `x1`, `lstm-x1` (x1's own LSTM), `lstm`.
    pub fn tag(&self) -> String {
        match (self.scale, self.lstm_for) {
            (Some(s), _) => format!("x{s}"),
            (None, Some(s)) => format!("lstm-x{s}"),
            (None, None) => "lstm".into(),
        }
    }

    /// The model as a [`ModelSource`] for [`crate::backend::load`].
    pub fn source(&self) -> ModelSource<'static> {
        ModelSource::Bytes {
            bytes: self.bytes,
            name: self.name,
        }
    }
}

macro_rules! bundle {
    ($file:literal, $scale:expr, $lstm_for:expr) => {
        Bundled {
            file: $file,
            name: concat!("bundled ", $file),
            scale: $scale,
            lstm_for: $lstm_for,
            bytes: include_bytes!(concat!("../../onnx/", $file)),
        }
    };
}

/// Every shipped network: the autoencoders by scale, then the LSTMs. An LSTM learns the
/// errors of the poses it was trained on, so each scale ships with its own
/// (`pvhpose-lstm-x{scale}.onnx`); `pvhpose-lstm.onnx` is the shared one, kept for a
/// build or folder that has no scale's own.
pub const ALL: &[Bundled] = &[
    bundle!("pvhpose-x1.onnx", Some(1), None),
    bundle!("pvhpose-x2.onnx", Some(2), None),
    bundle!("pvhpose-x4.onnx", Some(4), None),
    bundle!("pvhpose-lstm-x1.onnx", None, Some(1)),
    bundle!("pvhpose-lstm-x2.onnx", None, Some(2)),
    bundle!("pvhpose-lstm-x4.onnx", None, Some(4)),
    bundle!("pvhpose-lstm.onnx", None, None),
];

/// The shipped autoencoder of the given volume scale (1, 2 or 4), if this build has it.
pub fn autoencoder(scale: u32) -> Option<&'static Bundled> {
    ALL.iter().find(|b| b.scale == Some(scale))
}

/// The shared temporal model (`pvhpose-lstm.onnx`), if this build has it.
pub fn lstm() -> Option<&'static Bundled> {
    ALL.iter()
        .find(|b| b.scale.is_none() && b.lstm_for.is_none())
}

/// The temporal model that smooths the given scale's poses: that scale's own LSTM when
/// one is shipped, else the shared one.
pub fn lstm_for(scale: u32) -> Option<&'static Bundled> {
    ALL.iter()
        .find(|b| b.scale.is_none() && b.lstm_for == Some(scale))
        .or_else(lstm)
}

/// [`autoencoder`], or an error that lists what this build ships.
pub fn expect_autoencoder(scale: u32) -> Result<&'static Bundled> {
    autoencoder(scale).ok_or_else(|| {
        Error::arg(
            "scale",
            format!(
                "this pvhpose build ships no x{scale} autoencoder (it ships {}); \
                 expected a shipped scale, or a model file given explicitly",
                shipped()
            ),
        )
    })
}

/// [`lstm`], or an error that lists what this build ships.
pub fn expect_lstm() -> Result<&'static Bundled> {
    lstm().ok_or_else(no_lstm)
}

/// [`lstm_for`], or an error that lists what this build ships.
pub fn expect_lstm_for(scale: u32) -> Result<&'static Bundled> {
    lstm_for(scale).ok_or_else(no_lstm)
}

fn no_lstm() -> Error {
    Error::arg(
        "lstm",
        format!(
            "this pvhpose build ships no LSTM (it ships {}); expected a model file given explicitly",
            shipped()
        ),
    )
}

fn shipped() -> String {
    if ALL.is_empty() {
        return "no models".into();
    }
    ALL.iter().map(|b| b.file).collect::<Vec<_>>().join(", ")
}
